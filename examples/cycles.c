/* Tutorial 6: the hunting limit cycles, their folds and the nonlinear
 * critical speed V_N.
 *
 * Above the Hopf speed V_H straight running is unstable and the wheelset
 * hunts: it settles on a periodic lateral-yaw motion, a limit cycle.  The
 * cycles born at V_H form a branch (amplitude against speed).  Where the
 * branch turns back (a fold of cycles, LPC) stability changes, and when it
 * reaches speeds below V_H there is hysteresis: between the lowest fold V_N
 * and V_H straight running is stable, yet a large enough disturbance (a bad
 * joint, a switch) starts hunting that does not die out.
 *
 * The library follows the branch by orthogonal collocation and
 * pseudo-arclength continuation from the Hopf point (include/hunting/cycles.h);
 * every point comes with its Floquet multipliers, hence its stability, and the
 * stable windows between the located special points give V_N.
 *
 * Usage: ./build/examples/cycles [PRESET]   (default lma-100k) */
#include <hunting/hunting.h>

#include <math.h>
#include <stdio.h>

#define TRY(call)                                                                           \
    do {                                                                                    \
        int st_ = (call);                                                                   \
        if (st_ != HUNTING_OK) {                                                            \
            fprintf(stderr, "cycles: %s: %s (%s)\n", #call, hunting_strerror(st_),          \
                    hunting_last_error());                                                  \
            goto done;                                                                      \
        }                                                                                   \
    } while (0)

int main(int argc, char **argv)
{
    const char *preset = argc > 1 ? argv[1] : "lma-100k";
    hunting_vehicle *veh = NULL;
    hunting_conicity *con = NULL;
    hunting_flange *fl = NULL;
    hunting_system *sys = NULL;
    hunting_hopf_list *hopf = NULL;
    hunting_options *opt = NULL;
    hunting_cycle_branch *br = NULL;
    double v_h, v_n, a_n;
    size_t i, j, n;
    int st, found, at_fold, reason, rc = 1;

    /* 1. The model and its Hopf points, as in tutorial table2. */
    TRY(hunting_vehicle_create(&veh));
    TRY(hunting_conicity_create_preset(&con, preset));
    TRY(hunting_flange_create_by_name(&fl, "exponential"));
    TRY(hunting_wheelset_create(&sys, veh, con, fl, 5.0));
    TRY(hunting_hopf_find(sys, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, &hopf));
    if (hunting_hopf_count(hopf) == 0) {
        printf("%s: no Hopf point in [5, 200] m/s, so no hunting cycles\n", preset);
        rc = 0;
        goto done;
    }
    TRY(hunting_hopf_param(hopf, 0, &v_h));

    /* 2. Continuation options: the wheelset's (the library's
     *    hunting_options_wheelset): stop beyond 15 mm of lateral
     *    amplitude, measure the amplitude in y, and scale the arclength so
     *    that one unit is about 1 mm of amplitude (1e-3 m) or 1 m/s of
     *    speed: the step control then treats both alike.  Here the speed
     *    range is cut to 5..80 m/s. */
    TRY(hunting_options_create(&opt, HUNTING_ANALYSIS_CYCLES));
    TRY(hunting_options_wheelset(opt));
    TRY(hunting_options_set_double(opt, HUNTING_CYCLES_OPT_PMAX, 80.0));

    /* 3. The branch from the first (lowest-speed) Hopf point.  On
     *    HUNTING_ECONVERGE the branch computed so far is still returned. */
    st = hunting_cycles_from_hopf(sys, HUNTING_WHEELSET_V, hopf, 0, opt, &br);
    if (st != HUNTING_OK) {
        fprintf(stderr, "cycles: continuation stopped early: %s (%s)\n", hunting_strerror(st),
                hunting_last_error());
        if (br == NULL) {
            goto done;
        }
    }

    /* 4. The table.  Point 0 is the Hopf point itself (amplitude 0).  The
     *    amplitude is the largest |y| over the cycle; straight running is
     *    y = 0, so no offset is needed. */
    n = hunting_cycle_count(br);
    printf("Preset %s: cycles born at V_H = %.4f m/s\n\n", preset, v_h);
    printf("   #    v [m/s]  max|y| [mm]  period [s]  stable\n");
    for (i = 0; i < n; i++) {
        double v, period, ymin, ymax;
        int stable;
        TRY(hunting_cycle_point(br, i, &v, &period, &stable));
        TRY(hunting_cycle_extent(br, i, HUNTING_WHEELSET_Y, &ymin, &ymax));
        printf("%4zu %10.4f %12.4f %11.6f  %s\n", i, v, 1e3 * fmax(fabs(ymin), fabs(ymax)),
               period, stable ? "yes" : "no");
    }

    /* 5. Special points, in order along the branch: folds (LPC), period
     *    doublings (PD), torus bifurcations (NS). */
    printf("\nSpecial points:\n");
    for (j = 0; j < hunting_cycle_special_count(br); j++) {
        int type;
        double v, period, amp;
        TRY(hunting_cycle_special(br, j, &type, &v, &period, &amp, NULL));
        printf("  %-3s at v = %.4f m/s, max|y| = %.4f mm, period %.6f s\n",
               hunting_cycle_special_name(type), v, 1e3 * amp, period);
    }
    if (hunting_cycle_special_count(br) == 0) {
        printf("  none\n");
    }

    /* 6. Why the continuation stopped, and V_N: the lowest speed of a stable cycle
     *    on the branch, if that is below V_H. */
    TRY(hunting_cycle_stop_reason(br, &reason));
    printf("\nStopped because: %s\n",
           reason == HUNTING_CYCLE_STOP_AMPLITUDE ? "the amplitude limit was reached"
           : reason == HUNTING_CYCLE_STOP_PARAM   ? "the speed left [5, 80] m/s"
           : reason == HUNTING_CYCLE_STOP_POINTS  ? "the point limit was reached"
           : reason == HUNTING_CYCLE_STOP_PERIOD  ? "the period grew without bound"
                                                  : "a step failed");
    TRY(hunting_cycle_nonlinear_critical(br, &found, &v_n, &a_n, &at_fold));
    if (!found) {
        printf("V_N: none, no stable cycle of the branch lies below V_H: no hysteresis.\n");
    } else {
        printf("V_N = %.4f m/s (%s), max|y| = %.3f mm there.\n", v_n,
               at_fold ? "a fold of cycles" : "not a fold: a period doubling or the branch end", 1e3 * a_n);
        printf("Between V_N and V_H (%.2f m/s wide) straight running is stable but a large\n"
               "disturbance leads to hunting: see ./hysteresis for a simulation.\n", v_h - v_n);
    }
    rc = st == HUNTING_OK ? 0 : 1;

done:
    hunting_cycle_branch_free(br);
    hunting_options_free(opt);
    hunting_hopf_list_free(hopf);
    hunting_system_free(sys);
    hunting_flange_free(fl);
    hunting_conicity_free(con);
    hunting_vehicle_free(veh);
    return rc;
}
