/* Tutorial 2 (the headline analysis): the paper's Table 2, recomputed.
 *
 * For the three wear states of the paper (wheel profiles after 50,000,
 * 100,000 and 200,000 km), find the linear critical speed V_H where straight
 * running loses stability (a Hopf bifurcation), its frequency, and the first
 * Lyapunov coefficient l1 that says whether the loss is gentle
 * (supercritical: a small stable hunting cycle grows) or a jump (subcritical).
 * Then set the results beside the paper's printed values.
 *
 * Run: ./build/examples/table2 (exit status 0, or 1 when a call fails). */
#include <hunting/hunting.h>

#include <stdio.h>

struct paper_row {
    const char *preset, *mileage;
    double v_h, l1;        /* the paper's Table 2 */
    const char *type, *v_n;
};

static const struct paper_row paper[] = {
    {"lma-50k", "50,000 km", 86.92, -1.75, "supercritical", "-"},
    {"lma-100k", "100,000 km", 45.37, 0.52, "subcritical", "44.75"},
    {"lma-200k", "200,000 km", 40.10, 0.70, "subcritical", "38.70"},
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
static int analyse(const struct paper_row *row)
{
    hunting_vehicle *veh = NULL;
    hunting_conicity *con = NULL;
    hunting_flange *fl = NULL;
    hunting_system *sys = NULL;
    hunting_hopf_list *hopf = NULL;
    double v_h = 0, omega = 0, l1 = 0, c1 = 0, a_y = 0, side = 0;
    size_t i, n, unstable = 1;
    int type = 0, rc = 1;
    const char *type_name;

    /* 1. The model: Table 1 vehicle, the preset's Gaussian conicity fit, the
     *    paper's exponential flange force, at a starting speed of 5 m/s. */
    TRY(hunting_vehicle_create(&veh), "vehicle");
    TRY(hunting_conicity_create_preset(&con, row->preset), "conicity preset");
    TRY(hunting_flange_create_by_name(&fl, "exponential"), "flange law");
    TRY(hunting_wheelset_create(&sys, veh, con, fl, 5.0), "wheelset");

    /* 2. Every Hopf point of the straight-running branch for 5 <= v <= 200
     *    m/s.  NULL: follow the equilibrium from the origin; 0: default grid.
     *    "None found" would be a success with an empty list. */
    TRY(hunting_hopf_find(sys, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, 0, &hopf), "Hopf search");

    /* 3. The points come in increasing speed.  Straight running loses its
     *    stability at the first one with no other unstable eigenvalue
     *    (unstable_count == 0: stable just below V_H). */
    n = hunting_hopf_count(hopf);
    for (i = 0; i < n; i++) {
        TRY(hunting_hopf_unstable_count(hopf, i, &unstable), "unstable count");
        if (unstable == 0) {
            break;
        }
    }
    if (i == n) {
        fprintf(stderr, "table2: %s: no stability-losing Hopf point in [5, 200] m/s\n",
                row->preset);
        goto done;
    }

    /* 4. What the library knows about that point: V_H, the frequency, the
     *    first Lyapunov coefficient in both conventions, and the type. */
    TRY(hunting_hopf_param(hopf, i, &v_h), "V_H");
    TRY(hunting_hopf_omega(hopf, i, &omega), "omega");
    TRY(hunting_hopf_lyapunov(hopf, i, &l1, &c1), "Lyapunov coefficient");
    TRY(hunting_hopf_type(hopf, i, &type), "type");
    /* Predicted lateral cycle amplitude a_y sqrt(|v - V_H|); a_y in m. */
    TRY(hunting_hopf_amplitude(hopf, i, HUNTING_WHEELSET_Y, &a_y, &side), "amplitude");
    type_name = hunting_hopf_type_name(type);

    printf("%-10s %7.2f %6.2f %+7.3f%% %7.3f %11.4g %10.4g %-13s %7.4g |%6.2f %-13s %5s\n",
           row->mileage, v_h, row->v_h, 100.0 * (v_h - row->v_h) / row->v_h, omega, l1, c1,
           type_name != NULL ? type_name : "?", 1000.0 * a_y, row->l1, row->type, row->v_n);
    rc = 0;

done:
    hunting_hopf_list_free(hopf);
    hunting_system_free(sys);
    hunting_flange_free(fl);
    hunting_conicity_free(con);
    hunting_vehicle_free(veh);
    return rc;
}

int main(void)
{
    size_t k;
    int rc = 0;

    printf("Table 2 of the paper, recomputed with libhunting %s\n\n", hunting_version());
    printf("%-10s %7s %6s %8s %7s %11s %10s %-13s %7s |%6s %-13s %5s\n", "", "V_H", "V_H", "",
           "omega", "l1", "c1_real", "", "a_y", "l1", "type", "V_N");
    printf("%-10s %7s %6s %8s %7s %11s %10s %-13s %7s |%6s %-13s %5s\n", "mileage", "[m/s]",
           "paper", "diff", "[rad/s]", "Kuznetsov", "MatCont", "type", "[1]", "paper", "paper",
           "paper");
    for (k = 0; k < sizeof paper / sizeof paper[0]; k++) {
        rc |= analyse(&paper[k]);
    }

    printf("\nLeft of '|': computed by libhunting; right: printed in the paper.\n"
           "V_H: lowest speed in [5, 200] m/s where straight running becomes unstable.\n"
           "l1 = Re(c)/(2 omega) (Kuznetsov's book, AUTO-07p) and c1_real = Re(c)/2 (MatCont,\n"
           "BifurcationKit) are two conventions of one coefficient; only the sign is\n"
           "convention-free: negative = supercritical, positive = subcritical.\n"
           "[1] a_y [mm per sqrt(m/s)]: predicted cycle amplitude of y is a_y sqrt(|v - V_H|).\n"
           "    A huge a_y (tiny l1) means the onset is gentle only in a vanishingly small\n"
           "    speed range: the amplitude rises steeply to flange contact (./lyapunov).\n"
           "\n"
           "Notes.\n"
           "* V_H reproduces the paper to a few hundredths of a percent.\n"
           "* The paper's l1 column does NOT reproduce from the model it prints, in value or\n"
           "  (100k, 200k) in sign, under any normalisation or unit convention tried (see\n"
           "  the README).  Near y = 0 the 100k and 200k conicity fits are almost flat, so the\n"
           "  local cubic terms are tiny.  The library's l1 is verified independently\n"
           "  (closed-form oracles, analytic vs. finite-difference derivatives).\n"
           "* The paper's V_N column (nonlinear critical speed: -, 44.75, 38.70 m/s) is the\n"
           "  fold of the limit-cycle branch; it needs limit-cycle continuation, which is not\n"
           "  yet in libhunting 0.1.\n");
    return rc;
}
