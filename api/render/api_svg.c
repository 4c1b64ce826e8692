/* api_svg.c - SVG figures of every answer, written here: axes, ticks, series, legend, heat map. */
#include "api_render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const cJSON *svg_get(const cJSON *n, const char *k) {
    return cJSON_GetObjectItemCaseSensitive(n, k);
}

/* Plan: speeds against time with t_s, and the internal torques with M_F below. */
static void plan_svg(const api_render_input *in, const cJSON *plan, const cJSON *request,
                     double scale, double target, api_buf *b, api_arena *a) {
    api_svg_begin(b, "Synchronization: speeds and torques");
    const cJSON *tr = svg_get(plan, "trajectory");
    double t_s = svg_get(plan, "t_s")->valuedouble;
    if (tr == NULL) {
        api_buf_printf(b,
                       "<text x=\"400\" y=\"250\" text-anchor=\"middle\">t_s = %.6g s (no "
                       "trajectory: ask for samples to see it)</text>\n",
                       t_s);
        api_svg_end(b);
        return;
    }
    size_t n, m;
    double *t = api_svg_numbers(svg_get(tr, "t"), a, &n);
    static const char *const bodies[3] = {"sleeve", "ring", "gear"};
    double *w[3], *trq[3];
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
        w[i] = api_svg_numbers(svg_get(svg_get(tr, "speed"), bodies[i]), a, &m);
        api_svg_range(w[i], m, &top.ymin, &top.ymax);
    }
    trq[0] = api_svg_numbers(svg_get(svg_get(tr, "torque"), "sleeve_ring"), a, &m);
    trq[1] = api_svg_numbers(svg_get(svg_get(tr, "torque"), "ring_gear"), a, &m);
    double *qc;
    api_render_loads(in, plan, request, scale, a, &trq[2], &qc, &m);
    size_t series_n = trq[2] != NULL ? 3 : 2;
    for (size_t i = 0; i < series_n; i++) {
        api_svg_range(trq[i], n, &bot.ymin, &bot.ymax);
    }
    api_svg_axes(b, &top, "time t (s)", "speed (rad/s)");
    static const char *const speed_names[3] = {"speed sleeve", "speed ring", "speed gear"};
    for (int i = 0; i < 3; i++) {
        api_svg_series(b, &top, t, w[i], n, speed_names[i], api_svg_palette[i], false);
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
    if (n == 1 && v[0] != 0.0) {
        left = right = 0.05 * fabs(v[0]);
    }
    *lo = v[i] - left;
    *hi = v[i] + right;
}

static void sweep_svg(const cJSON *ans, api_buf *b, api_arena *a) {
    const cJSON *axes_j = svg_get(ans, "axes"), *ax0 = cJSON_GetArrayItem(axes_j, 0);
    const cJSON *ax1 = cJSON_GetArrayItem(axes_j, 1);
    size_t n0, n1 = 0;
    double *v0 = api_svg_numbers(svg_get(ax0, "values"), a, &n0);
    const char *p0 = svg_get(ax0, "parameter")->valuestring;
    if (ax1 == NULL && svg_get(ans, "shift") != NULL) {
        api_svg_shift_sweep(ans, b, a); /* a sweep of shifts: its peaks and times */
        return;
    }
    if (ax1 == NULL) {
        api_svg_begin(b, "Sweep: t_s against the parameter");
        size_t n;
        double *ts = api_svg_numbers(svg_get(ans, "t_s"), a, &n);
        api_svg_panel p = api_svg_plot_area(690);
        api_svg_range(v0, n0, &p.xmin, &p.xmax);
        api_svg_range(ts, n, &p.ymin, &p.ymax);
        api_svg_axes(b, &p, p0, "t_s (s)");
        api_svg_series(b, &p, v0, ts, n, "t_s", api_svg_palette[0], true);
        static const char *const names[1] = {"t_s (null points: no t_s)"};
        api_svg_legend(b, &p, names, api_svg_palette, 1);
        api_svg_end(b);
        return;
    }
    api_svg_begin(b, "Sweep: t_s over two parameters");
    double *v1 = api_svg_numbers(svg_get(ax1, "values"), a, &n1);
    api_svg_panel p = api_svg_plot_area(600);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    const cJSON *row;
    cJSON_ArrayForEach(row, svg_get(ans, "t_s")) {
        size_t k;
        double *r = api_svg_numbers(row, a, &k);
        for (size_t j = 0; r && j < k; j++) {
            if (isfinite(r[j])) {
                lo = fmin(lo, r[j]);
                hi = fmax(hi, r[j]);
            }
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
    api_svg_axes(b, &p, p0, svg_get(ax1, "parameter")->valuestring);
    api_buf_puts(b, "<g class=\"series\" data-series=\"t_s heat map\">");
    size_t i = 0;
    cJSON_ArrayForEach(row, svg_get(ans, "t_s")) {
        size_t j = 0;
        const cJSON *x;
        cJSON_ArrayForEach(x, row) {
            char colour[8] = "#cccccc";
            if (cJSON_IsNumber(x)) {
                heat_colour(hi > lo ? (x->valuedouble - lo) / (hi - lo) : 0.5, colour);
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
                           cJSON_IsNumber(x) ? x->valuedouble : 0.0);
            j++;
        }
        i++;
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

static void pareto_svg(const cJSON *ans, api_buf *b, api_arena *a) {
    api_svg_begin(b, "Pareto front: synchronization time against comfort");
    const cJSON *f = svg_get(ans, "front");
    size_t n;
    double *q = api_svg_numbers(svg_get(f, "comfort"), a, &n),
           *t = api_svg_numbers(svg_get(f, "t_s"), a, &n);
    const cJSON *paper = svg_get(ans, "paper_optimum"), *opt = svg_get(ans, "optimum");
    const cJSON *adm = svg_get(ans, "admissible");
    double bound = svg_get(adm, "max")->valuedouble - svg_get(adm, "min_exclusive")->valuedouble;
    double pq = svg_get(paper, "comfort")->valuedouble, pt = svg_get(paper, "t_s")->valuedouble;
    double oq = svg_get(opt, "comfort")->valuedouble, ot = svg_get(opt, "t_s")->valuedouble;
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
    bool ok = cJSON_IsTrue(svg_get(paper, "admissible"));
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

static void tolerance_svg(const cJSON *ans, api_buf *b, api_arena *a) {
    /* a study of shifts: the second bump's spread, where any sample touched a dog chamfer */
    const cJSON *bump = svg_get(ans, "second_bump_peak");
    bool shift = cJSON_IsObject(bump);
    api_svg_begin(b, shift ? "Tolerance study of shifts: distribution of the second bump"
                           : "Tolerance study: distribution of t_s");
    const cJSON *s = shift ? bump : svg_get(ans, "t_s");
    if (!cJSON_IsObject(s)) {
        api_buf_puts(b, "<text x=\"400\" y=\"250\" text-anchor=\"middle\">no sample "
                        "synchronized</text>\n");
        api_svg_end(b);
        return;
    }
    size_t ne, nc;
    double *e = api_svg_numbers(svg_get(svg_get(s, "histogram"), "edges"), a, &ne);
    double *c = api_svg_numbers(svg_get(svg_get(s, "histogram"), "counts"), a, &nc);
    api_svg_panel p = api_svg_plot_area(690);
    p.ymin = p.ymax = 0.0;
    api_svg_range(e, ne, &p.xmin, &p.xmax);
    for (size_t i = 0; i < nc; i++) {
        p.ymax = fmax(p.ymax, c[i] * 1.1);
    }
    if (p.ymax <= 0) {
        p.ymax = 1;
    }
    api_svg_axes(b, &p, shift ? "second bump peak (N)" : "t_s (s)", "samples");
    api_buf_puts(b, "<g class=\"series\" data-series=\"histogram\">");
    for (size_t i = 0; i < nc && i + 1 < ne; i++) {
        api_buf_printf(b,
                       "<rect x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\" "
                       "fill=\"#1f77b4\" stroke=\"#fff\"/>",
                       api_svg_px(&p, e[i]), api_svg_py(&p, c[i]),
                       api_svg_px(&p, e[i + 1]) - api_svg_px(&p, e[i]),
                       api_svg_py(&p, 0) - api_svg_py(&p, c[i]));
    }
    api_buf_puts(b, "</g>\n");
    const cJSON *pc = svg_get(s, "percentiles");
    api_svg_vline(b, &p, svg_get(pc, "p5")->valuedouble, "#d62728", "p5", 0);
    api_svg_vline(b, &p, svg_get(pc, "p50")->valuedouble, "#000", "p50", 0);
    api_svg_vline(b, &p, svg_get(pc, "p95")->valuedouble, "#d62728", "p95", 0);
    const cJSON *prob = svg_get(ans, "bump_probability");
    if (shift && cJSON_IsNumber(prob)) {
        api_buf_printf(b,
                       "<text class=\"note\" x=\"%.1f\" y=\"%.1f\">bump probability %.3g: the "
                       "share of the shifts reaching the dogs that touched a chamfer</text>\n",
                       p.left + 10, p.top + 20, prob->valuedouble);
    }
    static const char *const names[1] = {"samples per bin"};
    api_svg_legend(b, &p, names, api_svg_palette, 1);
    api_svg_end(b);
}

static void batch_svg(const cJSON *ans, api_buf *b, api_arena *a) {
    api_svg_begin(b, "Batch: t_s of each plan");
    size_t n = (size_t)cJSON_GetArraySize(svg_get(ans, "results"));
    double *idx = api_arena_alloc(a, (n ? n : 1) * sizeof *idx);
    double *ts = api_arena_alloc(a, (n ? n : 1) * sizeof *ts);
    if (idx == NULL || ts == NULL) {
        api_svg_end(b);
        return;
    }
    size_t i = 0;
    const cJSON *r;
    cJSON_ArrayForEach(r, svg_get(ans, "results")) {
        const cJSON *t = svg_get(svg_get(r, "plan"), "t_s");
        idx[i] = (double)i;
        ts[i++] = cJSON_IsNumber(t) ? t->valuedouble : (double)NAN;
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

bool api_render_svg(const api_render_input *in, api_buf *out) {
    api_arena a;
    api_arena_init(&a);
    switch (in->ep) {
        case API_PLAN:
            plan_svg(in, in->answer, in->request, 1.0, 0.0, out, &a);
            break;
        case API_INVERSE:
            plan_svg(in, svg_get(in->answer, "plan"), in->request,
                     svg_get(in->answer, "scale")->valuedouble,
                     svg_get(svg_get(in->answer, "target"), "t_s")->valuedouble, out, &a);
            break;
        case API_SWEEP:
            sweep_svg(in->answer, out, &a);
            break;
        case API_PARETO:
            pareto_svg(in->answer, out, &a);
            break;
        case API_BATCH:
            batch_svg(in->answer, out, &a);
            break;
        case API_TOLERANCE:
            tolerance_svg(in->answer, out, &a);
            break;
        case API_SHIFT:
            api_svg_shift(in, out, &a);
            break;
    }
    bool ok = !a.failed;
    api_arena_free(&a);
    return ok;
}
