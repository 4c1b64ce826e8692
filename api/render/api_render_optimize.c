/* api_render_optimize.c - an optimisation's answer as CSV rows and as a figure of its use. */
#include "api_render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void field_double(api_buf *b, double v) {
    if (isfinite(v)) {
        char t[API_DOUBLE_MAX];
        api_buf_put(b, t, api_format_double(v, t));
    }
}

/* What a row uses: a variable its place in [lower, upper], a constraint its value over its
 * bound (1 on the bound; a bound of 0 by the value itself). */
static double use_of(const api_optimize_row *r, bool variable, double value) {
    if (variable) {
        return r->upper > r->lower ? (value - r->lower) / (r->upper - r->lower) : 0.5;
    }
    return r->bound != 0.0 ? value / r->bound : value;
}

static void csv_row(api_buf *b, const char *kind, const api_optimize_row *r, bool variable) {
    char name[160];
    if (variable) {
        snprintf(name, sizeof name, "%s", r->name);
    } else {
        snprintf(name, sizeof name, "%s (%s) %s", r->name, r->unit, r->at_most ? "max" : "min");
    }
    api_csv_text(b, kind);
    api_buf_putc(b, ',');
    api_csv_text(b, name);
    double f[8] = {r->value,
                   r->before,
                   variable ? r->lower : (double)NAN,
                   variable ? r->upper : (double)NAN,
                   variable ? (double)NAN : r->bound,
                   use_of(r, variable, r->value),
                   r->multiplier};
    for (int k = 0; k < 7; k++) {
        api_buf_putc(b, ',');
        field_double(b, f[k]);
    }
    api_buf_puts(b, r->active ? ",true\r\n" : ",false\r\n");
}

static api_render_status csv(api_buf *b, const api_optimize_view *v) {
    api_buf_puts(b, "kind,name (unit),value (row unit),before (row unit),min (row unit),max (row "
                    "unit),bound (row unit),use (-),multiplier (objective unit per row unit),"
                    "active\r\n");
    char name[96];
    snprintf(name, sizeof name, "%s (%s)", v->objective, v->unit);
    api_buf_puts(b, "objective,");
    api_csv_text(b, name);
    api_buf_putc(b, ',');
    field_double(b, v->value);
    api_buf_putc(b, ',');
    field_double(b, v->before);
    api_buf_puts(b, ",,,,,,\r\n");
    for (size_t j = 0; j < v->n; j++) {
        csv_row(b, "variable", &v->var[j], true);
    }
    for (size_t i = 0; i < v->m; i++) {
        csv_row(b, "constraint", &v->con[i], false);
    }
    return b->failed ? API_RENDER_NO_MEMORY : API_RENDER_DONE;
}

#define FIG_W   800
#define FIG_H   500
#define LEFT    300.0
#define WIDTH   440.0
#define TOP     70.0
#define HEIGHT  380.0
#define USE_MAX 1.5 /* the axis runs 0 .. 1.5 of the range or the bound */

static double x_of(double use) {
    double u = isfinite(use) ? fmin(USE_MAX, fmax(0.0, use)) : 0.0;
    return LEFT + u / USE_MAX * WIDTH;
}

/* One row of the figure: its bar (after), its ring (before), its label. */
static void svg_row(api_buf *b, const api_optimize_row *r, bool variable, double y, double h) {
    double after = use_of(r, variable, r->value), before = use_of(r, variable, r->before);
    const char *colour = r->active ? "#d62728" : variable ? "#1f77b4" : "#2ca02c";
    api_buf_printf(b, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"/>",
                   LEFT, y + 0.2 * h, x_of(after) - LEFT, 0.6 * h, colour);
    if (isfinite(before)) {
        api_buf_printf(b,
                       "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"none\" stroke=\"#333\" "
                       "stroke-width=\"1.5\"/>",
                       x_of(before), y + 0.5 * h);
    }
    char label[200];
    if (variable) {
        snprintf(label, sizeof label, "%s = %.6g", r->name, r->value);
    } else {
        bool unitless = strcmp(r->unit, "1") == 0; /* a ratio: no unit after it */
        snprintf(label, sizeof label, "%s = %.6g%s%s (%s %.6g)", r->name, r->value,
                 unitless ? "" : " ", unitless ? "" : r->unit, r->at_most ? "max" : "min",
                 r->bound);
    }
    api_buf_printf(b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">", LEFT - 6.0,
                   y + 0.5 * h + 4.0);
    api_svg_text(b, label);
    api_buf_puts(b, r->active ? " [active]</text>\n" : "</text>\n");
}

static api_render_status svg(api_buf *b, const api_optimize_view *v) {
    api_buf_printf(b,
                   "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/"
                   "2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" "
                   "font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%%\" "
                   "height=\"100%%\" fill=\"#fafafa\"/>\n<text x=\"%d\" y=\"22\" "
                   "text-anchor=\"middle\" font-size=\"15\">",
                   FIG_W, FIG_H, FIG_W, FIG_H, FIG_W / 2);
    char title[200];
    snprintf(title, sizeof title, "Optimum: %s = %.6g %s (before %.6g)", v->objective, v->value,
             v->unit, v->before);
    api_svg_text(b, title);
    api_buf_puts(b, "</text>\n");
    api_buf_printf(b,
                   "<g data-left=\"%.0f\" data-top=\"%.0f\" data-width=\"%.0f\" "
                   "data-height=\"%.0f\" data-x-min=\"0\" data-x-max=\"%g\" data-y-min=\"0\" "
                   "data-y-max=\"%zu\">\n",
                   LEFT, TOP, WIDTH, HEIGHT, USE_MAX, v->n + v->m);
    for (int k = 0; k <= 6; k++) { /* ticks at 0, 0.25 .. 1.5 */
        double u = 0.25 * k, x = x_of(u);
        api_buf_printf(b,
                       "<line x1=\"%.1f\" y1=\"%.0f\" x2=\"%.1f\" y2=\"%.0f\" stroke=\"%s\"/>"
                       "<text x=\"%.1f\" y=\"%.0f\" text-anchor=\"middle\">%g</text>\n",
                       x, TOP, x, TOP + HEIGHT, k == 4 ? "#000" : "#ddd", x, TOP + HEIGHT + 16.0,
                       u);
    }
    api_buf_printf(b,
                   "<text x=\"%.0f\" y=\"%.0f\" text-anchor=\"middle\">use (-): a variable's "
                   "place in [min, max], a constraint's value / bound (1 = on the bound)</text>\n",
                   LEFT + WIDTH / 2.0, TOP + HEIGHT + 34.0);
    size_t rows = v->n + v->m;
    double h = rows > 0 ? HEIGHT / (double)rows : HEIGHT;
    api_buf_puts(b, "<g data-series=\"variables\">\n");
    for (size_t j = 0; j < v->n; j++) {
        svg_row(b, &v->var[j], true, TOP + h * (double)j, h);
    }
    api_buf_puts(b, "</g>\n<g data-series=\"constraints\">\n");
    for (size_t i = 0; i < v->m; i++) {
        svg_row(b, &v->con[i], false, TOP + h * (double)(v->n + i), h);
    }
    api_buf_puts(b, "</g>\n</g>\n");
    api_buf_printf(b, "<g data-series=\"legend\"><rect x=\"560\" y=\"34\" width=\"10\" "
                      "height=\"10\" fill=\"#1f77b4\"/><text x=\"574\" y=\"43\">variable</text>"
                      "<rect x=\"630\" y=\"34\" width=\"10\" height=\"10\" fill=\"#2ca02c\"/>"
                      "<text x=\"644\" y=\"43\">constraint</text><rect x=\"710\" y=\"34\" "
                      "width=\"10\" height=\"10\" fill=\"#d62728\"/><text x=\"724\" y=\"43\">"
                      "active</text><circle cx=\"90\" cy=\"39\" r=\"4\" fill=\"none\" "
                      "stroke=\"#333\"/><text x=\"98\" y=\"43\">before</text></g>\n</svg>\n");
    return b->failed ? API_RENDER_NO_MEMORY : API_RENDER_DONE;
}

api_render_status api_render_optimize(api_buf *out, api_format fmt, const api_limits *lim,
                                      const api_optimize_view *v) {
    if (fmt == API_FORMAT_BUNDLE) {
        API_RENDER_BUNDLE(out, svg(&part, v), csv(&part, v));
    }
    (void)lim; /* a row per variable and constraint: at most 25 rows, no checkpoint needed */
    return fmt == API_FORMAT_CSV ? csv(out, v) : svg(out, v);
}
