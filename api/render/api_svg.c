/* api_svg.c - SVG figures of plans, sweeps, Pareto fronts, tolerance studies and batches. */
#include "api_svg_parts.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define FIG_W 800

typedef api_svg_panel panel; /* with x_counts, y_counts for this file's axes */

/* The plot area of a one-panel figure, width px wide, its ranges empty (api_svg_range widens them).
 */
static panel plot_area(double width) {
    return (panel){.left = 80,
                   .top = 76, /* room above for three rows of marker labels */
                   .width = width,
                   .height = 364,
                   .xmin = HUGE_VAL,
                   .xmax = -HUGE_VAL,
                   .ymin = HUGE_VAL,
                   .ymax = -HUGE_VAL};
}

/* A legend right of the panel, outside its data: name and colour of each series (lines). */
static void legend(api_buf *b, const panel *p, const char *const *names, const char *const *colours,
                   size_t n) {
    api_legend_entry e[8];
    n = n < 8 ? n : 8;
    for (size_t i = 0; i < n; i++) {
        e[i] = (api_legend_entry){names[i], colours[i], API_SWATCH_LINE};
    }
    double x = p->left + p->width + 14;
    api_svg_legend_box(b, x, p->top, FIG_W - x - 6, e, n);
}

/* One panel of a plan figure: its series drawn, their legend right of it, t_s marked. */
typedef struct {
    const char *ylabel;
    size_t n;           /* series */
    const double *y[3]; /* each c.n values */
    const char *names[3], *colours[3];
    bool from_zero; /* the axis starts at 0 (a safety against its clash line 1) */
} plan_panel;

static void plan_panel_draw(api_buf *b, panel *p, const plan_panel *pp, const double *t, size_t n,
                            double t_s, double target) {
    for (size_t i = 0; i < pp->n; i++) {
        api_svg_range(pp->y[i], n, &p->ymin, &p->ymax);
    }
    if (pp->from_zero) {
        p->ymin = 0.0;
    }
    api_svg_axes(b, p, "time t (s)", pp->ylabel);
    for (size_t i = 0; i < pp->n; i++) {
        api_svg_series(b, p, t, pp->y[i], n, pp->names[i], pp->colours[i], false);
    }
    char lab[64];
    snprintf(lab, sizeof lab, "t_s = %.6g s", t_s);
    api_svg_vline(b, p, t_s, "#000", lab, 0);
    if (target > 0) {
        snprintf(lab, sizeof lab, "target %.6g s", target);
        api_svg_vline(b, p, target, "#b35900", lab, 1);
    }
    legend(b, p, pp->names, pp->colours, pp->n);
}

#define PLAN_PANEL_H   130.0
#define PLAN_PANEL_GAP 84.0 /* x labels below a panel, marker labels above the next */

/* Plan: speeds with t_s; the loads M_F, M_v, M_d; the internal torques M_s, M_r on their own
 * axis; with an actuation the slip power and the blocking safety; warnings written above. */
static api_render_status plan_svg(const api_plan_view *v, const api_limits *lim, api_buf *b,
                                  api_arena *a) {
    double t_s = v->plan == NULL ? v->coupled_t_s : v->plan->t_s, target = v->target;
    api_plan_columns c;
    api_render_status st = api_plan_columns_of(v, lim, a, &c);
    if (st != API_RENDER_DONE) {
        return st;
    }
    api_buf warn;
    api_buf_init(&warn);
    api_plan_warnings_of(&warn, v);
    const sync_design *d = v->design;
    bool blocking = d != NULL && d->has_blocker && d->has_safety;

    plan_panel pp[5] = {
        {"speed (rad/s)",
         3,
         {c.w[0], c.w[1], c.w[2]},
         {"speed sleeve", "speed ring", "speed gear"},
         {api_svg_palette[0], api_svg_palette[1], api_svg_palette[2]},
         false},
        {"load torque (N\u00b7m)",
         3,
         {c.mf, c.mv, c.md},
         {"M_F control", "M_v vehicle", "M_d drag"},
         {"#e377c2", "#17becf", "#7f7f7f"},
         false},
        {"internal torque (N\u00b7m)",
         2,
         {c.ms, c.mr},
         {"M_s sleeve_ring", v->plan == NULL ? "M_r ring_gear (cone)" : "M_r ring_gear"},
         {"#9467bd", "#8c564b"},
         false},
        {"slip power (W)", 1, {c.power}, {"slip power"}, {"#d62728"}, false},
        {"safety S (-)",
         2,
         {c.safety, c.clash},
         {"blocking safety S = M_F/T_i", "S = 1: the sleeve clashes below"},
         {"#2ca02c", "#b00020"},
         true}};
    if (v->plan == NULL) { /* the coupled model has no M_F profile: its cone torque is M_r */
        pp[1] =
            (plan_panel){"load torque (N\u00b7m)", 2,    {c.mv, c.md}, {"M_v vehicle", "M_d drag"},
                         {"#17becf", "#7f7f7f"},   false};
    }
    size_t panels = c.n == 0 ? 0 : d == NULL ? 3 : blocking ? 5 : 4;
    double wh = api_svg_warnings_height(warn.data, FIG_W - 40);
    double top = 36 + wh + (c.resolved || c.n == 0 ? 20 : 0);
    double height = top + (double)panels * (PLAN_PANEL_H + PLAN_PANEL_GAP) + (c.n ? 0 : 20);
    api_svg_begin_sized(b,
                        v->plan == NULL ? "Synchronization (coupled model): speeds and torques"
                                        : "Synchronization: speeds and torques",
                        height);
    api_svg_warnings(b, 20, 34, FIG_W - 40, warn.data);
    b->failed |= warn.failed;
    api_buf_free(&warn);
    if (c.resolved || c.n == 0) {
        char note[160];
        snprintf(note, sizeof note,
                 c.n ? "t_s = %.6g s; the request asked for no samples: drawn at %d instants "
                       "resolved from the plan"
                     : "t_s = %.6g s; no trajectory to draw: the coupled model draws the samples "
                       "it was asked for (%d: none)",
                 t_s, c.n ? API_FIGURE_SAMPLES : 0);
        api_svg_note(b, 80, 34 + wh, FIG_W - 100, note);
    }
    for (size_t k = 0; k < panels; k++) {
        if (api_stop_requested(lim)) {
            return API_RENDER_STOPPED;
        }
        panel p = {.left = 80,
                   .top = top + PLAN_PANEL_GAP - 40 + (double)k * (PLAN_PANEL_H + PLAN_PANEL_GAP),
                   .width = 520,
                   .height = PLAN_PANEL_H,
                   .xmin = 0.0,
                   .xmax = t_s * 1.04,
                   .ymin = HUGE_VAL,
                   .ymax = -HUGE_VAL,
                   .clip = (int)k + 1};
        plan_panel_draw(b, &p, &pp[k], c.t, c.n, t_s, target);
    }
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
        panel p = plot_area(520);
        api_svg_range(v0, n0, &p.xmin, &p.xmax);
        api_svg_range(ts, n0, &p.ymin, &p.ymax);
        char x_name[API_UNIT_LABEL_BYTES];
        api_svg_axes(b, &p, api_unit_label(p0, x_name, sizeof x_name), "t_s (s)");
        api_svg_series(b, &p, v0, ts, n0, "t_s", api_svg_palette[0], true);
        static const char *const names[1] = {"t_s (null points: no t_s)"};
        legend(b, &p, names, api_svg_palette, 1);
        api_svg_end(b);
        return;
    }
    api_svg_begin(b, "Sweep: t_s over two parameters");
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
    /* all values of an axis equal: cells of no width; give the axis the width api_svg_range gives
     * one value, so that each cell has a size and every coordinate a number */
    if (!(p.xmax > p.xmin)) {
        api_svg_range(v0, n0, &p.xmin, &p.xmax);
    }
    if (!(p.ymax > p.ymin)) {
        api_svg_range(v1, n1, &p.ymin, &p.ymax);
    }
    char x_name[API_UNIT_LABEL_BYTES], y_name[API_UNIT_LABEL_BYTES];
    api_svg_axes(b, &p, api_unit_label(p0, x_name, sizeof x_name),
                 api_unit_label(v->parameter[1], y_name, sizeof y_name));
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
    panel p = plot_area(520);
    double xs[3] = {pq, oq, bound}, ys[2] = {pt, ot};
    api_svg_range(q, n, &p.xmin, &p.xmax);
    api_svg_range(xs, 3, &p.xmin, &p.xmax);
    api_svg_range(t, n, &p.ymin, &p.ymax);
    api_svg_range(ys, 2, &p.ymin, &p.ymax);
    p.ymax = fmin(p.ymax, 4.0 * ot); /* the front's long tail near the open end */
    size_t above = 0;
    for (size_t k = 0; k < n; k++) {
        above += t[k] > p.ymax;
    }
    api_svg_axes(b, &p, "comfort Q_c (N\u00b7m)", "t_s (s)");
    api_svg_series(b, &p, q, t, n, "front", api_svg_palette[0], false);
    api_svg_vline(b, &p, bound, "#d62728", "bound of U_F", 0);
    bool ok = sp->paper_admissible;
    /* the optima as marks in the data, named in the legend outside it */
    api_buf_printf(b,
                   "<g class=\"marker\" data-series=\"paper optimum\" clip-path=\"url(#clip0)\">"
                   "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"6\" fill=\"none\" stroke=\"#d62728\" "
                   "stroke-width=\"2\"/></g>\n<g class=\"marker\" data-series=\"weighted "
                   "optimum\" clip-path=\"url(#clip0)\"><circle cx=\"%.3f\" cy=\"%.3f\" r=\"6\" "
                   "fill=\"#2ca02c\"/></g>\n",
                   api_svg_px(&p, pq), api_svg_py(&p, pt), api_svg_px(&p, oq), api_svg_py(&p, ot));
    const api_legend_entry e[4] = {{"front (t_s against Q_c)", api_svg_palette[0], API_SWATCH_LINE},
                                   {ok ? "paper optimum (36)" : "paper optimum (36): inadmissible",
                                    "#d62728", API_SWATCH_RING},
                                   {"weighted optimum", "#2ca02c", API_SWATCH_DOT},
                                   {"bound of U_F", "#d62728", API_SWATCH_DASH}};
    double x = p.left + p.width + 14, h = api_svg_legend_box(b, x, p.top, FIG_W - x - 6, e, 4);
    if (above > 0) { /* what the axes leave out, said */
        char note[256];
        snprintf(note, sizeof note,
                 "%zu of %zu front points lie above t_s = %.4g s (the front's open end, "
                 "towards the bound of U_F), outside the axes; the CSV and JSON list them all",
                 above, n, p.ymax);
        api_svg_note(b, x, p.top + h + 10, FIG_W - x - 6, note);
    }
    api_svg_end(b);
}

void api_svg_histogram(api_buf *b, api_arena *a, const double *x, size_t n, size_t bins,
                       const api_svg_histogram_text *txt) {
    api_svg_begin(b, txt->title);
    /* as the JSON's summary: the samples that have a value, sorted, and their histogram */
    double *sorted = api_svg_doubles(a, n), *e = api_svg_doubles(a, bins + 1),
           *c = api_svg_doubles(a, bins);
    size_t *counts = api_arena_alloc(a, (bins ? bins : 1) * sizeof *counts), m = 0;
    if (sorted == NULL || e == NULL || c == NULL || counts == NULL) {
        return;
    }
    for (size_t i = 0; i < n; i++) {
        if (!isnan(x[i])) {
            sorted[m++] = x[i];
        }
    }
    if (m == 0) {
        api_buf_puts(b, "<text x=\"400\" y=\"250\" text-anchor=\"middle\">");
        api_svg_text(b, txt->empty);
        api_buf_puts(b, "</text>\n");
        api_svg_end(b);
        return;
    }
    sync_summary s;
    sync_summarize(sorted, m, &s);
    sync_histogram(sorted, m, bins, e, counts);
    size_t ne = bins + 1, nc = bins;
    for (size_t i = 0; i < nc; i++) {
        c[i] = (double)counts[i];
    }
    panel p = plot_area(520);
    p.ymin = p.ymax = 0.0;
    api_svg_range(e, ne, &p.xmin, &p.xmax);
    for (size_t i = 0; i < nc; i++) {
        p.ymax = fmax(p.ymax, c[i] * 1.1);
    }
    if (p.ymax <= 0) {
        p.ymax = 1;
    }
    p.y_counts = true;
    api_svg_axes(b, &p, txt->xlabel, "samples per bin");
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
    api_svg_vline(b, &p, s.p5, "#8b0016", "p5", 0); /* rows apart: the three can lie close */
    api_svg_vline(b, &p, s.p50, "#000", "p50", 1);
    api_svg_vline(b, &p, s.p95, "#8b0016", "p95", 2);
    const api_legend_entry keys[3] = {{"samples per bin", "#1f77b4", API_SWATCH_BAR},
                                      {"p50 (median)", "#000", API_SWATCH_DASH},
                                      {"p5, p95", "#8b0016", API_SWATCH_DASH}};
    double lx = p.left + p.width + 14,
           h = api_svg_legend_box(b, lx, p.top, FIG_W - lx - 6, keys, 3);
    char note[200];
    snprintf(note, sizeof note, "%zu of %zu samples %s; %zu %s", m, n, txt->have, n - m, txt->lack);
    h += 10 + api_svg_note(b, lx, p.top + h + 10, FIG_W - lx - 6, note);
    if (txt->note != NULL) {
        api_svg_note(b, lx, p.top + h + 10, FIG_W - lx - 6, txt->note);
    }
    api_svg_end(b);
}

static void batch_svg(const api_batch_row *rows, size_t n, api_buf *b, api_arena *a) {
    api_svg_begin(b, "Batch: t_s of each plan");
    double *ts = api_svg_doubles(a, n);
    if (ts == NULL) {
        api_svg_end(b);
        return;
    }
    size_t refused = 0;
    for (size_t i = 0; i < n; i++) {
        ts[i] = rows[i].status == 200 ? rows[i].t_s : (double)NAN;
        refused += rows[i].status != 200;
    }
    panel p = plot_area(520);
    p.xmin = -0.5;
    p.xmax = (double)n - 0.5;
    p.x_counts = true;
    p.ymin = 0.0;
    api_svg_range(ts, n, &p.ymin, &p.ymax);
    p.ymin = 0.0;
    api_svg_axes(b, &p, "plan (index in the batch)", "t_s (s)");
    /* each plan a point of its own: plans are not a series in time */
    api_buf_puts(b, "<g class=\"series\" clip-path=\"url(#clip0)\" data-series=\"t_s\">");
    for (size_t i = 0; i < n; i++) {
        if (isfinite(ts[i])) {
            api_buf_printf(b, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"4\" fill=\"%s\"/>",
                           api_svg_px(&p, (double)i), api_svg_py(&p, ts[i]), api_svg_palette[0]);
        }
    }
    api_buf_puts(b, "</g>\n<g class=\"series\" data-series=\"refused\">");
    api_buf msg;
    api_buf_init(&msg);
    api_buf_puts(&msg, refused ? "refused:" : "refused: none");
    for (size_t i = 0; i < n; i++) {
        if (rows[i].status == 200) {
            continue;
        }
        double x = api_svg_px(&p, (double)i), y = api_svg_py(&p, 0.0) - 8;
        api_buf_printf(b,
                       "<path d=\"M%.3f %.3fl8 8m0 -8l-8 8\" stroke=\"#b00020\" "
                       "stroke-width=\"2\"><title>plan %zu: %d %s</title></path>",
                       x - 4, y - 4, i, rows[i].status, rows[i].type);
        const char *slash = strrchr(rows[i].type, '/');
        if (msg.len < 160) {
            api_buf_printf(&msg, "%s plan %zu (%d %s)", msg.len > 9 ? "," : "", i, rows[i].status,
                           slash ? slash + 1 : rows[i].type);
        }
    }
    api_buf_puts(b, "</g>\n");
    const api_legend_entry e[2] = {{"t_s of a solved plan", api_svg_palette[0], API_SWATCH_DOT},
                                   {msg.data ? msg.data : "refused", "#b00020", API_SWATCH_CROSS}};
    double x = p.left + p.width + 14;
    api_svg_legend_box(b, x, p.top, FIG_W - x - 6, e, 2);
    b->failed |= msg.failed;
    api_buf_free(&msg);
    api_svg_end(b);
}

/* The end of a figure: its arena freed, and how it went. */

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
    const api_svg_histogram_text txt = {
        "Tolerance study: distribution of t_s", "t_s (s)", "no sample synchronized", "synchronized",
        "failed (no t_s: see the CSV)",         NULL};
    api_svg_histogram(out, &a, t_s, n, bins, &txt);
    return api_svg_finished(&a, out);
}
