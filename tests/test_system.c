/* The generic system interface: construction and validation, parameters,
 * callback failures, and the finite-difference fallback's documented
 * accuracy against analytic derivatives. */
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "oracles.h"
#include "hunting/hunting.h"

static int failing_rhs(const double *x, const double *p, double *f, void *user)
{
    (void)x;
    (void)p;
    (void)f;
    return *(int *)user;
}

static void test_create_and_validate(void **state)
{
    (void)state;
    hunting_system *s = NULL;
    const char *names[] = {"A", "B"}, *dup[] = {"A", "A"}, *empty[] = {"A", ""};
    double vals[] = {1.0, 2.0}, bad[] = {1.0, NAN};
    assert_status(hunting_system_create(NULL, 2, 2, names, vals, bru_rhs, NULL), HUNTING_ENULL);
    assert_status(hunting_system_create(&s, 0, 2, names, vals, bru_rhs, NULL), HUNTING_EDIM);
    assert_null(s);
    assert_status(hunting_system_create(&s, 2, 2, names, vals, NULL, NULL), HUNTING_ENULL);
    assert_status(hunting_system_create(&s, 2, 2, NULL, vals, bru_rhs, NULL), HUNTING_ENULL);
    assert_status(hunting_system_create(&s, 2, 2, dup, vals, bru_rhs, NULL), HUNTING_EINVAL);
    assert_status(hunting_system_create(&s, 2, 2, empty, vals, bru_rhs, NULL), HUNTING_EINVAL);
    assert_status(hunting_system_create(&s, 2, 2, names, bad, bru_rhs, NULL), HUNTING_ENONFINITE);
    assert_null(s);
    assert_ok(hunting_system_create(&s, 2, 0, NULL, NULL, bru_rhs, NULL));
    hunting_system_free(s);
    assert_ok(hunting_system_create(&s, 2, 2, names, vals, bru_rhs, NULL));
    assert_int_equal(hunting_system_dim(s), 2);
    assert_int_equal(hunting_system_nparams(s), 2);
    assert_int_equal(hunting_system_dim(NULL), 0);
    assert_null(hunting_system_param_name(s, 2));
    int has = -1;
    assert_ok(hunting_system_has_derivative(s, 1, &has));
    assert_int_equal(has, 0);
    assert_ok(hunting_system_set_jacobian(s, bru_jac));
    assert_ok(hunting_system_has_derivative(s, 1, &has));
    assert_int_equal(has, 1);
    has = -1;
    assert_status(hunting_system_has_derivative(s, 4, &has), HUNTING_EINVAL);
    assert_int_equal(has, -1);
    assert_status(hunting_system_has_derivative(s, 1, NULL), HUNTING_ENULL);
    assert_status(hunting_system_set_param(s, 0, INFINITY), HUNTING_ENONFINITE);
    assert_status(hunting_system_set_param(s, 5, 1.0), HUNTING_EINVAL);
    assert_status(hunting_system_set_param_by_name(s, "C", 1.0), HUNTING_EUNKNOWN);
    assert_ok(hunting_system_set_param_by_name(s, "B", 5.0));
    hunting_system *c;
    assert_ok(hunting_system_copy(&c, s));
    assert_ok(hunting_system_set_param(s, 1, 7.0));
    double v;
    assert_ok(hunting_system_get_param(c, 1, &v));
    assert_true(v == 5.0);
    assert_ok(hunting_system_has_derivative(c, 1, &has));
    assert_int_equal(has, 1);
    hunting_system_free(c);
    hunting_system_free(s);
    hunting_system_free(NULL);
}

static void test_callback_failure(void **state)
{
    (void)state;
    int code = -3;
    hunting_system *s;
    assert_ok(hunting_system_create(&s, 2, 0, NULL, NULL, failing_rhs, &code));
    double x[2] = {0, 0}, f[2], J[4], re[2], im[2];
    assert_status(hunting_system_rhs(s, x, f), HUNTING_ECALLBACK);
    assert_status(hunting_system_jacobian(s, x, J), HUNTING_ECALLBACK);
    assert_status(hunting_eigenvalues(s, x, re, im), HUNTING_ECALLBACK);
    assert_status(hunting_equilibrium_solve(s, x), HUNTING_ECALLBACK);
    code = 2; /* recoverable failures are reported as a failed iteration */
    assert_status(hunting_system_rhs(s, x, f), HUNTING_ECONVERGE);
    hunting_system_free(s);
    assert_status(hunting_system_rhs(NULL, x, f), HUNTING_ENULL);
}

static double urand(unsigned *seed, double lo, double hi)
{
    *seed = *seed * 1103515245u + 12345u;
    return lo + (hi - lo) * (double)((*seed >> 8) & 0xffffff) / (double)0xffffff;
}

/* The fallback against the analytic derivatives, for each level of supplied
 * derivatives; errors relative to the size of the exact result. */
static void test_fd_fallback_accuracy(void **state)
{
    (void)state;
    unsigned seed = 7u;
    const double pv[3][4] = {{0.3, 1.7, -0.8, 0.5}, {0.2, -0.6, 1.3, 0}, {2.0, 4.5, 0, 0}};
    double worst[3] = {0, 0, 0};
    for (int which = 0; which < 3; which++) {
        hunting_system *ex, *fd;
        assert_ok(oracle_make(&ex, which, 3, pv[which]));
        for (int order = 0; order <= 2; order++) {
            assert_ok(oracle_make(&fd, which, order, pv[which]));
            for (int r = 0; r < 10; r++) {
                double x[2], u[2], v[2], w[2];
                for (int i = 0; i < 2; i++) {
                    x[i] = urand(&seed, -1.5, 1.5);
                    u[i] = urand(&seed, -1, 1);
                    v[i] = urand(&seed, -1, 1);
                    w[i] = urand(&seed, -1, 1);
                }
                double a[4], b[4];
                assert_ok(hunting_system_jacobian(ex, x, a));
                assert_ok(hunting_system_jacobian(fd, x, b));
                double sa = 0, e = 0;
                for (int i = 0; i < 4; i++) sa = fmax(sa, fabs(a[i])), e = fmax(e, fabs(a[i] - b[i]));
                if (order == 0) worst[0] = fmax(worst[0], e / sa);
                /* B and C errors relative to the size of the tensors, so a
                 * result that happens to be near zero does not count as inexact */
                double e0[2] = {1, 0}, e1[2] = {0, 1}, sb = 0, sc = 0, t[2];
                const double *ev[2] = {e0, e1};
                for (int i = 0; i < 2; i++)
                    for (int j = 0; j < 2; j++) {
                        assert_ok(hunting_system_d2(ex, x, ev[i], ev[j], t));
                        sb = fmax(sb, fmax(fabs(t[0]), fabs(t[1])));
                        for (int k = 0; k < 2; k++) {
                            assert_ok(hunting_system_d3(ex, x, ev[i], ev[j], ev[k], t));
                            sc = fmax(sc, fmax(fabs(t[0]), fabs(t[1])));
                        }
                    }
                assert_ok(hunting_system_d2(ex, x, u, v, a));
                assert_ok(hunting_system_d2(fd, x, u, v, b));
                sa = sb;
                e = fmax(fabs(a[0] - b[0]), fabs(a[1] - b[1]));
                if (order <= 1) worst[1] = fmax(worst[1], e / sa);
                assert_ok(hunting_system_d3(ex, x, u, v, w, a));
                assert_ok(hunting_system_d3(fd, x, u, v, w, b));
                sa = sc;
                e = fmax(fabs(a[0] - b[0]), fabs(a[1] - b[1]));
                worst[2] = fmax(worst[2], e / sa);
            }
            hunting_system_free(fd);
        }
        hunting_system_free(ex);
    }
    print_message("worst relative errors: J %.2e  B %.2e  C %.2e\n", worst[0], worst[1], worst[2]);
    /* the bounds documented in system.h */
    assert_true(worst[0] < 1e-9);
    assert_true(worst[1] < 2e-6);
    assert_true(worst[2] < 5e-5);
}

static void test_eigenvalue_sweep_follows_moving_equilibrium(void **state)
{
    (void)state;
    hunting_system *s;
    double pv[2] = {2.0, 1.0};
    assert_ok(oracle_make(&s, ORACLE_BRUSSELATOR, 1, pv));
    double B[5] = {1.0, 2.0, 3.0, 5.0, 7.0}, xs[10], re[10], im[10], x0[2] = {1.9, 0.4};
    assert_ok(hunting_eigenvalue_sweep(s, 1, 5, B, x0, xs, re, im));
    for (int k = 0; k < 5; k++) {
        assert_close(xs[2 * k], 2.0, 1e-13);
        assert_close(xs[2 * k + 1], B[k] / 2.0, 1e-13);
        /* trace B - 1 - A^2 = B - 5, determinant A^2 = 4 */
        assert_near(re[2 * k] + re[2 * k + 1], B[k] - 5.0, 1e-12 * (1 + fabs(B[k])));
    }
    /* at B = 5 the pair is +-2i */
    assert_near(re[6], 0.0, 1e-13);
    assert_close(im[6], 2.0, 1e-13);
    assert_close(im[7], -2.0, 1e-13);
    assert_status(hunting_eigenvalue_sweep(s, 1, 0, B, x0, xs, re, im), HUNTING_EEMPTY);
    assert_status(hunting_eigenvalue_sweep(s, 3, 5, B, x0, xs, re, im), HUNTING_EINVAL);
    double Bn[2] = {1.0, NAN};
    assert_status(hunting_eigenvalue_sweep(s, 1, 2, Bn, x0, xs, re, im), HUNTING_ENONFINITE);
    assert_ok(hunting_equilibrium_follow(s, 1, 5, B, x0, xs));
    assert_close(xs[9], 3.5, 1e-13);
    hunting_system_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_create_and_validate),
        cmocka_unit_test(test_callback_failure),
        cmocka_unit_test(test_fd_fallback_accuracy),
        cmocka_unit_test(test_eigenvalue_sweep_follows_moving_equilibrium),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
