/* libFuzzer harness: the option-value parsers of the `hunting` tool
 * (tools/cli.h).  The first byte picks the parser, the rest is the value
 * text (up to its first NUL).  Each parser must return 0 or -1, and on 0 its
 * result must satisfy what the parser promises. */
#include <math.h>

#include "fuzz_common.h"
#include "cli.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    /* the parsers' usage messages go to stdio's stderr: silence them (the
     * sanitizers write to file descriptor 2 directly and still report) */
    FILE *sink = fopen("/dev/null", "w");
    if (sink != NULL) stderr = sink;
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    int which = data[0] % 8;
    char *text = malloc(size);
    if (text == NULL) return 0;
    memcpy(text, data + 1, size - 1);
    text[size - 1] = '\0';

    struct cli_set sets[2];
    struct cli_options o;
    memset(&o, 0, sizeof o);
    o.sets = sets;
    int rc = 0;
    switch (which) {
    case 0: {
        double v = NAN;
        rc = parse_number("--x", text, &v);
        if (rc == 0) {
            FUZZ_CHECK(isfinite(v));
            FUZZ_CHECK(strtod(text, NULL) == v);
        }
        break;
    }
    case 1: {
        double r[2] = {NAN, NAN};
        rc = parse_range("--range1", text, r);
        if (rc == 0) FUZZ_CHECK(isfinite(r[0]) && isfinite(r[1]) && r[0] < r[1]);
        break;
    }
    case 2: {
        size_t g[2] = {0, 0};
        rc = parse_grid(text, g);
        if (rc == 0) {
            FUZZ_CHECK(g[0] >= 1 && g[0] <= (size_t)CLI_MAX_GRID);
            FUZZ_CHECK(g[1] >= 1 && g[1] <= (size_t)CLI_MAX_GRID);
            FUZZ_CHECK((double)g[0] * (double)g[1] <= CLI_MAX_GRID_POINTS);
        }
        break;
    }
    case 3: {
        size_t n = 0;
        rc = parse_whole("--threads", text, 0.0, "0", CLI_MAX_THREADS, &n);
        if (rc == 0) FUZZ_CHECK(n <= (size_t)CLI_MAX_THREADS);
        break;
    }
    case 4: {
        rc = parse_set(&o, text);
        if (rc == 0) {
            FUZZ_CHECK(o.nsets == 1);
            size_t len = strlen(sets[0].name);
            FUZZ_CHECK(len > 0 && len < sizeof sets[0].name);
            FUZZ_CHECK(strchr(sets[0].name, '=') == NULL);
            /* "v" is accepted here since 1.0 (a user system may have a
             * parameter v); the wheelset's speed is refused later, by the
             * model check of hunting.c */
            FUZZ_CHECK(isfinite(sets[0].value));
            FUZZ_CHECK(sets[0].text == text);
        } else {
            FUZZ_CHECK(o.nsets == 0);
        }
        break;
    }
    case 5: {
        rc = parse_params(&o, text);
        if (rc == 0) {
            FUZZ_CHECK(o.nparams == 2);
            for (int k = 0; k < 2; k++) {
                size_t len = strlen(o.params[k]);
                FUZZ_CHECK(len > 0 && len < CLI_NAME_SIZE);
                FUZZ_CHECK(strchr(o.params[k], ',') == NULL);
            }
        }
        break;
    }
    case 6: {
        rc = parse_conicity_spec(&o, text);
        if (rc == 0) {
            FUZZ_CHECK(o.con_given == 1);
            FUZZ_CHECK(o.con_arg != NULL && o.con_arg[0] != '\0');
            FUZZ_CHECK(o.con_arg > text && o.con_arg < text + size);
            if (o.con_kind == CON_CONSTANT) FUZZ_CHECK(isfinite(o.con_value));
            /* a second source is refused */
            FUZZ_CHECK(parse_conicity_spec(&o, text) == -1);
        }
        break;
    }
    default: {
        double r[2] = {NAN, NAN};
        /* a range whose parts are themselves fuzzed numbers */
        rc = parse_range("--range2", text, r);
        if (rc == 0) {
            double a = NAN;
            FUZZ_CHECK(isfinite(r[1]));
            const char *colon = strchr(text, ':');
            FUZZ_CHECK(colon != NULL && parse_number("--x", colon + 1, &a) == 0 && a == r[1]);
        }
        break;
    }
    }
    FUZZ_CHECK(rc == 0 || rc == -1);
    free(text);
    return 0;
}
