/* AUTO-07p equation file for the libhunting wheelset (bench/auto07p/run.sh):
 * the right-hand side is libhunting's own model (hunting_system_rhs), so
 * AUTO-07p and libhunting continue exactly the same equations.  PAR(1) is
 * the forward speed v [m/s]; the conicity preset is chosen by the
 * environment variable HUNTING_PRESET (default lma-100k).  Never part of the
 * test suite. */
#include <stdio.h>
#include <stdlib.h>

#include "auto_f2c.h"
#include <hunting/hunting.h>

static hunting_system *sys;

static void setup(void)
{
    const char *preset = getenv("HUNTING_PRESET");
    hunting_vehicle *veh;
    hunting_conicity *con;
    hunting_flange *fl;
    if (sys) return;
    if (hunting_vehicle_create(&veh) || hunting_conicity_create_preset(&con, preset ? preset : "lma-100k") ||
        hunting_flange_create_by_name(&fl, "exponential") || hunting_wheelset_create(&sys, veh, con, fl, 30.0)) {
        fprintf(stderr, "wheelset.c: %s\n", hunting_last_error());
        exit(1);
    }
    hunting_vehicle_free(veh);
    hunting_conicity_free(con);
    hunting_flange_free(fl);
}

int func(integer ndim, const doublereal *u, const integer *icp, const doublereal *par, integer ijac,
         doublereal *f, doublereal *dfdu, doublereal *dfdp)
{
    (void)icp;
    setup();
    hunting_system_set_param(sys, HUNTING_WHEELSET_V, par[0]);
    if (hunting_system_rhs(sys, u, f)) return 1;
    /* the analytic Jacobian of the model (column-major, as AUTO's DFDU) and,
     * when asked for (ijac 2), df/dv by a central difference, as libhunting's
     * collocation does */
    if (ijac != 0 && hunting_system_jacobian(sys, u, dfdu)) return 1;
    if (ijac == 2) {
        double fp[4], fm[4], h = 6.055e-6 * (1.0 + par[0]);
        hunting_system_set_param(sys, HUNTING_WHEELSET_V, par[0] + h);
        if (hunting_system_rhs(sys, u, fp)) return 1;
        hunting_system_set_param(sys, HUNTING_WHEELSET_V, par[0] - h);
        if (hunting_system_rhs(sys, u, fm)) return 1;
        for (integer i = 0; i < ndim; i++) dfdp[i] = (fp[i] - fm[i]) / (2.0 * h);
        hunting_system_set_param(sys, HUNTING_WHEELSET_V, par[0]);
    }
    return 0;
}

int stpnt(integer ndim, doublereal t, doublereal *u, doublereal *par)
{
    (void)t;
    setup();
    par[0] = 30.0; /* straight running is stable at 30 m/s for the presets */
    for (integer i = 0; i < ndim; i++) u[i] = 0.0;
    return 0;
}

int bcnd(integer ndim, const doublereal *par, const integer *icp, integer nbc, const doublereal *u0,
         const doublereal *u1, integer ijac, doublereal *fb, doublereal *dbc)
{
    (void)ndim, (void)par, (void)icp, (void)nbc, (void)u0, (void)u1, (void)ijac, (void)fb, (void)dbc;
    return 0;
}

int icnd(integer ndim, const doublereal *par, const integer *icp, integer nint, const doublereal *u,
         const doublereal *uold, const doublereal *udot, const doublereal *upold, integer ijac,
         doublereal *fi, doublereal *dint)
{
    (void)ndim, (void)par, (void)icp, (void)nint, (void)u, (void)uold, (void)udot, (void)upold, (void)ijac,
        (void)fi, (void)dint;
    return 0;
}

int fopt(integer ndim, const doublereal *u, const integer *icp, const doublereal *par, integer ijac,
         doublereal *fs, doublereal *dfdu, doublereal *dfdp)
{
    (void)ndim, (void)u, (void)icp, (void)par, (void)ijac, (void)fs, (void)dfdu, (void)dfdp;
    return 0;
}

int pvls(integer ndim, const doublereal *u, doublereal *par)
{
    (void)ndim, (void)u, (void)par;
    return 0;
}
