/* Test systems with known answers (docs/model.md), each with analytic Jacobian,
 * second and third derivatives, written for the generic system interface.
 * Used by the tests and by the benchmark. */
#ifndef HUNTING_ORACLES_H
#define HUNTING_ORACLES_H

#include <math.h>

#include "hunting/hunting.h"

/* ---- the wheelset's linear critical speed: Routh-Hurwitz closed form ----------
 * docs/model.md: with C1 = 2 f22, C2 = 2 f11 b^2, Ky' = K1y + W lam / b + kf,
 * Kp' = K1x b1^2 - W b lam, A = m C2 + J C1, B = C1 Kp' + C2 Ky',
 * P = m Kp' + J Ky', Q = Ky' Kp' + 4 f11 f22 b lam / r0:
 * V_c^2 = A B C1 C2 / (A^2 Q + B^2 m J - A B P), omega^2 = B / A.  kf is an
 * extra linear lateral stiffness (the flange law's Ft'(0)); lam the conicity
 * at y = 0.  Returns 0 when the denominator is <= 0 (no Hopf point). */
struct ws_params {
    double m, J, r0, b, b1, K1x, K1y, f11, f22, W;
};

/* Table 1 of the paper (SI units). */
static inline struct ws_params ws_table1(void)
{
    struct ws_params q = {1780, 967, 0.43, 0.7465, 1.0, 2e6, 2e6, 1.5e6, 1.5e6, 7e4};
    return q;
}

static inline int ws_closed_form(const struct ws_params *q, double lam, double kf, double *vc,
                                 double *om)
{
    double C1 = 2 * q->f22, C2 = 2 * q->f11 * q->b * q->b;
    double Ky = q->K1y + q->W * lam / q->b + kf, Kp = q->K1x * q->b1 * q->b1 - q->W * q->b * lam;
    double A = q->m * C2 + q->J * C1, B = C1 * Kp + C2 * Ky, P = q->m * Kp + q->J * Ky;
    double Q = Ky * Kp + 4 * q->f11 * q->f22 * q->b * lam / q->r0;
    double den = A * A * Q + B * B * q->m * q->J - A * B * P;
    if (!(den > 0)) return 0;
    *vc = sqrt(A * B * C1 * C2 / den);
    *om = sqrt(B / A);
    return 1;
}

/* ---- Stuart-Landau: w' = (mu + i w0) w + (a + i b) w |w|^2, w = x1 + i x2 ----
 * p = (mu, w0, a, b).  The cubic term is N(z) = (z.z) M z, M = [[a,-b],[b,a]],
 * whose symmetric trilinear form is C(u,v,w) = 2[(u.v) Mw + (u.w) Mv + (v.w) Mu]. */
static inline void sl_Mv(const double *p, const double *v, double *o)
{
    o[0] = p[2] * v[0] - p[3] * v[1];
    o[1] = p[3] * v[0] + p[2] * v[1];
}
static inline double dot2(const double *u, const double *v) { return u[0] * v[0] + u[1] * v[1]; }

static inline void sl_C(const double *p, const double *u, const double *v, const double *w, double *o)
{
    double mu_[2], mv[2], mw[2];
    sl_Mv(p, u, mu_);
    sl_Mv(p, v, mv);
    sl_Mv(p, w, mw);
    for (int i = 0; i < 2; i++) o[i] = 2.0 * (dot2(u, v) * mw[i] + dot2(u, w) * mv[i] + dot2(v, w) * mu_[i]);
}

static int sl_rhs(const double *x, const double *p, double *f, void *user)
{
    (void)user;
    double mz[2], r2 = dot2(x, x);
    sl_Mv(p, x, mz);
    f[0] = p[0] * x[0] - p[1] * x[1] + r2 * mz[0];
    f[1] = p[1] * x[0] + p[0] * x[1] + r2 * mz[1];
    return 0;
}
static int sl_jac(const double *x, const double *p, double *J, void *user)
{
    (void)user;
    static const double e[2][2] = {{1, 0}, {0, 1}};
    for (int j = 0; j < 2; j++) {
        double c[2];
        sl_C(p, x, x, e[j], c); /* D N(z)[e_j] = C(z, z, e_j) / 2 */
        J[0 + 2 * j] = c[0] / 2.0;
        J[1 + 2 * j] = c[1] / 2.0;
    }
    J[0] += p[0];
    J[1] += p[1];
    J[2] += -p[1];
    J[3] += p[0];
    return 0;
}
static int sl_d2(const double *x, const double *p, const double *u, const double *v, double *o, void *user)
{
    (void)user;
    sl_C(p, x, u, v, o);
    return 0;
}
static int sl_d3(const double *x, const double *p, const double *u, const double *v, const double *w,
                 double *o, void *user)
{
    (void)user;
    (void)x;
    sl_C(p, u, v, w, o);
    return 0;
}

/* ---- Bautin normal form: w' = (b1 + i) w + b2 w|w|^2 + s w|w|^4 -----------------
 * p = (beta1, beta2, s).  Quintic Q(z) = s (z.z)^2 z. */
static void bautin_parts(const double *x, const double *p, double *slp)
{
    slp[0] = p[0];
    slp[1] = 1.0;
    slp[2] = p[1];
    slp[3] = 0.0;
    (void)x;
}
static int bautin_rhs(const double *x, const double *p, double *f, void *user)
{
    double slp[4], r2 = dot2(x, x);
    bautin_parts(x, p, slp);
    sl_rhs(x, slp, f, user);
    f[0] += p[2] * r2 * r2 * x[0];
    f[1] += p[2] * r2 * r2 * x[1];
    return 0;
}
static int bautin_jac(const double *x, const double *p, double *J, void *user)
{
    double slp[4], r2 = dot2(x, x), s = p[2];
    bautin_parts(x, p, slp);
    sl_jac(x, slp, J, user);
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) J[i + 2 * j] += s * ((i == j ? r2 * r2 : 0.0) + 4.0 * r2 * x[i] * x[j]);
    return 0;
}
static int bautin_d2(const double *x, const double *p, const double *u, const double *v, double *o,
                     void *user)
{
    double slp[4], r2 = dot2(x, x), s = p[2];
    bautin_parts(x, p, slp);
    sl_d2(x, slp, u, v, o, user);
    double zu = dot2(x, u), zv = dot2(x, v), uv = dot2(u, v);
    for (int i = 0; i < 2; i++)
        o[i] += s * (8.0 * zu * zv * x[i] + 4.0 * r2 * (uv * x[i] + zu * v[i] + zv * u[i]));
    return 0;
}
static int bautin_d3(const double *x, const double *p, const double *u, const double *v,
                     const double *w, double *o, void *user)
{
    double slp[4], r2 = dot2(x, x), s = p[2];
    bautin_parts(x, p, slp);
    sl_d3(x, slp, u, v, w, o, user);
    double zu = dot2(x, u), zv = dot2(x, v), zw = dot2(x, w);
    double uv = dot2(u, v), uw = dot2(u, w), vw = dot2(v, w);
    for (int i = 0; i < 2; i++)
        o[i] += s * (8.0 * (vw * zu + zv * uw + zw * uv) * x[i] + 8.0 * zu * zv * w[i] +
                     8.0 * zu * zw * v[i] + 8.0 * zv * zw * u[i] +
                     4.0 * r2 * (uv * w[i] + uw * v[i] + vw * u[i]));
    return 0;
}

/* ---- Brusselator: x' = A - (B+1) x + x^2 y, y' = B x - x^2 y; p = (A, B) ------- */
static int bru_rhs(const double *x, const double *p, double *f, void *user)
{
    (void)user;
    double n = x[0] * x[0] * x[1];
    f[0] = p[0] - (p[1] + 1.0) * x[0] + n;
    f[1] = p[1] * x[0] - n;
    return 0;
}
static int bru_jac(const double *x, const double *p, double *J, void *user)
{
    (void)user;
    J[0] = -(p[1] + 1.0) + 2.0 * x[0] * x[1];
    J[1] = p[1] - 2.0 * x[0] * x[1];
    J[2] = x[0] * x[0];
    J[3] = -x[0] * x[0];
    return 0;
}
static int bru_d2(const double *x, const double *p, const double *u, const double *v, double *o,
                  void *user)
{
    (void)user;
    (void)p;
    double b = 2.0 * x[1] * u[0] * v[0] + 2.0 * x[0] * (u[0] * v[1] + u[1] * v[0]);
    o[0] = b;
    o[1] = -b;
    return 0;
}
static int bru_d3(const double *x, const double *p, const double *u, const double *v,
                  const double *w, double *o, void *user)
{
    (void)user;
    (void)p;
    (void)x;
    double c = 2.0 * (u[0] * v[0] * w[1] + u[0] * v[1] * w[0] + u[1] * v[0] * w[0]);
    o[0] = c;
    o[1] = -c;
    return 0;
}

/* Brusselator closed forms (docs/model.md). */
static inline double bru_l1(double A) { return -(A * A + 2.0) / (2.0 * A * (2.0 * A * A + 1.0)); }

/* Which derivatives a test system gets: 0 = f only, 1 = + Jacobian, 2 = + B, 3 = all. */
static inline int oracle_make(hunting_system **s, int which, int order, const double *pv)
{
    static const char *const sl_names[] = {"mu", "w0", "a", "b"};
    static const char *const ba_names[] = {"beta1", "beta2", "s"};
    static const char *const br_names[] = {"A", "B"};
    hunting_rhs_fn f[] = {sl_rhs, bautin_rhs, bru_rhs};
    hunting_jacobian_fn j[] = {sl_jac, bautin_jac, bru_jac};
    hunting_d2_fn d2[] = {sl_d2, bautin_d2, bru_d2};
    hunting_d3_fn d3[] = {sl_d3, bautin_d3, bru_d3};
    const char *const *names[] = {sl_names, ba_names, br_names};
    size_t np[] = {4, 3, 2};
    int rc = hunting_system_create(s, 2, np[which], names[which], pv, f[which], NULL);
    if (rc) return rc;
    if (order >= 1) hunting_system_set_jacobian(*s, j[which]);
    if (order >= 2) hunting_system_set_d2(*s, d2[which]);
    if (order >= 3) hunting_system_set_d3(*s, d3[which]);
    return 0;
}
enum { ORACLE_STUART_LANDAU = 0, ORACLE_BAUTIN = 1, ORACLE_BRUSSELATOR = 2 };

#endif
