/* hunting command-line tool: plots as SVG.
 *
 * Everything is computed here: the data ranges, "nice" tick steps (1, 2, 2.5
 * or 5 times a power of ten, with a common power of ten moved into the axis
 * label for large or small values), the mapping to the page, polylines split
 * into runs of one style, markers, labels placed clear of each other, notes,
 * shaded grid cells and a legend.  The output is plain SVG 1.1 with numbers
 * printed in the C locale. */
#include "cli_plot.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_output.h"

/* Page layout (SVG user units = px). */
#define PAGE_W 840.0
#define PLOT_L 80.0
#define PLOT_R 620.0
#define PLOT_T 64.0
#define PANEL_H 384.0      /* default plot height: 64 .. 448 */
#define PANEL_BELOW 72.0   /* tick labels and the x label under a plot */
#define PANEL_GAP 24.0     /* and a little more before the next panel */
#define LEGEND_X 640.0
#define LEGEND_Y 84.0

#define COLOR_CYCLE "#1f5fbf"
#define COLOR_EQ "#000000"
#define COLOR_FOLD "#c0392b"
#define COLOR_OTHER "#1e8449"
#define DASH "7 5"

/* ------------------------------------------------------------ axes */

struct axis {
    double lo, hi;     /* mapped range */
    double t0, step;   /* first tick and tick step */
    int nticks, decimals;
    int exp10;         /* tick labels are value / 10^exp10 */
};

/* A plot rectangle on the page and the data ranges mapped onto it. */
struct frame {
    double l, r, t, b;
    struct axis x, y;
};

static double map_x(const struct frame *f, double x)
{
    return f->l + (x - f->x.lo) / (f->x.hi - f->x.lo) * (f->r - f->l);
}

static double map_y(const struct frame *f, double y)
{
    return f->b - (y - f->y.lo) / (f->y.hi - f->y.lo) * (f->b - f->t);
}

/* 1, 2, 2.5, 5 or 10 times a power of ten, about range / target. */
static double nice_step(double range, int target)
{
    double raw = range / target;
    double mag = pow(10.0, floor(log10(raw)));
    double f = raw / mag;
    double m = f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 2.5 ? 2.5 : f <= 5.0 ? 5.0 : 10.0;
    return m * mag;
}

/* Digits after the point needed to print multiples of step exactly. */
static int step_decimals(double step)
{
    int d;

    for (d = 0; d < 12; d++) {
        double s = step * pow(10.0, d);
        if (fabs(s - floor(s + 0.5)) <= 1e-6 * s) {
            return d;
        }
    }
    return 12;
}

/* Values of 1e4 and more, or below 1e-2, get a common power of ten (a
 * multiple of 3) in the axis label; then the decimals of the scaled step. */
static void axis_labels(struct axis *a)
{
    double m = fmax(fabs(a->lo), fabs(a->hi));

    a->exp10 = 0;
    if (m >= 1e4 || (m > 0 && m < 1e-2)) {
        a->exp10 = 3 * (int)floor(log10(m) / 3.0);
    }
    a->decimals = step_decimals(a->step / pow(10.0, a->exp10));
}

/* Axis over the data range [dmin, dmax]: ticks at multiples of a nice step
 * inside, range padded by pad (fraction) on both sides. */
static void make_axis(struct axis *a, double dmin, double dmax, double pad)
{
    double span = dmax - dmin;

    if (!(span > 1e-12 * (fabs(dmin) + fabs(dmax)) && span > 1e-300)) {
        double half = fabs(dmax) > 0 ? 0.005 * fabs(dmax) : 0.5;
        dmin -= half;
        dmax += half;
        span = dmax - dmin;
    }
    a->lo = dmin - pad * span;
    a->hi = dmax + pad * span;
    a->step = nice_step(a->hi - a->lo, 6);
    a->t0 = ceil(a->lo / a->step - 1e-9) * a->step;
    a->nticks = (int)floor((a->hi - a->t0) / a->step + 1e-9) + 1;
    axis_labels(a);
}

/* ------------------------------------------------------- primitives */

static void path_begin(FILE *out, const char *color, double width, int dashed, double x,
                       double y)
{
    fprintf(out, "<path fill=\"none\" stroke=\"%s\" stroke-width=\"%.1f\"%s%s%s "
                 "stroke-linejoin=\"round\" d=\"M%.2f %.2f",
            color, width, dashed ? " stroke-dasharray=\"" : "", dashed ? DASH : "",
            dashed ? "\"" : "", x, y);
}

static void path_end(FILE *out)
{
    fputs("\"/>\n", out);
}

/* Polyline writer that starts a new path whenever the style changes or the
 * line jumps. */
struct run {
    FILE *out;
    const struct cli_plot_style *styles;
    int open, style;
    double lastx, lasty;
};

static void run_segment(struct run *r, double x0, double y0, double x1, double y1, int style)
{
    if (!r->open || r->style != style || r->lastx != x0 || r->lasty != y0) {
        const struct cli_plot_style *s = &r->styles[style];
        if (r->open) {
            path_end(r->out);
        }
        path_begin(r->out, s->color, s->width, s->dashed, x0, y0);
        r->open = 1;
        r->style = style;
    }
    fprintf(r->out, " L%.2f %.2f", x1, y1);
    r->lastx = x1;
    r->lasty = y1;
}

static void run_end(struct run *r)
{
    if (r->open) {
        path_end(r->out);
        r->open = 0;
    }
}

/* Clip the segment (x0, y0)-(x1, y1) to the frame's rectangle (Liang-Barsky).
 * Returns 0 when nothing is left. */
static int clip_segment(const struct frame *f, double *x0, double *y0, double *x1, double *y1)
{
    double dx = *x1 - *x0, dy = *y1 - *y0, t0 = 0.0, t1 = 1.0;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {*x0 - f->l, f->r - *x0, *y0 - f->t, f->b - *y0};
    int k;

    for (k = 0; k < 4; k++) {
        if (p[k] == 0) {
            if (q[k] < 0) {
                return 0;
            }
        } else {
            double t = q[k] / p[k];
            if (p[k] < 0) {
                t0 = fmax(t0, t);
            } else {
                t1 = fmin(t1, t);
            }
        }
    }
    if (t0 > t1) {
        return 0;
    }
    if (t1 < 1.0) {
        *x1 = *x0 + t1 * dx;
        *y1 = *y0 + t1 * dy;
    }
    if (t0 > 0.0) {
        *x0 += t0 * dx;
        *y0 += t0 * dy;
    }
    return 1;
}

static void draw_shape(FILE *out, int shape, const char *color, double x, double y)
{
    switch (shape) {
    case CLI_SHAPE_SQUARE:
        fprintf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"9\" height=\"9\" fill=\"%s\"/>\n",
                x - 4.5, y - 4.5, color);
        break;
    case CLI_SHAPE_CIRCLE:
        fprintf(out, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"5\" fill=\"#ffffff\" stroke=\"%s\" "
                     "stroke-width=\"2\"/>\n", x, y, color);
        break;
    case CLI_SHAPE_DIAMOND:
        fprintf(out, "<path d=\"M%.2f %.2f L%.2f %.2f L%.2f %.2f L%.2f %.2f Z\" fill=\"%s\" "
                     "stroke=\"#ffffff\" stroke-width=\"1\"/>\n",
                x, y - 6.5, x + 6.5, y, x, y + 6.5, x - 6.5, y, color);
        break;
    case CLI_SHAPE_CROSS:
        fprintf(out, "<path d=\"M%.2f %.2f L%.2f %.2f M%.2f %.2f L%.2f %.2f\" fill=\"none\" "
                     "stroke=\"%s\" stroke-width=\"2.5\"/>\n",
                x - 5, y - 5, x + 5, y + 5, x - 5, y + 5, x + 5, y - 5, color);
        break;
    default:
        fprintf(out, "<path d=\"M%.2f %.2f L%.2f %.2f L%.2f %.2f Z\" fill=\"#ffffff\" "
                     "stroke=\"%s\" stroke-width=\"2\"/>\n",
                x, y - 6.0, x + 5.5, y + 4.0, x - 5.5, y + 4.0, color);
        break;
    }
}

static void text_open(FILE *out, double x, double y, const char *anchor, double size,
                      const char *color)
{
    fprintf(out, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"%s\" font-size=\"%.0f\"", x, y,
            anchor, size);
    if (color != NULL) {
        fprintf(out, " fill=\"%s\"", color);
    }
    fputc('>', out);
}

static void text_color(FILE *out, double x, double y, const char *anchor, double size,
                       const char *color, const char *s)
{
    text_open(out, x, y, anchor, size, color);
    cli_xml_text(out, s);
    fputs("</text>\n", out);
}

static void text(FILE *out, double x, double y, const char *anchor, double size, const char *s)
{
    text_color(out, x, y, anchor, size, NULL, s);
}

/* An axis label, with " (x10^e)" when the ticks are scaled. */
static void axis_label_text(FILE *out, const char *label, int exp10)
{
    cli_xml_text(out, label);
    if (exp10 != 0) {
        fprintf(out, " (\xc3\x97" "10<tspan dy=\"-6\" font-size=\"10\">%d</tspan>"
                     "<tspan dy=\"6\">)</tspan>", exp10);
    }
}

/* Grid (when grid != 0), ticks, tick labels, frame and axis labels.  With
 * nonneg_y, no ticks below y = 0 (amplitudes). */
static void draw_axes(FILE *out, const struct frame *f, const char *xlabel, const char *ylabel,
                      int grid, int nonneg_y)
{
    char buf[64];
    int k;

    for (k = 0; k < f->x.nticks; k++) {
        double t = f->x.t0 + k * f->x.step, px = map_x(f, t);
        double shown = fabs(t) < 0.5 * f->x.step ? 0.0 : t / pow(10.0, f->x.exp10);
        if (grid) {
            fprintf(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" "
                         "stroke=\"#e3e3e3\"/>\n", px, f->t, px, f->b);
        }
        fprintf(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#000000\"/>\n",
                px, f->b, px, f->b + 5.0);
        snprintf(buf, sizeof buf, "%.*f", f->x.decimals, shown);
        text(out, px, f->b + 20.0, "middle", 13, buf);
    }
    for (k = 0; k < f->y.nticks; k++) {
        double t = f->y.t0 + k * f->y.step, py = map_y(f, t);
        double shown = fabs(t) < 0.5 * f->y.step ? 0.0 : t / pow(10.0, f->y.exp10);
        if (nonneg_y && t < -0.5 * f->y.step) {
            continue;
        }
        if (grid) {
            fprintf(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" "
                         "stroke=\"#e3e3e3\"/>\n", f->l, py, f->r, py);
        }
        fprintf(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#000000\"/>\n",
                f->l - 5.0, py, f->l, py);
        snprintf(buf, sizeof buf, "%.*f", f->y.decimals, shown);
        text(out, f->l - 9.0, py + 4.5, "end", 13, buf);
    }
    fprintf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" "
                 "stroke=\"#000000\"/>\n", f->l, f->t, f->r - f->l, f->b - f->t);
    text_open(out, 0.5 * (f->l + f->r), f->b + 44.0, "middle", 14, NULL);
    axis_label_text(out, xlabel, f->x.exp10);
    fputs("</text>\n", out);
    fprintf(out, "<text x=\"0\" y=\"0\" text-anchor=\"middle\" font-size=\"14\" "
                 "transform=\"translate(%.2f %.2f) rotate(-90)\">", 24.0, 0.5 * (f->t + f->b));
    axis_label_text(out, ylabel, f->y.exp10);
    fputs("</text>\n", out);
}

static void svg_begin(FILE *out, double height, const char *title, const char *subtitle)
{
    fprintf(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                 "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%.0f\" "
                 "height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" font-family=\"Helvetica, Arial, "
                 "sans-serif\">\n<title>",
            PAGE_W, height, PAGE_W, height);
    cli_xml_text(out, title);
    fputs("</title>\n", out);
    fprintf(out, "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"#ffffff\"/>\n",
            PAGE_W, height);
    text(out, PLOT_L, 24.0, "start", 15, title);
    if (subtitle != NULL) {
        text(out, PLOT_L, 44.0, "start", 12, subtitle);
    }
}

/* ------------------------------------------------------------ labels */

struct box {
    double x0, y0, x1, y1;
};

static int overlaps(const struct box *a, const struct box *b)
{
    return a->x0 < b->x1 && b->x0 < a->x1 && a->y0 < b->y1 && b->y0 < a->y1;
}

/* A label to place next to a marker at page coordinates (px, py). */
struct label_req {
    double px, py;
    const char *text; /* "" or NULL: no label */
    const char *color;
};

/* Labels next to their markers, each at the first of a few positions around
 * the marker that stays inside the plot and clear of all the markers and of
 * the labels placed before it (text width estimated at 6.6 px a
 * character).  placed (room for 2 n boxes) receives the boxes of the markers
 * and labels; returns their number. */
static size_t draw_labels(FILE *out, const struct frame *f, const struct label_req *req, size_t n,
                          struct box *placed)
{
    static const struct {
        double dx, dy;
        int right; /* text to the right of the point */
    } cand[] = {{9, -9, 1},  {9, 19, 1},  {-9, -9, 0}, {-9, 19, 0},
                {9, -25, 1}, {9, 35, 1},  {-9, -25, 0}, {-9, 35, 0}};
    const size_t ncand = sizeof cand / sizeof cand[0];
    size_t i, j, k, nplaced = 0;

    for (i = 0; i < n; i++) { /* the markers themselves */
        struct box b = {req[i].px - 6.0, req[i].py - 6.0, req[i].px + 6.0, req[i].py + 6.0};
        placed[nplaced++] = b;
    }
    for (i = 0; i < n; i++) {
        double mx = req[i].px, my = req[i].py;
        double w;
        size_t best = 0;
        struct box b = {0, 0, 0, 0};

        if (req[i].text == NULL || req[i].text[0] == '\0') {
            continue;
        }
        w = 6.6 * (double)strlen(req[i].text);
        for (k = 0; k < ncand; k++) {
            double tx = mx + cand[k].dx, ty = my + cand[k].dy;
            int clear = 1;
            b.x0 = cand[k].right ? tx : tx - w;
            b.x1 = cand[k].right ? tx + w : tx;
            b.y0 = ty - 11.0;
            b.y1 = ty + 3.0;
            if (b.x0 < f->l + 2.0 || b.x1 > f->r - 2.0 || b.y0 < f->t + 2.0 ||
                b.y1 > f->b - 2.0) {
                continue;
            }
            for (j = 0; j < nplaced && clear; j++) {
                clear = !overlaps(&b, &placed[j]);
            }
            if (clear) {
                best = k;
                break;
            }
        }
        if (k == ncand) { /* nothing clear: the first position inside the plot */
            for (best = 0; best < ncand; best++) {
                double tx = mx + cand[best].dx;
                if ((cand[best].right ? tx + w : tx) <= f->r - 2.0 &&
                    (cand[best].right ? tx : tx - w) >= f->l + 2.0) {
                    break;
                }
            }
            if (best == ncand) {
                best = 0;
            }
        }
        b.x0 = cand[best].right ? mx + cand[best].dx : mx + cand[best].dx - w;
        b.x1 = b.x0 + w;
        b.y0 = my + cand[best].dy - 11.0;
        b.y1 = my + cand[best].dy + 3.0;
        placed[nplaced++] = b;
        text_color(out, mx + cand[best].dx, my + cand[best].dy, cand[best].right ? "start" : "end",
                   12, req[i].color, req[i].text);
    }
    return nplaced;
}

/* ------------------------------------------------------------ legend */

/* Legend entries from (x, y) down; text lines split at '\n'. */
static void draw_legend(FILE *out, const struct cli_plot_style *styles, size_t nstyles,
                        const struct cli_plot_legend *e, size_t n, double x, double y)
{
    size_t i;

    for (i = 0; i < n; i++) {
        const char *s = e[i].text != NULL ? e[i].text : "";
        const char *color = e[i].color != NULL ? e[i].color : COLOR_EQ;
        double ty = y + 4.5;

        switch (e[i].kind) {
        case CLI_LEGEND_LINE:
            if (e[i].style >= 0 && (size_t)e[i].style < nstyles) {
                const struct cli_plot_style *st = &styles[e[i].style];
                path_begin(out, st->color, st->width, st->dashed, x, y);
                fprintf(out, " L%.2f %.2f", x + 34.0, y);
                path_end(out);
            }
            break;
        case CLI_LEGEND_MARKER:
            draw_shape(out, e[i].shape, color, x + 17.0, y);
            break;
        default:
            fprintf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"22\" height=\"14\" fill=\"%s\" "
                         "stroke=\"#808080\" stroke-width=\"0.5\"/>\n", x + 6.0, y - 7.0, color);
            break;
        }
        for (;;) {
            const char *nl = strchr(s, '\n');
            char line[128];
            size_t len = nl != NULL ? (size_t)(nl - s) : strlen(s);
            if (len >= sizeof line) {
                len = sizeof line - 1;
            }
            memcpy(line, s, len);
            line[len] = '\0';
            text(out, x + 42.0, ty, "start", 13, line);
            if (nl == NULL) {
                break;
            }
            s = nl + 1;
            ty += 15.5;
            y += 15.5;
        }
        y += 22.0;
    }
}

/* ------------------------------------------------ bifurcation diagram */

struct vertex {
    double x, y;
    int is_point;
    size_t point; /* the branch point, or for a mark the point before it */
};

/* Styles of the diagram: index = stable. */
static const struct cli_plot_style bif_styles[] = {
    {COLOR_CYCLE, 2.0, 1}, /* unstable cycles */
    {COLOR_CYCLE, 2.0, 0}, /* stable cycles */
    {COLOR_EQ, 1.5, 0},    /* straight running, stable */
    {COLOR_EQ, 1.5, 1},    /* straight running, unstable */
};

static void draw_branch(FILE *out, const struct frame *f, const struct cli_bifurcation_plot *p)
{
    struct vertex *v = malloc((p->n + p->nmarks) * sizeof *v);
    struct run r = {out, bif_styles, 0, 0, 0.0, 0.0};
    size_t nv = 0, i, j;

    if (v == NULL || p->n == 0) {
        free(v);
        return;
    }
    for (i = 0; i < p->n; i++) {
        if (i > 0) {
            for (j = 0; j < p->nmarks; j++) {
                const struct cli_plot_mark *m = &p->marks[j];
                if (m->kind != CLI_MARK_HOPF && m->after == i) {
                    v[nv].x = map_x(f, m->x);
                    v[nv].y = map_y(f, m->y);
                    v[nv].is_point = 0;
                    v[nv].point = i - 1;
                    nv++;
                }
            }
        }
        v[nv].x = map_x(f, p->x[i]);
        v[nv].y = map_y(f, p->y[i]);
        v[nv].is_point = 1;
        v[nv].point = i;
        nv++;
    }
    for (i = 0; i + 1 < nv; i++) {
        const struct vertex *a = &v[i], *b = &v[i + 1];
        if (a->is_point && b->is_point) {
            int sa = p->stable[a->point] != 0, sb = p->stable[b->point] != 0;
            if (sa == sb) {
                run_segment(&r, a->x, a->y, b->x, b->y, sa);
            } else {
                /* The change is somewhere between: split half way. */
                double mx = 0.5 * (a->x + b->x), my = 0.5 * (a->y + b->y);
                run_segment(&r, a->x, a->y, mx, my, sa);
                run_segment(&r, mx, my, b->x, b->y, sb);
            }
        } else if (a->is_point) {
            run_segment(&r, a->x, a->y, b->x, b->y, p->stable[a->point] != 0);
        } else if (b->is_point) {
            run_segment(&r, a->x, a->y, b->x, b->y, p->stable[b->point] != 0);
        } else {
            run_segment(&r, a->x, a->y, b->x, b->y, p->stable[a->point] != 0);
        }
    }
    run_end(&r);
    free(v);
}

static int mark_shape(int kind)
{
    return kind == CLI_MARK_HOPF ? CLI_SHAPE_SQUARE
           : kind == CLI_MARK_FOLD ? CLI_SHAPE_CIRCLE
                                   : CLI_SHAPE_TRIANGLE;
}

static const char *mark_color(int kind)
{
    return kind == CLI_MARK_HOPF ? COLOR_EQ : kind == CLI_MARK_FOLD ? COLOR_FOLD : COLOR_OTHER;
}

int cli_plot_bifurcation_svg(FILE *out, const struct cli_bifurcation_plot *p)
{
    struct cli_plot_legend legend[7] = {
        {CLI_LEGEND_LINE, 1, 0, NULL, "stable cycles"},
        {CLI_LEGEND_LINE, 0, 0, NULL, "unstable cycles"},
        {CLI_LEGEND_LINE, 2, 0, NULL, "straight running,\nstable"},
        {CLI_LEGEND_LINE, 3, 0, NULL, "straight running,\nunstable"},
        {CLI_LEGEND_MARKER, 0, CLI_SHAPE_SQUARE, COLOR_EQ, "Hopf point"},
        {CLI_LEGEND_MARKER, 0, CLI_SHAPE_CIRCLE, COLOR_FOLD, "fold of cycles"},
        {CLI_LEGEND_MARKER, 0, CLI_SHAPE_TRIANGLE, COLOR_OTHER, "PD / NS point"},
    };
    struct frame f;
    struct label_req *req;
    struct box *placed;
    double xmin = p->eq_x, xmax = p->eq_x, ymax = 0.0, px;
    size_t i, nlegend = 5;
    int have_fold = 0, have_other = 0;

    if (!isfinite(p->eq_x)) {
        return -1;
    }
    for (i = 0; i < p->n; i++) {
        if (!isfinite(p->x[i]) || !isfinite(p->y[i])) {
            return -1;
        }
        xmin = fmin(xmin, p->x[i]);
        xmax = fmax(xmax, p->x[i]);
        ymax = fmax(ymax, p->y[i]);
    }
    for (i = 0; i < p->nmarks; i++) {
        if (!isfinite(p->marks[i].x) || !isfinite(p->marks[i].y)) {
            return -1;
        }
        xmin = fmin(xmin, p->marks[i].x);
        xmax = fmax(xmax, p->marks[i].x);
        ymax = fmax(ymax, p->marks[i].y);
        have_fold |= p->marks[i].kind == CLI_MARK_FOLD;
        have_other |= p->marks[i].kind == CLI_MARK_OTHER;
    }
    if (!(ymax > 0)) {
        ymax = 1.0;
    }
    f.l = PLOT_L;
    f.r = PLOT_R;
    f.t = PLOT_T;
    f.b = PLOT_T + PANEL_H;
    make_axis(&f.x, xmin, xmax, 0.04);
    /* y: amplitudes from 0; a little room below the equilibrium line. */
    f.y.hi = ymax * 1.06;
    f.y.lo = -0.04 * f.y.hi;
    f.y.step = nice_step(f.y.hi, 6);
    f.y.t0 = 0.0;
    f.y.nticks = (int)floor(f.y.hi / f.y.step + 1e-9) + 1;
    axis_labels(&f.y);

    svg_begin(out, f.b + PANEL_BELOW, p->title, p->subtitle);
    draw_axes(out, &f, p->xlabel, p->ylabel, 1, 1);

    /* Straight running: amplitude 0, its stability changes at the Hopf point. */
    px = map_x(&f, p->eq_x);
    path_begin(out, COLOR_EQ, 1.5, !p->eq_stable_below, f.l, map_y(&f, 0.0));
    fprintf(out, " L%.2f %.2f", px, map_y(&f, 0.0));
    path_end(out);
    path_begin(out, COLOR_EQ, 1.5, !p->eq_stable_above, px, map_y(&f, 0.0));
    fprintf(out, " L%.2f %.2f", f.r, map_y(&f, 0.0));
    path_end(out);

    draw_branch(out, &f, p);

    req = calloc(p->nmarks + 1, sizeof *req);
    placed = calloc(2 * p->nmarks + 1, sizeof *placed);
    if (req == NULL || placed == NULL) {
        free(req);
        free(placed);
        return -1;
    }
    for (i = 0; i < p->nmarks; i++) {
        const struct cli_plot_mark *m = &p->marks[i];
        req[i].px = map_x(&f, m->x);
        req[i].py = map_y(&f, m->y);
        req[i].text = m->label;
        draw_shape(out, mark_shape(m->kind), mark_color(m->kind), req[i].px, req[i].py);
    }
    draw_labels(out, &f, req, p->nmarks, placed);
    free(req);
    free(placed);
    if (!have_fold) {
        legend[5] = legend[6];
    }
    nlegend += (size_t)have_fold + (size_t)have_other;
    draw_legend(out, bif_styles, sizeof bif_styles / sizeof bif_styles[0], legend, nlegend,
                LEGEND_X, LEGEND_Y);
    fputs("</svg>\n", out);
    return ferror(out) ? -1 : 0;
}

/* ------------------------------------------------------ general chart */

/* Edges of the cells along one axis: edge[k], k = 0..n. */
static void cell_edges(const double *v, size_t n, double lo, double hi, double *edge)
{
    size_t k;

    if (n == 1) {
        /* the one point stands for the whole range when there is one */
        double half = fabs(v[0]) > 0 ? 0.1 * fabs(v[0]) : 1.0;
        edge[0] = hi > lo ? lo : v[0] - half;
        edge[1] = hi > lo ? hi : v[0] + half;
        return;
    }
    for (k = 1; k < n; k++) {
        edge[k] = 0.5 * (v[k - 1] + v[k]);
    }
    edge[0] = v[0] - (edge[1] - v[0]);
    edge[n] = v[n - 1] + (v[n - 1] - edge[n - 1]);
}

/* Data ranges of a panel; returns -1 when there is nothing finite. */
static int panel_ranges(const struct cli_plot_panel *pn, double *xr, double *yr)
{
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    size_t i, k;

    for (k = 0; k < pn->nseries; k++) {
        const struct cli_plot_series *s = &pn->series[k];
        for (i = 0; i < s->n; i++) {
            if (isfinite(s->x[i]) && isfinite(s->y[i])) {
                xmin = fmin(xmin, s->x[i]);
                xmax = fmax(xmax, s->x[i]);
                ymin = fmin(ymin, s->y[i]);
                ymax = fmax(ymax, s->y[i]);
            }
        }
    }
    for (i = 0; i < pn->nmarkers; i++) {
        if (isfinite(pn->markers[i].x) && isfinite(pn->markers[i].y)) {
            xmin = fmin(xmin, pn->markers[i].x);
            xmax = fmax(xmax, pn->markers[i].x);
            ymin = fmin(ymin, pn->markers[i].y);
            ymax = fmax(ymax, pn->markers[i].y);
        }
    }
    xr[0] = xmin;
    xr[1] = xmax;
    yr[0] = ymin;
    yr[1] = ymax;
    return (isfinite(xmin) || pn->fix_x) && (isfinite(ymin) || pn->fix_y) ? 0 : -1;
}

static void draw_cells(FILE *out, const struct frame *f, const struct cli_plot_cells *c,
                       const double *ex, const double *ey)
{
    size_t i, j;

    for (j = 0; j < c->ny; j++) {
        double y0 = map_y(f, ey[j + 1]), y1 = map_y(f, ey[j]);
        for (i = 0; i < c->nx;) {
            int cls = c->cls[i + c->nx * j];
            size_t e = i + 1;
            while (e < c->nx && c->cls[e + c->nx * j] == cls) {
                e++;
            }
            if (cls >= 0 && (size_t)cls < c->ncolors) {
                double x0 = map_x(f, ex[i]), x1 = map_x(f, ex[e]);
                /* a hair wider so that neighbouring cells leave no seam */
                fprintf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
                             "fill=\"%s\" shape-rendering=\"crispEdges\"/>\n", x0, y0,
                        x1 - x0 + 0.3, y1 - y0 + 0.3,
                        c->colors[cls]);
            }
            i = e;
        }
    }
}

/* The box of a 13 px note (6.9 px a character) at (x, y) with its anchor. */
static void note_box(struct box *b, double x, double y, const char *anchor, const char *s)
{
    double w = 6.9 * (double)strlen(s);
    double x0 = strcmp(anchor, "start") == 0 ? x : strcmp(anchor, "end") == 0 ? x - w : x - 0.5 * w;
    b->x0 = x0 - 2.0;
    b->x1 = x0 + w + 2.0;
    b->y0 = y - 12.0;
    b->y1 = y + 4.0;
}

static int box_hits_boxes(const struct box *b, const struct box *others, size_t n)
{
    size_t i;

    for (i = 0; i < n; i++) {
        if (overlaps(b, &others[i])) {
            return 1;
        }
    }
    return 0;
}

/* Does any line of the panel cross box b (page coordinates)? */
static int box_hits_lines(const struct frame *f, const struct cli_plot_panel *pn,
                          const struct box *b)
{
    struct frame bf = *f;
    size_t i, k;

    bf.l = b->x0;
    bf.r = b->x1;
    bf.t = b->y0;
    bf.b = b->y1;
    for (k = 0; k < pn->nseries; k++) {
        const struct cli_plot_series *s = &pn->series[k];
        for (i = 0; i + 1 < s->n; i++) {
            double x0 = map_x(f, s->x[i]), y0 = map_y(f, s->y[i]);
            double x1 = map_x(f, s->x[i + 1]), y1 = map_y(f, s->y[i + 1]);
            if (isfinite(x0) && isfinite(y0) && isfinite(x1) && isfinite(y1) &&
                clip_segment(&bf, &x0, &y0, &x1, &y1)) {
                return 1;
            }
        }
    }
    return 0;
}

static int draw_panel(FILE *out, const struct cli_plot_chart *c, size_t ip, double top)
{
    const struct cli_plot_panel *pn = &c->panels[ip];
    const struct cli_plot_cells *cells = pn->cells;
    struct frame f;
    struct label_req *req = NULL;
    struct box *notes;
    double xr[2], yr[2], *ex = NULL, *ey = NULL;
    size_t i, k, nnotes = 0;
    int rc = 0;

    if (panel_ranges(pn, xr, yr) != 0 && cells == NULL) {
        return -1;
    }
    f.l = PLOT_L;
    f.r = PLOT_R;
    f.t = top;
    f.b = top + (pn->height > 0 ? pn->height : PANEL_H);
    if (cells != NULL) {
        if (cells->nx == 0 || cells->ny == 0) {
            return -1;
        }
        ex = malloc((cells->nx + 1) * sizeof *ex);
        ey = malloc((cells->ny + 1) * sizeof *ey);
        if (ex == NULL || ey == NULL) {
            free(ex);
            free(ey);
            return -1;
        }
        cell_edges(cells->x, cells->nx, pn->fix_x ? pn->xmin : 0, pn->fix_x ? pn->xmax : 0, ex);
        cell_edges(cells->y, cells->ny, pn->fix_y ? pn->ymin : 0, pn->fix_y ? pn->ymax : 0, ey);
        make_axis(&f.x, ex[0], ex[cells->nx], 0.0);
        make_axis(&f.y, ey[0], ey[cells->ny], 0.0);
    } else {
        if (pn->fix_x) {
            make_axis(&f.x, pn->xmin, pn->xmax, 0.0);
        } else {
            make_axis(&f.x, xr[0], xr[1], 0.04);
        }
        if (pn->fix_y) {
            make_axis(&f.y, pn->ymin, pn->ymax, 0.0);
        } else {
            make_axis(&f.y, yr[0], yr[1], 0.04);
        }
    }

    if (cells != NULL) {
        draw_cells(out, &f, cells, ex, ey);
    }
    draw_axes(out, &f, pn->xlabel, pn->ylabel, cells == NULL, 0);

    /* lines, clipped to the plot rectangle */
    for (k = 0; k < pn->nseries; k++) {
        const struct cli_plot_series *s = &pn->series[k];
        struct run r = {out, c->styles, 0, 0, 0.0, 0.0};
        for (i = 0; i + 1 < s->n; i++) {
            int st = s->segment_style != NULL ? s->segment_style[i] : s->style;
            if (st < 0) {
                continue;
            }
            if ((size_t)st >= c->nstyles) {
                rc = -1;
                break;
            }
            if (!isfinite(s->x[i]) || !isfinite(s->y[i]) || !isfinite(s->x[i + 1]) ||
                !isfinite(s->y[i + 1])) {
                continue;
            }
            {
                double x0 = map_x(&f, s->x[i]), y0 = map_y(&f, s->y[i]);
                double x1 = map_x(&f, s->x[i + 1]), y1 = map_y(&f, s->y[i + 1]);
                if (clip_segment(&f, &x0, &y0, &x1, &y1)) {
                    run_segment(&r, x0, y0, x1, y1, st);
                }
            }
        }
        run_end(&r);
    }

    req = calloc(pn->nmarkers + 1, sizeof *req);
    /* room for the markers, their labels and the notes */
    notes = calloc(2 * pn->nmarkers + pn->nnotes + 1, sizeof *notes);
    if (req == NULL || notes == NULL) {
        rc = -1;
    } else {
        size_t nreq = 0;
        for (i = 0; i < pn->nmarkers; i++) {
            const struct cli_plot_marker *m = &pn->markers[i];
            double px = map_x(&f, m->x), py = map_y(&f, m->y);
            if (!isfinite(px) || !isfinite(py) || px < f.l - 1 || px > f.r + 1 || py < f.t - 1 ||
                py > f.b + 1) {
                continue;
            }
            draw_shape(out, m->shape, m->color != NULL ? m->color : COLOR_EQ, px, py);
            req[nreq].px = px;
            req[nreq].py = py;
            req[nreq].text = m->label;
            req[nreq].color = NULL;
            nreq++;
        }
        nnotes = draw_labels(out, &f, req, nreq, notes);
    }
    for (i = 0; i < pn->nnotes && notes != NULL; i++) {
        const struct cli_plot_note *nt = &pn->notes[i];
        const char *anchor = nt->anchor != NULL ? nt->anchor : "middle";
        double x0 = map_x(&f, nt->x), y0 = map_y(&f, nt->y), px = x0 + nt->dx, py = y0 + nt->dy;
        double scale;
        if (!isfinite(px) || !isfinite(py)) {
            continue;
        }
        for (scale = 1.0; nt->avoid_lines && scale <= 8.0; scale += 0.25) {
            px = x0 + scale * nt->dx;
            py = y0 + scale * nt->dy;
            note_box(&notes[nnotes], px, py, anchor, nt->text);
            if (!box_hits_lines(&f, pn, &notes[nnotes]) &&
                !box_hits_boxes(&notes[nnotes], notes, nnotes)) {
                break;
            }
        }
        if (scale > 8.0) { /* nothing clear: where it was asked to be */
            px = x0 + nt->dx;
            py = y0 + nt->dy;
        }
        note_box(&notes[nnotes++], px, py, anchor, nt->text);
        text_color(out, px, py, anchor, 13, nt->color, nt->text);
    }
    free(notes);
    free(req);
    free(ex);
    free(ey);
    return rc;
}

int cli_plot_chart_svg(FILE *out, const struct cli_plot_chart *c)
{
    double height = PLOT_T, top = PLOT_T;
    size_t ip;

    if (c->npanels == 0 || c->panels == NULL) {
        return -1;
    }
    for (ip = 0; ip < c->npanels; ip++) {
        double h = c->panels[ip].height > 0 ? c->panels[ip].height : PANEL_H;
        height += h + PANEL_BELOW + (ip + 1 < c->npanels ? PANEL_GAP : 0.0);
    }
    svg_begin(out, height, c->title, c->subtitle);
    for (ip = 0; ip < c->npanels; ip++) {
        double h = c->panels[ip].height > 0 ? c->panels[ip].height : PANEL_H;
        if (draw_panel(out, c, ip, top) != 0) {
            fputs("</svg>\n", out);
            return -1;
        }
        top += h + PANEL_BELOW + PANEL_GAP;
    }
    draw_legend(out, c->styles, c->nstyles, c->legend, c->nlegend, LEGEND_X, LEGEND_Y);
    fputs("</svg>\n", out);
    return ferror(out) ? -1 : 0;
}
