/* Hopf points of an equilibrium branch: detection by the bialternate-product
 * test function, refinement, and the extended-system Newton check. */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "analyses/analysis.h"
#include "core/linalg.h"
#include "core/status.h"
#include "hunting/hopf.h"

struct hopf_point {
    double p, omega, l1, c1_real, dmu;
    int type;
    size_t unstable;
    double *x;              /* n */
    double complex *q, *pv; /* n each */
};

struct hunting_hopf_list {
    size_t n, count, cap;
    struct hopf_point *pts;
};

void hunting_hopf_list_free(hunting_hopf_list *h)
{
    if (!h) return;
    for (size_t i = 0; i < h->count; i++) {
        free(h->pts[i].x);
        free(h->pts[i].q);
    }
    free(h->pts);
    free(h);
}

/* Workspace of one scan. */
struct scan {
    const hunting_system *s;
    size_t n, m, ipar;
    double *p;      /* parameter vector (copy) */
    double *x;      /* current equilibrium */
    double *jac, *biprod, *nw, *ew, *re, *im;
    int *ipiv;
    double scale;
};

/* 2 A (.) I on pairs (i, j), i > j, in the order (1,0), (2,0), (2,1), ... */
static void bialternate(size_t n, const double *A, double *M, size_t m)
{
#define a(i, j) A[(i) + n * (j)]
    size_t row = 0;
    memset(M, 0, m * m * sizeof *M);
    for (size_t p = 1; p < n; p++)
        for (size_t q = 0; q < p; q++, row++) {
            size_t col = 0;
            for (size_t r = 1; r < n; r++)
                for (size_t s = 0; s < r; s++, col++) {
                    double v = 0.0;
                    if (r == p && s == q) v = a(p, p) + a(q, q);
                    else if (r == p) v = a(q, s);       /* s != q */
                    else if (s == q) v = a(p, r);       /* r != p */
                    else if (r == q) v = -a(p, s);
                    else if (s == p) v = -a(q, r);
                    M[row + m * col] = v;
                }
        }
#undef a
}

/* Equilibrium at parameter value pv (from the current x) and the test
 * function there. */
static int test_function(struct scan *sc, double pv, double *tau)
{
    sc->p[sc->ipar] = pv;
    int rc = hx_equilibrium_newton(sc->s, sc->x, sc->p, sc->jac, sc->ipiv, sc->nw);
    if (rc) return rc;
    bialternate(sc->n, sc->jac, sc->biprod, sc->m);
    *tau = hx_det_scaled(sc->m, sc->biprod, sc->ipiv, sc->scale);
    if (!isfinite(*tau))
        return hx_fail(HUNTING_ENONFINITE, "hunting_hopf_find", "test function not finite at %s = %g",
                       sc->s->names[sc->ipar], pv);
    return HUNTING_OK;
}

/* Illinois (modified regula falsi) on [a, b] with ta tb < 0; x holds the
 * equilibrium near a on entry. */
static int refine_root(struct scan *sc, double a, double ta, double b, double tb, double *root)
{
    int side = 0;
    double c = a, tc;
    for (int it = 0; it < 200; it++) {
        c = (a * tb - b * ta) / (tb - ta);
        if (!(c > fmin(a, b) && c < fmax(a, b))) c = 0.5 * (a + b);
        int rc = test_function(sc, c, &tc);
        if (rc) return rc;
        if (tc == 0.0) break;
        if ((tc < 0) == (tb < 0)) {
            b = c;
            tb = tc;
            if (side == -1) ta *= 0.5;
            side = -1;
        } else {
            a = c;
            ta = tc;
            if (side == 1) tb *= 0.5;
            side = 1;
        }
        if (fabs(b - a) <= 1e-13 * (1.0 + fabs(c))) break;
    }
    *root = c;
    return HUNTING_OK;
}

static int add_point(hunting_hopf_list *h, struct hopf_point *pt)
{
    if (h->count == h->cap) {
        size_t cap = h->cap ? 2 * h->cap : 4;
        struct hopf_point *np = realloc(h->pts, cap * sizeof *np);
        if (!np) return HUNTING_ENOMEM;
        h->pts = np;
        h->cap = cap;
    }
    h->pts[h->count++] = *pt;
    return HUNTING_OK;
}

/* d Re(lambda)/dp along the equilibrium branch by central differences. */
static int transversality(struct scan *sc, double p0, const double *x0, const struct hopf_point *pt,
                          double *dmu)
{
    size_t n = sc->n;
    double h = cbrt(DBL_EPSILON) * (1.0 + fabs(p0));
    double complex acc = 0;
    for (int sgn = -1; sgn <= 1; sgn += 2) {
        memcpy(sc->x, x0, n * sizeof *sc->x);
        sc->p[sc->ipar] = p0 + sgn * h;
        int rc = hx_equilibrium_newton(sc->s, sc->x, sc->p, sc->jac, sc->ipiv, sc->nw);
        if (rc) return rc;
        /* <p, A q> */
        for (size_t i = 0; i < n; i++) {
            double complex Aq = 0;
            for (size_t j = 0; j < n; j++) Aq += sc->jac[i + n * j] * pt->q[j];
            acc += sgn * conj(pt->pv[i]) * Aq;
        }
    }
    sc->p[sc->ipar] = p0;
    memcpy(sc->x, x0, n * sizeof *sc->x);
    *dmu = creal(acc) / (2.0 * h);
    return HUNTING_OK;
}

/* The critical pair at a root of the test function, without a full
 * eigenvalue solve.  The null vector of 2A (.) I is the wedge a ^ b of the
 * two-dimensional invariant subspace span{a, b} of the pair (lambda, -lambda);
 * on an orthonormal basis U of it, R = U^T A U is 2 x 2 with eigenvalues
 * lambda, -lambda.  Sets *is_hopf, *lambda (Im > 0) and *unstable (the count
 * of other eigenvalues with Re > 0).  Returns 1 when this shortcut does not
 * apply (the caller then uses a full eigenvalue solve). */
static int critical_pair_fast(struct scan *sc, int *is_hopf, double complex *lambda,
                              size_t *unstable)
{
    size_t n = sc->n, m = sc->m;
    double *M = sc->biprod; /* LU factors of 2A (.) I from the last test_function */
    double amax = sc->scale; /* the scale of 2A (.) I: entries may all be tiny at a root */
    for (size_t k = 0; k < m * m; k++) amax = fmax(amax, fabs(M[k]));
    for (size_t k = 0; k < m; k++)
        if (fabs(M[k + m * k]) < DBL_EPSILON * amax) M[k + m * k] = DBL_EPSILON * amax;
    /* scratch: v (m values) in the Newton workspace, U (2n) and a column (n)
     * in the eigenvalue workspace */
    double *v = sc->nw, *U = sc->ew;
    if (m > hx_newton_work(n) || 3 * n > hx_eig_work(n)) return 1;
    for (size_t k = 0; k < m; k++) v[k] = 1.0 + 0.01 * (double)k;
    for (int it = 0; it < 2; it++) {
        if (hx_lu_solve(m, M, sc->ipiv, 'N', v)) return 1;
        double nv = hx_norm_inf(m, v);
        if (!(nv > 0) || !isfinite(nv)) return 1;
        for (size_t k = 0; k < m; k++) v[k] /= nv;
    }
    /* columns of the antisymmetric V, V[p][q] = v_(p,q) for p > q */
    size_t best = 0;
    double bestn = -1;
    double *col = U + 2 * n;
    for (size_t j = 0; j < n; j++) {
        double nn = 0;
        for (size_t i = 0; i < n; i++) {
            double vij = 0;
            if (i > j) vij = v[i * (i - 1) / 2 + j];
            else if (j > i) vij = -v[j * (j - 1) / 2 + i];
            nn += vij * vij;
        }
        if (nn > bestn) bestn = nn, best = j;
    }
    /* u1: column `best`; u2: the column with the largest part orthogonal to u1 */
    double *u1 = U, *u2 = U + n;
    for (size_t i = 0; i < n; i++)
        u1[i] = i > best ? v[i * (i - 1) / 2 + best] : (best > i ? -v[best * (best - 1) / 2 + i] : 0);
    double n1 = 0;
    for (size_t i = 0; i < n; i++) n1 += u1[i] * u1[i];
    n1 = sqrt(n1);
    if (!(n1 > 0)) return 1;
    for (size_t i = 0; i < n; i++) u1[i] /= n1;
    double bestr = -1;
    for (size_t j = 0; j < n; j++) {
        if (j == best) continue;
        double d = 0, nn = 0;
        for (size_t i = 0; i < n; i++) {
            col[i] = i > j ? v[i * (i - 1) / 2 + j] : (j > i ? -v[j * (j - 1) / 2 + i] : 0);
            d += col[i] * u1[i];
        }
        for (size_t i = 0; i < n; i++) col[i] -= d * u1[i], nn += col[i] * col[i];
        if (nn > bestr) {
            bestr = nn;
            for (size_t i = 0; i < n; i++) u2[i] = col[i];
        }
    }
    if (!(bestr > 0)) return 1;
    for (size_t i = 0; i < n; i++) u2[i] /= sqrt(bestr);
    /* R = U^T A U, with a residual check that span{u1, u2} is invariant */
    const double *A = sc->jac;
    double R[4] = {0, 0, 0, 0}, Au1, Au2, res = 0, anorm = 0;
    for (size_t k = 0; k < n * n; k++) anorm = fmax(anorm, fabs(A[k]));
    for (int pass = 0; pass < 2; pass++)
        for (size_t i = 0; i < n; i++) {
            Au1 = Au2 = 0;
            for (size_t j = 0; j < n; j++) Au1 += A[i + n * j] * u1[j], Au2 += A[i + n * j] * u2[j];
            if (pass == 0) {
                R[0] += u1[i] * Au1;
                R[1] += u2[i] * Au1;
                R[2] += u1[i] * Au2;
                R[3] += u2[i] * Au2;
            } else {
                res = fmax(res, fabs(Au1 - (u1[i] * R[0] + u2[i] * R[1])));
                res = fmax(res, fabs(Au2 - (u1[i] * R[2] + u2[i] * R[3])));
            }
        }
    if (!(res <= 1e-8 * anorm)) return 1;
    double tr = R[0] + R[3], det = R[0] * R[3] - R[1] * R[2], disc = det - 0.25 * tr * tr;
    *is_hopf = disc > 0;
    if (!*is_hopf) return 0;
    *lambda = 0.5 * tr + I * sqrt(disc);
    if (n > 4) return 1; /* the other eigenvalues need a full solve */
    /* n <= 4: the other eigenvalues from trace and determinant of A */
    *unstable = 0;
    double trA = 0;
    for (size_t i = 0; i < n; i++) trA += A[i + n * i];
    double s2 = trA - tr;
    if (n == 3 && s2 > 0) *unstable = 1;
    if (n == 4) {
        double *lu = sc->nw;
        memcpy(lu, A, n * n * sizeof *lu);
        double detA = hx_det_scaled(n, lu, sc->ipiv, 1.0), prod = detA / det;
        if (prod < 0) *unstable = 1;
        else if (s2 > 0) *unstable = 2;
    }
    return 0;
}

/* Classify the root at pr: Hopf point (added to h) or neutral saddle. */
static int examine_root(struct scan *sc, double pr, hunting_hopf_list *h)
{
    size_t n = sc->n;
    double tau;
    int rc = test_function(sc, pr, &tau);
    if (rc) return rc;
    int is_hopf = 0;
    double complex lambda = 0;
    size_t unstable = 0;
    if (critical_pair_fast(sc, &is_hopf, &lambda, &unstable) != 0) {
        /* general case: a full eigenvalue solve */
        memcpy(sc->biprod, sc->jac, n * n * sizeof *sc->biprod);
        if ((rc = hx_eig(n, sc->biprod, sc->re, sc->im, sc->ew))) return rc;
        int k = hx_critical_pair(n, sc->re, sc->im);
        is_hopf = k >= 0;
        if (is_hopf) {
            lambda = sc->re[k] + I * sc->im[k];
            unstable = 0;
            for (size_t i = 0; i < n; i++)
                if ((int)i != k && (int)i != k + 1 && sc->re[i] > 0.0) unstable++;
        }
    }
    if (!is_hopf || fabs(creal(lambda)) > 1e-6 * cabs(lambda))
        return HUNTING_OK; /* neutral saddle (or a root without an imaginary pair) */

    struct hopf_point pt = {0};
    pt.p = pr;
    pt.x = malloc(n * sizeof *pt.x);
    pt.q = malloc(2 * n * sizeof *pt.q);
    if (!pt.x || !pt.q) {
        free(pt.x);
        free(pt.q);
        return hx_fail(HUNTING_ENOMEM, "hunting_hopf_find", "out of memory");
    }
    pt.pv = pt.q + n;
    memcpy(pt.x, sc->x, n * sizeof *pt.x);
    pt.unstable = unstable;
    struct hx_lyap ly;
    ly.q = pt.q;
    ly.pv = pt.pv;
    rc = hx_lyapunov(sc->s, sc->x, sc->p, sc->jac, lambda, &ly);
    if (rc == HUNTING_OK) {
        pt.omega = ly.omega;
        pt.l1 = ly.l1;
        pt.c1_real = ly.c1_real;
        pt.type = ly.type;
        rc = transversality(sc, pr, pt.x, &pt, &pt.dmu);
    }
    if (rc == HUNTING_OK && add_point(h, &pt) != HUNTING_OK)
        rc = hx_fail(HUNTING_ENOMEM, "hunting_hopf_find", "out of memory");
    if (rc) {
        free(pt.x);
        free(pt.q);
    }
    return rc;
}

/* Samples of an interval next to a dip are refined this many times. */
#define SUBDIV 8

/* t[0], t[1], t[2]: equally spaced samples of the test function with one
 * sign whose middle one is the smallest in modulus, and the parabola through
 * them reaches zero (or the other sign): a pair of roots may lie between. */
static int dip(const double *t)
{
    if (!((t[0] > 0 && t[1] > 0 && t[2] > 0) || (t[0] < 0 && t[1] < 0 && t[2] < 0))) return 0;
    if (!(fabs(t[1]) < fabs(t[0]) && fabs(t[1]) < fabs(t[2]))) return 0;
    double d2 = t[0] - 2.0 * t[1] + t[2], d1 = 0.5 * (t[2] - t[0]);
    if (d2 == 0.0) return 0;
    double vertex = t[1] - d1 * d1 / (2.0 * d2);
    return (vertex < 0) != (t[1] < 0) || vertex == 0.0;
}

/* Find the roots among the samples p[0..ns-1] (values t, equilibria x):
 * refine every sign change; resample an interval next to a dip SUBDIV times
 * more finely, down to depth MAXDEPTH (a pair of Hopf points 8^-3 of a grid
 * interval apart is still separated). */
#define MAXDEPTH 3
static int scan_samples(struct scan *sc, hunting_hopf_list *h, const double *p, const double *t,
                        const double *x, size_t ns, int depth)
{
    size_t n = sc->n;
    int rc = HUNTING_OK;
    for (size_t j = 1; j < ns && rc == HUNTING_OK; j++) {
        int fine = depth < MAXDEPTH && ((j >= 2 && dip(t + j - 2)) || (j + 1 < ns && dip(t + j - 1)));
        if (fine) {
            double *sub = malloc((SUBDIV + 1) * (n + 2) * sizeof *sub);
            if (!sub) return hx_fail(HUNTING_ENOMEM, "hunting_hopf_find", "out of memory");
            double *ps = sub, *ts = ps + SUBDIV + 1, *xs = ts + SUBDIV + 1;
            memcpy(sc->x, x + (j - 1) * n, n * sizeof *sc->x);
            for (size_t i = 0; i <= SUBDIV && rc == HUNTING_OK; i++) {
                ps[i] = p[j - 1] + (p[j] - p[j - 1]) * (double)i / (double)SUBDIV;
                if (i == 0 || i == SUBDIV) {
                    size_t kk = i == 0 ? j - 1 : j;
                    ts[i] = t[kk];
                    memcpy(xs + i * n, x + kk * n, n * sizeof *xs);
                    memcpy(sc->x, xs + i * n, n * sizeof *sc->x);
                    continue;
                }
                rc = test_function(sc, ps[i], &ts[i]);
                memcpy(xs + i * n, sc->x, n * sizeof *xs);
            }
            if (rc == HUNTING_OK) rc = scan_samples(sc, h, ps, ts, xs, SUBDIV + 1, depth + 1);
            free(sub);
            continue;
        }
        double ta = t[j - 1], tb = t[j];
        if (ta == 0.0 || !((ta < 0) != (tb < 0) || tb == 0.0)) continue;
        double root = p[j];
        memcpy(sc->x, x + (j - 1) * n, n * sizeof *sc->x);
        if (tb != 0.0) rc = refine_root(sc, p[j - 1], ta, p[j], tb, &root);
        if (rc == HUNTING_OK) rc = examine_root(sc, root, h);
    }
    return rc;
}

int hunting_hopf_find(const hunting_system *s, size_t ipar, double pmin, double pmax,
                      const double *x0, size_t ngrid, hunting_hopf_list **out)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(s);
    const char *func = __func__;
    if (ipar >= s->np)
        return hx_fail(HUNTING_EINVAL, func, "parameter index %zu out of range (%zu parameters)",
                       ipar, s->np);
    int rc;
    if ((rc = hx_check_finite(func, "pmin", pmin)) || (rc = hx_check_finite(func, "pmax", pmax)))
        return rc;
    if (!(pmin < pmax)) return hx_fail(HUNTING_ERANGE, func, "pmin = %g is not < pmax = %g", pmin, pmax);
    if ((rc = hx_system_check_param(s, func, ipar, pmin)) ||
        (rc = hx_system_check_param(s, func, ipar, pmax)))
        return rc;
    if (x0 && (rc = hx_check_finite_vec(func, "x0", x0, s->n))) return rc;
    if (ngrid == 0) ngrid = 16;

    size_t n = s->n, m = n * (n - 1) / 2;
    hunting_hopf_list *h = calloc(1, sizeof *h);
    size_t nbuf = s->np + n + n * n + (m > n ? m * m : n * n) + hx_newton_work(n) +
                  hx_eig_work(n) + 2 * n;
    double *buf = calloc(nbuf, sizeof *buf);
    int *ipiv = malloc((m > n ? m : n) * sizeof *ipiv);
    if (!h || !buf || !ipiv) {
        free(h);
        free(buf);
        free(ipiv);
        return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    }
    h->n = n;
    struct scan sc = {s, n, m, ipar, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, ipiv, 1.0};
    sc.p = buf;
    sc.x = sc.p + s->np;
    sc.jac = sc.x + n;
    sc.biprod = sc.jac + n * n;
    sc.nw = sc.biprod + (m > n ? m * m : n * n);
    sc.ew = sc.nw + hx_newton_work(n);
    sc.re = sc.ew + hx_eig_work(n);
    sc.im = sc.re + n;
    memcpy(sc.p, s->p, s->np * sizeof *sc.p);
    if (x0) memcpy(sc.x, x0, n * sizeof *sc.x);

    if (m == 0) goto done; /* a one-dimensional system has no Hopf point */
    {
        /* scale the determinant by a typical eigenvalue-sum magnitude */
        sc.p[ipar] = pmin;
        if ((rc = hx_equilibrium_newton(s, sc.x, sc.p, sc.jac, ipiv, sc.nw))) goto fail;
        double nrm = 0.0;
        for (size_t k = 0; k < n * n; k++) nrm = fmax(nrm, fabs(sc.jac[k]));
        sc.scale = nrm > 0 ? 2.0 * nrm : 1.0;
    }
    {
        /* 1. the test function on the grid, the equilibrium followed along */
        double dp = (pmax - pmin) / (double)ngrid;
        size_t ng = ngrid + 1;
        double *tg = malloc((2 * ng + ng * n) * sizeof *tg);
        if (!tg) {
            rc = hx_fail(HUNTING_ENOMEM, func, "out of memory");
            goto fail;
        }
        double *pg = tg + ng, *xg = pg + ng;
        for (size_t k = 0; k < ng; k++) {
            pg[k] = (k == ngrid) ? pmax : pmin + (double)k * dp;
            if (k >= 2)
                for (size_t i = 0; i < n; i++) sc.x[i] = 2.0 * xg[(k - 1) * n + i] - xg[(k - 2) * n + i];
            if ((rc = test_function(&sc, pg[k], &tg[k]))) {
                free(tg);
                goto fail;
            }
            memcpy(xg + k * n, sc.x, n * sizeof *sc.x);
        }
        /* 2. roots in every interval with a sign change; intervals next to a
         *    dip sampled again, recursively */
        rc = scan_samples(&sc, h, pg, tg, xg, ng, 0);
        free(tg);
        if (rc) goto fail;
    }
done:
    free(buf);
    free(ipiv);
    *out = h;
    return HUNTING_OK;
fail:
    free(buf);
    free(ipiv);
    hunting_hopf_list_free(h);
    return rc;
}

/* ---- accessors ------------------------------------------------------------------ */

static int get_point(const char *func, const hunting_hopf_list *h, size_t i,
                     const struct hopf_point **pt)
{
    if (!h) return hx_fail(HUNTING_ENULL, func, "h is NULL");
    if (i >= h->count)
        return hx_fail(HUNTING_EINVAL, func, "index %zu out of range (%zu Hopf points)", i, h->count);
    *pt = &h->pts[i];
    return HUNTING_OK;
}

#define POINT_OR_RETURN(h, i)                                   \
    const struct hopf_point *pt = NULL;                         \
    {                                                           \
        int rc_ = get_point(__func__, (h), (i), &pt);           \
        if (rc_) return rc_;                                    \
    }

size_t hunting_hopf_count(const hunting_hopf_list *h) { return h ? h->count : 0; }

int hunting_hopf_param(const hunting_hopf_list *h, size_t i, double *p)
{
    HX_CHECK_NULL(p);
    POINT_OR_RETURN(h, i);
    *p = pt->p;
    return HUNTING_OK;
}

int hunting_hopf_omega(const hunting_hopf_list *h, size_t i, double *omega)
{
    HX_CHECK_NULL(omega);
    POINT_OR_RETURN(h, i);
    *omega = pt->omega;
    return HUNTING_OK;
}

int hunting_hopf_lyapunov(const hunting_hopf_list *h, size_t i, double *l1, double *c1_real)
{
    POINT_OR_RETURN(h, i);
    if (l1) *l1 = pt->l1;
    if (c1_real) *c1_real = pt->c1_real;
    return HUNTING_OK;
}

int hunting_hopf_type(const hunting_hopf_list *h, size_t i, int *type)
{
    HX_CHECK_NULL(type);
    POINT_OR_RETURN(h, i);
    *type = pt->type;
    return HUNTING_OK;
}

int hunting_hopf_state(const hunting_hopf_list *h, size_t i, double *x)
{
    HX_CHECK_NULL(x);
    POINT_OR_RETURN(h, i);
    memcpy(x, pt->x, h->n * sizeof *x);
    return HUNTING_OK;
}

int hunting_hopf_eigenvectors(const hunting_hopf_list *h, size_t i, double *q_re, double *q_im,
                              double *p_re, double *p_im)
{
    POINT_OR_RETURN(h, i);
    for (size_t k = 0; k < h->n; k++) {
        if (q_re) q_re[k] = creal(pt->q[k]);
        if (q_im) q_im[k] = cimag(pt->q[k]);
        if (p_re) p_re[k] = creal(pt->pv[k]);
        if (p_im) p_im[k] = cimag(pt->pv[k]);
    }
    return HUNTING_OK;
}

int hunting_hopf_transversality(const hunting_hopf_list *h, size_t i, double *dmu)
{
    HX_CHECK_NULL(dmu);
    POINT_OR_RETURN(h, i);
    *dmu = pt->dmu;
    return HUNTING_OK;
}

int hunting_hopf_unstable_count(const hunting_hopf_list *h, size_t i, size_t *count)
{
    HX_CHECK_NULL(count);
    POINT_OR_RETURN(h, i);
    *count = pt->unstable;
    return HUNTING_OK;
}

int hunting_hopf_amplitude(const hunting_hopf_list *h, size_t i, size_t k, double *coeff,
                           double *side)
{
    HX_CHECK_NULL(coeff);
    HX_CHECK_NULL(side);
    POINT_OR_RETURN(h, i);
    if (k >= h->n)
        return hx_fail(HUNTING_EINVAL, __func__, "component %zu out of range (dimension %zu)", k, h->n);
    if (pt->type == HUNTING_HOPF_DEGENERATE || pt->dmu == 0.0) {
        *coeff = 0.0;
        *side = 0.0;
        return HUNTING_OK;
    }
    double ratio = pt->dmu / pt->c1_real;
    *coeff = 2.0 * cabs(pt->q[k]) * sqrt(fabs(ratio));
    *side = ratio < 0 ? 1.0 : -1.0;
    return HUNTING_OK;
}

size_t hx_hopf_list_dim(const hunting_hopf_list *h) { return h ? h->n : 0; }
