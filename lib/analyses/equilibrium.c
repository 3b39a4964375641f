/* Equilibria by Newton's method, and their continuation in one parameter. */
#include <stdlib.h>
#include <string.h>

#include "analyses/analysis.h"
#include "core/linalg.h"
#include "core/status.h"
#include "hunting/stability.h"

#define NEWTON_MAXIT 50
#define NEWTON_TOL 1e-12

size_t hx_newton_work(size_t n) { return n + hx_eval_work(n); }

int hx_equilibrium_newton(const hunting_system *s, double *x, const double *p, double *jac,
                          int *ipiv, double *work)
{
    size_t n = s->n;
    double *f = work, *ew = work + n;
    for (int it = 0; it <= NEWTON_MAXIT; it++) {
        int rc = hx_eval_rhs(s, x, p, f);
        if (rc) return rc;
        if ((rc = hx_eval_jac(s, x, p, jac, ew))) return rc;
        if (hx_norm_inf(n, f) == 0.0) return HUNTING_OK; /* exact equilibrium */
        if (it == NEWTON_MAXIT) break;
        /* factor a copy: jac must keep the Jacobian at the final point */
        double *m = ew; /* hx_eval_work(n) >= n*n */
        memcpy(m, jac, n * n * sizeof *m);
        if ((rc = hx_lu(n, m, ipiv))) return hx_fail(HUNTING_ESINGULAR, "hunting_equilibrium_solve",
                                                     "singular Jacobian at Newton iterate %d", it);
        if ((rc = hx_lu_solve(n, m, ipiv, 'N', f))) return rc;
        double dx = 0.0;
        for (size_t i = 0; i < n; i++) {
            x[i] -= f[i];
            if (!isfinite(x[i]))
                return hx_fail(HUNTING_ECONVERGE, "hunting_equilibrium_solve",
                               "Newton iterate diverged at iteration %d", it);
            dx = fmax(dx, fabs(f[i]));
        }
        if (dx <= NEWTON_TOL * (1.0 + hx_norm_inf(n, x))) {
            if ((rc = hx_eval_jac(s, x, p, jac, ew))) return rc;
            return HUNTING_OK;
        }
    }
    return hx_fail(HUNTING_ECONVERGE, "hunting_equilibrium_solve",
                   "Newton did not converge in %d iterations", NEWTON_MAXIT);
}

int hunting_equilibrium_solve(const hunting_system *s, double *x)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(x);
    int rc = hx_check_finite_vec(__func__, "x", x, s->n);
    if (rc) return rc;
    size_t n = s->n;
    double *work = malloc((hx_newton_work(n) + n * n) * sizeof *work);
    int *ipiv = malloc(n * sizeof *ipiv);
    if (!work || !ipiv) rc = hx_fail(HUNTING_ENOMEM, __func__, "out of memory");
    else rc = hx_equilibrium_newton(s, x, s->p, work + hx_newton_work(n), ipiv, work);
    free(work);
    free(ipiv);
    return rc;
}

/* Shared driver of hunting_equilibrium_follow and hunting_eigenvalue_sweep. */
static int follow(const char *func, const hunting_system *s, size_t ipar, size_t npts,
                  const double *pvalues, const double *x0, double *xs, double *re, double *im)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(pvalues);
    if (npts == 0) return hx_fail(HUNTING_EEMPTY, func, "npts is 0");
    if (ipar >= s->np)
        return hx_fail(HUNTING_EINVAL, func, "parameter index %zu out of range (%zu parameters)",
                       ipar, s->np);
    int rc;
    for (size_t k = 0; k < npts; k++)
        if ((rc = hx_system_check_param(s, func, ipar, pvalues[k]))) return rc;
    if (x0 && (rc = hx_check_finite_vec(func, "x0", x0, s->n))) return rc;

    size_t n = s->n;
    double *buf = calloc(hx_newton_work(n) + 2 * n * n + 4 * n + hx_eig_work(n) + s->np, sizeof *buf);
    int *ipiv = malloc(n * sizeof *ipiv);
    if (!buf || !ipiv) {
        free(buf);
        free(ipiv);
        return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    }
    double *nw = buf, *jac = nw + hx_newton_work(n), *a = jac + n * n, *x = a + n * n,
           *xprev = x + n, *xprev2 = xprev + n, *ew = xprev2 + 2 * n, *p = ew + hx_eig_work(n);
    memcpy(p, s->p, s->np * sizeof *p);
    if (x0) memcpy(x, x0, n * sizeof *x);
    rc = HUNTING_OK;
    for (size_t k = 0; k < npts && rc == HUNTING_OK; k++) {
        if (k >= 2 && pvalues[k - 1] != pvalues[k - 2]) {
            /* secant predictor */
            double t = (pvalues[k] - pvalues[k - 1]) / (pvalues[k - 1] - pvalues[k - 2]);
            for (size_t i = 0; i < n; i++) x[i] = xprev[i] + t * (xprev[i] - xprev2[i]);
        }
        p[ipar] = pvalues[k];
        rc = hx_equilibrium_newton(s, x, p, jac, ipiv, nw);
        if (rc) {
            hx_fail(rc, func, "equilibrium lost at %s = %g (point %zu): %s", s->names[ipar],
                    pvalues[k], k, hunting_last_error());
            break;
        }
        memcpy(xprev2, xprev, n * sizeof *x);
        memcpy(xprev, x, n * sizeof *x);
        if (xs) memcpy(xs + k * n, x, n * sizeof *x);
        if (re) {
            memcpy(a, jac, n * n * sizeof *a);
            rc = hx_eig(n, a, re + k * n, im + k * n, ew);
        }
    }
    free(buf);
    free(ipiv);
    return rc;
}

int hunting_equilibrium_follow(const hunting_system *s, size_t ipar, size_t npts,
                               const double *pvalues, const double *x0, double *xs)
{
    HX_CHECK_NULL(xs);
    return follow(__func__, s, ipar, npts, pvalues, x0, xs, NULL, NULL);
}

int hunting_eigenvalue_sweep(const hunting_system *s, size_t ipar, size_t npts,
                             const double *pvalues, const double *x0, double *xs, double *re,
                             double *im)
{
    HX_CHECK_NULL(re);
    HX_CHECK_NULL(im);
    return follow(__func__, s, ipar, npts, pvalues, x0, xs, re, im);
}
