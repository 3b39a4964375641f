/* Hopf points and first Lyapunov coefficients against closed forms
 * (docs/model.md) and against a second, independent method. */
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "oracles.h"
#include "hunting/hunting.h"

/* ---- the wheelset with constant conicity: Routh-Hurwitz closed form ---------- */

static hunting_system *make_wheelset(const struct ws_params *q, hunting_conicity *c, hunting_flange *f)
{
    hunting_vehicle *v;
    hunting_system *s;
    assert_ok(hunting_vehicle_create(&v));
    const double vals[] = {q->m, q->J, q->r0, q->b, q->b1, q->K1x, q->K1y, q->f11, q->f22, q->W};
    for (int k = 0; k < HUNTING_VEHICLE_NPARAMS; k++) assert_ok(hunting_vehicle_set(v, k, vals[k]));
    assert_ok(hunting_wheelset_create(&s, v, c, f, 10.0));
    hunting_vehicle_free(v);
    return s;
}

static void test_closed_form_constant_conicity(void **state)
{
    (void)state;
    struct ws_params sets[4] = {ws_table1(), ws_table1(), ws_table1(), ws_table1()};
    sets[1].K1x = 5e6;
    sets[1].K1y = 1e6;
    sets[2].f11 = 8e6;
    sets[2].f22 = 6e6;
    sets[2].m = 1500;
    sets[3].W = 1.2e5;
    sets[3].J = 1200;
    sets[3].b1 = 1.2;
    const double lams[] = {0.05, 0.1, 0.2, 0.3};
    hunting_flange *none, *expo;
    assert_ok(hunting_flange_create_none(&none));
    assert_ok(hunting_flange_create_exponential(&expo, HUNTING_FLANGE_EXP_P1, HUNTING_FLANGE_EXP_Q1));
    int checked = 0;
    for (int k = 0; k < 4; k++)
        for (int l = 0; l < 4; l++)
            for (int fl = 0; fl < 2; fl++) {
                double kf = fl ? 2 * HUNTING_FLANGE_EXP_P1 * HUNTING_FLANGE_EXP_Q1 : 0.0, vc, om;
                if (!ws_closed_form(&sets[k], lams[l], kf, &vc, &om)) continue;
                if (vc < 1 || vc > 1000) continue;
                hunting_conicity *c;
                assert_ok(hunting_conicity_create_constant(&c, lams[l]));
                hunting_system *s = make_wheelset(&sets[k], c, fl ? expo : none);
                hunting_hopf_list *h;
                assert_ok(hunting_hopf_find(s, HUNTING_WHEELSET_V, 1.0, 1000.0, NULL, NULL, &h));
                assert_int_equal(hunting_hopf_count(h), 1);
                double v, w;
                assert_ok(hunting_hopf_param(h, 0, &v));
                assert_ok(hunting_hopf_omega(h, 0, &w));
                assert_close(v, vc, 1e-9);
                assert_close(w, om, 1e-9);
                checked++;
                hunting_hopf_list_free(h);
                hunting_system_free(s);
                hunting_conicity_free(c);
            }
    assert_true(checked >= 20);
    hunting_flange_free(none);
    hunting_flange_free(expo);
}

static void test_model_md_values(void **state)
{
    /* docs/model.md: lam = 0.05 -> 140.9088, 0.1 -> 81.9576, 0.2 -> 53.7691, 0.3 -> 42.9186 m/s */
    (void)state;
    const double lams[] = {0.05, 0.1, 0.2, 0.3}, vcs[] = {140.9088, 81.9576, 53.7691, 42.9186};
    const struct ws_params t1 = ws_table1();
    hunting_flange *f;
    assert_ok(hunting_flange_create_none(&f));
    for (int l = 0; l < 4; l++) {
        hunting_conicity *c;
        assert_ok(hunting_conicity_create_constant(&c, lams[l]));
        hunting_system *s = make_wheelset(&t1, c, f);
        hunting_hopf_list *h;
        assert_ok(hunting_hopf_find(s, HUNTING_WHEELSET_V, 5.0, 300.0, NULL, NULL, &h));
        assert_int_equal(hunting_hopf_count(h), 1);
        double v;
        assert_ok(hunting_hopf_param(h, 0, &v));
        assert_near(v, vcs[l], 5e-5);
        hunting_hopf_list_free(h);
        hunting_system_free(s);
        hunting_conicity_free(c);
    }
    hunting_flange_free(f);
}

static void test_paper_hopf_speeds(void **state)
{
    (void)state;
    const char *presets[] = {"lma-50k", "lma-100k", "lma-200k"};
    const double paper[] = {86.92, 45.37, 40.10};
    hunting_vehicle *veh;
    hunting_flange *f;
    assert_ok(hunting_vehicle_create(&veh));
    assert_ok(hunting_flange_create_exponential(&f, HUNTING_FLANGE_EXP_P1, HUNTING_FLANGE_EXP_Q1));
    for (int k = 0; k < 3; k++) {
        hunting_conicity *c;
        hunting_system *s;
        hunting_hopf_list *h;
        assert_ok(hunting_conicity_create_preset(&c, presets[k]));
        assert_ok(hunting_wheelset_create(&s, veh, c, f, 50.0));
        assert_ok(hunting_hopf_find(s, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, &h));
        assert_true(hunting_hopf_count(h) >= 1);
        double v, w;
        size_t nu;
        assert_ok(hunting_hopf_param(h, 0, &v));
        assert_ok(hunting_hopf_omega(h, 0, &w));
        assert_ok(hunting_hopf_unstable_count(h, 0, &nu));
        assert_int_equal(nu, 0);
        assert_close(v, paper[k], 5e-4);
        assert_close(w, 39.87, 2e-3);
        /* independent method: Newton on the extended system from a rough guess */
        double x[4] = {0, 0, 0, 0}, pv = v * 1.02, om = w * 0.98;
        assert_ok(hunting_hopf_refine(s, HUNTING_WHEELSET_V, x, &pv, &om));
        assert_close(pv, v, 1e-10);
        assert_close(om, w, 1e-10);
        hunting_hopf_list_free(h);
        hunting_system_free(s);
        hunting_conicity_free(c);
    }
    hunting_flange_free(f);
    hunting_vehicle_free(veh);
}

/* ---- l1 oracles ------------------------------------------------------------------ */

static void check_l1(int which, int order, const double *pv, size_t ipar, double pmin, double pmax,
                     double p_expect, double w_expect, double l1_expect, double tol, const double *x0)
{
    hunting_system *s;
    assert_ok(oracle_make(&s, which, order, pv));
    hunting_hopf_list *h;
    assert_ok(hunting_hopf_find(s, ipar, pmin, pmax, x0, NULL, &h));
    assert_int_equal(hunting_hopf_count(h), 1);
    double p, w, l1, c1;
    int type;
    assert_ok(hunting_hopf_param(h, 0, &p));
    assert_ok(hunting_hopf_omega(h, 0, &w));
    assert_ok(hunting_hopf_lyapunov(h, 0, &l1, &c1));
    assert_ok(hunting_hopf_type(h, 0, &type));
    /* a finite-difference Jacobian (order 0) is itself accurate to ~1e-10 */
    double ptol = order >= 1 ? 1e-12 : 1e-9;
    if (p_expect == 0.0) assert_near(p, 0.0, ptol);
    else assert_close(p, p_expect, ptol);
    assert_close(w, w_expect, order >= 1 ? 1e-10 : 1e-9);
    assert_close(l1, l1_expect, tol);
    assert_close(c1, l1_expect * w_expect, tol);
    assert_int_equal(type, l1_expect < 0 ? HUNTING_HOPF_SUPERCRITICAL : HUNTING_HOPF_SUBCRITICAL);
    hunting_hopf_list_free(h);
    hunting_system_free(s);
}

static void test_l1_stuart_landau(void **state)
{
    (void)state;
    const double cases[][4] = {{0, 1.0, -1.0, 0.0}, {0, 2.5, 0.7, -0.3}, {0, 0.3, -2.0, 5.0}};
    for (int k = 0; k < 3; k++)
        for (int order = 0; order <= 3; order++) {
            double pv[4];
            memcpy(pv, cases[k], sizeof pv);
            double l1 = 2 * pv[2] / pv[1];
            check_l1(ORACLE_STUART_LANDAU, order, pv, 0, -0.37, 0.5, 0.0, pv[1], l1,
                     order == 3 ? 1e-9 : 1e-5, NULL);
        }
}

static void test_l1_bautin(void **state)
{
    (void)state;
    const double cases[][3] = {{0, -0.5, 1.0}, {0, 0.25, -3.0}, {0, 2.0, 0.5}};
    for (int k = 0; k < 3; k++)
        for (int order = 0; order <= 3; order += 3) {
            double pv[3];
            memcpy(pv, cases[k], sizeof pv);
            check_l1(ORACLE_BAUTIN, order, pv, 0, -0.41, 0.3, 0.0, 1.0, 2 * pv[1],
                     order == 3 ? 1e-9 : 1e-5, NULL);
        }
}

static void test_l1_brusselator(void **state)
{
    (void)state;
    const double As[] = {0.5, 1.0, 2.0, 3.7};
    for (int k = 0; k < 4; k++)
        for (int order = 0; order <= 3; order++) {
            double A = As[k], pv[2] = {A, 1.0};
            double x0[2] = {A, 1.0 / A};
            check_l1(ORACLE_BRUSSELATOR, order, pv, 1, 1.0, 2.0 + 2 * A * A, 1 + A * A, A,
                     bru_l1(A), order == 3 ? 1e-9 : 1e-5, x0);
        }
    assert_close(bru_l1(2.0), -1.0 / 6.0, 1e-15);
}

static void test_lyapunov_first_direct(void **state)
{
    (void)state;
    hunting_system *s;
    double pv[2] = {2.0, 5.0}, x[2] = {2.0, 2.5}, w, l1, c1;
    assert_ok(oracle_make(&s, ORACLE_BRUSSELATOR, 3, pv));
    assert_ok(hunting_lyapunov_first(s, x, &w, &l1, &c1));
    assert_close(l1, -1.0 / 6.0, 1e-12);
    assert_close(c1, -1.0 / 3.0, 1e-12);
    assert_close(w, 2.0, 1e-12);
    /* away from the Hopf point: not a Hopf point */
    assert_ok(hunting_system_set_param(s, 1, 4.0));
    x[1] = 2.0;
    assert_status(hunting_lyapunov_first(s, x, &w, &l1, &c1), HUNTING_ENOTHOPF);
    hunting_system_free(s);
}

/* The wheelset's l1 from its analytic derivatives against the same model
 * given by its right-hand side only (every derivative by finite differences). */
static int ws_rhs_only(const double *x, const double *p, double *f, void *user)
{
    hunting_system *ws = user;
    int rc = hunting_system_set_param(ws, HUNTING_WHEELSET_V, p[0]);
    return rc ? rc : hunting_system_rhs(ws, x, f);
}

static void test_wheelset_l1_analytic_vs_fd(void **state)
{
    (void)state;
    const char *presets[] = {"lma-50k", "lma-100k", "lma-200k"};
    hunting_vehicle *veh;
    hunting_flange *f;
    assert_ok(hunting_vehicle_create(&veh));
    assert_ok(hunting_flange_create_by_name(&f, "exponential"));
    for (int k = 0; k < 3; k++) {
        hunting_conicity *c;
        hunting_system *ws, *fd;
        hunting_hopf_list *ha, *hf;
        assert_ok(hunting_conicity_create_preset(&c, presets[k]));
        assert_ok(hunting_wheelset_create(&ws, veh, c, f, 50.0));
        const char *names[] = {"v"};
        double v0 = 50.0;
        assert_ok(hunting_system_create(&fd, 4, 1, names, &v0, ws_rhs_only, ws));
        assert_ok(hunting_hopf_find(ws, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, &ha));
        assert_ok(hunting_hopf_find(fd, 0, 5.0, 200.0, NULL, NULL, &hf));
        assert_int_equal(hunting_hopf_count(ha), hunting_hopf_count(hf));
        double la, lf, va, vf;
        int ta, tf;
        assert_ok(hunting_hopf_lyapunov(ha, 0, &la, NULL));
        assert_ok(hunting_hopf_lyapunov(hf, 0, &lf, NULL));
        assert_ok(hunting_hopf_param(ha, 0, &va));
        assert_ok(hunting_hopf_param(hf, 0, &vf));
        assert_ok(hunting_hopf_type(ha, 0, &ta));
        assert_ok(hunting_hopf_type(hf, 0, &tf));
        print_message("%s: V_H %.12g / %.12g, l1 analytic %.10g, finite differences %.10g\n",
                      presets[k], va, vf, la, lf);
        /* the difference Jacobian steps 6e-6 m in y, which is not small against
         * the mm-wide conicity features: V_H from it is good to ~1e-6 only */
        assert_close(vf, va, 1e-5);
        assert_close(lf, la, 1e-5);
        assert_int_equal(ta, tf);
        hunting_hopf_list_free(ha);
        hunting_hopf_list_free(hf);
        hunting_system_free(fd);
        hunting_system_free(ws);
        hunting_conicity_free(c);
    }
    hunting_flange_free(f);
    hunting_vehicle_free(veh);
}

/* ---- amplitude prediction against the exact Stuart-Landau cycle --------------- */

static void test_amplitude_prediction(void **state)
{
    (void)state;
    const double a_vals[] = {-0.5, 2.0};
    for (int k = 0; k < 2; k++) {
        double pv[4] = {0.0, 1.3, a_vals[k], 0.4};
        hunting_system *s;
        assert_ok(oracle_make(&s, ORACLE_STUART_LANDAU, 3, pv));
        hunting_hopf_list *h;
        assert_ok(hunting_hopf_find(s, 0, -1.0, 1.0, NULL, NULL, &h));
        assert_int_equal(hunting_hopf_count(h), 1);
        double coeff, side, dmu;
        assert_ok(hunting_hopf_transversality(h, 0, &dmu));
        assert_close(dmu, 1.0, 1e-8);
        /* |w|^2 = -mu / a: x1 oscillates with amplitude sqrt(|mu| / |a|) */
        assert_ok(hunting_hopf_amplitude(h, 0, 0, &coeff, &side));
        assert_close(coeff, 1.0 / sqrt(fabs(pv[2])), 1e-8);
        assert_true(side == (pv[2] < 0 ? 1.0 : -1.0));
        hunting_hopf_list_free(h);
        hunting_system_free(s);
    }
}

/* ---- neutral saddles, empty ranges, bad input -------------------------------- */

/* x' = diag(p, -1) x  (+)  a Stuart-Landau block with mu = p - 3: a neutral
 * saddle at p = 1 (eigenvalues +-1) and a Hopf point at p = 3. */
static int saddle_rhs(const double *x, const double *p, double *f, void *user)
{
    (void)user;
    double slp[4] = {p[0] - 3.0, 1.0, -1.0, 0.0};
    f[0] = p[0] * x[0];
    f[1] = -x[1];
    sl_rhs(x + 2, slp, f + 2, NULL);
    return 0;
}

static void test_neutral_saddle_is_not_hopf(void **state)
{
    (void)state;
    const char *names[] = {"p"};
    double pv[1] = {0.0};
    hunting_system *s;
    assert_ok(hunting_system_create(&s, 4, 1, names, pv, saddle_rhs, NULL));
    hunting_hopf_list *h;
    assert_ok(hunting_hopf_find(s, 0, 0.0, 5.0, NULL, NULL, &h));
    assert_int_equal(hunting_hopf_count(h), 1);
    double p;
    assert_ok(hunting_hopf_param(h, 0, &p));
    assert_close(p, 3.0, 1e-10);
    hunting_hopf_list_free(h);
    hunting_system_free(s);
}

/* Two Hopf points 0.02 apart in a range of 10 (one 32nd of a default grid
 * interval): mu = 1e-4 - (p - 0.5)^2 in a Stuart-Landau oscillator.  The
 * samples never change sign; the dip refinement must find both. */
static int close_pair_rhs(const double *x, const double *p, double *f, void *user)
{
    (void)user;
    double slp[4] = {1e-4 - (p[0] - 0.5) * (p[0] - 0.5), 1.0, -1.0, 0.0};
    return sl_rhs(x, slp, f, NULL);
}

static void test_close_pair(void **state)
{
    (void)state;
    const char *names[] = {"p"};
    double pv[1] = {0.0};
    hunting_system *s;
    assert_ok(hunting_system_create(&s, 2, 1, names, pv, close_pair_rhs, NULL));
    hunting_hopf_list *h;
    assert_ok(hunting_hopf_find(s, 0, 0.0, 10.0, NULL, NULL, &h));
    assert_int_equal(hunting_hopf_count(h), 2);
    double p0, p1;
    assert_ok(hunting_hopf_param(h, 0, &p0));
    assert_ok(hunting_hopf_param(h, 1, &p1));
    /* finite-difference Jacobian (~4e-11) over a slope dmu/dp of only 0.02 */
    assert_close(p0, 0.49, 1e-8);
    assert_close(p1, 0.51, 1e-8);
    hunting_hopf_list_free(h);
    hunting_system_free(s);
}

static void test_none_in_range(void **state)
{
    (void)state;
    hunting_vehicle *veh;
    hunting_conicity *c;
    hunting_flange *f;
    hunting_system *s;
    hunting_hopf_list *h = NULL;
    assert_ok(hunting_vehicle_create(&veh));
    assert_ok(hunting_conicity_create_preset(&c, "lma-100k"));
    assert_ok(hunting_flange_create_exponential(&f, HUNTING_FLANGE_EXP_P1, HUNTING_FLANGE_EXP_Q1));
    assert_ok(hunting_wheelset_create(&s, veh, c, f, 20.0));
    assert_ok(hunting_hopf_find(s, HUNTING_WHEELSET_V, 5.0, 40.0, NULL, NULL, &h));
    assert_non_null(h);
    assert_int_equal(hunting_hopf_count(h), 0);
    hunting_hopf_list_free(h);

    /* bad input */
    assert_status(hunting_hopf_find(s, HUNTING_WHEELSET_V, 50.0, 40.0, NULL, NULL, &h), HUNTING_ERANGE);
    assert_null(h);
    assert_status(hunting_hopf_find(s, HUNTING_WHEELSET_V, 0.0, 40.0, NULL, NULL, &h), HUNTING_ERANGE);
    assert_status(hunting_hopf_find(s, HUNTING_WHEELSET_V, NAN, 40.0, NULL, NULL, &h), HUNTING_ENONFINITE);
    assert_status(hunting_hopf_find(s, HUNTING_WHEELSET_V, 5.0, INFINITY, NULL, NULL, &h), HUNTING_ENONFINITE);
    assert_status(hunting_hopf_find(s, 99, 5.0, 40.0, NULL, NULL, &h), HUNTING_EINVAL);
    assert_status(hunting_hopf_find(NULL, 0, 5.0, 40.0, NULL, NULL, &h), HUNTING_ENULL);
    assert_status(hunting_hopf_find(s, 0, 5.0, 40.0, NULL, NULL, NULL), HUNTING_ENULL);
    double xbad[4] = {0, NAN, 0, 0};
    assert_status(hunting_hopf_find(s, 0, 5.0, 40.0, xbad, NULL, &h), HUNTING_ENONFINITE);
    double v;
    assert_status(hunting_hopf_param(NULL, 0, &v), HUNTING_ENULL);
    hunting_hopf_list_free(NULL);
    assert_int_equal(hunting_hopf_count(NULL), 0);
    double x[4] = {0}, pv = 30.0, om = -1.0;
    assert_status(hunting_hopf_refine(s, 0, x, &pv, &om), HUNTING_ERANGE);
    hunting_system_free(s);
    hunting_flange_free(f);
    hunting_conicity_free(c);
    hunting_vehicle_free(veh);
}

/* A(p) = S Bk(p) S^-1 with Bk = [[p, 2, 0], [-2, p, 0], [0, 0, -1]] and a shear S:
 * a non-normal 3-D linear system with a Hopf point at p = 0, omega = 2, where
 * all nonlinear terms vanish (so the point is degenerate). */
static const double shear_S[9] = {1, 0, 0, 3, 1, 0, -2, 0.5, 1};     /* column-major */
static const double shear_Si[9] = {1, 0, 0, -3, 1, 0, 3.5, -0.5, 1}; /* its inverse */

static int shear_rhs(const double *x, const double *p, double *f, void *user)
{
    (void)user;
    double y[3], z[3];
    const double Bk[9] = {p[0], -2, 0, 2, p[0], 0, 0, 0, -1};
    for (int i = 0; i < 3; i++) y[i] = shear_Si[i] * x[0] + shear_Si[i + 3] * x[1] + shear_Si[i + 6] * x[2];
    for (int i = 0; i < 3; i++) z[i] = Bk[i] * y[0] + Bk[i + 3] * y[1] + Bk[i + 6] * y[2];
    for (int i = 0; i < 3; i++) f[i] = shear_S[i] * z[0] + shear_S[i + 3] * z[1] + shear_S[i + 6] * z[2];
    return 0;
}

static void test_non_normal_3d_and_degenerate(void **state)
{
    (void)state;
    const char *names[] = {"p"};
    double pv[1] = {-1.0};
    hunting_system *s;
    assert_ok(hunting_system_create(&s, 3, 1, names, pv, shear_rhs, NULL));
    hunting_hopf_list *h;
    assert_ok(hunting_hopf_find(s, 0, -1.0, 0.77, NULL, NULL, &h));
    assert_int_equal(hunting_hopf_count(h), 1);
    double p, w, coeff, side;
    int type;
    assert_ok(hunting_hopf_param(h, 0, &p));
    assert_ok(hunting_hopf_omega(h, 0, &w));
    assert_ok(hunting_hopf_type(h, 0, &type));
    assert_near(p, 0.0, 1e-12);
    assert_close(w, 2.0, 1e-10);
    assert_int_equal(type, HUNTING_HOPF_DEGENERATE);
    assert_ok(hunting_hopf_amplitude(h, 0, 0, &coeff, &side));
    assert_true(coeff == 0.0 && side == 0.0);
    /* eigenvector relation A q = i omega q, <q, q> = 1, <p, q> = 1 */
    double qr[3], qi[3], pr[3], pi[3], x0[3] = {0, 0, 0}, A[9];
    assert_ok(hunting_hopf_eigenvectors(h, 0, qr, qi, pr, pi));
    assert_ok(hunting_system_set_param(s, 0, p));
    assert_ok(hunting_system_jacobian(s, x0, A));
    double nq = 0, pq_re = 0, pq_im = 0;
    for (int i = 0; i < 3; i++) {
        double ar = 0, ai = 0;
        for (int j = 0; j < 3; j++) ar += A[i + 3 * j] * qr[j], ai += A[i + 3 * j] * qi[j];
        assert_near(ar, -w * qi[i], 1e-12);
        assert_near(ai, w * qr[i], 1e-12);
        nq += qr[i] * qr[i] + qi[i] * qi[i];
        pq_re += pr[i] * qr[i] + pi[i] * qi[i];
        pq_im += pr[i] * qi[i] - pi[i] * qr[i];
    }
    assert_close(nq, 1.0, 1e-13);
    assert_close(pq_re, 1.0, 1e-12);
    assert_near(pq_im, 0.0, 1e-12);
    hunting_hopf_list_free(h);
    hunting_system_free(s);
    assert_string_equal(hunting_hopf_type_name(HUNTING_HOPF_SUBCRITICAL), "subcritical");
    assert_null(hunting_hopf_type_name(7));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_closed_form_constant_conicity),
        cmocka_unit_test(test_model_md_values),
        cmocka_unit_test(test_paper_hopf_speeds),
        cmocka_unit_test(test_l1_stuart_landau),
        cmocka_unit_test(test_l1_bautin),
        cmocka_unit_test(test_l1_brusselator),
        cmocka_unit_test(test_lyapunov_first_direct),
        cmocka_unit_test(test_wheelset_l1_analytic_vs_fd),
        cmocka_unit_test(test_amplitude_prediction),
        cmocka_unit_test(test_neutral_saddle_is_not_hopf),
        cmocka_unit_test(test_close_pair),
        cmocka_unit_test(test_none_in_range),
        cmocka_unit_test(test_non_normal_3d_and_degenerate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
