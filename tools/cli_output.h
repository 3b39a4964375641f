/* hunting command-line tool: small output helpers (CSV numbers, UTF-8
 * sequences; JSON is written by json.c).  Internal to the tool. */
#ifndef HUNTING_CLI_OUTPUT_H
#define HUNTING_CLI_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

/* Length of the valid UTF-8 sequence starting at s (1..4), or 0 when the
 * bytes there do not form one. */
size_t cli_utf8_sequence_length(const unsigned char *s);

/* Write a double at full precision for CSV ("nan"/"inf" as printed by C). */
void cli_csv_number(FILE *out, double v);

/* The picture options of every command's help (--plot, --size, --font-size, ...). */
void print_picture_help(FILE *out);

#endif
