/* The one options pattern (options.h): the tables' metadata, set/get and
 * their errors, the progress/cancel callback of the long analyses, and the
 * evaluation counters of every result checked against a counting
 * right-hand side. */
#include <float.h>
#include <stdatomic.h>
#include <string.h>

#include "testutil.h"
#include "oracles.h"

#define NANALYSES 6

/* ---- metadata --------------------------------------------------------------------- */

static void test_metadata_complete(void **state)
{
    (void)state;
    size_t total = 0;
    for (int a = 0; a < NANALYSES; a++) {
        hunting_options *o;
        assert_ok(hunting_options_create(&o, a));
        assert_non_null(hunting_analysis_name(a));
        int an = -1;
        assert_ok(hunting_options_analysis(o, &an));
        assert_int_equal(an, a);
        size_t n = hunting_options_count(o);
        assert_true(n > 0);
        total += n;
        for (int id = 0; id < (int)n; id++) {
            const char *name = hunting_options_name(o, id), *unit = hunting_options_unit(o, id),
                       *desc = hunting_options_description(o, id);
            assert_non_null(name);
            assert_non_null(unit);
            assert_non_null(desc);
            assert_true(name[0] != '\0');
            assert_true(unit[0] != '\0');
            assert_true(strlen(desc) > 10);
            for (const char *c = name; *c; c++)
                assert_true((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '_');
            /* unique within the analysis, and found by name */
            for (int j = 0; j < id; j++) assert_true(strcmp(hunting_options_name(o, j), name) != 0);
            int found = -1;
            assert_ok(hunting_options_id(o, name, &found));
            assert_int_equal(found, id);
            int type;
            assert_ok(hunting_options_type(o, id, &type));
            assert_non_null(hunting_option_type_name(type));
            double lo, hi, def;
            assert_ok(hunting_options_bounds(o, id, &lo, &hi));
            assert_ok(hunting_options_default(o, id, &def));
            assert_true(lo <= hi);
            assert_true(def >= lo && def <= hi);
            /* a fresh handle holds the default */
            if (type == HUNTING_OPTION_INT) {
                long long v;
                assert_true(def == floor(def) && lo == floor(lo) && hi == floor(hi));
                assert_ok(hunting_options_get_int(o, id, &v));
                assert_true((double)v == def);
            } else {
                double v;
                assert_ok(hunting_options_get_double(o, id, &v));
                assert_true(v == def);
            }
        }
        /* bad ids */
        assert_null(hunting_options_name(o, (int)n));
        assert_null(hunting_options_unit(o, -1));
        assert_null(hunting_options_description(o, (int)n));
        int type;
        assert_status(hunting_options_type(o, (int)n, &type), HUNTING_EINVAL);
        hunting_options_free(o);
    }
    assert_true(total >= 40);
    assert_null(hunting_analysis_name(NANALYSES));
    assert_null(hunting_analysis_name(-1));
    assert_string_equal(hunting_analysis_name(HUNTING_ANALYSIS_HOPF_CURVE), "hopf-curve");
    assert_string_equal(hunting_option_type_name(HUNTING_OPTION_INT), "int");
    assert_null(hunting_option_type_name(2));
    hunting_options *o = NULL;
    assert_status(hunting_options_create(&o, NANALYSES), HUNTING_EINVAL);
    assert_null(o);
    assert_int_equal(hunting_options_count(NULL), 0);
    assert_string_equal(hunting_strerror(HUNTING_ECANCELLED), "cancelled by the progress callback");
}

/* Every identifier of options.h names the option of the same (lower-case)
 * name in the library's table. */
static void test_enums_match_names(void **state)
{
    (void)state;
    static const struct {
        int analysis, id;
        const char *name;
    } ids[] = {
        {HUNTING_ANALYSIS_HOPF, HUNTING_HOPF_OPT_NGRID, "ngrid"},
        {HUNTING_ANALYSIS_HOPF, HUNTING_HOPF_OPT_MAX_POINTS, "max_points"},
        {HUNTING_ANALYSIS_HOPF, HUNTING_HOPF_OPT_MAX_STEPS, "max_steps"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_PMIN, "pmin"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_PMAX, "pmax"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_MAX_AMPLITUDE, "max_amplitude"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_AMPLITUDE_COMPONENT, "amplitude_component"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_AMPLITUDE_SCALE, "amplitude_scale"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_PARAM_SCALE, "param_scale"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_DS, "ds"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_DS_MIN, "ds_min"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_DS_MAX, "ds_max"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_MAX_POINTS, "max_points"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_RTOL, "rtol"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_NTST, "ntst"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_NCOL, "ncol"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_MAX_STEPS, "max_steps"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_MAX_EVALS, "max_evals"},
        {HUNTING_ANALYSIS_CYCLES, HUNTING_CYCLES_OPT_PD_DEPTH, "pd_depth"},
        {HUNTING_ANALYSIS_HOPF_CURVE, HUNTING_HOPF_CURVE_OPT_SCALE1, "scale1"},
        {HUNTING_ANALYSIS_HOPF_CURVE, HUNTING_HOPF_CURVE_OPT_SCALE2, "scale2"},
        {HUNTING_ANALYSIS_HOPF_CURVE, HUNTING_HOPF_CURVE_OPT_MAX_POINTS, "max_points"},
        {HUNTING_ANALYSIS_HOPF_CURVE, HUNTING_HOPF_CURVE_OPT_DS, "ds"},
        {HUNTING_ANALYSIS_HOPF_CURVE, HUNTING_HOPF_CURVE_OPT_DS_MIN, "ds_min"},
        {HUNTING_ANALYSIS_HOPF_CURVE, HUNTING_HOPF_CURVE_OPT_DS_MAX, "ds_max"},
        {HUNTING_ANALYSIS_CRITICAL_LINE, HUNTING_CRITICAL_LINE_OPT_P2_MIN, "p2_min"},
        {HUNTING_ANALYSIS_CRITICAL_LINE, HUNTING_CRITICAL_LINE_OPT_P2_MAX, "p2_max"},
        {HUNTING_ANALYSIS_CRITICAL_LINE, HUNTING_CRITICAL_LINE_OPT_P3_MIN, "p3_min"},
        {HUNTING_ANALYSIS_CRITICAL_LINE, HUNTING_CRITICAL_LINE_OPT_P3_MAX, "p3_max"},
        {HUNTING_ANALYSIS_CRITICAL_LINE, HUNTING_CRITICAL_LINE_OPT_SLICES, "slices"},
        {HUNTING_ANALYSIS_CRITICAL_LINE, HUNTING_CRITICAL_LINE_OPT_MAX_POINTS, "max_points"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_NPTS, "npts"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_AMPLITUDE_COMPONENT, "amplitude_component"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_AMPLITUDE_SCALE, "amplitude_scale"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_PARAM_SCALE, "param_scale"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_DS, "ds"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_DS_MIN, "ds_min"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_DS_MAX, "ds_max"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_MAX_POINTS, "max_points"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_RTOL, "rtol"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_NTST, "ntst"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_NCOL, "ncol"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_MAX_STEPS, "max_steps"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_MAX_EVALS, "max_evals"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_CURVE_DS, "curve_ds"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_CURVE_DS_MIN, "curve_ds_min"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_CURVE_DS_MAX, "curve_ds_max"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_CURVE_RTOL_MIN, "curve_rtol_min"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_P1_MIN, "p1_min"},
        {HUNTING_ANALYSIS_FOLD_CURVE, HUNTING_FOLD_CURVE_OPT_P1_MAX, "p1_max"},
        {HUNTING_ANALYSIS_MAP, HUNTING_MAP_OPT_P2_MIN, "p2_min"},
        {HUNTING_ANALYSIS_MAP, HUNTING_MAP_OPT_P2_MAX, "p2_max"},
        {HUNTING_ANALYSIS_MAP, HUNTING_MAP_OPT_N2, "n2"},
        {HUNTING_ANALYSIS_MAP, HUNTING_MAP_OPT_P3_MIN, "p3_min"},
        {HUNTING_ANALYSIS_MAP, HUNTING_MAP_OPT_P3_MAX, "p3_max"},
        {HUNTING_ANALYSIS_MAP, HUNTING_MAP_OPT_N3, "n3"},
        {HUNTING_ANALYSIS_MAP, HUNTING_MAP_OPT_THREADS, "threads"},
        {HUNTING_ANALYSIS_MAP, HUNTING_MAP_OPT_NGRID, "ngrid"},
    };
    size_t count[NANALYSES] = {0};
    for (size_t k = 0; k < sizeof ids / sizeof ids[0]; k++) {
        hunting_options *o;
        assert_ok(hunting_options_create(&o, ids[k].analysis));
        assert_string_equal(hunting_options_name(o, ids[k].id), ids[k].name);
        count[ids[k].analysis]++;
        hunting_options_free(o);
    }
    /* and the tables have no option without an identifier */
    for (int a = 0; a < NANALYSES; a++) {
        hunting_options *o;
        assert_ok(hunting_options_create(&o, a));
        assert_int_equal(hunting_options_count(o), count[a]);
        hunting_options_free(o);
    }
}

/* A value inside [lo, hi] other than the default where there is one. */
static double inside(double lo, double hi, double def)
{
    if (isfinite(lo) && isfinite(hi) && hi - lo < DBL_MAX) return lo + 0.375 * (hi - lo);
    if (isfinite(lo) && lo > -1e300) return lo > 0 ? 3.0 * lo + 1e-3 : lo + 7.0;
    if (isfinite(hi) && hi < 1e300) return hi - 7.0;
    return isfinite(def) ? def + 0.25 : 0.25;
}

static void test_set_get_round_trip_and_errors(void **state)
{
    (void)state;
    for (int a = 0; a < NANALYSES; a++) {
        hunting_options *o;
        assert_ok(hunting_options_create(&o, a));
        for (int id = 0; id < (int)hunting_options_count(o); id++) {
            int type;
            double lo, hi, def;
            assert_ok(hunting_options_type(o, id, &type));
            assert_ok(hunting_options_bounds(o, id, &lo, &hi));
            assert_ok(hunting_options_default(o, id, &def));
            if (type == HUNTING_OPTION_INT) {
                long long v = (long long)floor(lo + 0.375 * (hi - lo)), got;
                assert_ok(hunting_options_set_int(o, id, v));
                assert_ok(hunting_options_get_int(o, id, &got));
                assert_true(got == v);
                /* by name */
                assert_ok(hunting_options_set_int_by_name(o, hunting_options_name(o, id), (long long)lo));
                assert_ok(hunting_options_get_int(o, id, &got));
                assert_true((double)got == lo);
                /* type mismatch */
                double d;
                assert_status(hunting_options_set_double(o, id, lo), HUNTING_EINVAL);
                assert_status(hunting_options_get_double(o, id, &d), HUNTING_EINVAL);
                assert_status(hunting_options_set_double_by_name(o, hunting_options_name(o, id), lo),
                              HUNTING_EINVAL);
                /* out of bounds, value unchanged */
                assert_status(hunting_options_set_int(o, id, (long long)lo - 1), HUNTING_ERANGE);
                assert_status(hunting_options_set_int(o, id, (long long)hi + 1), HUNTING_ERANGE);
                assert_ok(hunting_options_get_int(o, id, &got));
                assert_true((double)got == lo);
            } else {
                double v = inside(lo, hi, def), got;
                assert_true(v >= lo && v <= hi);
                assert_ok(hunting_options_set_double(o, id, v));
                assert_ok(hunting_options_get_double(o, id, &got));
                assert_true(got == v);
                long long i;
                assert_status(hunting_options_set_int(o, id, 1), HUNTING_EINVAL);
                assert_status(hunting_options_get_int(o, id, &i), HUNTING_EINVAL);
                assert_status(hunting_options_set_double(o, id, NAN), HUNTING_ENONFINITE);
                if (isfinite(hi)) {
                    assert_status(hunting_options_set_double(o, id, INFINITY), HUNTING_ENONFINITE);
                } else {
                    assert_ok(hunting_options_set_double(o, id, INFINITY));
                }
                if (lo == DBL_MIN) {
                    assert_status(hunting_options_set_double(o, id, 0.0), HUNTING_ERANGE);
                    assert_status(hunting_options_set_double(o, id, -1.0), HUNTING_ERANGE);
                } else if (isfinite(lo) && lo > -DBL_MAX) {
                    assert_status(hunting_options_set_double(o, id, nextafter(lo, -INFINITY)),
                                  HUNTING_ERANGE);
                }
                if (isfinite(hi) && hi < DBL_MAX)
                    assert_status(hunting_options_set_double(o, id, nextafter(hi, INFINITY)),
                                  HUNTING_ERANGE);
                /* a failed set left the last good value */
                assert_ok(hunting_options_set_double_by_name(o, hunting_options_name(o, id), v));
                assert_status(hunting_options_set_double(o, id, NAN), HUNTING_ENONFINITE);
                assert_ok(hunting_options_get_double(o, id, &got));
                assert_true(got == v);
            }
        }
        assert_status(hunting_options_set_double(o, -1, 1.0), HUNTING_EINVAL);
        assert_status(hunting_options_set_int(o, 99, 1), HUNTING_EINVAL);
        assert_status(hunting_options_set_double_by_name(o, "no_such_option", 1.0), HUNTING_EUNKNOWN);
        assert_status(hunting_options_set_int_by_name(o, "NTST", 40), HUNTING_EUNKNOWN);
        hunting_options_free(o);
    }
}

static void test_null_and_copy_and_wheelset(void **state)
{
    (void)state;
    hunting_options *o, *c = NULL;
    double v;
    long long i;
    int id, t;
    assert_status(hunting_options_create(NULL, HUNTING_ANALYSIS_HOPF), HUNTING_ENULL);
    assert_ok(hunting_options_create(&o, HUNTING_ANALYSIS_CYCLES));
    assert_status(hunting_options_copy(NULL, o), HUNTING_ENULL);
    assert_status(hunting_options_copy(&c, NULL), HUNTING_ENULL);
    assert_null(c);
    assert_status(hunting_options_get_double(NULL, 0, &v), HUNTING_ENULL);
    assert_status(hunting_options_get_double(o, 0, NULL), HUNTING_ENULL);
    assert_status(hunting_options_get_int(o, HUNTING_CYCLES_OPT_NTST, NULL), HUNTING_ENULL);
    assert_status(hunting_options_set_double(NULL, 0, 1.0), HUNTING_ENULL);
    assert_status(hunting_options_set_int(NULL, 0, 1), HUNTING_ENULL);
    assert_status(hunting_options_set_double_by_name(o, NULL, 1.0), HUNTING_ENULL);
    assert_status(hunting_options_set_int_by_name(NULL, "ntst", 1), HUNTING_ENULL);
    assert_status(hunting_options_id(o, "ntst", NULL), HUNTING_ENULL);
    assert_status(hunting_options_type(NULL, 0, &t), HUNTING_ENULL);
    assert_status(hunting_options_bounds(NULL, 0, NULL, NULL), HUNTING_ENULL);
    assert_status(hunting_options_default(o, 0, NULL), HUNTING_ENULL);
    assert_status(hunting_options_analysis(NULL, &t), HUNTING_ENULL);
    assert_status(hunting_options_wheelset(NULL), HUNTING_ENULL);
    assert_status(hunting_options_set_progress(NULL, NULL, NULL), HUNTING_ENULL);
    assert_null(hunting_options_name(NULL, 0));
    hunting_options_free(NULL);

    /* the wheelset's cycle options (the 0.3.0 values) */
    assert_ok(hunting_options_wheelset(o));
    assert_ok(hunting_options_get_double(o, HUNTING_CYCLES_OPT_PMIN, &v));
    assert_true(v == 5.0);
    assert_ok(hunting_options_get_double(o, HUNTING_CYCLES_OPT_PMAX, &v));
    assert_true(v == 200.0);
    assert_ok(hunting_options_get_double(o, HUNTING_CYCLES_OPT_MAX_AMPLITUDE, &v));
    assert_true(v == 15e-3);
    assert_ok(hunting_options_get_int(o, HUNTING_CYCLES_OPT_AMPLITUDE_COMPONENT, &i));
    assert_true(i == HUNTING_WHEELSET_Y);
    assert_ok(hunting_options_get_double(o, HUNTING_CYCLES_OPT_AMPLITUDE_SCALE, &v));
    assert_true(v == 1e-3);
    assert_ok(hunting_options_get_int(o, HUNTING_CYCLES_OPT_NTST, &i));
    assert_true(i == 60); /* kept */
    /* the enum and the names agree */
    assert_ok(hunting_options_id(o, "ntst", &id));
    assert_int_equal(id, HUNTING_CYCLES_OPT_NTST);
    assert_ok(hunting_options_id(o, "pd_depth", &id));
    assert_int_equal(id, HUNTING_CYCLES_OPT_PD_DEPTH);
    assert_status(hunting_options_id(o, "segments", &id), HUNTING_EUNKNOWN);
    /* a copy holds the values */
    assert_ok(hunting_options_set_int(o, HUNTING_CYCLES_OPT_NTST, 44));
    assert_ok(hunting_options_copy(&c, o));
    assert_ok(hunting_options_get_int(c, HUNTING_CYCLES_OPT_NTST, &i));
    assert_true(i == 44);
    assert_ok(hunting_options_get_double(c, HUNTING_CYCLES_OPT_PMAX, &v));
    assert_true(v == 200.0);
    hunting_options_free(c);
    hunting_options_free(o);

    hunting_options *h, *m;
    assert_ok(hunting_options_create(&h, HUNTING_ANALYSIS_HOPF_CURVE));
    assert_ok(hunting_options_wheelset(h));
    assert_ok(hunting_options_get_double(h, HUNTING_HOPF_CURVE_OPT_SCALE1, &v));
    assert_true(v == 10.0);
    hunting_options_free(h);
    assert_ok(hunting_options_create(&m, HUNTING_ANALYSIS_MAP));
    assert_ok(hunting_options_id(m, "threads", &id));
    assert_int_equal(id, HUNTING_MAP_OPT_THREADS);
    hunting_options_free(m);
}

/* ---- a Brusselator (A, B, C; C unused) whose callbacks count ------------------------ */

struct counts {
    atomic_llong rhs, jac;
};

static int count_rhs(const double *x, const double *p, double *f, void *user)
{
    struct counts *c = user;
    atomic_fetch_add(&c->rhs, 1);
    return bru_rhs(x, p, f, NULL);
}

static int count_jac(const double *x, const double *p, double *j, void *user)
{
    struct counts *c = user;
    atomic_fetch_add(&c->jac, 1);
    return bru_jac(x, p, j, NULL);
}

static hunting_system *counting_brusselator(struct counts *c, int with_jac)
{
    static const char *const names[] = {"A", "B", "C"};
    const double pv[3] = {1.0, 1.5, 0.0};
    hunting_system *s;
    assert_ok(hunting_system_create(&s, 2, 3, names, pv, count_rhs, c));
    if (with_jac) assert_ok(hunting_system_set_jacobian(s, count_jac));
    assert_ok(hunting_system_set_d2(s, bru_d2));
    assert_ok(hunting_system_set_d3(s, bru_d3));
    return s;
}

static void reset(struct counts *c)
{
    atomic_store(&c->rhs, 0);
    atomic_store(&c->jac, 0);
}

/* The evaluations reported equal those the callbacks saw, and are > 0. */
#define assert_counts(c, rhs, jac, with_jac)                        \
    do {                                                            \
        assert_true((rhs) > 0);                                     \
        assert_true((rhs) == atomic_load(&(c)->rhs));               \
        assert_true((jac) == atomic_load(&(c)->jac));               \
        if (with_jac) assert_true((jac) > 0);                       \
    } while (0)

/* Map options over A in [0.8, 1.2] (n2 points) x C in [0, 1] (n3). */
static hunting_options *map_options(long long n2, long long n3)
{
    hunting_options *o;
    assert_ok(hunting_options_create(&o, HUNTING_ANALYSIS_MAP));
    assert_ok(hunting_options_set_double(o, HUNTING_MAP_OPT_P2_MIN, 0.8));
    assert_ok(hunting_options_set_double(o, HUNTING_MAP_OPT_P2_MAX, 1.2));
    assert_ok(hunting_options_set_int(o, HUNTING_MAP_OPT_N2, n2));
    assert_ok(hunting_options_set_double(o, HUNTING_MAP_OPT_P3_MAX, 1.0));
    assert_ok(hunting_options_set_int(o, HUNTING_MAP_OPT_N3, n3));
    return o;
}

static void test_evaluation_counters(void **state)
{
    (void)state;
    for (int with_jac = 0; with_jac <= 1; with_jac++) {
        struct counts c;
        hunting_system *s = counting_brusselator(&c, with_jac);
        long long rhs, jac, steps;
        const double x0[2] = {1.0, 0.5}; /* (A, B / A) at B = 0.5 */

        /* the Hopf search: B_H = 1 + A^2 = 2 */
        hunting_hopf_list *h;
        reset(&c);
        assert_ok(hunting_hopf_find(s, 1, 0.5, 20.0, x0, NULL, &h));
        assert_int_equal(hunting_hopf_count(h), 1);
        assert_ok(hunting_hopf_evaluations(h, &rhs, &jac, &steps));
        assert_counts(&c, rhs, jac, with_jac);
        assert_true(steps > 0);
        assert_status(hunting_hopf_evaluations(NULL, &rhs, NULL, NULL), HUNTING_ENULL);

        /* the cycles from it */
        hunting_options *co;
        hunting_cycle_branch *b;
        assert_ok(hunting_options_create(&co, HUNTING_ANALYSIS_CYCLES));
        assert_ok(hunting_options_set_double(co, HUNTING_CYCLES_OPT_PMAX, 2.6));
        assert_ok(hunting_options_set_int(co, HUNTING_CYCLES_OPT_NTST, 20));
        reset(&c);
        assert_ok(hunting_cycles_from_hopf(s, 1, h, 0, co, &b));
        assert_ok(hunting_cycle_evaluations(b, &rhs, &jac, &steps));
        assert_counts(&c, rhs, jac, with_jac);
        /* point 0 is the Hopf point, point 1 the corrected first cycle:
         * every further point took at least one step */
        assert_true(steps >= (long long)hunting_cycle_count(b) - 2);
        hunting_cycle_branch_free(b);
        hunting_options_free(co);
        hunting_hopf_list_free(h);

        /* the Hopf curve in (B, A) (with the finite-difference Jacobian it
         * stops near A = 1.43, step below ds_min: a short stretch here) */
        hunting_curve *cv;
        reset(&c);
        assert_ok(hunting_hopf_curve(s, 1, 0, 0.5, 20.0, x0, 1.0, 1.3, NULL, &cv));
        assert_ok(hunting_curve_evaluations(cv, &rhs, &jac, &steps));
        assert_counts(&c, rhs, jac, with_jac);
        assert_true(steps >= (long long)hunting_curve_count(cv) - 1);
        hunting_curve_free(cv);

        /* the map over (A, C), on two threads: the sum over the workers */
        hunting_options *mo = map_options(3, 2);
        hunting_map_result *m;
        assert_ok(hunting_options_set_int(mo, HUNTING_MAP_OPT_THREADS, 2));
        reset(&c);
        assert_ok(hunting_map(s, 1, 0, 2, 0.5, 20.0, x0, mo, &m));
        assert_ok(hunting_map_evaluations(m, &rhs, &jac, &steps));
        assert_counts(&c, rhs, jac, with_jac);
        assert_true(steps > 0);
        /* every cell: B_H = 1 + A^2, l1 of the closed form */
        for (size_t j = 0; j < 2; j++)
            for (size_t i = 0; i < 3; i++) {
                double A, C, B, l1;
                int st;
                assert_ok(hunting_map_cell(m, i, j, &A, &C, &B, &l1, &st));
                assert_int_equal(st, HUNTING_OK);
                assert_close(A, 0.8 + 0.2 * (double)i, 1e-15);
                assert_true(C == (double)j);
                assert_close(B, 1.0 + A * A, 1e-10);
                assert_close(l1, bru_l1(A), 1e-8);
            }
        size_t n2, n3;
        assert_ok(hunting_map_size(m, &n2, &n3));
        assert_int_equal(n2, 3);
        assert_int_equal(n3, 2);
        assert_status(hunting_map_cell(m, 3, 0, NULL, NULL, NULL, NULL, NULL), HUNTING_EINVAL);
        hunting_map_result_free(m);
        hunting_options_free(mo);
        hunting_system_free(s);
    }
}

/* ---- progress and cancel ----------------------------------------------------------- */

static void test_cancel_cycles(void **state)
{
    (void)state;
    struct counts c;
    hunting_system *s = counting_brusselator(&c, 1);
    const double x0[2] = {1.0, 0.5};
    hunting_hopf_list *h;
    assert_ok(hunting_hopf_find(s, 1, 0.5, 20.0, x0, NULL, &h));
    hunting_options *o;
    assert_ok(hunting_options_create(&o, HUNTING_ANALYSIS_CYCLES));
    assert_ok(hunting_options_set_double(o, HUNTING_CYCLES_OPT_PMAX, 3.0));
    assert_ok(hunting_options_set_int(o, HUNTING_CYCLES_OPT_NTST, 20));
    struct prog p;
    /* uncancelled: the last count told is the branch's */
    prog_init(&p, HUNTING_ANALYSIS_CYCLES, 0);
    assert_ok(hunting_options_set_progress(o, progress, &p));
    hunting_cycle_branch *b;
    assert_ok(hunting_cycles_from_hopf(s, 1, h, 0, o, &b));
    size_t full = hunting_cycle_count(b);
    assert_true(full > 8);
    assert_int_equal(p.last, full);
    assert_true(p.monotonic && p.fraction_ok);
    hunting_cycle_branch_free(b);
    /* cancelled after k points: exactly those */
    for (size_t k = 2; k <= 6; k += 4) {
        prog_init(&p, HUNTING_ANALYSIS_CYCLES, k);
        b = NULL;
        assert_status(hunting_cycles_from_hopf(s, 1, h, 0, o, &b), HUNTING_ECANCELLED);
        assert_non_null(b);
        assert_int_equal(hunting_cycle_count(b), k);
        assert_int_equal(p.last, k);
        assert_int_equal(hunting_last_callback_status(), 7);
        int reason;
        assert_ok(hunting_cycle_stop_reason(b, &reason));
        assert_int_equal(reason, HUNTING_CYCLE_STOP_CANCELLED);
        long long rhs;
        assert_ok(hunting_cycle_evaluations(b, &rhs, NULL, NULL));
        assert_true(rhs > 0);
        hunting_cycle_branch_free(b);
    }
    /* options of another analysis are refused */
    hunting_options *wrong;
    assert_ok(hunting_options_create(&wrong, HUNTING_ANALYSIS_HOPF));
    b = NULL;
    assert_status(hunting_cycles_from_hopf(s, 1, h, 0, wrong, &b), HUNTING_EINVAL);
    assert_null(b);
    hunting_options_free(wrong);
    hunting_options_free(o);
    hunting_hopf_list_free(h);
    hunting_system_free(s);
}

static void test_cancel_hopf_and_curve(void **state)
{
    (void)state;
    struct counts c;
    hunting_system *s = counting_brusselator(&c, 1);
    const double x0[2] = {1.0, 0.5};
    struct prog p;
    /* the Hopf search, cancelled after 3 points of the equilibrium branch,
     * before the Hopf point at B = 2: an empty list comes back */
    hunting_options *ho;
    assert_ok(hunting_options_create(&ho, HUNTING_ANALYSIS_HOPF));
    assert_ok(hunting_options_set_int(ho, HUNTING_HOPF_OPT_NGRID, 100));
    prog_init(&p, HUNTING_ANALYSIS_HOPF, 3);
    assert_ok(hunting_options_set_progress(ho, progress, &p));
    hunting_hopf_list *h = NULL;
    assert_status(hunting_hopf_find(s, 1, 0.5, 20.0, x0, ho, &h), HUNTING_ECANCELLED);
    assert_non_null(h);
    assert_int_equal(hunting_hopf_count(h), 0);
    assert_int_equal(p.last, 3);
    assert_true(p.last_fraction > 0.0 && p.last_fraction < 0.1);
    hunting_hopf_list_free(h);
    /* uncancelled: fraction reaches 1 */
    prog_init(&p, HUNTING_ANALYSIS_HOPF, 0);
    assert_ok(hunting_hopf_find(s, 1, 0.5, 20.0, x0, ho, &h));
    assert_int_equal(hunting_hopf_count(h), 1);
    assert_true(p.last_fraction == 1.0 && p.monotonic && p.fraction_ok);
    hunting_hopf_list_free(h);
    hunting_options_free(ho);

    /* the Hopf curve in (B, A) from A = 1 to 3 */
    hunting_options *o;
    hunting_curve *cv = NULL;
    assert_ok(hunting_options_create(&o, HUNTING_ANALYSIS_HOPF_CURVE));
    prog_init(&p, HUNTING_ANALYSIS_HOPF_CURVE, 0);
    assert_ok(hunting_options_set_progress(o, progress, &p));
    assert_ok(hunting_hopf_curve(s, 1, 0, 0.5, 20.0, x0, 1.0, 3.0, o, &cv));
    size_t full = hunting_curve_count(cv);
    assert_true(full > 10);
    assert_int_equal(p.last, full);
    hunting_curve_free(cv);
    prog_init(&p, HUNTING_ANALYSIS_HOPF_CURVE, 4);
    cv = NULL;
    assert_status(hunting_hopf_curve(s, 1, 0, 0.5, 20.0, x0, 1.0, 3.0, o, &cv), HUNTING_ECANCELLED);
    assert_non_null(cv);
    assert_int_equal(hunting_curve_count(cv), 4);
    assert_int_equal(hunting_last_callback_status(), 7);
    for (size_t i = 0; i < 4; i++) {
        double B, A;
        assert_ok(hunting_curve_point(cv, i, &B, &A, NULL, NULL, NULL, NULL));
        assert_close(B, 1.0 + A * A, 1e-10);
    }
    hunting_curve_free(cv);
    hunting_options_free(o);
    hunting_system_free(s);
}

static void test_cancel_map(void **state)
{
    (void)state;
    const double x0[2] = {1.0, 0.5};
    struct counts c;
    hunting_system *s = counting_brusselator(&c, 1);
    hunting_options *o = map_options(4, 3);
    for (long long threads = 1; threads <= 2; threads++) {
        struct prog p;
        assert_ok(hunting_options_set_int(o, HUNTING_MAP_OPT_THREADS, threads));
        prog_init(&p, HUNTING_ANALYSIS_MAP, 5);
        assert_ok(hunting_options_set_progress(o, progress, &p));
        hunting_map_result *m = NULL;
        assert_status(hunting_map(s, 1, 0, 2, 0.5, 20.0, x0, o, &m), HUNTING_ECANCELLED);
        assert_non_null(m);
        assert_int_equal(p.last, 5);
        assert_true(p.monotonic && p.fraction_ok);
        assert_close(p.last_fraction, 5.0 / 12.0, 1e-15);
        size_t done = 0, cancelled = 0;
        for (size_t j = 0; j < 3; j++)
            for (size_t i = 0; i < 4; i++) {
                double A, B, l1;
                int st;
                assert_ok(hunting_map_cell(m, i, j, &A, NULL, &B, &l1, &st));
                if (st == HUNTING_ECANCELLED) {
                    cancelled++;
                    assert_true(isnan(B) && isnan(l1));
                } else {
                    done++;
                    assert_int_equal(st, HUNTING_OK);
                    assert_close(B, 1.0 + A * A, 1e-10);
                }
            }
        assert_int_equal(done, 5);
        assert_int_equal(cancelled, 7);
        if (threads == 1) {
            /* one thread: the first five cells in grid order */
            int st;
            assert_ok(hunting_map_cell(m, 0, 1, NULL, NULL, NULL, NULL, &st));
            assert_int_equal(st, HUNTING_OK);
            assert_ok(hunting_map_cell(m, 1, 1, NULL, NULL, NULL, NULL, &st));
            assert_int_equal(st, HUNTING_ECANCELLED);
        }
        hunting_map_result_free(m);
        /* no cancel: every cell, the callback told of all */
        prog_init(&p, HUNTING_ANALYSIS_MAP, 0);
        assert_ok(hunting_map(s, 1, 0, 2, 0.5, 20.0, x0, o, &m));
        assert_int_equal(p.last, 12);
        assert_true(p.last_fraction == 1.0);
        hunting_map_result_free(m);
    }
    /* the grid must be set: p2_min > p2_max */
    assert_ok(hunting_options_set_double(o, HUNTING_MAP_OPT_P2_MIN, 2.0));
    hunting_map_result *m = NULL;
    assert_status(hunting_map(s, 1, 0, 2, 0.5, 20.0, x0, o, &m), HUNTING_ERANGE);
    assert_null(m);
    hunting_options_free(o);
    hunting_system_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_metadata_complete),
        cmocka_unit_test(test_enums_match_names),
        cmocka_unit_test(test_set_get_round_trip_and_errors),
        cmocka_unit_test(test_null_and_copy_and_wheelset),
        cmocka_unit_test(test_evaluation_counters),
        cmocka_unit_test(test_cancel_cycles),
        cmocka_unit_test(test_cancel_hopf_and_curve),
        cmocka_unit_test(test_cancel_map),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
