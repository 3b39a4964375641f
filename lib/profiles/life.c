/* Service life: the re-profiling mileages (include/hunting/life.h). */
#include <math.h>
#include <stddef.h>

#include "hunting/life.h"
#include "core/status.h"

/* The first crossing of threshold by v (NULL entries: none, v[i] NaN: use
 * alt[i]). */
static void hx_first_below(size_t n, const double *m, const double *v, const double *alt,
                           double threshold, int *found, double *km)
{
    double prev = NAN;
    for (size_t i = 0; i < n; i++) {
        double vi = isnan(v[i]) ? alt[i] : v[i];
        if (vi < threshold) {
            *found = 1;
            /* i > 0: prev >= threshold, a proper interval */
            *km = i == 0 ? m[0] : m[i - 1] + (threshold - prev) / (vi - prev) * (m[i] - m[i - 1]);
            return;
        }
        prev = vi;
    }
}

int hunting_life_reprofile(size_t n, const double *mileage_km, const double *hopf_speed,
                           const double *nonlinear_speed, double threshold, int found[2],
                           double km[2])
{
    HX_CHECK_NULL(found);
    HX_CHECK_NULL(km);
    for (int j = 0; j < 2; j++) {
        found[j] = 0;
        km[j] = NAN;
    }
    HX_CHECK_NULL(mileage_km);
    HX_CHECK_NULL(hopf_speed);
    if (n == 0) return hx_fail(HUNTING_EEMPTY, __func__, "no rows");
    int rc = hx_check_finite(__func__, "threshold", threshold);
    if (rc != HUNTING_OK) return rc;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(mileage_km[i]) || !isfinite(hopf_speed[i]) ||
            (nonlinear_speed != NULL && !isfinite(nonlinear_speed[i]) && !isnan(nonlinear_speed[i])))
            return hx_fail(HUNTING_ENONFINITE, __func__, "row %zu: mileage %g km, V_H %g m/s%s", i,
                           mileage_km[i], hopf_speed[i],
                           nonlinear_speed != NULL ? " or V_N not finite" : "");
        if (i > 0 && !(mileage_km[i] > mileage_km[i - 1]))
            return hx_fail(HUNTING_EUNSORTED, __func__,
                           "mileage %g km of row %zu is not greater than %g km of row %zu",
                           mileage_km[i], i, mileage_km[i - 1], i - 1);
    }
    hx_first_below(n, mileage_km, hopf_speed, hopf_speed, threshold, &found[HUNTING_LIFE_BY_HOPF],
                   &km[HUNTING_LIFE_BY_HOPF]);
    if (nonlinear_speed != NULL)
        hx_first_below(n, mileage_km, nonlinear_speed, hopf_speed, threshold,
                       &found[HUNTING_LIFE_BY_NONLINEAR], &km[HUNTING_LIFE_BY_NONLINEAR]);
    return HUNTING_OK;
}
