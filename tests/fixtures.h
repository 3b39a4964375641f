/* Test fixtures shared by several test programs. */
#ifndef HUNTING_FIXTURES_H
#define HUNTING_FIXTURES_H

#include "testutil.h"
#include "hunting/hunting.h"

/* The Table 1 wheelset with a conicity preset and the exponential flange
 * law, at 40 m/s. */
static inline hunting_system *wheelset_preset(const char *preset)
{
    hunting_vehicle *v;
    hunting_conicity *c;
    hunting_flange *f;
    hunting_system *s;
    assert_ok(hunting_vehicle_create(&v));
    assert_ok(hunting_conicity_create_preset(&c, preset));
    assert_ok(hunting_flange_create_by_name(&f, "exponential"));
    assert_ok(hunting_wheelset_create(&s, v, c, f, 40.0));
    hunting_vehicle_free(v);
    hunting_conicity_free(c);
    hunting_flange_free(f);
    return s;
}

#endif
