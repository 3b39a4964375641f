/* Helpers shared by the cycle tests. */
#ifndef HUNTING_CYCLE_HELPERS_H
#define HUNTING_CYCLE_HELPERS_H

#include "testutil.h"
#include "hunting/hunting.h"

/* Default options with the parameter range [pmin, pmax]. */
static inline hunting_options *options(double pmin, double pmax)
{
    hunting_options *o;
    assert_ok(hunting_options_create(&o, HUNTING_ANALYSIS_CYCLES));
    assert_ok(hunting_options_set_double(o, HUNTING_CYCLES_OPT_PMIN, pmin));
    assert_ok(hunting_options_set_double(o, HUNTING_CYCLES_OPT_PMAX, pmax));
    return o;
}

/* The branch of the single Hopf point of s in [pmin, pmax]. */
static inline hunting_cycle_branch *branch_of(hunting_system *s, size_t ipar, double pmin,
                                              double pmax, const double *x0,
                                              hunting_options *o)
{
    hunting_hopf_list *h;
    hunting_cycle_branch *b;
    assert_ok(hunting_hopf_find(s, ipar, pmin, pmax, x0, NULL, &h));
    assert_int_equal(hunting_hopf_count(h), 1);
    assert_ok(hunting_cycles_from_hopf(s, ipar, h, 0, o, &b));
    hunting_hopf_list_free(h);
    return b;
}

#endif
