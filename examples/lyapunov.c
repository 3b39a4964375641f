/* Tutorial 3: the first Lyapunov coefficient, two conventions, and how big
 * the hunting cycle is.
 *
 * At the Hopf speed V_H a pair of eigenvalues +-i omega crosses the imaginary
 * axis.  Whether the motion then grows gently or jumps is decided by the
 * cubic terms of the model through one number, the first Lyapunov
 * coefficient.  On the centre manifold, x ~ x_eq + z q + conj(z q), and
 *
 *     z' = (mu + i omega) z + c1 z |z|^2,      mu = mu'(v - V_H) + ...
 *
 * Two names are in use for Re c1, and they differ by the factor omega:
 *   l1      = Re(c) / (2 omega)   Kuznetsov's textbook, AUTO-07p
 *   c1_real = Re(c) / 2           MatCont, BifurcationKit, PyCont
 * Only the SIGN is convention-free: negative = supercritical (a small stable
 * cycle is born), positive = subcritical (an unstable cycle: a jump).
 * Comparing l1 values between programs without checking the convention is a
 * classic trap; libhunting reports both, named.
 *
 * Usage: ./build/examples/lyapunov [PRESET]   (default lma-100k) */
#include <hunting/hunting.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define TRY(call)                                                                           \
    do {                                                                                    \
        int st_ = (call);                                                                   \
        if (st_ != HUNTING_OK) {                                                            \
            fprintf(stderr, "lyapunov: %s: %s (%s)\n", #call, hunting_strerror(st_),        \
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
    double v_h, omega, l1, c1_real, dmu, a_y, side;
    int type, rc = 1;
    const char *type_name;

    if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
        int help = argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0);
        fprintf(help ? stdout : stderr,
                "Usage: %s [PRESET]   (lma-50k, lma-100k or lma-200k; default lma-100k)\n",
                argv[0]);
        return help ? 0 : 2;
    }

    /* The model and its Hopf points, as in tutorial table2. */
    TRY(hunting_vehicle_create(&veh));
    TRY(hunting_conicity_create_preset(&con, preset));
    TRY(hunting_flange_create_by_name(&fl, "exponential"));
    TRY(hunting_wheelset_create(&sys, veh, con, fl, 5.0));
    TRY(hunting_hopf_find(sys, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, &hopf));
    if (hunting_hopf_count(hopf) == 0) {
        printf("%s: no Hopf point in [5, 200] m/s\n", preset);
        rc = 0;
        goto done;
    }

    /* Point 0 is the lowest speed: the linear critical speed. */
    TRY(hunting_hopf_param(hopf, 0, &v_h));
    TRY(hunting_hopf_omega(hopf, 0, &omega));
    TRY(hunting_hopf_lyapunov(hopf, 0, &l1, &c1_real));
    TRY(hunting_hopf_type(hopf, 0, &type));
    TRY(hunting_hopf_transversality(hopf, 0, &dmu));
    type_name = hunting_hopf_type_name(type);

    printf("Preset %s: Hopf point at V_H = %.4f m/s, omega = %.4f rad/s (%.3f Hz)\n\n", preset,
           v_h, omega, omega / (2.0 * 3.14159265358979323846));
    printf("  l1      = Re(c)/(2 omega) = %-12.6g (Kuznetsov, AUTO-07p)\n", l1);
    printf("  c1_real = Re(c)/2         = %-12.6g (MatCont, BifurcationKit)\n", c1_real);
    printf("  check:    c1_real / l1    = %-12.6g (must equal omega)\n", c1_real / l1);
    printf("  type: %s\n\n", type_name != NULL ? type_name : "?");

    /* Amplitude prediction.  mu' = d Re(lambda)/dv is the speed at which the
     * critical pair crosses the axis.  The normal form has a cycle where
     * mu'(v - V_H) / c1_real < 0, of size |z|^2 = -mu'(v - V_H)/c1_real, so
     * the lateral displacement y oscillates with amplitude about
     * a_y sqrt(|v - V_H|).  The library gives a_y and the side of V_H. */
    TRY(hunting_hopf_amplitude(hopf, 0, HUNTING_WHEELSET_Y, &a_y, &side));
    printf("  mu' = d Re(lambda)/dv = %.6g 1/m (the pair crosses into Re > 0 %s)\n", dmu,
           dmu > 0 ? "as v increases" : "as v decreases");
    if (side == 0) {
        printf("  degenerate point: no amplitude prediction (higher-order terms decide)\n");
    } else {
        double v1 = v_h + side * 1.0; /* 1 m/s from V_H, on the cycle's side */
        printf("  cycle exists %s V_H; a_y = %.6g mm per sqrt(m/s)\n", side > 0 ? "above" : "below",
               1000.0 * a_y);
        printf("  at v = %.4f m/s (1 m/s %s V_H) the %s cycle has y amplitude ~ %.4g mm\n", v1,
               side > 0 ? "above" : "below", type > 0 ? "unstable" : "stable",
               1000.0 * a_y * sqrt(fabs(v1 - v_h)));
        if (type > 0) {
            printf("  (subcritical: below V_H a disturbance larger than this cycle is not\n"
                   "   damped out; the motion jumps to large-amplitude hunting)\n");
        }
        if (1000.0 * a_y > 9.1) {
            printf("  (more than the ~9 mm flange clearance only 1 m/s from V_H: l1 is so small\n"
                   "   that the onset is gentle only very close to V_H; in practice a jump)\n");
        }
    }
    printf("\nThe prediction is local: trust it only while the amplitude is small compared\n"
           "with the flange clearance (about 9 mm).  Beyond that, the limit-cycle branch\n"
           "must be continued: tutorial 6 (./cycles) does it with hunting_cycles_from_hopf,\n"
           "tutorial 7 (./hysteresis) checks it by simulation, and `hunting cycles`\n"
           "prints it from the command line.\n");
    rc = 0;

done:
    hunting_hopf_list_free(hopf);
    hunting_system_free(sys);
    hunting_flange_free(fl);
    hunting_conicity_free(con);
    hunting_vehicle_free(veh);
    return rc;
}
