/* hunting command-line tool: the one JSON writer (and reader) of tools/,
 * over the jansson library (Debian libjansson-dev).  The library libhunting
 * does not depend on it.
 *
 * Values are built as jansson trees and printed with cli_json_print: two
 * spaces of indentation, members in insertion order, reals at full precision
 * (17 significant digits, so every double round-trips), non-finite numbers as
 * null (JSON has no NaN or infinity), strings always valid UTF-8 (a byte that
 * is not part of a valid UTF-8 sequence becomes U+FFFD).
 *
 * The setters take a NULL object silently and record an allocation failure;
 * cli_json_print then reports "out of memory" instead of printing a partial
 * document. */
#ifndef HUNTING_TOOLS_JSON_H
#define HUNTING_TOOLS_JSON_H

#include <jansson.h>

#include <stddef.h>
#include <stdio.h>

/* New values (NULL only when out of memory; recorded). */
json_t *cli_json_object(void);
json_t *cli_json_array(void);
json_t *cli_json_real(double v);      /* null when v is not finite */
json_t *cli_json_text(const char *s); /* NULL s: null */

/* obj[key] = value (the setters take ownership of a json_t value). */
void cli_json_put(json_t *obj, const char *key, json_t *value);
void cli_json_put_real(json_t *obj, const char *key, double v);
void cli_json_put_int(json_t *obj, const char *key, long long v);
void cli_json_put_bool(json_t *obj, const char *key, int v);
void cli_json_put_text(json_t *obj, const char *key, const char *s);
/* Append to an array (takes ownership). */
void cli_json_push(json_t *arr, json_t *value);
/* [v[0], ..., v[n-1]] */
json_t *cli_json_reals(const double *v, size_t n);

/* Print root and a newline to out, then release root.  Returns 0, or -1
 * after a message on stderr when a value could not be built or written. */
int cli_json_print(FILE *out, json_t *root);

/* Read a JSON document (an object) from the file path.  Returns the object,
 * or NULL after a message naming option, the file, the line and column. */
json_t *cli_json_load(const char *option, const char *path);

#endif
