/* Service life: the re-profiling mileage (include/hunting/life.h). */
#include <math.h>
#include <stddef.h>

#include "hunting/life.h"
#include "core/status.h"

int hunting_life_reprofile(size_t n, const double *mileage_km, const double *speed,
                           double threshold, int *found, double *km)
{
    HX_CHECK_NULL(found);
    HX_CHECK_NULL(km);
    *found = 0;
    *km = NAN;
    HX_CHECK_NULL(mileage_km);
    HX_CHECK_NULL(speed);
    if (n == 0) return hx_fail(HUNTING_EEMPTY, __func__, "no rows");
    int rc = hx_check_finite(__func__, "threshold", threshold);
    if (rc != HUNTING_OK) return rc;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(mileage_km[i]) || !isfinite(speed[i]))
            return hx_fail(HUNTING_ENONFINITE, __func__, "row %zu: mileage %g km, speed %g m/s", i,
                           mileage_km[i], speed[i]);
        if (i > 0 && !(mileage_km[i] > mileage_km[i - 1]))
            return hx_fail(HUNTING_EUNSORTED, __func__,
                           "mileage %g km of row %zu is not greater than %g km of row %zu",
                           mileage_km[i], i, mileage_km[i - 1], i - 1);
    }
    if (speed[0] < threshold) {
        *found = 1;
        *km = mileage_km[0];
        return HUNTING_OK;
    }
    for (size_t i = 1; i < n; i++) {
        if (speed[i] < threshold) { /* speed[i - 1] >= threshold: a proper interval */
            double t = (threshold - speed[i - 1]) / (speed[i] - speed[i - 1]);
            *found = 1;
            *km = mileage_km[i - 1] + t * (mileage_km[i] - mileage_km[i - 1]);
            return HUNTING_OK;
        }
    }
    return HUNTING_OK;
}
