/* Tests of the vehicle parameter set (include/hunting/vehicle.h). */
#include <float.h>
#include <string.h>

#include "hunting/error.h"
#include "hunting/vehicle.h"
#include "models/models.h"
#include "testutil.h"

/* The number of parameters vehicle.h documents (hunting_vehicle_param_count). */
#define NVP 10

/* Table 1 of the paper, written out independently of the library. */
static const double table1[NVP] = {
    1780.0, 967.0, 0.43, 0.7465, 1.0, 2e6, 2e6, 1.5e6, 1.5e6, 7e4};
static const char *const names[NVP] = {
    "m", "J", "r0", "b", "b1", "K1x", "K1y", "f11", "f22", "W"};
/* 1: must be > 0; 0: must be >= 0 (vehicle.h). */
static const int strictly_positive[NVP] = {1, 1, 1, 1, 0, 0, 0, 1, 1, 0};

static void test_defaults(void **state)
{
    (void)state;
    hunting_vehicle *v = NULL;
    assert_ok(hunting_vehicle_create(&v));
    assert_non_null(v);
    const double *vals = hx_vehicle_values(v);
    for (int i = 0; i < NVP; i++) {
        double x = -1.0, def = -1.0;
        assert_ok(hunting_vehicle_get(v, i, &x));
        assert_true(x == table1[i]);
        assert_true(vals[i] == table1[i]);
        assert_ok(hunting_vehicle_param_default(i, &def));
        assert_true(def == table1[i]);
        assert_ok(hunting_vehicle_get_by_name(v, names[i], &x));
        assert_true(x == table1[i]);
    }
    hunting_vehicle_free(v);
}

static void test_set_get_roundtrip(void **state)
{
    (void)state;
    hunting_vehicle *v = NULL;
    assert_ok(hunting_vehicle_create(&v));
    for (int i = 0; i < NVP; i++) {
        double x = 0.0, want = 1.5 * table1[i] + 0.125;
        assert_ok(hunting_vehicle_set(v, i, want));
        assert_ok(hunting_vehicle_get_by_name(v, names[i], &x));
        assert_true(x == want);
        want = 0.75 * table1[i];
        assert_ok(hunting_vehicle_set_by_name(v, names[i], want));
        assert_ok(hunting_vehicle_get(v, i, &x));
        assert_true(x == want);
        assert_true(hx_vehicle_values(v)[i] == want);
        /* the other parameters are untouched */
        for (int j = i + 1; j < NVP; j++) {
            assert_ok(hunting_vehicle_get(v, j, &x));
            assert_true(x == table1[j]);
        }
    }
    hunting_vehicle_free(v);
}

static void expect_unchanged(const hunting_vehicle *v, int param, double old)
{
    double x = 0.0;
    assert_ok(hunting_vehicle_get(v, param, &x));
    assert_true(x == old);
}

static void test_rejects_bad_values(void **state)
{
    (void)state;
    hunting_vehicle *v = NULL;
    assert_ok(hunting_vehicle_create(&v));
    const double nonfinite[3] = {NAN, INFINITY, -INFINITY};
    for (int i = 0; i < NVP; i++) {
        double old = table1[i];
        for (int k = 0; k < 3; k++) {
            assert_status(hunting_vehicle_set(v, i, nonfinite[k]), HUNTING_ENONFINITE);
            assert_non_null(strstr(hunting_last_error(), names[i]));
            expect_unchanged(v, i, old);
            assert_status(hunting_vehicle_set_by_name(v, names[i], nonfinite[k]),
                          HUNTING_ENONFINITE);
            expect_unchanged(v, i, old);
            assert_status(hx_vehicle_check("test", i, nonfinite[k]), HUNTING_ENONFINITE);
        }
        assert_status(hunting_vehicle_set(v, i, -1.0), HUNTING_ERANGE);
        assert_non_null(strstr(hunting_last_error(), names[i]));
        expect_unchanged(v, i, old);
        assert_status(hunting_vehicle_set_by_name(v, names[i], -1e-300), HUNTING_ERANGE);
        expect_unchanged(v, i, old);
        assert_status(hx_vehicle_check("test", i, -1.0), HUNTING_ERANGE);
        if (strictly_positive[i]) {
            assert_status(hunting_vehicle_set(v, i, 0.0), HUNTING_ERANGE);
            expect_unchanged(v, i, old);
            assert_ok(hunting_vehicle_set(v, i, DBL_MIN));
            expect_unchanged(v, i, DBL_MIN);
        } else {
            assert_ok(hunting_vehicle_set(v, i, 0.0));
            expect_unchanged(v, i, 0.0);
        }
        assert_ok(hunting_vehicle_set(v, i, 1e12)); /* large finite values are allowed */
        assert_ok(hx_vehicle_check("test", i, old));
        assert_ok(hunting_vehicle_set(v, i, old));
    }
    /* the message names parameter and value */
    assert_status(hunting_vehicle_set(v, HUNTING_VEHICLE_M, -1.0), HUNTING_ERANGE);
    assert_non_null(strstr(hunting_last_error(), "m = -1 must be > 0"));
    assert_status(hunting_vehicle_set(v, HUNTING_VEHICLE_W, -2.0), HUNTING_ERANGE);
    assert_non_null(strstr(hunting_last_error(), "W = -2 must be >= 0"));
    hunting_vehicle_free(v);
}

static void test_bounds(void **state)
{
    (void)state;
    for (int i = 0; i < NVP; i++) {
        double lo = -1.0, hi = -1.0;
        int excl = -1;
        assert_ok(hunting_vehicle_param_bounds(i, &lo, &excl, &hi));
        assert_true(lo == 0.0);
        assert_int_equal(excl, strictly_positive[i]);
        assert_true(hi >= 1e12);
        assert_true(table1[i] <= hi);
        assert_ok(hunting_vehicle_param_bounds(i, NULL, NULL, NULL));
    }
}

static void test_bad_enum(void **state)
{
    (void)state;
    hunting_vehicle *v = NULL;
    assert_ok(hunting_vehicle_create(&v));
    double x = 0.0, lo;
    const int bad[3] = {-1, NVP, 1000};
    for (int k = 0; k < 3; k++) {
        assert_status(hunting_vehicle_set(v, bad[k], 1.0), HUNTING_EINVAL);
        assert_status(hunting_vehicle_get(v, bad[k], &x), HUNTING_EINVAL);
        assert_status(hunting_vehicle_param_bounds(bad[k], &lo, NULL, NULL), HUNTING_EINVAL);
        assert_status(hunting_vehicle_param_default(bad[k], &x), HUNTING_EINVAL);
        assert_status(hx_vehicle_check("test", bad[k], 1.0), HUNTING_EINVAL);
        assert_null(hunting_vehicle_param_name(bad[k]));
    }
    for (int i = 0; i < NVP; i++) expect_unchanged(v, i, table1[i]);
    hunting_vehicle_free(v);
}

static void test_unknown_name(void **state)
{
    (void)state;
    hunting_vehicle *v = NULL;
    assert_ok(hunting_vehicle_create(&v));
    double x = 0.0;
    int p = -7;
    const char *bad[4] = {"M", "k1x", "", "mass"};
    for (int k = 0; k < 4; k++) {
        assert_status(hunting_vehicle_set_by_name(v, bad[k], 1.0), HUNTING_EUNKNOWN);
        assert_status(hunting_vehicle_get_by_name(v, bad[k], &x), HUNTING_EUNKNOWN);
        assert_status(hunting_vehicle_param_from_name(bad[k], &p), HUNTING_EUNKNOWN);
        assert_int_equal(p, -7);
    }
    for (int i = 0; i < NVP; i++) expect_unchanged(v, i, table1[i]);
    hunting_vehicle_free(v);
}

static void test_null_pointers(void **state)
{
    (void)state;
    hunting_vehicle *v = NULL, *w = (hunting_vehicle *)&v; /* non-NULL sentinel */
    double x;
    int p;
    assert_status(hunting_vehicle_create(NULL), HUNTING_ENULL);
    assert_ok(hunting_vehicle_create(&v));
    assert_status(hunting_vehicle_copy(NULL, v), HUNTING_ENULL);
    assert_status(hunting_vehicle_copy(&w, NULL), HUNTING_ENULL);
    assert_null(w);
    assert_status(hunting_vehicle_set(NULL, 0, 1.0), HUNTING_ENULL);
    assert_status(hunting_vehicle_get(NULL, 0, &x), HUNTING_ENULL);
    assert_status(hunting_vehicle_get(v, 0, NULL), HUNTING_ENULL);
    assert_status(hunting_vehicle_set_by_name(NULL, "m", 1.0), HUNTING_ENULL);
    assert_status(hunting_vehicle_set_by_name(v, NULL, 1.0), HUNTING_ENULL);
    assert_status(hunting_vehicle_get_by_name(NULL, "m", &x), HUNTING_ENULL);
    assert_status(hunting_vehicle_get_by_name(v, NULL, &x), HUNTING_ENULL);
    assert_status(hunting_vehicle_get_by_name(v, "m", NULL), HUNTING_ENULL);
    assert_status(hunting_vehicle_param_from_name(NULL, &p), HUNTING_ENULL);
    assert_status(hunting_vehicle_param_from_name("m", NULL), HUNTING_ENULL);
    assert_status(hunting_vehicle_param_default(0, NULL), HUNTING_ENULL);
    expect_unchanged(v, 0, table1[0]);
    hunting_vehicle_free(v);
    hunting_vehicle_free(NULL);
}

static void test_copy_independent(void **state)
{
    (void)state;
    hunting_vehicle *a = NULL, *b = NULL;
    assert_ok(hunting_vehicle_create(&a));
    assert_ok(hunting_vehicle_set(a, HUNTING_VEHICLE_J, 1234.5));
    assert_ok(hunting_vehicle_copy(&b, a));
    assert_non_null(b);
    assert_ptr_not_equal(a, b);
    expect_unchanged(b, HUNTING_VEHICLE_J, 1234.5);
    assert_ok(hunting_vehicle_set(a, HUNTING_VEHICLE_J, 999.0));
    expect_unchanged(b, HUNTING_VEHICLE_J, 1234.5);
    assert_ok(hunting_vehicle_set(b, HUNTING_VEHICLE_M, 2000.0));
    expect_unchanged(a, HUNTING_VEHICLE_M, table1[0]);
    hunting_vehicle_free(a);
    for (int i = 2; i < NVP; i++) expect_unchanged(b, i, table1[i]);
    hunting_vehicle_free(b);
}

static void test_names_roundtrip(void **state)
{
    (void)state;
    for (int i = 0; i < NVP; i++) {
        const char *nm = hunting_vehicle_param_name(i);
        assert_non_null(nm);
        assert_string_equal(nm, names[i]);
        int p = -1;
        assert_ok(hunting_vehicle_param_from_name(nm, &p));
        assert_int_equal(p, i);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_set_get_roundtrip),
        cmocka_unit_test(test_rejects_bad_values),
        cmocka_unit_test(test_bounds),
        cmocka_unit_test(test_bad_enum),
        cmocka_unit_test(test_unknown_name),
        cmocka_unit_test(test_null_pointers),
        cmocka_unit_test(test_copy_independent),
        cmocka_unit_test(test_names_roundtrip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
