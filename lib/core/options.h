/* Internal: reading an options handle (include/hunting/options.h) inside the
 * analyses, the progress/cancel call, and the per-thread evaluation counters
 * every result handle reports. */
#ifndef HX_OPTIONS_H
#define HX_OPTIONS_H

#include <stddef.h>
#include "hunting/options.h"

/* HUNTING_OK when o is NULL (the defaults) or made for analysis; otherwise
 * HUNTING_EINVAL recorded under func. */
int hx_options_check(const char *func, const hunting_options *o, int analysis);
/* The value of option id of analysis in o (NULL: the generic default).  The
 * caller has checked o with hx_options_check. */
double hx_opt_d(const hunting_options *o, int analysis, int id);
long long hx_opt_i(const hunting_options *o, int analysis, int id);
/* Either type as a double (integers are at most 1e15: exact). */
double hx_opt_value(const hunting_options *o, int analysis, int id);
/* The number of options of analysis. */
size_t hx_opt_count(int analysis);

/* The progress callback of an options handle, bound to its analysis. */
struct hx_progress {
    hunting_progress_fn fn; /* NULL: none */
    void *user;
    int analysis;
};
/* The callback of o (none for NULL). */
struct hx_progress hx_options_progress(const hunting_options *o, int analysis);
/* Tell p's callback that `points` points are done (fraction in [0, 1] or -1).
 * HUNTING_OK to go on; HUNTING_ECANCELLED (recorded under func, the value the
 * callback returned kept for hunting_last_callback_status) when it asked to
 * stop.  No callback: HUNTING_OK. */
int hx_progress_report(const char *func, const struct hx_progress *p, double fraction,
                       size_t points);

/* The calling thread's record of the last callback status (error.h). */
void hx_set_callback_status(int value);

/* Model evaluations on the calling thread: every call of a system's
 * right-hand side and of its analytic Jacobian (lib/systems/fd.c) counts
 * here; finite-difference Jacobians count as the right-hand sides they take.
 * An analysis marks the counters at its start and reads the difference. */
struct hx_evals {
    long long rhs, jac;
};
void hx_evals_now(struct hx_evals *e);
/* *d = now - mark. */
void hx_evals_since(const struct hx_evals *mark, struct hx_evals *d);
/* Add evaluations done on another thread (a map's workers) to this one's. */
void hx_evals_add(const struct hx_evals *d);

/* The public evaluations triple from counts (any output may be NULL). */
int hx_evaluations_out(const struct hx_evals *e, long long steps, long long *rhs, long long *jac,
                       long long *nsteps);

#endif
