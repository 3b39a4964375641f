/* libhunting: Hopf points and first Lyapunov coefficients.
 *
 * Conventions.  At a Hopf point the Jacobian A has eigenvalues +-i omega,
 * omega > 0.  The eigenvectors satisfy A q = i omega q, A^T p = -i omega p,
 * normalised <q, q> = 1 and <p, q> = 1 with <u, v> = sum conj(u_k) v_k, and
 * q is rotated so that its component of largest modulus is real positive.
 * With B, C the second and third derivatives (system.h),
 *
 *   c = <p, C(q,q,qbar)> - 2 <p, B(q, A^-1 B(q,qbar))>
 *         + <p, B(qbar, (2 i omega I - A)^-1 B(q,q))>.
 *
 * Two conventions of the first Lyapunov coefficient are reported, named:
 *   l1      = Re(c) / (2 omega)   (Kuznetsov's book, AUTO-07p)   [time]
 *   c1_real = Re(c) / 2           (MatCont, BifurcationKit)       [1/time]
 * with x near x_eq + z q + conj(z q) on the centre manifold and normal form
 * z' = (mu + i omega) z + c1 z |z|^2, Re c1 = c1_real.  Only the sign is
 * convention-free.
 *
 * Type (the documented rule): c is the sum of three terms T1, T2, T3.  The
 * Hopf point is "degenerate" when |Re c| <= tol * (|T1| + |T2| + |T3|), or
 * when all three vanish, with tol = 1e-9 when all derivatives of order 2 and 3
 * are analytic.  When a finite-difference fallback is used, c is computed
 * with the documented steps h and again with 2 h, Richardson-extrapolated
 * ((4 c(h) - c(2h)) / 3), and the point is degenerate when
 * |Re c| <= 1e-5 (|T1| + |T2| + |T3|) + 2 |c(h) - c(2h)|.  Otherwise it is
 * "supercritical" for Re c < 0 and "subcritical" for Re c > 0.
 *
 * Amplitude prediction.  With mu'(p) = d Re(lambda)/dp at the Hopf point, the
 * normal form gives a cycle for (p - p_H) mu' / c1_real < 0 with
 * |z|^2 = -mu' (p - p_H) / c1_real, so component k of the state oscillates
 * with amplitude (max |x_k - x_eq,k|) approximately
 *   a_k sqrt(|p - p_H|),  a_k = 2 |q_k| sqrt(|mu' / c1_real|),
 * on the side sign(-mu' / c1_real) of p_H.  For a subcritical point this is the
 * unstable cycle; a large a_k means even a supercritical onset is practically
 * a jump. */
#ifndef HUNTING_HOPF_H
#define HUNTING_HOPF_H

#include <stddef.h>
#include "export.h"
#include "system.h"
#include "options.h"

HUNTING_BEGIN_DECLS

typedef struct hunting_hopf_list hunting_hopf_list;

enum hunting_hopf_type {
    HUNTING_HOPF_SUPERCRITICAL = -1, /* l1 < 0: a stable cycle grows gently */
    HUNTING_HOPF_DEGENERATE = 0,     /* l1 = 0 to working accuracy */
    HUNTING_HOPF_SUBCRITICAL = 1     /* l1 > 0: an unstable cycle, a jump */
};

/* "supercritical", "degenerate", "subcritical", or NULL for another value. */
HUNTING_API const char *hunting_hopf_type_name(int type);

/* Find every Hopf point of the equilibrium branch in parameter ipar on
 * [pmin, pmax] (pmin < pmax, finite, and inside the parameter's range).  The
 * equilibrium is followed from the guess x0 (NULL: the origin) at pmin.
 *
 * Method (since 0.3.0): the equilibrium branch is followed from pmin to
 * pmax by step-controlled pseudo-arclength continuation (it may turn at
 * folds of equilibria; it ends where it leaves [pmin, pmax]); the option
 * ngrid (default 16) sets the initial and largest step, (pmax - pmin) /
 * ngrid.  At every point
 * the eigenvalues of the Jacobian are computed (O(n^3)); the test function
 * is the product of all eigenvalue sums lambda_i + lambda_j (det(2A (.) I),
 * in closed form from the characteristic polynomial for n <= 4).  A step is
 * cut until it holds at most one crossing of a complex pair, no pair comes
 * faster towards the axis than twice its distance, and no pair dips across
 * the axis and back between points, so crossings closer together than any
 * step are separated whatever ngrid is.  Real parts count only when larger
 * than the eigenvalue error estimate 10 n eps ||A||_F.  Each zero of the test
 * function is located by the secant/bisection root finder, neutral saddles
 * (real pairs +-k) are dropped, and a Hopf point is refined by Newton on the
 * extended system (as hunting_hopf_refine) and kept only when its
 * transversality mu' is significant (a point with mu' = 0 at the level of
 * the eigenvalue error is not a Hopf point).  With a finite-difference
 * Jacobian the location is limited by the Jacobian's own accuracy (about
 * 1e-10 relative).  Each point gets its frequency, eigenvectors, l1 in both
 * conventions, type and amplitude prediction; every value returned is finite
 * (HUNTING_ENONFINITE otherwise).  HUNTING_EBUDGET when the branch has not
 * left [pmin, pmax] after max_points points or max_steps steps (options;
 * defaults 50000 and 100000).
 *
 * opt: options of HUNTING_ANALYSIS_HOPF (options.h), NULL for the defaults.
 * The progress callback is called after every accepted point of the
 * equilibrium branch (points: the branch's points so far, fraction: how far
 * the parameter has come through [pmin, pmax]); when it asks to stop the
 * call returns HUNTING_ECANCELLED with the Hopf points found so far in *out
 * (free it).
 *
 * "None in range" is a success: *out then holds an empty list. */
HUNTING_API int hunting_hopf_find(const hunting_system *s, size_t ipar, double pmin, double pmax,
                                  const double *x0, const hunting_options *opt,
                                  hunting_hopf_list **out);
/* Work spent by the search (since 1.0.0): calls of the system's right-hand
 * side (finite-difference derivatives included) and of its analytic
 * Jacobian, continuation steps tried; any output may be NULL. */
HUNTING_API int hunting_hopf_evaluations(const hunting_hopf_list *h, long long *rhs,
                                         long long *jac, long long *steps);
/* Release; NULL is accepted and ignored. */
HUNTING_API void hunting_hopf_list_free(hunting_hopf_list *h);

/* Number of points (0 for NULL), in increasing parameter order. */
HUNTING_API size_t hunting_hopf_count(const hunting_hopf_list *h);
/* Parameter value p_H and frequency omega [rad per time unit] of point i. */
HUNTING_API int hunting_hopf_param(const hunting_hopf_list *h, size_t i, double *p);
HUNTING_API int hunting_hopf_omega(const hunting_hopf_list *h, size_t i, double *omega);
/* l1 (Kuznetsov/AUTO) and c1_real (MatCont) of point i; either may be NULL. */
HUNTING_API int hunting_hopf_lyapunov(const hunting_hopf_list *h, size_t i, double *l1,
                                      double *c1_real);
/* *type = enum hunting_hopf_type of point i. */
HUNTING_API int hunting_hopf_type(const hunting_hopf_list *h, size_t i, int *type);
/* Equilibrium state at point i (n values). */
HUNTING_API int hunting_hopf_state(const hunting_hopf_list *h, size_t i, double *x);
/* Eigenvectors q (A q = i omega q) and p (adjoint), normalised as above; n
 * values each; any pointer may be NULL. */
HUNTING_API int hunting_hopf_eigenvectors(const hunting_hopf_list *h, size_t i, double *q_re,
                                          double *q_im, double *p_re, double *p_im);
/* mu' = d Re(lambda) / dp of the critical pair at point i. */
HUNTING_API int hunting_hopf_transversality(const hunting_hopf_list *h, size_t i, double *dmu);
/* Number of eigenvalues with positive real part besides the critical pair
 * (0: the equilibrium is stable on one side of p_H). */
HUNTING_API int hunting_hopf_unstable_count(const hunting_hopf_list *h, size_t i, size_t *count);
/* Amplitude prediction for state component k: *coeff = a_k (state units per
 * sqrt(parameter unit)), *side = +1 when the cycle exists for p > p_H, -1 for
 * p < p_H; 0 and 0 at a degenerate point. */
HUNTING_API int hunting_hopf_amplitude(const hunting_hopf_list *h, size_t i, size_t k,
                                       double *coeff, double *side);

/* First Lyapunov coefficient at an equilibrium x of s (current parameters)
 * whose Jacobian has a pair of imaginary eigenvalues +-i omega: the pair with
 * the smallest |Re| / |lambda| is used and must have |Re| <= 1e-6 |lambda|
 * (HUNTING_ENOTHOPF otherwise, also when there is no complex pair).  Any
 * output pointer may be NULL. */
HUNTING_API int hunting_lyapunov_first(const hunting_system *s, const double *x, double *omega,
                                       double *l1, double *c1_real);

/* Second Lyapunov coefficient at an equilibrium x of s (current parameters)
 * that is a generalised Hopf (Bautin) point or near one: eigenvalues +-i omega
 * as for hunting_lyapunov_first.  With the same eigenvectors and the normal
 * form z' = i omega z + c1 z|z|^2 + c2 z|z|^4 (computed with the c1-terms of
 * the third-order normalisation kept, so the value is meaningful only where
 * l1 = 0), two conventions are reported, named as for l1:
 *   l2 = Re(c2) / omega   (Kuznetsov)     c2_real = Re(c2)   (MatCont)
 * For the Bautin form w' = (beta1 + i) w + beta2 w|w|^2 + s w|w|^4 at
 * beta1 = beta2 = 0 both equal 4 s.  The fourth and fifth derivatives are
 * central differences of the third derivative C (h = eps^(1/3) and eps^(1/4)
 * scaled as in system.h), so expect about 1e-7 relative accuracy with an
 * analytic C.  Any output pointer may be NULL; l1 is returned as well. */
HUNTING_API int hunting_lyapunov_second(const hunting_system *s, const double *x, double *omega,
                                        double *l1, double *l2, double *c2_real);

/* Refine a Hopf point by Newton's method on the extended system
 * f(x, p) = 0, (A - i omega I) q = 0, <r, q> = 1 (an independent check of
 * hunting_hopf_find).  x (n values), *p and *omega hold the guess on entry and
 * the solution on exit; converged when the Newton step is <= 1e-12 relative
 * (HUNTING_ECONVERGE after 30 iterations). */
HUNTING_API int hunting_hopf_refine(const hunting_system *s, size_t ipar, double *x, double *p,
                                    double *omega);

HUNTING_END_DECLS

#endif
