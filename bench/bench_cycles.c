/* Benchmark of the limit-cycle continuation (collocation on the
 * continuation core).
 *  1. The cycle branch of each preset from its Hopf point to 15 mm or pmax
 *     (default 200 m/s), all special points located, at the default mesh
 *     (NTST 60, NCOL 5) and refined (NTST 120): points, special points, V_N,
 *     CPU time per branch and per point, model evaluations.
 *  2. One cycle point against the dimension n of a generic system (a
 *     Stuart-Landau oscillator driving a chain of n - 2 damped modes): CPU
 *     time per continuation point, n = 4, 12, 40.
 * Usage: bench_cycles [pmax]. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "hunting/hunting.h"

static double cpu(void) { return (double)clock() / CLOCKS_PER_SEC; }

static void check(int rc, const char *what)
{
    if (rc) {
        fprintf(stderr, "bench_cycles: %s: %s (%s)\n", what, hunting_strerror(rc), hunting_last_error());
        exit(1);
    }
}

/* x0, x1: Stuart-Landau (mu = p0, omega 1, a = -1); x_k, k >= 2: damped
 * modes driven by the previous one, x_k' = -(1 + k/10) x_k + x_{k-1}^2 / 2. */
static int chain_rhs(const double *x, const double *p, double *f, void *user)
{
    size_t n = *(const size_t *)user;
    double r2 = x[0] * x[0] + x[1] * x[1];
    f[0] = p[0] * x[0] - x[1] - r2 * x[0];
    f[1] = x[0] + p[0] * x[1] - r2 * x[1];
    for (size_t k = 2; k < n; k++) f[k] = -(1.0 + 0.1 * (double)k) * x[k] + 0.5 * x[k - 1] * x[k - 1];
    return 0;
}

static int chain_jac(const double *x, const double *p, double *J, void *user)
{
    size_t n = *(const size_t *)user;
    for (size_t i = 0; i < n * n; i++) J[i] = 0;
    double r2 = x[0] * x[0] + x[1] * x[1];
    J[0] = p[0] - r2 - 2 * x[0] * x[0];
    J[1] = 1 - 2 * x[0] * x[1];
    J[n] = -1 - 2 * x[0] * x[1];
    J[1 + n] = p[0] - r2 - 2 * x[1] * x[1];
    for (size_t k = 2; k < n; k++) {
        J[k + n * k] = -(1.0 + 0.1 * (double)k);
        J[k + n * (k - 1)] = x[k - 1];
    }
    return 0;
}

int main(int argc, char **argv)
{
    double pmax = argc > 1 ? atof(argv[1]) : 200.0;
    const char *presets[] = {"lma-50k", "lma-100k", "lma-200k"};
    printf("libhunting %s: cycle branches from the Hopf point to 15 mm or %.0f m/s (CPU time)\n",
           hunting_version(), pmax);
    printf("%-9s %-16s %6s %4s %14s %9s %8s %9s %9s %4s\n", "preset", "mesh", "points", "spec", "V_N [m/s]",
           "ms/branch", "ms/point", "rhs", "jac", "PD2");
    double total[2] = {0, 0};
    for (int k = 0; k < 3; k++) {
        hunting_vehicle *veh;
        hunting_conicity *con;
        hunting_flange *fl;
        hunting_system *sys;
        hunting_hopf_list *h;
        check(hunting_vehicle_create(&veh), "vehicle");
        check(hunting_conicity_create_preset(&con, presets[k]), "preset");
        check(hunting_flange_create_by_name(&fl, "exponential"), "flange");
        check(hunting_wheelset_create(&sys, veh, con, fl, 40.0), "wheelset");
        check(hunting_hopf_find(sys, HUNTING_WHEELSET_V, 5.0, 200.0, NULL, NULL, &h), "hopf");
        const double ntst[2] = {60, 120};
        for (int r = 0; r < 2; r++) {
            hunting_options *o;
            hunting_cycle_branch *b;
            check(hunting_options_create(&o, HUNTING_ANALYSIS_CYCLES), "options");
            check(hunting_options_wheelset(o), "opt");
            check(hunting_options_set_double(o, HUNTING_CYCLES_OPT_PMAX, pmax), "opt");
            check(hunting_options_set_int(o, HUNTING_CYCLES_OPT_NTST, (long long)(ntst[r])), "opt");
            double t0 = cpu();
            check(hunting_cycles_from_hopf(sys, HUNTING_WHEELSET_V, h, 0, o, &b), "cycles");
            double t = cpu() - t0;
            total[r] += t;
            int found, why;
            double vn;
            long long nrhs, njac;
            check(hunting_cycle_nonlinear_critical(b, &found, &vn, NULL, &why, NULL), "V_N");
            check(hunting_cycle_evaluations(b, &nrhs, &njac, NULL), "evaluations");
            char settings[40], vns[32];
            snprintf(settings, sizeof settings, "NTST %d, NCOL 5", (int)ntst[r]);
            if (found) snprintf(vns, sizeof vns, "%.10f%s", vn, why == HUNTING_VN_FOLD ? "" : "*");
            else snprintf(vns, sizeof vns, "none");
            /* the points and special points of the period-2 branches included */
            size_t np = hunting_cycle_count(b), nsp = hunting_cycle_special_count(b);
            for (size_t q = 0; q < hunting_cycle_branch_count(b); q++) {
                const hunting_cycle_branch *sub;
                check(hunting_cycle_secondary(b, q, &sub), "secondary");
                np += hunting_cycle_count(sub);
                nsp += hunting_cycle_special_count(sub);
            }
            printf("%-9s %-16s %6zu %4zu %14s %9.1f %8.3f %9lld %9lld %4zu\n", presets[k], settings, np,
                   nsp, vns, 1e3 * t, 1e3 * t / (double)np, nrhs, njac, hunting_cycle_branch_count(b));
            hunting_cycle_branch_free(b);
            hunting_options_free(o);
        }
        hunting_hopf_list_free(h);
        hunting_system_free(sys);
        hunting_flange_free(fl);
        hunting_conicity_free(con);
        hunting_vehicle_free(veh);
    }
    printf("(* = not a fold: a period doubling or the end of the computed branch)\n");
    printf("three presets: %.1f ms (NTST 60), %.1f ms (NTST 120)\n\n", 1e3 * total[0], 1e3 * total[1]);

    printf("one cycle point against n (Stuart-Landau + chain, NTST 60, NCOL 5, 40 points)\n");
    printf("%4s %10s %12s\n", "n", "ms/point", "ratio to n=4");
    static size_t dims[3] = {4, 12, 40};
    double base = 0;
    for (int k = 0; k < 3; k++) {
        size_t n = dims[k];
        const char *names[] = {"mu"};
        double mu0 = -0.1, *x0 = calloc(n, sizeof *x0);
        hunting_system *s;
        hunting_hopf_list *h;
        hunting_options *o;
        hunting_cycle_branch *b;
        check(hunting_system_create(&s, n, 1, names, &mu0, chain_rhs, &dims[k]), "system");
        check(hunting_system_set_jacobian(s, chain_jac), "jacobian");
        check(hunting_hopf_find(s, 0, -0.5, 0.5, x0, NULL, &h), "hopf");
        check(hunting_options_create(&o, HUNTING_ANALYSIS_CYCLES), "options");
        check(hunting_options_set_int(o, HUNTING_CYCLES_OPT_MAX_POINTS, (long long)(40)), "opt");
        check(hunting_options_set_double(o, HUNTING_CYCLES_OPT_DS_MAX, 0.05), "opt");
        double t0 = cpu();
        check(hunting_cycles_from_hopf(s, 0, h, 0, o, &b), "cycles");
        double t = (cpu() - t0) / (double)hunting_cycle_count(b);
        if (k == 0) base = t;
        printf("%4zu %10.3f %12.1f\n", n, 1e3 * t, t / base);
        hunting_cycle_branch_free(b);
        hunting_options_free(o);
        hunting_hopf_list_free(h);
        hunting_system_free(s);
        free(x0);
    }
    return 0;
}
