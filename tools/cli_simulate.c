/* hunting CLI: the command simulate (time integration at one speed), from a
 * disturbed straight run or, with --from-cycle, from the stable cycle of the
 * branch born at the critical Hopf point (the report layer, report.h;
 * corrected onto the branch at exactly that speed by hunting_cycle_at_param,
 * cyclestate.h). */
#include "cli.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_output.h"

#define SIM_MAX_CYCLES 16

/* The start on a cycle: the stable cycles of the branch at the speed. */
struct sim_cycle {
    double x[HUNTING_WHEELSET_DIM], period, amp_mm, mu_max;
};
struct sim_start {
    double v_hopf;
    struct sim_cycle c[SIM_MAX_CYCLES];
    size_t n, pick; /* pick: 0-based index of the chosen one */
};

/* The stable cycles at o->speed of the branch born at the critical Hopf
 * point in [CLI_DEFAULT_VMIN, CLI_DEFAULT_VMAX] (cycle options as for the cycles
 * command): every branch interval whose ends bracket the speed and of which
 * one end is stable is corrected onto the branch at that speed; the stable
 * results, duplicates (a speed at a branch point) removed, in branch order.
 * Returns an exit code after a message on failure. */
static int find_start_cycles(const struct cli_options *o, const hunting_system *sys,
                             struct sim_start *st)
{
    hunting_report *rep = NULL;
    hunting_options *opts = NULL;
    const hunting_cycle_branch *br = NULL;
    size_t i, count;
    int rc = CLI_EXIT_OK, s, found = 0;

    memset(st, 0, sizeof *st);
    if ((s = hunting_options_create(&opts, HUNTING_ANALYSIS_CYCLES)) != HUNTING_OK ||
        (s = hunting_options_set_double(opts, HUNTING_CYCLES_OPT_PMIN, CLI_DEFAULT_VMIN)) != HUNTING_OK ||
        (s = hunting_options_set_double(opts, HUNTING_CYCLES_OPT_PMAX, CLI_DEFAULT_VMAX)) != HUNTING_OK ||
        (s = hunting_options_set_double(opts, HUNTING_CYCLES_OPT_MAX_AMPLITUDE,
                                       CLI_DEFAULT_MAX_AMPLITUDE_MM * 1e-3)) != HUNTING_OK ||
        (s = hunting_options_set_int(opts, HUNTING_CYCLES_OPT_AMPLITUDE_COMPONENT, (long long)(HUNTING_WHEELSET_Y))) != HUNTING_OK ||
        (s = hunting_options_set_double(opts, HUNTING_CYCLES_OPT_AMPLITUDE_SCALE, 1e-3)) != HUNTING_OK) {
        report_library_error("simulate: cycle options", s);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    s = hunting_report_run(sys, HUNTING_WHEELSET_V, CLI_DEFAULT_VMIN, CLI_DEFAULT_VMAX, NULL, NULL,
                           opts, &rep);
    if (rep == NULL) {
        report_library_error("simulate: Hopf point search failed", s);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    if (hunting_report_critical(rep, &found, NULL) != HUNTING_OK || !found) {
        fprintf(stderr, "hunting: simulate: --from-cycle: no Hopf point in [%g, %g] m/s where "
                        "straight running loses stability, so no cycle branch to start on\n",
                CLI_DEFAULT_VMIN, CLI_DEFAULT_VMAX);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    if (s != HUNTING_OK) {
        /* Keep the message now: the detail lasts only until the next call. */
        const char *detail = hunting_last_error();
        if (hunting_report_branch(rep, &br) != HUNTING_OK) {
            fprintf(stderr, "hunting: simulate: limit-cycle continuation failed: %s (%s)\n",
                    detail, hunting_strerror(s));
            rc = CLI_EXIT_NUMERIC;
            goto done;
        }
        fprintf(stderr, "hunting: simulate: warning: the cycle continuation stopped early (%s); "
                        "only the branch computed up to there is searched\n", hunting_strerror(s));
    }
    if ((s = hunting_report_critical_point(rep, &st->v_hopf, NULL, NULL, NULL)) != HUNTING_OK ||
        (s = hunting_report_branch(rep, &br)) != HUNTING_OK) {
        report_library_error("simulate: reading the report", s);
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    count = hunting_cycle_count(br);
    for (i = 0; i + 1 < count && st->n < SIM_MAX_CYCLES; i++) {
        struct sim_cycle *c = &st->c[st->n];
        double pa, pb, xmin[HUNTING_WHEELSET_DIM], xmax[HUNTING_WHEELSET_DIM];
        int sa, sb, stable = 0;
        size_t k;
        if ((s = hunting_cycle_point(br, i, &pa, NULL, &sa)) != HUNTING_OK ||
            (s = hunting_cycle_point(br, i + 1, &pb, NULL, &sb)) != HUNTING_OK) {
            report_library_error("simulate: reading the cycle branch", s);
            rc = CLI_EXIT_NUMERIC;
            goto done;
        }
        if (!(o->speed >= fmin(pa, pb) && o->speed <= fmax(pa, pb)) || !(sa || sb)) {
            continue;
        }
        s = hunting_cycle_at_param(sys, HUNTING_WHEELSET_V, br, i, o->speed, opts, c->x,
                                   &c->period, &stable, xmin, xmax, &c->mu_max);
        if (s != HUNTING_OK) {
            fprintf(stderr, "hunting: simulate: warning: no cycle at %g m/s between branch "
                            "points %zu and %zu: %s\n", o->speed, i, i + 1, hunting_last_error());
            continue;
        }
        if (!stable) {
            continue;
        }
        c->amp_mm = 1e3 * fmax(fabs(xmin[HUNTING_WHEELSET_Y]), fabs(xmax[HUNTING_WHEELSET_Y]));
        for (k = 0; k < st->n; k++) {
            if (fabs(st->c[k].period - c->period) <= 1e-6 * c->period &&
                fabs(st->c[k].amp_mm - c->amp_mm) <= 1e-6 * c->amp_mm) {
                break;
            }
        }
        if (k == st->n) {
            st->n++;
        }
    }
    if (st->n == 0) {
        size_t j, nw = hunting_cycle_window_count(br);
        fprintf(stderr, "hunting: simulate: --from-cycle: no stable cycle of the branch born at "
                        "V_H = %.6g m/s exists at %g m/s; its stable windows [m/s]:",
                st->v_hopf, o->speed);
        for (j = 0; j < nw; j++) {
            double a, b;
            if (hunting_cycle_window(br, j, &a, &b, NULL, NULL) == HUNTING_OK) {
                fprintf(stderr, " [%.6g, %.6g]", fmin(a, b), fmax(a, b));
            }
        }
        fprintf(stderr, "%s\n", nw == 0 ? " none" : "");
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    if (o->cycle_pick > st->n) {
        fprintf(stderr, "hunting: simulate: --cycle %zu: only %zu stable cycle%s at %g m/s\n",
                o->cycle_pick, st->n, st->n == 1 ? "" : "s", o->speed);
        rc = CLI_EXIT_USAGE;
        goto done;
    }
    if (o->cycle_pick > 0) {
        st->pick = o->cycle_pick - 1;
    } else { /* default: the largest hunting motion */
        for (i = 1; i < st->n; i++) {
            if (st->c[i].amp_mm > st->c[st->pick].amp_mm) {
                st->pick = i;
            }
        }
    }

done:
    hunting_options_free(opts);
    hunting_report_free(rep);
    return rc;
}

/* The choice of cycle, for the text header or stderr. */
static void print_cycle_choice(FILE *out, const struct cli_options *o, const struct sim_start *st)
{
    size_t k;

    fprintf(out, "start on stable cycle %zu of %zu at v = %g m/s (branch born at V_H = %.6g "
                 "m/s%s):\n", st->pick + 1, st->n, o->speed, st->v_hopf,
            st->n > 1 ? "; --cycle N picks another" : "");
    for (k = 0; k < st->n; k++) {
        fprintf(out, "  %s %zu: y amplitude %.6g mm, period %.6g s, largest non-trivial |mu| "
                     "%.4g\n", k == st->pick ? "*" : " ", k + 1, st->c[k].amp_mm,
                st->c[k].period, st->c[k].mu_max);
    }
}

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

int run_simulate(const struct cli_options *o)
{
    hunting_system *sys = NULL;
    hunting_trajectory *tr = NULL;
    struct sim_sample *smp = NULL;
    double x0[HUNTING_WHEELSET_DIM], tend, xe[HUNTING_WHEELSET_DIM], ta, ymin, ymax;
    size_t n = 0, k, steps;
    char failure[600] = "";
    char desc[4096];
    struct sim_start start;
    int rc, st, failed = 0;

    rc = build_speed_system(o, &sys);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    if (hunting_system_dim(sys) != HUNTING_WHEELSET_DIM) {
        fprintf(stderr, "hunting: simulate: unexpected state dimension %zu\n",
                hunting_system_dim(sys));
        rc = CLI_EXIT_NUMERIC;
        goto done;
    }
    if (o->from_cycle) {
        if (o->y0_given || o->psi0_given || o->dy0_given || o->dpsi0_given) {
            fprintf(stderr, "hunting: simulate: --from-cycle starts on the cycle: it takes no "
                            "--y0, --psi0, --dy0 or --dpsi0\n");
            rc = CLI_EXIT_USAGE;
            goto done;
        }
        if ((rc = find_start_cycles(o, sys, &start)) != CLI_EXIT_OK) {
            goto done;
        }
        memcpy(x0, start.c[start.pick].x, sizeof x0);
    } else {
        if (o->cycle_pick > 0) {
            fprintf(stderr, "hunting: simulate: --cycle needs --from-cycle\n");
            rc = CLI_EXIT_USAGE;
            goto done;
        }
        x0[HUNTING_WHEELSET_Y] = 1e-3 * o->y0_mm;
        x0[HUNTING_WHEELSET_DY] = o->dy0;
        x0[HUNTING_WHEELSET_PSI] = 1e-3 * o->psi0_mrad;
        x0[HUNTING_WHEELSET_DPSI] = o->dpsi0;
    }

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
        if (o->from_cycle) {
            print_cycle_choice(stderr, o, &start);
        }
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
        cli_json_number(stdout, 1e3 * x0[HUNTING_WHEELSET_Y]);
        fputs(", \"dy\": ", stdout);
        cli_json_number(stdout, x0[HUNTING_WHEELSET_DY]);
        fputs(", \"psi_mrad\": ", stdout);
        cli_json_number(stdout, 1e3 * x0[HUNTING_WHEELSET_PSI]);
        fputs(", \"dpsi\": ", stdout);
        cli_json_number(stdout, x0[HUNTING_WHEELSET_DPSI]);
        fputs("},\n  \"start_cycle\": ", stdout);
        if (o->from_cycle) {
            printf("{\"index\": %zu, \"of\": %zu, \"hopf_speed\": ", start.pick + 1, start.n);
            cli_json_number(stdout, start.v_hopf);
            fputs(", \"amplitude_mm\": ", stdout);
            cli_json_number(stdout, start.c[start.pick].amp_mm);
            fputs(", \"period\": ", stdout);
            cli_json_number(stdout, start.c[start.pick].period);
            fputs(", \"max_multiplier\": ", stdout);
            cli_json_number(stdout, start.c[start.pick].mu_max);
            fputs(", \"stable_cycles\": [", stdout);
            for (k = 0; k < start.n; k++) {
                fputs(k == 0 ? "{\"amplitude_mm\": " : ", {\"amplitude_mm\": ", stdout);
                cli_json_number(stdout, start.c[k].amp_mm);
                fputs(", \"period\": ", stdout);
                cli_json_number(stdout, start.c[k].period);
                fputs("}", stdout);
            }
            fputs("]}", stdout);
        } else {
            fputs("null", stdout);
        }
        fputs(",\n  \"t1\": ", stdout);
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
        printf("Simulation at v = %g m/s from y = %g mm, y' = %g m/s, psi = %g mrad, "
               "psi' = %g rad/s, t in [0, %g] s\n", o->speed, 1e3 * x0[HUNTING_WHEELSET_Y],
               x0[HUNTING_WHEELSET_DY], 1e3 * x0[HUNTING_WHEELSET_PSI],
               x0[HUNTING_WHEELSET_DPSI], o->t1);
        if (o->from_cycle) {
            print_cycle_choice(stdout, o, &start);
        }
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
        if (o->from_cycle) {
            double a = start.c[start.pick].amp_mm;
            printf("amplitude of the start cycle (collocation): %.6g mm; relative difference "
                   "%.2g\n", a, fabs(1e3 * fmax(fabs(ymin), fabs(ymax)) - a) / a);
        }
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

