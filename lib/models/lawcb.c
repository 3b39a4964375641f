/* User laws through callbacks: the conicity and flange laws a caller supplies
 * as a function y -> d[0..nder] (hunting_conicity_create_callback,
 * hunting_flange_create_callback).  The derivatives above nder are central
 * finite differences of d[nder], fourth-order stencils, with the steps
 * documented in conicity.h:
 *   m = 1: (-g(2h) + 8 g(h) - 8 g(-h) + g(-2h)) / (12 h),        h = eps^(1/5) L
 *   m = 2: (-g(2h) + 16 g(h) - 30 g(0) + 16 g(-h) - g(-2h)) / (12 h^2),
 *                                                                 h = eps^(1/6) L
 *   m = 3: (-g(3h) + 8 g(2h) - 13 g(h) + 13 g(-h) - 8 g(-2h) + g(-3h)) / (8 h^3),
 *                                                                 h = eps^(1/7) L
 * for derivative nder + m, g(t) = d[nder](y + t), L = 1e-3 m.  Each step
 * balances the O(h^4) truncation against the rounding of g (eps g / h^m),
 * so the error is about eps^(4/(m+4)) in units of g L^-m. */
#include <float.h>
#include <math.h>
#include <stddef.h>

#include "core/options.h"
#include "core/status.h"
#include "models/models.h"

/* One callback call at y: t[0..nder] written and finite. */
static int law_call(const struct hx_law_cb *cb, const char *func, double y, double t[4])
{
    int rc = cb->fn(y, t, hx_userdata_get(cb->ud));
    if (rc != 0) {
        hx_set_callback_status(rc);
        return hx_fail(HUNTING_ECALLBACK, func, "the %s callback returned %d at y = %.17g m",
                       cb->what, rc, y);
    }
    for (int k = 0; k <= cb->nder; k++)
        if (!isfinite(t[k]))
            return hx_fail(HUNTING_ENONFINITE, func,
                           "the %s callback gave d[%d] = %g at y = %.17g m (not finite)", cb->what,
                           k, t[k], y);
    return HUNTING_OK;
}

/* g(y + k h) for k = -K..K, g = d[nder]; g0 = g(y) is known. */
static int law_samples(const struct hx_law_cb *cb, const char *func, double y, double h, int K,
                       double g0, double *g /* 2K + 1, centre at g[K] */)
{
    for (int k = -K; k <= K; k++) {
        if (k == 0) {
            g[K] = g0;
            continue;
        }
        double t[4];
        int rc = law_call(cb, func, y + k * h, t);
        if (rc != HUNTING_OK) return rc;
        g[K + k] = t[cb->nder];
    }
    return HUNTING_OK;
}

int hx_law_cb_eval(const struct hx_law_cb *cb, const char *func, double y, double d[4])
{
    double t[4] = {NAN, NAN, NAN, NAN};
    int rc = law_call(cb, func, y, t);
    if (rc != HUNTING_OK) return rc;
    for (int k = 0; k <= cb->nder; k++) d[k] = t[k];
    double g0 = t[cb->nder], g[7];
    for (int m = 1; cb->nder + m <= 3; m++) {
        double h = pow(DBL_EPSILON, 1.0 / (m + 4)) * HX_LAW_FD_LENGTH, v;
        /* differences against the centre first: exact zeros for a constant,
         * and less rounding */
        if (m == 1) {
            if ((rc = law_samples(cb, func, y, h, 2, g0, g))) return rc;
            v = (8.0 * (g[3] - g[1]) - (g[4] - g[0])) / (12.0 * h);
        } else if (m == 2) {
            if ((rc = law_samples(cb, func, y, h, 2, g0, g))) return rc;
            v = (16.0 * ((g[3] - g[2]) + (g[1] - g[2])) - ((g[4] - g[2]) + (g[0] - g[2]))) /
                (12.0 * h * h);
        } else {
            if ((rc = law_samples(cb, func, y, h, 3, g0, g))) return rc;
            v = (13.0 * (g[2] - g[4]) + 8.0 * (g[5] - g[1]) - (g[6] - g[0])) / (8.0 * h * h * h);
        }
        d[cb->nder + m] = v;
    }
    return HUNTING_OK;
}

int hx_law_cb_init(struct hx_law_cb *cb, const char *func, const char *what,
                   int (*fn)(double, double[4], void *), int nder, void *user,
                   void (*destroy)(void *))
{
    if (fn == NULL) return hx_fail(HUNTING_ENULL, func, "fn is NULL");
    if (nder < 0 || nder > 3)
        return hx_fail(HUNTING_EINVAL, func, "nder = %d must be 0, 1, 2 or 3", nder);
    cb->fn = fn;
    cb->nder = nder;
    cb->what = what;
    cb->ud = hx_userdata_new(user, destroy);
    if (cb->ud == NULL) return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    return HUNTING_OK;
}
