/* Internal interface of the model layer (vehicle, conicity, flange) used by
 * the wheelset system.  The *_eval4 functions do no argument checking: they
 * are the fast paths behind the checked public functions. */
#ifndef HX_MODELS_H
#define HX_MODELS_H

#include "hunting/vehicle.h"
#include "hunting/conicity.h"
#include "hunting/flange.h"

/* lam and its first three derivatives at y [m]; derivatives per metre. */
void hx_conicity_eval4(const hunting_conicity *c, double y, double d[4]);
/* Ft and its first three derivatives at y [m]. */
void hx_flange_eval4(const hunting_flange *f, double y, double d[4]);
/* The HUNTING_VEHICLE_NPARAMS values of v, in enum order. */
const double *hx_vehicle_values(const hunting_vehicle *v);
/* Validate a value for vehicle parameter `param` (finite and in range);
 * records the error under `func` and returns its code. */
int hx_vehicle_check(const char *func, int param, double value);

/* 1 when s is a built-in wheelset (hunting_wheelset_create or a copy of
 * one), else 0 (NULL included). */
struct hunting_system;
int hx_system_is_wheelset(const struct hunting_system *s);

#endif
