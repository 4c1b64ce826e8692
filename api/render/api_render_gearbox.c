/* api_render_gearbox.c - a gearbox's matrix as CSV rows and as an SVG of shifts by figures. */
#include "api_render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const cJSON *get(const cJSON *n, const char *k) {
    return cJSON_GetObjectItemCaseSensitive(n, k);
}

/* The figures of a row as the matrix shows them: the answer's member, a label, the unit of the
 * cell's text and the scale from the answer's SI unit to it. */
static const struct {
    const char *key, *label, *unit;
    double scale;
} figures[] = {{"t_s", "t_s", "s", 1.0},
               {"friction_work", "heat", "J", 1.0},
               {"energy_per_area", "energy/area", "kJ/m\u00b2", 1e-3},
               {"power_per_area_peak", "power/area", "kW/m\u00b2", 1e-3},
               {"pressure_max", "pressure", "MPa", 1e-6},
               {"safety_min", "blocking safety", "1", 1.0}};
#define N_FIGURES (sizeof figures / sizeof figures[0])

/* ---- CSV ------------------------------------------------------------------------------------- */

/* ,field: a number exactly as the JSON has it, a string as RFC 4180 text, empty for null. */
static void csv_field(api_buf *b, const cJSON *n) {
    api_buf_putc(b, ',');
    if (cJSON_IsNumber(n)) {
        char t[API_DOUBLE_MAX];
        api_buf_put(b, t, api_format_double(n->valuedouble, t));
    } else if (cJSON_IsString(n)) {
        api_csv_text(b, n->valuestring);
    }
}

/* The answer's members of a row, in the CSV's order (NULL: into "speed"). */
static const char *const csv_members[] = {"from",
                                          "to",
                                          "kind",
                                          "skip",
                                          "synchronizer",
                                          "gear",
                                          "oil_temperature",
                                          "viscosity",
                                          NULL,
                                          NULL,
                                          NULL,
                                          "synchronized",
                                          "reflected_inertia",
                                          "drag_torque",
                                          "status"};

bool api_gearbox_csv(const cJSON *answer, api_buf *out) {
    api_buf_puts(out, "row,from,to,kind,skip (speeds),synchronizer,gear,oil_temperature (degC),"
                      "viscosity (mm^2/s),speed_sleeve (rad/s),speed_gear (rad/s),"
                      "speed_difference (rad/s),synchronized,reflected_inertia (kg*m^2),"
                      "drag_torque (N*m),status,t_s (s),friction_work (J),"
                      "energy_per_area (J/m^2),power_per_area_peak (W/m^2),pressure_max (Pa),"
                      "safety_min (1),problem_type\r\n");
    size_t i = 0;
    const cJSON *r;
    cJSON_ArrayForEach(r, get(answer, "rows")) {
        api_buf_printf(out, "%zu", i++);
        static const char *const speed[3] = {"sleeve", "gear", "difference"};
        for (size_t k = 0, v = 0; k < sizeof csv_members / sizeof csv_members[0]; k++) {
            csv_field(out,
                      csv_members[k] ? get(r, csv_members[k]) : get(get(r, "speed"), speed[v++]));
        }
        for (size_t f = 0; f < N_FIGURES; f++) {
            csv_field(out, get(r, figures[f].key));
        }
        csv_field(out, get(get(r, "error"), "type"));
        api_buf_puts(out, "\r\n");
    }
    return !out->failed;
}

/* ---- SVG: the matrix ------------------------------------------------------------------------- */

#define FIG_W   800
#define LEFT    64.0 /* the shift labels */
#define RIGHT   16.0
#define HEAD    74.0 /* title and the two header rows */
#define FOOT    64.0 /* the colour scale */
#define ROW_H   14.0 /* a shift's row, with its values written in */
#define ROW_MIN 4.0  /* rows of a matrix of more than MANY shifts: colour only */
#define MANY    80

/* The colour of a share of its limit: green when far below, yellow, orange near it, red above. */
static void share_colour(double u, char out[8]) {
    static const double at[] = {0.0, 0.5, 0.75, 0.9, 1.0};
    static const int rgb[][3] = {
        {26, 152, 80}, {166, 217, 106}, {254, 224, 139}, {253, 174, 97}, {244, 109, 67}};
    int c[3];
    if (u > 1.0) { /* over the limit: red, darker the further over (twice the limit and more) */
        double f = fmin(1.0, (u - 1.0));
        c[0] = (int)lround(215 - f * 50), c[1] = (int)lround(48 - f * 48), c[2] = (int)lround(39);
    } else {
        u = fmax(0.0, u);
        size_t k = 0;
        while (k + 2 < sizeof at / sizeof at[0] && u > at[k + 1]) {
            k++;
        }
        double f = (u - at[k]) / (at[k + 1] - at[k]);
        for (int j = 0; j < 3; j++) {
            c[j] = (int)lround(rgb[k][j] + f * (rgb[k + 1][j] - rgb[k][j]));
        }
    }
    snprintf(out, 8, "#%02x%02x%02x", c[0] & 255, c[1] & 255, c[2] & 255);
}

static void cell_text(api_buf *b, double x, double y, const char *fill, const char *s) {
    api_buf_printf(b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\" fill=\"%s\">", x, y,
                   fill);
    api_svg_text(b, s);
    api_buf_puts(b, "</text>");
}

/* One cell: the figure of a row, coloured by its share of the limit, its value written in. */
static void cell(api_buf *b, const cJSON *row, size_t index, size_t f, double x, double y, double w,
                 double h, bool write) {
    const cJSON *v = get(row, figures[f].key);
    const cJSON *share = get(get(row, "limit_share"), figures[f].key);
    bool planned = cJSON_IsNumber(get(row, "status")) && get(row, "status")->valueint == 200;
    char fill[8] = "#eeeeee";
    const char *cls = "no-limit";
    if (!planned) {
        snprintf(fill, sizeof fill, "#9e9e9e");
        cls = "no-plan";
    } else if (cJSON_IsNumber(share)) {
        share_colour(share->valuedouble, fill);
        cls = share->valuedouble > 1.0 ? "over" : "within";
    }
    /* thin rows (a matrix of many shifts) go without the white grid, which would hide them */
    api_buf_printf(b,
                   "<rect class=\"%s\" x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
                   "fill=\"%s\"%s data-row=\"%zu\" data-figure=\"%s\"",
                   cls, x, y, w, h, fill, write ? " stroke=\"#fff\"" : "", index, figures[f].key);
    if (cJSON_IsNumber(v)) {
        api_buf_printf(b, " data-value=\"%.17g\"", v->valuedouble);
    }
    if (cJSON_IsNumber(share)) {
        api_buf_printf(b, " data-share=\"%.17g\"", share->valuedouble);
    }
    api_buf_puts(b, "><title>");
    char t[96];
    if (cJSON_IsNumber(v)) {
        snprintf(t, sizeof t, "row %zu: %.6g %s", index, v->valuedouble * figures[f].scale,
                 figures[f].unit);
        api_svg_text(b, t);
        if (cJSON_IsNumber(share)) {
            snprintf(t, sizeof t, ", %.0f %% of its limit", 100.0 * share->valuedouble);
            api_svg_text(b, t);
        }
    } else {
        snprintf(t, sizeof t, "row %zu: %s", index, planned ? "none" : "no plan");
        api_svg_text(b, t);
    }
    api_buf_puts(b, "</title></rect>");
    if (write) {
        double x_ = cJSON_IsNumber(v) ? v->valuedouble * figures[f].scale : 0.0;
        if (cJSON_IsNumber(v)) { /* three digits, and no exponent up to 99 999 */
            snprintf(t, sizeof t, fabs(x_) >= 999.5 && fabs(x_) < 1e5 ? "%.0f" : "%.3g", x_);
        } else {
            snprintf(t, sizeof t, "%s", planned ? "" : "\u2014");
        }
        bool dark = cJSON_IsNumber(share) && share->valuedouble > 1.3;
        cell_text(b, x + w / 2, y + h - 3.5, dark || !planned ? "#fff" : "#000", t);
    }
    api_buf_putc(b, '\n');
}

/* The colour scale under the matrix: shares 0 to 100 %, over, no limit, no plan. */
static void scale(api_buf *b, double top) {
    api_buf_printf(b,
                   "<g class=\"colour-scale\" font-size=\"11\"><text x=\"%.1f\" y=\"%.1f\">"
                   "share of the designer's limit used:</text>",
                   LEFT, top + 14);
    double x0 = LEFT + 200;
    for (int k = 0; k < 20; k++) {
        char c[8];
        share_colour((k + 0.5) / 20.0, c);
        api_buf_printf(b, "<rect x=\"%.1f\" y=\"%.1f\" width=\"10\" height=\"12\" fill=\"%s\"/>",
                       x0 + 10.0 * k, top + 4, c);
    }
    api_buf_printf(b,
                   "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">0 %%</text>"
                   "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">50 %%</text>"
                   "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">100 %%</text>",
                   x0, top + 30, x0 + 100, top + 30, x0 + 200, top + 30);
    static const struct {
        const char *fill, *label;
    } keys[] = {
        {"#c62727", "over its limit"}, {"#eeeeee", "no limit given"}, {"#9e9e9e", "no plan"}};
    double x = x0 + 230;
    for (size_t k = 0; k < 3; k++) {
        api_buf_printf(b,
                       "<rect x=\"%.1f\" y=\"%.1f\" width=\"12\" height=\"12\" fill=\"%s\" "
                       "stroke=\"#bbb\"/><text x=\"%.1f\" y=\"%.1f\">",
                       x, top + 4, keys[k].fill, x + 16, top + 14);
        api_svg_text(b, keys[k].label);
        api_buf_puts(b, "</text>");
        x += k == 0 ? 100 : 110;
    }
    api_buf_printf(b,
                   "<text x=\"%.1f\" y=\"%.1f\" fill=\"#555\">values in the cells in the units "
                   "of the column heads; blocking safety: the limit is 1, its share 1/S</text>"
                   "</g>\n",
                   LEFT, top + 48);
}

bool api_gearbox_svg(const cJSON *answer, api_buf *b) {
    const cJSON *rows = get(answer, "rows"), *temps = get(get(answer, "oil"), "temperatures");
    size_t n_rows = (size_t)cJSON_GetArraySize(rows);
    size_t n_t = temps != NULL ? (size_t)cJSON_GetArraySize(temps) : 1;
    n_t = n_t > 0 ? n_t : 1;
    size_t shifts = n_rows / n_t;
    double row_h = shifts > MANY ? ROW_MIN : ROW_H;
    double height = HEAD + (double)shifts * row_h + FOOT;
    double col_w = (FIG_W - LEFT - RIGHT) / (double)(N_FIGURES * n_t);
    bool write = shifts <= MANY && col_w >= 30.0;
    api_buf_printf(b,
                   "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/"
                   "2000/svg\" width=\"%d\" height=\"%.0f\" viewBox=\"0 0 %d %.0f\" "
                   "font-family=\"sans-serif\" font-size=\"9\">\n<rect width=\"100%%\" "
                   "height=\"100%%\" fill=\"#fafafa\"/>\n<text x=\"%d\" y=\"20\" "
                   "text-anchor=\"middle\" font-size=\"15\">Gearbox: every shift at every oil "
                   "temperature, coloured by the share of each limit used</text>\n",
                   FIG_W, height, FIG_W, height, FIG_W / 2);
    /* the heads: each figure over its temperatures */
    api_buf_puts(b, "<g class=\"heads\" font-size=\"10\">");
    for (size_t f = 0; f < N_FIGURES; f++) {
        double x = LEFT + (double)(f * n_t) * col_w, w = (double)n_t * col_w;
        char head[64];
        snprintf(head, sizeof head, "%s (%s)", figures[f].label, figures[f].unit);
        cell_text(b, x + w / 2, 42, "#000", head);
        api_buf_printf(b, "<line x1=\"%.1f\" y1=\"46\" x2=\"%.1f\" y2=\"46\" stroke=\"#444\"/>",
                       x + 2, x + w - 2);
        size_t t = 0;
        const cJSON *temp;
        for (temp = temps ? temps->child : NULL; t < n_t; t++, temp = temp ? temp->next : NULL) {
            char lab[32] = "\u2014";
            if (cJSON_IsNumber(temp)) { /* "40 °C", or "40°" where the columns are narrow */
                snprintf(lab, sizeof lab, col_w >= 40.0 ? "%g \u00b0C" : "%g\u00b0",
                         temp->valuedouble);
            }
            if (col_w >= 18.0) {
                cell_text(b, x + ((double)t + 0.5) * col_w, 60, "#333", lab);
            }
        }
    }
    cell_text(b, LEFT / 2, 60, "#333", "shift");
    api_buf_puts(b, "</g>\n<g class=\"series\" data-series=\"matrix\" font-size=\"9\">\n");
    size_t i = 0;
    const cJSON *r, *prev_from = NULL;
    cJSON_ArrayForEach(r, rows) {
        size_t s = i / n_t, t = i % n_t;
        double y = HEAD + (double)s * row_h;
        const cJSON *from = get(r, "from"), *to = get(r, "to");
        const char *f_name = cJSON_IsString(from) ? from->valuestring : "?";
        bool new_from = prev_from == NULL || !cJSON_IsString(prev_from) ||
                        strcmp(prev_from->valuestring, f_name) != 0;
        if (t == 0 && (row_h >= ROW_H || new_from)) {
            /* each shift named; in a thin matrix, where each from-speed's shifts begin */
            char lab[160];
            snprintf(lab, sizeof lab, row_h >= ROW_H ? "%s \u2192 %s" : "%s \u2192 \u2026", f_name,
                     cJSON_IsString(to) ? to->valuestring : "?");
            api_buf_printf(b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">", LEFT - 6,
                           row_h >= ROW_H ? y + row_h - 3.5 : y + 7.0);
            api_svg_text(b, lab);
            api_buf_puts(b, "</text>");
            if (row_h < ROW_H && s > 0) {
                api_buf_printf(b,
                               "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                               "stroke=\"#444\" stroke-width=\"0.6\"/>",
                               LEFT - 30, y, FIG_W - RIGHT, y);
            }
        }
        prev_from = t == 0 ? from : prev_from;
        for (size_t f = 0; f < N_FIGURES; f++) {
            cell(b, r, i, f, LEFT + (double)(f * n_t + t) * col_w, y, col_w, row_h, write);
        }
        i++;
    }
    api_buf_puts(b, "</g>\n<g class=\"gaps\">"); /* a gap between the figures' columns */
    for (size_t f = 1; f < N_FIGURES; f++) {
        double x = LEFT + (double)(f * n_t) * col_w;
        api_buf_printf(b,
                       "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#fafafa\" "
                       "stroke-width=\"3\"/>",
                       x, HEAD, x, HEAD + (double)shifts * row_h);
    }
    api_buf_puts(b, "</g>\n");
    scale(b, HEAD + (double)shifts * row_h + 8);
    api_buf_puts(b, "</svg>\n");
    return !b->failed;
}
