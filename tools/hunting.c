/* hunting: command-line front end of libhunting.
 *
 *   hunting hopf [model options] [--vmin V] [--vmax V] [--format F]
 *   hunting eig --speed V [model options] [--format F]
 *   hunting cycles [model options] [--vmin V] [--vmax V] [--max-amplitude MM]
 *                  [--format F] [--plot FILE.svg]
 *   hunting simulate --speed V [model options] [--y0 MM] [--psi0 MRAD]
 *                  [--t1 S] [--rtol R] [--samples N] [--format F]
 *   hunting hopf-curve --param P --from A --to B [--scale S] [model options]
 *                  [--vmin V] [--vmax V] [--format F] [--plot FILE.svg]
 *   hunting critical-line --params P1,P2 [--range1 A:B] [--range2 C:D]
 *                  [--from V] [model options] [--vmin V] [--vmax V]
 *                  [--format F] [--plot FILE.svg]
 *   hunting map --params P1,P2 [--range1 A:B] [--range2 C:D] [--grid NxM]
 *                  [--threads T] [--critical-line] [model options]
 *                  [--vmin V] [--vmax V] [--format F] [--plot FILE.svg]
 *   hunting --version | --help
 *
 * Exit status: 0 success, 1 a library analysis failed, 2 a usage or input
 * error (bad option, bad number, unknown name, file that cannot be loaded). */
#include <hunting/hunting.h>

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_output.h"
#include "cli_plot.h"

#define CLI_EXIT_OK 0
#define CLI_EXIT_NUMERIC 1
#define CLI_EXIT_USAGE 2

#define CLI_DEFAULT_PRESET "lma-100k"
#define CLI_DEFAULT_FLANGE "exponential"
#define CLI_DEFAULT_VMIN 5.0
#define CLI_DEFAULT_VMAX 200.0
#define CLI_DEFAULT_VMAX_TWOPAR 300.0 /* generalised Hopf speeds can be high */
#define CLI_HOPF_CURVE_SPEED_SCALE 10.0 /* arclength metric of the speed [m/s] */
#define CLI_DEFAULT_GRID 24
#define CLI_MAX_GRID 10000.0
#define CLI_MAX_GRID_POINTS 4000000.0
#define CLI_MAX_THREADS 256.0
#define CLI_NAME_SIZE 32
#define CLI_DEFAULT_MAX_AMPLITUDE_MM 15.0
#define CLI_DEFAULT_Y0_MM 1.0
#define CLI_DEFAULT_T1 5.0
#define CLI_DEFAULT_RTOL 1e-8
#define CLI_SIMULATE_ATOL 1e-12
#define CLI_DEFAULT_SAMPLES 1000
#define CLI_MAX_SAMPLES 10000000.0

static const double cli_pi = 3.14159265358979323846;

enum cli_command {
    CMD_HOPF, CMD_EIG, CMD_CYCLES, CMD_SIMULATE, CMD_HOPF_CURVE, CMD_CRITICAL_LINE, CMD_MAP
};
enum cli_format { FMT_TEXT, FMT_JSON, FMT_CSV };
enum cli_conicity { CON_PRESET, CON_CONSTANT, CON_TABLE, CON_GAUSSIAN };

/* One --set NAME=VALUE, parsed. */
struct cli_set {
    char name[32];
    double value;
    const char *text; /* the NAME=VALUE argument as given, for messages */
};

struct cli_options {
    enum cli_command command;
    const char *command_name;
    enum cli_conicity con_kind;
    const char *con_arg;    /* preset name, constant text or file path */
    const char *con_option; /* "--preset" or "--conicity", for messages */
    int con_given;
    double con_value;       /* the constant of constant:VALUE */
    const char *flange;
    struct cli_set *sets;
    size_t nsets;
    double vmin, vmax, speed;
    int speed_given;
    enum cli_format format;
    double max_amplitude_mm; /* cycles */
    const char *plot;        /* cycles: SVG output file, or NULL */
    double y0_mm, psi0_mrad, t1, rtol; /* simulate */
    size_t samples;
    /* two-parameter commands */
    const char *param;                   /* hopf-curve --param */
    double from, to, scale;              /* hopf-curve --from/--to/--scale, critical-line --from */
    int from_given, to_given, scale_given;
    int nparams;                         /* names given with --params */
    char params[2][CLI_NAME_SIZE];       /* --params P1,P2 */
    double range[2][2];                  /* --range1, --range2 */
    int range_given[2];
    size_t grid[2];                      /* map --grid NxM */
    size_t threads;                      /* map --threads */
    int critical_line;                   /* map --critical-line */
};

/* ------------------------------------------------------------------ help */

static void print_presets(FILE *out)
{
    size_t i, n = hunting_conicity_preset_count();

    for (i = 0; i < n; i++) {
        const char *name = hunting_conicity_preset_name(i);
        fprintf(out, "%s%s", i > 0 ? ", " : "", name != NULL ? name : "?");
    }
}

static void print_model_help(FILE *out)
{
    fputs("Model options:\n"
          "  --preset NAME             conicity preset: ", out);
    print_presets(out);
    fputs("\n"
          "                            (default when no conicity is given: " CLI_DEFAULT_PRESET ")\n"
          "  --conicity constant:LAM   constant equivalent conicity LAM >= 0\n"
          "  --conicity table:FILE     natural cubic spline through a two-column table\n"
          "                            \"y_mm,lambda\" (y in mm, linear extrapolation)\n"
          "  --conicity gaussian:FILE  Gaussian sum, one term \"a c_mm s_mm\" a line\n"
          "  --conicity preset:NAME    same as --preset NAME\n"
          "                            (give at most one conicity source)\n"
          "  --flange LAW              flange-force law: exponential (default), deadband,\n"
          "                            smooth-deadband, none\n"
          "  --set NAME=VALUE          set a model parameter (repeatable), SI units:\n"
          "                              m [kg] J [kg m^2] r0 [m] b [m] b1 [m] K1x [N/m]\n"
          "                              K1y [N/m] f11 [N] f22 [N] W [N] (Table 1 defaults)\n"
          "                              lam_scale [1] conicity factor (default 1)\n"
          "  --format text|json|csv    output format (default text)\n",
          out);
}

static void print_main_help(FILE *out)
{
    fprintf(out,
            "Usage: hunting COMMAND [OPTIONS]\n"
            "       hunting --version | --help\n"
            "\n"
            "Nonlinear stability analysis of a railway wheelset (lateral + yaw) with\n"
            "libhunting %s.\n"
            "\n"
            "Commands:\n"
            "  hopf      Hopf points (critical hunting speeds) of straight running,\n"
            "            first Lyapunov coefficients and cycle amplitude predictions\n"
            "  eig       eigenvalues of straight running at one speed\n"
            "  cycles    the hunting limit cycles born at the first Hopf point: amplitude,\n"
            "            period and stability against speed, folds, the nonlinear\n"
            "            critical speed V_N, and a bifurcation diagram (--plot)\n"
            "  simulate  time integration from a disturbed straight run at one speed\n"
            "  hopf-curve     the Hopf speed against one model parameter, with l1 along\n"
            "                 the curve and its generalised Hopf (l1 = 0) points\n"
            "  critical-line  the line of generalised Hopf points in a plane of two\n"
            "                 parameters: on one side the onset of hunting is\n"
            "                 supercritical (gentle), on the other subcritical (a jump)\n"
            "  map            V_H and the sign of l1 on a grid over a plane of two\n"
            "                 parameters (in parallel threads)\n"
            "\n",
            hunting_version());
    print_model_help(out);
    fputs("\n"
          "Run 'hunting COMMAND --help' for the options of a command.\n"
          "Exit status: 0 success, 1 numerical failure, 2 usage or input error.\n",
          out);
}

static void print_hopf_help(FILE *out)
{
    fputs("Usage: hunting hopf [MODEL OPTIONS] [--vmin V] [--vmax V] [--format F]\n"
          "\n"
          "Find every Hopf point of the straight-running equilibrium for forward speeds\n"
          "v in [vmin, vmax] m/s and report, for each: speed V_H [m/s], omega [rad/s],\n"
          "frequency [Hz], the first Lyapunov coefficient in both conventions\n"
          "(l1 = Re c / (2 omega), Kuznetsov/AUTO; c1_real = Re c / 2, MatCont), the\n"
          "type (supercritical/subcritical/degenerate), the number of other unstable\n"
          "eigenvalues, and the predicted cycle amplitude of y, a_y sqrt(|v - V_H|)\n"
          "(a_y in mm per sqrt(m/s)) with the side of V_H where the cycle exists.\n"
          "No Hopf point in range is not an error.\n"
          "\n"
          "  --vmin V                  lower end of the speed range [m/s] (default 5)\n"
          "  --vmax V                  upper end of the speed range [m/s] (default 200)\n"
          "\n",
          out);
    print_model_help(out);
}

static void print_eig_help(FILE *out)
{
    fputs("Usage: hunting eig --speed V [MODEL OPTIONS] [--format F]\n"
          "\n"
          "Eigenvalues of the Jacobian of straight running (state y = y' = psi = psi' = 0)\n"
          "at forward speed V [m/s], sorted by decreasing real part.\n"
          "\n"
          "  --speed V                 forward speed [m/s] (required, > 0)\n"
          "\n",
          out);
    print_model_help(out);
}

static void print_cycles_help(FILE *out)
{
    fputs("Usage: hunting cycles [MODEL OPTIONS] [--vmin V] [--vmax V] [--max-amplitude MM]\n"
          "                      [--format F] [--plot FILE.svg]\n"
          "\n"
          "Continue the branch of limit cycles (hunting motions) born at the lowest Hopf\n"
          "point in [vmin, vmax] m/s, by multiple shooting and pseudo-arclength\n"
          "continuation, until the lateral amplitude reaches MM mm or the speed leaves\n"
          "[vmin, vmax].  For each cycle on the branch: speed [m/s], amplitude of y\n"
          "(max |y|) [mm], amplitude of psi [mrad], period [s], stability and the\n"
          "Floquet multipliers.  Then the folds of cycles (and period-doubling or torus\n"
          "points), and the nonlinear critical speed V_N: the lowest speed at which a\n"
          "hunting cycle exists, when it is below V_H (between V_N and V_H straight\n"
          "running is stable but a large disturbance leads to hunting: hysteresis).\n"
          "Exit status 1 when the continuation stopped on a failed step; what was\n"
          "computed is printed all the same.\n"
          "\n"
          "  --vmin V                  lower end of the speed range [m/s] (default 5)\n"
          "  --vmax V                  upper end of the speed range [m/s] (default 200)\n"
          "  --max-amplitude MM        stop when the y amplitude exceeds MM mm (default 15)\n"
          "  --plot FILE               also write the bifurcation diagram (amplitude of y\n"
          "                            against speed) to FILE as SVG\n"
          "\n",
          out);
    print_model_help(out);
}

static void print_simulate_help(FILE *out)
{
    fputs("Usage: hunting simulate --speed V [MODEL OPTIONS] [--y0 MM] [--psi0 MRAD]\n"
          "                        [--t1 S] [--rtol R] [--samples N] [--format F]\n"
          "\n"
          "Integrate the wheelset in time at forward speed V from the state\n"
          "(y, y', psi, psi') = (y0, 0, psi0, 0) up to t1 (Dormand-Prince 5(4), relative\n"
          "tolerance R, absolute 1e-12) and write the trajectory at N equally spaced\n"
          "times from 0 to t1: columns t [s], y_mm [mm], dy [m/s], psi_mrad [mrad],\n"
          "dpsi [rad/s].  Text and JSON output also give the amplitude of y (max |y|)\n"
          "over the last 20 % of the run: near 0 when the motion dies out, the hunting\n"
          "amplitude when it settles on a cycle.\n"
          "\n"
          "  --speed V                 forward speed [m/s] (required, > 0)\n"
          "  --y0 MM                   initial lateral displacement [mm] (default 1)\n"
          "  --psi0 MRAD               initial yaw angle [mrad] (default 0)\n"
          "  --t1 S                    end time [s] (default 5, > 0)\n"
          "  --rtol R                  relative tolerance (default 1e-8, 1e-13..1e-3)\n"
          "  --samples N               output points (default 1000, >= 2)\n"
          "\n",
          out);
    print_model_help(out);
}

static void print_twopar_common_help(FILE *out)
{
    fputs("  --vmin V                  lower end of the speed range [m/s] (default 5)\n"
          "  --vmax V                  upper end of the speed range [m/s] (default 300)\n"
          "  --plot FILE               also write a picture to FILE as SVG\n"
          "\n"
          "Parameters (names as for --set): m J r0 b b1 K1x K1y f11 f22 W lam_scale.\n"
          "\n",
          out);
    print_model_help(out);
}

static void print_hopf_curve_help(FILE *out)
{
    fputs("Usage: hunting hopf-curve --param P --from A --to B [--scale S] [MODEL OPTIONS]\n"
          "                          [--vmin V] [--vmax V] [--format F] [--plot FILE.svg]\n"
          "\n"
          "Follow the Hopf point of straight running (the lowest in [vmin, vmax] m/s at\n"
          "P = A) as the model parameter P goes from A to B, by pseudo-arclength\n"
          "continuation of the Hopf curve in the plane (P, v).  For each point: P, the\n"
          "Hopf speed V_H [m/s], omega [rad/s], l1 (Kuznetsov) and c1_real (MatCont).\n"
          "Generalised Hopf points (GH, l1 = 0: the onset changes from supercritical to\n"
          "subcritical) are located, with their second Lyapunov coefficient (l2,\n"
          "c2_real); Bogdanov-Takens (BT), zero-Hopf (ZH) and double-Hopf (HH) points are\n"
          "reported.  The curve ends at P = B or where V_H leaves [vmin, vmax].  No Hopf\n"
          "point at P = A is not an error (an empty curve).  The plot shows V_H against\n"
          "P, solid where l1 < 0 (supercritical) and dashed where l1 > 0.\n"
          "\n"
          "  --param P                 the parameter (not the speed)\n"
          "  --from A, --to B          its start and end values (SI units)\n"
          "  --scale S                 arclength scale of P (default |B - A|; the speed's\n"
          "                            is 10 m/s)\n",
          out);
    print_twopar_common_help(out);
}

static void print_critical_line_help(FILE *out)
{
    fputs("Usage: hunting critical-line --params P1,P2 [--range1 A:B] [--range2 C:D]\n"
          "                             [--from V] [MODEL OPTIONS] [--vmin V] [--vmax V]\n"
          "                             [--format F] [--plot FILE.svg]\n"
          "\n"
          "The bifurcation-type critical line in the plane (P1, P2): the generalised Hopf\n"
          "points (l1 = 0), with the Hopf speed solved at each.  On one side of it the\n"
          "onset of hunting is supercritical (l1 < 0), on the other subcritical (l1 > 0);\n"
          "which side is which is checked at the middle of the line.  The line is started\n"
          "from the GH point of the Hopf curve in P1 over A:B at P2 = V and continued both\n"
          "ways while P1 stays in A:B, P2 in C:D and the speed in [vmin, vmax].  When that\n"
          "Hopf curve has no GH point the result is empty (not an error); a line elsewhere\n"
          "in the plane is not excluded: try another --from, or 'hunting map'.  The plot\n"
          "shows the plane with the line and, below, the critical speed along it.\n"
          "\n"
          "  --params P1,P2            the two parameters (not the speed)\n"
          "  --range1 A:B              range of P1 (default 0.25 to 4 times its value)\n"
          "  --range2 C:D              range of P2 (default 0.25 to 4 times its value)\n"
          "  --from V                  the P2 value to start from (default: the model's\n"
          "                            value of P2, which must lie in C:D)\n",
          out);
    print_twopar_common_help(out);
}

static void print_map_help(FILE *out)
{
    fputs("Usage: hunting map --params P1,P2 [--range1 A:B] [--range2 C:D] [--grid NxM]\n"
          "                   [--threads T] [--critical-line] [MODEL OPTIONS] [--vmin V]\n"
          "                   [--vmax V] [--format F] [--plot FILE.svg]\n"
          "\n"
          "At every point of an N x M grid over A:B (P1) x C:D (P2), end points included,\n"
          "the lowest Hopf speed V_H in [vmin, vmax] m/s and its l1 (Kuznetsov): CSV rows\n"
          "P1,P2,speed,l1 (empty fields where there is no Hopf point), JSON points (null),\n"
          "or as text a summary and a character map.  The plot shades the cells by the\n"
          "sign of l1.  The values do not depend on the number of threads.\n"
          "\n"
          "  --params P1,P2            the two parameters (not the speed)\n"
          "  --range1 A:B              range of P1 (default 0.25 to 4 times its value)\n"
          "  --range2 C:D              range of P2 (default 0.25 to 4 times its value)\n"
          "  --grid NxM                grid points along P1 and P2 (default 24x24)\n"
          "  --threads T               threads (default 0: all cores)\n"
          "  --critical-line           also compute the critical line on the same ranges\n"
          "                            (in the plot, JSON and text output)\n",
          out);
    print_twopar_common_help(out);
}

/* ------------------------------------------------------------ parsing */

/* Report a library failure: its fixed text and the thread's detail. */
static void report_library_error(const char *what, int status)
{
    /* The fixed text first: the detail is only guaranteed until the next
     * libhunting call. */
    const char *text = hunting_strerror(status);
    const char *detail = hunting_last_error();

    if (detail != NULL && detail[0] != '\0') {
        fprintf(stderr, "hunting: %s: %s (%s)\n", what, detail, text);
    } else {
        fprintf(stderr, "hunting: %s: %s\n", what, text);
    }
}

/* Parse a finite double, the whole string.  option names the option in the
 * message. */
static int parse_number(const char *option, const char *text, double *out)
{
    char *end = NULL;
    double v;

    if (text[0] == '\0') {
        fprintf(stderr, "hunting: %s: empty value, expected a number\n", option);
        return -1;
    }
    if (isspace((unsigned char)text[0])) {
        fprintf(stderr, "hunting: %s: \"%s\" is not a number\n", option, text);
        return -1;
    }
    errno = 0;
    v = strtod(text, &end);
    if (end == text || *end != '\0') {
        fprintf(stderr, "hunting: %s: \"%s\" is not a number\n", option, text);
        return -1;
    }
    if (!isfinite(v)) {
        fprintf(stderr, "hunting: %s: \"%s\" is not a finite number\n", option, text);
        return -1;
    }
    *out = v;
    return 0;
}

static int set_conicity_source(struct cli_options *o, const char *option, enum cli_conicity kind,
                               const char *arg)
{
    if (o->con_given) {
        fprintf(stderr, "hunting: %s: a conicity source was already given (%s %s); give only one\n",
                option, o->con_option, o->con_arg);
        return -1;
    }
    o->con_given = 1;
    o->con_option = option;
    o->con_kind = kind;
    o->con_arg = arg;
    return 0;
}

static int parse_conicity_spec(struct cli_options *o, const char *spec)
{
    static const struct {
        const char *prefix;
        enum cli_conicity kind;
    } kinds[] = {{"constant:", CON_CONSTANT},
                 {"table:", CON_TABLE},
                 {"gaussian:", CON_GAUSSIAN},
                 {"preset:", CON_PRESET}};
    size_t k;

    for (k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
        size_t len = strlen(kinds[k].prefix);
        if (strncmp(spec, kinds[k].prefix, len) == 0) {
            const char *arg = spec + len;
            if (arg[0] == '\0') {
                fprintf(stderr, "hunting: --conicity: \"%s\" has nothing after the colon\n", spec);
                return -1;
            }
            if (kinds[k].kind == CON_CONSTANT && parse_number("--conicity", arg, &o->con_value) != 0) {
                return -1;
            }
            return set_conicity_source(o, "--conicity", kinds[k].kind, arg);
        }
    }
    fprintf(stderr,
            "hunting: --conicity: \"%s\" is not a conicity source; expected constant:VALUE, "
            "table:FILE, gaussian:FILE or preset:NAME\n",
            spec);
    return -1;
}

static int parse_set(struct cli_options *o, const char *text)
{
    const char *eq = strchr(text, '=');
    struct cli_set *s = &o->sets[o->nsets];
    size_t len;

    if (eq == NULL || eq == text) {
        fprintf(stderr, "hunting: --set: \"%s\" is not of the form NAME=VALUE\n", text);
        return -1;
    }
    len = (size_t)(eq - text);
    if (len >= sizeof s->name) {
        fprintf(stderr, "hunting: --set %s: unknown parameter\n", text);
        return -1;
    }
    memcpy(s->name, text, len);
    s->name[len] = '\0';
    if (strcmp(s->name, "v") == 0) {
        fprintf(stderr, "hunting: --set %s: the speed is not set with --set; use --vmin/--vmax "
                        "(hopf, cycles, hopf-curve, critical-line, map) or --speed (eig, "
                        "simulate)\n", text);
        return -1;
    }
    if (parse_number("--set", eq + 1, &s->value) != 0) {
        return -1;
    }
    s->text = text;
    o->nsets++;
    return 0;
}

/* --params P1,P2: two non-empty names (checked against the model later). */
static int parse_params(struct cli_options *o, const char *text)
{
    const char *comma = strchr(text, ',');
    size_t len1, len2;

    if (comma == NULL || strchr(comma + 1, ',') != NULL) {
        fprintf(stderr, "hunting: --params: \"%s\" is not two parameter names P1,P2 (e.g. "
                        "K1x,K1y)\n", text);
        return -1;
    }
    len1 = (size_t)(comma - text);
    len2 = strlen(comma + 1);
    if (len1 == 0 || len2 == 0) {
        fprintf(stderr, "hunting: --params: \"%s\" has an empty parameter name; expected "
                        "P1,P2\n", text);
        return -1;
    }
    if (len1 >= CLI_NAME_SIZE || len2 >= CLI_NAME_SIZE) {
        fprintf(stderr, "hunting: --params: \"%s\": unknown parameter (name too long)\n", text);
        return -1;
    }
    memcpy(o->params[0], text, len1);
    o->params[0][len1] = '\0';
    memcpy(o->params[1], comma + 1, len2 + 1);
    o->nparams = 2;
    return 0;
}

/* A:B with A < B, both finite. */
static int parse_range(const char *option, const char *text, double *r)
{
    const char *colon = strchr(text, ':');
    char a[128];
    size_t len;

    if (colon == NULL || strchr(colon + 1, ':') != NULL) {
        fprintf(stderr, "hunting: %s: \"%s\" is not a range A:B\n", option, text);
        return -1;
    }
    len = (size_t)(colon - text);
    if (len >= sizeof a) {
        fprintf(stderr, "hunting: %s: \"%s\" is not a range A:B\n", option, text);
        return -1;
    }
    memcpy(a, text, len);
    a[len] = '\0';
    if (parse_number(option, a, &r[0]) != 0 || parse_number(option, colon + 1, &r[1]) != 0) {
        return -1;
    }
    if (!(r[0] < r[1])) {
        fprintf(stderr, "hunting: %s: the range %s is empty; A must be less than B\n", option,
                text);
        return -1;
    }
    return 0;
}

/* A whole number from 1 to CLI_MAX_GRID. */
static int parse_grid_count(const char *text, const char *part, size_t *n)
{
    double v;

    if (parse_number("--grid", part, &v) != 0) {
        return -1;
    }
    if (!(v >= 1 && v <= CLI_MAX_GRID && v == floor(v))) {
        fprintf(stderr, "hunting: --grid: %s: \"%s\" must be a whole number from 1 to %.0f\n",
                text, part, CLI_MAX_GRID);
        return -1;
    }
    *n = (size_t)v;
    return 0;
}

/* NxM, N and M >= 1. */
static int parse_grid(const char *text, size_t *grid)
{
    const char *x = strpbrk(text, "xX");
    char a[64];
    size_t len;

    if (x == NULL || strpbrk(x + 1, "xX") != NULL || (size_t)(x - text) >= sizeof a) {
        fprintf(stderr, "hunting: --grid: \"%s\" is not of the form NxM (e.g. 32x24)\n", text);
        return -1;
    }
    len = (size_t)(x - text);
    memcpy(a, text, len);
    a[len] = '\0';
    if (parse_grid_count(text, a, &grid[0]) != 0 || parse_grid_count(text, x + 1, &grid[1]) != 0) {
        return -1;
    }
    if ((double)grid[0] * (double)grid[1] > CLI_MAX_GRID_POINTS) {
        fprintf(stderr, "hunting: --grid: %s has more than %.0f points\n", text,
                CLI_MAX_GRID_POINTS);
        return -1;
    }
    return 0;
}

/* Option table.  commands: one bit per command. */
#define OPT_HOPF 1u
#define OPT_EIG 2u
#define OPT_CYCLES 4u
#define OPT_SIM 8u
#define OPT_HCURVE 16u
#define OPT_CLINE 32u
#define OPT_MAP 64u
#define OPT_TWOPAR (OPT_HCURVE | OPT_CLINE | OPT_MAP)
#define OPT_ALL (OPT_HOPF | OPT_EIG | OPT_CYCLES | OPT_SIM | OPT_TWOPAR)
enum cli_option_id {
    OPT_ID_HELP, OPT_ID_PRESET, OPT_ID_CONICITY, OPT_ID_FLANGE, OPT_ID_SET, OPT_ID_VMIN,
    OPT_ID_VMAX, OPT_ID_SPEED, OPT_ID_FORMAT, OPT_ID_MAX_AMPLITUDE, OPT_ID_PLOT, OPT_ID_Y0,
    OPT_ID_PSI0, OPT_ID_T1, OPT_ID_RTOL, OPT_ID_SAMPLES, OPT_ID_PARAM, OPT_ID_FROM, OPT_ID_TO,
    OPT_ID_SCALE, OPT_ID_PARAMS, OPT_ID_RANGE1, OPT_ID_RANGE2, OPT_ID_GRID, OPT_ID_THREADS,
    OPT_ID_CRITICAL_LINE
};
static const struct {
    const char *name;
    enum cli_option_id id;
    int takes_value;
    unsigned commands;
} cli_option_table[] = {
    {"--help", OPT_ID_HELP, 0, OPT_ALL},
    {"-h", OPT_ID_HELP, 0, OPT_ALL},
    {"--preset", OPT_ID_PRESET, 1, OPT_ALL},
    {"--conicity", OPT_ID_CONICITY, 1, OPT_ALL},
    {"--flange", OPT_ID_FLANGE, 1, OPT_ALL},
    {"--set", OPT_ID_SET, 1, OPT_ALL},
    {"--vmin", OPT_ID_VMIN, 1, OPT_HOPF | OPT_CYCLES | OPT_TWOPAR},
    {"--vmax", OPT_ID_VMAX, 1, OPT_HOPF | OPT_CYCLES | OPT_TWOPAR},
    {"--speed", OPT_ID_SPEED, 1, OPT_EIG | OPT_SIM},
    {"--format", OPT_ID_FORMAT, 1, OPT_ALL},
    {"--max-amplitude", OPT_ID_MAX_AMPLITUDE, 1, OPT_CYCLES},
    {"--plot", OPT_ID_PLOT, 1, OPT_CYCLES | OPT_TWOPAR},
    {"--y0", OPT_ID_Y0, 1, OPT_SIM},
    {"--psi0", OPT_ID_PSI0, 1, OPT_SIM},
    {"--t1", OPT_ID_T1, 1, OPT_SIM},
    {"--rtol", OPT_ID_RTOL, 1, OPT_SIM},
    {"--samples", OPT_ID_SAMPLES, 1, OPT_SIM},
    {"--param", OPT_ID_PARAM, 1, OPT_HCURVE},
    {"--from", OPT_ID_FROM, 1, OPT_HCURVE | OPT_CLINE},
    {"--to", OPT_ID_TO, 1, OPT_HCURVE},
    {"--scale", OPT_ID_SCALE, 1, OPT_HCURVE},
    {"--params", OPT_ID_PARAMS, 1, OPT_CLINE | OPT_MAP},
    {"--range1", OPT_ID_RANGE1, 1, OPT_CLINE | OPT_MAP},
    {"--range2", OPT_ID_RANGE2, 1, OPT_CLINE | OPT_MAP},
    {"--grid", OPT_ID_GRID, 1, OPT_MAP},
    {"--threads", OPT_ID_THREADS, 1, OPT_MAP},
    {"--critical-line", OPT_ID_CRITICAL_LINE, 0, OPT_MAP},
};

static unsigned command_bit(enum cli_command c)
{
    switch (c) {
    case CMD_HOPF: return OPT_HOPF;
    case CMD_EIG: return OPT_EIG;
    case CMD_CYCLES: return OPT_CYCLES;
    case CMD_SIMULATE: return OPT_SIM;
    case CMD_HOPF_CURVE: return OPT_HCURVE;
    case CMD_CRITICAL_LINE: return OPT_CLINE;
    case CMD_MAP: return OPT_MAP;
    }
    return 0;
}

static void print_command_help(enum cli_command c, FILE *out)
{
    switch (c) {
    case CMD_HOPF: print_hopf_help(out); break;
    case CMD_EIG: print_eig_help(out); break;
    case CMD_CYCLES: print_cycles_help(out); break;
    case CMD_SIMULATE: print_simulate_help(out); break;
    case CMD_HOPF_CURVE: print_hopf_curve_help(out); break;
    case CMD_CRITICAL_LINE: print_critical_line_help(out); break;
    case CMD_MAP: print_map_help(out); break;
    }
}

/* Parse argv[2..] into o.  Returns 0 to go on, -1 for a usage error, 1 when
 * help was printed. */
static int parse_options(int argc, char **argv, struct cli_options *o)
{
    unsigned cmd_bit = command_bit(o->command);
    int i;

    for (i = 2; i < argc; i++) {
        const char *arg = argv[i];
        const char *eq = NULL;
        const char *value = NULL;
        size_t name_len, k, found = (size_t)-1;

        if (strncmp(arg, "-", 1) != 0) {
            fprintf(stderr, "hunting %s: unexpected argument \"%s\"\n", o->command_name, arg);
            return -1;
        }
        if (strncmp(arg, "--", 2) == 0) {
            eq = strchr(arg, '=');
        }
        name_len = eq != NULL ? (size_t)(eq - arg) : strlen(arg);
        for (k = 0; k < sizeof cli_option_table / sizeof cli_option_table[0]; k++) {
            if (strlen(cli_option_table[k].name) == name_len &&
                strncmp(cli_option_table[k].name, arg, name_len) == 0) {
                found = k;
                break;
            }
        }
        if (found == (size_t)-1) {
            fprintf(stderr, "hunting %s: unknown option \"%.*s\" (see 'hunting %s --help')\n",
                    o->command_name, (int)name_len, arg, o->command_name);
            return -1;
        }
        if ((cli_option_table[found].commands & cmd_bit) == 0) {
            fprintf(stderr, "hunting %s: %s is not an option of '%s' (see 'hunting %s --help')\n",
                    o->command_name, cli_option_table[found].name, o->command_name,
                    o->command_name);
            return -1;
        }
        if (cli_option_table[found].takes_value) {
            if (eq != NULL) {
                value = eq + 1;
            } else if (i + 1 < argc && strncmp(argv[i + 1], "--", 2) != 0) {
                value = argv[++i];
            } else {
                fprintf(stderr, "hunting: %s: missing value\n", cli_option_table[found].name);
                return -1;
            }
        } else if (eq != NULL) {
            fprintf(stderr, "hunting: %s takes no value\n", cli_option_table[found].name);
            return -1;
        }

        switch (cli_option_table[found].id) {
        case OPT_ID_HELP:
            print_command_help(o->command, stdout);
            return 1;
        case OPT_ID_PRESET:
            if (value[0] == '\0') {
                fprintf(stderr, "hunting: --preset: empty preset name\n");
                return -1;
            }
            if (set_conicity_source(o, "--preset", CON_PRESET, value) != 0) {
                return -1;
            }
            break;
        case OPT_ID_CONICITY:
            if (parse_conicity_spec(o, value) != 0) {
                return -1;
            }
            break;
        case OPT_ID_FLANGE:
            o->flange = value;
            break;
        case OPT_ID_SET:
            if (parse_set(o, value) != 0) {
                return -1;
            }
            break;
        case OPT_ID_VMIN:
            if (parse_number("--vmin", value, &o->vmin) != 0) {
                return -1;
            }
            break;
        case OPT_ID_VMAX:
            if (parse_number("--vmax", value, &o->vmax) != 0) {
                return -1;
            }
            break;
        case OPT_ID_SPEED:
            if (parse_number("--speed", value, &o->speed) != 0) {
                return -1;
            }
            o->speed_given = 1;
            break;
        case OPT_ID_MAX_AMPLITUDE:
            if (parse_number("--max-amplitude", value, &o->max_amplitude_mm) != 0) {
                return -1;
            }
            if (!(o->max_amplitude_mm > 0)) {
                fprintf(stderr, "hunting: --max-amplitude: %g must be > 0 mm\n",
                        o->max_amplitude_mm);
                return -1;
            }
            break;
        case OPT_ID_PLOT:
            if (value[0] == '\0') {
                fprintf(stderr, "hunting: --plot: empty file name\n");
                return -1;
            }
            o->plot = value;
            break;
        case OPT_ID_Y0:
            if (parse_number("--y0", value, &o->y0_mm) != 0) {
                return -1;
            }
            break;
        case OPT_ID_PSI0:
            if (parse_number("--psi0", value, &o->psi0_mrad) != 0) {
                return -1;
            }
            break;
        case OPT_ID_T1:
            if (parse_number("--t1", value, &o->t1) != 0) {
                return -1;
            }
            if (!(o->t1 > 0)) {
                fprintf(stderr, "hunting: --t1: %g must be > 0 s\n", o->t1);
                return -1;
            }
            break;
        case OPT_ID_RTOL:
            if (parse_number("--rtol", value, &o->rtol) != 0) {
                return -1;
            }
            if (!(o->rtol >= 1e-13 && o->rtol <= 1e-3)) {
                fprintf(stderr, "hunting: --rtol: %g must be in [1e-13, 1e-3]\n", o->rtol);
                return -1;
            }
            break;
        case OPT_ID_SAMPLES: {
            double n;
            if (parse_number("--samples", value, &n) != 0) {
                return -1;
            }
            if (!(n >= 2 && n <= CLI_MAX_SAMPLES && n == floor(n))) {
                fprintf(stderr, "hunting: --samples: \"%s\" must be a whole number from 2 to "
                                "%.0f\n", value, CLI_MAX_SAMPLES);
                return -1;
            }
            o->samples = (size_t)n;
            break;
        }
        case OPT_ID_PARAM:
            if (value[0] == '\0') {
                fprintf(stderr, "hunting: --param: empty parameter name\n");
                return -1;
            }
            o->param = value;
            break;
        case OPT_ID_FROM:
            if (parse_number("--from", value, &o->from) != 0) {
                return -1;
            }
            o->from_given = 1;
            break;
        case OPT_ID_TO:
            if (parse_number("--to", value, &o->to) != 0) {
                return -1;
            }
            o->to_given = 1;
            break;
        case OPT_ID_SCALE:
            if (parse_number("--scale", value, &o->scale) != 0) {
                return -1;
            }
            if (!(o->scale > 0)) {
                fprintf(stderr, "hunting: --scale: %g must be > 0\n", o->scale);
                return -1;
            }
            o->scale_given = 1;
            break;
        case OPT_ID_PARAMS:
            if (parse_params(o, value) != 0) {
                return -1;
            }
            break;
        case OPT_ID_RANGE1:
        case OPT_ID_RANGE2: {
            int which = cli_option_table[found].id == OPT_ID_RANGE1 ? 0 : 1;
            if (parse_range(which == 0 ? "--range1" : "--range2", value, o->range[which]) != 0) {
                return -1;
            }
            o->range_given[which] = 1;
            break;
        }
        case OPT_ID_GRID:
            if (parse_grid(value, o->grid) != 0) {
                return -1;
            }
            break;
        case OPT_ID_THREADS: {
            double n;
            if (parse_number("--threads", value, &n) != 0) {
                return -1;
            }
            if (!(n >= 0 && n <= CLI_MAX_THREADS && n == floor(n))) {
                fprintf(stderr, "hunting: --threads: \"%s\" must be a whole number from 0 (all "
                                "cores) to %.0f\n", value, CLI_MAX_THREADS);
                return -1;
            }
            o->threads = (size_t)n;
            break;
        }
        case OPT_ID_CRITICAL_LINE:
            o->critical_line = 1;
            break;
        case OPT_ID_FORMAT:
            if (strcmp(value, "text") == 0) {
                o->format = FMT_TEXT;
            } else if (strcmp(value, "json") == 0) {
                o->format = FMT_JSON;
            } else if (strcmp(value, "csv") == 0) {
                o->format = FMT_CSV;
            } else {
                fprintf(stderr, "hunting: --format: unknown format \"%s\" (text, json or csv)\n",
                        value);
                return -1;
            }
            break;
        }
    }
    return 0;
}

/* ------------------------------------------------------------- model */

/* Text naming the conicity source, e.g. "preset:lma-100k". */
static void conicity_description(const struct cli_options *o, char *buf, size_t size)
{
    static const char *const prefixes[] = {"preset", "constant", "table", "gaussian"};
    snprintf(buf, size, "%s:%s", prefixes[o->con_kind], o->con_arg);
}

static int make_conicity(const struct cli_options *o, hunting_conicity **con)
{
    int st = HUNTING_OK;

    switch (o->con_kind) {
    case CON_PRESET:
        st = hunting_conicity_create_preset(con, o->con_arg);
        if (st == HUNTING_EUNKNOWN) {
            fprintf(stderr, "hunting: %s: unknown preset \"%s\" (known: ", o->con_option, o->con_arg);
            print_presets(stderr);
            fputs(")\n", stderr);
            return CLI_EXIT_USAGE;
        }
        break;
    case CON_CONSTANT:
        st = hunting_conicity_create_constant(con, o->con_value);
        break;
    case CON_TABLE:
        st = hunting_conicity_load_table(con, o->con_arg, HUNTING_EXTRAPOLATE_LINEAR);
        break;
    case CON_GAUSSIAN:
        st = hunting_conicity_load_gaussian(con, o->con_arg);
        break;
    }
    if (st != HUNTING_OK) {
        if (o->con_kind == CON_TABLE || o->con_kind == CON_GAUSSIAN) {
            const char *text = hunting_strerror(st);
            const char *detail = hunting_last_error();
            if (detail == NULL) {
                detail = "";
            }
            fprintf(stderr, "hunting: %s: cannot load %s file \"%s\": %s%s%s\n", o->con_option,
                    o->con_kind == CON_TABLE ? "table" : "gaussian", o->con_arg,
                    text, detail[0] != '\0' ? ": " : "", detail);
        } else {
            report_library_error(o->con_option, st);
        }
        return st == HUNTING_ENOMEM ? CLI_EXIT_NUMERIC : CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* Build the wheelset system at forward speed `speed`.  Returns an exit code. */
static int build_system(const struct cli_options *o, double speed, hunting_system **sys)
{
    hunting_vehicle *veh = NULL;
    hunting_conicity *con = NULL;
    hunting_flange *fl = NULL;
    int rc = CLI_EXIT_OK, st;
    size_t k;

    *sys = NULL;
    st = hunting_vehicle_create(&veh);
    if (st != HUNTING_OK) {
        report_library_error("creating the vehicle", st);
        return CLI_EXIT_NUMERIC;
    }
    for (k = 0; k < o->nsets; k++) {
        const struct cli_set *s = &o->sets[k];
        if (strcmp(s->name, "lam_scale") == 0) {
            continue; /* a system parameter, applied below */
        }
        st = hunting_vehicle_set_by_name(veh, s->name, s->value);
        if (st == HUNTING_EUNKNOWN) {
            fprintf(stderr, "hunting: --set %s: unknown parameter \"%s\" (known: m J r0 b b1 K1x "
                            "K1y f11 f22 W lam_scale)\n", s->text, s->name);
            rc = CLI_EXIT_USAGE;
            goto done;
        }
        if (st != HUNTING_OK) {
            char what[96];
            snprintf(what, sizeof what, "--set %s", s->text);
            report_library_error(what, st);
            rc = st == HUNTING_ENOMEM ? CLI_EXIT_NUMERIC : CLI_EXIT_USAGE;
            goto done;
        }
    }

    rc = make_conicity(o, &con);
    if (rc != CLI_EXIT_OK) {
        goto done;
    }

    st = hunting_flange_create_by_name(&fl, o->flange);
    if (st == HUNTING_EUNKNOWN) {
        fprintf(stderr, "hunting: --flange: unknown flange law \"%s\" (known: exponential, deadband, "
                        "smooth-deadband, none)\n", o->flange);
        rc = CLI_EXIT_USAGE;
        goto done;
    }
    if (st != HUNTING_OK) {
        report_library_error("--flange", st);
        rc = st == HUNTING_ENOMEM ? CLI_EXIT_NUMERIC : CLI_EXIT_USAGE;
        goto done;
    }

    st = hunting_wheelset_create(sys, veh, con, fl, speed);
    if (st != HUNTING_OK) {
        report_library_error("building the wheelset model", st);
        rc = st == HUNTING_ENOMEM ? CLI_EXIT_NUMERIC : CLI_EXIT_USAGE;
        goto done;
    }
    for (k = 0; k < o->nsets; k++) {
        const struct cli_set *s = &o->sets[k];
        if (strcmp(s->name, "lam_scale") != 0) {
            continue;
        }
        st = hunting_system_set_param_by_name(*sys, "lam_scale", s->value);
        if (st != HUNTING_OK) {
            char what[96];
            snprintf(what, sizeof what, "--set %s", s->text);
            report_library_error(what, st);
            rc = CLI_EXIT_USAGE;
            goto done;
        }
    }

done:
    if (rc != CLI_EXIT_OK) {
        hunting_system_free(*sys);
        *sys = NULL;
    }
    hunting_vehicle_free(veh);
    hunting_conicity_free(con);
    hunting_flange_free(fl);
    return rc;
}

/* "model": {...} member for JSON output: conicity, flange and every system
 * parameter except the speed. */
static void json_model(FILE *out, const struct cli_options *o, const hunting_system *sys)
{
    char desc[4096];
    size_t i, n = hunting_system_nparams(sys);
    int first = 1;

    conicity_description(o, desc, sizeof desc);
    fputs("  \"model\": {\n    \"conicity\": ", out);
    cli_json_string(out, desc);
    fputs(",\n    \"flange\": ", out);
    cli_json_string(out, o->flange);
    fputs(",\n    \"parameters\": {", out);
    for (i = 0; i < n; i++) {
        const char *name = hunting_system_param_name(sys, i);
        double v;
        if (i == HUNTING_WHEELSET_V || name == NULL || hunting_system_get_param(sys, i, &v) != 0) {
            continue;
        }
        fputs(first ? "\n      " : ",\n      ", out);
        cli_json_string(out, name);
        fputs(": ", out);
        cli_json_number(out, v);
        first = 0;
    }
    fputs("\n    }\n  }", out);
}

/* -------------------------------------------------------------- hopf */

struct hopf_row {
    double speed, omega, freq, l1, c1_real, amp_mm, side, dmu;
    int type;
    size_t unstable;
};

static const char *side_name(double side)
{
    return side > 0 ? "above" : side < 0 ? "below" : "none";
}

static void hopf_print_text(const struct cli_options *o, const struct hopf_row *rows, size_t n)
{
    char desc[4096];
    size_t i;

    conicity_description(o, desc, sizeof desc);
    printf("Hopf points of straight running, v in [%g, %g] m/s\n", o->vmin, o->vmax);
    printf("model: conicity %s, flange %s\n\n", desc, o->flange);
    if (n == 0) {
        printf("No Hopf point in range.\n");
        return;
    }
    printf("  #   V_H [m/s]  omega [rad/s]    f [Hz]  l1 (Kuznetsov)  c1_real (MatCont)  type"
           "           unstable  a_y [mm/sqrt(m/s)]  side\n");
    for (i = 0; i < n; i++) {
        const struct hopf_row *r = &rows[i];
        const char *tn = hunting_hopf_type_name(r->type);
        printf("%3zu  %10.4f  %13.4f  %8.4f  %14.6g  %17.6g  %-13s  %8zu  %18.6g  %s\n", i + 1,
               r->speed, r->omega, r->freq, r->l1, r->c1_real, tn != NULL ? tn : "?", r->unstable,
               r->amp_mm, side_name(r->side));
    }
    printf("\n"
           "l1 = Re(c)/(2 omega) (Kuznetsov, AUTO-07p); c1_real = Re(c)/2 (MatCont); only the\n"
           "sign is convention-free.  unstable: eigenvalues with Re > 0 besides the critical\n"
           "pair (0: straight running is stable on one side of V_H).  The predicted cycle has\n"
           "lateral amplitude a_y sqrt(|v - V_H|) on the given side of V_H (for a subcritical\n"
           "point it is the unstable cycle).\n");
}

/* "hopf": [...] member (without a trailing comma or newline). */
static void json_hopf_array(const struct hopf_row *rows, size_t n)
{
    size_t i;

    fputs("  \"hopf\": [", stdout);
    for (i = 0; i < n; i++) {
        const struct hopf_row *r = &rows[i];
        const char *tn = hunting_hopf_type_name(r->type);
        fputs(i == 0 ? "\n    {" : ",\n    {", stdout);
        fputs("\"speed\": ", stdout);
        cli_json_number(stdout, r->speed);
        fputs(", \"omega\": ", stdout);
        cli_json_number(stdout, r->omega);
        fputs(", \"frequency_hz\": ", stdout);
        cli_json_number(stdout, r->freq);
        fputs(", \"l1\": ", stdout);
        cli_json_number(stdout, r->l1);
        fputs(", \"c1_real\": ", stdout);
        cli_json_number(stdout, r->c1_real);
        fputs(", \"type\": ", stdout);
        cli_json_string(stdout, tn != NULL ? tn : "unknown");
        printf(", \"unstable_count\": %zu", r->unstable);
        fputs(", \"amplitude_y_mm_per_sqrt_mps\": ", stdout);
        cli_json_number(stdout, r->amp_mm);
        fputs(", \"amplitude_side\": ", stdout);
        cli_json_string(stdout, side_name(r->side));
        fputs("}", stdout);
    }
    fputs(n > 0 ? "\n  ]" : "]", stdout);
}

/* "range": {...} member. */
static void json_range(const struct cli_options *o)
{
    fputs("  \"range\": {\"parameter\": \"v\", \"min\": ", stdout);
    cli_json_number(stdout, o->vmin);
    fputs(", \"max\": ", stdout);
    cli_json_number(stdout, o->vmax);
    fputs("}", stdout);
}

static void hopf_print_json(const struct cli_options *o, const hunting_system *sys,
                            const struct hopf_row *rows, size_t n)
{
    fputs("{\n", stdout);
    json_hopf_array(rows, n);
    fputs(",\n", stdout);
    json_range(o);
    fputs(",\n", stdout);
    json_model(stdout, o, sys);
    fputs("\n}\n", stdout);
}

static void hopf_print_csv(const struct hopf_row *rows, size_t n)
{
    size_t i;

    puts("speed,omega,frequency_hz,l1,c1_real,type,unstable_count,amplitude_y_mm_per_sqrt_mps,"
         "amplitude_side");
    for (i = 0; i < n; i++) {
        const struct hopf_row *r = &rows[i];
        const char *tn = hunting_hopf_type_name(r->type);
        cli_csv_number(stdout, r->speed);
        putchar(',');
        cli_csv_number(stdout, r->omega);
        putchar(',');
        cli_csv_number(stdout, r->freq);
        putchar(',');
        cli_csv_number(stdout, r->l1);
        putchar(',');
        cli_csv_number(stdout, r->c1_real);
        printf(",%s,%zu,", tn != NULL ? tn : "unknown", r->unstable);
        cli_csv_number(stdout, r->amp_mm);
        printf(",%s\n", side_name(r->side));
    }
}

/* Check --vmin / --vmax.  Returns an exit code. */
static int check_speed_range(const struct cli_options *o)
{
    if (!(o->vmin > 0)) {
        fprintf(stderr, "hunting: --vmin: %g must be > 0 m/s\n", o->vmin);
        return CLI_EXIT_USAGE;
    }
    if (!(o->vmax > o->vmin)) {
        fprintf(stderr, "hunting: --vmax: %g must be greater than --vmin %g\n", o->vmax, o->vmin);
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* Read every point of list into *rows_out (NULL when there is none).
 * Returns an exit code; what names the command in messages. */
static int read_hopf_rows(const hunting_hopf_list *list, const char *what,
                          struct hopf_row **rows_out, size_t *n_out)
{
    struct hopf_row *rows = NULL;
    size_t n = hunting_hopf_count(list), i;
    int st;

    *rows_out = NULL;
    *n_out = 0;
    if (n > 0) {
        rows = calloc(n, sizeof *rows);
        if (rows == NULL) {
            fprintf(stderr, "hunting: out of memory\n");
            return CLI_EXIT_NUMERIC;
        }
    }
    for (i = 0; i < n; i++) {
        struct hopf_row *r = &rows[i];
        double amp = 0.0;
        if ((st = hunting_hopf_param(list, i, &r->speed)) != HUNTING_OK ||
            (st = hunting_hopf_omega(list, i, &r->omega)) != HUNTING_OK ||
            (st = hunting_hopf_lyapunov(list, i, &r->l1, &r->c1_real)) != HUNTING_OK ||
            (st = hunting_hopf_type(list, i, &r->type)) != HUNTING_OK ||
            (st = hunting_hopf_unstable_count(list, i, &r->unstable)) != HUNTING_OK ||
            (st = hunting_hopf_transversality(list, i, &r->dmu)) != HUNTING_OK ||
            (st = hunting_hopf_amplitude(list, i, HUNTING_WHEELSET_Y, &amp, &r->side)) !=
                HUNTING_OK) {
            char msg[64];
            snprintf(msg, sizeof msg, "%s: reading a Hopf point", what);
            report_library_error(msg, st);
            free(rows);
            return CLI_EXIT_NUMERIC;
        }
        r->freq = r->omega / (2.0 * cli_pi);
        r->amp_mm = 1000.0 * amp;
    }
    *rows_out = rows;
    *n_out = n;
    return CLI_EXIT_OK;
}

static int run_hopf(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    hunting_hopf_list *list = NULL;
    struct hopf_row *rows = NULL;
    size_t n = 0;
    int rc, st;

    rc = check_speed_range(o);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    rc = build_system(o, o->vmin, &sys);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }

    st = hunting_hopf_find(sys, HUNTING_WHEELSET_V, o->vmin, o->vmax, NULL, 0, &list);
    if (st != HUNTING_OK) {
        report_library_error("hopf: Hopf point search failed", st);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    rc = read_hopf_rows(list, "hopf", &rows, &n);
    if (rc != CLI_EXIT_OK) {
        goto done;
    }

    switch (o->format) {
    case FMT_TEXT: hopf_print_text(o, rows, n); break;
    case FMT_JSON: hopf_print_json(o, sys, rows, n); break;
    case FMT_CSV: hopf_print_csv(rows, n); break;
    }

done:
    free(rows);
    hunting_hopf_list_free(list);
    hunting_system_free(sys);
    return rc;
}

/* --------------------------------------------------------------- eig */

static int run_eig(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    double x[HUNTING_WHEELSET_DIM] = {0.0, 0.0, 0.0, 0.0};
    double re[HUNTING_WHEELSET_DIM], im[HUNTING_WHEELSET_DIM];
    size_t n, i, unstable = 0;
    int rc, st;

    if (!o->speed_given) {
        fprintf(stderr, "hunting eig: --speed is required (see 'hunting eig --help')\n");
        return CLI_EXIT_USAGE;
    }
    if (!(o->speed > 0)) {
        fprintf(stderr, "hunting: --speed: %g must be > 0 m/s\n", o->speed);
        return CLI_EXIT_USAGE;
    }
    rc = build_system(o, o->speed, &sys);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    st = hunting_system_set_param(sys, HUNTING_WHEELSET_V, o->speed);
    if (st != HUNTING_OK) {
        report_library_error("--speed", st);
        rc = CLI_EXIT_USAGE;
        goto done;
    }
    n = hunting_system_dim(sys);
    if (n != HUNTING_WHEELSET_DIM) {
        fprintf(stderr, "hunting: eig: unexpected state dimension %zu\n", n);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    st = hunting_eigenvalues(sys, x, re, im);
    if (st != HUNTING_OK) {
        report_library_error("eig: eigenvalue computation failed", st);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    for (i = 0; i < n; i++) {
        if (re[i] > 0) {
            unstable++;
        }
    }

    if (o->format == FMT_TEXT) {
        char desc[4096];
        conicity_description(o, desc, sizeof desc);
        printf("Eigenvalues of straight running at v = %g m/s\n", o->speed);
        printf("model: conicity %s, flange %s\n\n", desc, o->flange);
        printf("  #          re [1/s]         im [rad/s]\n");
        for (i = 0; i < n; i++) {
            printf("%3zu  %16.9g  %17.9g\n", i + 1, re[i], im[i]);
        }
        if (unstable == 0) {
            printf("\nstable: every eigenvalue has Re <= 0\n");
        } else {
            printf("\nunstable: %zu eigenvalue%s with Re > 0\n", unstable, unstable == 1 ? "" : "s");
        }
    } else if (o->format == FMT_JSON) {
        fputs("{\n  \"speed\": ", stdout);
        cli_json_number(stdout, o->speed);
        fputs(",\n  \"eigenvalues\": [", stdout);
        for (i = 0; i < n; i++) {
            fputs(i == 0 ? "\n    {\"re\": " : ",\n    {\"re\": ", stdout);
            cli_json_number(stdout, re[i]);
            fputs(", \"im\": ", stdout);
            cli_json_number(stdout, im[i]);
            fputs("}", stdout);
        }
        printf("\n  ],\n  \"stable\": %s,\n", unstable == 0 ? "true" : "false");
        json_model(stdout, o, sys);
        fputs("\n}\n", stdout);
    } else {
        puts("re,im");
        for (i = 0; i < n; i++) {
            cli_csv_number(stdout, re[i]);
            putchar(',');
            cli_csv_number(stdout, im[i]);
            putchar('\n');
        }
    }

done:
    hunting_system_free(sys);
    return rc;
}

/* ------------------------------------------------------------ cycles */

struct cycle_row {
    double speed, amp_mm, psi_mrad, period;
    int stable;
    double mu_re[HUNTING_WHEELSET_DIM], mu_im[HUNTING_WHEELSET_DIM];
};

struct cycle_special_row {
    int type;
    double speed, period, amp_mm;
    size_t after;
};

struct cycle_result {
    struct hopf_row *hopf;
    size_t nhopf;
    struct cycle_row *rows;
    size_t n;
    struct cycle_special_row *special;
    size_t nspecial, nfolds;
    int stop;          /* enum hunting_cycle_stop, or -1 when there is no branch */
    int vn_found, vn_at_fold;
    double vn, vn_amp_mm;
    char note[320];    /* why V_N is what it is */
    int failed;        /* the continuation returned an error with a partial branch */
    char failure[600]; /* its message */
};

static const char *stop_name(int reason)
{
    switch (reason) {
    case HUNTING_CYCLE_STOP_AMPLITUDE: return "amplitude";
    case HUNTING_CYCLE_STOP_PARAM: return "parameter";
    case HUNTING_CYCLE_STOP_POINTS: return "points";
    case HUNTING_CYCLE_STOP_PERIOD: return "period";
    case HUNTING_CYCLE_STOP_FAILED: return "failed";
    default: return NULL;
    }
}

static const char *stop_explanation(int reason)
{
    switch (reason) {
    case HUNTING_CYCLE_STOP_AMPLITUDE: return "the y amplitude reached --max-amplitude";
    case HUNTING_CYCLE_STOP_PARAM: return "the speed left [--vmin, --vmax]";
    case HUNTING_CYCLE_STOP_POINTS: return "the maximum number of points was computed";
    case HUNTING_CYCLE_STOP_PERIOD: return "the period grew beyond 100 times the Hopf period";
    case HUNTING_CYCLE_STOP_FAILED: return "a continuation step failed at the smallest step size";
    default: return "no branch";
    }
}

static const char *special_name(int type)
{
    const char *name = hunting_cycle_special_name(type);
    return name != NULL ? name : "?";
}

static void cycle_result_free(struct cycle_result *r)
{
    free(r->hopf);
    free(r->rows);
    free(r->special);
}

/* Read branch b into r.  Returns an exit code. */
static int read_branch(const hunting_cycle_branch *b, double vmin, double vmax,
                       struct cycle_result *r)
{
    size_t i, j, ns;
    int st;

    r->n = hunting_cycle_count(b);
    ns = hunting_cycle_special_count(b);
    r->rows = calloc(r->n > 0 ? r->n : 1, sizeof *r->rows);
    r->special = calloc(ns > 0 ? ns : 1, sizeof *r->special);
    if (r->rows == NULL || r->special == NULL) {
        fprintf(stderr, "hunting: out of memory\n");
        return CLI_EXIT_NUMERIC;
    }
    if ((st = hunting_cycle_stop_reason(b, &r->stop)) != HUNTING_OK) {
        report_library_error("cycles: reading the stop reason", st);
        return CLI_EXIT_NUMERIC;
    }
    for (i = 0; i < r->n; i++) {
        struct cycle_row *c = &r->rows[i];
        double ymin, ymax, pmin, pmax;
        if ((st = hunting_cycle_point(b, i, &c->speed, &c->period, &c->stable)) != HUNTING_OK ||
            (st = hunting_cycle_extent(b, i, HUNTING_WHEELSET_Y, &ymin, &ymax)) != HUNTING_OK ||
            (st = hunting_cycle_extent(b, i, HUNTING_WHEELSET_PSI, &pmin, &pmax)) !=
                HUNTING_OK ||
            (st = hunting_cycle_multipliers(b, i, c->mu_re, c->mu_im)) != HUNTING_OK) {
            report_library_error("cycles: reading a branch point", st);
            return CLI_EXIT_NUMERIC;
        }
        /* Straight running is y = psi = 0: the amplitude is the largest
         * excursion from it. */
        c->amp_mm = 1000.0 * fmax(fabs(ymin), fabs(ymax));
        c->psi_mrad = 1000.0 * fmax(fabs(pmin), fabs(pmax));
    }
    for (j = 0; j < ns; j++) {
        struct cycle_special_row *sp = &r->special[j];
        double amp;
        st = hunting_cycle_special(b, j, &sp->type, &sp->speed, &sp->period, &amp, &sp->after);
        if (st != HUNTING_OK) {
            report_library_error("cycles: reading a special point", st);
            return CLI_EXIT_NUMERIC;
        }
        sp->amp_mm = 1000.0 * amp;
        if (sp->type == HUNTING_CYCLE_LPC) {
            r->nfolds++;
        }
    }
    r->nspecial = ns;
    {
        double amp = 0.0;
        st = hunting_cycle_nonlinear_critical(b, &r->vn_found, &r->vn, &amp, &r->vn_at_fold);
        if (st != HUNTING_OK) {
            report_library_error("cycles: reading the nonlinear critical speed", st);
            return CLI_EXIT_NUMERIC;
        }
        r->vn_amp_mm = 1000.0 * amp;
    }
    if (!r->vn_found) {
        /* Only a branch that left the speed range is complete. */
        if (r->stop == HUNTING_CYCLE_STOP_PARAM) {
            snprintf(r->note, sizeof r->note,
                     "the branch never goes below V_H (followed until it left [%g, %g] m/s): no "
                     "hysteresis", vmin, vmax);
        } else {
            snprintf(r->note, sizeof r->note,
                     "the computed branch never goes below V_H: no hysteresis found before the "
                     "continuation stopped (%s)", stop_explanation(r->stop));
        }
    } else if (r->vn_at_fold) {
        snprintf(r->note, sizeof r->note,
                 "the fold of the cycle branch at y amplitude %.4g mm: between V_N and V_H "
                 "straight running is stable, but a large enough disturbance leads to hunting "
                 "(hysteresis)",
                 r->vn_amp_mm);
    } else {
        snprintf(r->note, sizeof r->note,
                 "the lowest speed on the computed branch is at its end (stop: %s), not at a "
                 "located fold: the end of the computed branch, so the true V_N may be lower",
                 stop_name(r->stop) != NULL ? stop_name(r->stop) : "?");
    }
    return CLI_EXIT_OK;
}

/* Find the Hopf points, continue the cycles of the first one.  Returns an
 * exit code; r->failed is set (and the code is CLI_EXIT_OK) when the
 * continuation failed but left a branch. */
static int compute_cycles(const struct cli_options *o, const hunting_system *sys,
                          struct cycle_result *r)
{
    hunting_hopf_list *list = NULL;
    hunting_cycle_options *opts = NULL;
    hunting_cycle_branch *branch = NULL;
    int rc = CLI_EXIT_OK, st;

    r->stop = -1;
    st = hunting_hopf_find(sys, HUNTING_WHEELSET_V, o->vmin, o->vmax, NULL, 0, &list);
    if (st != HUNTING_OK) {
        report_library_error("cycles: Hopf point search failed", st);
        return CLI_EXIT_NUMERIC;
    }
    rc = read_hopf_rows(list, "cycles", &r->hopf, &r->nhopf);
    if (rc != CLI_EXIT_OK || r->nhopf == 0) {
        snprintf(r->note, sizeof r->note, "no Hopf point in [%g, %g] m/s: no cycles are born there",
                 o->vmin, o->vmax);
        goto done;
    }

    /* Options: the speed range, the amplitude limit, and scales so that one
     * unit of arclength is about 1 mm of y amplitude or 1 m/s of speed. */
    if ((st = hunting_cycle_options_create(&opts)) != HUNTING_OK ||
        (st = hunting_cycle_options_set(opts, HUNTING_CYCLE_PMIN, o->vmin)) != HUNTING_OK ||
        (st = hunting_cycle_options_set(opts, HUNTING_CYCLE_PMAX, o->vmax)) != HUNTING_OK ||
        (st = hunting_cycle_options_set(opts, HUNTING_CYCLE_MAX_AMPLITUDE,
                                        o->max_amplitude_mm * 1e-3)) != HUNTING_OK ||
        (st = hunting_cycle_options_set(opts, HUNTING_CYCLE_AMPLITUDE_COMPONENT,
                                        HUNTING_WHEELSET_Y)) != HUNTING_OK ||
        (st = hunting_cycle_options_set(opts, HUNTING_CYCLE_AMPLITUDE_SCALE, 1e-3)) !=
            HUNTING_OK ||
        (st = hunting_cycle_options_set(opts, HUNTING_CYCLE_PARAM_SCALE, 1.0)) != HUNTING_OK) {
        report_library_error("cycles: continuation options", st);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }

    st = hunting_cycles_from_hopf(sys, HUNTING_WHEELSET_V, list, 0, opts, &branch);
    if (st != HUNTING_OK) {
        /* Keep the message now: the detail lasts only until the next call. */
        const char *detail = hunting_last_error();
        if (branch == NULL) {
            report_library_error("cycles: limit-cycle continuation failed", st);
            rc = CLI_EXIT_NUMERIC;
            goto done;
        }
        r->failed = 1;
        snprintf(r->failure, sizeof r->failure, "%s%s%s", detail != NULL ? detail : "",
                 detail != NULL && detail[0] != '\0' ? " (" : "", hunting_strerror(st));
        if (detail != NULL && detail[0] != '\0') {
            strncat(r->failure, ")", sizeof r->failure - strlen(r->failure) - 1);
        }
    }
    rc = read_branch(branch, o->vmin, o->vmax, r);

done:
    hunting_cycle_branch_free(branch);
    hunting_cycle_options_free(opts);
    hunting_hopf_list_free(list);
    return rc;
}

static void cycles_print_text(const struct cli_options *o, const struct cycle_result *r)
{
    char desc[4096];
    size_t i, j, k;

    conicity_description(o, desc, sizeof desc);
    printf("Hunting limit cycles, v in [%g, %g] m/s, up to %g mm of lateral amplitude\n",
           o->vmin, o->vmax, o->max_amplitude_mm);
    printf("model: conicity %s, flange %s\n\n", desc, o->flange);
    if (r->nhopf == 0) {
        printf("No Hopf point: %s.\n", r->note);
        return;
    }
    printf("   #      v [m/s]   A_y [mm]  A_psi [mrad]     T [s]  stable  |multipliers|\n");
    for (i = 0; i < r->n; i++) {
        const struct cycle_row *c = &r->rows[i];
        for (j = 0; j < r->nspecial; j++) {
            const struct cycle_special_row *sp = &r->special[j];
            if (sp->after == i && i > 0) {
                printf("%4s %12.6f %10.4f %13s %9.6f  (%s located here)\n",
                       special_name(sp->type), sp->speed, sp->amp_mm, "", sp->period,
                       sp->type == HUNTING_CYCLE_LPC ? "fold of cycles"
                       : sp->type == HUNTING_CYCLE_PD ? "period doubling"
                                                      : "torus bifurcation");
            }
        }
        printf("%4zu %12.6f %10.4f %13.4f %9.6f  %-6s ", i, c->speed, c->amp_mm, c->psi_mrad,
               c->period, c->stable ? "yes" : "no");
        for (k = 0; k < HUNTING_WHEELSET_DIM; k++) {
            printf(" %7.4f", hypot(c->mu_re[k], c->mu_im[k]));
        }
        putchar('\n');
    }

    {
        const struct hopf_row *h = &r->hopf[0];
        const char *tn = hunting_hopf_type_name(h->type);
        printf("\nV_H = %.4f m/s (the lowest of %zu Hopf point%s in range), omega = %.4f rad/s\n",
               h->speed, r->nhopf, r->nhopf == 1 ? "" : "s", h->omega);
        printf("l1 = %.6g (Kuznetsov), c1_real = %.6g (MatCont): %s\n", h->l1, h->c1_real,
               tn != NULL ? tn : "?");
    }
    if (r->vn_found) {
        printf("V_N = %.4f m/s: %s\n", r->vn, r->note);
    } else {
        printf("V_N: none: %s\n", r->note);
    }
    printf("folds: %zu", r->nfolds);
    for (j = 0, k = 0; j < r->nspecial; j++) {
        if (r->special[j].type == HUNTING_CYCLE_LPC) {
            printf("%s%.4f m/s at %.4g mm", k++ == 0 ? " (" : ", ", r->special[j].speed,
                   r->special[j].amp_mm);
        }
    }
    printf("%s\n", r->nfolds > 0 ? ")" : "");
    if (r->nspecial > r->nfolds) {
        printf("other special points:");
        for (j = 0; j < r->nspecial; j++) {
            if (r->special[j].type != HUNTING_CYCLE_LPC) {
                printf(" %s at %.4f m/s (%.4g mm)", special_name(r->special[j].type),
                       r->special[j].speed, r->special[j].amp_mm);
            }
        }
        putchar('\n');
    }
    printf("stop: %s (%s), %zu points\n", stop_name(r->stop) != NULL ? stop_name(r->stop) : "?",
           stop_explanation(r->stop), r->n);
    printf("\n"
           "A_y = max |y|, A_psi = max |psi| over the cycle; T the period.  A cycle is stable\n"
           "when every Floquet multiplier but the trivial one (1) is inside the unit circle.\n"
           "Point 0 is the Hopf point (amplitude 0); the LPC, PD and NS lines are special\n"
           "points located between two computed points (fold of cycles, period doubling,\n"
           "torus bifurcation).\n");
}

static void cycles_print_json(const struct cli_options *o, const hunting_system *sys,
                              const struct cycle_result *r)
{
    size_t i, j, k;
    int first;

    fputs("{\n", stdout);
    json_hopf_array(r->hopf, r->nhopf);
    printf(",\n  \"hopf_index\": %s,\n  \"branch\": [", r->nhopf > 0 ? "0" : "null");
    for (i = 0; i < r->n; i++) {
        const struct cycle_row *c = &r->rows[i];
        fputs(i == 0 ? "\n    {\"speed\": " : ",\n    {\"speed\": ", stdout);
        cli_json_number(stdout, c->speed);
        fputs(", \"amplitude_mm\": ", stdout);
        cli_json_number(stdout, c->amp_mm);
        fputs(", \"psi_amplitude_mrad\": ", stdout);
        cli_json_number(stdout, c->psi_mrad);
        fputs(", \"period\": ", stdout);
        cli_json_number(stdout, c->period);
        printf(", \"stable\": %s, \"multipliers\": [", c->stable ? "true" : "false");
        for (k = 0; k < HUNTING_WHEELSET_DIM; k++) {
            fputs(k == 0 ? "{\"re\": " : ", {\"re\": ", stdout);
            cli_json_number(stdout, c->mu_re[k]);
            fputs(", \"im\": ", stdout);
            cli_json_number(stdout, c->mu_im[k]);
            fputs("}", stdout);
        }
        fputs("]}", stdout);
    }
    fputs(r->n > 0 ? "\n  ],\n  \"folds\": [" : "],\n  \"folds\": [", stdout);
    for (j = 0, first = 1; j < r->nspecial; j++) {
        const struct cycle_special_row *sp = &r->special[j];
        if (sp->type != HUNTING_CYCLE_LPC) {
            continue;
        }
        fputs(first ? "\n    {\"speed\": " : ",\n    {\"speed\": ", stdout);
        cli_json_number(stdout, sp->speed);
        fputs(", \"amplitude_mm\": ", stdout);
        cli_json_number(stdout, sp->amp_mm);
        fputs(", \"period\": ", stdout);
        cli_json_number(stdout, sp->period);
        fputs("}", stdout);
        first = 0;
    }
    fputs(first ? "],\n  \"special\": [" : "\n  ],\n  \"special\": [", stdout);
    for (j = 0; j < r->nspecial; j++) {
        const struct cycle_special_row *sp = &r->special[j];
        fputs(j == 0 ? "\n    {\"type\": " : ",\n    {\"type\": ", stdout);
        cli_json_string(stdout, special_name(sp->type));
        fputs(", \"speed\": ", stdout);
        cli_json_number(stdout, sp->speed);
        fputs(", \"amplitude_mm\": ", stdout);
        cli_json_number(stdout, sp->amp_mm);
        fputs(", \"period\": ", stdout);
        cli_json_number(stdout, sp->period);
        printf(", \"after\": %zu}", sp->after);
    }
    fputs(r->nspecial > 0 ? "\n  ],\n" : "],\n", stdout);
    fputs("  \"nonlinear_critical_speed\": ", stdout);
    if (r->vn_found) {
        cli_json_number(stdout, r->vn);
    } else {
        fputs("null", stdout);
    }
    printf(",\n  \"nonlinear_critical_at_fold\": %s", r->vn_found && r->vn_at_fold ? "true" : "false");
    fputs(",\n  \"nonlinear_critical_note\": ", stdout);
    cli_json_string(stdout, r->note);
    fputs(",\n  \"stop_reason\": ", stdout);
    if (stop_name(r->stop) != NULL) {
        cli_json_string(stdout, stop_name(r->stop));
    } else {
        fputs("null", stdout);
    }
    fputs(",\n  \"continuation_error\": ", stdout);
    if (r->failed) {
        cli_json_string(stdout, r->failure);
    } else {
        fputs("null", stdout);
    }
    fputs(",\n  \"max_amplitude_mm\": ", stdout);
    cli_json_number(stdout, o->max_amplitude_mm);
    fputs(",\n", stdout);
    json_range(o);
    fputs(",\n", stdout);
    json_model(stdout, o, sys);
    fputs("\n}\n", stdout);
}

static void cycles_print_csv(const struct cycle_result *r)
{
    size_t i, k;

    fputs("speed,amplitude_mm,psi_amplitude_mrad,period,stable", stdout);
    for (k = 0; k < HUNTING_WHEELSET_DIM; k++) {
        printf(",mu%zu_re,mu%zu_im", k + 1, k + 1);
    }
    putchar('\n');
    for (i = 0; i < r->n; i++) {
        const struct cycle_row *c = &r->rows[i];
        cli_csv_number(stdout, c->speed);
        putchar(',');
        cli_csv_number(stdout, c->amp_mm);
        putchar(',');
        cli_csv_number(stdout, c->psi_mrad);
        putchar(',');
        cli_csv_number(stdout, c->period);
        printf(",%d", c->stable ? 1 : 0);
        for (k = 0; k < HUNTING_WHEELSET_DIM; k++) {
            putchar(',');
            cli_csv_number(stdout, c->mu_re[k]);
            putchar(',');
            cli_csv_number(stdout, c->mu_im[k]);
        }
        putchar('\n');
    }
}

/* The bifurcation diagram.  Returns 0 or -1. */
static int cycles_plot(FILE *out, const struct cli_options *o, const struct cycle_result *r)
{
    struct cli_bifurcation_plot p;
    struct cli_plot_mark *marks;
    double *x, *y;
    int *stable;
    char title[512], subtitle[256], desc[256];
    const struct hopf_row *h = &r->hopf[0];
    const char *tn = hunting_hopf_type_name(h->type);
    size_t i, nm = 0;
    int rc;

    x = malloc((r->n + 1) * sizeof *x);
    y = malloc((r->n + 1) * sizeof *y);
    stable = malloc((r->n + 1) * sizeof *stable);
    marks = calloc(r->nspecial + 1, sizeof *marks);
    if (x == NULL || y == NULL || stable == NULL || marks == NULL) {
        free(x);
        free(y);
        free(stable);
        free(marks);
        return -1;
    }
    for (i = 0; i < r->n; i++) {
        x[i] = r->rows[i].speed;
        y[i] = r->rows[i].amp_mm;
        stable[i] = r->rows[i].stable;
    }
    marks[nm].x = h->speed;
    marks[nm].y = 0.0;
    marks[nm].kind = CLI_MARK_HOPF;
    snprintf(marks[nm].label, sizeof marks[nm].label, "V_H = %.3f", h->speed);
    nm++;
    for (i = 0; i < r->nspecial; i++) {
        const struct cycle_special_row *sp = &r->special[i];
        struct cli_plot_mark *m = &marks[nm++];
        m->x = sp->speed;
        m->y = sp->amp_mm;
        m->after = sp->after;
        m->kind = sp->type == HUNTING_CYCLE_LPC ? CLI_MARK_FOLD : CLI_MARK_OTHER;
        if (r->vn_found && r->vn_at_fold && sp->type == HUNTING_CYCLE_LPC && sp->speed == r->vn) {
            snprintf(m->label, sizeof m->label, "V_N = %.3f", sp->speed);
        } else {
            snprintf(m->label, sizeof m->label, "%s %.3f", special_name(sp->type), sp->speed);
        }
    }

    conicity_description(o, desc, sizeof desc);
    snprintf(title, sizeof title, "Hunting limit cycles: conicity %s, flange %s", desc,
             o->flange);
    if (r->vn_found) {
        snprintf(subtitle, sizeof subtitle,
                 "V_H = %.4f m/s (l1 = %.4g, %s), V_N = %.4f m/s%s, stop: %s", h->speed, h->l1,
                 tn != NULL ? tn : "?", r->vn, r->vn_at_fold ? "" : " (end of computed branch)",
                 stop_name(r->stop) != NULL ? stop_name(r->stop) : "?");
    } else {
        snprintf(subtitle, sizeof subtitle, "V_H = %.4f m/s (l1 = %.4g, %s), no V_N, stop: %s",
                 h->speed, h->l1, tn != NULL ? tn : "?",
                 stop_name(r->stop) != NULL ? stop_name(r->stop) : "?");
    }
    memset(&p, 0, sizeof p);
    p.title = title;
    p.subtitle = subtitle;
    p.xlabel = "forward speed v [m/s]";
    p.ylabel = "lateral amplitude max |y| [mm]";
    p.x = x;
    p.y = y;
    p.stable = stable;
    p.n = r->n;
    p.eq_x = h->speed;
    /* Straight running is stable on the side of V_H where the critical pair
     * has Re < 0, when no other eigenvalue is unstable. */
    p.eq_stable_below = h->unstable == 0 && h->dmu > 0;
    p.eq_stable_above = h->unstable == 0 && h->dmu < 0;
    p.marks = marks;
    p.nmarks = nm;
    rc = cli_plot_bifurcation_svg(out, &p);
    free(x);
    free(y);
    free(stable);
    free(marks);
    return rc;
}

static int run_cycles(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    struct cycle_result r;
    FILE *plot = NULL;
    int rc;

    memset(&r, 0, sizeof r);
    rc = check_speed_range(o);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    rc = build_system(o, o->vmin, &sys);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    /* Open the plot file first, so that a bad path fails before the work. */
    if (o->plot != NULL) {
        plot = fopen(o->plot, "w");
        if (plot == NULL) {
            fprintf(stderr, "hunting: --plot: cannot open \"%s\" for writing: %s\n", o->plot,
                    strerror(errno));
            hunting_system_free(sys);
            return CLI_EXIT_USAGE;
        }
    }

    rc = compute_cycles(o, sys, &r);
    if (rc == CLI_EXIT_OK) {
        switch (o->format) {
        case FMT_TEXT: cycles_print_text(o, &r); break;
        case FMT_JSON: cycles_print_json(o, sys, &r); break;
        case FMT_CSV: cycles_print_csv(&r); break;
        }
    }
    if (plot != NULL) {
        int ok = rc == CLI_EXIT_OK && r.nhopf > 0;
        if (ok && cycles_plot(plot, o, &r) != 0) {
            fprintf(stderr, "hunting: --plot: error writing \"%s\"\n", o->plot);
            ok = 0;
            rc = CLI_EXIT_NUMERIC;
        }
        if (fclose(plot) != 0 && ok) {
            fprintf(stderr, "hunting: --plot: error writing \"%s\"\n", o->plot);
            ok = 0;
            rc = CLI_EXIT_NUMERIC;
        }
        if (!ok) {
            if (rc == CLI_EXIT_OK) {
                fprintf(stderr, "hunting: --plot: no Hopf point in range, no diagram written\n");
            }
            remove(o->plot);
        }
    }
    if (rc == CLI_EXIT_OK && r.failed) {
        fprintf(stderr, "hunting: cycles: warning: the continuation stopped early: %s; the "
                        "branch computed up to there is shown (%zu points)\n", r.failure, r.n);
        rc = CLI_EXIT_NUMERIC;
    }
    cycle_result_free(&r);
    hunting_system_free(sys);
    return rc;
}

/* ---------------------------------------------------------- simulate */

struct sim_sample {
    double t, x[HUNTING_WHEELSET_DIM];
};

/* max |y| and the range of y over [ta, tb] of the trajectory: at every stored
 * point and at 7 dense-output points inside each step. */
static int trajectory_y_range(const hunting_trajectory *tr, double ta, double tb, double *ymin,
                              double *ymax)
{
    size_t i, n = hunting_trajectory_count(tr);
    double tprev = 0.0, x[HUNTING_WHEELSET_DIM];
    int st, first = 1, k;

    *ymin = 0.0;
    *ymax = 0.0;
    for (i = 0; i < n; i++) {
        double t;
        if ((st = hunting_trajectory_point(tr, i, &t, x)) != HUNTING_OK) {
            return st;
        }
        if (i > 0 && t > ta) {
            for (k = 1; k < 8; k++) {
                double ts = tprev + (t - tprev) * k / 8.0;
                double xs[HUNTING_WHEELSET_DIM];
                if (ts < ta || ts > tb) {
                    continue;
                }
                if ((st = hunting_trajectory_eval(tr, ts, xs)) != HUNTING_OK) {
                    return st;
                }
                *ymin = first ? xs[0] : fmin(*ymin, xs[0]);
                *ymax = first ? xs[0] : fmax(*ymax, xs[0]);
                first = 0;
            }
        }
        if (t >= ta && t <= tb) {
            *ymin = first ? x[0] : fmin(*ymin, x[0]);
            *ymax = first ? x[0] : fmax(*ymax, x[0]);
            first = 0;
        }
        tprev = t;
    }
    return HUNTING_OK;
}

static int run_simulate(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    hunting_trajectory *tr = NULL;
    struct sim_sample *smp = NULL;
    double x0[HUNTING_WHEELSET_DIM], tend, xe[HUNTING_WHEELSET_DIM], ta, ymin, ymax;
    size_t n = 0, k, steps;
    char failure[600] = "";
    char desc[4096];
    int rc, st, failed = 0;

    if (!o->speed_given) {
        fprintf(stderr, "hunting simulate: --speed is required (see 'hunting simulate --help')\n");
        return CLI_EXIT_USAGE;
    }
    if (!(o->speed > 0)) {
        fprintf(stderr, "hunting: --speed: %g must be > 0 m/s\n", o->speed);
        return CLI_EXIT_USAGE;
    }
    rc = build_system(o, o->speed, &sys);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    if (hunting_system_dim(sys) != HUNTING_WHEELSET_DIM) {
        fprintf(stderr, "hunting: simulate: unexpected state dimension %zu\n",
                hunting_system_dim(sys));
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    x0[HUNTING_WHEELSET_Y] = 1e-3 * o->y0_mm;
    x0[HUNTING_WHEELSET_DY] = 0.0;
    x0[HUNTING_WHEELSET_PSI] = 1e-3 * o->psi0_mrad;
    x0[HUNTING_WHEELSET_DPSI] = 0.0;

    st = hunting_integrate(sys, x0, 0.0, o->t1, o->rtol, CLI_SIMULATE_ATOL, 0, &tr);
    if (st != HUNTING_OK) {
        const char *detail = hunting_last_error();
        if (tr == NULL) {
            report_library_error("simulate: time integration failed", st);
            rc = CLI_EXIT_NUMERIC;
            goto done;
        }
        failed = 1;
        snprintf(failure, sizeof failure, "%s%s%s%s", detail != NULL ? detail : "",
                 detail != NULL && detail[0] != '\0' ? " (" : "", hunting_strerror(st),
                 detail != NULL && detail[0] != '\0' ? ")" : "");
    }
    steps = hunting_trajectory_count(tr) - 1;
    if ((st = hunting_trajectory_point(tr, steps, &tend, xe)) != HUNTING_OK) {
        report_library_error("simulate: reading the trajectory", st);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    if (!failed) {
        tend = o->t1; /* the last point is t1 itself */
    }

    /* Resample at N equally spaced times (only up to where the run got). */
    smp = calloc(o->samples, sizeof *smp);
    if (smp == NULL) {
        fprintf(stderr, "hunting: out of memory\n");
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    for (k = 0; k < o->samples; k++) {
        double t = k + 1 == o->samples ? o->t1 : o->t1 * (double)k / (double)(o->samples - 1);
        if (t > tend) {
            break;
        }
        smp[n].t = t;
        if ((st = hunting_trajectory_eval(tr, t, smp[n].x)) != HUNTING_OK) {
            report_library_error("simulate: dense output", st);
            rc = CLI_EXIT_NUMERIC;
            goto done;
        }
        n++;
    }
    ta = 0.8 * tend;
    if ((st = trajectory_y_range(tr, ta, tend, &ymin, &ymax)) != HUNTING_OK) {
        report_library_error("simulate: reading the trajectory", st);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }

    conicity_description(o, desc, sizeof desc);
    if (o->format == FMT_CSV) {
        puts("t,y_mm,dy,psi_mrad,dpsi");
        for (k = 0; k < n; k++) {
            cli_csv_number(stdout, smp[k].t);
            putchar(',');
            cli_csv_number(stdout, 1e3 * smp[k].x[HUNTING_WHEELSET_Y]);
            putchar(',');
            cli_csv_number(stdout, smp[k].x[HUNTING_WHEELSET_DY]);
            putchar(',');
            cli_csv_number(stdout, 1e3 * smp[k].x[HUNTING_WHEELSET_PSI]);
            putchar(',');
            cli_csv_number(stdout, smp[k].x[HUNTING_WHEELSET_DPSI]);
            putchar('\n');
        }
    } else if (o->format == FMT_JSON) {
        fputs("{\n  \"speed\": ", stdout);
        cli_json_number(stdout, o->speed);
        fputs(",\n  \"initial_state\": {\"y_mm\": ", stdout);
        cli_json_number(stdout, o->y0_mm);
        fputs(", \"dy\": 0, \"psi_mrad\": ", stdout);
        cli_json_number(stdout, o->psi0_mrad);
        fputs(", \"dpsi\": 0},\n  \"t1\": ", stdout);
        cli_json_number(stdout, o->t1);
        fputs(",\n  \"t_reached\": ", stdout);
        cli_json_number(stdout, tend);
        fputs(",\n  \"rtol\": ", stdout);
        cli_json_number(stdout, o->rtol);
        fputs(",\n  \"atol\": ", stdout);
        cli_json_number(stdout, CLI_SIMULATE_ATOL);
        printf(",\n  \"steps\": %zu,\n  \"samples\": [", steps);
        for (k = 0; k < n; k++) {
            fputs(k == 0 ? "\n    {\"t\": " : ",\n    {\"t\": ", stdout);
            cli_json_number(stdout, smp[k].t);
            fputs(", \"y_mm\": ", stdout);
            cli_json_number(stdout, 1e3 * smp[k].x[HUNTING_WHEELSET_Y]);
            fputs(", \"dy\": ", stdout);
            cli_json_number(stdout, smp[k].x[HUNTING_WHEELSET_DY]);
            fputs(", \"psi_mrad\": ", stdout);
            cli_json_number(stdout, 1e3 * smp[k].x[HUNTING_WHEELSET_PSI]);
            fputs(", \"dpsi\": ", stdout);
            cli_json_number(stdout, smp[k].x[HUNTING_WHEELSET_DPSI]);
            fputs("}", stdout);
        }
        fputs(n > 0 ? "\n  ],\n  \"amplitude_window\": [" : "],\n  \"amplitude_window\": [",
              stdout);
        cli_json_number(stdout, ta);
        fputs(", ", stdout);
        cli_json_number(stdout, tend);
        fputs("],\n  \"amplitude_y_mm\": ", stdout);
        cli_json_number(stdout, 1e3 * fmax(fabs(ymin), fabs(ymax)));
        fputs(",\n  \"y_range_mm\": [", stdout);
        cli_json_number(stdout, 1e3 * ymin);
        fputs(", ", stdout);
        cli_json_number(stdout, 1e3 * ymax);
        fputs("],\n  \"integration_error\": ", stdout);
        if (failed) {
            cli_json_string(stdout, failure);
        } else {
            fputs("null", stdout);
        }
        fputs(",\n", stdout);
        json_model(stdout, o, sys);
        fputs("\n}\n", stdout);
    } else {
        printf("Simulation at v = %g m/s from y = %g mm, psi = %g mrad (y' = psi' = 0), "
               "t in [0, %g] s\n", o->speed, o->y0_mm, o->psi0_mrad, o->t1);
        printf("model: conicity %s, flange %s\n", desc, o->flange);
        printf("Dormand-Prince 5(4), rtol %g, atol %g: %zu steps\n\n", o->rtol,
               CLI_SIMULATE_ATOL, steps);
        printf("       t [s]       y [mm]     y' [m/s]   psi [mrad]  psi' [rad/s]\n");
        for (k = 0; k < n; k++) {
            printf("%12.6f %12.6g %12.6g %12.6g %13.6g\n", smp[k].t,
                   1e3 * smp[k].x[HUNTING_WHEELSET_Y], smp[k].x[HUNTING_WHEELSET_DY],
                   1e3 * smp[k].x[HUNTING_WHEELSET_PSI], smp[k].x[HUNTING_WHEELSET_DPSI]);
        }
        printf("\namplitude of y over the last 20 %% of the run (t in [%g, %g] s): %.6g mm "
               "(y from %.6g to %.6g mm)\n",
               ta, tend, 1e3 * fmax(fabs(ymin), fabs(ymax)), 1e3 * ymin, 1e3 * ymax);
    }
    if (failed) {
        fprintf(stderr, "hunting: simulate: warning: the integration stopped at t = %.9g s: %s; "
                        "the trajectory up to there is shown\n", tend, failure);
        rc = CLI_EXIT_NUMERIC;
    }

done:
    free(smp);
    hunting_trajectory_free(tr);
    hunting_system_free(sys);
    return rc;
}

/* ------------------------------------------------ two-parameter commands */

/* Unit of a wheelset parameter, for axis labels and text ("" when none). */
static const char *param_unit(const char *name)
{
    static const struct {
        const char *name, *unit;
    } units[] = {{"m", "kg"},    {"J", "kg m^2"}, {"r0", "m"},   {"b", "m"},
                 {"b1", "m"},    {"K1x", "N/m"},  {"K1y", "N/m"}, {"f11", "N"},
                 {"f22", "N"},   {"W", "N"},      {"lam_scale", "1"}};
    size_t k;

    for (k = 0; k < sizeof units / sizeof units[0]; k++) {
        if (strcmp(units[k].name, name) == 0) {
            return units[k].unit;
        }
    }
    return "";
}

/* "K1x [N/m]" */
static void param_label(char *buf, size_t size, const char *name)
{
    const char *u = param_unit(name);
    snprintf(buf, size, u[0] != '\0' ? "%s [%s]" : "%s", name, u);
}

static void print_param_names(FILE *out, const hunting_system *sys)
{
    size_t i, n = hunting_system_nparams(sys);
    int first = 1;

    for (i = 0; i < n; i++) {
        const char *name = hunting_system_param_name(sys, i);
        if (i == HUNTING_WHEELSET_V || name == NULL) {
            continue;
        }
        fprintf(out, "%s%s", first ? "" : " ", name);
        first = 0;
    }
}

/* The index of a parameter named on the command line; not the speed.
 * Returns an exit code. */
static int resolve_param(const hunting_system *sys, const char *option, const char *name,
                         size_t *idx)
{
    if (hunting_system_param_index(sys, name, idx) != HUNTING_OK) {
        fprintf(stderr, "hunting: %s: unknown parameter \"%s\" (known: ", option, name);
        print_param_names(stderr, sys);
        fputs(")\n", stderr);
        return CLI_EXIT_USAGE;
    }
    if (*idx == HUNTING_WHEELSET_V) {
        fprintf(stderr, "hunting: %s: \"%s\" is the speed, in which the Hopf points are sought; "
                        "name another parameter (see --vmin/--vmax for the speed)\n",
                option, name);
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* Check that the model accepts value for parameter idx (its physical
 * range).  Returns an exit code. */
static int check_param_value(const hunting_system *sys, size_t idx, const char *option,
                             double value)
{
    hunting_system *w = NULL;
    int st = hunting_system_copy(&w, sys);

    if (st != HUNTING_OK) {
        report_library_error("copying the model", st);
        return CLI_EXIT_NUMERIC;
    }
    st = hunting_system_set_param(w, idx, value);
    hunting_system_free(w);
    if (st != HUNTING_OK) {
        char what[96];
        snprintf(what, sizeof what, "%s: %s = %g", option, hunting_system_param_name(sys, idx),
                 value);
        report_library_error(what, st);
        return st == HUNTING_ENOMEM ? CLI_EXIT_NUMERIC : CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* The two parameters of a plane and their ranges: from --params, --range1,
 * --range2, defaults 0.25 to 4 times the model's values.  Returns an exit
 * code. */
static int plane_setup(const struct cli_options *o, const hunting_system *sys, size_t *ip,
                       double range[2][2])
{
    static const char *const range_option[2] = {"--range1", "--range2"};
    int rc, k;

    if (o->nparams != 2) {
        fprintf(stderr, "hunting %s: --params P1,P2 is required (see 'hunting %s --help')\n",
                o->command_name, o->command_name);
        return CLI_EXIT_USAGE;
    }
    for (k = 0; k < 2; k++) {
        if ((rc = resolve_param(sys, "--params", o->params[k], &ip[k])) != CLI_EXIT_OK) {
            return rc;
        }
    }
    if (ip[0] == ip[1]) {
        fprintf(stderr, "hunting: --params: %s,%s names the same parameter twice\n",
                o->params[0], o->params[1]);
        return CLI_EXIT_USAGE;
    }
    for (k = 0; k < 2; k++) {
        if (o->range_given[k]) {
            range[k][0] = o->range[k][0];
            range[k][1] = o->range[k][1];
        } else {
            double v = 0.0;
            hunting_system_get_param(sys, ip[k], &v);
            if (!(v > 0)) {
                fprintf(stderr, "hunting: %s: %s is %g in the model, so there is no default "
                                "range (0.25 to 4 times the value); give %s A:B\n",
                        range_option[k], o->params[k], v, range_option[k]);
                return CLI_EXIT_USAGE;
            }
            range[k][0] = 0.25 * v;
            range[k][1] = 4.0 * v;
        }
        if ((rc = check_param_value(sys, ip[k], range_option[k], range[k][0])) != CLI_EXIT_OK ||
            (rc = check_param_value(sys, ip[k], range_option[k], range[k][1])) != CLI_EXIT_OK) {
            return rc;
        }
    }
    return CLI_EXIT_OK;
}

/* Open the --plot file before the work, so that a bad path fails early.
 * Returns an exit code. */
static int open_plot(const struct cli_options *o, FILE **plot)
{
    *plot = NULL;
    if (o->plot == NULL) {
        return CLI_EXIT_OK;
    }
    *plot = fopen(o->plot, "w");
    if (*plot == NULL) {
        fprintf(stderr, "hunting: --plot: cannot open \"%s\" for writing: %s\n", o->plot,
                strerror(errno));
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* Finish the plot file: write it with writer when ok, else remove it.
 * Returns the new exit code. */
static int close_plot(const struct cli_options *o, FILE *plot, int ok, int written, int rc,
                      const char *why_not)
{
    if (plot == NULL) {
        return rc;
    }
    if (ok && !written) {
        fprintf(stderr, "hunting: --plot: error writing \"%s\"\n", o->plot);
        ok = 0;
        rc = CLI_EXIT_NUMERIC;
    }
    if (fclose(plot) != 0 && ok) {
        fprintf(stderr, "hunting: --plot: error writing \"%s\"\n", o->plot);
        ok = 0;
        rc = CLI_EXIT_NUMERIC;
    }
    if (!ok) {
        if (rc == CLI_EXIT_OK && why_not != NULL) {
            fprintf(stderr, "hunting: --plot: %s, no picture written\n", why_not);
        }
        remove(o->plot);
    }
    return rc;
}

/* "range": {...} speed range (as json_range) and a parameter's range. */
static void json_param_range(const char *name, const double *r)
{
    cli_json_string(stdout, name);
    fputs(": [", stdout);
    cli_json_number(stdout, r[0]);
    fputs(", ", stdout);
    cli_json_number(stdout, r[1]);
    fputs("]", stdout);
}

/* One "name": value member with a leading ", " unless first. */
static void json_member(const char *name, double v, int first)
{
    if (!first) {
        fputs(", ", stdout);
    }
    cli_json_string(stdout, name);
    fputs(": ", stdout);
    cli_json_number(stdout, v);
}

/* CSV field: empty for NaN. */
static void csv_field(double v)
{
    if (!isnan(v)) {
        cli_csv_number(stdout, v);
    }
}

/* Curves read from the library. */
struct curve_row {
    double p1, p2, p3, omega, l1, c1;
};

struct curve_special_row {
    int type;
    double p1, p2, l2, c2;
    size_t after; /* the first curve point after it */
};

struct curve_data {
    struct curve_row *pts;
    size_t n;
    struct curve_special_row *sp;
    size_t nsp;
};

static void curve_data_free(struct curve_data *d)
{
    free(d->pts);
    free(d->sp);
    memset(d, 0, sizeof *d);
}

/* Returns an exit code. */
static int read_curve(const hunting_curve *c, struct curve_data *d)
{
    size_t i, n = hunting_curve_count(c), ns = hunting_curve_special_count(c);
    int st;

    memset(d, 0, sizeof *d);
    d->pts = calloc(n + 1, sizeof *d->pts);
    d->sp = calloc(ns + 1, sizeof *d->sp);
    if (d->pts == NULL || d->sp == NULL) {
        fprintf(stderr, "hunting: out of memory\n");
        curve_data_free(d);
        return CLI_EXIT_NUMERIC;
    }
    for (i = 0; i < n; i++) {
        struct curve_row *r = &d->pts[i];
        st = hunting_curve_point(c, i, &r->p1, &r->p2, &r->p3, &r->omega, &r->l1, &r->c1);
        if (st != HUNTING_OK) {
            report_library_error("reading a curve point", st);
            curve_data_free(d);
            return CLI_EXIT_NUMERIC;
        }
    }
    for (i = 0; i < ns; i++) {
        struct curve_special_row *r = &d->sp[i];
        st = hunting_curve_special(c, i, &r->type, &r->p1, &r->p2, &r->l2, &r->c2, &r->after);
        if (st != HUNTING_OK) {
            report_library_error("reading a special point", st);
            curve_data_free(d);
            return CLI_EXIT_NUMERIC;
        }
    }
    d->n = n;
    d->nsp = ns;
    return CLI_EXIT_OK;
}

static const char *curve_special_name(int type)
{
    const char *name = hunting_curve_special_name(type);
    return name != NULL ? name : "?";
}

static const char *onset_name(double l1)
{
    return l1 < 0 ? "supercritical" : l1 > 0 ? "subcritical" : isnan(l1) ? "?" : "degenerate";
}

static int l1_sign(double l1)
{
    return l1 < 0 ? -1 : l1 > 0 ? 1 : 0;
}

/* Common styles of the two-parameter pictures. */
#define COLOR_SUPER "#1f5fbf"
#define COLOR_SUB "#c0392b"
#define COLOR_LINE "#111111"
#define COLOR_GH "#7d3c98"
static const struct cli_plot_style twopar_styles[] = {
    {COLOR_SUPER, 2.2, 0}, /* 0: l1 < 0 */
    {COLOR_SUB, 2.2, 1},   /* 1: l1 > 0 */
    {"#808080", 2.2, 0},   /* 2: l1 = 0 or unknown */
    {COLOR_LINE, 2.4, 0},  /* 3: a critical line, a speed along it */
};

static int style_of_sign(int sign)
{
    return sign < 0 ? 0 : sign > 0 ? 1 : 2;
}

/* ------------------------------------------------------- hopf-curve */

struct hcurve_result {
    struct curve_data d;
    int started;       /* 0: no Hopf point at --from */
    int failed;        /* the continuation stopped on an error (partial curve) */
    char failure[600];
    char note[400];
};

/* Sign runs of l1 along the curve, as text lines "  l1 < 0 ... for P in [a, b]". */
static void hcurve_print_runs(const struct cli_options *o, const struct curve_data *d)
{
    size_t i = 0;

    while (i < d->n) {
        int s = l1_sign(d->pts[i].l1);
        size_t j = i;
        double pa, pb, va, vb;
        size_t k;
        while (j + 1 < d->n && l1_sign(d->pts[j + 1].l1) == s) {
            j++;
        }
        pa = d->pts[i].p2;
        pb = d->pts[j].p2;
        va = d->pts[i].p1;
        vb = d->pts[j].p1;
        /* extend the run to the GH points at its ends */
        for (k = 0; k < d->nsp; k++) {
            const struct curve_special_row *sp = &d->sp[k];
            if (sp->type != HUNTING_CURVE_GH) {
                continue;
            }
            if (sp->after == i && i > 0) {
                pa = sp->p2;
                va = sp->p1;
            }
            if (sp->after == j + 1) {
                pb = sp->p2;
                vb = sp->p1;
            }
        }
        printf("  l1 %s 0 (%s) for %s from %.6g to %.6g (V_H from %.4f to %.4f m/s)\n",
               s < 0 ? "<" : s > 0 ? ">" : "=", onset_name(d->pts[i].l1), o->param, pa, pb, va,
               vb);
        i = j + 1;
    }
}

static void hcurve_print_text(const struct cli_options *o, const struct hcurve_result *r)
{
    char desc[4096];
    const struct curve_data *d = &r->d;
    size_t i;

    conicity_description(o, desc, sizeof desc);
    printf("Hopf curve in (%s, v): %s from %g to %g, v in [%g, %g] m/s\n", o->param, o->param,
           o->from, o->to, o->vmin, o->vmax);
    printf("model: conicity %s, flange %s\n\n", desc, o->flange);
    if (!r->started) {
        printf("No Hopf point: %s.\n", r->note);
        return;
    }
    printf("   # %14s  V_H [m/s]  omega [rad/s]  l1 (Kuznetsov)  c1_real (MatCont)  onset\n",
           o->param);
    for (i = 0; i < d->n; i++) {
        const struct curve_row *p = &d->pts[i];
        printf("%4zu %14.6g %10.4f %14.4f %15.6g %18.6g  %s\n", i, p->p2, p->p1, p->omega, p->l1,
               p->c1, onset_name(p->l1));
    }
    printf("\nspecial points:%s\n", d->nsp == 0 ? " none" : "");
    for (i = 0; i < d->nsp; i++) {
        const struct curve_special_row *sp = &d->sp[i];
        printf("  %-3s at %s = %.10g, V_H = %.6f m/s", curve_special_name(sp->type), o->param,
               sp->p2, sp->p1);
        if (sp->type == HUNTING_CURVE_GH) {
            printf(", l2 = %.6g, c2_real = %.6g", sp->l2, sp->c2);
        }
        putchar('\n');
    }
    printf("\nonset along the curve:\n");
    hcurve_print_runs(o, d);
    printf("\n%s\n", r->note);
    printf("\n"
           "l1 = Re(c)/(2 omega) (Kuznetsov), c1_real = Re(c)/2 (MatCont); only the sign is\n"
           "convention-free: l1 < 0 a supercritical onset (a small stable cycle grows\n"
           "gently), l1 > 0 subcritical (a jump).  GH: generalised Hopf point, l1 = 0, with\n"
           "the second Lyapunov coefficient l2 (Kuznetsov) / c2_real (MatCont).\n");
}

static void hcurve_print_json(const struct cli_options *o, const hunting_system *sys,
                              const struct hcurve_result *r)
{
    const struct curve_data *d = &r->d;
    size_t i;
    int first;

    fputs("{\n  \"parameter\": ", stdout);
    cli_json_string(stdout, o->param);
    fputs(",\n  \"from\": ", stdout);
    cli_json_number(stdout, o->from);
    fputs(",\n  \"to\": ", stdout);
    cli_json_number(stdout, o->to);
    fputs(",\n  \"points\": [", stdout);
    for (i = 0; i < d->n; i++) {
        const struct curve_row *p = &d->pts[i];
        fputs(i == 0 ? "\n    {" : ",\n    {", stdout);
        json_member(o->param, p->p2, 1);
        json_member("speed", p->p1, 0);
        json_member("omega", p->omega, 0);
        json_member("l1", p->l1, 0);
        json_member("c1_real", p->c1, 0);
        fputs("}", stdout);
    }
    fputs(d->n > 0 ? "\n  ],\n  \"gh\": [" : "],\n  \"gh\": [", stdout);
    for (i = 0, first = 1; i < d->nsp; i++) {
        const struct curve_special_row *sp = &d->sp[i];
        if (sp->type != HUNTING_CURVE_GH) {
            continue;
        }
        fputs(first ? "\n    {" : ",\n    {", stdout);
        json_member(o->param, sp->p2, 1);
        json_member("speed", sp->p1, 0);
        json_member("l2", sp->l2, 0);
        json_member("c2_real", sp->c2, 0);
        fputs("}", stdout);
        first = 0;
    }
    fputs(first ? "],\n  \"special\": [" : "\n  ],\n  \"special\": [", stdout);
    for (i = 0; i < d->nsp; i++) {
        const struct curve_special_row *sp = &d->sp[i];
        fputs(i == 0 ? "\n    {\"type\": " : ",\n    {\"type\": ", stdout);
        cli_json_string(stdout, curve_special_name(sp->type));
        json_member(o->param, sp->p2, 0);
        json_member("speed", sp->p1, 0);
        fputs("}", stdout);
    }
    fputs(d->nsp > 0 ? "\n  ],\n  \"note\": " : "],\n  \"note\": ", stdout);
    cli_json_string(stdout, r->note);
    fputs(",\n  \"continuation_error\": ", stdout);
    if (r->failed) {
        cli_json_string(stdout, r->failure);
    } else {
        fputs("null", stdout);
    }
    fputs(",\n", stdout);
    json_range(o);
    fputs(",\n", stdout);
    json_model(stdout, o, sys);
    fputs("\n}\n", stdout);
}

static void hcurve_print_csv(const struct cli_options *o, const struct hcurve_result *r)
{
    size_t i;

    printf("%s,speed,omega,l1,c1_real\n", o->param);
    for (i = 0; i < r->d.n; i++) {
        const struct curve_row *p = &r->d.pts[i];
        csv_field(p->p2);
        putchar(',');
        csv_field(p->p1);
        putchar(',');
        csv_field(p->omega);
        putchar(',');
        csv_field(p->l1);
        putchar(',');
        csv_field(p->c1);
        putchar('\n');
    }
}

/* V_H against P, solid / dashed by the sign of l1, the GH points inserted
 * into the line and marked.  Returns 0 or -1. */
static int hcurve_plot(FILE *out, const struct cli_options *o, const struct hcurve_result *r)
{
    const struct curve_data *d = &r->d;
    size_t cap = 2 * d->n + d->nsp + 2, nv = 0, nm = 0, i, j;
    double *x = malloc(cap * sizeof *x), *y = malloc(cap * sizeof *y);
    int *sign = malloc(cap * sizeof *sign), *seg = malloc(cap * sizeof *seg);
    struct cli_plot_marker *marks = calloc(d->nsp + 1, sizeof *marks);
    struct cli_plot_legend legend[4];
    struct cli_plot_series series;
    struct cli_plot_panel panel;
    struct cli_plot_chart chart;
    char title[512], subtitle[256], desc[256], xlabel[64];
    size_t ngh = 0, nother = 0, nlegend = 0;
    int rc = -1;

    if (x == NULL || y == NULL || sign == NULL || seg == NULL || marks == NULL) {
        goto done;
    }
    /* vertices: the points, with each GH point (sign 0) before the first
     * point after it, and a midpoint where l1 changes sign unlocated */
    for (i = 0; i < d->n; i++) {
        int s = l1_sign(d->pts[i].l1), gh_here = 0;
        for (j = 0; j < d->nsp; j++) {
            if (d->sp[j].type == HUNTING_CURVE_GH && d->sp[j].after == i && i > 0) {
                x[nv] = d->sp[j].p2;
                y[nv] = d->sp[j].p1;
                sign[nv++] = 0;
                gh_here = 1;
            }
        }
        if (i > 0 && !gh_here && s != 0 && sign[nv - 1] != 0 && s != sign[nv - 1]) {
            x[nv] = 0.5 * (x[nv - 1] + d->pts[i].p2);
            y[nv] = 0.5 * (y[nv - 1] + d->pts[i].p1);
            sign[nv++] = 0;
        }
        x[nv] = d->pts[i].p2;
        y[nv] = d->pts[i].p1;
        sign[nv++] = s;
    }
    for (i = 0; i + 1 < nv; i++) {
        int s = sign[i] != 0 ? sign[i] : sign[i + 1];
        seg[i] = style_of_sign(s);
    }
    for (j = 0; j < d->nsp; j++) {
        const struct curve_special_row *sp = &d->sp[j];
        struct cli_plot_marker *m;
        if (sp->type == HUNTING_CURVE_END) {
            continue;
        }
        m = &marks[nm++];
        m->x = sp->p2;
        m->y = sp->p1;
        if (sp->type == HUNTING_CURVE_GH) {
            m->shape = CLI_SHAPE_DIAMOND;
            m->color = COLOR_GH;
            snprintf(m->label, sizeof m->label, "GH %s = %.4g, %.2f m/s", o->param, sp->p2, sp->p1);
            ngh++;
        } else {
            m->shape = CLI_SHAPE_TRIANGLE;
            m->color = "#1e8449";
            snprintf(m->label, sizeof m->label, "%s", curve_special_name(sp->type));
            nother++;
        }
    }
    legend[nlegend++] = (struct cli_plot_legend){CLI_LEGEND_LINE, 0, 0, NULL,
                                                 "l1 < 0: supercritical\nonset (gentle)"};
    legend[nlegend++] = (struct cli_plot_legend){CLI_LEGEND_LINE, 1, 0, NULL,
                                                 "l1 > 0: subcritical\nonset (a jump)"};
    if (ngh > 0) {
        legend[nlegend++] = (struct cli_plot_legend){CLI_LEGEND_MARKER, 0, CLI_SHAPE_DIAMOND,
                                                     COLOR_GH, "generalised Hopf\n(GH), l1 = 0"};
    }
    if (nother > 0) {
        legend[nlegend++] = (struct cli_plot_legend){CLI_LEGEND_MARKER, 0, CLI_SHAPE_TRIANGLE,
                                                     "#1e8449", "BT / ZH / HH point"};
    }
    conicity_description(o, desc, sizeof desc);
    snprintf(title, sizeof title, "Hopf curve in (%s, v): conicity %s, flange %s", o->param, desc,
             o->flange);
    snprintf(subtitle, sizeof subtitle, "Hopf speed of straight running against %s; %zu points, "
             "%zu GH point%s", o->param, d->n, ngh, ngh == 1 ? "" : "s");
    param_label(xlabel, sizeof xlabel, o->param);

    memset(&series, 0, sizeof series);
    series.x = x;
    series.y = y;
    series.n = nv;
    series.segment_style = seg;
    memset(&panel, 0, sizeof panel);
    panel.xlabel = xlabel;
    panel.ylabel = "Hopf speed V_H [m/s]";
    panel.series = &series;
    panel.nseries = 1;
    panel.markers = marks;
    panel.nmarkers = nm;
    memset(&chart, 0, sizeof chart);
    chart.title = title;
    chart.subtitle = subtitle;
    chart.styles = twopar_styles;
    chart.nstyles = sizeof twopar_styles / sizeof twopar_styles[0];
    chart.panels = &panel;
    chart.npanels = 1;
    chart.legend = legend;
    chart.nlegend = nlegend;
    rc = cli_plot_chart_svg(out, &chart);
done:
    free(x);
    free(y);
    free(sign);
    free(seg);
    free(marks);
    return rc;
}

static int run_hopf_curve(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    hunting_curve *curve = NULL;
    struct hcurve_result r;
    FILE *plot = NULL;
    size_t ip;
    double scale;
    int rc, st;

    memset(&r, 0, sizeof r);
    if ((rc = check_speed_range(o)) != CLI_EXIT_OK) {
        return rc;
    }
    if (o->param == NULL) {
        fprintf(stderr, "hunting hopf-curve: --param P is required (see 'hunting hopf-curve "
                        "--help')\n");
        return CLI_EXIT_USAGE;
    }
    if (!o->from_given || !o->to_given) {
        fprintf(stderr, "hunting hopf-curve: %s is required (the start and end values of %s)\n",
                !o->from_given ? "--from" : "--to", o->param);
        return CLI_EXIT_USAGE;
    }
    if (o->from == o->to) {
        fprintf(stderr, "hunting: --to: %g equals --from; the curve needs a range\n", o->to);
        return CLI_EXIT_USAGE;
    }
    if ((rc = build_system(o, o->vmin, &sys)) != CLI_EXIT_OK) {
        return rc;
    }
    if ((rc = resolve_param(sys, "--param", o->param, &ip)) != CLI_EXIT_OK ||
        (rc = check_param_value(sys, ip, "--from", o->from)) != CLI_EXIT_OK ||
        (rc = check_param_value(sys, ip, "--to", o->to)) != CLI_EXIT_OK ||
        (rc = open_plot(o, &plot)) != CLI_EXIT_OK) {
        hunting_system_free(sys);
        return rc;
    }
    scale = o->scale_given ? o->scale : fabs(o->to - o->from);

    st = hunting_hopf_curve(sys, HUNTING_WHEELSET_V, ip, o->vmin, o->vmax, NULL, o->from, o->to,
                            CLI_HOPF_CURVE_SPEED_SCALE, scale, 0, &curve);
    if (st == HUNTING_ENOTHOPF) {
        snprintf(r.note, sizeof r.note, "no Hopf point in [%g, %g] m/s at %s = %g: the curve "
                 "cannot start", o->vmin, o->vmax, o->param, o->from);
        hunting_clear_error();
    } else if (st != HUNTING_OK && curve == NULL) {
        report_library_error("hopf-curve: continuation of the Hopf curve failed", st);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    } else {
        if (st != HUNTING_OK) {
            const char *detail = hunting_last_error();
            r.failed = 1;
            snprintf(r.failure, sizeof r.failure, "%s%s%s%s", detail != NULL ? detail : "",
                     detail != NULL && detail[0] != '\0' ? " (" : "", hunting_strerror(st),
                     detail != NULL && detail[0] != '\0' ? ")" : "");
        }
        if ((rc = read_curve(curve, &r.d)) != CLI_EXIT_OK) {
            goto done;
        }
        r.started = r.d.n > 0;
        if (r.d.n > 0) {
            const struct curve_row *last = &r.d.pts[r.d.n - 1];
            size_t k;
            int reached = 0;
            for (k = 0; k < r.d.nsp; k++) {
                reached |= r.d.sp[k].type == HUNTING_CURVE_END;
            }
            if (r.failed) {
                snprintf(r.note, sizeof r.note, "the continuation stopped on a failed step at "
                         "%s = %.6g (V_H = %.4f m/s)", o->param, last->p2, last->p1);
            } else if (reached) {
                snprintf(r.note, sizeof r.note, "the curve reached %s = %g (V_H = %.4f m/s)",
                         o->param, o->to, last->p1);
            } else if (r.d.n >= 1000) {
                snprintf(r.note, sizeof r.note, "the curve stopped after %zu points at %s = "
                         "%.6g (the maximum); use a larger --scale for longer steps", r.d.n,
                         o->param, last->p2);
            } else {
                snprintf(r.note, sizeof r.note, "the curve stopped at %s = %.6g, where V_H = "
                         "%.4f m/s leaves [%g, %g] m/s", o->param, last->p2, last->p1, o->vmin,
                         o->vmax);
            }
        }
    }

    switch (o->format) {
    case FMT_TEXT: hcurve_print_text(o, &r); break;
    case FMT_JSON: hcurve_print_json(o, sys, &r); break;
    case FMT_CSV: hcurve_print_csv(o, &r); break;
    }
    if (plot != NULL) {
        int ok = r.started, written = ok && hcurve_plot(plot, o, &r) == 0;
        rc = close_plot(o, plot, ok, written, rc, "no Hopf point at --from");
        plot = NULL;
    }
    if (rc == CLI_EXIT_OK && r.failed) {
        fprintf(stderr, "hunting: hopf-curve: warning: the continuation stopped early: %s; the "
                        "curve computed up to there is shown (%zu points)\n", r.failure, r.d.n);
        rc = CLI_EXIT_NUMERIC;
    }

done:
    if (plot != NULL) {
        fclose(plot);
        remove(o->plot);
    }
    curve_data_free(&r.d);
    hunting_curve_free(curve);
    hunting_system_free(sys);
    return rc;
}

/* ---------------------------------------------------- critical line */

struct cline_result {
    size_t ip[2];
    double range[2][2];
    double from;           /* the P2 value the line was started from */
    struct curve_row *pts; /* the line, within the speed range */
    size_t n;
    size_t dropped;        /* points of the library's line outside [vmin, vmax] */
    int side[2];           /* direction of l1 < 0 in P1 and P2: -1 smaller, +1 larger, 0 ? */
    size_t side_at;        /* the point where the sides were checked */
    int side_known;
    char note[900];
};

/* l1 of the Hopf point nearest vnear at (p1, p2); NaN when there is none. */
static double l1_near(const hunting_system *sys, const size_t *ip, double p1, double p2,
                      double vnear, double vmin, double vmax)
{
    hunting_system *w = NULL;
    hunting_hopf_list *h = NULL;
    double l1 = NAN;

    if (hunting_system_copy(&w, sys) == HUNTING_OK &&
        hunting_system_set_param(w, ip[0], p1) == HUNTING_OK &&
        hunting_system_set_param(w, ip[1], p2) == HUNTING_OK &&
        hunting_hopf_find(w, HUNTING_WHEELSET_V, vmin, vmax, NULL, 0, &h) == HUNTING_OK) {
        size_t k, best = (size_t)-1;
        double dbest = INFINITY;
        for (k = 0; k < hunting_hopf_count(h); k++) {
            double v;
            if (hunting_hopf_param(h, k, &v) == HUNTING_OK && fabs(v - vnear) < dbest) {
                dbest = fabs(v - vnear);
                best = k;
            }
        }
        if (best != (size_t)-1) {
            hunting_hopf_lyapunov(h, best, &l1, NULL);
        }
    }
    hunting_hopf_list_free(h);
    hunting_system_free(w);
    hunting_clear_error();
    return l1;
}

/* Which side of the line has l1 < 0: at point k, l1 a little to either side
 * in P1 and in P2 (1e-3 of each range). */
static void cline_sides(const struct cli_options *o, const hunting_system *sys,
                        struct cline_result *r)
{
    const struct curve_row *p;
    int k;

    r->side_known = 0;
    if (r->n == 0) {
        return;
    }
    r->side_at = r->n / 2;
    p = &r->pts[r->side_at];
    for (k = 0; k < 2; k++) {
        double h = 1e-3 * (r->range[k][1] - r->range[k][0]);
        double a1 = k == 0 ? p->p2 - h : p->p2, a2 = k == 0 ? p->p3 : p->p3 - h;
        double b1 = k == 0 ? p->p2 + h : p->p2, b2 = k == 0 ? p->p3 : p->p3 + h;
        double la = l1_near(sys, r->ip, a1, a2, p->p1, o->vmin, o->vmax);
        double lb = l1_near(sys, r->ip, b1, b2, p->p1, o->vmin, o->vmax);
        r->side[k] = !(isfinite(la) && isfinite(lb)) || la == lb ? 0 : lb < la ? 1 : -1;
    }
    r->side_known = r->side[0] != 0 || r->side[1] != 0;
}

/* "smaller K1x and larger K1y" for the direction d (sign -d for the other side). */
static void side_text(char *buf, size_t size, const struct cli_options *o, const int *side,
                      int d)
{
    const char *w[2];
    int k;

    for (k = 0; k < 2; k++) {
        w[k] = side[k] * d > 0 ? "larger" : side[k] * d < 0 ? "smaller" : NULL;
    }
    if (w[0] != NULL && w[1] != NULL) {
        snprintf(buf, size, "%s %s and %s %s", w[0], o->params[0], w[1], o->params[1]);
    } else if (w[0] != NULL) {
        snprintf(buf, size, "%s %s", w[0], o->params[0]);
    } else if (w[1] != NULL) {
        snprintf(buf, size, "%s %s", w[1], o->params[1]);
    } else {
        snprintf(buf, size, "?");
    }
}

/* The critical line on the plane's ranges from the slice P2 = from; the
 * part within the speed range around the start point is kept.  Returns an
 * exit code (0 also for an empty line). */
static int compute_critical_line(const struct cli_options *o, const hunting_system *sys,
                                 double from, struct cline_result *r)
{
    hunting_curve *c = NULL;
    struct curve_data d;
    size_t k, start = 0, lo, hi;
    double dbest = INFINITY;
    int st, rc;

    r->from = from;
    st = hunting_critical_line(sys, HUNTING_WHEELSET_V, r->ip[0], r->ip[1], o->vmin, o->vmax, NULL,
                               r->range[0][0], r->range[0][1], r->range[1][0], r->range[1][1],
                               from, 0, &c);
    if (st != HUNTING_OK) {
        report_library_error("critical line: continuation failed", st);
        hunting_curve_free(c);
        return CLI_EXIT_NUMERIC;
    }
    rc = read_curve(c, &d);
    hunting_curve_free(c);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    if (d.n == 0) {
        snprintf(r->note, sizeof r->note,
                 "No critical line found in the range: the Hopf curve in %s over [%g, %g] at "
                 "%s = %g has no generalised Hopf point (l1 keeps its sign along it, or there is "
                 "no Hopf point in [%g, %g] m/s). A line elsewhere in the plane is not excluded: "
                 "try another --from, or look at the sign of l1 with 'hunting map'",
                 o->params[0], r->range[0][0], r->range[0][1], o->params[1], from, o->vmin,
                 o->vmax);
        curve_data_free(&d);
        return CLI_EXIT_OK;
    }
    /* the start point has P2 = from exactly; keep the run around it inside
     * the speed range */
    for (k = 0; k < d.n; k++) {
        if (fabs(d.pts[k].p3 - from) < dbest) {
            dbest = fabs(d.pts[k].p3 - from);
            start = k;
        }
    }
    lo = hi = start;
    while (lo > 0 && d.pts[lo - 1].p1 >= o->vmin && d.pts[lo - 1].p1 <= o->vmax) {
        lo--;
    }
    while (hi + 1 < d.n && d.pts[hi + 1].p1 >= o->vmin && d.pts[hi + 1].p1 <= o->vmax) {
        hi++;
    }
    r->n = hi - lo + 1;
    r->dropped = d.n - r->n;
    r->pts = malloc(r->n * sizeof *r->pts);
    if (r->pts == NULL) {
        fprintf(stderr, "hunting: out of memory\n");
        curve_data_free(&d);
        return CLI_EXIT_NUMERIC;
    }
    memcpy(r->pts, d.pts + lo, r->n * sizeof *r->pts);
    curve_data_free(&d);
    cline_sides(o, sys, r);
    {
        char sup[128], sub[128], at[160] = "";
        int len;
        len = snprintf(r->note, sizeof r->note,
                       "the critical line: generalised Hopf points (l1 = 0) in the plane (%s, %s) "
                       "with the Hopf speed solved at each; started at %s = %g and continued both "
                       "ways while %s stays in [%g, %g], %s in [%g, %g] and the speed in [%g, %g] "
                       "m/s",
                       o->params[0], o->params[1], o->params[1], from, o->params[0],
                       r->range[0][0], r->range[0][1], o->params[1], r->range[1][0],
                       r->range[1][1], o->vmin, o->vmax);
        if (r->dropped > 0 && len > 0 && (size_t)len < sizeof r->note) {
            len += snprintf(r->note + len, sizeof r->note - (size_t)len,
                            " (%zu point%s beyond the speed range left out)", r->dropped,
                            r->dropped == 1 ? "" : "s");
        }
        if (r->side_known && len > 0 && (size_t)len < sizeof r->note) {
            const struct curve_row *p = &r->pts[r->side_at];
            side_text(sup, sizeof sup, o, r->side, 1);
            side_text(sub, sizeof sub, o, r->side, -1);
            snprintf(at, sizeof at, "%s = %.4g, %s = %.4g", o->params[0], p->p2, o->params[1],
                     p->p3);
            snprintf(r->note + len, sizeof r->note - (size_t)len,
                     ". l1 < 0 (supercritical onset) on the side of %s, l1 > 0 (subcritical) on "
                     "the side of %s (checked at %s)", sup, sub, at);
        }
    }
    return CLI_EXIT_OK;
}

static void cline_json_points(const struct cli_options *o, const struct cline_result *r,
                              const char *indent)
{
    size_t i;

    fputs("[", stdout);
    for (i = 0; i < r->n; i++) {
        const struct curve_row *p = &r->pts[i];
        printf(i == 0 ? "\n%s  {" : ",\n%s  {", indent);
        json_member(o->params[0], p->p2, 1);
        json_member(o->params[1], p->p3, 0);
        json_member("speed", p->p1, 0);
        json_member("omega", p->omega, 0);
        fputs("}", stdout);
    }
    if (r->n > 0) {
        printf("\n%s]", indent);
    } else {
        fputs("]", stdout);
    }
}

static void cline_json_side(const struct cli_options *o, const struct cline_result *r)
{
    int k;

    if (!r->side_known) {
        fputs("null", stdout);
        return;
    }
    fputs("{", stdout);
    for (k = 0; k < 2; k++) {
        if (k > 0) {
            fputs(", ", stdout);
        }
        cli_json_string(stdout, o->params[k]);
        fputs(": ", stdout);
        cli_json_string(stdout, r->side[k] > 0 ? "larger" : r->side[k] < 0 ? "smaller" : "?");
    }
    fputs("}", stdout);
}

static void cline_print_json(const struct cli_options *o, const hunting_system *sys,
                             const struct cline_result *r)
{
    fputs("{\n  \"parameters\": [", stdout);
    cli_json_string(stdout, o->params[0]);
    fputs(", ", stdout);
    cli_json_string(stdout, o->params[1]);
    fputs("],\n  \"ranges\": {", stdout);
    json_param_range(o->params[0], r->range[0]);
    fputs(", ", stdout);
    json_param_range(o->params[1], r->range[1]);
    fputs("},\n  \"from\": ", stdout);
    cli_json_number(stdout, r->from);
    fputs(",\n  \"points\": ", stdout);
    cline_json_points(o, r, "  ");
    fputs(",\n  \"supercritical_side\": ", stdout);
    cline_json_side(o, r);
    printf(",\n  \"points_outside_speed_range\": %zu", r->dropped);
    fputs(",\n  \"note\": ", stdout);
    cli_json_string(stdout, r->note);
    fputs(",\n", stdout);
    json_range(o);
    fputs(",\n", stdout);
    json_model(stdout, o, sys);
    fputs("\n}\n", stdout);
}

static void cline_print_csv(const struct cli_options *o, const struct cline_result *r)
{
    size_t i;

    printf("%s,%s,speed,omega\n", o->params[0], o->params[1]);
    for (i = 0; i < r->n; i++) {
        const struct curve_row *p = &r->pts[i];
        csv_field(p->p2);
        putchar(',');
        csv_field(p->p3);
        putchar(',');
        csv_field(p->p1);
        putchar(',');
        csv_field(p->omega);
        putchar('\n');
    }
}

/* Extent of the line: min and max of P1, P2 and the speed. */
static void cline_extent(const struct cline_result *r, double ext[3][2])
{
    size_t i;
    int k;

    for (k = 0; k < 3; k++) {
        ext[k][0] = INFINITY;
        ext[k][1] = -INFINITY;
    }
    for (i = 0; i < r->n; i++) {
        const double v[3] = {r->pts[i].p2, r->pts[i].p3, r->pts[i].p1};
        for (k = 0; k < 3; k++) {
            ext[k][0] = fmin(ext[k][0], v[k]);
            ext[k][1] = fmax(ext[k][1], v[k]);
        }
    }
}

static void cline_print_summary(const struct cli_options *o, const struct cline_result *r)
{
    double ext[3][2];

    if (r->n == 0) {
        printf("%s.\n", r->note);
        return;
    }
    cline_extent(r, ext);
    printf("critical line: %zu points; %s from %.6g to %.6g, %s from %.6g to %.6g;\n"
           "critical (GH) speed from %.4f to %.4f m/s\n", r->n, o->params[0], ext[0][0],
           ext[0][1], o->params[1], ext[1][0], ext[1][1], ext[2][0], ext[2][1]);
    if (r->side_known) {
        char sup[128];
        side_text(sup, sizeof sup, o, r->side, 1);
        printf("supercritical onset (l1 < 0) on the side of %s\n", sup);
    }
}

static void cline_print_text(const struct cli_options *o, const struct cline_result *r)
{
    char desc[4096];
    size_t i;

    conicity_description(o, desc, sizeof desc);
    printf("Critical line in (%s, %s): %s in [%g, %g], %s in [%g, %g], from %s = %g, v in "
           "[%g, %g] m/s\n", o->params[0], o->params[1], o->params[0], r->range[0][0],
           r->range[0][1], o->params[1], r->range[1][0], r->range[1][1], o->params[1], r->from,
           o->vmin, o->vmax);
    printf("model: conicity %s, flange %s\n\n", desc, o->flange);
    if (r->n > 0) {
        printf("   # %14s %14s  V [m/s]  omega [rad/s]\n", o->params[0], o->params[1]);
        for (i = 0; i < r->n; i++) {
            const struct curve_row *p = &r->pts[i];
            printf("%4zu %14.6g %14.6g %8.4f %14.4f\n", i, p->p2, p->p3, p->p1, p->omega);
        }
        putchar('\n');
    }
    cline_print_summary(o, r);
    if (r->n > 0) {
        printf("\n%s.\n", r->note);
    }
}

/* The parts of a plane panel: the line (series, 0 or 1), its side labels
 * (notes, 0 or 2) and the model's point (a marker, 0 or 1), with counts. */
static void cline_plane_parts(const hunting_system *sys, const struct cline_result *r, double *x,
                              double *y, struct cli_plot_series *series, size_t *nseries,
                              struct cli_plot_note *notes, size_t *nnotes,
                              struct cli_plot_marker *mark, size_t *nmarks)
{
    size_t i;
    double v1 = NAN, v2 = NAN;

    *nseries = *nnotes = *nmarks = 0;
    if (r->n > 0) {
        for (i = 0; i < r->n; i++) {
            x[i] = r->pts[i].p2;
            y[i] = r->pts[i].p3;
        }
        memset(series, 0, sizeof *series);
        series->x = x;
        series->y = y;
        series->n = r->n;
        series->style = 3;
        *nseries = 1;
    }
    if (r->n > 1 && r->side_known) {
        /* offset the labels from the middle point along the normal of the
         * line in page directions: x right, y down */
        size_t k = r->side_at, a = k > 0 ? k - 1 : k, b = k + 1 < r->n ? k + 1 : k;
        double w1 = r->range[0][1] - r->range[0][0], w2 = r->range[1][1] - r->range[1][0];
        double tx = (r->pts[b].p2 - r->pts[a].p2) / w1 * 540.0;
        double ty = -(r->pts[b].p3 - r->pts[a].p3) / w2 * 384.0;
        double nn = hypot(tx, ty), nx, ny, sx, sy;
        int s;
        if (nn > 0) {
            nx = -ty / nn;
            ny = tx / nn;
            /* the supercritical direction in page coordinates */
            sx = r->side[0] / w1 * 540.0;
            sy = -r->side[1] / w2 * 384.0;
            s = nx * sx + ny * sy >= 0 ? 1 : -1;
            for (i = 0; i < 2; i++) {
                struct cli_plot_note *nt = &notes[(*nnotes)++];
                double d = (i == 0 ? s : -s) * 16.0, ux = d * nx, uy = d * ny;
                nt->x = r->pts[k].p2;
                nt->y = r->pts[k].p3;
                /* the text runs away from the line */
                nt->anchor = ux > 0.3 * fabs(d) ? "start" : ux < -0.3 * fabs(d) ? "end" : "middle";
                nt->dx = ux;
                nt->dy = uy + (uy > 0.3 * fabs(d) ? 11.0 : uy < -0.3 * fabs(d) ? -2.0 : 4.5);
                nt->color = i == 0 ? COLOR_SUPER : COLOR_SUB;
                nt->avoid_lines = 1;
                snprintf(nt->text, sizeof nt->text, "%s", i == 0 ? "supercritical (l1 < 0)"
                                                                 : "subcritical (l1 > 0)");
            }
        }
    }
    if (hunting_system_get_param(sys, r->ip[0], &v1) == HUNTING_OK &&
        hunting_system_get_param(sys, r->ip[1], &v2) == HUNTING_OK && v1 >= r->range[0][0] &&
        v1 <= r->range[0][1] && v2 >= r->range[1][0] && v2 <= r->range[1][1]) {
        memset(mark, 0, sizeof *mark);
        mark->x = v1;
        mark->y = v2;
        mark->shape = CLI_SHAPE_CROSS;
        mark->color = COLOR_LINE;
        snprintf(mark->label, sizeof mark->label, "model");
        *nmarks = 1;
    }
}

/* The plane with the line and, below, the speed along it.  Returns 0 or -1. */
static int cline_plot(FILE *out, const struct cli_options *o, const hunting_system *sys,
                      const struct cline_result *r)
{
    double *x = malloc((r->n + 1) * sizeof *x), *y = malloc((r->n + 1) * sizeof *y);
    double *v = malloc((r->n + 1) * sizeof *v);
    struct cli_plot_series series[2];
    struct cli_plot_note notes[3];
    struct cli_plot_marker mark;
    struct cli_plot_panel panels[2];
    struct cli_plot_chart chart;
    struct cli_plot_legend legend[5];
    char title[512], subtitle[256], desc[256], xl[64], yl[64];
    size_t ns, nn, nm, nlegend = 0, i;
    int rc = -1;

    if (x == NULL || y == NULL || v == NULL) {
        goto done;
    }
    memset(panels, 0, sizeof panels);
    cline_plane_parts(sys, r, x, y, &series[0], &ns, notes, &nn, &mark, &nm);
    param_label(xl, sizeof xl, o->params[0]);
    param_label(yl, sizeof yl, o->params[1]);
    if (r->n == 0) {
        struct cli_plot_note *nt = &notes[nn++];
        memset(nt, 0, sizeof *nt);
        nt->x = 0.5 * (r->range[0][0] + r->range[0][1]);
        nt->y = 0.5 * (r->range[1][0] + r->range[1][1]);
        nt->anchor = "middle";
        snprintf(nt->text, sizeof nt->text, "no critical line found from %s = %g", o->params[1],
                 r->from);
    }
    panels[0].xlabel = xl;
    panels[0].ylabel = yl;
    panels[0].fix_x = panels[0].fix_y = 1;
    panels[0].xmin = r->range[0][0];
    panels[0].xmax = r->range[0][1];
    panels[0].ymin = r->range[1][0];
    panels[0].ymax = r->range[1][1];
    panels[0].series = &series[0];
    panels[0].nseries = ns;
    panels[0].notes = notes;
    panels[0].nnotes = nn;
    panels[0].markers = &mark;
    panels[0].nmarkers = nm;
    if (r->n > 0) {
        for (i = 0; i < r->n; i++) {
            v[i] = r->pts[i].p1;
        }
        memset(&series[1], 0, sizeof series[1]);
        series[1].x = x;
        series[1].y = v;
        series[1].n = r->n;
        series[1].style = 3;
        panels[1].xlabel = xl;
        panels[1].ylabel = "critical speed [m/s]";
        panels[1].height = 150.0;
        panels[1].fix_x = 1;
        panels[1].xmin = r->range[0][0];
        panels[1].xmax = r->range[0][1];
        panels[1].series = &series[1];
        panels[1].nseries = 1;
    }
    if (r->n > 0) {
        legend[nlegend++] = (struct cli_plot_legend){CLI_LEGEND_LINE, 3, 0, NULL,
                                                     "critical line:\ngeneralised Hopf,\nl1 = 0"};
    }
    if (nm > 0) {
        legend[nlegend++] = (struct cli_plot_legend){CLI_LEGEND_MARKER, 0, CLI_SHAPE_CROSS,
                                                     COLOR_LINE, "the model's values"};
    }
    conicity_description(o, desc, sizeof desc);
    snprintf(title, sizeof title, "Critical line in (%s, %s): conicity %s, flange %s",
             o->params[0], o->params[1], desc, o->flange);
    snprintf(subtitle, sizeof subtitle, "%zu points, started at %s = %g; v in [%g, %g] m/s",
             r->n, o->params[1], r->from, o->vmin, o->vmax);
    memset(&chart, 0, sizeof chart);
    chart.title = title;
    chart.subtitle = subtitle;
    chart.styles = twopar_styles;
    chart.nstyles = sizeof twopar_styles / sizeof twopar_styles[0];
    chart.panels = panels;
    chart.npanels = r->n > 0 ? 2 : 1;
    chart.legend = legend;
    chart.nlegend = nlegend;
    rc = cli_plot_chart_svg(out, &chart);
done:
    free(x);
    free(y);
    free(v);
    return rc;
}

static int run_critical_line(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    struct cline_result r;
    FILE *plot = NULL;
    double from;
    int rc;

    memset(&r, 0, sizeof r);
    if ((rc = check_speed_range(o)) != CLI_EXIT_OK) {
        return rc;
    }
    if ((rc = build_system(o, o->vmin, &sys)) != CLI_EXIT_OK) {
        return rc;
    }
    if ((rc = plane_setup(o, sys, r.ip, r.range)) != CLI_EXIT_OK) {
        goto done;
    }
    if (o->from_given) {
        from = o->from;
    } else {
        hunting_system_get_param(sys, r.ip[1], &from);
    }
    if (!(from >= r.range[1][0] && from <= r.range[1][1])) {
        fprintf(stderr, "hunting: --from: %s = %g (%s) is outside --range2 [%g, %g]%s\n",
                o->params[1], from, o->from_given ? "given" : "the model's value",
                r.range[1][0], r.range[1][1], o->from_given ? "" : "; give --from");
        rc = CLI_EXIT_USAGE;
        goto done;
    }
    if ((rc = open_plot(o, &plot)) != CLI_EXIT_OK) {
        goto done;
    }
    rc = compute_critical_line(o, sys, from, &r);
    if (rc == CLI_EXIT_OK) {
        switch (o->format) {
        case FMT_TEXT: cline_print_text(o, &r); break;
        case FMT_JSON: cline_print_json(o, sys, &r); break;
        case FMT_CSV: cline_print_csv(o, &r); break;
        }
    }
    if (plot != NULL) {
        int ok = rc == CLI_EXIT_OK, written = ok && cline_plot(plot, o, sys, &r) == 0;
        rc = close_plot(o, plot, ok, written, rc, NULL);
    }
done:
    free(r.pts);
    hunting_system_free(sys);
    return rc;
}

/* --------------------------------------------------------------- map */

enum map_class { MAP_SUPER = 0, MAP_SUB = 1, MAP_NONE = 2, MAP_DEGENERATE = 3 };

static int map_class_of(double v, double l1)
{
    if (isnan(v) || isnan(l1)) {
        return MAP_NONE;
    }
    return l1 < 0 ? MAP_SUPER : l1 > 0 ? MAP_SUB : MAP_DEGENERATE;
}

static double grid_value(const double *r, size_t i, size_t n)
{
    return n > 1 ? r[0] + (r[1] - r[0]) * (double)i / (double)(n - 1) : r[0];
}

struct map_result {
    size_t ip[2];
    double range[2][2];
    size_t n1, n2;
    double *v, *l1;
    size_t count[4];
    int have_line;
    struct cline_result line;
};

/* A P2 row of the map in which l1 changes sign between neighbours, the one
 * nearest `near`; returns 0 when there is none. */
static int map_sign_change_row(const struct map_result *m, double near, double *p2)
{
    size_t i, j;
    double best = INFINITY;
    int found = 0;

    for (j = 0; j < m->n2; j++) {
        for (i = 0; i + 1 < m->n1; i++) {
            double a = m->l1[i + m->n1 * j], b = m->l1[i + 1 + m->n1 * j];
            if (isfinite(a) && isfinite(b) && ((a < 0 && b > 0) || (a > 0 && b < 0))) {
                double y = grid_value(m->range[1], j, m->n2);
                if (fabs(y - near) < best) {
                    best = fabs(y - near);
                    *p2 = y;
                    found = 1;
                }
                break;
            }
        }
    }
    return found;
}

static void map_print_text(const struct cli_options *o, const struct map_result *m)
{
    static const char mark[4] = {'-', '+', '.', '0'};
    char desc[4096];
    size_t cols = m->n1 < 64 ? m->n1 : 64, rows = m->n2 < 32 ? m->n2 : 32, i, j;
    double vmin = INFINITY, vmax = -INFINITY;
    size_t k;

    conicity_description(o, desc, sizeof desc);
    printf("Map of V_H and l1 over %s in [%g, %g] (%zu points) x %s in [%g, %g] (%zu points), "
           "v in [%g, %g] m/s\n", o->params[0], m->range[0][0], m->range[0][1], m->n1,
           o->params[1], m->range[1][0], m->range[1][1], m->n2, o->vmin, o->vmax);
    printf("model: conicity %s, flange %s\n\n", desc, o->flange);
    for (k = 0; k < m->n1 * m->n2; k++) {
        if (!isnan(m->v[k])) {
            vmin = fmin(vmin, m->v[k]);
            vmax = fmax(vmax, m->v[k]);
        }
    }
    printf("%zu points: %zu supercritical (l1 < 0), %zu subcritical (l1 > 0), ", m->n1 * m->n2,
           m->count[MAP_SUPER], m->count[MAP_SUB]);
    if (m->count[MAP_DEGENERATE] > 0) {
        printf("%zu with l1 = 0, ", m->count[MAP_DEGENERATE]);
    }
    printf("%zu without a Hopf point in range\n", m->count[MAP_NONE]);
    if (vmin <= vmax) {
        printf("V_H from %.4f to %.4f m/s\n", vmin, vmax);
    }
    printf("\n%s in rows from %g (bottom) to %g (top), %s in columns from %g (left) to %g "
           "(right)%s:\n", o->params[1], m->range[1][0], m->range[1][1], o->params[0],
           m->range[0][0], m->range[0][1],
           cols < m->n1 || rows < m->n2 ? ", grid sampled to fit" : "");
    for (j = rows; j-- > 0;) {
        size_t gj = rows > 1 ? (size_t)floor((double)j * (double)(m->n2 - 1) / (double)(rows - 1)
                                             + 0.5) : 0;
        printf("  %12.5g |", grid_value(m->range[1], gj, m->n2));
        for (i = 0; i < cols; i++) {
            size_t gi = cols > 1 ? (size_t)floor((double)i * (double)(m->n1 - 1) /
                                                 (double)(cols - 1) + 0.5) : 0;
            size_t idx = gi + m->n1 * gj;
            putchar(mark[map_class_of(m->v[idx], m->l1[idx])]);
        }
        puts("|");
    }
    printf("\n- supercritical (l1 < 0), + subcritical (l1 > 0), . no Hopf point in [%g, %g] "
           "m/s%s\n", o->vmin, o->vmax, m->count[MAP_DEGENERATE] > 0 ? ", 0 l1 = 0" : "");
    if (m->have_line) {
        putchar('\n');
        cline_print_summary(o, &m->line);
    }
}

static void map_print_json(const struct cli_options *o, const hunting_system *sys,
                           const struct map_result *m)
{
    size_t i, j;

    fputs("{\n  \"parameters\": [", stdout);
    cli_json_string(stdout, o->params[0]);
    fputs(", ", stdout);
    cli_json_string(stdout, o->params[1]);
    printf("],\n  \"grid\": [%zu, %zu],\n  \"ranges\": {", m->n1, m->n2);
    json_param_range(o->params[0], m->range[0]);
    fputs(", ", stdout);
    json_param_range(o->params[1], m->range[1]);
    fputs("},\n  \"points\": [", stdout);
    for (j = 0; j < m->n2; j++) {
        for (i = 0; i < m->n1; i++) {
            size_t k = i + m->n1 * j;
            fputs(k == 0 ? "\n    {" : ",\n    {", stdout);
            json_member(o->params[0], grid_value(m->range[0], i, m->n1), 1);
            json_member(o->params[1], grid_value(m->range[1], j, m->n2), 0);
            json_member("speed", m->v[k], 0);
            json_member("l1", m->l1[k], 0);
            fputs("}", stdout);
        }
    }
    printf("\n  ],\n  \"counts\": {\"supercritical\": %zu, \"subcritical\": %zu, "
           "\"degenerate\": %zu, \"none\": %zu}", m->count[MAP_SUPER], m->count[MAP_SUB],
           m->count[MAP_DEGENERATE], m->count[MAP_NONE]);
    if (m->have_line) {
        fputs(",\n  \"critical_line\": {\n    \"from\": ", stdout);
        cli_json_number(stdout, m->line.from);
        fputs(",\n    \"points\": ", stdout);
        cline_json_points(o, &m->line, "    ");
        fputs(",\n    \"supercritical_side\": ", stdout);
        cline_json_side(o, &m->line);
        fputs(",\n    \"note\": ", stdout);
        cli_json_string(stdout, m->line.note);
        fputs("\n  }", stdout);
    }
    fputs(",\n", stdout);
    json_range(o);
    fputs(",\n", stdout);
    json_model(stdout, o, sys);
    fputs("\n}\n", stdout);
}

static void map_print_csv(const struct cli_options *o, const struct map_result *m)
{
    size_t i, j;

    printf("%s,%s,speed,l1\n", o->params[0], o->params[1]);
    for (j = 0; j < m->n2; j++) {
        for (i = 0; i < m->n1; i++) {
            size_t k = i + m->n1 * j;
            csv_field(grid_value(m->range[0], i, m->n1));
            putchar(',');
            csv_field(grid_value(m->range[1], j, m->n2));
            putchar(',');
            csv_field(m->v[k]);
            putchar(',');
            csv_field(m->l1[k]);
            putchar('\n');
        }
    }
}

/* Cells shaded by the sign of l1, the critical line over them.  Returns 0
 * or -1. */
static int map_plot(FILE *out, const struct cli_options *o, const hunting_system *sys,
                    const struct map_result *m)
{
    static const char *const colors[4] = {"#a9cce3", "#f5b7b1", "#d5d5d5", "#f9e79f"};
    static const char *const class_text[4] = {"l1 < 0: supercritical", "l1 > 0: subcritical",
                                              "no Hopf point in\nthe speed range", "l1 = 0"};
    size_t n = m->line.n + 1, i, ns = 0, nn = 0, nm = 0, nlegend = 0;
    double *gx = malloc(m->n1 * sizeof *gx), *gy = malloc(m->n2 * sizeof *gy);
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    int *cls = malloc(m->n1 * m->n2 * sizeof *cls);
    struct cli_plot_cells cells;
    struct cli_plot_series series;
    struct cli_plot_note notes[2];
    struct cli_plot_marker mark;
    struct cli_plot_panel panel;
    struct cli_plot_chart chart;
    struct cli_plot_legend legend[6];
    char title[512], subtitle[256], desc[256], xl[64], yl[64];
    int rc = -1, k;

    if (gx == NULL || gy == NULL || x == NULL || y == NULL || cls == NULL) {
        goto done;
    }
    for (i = 0; i < m->n1; i++) {
        gx[i] = grid_value(m->range[0], i, m->n1);
    }
    for (i = 0; i < m->n2; i++) {
        gy[i] = grid_value(m->range[1], i, m->n2);
    }
    for (i = 0; i < m->n1 * m->n2; i++) {
        cls[i] = map_class_of(m->v[i], m->l1[i]);
    }
    memset(&cells, 0, sizeof cells);
    cells.x = gx;
    cells.y = gy;
    cells.nx = m->n1;
    cells.ny = m->n2;
    cells.cls = cls;
    cells.colors = colors;
    cells.ncolors = 4;
    memset(&panel, 0, sizeof panel);
    if (m->have_line) {
        cline_plane_parts(sys, &m->line, x, y, &series, &ns, notes, &nn, &mark, &nm);
        nn = 0; /* the shading shows the sides */
    } else {
        struct cline_result tmp;
        memset(&tmp, 0, sizeof tmp);
        memcpy(tmp.ip, m->ip, sizeof tmp.ip);
        memcpy(tmp.range, m->range, sizeof tmp.range);
        cline_plane_parts(sys, &tmp, x, y, &series, &ns, notes, &nn, &mark, &nm);
    }
    param_label(xl, sizeof xl, o->params[0]);
    param_label(yl, sizeof yl, o->params[1]);
    panel.xlabel = xl;
    panel.ylabel = yl;
    panel.fix_x = panel.fix_y = 1;
    panel.xmin = m->range[0][0];
    panel.xmax = m->range[0][1];
    panel.ymin = m->range[1][0];
    panel.ymax = m->range[1][1];
    panel.cells = &cells;
    panel.series = &series;
    panel.nseries = ns;
    panel.markers = &mark;
    panel.nmarkers = nm;
    for (k = 0; k < 4; k++) {
        if (m->count[k] > 0) {
            legend[nlegend++] = (struct cli_plot_legend){CLI_LEGEND_SWATCH, 0, 0, colors[k],
                                                         class_text[k]};
        }
    }
    if (ns > 0) {
        legend[nlegend++] = (struct cli_plot_legend){CLI_LEGEND_LINE, 3, 0, NULL,
                                                     "critical line:\ngeneralised Hopf,\nl1 = 0"};
    }
    if (nm > 0) {
        legend[nlegend++] = (struct cli_plot_legend){CLI_LEGEND_MARKER, 0, CLI_SHAPE_CROSS,
                                                     COLOR_LINE, "the model's values"};
    }
    conicity_description(o, desc, sizeof desc);
    snprintf(title, sizeof title, "Sign of l1 over (%s, %s): conicity %s, flange %s",
             o->params[0], o->params[1], desc, o->flange);
    snprintf(subtitle, sizeof subtitle, "lowest Hopf point in [%g, %g] m/s on a %zu x %zu "
             "grid: %zu supercritical, %zu subcritical, %zu none", o->vmin, o->vmax, m->n1, m->n2,
             m->count[MAP_SUPER], m->count[MAP_SUB], m->count[MAP_NONE]);
    memset(&chart, 0, sizeof chart);
    chart.title = title;
    chart.subtitle = subtitle;
    chart.styles = twopar_styles;
    chart.nstyles = sizeof twopar_styles / sizeof twopar_styles[0];
    chart.panels = &panel;
    chart.npanels = 1;
    chart.legend = legend;
    chart.nlegend = nlegend;
    rc = cli_plot_chart_svg(out, &chart);
done:
    free(gx);
    free(gy);
    free(x);
    free(y);
    free(cls);
    return rc;
}

static int run_map(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    struct map_result m;
    FILE *plot = NULL;
    size_t k;
    int rc, st;

    memset(&m, 0, sizeof m);
    if ((rc = check_speed_range(o)) != CLI_EXIT_OK) {
        return rc;
    }
    if ((rc = build_system(o, o->vmin, &sys)) != CLI_EXIT_OK) {
        return rc;
    }
    if ((rc = plane_setup(o, sys, m.ip, m.range)) != CLI_EXIT_OK ||
        (rc = open_plot(o, &plot)) != CLI_EXIT_OK) {
        goto done;
    }
    m.n1 = o->grid[0];
    m.n2 = o->grid[1];
    memcpy(m.line.ip, m.ip, sizeof m.ip);
    memcpy(m.line.range, m.range, sizeof m.range);
    m.v = malloc(m.n1 * m.n2 * sizeof *m.v);
    m.l1 = malloc(m.n1 * m.n2 * sizeof *m.l1);
    if (m.v == NULL || m.l1 == NULL) {
        fprintf(stderr, "hunting: out of memory\n");
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    st = hunting_map(sys, HUNTING_WHEELSET_V, m.ip[0], m.ip[1], o->vmin, o->vmax, NULL,
                     m.range[0][0], m.range[0][1], m.n1, m.range[1][0], m.range[1][1], m.n2,
                     o->threads, m.v, m.l1);
    if (st != HUNTING_OK) {
        report_library_error("map: the map failed", st);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    for (k = 0; k < m.n1 * m.n2; k++) {
        m.count[map_class_of(m.v[k], m.l1[k])]++;
    }
    if (o->critical_line) {
        /* from the model's value of P2 (the middle of the range when it is
         * outside); when that slice has no GH point, from the row of the map
         * nearest it where l1 changes sign */
        double from, alt = 0.0;
        hunting_system_get_param(sys, m.ip[1], &from);
        if (!(from >= m.range[1][0] && from <= m.range[1][1])) {
            from = 0.5 * (m.range[1][0] + m.range[1][1]);
        }
        if ((rc = compute_critical_line(o, sys, from, &m.line)) != CLI_EXIT_OK) {
            goto done;
        }
        if (m.line.n == 0 && map_sign_change_row(&m, from, &alt) && alt != from &&
            (rc = compute_critical_line(o, sys, alt, &m.line)) != CLI_EXIT_OK) {
            goto done;
        }
        m.have_line = 1;
    }
    switch (o->format) {
    case FMT_TEXT: map_print_text(o, &m); break;
    case FMT_JSON: map_print_json(o, sys, &m); break;
    case FMT_CSV: map_print_csv(o, &m); break;
    }
    if (plot != NULL) {
        int written = map_plot(plot, o, sys, &m) == 0;
        rc = close_plot(o, plot, 1, written, rc, NULL);
        plot = NULL;
    }
done:
    if (plot != NULL) {
        fclose(plot);
        remove(o->plot);
    }
    free(m.v);
    free(m.l1);
    free(m.line.pts);
    hunting_system_free(sys);
    return rc;
}

/* -------------------------------------------------------------- main */

int main(int argc, char **argv)
{
    struct cli_options o;
    int rc;

    if (argc < 2) {
        print_main_help(stderr);
        return CLI_EXIT_USAGE;
    }
    if (strcmp(argv[1], "--version") == 0 || strcmp(argv[1], "-V") == 0) {
        if (strcmp(hunting_version(), HUNTING_VERSION_STRING) == 0) {
            printf("hunting %s\n", HUNTING_VERSION_STRING);
        } else {
            printf("hunting %s (libhunting %s loaded)\n", HUNTING_VERSION_STRING, hunting_version());
        }
        return CLI_EXIT_OK;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
        strcmp(argv[1], "help") == 0) {
        if (argc > 2 && strcmp(argv[1], "help") == 0 && strcmp(argv[2], "hopf") == 0) {
            print_hopf_help(stdout);
        } else if (argc > 2 && strcmp(argv[1], "help") == 0 && strcmp(argv[2], "eig") == 0) {
            print_eig_help(stdout);
        } else if (argc > 2 && strcmp(argv[1], "help") == 0 && strcmp(argv[2], "cycles") == 0) {
            print_cycles_help(stdout);
        } else if (argc > 2 && strcmp(argv[1], "help") == 0 && strcmp(argv[2], "simulate") == 0) {
            print_simulate_help(stdout);
        } else if (argc > 2 && strcmp(argv[1], "help") == 0 &&
                   strcmp(argv[2], "hopf-curve") == 0) {
            print_hopf_curve_help(stdout);
        } else if (argc > 2 && strcmp(argv[1], "help") == 0 &&
                   strcmp(argv[2], "critical-line") == 0) {
            print_critical_line_help(stdout);
        } else if (argc > 2 && strcmp(argv[1], "help") == 0 && strcmp(argv[2], "map") == 0) {
            print_map_help(stdout);
        } else {
            print_main_help(stdout);
        }
        return CLI_EXIT_OK;
    }

    memset(&o, 0, sizeof o);
    if (strcmp(argv[1], "hopf") == 0) {
        o.command = CMD_HOPF;
    } else if (strcmp(argv[1], "eig") == 0) {
        o.command = CMD_EIG;
    } else if (strcmp(argv[1], "cycles") == 0) {
        o.command = CMD_CYCLES;
    } else if (strcmp(argv[1], "simulate") == 0) {
        o.command = CMD_SIMULATE;
    } else if (strcmp(argv[1], "hopf-curve") == 0) {
        o.command = CMD_HOPF_CURVE;
    } else if (strcmp(argv[1], "critical-line") == 0) {
        o.command = CMD_CRITICAL_LINE;
    } else if (strcmp(argv[1], "map") == 0) {
        o.command = CMD_MAP;
    } else {
        fprintf(stderr, "hunting: unknown command \"%s\" (hopf, eig, cycles, simulate, "
                        "hopf-curve, critical-line or map; see 'hunting --help')\n", argv[1]);
        return CLI_EXIT_USAGE;
    }
    o.command_name = argv[1];
    o.con_kind = CON_PRESET;
    o.con_arg = CLI_DEFAULT_PRESET;
    o.con_option = "--preset";
    o.flange = CLI_DEFAULT_FLANGE;
    o.vmin = CLI_DEFAULT_VMIN;
    o.vmax = o.command == CMD_HOPF_CURVE || o.command == CMD_CRITICAL_LINE || o.command == CMD_MAP
                 ? CLI_DEFAULT_VMAX_TWOPAR
                 : CLI_DEFAULT_VMAX;
    o.grid[0] = CLI_DEFAULT_GRID;
    o.grid[1] = CLI_DEFAULT_GRID;
    o.format = FMT_TEXT;
    o.max_amplitude_mm = CLI_DEFAULT_MAX_AMPLITUDE_MM;
    o.plot = NULL;
    o.y0_mm = CLI_DEFAULT_Y0_MM;
    o.psi0_mrad = 0.0;
    o.t1 = CLI_DEFAULT_T1;
    o.rtol = CLI_DEFAULT_RTOL;
    o.samples = CLI_DEFAULT_SAMPLES;
    o.sets = calloc((size_t)argc, sizeof *o.sets);
    if (o.sets == NULL) {
        fprintf(stderr, "hunting: out of memory\n");
        return CLI_EXIT_NUMERIC;
    }

    rc = parse_options(argc, argv, &o);
    if (rc != 0) {
        free(o.sets);
        return rc > 0 ? CLI_EXIT_OK : CLI_EXIT_USAGE;
    }
    switch (o.command) {
    case CMD_HOPF: rc = run_hopf(&o); break;
    case CMD_EIG: rc = run_eig(&o); break;
    case CMD_CYCLES: rc = run_cycles(&o); break;
    case CMD_SIMULATE: rc = run_simulate(&o); break;
    case CMD_HOPF_CURVE: rc = run_hopf_curve(&o); break;
    case CMD_CRITICAL_LINE: rc = run_critical_line(&o); break;
    case CMD_MAP: rc = run_map(&o); break;
    default: rc = CLI_EXIT_USAGE; break;
    }
    free(o.sets);

    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "hunting: error writing the output\n");
        return rc != CLI_EXIT_OK ? rc : CLI_EXIT_NUMERIC;
    }
    return rc;
}
