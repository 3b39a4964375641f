/* hunting command-line tool: plots as standalone SVG files, written by hand
 * (no plotting dependency).  Internal to the tool (the planes example
 * compiles it too).
 *
 * Two writers share one set of axis, tick, marker, label and legend code:
 * the bifurcation diagram of the cycles command, and a general chart of one
 * or two stacked panels with polylines (a style per segment), markers,
 * text notes and shaded grid cells, used for Hopf curves, critical lines
 * and maps. */
#ifndef HUNTING_CLI_PLOT_H
#define HUNTING_CLI_PLOT_H

#include <stddef.h>
#include <stdio.h>

/* ------------------------------------------------ bifurcation diagram */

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

/* Write the diagram.  Returns 0, or -1 when the data are not finite or the
 * output fails. */
int cli_plot_bifurcation_svg(FILE *out, const struct cli_bifurcation_plot *p);

/* ------------------------------------------------------ general chart */

/* Marker shapes. */
enum cli_plot_shape {
    CLI_SHAPE_SQUARE = 0,   /* filled */
    CLI_SHAPE_CIRCLE = 1,   /* open */
    CLI_SHAPE_TRIANGLE = 2, /* open */
    CLI_SHAPE_DIAMOND = 3,  /* filled */
    CLI_SHAPE_CROSS = 4     /* an x */
};

/* A line style: colour (SVG colour text), width [px], dashed or solid. */
struct cli_plot_style {
    const char *color;
    double width;
    int dashed;
};

/* A polyline of n points.  The segment from point i to i + 1 is drawn in
 * style segment_style[i] (n - 1 values, indices into the chart's styles), or
 * in style `style` when segment_style is NULL.  A point with a non-finite
 * coordinate breaks the line; a negative segment style leaves a gap. */
struct cli_plot_series {
    const double *x, *y;
    size_t n;
    const int *segment_style;
    int style;
};

/* A marker at data coordinates, with an optional label placed next to it
 * clear of the other markers and labels. */
struct cli_plot_marker {
    double x, y;
    int shape;         /* enum cli_plot_shape */
    const char *color; /* NULL: black */
    char label[64];
};

/* Text at data coordinates shifted by (dx, dy) px (dy down), anchor
 * "start", "middle" or "end" (NULL: "middle"); colour NULL: black.  With
 * avoid_lines, the shift is lengthened (up to 8 times) until the text keeps
 * clear of every line of the panel and of the notes drawn before it. */
struct cli_plot_note {
    double x, y, dx, dy;
    const char *anchor;
    const char *color;
    int avoid_lines;
    char text[96];
};

/* Shaded cells of a grid: point (i, j) sits at (x[i], y[j]), i < nx,
 * j < ny (x and y increasing), and its cell reaches half way to the
 * neighbouring points (half a spacing beyond the end points; a single point
 * in a direction spans the panel's fixed range, if any).  cls[i + nx j] indexes colors;
 * a negative class is not drawn.  The panel's ranges are set to the cells. */
struct cli_plot_cells {
    const double *x, *y;
    size_t nx, ny;
    const int *cls;
    const char *const *colors;
    size_t ncolors;
};

struct cli_plot_panel {
    const char *xlabel, *ylabel;
    double height; /* plot height [px]; 0: 384 */
    /* Data ranges: automatic (padded 4 %) unless fixed. */
    int fix_x, fix_y;
    double xmin, xmax, ymin, ymax;
    const struct cli_plot_cells *cells; /* drawn first; may be NULL */
    const struct cli_plot_series *series;
    size_t nseries;
    const struct cli_plot_marker *markers;
    size_t nmarkers;
    const struct cli_plot_note *notes;
    size_t nnotes;
};

enum cli_plot_legend_kind {
    CLI_LEGEND_LINE = 0,   /* a short line in style `style` */
    CLI_LEGEND_MARKER = 1, /* marker `shape` in colour `color` */
    CLI_LEGEND_SWATCH = 2  /* a filled square in colour `color` */
};

/* A legend entry; '\n' in the text starts a new line. */
struct cli_plot_legend {
    int kind;
    int style;
    int shape;
    const char *color;
    const char *text;
};

/* A chart: title and subtitle, 1 or 2 panels stacked (sharing the left and
 * right edges), a legend to the right of the first panel. */
struct cli_plot_chart {
    const char *title, *subtitle;
    const struct cli_plot_style *styles;
    size_t nstyles;
    const struct cli_plot_panel *panels;
    size_t npanels;
    const struct cli_plot_legend *legend;
    size_t nlegend;
};

/* Write the chart.  Returns 0, or -1 for bad input (no panel, a style index
 * out of range, no finite data in a panel without fixed ranges) or an
 * output error. */
int cli_plot_chart_svg(FILE *out, const struct cli_plot_chart *c);

#endif
