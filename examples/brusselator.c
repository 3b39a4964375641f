/* Tutorial 5: your own model through the generic interface.
 *
 * Every analysis of libhunting works on a hunting_system, x' = f(x, p), so a
 * bogie or full-vehicle model of your own gets the same tools as the built-in
 * wheelset.  Here the textbook Brusselator,
 *
 *     x' = A - (B + 1) x + x^2 y
 *     y' = B x - x^2 y,
 *
 * whose equilibrium (A, B/A) loses stability at a Hopf point with known
 * closed forms: B_H = 1 + A^2, omega = A, and (Kuznetsov convention)
 * l1 = -(A^2 + 2) / (2 A (2 A^2 + 1)), which is -1/6 for A = 2.
 *
 * Usage: ./build/examples/brusselator (exit status 1 when a check fails) */
#include <hunting/hunting.h>

#include <math.h>
#include <stdio.h>

/* Right-hand side.  The callback contract: return 0 on success (> 0 for a
 * recoverable failure, < 0 for a fatal one); p holds the parameters in the
 * order they were named at creation; user data come last. */
static int brusselator_rhs(const double *x, const double *p, double *f, void *user)
{
    const double a = p[0], b = p[1];
    (void)user;
    f[0] = a - (b + 1.0) * x[0] + x[0] * x[0] * x[1];
    f[1] = b * x[0] - x[0] * x[0] * x[1];
    return 0;
}

/* Optional analytic Jacobian, COLUMN-MAJOR: jac[i + n j] = d f_i / d x_j. */
static int brusselator_jac(const double *x, const double *p, double *jac, void *user)
{
    const double b = p[1];
    (void)user;
    jac[0] = -(b + 1.0) + 2.0 * x[0] * x[1]; /* df0/dx */
    jac[1] = b - 2.0 * x[0] * x[1];          /* df1/dx */
    jac[2] = x[0] * x[0];                    /* df0/dy */
    jac[3] = -x[0] * x[0];                   /* df1/dy */
    return 0;
}

int main(void)
{
    static const char *const names[] = {"A", "B"};
    const double a = 2.0, bmin = 1.0, bmax = 10.0;
    const double values[] = {a, bmin};
    /* The equilibrium depends on B: give the analysis a guess at B = bmin. */
    const double x0[2] = {a, bmin / a};
    hunting_system *sys = NULL;
    hunting_hopf_list *hopf = NULL;
    size_t ib = 0;
    double b_h, omega, l1, c1_real;
    int st, rc = 1, type;
    const double b_exact = 1.0 + a * a, l1_exact = -(a * a + 2.0) / (2.0 * a * (2.0 * a * a + 1.0));

    /* 2 states, 2 named parameters.  The second and third derivatives that
     * l1 needs are not supplied, so the library uses finite differences of
     * the analytic Jacobian (see system.h for the step rules). */
    if ((st = hunting_system_create(&sys, 2, 2, names, values, brusselator_rhs, NULL)) != 0 ||
        (st = hunting_system_set_jacobian(sys, brusselator_jac)) != 0 ||
        (st = hunting_system_param_index(sys, "B", &ib)) != 0) {
        goto fail;
    }

    /* Follow the equilibrium from x0 over B in [1, 10] and find Hopf points. */
    if ((st = hunting_hopf_find(sys, ib, bmin, bmax, x0, NULL, &hopf)) != 0) {
        goto fail;
    }
    if (hunting_hopf_count(hopf) != 1) {
        fprintf(stderr, "brusselator: expected one Hopf point, found %zu\n",
                hunting_hopf_count(hopf));
        goto done;
    }
    if ((st = hunting_hopf_param(hopf, 0, &b_h)) != 0 ||
        (st = hunting_hopf_omega(hopf, 0, &omega)) != 0 ||
        (st = hunting_hopf_lyapunov(hopf, 0, &l1, &c1_real)) != 0 ||
        (st = hunting_hopf_type(hopf, 0, &type)) != 0) {
        goto fail;
    }

    printf("Brusselator, A = %g: Hopf point in B\n\n", a);
    printf("              libhunting             closed form\n");
    printf("  B_H      %20.15f  %20.15f\n", b_h, b_exact);
    printf("  omega    %20.15f  %20.15f\n", omega, a);
    printf("  l1       %20.15f  %20.15f  (Kuznetsov: Re c/(2 omega))\n", l1, l1_exact);
    printf("  c1_real  %20.15f  %20.15f  (MatCont: Re c/2)\n", c1_real, a * l1_exact);
    printf("  type     %s\n", hunting_hopf_type_name(type) ? hunting_hopf_type_name(type) : "?");

    /* Finite-difference third derivatives are good to about 1e-6 relative. */
    if (fabs(b_h - b_exact) > 1e-9 * b_exact || fabs(omega - a) > 1e-9 * a ||
        fabs(l1 - l1_exact) > 1e-5 * fabs(l1_exact) || type != HUNTING_HOPF_SUPERCRITICAL) {
        fprintf(stderr, "brusselator: libhunting disagrees with the closed forms\n");
        goto done;
    }
    printf("\nagreement with the closed forms: OK\n");
    rc = 0;
    goto done;

fail:
    fprintf(stderr, "brusselator: %s (%s)\n", hunting_strerror(st), hunting_last_error());
done:
    hunting_hopf_list_free(hopf);
    hunting_system_free(sys);
    return rc;
}
