/* Equivalent-conicity models lam(y): constant, Gaussian sum, natural cubic
 * spline; the paper's three fits as presets; text-file loaders.
 *
 * Units.  Evaluation takes y in metres and returns derivatives per metre.
 * Model data stay in millimetres as given (Gaussian centres and widths, table
 * abscissae): eval computes Y = 1000 y, works in mm, and scales the
 * derivatives by 1e3, 1e6, 1e9 at the end (d/dy = 1000 d/dY).
 *
 * Spline.  Natural cubic spline (second derivative zero at both ends) through
 * (x_i, lam_i), x in mm.  The second derivatives M_i solve the symmetric,
 * strictly diagonally dominant tridiagonal system
 *   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (s_i - s_{i-1}),
 *   s_i = (lam_{i+1} - lam_i) / h_i,  M_0 = M_{n-1} = 0,
 * by the Thomas algorithm (stable without pivoting for such systems).  Each
 * interval stores lam = a + b t + c t^2 + d t^3, t = Y - x_i, so lam, lam',
 * lam'' are continuous and lam''' is piecewise constant.  Lookup is a binary
 * search; a point exactly on a node belongs to the interval on its right (the
 * last node to the last interval).
 *
 * File loaders.  Both read through the project's one text-table reader
 * (lib/core/textread.c), lines bounded to HUNTING_CONICITY_MAX_LINE
 * bytes: a longer line is HUNTING_EPARSE naming it (so /dev/zero or an endless
 * line fails at once instead of reading until memory runs out), and at most
 * HUNTING_CONICITY_MAX_ROWS data rows are accepted.  A failed allocation is
 * HUNTING_ENOMEM, never an early end of file.  Separators: blanks
 * (space, tab, CR, ...) or one comma with optional blanks around it; an empty
 * field (",,", leading or trailing comma) is malformed.  '#' starts a comment.
 * Numbers are parsed with strtod under the "C" locale (a decimal point, never a
 * comma, whatever the application's locale), and must fill their field.
 * Errors: cannot open or read -> HUNTING_EIO; wrong column count, non-number,
 * trailing garbage, empty field, NUL byte, a header anywhere but the first
 * content line -> HUNTING_EPARSE; a number that is NaN, infinite or overflows
 * ("nan", "inf", "1e999") -> HUNTING_ENONFINITE; no data -> HUNTING_EEMPTY;
 * messages start with "path:line:".  A table may have one header line (a first
 * content line none of whose fields is a number); Gaussian files may not. */
#define _POSIX_C_SOURCE 200809L

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/status.h"
#include "core/table.h"
#include "core/textread.h"
#include "models/models.h"

struct hunting_conicity {
    int kind;
    int extrap;       /* spline: enum hunting_extrapolation */
    size_t n;         /* Gaussian: terms; spline: nodes */
    double lam;       /* constant */
    double *data;     /* owned block holding the arrays below */
    size_t ndata;
    /* Gaussian views: amplitudes, centres [mm], widths [mm], 1/widths [1/mm] */
    const double *ga, *gc, *gs, *gis;
    /* spline views: nodes x [mm] (n), coefficients a, b, c, d per interval
     * (4 (n-1), per mm powers) */
    const double *x, *cf;
    /* spline end data (per mm): values and slopes at x_0 and x_{n-1} */
    double y_left, slope_left, y_right, slope_right;
    /* callback law (HUNTING_CONICITY_CALLBACK); its user data is shared by
     * the copies */
    struct hx_law_cb cb;
};

/* ---------------------------------------------------------------- presets */

struct hx_preset {
    const char *name;
    size_t n;
    double a[6], c[6], s[6];
};

/* The paper's eqs. (2)-(4), coefficients exactly as printed (docs/model.md). */
static const struct hx_preset hx_presets[] = {
    {"lma-50k", 6,
     {1.247, 0.007813, 2.67, -0.2026, 0.3391, 0.2561},
     {11.53, -13.52, -11.5, -5.154, -9.564, 9.509},
     {0.5677, 0.03744, 0.3715, 4.405, 10.3, 2.857}},
    {"lma-100k", 3,
     {0.6132, 0.6142, 0.271, 0, 0, 0},
     {11.77, -11.77, -33.61, 0, 0, 0},
     {0.4409, 0.4399, 2646, 0, 0, 0}},
    {"lma-200k", 3,
     {0.545, 0.5451, 0.34, 0, 0, 0},
     {-11.77, 11.77, 34.93, 0, 0, 0},
     {0.4844, 0.4839, 3417, 0, 0, 0}},
};

#define HX_NPRESETS (sizeof hx_presets / sizeof hx_presets[0])

/* ------------------------------------------------------------ allocation */

/* Where a value came from, for messages: a file and line numbers, or nothing
 * (arrays passed by the caller). */
struct hx_src {
    const char *path;
    const size_t *lines; /* line of entry i */
};

static void hx_where(char *buf, size_t size, const struct hx_src *src, size_t i)
{
    if (src != NULL)
        snprintf(buf, size, "%s:%zu: ", src->path, src->lines[i]);
    else
        buf[0] = '\0';
}

static void hx_conicity_layout(hunting_conicity *c)
{
    c->ga = c->gc = c->gs = c->gis = c->x = c->cf = NULL;
    if (c->kind == HUNTING_CONICITY_GAUSSIAN) {
        c->ga = c->data;
        c->gc = c->data + c->n;
        c->gs = c->data + 2 * c->n;
        c->gis = c->data + 3 * c->n;
    } else if (c->kind == HUNTING_CONICITY_SPLINE) {
        c->x = c->data;
        c->cf = c->data + c->n;
    }
}

/* New object of `kind` with room for ndata doubles (ndata may be 0). */
static int hx_conicity_alloc(hunting_conicity **out, int kind, size_t n, size_t ndata,
                             const char *func)
{
    if (ndata > SIZE_MAX / sizeof(double))
        return hx_fail(HUNTING_ENOMEM, func, "conicity model of %zu values is too large", ndata);
    hunting_conicity *c = hx_calloc(1, sizeof *c);
    if (c == NULL) return hx_fail(HUNTING_ENOMEM, func, "cannot allocate a conicity model");
    if (ndata > 0) {
        c->data = hx_malloc(ndata * sizeof(double));
        if (c->data == NULL) {
            free(c);
            return hx_fail(HUNTING_ENOMEM, func, "cannot allocate %zu doubles", ndata);
        }
    }
    c->kind = kind;
    c->n = n;
    c->ndata = ndata;
    c->extrap = HUNTING_EXTRAPOLATE_LINEAR;
    hx_conicity_layout(c);
    *out = c;
    return HUNTING_OK;
}

void hunting_conicity_free(hunting_conicity *c)
{
    if (c == NULL) return;
    hx_userdata_unref(c->cb.ud);
    free(c->data);
    free(c);
}

/* -------------------------------------------------------------- builders */

int hunting_conicity_create_constant(hunting_conicity **out, double lam)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    int rc = hx_check_finite(__func__, "lam", lam);
    if (rc != HUNTING_OK) return rc;
    if (!(lam >= 0.0)) return hx_fail(HUNTING_ERANGE, __func__, "lam = %.17g must be >= 0", lam);
    hunting_conicity *c = NULL;
    rc = hx_conicity_alloc(&c, HUNTING_CONICITY_CONSTANT, 0, 0, __func__);
    if (rc != HUNTING_OK) return rc;
    c->lam = lam;
    *out = c;
    return HUNTING_OK;
}

static int hx_check_finite_src(const char *func, const char *what, const double *v, size_t n,
                               const struct hx_src *src)
{
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(v[i])) {
            char loc[320];
            hx_where(loc, sizeof loc, src, i);
            return hx_fail(HUNTING_ENONFINITE, func, "%s%s[%zu] = %g is not finite", loc, what, i,
                           v[i]);
        }
    }
    return HUNTING_OK;
}

static int hx_build_gaussian(hunting_conicity **out, size_t n, const double *a, const double *c_mm,
                             const double *s_mm, const struct hx_src *src, const char *func)
{
    if (n == 0)
        return hx_fail(HUNTING_EEMPTY, func, "a Gaussian sum needs at least 1 term (n = 0)");
    if (a == NULL) return hx_fail(HUNTING_ENULL, func, "a is NULL");
    if (c_mm == NULL) return hx_fail(HUNTING_ENULL, func, "c_mm is NULL");
    if (s_mm == NULL) return hx_fail(HUNTING_ENULL, func, "s_mm is NULL");
    int rc = hx_check_finite_src(func, "a", a, n, src);
    if (rc == HUNTING_OK) rc = hx_check_finite_src(func, "c_mm", c_mm, n, src);
    if (rc == HUNTING_OK) rc = hx_check_finite_src(func, "s_mm", s_mm, n, src);
    if (rc != HUNTING_OK) return rc;
    for (size_t i = 0; i < n; i++) {
        if (!(s_mm[i] > 0.0) || !isfinite(1.0 / s_mm[i])) {
            char loc[320];
            hx_where(loc, sizeof loc, src, i);
            return hx_fail(HUNTING_ERANGE, func, "%ss_mm[%zu] = %.17g must be > 0%s", loc, i,
                           s_mm[i], s_mm[i] > 0.0 ? " (and 1/s_mm finite)" : "");
        }
    }
    if (n > SIZE_MAX / 4)
        return hx_fail(HUNTING_ENOMEM, func, "Gaussian sum of %zu terms is too large", n);
    hunting_conicity *c = NULL;
    rc = hx_conicity_alloc(&c, HUNTING_CONICITY_GAUSSIAN, n, 4 * n, func);
    if (rc != HUNTING_OK) return rc;
    for (size_t i = 0; i < n; i++) {
        c->data[i] = a[i];
        c->data[n + i] = c_mm[i];
        c->data[2 * n + i] = s_mm[i];
        c->data[3 * n + i] = 1.0 / s_mm[i];
    }
    *out = c;
    return HUNTING_OK;
}

int hunting_conicity_create_gaussian(hunting_conicity **out, size_t n, const double *a,
                                     const double *c_mm, const double *s_mm)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    return hx_build_gaussian(out, n, a, c_mm, s_mm, NULL, __func__);
}

static int hx_build_spline(hunting_conicity **out, size_t n, const double *x, const double *y,
                           int extrapolation, const struct hx_src *src, const char *func)
{
    if (n < 2)
        return hx_fail(HUNTING_EEMPTY, func, "a spline needs at least 2 points (n = %zu)", n);
    if (x == NULL) return hx_fail(HUNTING_ENULL, func, "y_mm is NULL");
    if (y == NULL) return hx_fail(HUNTING_ENULL, func, "lam is NULL");
    if (extrapolation != HUNTING_EXTRAPOLATE_LINEAR && extrapolation != HUNTING_EXTRAPOLATE_CONSTANT)
        return hx_fail(HUNTING_EINVAL, func, "bad extrapolation mode %d", extrapolation);
    int rc = hx_check_finite_src(func, "y_mm", x, n, src);
    if (rc == HUNTING_OK) rc = hx_check_finite_src(func, "lam", y, n, src);
    if (rc != HUNTING_OK) return rc;
    for (size_t i = 1; i < n; i++) {
        if (!(x[i] > x[i - 1])) {
            char loc[320];
            hx_where(loc, sizeof loc, src, i);
            return hx_fail(HUNTING_EUNSORTED, func,
                           "%sy_mm[%zu] = %.17g is not greater than y_mm[%zu] = %.17g%s", loc, i,
                           x[i], i - 1, x[i - 1], x[i] == x[i - 1] ? " (duplicate)" : "");
        }
    }
    if (n > SIZE_MAX / 8)
        return hx_fail(HUNTING_ENOMEM, func, "spline of %zu points is too large", n);

    /* Second derivatives M (n), Thomas work array w (n). */
    double *work = hx_malloc(2 * n * sizeof(double));
    if (work == NULL) return hx_fail(HUNTING_ENOMEM, func, "cannot allocate %zu doubles", 2 * n);
    double *M = work, *w = work + n;
    M[0] = M[n - 1] = 0.0;
    w[0] = 0.0;
    /* Forward sweep on rows 1..n-2: w[i] = modified super-diagonal, M[i] =
     * modified right-hand side. */
    for (size_t i = 1; i + 1 < n; i++) {
        double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
        double rhs = 6.0 * ((y[i + 1] - y[i]) / hr - (y[i] - y[i - 1]) / hl);
        double sub = (i > 1) ? hl : 0.0; /* M[0] = 0 is known */
        double den = 2.0 * (hl + hr) - sub * w[i - 1];
        w[i] = hr / den;
        M[i] = (rhs - sub * M[i - 1]) / den;
    }
    /* Back substitution (row n-2 has no unknown on its right: M[n-1] = 0). */
    for (size_t i = n - 2; i >= 1; i--) {
        if (i + 2 < n) M[i] -= w[i] * M[i + 1];
    }

    hunting_conicity *c = NULL;
    rc = hx_conicity_alloc(&c, HUNTING_CONICITY_SPLINE, n, n + 4 * (n - 1), func);
    if (rc != HUNTING_OK) {
        free(work);
        return rc;
    }
    double *xs = c->data, *cf = c->data + n;
    memcpy(xs, x, n * sizeof(double));
    int finite = 1;
    for (size_t i = 0; i + 1 < n; i++) {
        double h = x[i + 1] - x[i];
        double *q = cf + 4 * i;
        q[0] = y[i];
        q[1] = (y[i + 1] - y[i]) / h - h * (2.0 * M[i] + M[i + 1]) / 6.0;
        q[2] = 0.5 * M[i];
        q[3] = (M[i + 1] - M[i]) / (6.0 * h);
        finite = finite && isfinite(q[1]) && isfinite(q[2]) && isfinite(q[3]);
    }
    double hN = x[n - 1] - x[n - 2];
    c->extrap = extrapolation;
    c->y_left = y[0];
    c->slope_left = cf[1];
    c->y_right = y[n - 1];
    c->slope_right = (y[n - 1] - y[n - 2]) / hN + hN * M[n - 2] / 6.0;
    finite = finite && isfinite(c->slope_right);
    free(work);
    if (!finite) {
        hunting_conicity_free(c);
        return hx_fail(HUNTING_ERANGE, func,
                       "spline coefficients are not finite (abscissae too close together or too "
                       "far apart)");
    }
    *out = c;
    return HUNTING_OK;
}

int hunting_conicity_create_spline(hunting_conicity **out, size_t n, const double *y_mm,
                                   const double *lam, int extrapolation)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    return hx_build_spline(out, n, y_mm, lam, extrapolation, NULL, __func__);
}

int hunting_conicity_create_preset(hunting_conicity **out, const char *name)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(name);
    for (size_t i = 0; i < HX_NPRESETS; i++) {
        const struct hx_preset *p = &hx_presets[i];
        if (strcmp(name, p->name) == 0)
            return hx_build_gaussian(out, p->n, p->a, p->c, p->s, NULL, __func__);
    }
    return hx_fail(HUNTING_EUNKNOWN, __func__,
                   "unknown conicity preset \"%s\" (expected lma-50k, lma-100k or lma-200k)", name);
}

size_t hunting_conicity_preset_count(void) { return HX_NPRESETS; }

const char *hunting_conicity_preset_name(size_t i)
{
    return i < HX_NPRESETS ? hx_presets[i].name : NULL;
}

int hunting_conicity_copy(hunting_conicity **out, const hunting_conicity *src)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(src);
    hunting_conicity *c = NULL;
    int rc = hx_conicity_alloc(&c, src->kind, src->n, src->ndata, __func__);
    if (rc != HUNTING_OK) return rc;
    double *data = c->data;
    *c = *src;
    c->data = data;
    if (src->ndata > 0) memcpy(c->data, src->data, src->ndata * sizeof(double));
    hx_conicity_layout(c);
    hx_userdata_ref(c->cb.ud);
    *out = c;
    return HUNTING_OK;
}

int hunting_conicity_create_callback(hunting_conicity **out, hunting_conicity_fn fn, int nder,
                                     void *user, void (*destroy)(void *))
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(fn);
    struct hx_law_cb cb;
    int rc = hx_law_cb_init(&cb, __func__, "conicity", fn, nder, user, destroy);
    if (rc != HUNTING_OK) return rc;
    hunting_conicity *c = NULL;
    rc = hx_conicity_alloc(&c, HUNTING_CONICITY_CALLBACK, 0, 0, __func__);
    if (rc != HUNTING_OK) {
        /* the caller keeps ownership on failure: drop the block without
         * running the destructor */
        hx_userdata_disown(cb.ud);
        return rc;
    }
    c->cb = cb;
    *out = c;
    return HUNTING_OK;
}

int hunting_conicity_kind(const hunting_conicity *c, int *kind)
{
    HX_CHECK_NULL(c);
    HX_CHECK_NULL(kind);
    *kind = c->kind;
    return HUNTING_OK;
}

const char *hunting_conicity_kind_name(int kind)
{
    switch (kind) {
    case HUNTING_CONICITY_CONSTANT: return "constant";
    case HUNTING_CONICITY_GAUSSIAN: return "gaussian";
    case HUNTING_CONICITY_SPLINE: return "spline";
    case HUNTING_CONICITY_CALLBACK: return "callback";
    default: return NULL;
    }
}

const char *hunting_extrapolation_name(int extrapolation)
{
    switch (extrapolation) {
    case HUNTING_EXTRAPOLATE_LINEAR: return "linear";
    case HUNTING_EXTRAPOLATE_CONSTANT: return "constant";
    default: return NULL;
    }
}

/* ------------------------------------------------------------ evaluation */

static void hx_eval_gaussian(const hunting_conicity *c, double Y, double d[4])
{
    const double *a = c->ga, *cc = c->gc, *is = c->gis;
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    for (size_t i = 0, n = c->n; i < n; i++) {
        double u = (Y - cc[i]) * is[i], u2 = u * u;
        /* exp(-708) is the smallest normal double: a farther term contributes
         * below 1e-307 and would send exp down its slow subnormal path (it
         * did for the 100k and 200k fits at y = 0, where u^2 ~ 715) */
        if (u2 > 708.0) continue; /* (a NaN u still propagates) */
        double g = a[i] * exp(-u2);
        if (g == 0.0) continue;
        double k = is[i];
        /* d^k/dY^k of a e^{-u^2} = (-1)^k H_k(u) g / s^k (Hermite polynomials) */
        s0 += g;
        s1 += (-2.0 * u) * k * g;
        s2 += (4.0 * u2 - 2.0) * (k * k) * g;
        s3 += u * (12.0 - 8.0 * u2) * (k * k * k) * g;
    }
    d[0] = s0;
    d[1] = 1e3 * s1;
    d[2] = 1e6 * s2;
    d[3] = 1e9 * s3;
}

static void hx_eval_spline(const hunting_conicity *c, double Y, double d[4])
{
    const double *x = c->x;
    size_t n = c->n;
    if (Y < x[0] || Y > x[n - 1]) {
        int left = Y < x[0];
        if (c->extrap == HUNTING_EXTRAPOLATE_CONSTANT) {
            d[0] = left ? c->y_left : c->y_right;
            d[1] = 0.0;
        } else {
            double slope = left ? c->slope_left : c->slope_right;
            d[0] = left ? c->y_left + slope * (Y - x[0]) : c->y_right + slope * (Y - x[n - 1]);
            d[1] = 1e3 * slope;
        }
        d[2] = 0.0;
        d[3] = 0.0;
        return;
    }
    /* x[lo] <= Y < x[lo + 1], or Y == x[n-1] with lo = n-2. */
    size_t lo = hx_interval(x, n, Y);
    const double *q = c->cf + 4 * lo;
    double t = Y - x[lo];
    d[0] = q[0] + t * (q[1] + t * (q[2] + t * q[3]));
    d[1] = 1e3 * (q[1] + t * (2.0 * q[2] + 3.0 * q[3] * t));
    d[2] = 1e6 * (2.0 * q[2] + 6.0 * q[3] * t);
    d[3] = 1e9 * (6.0 * q[3]);
}

void hx_conicity_eval4(const hunting_conicity *c, double y, double d[4])
{
    double Y = 1e3 * y; /* mm */
    switch (c->kind) {
    case HUNTING_CONICITY_GAUSSIAN: hx_eval_gaussian(c, Y, d); return;
    case HUNTING_CONICITY_SPLINE: hx_eval_spline(c, Y, d); return;
    case HUNTING_CONICITY_CALLBACK: /* checked path only (hunting_conicity_eval) */
        d[0] = d[1] = d[2] = d[3] = NAN;
        return;
    default:
        d[0] = c->lam;
        d[1] = d[2] = d[3] = 0.0;
        return;
    }
}

int hunting_conicity_eval(const hunting_conicity *c, double y, double d[4])
{
    HX_CHECK_NULL(c);
    HX_CHECK_NULL(d);
    int rc = hx_check_finite(__func__, "y", y);
    if (rc != HUNTING_OK) return rc;
    double t[4];
    if (c->kind == HUNTING_CONICITY_CALLBACK) {
        rc = hx_law_cb_eval(&c->cb, __func__, y, t);
        if (rc != HUNTING_OK) return rc;
    } else {
        hx_conicity_eval4(c, y, t);
    }
    for (int k = 0; k < 4; k++)
        if (!isfinite(t[k]))
            return hx_fail(HUNTING_ERANGE, __func__,
                           "conicity overflows at y = %g m (d[%d] is not finite)", y, k);
    memcpy(d, t, sizeof t);
    return HUNTING_OK;
}

/* ---------------------------------------------------------- file loading */

/* The file formats of the two loaders, read by lib/core/textread.c. */
static const struct hx_text_format hx_table_format = {
    2, 1, ",", HUNTING_CONICITY_MAX_LINE, HUNTING_CONICITY_MAX_ROWS, HUNTING_EPARSE, "data lines"};
static const struct hx_text_format hx_gaussian_format = {
    3, 0, ",", HUNTING_CONICITY_MAX_LINE, HUNTING_CONICITY_MAX_ROWS, HUNTING_EPARSE, "data lines"};

int hunting_conicity_load_table(hunting_conicity **out, const char *path, int extrapolation)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(path);
    if (extrapolation != HUNTING_EXTRAPOLATE_LINEAR && extrapolation != HUNTING_EXTRAPOLATE_CONSTANT)
        return hx_fail(HUNTING_EINVAL, __func__, "bad extrapolation mode %d", extrapolation);
    double *vals;
    size_t *lines, n;
    int rc = hx_text_read_rows(&hx_table_format, __func__, path, &vals, &lines, &n);
    if (rc != HUNTING_OK) return rc;
    if (n < 2) {
        rc = hx_fail(HUNTING_EEMPTY, __func__, "%s: a table needs at least 2 points, found %zu",
                     path, n);
    } else {
        double *x = hx_malloc(2 * n * sizeof(double));
        if (x == NULL) {
            rc = hx_fail(HUNTING_ENOMEM, __func__, "cannot allocate %zu doubles", 2 * n);
        } else {
            double *y = x + n;
            for (size_t i = 0; i < n; i++) {
                x[i] = vals[2 * i];
                y[i] = vals[2 * i + 1];
            }
            struct hx_src src = {path, lines};
            rc = hx_build_spline(out, n, x, y, extrapolation, &src, __func__);
            free(x);
        }
    }
    free(vals);
    free(lines);
    return rc;
}

int hunting_conicity_load_gaussian(hunting_conicity **out, const char *path)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(path);
    double *vals;
    size_t *lines, n;
    int rc = hx_text_read_rows(&hx_gaussian_format, __func__, path, &vals, &lines, &n);
    if (rc != HUNTING_OK) return rc;
    double *a = hx_malloc(3 * n * sizeof(double));
    if (a == NULL) {
        rc = hx_fail(HUNTING_ENOMEM, __func__, "cannot allocate %zu doubles", 3 * n);
    } else {
        double *cm = a + n, *sm = a + 2 * n;
        for (size_t i = 0; i < n; i++) {
            a[i] = vals[3 * i];
            cm[i] = vals[3 * i + 1];
            sm[i] = vals[3 * i + 2];
        }
        struct hx_src src = {path, lines};
        rc = hx_build_gaussian(out, n, a, cm, sm, &src, __func__);
        free(a);
    }
    free(vals);
    free(lines);
    return rc;
}
