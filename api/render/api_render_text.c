/* api_render_text.c - text as CSV fields and as SVG character data, escaped for each. */
#include "api_render.h"

#include <string.h>

void api_csv_text(api_buf *b, const char *s) {
    if (strpbrk(s, ",\"\r\n") == NULL) {
        api_buf_puts(b, s);
        return;
    }
    api_buf_putc(b, '"');
    for (; *s; s++) {
        if (*s == '"') {
            api_buf_putc(b, '"');
        }
        api_buf_putc(b, *s);
    }
    api_buf_putc(b, '"');
}

void api_svg_text(api_buf *b, const char *s) {
    for (; *s; s++) {
        switch (*s) {
            case '&':
                api_buf_puts(b, "&amp;");
                break;
            case '<':
                api_buf_puts(b, "&lt;");
                break;
            case '>':
                api_buf_puts(b, "&gt;");
                break;
            case '"':
                api_buf_puts(b, "&quot;");
                break;
            default:
                api_buf_putc(b, *s);
        }
    }
}
