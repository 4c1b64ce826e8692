/* api_render_shift.c - a shift's force-travel curve with its phases (SVG), and its rows (CSV). */
#include "api_svg_parts.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---- CSV: one row per trajectory instant -------------------------------------------------- */

#define SHIFT_COLUMNS 11

static api_render_status shift_csv(api_buf *b, const api_limits *lim, const api_shift_view *v) {
    static const char *const cols[SHIFT_COLUMNS] = {"phase",
                                                    "t (s)",
                                                    "x (m)",
                                                    "v (m/s)",
                                                    "force_sleeve (N)",
                                                    "force_lever (N)",
                                                    "force_contact (N)",
                                                    "speed_sleeve (rad/s)",
                                                    "speed_ring (rad/s)",
                                                    "speed_gear (rad/s)",
                                                    "ring_angle (rad)"};
    for (size_t i = 0; i < SHIFT_COLUMNS; i++) {
        api_buf_puts(b, i ? "," : "");
        api_buf_puts(b, cols[i]);
    }
    api_buf_puts(b, "\r\n");
    const sync_shift_trace *tr = v->tr;
    if (tr == NULL) {
        return b->failed ? API_RENDER_NO_MEMORY : API_RENDER_DONE; /* samples 0: the header */
    }
    const double *col[SHIFT_COLUMNS - 1] = {tr->t,      tr->x,         tr->v,        tr->force,
                                            tr->lever,  tr->contact,   tr->w_sleeve, tr->w_ring,
                                            tr->w_gear, tr->ring_angle};
    for (size_t i = 0; i < tr->n; i++) {
        if (i > 0 && i % 1024 == 0 && api_stop_requested(lim)) {
            return API_RENDER_STOPPED;
        }
        api_buf_printf(b, "%d", tr->phase[i] + 1);
        for (int j = 0; j < SHIFT_COLUMNS - 1; j++) {
            api_buf_putc(b, ',');
            if (col[j] != NULL) { /* as the JSON prints it */
                char t[API_DOUBLE_MAX];
                api_buf_put(b, t, api_format_double(col[j][i], t));
            }
        }
        api_buf_puts(b, "\r\n");
    }
    return b->failed ? API_RENDER_NO_MEMORY : API_RENDER_DONE;
}

/* ---- SVG: the force-travel curve with the phases on it ------------------------------------ */

static const char *const phase_short[SYNC_PHASES] = {"1 free travel", "2 presync",  "3 blocking",
                                                     "4 unblocking",  "5 free fly", "6 second bump",
                                                     "7 engagement"};

/* Bands of the phases along the travel (mm), numbered, alternately shaded; phase 3 (which
 * stands at one position) a line. */
static void phase_bands(api_buf *b, const api_svg_panel *p, const sync_shift_result *r) {
    api_buf_puts(b, "<g class=\"phases\" data-series=\"phases\">");
    int k = 0;
    for (int ph = 0; ph < SYNC_PHASES; ph++) {
        const sync_shift_phase_result *q = &r->phase[ph];
        if (!q->reached) {
            continue;
        }
        int n = ph + 1;
        double a = api_svg_px(p, 1e3 * q->x0), z = api_svg_px(p, 1e3 * q->x1);
        if (z - a < 0.5) { /* the sleeve stands: a line */
            api_buf_printf(b,
                           "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\" stroke=\"#999\" "
                           "stroke-width=\"6\" stroke-opacity=\"0.25\" data-phase=\"%d\"/>",
                           a, p->top, a, p->top + p->height, n);
        } else {
            api_buf_printf(b,
                           "<rect x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\" "
                           "fill=\"%s\" data-phase=\"%d\"/>",
                           a, p->top, z - a, p->height, k % 2 ? "#eef3f8" : "#f8f4ea", n);
        }
        api_buf_printf(b,
                       "<text x=\"%.3f\" y=\"%.3f\" text-anchor=\"middle\" font-size=\"11\" "
                       "fill=\"#555\">%d</text>",
                       0.5 * (a + z), p->top + 13 + 11 * (k % 2), n);
        k++;
    }
    api_buf_puts(b, "</g>\n");
}

/* A legend in one row at (x, y): a line of each series' colour and its name. */
static void legend_row(api_buf *b, double x, double y, const char *const *names,
                       const char *const *colours, size_t n) {
    api_buf_puts(b, "<g class=\"legend\">");
    for (size_t i = 0; i < n; i++) {
        api_buf_printf(b,
                       "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                       "stroke-width=\"3\"/><text x=\"%.1f\" y=\"%.1f\">",
                       x, y - 4, x + 22, y - 4, colours[i], x + 28, y);
        api_svg_text(b, names[i]);
        api_buf_puts(b, "</text>");
        x += 28 + 7.0 * (double)strlen(names[i]) + 24;
    }
    api_buf_puts(b, "</g>\n");
}

/* A marked point (a peak): a ring on the data; its label is in the row above the plot. */
static void mark(api_buf *b, const api_svg_panel *p, double x, double y, const char *colour,
                 const char *series) {
    api_buf_printf(b,
                   "<g class=\"marker\" data-series=\"%s\"><circle cx=\"%.3f\" cy=\"%.3f\" r=\"5\" "
                   "fill=\"none\" stroke=\"%s\" stroke-width=\"2\"/></g>\n",
                   series, api_svg_px(p, x), api_svg_py(p, y), colour);
}

/* The labels of the marks, in one row at (x, y) outside the plots: each with its symbol (a
 * ring for a point, a dash for a line) in its colour. */
typedef struct {
    char text[96];
    const char *colour;
    bool ring;
} mark_label;
static void mark_labels(api_buf *b, double x, double y, const mark_label *e, size_t n) {
    api_buf_puts(b, "<g class=\"legend\" data-role=\"marks\">");
    for (size_t i = 0; i < n; i++) {
        if (e[i].ring) {
            api_buf_printf(b,
                           "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"none\" stroke=\"%s\" "
                           "stroke-width=\"2\"/>",
                           x + 6, y - 4, e[i].colour);
        } else {
            api_buf_printf(b,
                           "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                           "stroke-width=\"2\" stroke-dasharray=\"6 4\"/>",
                           x, y - 4, x + 14, y - 4, e[i].colour);
        }
        api_buf_printf(b, "<text x=\"%.1f\" y=\"%.1f\" fill=\"%s\">", x + 20, y, e[i].colour);
        api_svg_text(b, e[i].text);
        api_buf_puts(b, "</text>");
        x += 20 + 7.0 * (double)strlen(e[i].text) + 24;
    }
    api_buf_puts(b, "</g>\n");
}

/* The lower panel: the three speeds over time, the phases' starts marked. */
static void speeds_panel(api_buf *b, api_svg_panel *p, const sync_shift_trace *tr,
                         const sync_shift_result *r) {
    static const char *const names[3] = {"speed sleeve", "speed ring", "speed gear"};
    const double *w[3] = {tr->w_sleeve, tr->w_ring, tr->w_gear};
    size_t n = tr->n;
    api_svg_range(tr->t, n, &p->xmin, &p->xmax);
    for (int i = 0; i < 3; i++) {
        api_svg_range(w[i], n, &p->ymin, &p->ymax);
    }
    api_svg_axes(b, p, "time t (s)", "speed (rad/s)");
    for (int i = 0; i < 3; i++) {
        api_svg_series(b, p, tr->t, w[i], n, names[i], api_svg_palette[i], false);
    }
    static const int marked[2] = {SYNC_PHASE_UNBLOCKING, SYNC_PHASE_ENGAGEMENT};
    for (int i = 0; i < 2; i++) { /* the start of the end game and the engagement */
        if (r->phase[marked[i]].reached) {
            char lab[16];
            snprintf(lab, sizeof lab, "%d", marked[i] + 1);
            api_svg_vline(b, p, r->phase[marked[i]].t0, "#777", lab, 0);
        }
    }
    legend_row(b, p->left, p->top - 22, names, api_svg_palette, 3); /* above the marks' row */
}

/* The bump probability of a distribution: the touching share of the positions that reached the
 * dogs (NaN when none did), as the JSON's. */
static double bump_probability(const api_bump_distribution *d) {
    size_t reached = 0, touched = 0;
    for (size_t i = 0; i < d->n; i++) {
        reached += d->state[i] <= API_BUMP_STALL;
        touched += d->state[i] == API_BUMP_CONTACT || d->state[i] == API_BUMP_STALL;
    }
    return reached > 0 ? (double)touched / (double)reached : (double)NAN;
}

/* The lower panel of a distribution: the second bump's peak over the dogs' position. */
static void distribution_panel(api_buf *b, api_svg_panel *p, const api_bump_distribution *d,
                               api_arena *a) {
    size_t n = d->n;
    double *y = api_svg_doubles(a, n);
    if (y == NULL) {
        return;
    }
    for (size_t i = 0; i < n; i++) {
        y[i] = d->state[i] <= API_BUMP_STALL ? d->peak[i] : (double)NAN;
    }
    api_svg_range(d->position, n, &p->xmin, &p->xmax);
    p->ymin = 0.0;
    api_svg_range(y, n, &p->ymin, &p->ymax);
    p->ymin = 0.0;
    api_svg_axes(b, p, "dog position psi (rad)", "second bump (N)");
    api_svg_series(b, p, d->position, y, n, "second bump over the position", api_svg_palette[1],
                   true);
    char lab[96];
    double prob = bump_probability(d);
    snprintf(lab, sizeof lab, "bump probability %.3g", isnan(prob) ? 0.0 : prob);
    const char *names[1] = {lab};
    const char *colours[1] = {api_svg_palette[1]};
    legend_row(b, p->left, p->top - 22, names, colours, 1);
}

static const char *outcome_name(sync_shift_outcome o) {
    return o == SYNC_SHIFT_ENGAGED ? "engaged" : o == SYNC_SHIFT_CLASH ? "clash" : "not_engaged";
}

/* The upper panel's marks: the peaks (rings) and where a clash stops the shift (a dashed line),
 * their labels in e[0 .. return). */
static size_t peaks_and_clash(api_buf *b, const api_svg_panel *top, const sync_shift_result *r,
                              mark_label e[3]) {
    size_t n = 0;
    if (r->has_plan) {
        e[n] = (mark_label){.colour = "#000", .ring = true};
        snprintf(e[n++].text, sizeof e[0].text, "sync peak %.4g N", r->sync_peak);
        mark(b, top, 1e3 * r->phase[SYNC_PHASE_BLOCKING].x0, r->sync_peak, "#000",
             "sync force peak");
    }
    if (r->phase[SYNC_PHASE_SECOND_BUMP].reached && r->bump_contact) {
        e[n] = (mark_label){.colour = "#d62728", .ring = true};
        snprintf(e[n++].text, sizeof e[0].text, "second bump %.4g N", r->bump_peak);
        mark(b, top, 1e3 * r->phase[SYNC_PHASE_SECOND_BUMP].peak_x, r->bump_peak, "#d62728",
             "second bump peak");
    }
    if (r->outcome == SYNC_SHIFT_CLASH) {
        const sync_shift_phase_result *q = r->phase[SYNC_PHASE_BLOCKING].reached
                                               ? &r->phase[SYNC_PHASE_BLOCKING]
                                               : &r->phase[SYNC_PHASE_PRESYNC];
        double x = api_svg_px(top, 1e3 * q->x1);
        api_buf_printf(b,
                       "<g class=\"marker\" data-series=\"clash\"><line x1=\"%.3f\" y1=\"%.3f\" "
                       "x2=\"%.3f\" y2=\"%.3f\" stroke=\"#b00020\" stroke-width=\"2\" "
                       "stroke-dasharray=\"6 4\"/></g>\n",
                       x, top->top, x, top->top + top->height);
        e[n] = (mark_label){.colour = "#b00020", .ring = false};
        snprintf(e[n++].text, sizeof e[0].text, "clash (%s): the shift stops here",
                 r->clash_cause == SYNC_CLASH_SAFETY ? "blocking safety below 1"
                                                     : "ring not indexed");
    }
    return n;
}

/*
 * The shift: its warnings on top, coloured by severity as every figure's; the force against the
 * travel over the phases' bands, the marks' labels and the legend above it; the phases' names;
 * the speeds (or the second bump over the dogs' position) below. No label inside a plot.
 */
static void shift_svg(api_buf *b, const api_shift_view *v, api_arena *a) {
    const sync_shift_result *r = v->r;
    const sync_shift_trace *tr = v->tr;
    char title[128];
    snprintf(title, sizeof title, "Shift: force against sleeve travel (%s, %.4g s)",
             outcome_name(r->outcome), r->shift_time);
    api_buf warn;
    api_buf_init(&warn);
    warn.plain = true;
    bool first = true;
    api_shift_warnings(&warn, &first, v->req, r);
    double wh = api_svg_warnings_height(warn.data, API_SVG_W - 40);
    double head = 34 + (wh > 0 ? wh + 4 : 0); /* where the plots' rows begin */
    bool drawn = tr != NULL && tr->n > 0;
    double dy = head - 34 + (drawn ? 34 : 0); /* the warnings and the marks' row push all down */
    api_svg_begin_sized(b, title, API_SVG_H + dy + (drawn ? 16 : 0));
    api_svg_warnings(b, 20, 34, API_SVG_W - 40, warn.data);
    b->failed |= warn.failed;
    api_buf_free(&warn);
    if (!drawn) {
        api_buf_printf(b,
                       "<text x=\"400\" y=\"%.1f\" text-anchor=\"middle\">no trajectory: ask "
                       "for shift.samples to see the force against the travel</text>\n",
                       250 + dy);
        api_svg_end(b);
        return;
    }
    size_t n = tr->n;
    double *x = api_svg_doubles(a, n);
    if (x == NULL) {
        return;
    }
    double lowest = HUGE_VAL;
    for (size_t i = 0; i < n; i++) {
        x[i] = 1e3 * tr->x[i]; /* mm, as designers read a travel */
        lowest = fmin(lowest, fmin(tr->contact[i], tr->force[i]));
    }
    api_svg_panel top = {.left = 80,
                         .top = 50 + dy,
                         .width = 690,
                         .height = 220,
                         .clip = 1,
                         .xmin = 0.0,
                         .xmax = -HUGE_VAL,
                         .ymin = 0.0,
                         .ymax = -HUGE_VAL};
    api_svg_range(x, n, &top.xmin, &top.xmax);
    api_svg_range(tr->contact, n, &top.ymin, &top.ymax);
    api_svg_range(tr->force, n, &top.ymin, &top.ymax);
    double all = 1e3 * v->req->shift->spec.travel; /* the whole travel, where a shift stopped */
    api_svg_range(&all, 1, &top.xmin, &top.xmax);
    top.xmin = 0.0;
    top.ymin = lowest >= 0.0 ? 0.0 : top.ymin;
    top.ymax *= 1.12; /* room for the phase numbers */
    api_svg_axes(b, &top, "sleeve travel x (mm)", "force at the sleeve (N)");
    phase_bands(b, &top, r);
    api_svg_series(b, &top, x, tr->force, n, "force at the sleeve (actuator)", api_svg_palette[0],
                   false);
    api_svg_series(b, &top, x, tr->contact, n, "contact force (mechanism)", api_svg_palette[1],
                   false);
    mark_label marks[3];
    size_t nm = peaks_and_clash(b, &top, r, marks);
    mark_labels(b, top.left, top.top - 26, marks, nm);
    static const char *const names[2] = {"force at the sleeve (actuator)",
                                         "contact force (mechanism: detent, chamfers)"};
    legend_row(b, top.left, top.top - 8, names, api_svg_palette, 2);
    /* the phases' names, between the panels */
    api_buf_printf(b, "<text x=\"80\" y=\"%.1f\" font-size=\"11\" fill=\"#555\">", 320.0 + dy);
    for (int i = 0; i < SYNC_PHASES; i++) {
        api_buf_puts(b, i ? "  \xc2\xb7  " : "");
        api_svg_text(b, phase_short[i]);
    }
    api_buf_puts(b, "</text>\n");
    api_svg_panel bot = {.left = 80,
                         .top = 378 + dy, /* its legend a row above its marks' labels */
                         .width = 690,
                         .height = 88,
                         .xmin = HUGE_VAL,
                         .xmax = -HUGE_VAL,
                         .ymin = HUGE_VAL,
                         .ymax = -HUGE_VAL,
                         .clip = 2};
    if (v->dist != NULL) {
        distribution_panel(b, &bot, v->dist, a);
    } else {
        speeds_panel(b, &bot, tr, r);
    }
    api_svg_end(b);
}

api_render_status api_render_shift(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_shift_view *v) {
    if (fmt == API_FORMAT_BUNDLE) {
        API_RENDER_BUNDLE(out, api_render_shift(&part, API_FORMAT_SVG, lim, v),
                          api_render_shift(&part, API_FORMAT_CSV, lim, v));
    }
    if (fmt == API_FORMAT_CSV) {
        return shift_csv(out, lim, v);
    }
    api_arena a;
    api_arena_init(&a);
    shift_svg(out, v, &a);
    return api_svg_finished(&a, out);
}

/* ---- SVG: a sweep of shifts over one parameter, a study of shifts ------------------------- */

static void shift_sweep_svg(api_buf *b, const api_sweep_view *v, const api_shift_point *pts,
                            api_arena *a) {
    size_t n = v->count[0];
    double *sync = api_svg_doubles(a, n), *bump = api_svg_doubles(a, n);
    double *time = api_svg_doubles(a, n), *prob = api_svg_doubles(a, n);
    if (sync == NULL || bump == NULL || time == NULL || prob == NULL) {
        return;
    }
    bool has_prob = false;
    for (size_t i = 0; i < n; i++) { /* what the JSON's shift member holds, null as NaN */
        const api_shift_point *p = &pts[i];
        bool ok = p->status == SYNC_OK;
        sync[i] = ok && p->has_sync ? p->sync_peak : (double)NAN;
        bump[i] = ok && p->reached_dogs ? p->bump_peak : (double)NAN;
        time[i] = ok ? p->shift_time : (double)NAN;
        prob[i] = ok ? p->bump_probability : (double)NAN;
        has_prob |= isfinite(prob[i]);
    }
    const double *x = v->values[0];
    api_svg_begin(b, "Sweep of shifts: the peaks and the shift time against the parameter");
    const char *param = v->parameter[0];
    api_svg_panel top = {.left = 80,
                         .top = 50,
                         .width = 690,
                         .height = has_prob ? 130 : 200,
                         .clip = 1,
                         .xmin = HUGE_VAL,
                         .xmax = -HUGE_VAL,
                         .ymin = 0.0,
                         .ymax = -HUGE_VAL};
    api_svg_range(x, n, &top.xmin, &top.xmax);
    api_svg_range(sync, n, &top.ymin, &top.ymax);
    api_svg_range(bump, n, &top.ymin, &top.ymax);
    top.ymin = 0.0;
    api_svg_axes(b, &top, param, "force (N)");
    static const char *const fnames[2] = {"sync force peak", "second bump peak"};
    static const char *const fcolours[2] = {"#1f77b4", "#d62728"};
    api_svg_series(b, &top, x, sync, n, fnames[0], fcolours[0], true);
    api_svg_series(b, &top, x, bump, n, fnames[1], fcolours[1], true);
    legend_row(b, top.left, top.top - 8, fnames, fcolours, 2);
    api_svg_panel mid = top;
    mid.top = top.top + top.height + 62;
    mid.height = has_prob ? 90 : 150;
    mid.clip = 2;
    mid.ymin = HUGE_VAL;
    mid.ymax = -HUGE_VAL;
    api_svg_range(time, n, &mid.ymin, &mid.ymax);
    api_svg_axes(b, &mid, param, "shift time (s)");
    static const char *const tname[1] = {"shift time"};
    static const char *const tcolour[1] = {"#2ca02c"};
    api_svg_series(b, &mid, x, time, n, tname[0], tcolour[0], true);
    legend_row(b, mid.left, mid.top - 8, tname, tcolour, 1);
    if (has_prob) {
        api_svg_panel bot = mid;
        bot.top = mid.top + mid.height + 62;
        bot.height = 60;
        bot.clip = 3;
        bot.ymin = 0.0;
        bot.ymax = 1.0;
        api_svg_axes(b, &bot, param, "bump probability");
        static const char *const pname[1] = {"bump probability"};
        static const char *const pcolour[1] = {"#9467bd"};
        api_svg_series(b, &bot, x, prob, n, pname[0], pcolour[0], true);
        legend_row(b, bot.left, bot.top - 8, pname, pcolour, 1);
    }
    api_svg_end(b);
}

api_render_status api_svg_shift_sweep(api_buf *out, const api_sweep_view *v,
                                      const api_shift_point *pts) {
    api_arena a;
    api_arena_init(&a);
    shift_sweep_svg(out, v, pts, &a);
    return api_svg_finished(&a, out);
}

api_render_status api_svg_shift_tolerance(api_buf *out, const double *peaks, size_t n, size_t bins,
                                          double bump_probability) {
    api_arena a;
    api_arena_init(&a);
    char note[128];
    snprintf(note, sizeof note,
             "bump probability %.3g: the share of the shifts reaching the dogs that touched a "
             "chamfer",
             bump_probability);
    const api_svg_histogram_text txt = {
        "Tolerance study of shifts: distribution of the second bump",
        "second bump peak (N)",
        "no sample touched a dog chamfer",
        "touched a dog chamfer",
        "did not (no second bump)",
        isnan(bump_probability) ? NULL : note};
    api_svg_histogram(out, &a, peaks, n, bins, &txt);
    return api_svg_finished(&a, out);
}
