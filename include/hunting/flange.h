/* libhunting: flange-force laws Ft(y).
 *
 * Units: y in METRES, force in N, derivatives in N/m, N/m^2, N/m^3.  Every law
 * is odd in y and restoring (Ft(y) y >= 0).
 *
 *  exponential     Ft = p1 exp(q1 y) - p1 exp(-q1 y)  (paper eq. 1; p1 q1 > 0)
 *  dead-band       Ft = k0 (y - delta) for y > delta, 0 for |y| <= delta,
 *                  k0 (y + delta) for y < -delta (only C0 at +-delta)
 *  smooth dead-band
 *                  Ft = k0 eps [sp((y - delta)/eps) - sp((-y - delta)/eps)],
 *                  sp(u) = log(1 + exp(u)) (softplus): infinitely
 *                  differentiable; tends to the dead-band law as eps -> 0
 *  none            Ft = 0
 *  callback        a user law (hunting_flange_create_callback) */
#ifndef HUNTING_FLANGE_H
#define HUNTING_FLANGE_H

#include <stddef.h>
#include "export.h"

HUNTING_BEGIN_DECLS

typedef struct hunting_flange hunting_flange;

enum hunting_flange_kind {
    HUNTING_FLANGE_NONE = 0,
    HUNTING_FLANGE_EXPONENTIAL = 1,
    HUNTING_FLANGE_DEADBAND = 2,
    HUNTING_FLANGE_SMOOTH_DEADBAND = 3,
    HUNTING_FLANGE_CALLBACK = 4 /* a user law (hunting_flange_create_callback; since 1.0) */
};
/* "none", "exponential", "deadband", "smooth-deadband", "callback"; NULL for
 * another value.  Static strings (since 1.0). */
HUNTING_API const char *hunting_flange_kind_name(int kind);
/* The laws hunting_flange_create_by_name knows (since 1.0): their number and
 * the name of law i ("exponential", "deadband", "smooth-deadband", "none",
 * in this order; static; NULL when i is out of range). */
HUNTING_API size_t hunting_flange_law_count(void);
HUNTING_API const char *hunting_flange_law_name(size_t i);

/* Defaults: the paper's exponential law and a typical dead band. */
#define HUNTING_FLANGE_EXP_P1 (-3.906e-4)     /* N */
#define HUNTING_FLANGE_EXP_Q1 (-1645.0)       /* 1/m */
#define HUNTING_FLANGE_DEADBAND_DELTA 9.1e-3  /* m */
#define HUNTING_FLANGE_DEADBAND_K0 14.6e6     /* N/m */
#define HUNTING_FLANGE_SMOOTH_EPS 0.5e-3      /* m */

/* Exponential law: p1, q1 finite (HUNTING_ENONFINITE otherwise) with p1 q1 > 0
 * (restoring; HUNTING_ERANGE otherwise). */
HUNTING_API int hunting_flange_create_exponential(hunting_flange **out, double p1, double q1);
/* Dead-band linear spring: clearance delta >= 0 [m], stiffness k0 >= 0 [N/m]. */
HUNTING_API int hunting_flange_create_deadband(hunting_flange **out, double delta, double k0);
/* Smoothed dead band: as above plus smoothing length eps > 0 [m]. */
HUNTING_API int hunting_flange_create_smooth_deadband(hunting_flange **out, double delta, double k0,
                                                      double eps);
/* No flange force. */
HUNTING_API int hunting_flange_create_none(hunting_flange **out);
/* A user flange law (since 1.0): fn(y, d, user) receives y in METRES and
 * fills d[0] = Ft(y) [N] and d[1..nder] its derivatives (N/m, N/m^2, N/m^3;
 * 0 <= nder <= 3); it returns 0, or any non-zero value to fail.  The same
 * contract as hunting_conicity_create_callback (conicity.h): derivatives
 * above nder by the documented fourth-order finite differences (steps
 * scaled by L = 1 mm), HUNTING_ECALLBACK with hunting_last_callback_status()
 * for a non-zero return, HUNTING_ENONFINITE for a non-finite value, user data
 * owned with destroy and shared by copies (and by the wheelsets built with
 * the law).  The library does not check that the law is odd or restoring. */
typedef int (*hunting_flange_fn)(double y, double d[4], void *user);
HUNTING_API int hunting_flange_create_callback(hunting_flange **out, hunting_flange_fn fn,
                                               int nder, void *user, void (*destroy)(void *));
/* A law with its defaults by name: "exponential", "deadband",
 * "smooth-deadband", "none"; HUNTING_EUNKNOWN for another name. */
HUNTING_API int hunting_flange_create_by_name(hunting_flange **out, const char *name);

HUNTING_API int hunting_flange_copy(hunting_flange **out, const hunting_flange *src);
/* Release; NULL is accepted and ignored. */
HUNTING_API void hunting_flange_free(hunting_flange *f);

/* *kind = enum hunting_flange_kind of f (since 1.0 through kind; 0.x
 * returned it, and HUNTING_EINVAL for a NULL f: now HUNTING_ENULL). */
HUNTING_API int hunting_flange_kind(const hunting_flange *f, int *kind);
/* Name of the law ("exponential", ...), or NULL when f is NULL. */
HUNTING_API const char *hunting_flange_name(const hunting_flange *f);

/* d[0] = Ft(y), d[1..3] = its first three derivatives; y in m.  For the
 * dead-band law the derivatives at exactly y = +-delta are the one-sided
 * values from outside the band.  HUNTING_ENONFINITE for a non-finite y;
 * HUNTING_ERANGE when the force overflows (the exponential law far outside
 * the flangeway, e.g. y = 1 m). */
HUNTING_API int hunting_flange_eval(const hunting_flange *f, double y, double d[4]);

HUNTING_END_DECLS

#endif
