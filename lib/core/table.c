/* Lookup in a sorted table (lib/core/table.h).
 *
 * The interval is the unique lo with x[lo] <= y < x[lo + 1]; any search that
 * keeps the bracket x[lo] <= y < x[hi] finds the same one.  The search starts
 * at the guess of linear interpolation between the end points (exact for a
 * uniform table, such as a profile sampled at a fixed step), grows a bracket
 * from there by doubling steps, and bisects it: O(1) on uniform tables,
 * O(log n) at worst. */
#include "core/table.h"

size_t hx_interval(const double *x, size_t n, double y)
{
    size_t lo = 0, hi = n - 1;
    if (!(y > x[0])) return 0;
    if (y >= x[hi]) return n - 2;
    double g = (y - x[0]) / (x[hi] - x[0]) * (double)(n - 1);
    size_t i = g >= 0.0 && g < (double)(n - 2) ? (size_t)g : n - 2;
    if (x[i] <= y) {
        if (y < x[i + 1]) return i;
        lo = i + 1; /* x[lo] <= y < x[hi] */
        for (size_t step = 1;; step *= 2) {
            size_t j = lo + step;
            if (j >= hi) break;
            if (x[j] <= y) {
                lo = j;
            } else {
                hi = j;
                break;
            }
        }
    } else {
        hi = i; /* x[0] < y < x[hi] */
        for (size_t step = 1;; step *= 2) {
            if (step >= hi) break; /* lo = 0 */
            size_t j = hi - step;
            if (x[j] <= y) {
                lo = j;
                break;
            }
            hi = j;
        }
    }
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (x[mid] <= y)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}
