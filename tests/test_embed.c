/* Embedding (since 1.0): user conicity and flange laws through callbacks,
 * the callback's own status, user data with a destructor shared by copies,
 * and the library's metadata (units, law and kind names).
 *
 * Oracles: the built-in laws.  A user law that computes the same function
 * (written out here from the published coefficients, not through the
 * library) must give the same Hopf speed and l1 as the built-in one: to
 * 1e-10 with analytic derivatives, and within the error the documented
 * finite-difference steps allow (conicity.h) when derivatives are left to
 * the library. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "hunting/hunting.h"
#include "testutil.h"

/* ------------------------------------------------------------ helpers */

/* V_H and l1 of the first Hopf point of the wheelset in [5, 200] m/s. */
static void first_hopf(const hunting_system *s, double *vh, double *l1)
{
    hunting_hopf_list *h = NULL;
    assert_ok(hunting_hopf_find(s, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, &h));
    assert_true(hunting_hopf_count(h) >= 1);
    assert_ok(hunting_hopf_param(h, 0, vh));
    assert_ok(hunting_hopf_lyapunov(h, 0, l1, NULL));
    hunting_hopf_list_free(h);
}

static hunting_system *wheelset(const hunting_conicity *c, const hunting_flange *f)
{
    hunting_vehicle *v = NULL;
    hunting_system *s = NULL;
    assert_ok(hunting_vehicle_create(&v));
    assert_ok(hunting_wheelset_create(&s, v, c, f, 40.0));
    hunting_vehicle_free(v);
    return s;
}

static void assert_rel(double got, double want, double tol)
{
    double err = fabs(got - want) / fabs(want);
    if (!(err <= tol)) fail_msg("got %.17g, want %.17g: relative error %.3g > %.3g", got, want, err, tol);
}

/* The lma-100k fit (the paper's eq. 3, coefficients as printed; widths and
 * centres in mm): lam(y) = sum a_i exp(-((1000 y - c_i) / s_i)^2). */
static const double g_a[3] = {0.6132, 0.6142, 0.271};
static const double g_c[3] = {11.77, -11.77, -33.61};
static const double g_s[3] = {0.4409, 0.4399, 2646};

/* d^k/dy^k of a exp(-u^2), u = (1000 y - c) / s: (-1)^k H_k(u) g (1000/s)^k
 * with the Hermite polynomials H1 = 2u, H2 = 4u^2 - 2, H3 = 8u^3 - 12u. */
static int gauss_law(double y, double d[4], void *user)
{
    (void)user;
    d[0] = d[1] = d[2] = d[3] = 0.0;
    for (int i = 0; i < 3; i++) {
        double u = (1000.0 * y - g_c[i]) / g_s[i], k = 1000.0 / g_s[i];
        double g = g_a[i] * exp(-u * u);
        d[0] += g;
        d[1] += -2.0 * u * k * g;
        d[2] += (4.0 * u * u - 2.0) * k * k * g;
        d[3] += -(8.0 * u * u * u - 12.0 * u) * k * k * k * g;
    }
    return 0;
}

static int constant_law(double y, double d[4], void *user)
{
    (void)y;
    d[0] = *(const double *)user;
    d[1] = d[2] = d[3] = 0.0;
    return 0;
}

/* The paper's exponential flange law Ft = 2 p1 sinh(q1 y) (flange.h). */
static int exp_flange(double y, double d[4], void *user)
{
    (void)user;
    const double p1 = HUNTING_FLANGE_EXP_P1, q1 = HUNTING_FLANGE_EXP_Q1;
    double sh = sinh(q1 * y), ch = cosh(q1 * y);
    d[0] = 2.0 * p1 * sh;
    d[1] = 2.0 * p1 * q1 * ch;
    d[2] = 2.0 * p1 * q1 * q1 * sh;
    d[3] = 2.0 * p1 * q1 * q1 * q1 * ch;
    return 0;
}

/* ------------------------------------------- user laws vs built-in ones */

static void test_constant_conicity_callback(void **state)
{
    (void)state;
    double lam = 0.2, vh0, l10;
    hunting_conicity *builtin = NULL;
    hunting_flange *fl = NULL;
    assert_ok(hunting_conicity_create_constant(&builtin, lam));
    assert_ok(hunting_flange_create_by_name(&fl, "exponential"));
    hunting_system *s0 = wheelset(builtin, fl);
    first_hopf(s0, &vh0, &l10);
    for (int nder = 0; nder <= 3; nder++) {
        hunting_conicity *c = NULL;
        assert_ok(hunting_conicity_create_callback(&c, constant_law, nder, &lam, NULL));
        int kind = -1;
        assert_ok(hunting_conicity_kind(c, &kind));
        assert_int_equal(kind, HUNTING_CONICITY_CALLBACK);
        hunting_system *s = wheelset(c, fl);
        double vh, l1;
        first_hopf(s, &vh, &l1);
        /* differences of a constant vanish exactly: every nder agrees */
        assert_rel(vh, vh0, 1e-10);
        assert_rel(l1, l10, 1e-10);
        hunting_system_free(s);
        hunting_conicity_free(c);
    }
    hunting_system_free(s0);
    hunting_conicity_free(builtin);
    hunting_flange_free(fl);
}

static void test_gaussian_conicity_callback(void **state)
{
    (void)state;
    double vh0, l10;
    hunting_conicity *builtin = NULL;
    hunting_flange *fl = NULL;
    assert_ok(hunting_conicity_create_preset(&builtin, "lma-100k"));
    assert_ok(hunting_flange_create_by_name(&fl, "exponential"));
    hunting_system *s0 = wheelset(builtin, fl);
    first_hopf(s0, &vh0, &l10);
    /* Tolerances on l1 (V_H needs lam(0) only, which every nder gives
     * exactly: 1e-10).  l1 needs lam'(0) and lam''(0).  nder >= 2: both
     * analytic.  nder = 1: lam'' from the 4-point stencil on lam', error
     * ~ eps^(4/5) |lam'| / L, far below 1e-8 relative.  nder = 0: lam'' from
     * values, error ~ eps^(2/3) |lam| / L^2 = 4e-11 * 0.27 / 1e-6 m^-2 =
     * 1e-5 m^-2 against lam''(0) = 7.7e-2 m^-2 (the wide term, s = 2646 mm):
     * 1.4e-4 relative, so 1e-3 on l1. */
    const double tol_l1[4] = {1e-3, 1e-8, 1e-10, 1e-10};
    for (int nder = 0; nder <= 3; nder++) {
        hunting_conicity *c = NULL;
        assert_ok(hunting_conicity_create_callback(&c, gauss_law, nder, NULL, NULL));
        hunting_system *s = wheelset(c, fl);
        double vh, l1;
        first_hopf(s, &vh, &l1);
        print_message("nder %d: V_H %.15g (built-in %.15g), l1 %.15g (built-in %.15g), rel %.2g\n",
                      nder, vh, vh0, l1, l10, fabs(l1 - l10) / fabs(l10));
        assert_rel(vh, vh0, 1e-10);
        assert_rel(l1, l10, tol_l1[nder]);
        hunting_system_free(s);
        hunting_conicity_free(c);
    }
    hunting_system_free(s0);
    hunting_conicity_free(builtin);
    hunting_flange_free(fl);
}

static void test_flange_callback(void **state)
{
    (void)state;
    double vh0, l10;
    hunting_conicity *con = NULL;
    hunting_flange *builtin = NULL;
    assert_ok(hunting_conicity_create_preset(&con, "lma-100k"));
    assert_ok(hunting_flange_create_by_name(&builtin, "exponential"));
    hunting_system *s0 = wheelset(con, builtin);
    first_hopf(s0, &vh0, &l10);
    /* Ft varies on 1/|q1| = 0.6 mm, close to L = 1 mm: the stencils'
     * truncation is (|q1| h)^4 <= 1e-8 (h <= eps^(1/7) mm = 5.8e-3 mm for
     * the third derivative) and the rounding far below it (Ft(0) = 0), so
     * 1e-6 on l1 even from values alone; analytic: 1e-10. */
    const double tol_l1[4] = {1e-6, 1e-6, 1e-6, 1e-10};
    for (int nder = 0; nder <= 3; nder++) {
        hunting_flange *f = NULL;
        assert_ok(hunting_flange_create_callback(&f, exp_flange, nder, NULL, NULL));
        int kind = -1;
        assert_ok(hunting_flange_kind(f, &kind));
        assert_int_equal(kind, HUNTING_FLANGE_CALLBACK);
        assert_string_equal(hunting_flange_name(f), "callback");
        hunting_system *s = wheelset(con, f);
        double vh, l1;
        first_hopf(s, &vh, &l1);
        print_message("flange nder %d: l1 %.15g (built-in %.15g), rel %.2g\n", nder, l1, l10,
                      fabs(l1 - l10) / fabs(l10));
        assert_rel(vh, vh0, 1e-10);
        assert_rel(l1, l10, tol_l1[nder]);
        hunting_system_free(s);
        hunting_flange_free(f);
    }
    hunting_system_free(s0);
    hunting_conicity_free(con);
    hunting_flange_free(builtin);
}

/* The finite differences on their own, against the analytic derivatives of
 * exp(-u^2), u = y / L, L = 1 mm (the length the steps are scaled by), with
 * the a-priori error bound of each stencil (lib/models/lawcb.c): truncation
 * c_m h^4 max|g^(m+4)| (c = 1/30, 1/90, 7/120 for m = 1, 2, 3) plus
 * rounding S_m * 4 eps max|g| / h^m (S = 18/12, 64/12, 44/8 the sums of the
 * stencils' |coefficients|; 4 eps for the rounding of each sample), times 2,
 * where g = d[nder] and h the documented step. */
static int unit_gauss(double y, double d[4], void *user)
{
    (void)user;
    double u = 1000.0 * y, k = 1000.0, g = exp(-u * u);
    d[0] = g;
    d[1] = -2.0 * u * k * g;
    d[2] = (4.0 * u * u - 2.0) * k * k * g;
    d[3] = -(8.0 * u * u * u - 12.0 * u) * k * k * k * g;
    return 0;
}

/* max over u of |d^j/du^j exp(-u^2)| = |H_j(u)| exp(-u^2), H_{j+1} = 2u H_j - 2j H_{j-1}. */
static double hermite_max(int j)
{
    double best = 0.0;
    for (int i = -8000; i <= 8000; i++) {
        double u = 1e-3 * i, h0 = 1.0, h1 = 2.0 * u, hj = j == 0 ? h0 : h1;
        for (int k = 1; k < j; k++) {
            hj = 2.0 * u * h1 - 2.0 * k * h0;
            h0 = h1;
            h1 = hj;
        }
        best = fmax(best, fabs(hj) * exp(-u * u));
    }
    return best;
}

static void test_finite_difference_accuracy(void **state)
{
    (void)state;
    const double L = 1e-3, trunc_c[4] = {0, 1.0 / 30, 1.0 / 90, 7.0 / 120},
                 sum_c[4] = {0, 18.0 / 12, 64.0 / 12, 44.0 / 8};
    for (int nder = 0; nder <= 2; nder++) {
        hunting_conicity *c = NULL;
        assert_ok(hunting_conicity_create_callback(&c, unit_gauss, nder, NULL, NULL));
        double worst[4] = {0, 0, 0, 0};
        for (int i = -40; i <= 40; i++) {
            double y = 0.1e-3 * i + 1e-7, d[4], e[4];
            assert_ok(hunting_conicity_eval(c, y, d));
            unit_gauss(y, e, NULL);
            for (int k = 0; k <= nder; k++) assert_true(d[k] == e[k]);
            for (int k = nder + 1; k <= 3; k++) {
                double err = fabs(d[k] - e[k]) * pow(L, k); /* in units of L^-k */
                if (err > worst[k]) worst[k] = err;
            }
        }
        for (int k = nder + 1; k <= 3; k++) {
            int m = k - nder;
            double hu = pow(DBL_EPSILON, 1.0 / (m + 4)); /* the step in units of L */
            double bound = 2.0 * (trunc_c[m] * pow(hu, 4) * hermite_max(nder + m + 4) +
                                  sum_c[m] * 4.0 * DBL_EPSILON * hermite_max(nder) / pow(hu, m));
            print_message("nder %d, d[%d]: worst error %.3g (a-priori bound %.3g)\n", nder, k,
                          worst[k], bound);
            assert_true(worst[k] <= bound);
        }
        hunting_conicity_free(c);
    }
}

/* ---------------------------------------------------- callback failures */

static int fails_7(double y, double d[4], void *user)
{
    (void)y, (void)d, (void)user;
    return 7;
}

static int gives_nan(double y, double d[4], void *user)
{
    (void)user;
    d[0] = y > 0.0 ? NAN : 0.1;
    d[1] = d[2] = d[3] = 0.0;
    return 0;
}

/* A user system whose right-hand side returns -7 (fatal). */
static int rhs_minus7(const double *x, const double *p, double *f, void *user)
{
    (void)x, (void)p, (void)f, (void)user;
    return -7;
}

/* The Hopf normal form x' = mu x - y - x r^2, y' = x + mu y - y r^2 whose
 * right-hand side fails (-5) when its parameter a (p[1]) is 1. */
static int rhs_fails_at_a1(const double *x, const double *p, double *f, void *user)
{
    (void)user;
    if (p[1] == 1.0) return -5;
    double r2 = x[0] * x[0] + x[1] * x[1];
    f[0] = p[0] * x[0] - x[1] - x[0] * r2;
    f[1] = x[0] + p[0] * x[1] - x[1] * r2;
    return 0;
}

static void test_callback_status(void **state)
{
    (void)state;
    double d[4];
    hunting_clear_error();
    assert_int_equal(hunting_last_callback_status(), 0);

    hunting_conicity *c = NULL;
    assert_ok(hunting_conicity_create_callback(&c, fails_7, 3, NULL, NULL));
    assert_status(hunting_conicity_eval(c, 0.0, d), HUNTING_ECALLBACK);
    assert_int_equal(hunting_last_callback_status(), 7);
    assert_non_null(strstr(hunting_last_error(), "returned 7"));
    hunting_clear_error();
    assert_int_equal(hunting_last_callback_status(), 0);

    /* through an analysis of a wheelset built with the law */
    hunting_flange *fl = NULL;
    assert_ok(hunting_flange_create_by_name(&fl, "exponential"));
    hunting_system *s = wheelset(c, fl);
    hunting_hopf_list *h = NULL;
    assert_status(hunting_hopf_find(s, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, &h),
                  HUNTING_ECALLBACK);
    assert_null(h);
    assert_int_equal(hunting_last_callback_status(), 7);
    double f4[4], x4[4] = {0, 0, 0, 0};
    hunting_clear_error();
    assert_status(hunting_system_rhs(s, x4, f4), HUNTING_ECALLBACK);
    assert_int_equal(hunting_last_callback_status(), 7);

    hunting_system_free(s);
    hunting_conicity_free(c);

    /* a flange law that fails */
    hunting_conicity *con = NULL;
    hunting_flange *bad = NULL;
    assert_ok(hunting_conicity_create_preset(&con, "lma-100k"));
    assert_ok(hunting_flange_create_callback(&bad, fails_7, 0, NULL, NULL));
    hunting_clear_error();
    assert_status(hunting_flange_eval(bad, 1e-3, d), HUNTING_ECALLBACK);
    assert_int_equal(hunting_last_callback_status(), 7);
    s = wheelset(con, bad);
    hunting_clear_error();
    double jac[16];
    assert_status(hunting_system_jacobian(s, x4, jac), HUNTING_ECALLBACK);
    assert_int_equal(hunting_last_callback_status(), 7);
    hunting_system_free(s);
    hunting_flange_free(bad);

    /* non-finite values: HUNTING_ENONFINITE, not a callback status */
    assert_ok(hunting_conicity_create_callback(&c, gives_nan, 0, NULL, NULL));
    hunting_clear_error();
    assert_ok(hunting_conicity_eval(c, -1e-3, d)); /* all FD samples at y < 0 */
    assert_status(hunting_conicity_eval(c, 1e-3, d), HUNTING_ENONFINITE);
    assert_int_equal(hunting_last_callback_status(), 0);
    hunting_conicity_free(c);
    hunting_conicity_free(con);
    hunting_flange_free(fl);

    /* a user system's own callback */
    hunting_system *u = NULL;
    assert_ok(hunting_system_create(&u, 1, 0, NULL, NULL, rhs_minus7, NULL));
    double x1 = 0.0, f1;
    assert_status(hunting_system_rhs(u, &x1, &f1), HUNTING_ECALLBACK);
    assert_int_equal(hunting_last_callback_status(), -7);
    hunting_system_free(u);

    /* a map whose cell 1 (grid order), computed by the second thread, fails:
     * the value reaches the calling thread (cell 0, computed by the calling
     * thread itself, succeeds) */
    const char *nm[3] = {"mu", "a", "b"};
    const double pv[3] = {-1.0, 0.0, 0.0};
    assert_ok(hunting_system_create(&u, 2, 3, nm, pv, rhs_fails_at_a1, NULL));
    hunting_options *mo = NULL;
    hunting_map_result *mr = NULL;
    int st[2] = {1, 1};
    assert_ok(hunting_options_create(&mo, HUNTING_ANALYSIS_MAP));
    assert_ok(hunting_options_set_double(mo, HUNTING_MAP_OPT_P2_MIN, 0.0));
    assert_ok(hunting_options_set_double(mo, HUNTING_MAP_OPT_P2_MAX, 1.0));
    assert_ok(hunting_options_set_int(mo, HUNTING_MAP_OPT_N2, 2));
    assert_ok(hunting_options_set_int(mo, HUNTING_MAP_OPT_THREADS, 2));
    hunting_clear_error();
    assert_status(hunting_map(u, 0, 1, 2, -1.0, 1.0, NULL, mo, &mr), HUNTING_ECALLBACK);
    assert_non_null(mr);
    assert_ok(hunting_map_cell(mr, 0, 0, NULL, NULL, NULL, NULL, &st[0]));
    assert_ok(hunting_map_cell(mr, 1, 0, NULL, NULL, NULL, NULL, &st[1]));
    assert_int_equal(st[0], HUNTING_OK);
    assert_int_equal(st[1], HUNTING_ECALLBACK);
    hunting_map_result_free(mr);
    hunting_options_free(mo);
    assert_int_equal(hunting_last_callback_status(), -5);
    hunting_system_free(u);

    /* bad arguments of the constructors */
    assert_status(hunting_conicity_create_callback(&c, gauss_law, 4, NULL, NULL), HUNTING_EINVAL);
    assert_null(c);
    assert_status(hunting_conicity_create_callback(&c, gauss_law, -1, NULL, NULL), HUNTING_EINVAL);
    assert_status(hunting_conicity_create_callback(&c, NULL, 0, NULL, NULL), HUNTING_ENULL);
    assert_status(hunting_conicity_create_callback(NULL, gauss_law, 0, NULL, NULL), HUNTING_ENULL);
    assert_status(hunting_flange_create_callback(&bad, exp_flange, 4, NULL, NULL), HUNTING_EINVAL);
    assert_status(hunting_flange_create_callback(&bad, NULL, 0, NULL, NULL), HUNTING_ENULL);
    assert_status(hunting_flange_create_callback(NULL, exp_flange, 0, NULL, NULL), HUNTING_ENULL);
}

/* ------------------------------------------------- ownership of user data */

static int destroyed;
static void count_destroy(void *user)
{
    assert_ptr_equal(user, &destroyed);
    destroyed++;
}

static int rhs_decay(const double *x, const double *p, double *f, void *user)
{
    (void)p;
    assert_ptr_equal(user, &destroyed); /* the callbacks get the user data */
    f[0] = -x[0];
    return 0;
}

static void test_destructor_once(void **state)
{
    (void)state;
    /* conicity law: copies and the wheelsets built from it share the data */
    destroyed = 0;
    hunting_conicity *c = NULL, *c2 = NULL;
    hunting_flange *fl = NULL;
    assert_ok(hunting_flange_create_by_name(&fl, "exponential"));
    assert_ok(hunting_conicity_create_callback(&c, unit_gauss, 3, &destroyed, count_destroy));
    assert_ok(hunting_conicity_copy(&c2, c));
    hunting_system *s = wheelset(c, fl), *s2 = NULL;
    assert_ok(hunting_system_copy(&s2, s));
    hunting_conicity_free(c);
    hunting_system_free(s);
    hunting_conicity_free(c2);
    assert_int_equal(destroyed, 0);
    double x4[4] = {1e-3, 0, 0, 0}, f4[4];
    assert_ok(hunting_system_rhs(s2, x4, f4)); /* still usable */
    hunting_system_free(s2);
    assert_int_equal(destroyed, 1);

    /* flange law */
    destroyed = 0;
    hunting_flange *f = NULL, *f2 = NULL;
    assert_ok(hunting_flange_create_callback(&f, unit_gauss, 0, &destroyed, count_destroy));
    assert_ok(hunting_flange_copy(&f2, f));
    hunting_flange_free(f2);
    assert_int_equal(destroyed, 0);
    hunting_flange_free(f);
    assert_int_equal(destroyed, 1);

    /* a failed constructor leaves the data with the caller */
    destroyed = 0;
    assert_status(hunting_conicity_create_callback(&c, unit_gauss, 9, &destroyed, count_destroy),
                  HUNTING_EINVAL);
    assert_status(hunting_flange_create_callback(&f, unit_gauss, 9, &destroyed, count_destroy),
                  HUNTING_EINVAL);
    assert_int_equal(destroyed, 0);

    /* system user data */
    destroyed = 0;
    hunting_system *u = NULL, *u2 = NULL, *u3 = NULL;
    assert_ok(hunting_system_create(&u, 1, 0, NULL, NULL, rhs_decay, &destroyed));
    assert_ptr_equal(hunting_system_user(u), &destroyed);
    assert_ok(hunting_system_set_user(u, &destroyed, count_destroy));
    assert_ok(hunting_system_copy(&u2, u));
    assert_ok(hunting_system_copy(&u3, u2));
    assert_ptr_equal(hunting_system_user(u3), &destroyed);
    double x1 = 1.0, f1;
    assert_ok(hunting_system_rhs(u3, &x1, &f1));
    hunting_system_free(u);
    hunting_system_free(u3);
    assert_int_equal(destroyed, 0);
    /* replacing the data of the last holder releases it */
    assert_ok(hunting_system_set_user(u2, &destroyed, NULL));
    assert_int_equal(destroyed, 1);
    hunting_system_free(u2);
    assert_int_equal(destroyed, 1); /* not owned any more */

    /* built-in systems have no user data */
    hunting_conicity *con = NULL;
    assert_ok(hunting_conicity_create_preset(&con, "lma-100k"));
    s = wheelset(con, fl);
    assert_null(hunting_system_user(s));
    assert_status(hunting_system_set_user(s, &destroyed, count_destroy), HUNTING_EINVAL);
    assert_status(hunting_system_set_user(NULL, &destroyed, count_destroy), HUNTING_ENULL);
    assert_null(hunting_system_user(NULL));
    assert_int_equal(destroyed, 1);
    hunting_system_free(s);
    hunting_conicity_free(con);
    hunting_flange_free(fl);
}

/* ------------------------------------------------------------- metadata */

static void test_metadata(void **state)
{
    (void)state;
    /* every vehicle parameter has a name and a unit, and its wheelset
     * parameter (shifted by one) the same unit */
    hunting_conicity *con = NULL;
    hunting_flange *fl = NULL;
    assert_ok(hunting_conicity_create_preset(&con, "lma-100k"));
    assert_ok(hunting_flange_create_by_name(&fl, "exponential"));
    hunting_system *s = wheelset(con, fl);
    assert_int_equal(hunting_vehicle_param_count(), 10);
    for (int i = 0; i < (int)hunting_vehicle_param_count(); i++) {
        const char *u = hunting_vehicle_param_unit(i);
        assert_non_null(hunting_vehicle_param_name(i));
        assert_non_null(u);
        assert_true(u[0] != '\0');
        assert_string_equal(hunting_system_param_unit(s, (size_t)i + 1), u);
    }
    assert_null(hunting_vehicle_param_unit(-1));
    assert_null(hunting_vehicle_param_unit((int)hunting_vehicle_param_count()));
    /* a few units by hand (vehicle.h) */
    assert_string_equal(hunting_vehicle_param_unit(HUNTING_VEHICLE_M), "kg");
    assert_string_equal(hunting_vehicle_param_unit(HUNTING_VEHICLE_J), "kg m^2");
    assert_string_equal(hunting_vehicle_param_unit(HUNTING_VEHICLE_K1X), "N/m");
    assert_string_equal(hunting_vehicle_param_unit(HUNTING_VEHICLE_F22), "N");
    assert_string_equal(hunting_system_param_unit(s, HUNTING_WHEELSET_V), "m/s");
    assert_string_equal(hunting_system_param_unit(s, HUNTING_WHEELSET_LAM_SCALE), "1");
    assert_int_equal(hunting_wheelset_param_count(), hunting_system_nparams(s));
    for (size_t i = 0; i < hunting_wheelset_param_count(); i++) {
        assert_string_equal(hunting_wheelset_param_name((int)i), hunting_system_param_name(s, i));
        assert_true(hunting_system_param_unit(s, i)[0] != '\0');
    }
    assert_null(hunting_system_param_unit(s, hunting_wheelset_param_count()));
    assert_null(hunting_wheelset_param_name((int)hunting_wheelset_param_count()));
    assert_status(hunting_system_set_param_unit(s, 0, "km/h"), HUNTING_EINVAL);
    assert_int_equal(hunting_wheelset_state_count(), hunting_system_dim(s));
    const char *states[4] = {"y", "dy", "psi", "dpsi"};
    for (int k = 0; k < 4; k++) assert_string_equal(hunting_wheelset_state_name(k), states[k]);
    assert_null(hunting_wheelset_state_name(4));
    hunting_system_free(s);

    /* user system units */
    const char *names[2] = {"a", "b"};
    const double vals[2] = {1, 2};
    hunting_system *u = NULL, *u2 = NULL;
    assert_ok(hunting_system_create(&u, 1, 2, names, vals, rhs_decay, &destroyed));
    assert_string_equal(hunting_system_param_unit(u, 0), "");
    assert_ok(hunting_system_set_param_unit(u, 1, "N/m"));
    assert_status(hunting_system_set_param_unit(u, 2, "N"), HUNTING_EINVAL);
    assert_status(hunting_system_set_param_unit(u, 0, NULL), HUNTING_ENULL);
    assert_ok(hunting_system_copy(&u2, u));
    assert_ok(hunting_system_set_param_unit(u, 1, "kN/m"));
    assert_string_equal(hunting_system_param_unit(u2, 1), "N/m");
    assert_string_equal(hunting_system_param_unit(u, 1), "kN/m");
    assert_string_equal(hunting_system_param_unit(u2, 0), "");
    assert_null(hunting_system_param_unit(NULL, 0));
    hunting_system_free(u);
    hunting_system_free(u2);

    /* flange laws: each name creates a law of that name and kind */
    assert_int_equal(hunting_flange_law_count(), 4);
    for (size_t i = 0; i < hunting_flange_law_count(); i++) {
        const char *name = hunting_flange_law_name(i);
        hunting_flange *f = NULL;
        int kind = -1;
        assert_non_null(name);
        assert_ok(hunting_flange_create_by_name(&f, name));
        assert_ok(hunting_flange_kind(f, &kind));
        assert_string_equal(hunting_flange_kind_name(kind), name);
        assert_string_equal(hunting_flange_name(f), name);
        hunting_flange_free(f);
    }
    assert_null(hunting_flange_law_name(hunting_flange_law_count()));
    assert_string_equal(hunting_flange_kind_name(HUNTING_FLANGE_CALLBACK), "callback");
    assert_null(hunting_flange_kind_name(-1));
    assert_null(hunting_flange_kind_name(HUNTING_FLANGE_CALLBACK + 1));

    /* conicity kinds, extrapolation modes, profile kinds */
    const char *ck[4] = {"constant", "gaussian", "spline", "callback"};
    for (int k = 0; k < 4; k++) assert_string_equal(hunting_conicity_kind_name(k), ck[k]);
    assert_null(hunting_conicity_kind_name(4));
    assert_null(hunting_conicity_kind_name(-1));
    assert_string_equal(hunting_extrapolation_name(HUNTING_EXTRAPOLATE_LINEAR), "linear");
    assert_string_equal(hunting_extrapolation_name(HUNTING_EXTRAPOLATE_CONSTANT), "constant");
    assert_null(hunting_extrapolation_name(2));
    assert_string_equal(hunting_profile_kind_name(HUNTING_PROFILE_WHEEL), "wheel");
    assert_string_equal(hunting_profile_kind_name(HUNTING_PROFILE_RAIL), "rail");
    assert_string_equal(hunting_profile_kind_name(HUNTING_PROFILE_DELTA_R), "delta-r");
    assert_null(hunting_profile_kind_name(3));
    hunting_conicity_free(con);
    hunting_flange_free(fl);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_constant_conicity_callback),
        cmocka_unit_test(test_gaussian_conicity_callback),
        cmocka_unit_test(test_flange_callback),
        cmocka_unit_test(test_finite_difference_accuracy),
        cmocka_unit_test(test_callback_status),
        cmocka_unit_test(test_destructor_once),
        cmocka_unit_test(test_metadata),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
