/* The cycle of a computed branch at a given parameter value:
 * hunting_cycle_at_param (include/hunting/cyclestate.h).  The guess is the
 * blend of two neighbouring branch cycles (each integrated over its period
 * by the library's Dormand-Prince stepper, ode.h), corrected by the one
 * Newton (cont.h) on the collocation equations (colloc.h) with the
 * parameter held fixed; stability from the collocation Floquet multipliers. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analyses/ode.h"
#include "cont/cont.h"
#include "core/options.h"
#include "core/status.h"
#include "cycles/colloc.h"
#include "hunting/cyclestate.h"

#define FUNC "hunting_cycle_at_param"

struct at_ctx {
    struct hx_colloc *c;
    const hunting_system *s;
    double *par;   /* the full parameter vector, ipar set to the point's value */
    double *bvec;  /* N: the border row e_p */
    double p;      /* the parameter value held */
};

static int ode_rhs(void *ctx, const double *y, double *dy)
{
    const struct at_ctx *a = ctx;
    return hx_eval_rhs(a->s, y, a->par, dy);
}

/* The orbit of the cycle through x0 with period T at parameter value pv,
 * sampled at the collocation nodes of c (scaled time s = t / T) into u
 * (N values; its T and p entries left alone). */
static int orbit_on_mesh(struct at_ctx *a, size_t ipar, double pv, const double *x0, double T,
                         double *u)
{
    struct hx_colloc *c = a->c;
    size_t n = c->n, j, k;
    double y[HX_COLLOC_MAX_N], t = 0.0;
    struct hx_ode_opts o = {1e-11, 1e-14, 1000000, 0, NULL};

    a->par[ipar] = pv;
    memcpy(y, x0, n * sizeof *y);
    memcpy(u, y, n * sizeof *y);
    for (j = 0; j < c->ntst; j++)
        for (k = 1; k <= c->m; k++) {
            double tn = T * (c->mesh[j] + (c->mesh[j + 1] - c->mesh[j]) * (double)k / (double)c->m);
            int rc = hx_dp5(ode_rhs, NULL, a, n, y, t, tn, &o, NULL, NULL);
            if (rc) return rc;
            t = tn;
            memcpy(u + hx_colloc_idx(c, j, k), y, n * sizeof *y);
        }
    return HUNTING_OK;
}

/* G(u) = [collocation residual; p - p_held]: N equations, N unknowns */
static int at_residual(void *ctx, const double *u, double *G)
{
    struct at_ctx *a = ctx;
    size_t N = a->c->N;
    int rc = hx_colloc_residual(a->c, u, G);
    if (rc) return rc == HUNTING_ECONVERGE ? 1 : rc;
    G[N - 1] = u[N - 1] - a->p;
    return HUNTING_OK;
}

static int at_factor(void *ctx, const double *u)
{
    struct at_ctx *a = ctx;
    int rc = hx_colloc_factor(a->c, u, a->bvec);
    return rc == HUNTING_ECONVERGE ? 1 : rc;
}

static int at_solve(void *ctx, double *r)
{
    struct at_ctx *a = ctx;
    return hx_colloc_solve(a->c, r);
}

int hunting_cycle_at_param(const hunting_system *s, size_t ipar, const hunting_cycle_branch *b,
                           size_t i, double p, const hunting_options *opt, double *x0,
                           double *period, int *stable, double *xmin, double *xmax,
                           double *mu_max)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(b);
    int rc;
    if ((rc = hx_check_finite(FUNC, "p", p))) return rc;
    if (ipar >= s->np) return hx_fail(HUNTING_EINVAL, FUNC, "parameter index %zu >= %zu", ipar, s->np);
    if (i + 1 >= hunting_cycle_count(b))
        return hx_fail(HUNTING_EINVAL, FUNC, "points %zu and %zu: the branch has %zu points", i, i + 1,
                       hunting_cycle_count(b));
    size_t n = s->n;
    if (n > HX_COLLOC_MAX_N) return hx_fail(HUNTING_EDIM, FUNC, "cycles need n <= %d (n = %zu)", HX_COLLOC_MAX_N, n);
    double pa, pb, Ta, Tb, ntst = 60, ncol = 5, rtol = 1e-10;
    if ((rc = hx_options_check(FUNC, opt, HUNTING_ANALYSIS_CYCLES))) return rc;
    ntst = (double)hx_opt_i(opt, HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_NTST);
    ncol = (double)hx_opt_i(opt, HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_NCOL);
    rtol = hx_opt_d(opt, HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_RTOL);
    if ((rc = hunting_cycle_point(b, i, &pa, &Ta, NULL)) || (rc = hunting_cycle_point(b, i + 1, &pb, &Tb, NULL)))
        return rc;
    if (!(p >= fmin(pa, pb) && p <= fmax(pa, pb)))
        return hx_fail(HUNTING_ERANGE, FUNC, "%s = %.12g is not between points %zu (%.12g) and %zu (%.12g)",
                       s->names[ipar], p, i, pa, i + 1, pb);
    double theta = pa == pb ? 0.0 : (p - pa) / (pb - pa);

    struct hx_colloc c;
    memset(&c, 0, sizeof c);
    double *par = malloc((s->np ? s->np : 1) * sizeof *par);
    if (!par) return hx_fail(HUNTING_ENOMEM, FUNC, "out of memory");
    memcpy(par, s->p, s->np * sizeof *par);
    par[ipar] = p;
    if ((rc = hx_colloc_init(&c, s, ipar, (size_t)ntst, (size_t)ncol, par))) {
        free(par);
        return rc;
    }
    size_t N = c.N;
    double *buf = calloc(4 * N + 4 * n + n * n, sizeof *buf);
    if (!buf) {
        rc = hx_fail(HUNTING_ENOMEM, FUNC, "out of memory");
        goto out;
    }
    double *u = buf, *ub = u + N, *bvec = ub + N, *scale = bvec + N, *xa = scale + N;
    double *xb = xa + n, *lo = xb + n, *hi = lo + n, *Z = hi + n;
    struct at_ctx a = {&c, s, par, bvec, p};

    /* 1. the guess: the two branch cycles blended */
    if ((rc = hunting_cycle_state(b, i, xa)) || (rc = hunting_cycle_state(b, i + 1, xb)) ||
        (rc = orbit_on_mesh(&a, ipar, pa, xa, Ta, u)) || (rc = orbit_on_mesh(&a, ipar, pb, xb, Tb, ub))) {
        if (rc > 0) rc = hx_fail(HUNTING_ECONVERGE, FUNC, "integrating a branch cycle failed");
        goto out;
    }
    par[ipar] = p;
    for (size_t k = 0; k < N - 2; k++) u[k] = (1.0 - theta) * u[k] + theta * ub[k];
    u[N - 2] = (1.0 - theta) * Ta + theta * Tb;
    u[N - 1] = p;
    bvec[N - 1] = 1.0;

    /* 2. Newton with p held, then once more on an adapted mesh; the step is
     * weighted by the orbit's extent in each component */
    struct hx_nlsys sys = {N, &a, at_residual, NULL, at_factor, at_solve, scale};
    struct hx_newton_opts no;
    hx_newton_opts_init(&no);
    no.tol_step = rtol;
    no.maxit = 30;
    for (int pass = 0; pass < 2; pass++) {
        hx_colloc_extent(&c, u, lo, hi);
        double cs[HX_COLLOC_MAX_N];
        for (size_t r = 0; r < n; r++) cs[r] = fmax(hi[r] - lo[r], 1e-9 * (1.0 + fabs(hi[r])));
        if (pass == 1) {
            if ((rc = hx_colloc_adapt(&c, u, NULL, NULL, cs))) goto out;
            c.have_lin = 0;
        }
        for (size_t k = 0; k < N - 2; k++) scale[k] = cs[k % n];
        scale[N - 2] = fabs(u[N - 2]);
        scale[N - 1] = fmax(fabs(p), 1.0);
        hx_colloc_set_reference(&c, u);
        rc = hx_newton(FUNC, &sys, u, &no, NULL, NULL, NULL);
        if (rc) {
            if (rc == HUNTING_ECONVERGE || rc == HUNTING_ESINGULAR)
                rc = hx_fail(rc, FUNC, "no cycle of the branch at %s = %.12g between points %zu and %zu "
                             "(%s)", s->names[ipar], p, i, i + 1, hunting_last_error());
            goto out;
        }
    }

    /* 3. stability from the Floquet multipliers */
    struct hx_floquet fl;
    for (size_t r = 0; r < n; r++) Z[r + n * r] = 1.0;
    if ((rc = hx_colloc_linearise(&c, u)) || (rc = hx_colloc_floquet(&c, Z, &fl))) goto out;
    double mmax = 0.0;
    for (size_t r = 0; r < n; r++)
        if (r != fl.trivial) mmax = fmax(mmax, exp(fmin(fl.logmod[r], 700.0)));
    hx_colloc_extent(&c, u, lo, hi);
    for (size_t k = 0; k < N; k++)
        if (!isfinite(u[k])) {
            rc = hx_fail(HUNTING_ENONFINITE, FUNC, "the corrected cycle is not finite");
            goto out;
        }
    if (x0) memcpy(x0, u, n * sizeof *x0);
    if (period) *period = u[N - 2];
    if (stable) *stable = fl.unstable == 0 && fl.triv_err <= 1e-3;
    if (xmin) memcpy(xmin, lo, n * sizeof *xmin);
    if (xmax) memcpy(xmax, hi, n * sizeof *xmax);
    if (mu_max) *mu_max = mmax;
    rc = HUNTING_OK;
out:
    free(buf);
    free(par);
    hx_colloc_free(&c);
    return rc;
}
