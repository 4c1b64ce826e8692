/* api_svg_parts.h - figure parts outside the plots: legends with swatches, warning banners, notes.
 */
#ifndef API_SVG_PARTS_H
#define API_SVG_PARTS_H

#include "api_render.h"

/* The swatch a legend entry draws: as its series is drawn. */
typedef enum {
    API_SWATCH_LINE,  /* a polyline */
    API_SWATCH_DASH,  /* a dashed marker line */
    API_SWATCH_DOT,   /* points */
    API_SWATCH_BAR,   /* bars of a histogram */
    API_SWATCH_RING,  /* an open circle */
    API_SWATCH_CROSS, /* a cross: a refused or missing point */
} api_swatch;

typedef struct {
    const char *name, *colour;
    api_swatch swatch;
} api_legend_entry;

/* A legend box at (x, y) px, w px wide, to be placed outside every plot: one row an entry (long
 * names wrap). Returns its height, px. */
double api_svg_legend_box(api_buf *b, double x, double y, double w, const api_legend_entry *e,
                          size_t n);

/* The height (px) of a warning banner w px wide for lines ("code: message\n" each, as
 * api_plan_warning_lines writes them); 0 for none. */
double api_svg_warnings_height(const char *lines, double w);
/* The banner at (x, y): one box a warning, coloured by its severity (red: the design fails,
 * amber: a caveat), class "warning" with data-code and data-severity. Returns its height, px. */
double api_svg_warnings(api_buf *b, double x, double y, double w, const char *lines);

/* A note in small grey text at (x, y), wrapped to w px, class "note". Returns its height, px. */
double api_svg_note(api_buf *b, double x, double y, double w, const char *note);

/* ---- A plan's figure (api_svg_plan_data.c) ----------------------------------------------------
 */

/* The series of a plan figure, n instants each (arena memory): time (s); speeds (rad/s) of
 * sleeve, ring, gear; M_s, M_r, M_F, M_v, M_d (N·m); slip power (W); blocking safety
 * (dimensionless, NaN without a blocker). resolved: drawn at API_FIGURE_SAMPLES instants
 * although the request asked for none. n is 0 for a coupled plan without samples. */
typedef struct {
    size_t n;
    bool resolved;
    double *t, *w[3], *ms, *mr, *mf, *mv, *md, *power, *safety, *clash; /* clash: S = 1 */
} api_plan_columns;

/* Fills c for v (a NO_MEMORY when the arena ran out, STOPPED when the request must stop). */
api_render_status api_plan_columns_of(const api_plan_view *v, const api_limits *lim, api_arena *a,
                                      api_plan_columns *c);
/* The plan's warnings as lines "code: message\n" into lines, as its JSON lists them. */
void api_plan_warnings_of(api_buf *lines, const api_plan_view *v);

#endif
