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
 *  none            Ft = 0 */
#ifndef HUNTING_FLANGE_H
#define HUNTING_FLANGE_H

#include "export.h"

HUNTING_BEGIN_DECLS

typedef struct hunting_flange hunting_flange;

enum hunting_flange_kind {
    HUNTING_FLANGE_NONE = 0,
    HUNTING_FLANGE_EXPONENTIAL = 1,
    HUNTING_FLANGE_DEADBAND = 2,
    HUNTING_FLANGE_SMOOTH_DEADBAND = 3
};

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
/* A law with its defaults by name: "exponential", "deadband",
 * "smooth-deadband", "none"; HUNTING_EUNKNOWN for another name. */
HUNTING_API int hunting_flange_create_by_name(hunting_flange **out, const char *name);

HUNTING_API int hunting_flange_copy(hunting_flange **out, const hunting_flange *src);
/* Release; NULL is accepted and ignored. */
HUNTING_API void hunting_flange_free(hunting_flange *f);

/* enum hunting_flange_kind of f, or HUNTING_EINVAL when f is NULL. */
HUNTING_API int hunting_flange_kind(const hunting_flange *f);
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
