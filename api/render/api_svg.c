/* api_svg.c - SVG figures of every answer: plan, sweep, front, study, batch (api_svg_kit.c draws).
 */
#include "api_render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Plan: speeds against time with t_s, and the internal torques with M_F below. */
static api_render_status plan_svg(const api_plan_view *v, const api_limits *lim, api_buf *b,
                                  api_arena *a) {
    api_svg_begin(b, v->coupled ? "Synchronization (coupled model): speeds and torques"
                                : "Synchronization: speeds and torques");
    double t_s = v->coupled ? v->coupled_t_s : v->plan->t_s, target = v->target;
    size_t n = v->req->samples;
    if (n == 0) {
        api_buf_printf(b,
                       "<text x=\"400\" y=\"250\" text-anchor=\"middle\">t_s = %.6g s (no "
                       "trajectory: ask for samples to see it)</text>\n",
                       t_s);
        api_svg_end(b);
        return API_RENDER_DONE;
    }
    /* the trajectory's columns as the figure draws them: t, three speeds, two torques, M_F */
    double *t = api_svg_doubles(a, n),
           *w[3] = {api_svg_doubles(a, n), api_svg_doubles(a, n), api_svg_doubles(a, n)};
    double *trq[3] = {api_svg_doubles(a, n), api_svg_doubles(a, n), api_svg_doubles(a, n)};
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
    api_svg_panel top = {.left = 80,
                         .top = 40,
                         .width = 690,
                         .height = 180,
                         .ymin = HUGE_VAL,
                         .ymax = -HUGE_VAL,
                         .clip = 1};
    api_svg_panel bot = top;
    bot.top = 280;
    bot.clip = 2;
    top.xmin = bot.xmin = 0.0;
    top.xmax = bot.xmax = t_s * 1.04;
    for (int i = 0; i < 3; i++) {
        api_svg_range(w[i], n, &top.ymin, &top.ymax);
    }
    size_t series_n = v->coupled ? 2 : 3; /* the coupled model has no M_F profile to draw */
    for (size_t i = 0; i < series_n; i++) {
        api_svg_range(trq[i], n, &bot.ymin, &bot.ymax);
    }
    api_svg_axes(b, &top, "time t (s)", "speed (rad/s)");
    static const char *const speed_names[3] = {"speed sleeve", "speed ring", "speed gear"};
    for (int i = 0; i < 3; i++) {
        api_svg_series(b, &top, t, w[i], n, speed_names[i], api_svg_palette[i], false);
    }
    if (api_stop_requested(lim)) {
        return API_RENDER_STOPPED;
    }
    char lab[64];
    snprintf(lab, sizeof lab, "t_s = %.6g s", t_s);
    api_svg_vline(b, &top, t_s, "#000", lab, 0);
    if (target > 0) {
        snprintf(lab, sizeof lab, "target %.6g s", target);
        api_svg_vline(b, &top, target, "#ff7f0e", lab, 1);
    }
    api_svg_legend(b, &top, speed_names, api_svg_palette, 3);
    api_svg_axes(b, &bot, "time t (s)", "torque (N*m)");
    static const char *const torque_names[3] = {"M_s sleeve_ring", "M_r ring_gear", "M_F control"};
    static const char *const torque_colours[3] = {"#9467bd", "#8c564b", "#e377c2"};
    for (size_t i = 0; i < series_n; i++) {
        api_svg_series(b, &bot, t, trq[i], n, torque_names[i], torque_colours[i], false);
    }
    api_svg_vline(b, &bot, t_s, "#000", "t_s", 0);
    api_svg_legend(b, &bot, torque_names, torque_colours, series_n);
    api_svg_end(b);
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
        api_svg_begin(b, "Sweep: t_s against the parameter");
        double *ts = api_svg_doubles(a, n0);
        if (ts == NULL) {
            return;
        }
        for (size_t k = 0; k < n0; k++) {
            ts[k] = v->reason[k] == 0 ? v->t_s[k] : (double)NAN;
        }
        api_svg_panel p = api_svg_plot_area(690);
        api_svg_range(v0, n0, &p.xmin, &p.xmax);
        api_svg_range(ts, n0, &p.ymin, &p.ymax);
        api_svg_axes(b, &p, p0, "t_s (s)");
        api_svg_series(b, &p, v0, ts, n0, "t_s", api_svg_palette[0], true);
        static const char *const names[1] = {"t_s (null points: no t_s)"};
        api_svg_legend(b, &p, names, api_svg_palette, 1);
        api_svg_end(b);
        return;
    }
    api_svg_begin(b, "Sweep: t_s over two parameters");
    const double *v1 = v->values[1];
    api_svg_panel p = api_svg_plot_area(600);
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
        api_svg_range(v0, n0, &p.xmin, &p.xmax);
    }
    if (!(p.ymax > p.ymin)) {
        api_svg_range(v1, n1, &p.ymin, &p.ymax);
    }
    api_svg_axes(b, &p, p0, v->parameter[1]);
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
                           fmin(api_svg_px(&p, x0), api_svg_px(&p, x1)),
                           fmin(api_svg_py(&p, y0), api_svg_py(&p, y1)),
                           fabs(api_svg_px(&p, x1) - api_svg_px(&p, x0)),
                           fabs(api_svg_py(&p, y1) - api_svg_py(&p, y0)), colour,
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
    api_svg_end(b);
}

static void pareto_svg(const sync_pareto *sp, size_t points, api_buf *b, api_arena *a) {
    api_svg_begin(b, "Pareto front: synchronization time against comfort");
    size_t n = points;
    double *q = api_svg_doubles(a, n), *t = api_svg_doubles(a, n);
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
    api_svg_panel p = api_svg_plot_area(690);
    double xs[3] = {pq, oq, bound}, ys[2] = {pt, ot};
    api_svg_range(q, n, &p.xmin, &p.xmax);
    api_svg_range(xs, 3, &p.xmin, &p.xmax);
    api_svg_range(t, n, &p.ymin, &p.ymax);
    api_svg_range(ys, 2, &p.ymin, &p.ymax);
    p.ymax = fmin(p.ymax, 4.0 * ot); /* the front's long tail near the open end */
    api_svg_axes(b, &p, "comfort Q_c (N*m)", "t_s (s)");
    api_svg_series(b, &p, q, t, n, "front", api_svg_palette[0], false);
    api_svg_vline(b, &p, bound, "#d62728", "bound of U_F", 0);
    bool ok = sp->paper_admissible;
    api_buf_printf(b,
                   "<g class=\"marker\" data-series=\"paper optimum\"><circle cx=\"%.3f\" "
                   "cy=\"%.3f\" r=\"6\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\"/>"
                   "<text x=\"%.3f\" y=\"%.3f\" fill=\"#d62728\" text-anchor=\"end\">paper "
                   "optimum (36)%s</text></g>\n",
                   api_svg_px(&p, pq), api_svg_py(&p, pt), api_svg_px(&p, pq) - 10,
                   api_svg_py(&p, pt) - 14, ok ? "" : ": inadmissible");
    api_buf_printf(b,
                   "<g class=\"marker\" data-series=\"weighted optimum\"><circle cx=\"%.3f\" "
                   "cy=\"%.3f\" r=\"6\" fill=\"#2ca02c\"/><text x=\"%.3f\" y=\"%.3f\" "
                   "fill=\"#2ca02c\" text-anchor=\"end\">weighted optimum</text></g>\n",
                   api_svg_px(&p, oq), api_svg_py(&p, ot), api_svg_px(&p, oq) - 10,
                   api_svg_py(&p, ot) + 20);
    static const char *const names[1] = {"front (t_s against Q_c)"};
    api_svg_legend(b, &p, names, api_svg_palette, 1);
    api_svg_end(b);
}

static void batch_svg(const api_batch_row *rows, size_t n, api_buf *b, api_arena *a) {
    api_svg_begin(b, "Batch: t_s of each plan");
    double *idx = api_svg_doubles(a, n), *ts = api_svg_doubles(a, n);
    if (idx == NULL || ts == NULL) {
        api_svg_end(b);
        return;
    }
    for (size_t i = 0; i < n; i++) {
        idx[i] = (double)i;
        ts[i] = rows[i].status == 200 ? rows[i].t_s : (double)NAN;
    }
    api_svg_panel p = api_svg_plot_area(690);
    p.xmin = -0.5;
    p.xmax = (double)n - 0.5;
    p.ymin = 0.0;
    api_svg_range(ts, n, &p.ymin, &p.ymax);
    p.ymin = 0.0;
    api_svg_axes(b, &p, "plan (index in the batch)", "t_s (s)");
    api_svg_series(b, &p, idx, ts, n, "t_s", api_svg_palette[0], true);
    static const char *const names[1] = {"t_s (refused plans: none)"};
    api_svg_legend(b, &p, names, api_svg_palette, 1);
    api_svg_end(b);
}

api_render_status api_svg_plan(api_buf *out, const api_limits *lim, const api_plan_view *v) {
    api_arena a;
    api_arena_init(&a);
    api_render_status st = plan_svg(v, lim, out, &a);
    if (st != API_RENDER_DONE) {
        api_arena_free(&a);
        return st;
    }
    return api_svg_finished(&a, out);
}

api_render_status api_svg_sweep(api_buf *out, const api_limits *lim, const api_sweep_view *v) {
    api_arena a;
    api_arena_init(&a);
    sweep_svg(v, out, &a);
    (void)lim; /* one row of cells per first-axis value, at most max-sweep-points in all */
    return api_svg_finished(&a, out);
}

api_render_status api_svg_pareto(api_buf *out, const sync_pareto *p, size_t points) {
    api_arena a;
    api_arena_init(&a);
    pareto_svg(p, points, out, &a);
    return api_svg_finished(&a, out);
}

api_render_status api_svg_batch(api_buf *out, const api_batch_row *rows, size_t n) {
    api_arena a;
    api_arena_init(&a);
    batch_svg(rows, n, out, &a);
    return api_svg_finished(&a, out);
}

api_render_status api_svg_tolerance(api_buf *out, const double *t_s, size_t n, size_t bins) {
    api_arena a;
    api_arena_init(&a);
    api_svg_histogram(out, &a, t_s, n, bins, "Tolerance study: distribution of t_s", "t_s (s)",
                      "no sample synchronized", NULL);
    return api_svg_finished(&a, out);
}
