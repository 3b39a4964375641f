/* Periodic orbits from a Hopf point by multiple shooting and
 * pseudo-arclength continuation (cycles.h). */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "analyses/analysis.h"
#include "analyses/ode.h"
#include "core/linalg.h"
#include "core/status.h"
#include "hunting/cycles.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- options -------------------------------------------------------------------- */

struct hunting_cycle_options {
    double v[HUNTING_CYCLE_NOPTIONS];
};

static const double opt_default[HUNTING_CYCLE_NOPTIONS] = {
    -INFINITY, INFINITY, INFINITY, 0, 1, 1, 0.05, 1e-7, 2.0, 500, 8, 1e-10};

int hunting_cycle_options_create(hunting_cycle_options **out)
{
    HX_CHECK_NULL(out);
    *out = malloc(sizeof **out);
    if (!*out) return hx_fail(HUNTING_ENOMEM, __func__, "out of memory");
    memcpy((*out)->v, opt_default, sizeof opt_default);
    return HUNTING_OK;
}

void hunting_cycle_options_free(hunting_cycle_options *o) { free(o); }

static int opt_check(const char *func, int option, double v)
{
    static const char *names[HUNTING_CYCLE_NOPTIONS] = {
        "PMIN", "PMAX", "MAX_AMPLITUDE", "AMPLITUDE_COMPONENT", "AMPLITUDE_SCALE", "PARAM_SCALE",
        "DS", "DS_MIN", "DS_MAX", "MAX_POINTS", "SEGMENTS", "RTOL"};
    if (option < 0 || option >= HUNTING_CYCLE_NOPTIONS)
        return hx_fail(HUNTING_EINVAL, func, "unknown cycle option %d", option);
    const char *nm = names[option];
    if (isnan(v) || (option > HUNTING_CYCLE_MAX_AMPLITUDE && isinf(v)))
        return hx_fail(HUNTING_ENONFINITE, func, "%s = %g is not finite", nm, v);
    switch (option) {
    case HUNTING_CYCLE_MAX_AMPLITUDE:
    case HUNTING_CYCLE_AMPLITUDE_SCALE:
    case HUNTING_CYCLE_PARAM_SCALE:
    case HUNTING_CYCLE_DS:
    case HUNTING_CYCLE_DS_MIN:
    case HUNTING_CYCLE_DS_MAX:
        if (!(v > 0)) return hx_fail(HUNTING_ERANGE, func, "%s = %g must be > 0", nm, v);
        break;
    case HUNTING_CYCLE_AMPLITUDE_COMPONENT:
        if (!(v >= 0 && v == floor(v)))
            return hx_fail(HUNTING_ERANGE, func, "%s = %g must be a state index", nm, v);
        break;
    case HUNTING_CYCLE_MAX_POINTS:
        if (!(v >= 2 && v <= 1e7 && v == floor(v)))
            return hx_fail(HUNTING_ERANGE, func, "%s = %g must be a whole number >= 2", nm, v);
        break;
    case HUNTING_CYCLE_SEGMENTS:
        if (!(v >= 1 && v <= 64 && v == floor(v)))
            return hx_fail(HUNTING_ERANGE, func, "%s = %g must be a whole number in 1..64", nm, v);
        break;
    case HUNTING_CYCLE_RTOL:
        if (!(v >= 1e-13 && v <= 1e-4))
            return hx_fail(HUNTING_ERANGE, func, "%s = %g must be in [1e-13, 1e-4]", nm, v);
        break;
    default: break;
    }
    return HUNTING_OK;
}

int hunting_cycle_options_set(hunting_cycle_options *o, int option, double value)
{
    HX_CHECK_NULL(o);
    int rc = opt_check(__func__, option, value);
    if (rc) return rc;
    o->v[option] = value;
    return HUNTING_OK;
}

int hunting_cycle_options_get(const hunting_cycle_options *o, int option, double *value)
{
    HX_CHECK_NULL(o);
    HX_CHECK_NULL(value);
    if (option < 0 || option >= HUNTING_CYCLE_NOPTIONS)
        return hx_fail(HUNTING_EINVAL, __func__, "unknown cycle option %d", option);
    *value = o->v[option];
    return HUNTING_OK;
}

/* ---- the branch ---------------------------------------------------------------- */

struct cycle_pt {
    double p, T, tau_p, psi_pd, psi_ns; /* the test functions of cycles.h */
    int stable;
    double *x0, *xmin, *xmax, *mre, *mim; /* n each, one allocation */
};

struct special_pt {
    int type;
    double p, T, amp;
    size_t after;
};

struct hunting_cycle_branch {
    size_t n, comp, count, cap, nspec, capspec;
    struct cycle_pt *pts;
    struct special_pt *spec;
    int stop;
    double p_hopf;
    double *xeq;
};

void hunting_cycle_branch_free(hunting_cycle_branch *b)
{
    if (!b) return;
    for (size_t i = 0; i < b->count; i++) free(b->pts[i].x0);
    free(b->pts);
    free(b->spec);
    free(b->xeq);
    free(b);
}

static struct cycle_pt *branch_new_point(hunting_cycle_branch *b)
{
    if (b->count == b->cap) {
        size_t cap = b->cap ? 2 * b->cap : 32;
        struct cycle_pt *np = realloc(b->pts, cap * sizeof *np);
        if (!np) return NULL;
        b->pts = np;
        b->cap = cap;
    }
    struct cycle_pt *pt = &b->pts[b->count];
    memset(pt, 0, sizeof *pt);
    pt->x0 = calloc(5 * b->n, sizeof *pt->x0);
    if (!pt->x0) return NULL;
    pt->xmin = pt->x0 + b->n;
    pt->xmax = pt->xmin + b->n;
    pt->mre = pt->xmax + b->n;
    pt->mim = pt->mre + b->n;
    b->count++;
    return pt;
}

static int branch_add_special(hunting_cycle_branch *b, const struct special_pt *sp)
{
    if (b->nspec == b->capspec) {
        size_t cap = b->capspec ? 2 * b->capspec : 4;
        struct special_pt *ns = realloc(b->spec, cap * sizeof *ns);
        if (!ns) return HUNTING_ENOMEM;
        b->spec = ns;
        b->capspec = cap;
    }
    b->spec[b->nspec++] = *sp;
    return HUNTING_OK;
}

/* ---- shooting ------------------------------------------------------------------ */

struct shoot {
    const hunting_system *s;
    size_t n, M, N, ipar, comp;
    double *par;            /* parameter vector used by the flow */
    double rtol;
    double *sigma, psc;     /* arclength weights */
    double T_hopf;
    /* workspace */
    double *aug;            /* n + n*n + n: x, Phi, psi */
    double *jac, *fp, *fm, *ew;
    double *D;              /* N x N Newton matrix */
    double *Dsave;          /* its rows at the last converged point */
    double *atolv;          /* n + n*n + n absolute tolerances */
    double *Xtry;           /* N: chord iterate */
    int have_jac;
    double *G;              /* N */
    int *ipiv;
    double *mono, *tmpm;    /* n x n */
    double *xref, *fref;    /* phase condition */
    double *row;            /* the last row (arclength or amplitude), N */
    double rhs_last;
    /* extent observer */
    double *emin, *emax;
};

/* y = (x, Phi, psi): x' = f, Phi' = A Phi, psi' = A psi + f_p */
static int aug_rhs(void *ctx, const double *y, double *dy)
{
    struct shoot *sh = ctx;
    size_t n = sh->n;
    const double *x = y, *Phi = y + n, *psi = y + n + n * n;
    double *dx = dy, *dPhi = dy + n, *dpsi = dy + n + n * n;
    int rc;
    if ((rc = hx_eval_rhs(sh->s, x, sh->par, dx))) return rc;
    if ((rc = hx_eval_jac(sh->s, x, sh->par, sh->jac, sh->ew))) return rc;
    double p0 = sh->par[sh->ipar], h = cbrt(DBL_EPSILON) * (1.0 + fabs(p0));
    sh->par[sh->ipar] = p0 + h;
    rc = hx_eval_rhs(sh->s, x, sh->par, sh->fp);
    sh->par[sh->ipar] = p0 - h;
    if (!rc) rc = hx_eval_rhs(sh->s, x, sh->par, sh->fm);
    sh->par[sh->ipar] = p0;
    if (rc) return rc;
    for (size_t j = 0; j < n; j++) hx_matvec(n, sh->jac, Phi + n * j, dPhi + n * j);
    hx_matvec(n, sh->jac, psi, dpsi);
    for (size_t i = 0; i < n; i++) dpsi[i] += (sh->fp[i] - sh->fm[i]) / (2.0 * h);
    return HUNTING_OK;
}

static int plain_rhs(void *ctx, const double *y, double *dy)
{
    struct shoot *sh = ctx;
    return hx_eval_rhs(sh->s, y, sh->par, dy);
}

/* Track min / max of every component, with the cubic Hermite interpolant's
 * interior extrema. */
static int extent_observer(void *ctx, double t0, const double *y0, const double *f0, double t1,
                           const double *y1, const double *f1)
{
    struct shoot *sh = ctx;
    double h = t1 - t0;
    for (size_t i = 0; i < sh->n; i++) {
        double a = y0[i], b = y1[i], ha = h * f0[i], hb = h * f1[i];
        double vals[4] = {a, b, a, a};
        int nv = 2;
        double c2 = 6 * (a - b) + 3 * ha + 3 * hb, c1 = -6 * (a - b) - 4 * ha - 2 * hb, c0 = ha;
        double roots[2];
        int nr = 0;
        if (fabs(c2) > 1e-300) {
            double disc = c1 * c1 - 4 * c2 * c0;
            if (disc >= 0) {
                double sq = sqrt(disc), q = -0.5 * (c1 + (c1 >= 0 ? sq : -sq));
                roots[nr++] = q / c2;
                if (q != 0) roots[nr++] = c0 / q;
            }
        } else if (fabs(c1) > 1e-300) {
            roots[nr++] = -c0 / c1;
        }
        for (int r = 0; r < nr; r++) {
            double s = roots[r];
            if (!(s > 0 && s < 1)) continue;
            double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s),
                   h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
            vals[nv++] = h00 * a + h10 * ha + h01 * b + h11 * hb;
        }
        for (int k = 0; k < nv; k++) {
            sh->emin[i] = fmin(sh->emin[i], vals[k]);
            sh->emax[i] = fmax(sh->emax[i], vals[k]);
        }
    }
    return HUNTING_OK;
}

/* Absolute tolerances scaled like each component: x_i by sigma_i, the
 * variational entries Phi_ij = dx_i/dx_j by sigma_i / sigma_j, psi_i =
 * dx_i/dp by sigma_i / param_scale. */
static struct hx_ode_opts ode_opts(const struct shoot *sh)
{
    struct hx_ode_opts o = {sh->rtol, sh->rtol * sh->sigma[sh->comp], 2000000, 0, sh->atolv};
    return o;
}

/* Extents over one period from x0. */
static int cycle_extent(struct shoot *sh, const double *x0, double T, double *xmin, double *xmax)
{
    size_t n = sh->n;
    double *y = sh->aug;
    memcpy(y, x0, n * sizeof *y);
    sh->emin = xmin;
    sh->emax = xmax;
    for (size_t i = 0; i < n; i++) xmin[i] = xmax[i] = x0[i];
    struct hx_ode_opts o = ode_opts(sh);
    return hx_dp5(plain_rhs, extent_observer, sh, n, y, 0.0, T, &o, NULL, NULL);
}

/* Residual (and, when D is non-NULL, the first nM + 1 rows of the Newton
 * matrix) of the shooting equations at X; G receives nM + 1 values.  The
 * monodromy matrix goes to sh->mono when D is given. */
static int shoot_eval(struct shoot *sh, const double *X, double *G, double *D)
{
    size_t n = sh->n, M = sh->M, N = sh->N;
    double T = X[n * M], p = X[n * M + 1];
    sh->par[sh->ipar] = p;
    int rc = hx_system_check_param(sh->s, "hunting_cycles", sh->ipar, p);
    if (rc) return rc;
    if (!(T > 0)) return hx_fail(HUNTING_ECONVERGE, "hunting_cycles", "period %g is not positive", T);
    struct hx_ode_opts o = ode_opts(sh);
    size_t dim = D ? n + n * n + n : n;
    if (D) {
        memset(D, 0, N * N * sizeof *D);
        memset(sh->mono, 0, n * n * sizeof *sh->mono);
        for (size_t i = 0; i < n; i++) sh->mono[i + n * i] = 1.0;
    }
    for (size_t j = 0; j < M; j++) {
        double *y = sh->aug;
        memcpy(y, X + n * j, n * sizeof *y);
        if (D) {
            memset(y + n, 0, (n * n + n) * sizeof *y);
            for (size_t i = 0; i < n; i++) y[n + i + n * i] = 1.0;
        }
        rc = hx_dp5(D ? aug_rhs : plain_rhs, NULL, sh, dim, y, 0.0, T / (double)M, &o, NULL, NULL);
        if (rc) return rc;
        size_t jn = (j + 1) % M;
        for (size_t i = 0; i < n; i++) G[n * j + i] = y[i] - X[n * jn + i];
        if (D) {
            const double *Phi = y + n, *psi = y + n + n * n;
            double *f = sh->fp;
            if ((rc = hx_eval_rhs(sh->s, y, sh->par, f))) return rc;
#define DD(r, c) D[(r) + N * (c)]
            for (size_t c = 0; c < n; c++)
                for (size_t r = 0; r < n; r++) DD(n * j + r, n * j + c) += Phi[r + n * c];
            for (size_t r = 0; r < n; r++) {
                DD(n * j + r, n * jn + r) -= 1.0;
                DD(n * j + r, n * M) = f[r] / (double)M;
                DD(n * j + r, n * M + 1) = psi[r];
            }
            /* mono = Phi_j mono */
            for (size_t c = 0; c < n; c++)
                for (size_t r = 0; r < n; r++) {
                    double acc = 0;
                    for (size_t k = 0; k < n; k++) acc += Phi[r + n * k] * sh->mono[k + n * c];
                    sh->tmpm[r + n * c] = acc;
                }
            memcpy(sh->mono, sh->tmpm, n * n * sizeof *sh->mono);
        }
    }
    /* phase condition (x_0 - xref) . fref = 0 */
    double ph = 0;
    for (size_t i = 0; i < n; i++) ph += (X[i] - sh->xref[i]) * sh->fref[i];
    G[n * M] = ph;
    if (D)
        for (size_t i = 0; i < n; i++) DD(n * M, i) = sh->fref[i];
#undef DD
    return HUNTING_OK;
}

/* Apply the factored Newton matrix to the residual at X (last row from
 * sh->row); returns the scaled size of the step taken. */
static int newton_update(struct shoot *sh, double *X, double *step)
{
    size_t N = sh->N, n = sh->n, M = sh->M;
    double last = -sh->rhs_last;
    for (size_t k = 0; k < N; k++) last += sh->row[k] * X[k];
    sh->G[N - 1] = last;
    int rc = hx_lu_solve(N, sh->D, sh->ipiv, 'N', sh->G);
    if (rc) return rc;
    double st = 0;
    for (size_t k = 0; k < N; k++) {
        X[k] -= sh->G[k];
        if (!isfinite(X[k])) return hx_fail(HUNTING_ECONVERGE, "hunting_cycles", "Newton diverged");
        double sc = k < n * M ? sh->sigma[k % n] : (k == n * M ? sh->T_hopf : sh->psc);
        st = fmax(st, fabs(sh->G[k]) / sc);
    }
    *step = st;
    return HUNTING_OK;
}

/* Factor sh->D after putting sh->row in its last row. */
static int factor_with_row(struct shoot *sh)
{
    size_t N = sh->N;
    for (size_t k = 0; k < N; k++) sh->D[N - 1 + N * k] = sh->row[k];
    if (hx_lu(N, sh->D, sh->ipiv))
        return hx_fail(HUNTING_ECONVERGE, "hunting_cycles", "singular shooting matrix");
    return HUNTING_OK;
}

/* The converged point's Jacobian, monodromy matrix and a saved copy of the
 * matrix rows (for the tangent and the next chord iterations). */
static int finish_point(struct shoot *sh, const double *X)
{
    int rc = shoot_eval(sh, X, sh->G, sh->D);
    if (rc) return rc;
    memcpy(sh->Dsave, sh->D, sh->N * sh->N * sizeof *sh->D);
    sh->have_jac = 1;
    return HUNTING_OK;
}

/* Solve the shooting system plus the last row sh->row . X = sh->rhs_last from
 * the guess in X.  First chord iterations with the matrix of the previous
 * point (only the flow, no variational equations, per iteration); if they
 * do not converge quickly, Newton's method.  On success sh->D holds the
 * (unfactored) rows of the Jacobian at X, sh->mono its monodromy matrix. */
static int shoot_newton(struct shoot *sh, double *X, int *iters)
{
    size_t N = sh->N;
    int rc;
    double step, prev = INFINITY;
    if (sh->have_jac) {
        memcpy(sh->Xtry, X, N * sizeof *X);
        memcpy(sh->D, sh->Dsave, N * N * sizeof *sh->D);
        int ok = factor_with_row(sh) == HUNTING_OK;
        for (int it = 0; ok && it < 12; it++) {
            rc = shoot_eval(sh, sh->Xtry, sh->G, NULL);
            if (rc == HUNTING_ECALLBACK) return rc;
            if (rc || newton_update(sh, sh->Xtry, &step)) break;
            /* linear convergence: the remaining error is about
             * step * rho / (1 - rho), rho the observed contraction */
            double rho = (it > 0 && prev > 0) ? step / prev : 0.5;
            if (rho < 1.0 && step * fmax(rho, 0.1) / (1.0 - rho) <= 1e-11) {
                memcpy(X, sh->Xtry, N * sizeof *X);
                if (iters) *iters = it <= 8 ? 1 : 4; /* up to 9 cheap flow evaluations: easy */
                return finish_point(sh, X);
            }
            if (it > 0 && step > 0.5 * prev) break; /* too slow: use Newton */
            prev = step;
        }
        hunting_clear_error();
    }
    for (int it = 0; it < 10; it++) {
        if ((rc = shoot_eval(sh, X, sh->G, sh->D))) return rc;
        if ((rc = factor_with_row(sh))) return rc;
        if ((rc = newton_update(sh, X, &step))) return rc;
        if (step <= 1e-9) {
            if (iters) *iters = it + 2; /* Newton was needed */
            return finish_point(sh, X);
        }
    }
    return hx_fail(HUNTING_ECONVERGE, "hunting_cycles", "Newton did not converge in 10 iterations");
}

/* Tangent at the solution of the last shoot_newton: rows 0..N-2 from sh->D
 * (unfactored: shoot_eval refilled it) and last row `dir`; normalised in the
 * arclength metric.  tau receives N values. */
static int shoot_tangent(struct shoot *sh, const double *dir, double *tau)
{
    size_t N = sh->N, n = sh->n, M = sh->M;
    for (size_t k = 0; k < N; k++) sh->D[N - 1 + N * k] = dir[k];
    int rc;
    if ((rc = hx_lu(N, sh->D, sh->ipiv)))
        return hx_fail(HUNTING_ECONVERGE, "hunting_cycles", "singular tangent system");
    memset(tau, 0, N * sizeof *tau);
    tau[N - 1] = 1.0;
    if ((rc = hx_lu_solve(N, sh->D, sh->ipiv, 'N', tau))) return rc;
    double nn = 0;
    for (size_t k = 0; k < n * M; k++) {
        double s = sh->sigma[k % n];
        nn += tau[k] * tau[k] / (s * s * (double)M);
    }
    nn += tau[N - 1] * tau[N - 1] / (sh->psc * sh->psc);
    nn = sqrt(nn);
    for (size_t k = 0; k < N; k++) tau[k] /= nn;
    return HUNTING_OK;
}

/* Weighted metric row W tau (for the arclength equation). */
static void metric_row(const struct shoot *sh, const double *tau, double *row)
{
    size_t N = sh->N, n = sh->n, M = sh->M;
    for (size_t k = 0; k < n * M; k++) {
        double s = sh->sigma[k % n];
        row[k] = tau[k] / (s * s * (double)M);
    }
    row[n * M] = 0.0;
    row[N - 1] = tau[N - 1] / (sh->psc * sh->psc);
}

/* ---- multipliers and test functions --------------------------------------------- */

struct floquet {
    double re[64], im[64]; /* sorted by decreasing modulus; n <= 64 checked at start */
    size_t trivial;
    int stable;
    double psi_pd, psi_ns;
};

static int floquet_of(struct shoot *sh, struct floquet *fl)
{
    size_t n = sh->n;
    double *a = sh->tmpm;
    memcpy(a, sh->mono, n * n * sizeof *a);
    double *work = malloc(hx_eig_work(n) * sizeof *work);
    if (!work) return hx_fail(HUNTING_ENOMEM, "hunting_cycles", "out of memory");
    int rc = hx_eig(n, a, fl->re, fl->im, work);
    free(work);
    if (rc) return rc;
    /* sort by decreasing modulus (insertion sort, n is small) */
    for (size_t i = 1; i < n; i++) {
        double r = fl->re[i], m = fl->im[i], mod = hypot(r, m);
        size_t j = i;
        while (j > 0 && hypot(fl->re[j - 1], fl->im[j - 1]) < mod) {
            fl->re[j] = fl->re[j - 1];
            fl->im[j] = fl->im[j - 1];
            j--;
        }
        fl->re[j] = r;
        fl->im[j] = m;
    }
    size_t t = 0;
    double best = INFINITY;
    for (size_t i = 0; i < n; i++) {
        double d = hypot(fl->re[i] - 1.0, fl->im[i]);
        if (d < best) best = d, t = i;
    }
    fl->trivial = t;
    fl->stable = 1;
    double complex pd = 1, ns = 1;
    for (size_t i = 0; i < n; i++) {
        if (i == t) continue;
        double complex mi = fl->re[i] + I * fl->im[i];
        if (cabs(mi) >= 1.0) fl->stable = 0;
        pd *= 1.0 + mi;
        for (size_t j = i + 1; j < n; j++) {
            if (j == t) continue;
            ns *= mi * (fl->re[j] + I * fl->im[j]) - 1.0;
        }
    }
    fl->psi_pd = creal(pd);
    fl->psi_ns = creal(ns);
    return HUNTING_OK;
}

/* ---- the driver ------------------------------------------------------------------- */

struct runner {
    struct shoot sh;
    hunting_cycle_branch *b;
    double *X, *Xn, *tau, *taun, *taup, *row, *dir, *Xs, *taus;
};

static double amplitude_of(const hunting_cycle_branch *b, const double *xmin, const double *xmax)
{
    size_t k = b->comp;
    return fmax(xmax[k] - b->xeq[k], b->xeq[k] - xmin[k]);
}

/* Store the converged point X with tangent tau and Floquet data fl. */
static int store_point(struct runner *r, const double *X, const double *tau,
                       const struct floquet *fl)
{
    struct shoot *sh = &r->sh;
    size_t n = sh->n, M = sh->M;
    struct cycle_pt *pt = branch_new_point(r->b);
    if (!pt) return hx_fail(HUNTING_ENOMEM, "hunting_cycles", "out of memory");
    pt->p = X[n * M + 1];
    pt->T = X[n * M];
    pt->tau_p = tau[n * M + 1];
    pt->psi_pd = fl->psi_pd;
    pt->psi_ns = fl->psi_ns;
    pt->stable = fl->stable;
    memcpy(pt->x0, X, n * sizeof *X);
    memcpy(pt->mre, fl->re, n * sizeof *pt->mre);
    memcpy(pt->mim, fl->im, n * sizeof *pt->mim);
    sh->par[sh->ipar] = pt->p;
    return cycle_extent(sh, X, pt->T, pt->xmin, pt->xmax);
}

/* Corrected point at arclength d from (X, tau): Xs, its tangent taus and
 * Floquet data; the three test functions in g[0..2] (dp/ds, PD, NS). */
static int point_at(struct runner *r, const double *X, const double *tau, double d, double g[3],
                    struct floquet *fl)
{
    struct shoot *sh = &r->sh;
    size_t N = sh->N, n = sh->n, M = sh->M;
    metric_row(sh, tau, r->row);
    sh->row = r->row;
    sh->rhs_last = d;
    for (size_t k = 0; k < N; k++) {
        r->Xs[k] = X[k] + d * tau[k];
        sh->rhs_last += r->row[k] * X[k];
    }
    memcpy(sh->xref, X, n * sizeof *X);
    sh->par[sh->ipar] = X[n * M + 1];
    int rc = hx_eval_rhs(sh->s, sh->xref, sh->par, sh->fref);
    if (!rc) rc = shoot_newton(sh, r->Xs, NULL);
    if (!rc) rc = floquet_of(sh, fl);
    if (!rc) rc = shoot_tangent(sh, r->row, r->taus);
    if (rc) return rc;
    g[0] = r->taus[N - 1];
    g[1] = fl->psi_pd;
    g[2] = fl->psi_ns;
    return HUNTING_OK;
}

/* Locate a zero of test function `which` between arclength 0 (value g0) and
 * ds (value g1) by the Illinois method; record the special point. */
static int locate_special(struct runner *r, const double *X, const double *tau, double ds,
                          int which, double g0, double g1, size_t after)
{
    struct shoot *sh = &r->sh;
    size_t n = sh->n, M = sh->M;
    double a = 0, b = ds, ga = g0, gb = g1, c = 0, g[3];
    struct floquet fl;
    int side = 0, rc = HUNTING_OK;
    for (int it = 0; it < 40; it++) {
        c = (a * gb - b * ga) / (gb - ga);
        if (!(c > a && c < b)) c = 0.5 * (a + b);
        if ((rc = point_at(r, X, tau, c, g, &fl))) return rc;
        double gc = g[which];
        if (which == 0 && fabs(gc) <= 1e-9) break;
        if (which > 0) {
            /* the crossing multiplier: the one nearest the unit circle */
            double dist = INFINITY;
            for (size_t i = 0; i < n; i++)
                if (i != fl.trivial) dist = fmin(dist, fabs(hypot(fl.re[i], fl.im[i]) - 1.0));
            if (dist <= 1e-8) break;
        }
        if ((gc < 0) == (gb < 0)) {
            b = c;
            gb = gc;
            if (side == -1) ga *= 0.5;
            side = -1;
        } else {
            a = c;
            ga = gc;
            if (side == 1) gb *= 0.5;
            side = 1;
        }
        if (b - a <= 1e-13 * ds) break;
    }
    if (which == 2) {
        /* a Neimark-Sacker point needs a complex pair on the unit circle */
        int cplx = 0;
        for (size_t i = 0; i < n; i++)
            if (i != fl.trivial && fabs(fl.im[i]) > 1e-8 && fabs(hypot(fl.re[i], fl.im[i]) - 1) < 1e-4)
                cplx = 1;
        if (!cplx) return HUNTING_OK; /* a neutral-saddle-like crossing: not NS */
    }
    double *xmin = malloc(2 * n * sizeof *xmin);
    if (!xmin) return hx_fail(HUNTING_ENOMEM, "hunting_cycles", "out of memory");
    struct special_pt sp = {which == 0 ? HUNTING_CYCLE_LPC : which == 1 ? HUNTING_CYCLE_PD : HUNTING_CYCLE_NS,
                            r->Xs[n * M + 1], r->Xs[n * M], 0, after};
    sh->par[sh->ipar] = sp.p;
    rc = cycle_extent(sh, r->Xs, sp.T, xmin, xmin + n);
    if (!rc) {
        sp.amp = amplitude_of(r->b, xmin, xmin + n);
        if (branch_add_special(r->b, &sp)) rc = hx_fail(HUNTING_ENOMEM, "hunting_cycles", "out of memory");
    }
    free(xmin);
    return rc;
}

/* Everything the start needs about the Hopf point. */
struct hopf_data {
    double p, omega, c1_real, dmu;
    size_t unstable;
    const double *x;
    double complex *q;   /* n */
    double *lre, *lim;   /* eigenvalues at the Hopf point, n each */
};

static int run(const hunting_system *s, size_t ipar, const struct hopf_data *hd,
               const double *opt, hunting_cycle_branch **out)
{
    const char *func = "hunting_cycles";
    size_t n = s->n, M = (size_t)opt[HUNTING_CYCLE_SEGMENTS], N = n * M + 2;
    size_t comp = (size_t)opt[HUNTING_CYCLE_AMPLITUDE_COMPONENT];
    if (comp >= n)
        return hx_fail(HUNTING_ERANGE, func, "AMPLITUDE_COMPONENT %zu >= dimension %zu", comp, n);
    if (n > 64) return hx_fail(HUNTING_EDIM, func, "cycles need n <= 64 (n = %zu)", n);
    if (!(hd->p >= opt[HUNTING_CYCLE_PMIN] && hd->p <= opt[HUNTING_CYCLE_PMAX]))
        return hx_fail(HUNTING_ERANGE, func, "the Hopf point %s = %g is outside [PMIN, PMAX] = [%g, %g]",
                       s->names[ipar], hd->p, opt[HUNTING_CYCLE_PMIN], opt[HUNTING_CYCLE_PMAX]);
    if (opt[HUNTING_CYCLE_DS_MIN] > opt[HUNTING_CYCLE_DS] || opt[HUNTING_CYCLE_DS] > opt[HUNTING_CYCLE_DS_MAX])
        return hx_fail(HUNTING_ERANGE, func, "need DS_MIN <= DS <= DS_MAX");

    struct runner r;
    memset(&r, 0, sizeof r);
    struct shoot *sh = &r.sh;
    hunting_cycle_branch *b = calloc(1, sizeof *b);
    size_t nd = s->np + (n + n * n + n) + 3 * n * n + 4 * n + hx_eval_work(n) + hx_eig_work(n) +
                2 * N * N + 11 * N + 3 * n + (n + n * n + n);
    double *buf = calloc(nd, sizeof *buf);
    int *ipiv = malloc(N * sizeof *ipiv);
    if (!b || !buf || !ipiv) {
        free(b);
        free(buf);
        free(ipiv);
        return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    }
    int rc = HUNTING_OK;
    b->n = n;
    b->comp = comp;
    b->p_hopf = hd->p;
    b->stop = HUNTING_CYCLE_STOP_FAILED;
    b->xeq = malloc(n * sizeof *b->xeq);
    if (!b->xeq) {
        rc = hx_fail(HUNTING_ENOMEM, func, "out of memory");
        goto out_fail;
    }
    memcpy(b->xeq, hd->x, n * sizeof *b->xeq);
    r.b = b;
    sh->s = s;
    sh->n = n;
    sh->M = M;
    sh->N = N;
    sh->ipar = ipar;
    sh->comp = comp;
    sh->rtol = opt[HUNTING_CYCLE_RTOL];
    sh->psc = opt[HUNTING_CYCLE_PARAM_SCALE];
    sh->T_hopf = 2.0 * M_PI / hd->omega;
    double *w = buf;
    sh->par = w, w += s->np;
    sh->aug = w, w += n + n * n + n;
    sh->jac = w, w += n * n;
    sh->mono = w, w += n * n;
    sh->tmpm = w, w += n * n;
    sh->fp = w, w += n;
    sh->fm = w, w += n;
    sh->xref = w, w += n;
    sh->fref = w, w += n;
    sh->ew = w, w += hx_eval_work(n) + hx_eig_work(n);
    sh->D = w, w += N * N;
    sh->Dsave = w, w += N * N;
    sh->atolv = w, w += n + n * n + n;
    sh->Xtry = w, w += N;
    sh->G = w, w += N;
    r.X = w, w += N;
    r.Xn = w, w += N;
    r.tau = w, w += N;
    r.taun = w, w += N;
    r.taup = w, w += N;
    r.row = w, w += N;
    r.dir = w, w += N;
    r.Xs = w, w += N;
    r.taus = w, w += N;
    sh->sigma = w, w += n;
    sh->ipiv = ipiv;
    memcpy(sh->par, s->p, s->np * sizeof *sh->par);
    sh->par[ipar] = hd->p;

    /* weights from the Hopf eigenvector */
    double qk = cabs(hd->q[comp]), ascale = opt[HUNTING_CYCLE_AMPLITUDE_SCALE];
    if (!(qk > 0)) {
        rc = hx_fail(HUNTING_EINVAL, func, "AMPLITUDE_COMPONENT %zu does not move in the Hopf mode", comp);
        goto out_fail;
    }
    for (size_t i = 0; i < n; i++) sh->sigma[i] = ascale * fmax(cabs(hd->q[i]) / qk, 1e-3);
    for (size_t i = 0; i < n; i++) {
        sh->atolv[i] = sh->rtol * sh->sigma[i];
        for (size_t j = 0; j < n; j++) sh->atolv[n + i + n * j] = sh->rtol * sh->sigma[i] / sh->sigma[j];
        sh->atolv[n + n * n + i] = sh->rtol * sh->sigma[i] / sh->psc;
    }

    /* point 0: the Hopf point itself */
    {
        struct cycle_pt *pt = branch_new_point(b);
        if (!pt) {
            rc = hx_fail(HUNTING_ENOMEM, func, "out of memory");
            goto out_fail;
        }
        pt->p = hd->p;
        pt->T = sh->T_hopf;
        pt->stable = hd->unstable == 0;
        memcpy(pt->x0, hd->x, n * sizeof *pt->x0);
        memcpy(pt->xmin, hd->x, n * sizeof *pt->x0);
        memcpy(pt->xmax, hd->x, n * sizeof *pt->x0);
        for (size_t i = 0; i < n; i++) {
            double complex mu = cexp((hd->lre[i] + I * hd->lim[i]) * sh->T_hopf);
            pt->mre[i] = creal(mu);
            pt->mim[i] = cimag(mu);
        }
    }

    /* the first cycle: normal-form predictor, amplitude fixed, p and T free */
    double ds = opt[HUNTING_CYCLE_DS];
    int started = 0;
    for (int attempt = 0; attempt < 6 && !started; attempt++) {
        double eps = ds * ascale * pow(0.25, attempt); /* amplitude of component comp */
        double z = eps / (2.0 * qk);
        double dp = -hd->c1_real * z * z / hd->dmu;
        if (!isfinite(dp) || fabs(dp) > sh->psc * ds) dp = 0.0;
        for (size_t j = 0; j < M; j++) {
            double th = 2.0 * M_PI * (double)j / (double)M;
            for (size_t i = 0; i < n; i++)
                r.X[n * j + i] = hd->x[i] + 2.0 * z * creal(hd->q[i] * cexp(I * th));
        }
        r.X[n * M] = sh->T_hopf;
        r.X[n * M + 1] = hd->p + dp;
        memcpy(sh->xref, r.X, n * sizeof *r.X);
        sh->par[ipar] = hd->p + dp;
        if ((rc = hx_eval_rhs(s, sh->xref, sh->par, sh->fref))) goto out_fail;
        /* amplitude row: d . (x_0 - x_eq) = 2 z d . Re q, d_i = Re q_i / sigma_i^2 */
        memset(r.dir, 0, N * sizeof *r.dir);
        double dq = 0, dx = 0;
        for (size_t i = 0; i < n; i++) {
            r.dir[i] = creal(hd->q[i]) / (sh->sigma[i] * sh->sigma[i]);
            dq += r.dir[i] * creal(hd->q[i]);
            dx += r.dir[i] * hd->x[i];
        }
        sh->row = r.dir;
        sh->rhs_last = dx + 2.0 * z * dq;
        rc = shoot_newton(sh, r.X, NULL);
        if (rc == HUNTING_ECALLBACK) goto out_partial;
        if (rc) continue;
        if ((rc = shoot_tangent(sh, r.dir, r.tau))) continue;
        started = 1;
    }
    if (!started) {
        hx_fail(HUNTING_ECONVERGE, func, "no cycle found near the Hopf point %s = %g: %s",
                s->names[ipar], hd->p, hunting_last_error());
        rc = HUNTING_ECONVERGE;
        goto out_partial;
    }
    {
        struct floquet fl1;
        if ((rc = floquet_of(sh, &fl1)) || (rc = store_point(&r, r.X, r.tau, &fl1))) goto out_partial;
    }

    size_t max_points = (size_t)opt[HUNTING_CYCLE_MAX_POINTS];
    double ds_min = opt[HUNTING_CYCLE_DS_MIN], ds_max = opt[HUNTING_CYCLE_DS_MAX], ds_prev = 0.0;
    int have_prev = 0;
    for (;;) {
        const struct cycle_pt *last = &b->pts[b->count - 1];
        double amp = amplitude_of(b, last->xmin, last->xmax);
        if (amp >= opt[HUNTING_CYCLE_MAX_AMPLITUDE]) { b->stop = HUNTING_CYCLE_STOP_AMPLITUDE; break; }
        if (last->p < opt[HUNTING_CYCLE_PMIN] || last->p > opt[HUNTING_CYCLE_PMAX]) {
            b->stop = HUNTING_CYCLE_STOP_PARAM;
            break;
        }
        if (last->T > 100.0 * sh->T_hopf) { b->stop = HUNTING_CYCLE_STOP_PERIOD; break; }
        if (b->count >= max_points) { b->stop = HUNTING_CYCLE_STOP_POINTS; break; }

        /* one pseudo-arclength step, retried smaller on failure */
        struct floquet fl_new;
        double g_old[3], g_new[3];
        int iters = 0;
        for (;;) {
            metric_row(sh, r.tau, r.row);
            sh->row = r.row;
            sh->rhs_last = ds;
            /* second-order predictor: the tangent plus the curvature
             * estimated from the change of the tangent over the last step */
            double curv = have_prev ? 0.5 * ds * ds / ds_prev : 0.0;
            for (size_t k = 0; k < N; k++) {
                r.Xn[k] = r.X[k] + ds * r.tau[k] + curv * (r.tau[k] - r.taup[k]);
                sh->rhs_last += r.row[k] * r.X[k];
            }
            memcpy(sh->xref, r.X, n * sizeof *r.X);
            sh->par[ipar] = r.X[n * M + 1];
            if ((rc = hx_eval_rhs(s, sh->xref, sh->par, sh->fref))) goto out_partial;
            rc = shoot_newton(sh, r.Xn, &iters);
            if (rc == HUNTING_ECALLBACK) goto out_partial;
            if (rc == HUNTING_OK) rc = shoot_tangent(sh, r.row, r.taun);
            if (rc == HUNTING_OK) break;
            ds *= 0.5;
            if (ds < ds_min) {
                hx_fail(HUNTING_ECONVERGE, func, "continuation step failed at %s = %.10g with ds = %g: %s",
                        s->names[ipar], r.X[n * M + 1], ds, hunting_last_error());
                rc = HUNTING_ECONVERGE;
                goto out_partial;
            }
        }
        if ((rc = floquet_of(sh, &fl_new))) goto out_partial; /* mono belongs to Xn */
        g_new[0] = r.taun[N - 1];
        g_new[1] = fl_new.psi_pd;
        g_new[2] = fl_new.psi_ns;
        /* the previous point's values */
        {
            const struct cycle_pt *pv = &b->pts[b->count - 1];
            g_old[0] = r.tau[N - 1];
            g_old[1] = pv->psi_pd;
            g_old[2] = pv->psi_ns;
        }
        /* store the new point first: locating special points reuses the workspace */
        if ((rc = store_point(&r, r.Xn, r.taun, &fl_new))) goto out_partial;
        size_t after = b->count - 1;
        for (int which = 0; which < 3; which++) {
            if ((g_old[which] < 0) != (g_new[which] < 0) && g_old[which] != 0 && g_new[which] != 0) {
                rc = locate_special(&r, r.X, r.tau, ds, which, g_old[which], g_new[which], after);
                if (rc == HUNTING_ECALLBACK) goto out_partial;
                rc = HUNTING_OK; /* a special point that cannot be located is not fatal */
            }
        }
        memcpy(r.X, r.Xn, N * sizeof *r.X);
        memcpy(r.taup, r.tau, N * sizeof *r.tau);
        memcpy(r.tau, r.taun, N * sizeof *r.tau);
        ds_prev = ds;
        have_prev = 1;
        if (iters <= 3) ds = fmin(ds * 1.3, ds_max);
    }
    rc = HUNTING_OK;
out_partial:
    free(buf);
    free(ipiv);
    *out = b;
    return rc;
out_fail:
    free(buf);
    free(ipiv);
    hunting_cycle_branch_free(b);
    return rc;
}

/* ---- public entry points ------------------------------------------------------- */

static int eigen_at(const hunting_system *s, const double *x, const double *par, double *re,
                    double *im)
{
    size_t n = s->n;
    double *a = malloc((n * n + hx_eval_work(n) + hx_eig_work(n)) * sizeof *a);
    if (!a) return hx_fail(HUNTING_ENOMEM, "hunting_cycles", "out of memory");
    int rc = hx_eval_jac(s, x, par, a, a + n * n);
    if (!rc) rc = hx_eig(n, a, re, im, a + n * n);
    free(a);
    return rc;
}

int hunting_cycles_from_hopf(const hunting_system *s, size_t ipar, const hunting_hopf_list *h,
                             size_t ihopf, const hunting_cycle_options *opt,
                             hunting_cycle_branch **out)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(h);
    const char *func = __func__;
    if (ipar >= s->np)
        return hx_fail(HUNTING_EINVAL, func, "parameter index %zu out of range (%zu parameters)", ipar, s->np);
    if (ihopf >= hunting_hopf_count(h))
        return hx_fail(HUNTING_EINVAL, func, "Hopf index %zu out of range (%zu points)", ihopf,
                       hunting_hopf_count(h));
    size_t n = s->n;
    if (hx_hopf_list_dim(h) != n)
        return hx_fail(HUNTING_EDIM, func, "the Hopf list is of a %zu-dimensional system, this one has %zu",
                       hx_hopf_list_dim(h), n);
    struct hopf_data hd;
    double *x = malloc(5 * n * sizeof *x);
    double complex *q = malloc(n * sizeof *q);
    double *par = malloc((s->np ? s->np : 1) * sizeof *par);
    int rc = HUNTING_OK;
    if (!x || !q || !par) {
        rc = hx_fail(HUNTING_ENOMEM, func, "out of memory");
        goto done;
    }
    double *qr = x + n, *qi = qr + n;
    hd.x = x;
    hd.q = q;
    hd.lre = qi + n;
    hd.lim = hd.lre + n;
    int type;
    if ((rc = hunting_hopf_param(h, ihopf, &hd.p)) || (rc = hunting_hopf_omega(h, ihopf, &hd.omega)) ||
        (rc = hunting_hopf_lyapunov(h, ihopf, NULL, &hd.c1_real)) ||
        (rc = hunting_hopf_transversality(h, ihopf, &hd.dmu)) ||
        (rc = hunting_hopf_unstable_count(h, ihopf, &hd.unstable)) ||
        (rc = hunting_hopf_type(h, ihopf, &type)) || (rc = hunting_hopf_state(h, ihopf, x)) ||
        (rc = hunting_hopf_eigenvectors(h, ihopf, qr, qi, NULL, NULL)))
        goto done;
    if (!(hd.dmu != 0.0)) {
        rc = hx_fail(HUNTING_ENOTHOPF, func, "zero transversality at %s = %g: no cycle branch starts",
                     s->names[ipar], hd.p);
        goto done;
    }
    for (size_t i = 0; i < n; i++) q[i] = qr[i] + I * qi[i];
    memcpy(par, s->p, s->np * sizeof *par);
    par[ipar] = hd.p;
    if ((rc = eigen_at(s, x, par, hd.lre, hd.lim))) goto done;
    {
        int k = hx_critical_pair(n, hd.lre, hd.lim);
        if (k < 0 || fabs(hd.lre[k]) > 1e-6 * hypot(hd.lre[k], hd.lim[k])) {
            rc = hx_fail(HUNTING_ENOTHOPF, func, "%s = %g is not a Hopf point of this system",
                         s->names[ipar], hd.p);
            goto done;
        }
    }
    rc = run(s, ipar, &hd, opt ? opt->v : opt_default, out);
done:
    free(x);
    free(q);
    free(par);
    return rc;
}

int hunting_cycles_from_point(const hunting_system *s, size_t ipar, double p_hopf,
                              const double *x_eq, const hunting_cycle_options *opt,
                              hunting_cycle_branch **out)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(x_eq);
    const char *func = __func__;
    if (ipar >= s->np)
        return hx_fail(HUNTING_EINVAL, func, "parameter index %zu out of range (%zu parameters)", ipar, s->np);
    int rc;
    if ((rc = hx_check_finite(func, "p_hopf", p_hopf)) ||
        (rc = hx_check_finite_vec(func, "x_eq", x_eq, s->n)) ||
        (rc = hx_system_check_param(s, func, ipar, p_hopf)))
        return rc;
    size_t n = s->n;
    double *buf = malloc((2 * n + (s->np ? s->np : 1)) * sizeof *buf);
    if (!buf) return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    double *re = buf, *im = re + n, *par = im + n;
    memcpy(par, s->p, s->np * sizeof *par);
    par[ipar] = p_hopf;
    rc = eigen_at(s, x_eq, par, re, im);
    int k = rc ? -1 : hx_critical_pair(n, re, im);
    if (!rc && (k < 0 || fabs(re[k]) > 1e-6 * hypot(re[k], im[k])))
        rc = hx_fail(HUNTING_ENOTHOPF, func,
                     "%s = %g is not a Hopf point: no eigenvalue pair on the imaginary axis",
                     s->names[ipar], p_hopf);
    free(buf);
    if (rc) return rc;
    /* refine and characterise the point with the Hopf search on a tiny bracket */
    double d = 1e-6 * (1.0 + fabs(p_hopf));
    hunting_hopf_list *h = NULL;
    rc = hunting_hopf_find(s, ipar, p_hopf - d, p_hopf + d, x_eq, 2, &h);
    if (!rc && hunting_hopf_count(h) != 1)
        rc = hx_fail(HUNTING_ENOTHOPF, func, "no single Hopf crossing within %g of %s = %g", d,
                     s->names[ipar], p_hopf);
    if (!rc) rc = hunting_cycles_from_hopf(s, ipar, h, 0, opt, out);
    hunting_hopf_list_free(h);
    return rc;
}

/* ---- accessors ------------------------------------------------------------------- */

static int get_pt(const char *func, const hunting_cycle_branch *b, size_t i,
                  const struct cycle_pt **pt)
{
    if (!b) return hx_fail(HUNTING_ENULL, func, "b is NULL");
    if (i >= b->count)
        return hx_fail(HUNTING_EINVAL, func, "index %zu out of range (%zu points)", i, b->count);
    *pt = &b->pts[i];
    return HUNTING_OK;
}

size_t hunting_cycle_count(const hunting_cycle_branch *b) { return b ? b->count : 0; }

int hunting_cycle_stop_reason(const hunting_cycle_branch *b, int *reason)
{
    HX_CHECK_NULL(b);
    HX_CHECK_NULL(reason);
    *reason = b->stop;
    return HUNTING_OK;
}

int hunting_cycle_point(const hunting_cycle_branch *b, size_t i, double *p, double *period,
                        int *stable)
{
    const struct cycle_pt *pt = NULL;
    int rc = get_pt(__func__, b, i, &pt);
    if (rc) return rc;
    if (p) *p = pt->p;
    if (period) *period = pt->T;
    if (stable) *stable = pt->stable;
    return HUNTING_OK;
}

int hunting_cycle_extent(const hunting_cycle_branch *b, size_t i, size_t k, double *min,
                         double *max)
{
    const struct cycle_pt *pt = NULL;
    int rc = get_pt(__func__, b, i, &pt);
    if (rc) return rc;
    if (k >= b->n) return hx_fail(HUNTING_EINVAL, __func__, "component %zu out of range", k);
    if (min) *min = pt->xmin[k];
    if (max) *max = pt->xmax[k];
    return HUNTING_OK;
}

int hunting_cycle_state(const hunting_cycle_branch *b, size_t i, double *x)
{
    HX_CHECK_NULL(x);
    const struct cycle_pt *pt = NULL;
    int rc = get_pt(__func__, b, i, &pt);
    if (rc) return rc;
    memcpy(x, pt->x0, b->n * sizeof *x);
    return HUNTING_OK;
}

int hunting_cycle_multipliers(const hunting_cycle_branch *b, size_t i, double *re, double *im)
{
    HX_CHECK_NULL(re);
    HX_CHECK_NULL(im);
    const struct cycle_pt *pt = NULL;
    int rc = get_pt(__func__, b, i, &pt);
    if (rc) return rc;
    memcpy(re, pt->mre, b->n * sizeof *re);
    memcpy(im, pt->mim, b->n * sizeof *im);
    return HUNTING_OK;
}

size_t hunting_cycle_special_count(const hunting_cycle_branch *b) { return b ? b->nspec : 0; }

int hunting_cycle_special(const hunting_cycle_branch *b, size_t j, int *type, double *p,
                          double *period, double *amplitude, size_t *after)
{
    HX_CHECK_NULL(b);
    if (j >= b->nspec)
        return hx_fail(HUNTING_EINVAL, __func__, "index %zu out of range (%zu special points)", j, b->nspec);
    const struct special_pt *sp = &b->spec[j];
    if (type) *type = sp->type;
    if (p) *p = sp->p;
    if (period) *period = sp->T;
    if (amplitude) *amplitude = sp->amp;
    if (after) *after = sp->after;
    return HUNTING_OK;
}

const char *hunting_cycle_special_name(int type)
{
    switch (type) {
    case HUNTING_CYCLE_LPC: return "LPC";
    case HUNTING_CYCLE_PD: return "PD";
    case HUNTING_CYCLE_NS: return "NS";
    default: return NULL;
    }
}

/* Lowest parameter below the Hopf point over the branch's cycles (stable
 * ones only when stable_only), including located special points; a special
 * point counts for stable_only when a stable cycle is next to it. */
static void lowest_cycle(const hunting_cycle_branch *b, int stable_only, int *found, double *p,
                         double *amp, int *at_fold, int *stable)
{
    double best = b->p_hopf, a = 0;
    int fold = 0, st = 0;
    for (size_t i = 1; i < b->count; i++) {
        const struct cycle_pt *pt = &b->pts[i];
        if (stable_only && !pt->stable) continue;
        if (pt->p < best) {
            best = pt->p;
            a = amplitude_of(b, pt->xmin, pt->xmax);
            fold = 0;
            st = pt->stable;
        }
    }
    for (size_t j = 0; j < b->nspec; j++) {
        const struct special_pt *sp = &b->spec[j];
        size_t k = sp->after;
        int next_stable = (k < b->count && b->pts[k].stable) || (k >= 2 && b->pts[k - 1].stable);
        if (stable_only && !next_stable) continue;
        if (sp->p <= best) {
            best = sp->p;
            a = sp->amp;
            fold = sp->type == HUNTING_CYCLE_LPC;
            st = next_stable;
        }
    }
    *found = best < b->p_hopf - 1e-12 * (1.0 + fabs(b->p_hopf));
    if (p) *p = *found ? best : NAN;
    if (amp) *amp = *found ? a : NAN;
    if (at_fold) *at_fold = *found ? fold : 0;
    if (stable) *stable = *found ? st : 0;
}

int hunting_cycle_nonlinear_critical(const hunting_cycle_branch *b, int *found, double *p,
                                     double *amplitude, int *at_fold)
{
    HX_CHECK_NULL(b);
    HX_CHECK_NULL(found);
    lowest_cycle(b, 1, found, p, amplitude, at_fold, NULL);
    return HUNTING_OK;
}

int hunting_cycle_lowest(const hunting_cycle_branch *b, int *found, double *p, double *amplitude,
                         int *stable)
{
    HX_CHECK_NULL(b);
    HX_CHECK_NULL(found);
    lowest_cycle(b, 0, found, p, amplitude, NULL, stable);
    return HUNTING_OK;
}
