/* Flange-force laws Ft(y), y in metres, force in newtons.
 *
 *  exponential      Ft = p1 e^{q1 y} - p1 e^{-q1 y} = 2 p1 sinh(q1 y)
 *                   (sinh avoids the cancellation of the two exponentials
 *                   near y = 0); Ft' = 2 p1 q1 cosh, Ft'' = 2 p1 q1^2 sinh,
 *                   Ft''' = 2 p1 q1^3 cosh.
 *  dead-band        piecewise linear, derivatives one-sided (outside) at the
 *                   band edges.
 *  smooth dead-band Ft = k0 eps [sp(a) - sp(b)], a = (y - delta)/eps,
 *                   b = (-y - delta)/eps, sp = softplus, sig = logistic:
 *                   Ft'   = k0 [sig(a) + sig(b)]
 *                   Ft''  = (k0/eps)   [sig'(a) - sig'(b)]
 *                   Ft''' = (k0/eps^2) [sig''(a) + sig''(b)]
 *                   with sig' = sig (1 - sig), sig'' = sig' (1 - 2 sig).
 *                   Since b(-y) = a(y), the law is exactly odd in floating
 *                   point.
 *
 * Overflow: hx_flange_eval4 (the unchecked fast path) may return +-inf (or NaN
 * from inf - inf products in absurd parameter ranges) when the force overflows,
 * e.g. the exponential law for |q1 y| > ~710 (y > ~0.43 m with the paper's
 * q1).  hunting_flange_eval reports such a result as HUNTING_ERANGE instead. */
#include <stdlib.h>
#include <string.h>

#include "core/status.h"
#include "models/models.h"

struct hunting_flange {
    int kind;
    double p1, q1;   /* exponential */
    double delta, k0; /* dead band, smooth dead band */
    double eps;      /* smooth dead band */
    struct hx_law_cb cb; /* callback law; user data shared by copies */
};

/* Names of the kinds; the laws hunting_flange_create_by_name knows are the
 * first HX_FLANGE_NLAWS (in this order), not the callback. */
static const char *const hx_flange_names[] = {
    [HUNTING_FLANGE_NONE] = "none",
    [HUNTING_FLANGE_EXPONENTIAL] = "exponential",
    [HUNTING_FLANGE_DEADBAND] = "deadband",
    [HUNTING_FLANGE_SMOOTH_DEADBAND] = "smooth-deadband",
    [HUNTING_FLANGE_CALLBACK] = "callback",
};
static const int hx_flange_laws[] = {HUNTING_FLANGE_EXPONENTIAL, HUNTING_FLANGE_DEADBAND,
                                     HUNTING_FLANGE_SMOOTH_DEADBAND, HUNTING_FLANGE_NONE};
#define HX_FLANGE_NLAWS (sizeof hx_flange_laws / sizeof hx_flange_laws[0])

size_t hunting_flange_law_count(void) { return HX_FLANGE_NLAWS; }

const char *hunting_flange_law_name(size_t i)
{
    return i < HX_FLANGE_NLAWS ? hx_flange_names[hx_flange_laws[i]] : NULL;
}

const char *hunting_flange_kind_name(int kind)
{
    return (kind >= 0 && kind <= HUNTING_FLANGE_CALLBACK) ? hx_flange_names[kind] : NULL;
}

static int hx_flange_new(hunting_flange **out, const hunting_flange *init, const char *func)
{
    hunting_flange *f = malloc(sizeof *f);
    if (f == NULL) return hx_fail(HUNTING_ENOMEM, func, "cannot allocate a flange law");
    *f = *init;
    *out = f;
    return HUNTING_OK;
}

static int hx_flange_check_band(const char *func, double delta, double k0)
{
    int rc = hx_check_finite(func, "delta", delta);
    if (rc == HUNTING_OK) rc = hx_check_finite(func, "k0", k0);
    if (rc != HUNTING_OK) return rc;
    if (!(delta >= 0.0))
        return hx_fail(HUNTING_ERANGE, func, "delta = %.17g must be >= 0", delta);
    if (!(k0 >= 0.0)) return hx_fail(HUNTING_ERANGE, func, "k0 = %.17g must be >= 0", k0);
    return HUNTING_OK;
}

int hunting_flange_create_exponential(hunting_flange **out, double p1, double q1)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    int rc = hx_check_finite(__func__, "p1", p1);
    if (rc == HUNTING_OK) rc = hx_check_finite(__func__, "q1", q1);
    if (rc != HUNTING_OK) return rc;
    /* Sign test instead of p1 * q1 > 0, which could underflow to 0. */
    if (!((p1 > 0.0 && q1 > 0.0) || (p1 < 0.0 && q1 < 0.0)))
        return hx_fail(HUNTING_ERANGE, __func__,
                       "p1 = %.17g, q1 = %.17g: p1 q1 must be > 0 for a restoring force", p1, q1);
    hunting_flange init = {.kind = HUNTING_FLANGE_EXPONENTIAL, .p1 = p1, .q1 = q1};
    return hx_flange_new(out, &init, __func__);
}

int hunting_flange_create_deadband(hunting_flange **out, double delta, double k0)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    int rc = hx_flange_check_band(__func__, delta, k0);
    if (rc != HUNTING_OK) return rc;
    hunting_flange init = {.kind = HUNTING_FLANGE_DEADBAND, .delta = delta, .k0 = k0};
    return hx_flange_new(out, &init, __func__);
}

int hunting_flange_create_smooth_deadband(hunting_flange **out, double delta, double k0, double eps)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    int rc = hx_flange_check_band(__func__, delta, k0);
    if (rc == HUNTING_OK) rc = hx_check_finite(__func__, "eps", eps);
    if (rc != HUNTING_OK) return rc;
    if (!(eps > 0.0)) return hx_fail(HUNTING_ERANGE, __func__, "eps = %.17g must be > 0", eps);
    hunting_flange init = {
        .kind = HUNTING_FLANGE_SMOOTH_DEADBAND, .delta = delta, .k0 = k0, .eps = eps};
    return hx_flange_new(out, &init, __func__);
}

int hunting_flange_create_none(hunting_flange **out)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    hunting_flange init = {.kind = HUNTING_FLANGE_NONE};
    return hx_flange_new(out, &init, __func__);
}

int hunting_flange_create_by_name(hunting_flange **out, const char *name)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(name);
    if (strcmp(name, "exponential") == 0)
        return hunting_flange_create_exponential(out, HUNTING_FLANGE_EXP_P1, HUNTING_FLANGE_EXP_Q1);
    if (strcmp(name, "deadband") == 0)
        return hunting_flange_create_deadband(out, HUNTING_FLANGE_DEADBAND_DELTA,
                                              HUNTING_FLANGE_DEADBAND_K0);
    if (strcmp(name, "smooth-deadband") == 0)
        return hunting_flange_create_smooth_deadband(out, HUNTING_FLANGE_DEADBAND_DELTA,
                                                     HUNTING_FLANGE_DEADBAND_K0,
                                                     HUNTING_FLANGE_SMOOTH_EPS);
    if (strcmp(name, "none") == 0) return hunting_flange_create_none(out);
    return hx_fail(HUNTING_EUNKNOWN, __func__,
                   "unknown flange law \"%s\" (expected %s, %s, %s or %s)", name,
                   hunting_flange_law_name(0), hunting_flange_law_name(1),
                   hunting_flange_law_name(2), hunting_flange_law_name(3));
}

int hunting_flange_copy(hunting_flange **out, const hunting_flange *src)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(src);
    int rc = hx_flange_new(out, src, __func__);
    if (rc == HUNTING_OK) hx_userdata_ref((*out)->cb.ud);
    return rc;
}

void hunting_flange_free(hunting_flange *f)
{
    if (f == NULL) return;
    hx_userdata_unref(f->cb.ud);
    free(f);
}

int hunting_flange_create_callback(hunting_flange **out, hunting_flange_fn fn, int nder,
                                   void *user, void (*destroy)(void *))
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(fn);
    hunting_flange init = {.kind = HUNTING_FLANGE_CALLBACK};
    int rc = hx_law_cb_init(&init.cb, __func__, "flange", fn, nder, user, destroy);
    if (rc != HUNTING_OK) return rc;
    rc = hx_flange_new(out, &init, __func__);
    if (rc != HUNTING_OK) hx_userdata_disown(init.cb.ud); /* the caller keeps user */
    return rc;
}

int hunting_flange_kind(const hunting_flange *f, int *kind)
{
    HX_CHECK_NULL(f);
    HX_CHECK_NULL(kind);
    *kind = f->kind;
    return HUNTING_OK;
}

const char *hunting_flange_name(const hunting_flange *f)
{
    return f == NULL ? NULL : hx_flange_names[f->kind];
}

/* Softplus and the logistic function with its first two derivatives at u,
 * overflow-safe: one exp of -|u| serves all four. */
static void hx_softplus4(double u, double *sp, double *sig, double *s1, double *s2)
{
    double e = exp(-fabs(u)); /* in (0, 1] */
    double ope = 1.0 + e;
    *sp = fmax(u, 0.0) + log1p(e);
    *sig = u >= 0.0 ? 1.0 / ope : e / ope;
    *s1 = e / (ope * ope);          /* sig (1 - sig), no cancellation */
    *s2 = -(*s1) * tanh(0.5 * u);   /* 1 - 2 sig(u) = -tanh(u/2) */
}

void hx_flange_eval4(const hunting_flange *f, double y, double d[4])
{
    switch (f->kind) {
    case HUNTING_FLANGE_EXPONENTIAL: {
        /* sinh and cosh from one expm1, e = expm1(|x|): for |x| < ln 2 as
         * e (e + 2) / (2 (e + 1)) and 1 + e^2 / (2 (e + 1)) (no cancellation
         * near 0), above from E = e + 1 = exp|x| as (E -+ 1/E) / 2 */
        double x = f->q1 * y, e = expm1(fabs(x)), sh, ch;
        if (e < 1.0) {
            sh = e * (e + 2.0) / (2.0 * (e + 1.0));
            ch = 1.0 + e * e / (2.0 * (e + 1.0));
        } else {
            double E = e + 1.0;
            sh = 0.5 * (E - 1.0 / E);
            ch = 0.5 * (E + 1.0 / E);
        }
        if (x < 0) sh = -sh;
        double c1 = 2.0 * f->p1 * f->q1;
        d[0] = 2.0 * f->p1 * sh;
        d[1] = c1 * ch;
        d[2] = c1 * f->q1 * sh;
        d[3] = c1 * f->q1 * f->q1 * ch;
        return;
    }
    case HUNTING_FLANGE_DEADBAND:
        if (y >= f->delta) {
            d[0] = f->k0 * (y - f->delta);
            d[1] = f->k0;
        } else if (y <= -f->delta) {
            d[0] = f->k0 * (y + f->delta);
            d[1] = f->k0;
        } else {
            d[0] = 0.0;
            d[1] = 0.0;
        }
        d[2] = 0.0;
        d[3] = 0.0;
        return;
    case HUNTING_FLANGE_SMOOTH_DEADBAND: {
        double eps = f->eps, k0 = f->k0;
        if (k0 == 0.0) { /* avoids 0 * inf for absurdly small eps */
            d[0] = d[1] = d[2] = d[3] = 0.0;
            return;
        }
        double spa, siga, s1a, s2a, spb, sigb, s1b, s2b;
        hx_softplus4((y - f->delta) / eps, &spa, &siga, &s1a, &s2a);
        hx_softplus4((-y - f->delta) / eps, &spb, &sigb, &s1b, &s2b);
        d[0] = (k0 * eps) * (spa - spb);
        d[1] = k0 * (siga + sigb);
        d[2] = k0 * ((s1a - s1b) / eps);
        d[3] = k0 * (((s2a + s2b) / eps) / eps);
        return;
    }
    case HUNTING_FLANGE_CALLBACK: /* checked path only (hunting_flange_eval) */
        d[0] = d[1] = d[2] = d[3] = NAN;
        return;
    default: /* HUNTING_FLANGE_NONE */
        d[0] = d[1] = d[2] = d[3] = 0.0;
        return;
    }
}

int hunting_flange_eval(const hunting_flange *f, double y, double d[4])
{
    HX_CHECK_NULL(f);
    HX_CHECK_NULL(d);
    int rc = hx_check_finite(__func__, "y", y);
    if (rc != HUNTING_OK) return rc;
    double t[4];
    if (f->kind == HUNTING_FLANGE_CALLBACK) {
        rc = hx_law_cb_eval(&f->cb, __func__, y, t);
        if (rc != HUNTING_OK) return rc;
    } else {
        hx_flange_eval4(f, y, t);
    }
    for (int k = 0; k < 4; k++)
        if (!isfinite(t[k]))
            return hx_fail(HUNTING_ERANGE, __func__,
                           "%s flange force overflows at y = %g m (d[%d] is not finite)",
                           hx_flange_names[f->kind], y, k);
    memcpy(d, t, sizeof t);
    return HUNTING_OK;
}
