/* The curve of folds of cycles from a generalised Hopf point (twopar.h):
 * the cycle branch from the Hopf point at each value of p2 (cycles.h),
 * continued to its first fold. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analyses/curve.h"
#include "core/status.h"
#include "hunting/cycles.h"
#include "hunting/hopf.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- the fold-of-cycles curve from a GH point ------------------------------------------ */

/* The cycles' options of the fold curve's branches: every fold-curve option
 * but npts is a cycles option of the same name (options.c). */
static int cycle_options_of(const char *func, const hunting_options *opt, double p1min,
                            double p1max, hunting_options **o)
{
    int rc = hunting_options_create(o, HUNTING_ANALYSIS_CYCLES);
    const int an = HUNTING_ANALYSIS_FOLD_CURVE;
    /* NULL: the defaults, which are the cycles' defaults */
    for (size_t k = HUNTING_FOLD_CURVE_OPT_NPTS + 1; opt && !rc && k < hx_opt_count(an); k++) {
        int id, type;
        if ((rc = hunting_options_id(*o, hunting_options_name(opt, (int)k), &id)) ||
            (rc = hunting_options_type(opt, (int)k, &type)))
            break;
        rc = type == HUNTING_OPTION_INT ? hunting_options_set_int(*o, id, hx_opt_i(opt, an, (int)k))
                                        : hunting_options_set_double(*o, id, hx_opt_d(opt, an, (int)k));
    }
    if (!rc) rc = hunting_options_set_double(*o, HUNTING_CYCLES_OPT_PMIN, p1min);
    if (!rc) rc = hunting_options_set_double(*o, HUNTING_CYCLES_OPT_PMAX, p1max);
    if (rc) return hx_fail(rc, func, "the cycles' options: %s", hunting_last_error());
    return HUNTING_OK;
}

int hunting_fold_curve(const hunting_system *s, const hunting_curve *hopf_curve, size_t igh,
                       double p2_to, const hunting_options *opt, hunting_curve **out)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(hopf_curve);
    const char *func = __func__;
    int rc;
    struct hx_evals ev_mark;
    hx_evals_now(&ev_mark);
    if ((rc = hx_options_check(func, opt, HUNTING_ANALYSIS_FOLD_CURVE))) return rc;
    if (!hopf_curve->is_hopf)
        return hx_fail(HUNTING_EINVAL, func, "hopf_curve is not a Hopf curve (hunting_hopf_curve)");
    size_t ip1 = hopf_curve->ip1, ip2 = hopf_curve->ip2;
    double p1min = hopf_curve->p1min, p1max = hopf_curve->p1max;
    const double *x0 = hopf_curve->x0;
    size_t npts = (size_t)hx_opt_i(opt, HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_NPTS);
    struct hx_progress prog = hx_options_progress(opt, HUNTING_ANALYSIS_FOLD_CURVE);
    if (ip1 >= s->np || ip2 >= s->np || ip1 == ip2)
        return hx_fail(HUNTING_EINVAL, func, "parameter indices %zu, %zu must differ and be < %zu",
                       ip1, ip2, s->np);
    if (igh >= hopf_curve->nsp || hopf_curve->sp[igh].type != HUNTING_CURVE_GH)
        return hx_fail(HUNTING_EINVAL, func, "special point %zu of the Hopf curve is not a GH point", igh);
    if ((rc = hx_check_finite(func, "p2_to", p2_to)) || (rc = hx_check_finite(func, "p1min", p1min)) ||
        (rc = hx_check_finite(func, "p1max", p1max)))
        return rc;
    if (!(p1min < p1max)) return hx_fail(HUNTING_ERANGE, func, "p1min = %g is not < p1max = %g", p1min, p1max);
    if ((rc = hx_system_check_param(s, func, ip1, p1min)) || (rc = hx_system_check_param(s, func, ip1, p1max)))
        return rc;
    if (x0 && (rc = hx_check_finite_vec(func, "x0", x0, s->n))) return rc;
    if (npts < 2) return hx_fail(HUNTING_ERANGE, func, "npts = %zu must be >= 2", npts);
    const struct hx_curve_sp *gh = &hopf_curve->sp[igh];
    if (p2_to == gh->p2) return hx_fail(HUNTING_ERANGE, func, "p2_to equals the GH point's p2");

    hunting_curve *c = hx_curve_new(func);
    hunting_options *o = NULL;
    if (!c) return HUNTING_ENOMEM;
    /* Hopf points at the parameters par (hx_hopf_find_p); the cycle branch
     * (cycles.h, public only) on a view of s at par */
    double *par = malloc(s->np * sizeof *par);
    if (!par) {
        hunting_curve_free(c);
        return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    }
    memcpy(par, s->p, s->np * sizeof *par);
    struct hunting_system view = hx_system_view(s, par);
    const hunting_system *w = &view;
    if ((rc = cycle_options_of(func, opt, p1min, p1max, &o))) goto fail;
    {
        struct hx_curve_pt pt = {gh->p1, gh->p2, 0.0, NAN, 0.0, 0.0, 0.0};
        /* the frequency at the GH point: from the nearest Hopf-curve point */
        size_t k = gh->after < hopf_curve->count ? gh->after : hopf_curve->count - 1;
        pt.omega = hopf_curve->pts[k].omega;
        if ((rc = hx_curve_push(c, &pt))) goto fail;
    }
    for (size_t k = 1; k <= npts; k++) {
        double p2 = gh->p2 + (p2_to - gh->p2) * (double)k / (double)npts;
        hunting_hopf_list *h = NULL;
        hunting_cycle_branch *b = NULL;
        if ((rc = hx_system_check_param(s, func, ip2, p2))) goto fail;
        par[ip2] = p2;
        rc = hx_hopf_find_p(func, s, ip1, par, p1min, p1max, x0, NULL, &h);
        if (rc || hunting_hopf_count(h) == 0) {
            hunting_hopf_list_free(h);
            if (rc) goto fail;
            break; /* no Hopf point: the curve ends */
        }
        /* the Hopf point nearest the previous fold */
        size_t best = 0;
        double prev = c->pts[c->count - 1].p1;
        for (size_t j = 1; j < hunting_hopf_count(h); j++) {
            double pj, pb;
            hunting_hopf_param(h, j, &pj);
            hunting_hopf_param(h, best, &pb);
            if (fabs(pj - prev) < fabs(pb - prev)) best = j;
        }
        rc = hunting_cycles_from_hopf(w, ip1, h, best, o, &b);
        hunting_hopf_list_free(h);
        int found = 0;
        for (size_t j = 0; b && j < hunting_cycle_special_count(b); j++) {
            int type;
            double p1, T, amp;
            hunting_cycle_special(b, j, &type, &p1, &T, &amp, NULL);
            if (type != HUNTING_CYCLE_LPC) continue;
            struct hx_curve_pt pt = {p1, p2, 0.0, 2.0 * M_PI / T, NAN, NAN, amp};
            if (hx_curve_push(c, &pt)) {
                hunting_cycle_branch_free(b);
                rc = HUNTING_ENOMEM;
                goto fail;
            }
            found = 1;
            break;
        }
        hunting_cycle_branch_free(b);
        if (rc == HUNTING_ECALLBACK) goto partial;
        if (found && (rc = hx_progress_report(func, &prog, (double)k / (double)npts, c->count)))
            goto partial;
        rc = HUNTING_OK; /* no cycle or no fold here: the curve ends (below) */
        if (!found) break; /* no fold at this p2: the supercritical side */
    }
partial:
    hunting_options_free(o);
    free(par);
    hx_evals_since(&ev_mark, &c->ev);
    *out = c;
    return rc;
fail:
    hunting_options_free(o);
    free(par);
    hunting_curve_free(c);
    return rc;
}
