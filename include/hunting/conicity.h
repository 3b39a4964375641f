/* libhunting: equivalent-conicity models lam(y).
 *
 * Units: the evaluation functions take the lateral displacement y in METRES
 * and return lam (dimensionless) and its derivatives with respect to y in
 * metres (1/m, 1/m^2, 1/m^3).  Model DATA follow the paper's fits and usual
 * conicity tables, in MILLIMETRES: Gaussian centres and widths, and spline
 * table abscissae, are given in mm.  The conversion is done inside.
 *
 * Models: Gaussian sum  lam(y) = sum_i a_i exp(-((Y - c_i)/s_i)^2), Y = 1000 y;
 * natural cubic spline through a table (y_mm, lam); constant; a user law
 * through a callback (in metres, see hunting_conicity_create_callback).  The paper's
 * three fits ship as presets "lma-50k", "lma-100k", "lma-200k". */
#ifndef HUNTING_CONICITY_H
#define HUNTING_CONICITY_H

#include <stddef.h>
#include "export.h"

HUNTING_BEGIN_DECLS

typedef struct hunting_conicity hunting_conicity;

enum hunting_conicity_kind {
    HUNTING_CONICITY_CONSTANT = 0,
    HUNTING_CONICITY_GAUSSIAN = 1,
    HUNTING_CONICITY_SPLINE = 2,
    HUNTING_CONICITY_CALLBACK = 3 /* a user law (hunting_conicity_create_callback; since 1.0) */
};
/* "constant", "gaussian", "spline", "callback"; NULL for another value.
 * Static strings (since 1.0). */
HUNTING_API const char *hunting_conicity_kind_name(int kind);

/* Extrapolation beyond a spline table's end points. */
enum hunting_extrapolation {
    /* Continue with the end value and end slope.  The natural spline has zero
     * curvature at its ends, so this keeps lam C2 everywhere.  The default. */
    HUNTING_EXTRAPOLATE_LINEAR = 0,
    /* Hold the end value (derivatives zero outside the table); lam is then
     * only C0 at the end points. */
    HUNTING_EXTRAPOLATE_CONSTANT = 1
};
/* "linear", "constant"; NULL for another value.  Static (since 1.0). */
HUNTING_API const char *hunting_extrapolation_name(int extrapolation);

/* Constant conicity lam (finite, >= 0). */
HUNTING_API int hunting_conicity_create_constant(hunting_conicity **out, double lam);

/* Gaussian sum of n >= 1 terms (n == 0 gives HUNTING_EEMPTY).  a: amplitudes,
 * c_mm: centres [mm], s_mm: widths [mm] (s_mm > 0).  Arrays are copied. */
HUNTING_API int hunting_conicity_create_gaussian(hunting_conicity **out, size_t n, const double *a,
                                                 const double *c_mm, const double *s_mm);
/* Limits of the file loaders: a line (comment included) has at most
 * HUNTING_CONICITY_MAX_LINE bytes, and a file at most HUNTING_CONICITY_MAX_ROWS
 * data lines; beyond either the load fails with HUNTING_EPARSE naming the
 * line.  (Since 0.3.0; earlier versions read lines of any length.) */
#define HUNTING_CONICITY_MAX_LINE 65536
#define HUNTING_CONICITY_MAX_ROWS 1000000

/* Gaussian sum from a text file: one term a line, three numbers "a c_mm s_mm"
 * separated by blanks or commas; '#' starts a comment; blank lines ignored;
 * no header line.  Numbers always use a decimal point, whatever the locale.
 * Errors: HUNTING_EIO (cannot open/read), HUNTING_EPARSE (malformed line, a
 * line or file beyond the limits above; the message gives path:line),
 * HUNTING_ENOMEM (an allocation failed), HUNTING_ENONFINITE (nan, inf or overflow in the
 * file), HUNTING_EEMPTY (no terms), and the constructor's own checks. */
HUNTING_API int hunting_conicity_load_gaussian(hunting_conicity **out, const char *path);

/* Natural cubic spline (C2) through n >= 2 points.  y_mm must be strictly
 * increasing (HUNTING_EUNSORTED otherwise, which includes duplicates); all
 * values finite.  extrapolation is an enum hunting_extrapolation. */
HUNTING_API int hunting_conicity_create_spline(hunting_conicity **out, size_t n, const double *y_mm,
                                               const double *lam, int extrapolation);
/* Spline from a two-column text/CSV file "y_mm lambda" (blanks, tabs or commas
 * between columns; '#' comments; one optional non-numeric header line, only
 * as the first non-comment line).  Errors as for hunting_conicity_load_gaussian,
 * plus HUNTING_EUNSORTED for abscissae not strictly increasing. */
HUNTING_API int hunting_conicity_load_table(hunting_conicity **out, const char *path,
                                            int extrapolation);

/* One of the shipped presets by name; HUNTING_EUNKNOWN for another name. */
HUNTING_API int hunting_conicity_create_preset(hunting_conicity **out, const char *name);
/* Number of presets, and the name of preset i (NULL when i is out of range). */
HUNTING_API size_t hunting_conicity_preset_count(void);
HUNTING_API const char *hunting_conicity_preset_name(size_t i);

/* A user conicity law (since 1.0), for a code with its own contact model.
 * fn(y, d, user) receives y in METRES and fills d[0] = lam(y) and, for
 * nder >= 1, d[1..nder] = its derivatives per metre (0 <= nder <= 3); it
 * returns 0, or any non-zero value to fail.  The derivatives above nder are
 * computed by central finite differences of d[nder], fourth-order stencils
 * with steps h = eps^(1/5) L, eps^(1/6) L, eps^(1/7) L for one, two, three
 * more derivatives (eps = DBL_EPSILON, L = 1 mm = 1e-3 m), which balance
 * the truncation c h^4 max|g^(m+4)| (c = 1/30, 1/90, 7/120; g = d[nder])
 * against the rounding, about 5 eps max|g| / h^m: for a law that varies on
 * a length of about 1 mm the m-th extra derivative is accurate to about
 * eps^(4/(m+4)) (3e-13, 4e-11, 1e-9) times max|g| / L^m, up to the size of
 * its higher derivatives (for exp(-(y/L)^2) from values: 4e-13, 7e-11,
 * 3e-8 measured, tests/test_embed.c); a law that varies much faster or much
 * slower than 1 mm loses accuracy.  Costs 4, 4 and 6 more calls of fn.
 * Analytic derivatives (nder = 3) are exact and the fastest.  The
 * wheelset's Hopf speed needs only lam(0); its l1 needs lam'(0) and
 * lam''(0): for the lma-100k fit given by values alone (nder = 0), l1
 * differs from the built-in fit's by 4e-5 relative (nder = 1: 5e-12).
 * Results: a non-zero return of fn makes hunting_conicity_eval (and any
 * analysis of a wheelset built with the law) fail with HUNTING_ECALLBACK,
 * and hunting_last_callback_status() gives the value returned; a non-finite
 * d[0..nder] is HUNTING_ENONFINITE (in an analysis: a recoverable failure,
 * like an overflow of a built-in law).
 * Ownership: with destroy != NULL the law owns user; copies of the law (and
 * every wheelset built from it, which copies it) share it, and destroy(user)
 * runs once, when the last of them is freed.  On failure the caller keeps
 * ownership (destroy is not called).  fn must be thread-safe when the law is
 * used from several threads (hunting_map).  Errors: HUNTING_ENULL (out or
 * fn), HUNTING_EINVAL (nder outside 0..3), HUNTING_ENOMEM. */
typedef int (*hunting_conicity_fn)(double y, double d[4], void *user);
HUNTING_API int hunting_conicity_create_callback(hunting_conicity **out, hunting_conicity_fn fn,
                                                 int nder, void *user, void (*destroy)(void *));

HUNTING_API int hunting_conicity_copy(hunting_conicity **out, const hunting_conicity *src);
/* Release; NULL is accepted and ignored. */
HUNTING_API void hunting_conicity_free(hunting_conicity *c);

/* *kind = enum hunting_conicity_kind of c (since 1.0 through kind; 0.x
 * returned it, and HUNTING_EINVAL for a NULL c: now HUNTING_ENULL). */
HUNTING_API int hunting_conicity_kind(const hunting_conicity *c, int *kind);

/* d[0] = lam(y), d[1] = lam'(y), d[2] = lam''(y), d[3] = lam'''(y), y in m.
 * HUNTING_ENONFINITE for a non-finite y; HUNTING_ERANGE when a result
 * overflows (linear extrapolation at absurd y, a finite-difference
 * derivative of a callback law); a callback law's own failures as above. */
HUNTING_API int hunting_conicity_eval(const hunting_conicity *c, double y, double d[4]);

HUNTING_END_DECLS

#endif
