/* api_svg.c - SVG figures of every answer, written here: axes, ticks, series, legend, heat map. */
#include "api_render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define FIG_W 800
#define FIG_H 500

static const cJSON *get(const cJSON *n, const char *k) {
    return cJSON_GetObjectItemCaseSensitive(n, k);
}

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

static double px(const panel *p, double x) {
    return p->left + (x - p->xmin) / (p->xmax - p->xmin) * p->width;
}
static double py(const panel *p, double y) {
    return p->top + p->height - (y - p->ymin) / (p->ymax - p->ymin) * p->height;
}

static void text(api_buf *b, const char *s) { /* XML-escaped */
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
    double st = tick_step(p->xmin, p->xmax);
    for (double v = ceil(p->xmin / st) * st; v <= p->xmax + 1e-9 * st; v += st) {
        double x = px(p, v);
        tick_label(lab, sizeof lab, v, st);
        api_buf_printf(b,
                       "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\" stroke=\"#ddd\"/>"
                       "<text x=\"%.3f\" y=\"%.3f\" text-anchor=\"middle\">%s</text>\n",
                       x, p->top, x, p->top + p->height, x, p->top + p->height + 15, lab);
    }
    st = tick_step(p->ymin, p->ymax);
    for (double v = ceil(p->ymin / st) * st; v <= p->ymax + 1e-9 * st; v += st) {
        double y = py(p, v);
        tick_label(lab, sizeof lab, v, st);
        api_buf_printf(b,
                       "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\" stroke=\"#ddd\"/>"
                       "<text x=\"%.3f\" y=\"%.3f\" text-anchor=\"end\">%s</text>\n",
                       p->left, y, p->left + p->width, y, p->left - 6, y + 4, lab);
    }
    api_buf_printf(b, "<text x=\"%.3f\" y=\"%.3f\" text-anchor=\"middle\">", p->left + p->width / 2,
                   p->top + p->height + 33);
    text(b, xlabel);
    api_buf_printf(b,
                   "</text><text transform=\"translate(%.3f,%.3f) rotate(-90)\" "
                   "text-anchor=\"middle\">",
                   p->left - 52, p->top + p->height / 2);
    text(b, ylabel);
    api_buf_puts(b, "</text>\n</g>\n");
}

/* A series as a polyline (broken where a value is not finite), named for the legend and tests. */
static void series(api_buf *b, const panel *p, const double *x, const double *y, size_t n,
                   const char *name, const char *colour, bool dots) {
    api_buf_printf(b, "<g class=\"series\" clip-path=\"url(#clip%d)\" data-series=\"", p->clip);
    text(b, name);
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
    text(b, label);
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
        text(b, names[i]);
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
    text(b, title);
    api_buf_puts(b, "</text>\n");
}

static void end(api_buf *b) {
    api_buf_puts(b, "</svg>\n");
}

/* The numbers of a JSON array into arena memory (NaN for null); *n its length. */
static double *numbers(const cJSON *arr, api_arena *a, size_t *n) {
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

static const char *const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

/* Plan: speeds against time with t_s, and the internal torques with M_F below. */
static void plan_svg(const api_render_input *in, const cJSON *plan, const cJSON *request,
                     double scale, double target, api_buf *b, api_arena *a) {
    begin(b, "Synchronization: speeds and torques");
    const cJSON *tr = get(plan, "trajectory");
    double t_s = get(plan, "t_s")->valuedouble;
    if (tr == NULL) {
        api_buf_printf(b,
                       "<text x=\"400\" y=\"250\" text-anchor=\"middle\">t_s = %.6g s (no "
                       "trajectory: ask for samples to see it)</text>\n",
                       t_s);
        end(b);
        return;
    }
    size_t n, m;
    double *t = numbers(get(tr, "t"), a, &n);
    static const char *const bodies[3] = {"sleeve", "ring", "gear"};
    double *w[3], *trq[3];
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
        w[i] = numbers(get(get(tr, "speed"), bodies[i]), a, &m);
        range_of(w[i], m, &top.ymin, &top.ymax);
    }
    trq[0] = numbers(get(get(tr, "torque"), "sleeve_ring"), a, &m);
    trq[1] = numbers(get(get(tr, "torque"), "ring_gear"), a, &m);
    double *qc;
    api_render_loads(in, plan, request, scale, a, &trq[2], &qc, &m);
    size_t series_n = trq[2] != NULL ? 3 : 2;
    for (size_t i = 0; i < series_n; i++) {
        range_of(trq[i], n, &bot.ymin, &bot.ymax);
    }
    axes(b, &top, "time t (s)", "speed (rad/s)");
    static const char *const speed_names[3] = {"speed sleeve", "speed ring", "speed gear"};
    for (int i = 0; i < 3; i++) {
        series(b, &top, t, w[i], n, speed_names[i], palette[i], false);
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
    const cJSON *axes_j = get(ans, "axes"), *ax0 = cJSON_GetArrayItem(axes_j, 0);
    const cJSON *ax1 = cJSON_GetArrayItem(axes_j, 1);
    size_t n0, n1 = 0;
    double *v0 = numbers(get(ax0, "values"), a, &n0);
    const char *p0 = get(ax0, "parameter")->valuestring;
    if (ax1 == NULL) {
        begin(b, "Sweep: t_s against the parameter");
        size_t n;
        double *ts = numbers(get(ans, "t_s"), a, &n);
        panel p = plot_area(690);
        range_of(v0, n0, &p.xmin, &p.xmax);
        range_of(ts, n, &p.ymin, &p.ymax);
        axes(b, &p, p0, "t_s (s)");
        series(b, &p, v0, ts, n, "t_s", palette[0], true);
        static const char *const names[1] = {"t_s (null points: no t_s)"};
        legend(b, &p, names, palette, 1);
        end(b);
        return;
    }
    begin(b, "Sweep: t_s over two parameters");
    double *v1 = numbers(get(ax1, "values"), a, &n1);
    panel p = plot_area(600);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    const cJSON *row;
    cJSON_ArrayForEach(row, get(ans, "t_s")) {
        size_t k;
        double *r = numbers(row, a, &k);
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
    axes(b, &p, p0, get(ax1, "parameter")->valuestring);
    api_buf_puts(b, "<g class=\"series\" data-series=\"t_s heat map\">");
    size_t i = 0;
    cJSON_ArrayForEach(row, get(ans, "t_s")) {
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
                           fmin(px(&p, x0), px(&p, x1)), fmin(py(&p, y0), py(&p, y1)),
                           fabs(px(&p, x1) - px(&p, x0)), fabs(py(&p, y1) - py(&p, y0)), colour,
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
    end(b);
}

static void pareto_svg(const cJSON *ans, api_buf *b, api_arena *a) {
    begin(b, "Pareto front: synchronization time against comfort");
    const cJSON *f = get(ans, "front");
    size_t n;
    double *q = numbers(get(f, "comfort"), a, &n), *t = numbers(get(f, "t_s"), a, &n);
    const cJSON *paper = get(ans, "paper_optimum"), *opt = get(ans, "optimum");
    const cJSON *adm = get(ans, "admissible");
    double bound = get(adm, "max")->valuedouble - get(adm, "min_exclusive")->valuedouble;
    double pq = get(paper, "comfort")->valuedouble, pt = get(paper, "t_s")->valuedouble;
    double oq = get(opt, "comfort")->valuedouble, ot = get(opt, "t_s")->valuedouble;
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
    bool ok = cJSON_IsTrue(get(paper, "admissible"));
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

static void tolerance_svg(const cJSON *ans, api_buf *b, api_arena *a) {
    begin(b, "Tolerance study: distribution of t_s");
    const cJSON *s = get(ans, "t_s");
    if (!cJSON_IsObject(s)) {
        api_buf_puts(b, "<text x=\"400\" y=\"250\" text-anchor=\"middle\">no sample "
                        "synchronized</text>\n");
        end(b);
        return;
    }
    size_t ne, nc;
    double *e = numbers(get(get(s, "histogram"), "edges"), a, &ne);
    double *c = numbers(get(get(s, "histogram"), "counts"), a, &nc);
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
    const cJSON *pc = get(s, "percentiles");
    vline(b, &p, get(pc, "p5")->valuedouble, "#d62728", "p5", 0);
    vline(b, &p, get(pc, "p50")->valuedouble, "#000", "p50", 0);
    vline(b, &p, get(pc, "p95")->valuedouble, "#d62728", "p95", 0);
    static const char *const names[1] = {"samples per bin"};
    legend(b, &p, names, palette, 1);
    end(b);
}

static void batch_svg(const cJSON *ans, api_buf *b, api_arena *a) {
    begin(b, "Batch: t_s of each plan");
    size_t n = (size_t)cJSON_GetArraySize(get(ans, "results"));
    double *idx = api_arena_alloc(a, (n ? n : 1) * sizeof *idx);
    double *ts = api_arena_alloc(a, (n ? n : 1) * sizeof *ts);
    if (idx == NULL || ts == NULL) {
        end(b);
        return;
    }
    size_t i = 0;
    const cJSON *r;
    cJSON_ArrayForEach(r, get(ans, "results")) {
        const cJSON *t = get(get(r, "plan"), "t_s");
        idx[i] = (double)i;
        ts[i++] = cJSON_IsNumber(t) ? t->valuedouble : (double)NAN;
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

bool api_render_svg(const api_render_input *in, api_buf *out) {
    api_arena a;
    api_arena_init(&a);
    switch (in->ep) {
        case API_PLAN:
            plan_svg(in, in->answer, in->request, 1.0, 0.0, out, &a);
            break;
        case API_INVERSE:
            plan_svg(in, get(in->answer, "plan"), in->request,
                     get(in->answer, "scale")->valuedouble,
                     get(get(in->answer, "target"), "t_s")->valuedouble, out, &a);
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
            break;
    }
    bool ok = !a.failed;
    api_arena_free(&a);
    return ok;
}
