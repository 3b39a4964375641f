/* The rule behind issue 9, tested: no analysis returns success with a
 * non-finite number in its result.  Every public analysis runs on a system
 * whose right-hand side, Jacobian, second or third derivative writes NaN or
 * +inf from its K-th call on (or at its K-th call only), for several K; each
 * run must either fail (any status but HUNTING_OK, with a message) or return
 * only finite values in every output field.
 *
 * The system: the Bautin normal form of oracles.h, shifted so that its
 * equilibrium sits at X0 = (0.3, -0.2) (Newton has to iterate), with
 * beta2 = -1, s = -1: a supercritical Hopf point at beta1 = 0, a
 * generalised Hopf point at beta2 = 0 for the critical line.  A second copy
 * supplies only the right-hand side (finite-difference derivatives).
 *
 * Known failures in code owned by other streams of issue 9 are listed in
 * KNOWN below with the defect they belong to; they are reported, not
 * asserted, until that work lands.  Everything else is asserted. */
#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "oracles.h"
#include "hunting/hunting.h"

static const double X0[2] = {0.3, -0.2};

enum { T_RHS, T_JAC, T_D2, T_D3, T_FD_RHS, T_COUNT };
static const char *const target_name[T_COUNT] = {"rhs", "jacobian", "d2", "d3", "rhs (fd only)"};

/* The poison: callback `target` writes `bad` into its first output from its
 * K-th call on (once = 0) or at its K-th call only (once = 1). */
static struct {
    int target, once;
    long K, calls;
    double bad;
} poison;

static void shift(const double *x, double *y)
{
    y[0] = x[0] - X0[0];
    y[1] = x[1] - X0[1];
}

static void spoil(int target, double *out)
{
    if (poison.target != target && !(poison.target == T_FD_RHS && target == T_RHS)) return;
    long k = poison.calls++;
    if (poison.once ? k == poison.K : k >= poison.K) out[0] = poison.bad;
}

static int p_rhs(const double *x, const double *p, double *f, void *user)
{
    double y[2];
    shift(x, y);
    int rc = bautin_rhs(y, p, f, user);
    spoil(T_RHS, f);
    return rc;
}

static int p_jac(const double *x, const double *p, double *jac, void *user)
{
    double y[2];
    shift(x, y);
    int rc = bautin_jac(y, p, jac, user);
    spoil(T_JAC, jac);
    return rc;
}

static int p_d2(const double *x, const double *p, const double *u, const double *v, double *o,
                void *user)
{
    double y[2];
    shift(x, y);
    int rc = bautin_d2(y, p, u, v, o, user);
    spoil(T_D2, o);
    return rc;
}

static int p_d3(const double *x, const double *p, const double *u, const double *v,
                const double *w, double *o, void *user)
{
    double y[2];
    shift(x, y);
    int rc = bautin_d3(y, p, u, v, w, o, user);
    spoil(T_D3, o);
    return rc;
}

enum { B1, B2, S };

static hunting_system *make_system(int analytic)
{
    static const char *names[] = {"beta1", "beta2", "s"};
    const double vals[] = {0.1, -1.0, -1.0};
    hunting_system *s = NULL;
    assert_ok(hunting_system_create(&s, 2, 3, names, vals, p_rhs, NULL));
    if (analytic) {
        assert_ok(hunting_system_set_jacobian(s, p_jac));
        assert_ok(hunting_system_set_d2(s, p_d2));
        assert_ok(hunting_system_set_d3(s, p_d3));
    }
    return s;
}

/* ---- result checking ------------------------------------------------------ */

static int nfinite_bad; /* non-finite fields seen in the current result */

static void chk(int n, const double *v)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i])) nfinite_bad++;
}

static void chk1(double v) { chk(1, &v); }

/* ---- the analyses ---------------------------------------------------------- */

typedef int (*analysis_fn)(const hunting_system *s);

static int a_eigenvalues(const hunting_system *s)
{
    double re[2], im[2];
    int rc = hunting_eigenvalues(s, X0, re, im);
    if (rc == HUNTING_OK) chk(2, re), chk(2, im);
    return rc;
}

static int a_equilibrium_solve(const hunting_system *s)
{
    double x[2] = {0, 0};
    int rc = hunting_equilibrium_solve(s, x);
    if (rc == HUNTING_OK) chk(2, x);
    return rc;
}

static int a_equilibrium_follow(const hunting_system *s)
{
    const double pv[4] = {-0.2, -0.1, 0.05, 0.2};
    double xs[8];
    int rc = hunting_equilibrium_follow(s, B1, 4, pv, NULL, xs);
    if (rc == HUNTING_OK) chk(8, xs);
    return rc;
}

static int a_eigenvalue_sweep(const hunting_system *s)
{
    const double pv[3] = {-0.2, 0.05, 0.2};
    double xs[6], re[6], im[6];
    int rc = hunting_eigenvalue_sweep(s, B1, 3, pv, NULL, xs, re, im);
    if (rc == HUNTING_OK) chk(6, xs), chk(6, re), chk(6, im);
    return rc;
}

static void chk_hopf_list(const hunting_hopf_list *h)
{
    for (size_t i = 0; i < hunting_hopf_count(h); i++) {
        double p, om, l1, c1, x[2], qr[2], qi[2], pr[2], pi[2], dmu, coeff, side;
        int type;
        size_t unst;
        assert_ok(hunting_hopf_param(h, i, &p));
        assert_ok(hunting_hopf_omega(h, i, &om));
        assert_ok(hunting_hopf_lyapunov(h, i, &l1, &c1));
        assert_ok(hunting_hopf_type(h, i, &type));
        assert_ok(hunting_hopf_state(h, i, x));
        assert_ok(hunting_hopf_eigenvectors(h, i, qr, qi, pr, pi));
        assert_ok(hunting_hopf_transversality(h, i, &dmu));
        assert_ok(hunting_hopf_unstable_count(h, i, &unst));
        chk1(p), chk1(om), chk1(l1), chk1(c1), chk(2, x), chk(2, qr), chk(2, qi), chk(2, pr);
        chk(2, pi), chk1(dmu);
        for (size_t k = 0; k < 2; k++)
            if (hunting_hopf_amplitude(h, i, k, &coeff, &side) == HUNTING_OK) chk1(coeff), chk1(side);
    }
}

static int a_hopf_find(const hunting_system *s)
{
    hunting_hopf_list *h = NULL;
    int rc = hopf_find_ngrid(s, B1, -0.5, 0.7, NULL, 12, &h);
    if (rc == HUNTING_OK) chk_hopf_list(h);
    hunting_hopf_list_free(h);
    return rc;
}

/* A copy of s at the Hopf point beta1 = 0 (and at the GH point, beta2 = 0). */
static hunting_system *copy_at_hopf(const hunting_system *s, int gh)
{
    hunting_system *c = NULL;
    assert_ok(hunting_system_copy(&c, s));
    assert_ok(hunting_system_set_param(c, B1, 0.0));
    if (gh) assert_ok(hunting_system_set_param(c, B2, 0.0));
    return c;
}

static int a_lyapunov_first(const hunting_system *s)
{
    hunting_system *c = copy_at_hopf(s, 0);
    double om, l1, c1;
    int rc = hunting_lyapunov_first(c, X0, &om, &l1, &c1);
    if (rc == HUNTING_OK) chk1(om), chk1(l1), chk1(c1);
    hunting_system_free(c);
    return rc;
}

static int a_lyapunov_second(const hunting_system *s)
{
    hunting_system *c = copy_at_hopf(s, 1);
    double om, l1, l2, c2;
    int rc = hunting_lyapunov_second(c, X0, &om, &l1, &l2, &c2);
    if (rc == HUNTING_OK) chk1(om), chk1(l1), chk1(l2), chk1(c2);
    hunting_system_free(c);
    return rc;
}

static int a_hopf_refine(const hunting_system *s)
{
    double x[2] = {0.31, -0.19}, p = 0.02, om = 0.9;
    int rc = hunting_hopf_refine(s, B1, x, &p, &om);
    if (rc == HUNTING_OK) chk(2, x), chk1(p), chk1(om);
    return rc;
}

static int a_integrate(const hunting_system *s)
{
    const double x0[2] = {0.5, -0.2};
    hunting_trajectory *tr = NULL;
    int rc = hunting_integrate(s, x0, 0.0, 3.0, 1e-8, 1e-10, 2000, &tr);
    if (rc == HUNTING_OK)
        for (size_t i = 0; i < hunting_trajectory_count(tr); i++) {
            double t, x[2];
            assert_ok(hunting_trajectory_point(tr, i, &t, x));
            chk1(t), chk(2, x);
        }
    hunting_trajectory_free(tr);
    return rc;
}

static void chk_branch(const hunting_cycle_branch *b)
{
    for (size_t i = 0; i < hunting_cycle_count(b); i++) {
        double p, T, mn, mx, x[2], re[2], im[2];
        int stable;
        assert_ok(hunting_cycle_point(b, i, &p, &T, &stable));
        chk1(p), chk1(T);
        for (size_t k = 0; k < 2; k++) {
            assert_ok(hunting_cycle_extent(b, i, k, &mn, &mx));
            chk1(mn), chk1(mx);
        }
        assert_ok(hunting_cycle_state(b, i, x));
        assert_ok(hunting_cycle_multipliers(b, i, re, im));
        chk(2, x), chk(2, re), chk(2, im);
    }
    for (size_t j = 0; j < hunting_cycle_special_count(b); j++) {
        int type;
        double p, T, amp;
        size_t after;
        assert_ok(hunting_cycle_special(b, j, &type, &p, &T, &amp, &after));
        chk1(p), chk1(T), chk1(amp);
    }
    int found = 0, why = 0, stable = 0;
    double p = 0, amp = 0;
    assert_ok(hunting_cycle_nonlinear_critical(b, &found, &p, &amp, &why, NULL));
    if (found) chk1(p), chk1(amp);
    assert_ok(hunting_cycle_lowest(b, &found, &p, &amp, &stable));
    if (found) chk1(p), chk1(amp);
}

static int a_cycles(const hunting_system *s)
{
    hunting_options *o = NULL;
    assert_ok(hunting_options_create(&o, HUNTING_ANALYSIS_CYCLES));
    assert_ok(hunting_options_set_int(o, HUNTING_CYCLES_OPT_MAX_POINTS, (long long)(6)));
    assert_ok(hunting_options_set_double(o, HUNTING_CYCLES_OPT_DS, 0.05));
    hunting_cycle_branch *b = NULL;
    int rc = hunting_cycles_from_point(s, B1, 0.0, X0, o, &b);
    if (rc == HUNTING_OK) chk_branch(b);
    hunting_cycle_branch_free(b);
    hunting_options_free(o);
    return rc;
}

static void chk_curve(const hunting_curve *c)
{
    for (size_t i = 0; i < hunting_curve_count(c); i++) {
        double p1, p2, p3, om, l1, c1;
        assert_ok(hunting_curve_point(c, i, &p1, &p2, &p3, &om, &l1, &c1));
        chk1(p1), chk1(p2), chk1(p3), chk1(om), chk1(l1), chk1(c1);
    }
    for (size_t j = 0; j < hunting_curve_special_count(c); j++) {
        int type;
        double p1, p2, l2, c2;
        size_t after;
        assert_ok(hunting_curve_special(c, j, &type, &p1, &p2, &l2, &c2, &after));
        chk1(p1), chk1(p2);
        if (type == HUNTING_CURVE_GH) chk1(l2), chk1(c2); /* NaN elsewhere, as documented */
    }
}

static int a_hopf_curve(const hunting_system *s)
{
    hunting_curve *c = NULL;
    int rc = hopf_curve_sc(s, B1, B2, -0.5, 0.7, NULL, -1.0, 0.5, 1.0, 1.0, 40, &c);
    if (rc == HUNTING_OK) chk_curve(c);
    hunting_curve_free(c);
    return rc;
}

static int a_critical_line(const hunting_system *s)
{
    hunting_curve *c = NULL;
    int rc = critical_line_r(s, B1, B2, S, -0.5, 0.7, NULL, -1.0, 0.5, -1.5, -0.5, -1.0, 20,
                                   &c);
    if (rc == HUNTING_OK) chk_curve(c);
    hunting_curve_free(c);
    return rc;
}

/* Every cell of this map has a Hopf point (beta1 = 0): NaN, documented as
 * "no Hopf point", is a silent failure here. */
static int a_map(const hunting_system *s)
{
    double p1[4], l1[4];
    int rc = map_arrays(s, B1, B2, S, -0.5, 0.7, NULL, -1.0, -0.5, 2, -1.5, -0.5, 2, 1, p1, l1, NULL);
    if (rc == HUNTING_OK) chk(4, p1), chk(4, l1);
    return rc;
}

static const struct {
    const char *name;
    analysis_fn fn;
} analyses[] = {
    {"eigenvalues", a_eigenvalues},
    {"equilibrium_solve", a_equilibrium_solve},
    {"equilibrium_follow", a_equilibrium_follow},
    {"eigenvalue_sweep", a_eigenvalue_sweep},
    {"hopf_find", a_hopf_find},
    {"lyapunov_first", a_lyapunov_first},
    {"lyapunov_second", a_lyapunov_second},
    {"hopf_refine", a_hopf_refine},
    {"integrate", a_integrate},
    {"cycles", a_cycles},
    {"hopf_curve", a_hopf_curve},
    {"critical_line", a_critical_line},
    {"map", a_map},
};
#define NANALYSES (sizeof analyses / sizeof analyses[0])

/* Failures found in code other streams of issue 9 own: analysis name, the
 * poisoned callback (-1: any) and the defect.  Reported (printed) but not
 * asserted until that work lands; remove an entry when its fix is merged. */
static const struct {
    const char *analysis;
    int target;
    const char *defect;
} KNOWN[] = {
    /* none left: D2 (map), the GH l2 and the transversality are fixed; this
     * entry names no analysis, so it never matches */
    {"", 0, ""},
};
#define NKNOWN (sizeof KNOWN / sizeof KNOWN[0])

static const char *known_defect(const char *analysis, int target)
{
    for (size_t k = 0; k < NKNOWN; k++)
        if (strcmp(KNOWN[k].analysis, analysis) == 0 &&
            (KNOWN[k].target < 0 || KNOWN[k].target == target))
            return KNOWN[k].defect;
    return NULL;
}

/* First the clean systems: every analysis succeeds with finite values (so a
 * failure under poison is the poison's doing, and the checks can fail). */
static void test_clean_runs_succeed(void **state)
{
    (void)state;
    for (int analytic = 0; analytic <= 1; analytic++) {
        hunting_system *s = make_system(analytic);
        poison.target = -1;
        for (size_t a = 0; a < NANALYSES; a++) {
            nfinite_bad = 0;
            hunting_clear_error();
            int rc = analyses[a].fn(s);
            if (rc != HUNTING_OK)
                fail_msg("clean %s (%s derivatives) failed: %d %s", analyses[a].name,
                         analytic ? "analytic" : "fd", rc, hunting_last_error());
            if (nfinite_bad) fail_msg("clean %s: %d non-finite fields", analyses[a].name, nfinite_bad);
        }
        hunting_system_free(s);
    }
}

static void test_no_silent_nan(void **state)
{
    (void)state;
    static const long Ks[] = {0, 1, 2, 3, 5, 8, 13, 30, 100, 400};
    static const double bads[] = {NAN, INFINITY};
    hunting_system *sa = make_system(1), *sf = make_system(0);
    int silent = 0, known = 0, runs = 0, failed_runs = 0;
    for (int t = 0; t < T_COUNT; t++)
        for (int once = 0; once <= 1; once++)
            for (size_t b = 0; b < 2; b++)
                for (size_t k = 0; k < sizeof Ks / sizeof Ks[0]; k++)
                    for (size_t a = 0; a < NANALYSES; a++) {
                        poison.target = t;
                        poison.once = once;
                        poison.K = Ks[k];
                        poison.calls = 0;
                        poison.bad = bads[b];
                        nfinite_bad = 0;
                        hunting_clear_error();
                        int rc = analyses[a].fn(t == T_FD_RHS ? sf : sa);
                        runs++;
                        if (rc != HUNTING_OK) {
                            failed_runs++;
                            if (hunting_last_error()[0] == '\0') {
                                printf("FAIL %s: status %d without a message (%s %s K=%ld %s)\n",
                                       analyses[a].name, rc, target_name[t], once ? "once" : "from",
                                       Ks[k], b ? "inf" : "nan");
                                silent++;
                            }
                            continue;
                        }
                        if (nfinite_bad == 0) continue;
                        const char *d = known_defect(analyses[a].name, t);
                        printf("%s %s: OK with %d non-finite fields (%s %s K=%ld %s)%s%s\n",
                               d ? "KNOWN" : "FAIL", analyses[a].name, nfinite_bad,
                               target_name[t], once ? "once at" : "from", Ks[k],
                               b ? "inf" : "nan", d ? ": " : "", d ? d : "");
                        if (d) known++;
                        else silent++;
                    }
    poison.target = -1;
    printf("%d runs, %d failed with a status, %d known (other streams), %d silent\n", runs,
           failed_runs, known, silent);
    hunting_system_free(sa);
    hunting_system_free(sf);
    assert_int_equal(silent, 0);
}

/* The Stuart-Landau oscillator (equilibrium exactly 0 for every mu) whose
 * Jacobian is NaN only for 1e-7 < |mu| < 1e-4: the scan (grid node mu = 0
 * is the Hopf point) and l1 are clean; mu' = d Re(lambda)/d mu, by central
 * differences at mu = +-6e-6, is not. */
static int sl2_rhs(const double *x, const double *p, double *f, void *user)
{
    (void)user;
    double r2 = x[0] * x[0] + x[1] * x[1];
    f[0] = p[0] * x[0] - 2 * x[1] - r2 * x[0];
    f[1] = 2 * x[0] + p[0] * x[1] - r2 * x[1];
    return 0;
}

/* the exact Jacobian of sl2_rhs */
static void sl2_jac_exact(const double *x, const double *p, double *j)
{
    double a = x[0], b = x[1], r2 = a * a + b * b;
    j[0] = p[0] - r2 - 2 * a * a;
    j[1] = 2 - 2 * a * b;
    j[2] = -2 - 2 * a * b;
    j[3] = p[0] - r2 - 2 * b * b;
}

static int sl2_jac_nan_beside(const double *x, const double *p, double *j, void *user)
{
    (void)user;
    sl2_jac_exact(x, p, j);
    if (fabs(p[0]) > 1e-7 && fabs(p[0]) < 1e-4) j[0] = NAN;
    return 0;
}

static void test_nan_jacobian_beside_the_hopf_point(void **state)
{
    (void)state;
    static const char *names[] = {"mu"};
    double mu = 0;
    hunting_system *s = NULL;
    assert_ok(hunting_system_create(&s, 2, 1, names, &mu, sl2_rhs, NULL));
    assert_ok(hunting_system_set_jacobian(s, sl2_jac_nan_beside));
    hunting_hopf_list *h = NULL;
    nfinite_bad = 0;
    hunting_clear_error();
    int rc = hopf_find_ngrid(s, 0, -1.0, 1.5, NULL, 10, &h);
    if (rc == HUNTING_OK) chk_hopf_list(h);
    hunting_hopf_list_free(h);
    hunting_system_free(s);
    /* the Jacobian is not finite next to the Hopf point: the search must
     * say so (neither return a NaN nor drop the point) */
    if (rc != HUNTING_ENONFINITE) fail_msg("hunting_hopf_find: status %d, not HUNTING_ENONFINITE", rc);
    assert_true(hunting_last_error()[0] != '\0');
    assert_int_equal(nfinite_bad, 0);
}

/* The same oscillator with the Jacobian NaN only within 1e-9 of
 * |mu| = cbrt(eps), where the central difference of mu' = d Re(lambda)/d mu
 * at the Hopf point mu = 0 evaluates it (hopf.c, h = cbrt(eps) (1 + |p|)):
 * the branch, the located zero and l1 are clean, mu' is not computable.  A
 * NaN mu' must neither be returned nor taken for "zero transversality" (the
 * point dropped, status OK). */
static int sl2_jac_nan_at_h(const double *x, const double *p, double *j, void *user)
{
    (void)user;
    sl2_jac_exact(x, p, j);
    if (fabs(fabs(p[0]) - cbrt(DBL_EPSILON)) < 1e-9) j[3] = NAN;
    return 0;
}

static void test_nan_transversality_fails(void **state)
{
    (void)state;
    static const char *names[] = {"mu"};
    double mu = 0;
    hunting_system *s = NULL;
    assert_ok(hunting_system_create(&s, 2, 1, names, &mu, sl2_rhs, NULL));
    for (size_t ngrid = 1; ngrid <= 16; ngrid++) {
        assert_ok(hunting_system_set_jacobian(s, NULL));
        hunting_hopf_list *h = NULL;
        /* the clean system: one Hopf point at mu = 0 with mu' = 1 */
        assert_ok(hopf_find_ngrid(s, 0, -1.0, 1.5, NULL, ngrid, &h));
        assert_int_equal(hunting_hopf_count(h), 1);
        double dmu;
        assert_ok(hunting_hopf_transversality(h, 0, &dmu));
        assert_true(fabs(dmu - 1.0) < 1e-6);
        hunting_hopf_list_free(h);
        h = NULL;
        assert_ok(hunting_system_set_jacobian(s, sl2_jac_nan_at_h));
        hunting_clear_error();
        int rc = hopf_find_ngrid(s, 0, -1.0, 1.5, NULL, ngrid, &h);
        if (rc != HUNTING_ENONFINITE)
            fail_msg("ngrid %zu: status %d (%zu points), not HUNTING_ENONFINITE", ngrid, rc,
                     hunting_hopf_count(h));
        assert_true(strstr(hunting_last_error(), "not finite") != NULL);
        assert_null(h);
    }
    hunting_system_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_clean_runs_succeed),
        cmocka_unit_test(test_no_silent_nan),
        cmocka_unit_test(test_nan_jacobian_beside_the_hopf_point),
        cmocka_unit_test(test_nan_transversality_fails),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
