/* Tutorial 7: hysteresis, seen in time simulations.
 *
 * Tutorial 6 found, on the cycle branch, a nonlinear critical speed V_N below
 * the Hopf speed V_H: between the two, straight running and large hunting
 * both are stable.  Here we check that by simulation, at speeds taken from
 * the branch itself (nothing is a constant of one preset):
 *
 *  - inside every stable window of the branch below V_H (for lma-100k:
 *    [V_N, V_H]) we start one run ON the stable cycle at that speed (the
 *    branch corrected onto exactly that speed by hunting_cycle_at_param) and
 *    one from straight running displaced by 0.5 mm.  The first keeps its
 *    amplitude, the second decays: two motions at one speed, the hysteresis;
 *  - below V_N we start from the large cycle found above and watch it die
 *    out: no hunting survives there;
 *  - between two stable windows below V_H (lma-50k has a period-doubling
 *    gap) the period-1 cycle is unstable: started on it, the motion leaves
 *    it, and we say where it goes rather than claim it survives.
 *
 * A run on a stable cycle lasts 20 periods of the cycle; any other run goes
 * on until it decays or settles, and says which.  max|y| over the last 4
 * periods is shown.
 *
 * Usage: ./build/examples/hysteresis [PRESET]   (default lma-100k) */
#include <hunting/hunting.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define TRY(call)                                                                           \
    do {                                                                                    \
        int st_ = (call);                                                                   \
        if (st_ != HUNTING_OK) {                                                            \
            fprintf(stderr, "hysteresis: %s: %s (%s)\n", #call, hunting_strerror(st_),      \
                    hunting_last_error());                                                  \
            goto done;                                                                      \
        }                                                                                   \
    } while (0)

#define PERIODS 20      /* length of a run, in cycle periods */
#define DISTURBANCE 0.5e-3 /* m: the small lateral displacement of straight running */
#define MAX_WINDOWS 16
#define MAX_PERIODS 600 /* the longest run_until */

/* A run of `periods` periods T at speed v from x (overwritten by the final
 * state); *amp = max |y| over its last 4 periods. */
static int run(hunting_system *sys, double v, double *x, double T, int periods, double *amp)
{
    hunting_trajectory *tr = NULL;
    double t1 = periods * T;
    int k, st;

    *amp = 0.0;
    if ((st = hunting_system_set_param(sys, HUNTING_WHEELSET_V, v)) != HUNTING_OK ||
        (st = hunting_integrate(sys, x, 0.0, t1, 1e-10, 1e-12, 0, &tr)) != HUNTING_OK) {
        hunting_trajectory_free(tr);
        return st;
    }
    for (k = 0; k <= 4000 && st == HUNTING_OK; k++) { /* dense output */
        double xs[HUNTING_WHEELSET_DIM];
        st = hunting_trajectory_eval(tr, t1 - 4.0 * T * (1.0 - k / 4000.0), xs);
        *amp = fmax(*amp, fabs(xs[HUNTING_WHEELSET_Y]));
    }
    if (st == HUNTING_OK) {
        st = hunting_trajectory_eval(tr, t1, x);
    }
    hunting_trajectory_free(tr);
    return st;
}

/* Where a motion that is not a stable cycle goes: runs of PERIODS periods,
 * one after the other, until max|y| is below 5 % of start (decays), or
 * changes by less than 0.1 % from one run to the next (settles), or
 * MAX_PERIODS are spent.  *periods: the periods simulated. */
static int run_until(hunting_system *sys, double v, const double *x0, double T, double start,
                     double *amp, int *periods, const char **outcome)
{
    double x[HUNTING_WHEELSET_DIM], prev = -1.0, change = 0.0;
    int k, st;

    for (k = 0; k < HUNTING_WHEELSET_DIM; k++) {
        x[k] = x0[k];
    }
    *outcome = "still changing";
    for (*periods = 0; *periods < MAX_PERIODS;) {
        if ((st = run(sys, v, x, T, PERIODS, amp)) != HUNTING_OK) {
            return st;
        }
        *periods += PERIODS;
        if (*amp < 0.05 * start) {
            *outcome = "decays";
            break;
        }
        if (prev >= 0.0 && fabs(*amp - prev) <= 1e-3 * *amp) {
            *outcome = "settles on another motion";
            break;
        }
        change = prev >= 0.0 ? *amp - prev : 0.0;
        prev = *amp;
    }
    if (*periods >= MAX_PERIODS) {
        *outcome = change < 0.0 ? "still shrinking (slowly: close to a bifurcation)"
                               : "still growing";
    }
    return HUNTING_OK;
}

/* The cycle of branch br at speed v with the largest y amplitude; only
 * stable ones when want_stable.  *found = 0 when there is none. */
static int cycle_at(const hunting_system *sys, const hunting_cycle_branch *br, double v,
                    int want_stable, double *x, double *T, double *amp, int *stable, int *found)
{
    size_t i, n = hunting_cycle_count(br);

    *found = 0;
    for (i = 0; i + 1 < n; i++) {
        double pa, pb, xc[HUNTING_WHEELSET_DIM], Tc, lo[HUNTING_WHEELSET_DIM],
            hi[HUNTING_WHEELSET_DIM], a;
        int sc, st;
        if ((st = hunting_cycle_point(br, i, &pa, NULL, NULL)) != HUNTING_OK ||
            (st = hunting_cycle_point(br, i + 1, &pb, NULL, NULL)) != HUNTING_OK) {
            return st;
        }
        if (!(v >= fmin(pa, pb) && v <= fmax(pa, pb))) {
            continue;
        }
        if (hunting_cycle_at_param(sys, HUNTING_WHEELSET_V, br, i, v, NULL, xc, &Tc, &sc, lo, hi,
                                   NULL) != HUNTING_OK ||
            (want_stable && !sc)) {
            continue;
        }
        a = fmax(fabs(lo[HUNTING_WHEELSET_Y]), fabs(hi[HUNTING_WHEELSET_Y]));
        if (!*found || a > *amp) {
            for (st = 0; st < HUNTING_WHEELSET_DIM; st++) {
                x[st] = xc[st];
            }
            *T = Tc;
            *amp = a;
            *stable = sc;
            *found = 1;
        }
    }
    return HUNTING_OK;
}

int main(int argc, char **argv)
{
    const char *preset = argc > 1 ? argv[1] : "lma-100k";
    hunting_vehicle *veh = NULL;
    hunting_conicity *con = NULL;
    hunting_flange *fl = NULL;
    hunting_system *sys = NULL;
    hunting_report *rep = NULL;
    const hunting_cycle_branch *br = NULL;
    double v_h = 0.0, v_n = 0.0, lo[MAX_WINDOWS], hi[MAX_WINDOWS];
    double x_big[HUNTING_WHEELSET_DIM], T_big = 0.0, a_big = 0.0;
    size_t j, nw = 0;
    int found = 0, have_big = 0, rc = 1;

    if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
        fprintf(stderr, "Usage: %s [PRESET]   (lma-50k, lma-100k or lma-200k; default "
                        "lma-100k)\n", argv[0]);
        return argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) ? 0
                                                                                           : 2;
    }

    /* 1. Model, and the report: the critical Hopf point V_H, the cycle
     *    branch born there (the wheelset's options), V_N, as in tutorial 6. */
    TRY(hunting_vehicle_create(&veh));
    TRY(hunting_conicity_create_preset(&con, preset));
    TRY(hunting_flange_create_by_name(&fl, "exponential"));
    TRY(hunting_wheelset_create(&sys, veh, con, fl, 5.0));
    TRY(hunting_report_run(sys, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, NULL, &rep));
    TRY(hunting_report_critical(rep, &found, NULL));
    if (!found) {
        printf("%s: no Hopf point in [5, 200] m/s where straight running loses stability\n",
               preset);
        rc = 0;
        goto done;
    }
    TRY(hunting_report_critical_point(rep, &v_h, NULL, NULL, NULL));
    TRY(hunting_report_branch(rep, &br));
    /* the hysteresis window [V_N, V_H]: V_N below V_H */
    TRY(hunting_report_hysteresis(rep, &found, &v_n, NULL));

    printf("Preset %s: V_H = %.4f m/s, V_N = ", preset, v_h);
    if (found) {
        printf("%.4f m/s (the lowest stable cycle of the branch)\n", v_n);
    } else {
        printf("none: no stable cycle below V_H, so no hysteresis to show\n");
        rc = 0;
        goto done;
    }

    /* 2. The stable windows below V_H, cut at V_H, in increasing speed. */
    printf("stable windows of the cycle branch below V_H [m/s]:");
    for (j = 0; j < hunting_cycle_window_count(br) && nw < MAX_WINDOWS; j++) {
        double a, b;
        size_t k;
        TRY(hunting_cycle_window(br, j, &a, &b, NULL, NULL));
        a = fmin(a, b);
        b = fmin(fmax(a, b), v_h);
        if (!(a < v_h)) {
            continue;
        }
        for (k = nw; k > 0 && lo[k - 1] > a; k--) {
            lo[k] = lo[k - 1];
            hi[k] = hi[k - 1];
        }
        lo[k] = a;
        hi[k] = b;
        nw++;
    }
    for (j = 0; j < nw; j++) {
        printf(" [%.4f, %.4f]", lo[j], hi[j]);
    }
    printf("\n\nA run started on a cycle (the branch corrected onto exactly that speed) lasts\n"
           "%d periods of the cycle; any other run goes on, %d periods at a time, until it\n"
           "decays below 5 %% of its start or settles (up to %d periods).  max|y| over the\n"
           "last 4 periods of the run.\n\n", PERIODS, PERIODS, MAX_PERIODS);
    printf("  v [m/s]  start                           max|y| at start [mm]  at the end [mm]"
           "  periods  outcome\n");

    /* 3. In each window: sustained from the cycle, decay from 0.5 mm. */
    for (j = 0; j < nw; j++) {
        double v = 0.5 * (lo[j] + hi[j]), x[HUNTING_WHEELSET_DIM], x1[HUNTING_WHEELSET_DIM];
        double x_rest[HUNTING_WHEELSET_DIM] = {DISTURBANCE, 0.0, 0.0, 0.0}, T, a0, a1;
        const char *outcome;
        int stable, got, np, k;
        TRY(cycle_at(sys, br, v, 1, x, &T, &a0, &stable, &got));
        if (!got) {
            printf("  %7.3f  (no stable cycle resolved at this speed)\n", v);
            continue;
        }
        for (k = 0; k < HUNTING_WHEELSET_DIM; k++) {
            x1[k] = x[k];
        }
        TRY(run(sys, v, x1, T, PERIODS, &a1));
        printf("  %7.3f  on the stable cycle              %20.4f %16.4f %8d  %s (%.1e relative)\n",
               v, 1e3 * a0, 1e3 * a1, PERIODS,
               fabs(a1 - a0) <= 1e-3 * a0 ? "kept" : "NOT kept", fabs(a1 - a0) / a0);
        TRY(run_until(sys, v, x_rest, T, DISTURBANCE, &a1, &np, &outcome));
        printf("  %7.3f  straight running + %.1f mm      %20.4f %16.4f %8d  %s\n", v,
               1e3 * DISTURBANCE, 1e3 * DISTURBANCE, 1e3 * a1, np, outcome);
        if (a0 > a_big) {
            have_big = 1;
            a_big = a0;
            T_big = T;
            for (k = 0; k < HUNTING_WHEELSET_DIM; k++) {
                x_big[k] = x[k];
            }
        }
        /* 4. Between this window and the next the cycle of the branch is
         *    unstable (for lma-50k: between two period doublings). */
        if (j + 1 < nw && lo[j + 1] > hi[j]) {
            double vg = 0.5 * (hi[j] + lo[j + 1]);
            TRY(cycle_at(sys, br, vg, 0, x, &T, &a0, &stable, &got));
            if (got && !stable) {
                TRY(run_until(sys, vg, x, T, a0, &a1, &np, &outcome));
                printf("  %7.3f  on the UNSTABLE cycle (a gap)    %20.4f %16.4f %8d  %s\n", vg,
                       1e3 * a0, 1e3 * a1, np, outcome);
            }
        }
    }

    /* 5. Below V_N: the largest sustained cycle above, brought down. */
    if (have_big) {
        double v = v_n - fmax(1.0, 0.03 * v_n), a1;
        const char *outcome;
        int np;
        TRY(run_until(sys, v, x_big, T_big, a_big, &a1, &np, &outcome));
        printf("  %7.3f  below V_N, from the cycle above %20.4f %16.4f %8d  %s\n", v,
               1e3 * a_big, 1e3 * a1, np, outcome);
    }
    printf("\n\"kept\": within 0.1 %% of the start after %d periods.  Where, at one speed,\n"
           "the run on the cycle is kept and the small disturbance decays, the motion depends\n"
           "on the history: that is the hysteresis between V_N and V_H.  Read the last line\n"
           "for what happens to the large cycle below V_N.\n", PERIODS);
    rc = 0;

done:
    hunting_report_free(rep);
    hunting_system_free(sys);
    hunting_flange_free(fl);
    hunting_conicity_free(con);
    hunting_vehicle_free(veh);
    return rc;
}
