/* A consumer of the INSTALLED libhunting that supplies its own conicity law
 * through a callback (tests/consumer/run.cmake, MODE=callback-cc): the
 * lma-100k Gaussian sum written out here (the paper's eq. 3) with analytic
 * derivatives must give the built-in preset's Hopf speed and l1 (1e-10), a
 * failing callback must come back as HUNTING_ECALLBACK with its own value,
 * and the user data's destructor must run exactly once. */
#include <hunting/hunting.h>

#include <math.h>
#include <stdio.h>

static const double ga[3] = {0.6132, 0.6142, 0.271};
static const double gc[3] = {11.77, -11.77, -33.61};
static const double gs[3] = {0.4409, 0.4399, 2646};

static int gauss_law(double y, double d[4], void *user)
{
    int i;
    ++*(int *)user; /* counts the calls */
    d[0] = d[1] = d[2] = d[3] = 0.0;
    for (i = 0; i < 3; i++) {
        double u = (1000.0 * y - gc[i]) / gs[i], k = 1000.0 / gs[i];
        double g = ga[i] * exp(-u * u);
        d[0] += g;
        d[1] += -2.0 * u * k * g;
        d[2] += (4.0 * u * u - 2.0) * k * k * g;
        d[3] += -(8.0 * u * u * u - 12.0 * u) * k * k * k * g;
    }
    return 0;
}

static int failing_law(double y, double d[4], void *user)
{
    (void)y;
    (void)d;
    (void)user;
    return 7;
}

static int destroyed = 0;
static void destroy_counter(void *user)
{
    (void)user;
    destroyed++;
}

/* V_H and l1 of the wheelset with conicity c: the Hopf point refined from
 * the critical eigenvalue pair at 45 m/s. */
static int hopf_of(const hunting_conicity *c, double *vh, double *l1)
{
    hunting_vehicle *v = NULL;
    hunting_flange *f = NULL;
    hunting_system *s = NULL;
    double x[4] = {0, 0, 0, 0}, re[4], im[4], omega;
    int rc;
    if ((rc = hunting_vehicle_create(&v)) != HUNTING_OK) return rc;
    if ((rc = hunting_flange_create_by_name(&f, "exponential")) == HUNTING_OK)
        rc = hunting_wheelset_create(&s, v, c, f, 45.0);
    hunting_vehicle_free(v);
    hunting_flange_free(f);
    if (rc != HUNTING_OK) return rc;
    rc = hunting_eigenvalues(s, x, re, im); /* sorted by decreasing real part */
    omega = fabs(im[0]);
    *vh = 45.0;
    if (rc == HUNTING_OK) rc = hunting_hopf_refine(s, HUNTING_WHEELSET_V, x, vh, &omega);
    if (rc == HUNTING_OK) rc = hunting_system_set_param(s, HUNTING_WHEELSET_V, *vh);
    if (rc == HUNTING_OK) rc = hunting_lyapunov_first(s, x, NULL, l1, NULL);
    hunting_system_free(s);
    return rc;
}

int main(void)
{
    hunting_conicity *builtin = NULL, *user = NULL, *bad = NULL;
    double vh0 = 0, l10 = 0, vh = 0, l1 = 0, d[4];
    int failures = 0, calls = 0, rc, kind = -1;

    printf("callback consumer: libhunting %s\n", hunting_version());
    if (hunting_conicity_create_preset(&builtin, "lma-100k") != HUNTING_OK ||
        hunting_conicity_create_callback(&user, gauss_law, 3, &calls, destroy_counter) !=
            HUNTING_OK ||
        hunting_conicity_create_callback(&bad, failing_law, 0, NULL, NULL) != HUNTING_OK) {
        printf("FAIL: creating the laws: %s\n", hunting_last_error());
        return 1;
    }
    if (hunting_conicity_kind(user, &kind) != HUNTING_OK || kind != HUNTING_CONICITY_CALLBACK ||
        hunting_conicity_kind_name(kind) == NULL) {
        printf("FAIL: kind of the callback law\n");
        failures++;
    }
    rc = hopf_of(builtin, &vh0, &l10);
    if (rc == HUNTING_OK) rc = hopf_of(user, &vh, &l1);
    if (rc != HUNTING_OK) {
        printf("FAIL: Hopf point: %s (%s)\n", hunting_strerror(rc), hunting_last_error());
        return 1;
    }
    printf("built-in: V_H = %.12g m/s, l1 = %.12g s\n", vh0, l10);
    printf("callback: V_H = %.12g m/s, l1 = %.12g s (%d calls)\n", vh, l1, calls);
    if (!(fabs(vh - vh0) <= 1e-10 * vh0) || !(fabs(l1 - l10) <= 1e-10 * fabs(l10)) || calls == 0) {
        printf("FAIL: the callback law does not reproduce the preset\n");
        failures++;
    }
    rc = hunting_conicity_eval(bad, 0.0, d);
    if (rc != HUNTING_ECALLBACK || hunting_last_callback_status() != 7) {
        printf("FAIL: failing callback: status %d, callback status %d\n", rc,
               hunting_last_callback_status());
        failures++;
    }
    hunting_conicity_free(builtin);
    hunting_conicity_free(bad);
    if (destroyed != 0) {
        printf("FAIL: user data destroyed while the law is alive\n");
        failures++;
    }
    hunting_conicity_free(user);
    if (destroyed != 1) {
        printf("FAIL: the destructor ran %d times, expected once\n", destroyed);
        failures++;
    }
    if (failures == 0) printf("callback consumer OK\n");
    return failures == 0 ? 0 : 1;
}
