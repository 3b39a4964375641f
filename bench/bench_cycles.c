/* Benchmark of the limit-cycle continuation: the whole branch of each preset
 * from its Hopf point to 15 mm amplitude or 100 m/s, with folds located, at
 * the default settings and refined; prints points, folds, V_N and the time.
 * Usage: bench_cycles [pmax]. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "hunting/hunting.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void check(int rc, const char *what)
{
    if (rc) {
        fprintf(stderr, "bench_cycles: %s: %s (%s)\n", what, hunting_strerror(rc), hunting_last_error());
        exit(1);
    }
}

int main(int argc, char **argv)
{
    double pmax = argc > 1 ? atof(argv[1]) : 200.0;
    const char *presets[] = {"lma-50k", "lma-100k", "lma-200k"};
    printf("libhunting %s: cycle branches from the Hopf point to 15 mm or %.0f m/s\n",
           hunting_version(), pmax);
    printf("%-9s %-22s %6s %5s %14s %10s\n", "preset", "settings", "points", "folds", "V_N [m/s]",
           "time [ms]");
    for (int k = 0; k < 3; k++) {
        hunting_vehicle *veh;
        hunting_conicity *con;
        hunting_flange *fl;
        hunting_system *sys;
        hunting_hopf_list *h;
        check(hunting_vehicle_create(&veh), "vehicle");
        check(hunting_conicity_create_preset(&con, presets[k]), "preset");
        check(hunting_flange_create_by_name(&fl, "exponential"), "flange");
        check(hunting_wheelset_create(&sys, veh, con, fl, 40.0), "wheelset");
        check(hunting_hopf_find(sys, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, 0, &h), "hopf");
        const double rtol[2] = {1e-10, 1e-12}, segs[2] = {8, 16};
        for (int r = 0; r < 2; r++) {
            hunting_cycle_options *o;
            hunting_cycle_branch *b;
            check(hunting_cycle_options_create(&o), "options");
            check(hunting_cycle_options_set(o, HUNTING_CYCLE_PMIN, 5.0), "opt");
            check(hunting_cycle_options_set(o, HUNTING_CYCLE_PMAX, pmax), "opt");
            check(hunting_cycle_options_set(o, HUNTING_CYCLE_MAX_AMPLITUDE, 15e-3), "opt");
            check(hunting_cycle_options_set(o, HUNTING_CYCLE_AMPLITUDE_SCALE, 1e-3), "opt");
            check(hunting_cycle_options_set(o, HUNTING_CYCLE_RTOL, rtol[r]), "opt");
            check(hunting_cycle_options_set(o, HUNTING_CYCLE_SEGMENTS, segs[r]), "opt");
            double t0 = now();
            check(hunting_cycles_from_hopf(sys, HUNTING_WHEELSET_V, h, 0, o, &b), "cycles");
            double t = now() - t0;
            int found, at_fold;
            double vn;
            check(hunting_cycle_nonlinear_critical(b, &found, &vn, NULL, &at_fold), "V_N");
            char settings[40], vns[32];
            snprintf(settings, sizeof settings, "rtol %.0e, %d segments", rtol[r], (int)segs[r]);
            if (found) snprintf(vns, sizeof vns, "%.10f%s", vn, at_fold ? "" : "*");
            else snprintf(vns, sizeof vns, "none");
            printf("%-9s %-22s %6zu %5zu %14s %10.1f\n", presets[k], settings, hunting_cycle_count(b),
                   hunting_cycle_special_count(b), vns, 1e3 * t);
            hunting_cycle_branch_free(b);
            hunting_cycle_options_free(o);
        }
        hunting_hopf_list_free(h);
        hunting_system_free(sys);
        hunting_flange_free(fl);
        hunting_conicity_free(con);
        hunting_vehicle_free(veh);
    }
    printf("(* = not a fold: a period doubling or the end of the computed branch)\n");
    return 0;
}
