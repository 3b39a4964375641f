/* Tutorial 1: is straight running stable?  Eigenvalues at a few speeds.
 *
 * A railway wheelset running straight along the track (lateral displacement
 * y = 0, yaw angle psi = 0) is an equilibrium at every speed.  Whether a small
 * disturbance dies out or grows into "hunting" (a self-excited lateral-yaw
 * oscillation) is decided by the eigenvalues of the Jacobian there: all real
 * parts negative means stable.
 *
 * This program builds the built-in wheelset model from its three ingredients
 * and prints the four eigenvalues at a few forward speeds.
 *
 * Build: part of the project (examples/); run ./build/examples/eigenvalues */
#include <hunting/hunting.h>

#include <stdio.h>

/* The wheelset's state dimension (hunting_wheelset_state_count()), for the
 * arrays below; checked against the built system. */
#define NX 4

/* Every libhunting function returns a status: 0 (HUNTING_OK) or a negative
 * code.  hunting_last_error() tells which argument or value was the problem. */
static int check(int status, const char *what)
{
    if (status != HUNTING_OK) {
        fprintf(stderr, "%s failed: %s (%s)\n", what, hunting_strerror(status),
                hunting_last_error());
    }
    return status;
}

int main(void)
{
    static const double speeds[] = {20.0, 40.0, 45.0, 46.0, 60.0, 90.0}; /* m/s */
    hunting_vehicle *vehicle = NULL;
    hunting_conicity *conicity = NULL;
    hunting_flange *flange = NULL;
    hunting_system *sys = NULL;
    int rc = 1;
    size_t k, i;

    /* 1. The ingredients.  The vehicle starts with the paper's Table 1
     *    parameters (mass 1780 kg, axle load 70 kN, ...).  The conicity is the
     *    paper's Gaussian fit after 100,000 km of wear, shipped as a preset.
     *    The flange force is the paper's exponential law. */
    if (check(hunting_vehicle_create(&vehicle), "hunting_vehicle_create") ||
        check(hunting_conicity_create_preset(&conicity, "lma-100k"), "conicity preset") ||
        check(hunting_flange_create_by_name(&flange, "exponential"), "flange law")) {
        goto done;
    }

    /* 2. The wheelset system x' = f(x, p) with state x = (y, y', psi, psi').
     *    It copies the three models, so we could free them right away. */
    if (check(hunting_wheelset_create(&sys, vehicle, conicity, flange, speeds[0]),
              "hunting_wheelset_create")) {
        goto done;
    }
    if (hunting_system_dim(sys) != NX) {
        fprintf(stderr, "unexpected state dimension %zu\n", hunting_system_dim(sys));
        goto done;
    }

    printf("Eigenvalues of straight running, 100,000 km wheel profile\n\n");
    printf("  v [m/s]   eigenvalues re +- i im [1/s]                                  verdict\n");
    for (k = 0; k < sizeof speeds / sizeof speeds[0]; k++) {
        /* The straight-running state: all four components zero. */
        const double x[NX] = {0.0, 0.0, 0.0, 0.0};
        double re[NX], im[NX];
        int unstable = 0;

        /* 3. The speed is parameter HUNTING_WHEELSET_V of the system. */
        if (check(hunting_system_set_param(sys, HUNTING_WHEELSET_V, speeds[k]), "set speed") ||
            check(hunting_eigenvalues(sys, x, re, im), "hunting_eigenvalues")) {
            goto done;
        }

        /* 4. Eigenvalues come sorted by decreasing real part; a complex pair
         *    is listed with its positive imaginary part first. */
        printf("  %6.1f  ", speeds[k]);
        for (i = 0; i < NX; i++) {
            printf(" %9.3f%+9.3fi", re[i], im[i]);
            if (re[i] > 0.0) {
                unstable = 1;
            }
        }
        printf("   %s\n", unstable ? "UNSTABLE (hunting)" : "stable");
    }

    /* The lightly damped complex pair (frequency near 40 rad/s, about 6.3 Hz)
     * crosses into the right half-plane between 45 and 46 m/s: that is the
     * linear critical speed V_H, found precisely by tutorial table2. */
    printf("\nThe weakly damped pair near 40 rad/s is the hunting mode; its real part\n"
           "changes sign between 45 and 46 m/s (see ./table2 for the exact V_H).\n");
    rc = 0;

done:
    /* Every _free accepts NULL. */
    hunting_system_free(sys);
    hunting_flange_free(flange);
    hunting_conicity_free(conicity);
    hunting_vehicle_free(vehicle);
    return rc;
}
