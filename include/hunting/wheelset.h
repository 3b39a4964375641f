/* libhunting: the built-in single-wheelset system (lateral + yaw).
 *
 * State x = (y, y', psi, psi'): lateral displacement y [m], its rate [m/s],
 * yaw angle psi [rad], its rate [rad/s].  Equations (docs/model.md, with the
 * lateral creep damping sign corrected to +):
 *
 *   m y''   + (2 f22 / v) y'       + (K1y + W L(y) / b) y - 2 f22 psi + Ft(y) = 0
 *   J psi'' + (2 f11 b^2 / v) psi' + (2 f11 b L(y) / r0) y + (K1x b1^2 - W b L(y)) psi = 0
 *
 * with L(y) = lam_scale * lam(y) from the conicity model and Ft from the
 * flange law.  The Jacobian and the second and third derivatives are
 * analytic.  y = 0 is an equilibrium at every speed (straight running).
 * hunting_wheelset_create_geometry builds the same system from a profile
 * geometry (geometry.h), by the paper's way (lam(y) above) or the direct way
 * (Delta r(y) and the contact-angle difference in place of the lam(y) y
 * terms; an asymmetric Delta r then moves the equilibrium off y = 0; it does
 * not depend on the speed).
 *
 * Parameters of the system (index, name): the speed, the ten vehicle
 * parameters in the order of enum hunting_vehicle_param shifted by one, and a
 * conicity scale factor. */
#ifndef HUNTING_WHEELSET_H
#define HUNTING_WHEELSET_H

#include "export.h"
#include "system.h"
#include "vehicle.h"
#include "conicity.h"
#include "flange.h"
#include "geometry.h"

HUNTING_BEGIN_DECLS

enum hunting_wheelset_param {
    HUNTING_WHEELSET_V = 0,          /* "v" forward speed [m/s], > 0 */
    HUNTING_WHEELSET_M = 1,          /* "m"   ... as enum hunting_vehicle_param + 1 */
    HUNTING_WHEELSET_J = 2,          /* "J"   */
    HUNTING_WHEELSET_R0 = 3,         /* "r0"  */
    HUNTING_WHEELSET_B = 4,          /* "b"   */
    HUNTING_WHEELSET_B1 = 5,         /* "b1"  */
    HUNTING_WHEELSET_K1X = 6,        /* "K1x" */
    HUNTING_WHEELSET_K1Y = 7,        /* "K1y" */
    HUNTING_WHEELSET_F11 = 8,        /* "f11" */
    HUNTING_WHEELSET_F22 = 9,        /* "f22" */
    HUNTING_WHEELSET_W = 10,         /* "W"   */
    HUNTING_WHEELSET_LAM_SCALE = 11, /* "lam_scale" conicity factor, >= 0; 1 */
    HUNTING_WHEELSET_NPARAMS = 12
};

/* State components. */
enum hunting_wheelset_state {
    HUNTING_WHEELSET_Y = 0,
    HUNTING_WHEELSET_DY = 1,
    HUNTING_WHEELSET_PSI = 2,
    HUNTING_WHEELSET_DPSI = 3,
    HUNTING_WHEELSET_DIM = 4
};

/* Build the wheelset system from copies of the three models (the caller keeps
 * and may free its handles) at forward speed `speed` [m/s] (> 0, finite). */
HUNTING_API int hunting_wheelset_create(hunting_system **out, const hunting_vehicle *vehicle,
                                        const hunting_conicity *conicity,
                                        const hunting_flange *flange, double speed);

/* The wheelset on a profile geometry (copied), by `way` (enum hunting_way):
 * HUNTING_WAY_PAPER is hunting_wheelset_create with the geometry's lam(y);
 * HUNTING_WAY_DIRECT puts Delta r(y) into the yaw equation and the
 * contact-angle difference into the lateral one (geometry.h; the equations in
 * docs/conicity.md).  lam_scale scales every geometry function.  The flange
 * law is added as given: pass hunting_flange_create_none when the geometry
 * covers flange contact (hunting_geometry_flange_contact), or the flange is
 * counted twice.  HUNTING_EINVAL for a bad way. */
HUNTING_API int hunting_wheelset_create_geometry(hunting_system **out,
                                                 const hunting_vehicle *vehicle,
                                                 const hunting_geometry *geometry, int way,
                                                 const hunting_flange *flange, double speed);

HUNTING_END_DECLS

#endif
