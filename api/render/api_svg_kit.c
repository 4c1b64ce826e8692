/* api_svg_kit.c - the SVG writer of every figure: plot areas, axes at round numbers, series. */
#include "api_render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The plot area of a one-panel figure, width px wide, its ranges empty (range_of widens them). */
api_svg_panel api_svg_plot_area(double width) {
    return (api_svg_panel){.left = 80,
                           .top = 50,
                           .width = width,
                           .height = 390,
                           .xmin = HUGE_VAL,
                           .xmax = -HUGE_VAL,
                           .ymin = HUGE_VAL,
                           .ymax = -HUGE_VAL};
}

double api_svg_px(const api_svg_panel *p, double x) {
    return p->left + (x - p->xmin) / (p->xmax - p->xmin) * p->width;
}
double api_svg_py(const api_svg_panel *p, double y) {
    return p->top + p->height - (y - p->ymin) / (p->ymax - p->ymin) * p->height;
}

void api_svg_text(api_buf *b, const char *s) { /* XML-escaped */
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

/* A range with room around the data (and some width when the data is one value). */
void api_svg_range(const double *v, size_t n, double *lo, double *hi) {
    double a = HUGE_VAL, z = -HUGE_VAL;
    for (size_t i = 0; i < n; i++) {
        if (isfinite(v[i])) {
            a = fmin(a, v[i]);
            z = fmax(z, v[i]);
        }
    }
    if (!(a <= z)) {
        a = 0.0, z = 1.0;
    }
    if (z - a <= 1e-12 * fmax(fabs(a), fabs(z))) {
        double d = a == 0.0 ? 1.0 : 0.1 * fabs(a);
        a -= d, z += d;
    }
    double pad = 0.05 * (z - a);
    *lo = fmin(*lo, a - pad);
    *hi = fmax(*hi, z + pad);
}

/* A tick step of 1, 2 or 5 times a power of ten giving 4 to 10 ticks. */
static double svg_tick_step(double lo, double hi) {
    double raw = (hi - lo) / 6.0, p = pow(10.0, floor(log10(raw))), f = raw / p;
    return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
}

static void svg_tick_label(char *out, size_t n, double v, double step) {
    if (fabs(v) < step * 1e-9) {
        v = 0.0;
    }
    int digits = (int)fmax(1.0, 1.0 + ceil(log10(fmax(fabs(v), step) / step))) + 1;
    if (fabs(v) >= 1.0) { /* at least the integer's digits: 100, never 1e+02 */
        digits = (int)fmax(digits, floor(log10(fabs(v))) + 1.0);
    }
    snprintf(out, n, "%.*g", digits, v);
}

/* The frame, ticks at round numbers with labels, axis titles; the panel's mapping as data-*. */
void api_svg_axes(api_buf *b, const api_svg_panel *p, const char *xlabel, const char *ylabel) {
    api_buf_printf(b,
                   "<g class=\"plot\" data-left=\"%.3f\" data-top=\"%.3f\" data-width=\"%.3f\" "
                   "data-height=\"%.3f\" data-x-min=\"%.17g\" data-x-max=\"%.17g\" "
                   "data-y-min=\"%.17g\" data-y-max=\"%.17g\">\n",
                   p->left, p->top, p->width, p->height, p->xmin, p->xmax, p->ymin, p->ymax);
    api_buf_printf(b,
                   "<rect x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\" fill=\"#fff\" "
                   "stroke=\"#444\"/>\n<clipPath id=\"clip%d\"><rect x=\"%.3f\" y=\"%.3f\" "
                   "width=\"%.3f\" height=\"%.3f\"/></clipPath>\n",
                   p->left, p->top, p->width, p->height, p->clip, p->left, p->top, p->width,
                   p->height);
    char lab[48];
    double st = svg_tick_step(p->xmin, p->xmax);
    for (double v = ceil(p->xmin / st) * st; v <= p->xmax + 1e-9 * st; v += st) {
        double x = api_svg_px(p, v);
        svg_tick_label(lab, sizeof lab, v, st);
        api_buf_printf(b,
                       "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\" stroke=\"#ddd\"/>"
                       "<text x=\"%.3f\" y=\"%.3f\" text-anchor=\"middle\">%s</text>\n",
                       x, p->top, x, p->top + p->height, x, p->top + p->height + 15, lab);
    }
    st = svg_tick_step(p->ymin, p->ymax);
    for (double v = ceil(p->ymin / st) * st; v <= p->ymax + 1e-9 * st; v += st) {
        double y = api_svg_py(p, v);
        svg_tick_label(lab, sizeof lab, v, st);
        api_buf_printf(b,
                       "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\" stroke=\"#ddd\"/>"
                       "<text x=\"%.3f\" y=\"%.3f\" text-anchor=\"end\">%s</text>\n",
                       p->left, y, p->left + p->width, y, p->left - 6, y + 4, lab);
    }
    api_buf_printf(b, "<text x=\"%.3f\" y=\"%.3f\" text-anchor=\"middle\">", p->left + p->width / 2,
                   p->top + p->height + 33);
    api_svg_text(b, xlabel);
    api_buf_printf(b,
                   "</text><text transform=\"translate(%.3f,%.3f) rotate(-90)\" "
                   "text-anchor=\"middle\">",
                   p->left - 52, p->top + p->height / 2);
    api_svg_text(b, ylabel);
    api_buf_puts(b, "</text>\n</g>\n");
}

/* A series as a polyline (broken where a value is not finite), named for the legend and tests. */
void api_svg_series(api_buf *b, const api_svg_panel *p, const double *x, const double *y, size_t n,
                    const char *name, const char *colour, bool dots) {
    api_buf_printf(b, "<g class=\"series\" clip-path=\"url(#clip%d)\" data-series=\"", p->clip);
    api_svg_text(b, name);
    api_buf_puts(b, "\">");
    bool open = false;
    for (size_t i = 0; i < n; i++) {
        if (!(isfinite(x[i]) && isfinite(y[i]))) {
            if (open) {
                api_buf_puts(b, "\"/>");
                open = false;
            }
            continue;
        }
        if (!open) {
            api_buf_printf(b, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"2\" points=\"",
                           colour);
            open = true;
        }
        api_buf_printf(b, "%.3f,%.3f ", api_svg_px(p, x[i]), api_svg_py(p, y[i]));
    }
    if (open) {
        api_buf_puts(b, "\"/>");
    }
    for (size_t i = 0; dots && i < n; i++) {
        if (isfinite(x[i]) && isfinite(y[i])) {
            api_buf_printf(b, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"2.5\" fill=\"%s\"/>",
                           api_svg_px(p, x[i]), api_svg_py(p, y[i]), colour);
        }
    }
    api_buf_puts(b, "</g>\n");
}

/* A dashed vertical marker at x with its label in row `row` (0 the lowest) of the frame's foot. */
void api_svg_vline(api_buf *b, const api_svg_panel *p, double x, const char *colour,
                   const char *label, int row) {
    if (!(x >= p->xmin && x <= p->xmax)) {
        return;
    }
    /* the label left of the line, low in the frame, clear of the legend in the top right */
    api_buf_printf(b,
                   "<g class=\"marker\"><line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\" "
                   "stroke=\"%s\" stroke-dasharray=\"6 4\"/><text x=\"%.3f\" y=\"%.3f\" "
                   "fill=\"%s\" text-anchor=\"end\">",
                   api_svg_px(p, x), p->top, api_svg_px(p, x), p->top + p->height, colour,
                   api_svg_px(p, x) - 4, p->top + p->height - 8 - 16 * row, colour);
    api_svg_text(b, label);
    api_buf_puts(b, "</text></g>\n");
}

/* A legend in the panel's top right: name and colour of each series. */
void api_svg_legend(api_buf *b, const api_svg_panel *p, const char *const *names,
                    const char *const *colours, size_t n) {
    double x = p->left + p->width - 190, y = p->top + 8;
    api_buf_printf(b,
                   "<g class=\"legend\"><rect x=\"%.1f\" y=\"%.1f\" width=\"182\" height=\"%zu\" "
                   "fill=\"#fff\" fill-opacity=\"0.85\" stroke=\"#bbb\"/>",
                   x, y, 8 + 18 * n);
    for (size_t i = 0; i < n; i++) {
        api_buf_printf(b,
                       "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                       "stroke-width=\"3\"/><text x=\"%.1f\" y=\"%.1f\">",
                       x + 8, y + 14 + 18 * (double)i, x + 30, y + 14 + 18 * (double)i, colours[i],
                       x + 36, y + 18 + 18 * (double)i);
        api_svg_text(b, names[i]);
        api_buf_puts(b, "</text>");
    }
    api_buf_puts(b, "</g>\n");
}

void api_svg_begin(api_buf *b, const char *title) {
    api_buf_printf(
        b,
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/"
        "svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" font-family=\"sans-serif\" "
        "font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"#fafafa\"/>\n"
        "<text x=\"%d\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">",
        API_SVG_W, API_SVG_H, API_SVG_W, API_SVG_H, API_SVG_W / 2);
    api_svg_text(b, title);
    api_buf_puts(b, "</text>\n");
}

void api_svg_end(api_buf *b) {
    api_buf_puts(b, "</svg>\n");
}

/* The numbers of a JSON array into arena memory (NaN for null); *n its length. */
double *api_svg_numbers(const cJSON *arr, api_arena *a, size_t *n) {
    *n = (size_t)cJSON_GetArraySize(arr);
    double *v = api_arena_alloc(a, (*n ? *n : 1) * sizeof *v);
    size_t i = 0;
    const cJSON *x;
    cJSON_ArrayForEach(x, arr) {
        if (v != NULL) {
            v[i++] = cJSON_IsNumber(x) ? x->valuedouble : (double)NAN;
        }
    }
    return v;
}

const char *const api_svg_palette[5] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
