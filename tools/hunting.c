/* hunting: command-line front end of libhunting.
 *
 *   hunting hopf [model options] [--vmin V] [--vmax V] [--format F]
 *   hunting eig --speed V [model options] [--format F]
 *   hunting cycles [model options] [--vmin V] [--vmax V] [--max-amplitude MM]
 *                  [--format F] [--plot FILE.svg]
 *   hunting simulate --speed V [model options] [--y0 MM] [--psi0 MRAD]
 *                  [--t1 S] [--rtol R] [--samples N] [--format F]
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
#define CLI_DEFAULT_MAX_AMPLITUDE_MM 15.0
#define CLI_DEFAULT_Y0_MM 1.0
#define CLI_DEFAULT_T1 5.0
#define CLI_DEFAULT_RTOL 1e-8
#define CLI_SIMULATE_ATOL 1e-12
#define CLI_DEFAULT_SAMPLES 1000
#define CLI_MAX_SAMPLES 10000000.0

static const double cli_pi = 3.14159265358979323846;

enum cli_command { CMD_HOPF, CMD_EIG, CMD_CYCLES, CMD_SIMULATE };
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
                        "(hopf, cycles) or --speed (eig, simulate)\n", text);
        return -1;
    }
    if (parse_number("--set", eq + 1, &s->value) != 0) {
        return -1;
    }
    s->text = text;
    o->nsets++;
    return 0;
}

/* Option table.  commands: one bit per command. */
#define OPT_HOPF 1u
#define OPT_EIG 2u
#define OPT_CYCLES 4u
#define OPT_SIM 8u
#define OPT_ALL (OPT_HOPF | OPT_EIG | OPT_CYCLES | OPT_SIM)
enum cli_option_id {
    OPT_ID_HELP, OPT_ID_PRESET, OPT_ID_CONICITY, OPT_ID_FLANGE, OPT_ID_SET, OPT_ID_VMIN,
    OPT_ID_VMAX, OPT_ID_SPEED, OPT_ID_FORMAT, OPT_ID_MAX_AMPLITUDE, OPT_ID_PLOT, OPT_ID_Y0,
    OPT_ID_PSI0, OPT_ID_T1, OPT_ID_RTOL, OPT_ID_SAMPLES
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
    {"--vmin", OPT_ID_VMIN, 1, OPT_HOPF | OPT_CYCLES},
    {"--vmax", OPT_ID_VMAX, 1, OPT_HOPF | OPT_CYCLES},
    {"--speed", OPT_ID_SPEED, 1, OPT_EIG | OPT_SIM},
    {"--format", OPT_ID_FORMAT, 1, OPT_ALL},
    {"--max-amplitude", OPT_ID_MAX_AMPLITUDE, 1, OPT_CYCLES},
    {"--plot", OPT_ID_PLOT, 1, OPT_CYCLES},
    {"--y0", OPT_ID_Y0, 1, OPT_SIM},
    {"--psi0", OPT_ID_PSI0, 1, OPT_SIM},
    {"--t1", OPT_ID_T1, 1, OPT_SIM},
    {"--rtol", OPT_ID_RTOL, 1, OPT_SIM},
    {"--samples", OPT_ID_SAMPLES, 1, OPT_SIM},
};

static unsigned command_bit(enum cli_command c)
{
    switch (c) {
    case CMD_HOPF: return OPT_HOPF;
    case CMD_EIG: return OPT_EIG;
    case CMD_CYCLES: return OPT_CYCLES;
    case CMD_SIMULATE: return OPT_SIM;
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
    } else {
        fprintf(stderr, "hunting: unknown command \"%s\" (hopf, eig, cycles or simulate; see "
                        "'hunting --help')\n", argv[1]);
        return CLI_EXIT_USAGE;
    }
    o.command_name = argv[1];
    o.con_kind = CON_PRESET;
    o.con_arg = CLI_DEFAULT_PRESET;
    o.con_option = "--preset";
    o.flange = CLI_DEFAULT_FLANGE;
    o.vmin = CLI_DEFAULT_VMIN;
    o.vmax = CLI_DEFAULT_VMAX;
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
    default: rc = CLI_EXIT_USAGE; break;
    }
    free(o.sets);

    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "hunting: error writing the output\n");
        return rc != CLI_EXIT_OK ? rc : CLI_EXIT_NUMERIC;
    }
    return rc;
}
