/* api_render.h - an answer in another form: CSV (RFC 4180) and SVG figures, from the core's
 * results. */
#ifndef API_RENDER_H
#define API_RENDER_H

#include "../encode/api_encode.h"

/*
 * The renderers write a 200 answer as CSV or SVG straight from what the endpoint solved (never
 * by reading its JSON back), every number exactly the double the JSON would print, so that the
 * memory they take is about the size of what they write. They check lim's deadline and executor
 * (api_stop_requested) every 1024 rows and between series, and return:
 */
typedef enum {
    API_RENDER_DONE,      /* out holds the answer */
    API_RENDER_NO_MEMORY, /* a 503: memory ran out */
    API_RENDER_STOPPED    /* the request's time ran out, or it was stopped: out is to be dropped */
} api_render_status;

/* A solved plan: the decoded request (its loads give M_F and Q_c at each instant, the control
 * as solved), the plan, its design figures (NULL without actuation), and for an inverse its
 * target (s; 0 for a plan). */
typedef struct {
    const api_request *req;
    const sync_plan *plan;
    const sync_design *design;
    double target;
    /* A plan of the coupled model instead (plan NULL): its trajectory, req->samples rows of
     * SYNC_COLUMNS (sync_coupled_solve), and its t_s (s). */
    const double *coupled;
    double coupled_t_s;
} api_plan_view;

/* A sweep: one or two axes (parameter pointer and values), t_s of every point by the first
 * axis, and per point 0 where t_s holds or the index of its reason code in codes. */
typedef struct {
    size_t n_axes;
    const char *parameter[2];
    const double *values[2];
    size_t count[2];
    const double *t_s;
    const unsigned char *reason;
    const char *const *codes;
} api_sweep_view;

/* One plan of a batch as its CSV row and figure need it. */
typedef struct {
    int status;    /* 200, or the status of its problem document */
    char type[48]; /* the problem's type when status is not 200, else "" */
    double t_s, comfort_mean, comfort_max, rms_sleeve_ring, rms_ring_gear, speed_residual;
    bool has_residual; /* check.speed_residual is a number (else null) */
} api_batch_row;

api_render_status api_render_plan(api_buf *out, api_format fmt, const api_limits *lim,
                                  const api_plan_view *v);
api_render_status api_render_sweep(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_sweep_view *v);
/* The front at `points` points (sync_pareto_front_point), the optima and the bound of U_F. */
api_render_status api_render_pareto(api_buf *out, api_format fmt, const api_limits *lim,
                                    const sync_pareto *p, size_t points);
api_render_status api_render_batch(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_batch_row *rows, size_t n);
/* A study's n samples of t_s (NaN where a sample has none); the figure's histogram has `bins`
 * bins over the sorted ones, as the JSON's summary does. */
api_render_status api_render_tolerance(api_buf *out, api_format fmt, const api_limits *lim,
                                       const double *t_s, size_t n, size_t bins);

/* An optimisation's answer: a row per variable (its value in [lower, upper]) and per constraint
 * (its value against its bound), each with the value before, its multiplier and whether it is
 * active (at a bound). */
typedef struct {
    const char *name, *unit; /* a variable's pointer; a constraint's figure and its unit */
    double value, before, lower, upper, bound, multiplier;
    bool at_most, active;
} api_optimize_row;

typedef struct {
    const char *objective, *unit;
    double value, before;
    size_t n, m;
    api_optimize_row var[SYNC_OPT_MAX_VARIABLES], con[SYNC_OPT_MAX_CONSTRAINTS];
} api_optimize_view;

/* CSV: a row for the objective, each variable and each constraint; SVG: every row's use of its
 * range or bound, before and after (api_render_optimize.c). */
api_render_status api_render_optimize(api_buf *out, api_format fmt, const api_limits *lim,
                                      const api_optimize_view *v);

/* ---- The two writers (api_csv.c, api_svg.c), and what they share (api_render_loads.c) ---- */

api_render_status api_csv_plan(api_buf *out, const api_limits *lim, const api_plan_view *v);
api_render_status api_csv_sweep(api_buf *out, const api_limits *lim, const api_sweep_view *v);
api_render_status api_csv_pareto(api_buf *out, const api_limits *lim, const sync_pareto *p,
                                 size_t points);
api_render_status api_csv_batch(api_buf *out, const api_limits *lim, const api_batch_row *rows,
                                size_t n);
api_render_status api_csv_tolerance(api_buf *out, const api_limits *lim, const double *t_s,
                                    size_t n);
api_render_status api_svg_plan(api_buf *out, const api_limits *lim, const api_plan_view *v);
api_render_status api_svg_sweep(api_buf *out, const api_limits *lim, const api_sweep_view *v);
api_render_status api_svg_pareto(api_buf *out, const sync_pareto *p, size_t points);
api_render_status api_svg_batch(api_buf *out, const api_batch_row *rows, size_t n);
api_render_status api_svg_tolerance(api_buf *out, const double *t_s, size_t n, size_t bins);

/* M_F and Q_c = M_F - M_v - M_d of a decoded request at time t (s), N*m. */
void api_render_loads_at(const api_request *req, double t, double *control, double *comfort);

#endif
