/* api_render_optimize_front.c - a Pareto front of two objectives as CSV rows and as a figure. */
#include "api_render.h"
#include "api_svg_parts.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A figure's unit as the forms spell units: "-" for a ratio, m² for m^2. */
static const char *unit_text(const char *unit, char *out, size_t size) {
    if (strcmp(unit, "1") == 0) {
        return "-";
    }
    const char *sq = strstr(unit, "^2");
    if (sq == NULL) {
        return unit;
    }
    snprintf(out, size, "%.*s\u00b2%s", (int)(sq - unit), unit, sq + 2);
    return out;
}

static void field_double(api_buf *b, double v) {
    if (isfinite(v)) {
        char t[API_DOUBLE_MAX];
        api_buf_put(b, t, api_format_double(v, t));
    }
}

static api_render_status csv(api_buf *b, const api_front_view *v) {
    char head[160], u[2][32];
    api_buf_puts(b, "point");
    for (int o = 0; o < 2; o++) {
        snprintf(head, sizeof head, "%s (%s)", v->name[o], unit_text(v->unit[o], u[o], 32));
        api_buf_putc(b, ',');
        api_csv_text(b, head);
    }
    snprintf(head, sizeof head, "level_%s (%s)", v->name[1], unit_text(v->unit[1], u[1], 32));
    api_buf_putc(b, ',');
    api_csv_text(b, head);
    api_buf_puts(b, ",feasible");
    for (size_t j = 0; j < v->n_var; j++) {
        char label[160];
        api_buf_putc(b, ',');
        api_csv_text(b, api_unit_label(v->var[j], label, sizeof label));
    }
    api_buf_puts(b, ",active\r\n");
    for (size_t k = 0; k < v->n; k++) {
        api_buf_printf(b, "%zu,", k);
        field_double(b, v->f[k][0]);
        api_buf_putc(b, ',');
        field_double(b, v->f[k][1]);
        api_buf_putc(b, ',');
        field_double(b, v->level[k]);
        api_buf_puts(b, v->feasible[k] ? ",true" : ",false");
        for (size_t j = 0; j < v->n_var; j++) {
            api_buf_putc(b, ',');
            field_double(b, v->x[k][j]);
        }
        char act[SYNC_OPT_MAX_CONSTRAINTS * 48 + 8] = "";
        size_t len = 0;
        for (size_t i = 0; i <= v->m; i++) {
            if (v->active[k] & (1u << i)) {
                int w = snprintf(act + len, sizeof act - len, "%s%s", len ? ";" : "",
                                 i == v->m ? "level" : v->con[i]);
                len += w > 0 && (size_t)w < sizeof act - len ? (size_t)w : 0;
            }
        }
        api_buf_putc(b, ',');
        api_csv_text(b, act);
        api_buf_puts(b, "\r\n");
    }
    return b->failed ? API_RENDER_NO_MEMORY : API_RENDER_DONE;
}

/* A mark at (x, y) in data: a dot (an end), a ring (the request's design). */
static void mark(api_buf *b, const api_svg_panel *p, double x, double y, const char *series,
                 const char *colour, bool dot) {
    if (!(isfinite(x) && isfinite(y))) {
        return;
    }
    api_buf_puts(b, "<g class=\"marker\" clip-path=\"url(#clip0)\" data-series=\"");
    api_svg_text(b, series);
    api_buf_printf(b,
                   "\"><circle cx=\"%.3f\" cy=\"%.3f\" r=\"6\" fill=\"%s\" stroke=\"%s\" "
                   "stroke-width=\"2\"/></g>\n",
                   api_svg_px(p, x), api_svg_py(p, y), dot ? colour : "none", colour);
}

static api_render_status svg(api_buf *b, const api_front_view *v) {
    char title[200], u[2][32], label[2][160];
    snprintf(title, sizeof title, "Pareto front: %s against %s (%zu point%s)", v->name[1],
             v->name[0], v->n, v->n == 1 ? "" : "s");
    api_svg_begin(b, title);
    for (int o = 0; o < 2; o++) {
        snprintf(label[o], sizeof label[o], "%s (%s)", v->name[o],
                 unit_text(v->unit[o], u[o], sizeof u[o]));
    }
    const double right = 190.0; /* the legend's column */
    double warn_h = api_svg_warnings_height(v->warnings, API_SVG_W - 20);
    if (warn_h > 0) {
        api_svg_warnings(b, 10, 34, API_SVG_W - 20, v->warnings);
    }
    api_svg_panel p = api_svg_plot_area(API_SVG_W - 110 - right - 20);
    p.left = 110; /* room for tick labels of small figures (0.0036 m²) beside the axis title */
    p.top += warn_h;
    p.height = fmax(120.0, p.height - warn_h);
    double xs[API_MAX_OPTIMIZE_FRONT_POINTS + 3], ys[API_MAX_OPTIMIZE_FRONT_POINTS + 3];
    for (size_t k = 0; k < v->n; k++) {
        xs[k] = v->f[k][0];
        ys[k] = v->f[k][1];
    }
    double ex[3] = {v->end[0][0], v->end[1][0], v->has_before ? v->before[0] : (double)NAN};
    double ey[3] = {v->end[0][1], v->end[1][1], v->has_before ? v->before[1] : (double)NAN};
    api_svg_range(xs, v->n, &p.xmin, &p.xmax);
    api_svg_range(ex, 3, &p.xmin, &p.xmax);
    api_svg_range(ys, v->n, &p.ymin, &p.ymax);
    api_svg_range(ey, 3, &p.ymin, &p.ymax);
    api_svg_axes(b, &p, label[0], ""); /* the y title further out: long tick labels */
    api_buf_printf(b,
                   "<text class=\"axis-title\" transform=\"translate(%.3f,%.3f) rotate(-90)\" "
                   "text-anchor=\"middle\">",
                   p.left - 72, p.top + p.height / 2);
    api_svg_text(b, label[1]);
    api_buf_puts(b, "</text>\n");
    api_svg_series(b, &p, xs, ys, v->n, "front", api_svg_palette[0], true);
    char end_name[2][120];
    for (int o = 0; o < 2; o++) {
        snprintf(end_name[o], sizeof end_name[o], "end: least %s", v->name[o]);
    }
    mark(b, &p, v->end[0][0], v->end[0][1], end_name[0], api_svg_palette[1], true);
    mark(b, &p, v->end[1][0], v->end[1][1], end_name[1], api_svg_palette[2], true);
    if (v->has_before) {
        mark(b, &p, v->before[0], v->before[1], "the request's design", "#333", false);
    }
    api_legend_entry e[4] = {{"front", api_svg_palette[0], API_SWATCH_LINE},
                             {end_name[0], api_svg_palette[1], API_SWATCH_DOT},
                             {end_name[1], api_svg_palette[2], API_SWATCH_DOT},
                             {"the request's design", "#333", API_SWATCH_RING}};
    double x = p.left + p.width + 14;
    double h = api_svg_legend_box(b, x, p.top, API_SVG_W - x - 6, e, v->has_before ? 4 : 3);
    char note[200];
    snprintf(note, sizeof note,
             "each point: the least %s with %s at most its level; the CSV and JSON list each "
             "point's design",
             v->name[0], v->name[1]);
    api_svg_note(b, x, p.top + h + 10, API_SVG_W - x - 6, note);
    api_svg_end(b);
    return b->failed ? API_RENDER_NO_MEMORY : API_RENDER_DONE;
}

api_render_status api_render_front(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_front_view *v) {
    if (fmt == API_FORMAT_BUNDLE) {
        API_RENDER_BUNDLE(out, svg(&part, v), csv(&part, v));
    }
    (void)lim; /* at most 64 rows of at most 8 variables: no checkpoint needed */
    return fmt == API_FORMAT_CSV ? csv(out, v) : svg(out, v);
}
