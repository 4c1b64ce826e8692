/* api_render_gearbox.c - a gearbox's matrix as CSV rows and as an SVG of shifts by figures. */
#include "api_render.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

const char *const api_gb_figure_name[GB_FIGURES] = {
    "t_s", "friction_work", "energy_per_area", "power_per_area_peak", "pressure_max", "safety_min"};

/* The figures of a row as the matrix shows them: a label, the unit of the cell's text and the
 * scale from the answer's SI unit to it. */
static const struct {
    const char *label, *unit;
    double scale;
} figures[GB_FIGURES] = {{"t_s", "s", 1.0},
                         {"heat", "J", 1.0},
                         {"energy/area", "kJ/m\u00b2", 1e-3},
                         {"power/area", "kW/m\u00b2", 1e-3},
                         {"pressure", "MPa", 1e-6},
                         {"blocking safety", "1", 1.0}};

const char *api_gb_row_kind(const api_gearbox_view *v, const gb_row *r) {
    return fabs(v->train->speeds[r->to].ratio) < fabs(v->train->speeds[r->from].ratio) ? "up"
                                                                                       : "down";
}

double api_gb_row_drag(const gb_row *r) {
    return (r->kin.speed_free < 0.0 ? -r->drag : r->drag) + 0.0;
}

int api_gb_row_status(const gb_row *r) {
    return r->status == GB_SKIPPED ? 422 : r->status;
}

/* Rows between two looks at the request's deadline, as the other renderers. */
#define CHECK_ROWS 1024

static bool stop_at(const api_limits *lim, size_t k) {
    return k > 0 && k % CHECK_ROWS == 0 && api_stop_requested(lim);
}

/* ---- CSV ------------------------------------------------------------------------------------- */

/* ,number exactly as the JSON prints it */
static void csv_number(api_buf *b, double v) {
    char t[API_DOUBLE_MAX];
    api_buf_putc(b, ',');
    api_buf_put(b, t, api_format_double(v, t));
}

static void csv_text(api_buf *b, const char *s) {
    api_buf_putc(b, ',');
    api_csv_text(b, s);
}

static api_render_status gearbox_csv(api_buf *out, const api_limits *lim,
                                     const api_gearbox_view *v) {
    const api_gearbox *g = v->g;
    api_buf_puts(out, "row,from,to,kind,skip (speeds),synchronizer,gear,oil_temperature (degC),"
                      "viscosity (mm^2/s),speed_sleeve (rad/s),speed_gear (rad/s),"
                      "speed_difference (rad/s),synchronized,reflected_inertia (kg*m^2),"
                      "drag_torque (N*m),status,t_s (s),friction_work (J),"
                      "energy_per_area (J/m^2),power_per_area_peak (W/m^2),pressure_max (Pa),"
                      "safety_min (1),problem_type\r\n");
    for (size_t i = 0; i < v->n_rows; i++) {
        if (stop_at(lim, i)) {
            return API_RENDER_STOPPED;
        }
        const gb_row *r = &v->rows[i];
        const sync_gb_speed *sp = &v->train->speeds[r->to];
        api_buf_printf(out, "%zu", i);
        csv_text(out, g->speed_name[r->from]);
        csv_text(out, g->speed_name[r->to]);
        csv_text(out, api_gb_row_kind(v, r));
        api_buf_printf(out, ",%zu", sync_gearbox_skipped(v->train, r->from, r->to));
        csv_text(out, g->sync_name[sp->synchronizer]);
        csv_text(out, g->gear_name[g->gb.synchronizers[sp->synchronizer].gear[sp->side]]);
        if (r->temperature != SIZE_MAX) {
            csv_number(out, g->temperature[r->temperature]);
            csv_number(out, v->viscosity[r->temperature]);
        } else {
            api_buf_puts(out, ",,");
        }
        csv_number(out, r->kin.speed_sleeve);
        csv_number(out, r->kin.speed_gear);
        csv_number(out, r->kin.speed_gear - r->kin.speed_sleeve);
        csv_text(out, sp->gear_is_free ? "gear" : "sleeve");
        csv_number(out, sp->inertia_free);
        csv_number(out, api_gb_row_drag(r));
        api_buf_printf(out, ",%d", api_gb_row_status(r));
        for (int f = 0; f < GB_FIGURES; f++) {
            if (r->has[f]) {
                csv_number(out, r->value[f]);
            } else {
                api_buf_putc(out, ',');
            }
        }
        csv_text(out, r->status == GB_SKIPPED ? "/problems/work-limit" : r->type);
        api_buf_puts(out, "\r\n");
    }
    return out->failed ? API_RENDER_NO_MEMORY : API_RENDER_DONE;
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
static void cell(api_buf *b, const gb_row *r, size_t index, int f, double x, double y, double w,
                 double h, bool write) {
    bool has = r->status == 200 && r->has[f], limited = has && r->has_share[f];
    double v = r->value[f], share = r->share[f];
    bool planned = r->status == 200;
    char fill[8] = "#eeeeee";
    const char *cls = "no-limit";
    if (!planned) {
        snprintf(fill, sizeof fill, "#9e9e9e");
        cls = "no-plan";
    } else if (limited) {
        share_colour(share, fill);
        cls = share > 1.0 ? "over" : "within";
    }
    /* thin rows (a matrix of many shifts) go without the white grid, which would hide them */
    api_buf_printf(b,
                   "<rect class=\"%s\" x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
                   "fill=\"%s\"%s data-row=\"%zu\" data-figure=\"%s\"",
                   cls, x, y, w, h, fill, write ? " stroke=\"#fff\"" : "", index,
                   api_gb_figure_name[f]);
    if (has) {
        api_buf_printf(b, " data-value=\"%.17g\"", v);
    }
    if (limited) {
        api_buf_printf(b, " data-share=\"%.17g\"", share);
    }
    api_buf_puts(b, "><title>");
    char t[96];
    if (has) {
        snprintf(t, sizeof t, "row %zu: %.6g %s", index, v * figures[f].scale, figures[f].unit);
        api_svg_text(b, t);
        if (limited) {
            snprintf(t, sizeof t, ", %.0f %% of its limit", 100.0 * share);
            api_svg_text(b, t);
        }
    } else {
        snprintf(t, sizeof t, "row %zu: %s", index, planned ? "none" : "no plan");
        api_svg_text(b, t);
    }
    api_buf_puts(b, "</title></rect>");
    if (write) {
        double x_ = has ? v * figures[f].scale : 0.0;
        if (has) { /* three digits, and no exponent up to 99 999 */
            snprintf(t, sizeof t, fabs(x_) >= 999.5 && fabs(x_) < 1e5 ? "%.0f" : "%.3g", x_);
        } else {
            snprintf(t, sizeof t, "%s", planned ? "" : "\u2014");
        }
        bool dark = limited && share > 1.3;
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

static api_render_status gearbox_svg(api_buf *b, const api_limits *lim, const api_gearbox_view *v) {
    const api_gearbox *g = v->g;
    size_t n_t = g->has_oil && g->n_temperatures > 0 ? g->n_temperatures : 1;
    size_t shifts = v->n_rows / n_t;
    double row_h = shifts > MANY ? ROW_MIN : ROW_H;
    double height = HEAD + (double)shifts * row_h + FOOT;
    double col_w = (FIG_W - LEFT - RIGHT) / (double)(GB_FIGURES * n_t);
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
    for (size_t f = 0; f < GB_FIGURES; f++) {
        double x = LEFT + (double)(f * n_t) * col_w, w = (double)n_t * col_w;
        char head[64];
        snprintf(head, sizeof head, "%s (%s)", figures[f].label, figures[f].unit);
        cell_text(b, x + w / 2, 42, "#000", head);
        api_buf_printf(b, "<line x1=\"%.1f\" y1=\"46\" x2=\"%.1f\" y2=\"46\" stroke=\"#444\"/>",
                       x + 2, x + w - 2);
        for (size_t t = 0; t < n_t; t++) {
            char lab[32] = "\u2014";
            if (g->has_oil) { /* "40 °C", or "40°" where the columns are narrow */
                snprintf(lab, sizeof lab, col_w >= 40.0 ? "%g \u00b0C" : "%g\u00b0",
                         g->temperature[t]);
            }
            if (col_w >= 18.0) {
                cell_text(b, x + ((double)t + 0.5) * col_w, 60, "#333", lab);
            }
        }
    }
    cell_text(b, LEFT / 2, 60, "#333", "shift");
    api_buf_puts(b, "</g>\n<g class=\"series\" data-series=\"matrix\" font-size=\"9\">\n");
    for (size_t i = 0; i < v->n_rows; i++) {
        if (stop_at(lim, i)) {
            return API_RENDER_STOPPED;
        }
        const gb_row *r = &v->rows[i];
        size_t s = i / n_t, t = i % n_t;
        double y = HEAD + (double)s * row_h;
        bool new_from = i < n_t || v->rows[i - n_t].from != r->from;
        if (t == 0 && (row_h >= ROW_H || new_from)) {
            /* each shift named; in a thin matrix, where each from-speed's shifts begin */
            char lab[160];
            snprintf(lab, sizeof lab, row_h >= ROW_H ? "%s \u2192 %s" : "%s \u2192 \u2026",
                     g->speed_name[r->from], g->speed_name[r->to]);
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
        for (int f = 0; f < GB_FIGURES; f++) {
            cell(b, r, i, f, LEFT + (double)((size_t)f * n_t + t) * col_w, y, col_w, row_h, write);
        }
    }
    api_buf_puts(b, "</g>\n<g class=\"gaps\">"); /* a gap between the figures' columns */
    for (size_t f = 1; f < GB_FIGURES; f++) {
        double x = LEFT + (double)(f * n_t) * col_w;
        api_buf_printf(b,
                       "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#fafafa\" "
                       "stroke-width=\"3\"/>",
                       x, HEAD, x, HEAD + (double)shifts * row_h);
    }
    api_buf_puts(b, "</g>\n");
    scale(b, HEAD + (double)shifts * row_h + 8);
    api_buf_puts(b, "</svg>\n");
    return b->failed ? API_RENDER_NO_MEMORY : API_RENDER_DONE;
}

api_render_status api_render_gearbox(api_buf *out, api_format fmt, const api_limits *lim,
                                     const api_gearbox_view *v) {
    return fmt == API_FORMAT_CSV ? gearbox_csv(out, lim, v) : gearbox_svg(out, lim, v);
}
