/* Maps of the Hopf value and l1 over a grid of two parameters, with a
 * status per cell (twopar.h). */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analyses/curve.h"
#include "core/status.h"
#include "core/userdata.h"
#include "hunting/hopf.h"

#define MAP_MSG 512

struct map_job {
    const hunting_system *s;
    const double *x0;
    size_t ip1, ip2, ip3, n2, n3, start, stride;
    double p1min, p1max, p2a, p2b, p3a, p3b;
    double *p1_out, *l1_out;
    int *status_out;    /* NULL: not wanted */
    int rc;             /* the worker itself failed (memory) */
    size_t nfail;       /* failed cells of this share */
    size_t first;       /* the first failed cell of this share (grid order) */
    int first_rc;
    int first_cb;       /* its user callback's status (hunting_last_callback_status) */
    char msg[MAP_MSG];  /* its message */
};

/* Grid value i of n on [a, b]: the ends exactly, no overflow in between. */
static double grid_value(double a, double b, size_t i, size_t n)
{
    if (n < 2 || i == 0) return a;
    if (i == n - 1) return b;
    double t = (double)i / (double)(n - 1), d = b - a;
    return isfinite(d) ? a + d * t : a * (1.0 - t) + b * t;
}

/* One cell at the parameters par (p2, p3 set here): its status, *v1 and
 * *l1 (NaN where there is no Hopf point or the cell failed). */
static int map_cell(struct map_job *j, double *par, double p2, double p3, double *v1, double *l1)
{
    const char *func = "hunting_map";
    *v1 = *l1 = NAN;
    int rc;
    if ((rc = hx_system_check_param(j->s, func, j->ip2, p2)) ||
        (rc = hx_system_check_param(j->s, func, j->ip3, p3)))
        return rc;
    par[j->ip2] = p2;
    par[j->ip3] = p3;
    hunting_hopf_list *h = NULL;
    rc = hx_hopf_find_p(func, j->s, j->ip1, par, j->p1min, j->p1max, j->x0, 0, &h);
    if (rc == HUNTING_OK && hunting_hopf_count(h) > 0) {
        double v, l;
        hunting_hopf_param(h, 0, &v);
        hunting_hopf_lyapunov(h, 0, &l, NULL);
        if (isfinite(v) && isfinite(l)) {
            *v1 = v;
            *l1 = l;
        } else {
            rc = hx_fail(HUNTING_ENONFINITE, func, "the Hopf point has %s = %g, l1 = %g",
                         j->s->names[j->ip1], v, l);
        }
    }
    hunting_hopf_list_free(h);
    return rc;
}

static void *map_worker(void *arg)
{
    struct map_job *j = arg;
    const hunting_system *s = j->s;
    double *par = malloc(s->np * sizeof *par);
    if (!par) {
        j->rc = HUNTING_ENOMEM;
        return NULL;
    }
    memcpy(par, s->p, s->np * sizeof *par);
    for (size_t k = j->start; k < j->n2 * j->n3; k += j->stride) {
        size_t i = k % j->n2, m = k / j->n2;
        double p2 = grid_value(j->p2a, j->p2b, i, j->n2), p3 = grid_value(j->p3a, j->p3b, m, j->n3);
        hx_callback_status_set(0); /* this worker thread's, for this cell */
        int rc = map_cell(j, par, p2, p3, &j->p1_out[k], &j->l1_out[k]);
        if (j->status_out) j->status_out[k] = rc;
        if (rc != HUNTING_OK) {
            if (j->nfail++ == 0) {
                j->first = k;
                j->first_rc = rc;
                j->first_cb = hunting_last_callback_status();
                snprintf(j->msg, sizeof j->msg, "%s = %g, %s = %g: %s", s->names[j->ip2], p2,
                         s->names[j->ip3], p3, hunting_last_error());
            }
        }
    }
    free(par);
    return NULL;
}

int hunting_map_status(const hunting_system *s, size_t ip1, size_t ip2, size_t ip3, double p1min,
                       double p1max, const double *x0, double p2a, double p2b, size_t n2,
                       double p3a, double p3b, size_t n3, size_t nthreads, double *p1_out,
                       double *l1_out, int *status_out)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(p1_out);
    HX_CHECK_NULL(l1_out);
    const char *func = status_out ? __func__ : "hunting_map";
    int rc;
    if (ip1 >= s->np || ip2 >= s->np || ip3 >= s->np || ip1 == ip2 || ip1 == ip3 || ip2 == ip3)
        return hx_fail(HUNTING_EINVAL, func, "parameter indices must differ and be < %zu", s->np);
    const double vals[6] = {p1min, p1max, p2a, p2b, p3a, p3b};
    for (int k = 0; k < 6; k++)
        if ((rc = hx_check_finite(func, "range", vals[k]))) return rc;
    if (!(p1min < p1max)) return hx_fail(HUNTING_ERANGE, func, "p1min = %g is not < p1max = %g", p1min, p1max);
    if ((rc = hx_system_check_param(s, func, ip1, p1min)) ||
        (rc = hx_system_check_param(s, func, ip1, p1max)))
        return rc;
    if (x0 && (rc = hx_check_finite_vec(func, "x0", x0, s->n))) return rc;
    if (n2 == 0 || n3 == 0) return hx_fail(HUNTING_EEMPTY, func, "grid %zu x %zu is empty", n2, n3);
    if (nthreads == 0) {
        long nc = sysconf(_SC_NPROCESSORS_ONLN);
        nthreads = nc > 0 ? (size_t)nc : 1;
    }
    if (nthreads > 256) nthreads = 256;
    if (nthreads > n2 * n3) nthreads = n2 * n3;
    struct map_job *jobs = calloc(nthreads, sizeof *jobs);
    pthread_t *th = calloc(nthreads, sizeof *th);
    char *running = calloc(nthreads, 1);
    if (!jobs || !th || !running) {
        free(jobs);
        free(th);
        free(running);
        return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    }
    /* point k goes to share k mod nthreads; every point is computed the
     * same way whoever computes it, so the result (values, statuses and the
     * message of the first failed cell) does not depend on nthreads */
    for (size_t t = 0; t < nthreads; t++) {
        struct map_job *j = &jobs[t];
        j->s = s;
        j->x0 = x0;
        j->ip1 = ip1, j->ip2 = ip2, j->ip3 = ip3;
        j->n2 = n2, j->n3 = n3, j->start = t, j->stride = nthreads;
        j->p1min = p1min, j->p1max = p1max, j->p2a = p2a, j->p2b = p2b, j->p3a = p3a, j->p3b = p3b;
        j->p1_out = p1_out, j->l1_out = l1_out, j->status_out = status_out;
        if (t > 0) running[t] = pthread_create(&th[t], NULL, map_worker, j) == 0;
    }
    map_worker(&jobs[0]); /* the calling thread does share 0 */
    for (size_t t = 1; t < nthreads; t++) {
        if (running[t]) pthread_join(th[t], NULL);
        else map_worker(&jobs[t]); /* could not start a thread: do its share here */
    }
    rc = HUNTING_OK;
    size_t nfail = 0, first = 0;
    const struct map_job *fj = NULL;
    for (size_t t = 0; t < nthreads; t++) {
        if (jobs[t].rc && !rc) rc = jobs[t].rc;
        nfail += jobs[t].nfail;
        if (jobs[t].nfail && (!fj || jobs[t].first < first)) {
            fj = &jobs[t];
            first = fj->first;
        }
    }
    if (rc) {
        rc = hx_fail(rc, func, "a worker failed: %s", hunting_strerror(rc));
    } else if (fj) {
        rc = hx_fail(fj->first_rc, func, "%zu of %zu grid points failed; the first, point (%zu, %zu) at %s",
                     nfail, n2 * n3, first % n2, first / n2, fj->msg);
        /* the first failed cell's callback status, in the calling thread */
        hx_callback_status_set(fj->first_cb);
    }
    free(jobs);
    free(th);
    free(running);
    return rc;
}

int hunting_map(const hunting_system *s, size_t ip1, size_t ip2, size_t ip3, double p1min,
                double p1max, const double *x0, double p2a, double p2b, size_t n2, double p3a,
                double p3b, size_t n3, size_t nthreads, double *p1_out, double *l1_out)
{
    return hunting_map_status(s, ip1, ip2, ip3, p1min, p1max, x0, p2a, p2b, n2, p3a, p3b, n3,
                              nthreads, p1_out, l1_out, NULL);
}
