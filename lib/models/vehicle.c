/* Vehicle (wheelset) parameters: the ten physical constants of the model, in
 * SI units, with the paper's Table 1 defaults and validated setters.
 *
 * Upper bound: every parameter's maximum is DBL_MAX, i.e. the only upper limit
 * is that the value be finite (infinities are rejected as HUNTING_ENONFINITE
 * before the range check).  No physical cap is imposed: the analyses detect
 * ill-conditioned systems themselves. */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "core/status.h"
#include "models/models.h"

#define HX_VEHICLE_NPARAMS 10

struct hunting_vehicle {
    double p[HX_VEHICLE_NPARAMS];
};

struct hx_param_info {
    const char *name;
    const char *unit;  /* SI */
    double def;        /* Table 1 default */
    double min;        /* lower bound */
    int min_exclusive; /* 1: value > min required; 0: value >= min */
};

static const struct hx_param_info hx_params[HX_VEHICLE_NPARAMS] = {
    [HUNTING_VEHICLE_M] = {"m", "kg", 1780.0, 0.0, 1},
    [HUNTING_VEHICLE_J] = {"J", "kg m^2", 967.0, 0.0, 1},
    [HUNTING_VEHICLE_R0] = {"r0", "m", 0.43, 0.0, 1},
    [HUNTING_VEHICLE_B] = {"b", "m", 0.7465, 0.0, 1},
    [HUNTING_VEHICLE_B1] = {"b1", "m", 1.0, 0.0, 0},
    [HUNTING_VEHICLE_K1X] = {"K1x", "N/m", 2e6, 0.0, 0},
    [HUNTING_VEHICLE_K1Y] = {"K1y", "N/m", 2e6, 0.0, 0},
    [HUNTING_VEHICLE_F11] = {"f11", "N", 1.5e6, 0.0, 1},
    [HUNTING_VEHICLE_F22] = {"f22", "N", 1.5e6, 0.0, 1},
    [HUNTING_VEHICLE_W] = {"W", "N", 7e4, 0.0, 0},
};
_Static_assert(HUNTING_VEHICLE_W + 1 == HX_VEHICLE_NPARAMS, "vehicle parameter count");

#define HX_VEHICLE_MAX DBL_MAX

static int hx_param_valid(int param) { return param >= 0 && param < HX_VEHICLE_NPARAMS; }

static int hx_param_lookup(const char *name)
{
    for (int i = 0; i < HX_VEHICLE_NPARAMS; i++)
        if (strcmp(hx_params[i].name, name) == 0) return i;
    return -1;
}

const double *hx_vehicle_values(const hunting_vehicle *v) { return v->p; }

int hx_vehicle_check(const char *func, int param, double value)
{
    if (!hx_param_valid(param))
        return hx_fail(HUNTING_EINVAL, func, "bad vehicle parameter identifier %d", param);
    const struct hx_param_info *info = &hx_params[param];
    if (!isfinite(value))
        return hx_fail(HUNTING_ENONFINITE, func, "%s = %g is not finite", info->name, value);
    if (info->min_exclusive ? !(value > info->min) : !(value >= info->min))
        return hx_fail(HUNTING_ERANGE, func, "%s = %.17g must be %s %g", info->name, value,
                       info->min_exclusive ? ">" : ">=", info->min);
    /* value <= HX_VEHICLE_MAX (DBL_MAX) holds for every finite value. */
    return HUNTING_OK;
}

int hunting_vehicle_create(hunting_vehicle **out)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    hunting_vehicle *v = malloc(sizeof *v);
    if (v == NULL) return hx_fail(HUNTING_ENOMEM, __func__, "cannot allocate a vehicle");
    for (int i = 0; i < HX_VEHICLE_NPARAMS; i++) v->p[i] = hx_params[i].def;
    *out = v;
    return HUNTING_OK;
}

int hunting_vehicle_copy(hunting_vehicle **out, const hunting_vehicle *src)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(src);
    hunting_vehicle *v = malloc(sizeof *v);
    if (v == NULL) return hx_fail(HUNTING_ENOMEM, __func__, "cannot allocate a vehicle");
    *v = *src;
    *out = v;
    return HUNTING_OK;
}

void hunting_vehicle_free(hunting_vehicle *v) { free(v); }

int hunting_vehicle_set(hunting_vehicle *v, int param, double value)
{
    HX_CHECK_NULL(v);
    int rc = hx_vehicle_check(__func__, param, value);
    if (rc != HUNTING_OK) return rc;
    v->p[param] = value;
    return HUNTING_OK;
}

int hunting_vehicle_get(const hunting_vehicle *v, int param, double *value)
{
    HX_CHECK_NULL(v);
    HX_CHECK_NULL(value);
    if (!hx_param_valid(param))
        return hx_fail(HUNTING_EINVAL, __func__, "bad vehicle parameter identifier %d", param);
    *value = v->p[param];
    return HUNTING_OK;
}

int hunting_vehicle_set_by_name(hunting_vehicle *v, const char *name, double value)
{
    HX_CHECK_NULL(v);
    HX_CHECK_NULL(name);
    int param = hx_param_lookup(name);
    if (param < 0)
        return hx_fail(HUNTING_EUNKNOWN, __func__, "unknown vehicle parameter \"%s\"", name);
    int rc = hx_vehicle_check(__func__, param, value);
    if (rc != HUNTING_OK) return rc;
    v->p[param] = value;
    return HUNTING_OK;
}

int hunting_vehicle_get_by_name(const hunting_vehicle *v, const char *name, double *value)
{
    HX_CHECK_NULL(v);
    HX_CHECK_NULL(name);
    HX_CHECK_NULL(value);
    int param = hx_param_lookup(name);
    if (param < 0)
        return hx_fail(HUNTING_EUNKNOWN, __func__, "unknown vehicle parameter \"%s\"", name);
    *value = v->p[param];
    return HUNTING_OK;
}

const char *hunting_vehicle_param_name(int param)
{
    return hx_param_valid(param) ? hx_params[param].name : NULL;
}

const char *hunting_vehicle_param_unit(int param)
{
    return hx_param_valid(param) ? hx_params[param].unit : NULL;
}

size_t hunting_vehicle_param_count(void) { return HX_VEHICLE_NPARAMS; }

int hunting_vehicle_param_from_name(const char *name, int *param)
{
    HX_CHECK_NULL(name);
    HX_CHECK_NULL(param);
    int i = hx_param_lookup(name);
    if (i < 0) return hx_fail(HUNTING_EUNKNOWN, __func__, "unknown vehicle parameter \"%s\"", name);
    *param = i;
    return HUNTING_OK;
}

int hunting_vehicle_param_bounds(int param, double *min, int *min_exclusive, double *max)
{
    if (!hx_param_valid(param))
        return hx_fail(HUNTING_EINVAL, __func__, "bad vehicle parameter identifier %d", param);
    if (min) *min = hx_params[param].min;
    if (min_exclusive) *min_exclusive = hx_params[param].min_exclusive;
    if (max) *max = HX_VEHICLE_MAX;
    return HUNTING_OK;
}

int hunting_vehicle_param_default(int param, double *value)
{
    HX_CHECK_NULL(value);
    if (!hx_param_valid(param))
        return hx_fail(HUNTING_EINVAL, __func__, "bad vehicle parameter identifier %d", param);
    *value = hx_params[param].def;
    return HUNTING_OK;
}
