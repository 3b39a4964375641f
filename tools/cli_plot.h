/* hunting command-line tool: a bifurcation diagram as a standalone SVG file,
 * written by hand (no plotting dependency).  Internal to the tool. */
#ifndef HUNTING_CLI_PLOT_H
#define HUNTING_CLI_PLOT_H

#include <stddef.h>
#include <stdio.h>

enum cli_plot_mark_kind {
    CLI_MARK_HOPF = 0, /* filled square */
    CLI_MARK_FOLD = 1, /* open circle */
    CLI_MARK_OTHER = 2 /* open triangle (period doubling, torus) */
};

/* A located special point: drawn as a marker with a label, and inserted into
 * the branch polyline between points after - 1 and after (so a change of
 * stability at a fold is drawn exactly there). */
struct cli_plot_mark {
    double x, y;
    int kind;         /* enum cli_plot_mark_kind */
    size_t after;     /* branch point that follows it (ignored for CLI_MARK_HOPF) */
    char label[64];
};

struct cli_bifurcation_plot {
    const char *title;    /* first line above the plot */
    const char *subtitle; /* second line (may be NULL) */
    const char *xlabel, *ylabel;
    /* The cycle branch in order of arclength: n points, stable[i] != 0 for a
     * stable cycle. */
    const double *x, *y;
    const int *stable;
    size_t n;
    /* The equilibrium (y = 0 in the diagram) changes stability at eq_x. */
    double eq_x;
    int eq_stable_below, eq_stable_above;
    const struct cli_plot_mark *marks;
    size_t nmarks;
};

/* Write the diagram.  Returns 0, or -1 when the data are not finite. */
int cli_plot_bifurcation_svg(FILE *out, const struct cli_bifurcation_plot *p);

#endif
