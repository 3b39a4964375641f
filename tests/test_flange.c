/* Tests of the flange-force laws (include/hunting/flange.h). */
#include <string.h>

#include "hunting/error.h"
#include "hunting/flange.h"
#include "models/models.h"
#include "testutil.h"

/* The kind of f through the 1.0 accessor (status and value apart). */
static int flange_kind_of(const hunting_flange *f)
{
    int kind = -1;
    assert_ok(hunting_flange_kind(f, &kind));
    return kind;
}

static double ft(const hunting_flange *f, double y, int k)
{
    double d[4];
    assert_ok(hunting_flange_eval(f, y, d));
    return d[k];
}

/* Compare analytic d[k+1] with the central difference of d[k], k = 0..2, with
 * tolerance rtol * scale[k+1] (scale = typical magnitude of that derivative). */
static void check_fd(const hunting_flange *f, double y, double h, const double scale[4],
                     double rtol)
{
    double dp[4], dm[4], d0[4];
    assert_ok(hunting_flange_eval(f, y + h, dp));
    assert_ok(hunting_flange_eval(f, y - h, dm));
    assert_ok(hunting_flange_eval(f, y, d0));
    for (int k = 0; k < 3; k++) {
        double fd = (dp[k] - dm[k]) / (2.0 * h);
        if (!(fabs(fd - d0[k + 1]) <= rtol * scale[k + 1]))
            fail_msg("%s: y = %g, d[%d] = %.17g, central difference of d[%d] = %.17g (scale %g)",
                     hunting_flange_name(f), y, k + 1, d0[k + 1], k, fd, scale[k + 1]);
    }
}

/* Largest |d[k]| on a grid, per k. */
static void scales(const hunting_flange *f, double ylo, double yhi, double scale[4])
{
    for (int k = 0; k < 4; k++) scale[k] = 1e-300;
    for (int i = 0; i <= 2000; i++) {
        double d[4], y = ylo + (yhi - ylo) * i / 2000.0;
        assert_ok(hunting_flange_eval(f, y, d));
        for (int k = 0; k < 4; k++) scale[k] = fmax(scale[k], fabs(d[k]));
    }
}

static void test_exponential_values(void **state)
{
    (void)state;
    hunting_flange *f = NULL, *g = NULL;
    assert_ok(hunting_flange_create_exponential(&f, -3.906e-4, -1645.0));
    assert_ok(hunting_flange_create_by_name(&g, "exponential"));
    /* docs/model.md: 0.01 N at 2 mm, 203 N at 8 mm, 5.4 kN at 10 mm, 146 kN at 12 mm,
     * each to its printed precision (half a unit of the last printed digit). */
    assert_near(ft(f, 0.002, 0), 0.01, 0.005);
    assert_near(ft(f, 0.008, 0), 203.0, 0.5);
    assert_near(ft(f, 0.010, 0), 5.4e3, 50.0);
    assert_near(ft(f, 0.012, 0), 146e3, 500.0);
    /* and the closed form p1 e^{q1 y} - p1 e^{-q1 y} */
    const double ys[6] = {1e-4, 0.002, 0.005, 0.008, 0.010, 0.012};
    for (int i = 0; i < 6; i++) {
        double y = ys[i];
        double ref = -3.906e-4 * exp(-1645.0 * y) + 3.906e-4 * exp(1645.0 * y);
        assert_close(ft(f, y, 0), ref, 1e-12);
        assert_true(ft(g, y, 0) == ft(f, y, 0));
        /* odd symmetry: odd force and second derivative, even first and third */
        assert_close(ft(f, -y, 0), -ft(f, y, 0), 1e-15);
        assert_close(ft(f, -y, 1), ft(f, y, 1), 1e-15);
        assert_close(ft(f, -y, 2), -ft(f, y, 2), 1e-15);
        assert_close(ft(f, -y, 3), ft(f, y, 3), 1e-15);
    }
    assert_true(ft(f, 0.0, 0) == 0.0);
    /* linear stiffness 2 p1 q1 = 1.285 N/m (docs/model.md) */
    assert_close(ft(f, 0.0, 1), 2.0 * 3.906e-4 * 1645.0, 1e-15);
    assert_near(ft(f, 0.0, 1), 1.285, 5e-4);
    hunting_flange_free(f);
    hunting_flange_free(g);
}

static void test_derivatives_fd(void **state)
{
    (void)state;
    double sc[4];
    hunting_flange *f = NULL;

    /* exponential: relative check, no kinks */
    assert_ok(hunting_flange_create_exponential(&f, HUNTING_FLANGE_EXP_P1, HUNTING_FLANGE_EXP_Q1));
    const double ye[10] = {-0.012, -0.0095, -0.006, -0.002, -1e-4, 3e-4, 0.001, 0.004, 0.009, 0.0125};
    for (int i = 0; i < 10; i++) {
        double d[4];
        assert_ok(hunting_flange_eval(f, ye[i], d));
        double s[4] = {fabs(d[0]), fabs(d[1]), fabs(d[2]), fabs(d[3])};
        check_fd(f, ye[i], 1e-7, s, 1e-7);
    }
    hunting_flange_free(f);

    /* dead band: away from the kinks at +-delta */
    assert_ok(hunting_flange_create_deadband(&f, 9.1e-3, 14.6e6));
    scales(f, -0.02, 0.02, sc);
    sc[2] = sc[3] = 1.0; /* derivatives 2, 3 vanish: absolute check */
    const double yd[8] = {-0.015, -0.0092, -0.005, -1e-4, 0.0, 0.003, 0.0093, 0.0125};
    for (int i = 0; i < 8; i++) check_fd(f, yd[i], 1e-6 * 0.1, sc, 1e-9);
    hunting_flange_free(f);

    /* smooth dead band, default eps and a wider one */
    const double epss[2] = {HUNTING_FLANGE_SMOOTH_EPS, 2e-3};
    for (int e = 0; e < 2; e++) {
        assert_ok(hunting_flange_create_smooth_deadband(&f, 9.1e-3, 14.6e6, epss[e]));
        scales(f, -0.02, 0.02, sc);
        for (int i = 0; i <= 40; i++) {
            double y = -0.015 + 0.03 * i / 40.0 + 1.234e-5;
            check_fd(f, y, 1e-3 * epss[e], sc, 1e-6);
        }
        check_fd(f, 9.1e-3, 1e-3 * epss[e], sc, 1e-6); /* right at the band edge */
        hunting_flange_free(f);
    }

    /* none: everything zero */
    assert_ok(hunting_flange_create_none(&f));
    for (int i = 0; i < 10; i++) {
        double d[4] = {1, 1, 1, 1};
        assert_ok(hunting_flange_eval(f, ye[i], d));
        for (int k = 0; k < 4; k++) assert_true(d[k] == 0.0);
    }
    hunting_flange_free(f);
}

static void test_signs_by_hand(void **state)
{
    (void)state;
    /* Smooth dead band: outside the band the stiffness -> k0, the curvature is
     * positive just past +delta (stiffness growing) and the third derivative
     * changes sign across the edge. */
    hunting_flange *f = NULL;
    double d[4];
    assert_ok(hunting_flange_create_smooth_deadband(&f, 0.01, 1e6, 1e-3));
    assert_ok(hunting_flange_eval(f, 0.01, d));
    assert_close(d[1], 0.5e6, 1e-4); /* sig(0) = 1/2 (other side negligible) */
    assert_true(d[2] > 0.0);
    assert_close(d[2], 1e6 / 1e-3 * 0.25, 1e-4); /* sig'(0) = 1/4 */
    assert_near(d[3], 0.0, 1e-4 * 1e6 / 1e-6);   /* sig''(0) = 0 */
    assert_ok(hunting_flange_eval(f, 0.0105, d));
    assert_true(d[3] < 0.0);
    assert_ok(hunting_flange_eval(f, 0.0095, d));
    assert_true(d[3] > 0.0);
    assert_ok(hunting_flange_eval(f, -0.01, d));
    assert_true(d[2] < 0.0);
    hunting_flange_free(f);
}

static void test_smooth_limit_and_oddness(void **state)
{
    (void)state;
    const double delta = 9.1e-3, k0 = 14.6e6;
    hunting_flange *s = NULL, *db = NULL;
    assert_ok(hunting_flange_create_smooth_deadband(&s, delta, k0, 1e-6));
    assert_ok(hunting_flange_create_deadband(&db, delta, k0));
    assert_close(ft(s, 0.012, 0), k0 * (0.012 - delta), 1e-9);
    assert_close(ft(s, -0.012, 0), k0 * (-0.012 + delta), 1e-9);
    assert_close(ft(s, 0.012, 0), ft(db, 0.012, 0), 1e-9);
    assert_close(ft(s, 0.012, 1), k0, 1e-9);
    assert_near(ft(s, 0.005, 0), 0.0, 1e-9);
    assert_near(ft(s, 0.005, 1), 0.0, 1e-9);
    hunting_flange_free(s);

    /* exactly odd, any eps */
    assert_ok(hunting_flange_create_smooth_deadband(&s, delta, k0, HUNTING_FLANGE_SMOOTH_EPS));
    for (int i = 0; i <= 200; i++) {
        double y = 1e-4 * i + 3.3e-7, p[4], m[4];
        assert_ok(hunting_flange_eval(s, y, p));
        assert_ok(hunting_flange_eval(s, -y, m));
        assert_true(m[0] == -p[0]);
        assert_true(m[1] == p[1]);
        assert_true(m[2] == -p[2]);
        assert_true(m[3] == p[3]);
    }
    /* the dead band too */
    for (int i = 0; i <= 200; i++) {
        double y = 1e-4 * i + 3.3e-7;
        assert_true(ft(db, -y, 0) == -ft(db, y, 0));
        assert_true(ft(db, -y, 1) == ft(db, y, 1));
    }
    hunting_flange_free(s);
    hunting_flange_free(db);
}

static void test_deadband_edges(void **state)
{
    (void)state;
    hunting_flange *f = NULL;
    double d[4];
    assert_ok(hunting_flange_create_deadband(&f, 0.005, 2e6));
    assert_ok(hunting_flange_eval(f, 0.005, d));
    assert_true(d[0] == 0.0 && d[1] == 2e6 && d[2] == 0.0 && d[3] == 0.0);
    assert_ok(hunting_flange_eval(f, -0.005, d));
    assert_true(d[0] == 0.0 && d[1] == 2e6);
    assert_ok(hunting_flange_eval(f, 0.0049, d));
    assert_true(d[0] == 0.0 && d[1] == 0.0);
    assert_ok(hunting_flange_eval(f, 0.007, d));
    assert_close(d[0], 2e6 * 0.002, 1e-12);
    hunting_flange_free(f);
    /* delta = 0: a linear spring */
    assert_ok(hunting_flange_create_deadband(&f, 0.0, 3e5));
    assert_close(ft(f, 0.01, 0), 3e3, 1e-15);
    assert_close(ft(f, -0.01, 0), -3e3, 1e-15);
    assert_true(ft(f, 0.0, 1) == 3e5);
    hunting_flange_free(f);
}

static void test_restoring(void **state)
{
    (void)state;
    const char *laws[4] = {"exponential", "deadband", "smooth-deadband", "none"};
    for (int l = 0; l < 4; l++) {
        hunting_flange *f = NULL;
        assert_ok(hunting_flange_create_by_name(&f, laws[l]));
        for (int i = -500; i <= 500; i++) {
            double y = 1e-4 * i; /* +-50 mm */
            double F = ft(f, y, 0);
            if (!(F * y >= 0.0)) fail_msg("%s: Ft(%g) = %g is not restoring", laws[l], y, F);
            if (l != 3 && fabs(y) > 0.012) assert_true(F * y > 0.0);
        }
        hunting_flange_free(f);
    }
}

static void test_names_and_defaults(void **state)
{
    (void)state;
    const char *laws[4] = {"none", "exponential", "deadband", "smooth-deadband"};
    const int kinds[4] = {HUNTING_FLANGE_NONE, HUNTING_FLANGE_EXPONENTIAL, HUNTING_FLANGE_DEADBAND,
                          HUNTING_FLANGE_SMOOTH_DEADBAND};
    for (int l = 0; l < 4; l++) {
        hunting_flange *f = NULL, *g = NULL;
        assert_ok(hunting_flange_create_by_name(&f, laws[l]));
        assert_int_equal(flange_kind_of(f), kinds[l]);
        assert_string_equal(hunting_flange_name(f), laws[l]);
        assert_ok(hunting_flange_copy(&g, f));
        assert_ptr_not_equal(f, g);
        double before = ft(f, 0.011, 0);
        hunting_flange_free(f);
        assert_int_equal(flange_kind_of(g), kinds[l]);
        assert_string_equal(hunting_flange_name(g), laws[l]);
        assert_true(ft(g, 0.011, 0) == before);
        hunting_flange_free(g);
    }
    hunting_flange *f = NULL, *g = NULL;
    assert_ok(hunting_flange_create_by_name(&f, "deadband"));
    assert_close(ft(f, 0.012, 0), 14.6e6 * (0.012 - 9.1e-3), 1e-12);
    hunting_flange_free(f);
    assert_ok(hunting_flange_create_by_name(&f, "smooth-deadband"));
    assert_ok(hunting_flange_create_smooth_deadband(&g, 9.1e-3, 14.6e6, 0.5e-3));
    assert_true(ft(f, 0.0101, 0) == ft(g, 0.0101, 0));
    hunting_flange_free(f);
    hunting_flange_free(g);
}

static void test_bad_inputs(void **state)
{
    (void)state;
    hunting_flange *f = (hunting_flange *)&f; /* non-NULL sentinel */
    assert_status(hunting_flange_create_exponential(&f, NAN, -1645.0), HUNTING_ENONFINITE);
    assert_null(f);
    assert_status(hunting_flange_create_exponential(&f, -3.9e-4, INFINITY), HUNTING_ENONFINITE);
    assert_status(hunting_flange_create_exponential(&f, -3.9e-4, NAN), HUNTING_ENONFINITE);
    f = (hunting_flange *)&f;
    assert_status(hunting_flange_create_exponential(&f, 3.9e-4, -1645.0), HUNTING_ERANGE);
    assert_null(f);
    assert_status(hunting_flange_create_exponential(&f, -3.9e-4, 1645.0), HUNTING_ERANGE);
    assert_status(hunting_flange_create_exponential(&f, 0.0, -1645.0), HUNTING_ERANGE);
    assert_status(hunting_flange_create_exponential(&f, -3.9e-4, 0.0), HUNTING_ERANGE);
    assert_status(hunting_flange_create_exponential(&f, 0.0, 0.0), HUNTING_ERANGE);
    /* p1 q1 underflows to 0 but is positive: accepted */
    assert_ok(hunting_flange_create_exponential(&f, 1e-200, 1e-200));
    hunting_flange_free(f);

    assert_status(hunting_flange_create_deadband(&f, -1e-3, 1e6), HUNTING_ERANGE);
    assert_status(hunting_flange_create_deadband(&f, 1e-3, -1e6), HUNTING_ERANGE);
    assert_status(hunting_flange_create_deadband(&f, NAN, 1e6), HUNTING_ENONFINITE);
    assert_status(hunting_flange_create_deadband(&f, 1e-3, INFINITY), HUNTING_ENONFINITE);
    assert_status(hunting_flange_create_smooth_deadband(&f, -1e-3, 1e6, 1e-3), HUNTING_ERANGE);
    assert_status(hunting_flange_create_smooth_deadband(&f, 1e-3, -1e6, 1e-3), HUNTING_ERANGE);
    assert_status(hunting_flange_create_smooth_deadband(&f, 1e-3, 1e6, 0.0), HUNTING_ERANGE);
    assert_status(hunting_flange_create_smooth_deadband(&f, 1e-3, 1e6, -1e-3), HUNTING_ERANGE);
    assert_status(hunting_flange_create_smooth_deadband(&f, 1e-3, 1e6, NAN), HUNTING_ENONFINITE);
    assert_status(hunting_flange_create_smooth_deadband(&f, NAN, 1e6, 1e-3), HUNTING_ENONFINITE);
    assert_status(hunting_flange_create_smooth_deadband(&f, 1e-3, -INFINITY, 1e-3),
                  HUNTING_ENONFINITE);
    f = (hunting_flange *)&f;
    assert_status(hunting_flange_create_by_name(&f, "Exponential"), HUNTING_EUNKNOWN);
    assert_null(f);
    assert_status(hunting_flange_create_by_name(&f, "dead-band"), HUNTING_EUNKNOWN);
    assert_status(hunting_flange_create_by_name(&f, ""), HUNTING_EUNKNOWN);

    /* NULL */
    assert_status(hunting_flange_create_exponential(NULL, -1, -1), HUNTING_ENULL);
    assert_status(hunting_flange_create_deadband(NULL, 0, 0), HUNTING_ENULL);
    assert_status(hunting_flange_create_smooth_deadband(NULL, 0, 0, 1), HUNTING_ENULL);
    assert_status(hunting_flange_create_none(NULL), HUNTING_ENULL);
    assert_status(hunting_flange_create_by_name(NULL, "none"), HUNTING_ENULL);
    assert_status(hunting_flange_create_by_name(&f, NULL), HUNTING_ENULL);
    assert_status(hunting_flange_copy(NULL, f), HUNTING_ENULL);
    f = (hunting_flange *)&f;
    assert_status(hunting_flange_copy(&f, NULL), HUNTING_ENULL);
    assert_null(f);
    double d[4] = {7, 7, 7, 7};
    assert_status(hunting_flange_eval(NULL, 0.0, d), HUNTING_ENULL);
    assert_ok(hunting_flange_create_none(&f));
    assert_status(hunting_flange_eval(f, 0.0, NULL), HUNTING_ENULL);
    assert_status(hunting_flange_eval(f, NAN, d), HUNTING_ENONFINITE);
    assert_status(hunting_flange_eval(f, INFINITY, d), HUNTING_ENONFINITE);
    assert_true(d[0] == 7.0);
    hunting_flange_free(f);
    int kind = -1;
    assert_status(hunting_flange_kind(NULL, &kind), HUNTING_ENULL);
    assert_int_equal(kind, -1);
    assert_ok(hunting_flange_create_none(&f));
    assert_status(hunting_flange_kind(f, NULL), HUNTING_ENULL);
    hunting_flange_free(f);
    assert_null(hunting_flange_name(NULL));
    hunting_flange_free(NULL);
}

static void test_overflow(void **state)
{
    (void)state;
    hunting_flange *f = NULL;
    assert_ok(hunting_flange_create_by_name(&f, "exponential"));
    double d[4] = {7, 7, 7, 7};
    assert_status(hunting_flange_eval(f, 1.0, d), HUNTING_ERANGE);
    assert_non_null(strstr(hunting_last_error(), "overflows at y = 1"));
    assert_true(d[0] == 7.0); /* output untouched on failure */
    assert_status(hunting_flange_eval(f, -1.0, d), HUNTING_ERANGE);
    /* the unchecked fast path returns the overflowed value (documented) */
    hx_flange_eval4(f, 1.0, d);
    assert_true(isinf(d[0]) && d[0] > 0.0);
    /* just below the overflow threshold it is still fine */
    assert_ok(hunting_flange_eval(f, 0.4, d));
    hunting_flange_free(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exponential_values),
        cmocka_unit_test(test_derivatives_fd),
        cmocka_unit_test(test_signs_by_hand),
        cmocka_unit_test(test_smooth_limit_and_oddness),
        cmocka_unit_test(test_deadband_edges),
        cmocka_unit_test(test_restoring),
        cmocka_unit_test(test_names_and_defaults),
        cmocka_unit_test(test_bad_inputs),
        cmocka_unit_test(test_overflow),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
