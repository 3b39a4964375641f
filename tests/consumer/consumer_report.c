/* A consumer of the INSTALLED libhunting's report layer (report.h), built by
 * tests/consumer/CMakeLists.txt: the 100,000 km wheelset's V_H, l1, type,
 * V_N with its reason and the hysteresis window, in one call and through
 * the accessors only.  It checks what the headers promise (finite values
 * with HUNTING_OK, V_N < V_H with a hysteresis window [V_N, V_H], a reason
 * with a name) and the paper's V_H (45.37 m/s, Table 2) to 0.1 %; it exits
 * non-zero if anything disagrees. */
#include <hunting/hunting.h>

#include <math.h>
#include <stdio.h>

#define CHECK(call)                                                                     \
    do {                                                                                \
        int st_ = (call);                                                               \
        if (st_ != HUNTING_OK) {                                                        \
            printf("FAIL: %s: %s (%s)\n", #call, hunting_strerror(st_),                 \
                   hunting_last_error());                                               \
            failures++;                                                                 \
            goto done;                                                                  \
        }                                                                               \
    } while (0)

int main(void)
{
    hunting_vehicle *v = NULL;
    hunting_conicity *c = NULL;
    hunting_flange *f = NULL;
    hunting_system *s = NULL;
    hunting_report *r = NULL;
    const hunting_cycle_branch *b = NULL;
    double vh = 0, omega = 0, l1 = 0, vn = 0, amp = 0, from = 0, to = 0;
    int found = 0, type = 0, reason = -1, hyst = 0, failures = 0;
    size_t idx = 0, branch = 0;
    long long rhs = 0, jac = 0, steps = 0;
    const char *name;

    CHECK(hunting_vehicle_create(&v));
    CHECK(hunting_conicity_create_preset(&c, "lma-100k"));
    CHECK(hunting_flange_create_by_name(&f, "exponential"));
    CHECK(hunting_wheelset_create(&s, v, c, f, 5.0));
    CHECK(hunting_report_run(s, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, NULL, &r));
    CHECK(hunting_report_critical(r, &found, &idx));
    if (!found) {
        printf("FAIL: no critical Hopf point\n");
        failures++;
        goto done;
    }
    CHECK(hunting_report_critical_point(r, &vh, &omega, &l1, &type));
    CHECK(hunting_report_nonlinear_critical(r, &found, &vn, &amp, &reason, &branch));
    CHECK(hunting_report_hysteresis(r, &hyst, &from, &to));
    CHECK(hunting_report_branch(r, &b));
    CHECK(hunting_report_evaluations(r, &rhs, &jac, &steps));
    name = hunting_vn_reason_name(reason);
    printf("V_H = %.4f m/s (Hopf point %zu), omega = %.4f rad/s, l1 = %.4g (%s)\n", vh, idx,
           omega, l1, hunting_hopf_type_name(type) ? hunting_hopf_type_name(type) : "?");
    printf("V_N = %.4f m/s (%s, branch %zu, max|y| = %.3f mm), hysteresis [%.4f, %.4f] m/s\n",
           vn, name ? name : "?", branch, 1e3 * amp, from, to);
    printf("branch: %zu points; %lld rhs, %lld Jacobian evaluations, %lld steps\n",
           hunting_cycle_count(b), rhs, jac, steps);
    if (!(isfinite(vh) && isfinite(omega) && isfinite(l1) && omega > 0)) {
        printf("FAIL: a critical point value is not finite\n");
        failures++;
    }
    if (fabs(vh - 45.37) > 1e-3 * 45.37) {
        printf("FAIL: V_H is not the paper's 45.37 m/s to 0.1 %%\n");
        failures++;
    }
    if (!found || name == NULL || !isfinite(vn) || !(vn < vh) || !hyst || from != vn ||
        to != vh) {
        printf("FAIL: expected V_N below V_H with the hysteresis window [V_N, V_H]\n");
        failures++;
    }
    if (hunting_cycle_count(b) < 2 || rhs <= 0 || jac <= 0 || steps <= 0) {
        printf("FAIL: no branch or no evaluation counts\n");
        failures++;
    }

done:
    hunting_report_free(r);
    hunting_system_free(s);
    hunting_flange_free(f);
    hunting_conicity_free(c);
    hunting_vehicle_free(v);
    if (failures != 0)
        return 1;
    printf("report consumer OK\n");
    return 0;
}
