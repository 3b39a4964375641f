/* Second Lyapunov coefficient (hunting_lyapunov_second) against exact values.
 *
 * Oracles:
 *  - the Bautin form w' = (beta1 + i) w + beta2 w|w|^2 + s w|w|^4 (oracles.h):
 *    with <q,q> = 1, w = sqrt(2) z e^{i phi}, so c1 = 2 beta2 and c2 = 4 s
 *    exactly (the form is its own normal form, for every beta2);
 *  - the same with a coupled stable direction, rotationally symmetric,
 *      w' = i w + beta2 w|w|^2 + s w|w|^4 + a w x3,  x3' = -lam x3 + b |w|^2.
 *    The centre manifold is x3 = h1 |w|^2 + h2 |w|^4 + ..., and invariance,
 *    -lam h + b r = h'(r) 2 r (beta2 r + s r^2 + a h) with r = |w|^2, gives
 *    h1 = b / lam, h2 = -2 h1 (beta2 + a h1) / lam.  The reduced field
 *    w' = w (i + (beta2 + a h1) |w|^2 + (s + a h2) |w|^4) has only resonant
 *    terms, and the parametrisation x1 + i x2 = w, x3 = h(|w|^2) has no
 *    w^2 wbar term (h21 = 0, so <p, h21> = 0 holds): it IS Kuznetsov's
 *    normalisation, and
 *      c1 = 2 (beta2 + a b / lam),  c2 = 4 (s - 2 a b (beta2 + a b / lam) / lam^2)
 *    exactly, also where c1 != 0 (this exercises the c1-terms of h31, h22);
 *  - invariance: an orthogonal change of coordinates maps q, p, h_jk
 *    covariantly (exact for any c1); a near-identity nonlinear change with
 *    orthogonal linear part, x = R S(y) with polynomial shears S, leaves c2
 *    unchanged where c1 = 0 (then c2 is unique for |q| = 1);
 *  - time scaling: omega f has c1, c2 times omega, so l2 = Re(c2)/omega is
 *    unchanged and c2_real scales (the two conventions of hopf.h).
 * The transformed systems are built as exact polynomials (degree <= 7, terms
 * above degree 7 dropped: c2 depends on the 5-jet only) with analytic
 * Jacobian, B and C from the polynomial's partial derivatives. */
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "oracles.h"
#include "hunting/hunting.h"

/* ---- exact polynomials in up to three variables ------------------------------ */

#define NV 3
#define DEG 7
typedef struct {
    double c[DEG + 1][DEG + 1][DEG + 1]; /* c[i][j][k]: x1^i x2^j x3^k, i+j+k <= DEG */
} poly;

static void p_zero(poly *a) { memset(a, 0, sizeof *a); }

/* a += s b */
static void p_axpy(poly *a, double s, const poly *b)
{
    for (int i = 0; i <= DEG; i++)
        for (int j = 0; i + j <= DEG; j++)
            for (int k = 0; i + j + k <= DEG; k++) a->c[i][j][k] += s * b->c[i][j][k];
}

/* out = a b, truncated to degree DEG (out may not alias a or b) */
static void p_mul(poly *out, const poly *a, const poly *b)
{
    p_zero(out);
    for (int i = 0; i <= DEG; i++)
        for (int j = 0; i + j <= DEG; j++)
            for (int k = 0; i + j + k <= DEG; k++) {
                double v = a->c[i][j][k];
                if (v == 0.0) continue;
                for (int l = 0; i + j + k + l <= DEG; l++)
                    for (int m = 0; i + j + k + l + m <= DEG; m++)
                        for (int o = 0; i + j + k + l + m + o <= DEG; o++)
                            out->c[i + l][j + m][k + o] += v * b->c[l][m][o];
            }
}

/* add coef x1^i x2^j x3^k */
static void p_term(poly *a, double coef, int i, int j, int k) { a->c[i][j][k] += coef; }

/* out = d a / d x_v */
static void p_diff(poly *out, const poly *a, int v)
{
    p_zero(out);
    for (int i = 0; i <= DEG; i++)
        for (int j = 0; i + j <= DEG; j++)
            for (int k = 0; i + j + k <= DEG; k++) {
                double c = a->c[i][j][k];
                if (c == 0.0) continue;
                if (v == 0 && i > 0) out->c[i - 1][j][k] += i * c;
                if (v == 1 && j > 0) out->c[i][j - 1][k] += j * c;
                if (v == 2 && k > 0) out->c[i][j][k - 1] += k * c;
            }
}

static double p_eval(const poly *a, const double *x, int n)
{
    double pw[NV][DEG + 1];
    for (int v = 0; v < NV; v++) {
        pw[v][0] = 1.0;
        for (int e = 1; e <= DEG; e++) pw[v][e] = pw[v][e - 1] * (v < n ? x[v] : 0.0);
    }
    double s = 0;
    for (int i = 0; i <= DEG; i++)
        for (int j = 0; i + j <= DEG; j++)
            for (int k = 0; i + j + k <= DEG; k++)
                if (a->c[i][j][k] != 0.0) s += a->c[i][j][k] * pw[0][i] * pw[1][j] * pw[2][k];
    return s;
}

/* out = a(P[0], P[1], P[2]), truncated (P: polynomials, the unused ones zero) */
static void p_subst(poly *out, const poly *a, const poly *P)
{
    poly *pw = malloc(NV * (DEG + 1) * sizeof *pw), *t = malloc(2 * sizeof *t);
    assert_non_null(pw);
    assert_non_null(t);
    for (int v = 0; v < NV; v++) {
        p_zero(&pw[v * (DEG + 1)]);
        pw[v * (DEG + 1)].c[0][0][0] = 1.0;
        for (int e = 1; e <= DEG; e++) p_mul(&pw[v * (DEG + 1) + e], &pw[v * (DEG + 1) + e - 1], &P[v]);
    }
    p_zero(out);
    for (int i = 0; i <= DEG; i++)
        for (int j = 0; i + j <= DEG; j++)
            for (int k = 0; i + j + k <= DEG; k++) {
                double c = a->c[i][j][k];
                if (c == 0.0) continue;
                p_mul(&t[0], &pw[0 * (DEG + 1) + i], &pw[1 * (DEG + 1) + j]);
                p_mul(&t[1], &t[0], &pw[2 * (DEG + 1) + k]);
                p_axpy(out, c, &t[1]);
            }
    free(pw);
    free(t);
}

/* ---- a polynomial vector field as a hunting_system ---------------------------- */

struct psys {
    int n;
    poly f[NV], J[NV][NV], B[NV][NV][NV], C[NV][NV][NV][NV];
};

static void psys_finish(struct psys *ps)
{
    int n = ps->n;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            p_diff(&ps->J[i][j], &ps->f[i], j);
            for (int k = 0; k < n; k++) {
                p_diff(&ps->B[i][j][k], &ps->J[i][j], k);
                for (int l = 0; l < n; l++) p_diff(&ps->C[i][j][k][l], &ps->B[i][j][k], l);
            }
        }
}

static int ps_rhs(const double *x, const double *p, double *f, void *user)
{
    (void)p;
    const struct psys *ps = user;
    for (int i = 0; i < ps->n; i++) f[i] = p_eval(&ps->f[i], x, ps->n);
    return 0;
}
static int ps_jac(const double *x, const double *p, double *J, void *user)
{
    (void)p;
    const struct psys *ps = user;
    int n = ps->n;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) J[i + n * j] = p_eval(&ps->J[i][j], x, n);
    return 0;
}
static int ps_d2(const double *x, const double *p, const double *u, const double *v, double *o,
                 void *user)
{
    (void)p;
    const struct psys *ps = user;
    int n = ps->n;
    for (int i = 0; i < n; i++) {
        double s = 0;
        for (int j = 0; j < n; j++)
            for (int k = 0; k < n; k++) s += p_eval(&ps->B[i][j][k], x, n) * u[j] * v[k];
        o[i] = s;
    }
    return 0;
}
static int ps_d3(const double *x, const double *p, const double *u, const double *v,
                 const double *w, double *o, void *user)
{
    (void)p;
    const struct psys *ps = user;
    int n = ps->n;
    for (int i = 0; i < n; i++) {
        double s = 0;
        for (int j = 0; j < n; j++)
            for (int k = 0; k < n; k++)
                for (int l = 0; l < n; l++)
                    s += p_eval(&ps->C[i][j][k][l], x, n) * u[j] * v[k] * w[l];
        o[i] = s;
    }
    return 0;
}

static hunting_system *psys_make(struct psys *ps)
{
    hunting_system *s;
    psys_finish(ps);
    assert_ok(hunting_system_create(&s, (size_t)ps->n, 0, NULL, NULL, ps_rhs, ps));
    assert_ok(hunting_system_set_jacobian(s, ps_jac));
    assert_ok(hunting_system_set_d2(s, ps_d2));
    assert_ok(hunting_system_set_d3(s, ps_d3));
    return s;
}

/* Bautin form at beta1 = 0 (n = 2), or with the coupled stable direction
 * (n = 3): w' = i w + (beta2 + i gam) w|w|^2 + s w|w|^4 + a w x3,
 * x3' = -lam x3 + b|w|^2.  gam changes Im c1 only (and Im c2). */
static struct psys *coupled_g(int n, double beta2, double gam, double s, double a, double b,
                              double lam)
{
    struct psys *ps = calloc(1, sizeof *ps);
    assert_non_null(ps);
    ps->n = n;
    for (int c = 0; c < 2; c++) {
        poly *f = &ps->f[c];
        int e1 = c == 0, e2 = c == 1; /* the factor x1 or x2 of w |w|^2k */
        p_term(f, c == 0 ? 0.0 : 1.0, 1, 0, 0);
        p_term(f, c == 0 ? -1.0 : 0.0, 0, 1, 0);
        /* beta2 (x1^2 + x2^2) x_c */
        p_term(f, beta2, 2 + e1, e2, 0);
        p_term(f, beta2, e1, 2 + e2, 0);
        /* i gam w |w|^2: (-gam x2 r2, gam x1 r2) */
        p_term(f, c == 0 ? -gam : gam, 2 + e2, e1, 0);
        p_term(f, c == 0 ? -gam : gam, e2, 2 + e1, 0);
        /* s (x1^2 + x2^2)^2 x_c */
        p_term(f, s, 4 + e1, e2, 0);
        p_term(f, 2 * s, 2 + e1, 2 + e2, 0);
        p_term(f, s, e1, 4 + e2, 0);
        if (n == 3) p_term(f, a, e1, e2, 1);
    }
    if (n == 3) {
        p_term(&ps->f[2], -lam, 0, 0, 1);
        p_term(&ps->f[2], b, 2, 0, 0);
        p_term(&ps->f[2], b, 0, 2, 0);
    }
    return ps;
}

static struct psys *coupled(int n, double beta2, double s, double a, double b, double lam)
{
    return coupled_g(n, beta2, 0.0, s, a, b, lam);
}

/* The field in y for x = R y (R orthogonal, n x n row-major): R^T f(R y). */
static void rotate(struct psys *ps, const double *R)
{
    int n = ps->n;
    poly P[NV], *g = malloc(NV * sizeof *g);
    assert_non_null(g);
    for (int i = 0; i < NV; i++) {
        p_zero(&P[i]);
        if (i < n)
            for (int j = 0; j < n; j++) P[i].c[j == 0][j == 1][j == 2] = R[i * n + j];
    }
    for (int i = 0; i < n; i++) p_subst(&g[i], &ps->f[i], P);
    for (int i = 0; i < n; i++) {
        p_zero(&ps->f[i]);
        for (int j = 0; j < n; j++) p_axpy(&ps->f[i], R[j * n + i], &g[j]);
    }
    free(g);
}

/* The field in y for x = S(y) = y + phi(y) e_k (phi free of y_k and of
 * constant and linear terms): y' = DS^-1 f(S(y)) = g - e_k (grad phi . g). */
static void shear(struct psys *ps, int kv, const poly *phi)
{
    int n = ps->n;
    poly P[NV], *g = malloc((NV + 2) * sizeof *g);
    assert_non_null(g);
    poly *dphi = &g[NV], *t = &g[NV + 1];
    for (int i = 0; i < NV; i++) {
        p_zero(&P[i]);
        if (i < n) P[i].c[i == 0][i == 1][i == 2] = 1.0;
    }
    p_axpy(&P[kv], 1.0, phi);
    for (int i = 0; i < n; i++) p_subst(&g[i], &ps->f[i], P);
    for (int i = 0; i < n; i++) ps->f[i] = g[i];
    for (int j = 0; j < n; j++) {
        p_diff(dphi, phi, j);
        p_mul(t, dphi, &g[j]);
        p_axpy(&ps->f[kv], -1.0, t);
    }
    free(g);
}

/* Rotation matrices (row-major). */
static void rot2(double th, int reflect, double *R)
{
    double c = cos(th), s = sin(th), m = reflect ? -1.0 : 1.0;
    R[0] = c, R[1] = -s * m;
    R[2] = s, R[3] = c * m;
}
static void rot3(double a, double b, double c, double *R)
{
    double Rz[9] = {cos(a), -sin(a), 0, sin(a), cos(a), 0, 0, 0, 1};
    double Rx[9] = {1, 0, 0, 0, cos(b), -sin(b), 0, sin(b), cos(b)};
    double Ry[9] = {cos(c), 0, sin(c), 0, 1, 0, -sin(c), 0, cos(c)};
    double T[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            T[i * 3 + j] = 0;
            for (int k = 0; k < 3; k++) T[i * 3 + j] += Rz[i * 3 + k] * Rx[k * 3 + j];
        }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            R[i * 3 + j] = 0;
            for (int k = 0; k < 3; k++) R[i * 3 + j] += T[i * 3 + k] * Ry[k * 3 + j];
        }
}

/* A generic near-identity change x = R S3(S2(S1(y))) with quadratic and cubic
 * shears (n = 2 or 3). */
static void scramble(struct psys *ps, double th)
{
    int n = ps->n;
    poly phi;
    double R[9];
    if (n == 2) rot2(th, 0, R);
    else rot3(th, 0.7 * th + 0.3, -0.4 * th + 0.2, R);
    rotate(ps, R);
    /* x1 += phi(y2, y3) */
    p_zero(&phi);
    p_term(&phi, 0.6, 0, 2, 0);
    p_term(&phi, -0.4, 0, 3, 0);
    if (n == 3) {
        p_term(&phi, 0.5, 0, 1, 1);
        p_term(&phi, -0.3, 0, 0, 2);
        p_term(&phi, 0.25, 0, 2, 1);
    }
    shear(ps, 0, &phi);
    /* x2 += phi(y1, y3) */
    p_zero(&phi);
    p_term(&phi, -0.7, 2, 0, 0);
    p_term(&phi, 0.35, 3, 0, 0);
    if (n == 3) {
        p_term(&phi, 0.45, 1, 0, 1);
        p_term(&phi, 0.2, 0, 0, 3);
    }
    shear(ps, 1, &phi);
    if (n == 3) {
        /* x3 += phi(y1, y2) */
        p_zero(&phi);
        p_term(&phi, 0.8, 1, 1, 0);
        p_term(&phi, -0.5, 0, 2, 0);
        p_term(&phi, 0.3, 2, 1, 0);
        shear(ps, 2, &phi);
    }
}

static void scale_time(struct psys *ps, double w)
{
    for (int i = 0; i < ps->n; i++) {
        poly t = ps->f[i];
        p_zero(&ps->f[i]);
        p_axpy(&ps->f[i], w, &t);
    }
}

/* The field in y = x + x0: equilibrium moved to x0 (exact: no degree change). */
static void translate(struct psys *ps, const double *x0)
{
    int n = ps->n;
    poly P[NV], *g = malloc(NV * sizeof *g);
    assert_non_null(g);
    for (int i = 0; i < NV; i++) {
        p_zero(&P[i]);
        if (i < n) {
            P[i].c[i == 0][i == 1][i == 2] = 1.0;
            P[i].c[0][0][0] = -x0[i];
        }
    }
    for (int i = 0; i < n; i++) p_subst(&g[i], &ps->f[i], P);
    for (int i = 0; i < n; i++) ps->f[i] = g[i];
    free(g);
}

static double worst_l2 = 0.0, worst_l1 = 0.0;

/* Check l2, c2_real and l1 at x (omega expected w). */
static void check(hunting_system *s, const double *x, double w, double c1, double c2, double rtol)
{
    double om, l1, l2, c2r, l1f;
    assert_ok(hunting_lyapunov_second(s, x, &om, &l1, &l2, &c2r));
    assert_close(om, w, 1e-12);
    assert_close(c2r, c2, rtol);
    assert_close(l2, c2 / w, rtol);
    assert_near(l1, c1 / w, 1e-9 * (1.0 + fabs(c1 / w)));
    assert_ok(hunting_lyapunov_first(s, x, NULL, &l1f, NULL));
    assert_true(l1 == l1f);
    double e = fabs(c2r - c2) / fmax(fabs(c2), 1e-300);
    if (getenv("L2_VERBOSE")) print_message("  n=%zu omega=%g c1=%g c2=%g: rel. error %.3g\n", hunting_system_dim(s), w, c1, c2, e);
    if (e > worst_l2) worst_l2 = e;
    if (fabs(l1 - c1 / w) > worst_l1) worst_l1 = fabs(l1 - c1 / w);
}

/* ---- the tests ------------------------------------------------------------------ */

static void test_bautin_oracle(void **state)
{
    (void)state;
    worst_l2 = worst_l1 = 0.0;
    const double svals[] = {-1.0, 0.5, 2.5};
    const double b2vals[] = {0.0, 0.01, -0.05, 0.3};
    const double x[2] = {0, 0};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++) {
            hunting_system *s;
            const double pv[3] = {0.0, b2vals[j], svals[i]};
            assert_ok(oracle_make(&s, ORACLE_BAUTIN, 3, pv));
            check(s, x, 1.0, 2.0 * b2vals[j], 4.0 * svals[i], 1e-6);
            /* any output may be NULL */
            assert_ok(hunting_lyapunov_second(s, x, NULL, NULL, NULL, NULL));
            hunting_system_free(s);
        }
    print_message("Bautin oracle: worst rel. error of c2 %.3g, of l1 %.3g (abs)\n", worst_l2,
                  worst_l1);
}

/* The polynomial machinery reproduces the oracle, then orthogonal changes
 * (rotation, reflection, embedding in 3-D with a decoupled and a rotated
 * stable direction) leave l2 unchanged. */
static void test_orthogonal_invariance(void **state)
{
    (void)state;
    worst_l2 = worst_l1 = 0.0;
    const double x2[2] = {0, 0}, x3[3] = {0, 0, 0};
    double R[9];
    for (int refl = 0; refl < 2; refl++)
        for (int k = 0; k < 3; k++) {
            double sv = k == 0 ? -1.0 : k == 1 ? 0.5 : 2.5, b2 = 0.02 * k - 0.01;
            struct psys *ps = coupled(2, b2, sv, 0, 0, 1);
            rot2(0.3 + 1.1 * k, refl, R);
            rotate(ps, R);
            hunting_system *s = psys_make(ps);
            check(s, x2, 1.0, 2 * b2, 4 * sv, 1e-6);
            hunting_system_free(s);
            free(ps);
        }
    for (int k = 0; k < 3; k++) {
        double sv = k == 0 ? -1.0 : k == 1 ? 0.5 : 2.5, b2 = 0.1 * k;
        struct psys *ps = coupled(3, b2, sv, 0, 0, 2.0); /* x3' = -2 x3, decoupled */
        hunting_system *s = psys_make(ps);
        check(s, x3, 1.0, 2 * b2, 4 * sv, 1e-6);
        hunting_system_free(s);
        rot3(0.4 + k, 1.0 - 0.3 * k, 0.7, R);
        rotate(ps, R);
        s = psys_make(ps);
        check(s, x3, 1.0, 2 * b2, 4 * sv, 1e-6);
        hunting_system_free(s);
        free(ps);
    }
    print_message("orthogonal changes: worst rel. error of c2 %.3g\n", worst_l2);
}

/* The coupled stable direction: exact c1, c2 (header comment), also for
 * c1 != 0, in the original and in rotated coordinates. */
static void test_coupled_stable_direction(void **state)
{
    (void)state;
    worst_l2 = worst_l1 = 0.0;
    const double x3[3] = {0, 0, 0};
    const double cases[][6] = {
        /* beta2, s, a, b, lam, gam */
        {0.0, -1.0, 1.0, 1.0, 1.0, 0.0},   {0.3, 0.5, 1.0, 1.0, 1.0, 0.0},
        {-0.2, 2.5, 0.7, -1.3, 2.0, 0.6},  {0.1, -0.4, -1.5, 0.8, 0.5, -1.2},
        {-0.5, 1.0, 1.0, 1.0, 2.0, 0.3},   {0.0, 0.0, 2.0, 1.5, 3.0, 0.9},
    };
    double R[9];
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        double b2 = cases[c][0], sv = cases[c][1], a = cases[c][2], b = cases[c][3],
               lam = cases[c][4];
        double g = b2 + a * b / lam;
        double c1 = 2 * g, c2 = 4 * (sv - 2 * a * b * g / (lam * lam));
        struct psys *ps = coupled_g(3, b2, cases[c][5], sv, a, b, lam);
        hunting_system *s = psys_make(ps);
        check(s, x3, 1.0, c1, c2, 1e-6);
        hunting_system_free(s);
        rot3(0.5 + 0.3 * (double)c, -0.8, 1.2 - 0.2 * (double)c, R);
        rotate(ps, R);
        s = psys_make(ps);
        check(s, x3, 1.0, c1, c2, 1e-6);
        hunting_system_free(s);
        free(ps);
    }
    print_message("coupled stable direction: worst rel. error of c2 %.3g\n", worst_l2);
}

/* Near-identity nonlinear changes with orthogonal linear part, where
 * Re c1 = 0 (2-D Bautin with beta2 = 0; 3-D coupled with beta2 = -a b / lam):
 * Re c2 = 4 s is then invariant (the leading coefficient of the return map's
 * displacement, a5 rho^5, does not change under rho -> rho + O(rho^2)).  Im c1
 * = 2 gam != 0 makes the c1-term -3 G21 h20 of h31 count, as h20 != 0 here.
 * Also the equilibrium moved off the origin, and time scaled by omega. */
static void test_nonlinear_invariance(void **state)
{
    (void)state;
    worst_l2 = worst_l1 = 0.0;
    const double x2[2] = {0, 0}, x3[3] = {0, 0, 0};
    const double svals[] = {-1.0, 0.5, 2.5};
    for (int k = 0; k < 3; k++) {
        double sv = svals[k];
        struct psys *ps = coupled_g(2, 0.0, 0.8 - 0.6 * k, sv, 0, 0, 1);
        scramble(ps, 0.4 + 0.9 * k);
        hunting_system *s = psys_make(ps);
        /* the change really mixes orders: the quadratic part is not zero */
        double u[2] = {1, 0.3}, o[2];
        assert_ok(hunting_system_d2(s, x2, u, u, o));
        assert_true(fabs(o[0]) + fabs(o[1]) > 0.1);
        check(s, x2, 1.0, 0.0, 4 * sv, 1e-6);
        hunting_system_free(s);
        free(ps);

        double a = 1.0 - 0.5 * k, b = 0.7 + 0.4 * k, lam = 1.5;
        ps = coupled_g(3, -a * b / lam, 0.5 * k - 0.7, sv, a, b, lam);
        scramble(ps, 0.3 + 0.7 * k);
        s = psys_make(ps);
        check(s, x3, 1.0, 0.0, 4 * sv, 1e-6);
        hunting_system_free(s);

        /* off the origin and with omega = 2.5: l2 unchanged, c2_real * omega */
        const double x0[3] = {0.3, -0.2, 0.5};
        translate(ps, x0);
        scale_time(ps, 2.5);
        s = psys_make(ps);
        check(s, x0, 2.5, 0.0, 2.5 * 4 * sv, 1e-6);
        hunting_system_free(s);
        free(ps);
    }
    print_message("nonlinear changes: worst rel. error of c2 %.3g\n", worst_l2);
}

/* Time scaling where c1 != 0 (exact: the whole computation scales). */
static void test_time_scaling(void **state)
{
    (void)state;
    const double x3[3] = {0, 0, 0};
    double b2 = 0.3, sv = 0.5, a = 1.0, b = -0.6, lam = 0.8, w = 0.2;
    double g = b2 + a * b / lam, c1 = 2 * g, c2 = 4 * (sv - 2 * a * b * g / (lam * lam));
    struct psys *ps = coupled_g(3, b2, 0.4, sv, a, b, lam);
    scale_time(ps, w);
    hunting_system *s = psys_make(ps);
    check(s, x3, w, w * c1, w * c2, 1e-6);
    double l2, c2r;
    assert_ok(hunting_lyapunov_second(s, x3, NULL, NULL, &l2, &c2r));
    assert_close(l2, c2, 1e-6); /* l2 = Re(c2) / omega: the unscaled c2 */
    assert_close(c2r, w * c2, 1e-6);
    hunting_system_free(s);
    free(ps);
}

/* Without an analytic C, D and E are differences of differences (hopf.h):
 * still finite and roughly right on these smooth polynomial systems (measured
 * worst: 3e-5 with analytic B, 7e-3 from f alone), but far from the 1e-7 of
 * an analytic C; the tolerances only guard against gross failure. */
static void test_fallback_derivatives(void **state)
{
    (void)state;
    const double x0[3] = {0.3, -0.2, 0.5};
    const double tol[3] = {5e-2, 5e-2, 1e-3}; /* f only, + Jacobian, + B */
    for (int k = 0; k < 3; k++) {
        double sv = k == 0 ? -1.0 : k == 1 ? 0.5 : 2.5;
        double a = 1.0 - 0.5 * k, b = 0.7 + 0.4 * k, lam = 1.5;
        struct psys *ps = coupled_g(3, -a * b / lam, 0.5 * k - 0.7, sv, a, b, lam);
        scramble(ps, 0.3 + 0.7 * k);
        translate(ps, x0);
        hunting_system *s = psys_make(ps);
        for (int order = 2; order >= 0; order--) {
            if (order < 3) hunting_system_set_d3(s, NULL);
            if (order < 2) hunting_system_set_d2(s, NULL);
            if (order < 1) hunting_system_set_jacobian(s, NULL);
            double l1, c2r;
            assert_ok(hunting_lyapunov_second(s, x0, NULL, &l1, NULL, &c2r));
            assert_near(l1, 0.0, 1e-6);
            assert_close(c2r, 4 * sv, tol[order]);
            if (getenv("L2_VERBOSE"))
                print_message("  fallback order %d: rel. error of c2 %.3g\n", order,
                              fabs(c2r - 4 * sv) / fabs(4 * sv));
        }
        hunting_system_free(s);
        free(ps);
    }
}

static void test_bad_input(void **state)
{
    (void)state;
    hunting_system *s;
    const double pv[3] = {0.1, 0.0, 1.0}; /* eigenvalues 0.1 +- i: not a Hopf point */
    const double x[2] = {0, 0};
    double l2;
    assert_ok(oracle_make(&s, ORACLE_BAUTIN, 3, pv));
    assert_status(hunting_lyapunov_second(s, x, NULL, NULL, &l2, NULL), HUNTING_ENOTHOPF);
    assert_status(hunting_lyapunov_second(NULL, x, NULL, NULL, &l2, NULL), HUNTING_ENULL);
    assert_status(hunting_lyapunov_second(s, NULL, NULL, NULL, &l2, NULL), HUNTING_ENULL);
    const double xn[2] = {NAN, 0};
    assert_status(hunting_lyapunov_second(s, xn, NULL, NULL, &l2, NULL), HUNTING_ENONFINITE);
    const double xi[2] = {0, INFINITY};
    assert_status(hunting_lyapunov_second(s, xi, NULL, NULL, &l2, NULL), HUNTING_ENONFINITE);
    hunting_system_free(s);

    /* real eigenvalues only: no complex pair */
    struct psys *ps = calloc(1, sizeof *ps);
    assert_non_null(ps);
    ps->n = 2;
    p_term(&ps->f[0], -1.0, 1, 0, 0);
    p_term(&ps->f[1], -2.0, 0, 1, 0);
    p_term(&ps->f[1], 1.0, 3, 0, 0);
    s = psys_make(ps);
    assert_status(hunting_lyapunov_second(s, x, NULL, NULL, &l2, NULL), HUNTING_ENOTHOPF);
    hunting_system_free(s);

    /* a zero eigenvalue besides +-i (zero-Hopf): refused */
    ps->n = 3;
    p_zero(&ps->f[0]);
    p_zero(&ps->f[1]);
    p_term(&ps->f[0], -1.0, 0, 1, 0);
    p_term(&ps->f[1], 1.0, 1, 0, 0);
    p_term(&ps->f[2], 1.0, 2, 0, 0);
    s = psys_make(ps);
    const double x3[3] = {0, 0, 0};
    assert_status(hunting_lyapunov_second(s, x3, NULL, NULL, &l2, NULL), HUNTING_ENOTHOPF);
    hunting_system_free(s);
    free(ps);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bautin_oracle),
        cmocka_unit_test(test_orthogonal_invariance),
        cmocka_unit_test(test_coupled_stable_direction),
        cmocka_unit_test(test_nonlinear_invariance),
        cmocka_unit_test(test_time_scaling),
        cmocka_unit_test(test_fallback_derivatives),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
