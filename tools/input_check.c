/* hunting CLI: plausibility checks of conicity tables (--conicity table:FILE).
 * A table whose abscissae span less than +-0.1 mm was almost certainly
 * written in metres (the 0.2.0 tool took y = -0.010..0.010 as millimetres
 * and reported l1 = 7.9e6); a conicity above 10 is no wheel (the 50k preset
 * peaks at 2.97).  Both are rejected unless --units mm confirms the table. */
#include "cli.h"

#include <math.h>
#include <stdio.h>

#define CHECK_Y_MIN_M 1e-4      /* |y| max of a table below this: metres? */
#define CHECK_LAM_MAX 10.0      /* lambda above this: implausible */
#define CHECK_SPAN_M 0.1        /* the scan covers |y| <= 100 mm */
#define CHECK_SAMPLES 4001

/* Whether the spline has any non-zero derivative at y: with constant
 * extrapolation every derivative is exactly zero outside the table. */
static int inside(const hunting_conicity *c, double y)
{
    double d[4];

    return hunting_conicity_eval(c, y, d) == HUNTING_OK &&
           (d[1] != 0.0 || d[2] != 0.0 || d[3] != 0.0);
}

/* Sample c on [-span, span]: the largest lambda (and where; the smallest
 * |y| on ties), whether any sample is inside the table and the largest |y|
 * inside. */
static void scan(const hunting_conicity *c, double span, double *lam_max, double *y_at,
                 int *any_inside, double *ext)
{
    size_t k;

    for (k = 0; k < CHECK_SAMPLES; k++) {
        double y = -span + 2.0 * span * (double)k / (CHECK_SAMPLES - 1);
        double d[4];
        if (hunting_conicity_eval(c, y, d) == HUNTING_OK &&
            (d[0] > *lam_max || (d[0] == *lam_max && fabs(y) < fabs(*y_at)))) {
            *lam_max = d[0];
            *y_at = y;
        }
        if (inside(c, y)) {
            *any_inside = 1;
            *ext = fmax(*ext, fabs(y));
        }
    }
}

int check_conicity_table(const struct cli_options *o)
{
    hunting_conicity *c = NULL;
    double lam_max = -INFINITY, y_at = 0.0, ext = 0.0;
    int st, any_inside = 0;

    if (o->units_mm) {
        return CLI_EXIT_OK;
    }
    /* a second reading with constant extrapolation shows the table's extent */
    st = hunting_conicity_load_table(&c, o->con_arg, HUNTING_EXTRAPOLATE_CONSTANT);
    if (st != HUNTING_OK) {
        return CLI_EXIT_OK; /* the caller's reading reports the error */
    }
    /* the table's extent up to 100 mm, then finer near zero: a table in
     * metres lies within +-0.1 mm */
    scan(c, CHECK_SPAN_M, &lam_max, &y_at, &any_inside, &ext);
    scan(c, CHECK_Y_MIN_M, &lam_max, &y_at, &any_inside, &ext);
    hunting_conicity_free(c);
    if (any_inside && ext < CHECK_Y_MIN_M) {
        fprintf(stderr, "hunting: %s: \"%.80s\": the y column spans only |y| < %.3g mm: it looks "
                        "like metres, but the table's y is in millimetres; multiply the y "
                        "column by 1000, or give --units mm if it really is in mm\n",
                o->con_option, o->con_arg, 1e3 * CHECK_Y_MIN_M);
        return CLI_EXIT_USAGE;
    }
    if (lam_max > CHECK_LAM_MAX) {
        fprintf(stderr, "hunting: %s: \"%.80s\": the conicity reaches %.4g (at y = %.4g mm), "
                        "above %g, which no wheel has (the lma-50k preset peaks at 2.97); check "
                        "that the columns are y_mm then lambda, or give --units mm to use the "
                        "table as it is\n", o->con_option, o->con_arg, lam_max, 1e3 * y_at,
                CHECK_LAM_MAX);
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}
