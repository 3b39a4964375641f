/* The README's snippet as a program (tests/examples_run.cmake runs it and
 * checks what it prints): V_H, l1 and V_N of the lma-100k wheelset through the
 * report layer, with the wheelset's default options. */
#include <stdio.h>

#include <hunting/hunting.h>

int main(void)
{
    hunting_vehicle *veh = NULL;
    hunting_conicity *con = NULL;
    hunting_flange *fl = NULL;
    hunting_system *sys = NULL;
    hunting_report *rep = NULL;
    double vh, l1, vn, amp;
    int type, found, reason, rc = 1;

    hunting_vehicle_create(&veh);                        /* Table 1 */
    hunting_conicity_create_preset(&con, "lma-100k");
    hunting_flange_create_by_name(&fl, "exponential");
    hunting_wheelset_create(&sys, veh, con, fl, 40.0);   /* copies the models */
    /* Hopf search on [5, 200] m/s, the critical Hopf point, its cycle branch
     * and V_N; NULL options: the wheelset's defaults */
    if (hunting_report_run(sys, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, NULL, &rep)
            != HUNTING_OK) {
        fprintf(stderr, "report: %s\n", hunting_last_error());
        goto done;
    }
    hunting_report_critical(rep, &found, NULL);
    if (!found) {
        printf("stable up to 200 m/s\n");
    } else {
        hunting_report_critical_point(rep, &vh, NULL, &l1, &type);
        printf("V_H = %.4f m/s, l1 = %.4g (%s)\n", vh, l1, hunting_hopf_type_name(type));
        hunting_report_nonlinear_critical(rep, &found, &vn, &amp, &reason, NULL);
        if (found)
            printf("V_N = %.4f m/s (%s, cycle amplitude %.2f mm)\n", vn,
                   hunting_vn_reason_name(reason), 1e3 * amp);
        else
            printf("V_N: none (%s)\n", hunting_vn_reason_name(reason));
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
