#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "core/linalg.h"
#include "core/status.h"

int hx_lu(size_t n, double *a, int *ipiv)
{
    lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, a,
                                     (lapack_int)n, ipiv);
    if (info > 0)
        return hx_fail(HUNTING_ESINGULAR, __func__, "zero pivot %d in a %zu x %zu matrix",
                       (int)info, n, n);
    if (info < 0) return hx_fail(HUNTING_ELAPACK, __func__, "dgetrf argument %d", (int)-info);
    return HUNTING_OK;
}

int hx_lu_solve(size_t n, const double *lu, const int *ipiv, char trans, double *b)
{
    lapack_int info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, trans, (lapack_int)n, 1, lu,
                                     (lapack_int)n, ipiv, b, (lapack_int)n);
    if (info != 0) return hx_fail(HUNTING_ELAPACK, __func__, "dgetrs info %d", (int)info);
    return HUNTING_OK;
}

int hx_zlu(size_t n, double complex *a, int *ipiv, int regularise)
{
    double amax = 0.0;
    for (size_t k = 0; k < n * n; k++) amax = fmax(amax, cabs(a[k]));
    lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n,
                                     (lapack_complex_double *)a, (lapack_int)n, ipiv);
    if (info < 0) return hx_fail(HUNTING_ELAPACK, __func__, "zgetrf argument %d", (int)-info);
    if (regularise) {
        double tiny = DBL_EPSILON * (amax > 0 ? amax : 1.0);
        for (size_t k = 0; k < n; k++)
            if (cabs(a[k + n * k]) < tiny) a[k + n * k] = tiny;
    } else if (info > 0) {
        return hx_fail(HUNTING_ESINGULAR, __func__, "zero pivot %d in a %zu x %zu matrix",
                       (int)info, n, n);
    }
    return HUNTING_OK;
}

int hx_zlu_solve(size_t n, const double complex *lu, const int *ipiv, char trans,
                 double complex *b)
{
    lapack_int info = LAPACKE_zgetrs(LAPACK_COL_MAJOR, trans, (lapack_int)n, 1,
                                     (const lapack_complex_double *)lu, (lapack_int)n, ipiv,
                                     (lapack_complex_double *)b, (lapack_int)n);
    if (info != 0) return hx_fail(HUNTING_ELAPACK, __func__, "zgetrs info %d", (int)info);
    return HUNTING_OK;
}

double hx_det_scaled(size_t n, double *a, int *ipiv, double scale)
{
    lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, a,
                                     (lapack_int)n, ipiv);
    if (info < 0) return NAN;
    double d = 1.0;
    for (size_t k = 0; k < n; k++) {
        d *= a[k + n * k] / scale;
        if (ipiv[k] != (int)k + 1) d = -d;
    }
    return d;
}

size_t hx_eig_work(size_t n) { return 4 * n + 16; }

static void sort_eigenvalues(size_t n, double *re, double *im)
{
    /* insertion sort: decreasing real part, then decreasing imaginary part */
    for (size_t i = 1; i < n; i++) {
        double r = re[i], m = im[i];
        size_t j = i;
        while (j > 0 && (re[j - 1] < r || (re[j - 1] == r && im[j - 1] < m))) {
            re[j] = re[j - 1];
            im[j] = im[j - 1];
            j--;
        }
        re[j] = r;
        im[j] = m;
    }
}

int hx_eig(size_t n, double *a, double *re, double *im, double *work)
{
    double dummy = 0.0;
    lapack_int lwork = (lapack_int)hx_eig_work(n);
    lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', (lapack_int)n, a,
                                         (lapack_int)n, re, im, &dummy, 1, &dummy, 1, work,
                                         lwork);
    if (info != 0) return hx_fail(HUNTING_ELAPACK, __func__, "dgeev info %d", (int)info);
    /* dgeev returns conjugate pairs exactly conjugate; sort them */
    sort_eigenvalues(n, re, im);
    return HUNTING_OK;
}

double hx_norm_inf(size_t n, const double *v)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++) m = fmax(m, fabs(v[i]));
    return m;
}

void hx_matvec(size_t n, const double *a, const double *x, double *y)
{
    for (size_t i = 0; i < n; i++) y[i] = 0.0;
    for (size_t j = 0; j < n; j++) {
        double xj = x[j];
        for (size_t i = 0; i < n; i++) y[i] += a[i + n * j] * xj;
    }
}
