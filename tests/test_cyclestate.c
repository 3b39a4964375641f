/* hunting_cycle_at_param (cyclestate.h): the cycle of a branch at a given
 * parameter value, against closed forms (Stuart-Landau radius, period and
 * multiplier; the two coexisting Bautin cycles, one unstable, one stable). */
#include "cycle_helpers.h"
#include "oracles.h"

#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Stuart-Landau, a = -0.8: |w|^2 = mu / 0.8, T = 2 pi / (w0 - b mu / a), the
 * non-trivial multiplier exp(-2 mu T), at values between branch points. */
static void test_stuart_landau_between_points(void **state)
{
    (void)state;
    double pv[4] = {-0.2, 1.3, -0.8, 0.6};
    hunting_system *s;
    assert_ok(oracle_make(&s, ORACLE_STUART_LANDAU, 3, pv));
    hunting_options *o = options(-1.0, 0.9);
    hunting_cycle_branch *b = branch_of(s, 0, -1.0, 1.0, NULL, o);
    size_t n = hunting_cycle_count(b), checked = 0;
    assert_true(n > 8);
    for (size_t i = 1; i + 1 < n; i += 3) {
        double pa, pb;
        assert_ok(hunting_cycle_point(b, i, &pa, NULL, NULL));
        assert_ok(hunting_cycle_point(b, i + 1, &pb, NULL, NULL));
        double mu = pa + 0.37 * (pb - pa), x[2], T, mmax, lo[2], hi[2];
        int stable = -1;
        assert_ok(hunting_cycle_at_param(s, 0, b, i, mu, o, x, &T, &stable, lo, hi, &mmax));
        assert_close(hypot(x[0], x[1]), sqrt(-mu / pv[2]), 1e-9);
        assert_close(hi[0], sqrt(-mu / pv[2]), 1e-7);
        assert_close(lo[1], -sqrt(-mu / pv[2]), 1e-7);
        assert_close(T, 2 * M_PI / (pv[1] - pv[3] * mu / pv[2]), 1e-9);
        assert_close(mmax, exp(-2 * mu * T), 1e-6);
        assert_int_equal(stable, 1);
        checked++;
    }
    assert_true(checked >= 3);
    hunting_cycle_branch_free(b);
    hunting_options_free(o);
    hunting_system_free(s);
}

/* Bautin (beta2 = 1, s = -1): between the fold beta1 = -1/4 and the Hopf
 * point 0 two cycles coexist, |w|^2 = (1 -+ sqrt(1 + 4 beta1)) / 2, the small
 * one unstable, the large one stable; period 2 pi.  Every branch interval
 * containing beta1 gives one of them, and both are found. */
static void test_bautin_two_cycles(void **state)
{
    (void)state;
    double pv[3] = {0, 1.0, -1.0}, beta1 = -0.1;
    double rs = sqrt((1 - sqrt(1 + 4 * beta1)) / 2), rl = sqrt((1 + sqrt(1 + 4 * beta1)) / 2);
    hunting_system *s;
    assert_ok(oracle_make(&s, ORACLE_BAUTIN, 3, pv));
    hunting_options *o = options(-1.0, 0.3);
    hunting_cycle_branch *b = branch_of(s, 0, -0.5, 0.5, NULL, o);
    size_t n = hunting_cycle_count(b);
    int small = 0, large = 0;
    for (size_t i = 0; i + 1 < n; i++) {
        double pa, pb, x[2], T, mmax;
        int stable = -1;
        assert_ok(hunting_cycle_point(b, i, &pa, NULL, NULL));
        assert_ok(hunting_cycle_point(b, i + 1, &pb, NULL, NULL));
        if (!(beta1 >= fmin(pa, pb) && beta1 <= fmax(pa, pb))) {
            assert_int_equal(hunting_cycle_at_param(s, 0, b, i, beta1, o, x, &T, &stable, NULL,
                                                    NULL, &mmax), HUNTING_ERANGE);
            continue;
        }
        assert_ok(hunting_cycle_at_param(s, 0, b, i, beta1, NULL, x, &T, &stable, NULL, NULL,
                                         &mmax));
        double r = hypot(x[0], x[1]);
        assert_close(T, 2 * M_PI, 1e-9);
        if (fabs(r - rs) < 1e-3) {
            assert_close(r, rs, 1e-9);
            assert_int_equal(stable, 0);
            assert_true(mmax > 1.0);
            small++;
        } else {
            assert_close(r, rl, 1e-9);
            assert_int_equal(stable, 1);
            assert_true(mmax < 1.0);
            large++;
        }
    }
    assert_int_equal(small, 1);
    assert_int_equal(large, 1);
    hunting_cycle_branch_free(b);
    hunting_options_free(o);
    hunting_system_free(s);
}

static void test_errors(void **state)
{
    (void)state;
    double pv[4] = {-0.2, 1.3, -0.8, 0.6}, x[2], pa;
    hunting_system *s;
    assert_ok(oracle_make(&s, ORACLE_STUART_LANDAU, 3, pv));
    hunting_options *o = options(-1.0, 0.5);
    hunting_cycle_branch *b = branch_of(s, 0, -1.0, 1.0, NULL, o);
    size_t n = hunting_cycle_count(b);
    assert_ok(hunting_cycle_point(b, 1, &pa, NULL, NULL));
    assert_int_equal(hunting_cycle_at_param(NULL, 0, b, 1, pa, o, x, NULL, NULL, NULL, NULL, NULL),
                     HUNTING_ENULL);
    assert_int_equal(hunting_cycle_at_param(s, 0, NULL, 1, pa, o, x, NULL, NULL, NULL, NULL, NULL),
                     HUNTING_ENULL);
    assert_int_equal(hunting_cycle_at_param(s, 0, b, n - 1, pa, o, x, NULL, NULL, NULL, NULL, NULL),
                     HUNTING_EINVAL);
    assert_int_equal(hunting_cycle_at_param(s, 9, b, 1, pa, o, x, NULL, NULL, NULL, NULL, NULL),
                     HUNTING_EINVAL);
    assert_int_equal(hunting_cycle_at_param(s, 0, b, 1, 0.7, o, x, NULL, NULL, NULL, NULL, NULL),
                     HUNTING_ERANGE);
    assert_int_equal(hunting_cycle_at_param(s, 0, b, 1, NAN, o, x, NULL, NULL, NULL, NULL, NULL),
                     HUNTING_ENONFINITE);
    /* at a branch point itself: that point's cycle */
    double T, Tb;
    assert_ok(hunting_cycle_point(b, 1, NULL, &Tb, NULL));
    assert_ok(hunting_cycle_at_param(s, 0, b, 1, pa, o, x, &T, NULL, NULL, NULL, NULL));
    assert_close(T, Tb, 1e-9);
    hunting_cycle_branch_free(b);
    hunting_options_free(o);
    hunting_system_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_stuart_landau_between_points),
        cmocka_unit_test(test_bautin_two_cycles),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
