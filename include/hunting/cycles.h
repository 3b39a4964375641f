/* libhunting: limit cycles born at a Hopf point, their stability, folds and
 * the nonlinear critical speed.
 *
 * Method: multiple shooting.  A cycle of period T is represented by its
 * states x_0 .. x_{M-1} at M equally spaced times; the flow over T/M of each
 * (Dormand-Prince 5(4) with its variational equations, tolerance rtol) must
 * reach the next.  With a Poincare phase condition and the pseudo-arclength
 * equation this is a square system for (x_0 .. x_{M-1}, T, p), solved by
 * Newton's method with the exact Jacobian of the discretised flow (the
 * monodromy matrix is the product of the segment Jacobians, so the Floquet
 * multipliers come with every point).  For the 4-state wheelset this is as
 * accurate as collocation and handles unstable cycles through the segments;
 * the exponential flange force only shortens the integration steps.
 *
 * The branch starts from a Hopf point with the normal-form amplitude
 * predictor (hopf.h) and is continued by pseudo-arclength in the weighted
 * norm  sum_i (dx_i / sigma_i)^2 / M + (dp / param_scale)^2,
 * sigma_i = amplitude_scale |q_i| / |q_k| (k = amplitude_component, q the
 * Hopf eigenvector), so one unit of arclength is about amplitude_scale of
 * amplitude change in component k or param_scale of parameter change.  The
 * step adapts (grows by 1.3 after an easy step, halves after a failed one,
 * down to ds_min: then the branch stops with HUNTING_ECONVERGE and keeps
 * what was computed).
 *
 * Special points: a fold of cycles (LPC) where dp/ds changes sign, a
 * period-doubling (PD) where a real multiplier crosses -1, a Neimark-Sacker
 * (NS) point where a complex pair crosses the unit circle; each is located
 * by a secant search in arclength (the fold until |dp/ds| <= 1e-9, which puts
 * its parameter within ~1e-12 relative; PD and NS until the crossing
 * multiplier has |mu| - 1 <= 1e-8).
 *
 * The nonlinear critical parameter (V_N for the wheelset) is the lowest
 * parameter value of a stable cycle on the computed branch, when that is
 * below the Hopf point; otherwise there is none (no hysteresis on the
 * computed branch). */
#ifndef HUNTING_CYCLES_H
#define HUNTING_CYCLES_H

#include <stddef.h>
#include "export.h"
#include "system.h"
#include "hopf.h"

HUNTING_BEGIN_DECLS

typedef struct hunting_cycle_options hunting_cycle_options;
typedef struct hunting_cycle_branch hunting_cycle_branch;

/* Options, set by identifier (values in the units of the system). */
enum hunting_cycle_option {
    HUNTING_CYCLE_PMIN = 0,          /* stop below this parameter value; default -inf */
    HUNTING_CYCLE_PMAX = 1,          /* stop above; default +inf */
    HUNTING_CYCLE_MAX_AMPLITUDE = 2, /* stop when max|x_k - x_eq,k| exceeds it; default +inf */
    HUNTING_CYCLE_AMPLITUDE_COMPONENT = 3, /* k, the component measured; default 0 */
    HUNTING_CYCLE_AMPLITUDE_SCALE = 4,     /* > 0; default 1 */
    HUNTING_CYCLE_PARAM_SCALE = 5,         /* > 0; default 1 */
    HUNTING_CYCLE_DS = 6,            /* first step, > 0; default 0.05 */
    HUNTING_CYCLE_DS_MIN = 7,        /* > 0; default 1e-7 */
    HUNTING_CYCLE_DS_MAX = 8,        /* >= DS; default 2 */
    HUNTING_CYCLE_MAX_POINTS = 9,    /* >= 2; default 500 */
    HUNTING_CYCLE_SEGMENTS = 10,     /* M, 1..64; default 8 */
    HUNTING_CYCLE_RTOL = 11,         /* integration tolerance, 1e-13..1e-4; default 1e-10 */
    HUNTING_CYCLE_NOPTIONS = 12
};

HUNTING_API int hunting_cycle_options_create(hunting_cycle_options **out);
/* Release; NULL is accepted and ignored. */
HUNTING_API void hunting_cycle_options_free(hunting_cycle_options *o);
/* HUNTING_EINVAL for a bad identifier, HUNTING_ENONFINITE / HUNTING_ERANGE
 * for a bad value (PMIN/PMAX/MAX_AMPLITUDE may be infinite). */
HUNTING_API int hunting_cycle_options_set(hunting_cycle_options *o, int option, double value);
HUNTING_API int hunting_cycle_options_get(const hunting_cycle_options *o, int option,
                                          double *value);

/* Why the continuation stopped. */
enum hunting_cycle_stop {
    HUNTING_CYCLE_STOP_AMPLITUDE = 0, /* MAX_AMPLITUDE reached */
    HUNTING_CYCLE_STOP_PARAM = 1,     /* left [PMIN, PMAX] */
    HUNTING_CYCLE_STOP_POINTS = 2,    /* MAX_POINTS computed */
    HUNTING_CYCLE_STOP_PERIOD = 3,    /* period over 100 times the Hopf period (homoclinic?) */
    HUNTING_CYCLE_STOP_FAILED = 4     /* a step failed at DS_MIN (see the returned status) */
};

/* Continue the cycles born at Hopf point ihopf of h (found for this system
 * and parameter by hunting_hopf_find).  opt may be NULL (defaults).  On
 * success and on HUNTING_ECONVERGE / HUNTING_ECALLBACK during continuation,
 * *out holds the branch computed so far (at least the Hopf point itself). */
HUNTING_API int hunting_cycles_from_hopf(const hunting_system *s, size_t ipar,
                                         const hunting_hopf_list *h, size_t ihopf,
                                         const hunting_cycle_options *opt,
                                         hunting_cycle_branch **out);
/* The same from a Hopf point given by its parameter value and equilibrium
 * (n values); HUNTING_ENOTHOPF when the Jacobian there has no imaginary pair
 * (|Re| <= 1e-6 |lambda|) or the point is degenerate in a way that stops the
 * start (zero transversality). */
HUNTING_API int hunting_cycles_from_point(const hunting_system *s, size_t ipar, double p_hopf,
                                          const double *x_eq, const hunting_cycle_options *opt,
                                          hunting_cycle_branch **out);
HUNTING_API void hunting_cycle_branch_free(hunting_cycle_branch *b);

/* Number of points; point 0 is the Hopf point (amplitude 0). */
HUNTING_API size_t hunting_cycle_count(const hunting_cycle_branch *b);
/* enum hunting_cycle_stop. */
HUNTING_API int hunting_cycle_stop_reason(const hunting_cycle_branch *b, int *reason);
/* Parameter, period and stability (1 when every multiplier but the trivial
 * one is inside the unit circle) of point i; any output may be NULL. */
HUNTING_API int hunting_cycle_point(const hunting_cycle_branch *b, size_t i, double *p,
                                    double *period, int *stable);
/* Range of state component k over the cycle: min and max of x_k(t). */
HUNTING_API int hunting_cycle_extent(const hunting_cycle_branch *b, size_t i, size_t k,
                                     double *min, double *max);
/* State at time 0 of the cycle (n values): start a simulation from it. */
HUNTING_API int hunting_cycle_state(const hunting_cycle_branch *b, size_t i, double *x);
/* Floquet multipliers (n values each, sorted by decreasing modulus). */
HUNTING_API int hunting_cycle_multipliers(const hunting_cycle_branch *b, size_t i, double *re,
                                          double *im);

/* Special points along the branch, in order of arclength. */
enum hunting_cycle_special_type {
    HUNTING_CYCLE_LPC = 0, /* fold of cycles */
    HUNTING_CYCLE_PD = 1,  /* period doubling */
    HUNTING_CYCLE_NS = 2   /* Neimark-Sacker (torus) */
};
HUNTING_API size_t hunting_cycle_special_count(const hunting_cycle_branch *b);
/* Type, parameter, period and the max|x_k - x_eq,k| amplitude (k =
 * AMPLITUDE_COMPONENT) of special point j; any output may be NULL.
 * *after = index of the branch point that follows it. */
HUNTING_API int hunting_cycle_special(const hunting_cycle_branch *b, size_t j, int *type,
                                      double *p, double *period, double *amplitude, size_t *after);
/* "LPC", "PD", "NS", or NULL. */
HUNTING_API const char *hunting_cycle_special_name(int type);

/* The nonlinear critical parameter (V_N): *found = 1 and *p = the lowest
 * parameter value of a STABLE cycle on the computed branch, when that lies
 * below the Hopf point -- taking a located special point (fold, PD, NS) as the
 * limit of the stable cycles next to it.  Below V_N no stable cycle of the
 * branch exists; between V_N and the Hopf point the equilibrium and a hunting
 * cycle coexist (hysteresis).  *at_fold = 1 when V_N is a located fold of
 * cycles (0: a computed point at the end of the branch, or a PD / NS point);
 * *found = 0 when no stable cycle lies below the Hopf point.  Any output but
 * found may be NULL; *amplitude as in hunting_cycle_special. */
HUNTING_API int hunting_cycle_nonlinear_critical(const hunting_cycle_branch *b, int *found,
                                                 double *p, double *amplitude, int *at_fold);
/* The lowest parameter value of ANY cycle of the branch (stable or not),
 * when below the Hopf point; *stable tells whether that cycle (or a cycle
 * next to that special point) is stable. */
HUNTING_API int hunting_cycle_lowest(const hunting_cycle_branch *b, int *found, double *p,
                                     double *amplitude, int *stable);

HUNTING_END_DECLS

#endif
