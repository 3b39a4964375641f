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
 * stable windows between the located special points give V_N.  The report
 * layer (include/hunting/report.h) runs it all in one call: the Hopf search,
 * the critical Hopf point, the branch, V_N and the reason for it.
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
    hunting_report *rep = NULL;
    const hunting_cycle_branch *br = NULL;
    double v_h, v_n, a_n, hyst_from, hyst_to;
    size_t i, j, n;
    int st, found, hyst, why, reason, rc = 1;

    /* 1. The model, as in tutorial table2. */
    TRY(hunting_vehicle_create(&veh));
    TRY(hunting_conicity_create_preset(&con, preset));
    TRY(hunting_flange_create_by_name(&fl, "exponential"));
    TRY(hunting_wheelset_create(&sys, veh, con, fl, 5.0));

    /* 2. Continuation options: NULL, the wheelset's defaults (the library's
     *    hunting_options_wheelset): stop beyond 15 mm of lateral
     *    amplitude, measure the amplitude in y, and scale the arclength so
     *    that one unit is about 1 mm of amplitude (1e-3 m) or 1 m/s of speed:
     *    the step control then treats both alike; the period-2 branches born
     *    at period doublings are followed too (V_N counts them). */

    /* 3. The report over 5..200 m/s: the Hopf points, the critical one (the
     *    first where straight running loses stability), the branch born
     *    there.  When the continuation stops early the report still holds
     *    the branch computed so far (and the status says why). */
    st = hunting_report_run(sys, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, NULL, &rep);
    if (st != HUNTING_OK) {
        fprintf(stderr, "cycles: the report stopped early: %s (%s)\n", hunting_strerror(st),
                hunting_last_error());
        if (rep == NULL) {
            goto done;
        }
    }
    TRY(hunting_report_critical(rep, &found, NULL));
    if (!found) {
        printf("%s: no Hopf point in [5, 200] m/s where straight running loses stability, so "
               "no hunting cycles\n", preset);
        rc = 0;
        goto done;
    }
    TRY(hunting_report_critical_point(rep, &v_h, NULL, NULL, NULL));
    TRY(hunting_report_branch(rep, &br));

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
           : reason == HUNTING_CYCLE_STOP_PARAM   ? "the speed left [5, 200] m/s"
           : reason == HUNTING_CYCLE_STOP_POINTS  ? "the point limit was reached"
           : reason == HUNTING_CYCLE_STOP_PERIOD  ? "the period grew without bound"
                                                  : "a step failed");
    if (st != HUNTING_OK) {
        printf("V_N: not known, the branch is incomplete.\n");
        goto done;
    }
    TRY(hunting_report_nonlinear_critical(rep, &found, &v_n, &a_n, &why, NULL));
    TRY(hunting_report_hysteresis(rep, &hyst, &hyst_from, &hyst_to));
    if (!found) {
        printf("V_N: none (%s): no stable cycle of the branch lies below V_H: no hysteresis.\n",
               hunting_vn_reason_name(why));
    } else if (!hyst) {
        printf("V_N = V_H = %.4f m/s (%s): the cycles are born stable, no hysteresis.\n", v_n,
               hunting_vn_reason_name(why));
    } else {
        printf("V_N = %.4f m/s (%s), max|y| = %.3f mm there.\n", v_n,
               why == HUNTING_VN_FOLD    ? "a fold of cycles"
               : why == HUNTING_VN_RANGE ? "the end of the computed branch: an upper bound"
                                         : hunting_vn_reason_name(why),
               1e3 * a_n);
        printf("Between V_N and V_H, [%.4f, %.4f] m/s (%.2f m/s wide), straight running is\n"
               "stable but a large disturbance leads to hunting: see ./hysteresis for a\n"
               "simulation.\n", hyst_from, hyst_to, hyst_to - hyst_from);
    }
    rc = 0;

done:
    hunting_report_free(rep);
    hunting_system_free(sys);
    hunting_flange_free(fl);
    hunting_conicity_free(con);
    hunting_vehicle_free(veh);
    return rc;
}
