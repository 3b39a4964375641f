/* hunting command-line tool: bifurcation diagram as SVG.
 *
 * Everything is computed here: the data ranges, "nice" tick steps (1, 2, 2.5
 * or 5 times a power of ten), the mapping to the page, the branch split into
 * solid (stable) and dashed (unstable) runs, markers and a legend.  The
 * output is plain SVG 1.1 with numbers printed in the C locale. */
#include "cli_plot.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_output.h"

/* Page layout (SVG user units = px). */
#define PAGE_W 840.0
#define PAGE_H 520.0
#define PLOT_L 80.0
#define PLOT_R 620.0
#define PLOT_T 64.0
#define PLOT_B 448.0
#define LEGEND_X 640.0
#define LEGEND_Y 84.0

#define COLOR_CYCLE "#1f5fbf"
#define COLOR_EQ "#000000"
#define COLOR_FOLD "#c0392b"
#define COLOR_OTHER "#1e8449"
#define DASH "7 5"

struct axis {
    double lo, hi;     /* mapped range */
    double t0, step;   /* first tick and tick step */
    int nticks, decimals;
};

struct frame {
    struct axis x, y;
};

static double map_x(const struct frame *f, double x)
{
    return PLOT_L + (x - f->x.lo) / (f->x.hi - f->x.lo) * (PLOT_R - PLOT_L);
}

static double map_y(const struct frame *f, double y)
{
    return PLOT_B - (y - f->y.lo) / (f->y.hi - f->y.lo) * (PLOT_B - PLOT_T);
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
    a->decimals = step_decimals(a->step);
}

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

/* Polyline writer that starts a new path whenever the style changes. */
struct run {
    FILE *out;
    int open, style;
    double lastx, lasty;
};

static void run_segment(struct run *r, double x0, double y0, double x1, double y1, int stable)
{
    if (!r->open || r->style != stable || r->lastx != x0 || r->lasty != y0) {
        if (r->open) {
            path_end(r->out);
        }
        path_begin(r->out, COLOR_CYCLE, 2.0, !stable, x0, y0);
        r->open = 1;
        r->style = stable;
    }
    fprintf(r->out, " L%.2f %.2f", x1, y1);
    r->lastx = x1;
    r->lasty = y1;
}

struct vertex {
    double x, y;
    int is_point;
    size_t point; /* the branch point, or for a mark the point before it */
};

static void draw_branch(FILE *out, const struct frame *f, const struct cli_bifurcation_plot *p)
{
    struct vertex *v = malloc((p->n + p->nmarks) * sizeof *v);
    struct run r = {out, 0, 0, 0.0, 0.0};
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
    if (nv == 1) {
        /* Only the Hopf point: nothing to join. */
        free(v);
        return;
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
    if (r.open) {
        path_end(out);
    }
    free(v);
}

static void draw_marker(FILE *out, int kind, double x, double y)
{
    switch (kind) {
    case CLI_MARK_HOPF:
        fprintf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"9\" height=\"9\" fill=\"%s\"/>\n",
                x - 4.5, y - 4.5, COLOR_EQ);
        break;
    case CLI_MARK_FOLD:
        fprintf(out, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"5\" fill=\"#ffffff\" stroke=\"%s\" "
                     "stroke-width=\"2\"/>\n", x, y, COLOR_FOLD);
        break;
    default:
        fprintf(out, "<path d=\"M%.2f %.2f L%.2f %.2f L%.2f %.2f Z\" fill=\"#ffffff\" "
                     "stroke=\"%s\" stroke-width=\"2\"/>\n",
                x, y - 6.0, x + 5.5, y + 4.0, x - 5.5, y + 4.0, COLOR_OTHER);
        break;
    }
}

static void text(FILE *out, double x, double y, const char *anchor, double size, const char *s)
{
    fprintf(out, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"%s\" font-size=\"%.0f\">", x, y,
            anchor, size);
    cli_xml_text(out, s);
    fputs("</text>\n", out);
}

static void draw_axes(FILE *out, const struct frame *f, const char *xlabel, const char *ylabel)
{
    char buf[64];
    int k;

    /* Grid and ticks. */
    for (k = 0; k < f->x.nticks; k++) {
        double t = f->x.t0 + k * f->x.step, px = map_x(f, t);
        fprintf(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#e3e3e3\"/>\n",
                px, PLOT_T, px, PLOT_B);
        fprintf(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#000000\"/>\n",
                px, PLOT_B, px, PLOT_B + 5.0);
        snprintf(buf, sizeof buf, "%.*f", f->x.decimals, fabs(t) < 0.5 * f->x.step ? 0.0 : t);
        text(out, px, PLOT_B + 20.0, "middle", 13, buf);
    }
    for (k = 0; k < f->y.nticks; k++) {
        double t = f->y.t0 + k * f->y.step, py = map_y(f, t);
        if (t < -0.5 * f->y.step) {
            continue; /* no negative amplitudes */
        }
        fprintf(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#e3e3e3\"/>\n",
                PLOT_L, py, PLOT_R, py);
        fprintf(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#000000\"/>\n",
                PLOT_L - 5.0, py, PLOT_L, py);
        snprintf(buf, sizeof buf, "%.*f", f->y.decimals, fabs(t) < 0.5 * f->y.step ? 0.0 : t);
        text(out, PLOT_L - 9.0, py + 4.5, "end", 13, buf);
    }
    fprintf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" "
                 "stroke=\"#000000\"/>\n", PLOT_L, PLOT_T, PLOT_R - PLOT_L, PLOT_B - PLOT_T);
    text(out, 0.5 * (PLOT_L + PLOT_R), PLOT_B + 44.0, "middle", 14, xlabel);
    fprintf(out, "<text x=\"0\" y=\"0\" text-anchor=\"middle\" font-size=\"14\" "
                 "transform=\"translate(%.2f %.2f) rotate(-90)\">", 24.0, 0.5 * (PLOT_T + PLOT_B));
    cli_xml_text(out, ylabel);
    fputs("</text>\n", out);
}

static void draw_legend(FILE *out, const struct cli_bifurcation_plot *p)
{
    double y = LEGEND_Y;
    int have_fold = 0, have_other = 0;
    size_t j;

    for (j = 0; j < p->nmarks; j++) {
        have_fold |= p->marks[j].kind == CLI_MARK_FOLD;
        have_other |= p->marks[j].kind == CLI_MARK_OTHER;
    }
    path_begin(out, COLOR_CYCLE, 2.0, 0, LEGEND_X, y);
    fprintf(out, " L%.2f %.2f", LEGEND_X + 34.0, y);
    path_end(out);
    text(out, LEGEND_X + 42.0, y + 4.5, "start", 13, "stable cycles");
    y += 22.0;
    path_begin(out, COLOR_CYCLE, 2.0, 1, LEGEND_X, y);
    fprintf(out, " L%.2f %.2f", LEGEND_X + 34.0, y);
    path_end(out);
    text(out, LEGEND_X + 42.0, y + 4.5, "start", 13, "unstable cycles");
    y += 22.0;
    path_begin(out, COLOR_EQ, 1.5, 0, LEGEND_X, y);
    fprintf(out, " L%.2f %.2f", LEGEND_X + 34.0, y);
    path_end(out);
    text(out, LEGEND_X + 42.0, y + 4.5, "start", 13, "straight running,");
    text(out, LEGEND_X + 42.0, y + 20.0, "start", 13, "stable");
    y += 38.0;
    path_begin(out, COLOR_EQ, 1.5, 1, LEGEND_X, y);
    fprintf(out, " L%.2f %.2f", LEGEND_X + 34.0, y);
    path_end(out);
    text(out, LEGEND_X + 42.0, y + 4.5, "start", 13, "straight running,");
    text(out, LEGEND_X + 42.0, y + 20.0, "start", 13, "unstable");
    y += 40.0;
    draw_marker(out, CLI_MARK_HOPF, LEGEND_X + 17.0, y);
    text(out, LEGEND_X + 42.0, y + 4.5, "start", 13, "Hopf point");
    if (have_fold) {
        y += 22.0;
        draw_marker(out, CLI_MARK_FOLD, LEGEND_X + 17.0, y);
        text(out, LEGEND_X + 42.0, y + 4.5, "start", 13, "fold of cycles");
    }
    if (have_other) {
        y += 22.0;
        draw_marker(out, CLI_MARK_OTHER, LEGEND_X + 17.0, y);
        text(out, LEGEND_X + 42.0, y + 4.5, "start", 13, "PD / NS point");
    }
}

struct box {
    double x0, y0, x1, y1;
};

static int overlaps(const struct box *a, const struct box *b)
{
    return a->x0 < b->x1 && b->x0 < a->x1 && a->y0 < b->y1 && b->y0 < a->y1;
}

/* Labels next to their markers, each at the first of a few positions around
 * the marker that stays inside the plot and clear of the markers and of the
 * labels placed before it (text width estimated at 6.6 px a character). */
static void draw_labels(FILE *out, const struct frame *f, const struct cli_bifurcation_plot *p)
{
    static const struct {
        double dx, dy;
        int right; /* text to the right of the point */
    } cand[] = {{9, -9, 1},  {9, 19, 1},  {-9, -9, 0}, {-9, 19, 0},
                {9, -25, 1}, {9, 35, 1},  {-9, -25, 0}, {-9, 35, 0}};
    const size_t ncand = sizeof cand / sizeof cand[0];
    struct box *placed = malloc((2 * p->nmarks + 1) * sizeof *placed);
    size_t i, j, k, nplaced = 0;

    if (placed == NULL) {
        return;
    }
    for (i = 0; i < p->nmarks; i++) { /* the markers themselves */
        double mx = map_x(f, p->marks[i].x), my = map_y(f, p->marks[i].y);
        struct box b = {mx - 6.0, my - 6.0, mx + 6.0, my + 6.0};
        placed[nplaced++] = b;
    }
    for (i = 0; i < p->nmarks; i++) {
        const struct cli_plot_mark *m = &p->marks[i];
        double mx = map_x(f, m->x), my = map_y(f, m->y);
        double w = 6.6 * (double)strlen(m->label);
        size_t best = 0;
        struct box b = {0, 0, 0, 0};

        if (m->label[0] == '\0') {
            continue;
        }
        for (k = 0; k < ncand; k++) {
            double tx = mx + cand[k].dx, ty = my + cand[k].dy;
            int clear = 1;
            b.x0 = cand[k].right ? tx : tx - w;
            b.x1 = cand[k].right ? tx + w : tx;
            b.y0 = ty - 11.0;
            b.y1 = ty + 3.0;
            if (b.x0 < PLOT_L + 2.0 || b.x1 > PLOT_R - 2.0 || b.y0 < PLOT_T + 2.0 ||
                b.y1 > PLOT_B - 2.0) {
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
                if ((cand[best].right ? tx + w : tx) <= PLOT_R - 2.0 &&
                    (cand[best].right ? tx : tx - w) >= PLOT_L + 2.0) {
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
        text(out, mx + cand[best].dx, my + cand[best].dy, cand[best].right ? "start" : "end", 12,
             m->label);
    }
    free(placed);
}

int cli_plot_bifurcation_svg(FILE *out, const struct cli_bifurcation_plot *p)
{
    struct frame f;
    double xmin = p->eq_x, xmax = p->eq_x, ymax = 0.0, px;
    size_t i;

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
    }
    if (!(ymax > 0)) {
        ymax = 1.0;
    }
    make_axis(&f.x, xmin, xmax, 0.04);
    /* y: amplitudes from 0; a little room below the equilibrium line. */
    f.y.hi = ymax * 1.06;
    f.y.lo = -0.04 * f.y.hi;
    f.y.step = nice_step(f.y.hi, 6);
    f.y.t0 = 0.0;
    f.y.nticks = (int)floor(f.y.hi / f.y.step + 1e-9) + 1;
    f.y.decimals = step_decimals(f.y.step);

    fprintf(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                 "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%.0f\" "
                 "height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" font-family=\"Helvetica, Arial, "
                 "sans-serif\">\n<title>",
            PAGE_W, PAGE_H, PAGE_W, PAGE_H);
    cli_xml_text(out, p->title);
    fputs("</title>\n", out);
    fprintf(out, "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"#ffffff\"/>\n",
            PAGE_W, PAGE_H);
    text(out, PLOT_L, 24.0, "start", 15, p->title);
    if (p->subtitle != NULL) {
        text(out, PLOT_L, 44.0, "start", 12, p->subtitle);
    }
    draw_axes(out, &f, p->xlabel, p->ylabel);

    /* Straight running: amplitude 0, its stability changes at the Hopf point. */
    px = map_x(&f, p->eq_x);
    path_begin(out, COLOR_EQ, 1.5, !p->eq_stable_below, PLOT_L, map_y(&f, 0.0));
    fprintf(out, " L%.2f %.2f", px, map_y(&f, 0.0));
    path_end(out);
    path_begin(out, COLOR_EQ, 1.5, !p->eq_stable_above, px, map_y(&f, 0.0));
    fprintf(out, " L%.2f %.2f", PLOT_R, map_y(&f, 0.0));
    path_end(out);

    draw_branch(out, &f, p);

    for (i = 0; i < p->nmarks; i++) {
        const struct cli_plot_mark *m = &p->marks[i];
        draw_marker(out, m->kind, map_x(&f, m->x), map_y(&f, m->y));
    }
    draw_labels(out, &f, p);
    draw_legend(out, p);
    fputs("</svg>\n", out);
    return ferror(out) ? -1 : 0;
}
