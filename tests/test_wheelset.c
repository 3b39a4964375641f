/* The wheelset's analytic Jacobian, B and C against central differences of
 * the next-lower analytic derivative, at random states, for every conicity
 * model and flange law; parameter handling of the built-in system. */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "hunting/hunting.h"

static double urand(unsigned *seed, double lo, double hi)
{
    *seed = *seed * 1103515245u + 12345u;
    return lo + (hi - lo) * (double)((*seed >> 8) & 0xffffff) / (double)0xffffff;
}

static hunting_conicity *make_conicity(int k)
{
    hunting_conicity *c = NULL;
    switch (k) {
    case 0: assert_ok(hunting_conicity_create_constant(&c, 0.2)); break;
    case 1: assert_ok(hunting_conicity_create_preset(&c, "lma-50k")); break;
    case 2: assert_ok(hunting_conicity_create_preset(&c, "lma-100k")); break;
    case 3: assert_ok(hunting_conicity_create_preset(&c, "lma-200k")); break;
    default: {
        /* a spline through a smooth conicity curve */
        double y[41], l[41];
        for (int i = 0; i < 41; i++) {
            y[i] = -20.0 + i;
            l[i] = 0.1 + 0.3 * exp(-(y[i] - 3) * (y[i] - 3) / 40.0);
        }
        assert_ok(hunting_conicity_create_spline(&c, 41, y, l, HUNTING_EXTRAPOLATE_LINEAR));
    }
    }
    return c;
}

static hunting_flange *make_flange(int k)
{
    static const char *names[] = {"exponential", "deadband", "smooth-deadband", "none"};
    hunting_flange *f = NULL;
    assert_ok(hunting_flange_create_by_name(&f, names[k]));
    return f;
}

static double max_abs(const double *a, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
    return m;
}

static void check_derivatives_at(const hunting_system *s, const double *x, unsigned *seed)
{
    const size_t n = 4;
    double J[16], Jp[16], Jm[16], xp[4], xm[4], fp[4], fm[4];
    assert_ok(hunting_system_jacobian(s, x, J));
    /* Jacobian vs central differences of f */
    for (size_t j = 0; j < n; j++) {
        double h = 1e-7 * (j == 0 ? 1e-2 : 1.0);
        memcpy(xp, x, sizeof xp);
        memcpy(xm, x, sizeof xm);
        xp[j] += h;
        xm[j] -= h;
        assert_ok(hunting_system_rhs(s, xp, fp));
        assert_ok(hunting_system_rhs(s, xm, fm));
        double col[4], ref[4];
        for (size_t i = 0; i < n; i++) col[i] = J[i + n * j], ref[i] = (fp[i] - fm[i]) / (2 * h);
        double scale = max_abs(J, 16);
        for (size_t i = 0; i < n; i++) assert_near(col[i], ref[i], 1e-6 * scale);
    }
    /* B(u, v) vs differences of J along u; C(u, v, w) vs differences of B */
    double u[4], v[4], w[4];
    for (size_t i = 0; i < n; i++) {
        u[i] = urand(seed, -1, 1) * (i == 0 ? 1e-3 : 1e-2);
        v[i] = urand(seed, -1, 1) * (i == 0 ? 1e-3 : 1e-2);
        w[i] = urand(seed, -1, 1) * (i == 0 ? 1e-3 : 1e-2);
    }
    double b[4], bref[4], c[4], cref[4];
    assert_ok(hunting_system_d2(s, x, u, v, b));
    assert_ok(hunting_system_d3(s, x, u, v, w, c));
    /* Richardson-extrapolated central differences: error O(h^4) */
    for (size_t i = 0; i < n; i++) bref[i] = cref[i] = 0;
    const double hs[2] = {2e-3, 4e-3}, wt[2] = {4.0 / 3.0, -1.0 / 3.0};
    /* rounding in the differences: about eps * |J| |v| / h and eps * |B| / h */
    double noise_b = 0, noise_c = 0;
    for (int k = 0; k < 2; k++) {
        double h = hs[k], bp[4], bm[4];
        for (size_t i = 0; i < n; i++) xp[i] = x[i] + h * u[i], xm[i] = x[i] - h * u[i];
        assert_ok(hunting_system_jacobian(s, xp, Jp));
        assert_ok(hunting_system_jacobian(s, xm, Jm));
        for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < n; j++) bref[i] += wt[k] * (Jp[i + n * j] - Jm[i + n * j]) * v[j] / (2 * h);
        assert_ok(hunting_system_d2(s, xp, v, w, bp));
        assert_ok(hunting_system_d2(s, xm, v, w, bm));
        for (size_t i = 0; i < n; i++) cref[i] += wt[k] * (bp[i] - bm[i]) / (2 * h);
        double vn = fabs(v[0]) + fabs(v[1]) + fabs(v[2]) + fabs(v[3]);
        noise_b = fmax(noise_b, 8 * DBL_EPSILON * fmax(max_abs(Jp, 16), max_abs(Jm, 16)) * vn / h);
        noise_c = fmax(noise_c, 8 * DBL_EPSILON * fmax(max_abs(bp, 4), max_abs(bm, 4)) / h);
    }
    double sb = fmax(max_abs(bref, 4), 1e-300), sc = fmax(max_abs(cref, 4), 1e-300);
    for (size_t i = 0; i < n; i++) assert_near(b[i], bref[i], 1e-6 * sb + noise_b);
    for (size_t i = 0; i < n; i++) assert_near(c[i], cref[i], 1e-6 * sc + noise_c);
    /* symmetry of B and C */
    double b2[4], c2[4];
    assert_ok(hunting_system_d2(s, x, v, u, b2));
    assert_ok(hunting_system_d3(s, x, w, u, v, c2));
    for (size_t i = 0; i < n; i++) {
        assert_near(b2[i], b[i], 1e-12 * fmax(sb, max_abs(b, 4)));
        assert_near(c2[i], c[i], 1e-12 * fmax(sc, max_abs(c, 4)));
    }
}

static void test_analytic_derivatives(void **state)
{
    (void)state;
    unsigned seed = 12345u;
    hunting_vehicle *veh;
    assert_ok(hunting_vehicle_create(&veh));
    int checked = 0;
    for (int kc = 0; kc < 5; kc++)
        for (int kf = 0; kf < 4; kf++) {
            hunting_conicity *c = make_conicity(kc);
            hunting_flange *f = make_flange(kf);
            hunting_system *s;
            assert_ok(hunting_wheelset_create(&s, veh, c, f, 60.0));
            for (int r = 0; r < 6; r++) {
                double x[4];
                x[0] = urand(&seed, -11.5e-3, 11.5e-3);
                /* stay clear of the dead-band kinks, where no derivative exists */
                if (kf == 1 && fabs(fabs(x[0]) - HUNTING_FLANGE_DEADBAND_DELTA) < 2e-4) x[0] *= 0.5;
                x[1] = urand(&seed, -0.2, 0.2);
                x[2] = urand(&seed, -5e-3, 5e-3);
                x[3] = urand(&seed, -0.2, 0.2);
                check_derivatives_at(s, x, &seed);
                checked++;
            }
            hunting_system_free(s);
            hunting_flange_free(f);
            hunting_conicity_free(c);
        }
    assert_int_equal(checked, 120);
    hunting_vehicle_free(veh);
}

static void test_straight_running_equilibrium(void **state)
{
    (void)state;
    hunting_vehicle *veh;
    hunting_conicity *c;
    hunting_flange *f;
    hunting_system *s;
    assert_ok(hunting_vehicle_create(&veh));
    assert_ok(hunting_conicity_create_preset(&c, "lma-200k"));
    assert_ok(hunting_flange_create_by_name(&f, "exponential"));
    assert_ok(hunting_wheelset_create(&s, veh, c, f, 30.0));
    double x[4] = {0, 0, 0, 0}, fx[4];
    assert_ok(hunting_system_rhs(s, x, fx));
    for (int i = 0; i < 4; i++) assert_true(fx[i] == 0.0);
    /* a displaced start converges back to the straight-running state */
    double xe[4] = {1e-4, 0, -1e-5, 0};
    assert_ok(hunting_equilibrium_solve(s, xe));
    for (int i = 0; i < 4; i++) assert_near(xe[i], 0.0, 1e-14);
    /* below V_H the equilibrium is stable */
    double re[4], im[4];
    assert_ok(hunting_eigenvalues(s, x, re, im));
    assert_true(re[0] < 0);
    assert_true(re[0] >= re[1] && re[1] >= re[2] && re[2] >= re[3]);
    hunting_system_free(s);
    hunting_flange_free(f);
    hunting_conicity_free(c);
    hunting_vehicle_free(veh);
}

static void test_parameters(void **state)
{
    (void)state;
    hunting_vehicle *veh;
    hunting_conicity *c;
    hunting_flange *f;
    hunting_system *s = NULL, *s2 = NULL;
    assert_ok(hunting_vehicle_create(&veh));
    assert_ok(hunting_vehicle_set_by_name(veh, "K1x", 3e6));
    assert_ok(hunting_conicity_create_constant(&c, 0.1));
    assert_ok(hunting_flange_create_none(&f));
    assert_status(hunting_wheelset_create(&s, veh, c, f, 0.0), HUNTING_ERANGE);
    assert_null(s);
    assert_status(hunting_wheelset_create(&s, veh, c, f, -3.0), HUNTING_ERANGE);
    assert_status(hunting_wheelset_create(&s, veh, c, f, NAN), HUNTING_ENONFINITE);
    assert_status(hunting_wheelset_create(&s, NULL, c, f, 10.0), HUNTING_ENULL);
    assert_status(hunting_wheelset_create(&s, veh, NULL, f, 10.0), HUNTING_ENULL);
    assert_status(hunting_wheelset_create(&s, veh, c, NULL, 10.0), HUNTING_ENULL);
    assert_ok(hunting_wheelset_create(&s, veh, c, f, 10.0));
    /* the system owns copies: the caller's handles may go */
    hunting_vehicle_free(veh);
    hunting_conicity_free(c);
    hunting_flange_free(f);
    assert_int_equal(hunting_system_dim(s), 4);
    assert_int_equal(hunting_system_nparams(s), 12);
    assert_int_equal(hunting_wheelset_param_count(), 12);
    const char *names[] = {"v", "m", "J", "r0", "b", "b1", "K1x", "K1y", "f11", "f22", "W", "lam_scale"};
    for (size_t i = 0; i < 12; i++) {
        size_t k;
        assert_string_equal(hunting_system_param_name(s, i), names[i]);
        assert_string_equal(hunting_wheelset_param_name((int)i), names[i]);
        assert_ok(hunting_system_param_index(s, names[i], &k));
        assert_int_equal(k, i);
    }
    double val;
    assert_ok(hunting_system_get_param_by_name(s, "K1x", &val));
    assert_true(val == 3e6);
    assert_ok(hunting_system_get_param(s, HUNTING_WHEELSET_LAM_SCALE, &val));
    assert_true(val == 1.0);
    assert_status(hunting_system_set_param(s, HUNTING_WHEELSET_V, 0.0), HUNTING_ERANGE);
    assert_status(hunting_system_set_param(s, HUNTING_WHEELSET_M, -1.0), HUNTING_ERANGE);
    assert_status(hunting_system_set_param(s, HUNTING_WHEELSET_J, NAN), HUNTING_ENONFINITE);
    assert_status(hunting_system_set_param(s, HUNTING_WHEELSET_LAM_SCALE, -0.5), HUNTING_ERANGE);
    assert_status(hunting_system_set_param(s, 99, 1.0), HUNTING_EINVAL);
    assert_status(hunting_system_set_param_by_name(s, "mass", 1.0), HUNTING_EUNKNOWN);
    assert_ok(hunting_system_get_param(s, HUNTING_WHEELSET_M, &val));
    assert_true(val == 1780.0);
    /* lam_scale multiplies the conicity: 2 x 0.1 behaves as 0.2 */
    assert_ok(hunting_system_set_param(s, HUNTING_WHEELSET_LAM_SCALE, 2.0));
    assert_ok(hunting_system_copy(&s2, s));
    hunting_system_free(s);
    double x[4] = {1e-3, 0, 0, 0}, f2[4], f3[4];
    assert_ok(hunting_system_rhs(s2, x, f2));
    {
        hunting_vehicle *v2;
        hunting_conicity *c2;
        hunting_flange *fl2;
        hunting_system *s3;
        assert_ok(hunting_vehicle_create(&v2));
        assert_ok(hunting_vehicle_set_by_name(v2, "K1x", 3e6));
        assert_ok(hunting_conicity_create_constant(&c2, 0.2));
        assert_ok(hunting_flange_create_none(&fl2));
        assert_ok(hunting_wheelset_create(&s3, v2, c2, fl2, 10.0));
        assert_ok(hunting_system_rhs(s3, x, f3));
        for (int i = 0; i < 4; i++) assert_close(f2[i] + 1.0, f3[i] + 1.0, 1e-15);
        hunting_system_free(s3);
        hunting_vehicle_free(v2);
        hunting_conicity_free(c2);
        hunting_flange_free(fl2);
    }
    double xbad[4] = {NAN, 0, 0, 0};
    assert_status(hunting_system_rhs(s2, xbad, f2), HUNTING_ENONFINITE);
    /* the exponential flange force overflows far outside the flangeway */
    hunting_system_free(s2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_analytic_derivatives),
        cmocka_unit_test(test_straight_running_equilibrium),
        cmocka_unit_test(test_parameters),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
