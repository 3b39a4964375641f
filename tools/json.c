/* hunting command-line tool: the JSON writer and reader (jansson). */
#include "json.h"

#include "cli_output.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int json_failed; /* a value could not be built: the document is incomplete */

static json_t *checked(json_t *v)
{
    if (v == NULL) {
        json_failed = 1;
    }
    return v;
}

json_t *cli_json_object(void)
{
    return checked(json_object());
}

json_t *cli_json_array(void)
{
    return checked(json_array());
}

json_t *cli_json_real(double v)
{
    return checked(isfinite(v) ? json_real(v) : json_null());
}

/* s with every byte that does not start a valid UTF-8 sequence replaced by
 * U+FFFD (malloc'd; NULL when out of memory). */
static char *valid_utf8(const char *s)
{
    size_t n = strlen(s), i = 0, j = 0;
    char *out = malloc(3 * n + 1);

    if (out == NULL) {
        return NULL;
    }
    while (i < n) {
        size_t len = cli_utf8_sequence_length((const unsigned char *)s + i);
        if (len == 0) {
            memcpy(out + j, "\xEF\xBF\xBD", 3);
            j += 3;
            i++;
        } else {
            memcpy(out + j, s + i, len);
            j += len;
            i += len;
        }
    }
    out[j] = '\0';
    return out;
}

json_t *cli_json_text(const char *s)
{
    char *clean;
    json_t *v;

    if (s == NULL) {
        return checked(json_null());
    }
    clean = valid_utf8(s);
    if (clean == NULL) {
        return checked(NULL);
    }
    v = json_string(clean); /* NUL-free and valid UTF-8 by construction */
    free(clean);
    return checked(v);
}

void cli_json_put(json_t *obj, const char *key, json_t *value)
{
    if (obj == NULL || value == NULL) {
        json_failed = 1;
        json_decref(value);
        return;
    }
    if (json_object_set_new(obj, key, value) != 0) {
        json_failed = 1;
    }
}

void cli_json_put_real(json_t *obj, const char *key, double v)
{
    cli_json_put(obj, key, cli_json_real(v));
}

void cli_json_put_int(json_t *obj, const char *key, long long v)
{
    cli_json_put(obj, key, checked(json_integer((json_int_t)v)));
}

void cli_json_put_bool(json_t *obj, const char *key, int v)
{
    cli_json_put(obj, key, checked(json_boolean(v)));
}

void cli_json_put_text(json_t *obj, const char *key, const char *s)
{
    cli_json_put(obj, key, cli_json_text(s));
}

void cli_json_push(json_t *arr, json_t *value)
{
    if (arr == NULL || value == NULL) {
        json_failed = 1;
        json_decref(value);
        return;
    }
    if (json_array_append_new(arr, value) != 0) {
        json_failed = 1;
    }
}

json_t *cli_json_reals(const double *v, size_t n)
{
    json_t *arr = cli_json_array();
    size_t i;

    for (i = 0; i < n; i++) {
        cli_json_push(arr, cli_json_real(v[i]));
    }
    return arr;
}

int cli_json_print(FILE *out, json_t *root)
{
    int rc = 0;

    if (root == NULL || json_failed) {
        fprintf(stderr, "hunting: out of memory while building the JSON output\n");
        rc = -1;
    } else if (json_dumpf(root, out, JSON_INDENT(2) | JSON_REAL_PRECISION(17)) != 0 ||
               fputc('\n', out) == EOF) {
        fprintf(stderr, "hunting: error writing the JSON output\n");
        rc = -1;
    }
    json_decref(root);
    return rc;
}

json_t *cli_json_load(const char *option, const char *path)
{
    json_error_t err;
    json_t *root = json_load_file(path, JSON_REJECT_DUPLICATES, &err);

    if (root == NULL) {
        fprintf(stderr, "hunting: %s: \"%.80s\": line %d, column %d: %s\n", option, path,
                err.line, err.column, err.text);
        return NULL;
    }
    if (!json_is_object(root)) {
        fprintf(stderr, "hunting: %s: \"%.80s\": the document must be a JSON object {...}\n",
                option, path);
        json_decref(root);
        return NULL;
    }
    return root;
}
