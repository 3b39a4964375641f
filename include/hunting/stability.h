/* libhunting: equilibria, Jacobians and eigenvalues.
 *
 * Parameter sweeps vary parameter `ipar` of the system without changing the
 * handle (the handle's other parameter values are used). */
#ifndef HUNTING_STABILITY_H
#define HUNTING_STABILITY_H

#include <stddef.h>
#include "export.h"
#include "system.h"

HUNTING_BEGIN_DECLS

/* Eigenvalues of the Jacobian at state x (the handle's parameters), by LAPACK
 * dgeev.  re, im: n values each, sorted by decreasing real part; within a
 * complex-conjugate pair the one with positive imaginary part comes first. */
HUNTING_API int hunting_eigenvalues(const hunting_system *s, const double *x, double *re,
                                    double *im);

/* Equilibrium f(x) = 0 by Newton's method from the guess in x (overwritten by
 * the solution).  Converged when ||dx||_inf <= 1e-12 (1 + ||x||_inf) after at
 * most 50 iterations (HUNTING_ECONVERGE otherwise; x then holds the last
 * iterate).  HUNTING_ESINGULAR when the Jacobian is singular there. */
HUNTING_API int hunting_equilibrium_solve(const hunting_system *s, double *x);

/* Follow an equilibrium along parameter ipar through the npts values in
 * pvalues (in the order given), starting from the guess x0 (NULL: the origin)
 * at pvalues[0], with a secant predictor.  xs receives npts * n values
 * (point k at xs + k n). */
HUNTING_API int hunting_equilibrium_follow(const hunting_system *s, size_t ipar, size_t npts,
                                           const double *pvalues, const double *x0, double *xs);

/* Eigenvalues along an equilibrium branch: as hunting_equilibrium_follow, and
 * re, im receive npts * n values sorted as in hunting_eigenvalues.  xs may be
 * NULL. */
HUNTING_API int hunting_eigenvalue_sweep(const hunting_system *s, size_t ipar, size_t npts,
                                         const double *pvalues, const double *x0, double *xs,
                                         double *re, double *im);

HUNTING_END_DECLS

#endif
