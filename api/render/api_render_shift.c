/* api_render_shift.c - a shift's force-travel curve with its phases (SVG), and its rows (CSV). */
#include "api_render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const cJSON *get(const cJSON *n, const char *k) {
    return cJSON_GetObjectItemCaseSensitive(n, k);
}

static double num(const cJSON *n, const char *k, double fallback) {
    const cJSON *v = get(n, k);
    return cJSON_IsNumber(v) ? v->valuedouble : fallback;
}

/* ---- CSV: one row per trajectory instant -------------------------------------------------- */

void api_csv_shift(const api_render_input *in, api_buf *b) {
    static const char *const cols[] = {"phase",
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
    for (size_t i = 0; i < 11; i++) {
        api_buf_puts(b, i ? "," : "");
        api_buf_puts(b, cols[i]);
    }
    api_buf_puts(b, "\r\n");
    const cJSON *tr = get(in->answer, "trajectory");
    if (tr == NULL) {
        return; /* samples 0: the header alone */
    }
    const cJSON *f = get(tr, "force"), *w = get(tr, "speed");
    const cJSON *col[11] = {get(tr, "phase"),  get(tr, "t"),         get(tr, "x"),
                            get(tr, "v"),      get(f, "sleeve"),     get(f, "lever"),
                            get(f, "contact"), get(w, "sleeve"),     get(w, "ring"),
                            get(w, "gear"),    get(tr, "ring_angle")};
    const cJSON *cell[11];
    for (int j = 0; j < 11; j++) {
        cell[j] = col[j] ? col[j]->child : NULL;
    }
    while (cell[0] != NULL) {
        for (int j = 0; j < 11; j++) {
            if (j) {
                api_buf_putc(b, ',');
            }
            if (cJSON_IsNumber(cell[j])) {
                char t[API_DOUBLE_MAX];
                api_buf_put(b, t, api_format_double(cell[j]->valuedouble, t));
            }
            cell[j] = cell[j] ? cell[j]->next : NULL;
        }
        api_buf_puts(b, "\r\n");
    }
}

/* ---- SVG: the force-travel curve with the phases on it ------------------------------------ */

static const char *const phase_short[7] = {"1 free travel", "2 presync",  "3 blocking",
                                           "4 unblocking",  "5 free fly", "6 second bump",
                                           "7 engagement"};

/* Bands of the phases along the travel (mm), numbered, alternately shaded; phase 3 (which
 * stands at one position) a line. */
static void phase_bands(api_buf *b, const api_svg_panel *p, const cJSON *phases) {
    api_buf_puts(b, "<g class=\"phases\" data-series=\"phases\">");
    const cJSON *ph;
    int k = 0;
    cJSON_ArrayForEach(ph, phases) {
        int n = (int)num(ph, "phase", 0);
        double x0 = 1e3 * num(ph, "x_start", 0), x1 = 1e3 * num(ph, "x_end", 0);
        double a = api_svg_px(p, x0), z = api_svg_px(p, x1);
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

/* A marked point with its label (a peak). */
static void mark(api_buf *b, const api_svg_panel *p, double x, double y, const char *colour,
                 const char *label, const char *series, bool left) {
    double cx = api_svg_px(p, x), cy = api_svg_py(p, y);
    api_buf_printf(b,
                   "<g class=\"marker\" data-series=\"%s\"><circle cx=\"%.3f\" cy=\"%.3f\" r=\"5\" "
                   "fill=\"none\" stroke=\"%s\" stroke-width=\"2\"/><text x=\"%.3f\" y=\"%.3f\" "
                   "fill=\"%s\" text-anchor=\"%s\">",
                   series, cx, cy, colour, cx + (left ? -9 : 9), cy + (left ? 16 : -6), colour,
                   left ? "end" : "start");
    api_svg_text(b, label);
    api_buf_puts(b, "</text></g>\n");
}

/* The lower panel: the three speeds over time, the phases' starts marked. */
static void speeds_panel(api_buf *b, api_svg_panel *p, const cJSON *tr, const cJSON *phases,
                         api_arena *a) {
    size_t n, m;
    double *t = api_svg_numbers(get(tr, "t"), a, &n);
    static const char *const bodies[3] = {"sleeve", "ring", "gear"};
    static const char *const names[3] = {"speed sleeve", "speed ring", "speed gear"};
    double *w[3];
    api_svg_range(t, n, &p->xmin, &p->xmax);
    for (int i = 0; i < 3; i++) {
        w[i] = api_svg_numbers(get(get(tr, "speed"), bodies[i]), a, &m);
        api_svg_range(w[i], m, &p->ymin, &p->ymax);
    }
    api_svg_axes(b, p, "time t (s)", "speed (rad/s)");
    for (int i = 0; i < 3; i++) {
        api_svg_series(b, p, t, w[i], n, names[i], api_svg_palette[i], false);
    }
    const cJSON *ph;
    cJSON_ArrayForEach(ph, phases) {
        int k = (int)num(ph, "phase", 0);
        if (k == 4 || k == 7) { /* the start of the end game and the engagement */
            char lab[8];
            snprintf(lab, sizeof lab, "%d", k);
            api_svg_vline(b, p, num(ph, "start", 0), "#777", lab, 0);
        }
    }
    legend_row(b, p->left, p->top - 8, names, api_svg_palette, 3);
}

/* The lower panel of a distribution: the second bump's peak over the dogs' position. */
static void distribution_panel(api_buf *b, api_svg_panel *p, const cJSON *dist, api_arena *a) {
    const cJSON *pos = get(dist, "positions");
    size_t n, m;
    double *x = api_svg_numbers(get(pos, "position"), a, &n);
    double *y = api_svg_numbers(get(pos, "peak"), a, &m);
    api_svg_range(x, n, &p->xmin, &p->xmax);
    p->ymin = 0.0;
    api_svg_range(y, m, &p->ymin, &p->ymax);
    p->ymin = 0.0;
    api_svg_axes(b, p, "dog position psi (rad)", "second bump (N)");
    api_svg_series(b, p, x, y, n < m ? n : m, "second bump over the position", api_svg_palette[1],
                   true);
    char lab[96];
    const cJSON *prob = get(dist, "bump_probability");
    snprintf(lab, sizeof lab, "bump probability %.3g",
             cJSON_IsNumber(prob) ? prob->valuedouble : 0);
    const char *names[1] = {lab};
    const char *colours[1] = {api_svg_palette[1]};
    legend_row(b, p->left, p->top - 8, names, colours, 1);
}

void api_svg_shift(const api_render_input *in, api_buf *b, api_arena *a) {
    const cJSON *ans = in->answer, *tr = get(ans, "trajectory"), *phases = get(ans, "phases");
    char title[128];
    snprintf(title, sizeof title, "Shift: force against sleeve travel (%s, %.4g s)",
             cJSON_IsString(get(ans, "outcome")) ? get(ans, "outcome")->valuestring : "",
             num(ans, "shift_time", 0));
    api_svg_begin(b, title);
    if (tr == NULL) {
        api_buf_puts(b, "<text x=\"400\" y=\"250\" text-anchor=\"middle\">no trajectory: ask for "
                        "shift.samples to see the force against the travel</text>\n");
        api_svg_end(b);
        return;
    }
    size_t n, m;
    double *x = api_svg_numbers(get(tr, "x"), a, &n);
    double *fc = api_svg_numbers(get(get(tr, "force"), "contact"), a, &m);
    double *fs = api_svg_numbers(get(get(tr, "force"), "sleeve"), a, &m);
    if (x == NULL || fc == NULL || fs == NULL) {
        api_svg_end(b);
        return;
    }
    for (size_t i = 0; i < n; i++) {
        x[i] *= 1e3; /* mm, as designers read a travel */
    }
    api_svg_panel top = {.left = 80, .top = 50, .width = 690, .height = 220, .clip = 1};
    top.xmin = 0.0;
    top.xmax = -HUGE_VAL;
    top.ymin = 0.0;
    top.ymax = -HUGE_VAL;
    api_svg_range(x, n, &top.xmin, &top.xmax);
    api_svg_range(fc, m, &top.ymin, &top.ymax);
    api_svg_range(fs, m, &top.ymin, &top.ymax);
    /* the whole travel, also where a shift stopped short of it */
    const cJSON *travel = get(get(in->request, "shift"), "travel");
    if (cJSON_IsNumber(travel)) {
        double all = 1e3 * travel->valuedouble;
        api_svg_range(&all, 1, &top.xmin, &top.xmax);
    }
    double lowest = HUGE_VAL;
    for (size_t i = 0; i < m; i++) {
        lowest = fmin(lowest, fmin(fc[i], fs[i]));
    }
    top.xmin = 0.0;
    top.ymin = lowest >= 0.0 ? 0.0 : top.ymin;
    top.ymax *= 1.12; /* room for the phase numbers */
    api_svg_axes(b, &top, "sleeve travel x (mm)", "force at the sleeve (N)");
    phase_bands(b, &top, phases);
    api_svg_series(b, &top, x, fs, n, "force at the sleeve (actuator)", api_svg_palette[0], false);
    api_svg_series(b, &top, x, fc, n, "contact force (mechanism)", api_svg_palette[1], false);
    const cJSON *sp = get(ans, "sync_force_peak"), *sb = get(ans, "second_bump");
    char lab[96];
    const cJSON *p3 = NULL, *ph;
    cJSON_ArrayForEach(ph, phases) {
        if ((int)num(ph, "phase", 0) == 3) {
            p3 = ph;
        }
    }
    if (cJSON_IsNumber(get(sp, "force")) && p3 != NULL) {
        snprintf(lab, sizeof lab, "sync peak %.4g N", get(sp, "force")->valuedouble);
        mark(b, &top, 1e3 * num(p3, "x_start", 0), get(sp, "force")->valuedouble, "#000", lab,
             "sync force peak", true);
    }
    if (cJSON_IsObject(sb) && cJSON_IsTrue(get(sb, "contact"))) {
        const cJSON *p6 = NULL;
        cJSON_ArrayForEach(ph, phases) {
            if ((int)num(ph, "phase", 0) == 6) {
                p6 = ph;
            }
        }
        snprintf(lab, sizeof lab, "second bump %.4g N", num(sb, "peak", 0));
        mark(b, &top, 1e3 * num(p6, "peak_x", 0), num(sb, "peak", 0), "#d62728", lab,
             "second bump peak", false);
    }
    const cJSON *clash = get(get(ans, "blocking"), "clash");
    if (cJSON_IsObject(clash)) {
        double cx = api_svg_px(&top, 1e3 * num(clash, "x", 0));
        api_buf_printf(
            b,
            "<g class=\"marker\" data-series=\"clash\"><text x=\"%.3f\" y=\"%.3f\" "
            "fill=\"#d62728\" font-weight=\"bold\">clash (%s): the shift stops here</text>"
            "</g>\n",
            cx + 8, top.top + top.height / 2,
            strcmp(get(clash, "cause")->valuestring, "blocking_safety") == 0
                ? "blocking safety below 1"
                : "ring not indexed");
    }
    static const char *const names[2] = {"force at the sleeve (actuator)",
                                         "contact force (mechanism: detent, chamfers)"};
    legend_row(b, top.left, top.top - 8, names, api_svg_palette, 2);
    /* the phases' names and the warnings, between the panels */
    api_buf_printf(b, "<text x=\"80\" y=\"%.1f\" font-size=\"11\" fill=\"#555\">", 320.0);
    for (int i = 0; i < 7; i++) {
        api_buf_puts(b, i ? "  \xc2\xb7  " : "");
        api_svg_text(b, phase_short[i]);
    }
    api_buf_puts(b, "</text>\n");
    const cJSON *w;
    int row = 0;
    cJSON_ArrayForEach(w, get(ans, "warnings")) {
        api_buf_printf(b,
                       "<text class=\"warning\" x=\"%.1f\" y=\"%.1f\" font-size=\"12\" "
                       "fill=\"#d62728\" text-anchor=\"end\">warning: ",
                       770.0 - 150.0 * row, 335.0);
        api_svg_text(b, get(w, "code")->valuestring);
        api_buf_puts(b, "</text>\n");
        row++;
    }
    api_svg_panel bot = {.left = 80,
                         .top = 362,
                         .width = 690,
                         .height = 88,
                         .xmin = HUGE_VAL,
                         .xmax = -HUGE_VAL,
                         .ymin = HUGE_VAL,
                         .ymax = -HUGE_VAL,
                         .clip = 2};
    const cJSON *dist = get(ans, "second_bump_distribution");
    if (dist != NULL) {
        distribution_panel(b, &bot, dist, a);
    } else {
        speeds_panel(b, &bot, tr, phases, a);
    }
    api_svg_end(b);
}

/* ---- SVG: a sweep of shifts over one parameter -------------------------------------------- */

void api_svg_shift_sweep(const cJSON *ans, api_buf *b, api_arena *a) {
    const cJSON *ax = cJSON_GetArrayItem(get(ans, "axes"), 0), *sh = get(ans, "shift");
    size_t n, m;
    double *x = api_svg_numbers(get(ax, "values"), a, &n);
    double *sync = api_svg_numbers(get(sh, "sync_force_peak"), a, &m);
    double *bump = api_svg_numbers(get(sh, "second_bump_peak"), a, &m);
    double *time = api_svg_numbers(get(sh, "shift_time"), a, &m);
    double *prob = api_svg_numbers(get(sh, "bump_probability"), a, &m);
    if (x == NULL || sync == NULL || bump == NULL || time == NULL || prob == NULL) {
        return;
    }
    bool has_prob = false;
    for (size_t i = 0; i < m; i++) {
        has_prob |= isfinite(prob[i]);
    }
    api_svg_begin(b, "Sweep of shifts: the peaks and the shift time against the parameter");
    const char *param = get(ax, "parameter")->valuestring;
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
    api_svg_range(sync, m, &top.ymin, &top.ymax);
    api_svg_range(bump, m, &top.ymin, &top.ymax);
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
    api_svg_range(time, m, &mid.ymin, &mid.ymax);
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
