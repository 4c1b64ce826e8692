/* api_render.h - an answer in another form: CSV (RFC 4180) and SVG figures of every endpoint. */
#ifndef API_RENDER_H
#define API_RENDER_H

#include "../request/api_request.h"

/* ---- Other forms of an answer (api_render.c, api_csv.c, api_svg.c) -------------------------- */

/* What a renderer has: the request as parsed and decoded, and the JSON answer as parsed. */
typedef struct {
    api_endpoint ep;
    const cJSON *request, *answer;
    const api_limits *lim;
} api_render_input;

/* The values of M_F and Q_c = M_F - M_v - M_d at the answer's trajectory instants, for a plan
 * answer to a plan (or inverse) request; NULL arrays (and false) without a trajectory. Arena. */
bool api_render_loads(const api_render_input *in, const cJSON *plan, const cJSON *plan_request,
                      double scale, api_arena *arena, double **control, double **comfort,
                      size_t *n);

/* CSV and SVG of a 200 answer into out; false (out untouched) when memory ran out. */
bool api_render_csv(const api_render_input *in, api_buf *out);
bool api_render_svg(const api_render_input *in, api_buf *out);

/* ---- The SVG writer every figure uses (api_svg_kit.c) --------------------------------------- */

#define API_SVG_W 800 /* a figure's size, px */
#define API_SVG_H 500

/* A plot area: its pixels and the data range they show. */
typedef struct {
    double left, top, width, height;
    double xmin, xmax, ymin, ymax;
    int clip; /* the id of its clipPath: series stay inside the frame */
} api_svg_panel;

/* The plot area of a one-panel figure, width px wide, its ranges empty (api_svg_range widens). */
api_svg_panel api_svg_plot_area(double width);
/* Data to pixels. */
double api_svg_px(const api_svg_panel *p, double x);
double api_svg_py(const api_svg_panel *p, double y);
/* Text, XML-escaped. */
void api_svg_text(api_buf *b, const char *s);
/* Widens [*lo, *hi] to hold the finite values of v with room around them. */
void api_svg_range(const double *v, size_t n, double *lo, double *hi);
/* The frame, ticks at round numbers, axis titles, the panel's mapping as data-* attributes. */
void api_svg_axes(api_buf *b, const api_svg_panel *p, const char *xlabel, const char *ylabel);
/* A polyline series (broken at non-finite values) in a g with data-series = name. */
void api_svg_series(api_buf *b, const api_svg_panel *p, const double *x, const double *y, size_t n,
                    const char *name, const char *colour, bool dots);
/* A dashed vertical marker with its label in row `row` of the frame's foot. */
void api_svg_vline(api_buf *b, const api_svg_panel *p, double x, const char *colour,
                   const char *label, int row);
/* A legend in the panel's top right. */
void api_svg_legend(api_buf *b, const api_svg_panel *p, const char *const *names,
                    const char *const *colours, size_t n);
/* The document's start with its title, and its end. */
void api_svg_begin(api_buf *b, const char *title);
void api_svg_end(api_buf *b);
/* The numbers of a JSON array into arena memory (NaN for null); *n its length. */
double *api_svg_numbers(const cJSON *arr, api_arena *a, size_t *n);
/* Five colours the figures share. */
extern const char *const api_svg_palette[5];

/* The figure and the rows of a /v1/shift answer (api_render_shift.c). */
void api_svg_shift(const api_render_input *in, api_buf *out, api_arena *a);
/* A one-axis sweep of shifts: the peaks, the shift time and the bump probability. */
void api_svg_shift_sweep(const cJSON *ans, api_buf *out, api_arena *a);
void api_csv_shift(const api_render_input *in, api_buf *out);

#endif
