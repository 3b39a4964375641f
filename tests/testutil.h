/* Shared helpers for the cmocka tests.  Debian's cmocka 1.1.5 has no
 * double-precision assert (assert_float_equal casts to float), so the tests
 * use these. */
#ifndef HUNTING_TESTUTIL_H
#define HUNTING_TESTUTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

/* |a - b| <= rtol * max(|a|, |b|) (and both finite). */
#define assert_close(a, b, rtol)                                                        \
    do {                                                                                \
        double hx_a_ = (a), hx_b_ = (b), hx_t_ = (rtol);                                \
        double hx_s_ = fmax(fabs(hx_a_), fabs(hx_b_));                                  \
        if (!(isfinite(hx_a_) && isfinite(hx_b_) && fabs(hx_a_ - hx_b_) <= hx_t_ * hx_s_)) \
            fail_msg("%s = %.17g vs %s = %.17g: rel. diff %.3g > %.3g", #a, hx_a_, #b,     \
                     hx_b_, fabs(hx_a_ - hx_b_) / (hx_s_ > 0 ? hx_s_ : 1), hx_t_);          \
    } while (0)

/* |a - b| <= atol. */
#define assert_near(a, b, atol)                                                         \
    do {                                                                                \
        double hx_a_ = (a), hx_b_ = (b), hx_t_ = (atol);                                \
        if (!(isfinite(hx_a_) && isfinite(hx_b_) && fabs(hx_a_ - hx_b_) <= hx_t_))       \
            fail_msg("%s = %.17g vs %s = %.17g: abs. diff %.3g > %.3g", #a, hx_a_, #b,     \
                     hx_b_, fabs(hx_a_ - hx_b_), hx_t_);                                 \
    } while (0)

/* A status call that must succeed; prints the library's detail if not. */
#define assert_ok(call)                                                                 \
    do {                                                                                \
        int hx_rc_ = (call);                                                            \
        if (hx_rc_ != 0)                                                                \
            fail_msg("%s returned %d (%s)", #call, hx_rc_, hunting_last_error());       \
    } while (0)

/* A call that must fail with exactly `code` and leave a non-empty message. */
#define assert_status(call, code)                                                       \
    do {                                                                                \
        hunting_clear_error();                                                          \
        int hx_rc_ = (call);                                                            \
        if (hx_rc_ != (code))                                                           \
            fail_msg("%s returned %d, expected %d (%s)", #call, hx_rc_, (int)(code),    \
                     hunting_last_error());                                             \
        if ((code) != 0 && hunting_last_error()[0] == '\0')                             \
            fail_msg("%s failed without a message", #call);                             \
    } while (0)

#include "hunting/hunting.h"

/* hunting_hopf_find with the option ngrid (0: the default). */
static inline int hopf_find_ngrid(const hunting_system *s, size_t ipar, double pmin, double pmax,
                                  const double *x0, long long ngrid, hunting_hopf_list **out)
{
    hunting_options *o = NULL;
    int rc = hunting_options_create(&o, HUNTING_ANALYSIS_HOPF);
    if (!rc && ngrid) rc = hunting_options_set_int(o, HUNTING_HOPF_OPT_NGRID, ngrid);
    if (!rc) rc = hunting_hopf_find(s, ipar, pmin, pmax, x0, o, out);
    hunting_options_free(o);
    return rc;
}


/* The two-parameter analyses with their 0.x positional knobs, through the
 * options of 1.0 (tests only). */
static inline int hopf_curve_sc(const hunting_system *s, size_t ip1, size_t ip2, double p1min,
                                double p1max, const double *x0, double p2_from, double p2_to,
                                double scale1, double scale2, size_t max_points,
                                hunting_curve **out)
{
    hunting_options *o = NULL;
    int rc = hunting_options_create(&o, HUNTING_ANALYSIS_HOPF_CURVE);
    if (!rc) rc = hunting_options_set_double(o, HUNTING_HOPF_CURVE_OPT_SCALE1, scale1);
    if (!rc) rc = hunting_options_set_double(o, HUNTING_HOPF_CURVE_OPT_SCALE2, scale2);
    if (!rc && max_points)
        rc = hunting_options_set_int(o, HUNTING_HOPF_CURVE_OPT_MAX_POINTS, (long long)max_points);
    if (!rc) rc = hunting_hopf_curve(s, ip1, ip2, p1min, p1max, x0, p2_from, p2_to, o, out);
    else *out = NULL;
    hunting_options_free(o);
    return rc;
}

/* The critical line started at the slice p3 = p3_from only (slices 0). */
static inline int critical_line_r(const hunting_system *s, size_t ip1, size_t ip2, size_t ip3,
                                  double p1min, double p1max, const double *x0, double p2min,
                                  double p2max, double p3min, double p3max, double p3_from,
                                  size_t max_points, hunting_curve **out)
{
    hunting_options *o = NULL;
    hunting_system *c = NULL;
    *out = NULL;
    int rc = hunting_options_create(&o, HUNTING_ANALYSIS_CRITICAL_LINE);
    if (!rc) rc = hunting_options_set_double(o, HUNTING_CRITICAL_LINE_OPT_P2_MIN, p2min);
    if (!rc) rc = hunting_options_set_double(o, HUNTING_CRITICAL_LINE_OPT_P2_MAX, p2max);
    if (!rc) rc = hunting_options_set_double(o, HUNTING_CRITICAL_LINE_OPT_P3_MIN, p3min);
    if (!rc) rc = hunting_options_set_double(o, HUNTING_CRITICAL_LINE_OPT_P3_MAX, p3max);
    if (!rc) rc = hunting_options_set_int(o, HUNTING_CRITICAL_LINE_OPT_SLICES, 0);
    if (!rc && max_points)
        rc = hunting_options_set_int(o, HUNTING_CRITICAL_LINE_OPT_MAX_POINTS, (long long)max_points);
    if (!rc && s) rc = hunting_system_copy(&c, s);
    if (!rc && c && ip3 < hunting_system_nparams(c))
        rc = hunting_system_set_param(c, ip3, p3_from);
    if (!rc) rc = hunting_critical_line(c, ip1, ip2, ip3, p1min, p1max, x0, o, out);
    hunting_system_free(c);
    hunting_options_free(o);
    return rc;
}

/* hunting_map into arrays (status_out may be NULL). */
static inline int map_arrays(const hunting_system *s, size_t ip1, size_t ip2, size_t ip3,
                             double p1min, double p1max, const double *x0, double p2a, double p2b,
                             size_t n2, double p3a, double p3b, size_t n3, size_t nthreads,
                             double *p1_out, double *l1_out, int *status_out)
{
    hunting_options *o = NULL;
    hunting_map_result *m = NULL;
    int rc = hunting_options_create(&o, HUNTING_ANALYSIS_MAP);
    if (!rc) rc = hunting_options_set_double(o, HUNTING_MAP_OPT_P2_MIN, p2a);
    if (!rc) rc = hunting_options_set_double(o, HUNTING_MAP_OPT_P2_MAX, p2b);
    if (!rc) rc = hunting_options_set_int(o, HUNTING_MAP_OPT_N2, (long long)n2);
    if (!rc) rc = hunting_options_set_double(o, HUNTING_MAP_OPT_P3_MIN, p3a);
    if (!rc) rc = hunting_options_set_double(o, HUNTING_MAP_OPT_P3_MAX, p3b);
    if (!rc) rc = hunting_options_set_int(o, HUNTING_MAP_OPT_N3, (long long)n3);
    if (!rc) rc = hunting_options_set_int(o, HUNTING_MAP_OPT_THREADS, (long long)nthreads);
    if (!rc) rc = hunting_map(s, ip1, ip2, ip3, p1min, p1max, x0, o, &m);
    for (size_t j = 0; m && j < n3; j++)
        for (size_t i = 0; i < n2; i++) {
            size_t k = i + n2 * j;
            hunting_map_cell(m, i, j, NULL, NULL, &p1_out[k], &l1_out[k],
                             status_out ? &status_out[k] : NULL);
        }
    hunting_map_result_free(m);
    hunting_options_free(o);
    return rc;
}

/* Fold-curve options with npts and the knobs of the cycles' options cyc
 * (NULL: defaults) copied by name (the cycles' pmin/pmax as p1_min/p1_max;
 * fold-curve options the cycles do not have keep their defaults). */
static inline int fold_options_n(size_t npts, const hunting_options *cyc, hunting_options **out)
{
    hunting_options *o = NULL;
    int rc = hunting_options_create(&o, HUNTING_ANALYSIS_FOLD_CURVE);
    if (!rc) rc = hunting_options_set_int(o, HUNTING_FOLD_CURVE_OPT_NPTS, (long long)npts);
    for (size_t k = 1; !rc && cyc && k < hunting_options_count(o); k++) {
        int id, type;
        const char *name = hunting_options_name(o, (int)k);
        if (strcmp(name, "p1_min") == 0) name = "pmin";
        if (strcmp(name, "p1_max") == 0) name = "pmax";
        if (hunting_options_id(cyc, name, &id)) continue; /* not a cycles option */
        hunting_options_type(cyc, id, &type);
        if (type == HUNTING_OPTION_INT) {
            long long v;
            hunting_options_get_int(cyc, id, &v);
            rc = hunting_options_set_int(o, (int)k, v);
        } else {
            double v;
            hunting_options_get_double(cyc, id, &v);
            rc = hunting_options_set_double(o, (int)k, v);
        }
    }
    if (rc) {
        hunting_options_free(o);
        o = NULL;
    }
    *out = o;
    return rc;
}

/* The fold curve from GH point igh with npts and the knobs of cyc. */
static inline int fold_curve_n(const hunting_system *s, const hunting_curve *hc, size_t igh,
                               double p2_to, size_t npts, const hunting_options *cyc,
                               hunting_curve **out)
{
    hunting_options *o = NULL;
    int rc = fold_options_n(npts, cyc, &o);
    if (!rc) rc = hunting_fold_curve(s, hc, igh, p2_to, o, out);
    else *out = NULL;
    hunting_options_free(o);
    return rc;
}

/* The fold curve from fold ilpc of branch b with npts and the knobs of cyc. */
static inline int fold_from_cycle_n(const hunting_system *s, size_t ip2, const hunting_cycle_branch *b,
                                    size_t ilpc, double p2_to, size_t npts, const hunting_options *cyc,
                                    hunting_curve **out)
{
    hunting_options *o = NULL;
    int rc = fold_options_n(npts, cyc, &o);
    if (!rc) rc = hunting_fold_curve_from_cycle(s, ip2, b, ilpc, p2_to, o, out);
    else *out = NULL;
    hunting_options_free(o);
    return rc;
}

/* A progress callback that records what it is told and asks to stop (7)
 * when told of stop_at points (0: never). */
struct prog {
    int analysis;
    size_t stop_at;   /* cancel when told of this many points (0: never) */
    size_t calls, last;
    int monotonic, fraction_ok;
    double last_fraction;
};

static inline int progress(int analysis, double fraction, size_t points, void *user)
{
    struct prog *p = user;
    if (analysis != p->analysis) p->fraction_ok = 0;
    if (!(fraction == -1.0 || (fraction >= 0.0 && fraction <= 1.0))) p->fraction_ok = 0;
    if (points < p->last) p->monotonic = 0;
    p->calls++;
    p->last = points;
    p->last_fraction = fraction;
    return p->stop_at && points >= p->stop_at ? 7 : 0;
}

static inline void prog_init(struct prog *p, int analysis, size_t stop_at)
{
    memset(p, 0, sizeof *p);
    p->analysis = analysis;
    p->stop_at = stop_at;
    p->monotonic = p->fraction_ok = 1;
}

#endif
