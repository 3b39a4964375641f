#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/options.h"
#include "core/status.h"

#define HX_MSG_LEN 512

static _Thread_local char hx_last_msg[HX_MSG_LEN];
_Static_assert(sizeof(((struct hx_error_saved *)0)->msg) == HX_MSG_LEN, "saved message size");
static _Thread_local unsigned long hx_serial; /* hx_fail calls on this thread */

const char *hunting_strerror(int status)
{
    switch (status) {
    case HUNTING_OK: return "success";
    case HUNTING_ENULL: return "a required pointer or handle is NULL";
    case HUNTING_ENOMEM: return "out of memory";
    case HUNTING_ENONFINITE: return "a value is NaN or infinite";
    case HUNTING_ERANGE: return "a value is outside its allowed range";
    case HUNTING_EINVAL: return "invalid argument";
    case HUNTING_EUNKNOWN: return "unknown name";
    case HUNTING_EEMPTY: return "empty input where at least one element is needed";
    case HUNTING_EUNSORTED: return "table abscissae are not strictly increasing";
    case HUNTING_EIO: return "file could not be opened or read";
    case HUNTING_EPARSE: return "malformed file";
    case HUNTING_ECONVERGE: return "iteration did not converge";
    case HUNTING_ESINGULAR: return "matrix is singular to working precision";
    case HUNTING_ELAPACK: return "LAPACK reported a failure";
    case HUNTING_ECALLBACK: return "a user callback reported a failure";
    case HUNTING_ENOTHOPF: return "the point is not a Hopf point";
    case HUNTING_EDIM: return "dimension is zero or does not match";
    case HUNTING_EBUDGET: return "the step or evaluation budget ran out";
    case HUNTING_ECANCELLED: return "cancelled by the progress callback";
    default: return "unknown status code";
    }
}

const char *hunting_last_error(void) { return hx_last_msg; }

static _Thread_local int hx_callback_status;

int hunting_last_callback_status(void) { return hx_callback_status; }

void hx_set_callback_status(int value) { hx_callback_status = value; }

void hunting_clear_error(void) { hx_last_msg[0] = '\0'; }

/* Remove every "<func>: " that starts a chained cause (after ": ") inside
 * body: a message "f: context: f: cause" becomes "f: context: cause". */
static void hx_drop_repeated_prefix(char *body, const char *func)
{
    char pre[96];
    int k = snprintf(pre, sizeof pre, ": %s: ", func);
    if (k <= 2 || (size_t)k >= sizeof pre) return;
    size_t lp = (size_t)k, keep = 2; /* keep the ": " in front of the cause */
    char *hit;
    while ((hit = strstr(body, pre)) != NULL)
        memmove(hit + keep, hit + lp, strlen(hit + lp) + 1);
}

/* Append t to hx_last_msg at *at, truncating at the buffer's end. */
static void hx_append(size_t *at, const char *t)
{
    size_t room = sizeof hx_last_msg - 1 - *at, len = strlen(t);
    if (len > room) len = room;
    memcpy(hx_last_msg + *at, t, len);
    *at += len;
    hx_last_msg[*at] = '\0';
}

unsigned long hx_error_serial(void) { return hx_serial; }

void hx_error_save(struct hx_error_saved *sv)
{
    memcpy(sv->msg, hx_last_msg, sizeof sv->msg);
    sv->serial = hx_serial;
}

void hx_error_restore(const struct hx_error_saved *sv)
{
    if (sv->serial == hx_serial) return; /* nothing was recorded since */
    memcpy(hx_last_msg, sv->msg, sizeof hx_last_msg);
}

int hx_fail(int code, const char *func, const char *fmt, ...)
{
    hx_serial++;
    /* Format into a local buffer first: the arguments may point into
     * hx_last_msg itself (hx_fail(..., "%s", hunting_last_error()) chains the
     * cause of a failure into the message of its caller). */
    char body[HX_MSG_LEN];
    const char *name = func ? func : "hunting";
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    if (k < 0) body[0] = '\0';
    hx_drop_repeated_prefix(body, name);
    /* A chained cause that was empty leaves a dangling ": " at the end. */
    size_t len = strlen(body);
    while (len >= 2 && body[len - 1] == ' ' && body[len - 2] == ':') body[len -= 2] = '\0';
    /* A body that already starts with "<func>: " (a cause passed through
     * unchanged) is not prefixed twice. */
    size_t ln = strlen(name), at = 0;
    hx_last_msg[0] = '\0';
    if (!(strncmp(body, name, ln) == 0 && body[ln] == ':' && body[ln + 1] == ' ')) {
        hx_append(&at, name);
        hx_append(&at, ": ");
    }
    hx_append(&at, body);
    return code;
}

int hx_check_finite(const char *func, const char *what, double v)
{
    if (!isfinite(v)) return hx_fail(HUNTING_ENONFINITE, func, "%s = %g is not finite", what, v);
    return HUNTING_OK;
}

int hx_check_finite_vec(const char *func, const char *what, const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return hx_fail(HUNTING_ENONFINITE, func, "%s[%zu] = %g is not finite", what, i, v[i]);
    return HUNTING_OK;
}
