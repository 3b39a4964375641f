/* hunting CLI: the commands hopf (Hopf points of straight running) and eig
 * (eigenvalues at one speed). */
#include "cli.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_output.h"
#include "cli_plot.h"
#include "json.h"

static const double cli_pi = 3.14159265358979323846;


/* The side of a Hopf point's predicted cycles (hunting_hopf_amplitude): above
 * or below the Hopf parameter value, or none. */
const char *hopf_side_name(int side)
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
               r->amp_mm, hopf_side_name(r->side));
    }
    printf("\n"
           "l1 = Re(c)/(2 omega) (Kuznetsov, AUTO-07p); c1_real = Re(c)/2 (MatCont); only the\n"
           "sign is convention-free.  unstable: eigenvalues with Re > 0 besides the critical\n"
           "pair (0: straight running is stable on one side of V_H).  The predicted cycle has\n"
           "lateral amplitude a_y sqrt(|v - V_H|) on the given side of V_H (for a subcritical\n"
           "point it is the unstable cycle).\n");
}

/* The Hopf points as a JSON array. */
json_t *json_hopf_points(const struct hopf_row *rows, size_t n)
{
    json_t *arr = cli_json_array();
    size_t i;

    for (i = 0; i < n; i++) {
        const struct hopf_row *r = &rows[i];
        const char *tn = hunting_hopf_type_name(r->type);
        json_t *pt = cli_json_object();
        cli_json_put_real(pt, "speed", r->speed);
        cli_json_put_real(pt, "omega", r->omega);
        cli_json_put_real(pt, "frequency_hz", r->freq);
        cli_json_put_real(pt, "l1", r->l1);
        cli_json_put_real(pt, "c1_real", r->c1_real);
        cli_json_put_text(pt, "type", tn != NULL ? tn : "unknown");
        cli_json_put_int(pt, "unstable_count", (long long)r->unstable);
        cli_json_put_real(pt, "amplitude_y_mm_per_sqrt_mps", r->amp_mm);
        cli_json_put_text(pt, "amplitude_side", hopf_side_name(r->side));
        cli_json_push(arr, pt);
    }
    return arr;
}

static int hopf_print_json(const struct cli_options *o, const hunting_system *sys,
                           const struct hopf_row *rows, size_t n)
{
    json_t *root = cli_json_object();

    cli_json_put(root, "hopf", json_hopf_points(rows, n));
    return json_print_result(root, o, sys);
}

/* The CSV table of Hopf points (header with units; no section line). */
void csv_hopf_table(const struct hopf_row *rows, size_t n)
{
    size_t i;

    puts("speed_mps,omega_rad_per_s,frequency_hz,l1,c1_real,type,unstable_count,"
         "amplitude_y_mm_per_sqrt_mps,amplitude_side");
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
        printf(",%s\n", hopf_side_name(r->side));
    }
}

/* Read every point of list into *rows_out (NULL when there is none).
 * Returns an exit code; what names the command in messages. */
int read_hopf_rows(const hunting_hopf_list *list, const char *what,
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

int run_hopf(const struct cli_options *o)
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

    st = hunting_hopf_find(sys, HUNTING_WHEELSET_V, o->vmin, o->vmax, NULL, NULL, &list);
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
    case FMT_JSON: rc = hopf_print_json(o, sys, rows, n); break;
    case FMT_CSV:
        csv_section("hopf");
        csv_hopf_table(rows, n);
        csv_range_section(o);
        csv_model_section(o, sys);
        break;
    }

done:
    free(rows);
    hunting_hopf_list_free(list);
    hunting_system_free(sys);
    return rc;
}

/* --------------------------------------------------------------- eig */

json_t *json_eigenvalues(const double *re, const double *im, size_t n)
{
    json_t *arr = cli_json_array();
    size_t i;

    for (i = 0; i < n; i++) {
        json_t *e = cli_json_object();
        cli_json_put_real(e, "re", re[i]);
        cli_json_put_real(e, "im", im[i]);
        cli_json_push(arr, e);
    }
    return arr;
}

void csv_eigenvalues(const double *re, const double *im, size_t n, const char *header)
{
    size_t i;

    csv_section("eigenvalues");
    puts(header);
    for (i = 0; i < n; i++) {
        cli_csv_number(stdout, re[i]);
        putchar(',');
        cli_csv_number(stdout, im[i]);
        putchar('\n');
    }
}

int run_eig(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    double x[CLI_NX] = {0.0, 0.0, 0.0, 0.0};
    double re[CLI_NX], im[CLI_NX];
    size_t n, i, unstable = 0;
    int rc, st;

    rc = build_speed_system(o, &sys);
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
    if (n != CLI_NX) {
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
        json_t *root = cli_json_object();
        cli_json_put_real(root, "speed", o->speed);
        cli_json_put(root, "eigenvalues", json_eigenvalues(re, im, n));
        cli_json_put_bool(root, "stable", unstable == 0);
        cli_json_put(root, "model", json_model_value(o, sys));
        if (cli_json_print(stdout, root) != 0) {
            rc = CLI_EXIT_NUMERIC;
        }
    } else {
        csv_eigenvalues(re, im, n, "re_per_s,im_rad_per_s");
        csv_section("summary");
        puts("speed_mps,stable");
        cli_csv_number(stdout, o->speed);
        printf(",%d\n", unstable == 0);
        csv_model_section(o, sys);
    }

done:
    hunting_system_free(sys);
    return rc;
}

