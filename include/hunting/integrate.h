/* libhunting: time integration of any system, for cross-checks of the
 * bifurcation analyses (a cycle from continuation, started in simulation,
 * stays; a slow speed ramp shows a jump).
 *
 * Method: the explicit Dormand-Prince 5(4) pair with local extrapolation
 * (the fifth-order solution is kept), first-same-as-last, and a standard
 * step-size controller: a step is accepted when the error norm
 *   sqrt(mean_i (e_i / (atol + rtol max(|x_i|, |x_i,new|)))^2) <= 1,
 * and the next step is h * min(5, max(0.2, 0.9 err^(-1/5))).  A rejected step
 * is retried smaller.  Between steps the solution is given by the cubic
 * Hermite interpolant of the states and slopes at both ends (third order,
 * C1): hunting_trajectory_eval.  For stiff problems (the exponential flange
 * force near flange contact) expect small steps: this is an explicit method. */
#ifndef HUNTING_INTEGRATE_H
#define HUNTING_INTEGRATE_H

#include <stddef.h>
#include "export.h"
#include "system.h"

HUNTING_BEGIN_DECLS

typedef struct hunting_trajectory hunting_trajectory;

/* Integrate x' = f(x, p) (the handle's parameters) from x0 at t0 to t1
 * (t1 > t0) with tolerances rtol > 0, atol > 0 (rtol >= 1e-13) in at most
 * max_steps accepted steps (0: 1,000,000).  On HUNTING_ECONVERGE (step count
 * exhausted, or the step size fell below 1e-14 |t|) or HUNTING_ECALLBACK,
 * *out still holds the part computed so far (NULL when not even one step was
 * completed); on other errors *out is NULL. */
HUNTING_API int hunting_integrate(const hunting_system *s, const double *x0, double t0, double t1,
                                  double rtol, double atol, size_t max_steps,
                                  hunting_trajectory **out);
/* Release; NULL is accepted and ignored. */
HUNTING_API void hunting_trajectory_free(hunting_trajectory *tr);
/* Number of stored points (the start and every accepted step; 0 for NULL). */
HUNTING_API size_t hunting_trajectory_count(const hunting_trajectory *tr);
/* Time and state (n values) of stored point i; either may be NULL. */
HUNTING_API int hunting_trajectory_point(const hunting_trajectory *tr, size_t i, double *t,
                                         double *x);
/* State at any time t within the computed interval (dense output). */
HUNTING_API int hunting_trajectory_eval(const hunting_trajectory *tr, double t, double *x);

HUNTING_END_DECLS

#endif
