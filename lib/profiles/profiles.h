/* Internal interface of the profile layer (profiles, contact geometry,
 * equivalent conicity). */
#ifndef HX_PROFILES_H
#define HX_PROFILES_H

#include <stddef.h>

#include "core/table.h"
#include "hunting/conicity.h"
#include "hunting/profile.h"
#include "hunting/contact.h"

struct hunting_profile {
    int kind;
    size_t n;
    double *y, *z;              /* one block: y[0..n), z[0..n) */
    hunting_conicity *spline;   /* natural cubic spline z(y), reused from conicity.c */
};

/* z, dz/dy and d2z/dy2 of the interpolant at y (all mm); no checks. */
void hx_profile_eval3(const hunting_profile *p, double y, double d[3]);

/* Build a profile from arrays without copying the caller's intent into
 * messages beyond `func`; src_path/lines (may be NULL) locate points. */
int hx_profile_build(hunting_profile **out, int kind, size_t n, const double *y, const double *z,
                     const char *path, const size_t *lines, const char *func);

/* The splines of a geometry (lib/profiles/geometry.c): lam(y), Delta r [mm]
 * over y (eval in metres: mm and mm per m^k), (tan delta_L - tan delta_R) / 2
 * (NULL without contact angles); borrowed. */
struct hunting_geometry;
void hx_geometry_parts(const struct hunting_geometry *g, const hunting_conicity **lam,
                       const hunting_conicity **dr_mm, const hunting_conicity **tan_half);

#endif
