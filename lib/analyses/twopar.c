/* Two-parameter analysis: Hopf curves with l1 and codimension-two points,
 * the critical line of generalised Hopf points, and maps (twopar.h). */
#include <float.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analyses/analysis.h"
#include "core/linalg.h"
#include "core/status.h"
#include "hunting/hopf.h"
#include "hunting/twopar.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- the curve object -------------------------------------------------------------- */

struct curve_pt {
    double p1, p2, p3, omega, l1, c1, amp;
};

struct curve_sp {
    int type;
    double p1, p2, l2, c2;
    size_t after;
};

struct hunting_curve {
    size_t count, cap, nsp, capsp;
    struct curve_pt *pts;
    struct curve_sp *sp;
};

void hunting_curve_free(hunting_curve *c)
{
    if (!c) return;
    free(c->pts);
    free(c->sp);
    free(c);
}

static int curve_push(hunting_curve *c, const struct curve_pt *pt)
{
    if (c->count == c->cap) {
        size_t cap = c->cap ? 2 * c->cap : 64;
        struct curve_pt *np = realloc(c->pts, cap * sizeof *np);
        if (!np) return hx_fail(HUNTING_ENOMEM, "hunting_curve", "out of memory");
        c->pts = np;
        c->cap = cap;
    }
    c->pts[c->count++] = *pt;
    return HUNTING_OK;
}

static int curve_push_special(hunting_curve *c, const struct curve_sp *sp)
{
    if (c->nsp == c->capsp) {
        size_t cap = c->capsp ? 2 * c->capsp : 8;
        struct curve_sp *ns = realloc(c->sp, cap * sizeof *ns);
        if (!ns) return hx_fail(HUNTING_ENOMEM, "hunting_curve", "out of memory");
        c->sp = ns;
        c->capsp = cap;
    }
    c->sp[c->nsp++] = *sp;
    return HUNTING_OK;
}

const char *hunting_curve_special_name(int type)
{
    switch (type) {
    case HUNTING_CURVE_GH: return "GH";
    case HUNTING_CURVE_BT: return "BT";
    case HUNTING_CURVE_ZH: return "ZH";
    case HUNTING_CURVE_HH: return "HH";
    case HUNTING_CURVE_END: return "end";
    default: return NULL;
    }
}

size_t hunting_curve_count(const hunting_curve *c) { return c ? c->count : 0; }

size_t hunting_curve_special_count(const hunting_curve *c) { return c ? c->nsp : 0; }

int hunting_curve_point(const hunting_curve *c, size_t i, double *p1, double *p2, double *p3,
                        double *omega, double *l1, double *c1_real)
{
    HX_CHECK_NULL(c);
    if (i >= c->count)
        return hx_fail(HUNTING_EINVAL, __func__, "index %zu out of range (%zu points)", i, c->count);
    const struct curve_pt *pt = &c->pts[i];
    if (p1) *p1 = pt->p1;
    if (p2) *p2 = pt->p2;
    if (p3) *p3 = pt->p3;
    if (omega) *omega = pt->omega;
    if (l1) *l1 = pt->l1;
    if (c1_real) *c1_real = pt->c1;
    return HUNTING_OK;
}

int hunting_curve_amplitude(const hunting_curve *c, size_t i, double *amplitude)
{
    HX_CHECK_NULL(c);
    HX_CHECK_NULL(amplitude);
    if (i >= c->count)
        return hx_fail(HUNTING_EINVAL, __func__, "index %zu out of range (%zu points)", i, c->count);
    *amplitude = c->pts[i].amp;
    return HUNTING_OK;
}

int hunting_curve_special(const hunting_curve *c, size_t j, int *type, double *p1, double *p2,
                          double *l2, double *c2_real, size_t *after)
{
    HX_CHECK_NULL(c);
    if (j >= c->nsp)
        return hx_fail(HUNTING_EINVAL, __func__, "index %zu out of range (%zu special points)", j, c->nsp);
    const struct curve_sp *sp = &c->sp[j];
    if (type) *type = sp->type;
    if (p1) *p1 = sp->p1;
    if (p2) *p2 = sp->p2;
    if (l2) *l2 = sp->l2;
    if (c2_real) *c2_real = sp->c2;
    if (after) *after = sp->after;
    return HUNTING_OK;
}

/* ---- evaluation of a point on the extended system ----------------------------------- */

struct hc {
    struct hx_hopf_ext e;
    hunting_system *w; /* private copy: parameters set for l2 */
    size_t ip[2], nfree, n, N;
    double *D, *G, *row;
    int *ipiv;
    double complex *q, *pv;
    double *re, *im, *A, *ew;
};

static int hc_alloc(struct hc *h, const hunting_system *s, size_t nfree)
{
    memset(h, 0, sizeof *h);
    int rc = hunting_system_copy(&h->w, s);
    if (rc) return rc;
    if ((rc = hx_hopf_ext_alloc(&h->e, h->w, nfree))) return rc;
    size_t n = s->n, N = h->e.N;
    h->n = n;
    h->N = N;
    h->nfree = nfree;
    h->D = calloc(N * N + 2 * N + 3 * n * n + hx_eig_work(n) + 2 * n, sizeof *h->D);
    h->ipiv = malloc(N * sizeof *h->ipiv);
    h->q = malloc(2 * n * sizeof *h->q);
    if (!h->D || !h->ipiv || !h->q) return hx_fail(HUNTING_ENOMEM, "hunting_curve", "out of memory");
    h->G = h->D + N * N;
    h->row = h->G + N;
    h->A = h->row + N;
    h->ew = h->A + 3 * n * n;
    h->re = h->ew + hx_eig_work(n);
    h->im = h->re + n;
    h->pv = h->q + n;
    return HUNTING_OK;
}

static void hc_free(struct hc *h)
{
    hx_hopf_ext_free(&h->e);
    hunting_system_free(h->w);
    free(h->D);
    free(h->ipiv);
    free(h->q);
}

/* Facts at a converged Y: omega, l1, c1, det(A) sign, unstable pairs. */
struct facts {
    double omega, l1, c1, detsign;
    int unstable_cplx;
};

static int point_facts(struct hc *h, const double *Y, struct facts *f)
{
    size_t n = h->n;
    const hunting_system *s = h->w;
    double *A = h->A, *a = A + n * n;
    for (size_t k = 0; k < h->nfree; k++) h->e.par[h->ip[k]] = Y[3 * n + 1 + k];
    int rc = hx_eval_jac(s, Y, h->e.par, A, a);
    if (rc) return rc;
    f->omega = fabs(Y[3 * n]);
    struct hx_lyap ly;
    ly.q = h->q;
    ly.pv = h->pv;
    if ((rc = hx_lyapunov(s, Y, h->e.par, A, I * f->omega, &ly))) return rc;
    f->l1 = ly.l1;
    f->c1 = ly.c1_real;
    memcpy(a, A, n * n * sizeof *a);
    double *lu = a + n * n;
    memcpy(lu, A, n * n * sizeof *lu);
    double det = hx_det_scaled(n, lu, h->ipiv, 1.0);
    f->detsign = det > 0 ? 1 : det < 0 ? -1 : 0;
    if ((rc = hx_eig(n, a, h->re, h->im, h->ew))) return rc;
    /* complex eigenvalues (Im > 0) with Re > 0, other than the critical pair */
    int k = hx_critical_pair(n, h->re, h->im), cnt = 0;
    for (size_t i = 0; i < n; i++)
        if ((int)i != k && h->im[i] > 0 && h->re[i] > 0) cnt++;
    f->unstable_cplx = cnt;
    return HUNTING_OK;
}

/* ---- Hopf curves ------------------------------------------------------------------------ */

/* Tangent of the two-parameter extended system at Y, oriented by dir
 * (a full-length row), normalised in the scaled plane. */
static int curve_tangent(struct hc *h, const double *Y, const double *dir, const double *sc,
                         double *tau)
{
    size_t N = h->N, n = h->n;
    int rc = hx_hopf_ext_eval(&h->e, h->ip, Y, h->G, h->D, N);
    if (rc) return rc;
    for (size_t k = 0; k < N; k++) h->D[N - 1 + N * k] = dir[k];
    if (hx_lu(N, h->D, h->ipiv)) return hx_fail(HUNTING_ECONVERGE, "hunting_hopf_curve", "singular tangent system");
    memset(tau, 0, N * sizeof *tau);
    tau[N - 1] = 1.0;
    if ((rc = hx_lu_solve(N, h->D, h->ipiv, 'N', tau))) return rc;
    double a = tau[3 * n + 1] / sc[0], b = tau[3 * n + 2] / sc[1], nn = hypot(a, b);
    if (!(nn > 0)) return hx_fail(HUNTING_ECONVERGE, "hunting_hopf_curve", "degenerate tangent");
    for (size_t k = 0; k < N; k++) tau[k] /= nn;
    return HUNTING_OK;
}

/* arclength row for tangent tau: only the two parameters count */
static void curve_row(const struct hc *h, const double *tau, const double *sc, double *row)
{
    size_t N = h->N, n = h->n;
    memset(row, 0, N * sizeof *row);
    row[3 * n + 1] = tau[3 * n + 1] / (sc[0] * sc[0]);
    row[3 * n + 2] = tau[3 * n + 2] / (sc[1] * sc[1]);
}

/* Corrected point at arclength d from (Y0, tau0) into Y. */
static int curve_correct(struct hc *h, const double *Y0, const double *tau0, double d,
                         const double *sc, double *Y, int *iters)
{
    size_t N = h->N;
    curve_row(h, tau0, sc, h->row);
    double rhs = d;
    for (size_t k = 0; k < N; k++) {
        Y[k] = Y0[k] + d * tau0[k];
        rhs += h->row[k] * Y0[k];
    }
    return hx_hopf_newton(&h->e, h->ip, Y, h->row, rhs, iters, h->D, h->G, h->ipiv, 12);
}

static int add_curve_point(hunting_curve *c, const struct hc *h, const double *Y,
                           const struct facts *f, double p3)
{
    size_t n = h->n;
    struct curve_pt pt = {Y[3 * n + 1], h->nfree > 1 ? Y[3 * n + 2] : h->e.par[h->ip[1]], p3,
                          f->omega, f->l1, f->c1, NAN};
    return curve_push(c, &pt);
}

/* l2 at a generalised Hopf point Y (parameters as in h->e.par). */
static void gh_l2(struct hc *h, const double *Y, double *l2, double *c2)
{
    const hunting_system *s = h->w;
    *l2 = *c2 = NAN;
    for (size_t k = 0; k < s->np; k++)
        if (hunting_system_set_param(h->w, k, h->e.par[k])) return;
    if (hunting_lyapunov_second(h->w, Y, NULL, NULL, l2, c2)) *l2 = *c2 = NAN;
}

int hunting_hopf_curve(const hunting_system *s, size_t ip1, size_t ip2, double p1min,
                       double p1max, const double *x0, double p2_from, double p2_to, double scale1,
                       double scale2, size_t max_points, hunting_curve **out)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(s);
    const char *func = __func__;
    int rc;
    if (ip1 >= s->np || ip2 >= s->np || ip1 == ip2)
        return hx_fail(HUNTING_EINVAL, func, "parameter indices %zu, %zu must differ and be < %zu",
                       ip1, ip2, s->np);
    if ((rc = hx_check_finite(func, "p1min", p1min)) || (rc = hx_check_finite(func, "p1max", p1max)) ||
        (rc = hx_check_finite(func, "p2_from", p2_from)) || (rc = hx_check_finite(func, "p2_to", p2_to)) ||
        (rc = hx_check_finite(func, "scale1", scale1)) || (rc = hx_check_finite(func, "scale2", scale2)))
        return rc;
    if (!(p1min < p1max)) return hx_fail(HUNTING_ERANGE, func, "p1min = %g is not < p1max = %g", p1min, p1max);
    if (!(scale1 > 0 && scale2 > 0)) return hx_fail(HUNTING_ERANGE, func, "scales must be > 0");
    if (p2_from == p2_to) return hx_fail(HUNTING_ERANGE, func, "p2_from = p2_to = %g", p2_from);
    if ((rc = hx_system_check_param(s, func, ip2, p2_from)) || (rc = hx_system_check_param(s, func, ip2, p2_to)))
        return rc;
    if (max_points == 0) max_points = 1000;

    hunting_curve *c = calloc(1, sizeof *c);
    if (!c) return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    struct hc h;
    size_t n = s->n;
    double *buf = NULL;
    hunting_hopf_list *list = NULL;
    if ((rc = hc_alloc(&h, s, 2))) goto fail;
    h.ip[0] = ip1;
    h.ip[1] = ip2;
    size_t N = h.N;
    buf = calloc(6 * N, sizeof *buf);
    if (!buf) {
        rc = hx_fail(HUNTING_ENOMEM, func, "out of memory");
        goto fail;
    }
    double *Y = buf, *Yn = Y + N, *tau = Yn + N, *taun = tau + N, *dir = taun + N, *Ys = dir + N;
    double sc[2] = {scale1, scale2}, sgn = p2_to > p2_from ? 1.0 : -1.0;

    /* the starting Hopf point */
    if ((rc = hunting_system_set_param(h.w, ip2, p2_from))) goto fail;
    if ((rc = hunting_hopf_find(h.w, ip1, p1min, p1max, x0, 0, &list))) goto fail;
    if (hunting_hopf_count(list) == 0) {
        rc = hx_fail(HUNTING_ENOTHOPF, func, "no Hopf point in %s in [%g, %g] at %s = %g",
                     s->names[ip1], p1min, p1max, s->names[ip2], p2_from);
        goto fail;
    }
    {
        double *qr = Ys, *qi = Ys + n;
        double p1, w;
        hunting_hopf_param(list, 0, &p1);
        hunting_hopf_omega(list, 0, &w);
        hunting_hopf_state(list, 0, Y);
        hunting_hopf_eigenvectors(list, 0, qr, qi, NULL, NULL);
        double complex *q = h.q;
        for (size_t k = 0; k < n; k++) q[k] = qr[k] + I * qi[k];
        memcpy(h.e.par, h.w->p, s->np * sizeof *h.e.par);
        Y[3 * n] = w;
        Y[3 * n + 1] = p1;
        Y[3 * n + 2] = p2_from;
        hx_hopf_ext_set_q(&h.e, Y, q);
    }
    struct facts f, fn;
    if ((rc = point_facts(&h, Y, &f)) || (rc = add_curve_point(c, &h, Y, &f, 0.0))) goto fail;
    memset(dir, 0, N * sizeof *dir);
    dir[3 * n + 2] = sgn;
    if ((rc = curve_tangent(&h, Y, dir, sc, tau))) goto fail;
    double ds = 0.02, omega0 = f.omega;
    while (c->count < max_points) {
        int iters = 0;
        for (;;) {
            rc = curve_correct(&h, Y, tau, ds, sc, Yn, &iters);
            if (rc == HUNTING_ECALLBACK) goto partial;
            if (rc == HUNTING_OK) break;
            ds *= 0.5;
            if (ds < 1e-8) {
                hx_fail(HUNTING_ECONVERGE, func, "continuation failed at %s = %g, %s = %g: %s",
                        s->names[ip1], Y[3 * n + 1], s->names[ip2], Y[3 * n + 2], hunting_last_error());
                rc = HUNTING_ECONVERGE;
                goto partial;
            }
        }
        if (Yn[3 * n] < 0) { /* continue with the positive frequency */
            for (size_t k = 0; k < n; k++) Yn[2 * n + k] = -Yn[2 * n + k];
            Yn[3 * n] = -Yn[3 * n];
        }
        curve_row(&h, tau, sc, dir);
        if ((rc = curve_tangent(&h, Yn, dir, sc, taun))) goto partial;
        if ((rc = point_facts(&h, Yn, &fn))) goto partial;
        double p1n = Yn[3 * n + 1], p2n = Yn[3 * n + 2];
        if (p1n < p1min || p1n > p1max) break;
        int past_end = (p2n - p2_to) * sgn >= 0;
        if (past_end) {
            /* the end point exactly at p2_to: fix p2 with the last row */
            memset(h.row, 0, N * sizeof *h.row);
            h.row[3 * n + 2] = 1.0;
            double t = (p2_to - Y[3 * n + 2]) / (p2n - Y[3 * n + 2]);
            for (size_t k = 0; k < N; k++) Ys[k] = Y[k] + t * (Yn[k] - Y[k]);
            rc = hx_hopf_newton(&h.e, h.ip, Ys, h.row, p2_to, NULL, h.D, h.G, h.ipiv, 12);
            if (rc) goto partial;
            memcpy(Yn, Ys, N * sizeof *Yn);
            if ((rc = point_facts(&h, Yn, &fn))) goto partial;
        }
        /* special points between Y and Yn */
        size_t after = c->count;
        if ((f.l1 < 0) != (fn.l1 < 0) && f.l1 != 0 && fn.l1 != 0) {
            /* GH: secant (Illinois) in arclength on l1 */
            double a = 0, b = past_end ? 0 : ds, la = f.l1, lb = fn.l1, cpos = 0;
            struct facts fs = fn;
            memcpy(Ys, Yn, N * sizeof *Ys);
            if (!past_end) {
                int side = 0;
                for (int it = 0; it < 60; it++) {
                    cpos = (a * lb - b * la) / (lb - la);
                    if (!(cpos > a && cpos < b)) cpos = 0.5 * (a + b);
                    if ((rc = curve_correct(&h, Y, tau, cpos, sc, Ys, NULL))) break;
                    if ((rc = point_facts(&h, Ys, &fs))) break;
                    double lc = fs.l1;
                    if (lc == 0 || fabs(b - a) <= 1e-13 * ds) break;
                    if ((lc < 0) == (lb < 0)) {
                        b = cpos, lb = lc;
                        if (side == -1) la *= 0.5;
                        side = -1;
                    } else {
                        a = cpos, la = lc;
                        if (side == 1) lb *= 0.5;
                        side = 1;
                    }
                }
            }
            if (rc == HUNTING_OK) {
                struct curve_sp sp = {HUNTING_CURVE_GH, Ys[3 * n + 1], Ys[3 * n + 2], NAN, NAN, after};
                gh_l2(&h, Ys, &sp.l2, &sp.c2);
                if ((rc = curve_push_special(c, &sp))) goto partial;
            }
            rc = HUNTING_OK;
        }
        if (fn.detsign != f.detsign) {
            struct curve_sp sp = {HUNTING_CURVE_ZH, p1n, p2n, NAN, NAN, after};
            if ((rc = curve_push_special(c, &sp))) goto partial;
        } else if (fn.unstable_cplx != f.unstable_cplx) {
            struct curve_sp sp = {HUNTING_CURVE_HH, p1n, p2n, NAN, NAN, after};
            if ((rc = curve_push_special(c, &sp))) goto partial;
        }
        if ((rc = add_curve_point(c, &h, Yn, &fn, 0.0))) goto partial;
        if (fn.omega < 1e-3 * omega0) {
            struct curve_sp sp = {HUNTING_CURVE_BT, Yn[3 * n + 1], Yn[3 * n + 2], NAN, NAN, after};
            if ((rc = curve_push_special(c, &sp))) goto partial;
            break;
        }
        if (past_end) {
            struct curve_sp sp = {HUNTING_CURVE_END, Yn[3 * n + 1], Yn[3 * n + 2], NAN, NAN, after};
            if ((rc = curve_push_special(c, &sp))) goto partial;
            break;
        }
        memcpy(Y, Yn, N * sizeof *Y);
        memcpy(tau, taun, N * sizeof *tau);
        f = fn;
        hx_hopf_ext_renormalise(&h.e, Y);
        if (iters <= 3) ds = fmin(1.5 * ds, 0.2);
        else if (iters >= 6) ds *= 0.7;
    }
    rc = HUNTING_OK;
partial:
    free(buf);
    hunting_hopf_list_free(list);
    hc_free(&h);
    *out = c;
    return rc;
fail:
    free(buf);
    hunting_hopf_list_free(list);
    hc_free(&h);
    hunting_curve_free(c);
    return rc;
}

/* ---- the critical line -------------------------------------------------------------------- */

/* l1 at the Hopf point for (p2, p3) = P, p1 solved by Newton from Y (updated). */
struct cl {
    struct hc h;      /* nfree = 1: p1 free */
    size_t ip2, ip3;
    double *Y, *Yt;   /* N each */
    struct facts f;
};

static int cl_eval(struct cl *c, const double *P, double *g, int commit)
{
    struct hc *h = &c->h;
    size_t N = h->N;
    memcpy(c->Yt, c->Y, N * sizeof *c->Y);
    h->e.par[c->ip2] = P[0];
    h->e.par[c->ip3] = P[1];
    int rc = hx_system_check_param(h->w, "hunting_critical_line", c->ip2, P[0]);
    if (!rc) rc = hx_system_check_param(h->w, "hunting_critical_line", c->ip3, P[1]);
    if (!rc) rc = hx_hopf_newton(&h->e, h->ip, c->Yt, NULL, 0.0, NULL, h->D, h->G, h->ipiv, 20);
    struct facts f;
    if (!rc) rc = point_facts(h, c->Yt, &f);
    if (rc) return rc;
    *g = f.l1;
    if (commit) {
        memcpy(c->Y, c->Yt, N * sizeof *c->Y);
        c->f = f;
    }
    return HUNTING_OK;
}

/* gradient of l1 in the scaled plane */
static int cl_grad(struct cl *c, const double *P, const double *sc, double *gr)
{
    for (int k = 0; k < 2; k++) {
        double Pp[2] = {P[0], P[1]}, Pm[2] = {P[0], P[1]}, gp, gm, h = 1e-6 * sc[k];
        Pp[k] += h;
        Pm[k] -= h;
        int rc = cl_eval(c, Pp, &gp, 0);
        if (!rc) rc = cl_eval(c, Pm, &gm, 0);
        if (rc) return rc;
        gr[k] = (gp - gm) / (2.0 * h) * sc[k];
    }
    return HUNTING_OK;
}

/* Newton for g(P) = 0, t . (P - P0)/sc = d; P holds the predictor. */
static int cl_correct(struct cl *c, const double *P0, const double *t, double d, const double *sc,
                      double *P)
{
    for (int it = 0; it < 15; it++) {
        double g, gr[2];
        int rc = cl_eval(c, P, &g, 0);
        if (!rc) rc = cl_grad(c, P, sc, gr);
        if (rc) return rc;
        double r2 = t[0] * (P[0] - P0[0]) / sc[0] + t[1] * (P[1] - P0[1]) / sc[1] - d;
        /* [gr; t] dz = -[g; r2] in scaled coordinates */
        double det = gr[0] * t[1] - gr[1] * t[0];
        if (det == 0) return hx_fail(HUNTING_ECONVERGE, "hunting_critical_line", "singular corrector");
        double dz0 = (-g * t[1] + r2 * gr[1]) / det, dz1 = (-r2 * gr[0] + g * t[0]) / det;
        P[0] += dz0 * sc[0];
        P[1] += dz1 * sc[1];
        if (fabs(dz0) + fabs(dz1) <= 1e-12) {
            double gg;
            return cl_eval(c, P, &gg, 1);
        }
    }
    return hx_fail(HUNTING_ECONVERGE, "hunting_critical_line", "corrector did not converge");
}

int hunting_critical_line(const hunting_system *s, size_t ip1, size_t ip2, size_t ip3, double p1min,
                          double p1max, const double *x0, double p2min, double p2max, double p3min,
                          double p3max,
                          double p3_from, size_t max_points, hunting_curve **out)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(s);
    const char *func = __func__;
    int rc;
    if (ip1 >= s->np || ip2 >= s->np || ip3 >= s->np || ip1 == ip2 || ip1 == ip3 || ip2 == ip3)
        return hx_fail(HUNTING_EINVAL, func, "parameter indices must differ and be < %zu", s->np);
    const double vals[7] = {p1min, p1max, p2min, p2max, p3min, p3max, p3_from};
    for (int k = 0; k < 7; k++)
        if ((rc = hx_check_finite(func, "range", vals[k]))) return rc;
    if (!(p1min < p1max && p2min < p2max && p3min < p3max))
        return hx_fail(HUNTING_ERANGE, func, "every range needs min < max");
    if (!(p3_from >= p3min && p3_from <= p3max))
        return hx_fail(HUNTING_ERANGE, func, "p3_from = %g is outside [%g, %g]", p3_from, p3min, p3max);
    if (max_points == 0) max_points = 1000;

    /* the starting generalised Hopf point on the Hopf curve at p3 = p3_from */
    hunting_system *w = NULL;
    hunting_curve *hc0 = NULL, *line = NULL;
    struct cl c;
    memset(&c, 0, sizeof c);
    double *buf = NULL;
    struct curve_pt *first = NULL;
    size_t nfirst = 0;
    if ((rc = hunting_system_copy(&w, s)) || (rc = hunting_system_set_param(w, ip3, p3_from))) goto fail;
    rc = hunting_hopf_curve(w, ip1, ip2, p1min, p1max, x0, p2min, p2max, 0.1 * (p1max - p1min),
                            p2max - p2min, 0, &hc0);
    if (rc == HUNTING_ENOTHOPF) {
        /* no Hopf point at the start of the range: try from the other end */
        hunting_hopf_curve(w, ip1, ip2, p1min, p1max, x0, p2max, p2min, 0.1 * (p1max - p1min),
                           p2max - p2min, 0, &hc0);
    }
    line = calloc(1, sizeof *line);
    if (!line) {
        rc = hx_fail(HUNTING_ENOMEM, func, "out of memory");
        goto fail;
    }
    size_t igh = (size_t)-1;
    for (size_t j = 0; hc0 && j < hc0->nsp; j++)
        if (hc0->sp[j].type == HUNTING_CURVE_GH) {
            igh = j;
            break;
        }
    if (igh == (size_t)-1) {
        /* no generalised Hopf point: the plane has no critical line here */
        hunting_curve_free(hc0);
        hunting_system_free(w);
        hunting_clear_error();
        *out = line;
        return HUNTING_OK;
    }
    if ((rc = hc_alloc(&c.h, w, 1))) goto fail;
    c.h.ip[0] = ip1;
    c.h.ip[1] = ip2;
    c.ip2 = ip2;
    c.ip3 = ip3;
    size_t n = s->n, N = c.h.N;
    buf = calloc(3 * N, sizeof *buf);
    if (!buf) {
        rc = hx_fail(HUNTING_ENOMEM, func, "out of memory");
        goto fail;
    }
    c.Y = buf;
    c.Yt = buf + N;
    double *Ystart = buf + 2 * N;
    {
        /* Hopf point at the GH parameters from a one-parameter search near it */
        double p1 = hc0->sp[igh].p1, p2 = hc0->sp[igh].p2;
        hunting_hopf_list *hl = NULL;
        if ((rc = hunting_system_set_param(w, ip2, p2))) goto fail;
        rc = hunting_hopf_find(w, ip1, p1min, p1max, x0, 0, &hl);
        /* the Hopf point of the curve is the one nearest p1 */
        size_t best = 0;
        for (size_t k = 1; !rc && k < hunting_hopf_count(hl); k++) {
            double pk, pb;
            hunting_hopf_param(hl, k, &pk);
            hunting_hopf_param(hl, best, &pb);
            if (fabs(pk - p1) < fabs(pb - p1)) best = k;
        }
        if (!rc && hunting_hopf_count(hl) == 0)
            rc = hx_fail(HUNTING_ECONVERGE, func, "lost the generalised Hopf point at %s = %g", s->names[ip2], p2);
        if (rc) {
            hunting_hopf_list_free(hl);
            goto fail;
        }
        double *qr = c.Yt, *qi = c.Yt + n, wv;
        hunting_hopf_state(hl, best, c.Y);
        hunting_hopf_omega(hl, best, &wv);
        hunting_hopf_param(hl, best, &p1);
        hunting_hopf_eigenvectors(hl, best, qr, qi, NULL, NULL);
        for (size_t k = 0; k < n; k++) c.h.q[k] = qr[k] + I * qi[k];
        hunting_hopf_list_free(hl);
        memcpy(c.h.e.par, w->p, s->np * sizeof *c.h.e.par);
        c.Y[3 * n] = wv;
        c.Y[3 * n + 1] = p1;
        hx_hopf_ext_set_q(&c.h.e, c.Y, c.h.q);
    }
    double sc[2] = {p2max - p2min, p3max - p3min};
    double P[2] = {hc0->sp[igh].p2, p3_from}, Pstart[2];
    {
        /* converge the start point on l1 = 0 with p3 fixed: a corrector along p2 */
        double t[2] = {0.0, 1.0};
        if ((rc = cl_correct(&c, P, t, 0.0, sc, P))) goto fail;
    }
    memcpy(Pstart, P, sizeof P);
    memcpy(Ystart, c.Y, N * sizeof *Ystart);
    struct curve_pt pt0 = {c.Y[3 * n + 1], P[0], P[1], c.f.omega, c.f.l1, c.f.c1, NAN};
    /* two directions from the start; the first is stored reversed */
    for (int dirn = -1; dirn <= 1; dirn += 2) {
        memcpy(P, Pstart, sizeof P);
        memcpy(c.Y, Ystart, N * sizeof *c.Y);
        double gr[2], t[2], tprev[2] = {0, 0}, ds = 0.01;
        if (dirn == 1 && (rc = curve_push(line, &pt0))) goto fail;
        for (size_t k = 0; k < max_points; k++) {
            if ((rc = cl_grad(&c, P, sc, gr))) break;
            double nn = hypot(gr[0], gr[1]);
            if (!(nn > 0)) break;
            t[0] = -gr[1] / nn;
            t[1] = gr[0] / nn;
            if (k == 0) {
                if (t[1] * dirn < 0 || (t[1] == 0 && t[0] * dirn < 0)) t[0] = -t[0], t[1] = -t[1];
            } else if (t[0] * tprev[0] + t[1] * tprev[1] < 0) {
                t[0] = -t[0], t[1] = -t[1];
            }
            double Pn[2];
            int ok = 0;
            while (ds >= 1e-8) {
                Pn[0] = P[0] + ds * t[0] * sc[0];
                Pn[1] = P[1] + ds * t[1] * sc[1];
                if (cl_correct(&c, P, t, ds, sc, Pn) == HUNTING_OK) {
                    ok = 1;
                    break;
                }
                ds *= 0.5;
            }
            if (!ok) break;
            /* the speed of the line must stay in [p1min, p1max] */
            if (c.Y[3 * n + 1] < p1min || c.Y[3 * n + 1] > p1max) break;
            int last = 0;
            if (Pn[0] < p2min || Pn[0] > p2max || Pn[1] < p3min || Pn[1] > p3max) {
                /* land on the edge of the rectangle that the step crossed first */
                const double lo[2] = {p2min, p3min}, hi[2] = {p2max, p3max};
                double frac = 1.0;
                int kk = 0;
                for (int k2 = 0; k2 < 2; k2++) {
                    double edge = Pn[k2] < lo[k2] ? lo[k2] : Pn[k2] > hi[k2] ? hi[k2] : NAN;
                    if (isnan(edge) || Pn[k2] == P[k2]) continue;
                    double fk = (edge - P[k2]) / (Pn[k2] - P[k2]);
                    if (fk < frac) frac = fk, kk = k2;
                }
                double e[2] = {0, 0}, edge = Pn[kk] < lo[kk] ? lo[kk] : hi[kk];
                e[kk] = 1.0;
                for (int k2 = 0; k2 < 2; k2++) Pn[k2] = P[k2] + frac * (Pn[k2] - P[k2]);
                if (cl_correct(&c, P, e, (edge - P[kk]) / sc[kk], sc, Pn) != HUNTING_OK) break;
                if (c.Y[3 * n + 1] < p1min || c.Y[3 * n + 1] > p1max) break;
                last = 1;
            }
            struct curve_pt pt = {c.Y[3 * n + 1], Pn[0], Pn[1], c.f.omega, c.f.l1, c.f.c1, NAN};
            if (dirn == -1) {
                struct curve_pt *nf = realloc(first, (nfirst + 1) * sizeof *nf);
                if (!nf) {
                    rc = hx_fail(HUNTING_ENOMEM, func, "out of memory");
                    goto fail;
                }
                first = nf;
                first[nfirst++] = pt;
            } else if ((rc = curve_push(line, &pt))) {
                goto fail;
            }
            if (last) break;
            P[0] = Pn[0];
            P[1] = Pn[1];
            tprev[0] = t[0];
            tprev[1] = t[1];
            ds = fmin(ds * 1.5, 0.02);
        }
        rc = HUNTING_OK;
        if (dirn == -1) {
            /* put the reversed first half in front */
            size_t total = nfirst;
            struct curve_pt *np = realloc(line->pts, (total + 16) * sizeof *np);
            if (!np) {
                rc = hx_fail(HUNTING_ENOMEM, func, "out of memory");
                goto fail;
            }
            line->pts = np;
            line->cap = total + 16;
            for (size_t k = 0; k < nfirst; k++) line->pts[k] = first[nfirst - 1 - k];
            line->count = nfirst;
        }
    }
    free(first);
    free(buf);
    hc_free(&c.h);
    hunting_curve_free(hc0);
    hunting_system_free(w);
    *out = line;
    return HUNTING_OK;
fail:
    free(first);
    free(buf);
    hc_free(&c.h);
    hunting_curve_free(hc0);
    hunting_curve_free(line);
    hunting_system_free(w);
    return rc;
}

/* ---- maps ------------------------------------------------------------------------------------ */

struct map_job {
    const hunting_system *s;
    const double *x0;
    size_t ip1, ip2, ip3, n2, n3, start, stride;
    double p1min, p1max, p2a, p2b, p3a, p3b;
    double *p1_out, *l1_out;
    int rc;
};

static double grid_value(double a, double b, size_t i, size_t n)
{
    return n > 1 ? a + (b - a) * (double)i / (double)(n - 1) : a;
}

static void *map_worker(void *arg)
{
    struct map_job *j = arg;
    hunting_system *w = NULL;
    j->rc = hunting_system_copy(&w, j->s);
    if (j->rc) return NULL;
    for (size_t k = j->start; k < j->n2 * j->n3; k += j->stride) {
        size_t i = k % j->n2, m = k / j->n2;
        double v1 = NAN, l1 = NAN;
        hunting_hopf_list *h = NULL;
        if (hunting_system_set_param(w, j->ip2, grid_value(j->p2a, j->p2b, i, j->n2)) == HUNTING_OK &&
            hunting_system_set_param(w, j->ip3, grid_value(j->p3a, j->p3b, m, j->n3)) == HUNTING_OK &&
            hunting_hopf_find(w, j->ip1, j->p1min, j->p1max, j->x0, 0, &h) == HUNTING_OK &&
            hunting_hopf_count(h) > 0) {
            hunting_hopf_param(h, 0, &v1);
            hunting_hopf_lyapunov(h, 0, &l1, NULL);
        }
        hunting_hopf_list_free(h);
        j->p1_out[k] = v1;
        j->l1_out[k] = l1;
    }
    hunting_system_free(w);
    return NULL;
}

int hunting_map(const hunting_system *s, size_t ip1, size_t ip2, size_t ip3, double p1min,
                double p1max, const double *x0, double p2a, double p2b, size_t n2, double p3a,
                double p3b, size_t n3,
                size_t nthreads, double *p1_out, double *l1_out)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(p1_out);
    HX_CHECK_NULL(l1_out);
    const char *func = __func__;
    int rc;
    if (ip1 >= s->np || ip2 >= s->np || ip3 >= s->np || ip1 == ip2 || ip1 == ip3 || ip2 == ip3)
        return hx_fail(HUNTING_EINVAL, func, "parameter indices must differ and be < %zu", s->np);
    const double vals[6] = {p1min, p1max, p2a, p2b, p3a, p3b};
    for (int k = 0; k < 6; k++)
        if ((rc = hx_check_finite(func, "range", vals[k]))) return rc;
    if (!(p1min < p1max)) return hx_fail(HUNTING_ERANGE, func, "p1min = %g is not < p1max = %g", p1min, p1max);
    if (n2 == 0 || n3 == 0) return hx_fail(HUNTING_EEMPTY, func, "grid %zu x %zu is empty", n2, n3);
    if (nthreads == 0) {
        long nc = sysconf(_SC_NPROCESSORS_ONLN);
        nthreads = nc > 0 ? (size_t)nc : 1;
    }
    if (nthreads > 256) nthreads = 256;
    if (nthreads > n2 * n3) nthreads = n2 * n3;
    struct map_job *jobs = calloc(nthreads, sizeof *jobs);
    pthread_t *th = calloc(nthreads, sizeof *th);
    char *running = calloc(nthreads, 1);
    if (!jobs || !th || !running) {
        free(jobs);
        free(th);
        free(running);
        return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    }
    /* point k goes to share k mod nthreads; every point is computed the
     * same way whoever computes it, so the result does not depend on
     * nthreads */
    for (size_t t = 0; t < nthreads; t++) {
        jobs[t] = (struct map_job){s, x0, ip1, ip2, ip3, n2, n3, t, nthreads, p1min, p1max,
                                   p2a, p2b, p3a, p3b, p1_out, l1_out, 0};
        if (t > 0) running[t] = pthread_create(&th[t], NULL, map_worker, &jobs[t]) == 0;
    }
    map_worker(&jobs[0]); /* the calling thread does share 0 */
    rc = HUNTING_OK;
    for (size_t t = 1; t < nthreads; t++) {
        if (running[t]) pthread_join(th[t], NULL);
        else map_worker(&jobs[t]); /* could not start a thread: do its share here */
    }
    for (size_t t = 0; t < nthreads; t++)
        if (jobs[t].rc && !rc) rc = jobs[t].rc;
    free(jobs);
    free(th);
    free(running);
    if (rc) return hx_fail(rc, func, "a worker failed: %s", hunting_strerror(rc));
    return HUNTING_OK;
}

/* ---- the fold-of-cycles curve from a GH point ------------------------------------------ */

int hunting_fold_curve(const hunting_system *s, size_t ip1, size_t ip2, double p1min, double p1max,
                       const double *x0, const hunting_curve *hopf_curve, size_t igh, double p2_to,
                       size_t npts, const hunting_cycle_options *opt, hunting_curve **out)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(hopf_curve);
    const char *func = __func__;
    int rc;
    if (ip1 >= s->np || ip2 >= s->np || ip1 == ip2)
        return hx_fail(HUNTING_EINVAL, func, "parameter indices %zu, %zu must differ and be < %zu",
                       ip1, ip2, s->np);
    if (igh >= hopf_curve->nsp || hopf_curve->sp[igh].type != HUNTING_CURVE_GH)
        return hx_fail(HUNTING_EINVAL, func, "special point %zu of the Hopf curve is not a GH point", igh);
    if ((rc = hx_check_finite(func, "p2_to", p2_to)) || (rc = hx_check_finite(func, "p1min", p1min)) ||
        (rc = hx_check_finite(func, "p1max", p1max)))
        return rc;
    if (!(p1min < p1max)) return hx_fail(HUNTING_ERANGE, func, "p1min = %g is not < p1max = %g", p1min, p1max);
    if (npts < 2) return hx_fail(HUNTING_ERANGE, func, "npts = %zu must be >= 2", npts);
    const struct curve_sp *gh = &hopf_curve->sp[igh];
    if (p2_to == gh->p2) return hx_fail(HUNTING_ERANGE, func, "p2_to equals the GH point's p2");

    hunting_curve *c = calloc(1, sizeof *c);
    hunting_system *w = NULL;
    hunting_cycle_options *o = NULL;
    if (!c) return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    if ((rc = hunting_system_copy(&w, s)) || (rc = hunting_cycle_options_create(&o))) goto fail;
    for (int k = 0; opt && k < HUNTING_CYCLE_NOPTIONS; k++) {
        double v;
        hunting_cycle_options_get(opt, k, &v);
        hunting_cycle_options_set(o, k, v);
    }
    hunting_cycle_options_set(o, HUNTING_CYCLE_PMIN, p1min);
    hunting_cycle_options_set(o, HUNTING_CYCLE_PMAX, p1max);
    {
        struct curve_pt pt = {gh->p1, gh->p2, 0.0, NAN, 0.0, 0.0, 0.0};
        /* the frequency at the GH point: from the nearest Hopf-curve point */
        size_t k = gh->after < hopf_curve->count ? gh->after : hopf_curve->count - 1;
        pt.omega = hopf_curve->pts[k].omega;
        if ((rc = curve_push(c, &pt))) goto fail;
    }
    for (size_t k = 1; k <= npts; k++) {
        double p2 = gh->p2 + (p2_to - gh->p2) * (double)k / (double)npts;
        hunting_hopf_list *h = NULL;
        hunting_cycle_branch *b = NULL;
        if ((rc = hunting_system_set_param(w, ip2, p2))) goto fail;
        rc = hunting_hopf_find(w, ip1, p1min, p1max, x0, 0, &h);
        if (rc || hunting_hopf_count(h) == 0) {
            hunting_hopf_list_free(h);
            if (rc) goto fail;
            break; /* no Hopf point: the curve ends */
        }
        /* the Hopf point nearest the previous fold */
        size_t best = 0;
        double prev = c->pts[c->count - 1].p1;
        for (size_t j = 1; j < hunting_hopf_count(h); j++) {
            double pj, pb;
            hunting_hopf_param(h, j, &pj);
            hunting_hopf_param(h, best, &pb);
            if (fabs(pj - prev) < fabs(pb - prev)) best = j;
        }
        rc = hunting_cycles_from_hopf(w, ip1, h, best, o, &b);
        hunting_hopf_list_free(h);
        int found = 0;
        for (size_t j = 0; b && j < hunting_cycle_special_count(b); j++) {
            int type;
            double p1, T, amp;
            hunting_cycle_special(b, j, &type, &p1, &T, &amp, NULL);
            if (type != HUNTING_CYCLE_LPC) continue;
            struct curve_pt pt = {p1, p2, 0.0, 2.0 * M_PI / T, NAN, NAN, amp};
            if (curve_push(c, &pt)) {
                hunting_cycle_branch_free(b);
                rc = HUNTING_ENOMEM;
                goto fail;
            }
            found = 1;
            break;
        }
        hunting_cycle_branch_free(b);
        if (rc == HUNTING_ECALLBACK) goto partial;
        rc = HUNTING_OK;
        hunting_clear_error();
        if (!found) break; /* no fold at this p2: the supercritical side */
    }
partial:
    hunting_cycle_options_free(o);
    hunting_system_free(w);
    *out = c;
    return rc;
fail:
    hunting_cycle_options_free(o);
    hunting_system_free(w);
    hunting_curve_free(c);
    return rc;
}
