/* libhunting: the generic smooth dynamical system x' = f(x, p).
 *
 * Every analysis in the library takes a hunting_system, so a user's own model
 * (a bogie, a full vehicle, a textbook oscillator) gets the same tools as the
 * built-in wheelset.  A system has a state dimension n, named real parameters
 * p (stored in the handle), a right-hand side, and optionally a Jacobian and
 * second and third directional derivatives.
 *
 * Callback contract (one for all callbacks; user data last): return 0 on
 * success, > 0 for a recoverable failure (e.g. the state is outside the
 * model's domain): it is reported as HUNTING_ECONVERGE, and a continuation
 * retries with a smaller step; < 0 for a fatal failure: the analysis stops
 * and returns HUNTING_ECALLBACK.  Outputs must be fully written on success.
 * The value a callback returned is kept: hunting_last_callback_status()
 * (error.h) gives it after the failure.
 *
 * Layouts: vectors have n doubles.  The Jacobian is column-major n x n:
 * jac[i + n * j] = d f_i / d x_j (it goes straight to LAPACK).  B and C are
 * the symmetric multilinear forms of the Taylor expansion
 *   f(x + h) = f(x) + A h + B(h, h)/2 + C(h, h, h)/6 + ...,
 *   B(u, v)_i = sum_jk d2 f_i/dx_j dx_k u_j v_k,
 *   C(u, v, w)_i = sum_jkl d3 f_i/dx_j dx_k dx_l u_j v_k w_l.
 *
 * Finite-difference fallback (when a derivative is not supplied), with
 * eps = DBL_EPSILON and every step scaled by (1 + ||x||_inf) / ||direction||:
 *   Jacobian from f: central differences, h = eps^(1/3);
 *   B from the Jacobian (supplied or not): central differences of A(x) v
 *     along u, h = eps^(1/3) when the Jacobian is supplied; from f alone a
 *     four-point formula with h = eps^(1/4);
 *   C from B when B is supplied (central, h = eps^(1/3)); else from the
 *     supplied Jacobian (second central difference, h = eps^(1/4)); else from
 *     f alone (eight-point formula, h = eps^(1/5)).
 * The truncation error is h^2 times the next higher derivatives; with only
 * f supplied, on polynomial test systems with O(1) states the measured errors
 * are below 1e-9 (Jacobian), 2e-6 (B) and 5e-5 (C) relative to the size of
 * the derivative (tests/test_system.c).  The Lyapunov coefficient does
 * better: it Richardson-extrapolates from two step sizes (hopf.h).
 *
 * Thread safety: evaluation and analysis functions take const handles and
 * may be used from several threads on one shared handle at the same time,
 * provided the user callbacks are themselves thread-safe.  Setters must not
 * run concurrently with anything else on the same handle. */
#ifndef HUNTING_SYSTEM_H
#define HUNTING_SYSTEM_H

#include <stddef.h>
#include "export.h"

HUNTING_BEGIN_DECLS

typedef struct hunting_system hunting_system;

typedef int (*hunting_rhs_fn)(const double *x, const double *p, double *f, void *user);
typedef int (*hunting_jacobian_fn)(const double *x, const double *p, double *jac, void *user);
typedef int (*hunting_d2_fn)(const double *x, const double *p, const double *u, const double *v,
                             double *out, void *user);
typedef int (*hunting_d3_fn)(const double *x, const double *p, const double *u, const double *v,
                             const double *w, double *out, void *user);

/* A user-defined system: n >= 1 states, nparams >= 0 parameters with distinct
 * non-empty names and finite initial values (both arrays copied; they may be
 * NULL when nparams is 0).  user is passed to every callback and not owned
 * (hunting_system_set_user hands over data with a destructor). */
HUNTING_API int hunting_system_create(hunting_system **out, size_t n, size_t nparams,
                                      const char *const *param_names, const double *param_values,
                                      hunting_rhs_fn rhs, void *user);
/* Supply analytic derivatives (NULL removes one, restoring the fallback). */
HUNTING_API int hunting_system_set_jacobian(hunting_system *s, hunting_jacobian_fn jac);
HUNTING_API int hunting_system_set_d2(hunting_system *s, hunting_d2_fn d2);
HUNTING_API int hunting_system_set_d3(hunting_system *s, hunting_d3_fn d3);

/* Independent copy (same callbacks and user pointer, parameter values and
 * units; a built-in system's model data are copied).  User data set with a
 * destructor is shared by the copies, not copied (see hunting_system_set_user). */
HUNTING_API int hunting_system_copy(hunting_system **out, const hunting_system *src);
/* Release; NULL is accepted and ignored. */
HUNTING_API void hunting_system_free(hunting_system *s);

/* User data (since 1.0).  hunting_system_user gives the pointer passed to the
 * callbacks of a user system (NULL for a NULL handle and for a built-in
 * system, whose callbacks use the library's own model data).
 * hunting_system_set_user replaces it for this handle; with a non-NULL
 * destroy the system owns user: the handle and every copy made from it
 * afterwards share it, and destroy(user) runs exactly once, when the last of
 * them is freed or gets other user data (destroy == NULL: not owned, as with
 * hunting_system_create).  Errors: HUNTING_ENULL (s NULL), HUNTING_EINVAL
 * (a built-in system), HUNTING_ENOMEM; on failure nothing changes and the
 * caller keeps ownership (destroy is not called).  Set the user data before
 * sharing the handle between threads (a setter, see above); destroy may run
 * in whichever thread frees the last handle. */
HUNTING_API void *hunting_system_user(const hunting_system *s);
HUNTING_API int hunting_system_set_user(hunting_system *s, void *user, void (*destroy)(void *));

/* State dimension and parameter count (0 for a NULL handle). */
HUNTING_API size_t hunting_system_dim(const hunting_system *s);
HUNTING_API size_t hunting_system_nparams(const hunting_system *s);
/* Name of parameter i, or NULL when out of range. */
HUNTING_API const char *hunting_system_param_name(const hunting_system *s, size_t i);
/* Unit of parameter i (since 1.0), for display: "m/s", "kg", "N/m", ...;
 * "1" for a dimensionless parameter of a built-in system; "" when a user
 * system has not set one; NULL for a NULL handle or i out of range.  The
 * string lives as long as the handle (or until the unit is set again).
 * hunting_system_set_param_unit sets it for a user system (the string is
 * copied; HUNTING_EINVAL for a bad index or a built-in system, whose units
 * are fixed). */
HUNTING_API const char *hunting_system_param_unit(const hunting_system *s, size_t i);
HUNTING_API int hunting_system_set_param_unit(hunting_system *s, size_t i, const char *unit);
/* Index of a parameter name; HUNTING_EUNKNOWN when there is none. */
HUNTING_API int hunting_system_param_index(const hunting_system *s, const char *name, size_t *i);
/* Set / get parameter values.  Values must be finite; built-in systems also
 * check their physical ranges (HUNTING_ERANGE). */
HUNTING_API int hunting_system_set_param(hunting_system *s, size_t i, double value);
HUNTING_API int hunting_system_get_param(const hunting_system *s, size_t i, double *value);
HUNTING_API int hunting_system_set_param_by_name(hunting_system *s, const char *name, double value);
HUNTING_API int hunting_system_get_param_by_name(const hunting_system *s, const char *name,
                                                 double *value);
/* *has = 1 when derivative `order` (1 = Jacobian, 2 = B, 3 = C) is
 * analytic, 0 when the finite-difference fallback is used; HUNTING_EINVAL
 * for a bad order (since 1.0 the value goes through has; 0.x returned it). */
HUNTING_API int hunting_system_has_derivative(const hunting_system *s, int order, int *has);

/* Evaluate at state x with the handle's current parameters.  These check
 * that x (and u, v, w) are finite and that the results are finite. */
HUNTING_API int hunting_system_rhs(const hunting_system *s, const double *x, double *f);
HUNTING_API int hunting_system_jacobian(const hunting_system *s, const double *x, double *jac);
HUNTING_API int hunting_system_d2(const hunting_system *s, const double *x, const double *u,
                                  const double *v, double *out);
HUNTING_API int hunting_system_d3(const hunting_system *s, const double *x, const double *u,
                                  const double *v, const double *w, double *out);

HUNTING_END_DECLS

#endif
