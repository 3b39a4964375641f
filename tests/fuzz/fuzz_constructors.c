/* libFuzzer harness: the public constructors fed random parameter sets.
 * Checks: every status is one the header documents; a refused value leaves
 * the object unchanged; an accepted one reads back exactly; evaluations are
 * finite or a documented failure; a copy evaluates bit for bit like its
 * source (copy identity). */
#include <math.h>

#include "fuzz_common.h"

static const int param_status[] = {HUNTING_OK, HUNTING_ENONFINITE, HUNTING_ERANGE, 1};
static const int conicity_status[] = {HUNTING_OK,     HUNTING_ENONFINITE, HUNTING_ERANGE,
                                      HUNTING_EEMPTY, HUNTING_EUNSORTED,  HUNTING_EINVAL, 1};

/* One evaluation of a law (conicity or flange) and of its copy at y. */
static void check_law_eval(double y, int ra, int rb, const double e[4], const double f[4])
{
    FUZZ_CHECK(ra == rb);
    FUZZ_CHECK(isfinite(y) ? (ra == HUNTING_OK || ra == HUNTING_ERANGE) : ra == HUNTING_ENONFINITE);
    if (ra == HUNTING_OK) {
        for (int i = 0; i < 4; i++) FUZZ_CHECK(isfinite(e[i]));
        FUZZ_CHECK(memcmp(e, f, 4 * sizeof *e) == 0);
    }
}

static hunting_vehicle *fuzz_vehicle(struct fuzz_in *in)
{
    hunting_vehicle *v = NULL;
    FUZZ_CHECK(hunting_vehicle_create(&v) == HUNTING_OK);
    int count = fuzz_byte(in) % 12;
    for (int k = 0; k < count; k++) {
        int param = fuzz_byte(in) % ((int)hunting_vehicle_param_count() + 1); /* one bad identifier */
        double value = fuzz_double(in), before = 0, after = 0;
        if (param == (int)hunting_vehicle_param_count()) {
            FUZZ_CHECK(hunting_vehicle_set(v, param, value) == HUNTING_EINVAL);
            continue;
        }
        FUZZ_CHECK(hunting_vehicle_get(v, param, &before) == HUNTING_OK);
        int rc = hunting_vehicle_set(v, param, value);
        FUZZ_CHECK(fuzz_status_in(rc, param_status));
        FUZZ_CHECK(hunting_vehicle_get(v, param, &after) == HUNTING_OK);
        double lo, hi;
        int excl;
        FUZZ_CHECK(hunting_vehicle_param_bounds(param, &lo, &excl, &hi) == HUNTING_OK);
        int inside = isfinite(value) && (excl ? value > lo : value >= lo) && value <= hi;
        FUZZ_CHECK((rc == HUNTING_OK) == inside);
        FUZZ_CHECK(rc == HUNTING_OK ? after == value : memcmp(&after, &before, sizeof after) == 0);
    }
    hunting_vehicle *c = NULL;
    FUZZ_CHECK(hunting_vehicle_copy(&c, v) == HUNTING_OK);
    for (int p = 0; p < (int)hunting_vehicle_param_count(); p++) {
        double a, b;
        FUZZ_CHECK(hunting_vehicle_get(v, p, &a) == HUNTING_OK);
        FUZZ_CHECK(hunting_vehicle_get(c, p, &b) == HUNTING_OK);
        FUZZ_CHECK(memcmp(&a, &b, sizeof a) == 0);
    }
    hunting_vehicle_free(c);
    return v;
}

static hunting_conicity *fuzz_conicity(struct fuzz_in *in)
{
    hunting_conicity *c = (hunting_conicity *)1;
    double a[8], x[8], s[8];
    int kind = fuzz_byte(in) % 4, rc;
    size_t n = fuzz_byte(in) % 9;
    for (size_t k = 0; k < n; k++) a[k] = fuzz_double(in), x[k] = fuzz_double(in), s[k] = fuzz_double(in);
    switch (kind) {
    case 0: rc = hunting_conicity_create_constant(&c, n ? a[0] : fuzz_double(in)); break;
    case 1: rc = hunting_conicity_create_gaussian(&c, n, a, x, s); break;
    case 2: {
        /* sorted abscissae more often than not */
        if (fuzz_byte(in) & 1)
            for (size_t k = 1; k < n; k++) x[k] = x[k - 1] + fabs(x[k]) + 1e-3;
        rc = hunting_conicity_create_spline(&c, n, x, a, fuzz_byte(in) % 3);
        break;
    }
    default: {
        size_t i = fuzz_byte(in) % 4; /* three presets and a bad name */
        const char *name = hunting_conicity_preset_name(i);
        rc = hunting_conicity_create_preset(&c, name ? name : "lma-0k");
        FUZZ_CHECK(name != NULL ? rc == HUNTING_OK : rc == HUNTING_EUNKNOWN);
        break;
    }
    }
    if (kind != 3) FUZZ_CHECK(fuzz_status_in(rc, conicity_status));
    if (rc != HUNTING_OK) {
        FUZZ_CHECK(c == NULL);
        return NULL;
    }
    hunting_conicity *d = NULL;
    FUZZ_CHECK(hunting_conicity_copy(&d, c) == HUNTING_OK);
    for (int k = 0; k < 4; k++) {
        double y = k == 0 ? 0.0 : fuzz_double(in), e[4], f[4];
        int ra = hunting_conicity_eval(c, y, e), rb = hunting_conicity_eval(d, y, f);
        check_law_eval(y, ra, rb, e, f);
    }
    hunting_conicity_free(d);
    return c;
}

static hunting_flange *fuzz_flange(struct fuzz_in *in)
{
    hunting_flange *f = NULL;
    int kind = fuzz_byte(in) % 4, rc;
    double p1 = fuzz_double(in), p2 = fuzz_double(in), p3 = fuzz_double(in);
    switch (kind) {
    case 0: rc = hunting_flange_create_exponential(&f, p1, p2); break;
    case 1: rc = hunting_flange_create_deadband(&f, p1, p2); break;
    case 2: rc = hunting_flange_create_smooth_deadband(&f, p1, p2, p3); break;
    default: rc = hunting_flange_create_none(&f); break;
    }
    FUZZ_CHECK(fuzz_status_in(rc, param_status));
    if (rc != HUNTING_OK) {
        FUZZ_CHECK(f == NULL);
        return NULL;
    }
    hunting_flange *g = NULL;
    FUZZ_CHECK(hunting_flange_copy(&g, f) == HUNTING_OK);
    int kf = -1, kg = -2;
    FUZZ_CHECK(hunting_flange_kind(f, &kf) == HUNTING_OK && hunting_flange_kind(g, &kg) == HUNTING_OK);
    FUZZ_CHECK(kf == kg);
    for (int k = 0; k < 4; k++) {
        double y = k == 0 ? 0.0 : fuzz_double(in), e[4], h[4];
        int ra = hunting_flange_eval(f, y, e), rb = hunting_flange_eval(g, y, h);
        check_law_eval(y, ra, rb, e, h);
    }
    hunting_flange_free(g);
    return f;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct fuzz_in in = {data, size};
    hunting_vehicle *v = fuzz_vehicle(&in);
    hunting_conicity *c = fuzz_conicity(&in);
    hunting_flange *f = fuzz_flange(&in);
    if (c != NULL && f != NULL) {
        hunting_system *s = NULL, *t = NULL;
        double speed = fuzz_double(&in);
        int rc = hunting_wheelset_create(&s, v, c, f, speed);
        FUZZ_CHECK(fuzz_status_in(rc, param_status));
        FUZZ_CHECK((rc == HUNTING_OK) == (isfinite(speed) && speed > 0));
        if (rc == HUNTING_OK) {
            FUZZ_CHECK(hunting_system_copy(&t, s) == HUNTING_OK);
            double x[4], fa[4], fb[4], ja[16], jb[16];
            for (int k = 0; k < 4; k++) x[k] = fuzz_double(&in);
            int ra = hunting_system_rhs(s, x, fa), rb = hunting_system_rhs(t, x, fb);
            /* non-finite x or an overflowing law: a failure, never a NaN */
            static const int eval_status[] = {HUNTING_OK, HUNTING_ENONFINITE, HUNTING_ECONVERGE, 1};
            FUZZ_CHECK(ra == rb && fuzz_status_in(ra, eval_status));
            if (ra == HUNTING_OK) {
                for (int k = 0; k < 4; k++) FUZZ_CHECK(isfinite(fa[k]));
                FUZZ_CHECK(memcmp(fa, fb, sizeof fa) == 0);
            }
            ra = hunting_system_jacobian(s, x, ja);
            rb = hunting_system_jacobian(t, x, jb);
            FUZZ_CHECK(ra == rb && fuzz_status_in(ra, eval_status));
            if (ra == HUNTING_OK) FUZZ_CHECK(memcmp(ja, jb, sizeof ja) == 0);
            hunting_system_free(t);
        } else {
            FUZZ_CHECK(s == NULL);
        }
        hunting_system_free(s);
    }
    hunting_flange_free(f);
    hunting_conicity_free(c);
    hunting_vehicle_free(v);
    return 0;
}
