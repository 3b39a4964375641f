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
    HUNTING_EBUDGET = -17,     /* a deterministic step or evaluation budget ran out (since 0.3.0) */
    HUNTING_ECANCELLED = -18   /* a progress callback asked to stop: the result handle is
                                  returned holding the partial result (since 1.0.0) */
};

/* Fixed English text for a status code; never NULL, static storage. */
HUNTING_API const char *hunting_strerror(int status);

/* Detail of the most recent failure in the calling thread (e.g.
 * "hunting_vehicle_set: m = -1 must be > 0"), or "" if none.  Static per-thread
 * storage.  It is replaced only by the next failing libhunting call in this
 * thread (successful calls leave it alone; so do hunting_strerror() and this
 * function) and emptied by hunting_clear_error(). */
HUNTING_API const char *hunting_last_error(void);

/* The non-zero value a user callback last returned that made a libhunting
 * call of the calling thread fail with HUNTING_ECANCELLED (a progress
 * callback, options.h) or HUNTING_ECALLBACK; 0 if none yet.  Per thread;
 * replaced by the next such failure. */
HUNTING_API int hunting_last_callback_status(void);

/* Forget the calling thread's last error detail. */
HUNTING_API void hunting_clear_error(void);

HUNTING_END_DECLS

#endif
