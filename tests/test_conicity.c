/* Tests of the conicity models (include/hunting/conicity.h). */
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hunting/conicity.h"
#include "hunting/error.h"
#include "models/models.h"
#include "testutil.h"

/* The kind of c through the 1.0 accessor (status and value apart). */
static int conicity_kind_of(const hunting_conicity *c)
{
    int kind = -1;
    assert_ok(hunting_conicity_kind(c, &kind));
    return kind;
}

#define DATA(name) HUNTING_TEST_DATA_DIR "/" name

static void ev(const hunting_conicity *c, double y, double d[4])
{
    assert_ok(hunting_conicity_eval(c, y, d));
}

static double lam(const hunting_conicity *c, double y, int k)
{
    double d[4];
    ev(c, y, d);
    return d[k];
}

/* Largest |d[k]| on a grid from ylo to yhi [m], per k. */
static void scales(const hunting_conicity *c, double ylo, double yhi, int npts, double scale[4])
{
    for (int k = 0; k < 4; k++) scale[k] = 1e-300;
    for (int i = 0; i <= npts; i++) {
        double d[4];
        ev(c, ylo + (yhi - ylo) * i / npts, d);
        for (int k = 0; k < 4; k++) scale[k] = fmax(scale[k], fabs(d[k]));
    }
}

/* Analytic d[k+1] against the central difference of d[k] (k = 0..2), with
 * tolerance rtol * scale[k+1]. */
static void check_fd(const hunting_conicity *c, double y, double h, const double scale[4],
                     double rtol)
{
    double dp[4], dm[4], d0[4];
    ev(c, y + h, dp);
    ev(c, y - h, dm);
    ev(c, y, d0);
    for (int k = 0; k < 3; k++) {
        double fd = (dp[k] - dm[k]) / (2.0 * h);
        if (!(fabs(fd - d0[k + 1]) <= rtol * scale[k + 1]))
            fail_msg("y = %g m: d[%d] = %.17g, central difference of d[%d] = %.17g (scale %g)", y,
                     k + 1, d0[k + 1], k, fd, scale[k + 1]);
    }
}

/* ------------------------------------------------------------- presets */

static void test_presets_lam0(void **state)
{
    (void)state;
    assert_int_equal(hunting_conicity_preset_count(), 3);
    assert_string_equal(hunting_conicity_preset_name(0), "lma-50k");
    assert_string_equal(hunting_conicity_preset_name(1), "lma-100k");
    assert_string_equal(hunting_conicity_preset_name(2), "lma-200k");
    assert_null(hunting_conicity_preset_name(3));

    /* lam(0) = sum a exp(-(c/s)^2), written out from docs/model.md's table. */
    const double exact[3] = {
        1.247 * exp(-pow(11.53 / 0.5677, 2)) + 0.007813 * exp(-pow(13.52 / 0.03744, 2)) +
            2.67 * exp(-pow(11.5 / 0.3715, 2)) - 0.2026 * exp(-pow(5.154 / 4.405, 2)) +
            0.3391 * exp(-pow(9.564 / 10.3, 2)) + 0.2561 * exp(-pow(9.509 / 2.857, 2)),
        0.6132 * exp(-pow(11.77 / 0.4409, 2)) + 0.6142 * exp(-pow(11.77 / 0.4399, 2)) +
            0.271 * exp(-pow(33.61 / 2646.0, 2)),
        0.545 * exp(-pow(11.77 / 0.4844, 2)) + 0.5451 * exp(-pow(11.77 / 0.4839, 2)) +
            0.34 * exp(-pow(34.93 / 3417.0, 2)),
    };
    const double printed[3] = {0.0916, 0.2710, 0.3400};
    for (size_t i = 0; i < 3; i++) {
        hunting_conicity *c = NULL;
        assert_ok(hunting_conicity_create_preset(&c, hunting_conicity_preset_name(i)));
        assert_int_equal(conicity_kind_of(c), HUNTING_CONICITY_GAUSSIAN);
        double l0 = lam(c, 0.0, 0);
        assert_close(l0, exact[i], 1e-12);
        assert_near(l0, printed[i], 5e-5);
        hunting_conicity_free(c);
    }
}

static void test_presets_shape(void **state)
{
    (void)state;
    /* The worn profiles peak near the flange at +-11.77 mm (100k, 200k). */
    hunting_conicity *c = NULL;
    assert_ok(hunting_conicity_create_preset(&c, "lma-100k"));
    assert_close(lam(c, 0.01177, 0), 0.6132 + 0.271 * exp(-pow((11.77 + 33.61) / 2646.0, 2)) +
                                         0.6142 * exp(-pow(2 * 11.77 / 0.4399, 2)),
                 1e-12);
    assert_true(lam(c, 0.01177, 0) > 0.8);
    assert_near(lam(c, 0.01177, 1), 0.0, 1.0); /* near the maximum: slope small on 1/m scale */
    hunting_conicity_free(c);
}

/* ---------------------------------------------------------------- units */

static void test_units(void **state)
{
    (void)state;
    const double a = 1.0, cm = 1.0, sm = 1.0;
    hunting_conicity *c = NULL;
    assert_ok(hunting_conicity_create_gaussian(&c, 1, &a, &cm, &sm));
    double d[4];
    ev(c, 0.001, d); /* Y = 1 mm = c: the peak */
    assert_close(d[0], 1.0, 1e-15);
    assert_near(d[1], 0.0, 1e-9);
    assert_close(d[2], -2e6, 1e-12); /* -2 per mm^2 */
    assert_near(d[3], 0.0, 1e-3);
    ev(c, 0.0, d); /* u = -1 */
    assert_close(d[0], exp(-1.0), 1e-15);
    assert_close(d[1], 2000.0 * exp(-1.0), 1e-14);
    assert_close(d[2], 2e6 * exp(-1.0), 1e-14);   /* (4u^2 - 2) = 2 per mm^2 */
    assert_close(d[3], -4e9 * exp(-1.0), 1e-14);  /* (-8u^3 + 12u) = -4 per mm^3 */
    hunting_conicity_free(c);
}

/* ----------------------------------------------------------- derivatives */

static void test_gaussian_derivatives(void **state)
{
    (void)state;
    const double ys[16] = {-0.0135, -0.01352, -0.01177, -0.0115, -0.008, -0.005, -0.001,
                           0.0,     0.0003,   0.001,    0.004,   0.0095, 0.0113, 0.01177,
                           0.012,   0.0135};
    for (size_t p = 0; p < hunting_conicity_preset_count(); p++) {
        hunting_conicity *c = NULL;
        assert_ok(hunting_conicity_create_preset(&c, hunting_conicity_preset_name(p)));
        double sc[4];
        scales(c, -0.02, 0.02, 8000, sc);
        for (int i = 0; i < 16; i++) check_fd(c, ys[i], 1e-8, sc, 1e-6);
        for (int i = 0; i <= 100; i++) check_fd(c, -0.015 + 3e-4 * i + 1.1e-6, 1e-8, sc, 1e-6);
        hunting_conicity_free(c);
    }
    /* a term of its own, so the derivative scales are its own */
    const double a = 0.3, cm = -2.5, sm = 0.7;
    hunting_conicity *c = NULL;
    assert_ok(hunting_conicity_create_gaussian(&c, 1, &a, &cm, &sm));
    double sc[4];
    scales(c, -0.006, 0.001, 2000, sc);
    for (int i = 0; i <= 50; i++) check_fd(c, -0.006 + 1.4e-4 * i, 1e-8, sc, 1e-6);
    hunting_conicity_free(c);
}

static void test_constant(void **state)
{
    (void)state;
    hunting_conicity *c = NULL;
    assert_ok(hunting_conicity_create_constant(&c, 0.15));
    assert_int_equal(conicity_kind_of(c), HUNTING_CONICITY_CONSTANT);
    const double ys[5] = {-1.0, -0.01, 0.0, 0.004, 2.0};
    double sc[4] = {1, 1, 1, 1};
    for (int i = 0; i < 5; i++) {
        double d[4];
        ev(c, ys[i], d);
        assert_true(d[0] == 0.15 && d[1] == 0.0 && d[2] == 0.0 && d[3] == 0.0);
        check_fd(c, ys[i], 1e-6, sc, 1e-12);
    }
    hunting_conicity_free(c);
    assert_ok(hunting_conicity_create_constant(&c, 0.0));
    assert_true(lam(c, 0.003, 0) == 0.0);
    hunting_conicity_free(c);
}

/* ---------------------------------------------------------------- spline */

#define NSIN 121
static const double ksin = 200.0; /* 1/m: lam = sin(k y) */

static hunting_conicity *sin_spline(void)
{
    double x[NSIN], v[NSIN];
    for (int i = 0; i < NSIN; i++) {
        x[i] = -15.0 + 0.25 * i;
        v[i] = sin(ksin * 1e-3 * x[i]);
    }
    hunting_conicity *c = NULL;
    assert_ok(hunting_conicity_create_spline(&c, NSIN, x, v, HUNTING_EXTRAPOLATE_LINEAR));
    return c;
}

static void test_spline_sin(void **state)
{
    (void)state;
    hunting_conicity *c = sin_spline();
    assert_int_equal(conicity_kind_of(c), HUNTING_CONICITY_SPLINE);
    /* Interior (|y| <= 10 mm, 20 nodes from the natural ends): the spline
     * error is O(h^4), O(h^3), O(h^2), O(h) for lam, lam', lam'', lam''' with
     * k h = 0.05 (measured: 1.6e-8, 1.0e-6, 2.1e-4, 0.025 = k h / 2, the
     * best a piecewise constant lam''' can do; bounds about 2x to 6x that). */
    double e[4] = {0, 0, 0, 0};
    for (int i = 0; i <= 2000; i++) {
        double y = -0.010 + 1e-5 * i, d[4];
        ev(c, y, d);
        e[0] = fmax(e[0], fabs(d[0] - sin(ksin * y)));
        e[1] = fmax(e[1], fabs(d[1] - ksin * cos(ksin * y)) / ksin);
        e[2] = fmax(e[2], fabs(d[2] + ksin * ksin * sin(ksin * y)) / (ksin * ksin));
        e[3] = fmax(e[3], fabs(d[3] + ksin * ksin * ksin * cos(ksin * y)) / (ksin * ksin * ksin));
    }
    if (!(e[0] < 1e-7 && e[1] < 5e-6 && e[2] < 1e-3 && e[3] < 0.05))
        fail_msg("spline errors %g %g %g %g", e[0], e[1], e[2], e[3]);
    /* nodes exactly */
    for (int i = 0; i < NSIN; i++) {
        double x = -15.0 + 0.25 * i;
        assert_near(lam(c, x * 1e-3, 0), sin(ksin * 1e-3 * x), 1e-15);
    }
    hunting_conicity_free(c);
}

/* One-sided limits at a node y0 of the piecewise cubic, by exact Taylor
 * continuation from a point inside the neighbouring interval (the pieces are
 * cubics, so the continuation is exact up to rounding). */
static void one_sided(const hunting_conicity *c, double y0, double dy, double lim[3])
{
    double d[4];
    ev(c, y0 + dy, d);
    double t = -dy;
    lim[0] = d[0] + t * d[1] + t * t / 2 * d[2] + t * t * t / 6 * d[3];
    lim[1] = d[1] + t * d[2] + t * t / 2 * d[3];
    lim[2] = d[2] + t * d[3];
}

#define NIRR 10
static const double xirr[NIRR] = {-12.0, -9.5, -7.0, -3.0, -2.5, 0.0, 1.0, 4.0, 8.25, 12.0};
static const double virr[NIRR] = {0.41, 0.22, 0.15, 0.12, 0.115, 0.10, 0.105, 0.13, 0.2, 0.4};

static void test_spline_c2_and_fd(void **state)
{
    (void)state;
    hunting_conicity *c = NULL;
    assert_ok(hunting_conicity_create_spline(&c, NIRR, xirr, virr, HUNTING_EXTRAPOLATE_LINEAR));
    double sc[4];
    scales(c, -0.013, 0.013, 5000, sc);
    for (int i = 0; i < NIRR; i++) {
        double y0 = xirr[i] * 1e-3;
        assert_near(lam(c, y0, 0), virr[i], 1e-15); /* interpolates */
        double hl = i > 0 ? xirr[i] - xirr[i - 1] : 1.0;
        double hr = i + 1 < NIRR ? xirr[i + 1] - xirr[i] : 1.0;
        double dy = 0.3e-3 * fmin(hl, hr);
        double L[3], R[3];
        one_sided(c, y0, -dy, L);
        one_sided(c, y0, dy, R);
        for (int k = 0; k < 3; k++)
            if (!(fabs(L[k] - R[k]) <= 1e-12 * sc[k]))
                fail_msg("node %d: d[%d] left %.17g right %.17g", i, k, L[k], R[k]);
        assert_near(L[0], virr[i], 1e-12);
        if (i == 0 || i == NIRR - 1) {
            /* natural ends, and linear extrapolation continues C2 */
            assert_near(L[2], 0.0, 1e-12 * sc[2]);
            assert_near(R[2], 0.0, 1e-12 * sc[2]);
            double d[4];
            ev(c, y0 + (i == 0 ? -dy : dy), d);
            assert_true(d[2] == 0.0 && d[3] == 0.0);
        }
        /* lam''' is constant inside each interval */
        if (i + 1 < NIRR) {
            double a = lam(c, (xirr[i] + 0.1 * hr) * 1e-3, 3);
            double b = lam(c, (xirr[i] + 0.9 * hr) * 1e-3, 3);
            assert_true(a == b);
        }
    }
    /* analytic derivatives vs finite differences inside the intervals */
    for (int i = 0; i + 1 < NIRR; i++) {
        double h = xirr[i + 1] - xirr[i];
        for (int j = 1; j <= 3; j++) {
            double y = (xirr[i] + 0.25 * j * h) * 1e-3;
            check_fd(c, y, 1e-4 * h * 1e-3, sc, 1e-6);
        }
    }
    /* and outside the table (linear extrapolation) */
    check_fd(c, -0.02, 1e-6, sc, 1e-9);
    check_fd(c, 0.03, 1e-6, sc, 1e-9);
    /* the extrapolated line has the end value and end slope */
    double d0[4], d1[4];
    ev(c, 0.012, d0);
    ev(c, 0.015, d1);
    assert_close(d1[0], d0[0] + d0[1] * 0.003, 1e-13);
    assert_close(d1[1], d0[1], 1e-13);
    hunting_conicity_free(c);
}

static void test_spline_constant_extrapolation(void **state)
{
    (void)state;
    hunting_conicity *c = NULL;
    assert_ok(hunting_conicity_create_spline(&c, NIRR, xirr, virr, HUNTING_EXTRAPOLATE_CONSTANT));
    const double out[6] = {-1.0, -0.05, -0.0120001, 0.0120001, 0.03, 1.0};
    for (int i = 0; i < 6; i++) {
        double d[4];
        ev(c, out[i], d);
        assert_true(d[0] == (out[i] < 0 ? virr[0] : virr[NIRR - 1]));
        assert_true(d[1] == 0.0 && d[2] == 0.0 && d[3] == 0.0);
    }
    /* inside, the same as the linear-extrapolation spline */
    hunting_conicity *l = NULL;
    assert_ok(hunting_conicity_create_spline(&l, NIRR, xirr, virr, HUNTING_EXTRAPOLATE_LINEAR));
    for (int i = 0; i <= 100; i++) {
        double y = -0.012 + 0.024 * i / 100.0, a[4], b[4];
        ev(c, y, a);
        ev(l, y, b);
        assert_memory_equal(a, b, sizeof a);
    }
    /* and it is only C0 at the ends: the slope jumps */
    assert_true(lam(c, 0.0119999, 1) != 0.0);
    hunting_conicity_free(c);
    hunting_conicity_free(l);
}

static void test_spline_linear_table(void **state)
{
    (void)state;
    /* lam = 0.5 + 0.0625 Y (Y in mm): all values exact in binary */
    const double x[7] = {-8, -4, -2, 0, 1, 3, 8};
    double v[7];
    for (int i = 0; i < 7; i++) v[i] = 0.5 + 0.0625 * x[i];
    const int modes[2] = {HUNTING_EXTRAPOLATE_LINEAR, HUNTING_EXTRAPOLATE_CONSTANT};
    for (int m = 0; m < 2; m++) {
        hunting_conicity *c = NULL;
        assert_ok(hunting_conicity_create_spline(&c, 7, x, v, modes[m]));
        for (int i = 1; i < 160; i++) { /* inside the table, for both modes */
            double Y = -8.0 + 0.1 * i, d[4];
            ev(c, Y * 1e-3, d);
            assert_near(d[0], 0.5 + 0.0625 * Y, 1e-15);
            assert_close(d[1], 62.5, 1e-15);
            assert_true(d[2] == 0.0);
            assert_true(d[3] == 0.0);
        }
        hunting_conicity_free(c);
    }
    hunting_conicity *c = NULL;
    assert_ok(hunting_conicity_create_spline(&c, 7, x, v, HUNTING_EXTRAPOLATE_LINEAR));
    assert_close(lam(c, -0.012, 0), 0.5 - 0.0625 * 12, 1e-15);
    assert_close(lam(c, 0.020, 0), 0.5 + 0.0625 * 20, 1e-15);
    hunting_conicity_free(c);
    /* two points: a straight line */
    assert_ok(hunting_conicity_create_spline(&c, 2, x + 3, v + 3, HUNTING_EXTRAPOLATE_LINEAR));
    assert_close(lam(c, 0.0005, 0), 0.5 + 0.0625 * 0.5, 1e-15);
    assert_true(lam(c, 0.0005, 2) == 0.0);
    hunting_conicity_free(c);
}

static void test_spline_overflow(void **state)
{
    (void)state;
    hunting_conicity *c = NULL;
    assert_ok(hunting_conicity_create_spline(&c, NIRR, xirr, virr, HUNTING_EXTRAPOLATE_LINEAR));
    double d[4] = {7, 7, 7, 7};
    assert_status(hunting_conicity_eval(c, 1e306, d), HUNTING_ERANGE);
    assert_true(d[0] == 7.0);
    hunting_conicity_free(c);
}

/* ----------------------------------------------------------------- files */

static int file_has_cr(const char *path)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    int ch, cr = 0;
    while ((ch = fgetc(fp)) != EOF) cr |= ch == '\r';
    fclose(fp);
    return cr;
}

static void assert_same_model(const hunting_conicity *a, const hunting_conicity *b)
{
    for (int i = 0; i <= 400; i++) {
        double y = -0.02 + 1e-4 * i, da[4], db[4];
        ev(a, y, da);
        ev(b, y, db);
        assert_memory_equal(da, db, sizeof da);
    }
}

static void test_load_table_good(void **state)
{
    (void)state;
    const char *path = DATA("conicity_good_crlf.csv");
    assert_true(file_has_cr(path)); /* the CRLF case is really exercised */
    hunting_conicity *f = NULL, *a = NULL;
    assert_ok(hunting_conicity_load_table(&f, path, HUNTING_EXTRAPOLATE_LINEAR));
    assert_int_equal(conicity_kind_of(f), HUNTING_CONICITY_SPLINE);
    assert_ok(hunting_conicity_create_spline(&a, NIRR, xirr, virr, HUNTING_EXTRAPOLATE_LINEAR));
    assert_same_model(f, a);
    hunting_conicity_free(f);
    hunting_conicity_free(a);
    assert_ok(hunting_conicity_load_table(&f, path, HUNTING_EXTRAPOLATE_CONSTANT));
    assert_true(lam(f, 0.5, 0) == 0.4);
    hunting_conicity_free(f);

    /* long lines (20001 bytes; up to HUNTING_CONICITY_MAX_LINE) are read whole */
    assert_ok(hunting_conicity_load_table(&f, DATA("conicity_long_lines.csv"),
                                          HUNTING_EXTRAPOLATE_LINEAR));
    assert_close(lam(f, 0.0, 0), 0.5, 1e-15);
    assert_close(lam(f, 0.0, 1), 250.0, 1e-13);
    hunting_conicity_free(f);
}

/* Under a locale with a decimal comma the files still parse with a decimal
 * point (skipped when no such locale is installed). */
static void test_load_decimal_comma_locale(void **state)
{
    (void)state;
    const char *names[4] = {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"};
    const char *got = NULL;
    for (int i = 0; i < 4 && got == NULL; i++) got = setlocale(LC_NUMERIC, names[i]);
    if (got == NULL) skip();
    double probe = strtod("0,5", NULL); /* the application's locale is active */
    hunting_conicity *f = NULL, *a = NULL;
    int rc = hunting_conicity_load_table(&f, DATA("conicity_good_crlf.csv"),
                                         HUNTING_EXTRAPOLATE_LINEAR);
    char *after = setlocale(LC_NUMERIC, NULL);
    int still = after != NULL && strcmp(after, got) == 0; /* locale left as it was */
    setlocale(LC_NUMERIC, "C");
    assert_true(probe == 0.5);
    assert_true(still);
    assert_ok(rc);
    assert_ok(hunting_conicity_create_spline(&a, NIRR, xirr, virr, HUNTING_EXTRAPOLATE_LINEAR));
    assert_same_model(f, a);
    hunting_conicity_free(f);
    hunting_conicity_free(a);
}

static void test_load_gaussian_good(void **state)
{
    (void)state;
    const char *path = DATA("gaussian_lma100k.txt");
    assert_true(file_has_cr(path));
    hunting_conicity *f = NULL, *p = NULL;
    assert_ok(hunting_conicity_load_gaussian(&f, path));
    assert_int_equal(conicity_kind_of(f), HUNTING_CONICITY_GAUSSIAN);
    assert_ok(hunting_conicity_create_preset(&p, "lma-100k"));
    assert_same_model(f, p);
    hunting_conicity_free(f);
    hunting_conicity_free(p);
}

static void expect_table(const char *path, int code, const char *msg_part)
{
    hunting_conicity *c = (hunting_conicity *)&c;
    assert_status(hunting_conicity_load_table(&c, path, HUNTING_EXTRAPOLATE_LINEAR), code);
    assert_null(c);
    if (msg_part && !strstr(hunting_last_error(), msg_part))
        fail_msg("%s: message \"%s\" lacks \"%s\"", path, hunting_last_error(), msg_part);
}

static void expect_gaussian(const char *path, int code, const char *msg_part)
{
    hunting_conicity *c = (hunting_conicity *)&c;
    assert_status(hunting_conicity_load_gaussian(&c, path), code);
    assert_null(c);
    if (msg_part && !strstr(hunting_last_error(), msg_part))
        fail_msg("%s: message \"%s\" lacks \"%s\"", path, hunting_last_error(), msg_part);
}

static void test_load_errors(void **state)
{
    (void)state;
    expect_table(DATA("does-not-exist.csv"), HUNTING_EIO, "does-not-exist.csv");
    expect_table(DATA("does-not-exist.csv"), HUNTING_EIO, "No such file");
    expect_table(HUNTING_TEST_DATA_DIR, HUNTING_EIO, NULL); /* a directory */
    expect_gaussian(DATA("does-not-exist.txt"), HUNTING_EIO, "does-not-exist.txt");

    expect_table(DATA("conicity_bad_nonnumber.csv"), HUNTING_EPARSE, "conicity_bad_nonnumber.csv:4:");
    expect_table(DATA("conicity_bad_3cols.csv"), HUNTING_EPARSE, "conicity_bad_3cols.csv:3:");
    expect_table(DATA("conicity_bad_1col.csv"), HUNTING_EPARSE, "conicity_bad_1col.csv:2:");
    expect_table(DATA("conicity_bad_trailing.csv"), HUNTING_EPARSE, "conicity_bad_trailing.csv:2:");
    expect_table(DATA("conicity_bad_emptyfield.csv"), HUNTING_EPARSE, ":2:");
    expect_table(DATA("conicity_bad_trailing_comma.csv"), HUNTING_EPARSE, ":2:");
    expect_table(DATA("conicity_bad_late_header.csv"), HUNTING_EPARSE, ":2:");
    expect_table(DATA("conicity_bad_two_headers.csv"), HUNTING_EPARSE, ":2:");
    /* numbers that are not finite: ENONFINITE (documented in conicity.c) */
    expect_table(DATA("conicity_nan.csv"), HUNTING_ENONFINITE, "conicity_nan.csv:2:");
    expect_table(DATA("conicity_overflow.csv"), HUNTING_ENONFINITE, ":2:");

    expect_table(DATA("conicity_empty.csv"), HUNTING_EEMPTY, "conicity_empty.csv");
    expect_table(DATA("conicity_comments_only.csv"), HUNTING_EEMPTY, NULL);
    expect_table(DATA("conicity_header_only.csv"), HUNTING_EEMPTY, NULL);
    expect_table(DATA("conicity_one_point.csv"), HUNTING_EEMPTY, "at least 2");

    expect_table(DATA("conicity_unsorted.csv"), HUNTING_EUNSORTED, "conicity_unsorted.csv:4:");
    expect_table(DATA("conicity_duplicate.csv"), HUNTING_EUNSORTED, "conicity_duplicate.csv:4:");

    expect_gaussian(DATA("gaussian_bad_2cols.txt"), HUNTING_EPARSE, "gaussian_bad_2cols.txt:2:");
    expect_gaussian(DATA("gaussian_bad_nonnumber.txt"), HUNTING_EPARSE, ":2:");
    expect_gaussian(DATA("gaussian_bad_header.txt"), HUNTING_EPARSE, ":1:");
    expect_gaussian(DATA("conicity_bad_trailing.csv"), HUNTING_EPARSE, ":1:"); /* 2 columns */
    expect_gaussian(DATA("gaussian_bad_width.txt"), HUNTING_ERANGE, "gaussian_bad_width.txt:3:");
    expect_gaussian(DATA("gaussian_empty.txt"), HUNTING_EEMPTY, NULL);
    expect_gaussian(DATA("gaussian_comments_only.txt"), HUNTING_EEMPTY, NULL);

    /* argument errors */
    hunting_conicity *c = NULL;
    assert_status(hunting_conicity_load_table(NULL, DATA("conicity_good_crlf.csv"), 0),
                  HUNTING_ENULL);
    assert_status(hunting_conicity_load_table(&c, NULL, 0), HUNTING_ENULL);
    assert_status(hunting_conicity_load_table(&c, DATA("conicity_good_crlf.csv"), 2),
                  HUNTING_EINVAL);
    assert_status(hunting_conicity_load_gaussian(NULL, DATA("gaussian_lma100k.txt")),
                  HUNTING_ENULL);
    assert_status(hunting_conicity_load_gaussian(&c, NULL), HUNTING_ENULL);
    assert_null(c);
}

/* ------------------------------------------------------- argument checks */

static void test_create_errors(void **state)
{
    (void)state;
    hunting_conicity *c = (hunting_conicity *)&c;
    const double a[3] = {0.5, 0.2, 0.1}, cm[3] = {-5, 0, 5}, sm[3] = {1, 2, 3};
    const double x[4] = {-2, 0, 1, 3}, v[4] = {0.1, 0.2, 0.15, 0.3};

    /* empty */
    assert_status(hunting_conicity_create_gaussian(&c, 0, a, cm, sm), HUNTING_EEMPTY);
    assert_null(c);
    assert_status(hunting_conicity_create_gaussian(&c, 0, NULL, NULL, NULL), HUNTING_EEMPTY);
    assert_status(hunting_conicity_create_spline(&c, 0, x, v, 0), HUNTING_EEMPTY);
    assert_status(hunting_conicity_create_spline(&c, 1, x, v, 0), HUNTING_EEMPTY);
    assert_non_null(strstr(hunting_last_error(), "at least 2"));

    /* widths */
    const double s0[3] = {1, 0, 3}, sneg[3] = {1, 2, -3};
    c = (hunting_conicity *)&c;
    assert_status(hunting_conicity_create_gaussian(&c, 3, a, cm, s0), HUNTING_ERANGE);
    assert_null(c);
    assert_non_null(strstr(hunting_last_error(), "s_mm[1]"));
    assert_status(hunting_conicity_create_gaussian(&c, 3, a, cm, sneg), HUNTING_ERANGE);
    assert_status(hunting_conicity_create_constant(&c, -0.01), HUNTING_ERANGE);

    /* non-finite */
    const double anan[3] = {0.5, NAN, 0.1}, cinf[3] = {-5, 0, INFINITY}, snan[3] = {NAN, 1, 1};
    assert_status(hunting_conicity_create_gaussian(&c, 3, anan, cm, sm), HUNTING_ENONFINITE);
    assert_non_null(strstr(hunting_last_error(), "a[1]"));
    assert_status(hunting_conicity_create_gaussian(&c, 3, a, cinf, sm), HUNTING_ENONFINITE);
    assert_status(hunting_conicity_create_gaussian(&c, 3, a, cm, snan), HUNTING_ENONFINITE);
    assert_status(hunting_conicity_create_constant(&c, NAN), HUNTING_ENONFINITE);
    assert_status(hunting_conicity_create_constant(&c, INFINITY), HUNTING_ENONFINITE);
    const double xnan[4] = {-2, NAN, 1, 3}, vinf[4] = {0.1, 0.2, -INFINITY, 0.3};
    assert_status(hunting_conicity_create_spline(&c, 4, xnan, v, 0), HUNTING_ENONFINITE);
    assert_status(hunting_conicity_create_spline(&c, 4, x, vinf, 0), HUNTING_ENONFINITE);

    /* unsorted, duplicate */
    const double xu[4] = {-2, 1, 0, 3}, xd[4] = {-2, 0, 0, 3}, xdesc[4] = {3, 1, 0, -2};
    c = (hunting_conicity *)&c;
    assert_status(hunting_conicity_create_spline(&c, 4, xu, v, 0), HUNTING_EUNSORTED);
    assert_null(c);
    assert_non_null(strstr(hunting_last_error(), "y_mm[2]"));
    assert_status(hunting_conicity_create_spline(&c, 4, xd, v, 0), HUNTING_EUNSORTED);
    assert_non_null(strstr(hunting_last_error(), "y_mm[2]"));
    assert_status(hunting_conicity_create_spline(&c, 4, xdesc, v, 0), HUNTING_EUNSORTED);
    assert_non_null(strstr(hunting_last_error(), "y_mm[1]"));

    /* extrapolation mode */
    assert_status(hunting_conicity_create_spline(&c, 4, x, v, -1), HUNTING_EINVAL);
    assert_status(hunting_conicity_create_spline(&c, 4, x, v, 2), HUNTING_EINVAL);

    /* presets */
    c = (hunting_conicity *)&c;
    assert_status(hunting_conicity_create_preset(&c, "lma-300k"), HUNTING_EUNKNOWN);
    assert_null(c);
    assert_status(hunting_conicity_create_preset(&c, "LMA-100K"), HUNTING_EUNKNOWN);
    assert_status(hunting_conicity_create_preset(&c, NULL), HUNTING_ENULL);

    /* NULL */
    assert_status(hunting_conicity_create_constant(NULL, 0.1), HUNTING_ENULL);
    assert_status(hunting_conicity_create_gaussian(NULL, 3, a, cm, sm), HUNTING_ENULL);
    assert_status(hunting_conicity_create_gaussian(&c, 3, NULL, cm, sm), HUNTING_ENULL);
    assert_status(hunting_conicity_create_gaussian(&c, 3, a, NULL, sm), HUNTING_ENULL);
    assert_status(hunting_conicity_create_gaussian(&c, 3, a, cm, NULL), HUNTING_ENULL);
    assert_status(hunting_conicity_create_spline(NULL, 4, x, v, 0), HUNTING_ENULL);
    assert_status(hunting_conicity_create_spline(&c, 4, NULL, v, 0), HUNTING_ENULL);
    assert_status(hunting_conicity_create_spline(&c, 4, x, NULL, 0), HUNTING_ENULL);
    assert_status(hunting_conicity_create_preset(NULL, "lma-100k"), HUNTING_ENULL);
    assert_status(hunting_conicity_copy(NULL, c), HUNTING_ENULL);
    c = (hunting_conicity *)&c;
    assert_status(hunting_conicity_copy(&c, NULL), HUNTING_ENULL);
    assert_null(c);
    int kind = -1;
    assert_status(hunting_conicity_kind(NULL, &kind), HUNTING_ENULL);
    assert_int_equal(kind, -1);
    assert_ok(hunting_conicity_create_constant(&c, 0.1));
    assert_status(hunting_conicity_kind(c, NULL), HUNTING_ENULL);
    hunting_conicity_free(c);
    c = NULL;
    hunting_conicity_free(NULL);

    /* eval */
    double d[4] = {7, 7, 7, 7};
    assert_status(hunting_conicity_eval(NULL, 0.0, d), HUNTING_ENULL);
    assert_ok(hunting_conicity_create_gaussian(&c, 3, a, cm, sm));
    assert_status(hunting_conicity_eval(c, 0.0, NULL), HUNTING_ENULL);
    assert_status(hunting_conicity_eval(c, NAN, d), HUNTING_ENONFINITE);
    assert_status(hunting_conicity_eval(c, -INFINITY, d), HUNTING_ENONFINITE);
    assert_true(d[0] == 7.0);
    hunting_conicity_free(c);
}

static void test_copy_independent(void **state)
{
    (void)state;
    hunting_conicity *orig[3] = {NULL, NULL, NULL};
    assert_ok(hunting_conicity_create_constant(&orig[0], 0.2));
    assert_ok(hunting_conicity_create_preset(&orig[1], "lma-50k"));
    assert_ok(hunting_conicity_create_spline(&orig[2], NIRR, xirr, virr,
                                             HUNTING_EXTRAPOLATE_CONSTANT));
    for (int m = 0; m < 3; m++) {
        double before[41][4];
        for (int i = 0; i <= 40; i++) ev(orig[m], -0.02 + 1e-3 * i, before[i]);
        hunting_conicity *cp = NULL;
        assert_ok(hunting_conicity_copy(&cp, orig[m]));
        assert_ptr_not_equal(cp, orig[m]);
        assert_int_equal(conicity_kind_of(cp), conicity_kind_of(orig[m]));
        hunting_conicity_free(orig[m]); /* the copy must not share storage */
        for (int i = 0; i <= 40; i++) {
            double d[4];
            ev(cp, -0.02 + 1e-3 * i, d);
            assert_memory_equal(d, before[i], sizeof d);
        }
        hunting_conicity_free(cp);
    }
}

static void test_fast_path_matches(void **state)
{
    (void)state;
    hunting_conicity *c = NULL;
    assert_ok(hunting_conicity_create_preset(&c, "lma-200k"));
    for (int i = 0; i <= 100; i++) {
        double y = -0.015 + 3e-4 * i, a[4], b[4];
        ev(c, y, a);
        hx_conicity_eval4(c, y, b);
        assert_memory_equal(a, b, sizeof a);
    }
    hunting_conicity_free(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_presets_lam0),
        cmocka_unit_test(test_presets_shape),
        cmocka_unit_test(test_units),
        cmocka_unit_test(test_gaussian_derivatives),
        cmocka_unit_test(test_constant),
        cmocka_unit_test(test_spline_sin),
        cmocka_unit_test(test_spline_c2_and_fd),
        cmocka_unit_test(test_spline_constant_extrapolation),
        cmocka_unit_test(test_spline_linear_table),
        cmocka_unit_test(test_spline_overflow),
        cmocka_unit_test(test_load_table_good),
        cmocka_unit_test(test_load_decimal_comma_locale),
        cmocka_unit_test(test_load_gaussian_good),
        cmocka_unit_test(test_load_errors),
        cmocka_unit_test(test_create_errors),
        cmocka_unit_test(test_copy_independent),
        cmocka_unit_test(test_fast_path_matches),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
