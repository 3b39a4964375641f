/* Time integration against the exact Stuart-Landau solution. */
#include <stdlib.h>

#include "testutil.h"
#include "oracles.h"
#include "hunting/hunting.h"

/* Exact solution of w' = (mu + i w0) w + (a + i b) w |w|^2 from (r0, 0):
 * R = |w|^2 = mu / (-a + C e^{-2 mu t}), C = mu / r0^2 + a, and
 * arg w = w0 t + b int R = w0 t - (b / (2a)) ln((-a e^{2 mu t} + C) / (C - a)). */
static void sl_exact(const double *pv, double r0, double t, double *x)
{
    double mu = pv[0], w0 = pv[1], a = pv[2], b = pv[3];
    double C = mu / (r0 * r0) + a;
    double R = mu / (-a + C * exp(-2 * mu * t));
    double th = w0 * t - b / (2 * a) * log((-a * exp(2 * mu * t) + C) / (C - a));
    x[0] = sqrt(R) * cos(th);
    x[1] = sqrt(R) * sin(th);
}

static void test_stuart_landau_exact(void **state)
{
    (void)state;
    double pv[4] = {0.5, 2.0, -1.0, 0.7}, x0[2] = {0.1, 0.0}, x[2], xe[2];
    hunting_system *s;
    assert_ok(oracle_make(&s, ORACLE_STUART_LANDAU, 0, pv));
    hunting_trajectory *tr;
    assert_ok(hunting_integrate(s, x0, 0.0, 20.0, 1e-11, 1e-13, 0, &tr));
    size_t n = hunting_trajectory_count(tr);
    assert_true(n > 10);
    double t;
    assert_ok(hunting_trajectory_point(tr, n - 1, &t, x));
    assert_true(t == 20.0);
    sl_exact(pv, 0.1, 20.0, xe);
    assert_near(x[0], xe[0], 1e-8);
    assert_near(x[1], xe[1], 1e-8);
    /* approaching the limit cycle |w|^2 = -mu / a (1e-7 away at t = 20) */
    assert_close(x[0] * x[0] + x[1] * x[1], xe[0] * xe[0] + xe[1] * xe[1], 1e-9);
    assert_near(x[0] * x[0] + x[1] * x[1], 0.5, 2e-7);
    /* dense output between steps (cubic Hermite: third order) */
    double worst = 0;
    for (int k = 1; k < 200; k++) {
        double tk = 0.1 * k + 0.0371;
        assert_ok(hunting_trajectory_eval(tr, tk, x));
        sl_exact(pv, 0.1, tk, xe);
        worst = fmax(worst, fmax(fabs(x[0] - xe[0]), fabs(x[1] - xe[1])));
    }
    print_message("dense output: max error %.2e over %zu steps\n", worst, n - 1);
    assert_true(worst < 1e-5);
    assert_status(hunting_trajectory_eval(tr, 20.5, x), HUNTING_ERANGE);
    assert_status(hunting_trajectory_point(tr, n, &t, x), HUNTING_EINVAL);
    hunting_trajectory_free(tr);
    hunting_system_free(s);
}

static void test_error_follows_tolerance(void **state)
{
    /* a tolerance 1000 times smaller gives an error over 100 times smaller */
    (void)state;
    double pv[4] = {0.5, 2.0, -1.0, 0.7}, x0[2] = {0.1, 0.0}, x[2], xe[2], err[2];
    hunting_system *s;
    assert_ok(oracle_make(&s, ORACLE_STUART_LANDAU, 0, pv));
    const double tols[2] = {1e-6, 1e-9};
    for (int k = 0; k < 2; k++) {
        hunting_trajectory *tr;
        assert_ok(hunting_integrate(s, x0, 0.0, 5.0, tols[k], tols[k] * 1e-2, 0, &tr));
        assert_ok(hunting_trajectory_point(tr, hunting_trajectory_count(tr) - 1, NULL, x));
        sl_exact(pv, 0.1, 5.0, xe);
        err[k] = hypot(x[0] - xe[0], x[1] - xe[1]);
        hunting_trajectory_free(tr);
    }
    assert_true(err[1] < err[0] * 1e-2);
    assert_true(err[0] < 1e-4);
    hunting_system_free(s);
}

static void test_bad_input_and_partial(void **state)
{
    (void)state;
    double pv[4] = {0.5, 2.0, -1.0, 0.7}, x0[2] = {0.1, 0.0}, bad[2] = {NAN, 0};
    hunting_system *s;
    hunting_trajectory *tr = NULL;
    assert_ok(oracle_make(&s, ORACLE_STUART_LANDAU, 0, pv));
    assert_status(hunting_integrate(s, x0, 1.0, 1.0, 1e-8, 1e-10, 0, &tr), HUNTING_ERANGE);
    assert_null(tr);
    assert_status(hunting_integrate(s, x0, 0.0, 1.0, 0.0, 1e-10, 0, &tr), HUNTING_ERANGE);
    assert_status(hunting_integrate(s, x0, 0.0, 1.0, 1e-8, -1.0, 0, &tr), HUNTING_ERANGE);
    assert_status(hunting_integrate(s, bad, 0.0, 1.0, 1e-8, 1e-10, 0, &tr), HUNTING_ENONFINITE);
    assert_status(hunting_integrate(s, x0, 0.0, INFINITY, 1e-8, 1e-10, 0, &tr), HUNTING_ENONFINITE);
    assert_status(hunting_integrate(NULL, x0, 0.0, 1.0, 1e-8, 1e-10, 0, &tr), HUNTING_ENULL);
    assert_null(tr);
    /* too few steps: a clear status and the part already computed */
    assert_status(hunting_integrate(s, x0, 0.0, 100.0, 1e-10, 1e-12, 5, &tr), HUNTING_ECONVERGE);
    assert_non_null(tr);
    assert_int_equal(hunting_trajectory_count(tr), 6);
    hunting_trajectory_free(tr);
    hunting_trajectory_free(NULL);
    assert_int_equal(hunting_trajectory_count(NULL), 0);
    hunting_system_free(s);
}

static void test_wheelset_decays_below_vh(void **state)
{
    (void)state;
    hunting_vehicle *veh;
    hunting_conicity *c;
    hunting_flange *f;
    hunting_system *s;
    assert_ok(hunting_vehicle_create(&veh));
    assert_ok(hunting_conicity_create_preset(&c, "lma-50k"));
    assert_ok(hunting_flange_create_by_name(&f, "exponential"));
    assert_ok(hunting_wheelset_create(&s, veh, c, f, 60.0)); /* V_H = 86.9 m/s */
    double x0[4] = {2e-3, 0, 0, 0}, x[4];
    hunting_trajectory *tr;
    assert_ok(hunting_integrate(s, x0, 0.0, 3.0, 1e-8, 1e-12, 0, &tr));
    assert_ok(hunting_trajectory_point(tr, hunting_trajectory_count(tr) - 1, NULL, x));
    assert_true(fabs(x[0]) < 1e-4);
    hunting_trajectory_free(tr);
    hunting_system_free(s);
    hunting_flange_free(f);
    hunting_conicity_free(c);
    hunting_vehicle_free(veh);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_stuart_landau_exact),
        cmocka_unit_test(test_error_follows_tolerance),
        cmocka_unit_test(test_bad_input_and_partial),
        cmocka_unit_test(test_wheelset_decays_below_vh),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
