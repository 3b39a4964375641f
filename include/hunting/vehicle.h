/* libhunting: vehicle (wheelset) parameters.
 *
 * A hunting_vehicle holds the ten physical parameters of the single-wheelset
 * model, in SI units, created with the paper's Table 1 values.  Every setter
 * validates its value; on failure the handle is unchanged. */
#ifndef HUNTING_VEHICLE_H
#define HUNTING_VEHICLE_H

#include <stddef.h>
#include "export.h"

HUNTING_BEGIN_DECLS

typedef struct hunting_vehicle hunting_vehicle;

/* Parameter identifiers.  Values are part of the ABI.  Names (for the by-name
 * functions) are given after each; units in brackets; Table 1 default last. */
enum hunting_vehicle_param {
    HUNTING_VEHICLE_M = 0,   /* "m"   wheelset mass [kg], > 0; 1780 */
    HUNTING_VEHICLE_J = 1,   /* "J"   yaw moment of inertia [kg m^2], > 0; 967 */
    HUNTING_VEHICLE_R0 = 2,  /* "r0"  centred rolling radius [m], > 0; 0.43 */
    HUNTING_VEHICLE_B = 3,   /* "b"   half distance between rolling circles [m], > 0; 0.7465 */
    HUNTING_VEHICLE_B1 = 4,  /* "b1"  half swing arm of the yaw springs [m], >= 0; 1.0 */
    HUNTING_VEHICLE_K1X = 5, /* "K1x" primary longitudinal stiffness [N/m], >= 0; 2e6 */
    HUNTING_VEHICLE_K1Y = 6, /* "K1y" primary lateral stiffness [N/m], >= 0; 2e6 */
    HUNTING_VEHICLE_F11 = 7, /* "f11" longitudinal creep coefficient [N], > 0; 1.5e6 */
    HUNTING_VEHICLE_F22 = 8, /* "f22" lateral creep coefficient [N], > 0; 1.5e6 */
    HUNTING_VEHICLE_W = 9    /* "W"   axle load [N], >= 0; 7e4 */
};
/* Number of parameters, 10 (since 1.0; 0.x had the count enumerator
 * HUNTING_VEHICLE_NPARAMS): identifiers are 0 .. count - 1. */
HUNTING_API size_t hunting_vehicle_param_count(void);

/* New parameter set with the Table 1 defaults.  *out is NULL on failure. */
HUNTING_API int hunting_vehicle_create(hunting_vehicle **out);
/* Independent copy of src. */
HUNTING_API int hunting_vehicle_copy(hunting_vehicle **out, const hunting_vehicle *src);
/* Release; NULL is accepted and ignored. */
HUNTING_API void hunting_vehicle_free(hunting_vehicle *v);

/* Set / get one parameter.  Setting rejects NaN and infinities
 * (HUNTING_ENONFINITE) and values outside the documented range (HUNTING_ERANGE);
 * a bad identifier gives HUNTING_EINVAL. */
HUNTING_API int hunting_vehicle_set(hunting_vehicle *v, int param, double value);
HUNTING_API int hunting_vehicle_get(const hunting_vehicle *v, int param, double *value);
/* The same by name ("m", "J", "r0", "b", "b1", "K1x", "K1y", "f11", "f22",
 * "W"; case-sensitive).  An unknown name gives HUNTING_EUNKNOWN. */
HUNTING_API int hunting_vehicle_set_by_name(hunting_vehicle *v, const char *name, double value);
HUNTING_API int hunting_vehicle_get_by_name(const hunting_vehicle *v, const char *name, double *value);

/* Name of a parameter identifier ("m", ...), or NULL for a bad identifier. */
HUNTING_API const char *hunting_vehicle_param_name(int param);
/* SI unit of a parameter ("kg", "kg m^2", "m", "N/m", "N"), or NULL for a
 * bad identifier (since 1.0).  Static strings. */
HUNTING_API const char *hunting_vehicle_param_unit(int param);
/* Identifier of a name, or HUNTING_EUNKNOWN. */
HUNTING_API int hunting_vehicle_param_from_name(const char *name, int *param);
/* Allowed range of a parameter: min <= value (or min < value when
 * *min_exclusive is 1) and value <= max, where max is DBL_MAX (any finite
 * value) for every parameter in 0.1.  Any output pointer may be NULL. */
HUNTING_API int hunting_vehicle_param_bounds(int param, double *min, int *min_exclusive, double *max);
/* Table 1 default of a parameter. */
HUNTING_API int hunting_vehicle_param_default(int param, double *value);

HUNTING_END_DECLS

#endif
