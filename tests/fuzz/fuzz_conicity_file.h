/* The body of the two conicity-file harnesses: load the input as a file,
 * check the documented statuses, and on success the model's evaluation and
 * its copy. */
#include <math.h>

#include "fuzz_common.h"

static const int load_status[] = {HUNTING_OK,        HUNTING_EIO,    HUNTING_EPARSE,
                                  HUNTING_ENONFINITE, HUNTING_EEMPTY, HUNTING_EUNSORTED,
                                  HUNTING_ERANGE,    HUNTING_ENOMEM, 1};

static void check_model(const hunting_conicity *c, int kind)
{
    int got = -1;
    FUZZ_CHECK(hunting_conicity_kind(c, &got) == HUNTING_OK && got == kind);
    hunting_conicity *d = NULL;
    FUZZ_CHECK(hunting_conicity_copy(&d, c) == HUNTING_OK);
    static const double ys[] = {0.0, 1e-3, -2.5e-3, 0.0101, -0.04, 1.0, -1e3};
    for (size_t k = 0; k < sizeof ys / sizeof ys[0]; k++) {
        double a[4], b[4];
        int ra = hunting_conicity_eval(c, ys[k], a), rb = hunting_conicity_eval(d, ys[k], b);
        FUZZ_CHECK(ra == HUNTING_OK || ra == HUNTING_ERANGE);
        FUZZ_CHECK(ra == rb); /* copy identity */
        if (ra == HUNTING_OK) {
            for (int i = 0; i < 4; i++) FUZZ_CHECK(isfinite(a[i]));
            FUZZ_CHECK(memcmp(a, b, sizeof a) == 0);
        }
    }
    hunting_conicity_free(d);
}

static int fuzz_conicity_file(const uint8_t *data, size_t size, int table)
{
    char path[64];
    int fd = fuzz_memfile(data, size, path, sizeof path);
    if (fd < 0) return 0;
    hunting_conicity *c = (hunting_conicity *)1; /* must become NULL on failure */
    hunting_clear_error();
    int rc = table ? hunting_conicity_load_table(&c, path, HUNTING_EXTRAPOLATE_LINEAR)
                   : hunting_conicity_load_gaussian(&c, path);
    close(fd);
    FUZZ_CHECK(fuzz_status_in(rc, load_status));
    if (rc != HUNTING_OK) {
        FUZZ_CHECK(c == NULL);
        FUZZ_CHECK(hunting_last_error()[0] != '\0');
        return 0;
    }
    FUZZ_CHECK(c != NULL);
    check_model(c, table ? HUNTING_CONICITY_SPLINE : HUNTING_CONICITY_GAUSSIAN);
    hunting_conicity_free(c);
    return 0;
}
