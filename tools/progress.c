/* hunting CLI: progress on stderr for the long commands (map, the curves,
 * the cycle branches), through the library's progress callback
 * (hunting_options_set_progress).  Shown only when stderr is a terminal,
 * not with --quiet, and only once a run has taken a second; the line is
 * rewritten at most five times a second and cleared at the end.  It never
 * stops an analysis (the callback always returns 0). */
#define _POSIX_C_SOURCE 200809L
#include "cli.h"

#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define PROGRESS_DELAY_S 1.0
#define PROGRESS_INTERVAL_S 0.2

static double now_s(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int progress_fn(int analysis, double fraction, size_t points, void *user)
{
    struct cli_progress *p = user;
    double t = now_s();
    const char *name = hunting_analysis_name(analysis);
    int len;

    if (t - p->start < PROGRESS_DELAY_S || t - p->last < PROGRESS_INTERVAL_S) {
        return 0;
    }
    p->last = t;
    if (fraction >= 0) {
        len = fprintf(stderr, "\rhunting %s: %s %3.0f %% (%zu points)", p->command,
                      name != NULL ? name : "", 100.0 * fraction, points);
    } else {
        len = fprintf(stderr, "\rhunting %s: %s: %zu points", p->command, name != NULL ? name : "",
                      points);
    }
    if (len > p->width) {
        p->width = len;
    }
    fflush(stderr);
    return 0;
}

int cli_progress_attach(const struct cli_options *o, hunting_options *opt,
                        struct cli_progress *p)
{
    memset(p, 0, sizeof *p);
    p->command = o->command_name;
    if (o->quiet || !isatty(STDERR_FILENO)) {
        return HUNTING_OK;
    }
    p->start = now_s();
    p->last = p->start;
    return hunting_options_set_progress(opt, progress_fn, p);
}

void cli_progress_done(struct cli_progress *p)
{
    if (p->width > 0) {
        fprintf(stderr, "\r%*s\r", p->width, "");
        fflush(stderr);
        p->width = 0;
    }
}
