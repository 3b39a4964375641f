/* Tutorial 4: your own conicity curve from a table.
 *
 * In practice lam(y) comes from measured wheel and rail profiles: a contact
 * search gives the rolling-radius difference, and an equivalent-conicity
 * method (EN 15302, UIC 519, ...) turns it into lam per lateral amplitude.
 * Such a curve is a table.  libhunting reads a two-column file
 *
 *     y_mm,lambda          (an optional header line; '#' starts a comment)
 *     -15,0.58
 *     ...
 *
 * and interpolates it with a natural cubic spline (twice continuously
 * differentiable, as the Lyapunov coefficient needs third derivatives of the
 * model).  Note the UNITS: the table's abscissa is in millimetres, as
 * conicity tables usually are; every evaluation function takes y in metres.
 *
 * Here the table is a sampling of the paper's 100,000 km Gaussian fit, so both
 * models should agree, and so should their Hopf speeds.
 *
 * Usage: ./build/examples/conicity_table [TABLE.csv]
 *        (default: examples/data/lma-100k-table.csv in the source tree) */
#include <hunting/hunting.h>

#include <stdio.h>

#ifndef HUNTING_EXAMPLES_DATA_DIR
#define HUNTING_EXAMPLES_DATA_DIR "examples/data"
#endif

#define TRY(call)                                                                           \
    do {                                                                                    \
        int st_ = (call);                                                                   \
        if (st_ != HUNTING_OK) {                                                            \
            fprintf(stderr, "conicity_table: %s: %s (%s)\n", #call, hunting_strerror(st_),  \
                    hunting_last_error());                                                  \
            goto done;                                                                      \
        }                                                                                   \
    } while (0)

/* Linear critical speed V_H [m/s] of the wheelset with conicity con: the
 * first Hopf point in [5, 200] m/s.  Returns 0, or -1 (none) or a status. */
static int critical_speed(const hunting_conicity *con, double *v_h)
{
    hunting_vehicle *veh = NULL;
    hunting_flange *fl = NULL;
    hunting_system *sys = NULL;
    hunting_hopf_list *hopf = NULL;
    int st;

    if ((st = hunting_vehicle_create(&veh)) == 0 &&
        (st = hunting_flange_create_by_name(&fl, "exponential")) == 0 &&
        (st = hunting_wheelset_create(&sys, veh, con, fl, 5.0)) == 0 &&
        (st = hunting_hopf_find(sys, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, &hopf)) == 0) {
        st = hunting_hopf_count(hopf) > 0 ? hunting_hopf_param(hopf, 0, v_h) : -1;
    }
    hunting_hopf_list_free(hopf);
    hunting_system_free(sys);
    hunting_flange_free(fl);
    hunting_vehicle_free(veh);
    return st;
}

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : HUNTING_EXAMPLES_DATA_DIR "/lma-100k-table.csv";
    static const double y_mm[] = {0.0, 2.0, 5.0, 8.0, 10.0, 11.0, 11.77, -11.77, 13.0};
    hunting_conicity *table = NULL, *fit = NULL;
    double v_table = 0.0, v_fit = 0.0;
    size_t k;
    int rc = 1, st;

    /* Load the table.  HUNTING_EXTRAPOLATE_LINEAR continues beyond the last
     * points with the end slope (the alternative holds the end value). */
    TRY(hunting_conicity_load_table(&table, path, HUNTING_EXTRAPOLATE_LINEAR));
    TRY(hunting_conicity_create_preset(&fit, "lma-100k"));

    printf("Conicity from %s\nversus the lma-100k Gaussian fit\n\n", path);
    printf("   y [mm]   lam (table)   lam (fit)    difference\n");
    for (k = 0; k < sizeof y_mm / sizeof y_mm[0]; k++) {
        double dt[4], df[4];
        /* d[0] = lam, d[1..3] = derivatives in 1/m^k; y is given in METRES. */
        TRY(hunting_conicity_eval(table, y_mm[k] / 1000.0, dt));
        TRY(hunting_conicity_eval(fit, y_mm[k] / 1000.0, df));
        printf("  %7.2f  %12.6f  %12.6f  %+12.3e\n", y_mm[k], dt[0], df[0], dt[0] - df[0]);
    }

    /* The same wheelset with either conicity model: the linear critical
     * speed depends on lam near y = 0, so the two should agree closely. */
    if ((st = critical_speed(table, &v_table)) != 0 || (st = critical_speed(fit, &v_fit)) != 0) {
        fprintf(stderr, "conicity_table: V_H: %s\n",
                st == -1 ? "no Hopf point in [5, 200] m/s" : hunting_strerror(st));
        goto done;
    }
    printf("\nV_H with the table: %.4f m/s\nV_H with the fit:   %.4f m/s (difference %.3g %%)\n",
           v_table, v_fit, 100.0 * (v_table - v_fit) / v_fit);
    rc = 0;

done:
    hunting_conicity_free(table);
    hunting_conicity_free(fit);
    return rc;
}
