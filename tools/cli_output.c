/* hunting command-line tool: CSV numbers and UTF-8 checks (JSON: json.c). */
#include "cli_output.h"

#include <math.h>
#include <stddef.h>

/* Length of the valid UTF-8 sequence starting at s (1..4), or 0 when the
 * bytes there do not form one (overlong forms, surrogates and code points
 * above U+10FFFF are invalid). */
size_t cli_utf8_sequence_length(const unsigned char *s)
{
    unsigned char c = s[0];
    size_t len, k;
    unsigned long cp;

    if (c < 0x80) {
        return 1;
    }
    if (c >= 0xC2 && c <= 0xDF) {
        len = 2;
        cp = c & 0x1Fu;
    } else if (c >= 0xE0 && c <= 0xEF) {
        len = 3;
        cp = c & 0x0Fu;
    } else if (c >= 0xF0 && c <= 0xF4) {
        len = 4;
        cp = c & 0x07u;
    } else {
        return 0;
    }
    for (k = 1; k < len; k++) {
        if ((s[k] & 0xC0u) != 0x80u) { /* also stops at the terminating NUL */
            return 0;
        }
        cp = (cp << 6) | (s[k] & 0x3Fu);
    }
    if ((len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || cp > 0x10FFFF ||
        (cp >= 0xD800 && cp <= 0xDFFF)) {
        return 0;
    }
    return len;
}

void cli_csv_number(FILE *out, double v)
{
    fprintf(out, "%.17g", v);
}

/* The picture options of every command's help (hunting.c and cli_lambda.c). */
void print_picture_help(FILE *out)
{
    fputs("                            (.svg, .png or .pdf, by the extension; DejaVu Sans)\n"
          "  --size WxH                picture size in mm or px: 160x0mm (default; H 0 or\n"
          "                            left out: from the width), 85x70mm, 1200x800px\n"
          "                            (a PNG in px has exactly that many pixels; else\n"
          "                            200 dpi)\n"
          "  --font-size PT            base font size [pt] (default 9, 4 to 30)\n"
          "  --journal                 one journal column: 85 mm wide, 8 pt text (--size\n"
          "                            and --font-size override)\n"
          "  --plot-layout FILE        also write the picture's layout as CSV: label and\n"
          "                            marker boxes, curve and leader segments [pt]\n",
          out);
}
