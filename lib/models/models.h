/* Internal interface of the model layer (vehicle, conicity, flange) used by
 * the wheelset system.  The *_eval4 functions do no argument checking: they
 * are the fast paths behind the checked public functions. */
#ifndef HX_MODELS_H
#define HX_MODELS_H

#include "hunting/vehicle.h"
#include "hunting/conicity.h"
#include "hunting/flange.h"
#include "core/userdata.h"

/* A user law (lib/models/lawcb.c): the callback fills d[0..nder], the
 * derivatives above nder are finite differences of d[nder] with steps scaled
 * by HX_LAW_FD_LENGTH [m] (documented in conicity.h and flange.h).  The user
 * data block is shared by the copies of the law (reference counted). */
#define HX_LAW_FD_LENGTH 1e-3
struct hx_law_cb {
    int (*fn)(double y, double d[4], void *user);
    int nder;
    const char *what; /* "conicity" or "flange", for messages */
    struct hx_userdata *ud;
};
/* Check fn and nder and take ownership of user (a new shared block).  On
 * failure nothing is owned. */
int hx_law_cb_init(struct hx_law_cb *cb, const char *func, const char *what,
                   int (*fn)(double, double[4], void *), int nder, void *user,
                   void (*destroy)(void *));
/* d[0..3] at y: HUNTING_ECALLBACK (non-zero return; its value recorded for
 * hunting_last_callback_status), HUNTING_ENONFINITE (a non-finite value from
 * the callback); the result itself is not checked here. */
int hx_law_cb_eval(const struct hx_law_cb *cb, const char *func, double y, double d[4]);

/* lam and its first three derivatives at y [m]; derivatives per metre. */
void hx_conicity_eval4(const hunting_conicity *c, double y, double d[4]);
/* Ft and its first three derivatives at y [m]. */
void hx_flange_eval4(const hunting_flange *f, double y, double d[4]);
/* The hunting_vehicle_param_count() values of v, in enum order. */
const double *hx_vehicle_values(const hunting_vehicle *v);
/* Validate a value for vehicle parameter `param` (finite and in range);
 * records the error under `func` and returns its code. */
int hx_vehicle_check(const char *func, int param, double value);

/* 1 when s is a built-in wheelset (hunting_wheelset_create or a copy of
 * one), else 0 (NULL included). */
struct hunting_system;
int hx_system_is_wheelset(const struct hunting_system *s);

#endif
