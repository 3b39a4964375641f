/* libhunting: status codes and error messages.
 *
 * Every function that can fail returns an int status: HUNTING_OK (0) on
 * success, one of the negative codes below on failure.  The values are part of
 * the ABI and never change meaning.  On failure, hunting_last_error() gives a
 * human-readable detail (which argument, which value) for the calling thread;
 * hunting_strerror() gives the fixed text of a code. */
#ifndef HUNTING_ERROR_H
#define HUNTING_ERROR_H

#include "export.h"

HUNTING_BEGIN_DECLS

enum hunting_status {
    HUNTING_OK = 0,
    HUNTING_ENULL = -1,        /* a required pointer argument or handle is NULL */
    HUNTING_ENOMEM = -2,       /* memory allocation failed */
    HUNTING_ENONFINITE = -3,   /* a value is NaN or infinite */
    HUNTING_ERANGE = -4,       /* a value is finite but outside its allowed range */
    HUNTING_EINVAL = -5,       /* an argument is invalid in another way (bad enum, index, combination) */
    HUNTING_EUNKNOWN = -6,     /* an unknown name (parameter, preset, law) */
    HUNTING_EEMPTY = -7,       /* an empty set where at least one element is needed */
    HUNTING_EUNSORTED = -8,    /* table abscissae not strictly increasing (unsorted or duplicate) */
    HUNTING_EIO = -9,          /* a file could not be opened or read */
    HUNTING_EPARSE = -10,      /* a file is malformed */
    HUNTING_ECONVERGE = -11,   /* an iteration did not converge */
    HUNTING_ESINGULAR = -12,   /* a matrix is singular to working precision */
    HUNTING_ELAPACK = -13,     /* LAPACK reported a failure */
    HUNTING_ECALLBACK = -14,   /* a user callback returned a non-zero status */
    HUNTING_ENOTHOPF = -15,    /* the point given is not a Hopf point */
    HUNTING_EDIM = -16,        /* a dimension is zero or does not match */
    HUNTING_EBUDGET = -17      /* a deterministic step or evaluation budget ran out (since 0.3.0) */
};

/* Fixed English text for a status code; never NULL, static storage. */
HUNTING_API const char *hunting_strerror(int status);

/* Detail of the most recent failure in the calling thread (e.g.
 * "hunting_vehicle_set: m = -1 must be > 0"), or "" if none.  Static per-thread
 * storage.  It is replaced only by the next failing libhunting call in this
 * thread (successful calls leave it alone; so do hunting_strerror() and this
 * function) and emptied by hunting_clear_error(). */
HUNTING_API const char *hunting_last_error(void);

/* Forget the calling thread's last error detail (and set
 * hunting_last_callback_status() back to 0). */
HUNTING_API void hunting_clear_error(void);

/* The value the most recent failing user callback returned in the calling
 * thread: the right-hand side, Jacobian and derivative callbacks of a user
 * system (system.h), a conicity or flange callback (conicity.h, flange.h).
 * When a call returns HUNTING_ECALLBACK because of a user callback, this is
 * that callback's own (non-zero) return value.  A recoverable system
 * callback failure (> 0) records its value too, also when the iteration
 * then recovers (a smaller step) and the call succeeds.  0 when no user
 * callback has failed in this thread since it started or since
 * hunting_clear_error().  Per-thread; a parallel analysis (hunting_map)
 * that fails hands the value of the first failed cell to the calling
 * thread (since 1.0). */
HUNTING_API int hunting_last_callback_status(void);

HUNTING_END_DECLS

#endif
