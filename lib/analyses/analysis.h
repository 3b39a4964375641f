/* Internal: pieces shared by the analyses. */
#ifndef HX_ANALYSIS_H
#define HX_ANALYSIS_H

#include <complex.h>
#include <stddef.h>
#include "systems/system_impl.h"

/* Newton for f(x, p) = 0 from the guess in x.  jac (n*n) receives the
 * Jacobian at the solution; work: hx_newton_work(n) doubles, ipiv n ints. */
int hx_equilibrium_newton(const hunting_system *s, double *x, const double *p, double *jac,
                          int *ipiv, double *work);
size_t hx_newton_work(size_t n);

/* The first-Lyapunov-coefficient computation at an equilibrium x with
 * Jacobian A having eigenvalue lambda ~ i omega. */
struct hx_lyap {
    double omega;
    double complex c;       /* c of hopf.h */
    double terms_abs;       /* |T1| + |T2| + |T3| */
    double fd_error;        /* estimated finite-difference error of Re c (0 if analytic) */
    double l1, c1_real;
    int type;
    double complex *q, *pv; /* n each, owned by the caller */
};
int hx_lyapunov(const hunting_system *s, const double *x, const double *p, const double *A,
                double complex lambda, struct hx_lyap *out);

/* Index of the complex eigenvalue (positive imaginary part) with the
 * smallest |Re| / |lambda|, or -1 when all are real. */
int hx_critical_pair(size_t n, const double *re, const double *im);

/* State dimension of the system a Hopf list was computed for. */
struct hunting_hopf_list;
size_t hx_hopf_list_dim(const struct hunting_hopf_list *h);

#endif
