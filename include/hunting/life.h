/* libhunting: service life of a wheel profile: when to re-profile (since
 * 1.0.0).
 *
 * A service-life table has one row per mileage (a profile pair or conicity
 * at that mileage), each with its critical speeds: V_H (the Hopf speed of the
 * first loss of stability), V_N (the nonlinear critical speed).  Given an
 * operating speed and a safety margin, the re-profiling mileage by a speed
 * is the first mileage at which it falls below operating speed + margin,
 * found by linear interpolation between the rows (a speed need not be
 * monotone in mileage: V_N is not, in general; the first crossing counts).
 * The per-row speeds come from the one Hopf search and cycles engine
 * (hopf.h, cycles.h); this header holds only the service-life rule. */
#ifndef HUNTING_LIFE_H
#define HUNTING_LIFE_H

#include <stddef.h>
#include "export.h"

HUNTING_BEGIN_DECLS

/* Index of the re-profiling mileages of hunting_life_reprofile. */
enum hunting_life_by {
    HUNTING_LIFE_BY_HOPF = 0,     /* by V_H */
    HUNTING_LIFE_BY_NONLINEAR = 1 /* by V_N */
};

/* The first mileage at which V_H, and the first at which V_N, falls below
 * threshold (operating speed + margin, m/s), each speed linear between the n
 * rows (mileage_km strictly increasing).  hopf_speed[i] must be finite (for
 * a row without a Hopf point in the analysed range pass the range's end: a
 * lower bound).  nonlinear_speed may be NULL (km[1] is then NaN, found[1] 0);
 * a NaN entry is a row without a stable cycle below V_H, which counts with
 * its V_H (hunting starts there).  For each speed: found = 1 and km =
 * mileage_km[0] when row 0 is already below; otherwise the crossing in the
 * first interval [i - 1, i] with v[i - 1] >= threshold > v[i],
 *   km = m[i-1] + (threshold - v[i-1]) (m[i] - m[i-1]) / (v[i] - v[i-1]);
 * found = 0 (km NaN) when no row falls below.  A speed equal to the
 * threshold is not below it.  found[] and km[] are indexed by enum
 * hunting_life_by.  Errors: HUNTING_ENULL, HUNTING_EEMPTY (n = 0),
 * HUNTING_ENONFINITE (a non-finite mileage, V_H, V_N other than NaN, or
 * threshold), HUNTING_EUNSORTED (mileages not strictly increasing). */
HUNTING_API int hunting_life_reprofile(size_t n, const double *mileage_km,
                                       const double *hopf_speed, const double *nonlinear_speed,
                                       double threshold, int found[2], double km[2]);

HUNTING_END_DECLS

#endif
