/* Test fixture shared by tests/test_profiles.c and tests/test_geometry.c: a
 * conical wheel on knife-edge rails, the geometry of the closed forms of
 * issue 11 (derivations in test_profiles.c and docs/conicity.md). */
#ifndef HUNTING_TESTS_CONE_FIXTURE_H
#define HUNTING_TESTS_CONE_FIXTURE_H

#include <math.h>

#include "testutil.h"
#include "hunting/hunting.h"

/* A conical wheel: radius decreasing outward with slope gamma, r(70) = r0
 * (z = radius - r0), y = 0 .. 140 mm from the flange back. */
static hunting_profile *cone_wheel(double gamma)
{
    enum { N = 281 };
    double y[N], z[N];
    for (int i = 0; i < N; i++) {
        y[i] = 0.5 * i;
        z[i] = -gamma * (y[i] - 70.0);
    }
    hunting_profile *p;
    assert_ok(hunting_profile_create(&p, HUNTING_PROFILE_WHEEL, N, y, z));
    return p;
}

/* A "knife-edge" rail: z = -(sqrt(y^2 + eps^2) - eps), a tip of radius eps =
 * 0.01 mm on 45-degree flanks, points crowded near the tip. */
#define KNIFE_EPS 0.01
static hunting_profile *knife_rail(void)
{
    enum { N = 801 };
    double y[N], z[N];
    for (int i = 0; i < N; i++) {
        double t = (i - 400) / 400.0;
        y[i] = 20.0 * sinh(8.0 * t) / sinh(8.0);
        z[i] = -(sqrt(y[i] * y[i] + KNIFE_EPS * KNIFE_EPS) - KNIFE_EPS);
    }
    hunting_profile *p;
    assert_ok(hunting_profile_create(&p, HUNTING_PROFILE_RAIL, N, y, z));
    return p;
}

/* Cone on knife edges, the tips at u = +-l, the tape circles over them,
 * radius r0 there, no rail inclination. */
static hunting_contact *cone_on_knives(double gamma, double l, double r0, int roll)
{
    hunting_profile *w = cone_wheel(gamma), *r = knife_rail();
    hunting_contact *c;
    assert_ok(hunting_contact_create(&c, w, NULL, r, NULL));
    /* the gauge point is 14 mm below the tip, at |y| = pg on the flank */
    double pg = sqrt((14.0 + KNIFE_EPS) * (14.0 + KNIFE_EPS) - KNIFE_EPS * KNIFE_EPS);
    assert_ok(hunting_contact_set(c, HUNTING_CONTACT_INCLINATION, 0.0));
    assert_ok(hunting_contact_set(c, HUNTING_CONTACT_GAUGE_MM, 2.0 * (l - pg)));
    assert_ok(hunting_contact_set(c, HUNTING_CONTACT_FLANGE_BACK_MM, 2.0 * (l - 70.0)));
    assert_ok(hunting_contact_set(c, HUNTING_CONTACT_R0_LEFT_MM, r0));
    assert_ok(hunting_contact_set_by_name(c, "r0_right_mm", r0));
    assert_ok(hunting_contact_set(c, HUNTING_CONTACT_ROLL, roll));
    hunting_profile_free(w);
    hunting_profile_free(r);
    return c;
}

#endif
