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
    /* An inverse's own figures (inverse true): its scale k*, the shift force it requires (N; NaN
     * unless the force is a constant) and its window of scales (NaN where the answer has none). */
    bool inverse;
    double scale, required_force, window_min, window_max;
    /* A plan of the coupled model instead (plan NULL): its trajectory, req->samples rows of
     * SYNC_COLUMNS (sync_coupled_solve), and its t_s (s). */
    const double *coupled;
    double coupled_t_s;
    double coupled_surface_peak; /* its hottest T_s (degC), for the figure's over_limit */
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

/* Instants a plan figure resolves when its request asked for no samples, and the most series
 * (polylines of one point an instant) it draws: speeds 3, loads 3, internal torques 2, slip
 * power, blocking safety and its clash line. */
#define API_FIGURE_SAMPLES 201
#define API_FIGURE_SERIES  11

api_render_status api_render_plan(api_buf *out, api_format fmt, const api_limits *lim,
                                  const api_plan_view *v);
api_render_status api_render_sweep(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_sweep_view *v);
/* The front at `points` points (sync_pareto_front_point), the optima and the bound of U_F. */
api_render_status api_render_pareto(api_buf *out, api_format fmt, const api_limits *lim,
                                    const sync_pareto *p, size_t points);
api_render_status api_render_batch(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_batch_row *rows, size_t n);
/* A study's n samples: t_s (NaN where a sample has none); sample i's value of toleranced member
 * j, values[i * m + j], named by its pointer parameter[j]; and whether it fails for reason k,
 * fails[i * kinds + k], named reasons[k]. The figure's histogram has `bins` bins over the sorted
 * t_s, as the JSON's summary does; the CSV has a row per sample. */
typedef struct {
    const double *t_s;
    size_t n, m, kinds;
    const char *const *parameter;
    const double *values;
    const bool *fails;
    const char *const *reasons;
} api_tolerance_view;
api_render_status api_render_tolerance(api_buf *out, api_format fmt, const api_limits *lim,
                                       const api_tolerance_view *v, size_t bins);

/* ---- A gearbox's matrix (solved by api_gearbox.c, written by api_render_gearbox.c) --------- */

/* The figures of a row, each read from its plan; the worst of each is reported. */
typedef enum {
    GB_T_S,      /* s */
    GB_WORK,     /* friction work, J */
    GB_ENERGY,   /* J/m^2 */
    GB_POWER,    /* peak, W/m^2 */
    GB_PRESSURE, /* peak, Pa */
    GB_SAFETY,   /* blocking safety, 1: the worst is the least */
    GB_FIGURES
} gb_figure;

#define GB_SKIPPED 0 /* a row not solved: the request's time budget was spent first */

/* One row of the matrix: a shift at an oil temperature. */
typedef struct {
    size_t from, to;    /* speed indices (train order) */
    size_t temperature; /* index into the oil's temperatures, SIZE_MAX without oil */
    sync_gb_shift kin;
    double drag; /* mean drag on the free member, N*m (sync_gearbox_drag) */
    bool drag_clamped, blocker_early;
    int status; /* its plan's: 200, 422, 503, or GB_SKIPPED */
    double value[GB_FIGURES], share[GB_FIGURES];
    bool has[GB_FIGURES], has_share[GB_FIGURES];
    char type[48]; /* a 422 row's problem type, else "" */
    api_buf json;  /* the row's element of the JSON answer */
} gb_row;

/* A solved gearbox: the decoded request, its train, the viscosity (mm^2/s) at each oil
 * temperature, and its rows. */
typedef struct {
    const api_gearbox *g;
    const sync_gb_train *train;
    const double *viscosity;
    const gb_row *rows;
    size_t n_rows;
} api_gearbox_view;

/* The names of the figures, as the answer's members ("t_s", ..., "safety_min"). */
extern const char *const api_gb_figure_name[GB_FIGURES];
/* "up" or "down": whether the row's shift goes to a smaller |ratio|. */
const char *api_gb_row_kind(const api_gearbox_view *v, const gb_row *r);
/* The row's mean drag (N*m), positive where it opposes the free member's rotation before the
 * shift: the answer's drag_torque. */
double api_gb_row_drag(const gb_row *r);
/* The status the answer gives a row: 200, or 422 (refused by its plan, or left unsolved by the
 * time budget, whose problem is type "/problems/work-limit"). */
int api_gb_row_status(const gb_row *r);

/* CSV: one record per row; SVG: shifts by figures and temperatures, each cell coloured by the
 * share of its limit used. */
api_render_status api_render_gearbox(api_buf *out, api_format fmt, const api_limits *lim,
                                     const api_gearbox_view *v);
/* ---- The whole shift (api_render_shift.c) ---------------------------------------------- */

/* What a sweep or a study keeps of one shift (api_shift_points.c fills it). */
typedef struct {
    sync_status status;    /* SYNC_OK, or why there is no shift */
    unsigned char outcome; /* sync_shift_outcome */
    bool has_sync;         /* phase 3 had a plan: t_s */
    bool reached_dogs, contact, stall, bump_high;
    double t_s, shift_time, sync_peak, bump_peak; /* s, s, N, N (NaN where none) */
    double bump_probability; /* with a distribution at the point: the touching share */
} api_shift_point;

/* A solved shift: its decoded request, result, trajectory (NULL without samples) and second-bump
 * distribution (NULL without one). */
typedef struct {
    const api_request *req;
    const sync_shift_result *r;
    const sync_shift_trace *tr;
    const api_bump_distribution *dist;
} api_shift_view;

/* /v1/shift as CSV (a row per trajectory instant) or SVG (the force against the travel with the
 * phases on it, and the speeds or the second bump over the dogs' position). */
api_render_status api_render_shift(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_shift_view *v);
/* A one-axis sweep of shifts as SVG: the sync force and second-bump peaks, the shift time and
 * (with a distribution) the bump probability against the parameter; pts by the axis's values. */
api_render_status api_svg_shift_sweep(api_buf *out, const api_sweep_view *v,
                                      const api_shift_point *pts);
/* A study of shifts as SVG: the histogram of the second-bump peaks of the n samples (NaN where a
 * sample touched no dog chamfer) and the bump probability (NaN when none reached the dogs). */
api_render_status api_svg_shift_tolerance(api_buf *out, const double *peaks, size_t n, size_t bins,
                                          double bump_probability);

/* ---- The SVG writer every figure uses (api_svg_kit.c) ------------------------------------- */

#define API_SVG_W 800 /* a figure's size, px */
#define API_SVG_H 500

/* A plot area: its pixels and the data range they show. */
typedef struct {
    double left, top, width, height;
    double xmin, xmax, ymin, ymax;
    int clip;                /* the id of its clipPath: series stay inside the frame */
    bool x_counts, y_counts; /* an axis of whole numbers (plans, samples): integer ticks only
                                (api_svg.c's axes) */
} api_svg_panel;

/* The plot area of a one-panel figure, width px wide, its ranges empty (api_svg_range widens). */
api_svg_panel api_svg_plot_area(double width);
/* Data to pixels (the middle of an empty range; never beyond a million pixels). */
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
/* A dashed vertical marker with its label in row `row` (0 the nearest) above the frame. */
void api_svg_vline(api_buf *b, const api_svg_panel *p, double x, const char *colour,
                   const char *label, int row);
/* The document's start with its title (API_SVG_H, or h px high), and its end. */
void api_svg_begin(api_buf *b, const char *title);
void api_svg_begin_sized(api_buf *b, const char *title, double h);
void api_svg_end(api_buf *b);
/* n doubles of arena memory (NULL, and the arena failed, when it ran out). */
double *api_svg_doubles(api_arena *a, size_t n);
/* What a histogram says: its title and x axis, what it writes when no sample has a value, how
 * the samples with and without one are named ("m of n samples HAVE; n - m LACK"), and a note
 * (NULL: none) under its legend. */
typedef struct {
    const char *title, *xlabel, *empty, *have, *lack, *note;
} api_svg_histogram_text;
/* A histogram of the non-NaN values of x[0 .. n) in `bins` bins, as a tolerance summary bins
 * them, with p5, p50 and p95 marked above the frame, its legend and notes right of it, whole
 * counts on its axis (api_svg.c). */
void api_svg_histogram(api_buf *b, api_arena *a, const double *x, size_t n, size_t bins,
                       const api_svg_histogram_text *txt);
/* The end of a figure drawn with arena a: DONE, or NO_MEMORY when a or out failed. */
api_render_status api_svg_finished(api_arena *a, const api_buf *out);
/* Five colours the figures share. */
extern const char *const api_svg_palette[5];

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

/* A front: its points (the first objective, the second, the level of the second each was
 * solved at), the variables' values, the constraints active at each; the two ends, the
 * request's own design, and the answer's warnings ("code: message\n" lines). */
typedef struct {
    const char *name[2], *unit[2];
    size_t n;
    double f[API_MAX_OPTIMIZE_FRONT_POINTS][2], level[API_MAX_OPTIMIZE_FRONT_POINTS];
    bool feasible[API_MAX_OPTIMIZE_FRONT_POINTS];
    size_t n_var;
    const char *var[SYNC_OPT_MAX_VARIABLES]; /* pointers */
    double x[API_MAX_OPTIMIZE_FRONT_POINTS][SYNC_OPT_MAX_VARIABLES];
    size_t m;
    const char *con[SYNC_OPT_MAX_CONSTRAINTS];      /* given_at pointers */
    uint32_t active[API_MAX_OPTIMIZE_FRONT_POINTS]; /* bit i: constraint i; bit m: the level */
    double end[2][2];                               /* end o's two objectives */
    bool has_before;
    double before[2];
    const char *warnings; /* may be "" */
} api_front_view;

/* CSV: a row per front point (point, both objectives and the level in their units, feasible,
 * each variable under its pointer and unit, the active constraints); SVG: the front over the
 * two objectives, its ends and the request's design marked, the warnings above
 * (api_render_optimize_front.c). */
api_render_status api_render_front(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_front_view *v);

/* A bundle's figure then table, after its JSON answer in out: svg_call and csv_call write to
 * `part` (a buffer this macro declares); each is appended as a JSON string member ,"svg":"…" and
 * ,"csv":"…" by api_render_bundle_part, which frees part. Returns from the calling function. */
api_render_status api_render_bundle_part(api_buf *out, const char *name, api_buf *part,
                                         api_render_status st);
#define API_RENDER_BUNDLE(out, svg_call, csv_call)                                                 \
    do {                                                                                           \
        api_buf part;                                                                              \
        api_buf_init(&part);                                                                       \
        api_render_status bundle_st = api_render_bundle_part(out, "svg", &part, svg_call);         \
        if (bundle_st != API_RENDER_DONE) {                                                        \
            return bundle_st;                                                                      \
        }                                                                                          \
        api_buf_init(&part);                                                                       \
        return api_render_bundle_part(out, "csv", &part, csv_call);                                \
    } while (0)

/* ---- The two writers (api_csv.c, api_svg.c), and what they share (api_render_loads.c) ---- */

api_render_status api_csv_plan(api_buf *out, const api_limits *lim, const api_plan_view *v);
api_render_status api_csv_sweep(api_buf *out, const api_limits *lim, const api_sweep_view *v);
api_render_status api_csv_pareto(api_buf *out, const api_limits *lim, const sync_pareto *p,
                                 size_t points);
api_render_status api_csv_batch(api_buf *out, const api_limits *lim, const api_batch_row *rows,
                                size_t n);
api_render_status api_csv_tolerance(api_buf *out, const api_limits *lim,
                                    const api_tolerance_view *v);
api_render_status api_svg_plan(api_buf *out, const api_limits *lim, const api_plan_view *v);
api_render_status api_svg_sweep(api_buf *out, const api_limits *lim, const api_sweep_view *v);
api_render_status api_svg_pareto(api_buf *out, const sync_pareto *p, size_t points);
api_render_status api_svg_batch(api_buf *out, const api_batch_row *rows, size_t n);
api_render_status api_svg_tolerance(api_buf *out, const double *t_s, size_t n, size_t bins);

/* s as XML character data or attribute text (& < > " escaped), appended to b; as an RFC 4180
 * field, quoted (quotes doubled) when it holds a comma, quote or line break (api_render_text.c). */
void api_svg_text(api_buf *b, const char *s);
void api_csv_text(api_buf *b, const char *s);

/* M_F and Q_c = M_F - M_v - M_d of a decoded request at time t (s), N*m. */
void api_render_loads_at(const api_request *req, double t, double *control, double *comfort);

#endif
