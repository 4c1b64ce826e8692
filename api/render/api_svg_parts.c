/* api_svg_parts.c - figure parts outside the plots: legends with swatches, warning banners, notes.
 */
#include "api_svg_parts.h"

#include <string.h>

#define CHAR_PX 6.6 /* the mean advance of a 12 px sans-serif character, for wrapping */
#define LINE_PX 15.0

/* The length of the next wrapped line of s[0 .. n) at most `cols` characters: up to its last
 * space that fits, else cut at cols (counted in bytes; a UTF-8 sequence is never split). */
static size_t wrap(const char *s, size_t n, size_t cols) {
    if (n <= cols) {
        return n;
    }
    size_t cut = cols;
    while (cut > cols / 2 && s[cut] != ' ') {
        cut--;
    }
    if (s[cut] != ' ') {
        cut = cols;
        while (cut > 1 && ((unsigned char)s[cut] & 0xC0) == 0x80) {
            cut--;
        }
    }
    return cut;
}

static size_t columns(double w) {
    size_t c = (size_t)(w / CHAR_PX);
    return c < 8 ? 8 : c;
}

/* Lines of text wrapped to w px, each a <tspan> from (x, y) on; returns the count. */
static size_t wrapped(api_buf *b, double x, double y, double w, const char *s, size_t n) {
    size_t lines = 0, cols = columns(w);
    while (n > 0) {
        size_t k = wrap(s, n, cols);
        char piece[512];
        size_t m = k < sizeof piece - 1 ? k : sizeof piece - 1;
        memcpy(piece, s, m);
        piece[m] = '\0';
        api_buf_printf(b, "<tspan x=\"%.1f\" y=\"%.1f\">", x, y + LINE_PX * (double)lines);
        api_svg_text(b, piece);
        api_buf_puts(b, "</tspan>");
        lines++;
        s += k, n -= k;
        while (n > 0 && *s == ' ') {
            s++, n--;
        }
    }
    return lines;
}

static size_t wrapped_count(double w, const char *s, size_t n) {
    size_t lines = 0, cols = columns(w);
    while (n > 0) {
        size_t k = wrap(s, n, cols);
        lines++;
        s += k, n -= k;
        while (n > 0 && *s == ' ') {
            s++, n--;
        }
    }
    return lines;
}

static void swatch(api_buf *b, double x, double y, const char *c, api_swatch s) {
    switch (s) {
        case API_SWATCH_LINE:
        case API_SWATCH_DASH:
            api_buf_printf(b,
                           "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                           "stroke-width=\"3\"%s/>",
                           x, y, x + 22, y, c,
                           s == API_SWATCH_DASH ? " stroke-dasharray=\"6 4\"" : "");
            break;
        case API_SWATCH_DOT:
            api_buf_printf(b, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/>", x + 11, y,
                           c);
            break;
        case API_SWATCH_BAR:
            api_buf_printf(b,
                           "<rect x=\"%.1f\" y=\"%.1f\" width=\"22\" height=\"10\" fill=\"%s\"/>",
                           x, y - 5, c);
            break;
        case API_SWATCH_RING:
            api_buf_printf(b,
                           "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"none\" stroke=\"%s\" "
                           "stroke-width=\"2\"/>",
                           x + 11, y, c);
            break;
        case API_SWATCH_CROSS:
            api_buf_printf(
                b, "<path d=\"M%.1f %.1fl8 8m0 -8l-8 8\" stroke=\"%s\" stroke-width=\"2\"/>", x + 7,
                y - 4, c);
            break;
    }
}

double api_svg_legend_box(api_buf *b, double x, double y, double w, const api_legend_entry *e,
                          size_t n) {
    size_t rows = 0;
    for (size_t i = 0; i < n; i++) {
        rows += wrapped_count(w - 40, e[i].name, strlen(e[i].name));
    }
    double h = 8 + LINE_PX * (double)rows + 4 * (double)n;
    api_buf_printf(b,
                   "<g class=\"legend\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
                   "fill=\"#fff\" stroke=\"#bbb\"/>",
                   x, y, w, h);
    double at = y + 8;
    for (size_t i = 0; i < n; i++) {
        swatch(b, x + 8, at + 6, e[i].colour, e[i].swatch);
        api_buf_puts(b, "<text>");
        size_t k = wrapped(b, x + 36, at + 10, w - 40, e[i].name, strlen(e[i].name));
        api_buf_puts(b, "</text>");
        at += LINE_PX * (double)k + 4;
    }
    api_buf_puts(b, "</g>\n");
    return h;
}

/* Whether a warning code says the design fails (the sleeve clashes, a limit is crossed, a shift
 * does not engage). */
static bool severe(const char *code, size_t n) {
    static const char *const fails[] = {
        "blocker_indexes_early", "over_limit", "chamfer_self_locking",
        "slip_reverses",         "clash",      "not_engaged",
        "tooth_on_tooth_stall"};
    for (size_t i = 0; i < sizeof fails / sizeof fails[0]; i++) {
        if (strlen(fails[i]) == n && memcmp(code, fails[i], n) == 0) {
            return true;
        }
    }
    return false;
}

double api_svg_warnings_height(const char *lines, double w) {
    double h = 0;
    for (const char *s = lines; s != NULL && *s;) {
        const char *nl = strchr(s, '\n');
        size_t n = nl ? (size_t)(nl - s) : strlen(s);
        h += LINE_PX * (double)wrapped_count(w - 16, s, n) + 10;
        s += n + (nl != NULL);
    }
    return h;
}

double api_svg_warnings(api_buf *b, double x, double y, double w, const char *lines) {
    double at = y;
    for (const char *s = lines; s != NULL && *s;) {
        const char *nl = strchr(s, '\n'), *colon = strchr(s, ':');
        size_t n = nl ? (size_t)(nl - s) : strlen(s);
        size_t code_n = colon != NULL && colon < s + n ? (size_t)(colon - s) : n;
        bool bad = severe(s, code_n);
        double h = LINE_PX * (double)wrapped_count(w - 16, s, n) + 6;
        char code[64];
        size_t cn = code_n < sizeof code - 1 ? code_n : sizeof code - 1;
        memcpy(code, s, cn);
        code[cn] = '\0';
        api_buf_puts(b, "<g class=\"warning\" data-code=\"");
        api_svg_text(b, code);
        api_buf_printf(b,
                       "\" data-severity=\"%s\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
                       "height=\"%.1f\" fill=\"%s\" stroke=\"%s\"/><text fill=\"%s\">",
                       bad ? "error" : "caution", x, at, w, h, bad ? "#fde7e9" : "#fff4d6",
                       bad ? "#b00020" : "#b07800", bad ? "#8b0016" : "#5c4000");
        wrapped(b, x + 8, at + 15, w - 16, s, n);
        api_buf_puts(b, "</text></g>\n");
        at += h + 4;
        s += n + (nl != NULL);
    }
    return at - y;
}

double api_svg_note(api_buf *b, double x, double y, double w, const char *note) {
    api_buf_puts(b, "<text class=\"note\" fill=\"#444\" font-size=\"11\">");
    size_t k = wrapped(b, x, y + 11, w, note, strlen(note));
    api_buf_puts(b, "</text>\n");
    return LINE_PX * (double)k;
}
