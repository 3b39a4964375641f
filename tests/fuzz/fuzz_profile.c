/* libFuzzer harness: hunting_profile_load (wheel, rail and Delta r tables,
 * read by lib/core/textread.c) on arbitrary file contents, and what the
 * library does with a table it accepts.
 *
 * Checks: the status is one that include/hunting/profile.h documents; a
 * failed load leaves *out NULL and a message; a loaded profile has the kind
 * asked for, at least the documented number of points, finite points with y
 * strictly increasing, a copy that evaluates identically, and finite values
 * (or HUNTING_ERANGE) where it is evaluated.  A loaded rail is put under the
 * built-in S1002 for a few contact positions, a loaded Delta r table through
 * the equivalent conicity, both only for their statuses (never a crash, a
 * leak or an out-of-bounds access: ASan and UBSan watch). */
#include <math.h>

#include "fuzz_common.h"

static const int load_status[] = {HUNTING_OK,         HUNTING_EIO,    HUNTING_EPARSE,
                                  HUNTING_ENONFINITE, HUNTING_EEMPTY, HUNTING_EUNSORTED,
                                  HUNTING_ERANGE,     HUNTING_ENOMEM, 1};

static void check_profile(const hunting_profile *p, int kind)
{
    int got = -1;
    FUZZ_CHECK(hunting_profile_kind(p, &got) == HUNTING_OK && got == kind);
    size_t n = hunting_profile_size(p);
    FUZZ_CHECK(n >= (kind == HUNTING_PROFILE_DELTA_R ? 2u : 4u));
    FUZZ_CHECK(n <= HUNTING_PROFILE_MAX_POINTS);
    double *y = malloc(2 * n * sizeof(double));
    if (y == NULL) return;
    double *z = y + n;
    FUZZ_CHECK(hunting_profile_points(p, n, y, z) == HUNTING_OK);
    for (size_t i = 0; i < n; i++) {
        FUZZ_CHECK(isfinite(y[i]) && isfinite(z[i]));
        FUZZ_CHECK(i == 0 || y[i] > y[i - 1]);
    }
    hunting_profile *q = NULL;
    FUZZ_CHECK(hunting_profile_copy(&q, p) == HUNTING_OK);
    const double at[] = {y[0], y[n - 1], 0.5 * (y[0] + y[n - 1]), y[n / 2], 0.0, -1e3, 1e3};
    for (size_t k = 0; k < sizeof at / sizeof at[0]; k++) {
        double za, sa, zb, sb;
        int ra = hunting_profile_eval(p, at[k], &za, &sa);
        int rb = hunting_profile_eval(q, at[k], &zb, &sb);
        FUZZ_CHECK(ra == HUNTING_OK || ra == HUNTING_ERANGE || ra == HUNTING_ENONFINITE);
        FUZZ_CHECK(ra == rb); /* copy identity */
        if (ra == HUNTING_OK) {
            FUZZ_CHECK(isfinite(za) && isfinite(sa));
            FUZZ_CHECK(memcmp(&za, &zb, sizeof za) == 0 && memcmp(&sa, &sb, sizeof sa) == 0);
        }
    }
    hunting_profile_free(q);
    if (kind == HUNTING_PROFILE_DELTA_R && n < 100000) {
        double a = 1.0, tg;
        (void)hunting_equivalent_conicity(n, y, z, HUNTING_EQCON_KLINGEL, 1, &a, &tg);
    }
    free(y);
    if (kind == HUNTING_PROFILE_RAIL && n < 5000) {
        hunting_profile *w = NULL;
        hunting_contact *c = NULL;
        hunting_contact_table *t = NULL;
        if (hunting_profile_create_builtin(&w, "s1002") == HUNTING_OK &&
            hunting_contact_create(&c, w, NULL, p, NULL) == HUNTING_OK)
            (void)hunting_contact_compute(c, -2.0, 2.0, 1.0, &t);
        hunting_contact_table_free(t);
        hunting_contact_free(c);
        hunting_profile_free(w);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    int fd = fuzz_memfile(data, size, path, sizeof path);
    if (fd < 0) return 0;
    static const int kinds[3] = {HUNTING_PROFILE_WHEEL, HUNTING_PROFILE_RAIL,
                                 HUNTING_PROFILE_DELTA_R};
    for (int k = 0; k < 3; k++) {
        hunting_profile *p = (hunting_profile *)1; /* must become NULL on failure */
        hunting_clear_error();
        int rc = hunting_profile_load(&p, kinds[k], path);
        FUZZ_CHECK(fuzz_status_in(rc, load_status));
        if (rc != HUNTING_OK) {
            FUZZ_CHECK(p == NULL);
            FUZZ_CHECK(hunting_last_error()[0] != '\0');
            continue;
        }
        FUZZ_CHECK(p != NULL);
        check_profile(p, kinds[k]);
        hunting_profile_free(p);
    }
    close(fd);
    return 0;
}
