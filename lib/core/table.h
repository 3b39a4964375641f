/* Internal: lookup in a sorted table of abscissae (shared by the conicity
 * splines of lib/models/ and the profiles of lib/profiles/). */
#ifndef HX_TABLE_H
#define HX_TABLE_H

#include <stddef.h>

/* Index lo of the table interval holding y in the strictly increasing x[0..n)
 * (n >= 2): x[lo] <= y < x[lo + 1] for x[0] <= y < x[n-1];
 * 0 at and below x[0] (and for a NaN y); n - 2 at and above x[n-1]. */
size_t hx_interval(const double *x, size_t n, double y);

#endif
