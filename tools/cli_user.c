/* hunting CLI: the commands on a user model loaded with --system PATH.so[:ARGS]
 * (plugin.c): hopf, eig and simulate.  The continuation parameter is named
 * by --primary with its range --pmin/--pmax, the starting equilibrium by
 * --x0, other parameters by --set; values are in the model's own units.
 * In JSON a point carries the primary value under "param" (the document has
 * a top-level "param_name") and amplitudes in state units under "amplitude"
 * with their component. */
#include "cli.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_output.h"
#include "json.h"
#include "plugin.h"

static const double user_pi = 3.14159265358979323846;

/* Build the user system with every --set applied.  Returns an exit code. */
static int build_user_system(const struct cli_options *o, hunting_system **sys)
{
    size_t k;
    int rc = plugin_load(o->system_spec, sys);

    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    for (k = 0; k < o->nsets; k++) {
        const struct cli_set *s = &o->sets[k];
        size_t idx;
        int st;
        if (hunting_system_param_index(*sys, s->name, &idx) != HUNTING_OK) {
            fprintf(stderr, "hunting: --set %.80s: the model has no parameter \"%.40s\" (its "
                            "parameters: ", s->text, s->name);
            print_param_names(stderr, *sys, (size_t)-1);
            fputs(")\n", stderr);
            rc = CLI_EXIT_USAGE;
            break;
        }
        st = hunting_system_set_param(*sys, idx, s->value);
        if (st != HUNTING_OK) {
            char what[128];
            snprintf(what, sizeof what, "--set %.80s", s->text);
            report_library_error(what, st);
            rc = CLI_EXIT_USAGE;
            break;
        }
    }
    if (rc == CLI_EXIT_OK && o->nx0 > 0 && o->nx0 != hunting_system_dim(*sys)) {
        fprintf(stderr, "hunting: --x0: %zu values given; the model has %zu states\n", o->nx0,
                hunting_system_dim(*sys));
        rc = CLI_EXIT_USAGE;
    }
    if (rc == CLI_EXIT_OK && o->component_given && o->component >= hunting_system_dim(*sys)) {
        fprintf(stderr, "hunting: --component: %zu is not a state index (0 to %zu)\n",
                o->component, hunting_system_dim(*sys) - 1);
        rc = CLI_EXIT_USAGE;
    }
    if (rc != CLI_EXIT_OK) {
        hunting_system_free(*sys);
        *sys = NULL;
        plugin_unload();
    }
    return rc;
}

static void free_user_system(hunting_system *sys)
{
    hunting_system_free(sys);
    plugin_unload();
}

/* The starting state: --x0 or zeros (malloc'd; NULL after a message). */
static double *user_x0(const struct cli_options *o, const hunting_system *sys)
{
    size_t n = hunting_system_dim(sys);
    double *x = calloc(n, sizeof *x);

    if (x == NULL) {
        fprintf(stderr, "hunting: out of memory\n");
        return NULL;
    }
    if (o->nx0 > 0) {
        memcpy(x, o->x0, n * sizeof *x);
    }
    return x;
}

/* "system": {...}: the plugin, its state dimension and every parameter. */
static json_t *json_user_system(const struct cli_options *o, const hunting_system *sys)
{
    json_t *obj = cli_json_object(), *par = cli_json_object();
    size_t i, n = hunting_system_nparams(sys);

    cli_json_put_text(obj, "plugin", o->system_spec);
    cli_json_put_int(obj, "dimension", (long long)hunting_system_dim(sys));
    for (i = 0; i < n; i++) {
        double v = NAN;
        hunting_system_get_param(sys, i, &v);
        cli_json_put_real(par, hunting_system_param_name(sys, i), v);
    }
    cli_json_put(obj, "parameters", par);
    return obj;
}

/* The CSV sections of json_user_system: system, parameters. */
static void csv_user_system(const struct cli_options *o, const hunting_system *sys)
{
    size_t i, n = hunting_system_nparams(sys);

    csv_section("system");
    puts("plugin,dimension");
    csv_text(o->system_spec);
    printf(",%zu\n", hunting_system_dim(sys));
    csv_section("parameters");
    puts("parameter,value");
    for (i = 0; i < n; i++) {
        double v = NAN;
        hunting_system_get_param(sys, i, &v);
        csv_text(hunting_system_param_name(sys, i));
        putchar(',');
        cli_csv_number(stdout, v);
        putchar('\n');
    }
}

/* A CSV section of one row x0,x1,... holding v. */
static void csv_state(const char *section, const double *v, size_t n)
{
    size_t j;

    csv_section(section);
    for (j = 0; j < n; j++) {
        printf(j == 0 ? "x%zu" : ",x%zu", j);
    }
    putchar('\n');
    for (j = 0; j < n; j++) {
        if (j > 0) {
            putchar(',');
        }
        cli_csv_number(stdout, v[j]);
    }
    putchar('\n');
}

/* --primary and its range.  Returns an exit code. */
static int user_primary(const struct cli_options *o, const hunting_system *sys, size_t *ip)
{
    if (o->primary == NULL) {
        fprintf(stderr, "hunting %s: a user system needs --primary NAME (the continuation "
                        "parameter) with --pmin and --pmax\n", o->command_name);
        return CLI_EXIT_USAGE;
    }
    if (hunting_system_param_index(sys, o->primary, ip) != HUNTING_OK) {
        fprintf(stderr, "hunting: --primary: the model has no parameter \"%.80s\" (its "
                        "parameters: ", o->primary);
        print_param_names(stderr, sys, (size_t)-1);
        fputs(")\n", stderr);
        return CLI_EXIT_USAGE;
    }
    if (!o->pmin_given || !o->pmax_given) {
        fprintf(stderr, "hunting %s: a user system needs --pmin and --pmax (the range of %s)\n",
                o->command_name, o->primary);
        return CLI_EXIT_USAGE;
    }
    if (!(o->vmax > o->vmin)) {
        fprintf(stderr, "hunting: --pmax: %g must be greater than --pmin %g\n", o->vmax, o->vmin);
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}


int run_user_hopf(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    hunting_hopf_list *list = NULL;
    double *x0 = NULL;
    size_t ip, i, n, comp = o->component;
    int rc, st;

    if ((rc = build_user_system(o, &sys)) != CLI_EXIT_OK) {
        return rc;
    }
    if ((rc = user_primary(o, sys, &ip)) != CLI_EXIT_OK || (x0 = user_x0(o, sys)) == NULL) {
        rc = rc != CLI_EXIT_OK ? rc : CLI_EXIT_NUMERIC;
        goto done;
    }
    /* the equilibrium is followed from pmin */
    st = hunting_system_set_param(sys, ip, o->vmin);
    if (st == HUNTING_OK) {
        st = hunting_hopf_find(sys, ip, o->vmin, o->vmax, x0, NULL, &list);
    }
    if (st != HUNTING_OK) {
        report_library_error("hopf: Hopf point search failed", st);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    n = hunting_hopf_count(list);
    {
        json_t *root = o->format == FMT_JSON ? cli_json_object() : NULL;
        json_t *arr = o->format == FMT_JSON ? cli_json_array() : NULL;
        char amp_head[64];

        snprintf(amp_head, sizeof amp_head, "amplitude_x%zu_per_sqrt_param", comp);
        if (o->format == FMT_TEXT) {
            printf("Hopf points of %s: %s in [%g, %g], from x0 =", o->system_spec, o->primary,
                   o->vmin, o->vmax);
            for (i = 0; i < hunting_system_dim(sys); i++) {
                printf(" %g", x0[i]);
            }
            printf("\n\n");
            if (n == 0) {
                printf("No Hopf point in range.\n");
            } else {
                printf("  #  %12s  omega [rad/time]  f [1/time]  l1 (Kuznetsov)  c1_real "
                       "(MatCont)  type           unstable  a_x%zu [x%zu/sqrt(%s)]  side\n",
                       o->primary, comp, comp, o->primary);
            }
        } else if (o->format == FMT_CSV) {
            csv_section("hopf");
            printf("param,omega,frequency,l1,c1_real,type,unstable_count,amplitude_component,"
                   "%s,amplitude_side\n", amp_head);
        }
        for (i = 0; i < n; i++) {
            double p, om, l1, c1, amp = 0.0;
            int side = 0;
            size_t unstable;
            int type;
            const char *tn;
            if ((st = hunting_hopf_param(list, i, &p)) != HUNTING_OK ||
                (st = hunting_hopf_omega(list, i, &om)) != HUNTING_OK ||
                (st = hunting_hopf_lyapunov(list, i, &l1, &c1)) != HUNTING_OK ||
                (st = hunting_hopf_type(list, i, &type)) != HUNTING_OK ||
                (st = hunting_hopf_unstable_count(list, i, &unstable)) != HUNTING_OK ||
                (st = hunting_hopf_amplitude(list, i, comp, &amp, &side)) != HUNTING_OK) {
                report_library_error("hopf: reading a Hopf point", st);
                json_decref(root);
                json_decref(arr);
                rc = CLI_EXIT_NUMERIC;
                goto done;
            }
            tn = hunting_hopf_type_name(type);
            tn = tn != NULL ? tn : "unknown";
            if (o->format == FMT_JSON) {
                json_t *pt = cli_json_object(), *a = cli_json_object();
                cli_json_put_real(pt, "param", p);
                cli_json_put_real(pt, "omega", om);
                cli_json_put_real(pt, "frequency", om / (2.0 * user_pi));
                cli_json_put_real(pt, "l1", l1);
                cli_json_put_real(pt, "c1_real", c1);
                cli_json_put_text(pt, "type", tn);
                cli_json_put_int(pt, "unstable_count", (long long)unstable);
                cli_json_put_int(a, "component", (long long)comp);
                cli_json_put_real(a, "per_sqrt_param", amp);
                cli_json_put_text(a, "side", hopf_side_name(side));
                cli_json_put(pt, "amplitude", a);
                cli_json_push(arr, pt);
            } else if (o->format == FMT_CSV) {
                cli_csv_number(stdout, p);
                putchar(',');
                cli_csv_number(stdout, om);
                putchar(',');
                cli_csv_number(stdout, om / (2.0 * user_pi));
                putchar(',');
                cli_csv_number(stdout, l1);
                putchar(',');
                cli_csv_number(stdout, c1);
                printf(",%s,%zu,%zu,", tn, unstable, comp);
                cli_csv_number(stdout, amp);
                printf(",%s\n", hopf_side_name(side));
            } else {
                printf("%3zu  %12.8g  %16.6g  %10.6g  %14.6g  %17.6g  %-13s  %8zu  %21.6g  %s\n",
                       i + 1, p, om, om / (2.0 * user_pi), l1, c1, tn, unstable, amp,
                       hopf_side_name(side));
            }
        }
        if (o->format == FMT_JSON) {
            json_t *range = cli_json_object();
            cli_json_put_text(root, "param_name", o->primary);
            cli_json_put(root, "hopf", arr);
            cli_json_put_text(range, "parameter", o->primary);
            cli_json_put_real(range, "min", o->vmin);
            cli_json_put_real(range, "max", o->vmax);
            cli_json_put(root, "range", range);
            cli_json_put(root, "x0", cli_json_reals(x0, hunting_system_dim(sys)));
            cli_json_put(root, "system", json_user_system(o, sys));
            if (cli_json_print(stdout, root) != 0) {
                rc = CLI_EXIT_NUMERIC;
            }
        } else if (o->format == FMT_CSV) {
            csv_section("range");
            puts("parameter,min,max");
            csv_text(o->primary);
            putchar(',');
            cli_csv_number(stdout, o->vmin);
            putchar(',');
            cli_csv_number(stdout, o->vmax);
            putchar('\n');
            csv_state("x0", x0, hunting_system_dim(sys));
            csv_user_system(o, sys);
        }
    }

done:
    free(x0);
    hunting_hopf_list_free(list);
    free_user_system(sys);
    return rc;
}

int run_user_eig(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    double *x = NULL, *re = NULL, *im = NULL;
    size_t n, i, unstable = 0;
    int rc, st;

    if ((rc = build_user_system(o, &sys)) != CLI_EXIT_OK) {
        return rc;
    }
    n = hunting_system_dim(sys);
    x = user_x0(o, sys);
    re = calloc(n, sizeof *re);
    im = calloc(n, sizeof *im);
    if (x == NULL || re == NULL || im == NULL) {
        fprintf(stderr, "hunting: out of memory\n");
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
        unstable += re[i] > 0;
    }
    if (o->format == FMT_JSON) {
        json_t *root = cli_json_object();
        cli_json_put(root, "state", cli_json_reals(x, n));
        cli_json_put(root, "eigenvalues", json_eigenvalues(re, im, n));
        cli_json_put_bool(root, "stable", unstable == 0);
        cli_json_put(root, "system", json_user_system(o, sys));
        if (cli_json_print(stdout, root) != 0) {
            rc = CLI_EXIT_NUMERIC;
        }
    } else if (o->format == FMT_CSV) {
        csv_eigenvalues(re, im, n, "re_per_time,im_rad_per_time");
        csv_state("state", x, n);
        csv_section("summary");
        printf("stable\n%d\n", unstable == 0);
        csv_user_system(o, sys);
    } else {
        printf("Eigenvalues of the Jacobian of %s at x =", o->system_spec);
        for (i = 0; i < n; i++) {
            printf(" %g", x[i]);
        }
        printf("\n\n  #    re [1/time]       im [rad/time]\n");
        for (i = 0; i < n; i++) {
            printf("%3zu  %16.9g  %17.9g\n", i + 1, re[i], im[i]);
        }
        printf(unstable == 0 ? "\nstable: every eigenvalue has Re <= 0\n"
                             : "\nunstable: %zu eigenvalue(s) with Re > 0\n", unstable);
    }

done:
    free(x);
    free(re);
    free(im);
    free_user_system(sys);
    return rc;
}

int run_user_simulate(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    hunting_trajectory *tr = NULL;
    double *x0 = NULL, *x = NULL;
    size_t n, k, j;
    int rc, st, failed = 0;
    json_t *root = NULL, *samples = NULL;

    if ((rc = build_user_system(o, &sys)) != CLI_EXIT_OK) {
        return rc;
    }
    n = hunting_system_dim(sys);
    x0 = user_x0(o, sys);
    x = calloc(n, sizeof *x);
    if (x0 == NULL || x == NULL) {
        fprintf(stderr, "hunting: out of memory\n");
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    st = hunting_integrate(sys, x0, 0.0, o->t1, o->rtol, CLI_SIMULATE_ATOL, 0, &tr);
    if (st != HUNTING_OK) {
        if (tr == NULL) {
            report_library_error("simulate: time integration failed", st);
            rc = CLI_EXIT_NUMERIC;
            goto done;
        }
        report_library_error("simulate: warning: the integration stopped early", st);
        failed = 1;
    }
    if (o->format == FMT_JSON) {
        root = cli_json_object();
        samples = cli_json_array();
        cli_json_put(root, "x0", cli_json_reals(x0, n));
        cli_json_put_real(root, "t1", o->t1);
        cli_json_put_real(root, "rtol", o->rtol);
        cli_json_put_real(root, "atol", CLI_SIMULATE_ATOL);
    } else if (o->format == FMT_CSV) {
        csv_section("samples");
        fputs("t", stdout);
        for (j = 0; j < n; j++) {
            printf(",x%zu", j);
        }
        putchar('\n');
    } else {
        printf("Simulation of %s, t in [0, %g] (Dormand-Prince 5(4), rtol %g, atol %g)\n\n",
               o->system_spec, o->t1, o->rtol, CLI_SIMULATE_ATOL);
        printf("%12s", "t");
        for (j = 0; j < n; j++) {
            printf("  %14s%zu", "x", j);
        }
        putchar('\n');
    }
    for (k = 0; k < o->samples; k++) {
        double t = k + 1 == o->samples ? o->t1 : o->t1 * (double)k / (double)(o->samples - 1);
        if (hunting_trajectory_eval(tr, t, x) != HUNTING_OK) {
            break; /* past where a failed run got */
        }
        if (o->format == FMT_JSON) {
            json_t *s = cli_json_object();
            cli_json_put_real(s, "t", t);
            cli_json_put(s, "x", cli_json_reals(x, n));
            cli_json_push(samples, s);
        } else if (o->format == FMT_CSV) {
            cli_csv_number(stdout, t);
            for (j = 0; j < n; j++) {
                putchar(',');
                cli_csv_number(stdout, x[j]);
            }
            putchar('\n');
        } else {
            printf("%12.6g", t);
            for (j = 0; j < n; j++) {
                printf("  %15.8g", x[j]);
            }
            putchar('\n');
        }
    }
    if (o->format == FMT_CSV) {
        csv_state("x0", x0, n);
        csv_section("summary");
        puts("t1,rtol,atol");
        cli_csv_number(stdout, o->t1);
        putchar(',');
        cli_csv_number(stdout, o->rtol);
        putchar(',');
        cli_csv_number(stdout, CLI_SIMULATE_ATOL);
        putchar('\n');
        csv_user_system(o, sys);
    }
    if (root != NULL) {
        cli_json_put(root, "samples", samples);
        cli_json_put(root, "system", json_user_system(o, sys));
        if (cli_json_print(stdout, root) != 0) {
            rc = CLI_EXIT_NUMERIC;
        }
    }
    if (failed) {
        rc = CLI_EXIT_NUMERIC;
    }

done:
    free(x0);
    free(x);
    hunting_trajectory_free(tr);
    free_user_system(sys);
    return rc;
}
