/* Tutorial 2 (the headline analysis): the paper's Table 2, recomputed.
 *
 * For the three wear states of the paper (wheel profiles after 50,000,
 * 100,000 and 200,000 km), find the linear critical speed V_H where straight
 * running loses stability (a Hopf bifurcation), its frequency, and the first
 * Lyapunov coefficient l1 that says whether the loss is gentle
 * (supercritical: a small stable hunting cycle grows) or a jump (subcritical).
 * Then follow the branch of hunting cycles born at V_H up to 15 mm of
 * lateral amplitude: where it reaches below V_H, its lowest speed is the
 * nonlinear critical speed V_N (hysteresis between V_N and V_H).  One call
 * does all this: hunting_report_run (include/hunting/report.h), which also
 * says WHY V_N is what it is (a fold of cycles, a period doubling, ...).
 * Finally set the results beside the paper's printed values.
 *
 * Run: ./build/examples/table2 (exit status 0, or 1 when a call fails). */
#include <hunting/hunting.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

struct paper_row {
    const char *preset, *mileage;
    double v_h, l1;        /* the paper's Table 2 */
    const char *type;
    double v_n;            /* 0: "-", none */
};

static const struct paper_row paper[] = {
    {"lma-50k", "50,000 km", 86.92, -1.75, "supercritical", 0.0},
    {"lma-100k", "100,000 km", 45.37, 0.52, "subcritical", 44.75},
    {"lma-200k", "200,000 km", 40.10, 0.70, "subcritical", 38.70},
};

/* What the library finds about V_N, for the notes. */
struct vn_result {
    int ok, found, reason; /* reason: enum hunting_vn_reason */
    int hysteresis;        /* V_N < V_H: the window [V_N, V_H] */
    double v_n, amp;       /* amp: max |y| at V_N [m] */
    char special[256];     /* the special points along the branch, as text */
};

/* Run one library call; on failure say which one and why, and leave. */
#define TRY(call, what)                                                        \
    do {                                                                       \
        int st_ = (call);                                                      \
        if (st_ != HUNTING_OK) {                                               \
            fprintf(stderr, "table2: %s: %s: %s (%s)\n", row->preset, (what),  \
                    hunting_strerror(st_), hunting_last_error());              \
            goto done;                                                         \
        }                                                                      \
    } while (0)

/* Analyse one preset and print its table row.  Returns 0 or 1. */
static int analyse(const struct paper_row *row, struct vn_result *vn)
{
    hunting_vehicle *veh = NULL;
    hunting_conicity *con = NULL;
    hunting_flange *fl = NULL;
    hunting_system *sys = NULL;
    hunting_report *rep = NULL;
    const hunting_hopf_list *hopf = NULL;
    const hunting_cycle_branch *br = NULL;
    double v_h = 0, omega = 0, l1 = 0, c1 = 0, a_y = 0, side = 0;
    size_t i = 0, j;
    int type = 0, found = 0, rc = 1;
    const char *type_name;
    char vn_text[16] = "?", paper_vn[16] = "-";

    /* 1. The model: Table 1 vehicle, the preset's Gaussian conicity fit, the
     *    paper's exponential flange force, at a starting speed of 5 m/s. */
    TRY(hunting_vehicle_create(&veh), "vehicle");
    TRY(hunting_conicity_create_preset(&con, row->preset), "conicity preset");
    TRY(hunting_flange_create_by_name(&fl, "exponential"), "flange law");
    TRY(hunting_wheelset_create(&sys, veh, con, fl, 5.0), "wheelset");

    /* 2. The report for 5 <= v <= 200 m/s.  NULL: follow straight running
     *    from the origin; 0: the default step of the Hopf search; NULL cycle
     *    options: the wheelset's (continue the cycles up to 15 mm of lateral
     *    amplitude with 1 mm and 1 m/s as the units of arclength, and the
     *    period-2 branches born at period doublings).  The report finds every
     *    Hopf point, takes the critical one -- the first where straight
     *    running loses stability (stable just below it) -- and continues the
     *    cycles born there. */
    TRY(hunting_report_run(sys, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, NULL, &rep), "report");
    TRY(hunting_report_critical(rep, &found, &i), "critical point");
    if (!found) {
        fprintf(stderr, "table2: %s: no stability-losing Hopf point in [5, 200] m/s\n",
                row->preset);
        goto done;
    }

    /* 3. What the library knows about that point: V_H, the frequency, the
     *    first Lyapunov coefficient in both conventions, and the type (the
     *    other values from the report's Hopf list, point i). */
    TRY(hunting_report_critical_point(rep, &v_h, &omega, &l1, &type), "V_H");
    TRY(hunting_report_hopf_list(rep, &hopf), "Hopf list");
    TRY(hunting_hopf_lyapunov(hopf, i, NULL, &c1), "Lyapunov coefficient");
    /* Predicted lateral cycle amplitude a_y sqrt(|v - V_H|); a_y in m. */
    TRY(hunting_hopf_amplitude(hopf, i, HUNTING_WHEELSET_Y, &a_y, &side), "amplitude");
    type_name = hunting_hopf_type_name(type);

    /* 4. V_N and why: the lowest speed of a stable cycle below V_H on any
     *    followed branch, with the kind of point it is. */
    TRY(hunting_report_nonlinear_critical(rep, &vn->found, &vn->v_n, &vn->amp, &vn->reason, NULL),
        "V_N");
    TRY(hunting_report_hysteresis(rep, &vn->hysteresis, NULL, NULL), "hysteresis");
    TRY(hunting_report_branch(rep, &br), "cycle branch");
    /* For the notes: every special point along the branch (folds LPC,
     * period doublings PD, tori NS), as "LPC 46.83 (11.0 mm)". */
    for (j = 0; j < hunting_cycle_special_count(br); j++) {
        int t;
        double p, amp;
        size_t len = strlen(vn->special);
        const char *nl = strrchr(vn->special, '\n');
        size_t line = nl != NULL ? (size_t)(vn->special + len - nl) : len;
        TRY(hunting_cycle_special(br, j, &t, &p, NULL, &amp, NULL), "special point");
        snprintf(vn->special + len, sizeof vn->special - len, "%s%s %.2f (%.1f mm)",
                 j == 0 ? "" : line > 30 ? ",\n        " : ", ", hunting_cycle_special_name(t), p,
                 1000.0 * amp);
    }
    vn->ok = 1;
    if (vn->hysteresis) {
        snprintf(vn_text, sizeof vn_text, "%.2f%s", vn->v_n,
                 vn->reason == HUNTING_VN_FOLD ? "" : "*");
    } else {
        snprintf(vn_text, sizeof vn_text, "-");
    }

    if (row->v_n > 0) {
        snprintf(paper_vn, sizeof paper_vn, "%.2f", row->v_n);
    }

    printf("%-10s %7.2f %6.2f %+7.3f%% %7.3f %11.4g %10.4g %-13s %7.4g %6s %-4s |%6.2f "
           "%-13s %5s\n",
           row->mileage, v_h, row->v_h, 100.0 * (v_h - row->v_h) / row->v_h, omega, l1, c1,
           type_name != NULL ? type_name : "?", 1000.0 * a_y, vn_text, vn->hysteresis ? "yes" : "no",
           row->l1, row->type, paper_vn);
    rc = 0;

done:
    hunting_report_free(rep);
    hunting_system_free(sys);
    hunting_flange_free(fl);
    hunting_conicity_free(con);
    hunting_vehicle_free(veh);
    return rc;
}

/* The note on V_N for one preset: what the library found, beside the paper. */
static void vn_note(const struct paper_row *row, const struct vn_result *vn)
{
    printf("  - %s: ", row->mileage);
    if (!vn->ok) {
        printf("the cycle branch could not be computed (see the error above).\n");
        return;
    }
    if (!vn->hysteresis) {
        printf("%s: no hysteresis, %s.\n",
               vn->found ? "V_N = V_H, the cycles are born stable at V_H"
                         : "no stable cycle of the branch below V_H",
               row->v_n > 0 ? "but the paper has a V_N: the two DISAGREE" : "as in the paper");
    } else {
        printf("V_N = %.3f m/s (%s, max|y| = %.2f mm)", vn->v_n,
               vn->reason == HUNTING_VN_FOLD ? "a fold"
               : vn->reason == HUNTING_VN_RANGE
                   ? "the end of the computed branch: an upper bound"
                   : hunting_vn_reason_name(vn->reason),
               1000.0 * vn->amp);
        if (row->v_n > 0) {
            double d = 100.0 * (vn->v_n - row->v_n) / row->v_n;
            printf(";\n      paper %.2f: %s by %+.1f %%.\n", row->v_n,
                   fabs(d) <= 0.5 ? "agrees to within 0.5 %, off" : "does NOT reproduce, off", d);
        } else {
            printf(";\n      the paper has none: the two DISAGREE.\n");
        }
    }
    printf("      Along the branch: %s.\n",
           vn->special[0] != '\0' ? vn->special : "no special point");
}

int main(void)
{
    struct vn_result vn[sizeof paper / sizeof paper[0]];
    size_t k;
    int rc = 0;

    printf("Table 2 of the paper, recomputed with libhunting %s\n\n", hunting_version());
    printf("%-10s %7s %6s %8s %7s %11s %10s %-13s %7s %6s %-4s |%6s %-13s %5s\n", "", "V_H",
           "V_H", "", "omega", "l1", "c1_real", "", "a_y", "V_N", "hyst", "l1", "type", "V_N");
    printf("%-10s %7s %6s %8s %7s %11s %10s %-13s %7s %6s %-4s |%6s %-13s %5s\n", "mileage",
           "[m/s]", "paper", "diff", "[rad/s]", "Kuznetsov", "MatCont", "type", "[1]", "[m/s]",
           "[2]", "paper", "paper", "paper");
    for (k = 0; k < sizeof paper / sizeof paper[0]; k++) {
        memset(&vn[k], 0, sizeof vn[k]);
        rc |= analyse(&paper[k], &vn[k]);
    }

    printf("\nLeft of '|': computed by libhunting; right: printed in the paper.\n"
           "V_H: lowest speed in [5, 200] m/s where straight running becomes unstable.\n"
           "l1 = Re(c)/(2 omega) (Kuznetsov's book, AUTO-07p) and c1_real = Re(c)/2 (MatCont,\n"
           "BifurcationKit) are two conventions of one coefficient; only the sign is\n"
           "convention-free: negative = supercritical, positive = subcritical.\n"
           "[1] a_y [mm per sqrt(m/s)]: predicted cycle amplitude of y is a_y sqrt(|v - V_H|).\n"
           "    A huge a_y (tiny l1) means the onset is gentle only in a vanishingly small\n"
           "    speed range: the amplitude rises steeply to flange contact (./lyapunov).\n"
           "V_N: nonlinear critical speed, the lowest speed of a STABLE hunting cycle on the\n"
           "    branch born at V_H or on the period-2 branches born at its period doublings\n"
           "    (continued up to 15 mm of amplitude in [5, 200] m/s), when it is below V_H;\n"
           "    it is an edge of a stable window between located special points; '*' when\n"
           "    that edge is not a fold but a period doubling or the end of the branch.\n"
           "[2] hysteresis: V_N found; between V_N and V_H straight running is stable, but a\n"
           "    large disturbance starts hunting (./cycles, ./hysteresis).\n"
           "\n"
           "Notes.\n"
           "* V_H reproduces the paper to a few hundredths of a percent.\n"
           "* The paper's l1 column does NOT reproduce from the model it prints, in value or\n"
           "  (100k, 200k) in sign, under any normalisation or unit convention tried (see\n"
           "  the README).  Near y = 0 the 100k and 200k conicity fits are almost flat, so the\n"
           "  local cubic terms are tiny.  The library's l1 is verified independently\n"
           "  (closed-form oracles, analytic vs. finite-difference derivatives).\n"
           "* Nonlinear critical speed, computed against printed (LPC: fold of cycles,\n"
           "  where stability changes; PD: period doubling; ./cycles PRESET gives the\n"
           "  stability of every computed cycle):\n");
    for (k = 0; k < sizeof paper / sizeof paper[0]; k++) {
        vn_note(&paper[k], &vn[k]);
    }
    return rc;
}
