/* api_render.c - the forms' entry points: each answer to its CSV or its SVG writer. */
#include "api_render.h"

api_render_status api_render_plan(api_buf *out, api_format fmt, const api_limits *lim,
                                  const api_plan_view *v) {
    return fmt == API_FORMAT_CSV ? api_csv_plan(out, lim, v) : api_svg_plan(out, lim, v);
}

api_render_status api_render_sweep(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_sweep_view *v) {
    return fmt == API_FORMAT_CSV ? api_csv_sweep(out, lim, v) : api_svg_sweep(out, lim, v);
}

api_render_status api_render_pareto(api_buf *out, api_format fmt, const api_limits *lim,
                                    const sync_pareto *p, size_t points) {
    return fmt == API_FORMAT_CSV ? api_csv_pareto(out, lim, p, points)
                                 : api_svg_pareto(out, p, points);
}

api_render_status api_render_batch(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_batch_row *rows, size_t n) {
    return fmt == API_FORMAT_CSV ? api_csv_batch(out, lim, rows, n) : api_svg_batch(out, rows, n);
}

api_render_status api_render_tolerance(api_buf *out, api_format fmt, const api_limits *lim,
                                       const double *t_s, size_t n, size_t bins) {
    return fmt == API_FORMAT_CSV ? api_csv_tolerance(out, lim, t_s, n)
                                 : api_svg_tolerance(out, t_s, n, bins);
}
