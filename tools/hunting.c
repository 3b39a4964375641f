/* hunting: command-line front end of libhunting.
 *
 *   hunting hopf [model options] [--vmin V] [--vmax V] [--format F]
 *   hunting eig --speed V [model options] [--format F]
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

#define CLI_EXIT_OK 0
#define CLI_EXIT_NUMERIC 1
#define CLI_EXIT_USAGE 2

#define CLI_DEFAULT_PRESET "lma-100k"
#define CLI_DEFAULT_FLANGE "exponential"
#define CLI_DEFAULT_VMIN 5.0
#define CLI_DEFAULT_VMAX 200.0

static const double cli_pi = 3.14159265358979323846;

enum cli_command { CMD_HOPF, CMD_EIG };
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
            "  hopf   Hopf points (critical hunting speeds) of straight running,\n"
            "         first Lyapunov coefficients and cycle amplitude predictions\n"
            "  eig    eigenvalues of straight running at one speed\n"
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
                        "(hopf) or --speed (eig)\n", text);
        return -1;
    }
    if (parse_number("--set", eq + 1, &s->value) != 0) {
        return -1;
    }
    s->text = text;
    o->nsets++;
    return 0;
}

/* Option table.  commands: bit 1 hopf, bit 2 eig. */
#define OPT_HOPF 1u
#define OPT_EIG 2u
enum cli_option_id {
    OPT_ID_HELP, OPT_ID_PRESET, OPT_ID_CONICITY, OPT_ID_FLANGE, OPT_ID_SET, OPT_ID_VMIN,
    OPT_ID_VMAX, OPT_ID_SPEED, OPT_ID_FORMAT
};
static const struct {
    const char *name;
    enum cli_option_id id;
    int takes_value;
    unsigned commands;
} cli_option_table[] = {
    {"--help", OPT_ID_HELP, 0, OPT_HOPF | OPT_EIG},
    {"-h", OPT_ID_HELP, 0, OPT_HOPF | OPT_EIG},
    {"--preset", OPT_ID_PRESET, 1, OPT_HOPF | OPT_EIG},
    {"--conicity", OPT_ID_CONICITY, 1, OPT_HOPF | OPT_EIG},
    {"--flange", OPT_ID_FLANGE, 1, OPT_HOPF | OPT_EIG},
    {"--set", OPT_ID_SET, 1, OPT_HOPF | OPT_EIG},
    {"--vmin", OPT_ID_VMIN, 1, OPT_HOPF},
    {"--vmax", OPT_ID_VMAX, 1, OPT_HOPF},
    {"--speed", OPT_ID_SPEED, 1, OPT_EIG},
    {"--format", OPT_ID_FORMAT, 1, OPT_HOPF | OPT_EIG},
};

/* Parse argv[2..] into o.  Returns 0 to go on, -1 for a usage error, 1 when
 * help was printed. */
static int parse_options(int argc, char **argv, struct cli_options *o)
{
    unsigned cmd_bit = o->command == CMD_HOPF ? OPT_HOPF : OPT_EIG;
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
            if (o->command == CMD_HOPF) {
                print_hopf_help(stdout);
            } else {
                print_eig_help(stdout);
            }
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
    double speed, omega, freq, l1, c1_real, amp_mm, side;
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

static void hopf_print_json(const struct cli_options *o, const hunting_system *sys,
                            const struct hopf_row *rows, size_t n)
{
    size_t i;

    fputs("{\n  \"hopf\": [", stdout);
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
    fputs(n > 0 ? "\n  ],\n" : "],\n", stdout);
    fputs("  \"range\": {\"parameter\": \"v\", \"min\": ", stdout);
    cli_json_number(stdout, o->vmin);
    fputs(", \"max\": ", stdout);
    cli_json_number(stdout, o->vmax);
    fputs("},\n", stdout);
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

static int run_hopf(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    hunting_hopf_list *list = NULL;
    struct hopf_row *rows = NULL;
    size_t n = 0, i;
    int rc, st;

    if (!(o->vmin > 0)) {
        fprintf(stderr, "hunting: --vmin: %g must be > 0 m/s\n", o->vmin);
        return CLI_EXIT_USAGE;
    }
    if (!(o->vmax > o->vmin)) {
        fprintf(stderr, "hunting: --vmax: %g must be greater than --vmin %g\n", o->vmax, o->vmin);
        return CLI_EXIT_USAGE;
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
    n = hunting_hopf_count(list);
    if (n > 0) {
        rows = calloc(n, sizeof *rows);
        if (rows == NULL) {
            fprintf(stderr, "hunting: out of memory\n");
            rc = CLI_EXIT_NUMERIC;
            goto done;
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
            (st = hunting_hopf_amplitude(list, i, HUNTING_WHEELSET_Y, &amp, &r->side)) !=
                HUNTING_OK) {
            report_library_error("hopf: reading a Hopf point", st);
            rc = CLI_EXIT_NUMERIC;
            goto done;
        }
        r->freq = r->omega / (2.0 * cli_pi);
        r->amp_mm = 1000.0 * amp;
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
    } else {
        fprintf(stderr, "hunting: unknown command \"%s\" (hopf or eig; see 'hunting --help')\n",
                argv[1]);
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
    rc = o.command == CMD_HOPF ? run_hopf(&o) : run_eig(&o);
    free(o.sets);

    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "hunting: error writing the output\n");
        return rc != CLI_EXIT_OK ? rc : CLI_EXIT_NUMERIC;
    }
    return rc;
}
