/* The critical line (twopar.h): the curve of generalised Hopf points in
 * three parameters, as a provider of the continuation core (cont.h): the
 * unknowns are (p2, p3), the one equation is l1 = 0 at the Hopf point in p1
 * solved for each (p2, p3) on the extended system by the one Newton
 * (hopfext.c); d l1 / d(p2, p3) by central differences. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analyses/curve.h"
#include "cont/cont.h"
#include "core/status.h"
#include "hunting/hopf.h"

/* relative step of the central differences of l1 in the scaled plane */
#define CL_FD_STEP 1e-6

struct cline {
    const char *func;
    struct hx_hc h;            /* nfree = 1: p1 free */
    size_t ip2, ip3, n, N;     /* N = 3n + 2 unknowns of the Hopf point */
    double p1min, p1max;
    double sc[2];
    double *Y;                 /* the Hopf point at the last accepted (p2, p3) */
    double *Yt;                /* ... at the last evaluated one */
    double *D, *G;             /* Newton workspace */
    int *ipiv;
    double ut[2];              /* (p2, p3) of Yt and ft */
    int have_t;
    struct hx_hc_facts ft;
    hunting_curve *line;
    int store_start;
    const hunting_curve *other;     /* the other half (for the progress count) */
    const struct hx_progress *prog; /* progress/cancel, may be NULL */
};

/* The Hopf point at (p2, p3) = u from the accepted one: Yt, ft. */
static int cl_solve(struct cline *c, const double *u)
{
    if (c->have_t && c->ut[0] == u[0] && c->ut[1] == u[1]) return HUNTING_OK;
    c->have_t = 0;
    struct hx_hc *h = &c->h;
    int rc;
    if ((rc = hx_system_check_param(h->s, c->func, c->ip2, u[0])) ||
        (rc = hx_system_check_param(h->s, c->func, c->ip3, u[1])))
        return 1; /* outside the model's range: a shorter step */
    memcpy(c->Yt, c->Y, c->N * sizeof *c->Yt);
    h->e.par[c->ip2] = u[0];
    h->e.par[c->ip3] = u[1];
    rc = hx_hopf_newton(&h->e, h->ip, c->Yt, NULL, 0.0, NULL, c->D, c->G, c->ipiv, 20);
    if (!rc) rc = hx_hc_facts(h, c->func, c->Yt, &c->ft);
    if (rc == HUNTING_ECONVERGE || rc == HUNTING_ESINGULAR || rc == HUNTING_ENOTHOPF) return 1;
    if (rc) return rc;
    c->ut[0] = u[0];
    c->ut[1] = u[1];
    c->have_t = 1;
    return HUNTING_OK;
}

static int cl_residual(void *ctx, const double *u, double *F)
{
    struct cline *c = ctx;
    int rc = cl_solve(c, u);
    if (rc) return rc;
    F[0] = c->ft.l1;
    return HUNTING_OK;
}

static int cl_jacobian(void *ctx, const double *u, double *J)
{
    struct cline *c = ctx;
    for (int k = 0; k < 2; k++) {
        double up[2] = {u[0], u[1]}, um[2] = {u[0], u[1]}, fp, fm, hk = CL_FD_STEP * c->sc[k];
        up[k] += hk;
        um[k] -= hk;
        int rc = cl_residual(c, up, &fp);
        if (!rc) rc = cl_residual(c, um, &fm);
        if (rc) return rc;
        J[k] = (fp - fm) / (2.0 * hk);
    }
    return HUNTING_OK;
}

static int cl_point(void *ctx, const struct hx_cont_point *pt)
{
    struct cline *c = ctx;
    size_t n = c->n;
    int rc = cl_solve(c, pt->u);
    if (rc) return rc > 0 ? hx_fail(HUNTING_ECONVERGE, c->func, "lost the Hopf point at %s = %g, %s = %g",
                                    c->h.s->names[c->ip2], pt->u[0], c->h.s->names[c->ip3], pt->u[1])
                          : rc;
    double p1 = c->Yt[3 * n + 1];
    /* the line ends where its p1 leaves [p1min, p1max] */
    if (!(p1 >= c->p1min && p1 <= c->p1max)) return HX_CONT_STOP;
    memcpy(c->Y, c->Yt, c->N * sizeof *c->Y);
    if (pt->kind == HX_CONT_PT_START && !c->store_start) return HX_CONT_CONTINUE;
    struct hx_curve_pt cp = {p1, pt->u[0], pt->u[1], c->ft.omega, c->ft.l1, c->ft.c1, NAN};
    if ((rc = hx_curve_push(c->line, &cp))) return rc;
    return hx_progress_report(c->func, c->prog, -1.0, c->line->count + c->other->count);
}

/* The starting slices of p3, in the order tried: the system's value of p3
 * (the middle of [p3min, p3max] when outside), then `slices` equally
 * spaced values p3min + (j + 1/2) (p3max - p3min) / slices, nearest to the
 * first one first.  Returns the count (<= slices + 1). */
static size_t start_slices(double from, double p3min, double p3max, size_t slices, double *v)
{
    size_t m = 0;
    v[m++] = from;
    for (size_t j = 0; j < slices; j++) {
        double y = p3min + (p3max - p3min) * ((double)j + 0.5) / (double)slices;
        if (y != from) v[m++] = y;
    }
    /* insertion sort of v[1..] by the distance from `from` (stable) */
    for (size_t i = 2; i < m; i++) {
        double t = v[i];
        size_t j = i;
        while (j > 1 && fabs(v[j - 1] - from) > fabs(t - from)) {
            v[j] = v[j - 1];
            j--;
        }
        v[j] = t;
    }
    return m;
}

int hunting_critical_line(const hunting_system *s, size_t ip1, size_t ip2, size_t ip3, double p1min,
                          double p1max, const double *x0, const hunting_options *opt,
                          hunting_curve **out)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(s);
    const char *func = __func__;
    int rc;
    struct hx_evals ev_mark;
    hx_evals_now(&ev_mark);
    if ((rc = hx_options_check(func, opt, HUNTING_ANALYSIS_CRITICAL_LINE))) return rc;
    const int an = HUNTING_ANALYSIS_CRITICAL_LINE;
    double p2min = hx_opt_d(opt, an, HUNTING_CRITICAL_LINE_OPT_P2_MIN),
           p2max = hx_opt_d(opt, an, HUNTING_CRITICAL_LINE_OPT_P2_MAX),
           p3min = hx_opt_d(opt, an, HUNTING_CRITICAL_LINE_OPT_P3_MIN),
           p3max = hx_opt_d(opt, an, HUNTING_CRITICAL_LINE_OPT_P3_MAX);
    size_t max_points = (size_t)hx_opt_i(opt, an, HUNTING_CRITICAL_LINE_OPT_MAX_POINTS),
           nslices = (size_t)hx_opt_i(opt, an, HUNTING_CRITICAL_LINE_OPT_SLICES);
    struct hx_progress prog = hx_options_progress(opt, an);
    if (ip1 >= s->np || ip2 >= s->np || ip3 >= s->np || ip1 == ip2 || ip1 == ip3 || ip2 == ip3)
        return hx_fail(HUNTING_EINVAL, func, "parameter indices must differ and be < %zu", s->np);
    if ((rc = hx_check_finite(func, "p1min", p1min)) || (rc = hx_check_finite(func, "p1max", p1max)))
        return rc;
    if (!(p1min < p1max && p2min < p2max && p3min < p3max))
        return hx_fail(HUNTING_ERANGE, func, "every range needs min < max (p1 [%g, %g], options "
                       "p2 [%g, %g], p3 [%g, %g])", p1min, p1max, p2min, p2max, p3min, p3max);
    double p3_from = s->p[ip3];
    if (!(p3_from >= p3min && p3_from <= p3max)) p3_from = 0.5 * (p3min + p3max);
    if ((rc = hx_system_check_param(s, func, ip3, p3min)) ||
        (rc = hx_system_check_param(s, func, ip3, p3max)) ||
        (rc = hx_system_check_param(s, func, ip1, p1min)) || (rc = hx_system_check_param(s, func, ip1, p1max)))
        return rc;
    if (x0 && (rc = hx_check_finite_vec(func, "x0", x0, s->n))) return rc;

    size_t n = s->n, NH = 3 * n + 3;
    long long nsteps = 0;
    struct cline c;
    memset(&c, 0, sizeof c);
    hunting_curve *hc0 = NULL, *first = NULL, *line = NULL;
    double *par = malloc(s->np * sizeof *par), *ghY = malloc(NH * sizeof *ghY), *buf = NULL;
    double *slice = malloc((nslices + 1) * sizeof *slice);
    if (!par || !ghY || !slice) {
        rc = hx_fail(HUNTING_ENOMEM, func, "out of memory");
        goto done;
    }
    memcpy(par, s->p, s->np * sizeof *par);
    /* the starting generalised Hopf point on the Hopf curve in (p1, p2) at
     * p3 = p3_from, from either end of [p2min, p2max]; none there: the next
     * slice */
    int have_gh = 0;
    struct hx_hc_cfg hcfg = {0.1 * (p1max - p1min), p2max - p2min, 0, 0, 0, 0, NULL};
    size_t nsl = start_slices(p3_from, p3min, p3max, nslices, slice);
    rc = HUNTING_ENOTHOPF;
    for (size_t j = 0; j < nsl && !have_gh && (rc == HUNTING_OK || rc == HUNTING_ENOTHOPF); j++) {
        p3_from = slice[j];
        par[ip3] = p3_from;
        hunting_curve_free(hc0);
        hc0 = NULL;
        rc = hx_hopf_curve_p(func, s, par, ip1, ip2, p1min, p1max, x0, p2min, p2max, &hcfg, &hc0,
                             ghY, &have_gh);
        if (rc == HUNTING_ENOTHOPF) {
            hunting_curve_free(hc0);
            hc0 = NULL;
            rc = hx_hopf_curve_p(func, s, par, ip1, ip2, p1min, p1max, x0, p2max, p2min, &hcfg,
                                 &hc0, ghY, &have_gh);
        }
    }
    if (!(line = hx_curve_new(func)) || !(first = hx_curve_new(func))) {
        rc = HUNTING_ENOMEM;
        goto done;
    }
    if (!have_gh) {
        /* no generalised Hopf point on the Hopf curve: no critical line here
         * (HUNTING_OK), unless the Hopf curve itself failed */
        if (rc == HUNTING_ENOTHOPF) {
            rc = HUNTING_OK;
        } else if (rc) {
            char msg[512];
            snprintf(msg, sizeof msg, "%s", hunting_last_error());
            rc = hx_fail(rc, func, "the Hopf curve in (%s, %s) at %s = %g failed before a "
                         "generalised Hopf point: %s", s->names[ip1], s->names[ip2], s->names[ip3],
                         p3_from, msg);
        }
        goto done;
    }
    rc = HUNTING_OK;

    if ((rc = hx_hc_alloc(&c.h, s, 1, &ip1, par))) goto done;
    c.h.no_tests = 1; /* the line needs l1 only */
    c.func = func;
    c.prog = &prog;
    c.ip2 = ip2;
    c.ip3 = ip3;
    c.n = n;
    c.N = c.h.N;
    c.p1min = p1min;
    c.p1max = p1max;
    c.sc[0] = p2max - p2min;
    c.sc[1] = p3max - p3min;
    size_t N = c.N;
    buf = calloc(3 * N + N * N + N, sizeof *buf);
    c.ipiv = malloc(N * sizeof *c.ipiv);
    if (!buf || !c.ipiv) {
        rc = hx_fail(HUNTING_ENOMEM, func, "out of memory");
        goto done;
    }
    c.Y = buf;
    c.Yt = c.Y + N;
    double *Ystart = c.Yt + N;
    c.D = Ystart + N;
    c.G = c.D + N * N;
    /* the GH point (x, q, omega, p1) with p2 as a parameter */
    memcpy(c.Y, ghY, N * sizeof *c.Y);
    for (size_t k = 0; k < n; k++) c.h.q[k] = ghY[n + k] + I * ghY[2 * n + k];
    hx_hopf_ext_set_q(&c.h.e, c.Y, c.h.q);
    c.h.e.par[ip1] = ghY[3 * n + 1];
    c.h.e.par[ip2] = ghY[3 * n + 2];
    memcpy(Ystart, c.Y, N * sizeof *Ystart);
    double P0[2] = {ghY[3 * n + 2], p3_from};

    struct hx_cont_provider pr;
    memset(&pr, 0, sizeof pr);
    pr.N = 2;
    pr.ctx = &c;
    pr.residual = cl_residual;
    pr.jacobian = cl_jacobian;
    pr.point = cl_point;
    pr.weights = c.sc;
    struct hx_cont_opts o;
    hx_cont_opts_init(&o, 2);
    o.ds0 = 0.01;
    o.dsmin = 1e-8;
    o.dsmax = 0.02;
    o.easy_iters = 1000; /* grow after every accepted step */
    o.max_points = max_points;
    o.newton.maxit = 15;
    o.newton.tol_step = 1e-12;
    o.dir_index = 1; /* along p3; the start is corrected with p3 = p3_from */
    o.correct_start = 1;
    o.nbounds = 2;
    o.bounds[0] = (struct hx_cont_bound){0, p2min, p2max};
    o.bounds[1] = (struct hx_cont_bound){1, p3min, p3max};
    /* both directions from the start; the first is stored reversed in front */
    for (int dirn = -1; dirn <= 1 && rc == HUNTING_OK; dirn += 2) {
        memcpy(c.Y, Ystart, N * sizeof *c.Y);
        c.have_t = 0;
        c.line = dirn < 0 ? first : line;
        c.other = dirn < 0 ? line : first;
        c.store_start = dirn < 0;
        o.dir = dirn;
        struct hx_cont_stats cst;
        memset(&cst, 0, sizeof cst);
        rc = hx_cont_run(func, &pr, &o, P0, NULL, &cst);
        nsteps += (long long)cst.steps;
    }
    /* put the reversed first half in front: the start point is its last */
    hx_curve_reverse(first);
    first->start = first->count ? first->count - 1 : 0;
    for (size_t k = 0; k < line->count; k++) {
        int prc = hx_curve_push(first, &line->pts[k]);
        if (prc) {
            rc = prc;
            break;
        }
    }
    hunting_curve_free(line);
    line = first;
    first = NULL;
    if (rc) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s", hunting_last_error());
        rc = hx_fail(rc, func, "the line stopped after %zu points: %s", line->count, msg);
    }
done:
    free(par);
    free(ghY);
    free(slice);
    free(buf);
    free(c.ipiv);
    hx_hc_free(&c.h);
    hunting_curve_free(hc0);
    hunting_curve_free(first);
    if (rc && (!line || line->count == 0)) {
        hunting_curve_free(line);
        line = NULL;
    }
    if (line) {
        line->nsteps = nsteps;
        hx_evals_since(&ev_mark, &line->ev);
    }
    *out = line;
    return rc;
}
