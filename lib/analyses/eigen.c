/* Eigenvalues of the Jacobian at a state. */
#include <stdlib.h>

#include "analyses/analysis.h"
#include "core/linalg.h"
#include "core/status.h"
#include "hunting/stability.h"

int hunting_eigenvalues(const hunting_system *s, const double *x, double *re, double *im)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(x);
    HX_CHECK_NULL(re);
    HX_CHECK_NULL(im);
    size_t n = s->n;
    double *a = malloc((n * n + hx_eig_work(n)) * sizeof *a);
    if (!a) return hx_fail(HUNTING_ENOMEM, __func__, "out of memory");
    int rc = hunting_system_jacobian(s, x, a);
    if (rc == HUNTING_OK) rc = hx_eig(n, a, re, im, a + n * n);
    free(a);
    return rc;
}

int hx_critical_pair(size_t n, const double *re, const double *im)
{
    int best = -1;
    double bestv = 0.0;
    for (size_t i = 0; i < n; i++) {
        if (!(im[i] > 0.0)) continue;
        double v = fabs(re[i]) / hypot(re[i], im[i]);
        if (best < 0 || v < bestv) {
            best = (int)i;
            bestv = v;
        }
    }
    return best;
}
