/* api_render.c - the forms' entry points: each answer to its CSV or its SVG writer, or both. */
#include "api_render.h"

/* One part of a bundle, written aside then appended to out as a JSON member ,"name":"…". */
api_render_status api_render_bundle_part(api_buf *out, const char *name, api_buf *part,
                                         api_render_status st) {
    if (st == API_RENDER_DONE && part->failed) {
        st = API_RENDER_NO_MEMORY;
    }
    if (st == API_RENDER_DONE) {
        api_buf_printf(out, ",\"%s\":", name);
        api_buf_string(out, part->data, part->len);
    }
    api_buf_free(part);
    return st;
}

api_render_status api_render_plan(api_buf *out, api_format fmt, const api_limits *lim,
                                  const api_plan_view *v) {
    if (fmt == API_FORMAT_BUNDLE) {
        API_RENDER_BUNDLE(out, api_svg_plan(&part, lim, v), api_csv_plan(&part, lim, v));
    }
    return fmt == API_FORMAT_CSV ? api_csv_plan(out, lim, v) : api_svg_plan(out, lim, v);
}

api_render_status api_render_sweep(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_sweep_view *v) {
    if (fmt == API_FORMAT_BUNDLE) {
        API_RENDER_BUNDLE(out, api_svg_sweep(&part, lim, v), api_csv_sweep(&part, lim, v));
    }
    return fmt == API_FORMAT_CSV ? api_csv_sweep(out, lim, v) : api_svg_sweep(out, lim, v);
}

api_render_status api_render_pareto(api_buf *out, api_format fmt, const api_limits *lim,
                                    const sync_pareto *p, size_t points) {
    if (fmt == API_FORMAT_BUNDLE) {
        API_RENDER_BUNDLE(out, api_svg_pareto(&part, p, points),
                          api_csv_pareto(&part, lim, p, points));
    }
    return fmt == API_FORMAT_CSV ? api_csv_pareto(out, lim, p, points)
                                 : api_svg_pareto(out, p, points);
}

api_render_status api_render_batch(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_batch_row *rows, size_t n) {
    if (fmt == API_FORMAT_BUNDLE) {
        API_RENDER_BUNDLE(out, api_svg_batch(&part, rows, n), api_csv_batch(&part, lim, rows, n));
    }
    return fmt == API_FORMAT_CSV ? api_csv_batch(out, lim, rows, n) : api_svg_batch(out, rows, n);
}

api_render_status api_render_tolerance(api_buf *out, api_format fmt, const api_limits *lim,
                                       const api_tolerance_view *v, size_t bins) {
    if (fmt == API_FORMAT_BUNDLE) {
        API_RENDER_BUNDLE(out, api_svg_tolerance(&part, v->t_s, v->n, bins),
                          api_csv_tolerance(&part, lim, v));
    }
    return fmt == API_FORMAT_CSV ? api_csv_tolerance(out, lim, v)
                                 : api_svg_tolerance(out, v->t_s, v->n, bins);
}
