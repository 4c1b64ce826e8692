/* api_svg.c - SVG figures of every answer, written here: axes, ticks, series, legend, heat map. */
#include "api_render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define FIG_W 800
#define FIG_H 500

/* A plot area: its pixels and the data range they show. */
typedef struct {
    double left, top, width, height;
    double xmin, xmax, ymin, ymax;
    int clip; /* the id of its clipPath: series stay inside the frame */
} panel;

/* The plot area of a one-panel figure, width px wide, its ranges empty (range_of widens them). */
static panel plot_area(double width) {
    return (panel){.left = 80,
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
static double px(const panel *p, double x) {
    return p->left + to_pixels(x, p->xmin, p->xmax, p->width);
}
static double py(const panel *p, double y) {
    return p->top + p->height - to_pixels(y, p->ymin, p->ymax, p->height);
}

/* A range with room around the data (and some width when the data is one value). */
static void range_of(const double *v, size_t n, double *lo, double *hi) {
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
 * cannot stall a loop), repeats dropped.
 */
static size_t ticks(double lo, double hi, double v[TICKS_MAX]) {
    double st = tick_step(lo, hi), first = ceil(lo / st) * st;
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

static void tick_label(char *out, size_t n, double v, double step) {
    if (fabs(v) < step * 1e-9) {
        v = 0.0;
    }
    snprintf(out, n, "%.*g", (int)fmax(1.0, 1.0 + ceil(log10(fmax(fabs(v), step) / step))) + 1, v);
}

/* The frame, ticks at round numbers with labels, axis titles; the panel's mapping as data-*. */
static void axes(api_buf *b, const panel *p, const char *xlabel, const char *ylabel) {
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
    size_t nt = ticks(p->xmin, p->xmax, tv);
    for (size_t k = 0; k < nt; k++) {
        double v = tv[k], x = px(p, v);
        tick_label(lab, sizeof lab, v, st);
        api_buf_printf(b,
                       "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\" stroke=\"#ddd\"/>"
                       "<text x=\"%.3f\" y=\"%.3f\" text-anchor=\"middle\">%s</text>\n",
                       x, p->top, x, p->top + p->height, x, p->top + p->height + 15, lab);
    }
    st = tick_step(p->ymin, p->ymax);
    nt = ticks(p->ymin, p->ymax, tv);
    for (size_t k = 0; k < nt; k++) {
        double v = tv[k], y = py(p, v);
        tick_label(lab, sizeof lab, v, st);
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
static void series(api_buf *b, const panel *p, const double *x, const double *y, size_t n,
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
        api_buf_printf(b, "%.3f,%.3f ", px(p, x[i]), py(p, y[i]));
    }
    if (open) {
        api_buf_puts(b, "\"/>");
    }
    for (size_t i = 0; dots && i < n; i++) {
        if (isfinite(x[i]) && isfinite(y[i])) {
            api_buf_printf(b, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"2.5\" fill=\"%s\"/>",
                           px(p, x[i]), py(p, y[i]), colour);
        }
    }
    api_buf_puts(b, "</g>\n");
}

/* A dashed vertical marker at x with its label in row `row` (0 the lowest) of the frame's foot. */
static void vline(api_buf *b, const panel *p, double x, const char *colour, const char *label,
                  int row) {
    if (!(x >= p->xmin && x <= p->xmax)) {
        return;
    }
    /* the label left of the line, low in the frame, clear of the legend in the top right */
    api_buf_printf(b,
                   "<g class=\"marker\"><line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\" "
                   "stroke=\"%s\" stroke-dasharray=\"6 4\"/><text x=\"%.3f\" y=\"%.3f\" "
                   "fill=\"%s\" text-anchor=\"end\">",
                   px(p, x), p->top, px(p, x), p->top + p->height, colour, px(p, x) - 4,
                   p->top + p->height - 8 - 16 * row, colour);
    api_svg_text(b, label);
    api_buf_puts(b, "</text></g>\n");
}

/* A legend in the panel's top right: name and colour of each series. */
static void legend(api_buf *b, const panel *p, const char *const *names, const char *const *colours,
                   size_t n) {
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

static void begin(api_buf *b, const char *title) {
    api_buf_printf(
        b,
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/"
        "svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" font-family=\"sans-serif\" "
        "font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"#fafafa\"/>\n"
        "<text x=\"%d\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">",
        FIG_W, FIG_H, FIG_W, FIG_H, FIG_W / 2);
    api_svg_text(b, title);
    api_buf_puts(b, "</text>\n");
}

static void end(api_buf *b) {
    api_buf_puts(b, "</svg>\n");
}

/* n doubles of arena memory (NULL, and the arena failed, when it ran out). */
static double *doubles(api_arena *a, size_t n) {
    return api_arena_alloc(a, (n ? n : 1) * sizeof(double));
}

static const char *const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

/* Plan: speeds against time with t_s, and the internal torques with M_F below. */
static api_render_status plan_svg(const api_plan_view *v, const api_limits *lim, api_buf *b,
                                  api_arena *a) {
    begin(b, v->coupled ? "Synchronization (coupled model): speeds and torques"
                        : "Synchronization: speeds and torques");
    double t_s = v->coupled ? v->coupled_t_s : v->plan->t_s, target = v->target;
    size_t n = v->req->samples;
    if (n == 0) {
        api_buf_printf(b,
                       "<text x=\"400\" y=\"250\" text-anchor=\"middle\">t_s = %.6g s (no "
                       "trajectory: ask for samples to see it)</text>\n",
                       t_s);
        end(b);
        return API_RENDER_DONE;
    }
    /* the trajectory's columns as the figure draws them: t, three speeds, two torques, M_F */
    double *t = doubles(a, n), *w[3] = {doubles(a, n), doubles(a, n), doubles(a, n)};
    double *trq[3] = {doubles(a, n), doubles(a, n), doubles(a, n)};
    if (a->failed) {
        return API_RENDER_NO_MEMORY;
    }
    double rows[API_TRAJECTORY_BLOCK * API_TRAJECTORY_COLUMNS];
    for (size_t k = 0; v->coupled != NULL && k < n; k++) { /* the ring turns with the sleeve */
        const double *r = v->coupled + k * SYNC_COLUMNS;
        t[k] = r[SYNC_COL_T];
        w[0][k] = w[1][k] = r[SYNC_COL_OMEGA_1];
        w[2][k] = r[SYNC_COL_OMEGA_3];
        trq[0][k] = r[SYNC_COL_TORQUE_SR];
        trq[1][k] = r[SYNC_COL_CONE_TORQUE]; /* M_r is the cone's own torque M_c */
    }
    for (size_t start = 0; v->coupled == NULL && start < n; start += API_TRAJECTORY_BLOCK) {
        if (start > 0 && start % 1024 == 0 && api_stop_requested(lim)) {
            return API_RENDER_STOPPED;
        }
        size_t m = n - start < API_TRAJECTORY_BLOCK ? n - start : API_TRAJECTORY_BLOCK;
        api_trajectory_rows(v->plan, n, start, m, rows);
        for (size_t i = 0; i < m; i++) {
            const double *r = rows + i * API_TRAJECTORY_COLUMNS;
            size_t k = start + i;
            double qc;
            t[k] = r[0];
            for (int q = 0; q < 3; q++) {
                w[q][k] = r[4 + q];
            }
            trq[0][k] = r[7];
            trq[1][k] = r[8];
            api_render_loads_at(v->req, r[0], &trq[2][k], &qc);
        }
    }
    panel top = {.left = 80,
                 .top = 40,
                 .width = 690,
                 .height = 180,
                 .ymin = HUGE_VAL,
                 .ymax = -HUGE_VAL,
                 .clip = 1};
    panel bot = top;
    bot.top = 280;
    bot.clip = 2;
    top.xmin = bot.xmin = 0.0;
    top.xmax = bot.xmax = t_s * 1.04;
    for (int i = 0; i < 3; i++) {
        range_of(w[i], n, &top.ymin, &top.ymax);
    }
    size_t series_n = v->coupled ? 2 : 3; /* the coupled model has no M_F profile to draw */
    for (size_t i = 0; i < series_n; i++) {
        range_of(trq[i], n, &bot.ymin, &bot.ymax);
    }
    axes(b, &top, "time t (s)", "speed (rad/s)");
    static const char *const speed_names[3] = {"speed sleeve", "speed ring", "speed gear"};
    for (int i = 0; i < 3; i++) {
        series(b, &top, t, w[i], n, speed_names[i], palette[i], false);
    }
    if (api_stop_requested(lim)) {
        return API_RENDER_STOPPED;
    }
    char lab[64];
    snprintf(lab, sizeof lab, "t_s = %.6g s", t_s);
    vline(b, &top, t_s, "#000", lab, 0);
    if (target > 0) {
        snprintf(lab, sizeof lab, "target %.6g s", target);
        vline(b, &top, target, "#ff7f0e", lab, 1);
    }
    legend(b, &top, speed_names, palette, 3);
    axes(b, &bot, "time t (s)", "torque (N*m)");
    static const char *const torque_names[3] = {"M_s sleeve_ring", "M_r ring_gear", "M_F control"};
    static const char *const torque_colours[3] = {"#9467bd", "#8c564b", "#e377c2"};
    for (size_t i = 0; i < series_n; i++) {
        series(b, &bot, t, trq[i], n, torque_names[i], torque_colours[i], false);
    }
    vline(b, &bot, t_s, "#000", "t_s", 0);
    legend(b, &bot, torque_names, torque_colours, series_n);
    end(b);
    return API_RENDER_DONE;
}

/* A colour of the heat map's scale for u in [0, 1] (dark blue to yellow). */
static void heat_colour(double u, char out[8]) {
    static const double stops[5][3] = {
        {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
    u = fmin(1.0, fmax(0.0, u)) * 4.0;
    int k = (int)fmin(3.0, floor(u));
    double f = u - k;
    int rgb[3];
    for (int i = 0; i < 3; i++) {
        rgb[i] = (int)lround(stops[k][i] + f * (stops[k + 1][i] - stops[k][i]));
    }
    snprintf(out, 8, "#%02x%02x%02x", rgb[0] & 255, rgb[1] & 255, rgb[2] & 255);
}

/* The edges of cell i of a grid of values: halfway to each neighbour, the ends as far out. */
static void cell_edges(const double *v, size_t n, size_t i, double *lo, double *hi) {
    double left = i > 0 ? 0.5 * (v[i] - v[i - 1]) : (n > 1 ? 0.5 * (v[1] - v[0]) : 0.5);
    double right = i + 1 < n ? 0.5 * (v[i + 1] - v[i]) : (n > 1 ? 0.5 * (v[i] - v[i - 1]) : 0.5);
    if ((n == 1 && v[0] != 0.0) || !(left > 0.0 || right > 0.0)) { /* one value, or repeats */
        left = right = v[i] != 0.0 ? 0.05 * fabs(v[i]) : 0.5;
    }
    *lo = v[i] - left;
    *hi = v[i] + right;
}

static void sweep_svg(const api_sweep_view *v, api_buf *b, api_arena *a) {
    size_t n0 = v->count[0], n1 = v->n_axes == 2 ? v->count[1] : 0;
    const double *v0 = v->values[0];
    const char *p0 = v->parameter[0];
    if (v->n_axes == 1) {
        begin(b, "Sweep: t_s against the parameter");
        double *ts = doubles(a, n0);
        if (ts == NULL) {
            return;
        }
        for (size_t k = 0; k < n0; k++) {
            ts[k] = v->reason[k] == 0 ? v->t_s[k] : (double)NAN;
        }
        panel p = plot_area(690);
        range_of(v0, n0, &p.xmin, &p.xmax);
        range_of(ts, n0, &p.ymin, &p.ymax);
        axes(b, &p, p0, "t_s (s)");
        series(b, &p, v0, ts, n0, "t_s", palette[0], true);
        static const char *const names[1] = {"t_s (null points: no t_s)"};
        legend(b, &p, names, palette, 1);
        end(b);
        return;
    }
    begin(b, "Sweep: t_s over two parameters");
    const double *v1 = v->values[1];
    panel p = plot_area(600);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t k = 0; k < n0 * n1; k++) {
        if (v->reason[k] == 0 && isfinite(v->t_s[k])) {
            lo = fmin(lo, v->t_s[k]);
            hi = fmax(hi, v->t_s[k]);
        }
    }
    /* cells tile the plot: edges halfway between neighbouring values */
    double dummy;
    cell_edges(v0, n0, 0, &p.xmin, &dummy);
    cell_edges(v0, n0, n0 - 1, &dummy, &p.xmax);
    cell_edges(v1, n1, 0, &p.ymin, &dummy);
    cell_edges(v1, n1, n1 - 1, &dummy, &p.ymax);
    if (p.xmin > p.xmax) { /* values given in falling order */
        double t = p.xmin;
        p.xmin = p.xmax, p.xmax = t;
    }
    if (p.ymin > p.ymax) {
        double t = p.ymin;
        p.ymin = p.ymax, p.ymax = t;
    }
    /* all values of an axis equal: cells of no width; give the axis the width range_of gives one
     * value, so that each cell has a size and every coordinate a number */
    if (!(p.xmax > p.xmin)) {
        range_of(v0, n0, &p.xmin, &p.xmax);
    }
    if (!(p.ymax > p.ymin)) {
        range_of(v1, n1, &p.ymin, &p.ymax);
    }
    axes(b, &p, p0, v->parameter[1]);
    api_buf_puts(b, "<g class=\"series\" data-series=\"t_s heat map\">");
    for (size_t i = 0; i < n0; i++) {
        for (size_t j = 0; j < n1; j++) {
            size_t k = i * n1 + j;
            bool has = v->reason[k] == 0;
            char colour[8] = "#cccccc";
            if (has) {
                heat_colour(hi > lo ? (v->t_s[k] - lo) / (hi - lo) : 0.5, colour);
            }
            double x0, x1, y0, y1;
            cell_edges(v0, n0, i, &x0, &x1);
            cell_edges(v1, n1, j, &y0, &y1);
            api_buf_printf(b,
                           "<rect x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\" "
                           "fill=\"%s\"><title>%.6g s</title></rect>",
                           fmin(px(&p, x0), px(&p, x1)), fmin(py(&p, y0), py(&p, y1)),
                           fabs(px(&p, x1) - px(&p, x0)), fabs(py(&p, y1) - py(&p, y0)), colour,
                           has ? v->t_s[k] : 0.0);
        }
    }
    api_buf_puts(b, "</g>\n<g class=\"colour-scale\">");
    for (int k = 0; k < 50; k++) {
        char colour[8];
        heat_colour(k / 49.0, colour);
        api_buf_printf(b, "<rect x=\"710\" y=\"%.2f\" width=\"20\" height=\"8\" fill=\"%s\"/>",
                       440.0 - 7.8 * (k + 1), colour);
    }
    api_buf_printf(b,
                   "<text x=\"740\" y=\"440\">%.4g s</text><text x=\"740\" y=\"60\">%.4g s</text>"
                   "<text x=\"705\" y=\"45\">t_s (grey: none)</text></g>\n",
                   lo, hi);
    end(b);
}

static void pareto_svg(const sync_pareto *sp, size_t points, api_buf *b, api_arena *a) {
    begin(b, "Pareto front: synchronization time against comfort");
    size_t n = points;
    double *q = doubles(a, n), *t = doubles(a, n);
    if (q == NULL || t == NULL) {
        return;
    }
    for (size_t k = 0; k < n; k++) {
        double c;
        sync_pareto_front_point(sp, k, points, &c, &t[k], &q[k]);
    }
    double bound = sp->control_max - sp->load;
    double pq = sp->paper_comfort, pt = sp->paper_t_s;
    double oq = sp->optimum_comfort, ot = sp->optimum_t_s;
    panel p = plot_area(690);
    double xs[3] = {pq, oq, bound}, ys[2] = {pt, ot};
    range_of(q, n, &p.xmin, &p.xmax);
    range_of(xs, 3, &p.xmin, &p.xmax);
    range_of(t, n, &p.ymin, &p.ymax);
    range_of(ys, 2, &p.ymin, &p.ymax);
    p.ymax = fmin(p.ymax, 4.0 * ot); /* the front's long tail near the open end */
    axes(b, &p, "comfort Q_c (N*m)", "t_s (s)");
    series(b, &p, q, t, n, "front", palette[0], false);
    vline(b, &p, bound, "#d62728", "bound of U_F", 0);
    bool ok = sp->paper_admissible;
    api_buf_printf(b,
                   "<g class=\"marker\" data-series=\"paper optimum\"><circle cx=\"%.3f\" "
                   "cy=\"%.3f\" r=\"6\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\"/>"
                   "<text x=\"%.3f\" y=\"%.3f\" fill=\"#d62728\" text-anchor=\"end\">paper "
                   "optimum (36)%s</text></g>\n",
                   px(&p, pq), py(&p, pt), px(&p, pq) - 10, py(&p, pt) - 14,
                   ok ? "" : ": inadmissible");
    api_buf_printf(b,
                   "<g class=\"marker\" data-series=\"weighted optimum\"><circle cx=\"%.3f\" "
                   "cy=\"%.3f\" r=\"6\" fill=\"#2ca02c\"/><text x=\"%.3f\" y=\"%.3f\" "
                   "fill=\"#2ca02c\" text-anchor=\"end\">weighted optimum</text></g>\n",
                   px(&p, oq), py(&p, ot), px(&p, oq) - 10, py(&p, ot) + 20);
    static const char *const names[1] = {"front (t_s against Q_c)"};
    legend(b, &p, names, palette, 1);
    end(b);
}

static void tolerance_svg(const double *t_s, size_t n, size_t bins, api_buf *b, api_arena *a) {
    begin(b, "Tolerance study: distribution of t_s");
    /* the JSON's t_s summary: the samples that have one, sorted, and their histogram */
    double *sorted = doubles(a, n), *e = doubles(a, bins + 1), *c = doubles(a, bins);
    size_t *counts = api_arena_alloc(a, (bins ? bins : 1) * sizeof *counts), m = 0;
    if (sorted == NULL || e == NULL || c == NULL || counts == NULL) {
        return;
    }
    for (size_t i = 0; i < n; i++) {
        if (!isnan(t_s[i])) {
            sorted[m++] = t_s[i];
        }
    }
    if (m == 0) {
        api_buf_puts(b, "<text x=\"400\" y=\"250\" text-anchor=\"middle\">no sample "
                        "synchronized</text>\n");
        end(b);
        return;
    }
    sync_summary s;
    sync_summarize(sorted, m, &s);
    sync_histogram(sorted, m, bins, e, counts);
    size_t ne = bins + 1, nc = bins;
    for (size_t i = 0; i < nc; i++) {
        c[i] = (double)counts[i];
    }
    panel p = plot_area(690);
    p.ymin = p.ymax = 0.0;
    range_of(e, ne, &p.xmin, &p.xmax);
    for (size_t i = 0; i < nc; i++) {
        p.ymax = fmax(p.ymax, c[i] * 1.1);
    }
    if (p.ymax <= 0) {
        p.ymax = 1;
    }
    axes(b, &p, "t_s (s)", "samples");
    api_buf_puts(b, "<g class=\"series\" data-series=\"histogram\">");
    for (size_t i = 0; i < nc && i + 1 < ne; i++) {
        api_buf_printf(b,
                       "<rect x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\" "
                       "fill=\"#1f77b4\" stroke=\"#fff\"/>",
                       px(&p, e[i]), py(&p, c[i]), px(&p, e[i + 1]) - px(&p, e[i]),
                       py(&p, 0) - py(&p, c[i]));
    }
    api_buf_puts(b, "</g>\n");
    vline(b, &p, s.p5, "#d62728", "p5", 0);
    vline(b, &p, s.p50, "#000", "p50", 0);
    vline(b, &p, s.p95, "#d62728", "p95", 0);
    static const char *const names[1] = {"samples per bin"};
    legend(b, &p, names, palette, 1);
    end(b);
}

static void batch_svg(const api_batch_row *rows, size_t n, api_buf *b, api_arena *a) {
    begin(b, "Batch: t_s of each plan");
    double *idx = doubles(a, n), *ts = doubles(a, n);
    if (idx == NULL || ts == NULL) {
        end(b);
        return;
    }
    for (size_t i = 0; i < n; i++) {
        idx[i] = (double)i;
        ts[i] = rows[i].status == 200 ? rows[i].t_s : (double)NAN;
    }
    panel p = plot_area(690);
    p.xmin = -0.5;
    p.xmax = (double)n - 0.5;
    p.ymin = 0.0;
    range_of(ts, n, &p.ymin, &p.ymax);
    p.ymin = 0.0;
    axes(b, &p, "plan (index in the batch)", "t_s (s)");
    series(b, &p, idx, ts, n, "t_s", palette[0], true);
    static const char *const names[1] = {"t_s (refused plans: none)"};
    legend(b, &p, names, palette, 1);
    end(b);
}

/* The end of a figure: its arena freed, and how it went. */
static api_render_status finished(api_arena *a, const api_buf *out) {
    bool ok = !a->failed && !out->failed;
    api_arena_free(a);
    return ok ? API_RENDER_DONE : API_RENDER_NO_MEMORY;
}

api_render_status api_svg_plan(api_buf *out, const api_limits *lim, const api_plan_view *v) {
    api_arena a;
    api_arena_init(&a);
    api_render_status st = plan_svg(v, lim, out, &a);
    if (st != API_RENDER_DONE) {
        api_arena_free(&a);
        return st;
    }
    return finished(&a, out);
}

api_render_status api_svg_sweep(api_buf *out, const api_limits *lim, const api_sweep_view *v) {
    api_arena a;
    api_arena_init(&a);
    sweep_svg(v, out, &a);
    (void)lim; /* one row of cells per first-axis value, at most max-sweep-points in all */
    return finished(&a, out);
}

api_render_status api_svg_pareto(api_buf *out, const sync_pareto *p, size_t points) {
    api_arena a;
    api_arena_init(&a);
    pareto_svg(p, points, out, &a);
    return finished(&a, out);
}

api_render_status api_svg_batch(api_buf *out, const api_batch_row *rows, size_t n) {
    api_arena a;
    api_arena_init(&a);
    batch_svg(rows, n, out, &a);
    return finished(&a, out);
}

api_render_status api_svg_tolerance(api_buf *out, const double *t_s, size_t n, size_t bins) {
    api_arena a;
    api_arena_init(&a);
    tolerance_svg(t_s, n, bins, out, &a);
    return finished(&a, out);
}
