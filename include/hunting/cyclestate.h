/* libhunting: the cycle of a computed branch at a given parameter value
 * (since 0.3.0).
 *
 * A branch (cycles.h) is a sequence of computed cycles; a parameter value
 * between two of its points, say a speed V between the speeds of points i
 * and i + 1, is in general none of them.  hunting_cycle_at_param corrects
 * onto the branch at exactly that value: the orbits of points i and i + 1
 * (each integrated over one period from its state at time 0) are blended
 * linearly in the parameter, and the blend is corrected by Newton's method
 * on the same collocation equations the branch uses (ntst intervals of ncol
 * Gauss-Legendre points, from the options; one mesh adaptation), with the
 * parameter held at p and an integral phase condition against the blend.
 * Its Floquet multipliers give the stability, as on the branch.  Use: start
 * a time simulation on the cycle at a speed of interest (`hunting simulate
 * --from-cycle`). */
#ifndef HUNTING_CYCLESTATE_H
#define HUNTING_CYCLESTATE_H

#include <stddef.h>
#include "export.h"
#include "system.h"
#include "cycles.h"

HUNTING_BEGIN_DECLS

/* The cycle of branch b at parameter ipar = p, for p between the parameters
 * of branch points i and i + 1 (inclusive).  s and ipar must be the system
 * and parameter b was computed for, with the same values of the other
 * parameters (the value of ipar in s is not used).  opt (options of
 * HUNTING_ANALYSIS_CYCLES; NULL: defaults) supplies ntst, ncol and rtol (the
 * Newton tolerance on the weighted step, as for the branch).
 * Outputs (each may be NULL): x0 (n values) the state at time 0 of the
 * cycle (the maximum of the amplitude component's first mesh value is not
 * implied: the phase follows the branch's), *period [time units of the
 * system], *stable = 1 when every multiplier but the trivial one lies inside
 * the unit circle and the trivial one is resolved (|mu - 1| <= 1e-3), else
 * 0; xmin / xmax (n values) the range of every component over the cycle;
 * *mu_max the largest modulus of the non-trivial multipliers.
 * Errors: HUNTING_ENULL (s or b NULL), HUNTING_EINVAL (i + 1 not a branch
 * point, ipar out of range), HUNTING_EDIM (s is not of b's dimension),
 * HUNTING_ERANGE (p not between the two points' parameters),
 * HUNTING_ECONVERGE (Newton failed: the two points are too far apart for
 * the blend; take a branch with smaller steps), or a status of the model's
 * evaluation. */
HUNTING_API int hunting_cycle_at_param(const hunting_system *s, size_t ipar,
                                       const hunting_cycle_branch *b, size_t i, double p,
                                       const hunting_options *opt, double *x0,
                                       double *period, int *stable, double *xmin, double *xmax,
                                       double *mu_max);

HUNTING_END_DECLS

#endif
