/* api_svg_kit.c - the SVG writer of every figure: plot areas, axes at round numbers, series. */
#include "api_render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The plot area of a one-api_svg_panel figure, width px wide, its ranges empty (range_of widens
 * them). */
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

/* Where u falls on a pixel span of size px_size for data in [lo, hi]: the middle when the range
 * is empty, and never beyond a million pixels (a finite coordinate even for 1e300 in 1e-300). */
static double to_pixels(double u, double lo, double hi, double px_size) {
    double f = (u - lo) / (hi - lo);
    if (!(hi > lo) || !isfinite(f)) {
        f = 0.5;
    }
    return fmin(1e6, fmax(-1e6, f * px_size));
}
double api_svg_px(const api_svg_panel *p, double x) {
    return p->left + to_pixels(x, p->xmin, p->xmax, p->width);
}
double api_svg_py(const api_svg_panel *p, double y) {
    return p->top + p->height - to_pixels(y, p->ymin, p->ymax, p->height);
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
static double tick_step(double lo, double hi) {
    double raw = (hi - lo) / 6.0, p = pow(10.0, floor(log10(raw))), f = raw / p;
    return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
}

#define TICKS_MAX 16 /* tick_step gives at most 10; the rest is room for rounding */

/*
 * The ticks of [lo, hi] at round numbers, written to v[0 .. return): tick k is first + k step,
 * computed from k (so that a step below the values' ulp, as on an axis from 1e16 to 1e16 + 4,
 * cannot stall a loop), repeats dropped; counts: an axis of whole numbers, a step of at least 1.
 */
static size_t ticks(double lo, double hi, bool counts, double v[TICKS_MAX]) {
    double st = tick_step(lo, hi);
    st = counts ? fmax(1.0, st) : st; /* 1, 2, 5 ... times a power of ten: whole from 1 up */
    double first = ceil(lo / st) * st;
    if (!(isfinite(st) && st > 0.0 && isfinite(first))) {
        return 0;
    }
    size_t n = 0;
    for (int k = 0; k < TICKS_MAX; k++) {
        double t = first + k * st;
        if (t > hi + 1e-9 * st) {
            break;
        }
        if (n == 0 || t > v[n - 1]) {
            v[n++] = t;
        }
    }
    SYNC_ASSERT(n <= TICKS_MAX); /* bounded: the loop counts ticks, not values */
    return n;
}

/*
 * A tick's label: the digits of v down to the step's (a step is 1, 2 or 5 times a power of ten),
 * and never fewer than v's integer digits below a million, so that 100 is "100" and not "1e+02"
 * (a tick computed as first + k step may be 99.99999999999999: exponents are taken with room).
 */
static void tick_label(char *out, size_t n, double v, double step) {
    if (fabs(v) < step * 1e-9) {
        v = 0.0;
    }
    if (v == 0.0) {
        snprintf(out, n, "0");
        return;
    }
    double e_v = floor(log10(fabs(v)) + 1e-9), e_s = floor(log10(step) + 1e-9);
    double digits = fmax(1.0, e_v - e_s + 1.0);
    if (e_v >= 0.0 && e_v < 6.0) {
        digits = fmax(digits, e_v + 1.0);
    }
    snprintf(out, n, "%.*g", (int)fmin(digits, 17.0), v);
}

/* The frame, ticks at round numbers with labels (class tick-x, tick-y; whole numbers only on an
 * axis of counts), axis titles; the api_svg_panel's mapping as data-*. */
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
    double tv[TICKS_MAX], st = tick_step(p->xmin, p->xmax);
    st = p->x_counts ? fmax(1.0, st) : st;
    size_t nt = ticks(p->xmin, p->xmax, p->x_counts, tv);
    for (size_t k = 0; k < nt; k++) {
        double v = tv[k], x = api_svg_px(p, v);
        tick_label(lab, sizeof lab, v, st);
        api_buf_printf(b,
                       "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\" stroke=\"#ddd\"/>"
                       "<text class=\"tick-x\" x=\"%.3f\" y=\"%.3f\" text-anchor=\"middle\">%s"
                       "</text>\n",
                       x, p->top, x, p->top + p->height, x, p->top + p->height + 15, lab);
    }
    st = tick_step(p->ymin, p->ymax);
    st = p->y_counts ? fmax(1.0, st) : st;
    nt = ticks(p->ymin, p->ymax, p->y_counts, tv);
    for (size_t k = 0; k < nt; k++) {
        double v = tv[k], y = api_svg_py(p, v);
        tick_label(lab, sizeof lab, v, st);
        api_buf_printf(b,
                       "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\" stroke=\"#ddd\"/>"
                       "<text class=\"tick-y\" x=\"%.3f\" y=\"%.3f\" text-anchor=\"end\">%s"
                       "</text>\n",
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

/* A dashed vertical marker at x with its label in row `row` (0 the nearest) above the frame, clear
 * of the data. */
void api_svg_vline(api_buf *b, const api_svg_panel *p, double x, const char *colour,
                   const char *label, int row) {
    if (!(x >= p->xmin && x <= p->xmax)) {
        return;
    }
    api_buf_printf(b,
                   "<g class=\"marker\"><line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\" "
                   "stroke=\"%s\" stroke-dasharray=\"6 4\"/><text x=\"%.3f\" y=\"%.3f\" "
                   "fill=\"%s\" text-anchor=\"middle\">",
                   api_svg_px(p, x), p->top, api_svg_px(p, x), p->top + p->height, colour,
                   api_svg_px(p, x), p->top - 6 - 16 * row, colour);
    api_svg_text(b, label);
    api_buf_puts(b, "</text></g>\n");
}

void api_svg_begin_sized(api_buf *b, const char *title, double h) {
    api_buf_printf(
        b,
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/"
        "svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" font-family=\"sans-serif\" "
        "font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"#fafafa\"/>\n"
        "<text x=\"%d\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">",
        API_SVG_W, (int)h, API_SVG_W, (int)h, API_SVG_W / 2);
    api_svg_text(b, title);
    api_buf_puts(b, "</text>\n");
}

void api_svg_begin(api_buf *b, const char *title) {
    api_svg_begin_sized(b, title, API_SVG_H);
}

void api_svg_end(api_buf *b) {
    api_buf_puts(b, "</svg>\n");
}

/* n doubles of arena memory (NULL, and the arena failed, when it ran out). */
double *api_svg_doubles(api_arena *a, size_t n) {
    return api_arena_alloc(a, (n ? n : 1) * sizeof(double));
}

const char *const api_svg_palette[5] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

/* The end of a figure: its arena freed, and how it went. */
api_render_status api_svg_finished(api_arena *a, const api_buf *out) {
    bool ok = !a->failed && !out->failed;
    api_arena_free(a);
    return ok ? API_RENDER_DONE : API_RENDER_NO_MEMORY;
}
