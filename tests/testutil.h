/* Shared helpers for the cmocka tests.  Debian's cmocka 1.1.5 has no
 * double-precision assert (assert_float_equal casts to float), so the tests
 * use these. */
#ifndef HUNTING_TESTUTIL_H
#define HUNTING_TESTUTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

/* |a - b| <= rtol * max(|a|, |b|) (and both finite). */
#define assert_close(a, b, rtol)                                                        \
    do {                                                                                \
        double hx_a_ = (a), hx_b_ = (b), hx_t_ = (rtol);                                \
        double hx_s_ = fmax(fabs(hx_a_), fabs(hx_b_));                                  \
        if (!(isfinite(hx_a_) && isfinite(hx_b_) && fabs(hx_a_ - hx_b_) <= hx_t_ * hx_s_)) \
            fail_msg("%s = %.17g vs %s = %.17g: rel. diff %.3g > %.3g", #a, hx_a_, #b,     \
                     hx_b_, fabs(hx_a_ - hx_b_) / (hx_s_ > 0 ? hx_s_ : 1), hx_t_);          \
    } while (0)

/* |a - b| <= atol. */
#define assert_near(a, b, atol)                                                         \
    do {                                                                                \
        double hx_a_ = (a), hx_b_ = (b), hx_t_ = (atol);                                \
        if (!(isfinite(hx_a_) && isfinite(hx_b_) && fabs(hx_a_ - hx_b_) <= hx_t_))       \
            fail_msg("%s = %.17g vs %s = %.17g: abs. diff %.3g > %.3g", #a, hx_a_, #b,     \
                     hx_b_, fabs(hx_a_ - hx_b_), hx_t_);                                 \
    } while (0)

/* A status call that must succeed; prints the library's detail if not. */
#define assert_ok(call)                                                                 \
    do {                                                                                \
        int hx_rc_ = (call);                                                            \
        if (hx_rc_ != 0)                                                                \
            fail_msg("%s returned %d (%s)", #call, hx_rc_, hunting_last_error());       \
    } while (0)

/* A call that must fail with exactly `code` and leave a non-empty message. */
#define assert_status(call, code)                                                       \
    do {                                                                                \
        hunting_clear_error();                                                          \
        int hx_rc_ = (call);                                                            \
        if (hx_rc_ != (code))                                                           \
            fail_msg("%s returned %d, expected %d (%s)", #call, hx_rc_, (int)(code),    \
                     hunting_last_error());                                             \
        if ((code) != 0 && hunting_last_error()[0] == '\0')                             \
            fail_msg("%s failed without a message", #call);                             \
    } while (0)

#endif
