/* A consumer of the INSTALLED libhunting using the options pattern
 * (hunting/options.h) and a progress callback that cancels
 * (tests/consumer_options.cmake).  The system is the Hopf normal form
 * x' = mu x - y - x r^2, y' = x + mu y - y r^2 (r^2 = x^2 + y^2): a Hopf
 * point at mu = 0 and the cycles r = sqrt(mu) for mu > 0.  Exits non-zero
 * when anything disagrees. */
#include <hunting/hunting.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

static long long nrhs;

static int normal_form(const double *x, const double *p, double *f, void *user)
{
    double r2 = x[0] * x[0] + x[1] * x[1];
    (void)user;
    nrhs++;
    f[0] = p[0] * x[0] - x[1] - x[0] * r2;
    f[1] = x[0] + p[0] * x[1] - x[1] * r2;
    return 0;
}

struct stop_at {
    size_t k, last;
};

static int progress(int analysis, double fraction, size_t points, void *user)
{
    struct stop_at *s = (struct stop_at *)user;
    (void)fraction;
    if (analysis != HUNTING_ANALYSIS_CYCLES) return -1;
    s->last = points;
    return points >= s->k ? 3 : 0;
}

#define CHECK(cond, what)                                 \
    do {                                                  \
        if (!(cond)) {                                    \
            printf("FAIL: %s (%s)\n", what, hunting_last_error()); \
            failures++;                                   \
        }                                                 \
    } while (0)

int main(void)
{
    static const char *const names[] = {"mu"};
    const double mu0 = -0.5;
    hunting_system *s = NULL;
    hunting_options *ho = NULL, *co = NULL;
    hunting_hopf_list *h = NULL;
    hunting_cycle_branch *b = NULL;
    struct stop_at stop = {4, 0};
    double v = 0.0, p = 1.0;
    long long rhs = 0, ntst = 0;
    int failures = 0, id = -1, rc;
    size_t k, n;

    printf("hunting options consumer (C)\n");
    CHECK(hunting_system_create(&s, 2, 1, names, &mu0, normal_form, NULL) == HUNTING_OK, "system");
    CHECK(hunting_options_create(&ho, HUNTING_ANALYSIS_HOPF) == HUNTING_OK, "hopf options");
    CHECK(hunting_options_create(&co, HUNTING_ANALYSIS_CYCLES) == HUNTING_OK, "cycle options");
    if (failures) return 1;

    /* the library's table, listed */
    n = hunting_options_count(co);
    printf("%s: %u options\n", hunting_analysis_name(HUNTING_ANALYSIS_CYCLES), (unsigned)n);
    for (k = 0; k < n; k++) {
        int type = -1;
        double lo = 0, hi = 0;
        CHECK(hunting_options_type(co, (int)k, &type) == HUNTING_OK, "type");
        CHECK(hunting_options_bounds(co, (int)k, &lo, &hi) == HUNTING_OK, "bounds");
        printf("  %-20s %-6s [%s] %g..%g\n", hunting_options_name(co, (int)k),
               hunting_option_type_name(type), hunting_options_unit(co, (int)k), lo, hi);
    }
    CHECK(n >= 10, "cycles options listed");
    CHECK(hunting_options_id(co, "ntst", &id) == HUNTING_OK && id == HUNTING_CYCLES_OPT_NTST, "id");
    CHECK(hunting_options_set_int_by_name(co, "ntst", 30) == HUNTING_OK, "ntst by name");
    CHECK(hunting_options_get_int(co, HUNTING_CYCLES_OPT_NTST, &ntst) == HUNTING_OK && ntst == 30,
          "ntst read back");
    CHECK(hunting_options_set_double(co, HUNTING_CYCLES_OPT_NTST, 30.0) == HUNTING_EINVAL,
          "type mismatch refused");
    CHECK(hunting_options_set_int(co, HUNTING_CYCLES_OPT_NTST, 1) == HUNTING_ERANGE, "bounds kept");
    CHECK(hunting_options_set_double(co, HUNTING_CYCLES_OPT_PMAX, 0.5) == HUNTING_OK, "pmax");
    CHECK(hunting_options_set_int_by_name(ho, "ngrid", 40) == HUNTING_OK, "ngrid by name");

    /* the Hopf point at mu = 0 */
    rc = hunting_hopf_find(s, 0, -0.5, 0.5, NULL, ho, &h);
    CHECK(rc == HUNTING_OK && hunting_hopf_count(h) == 1, "one Hopf point");
    if (failures) return 1;
    hunting_hopf_param(h, 0, &p);
    printf("Hopf point mu = %.3g\n", p);
    CHECK(fabs(p) < 1e-9, "Hopf point at mu = 0");

    /* cycles, cancelled by the progress callback after 4 points */
    CHECK(hunting_options_set_progress(co, progress, &stop) == HUNTING_OK, "progress");
    nrhs = 0;
    rc = hunting_cycles_from_hopf(s, 0, h, 0, co, &b);
    printf("cycles: %s, %u points, callback status %d\n", hunting_strerror(rc),
           (unsigned)hunting_cycle_count(b), hunting_last_callback_status());
    CHECK(rc == HUNTING_ECANCELLED, "HUNTING_ECANCELLED");
    CHECK(b != NULL && hunting_cycle_count(b) == 4 && stop.last == 4, "exactly 4 points kept");
    CHECK(hunting_last_callback_status() == 3, "the callback's value");
    CHECK(hunting_cycle_evaluations(b, &rhs, NULL, NULL) == HUNTING_OK && rhs > 0 && rhs == nrhs,
          "evaluations counted");
    for (k = 1; b != NULL && k < hunting_cycle_count(b); k++) {
        double xmin, xmax;
        hunting_cycle_point(b, k, &v, NULL, NULL);
        hunting_cycle_extent(b, k, 0, &xmin, &xmax);
        /* r = sqrt(mu) */
        CHECK(fabs(0.5 * (xmax - xmin) - sqrt(v)) < 1e-6 * (1.0 + sqrt(v)), "cycle amplitude");
    }

    hunting_cycle_branch_free(b);
    hunting_hopf_list_free(h);
    hunting_options_free(co);
    hunting_options_free(ho);
    hunting_system_free(s);
    if (failures != 0) return 1;
    printf("options consumer OK\n");
    return 0;
}
