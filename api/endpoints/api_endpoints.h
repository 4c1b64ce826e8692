/* api_endpoints.h - each endpoint: a request decoded, solved and answered; large ones shared. */
#ifndef API_ENDPOINTS_H
#define API_ENDPOINTS_H

#include "../encode/api_encode.h"

#include <stdatomic.h>

/* ---- Sharing a request's items over the executor's threads (api_share.c) -------------------- */

/*
 * Items 0 .. n - 1 handed out in chunks to whichever worker asks next; the time budget is
 * checked before every item but the first, and once one worker finds it spent, no worker starts
 * another item. Safe to use from any number of threads at once.
 */
typedef struct {
    _Atomic size_t next;
    _Atomic bool out_of_time;
    size_t n, chunk;
    double started;
    const api_limits *lim;
} api_share;

void api_share_init(api_share *s, const api_limits *lim, size_t n, size_t chunk);
/* The next chunk [*begin, *end); false when every item has been handed out. */
bool api_share_claim(api_share *s, size_t *begin, size_t *end);
/* Whether item k must not start because the request's time is spent (never for k = 0). */
bool api_share_out_of_time(api_share *s, size_t k);
/* Workers worth starting for n items of which each worker should get at least min_items: 1
 * without an executor. */
size_t api_share_workers(const api_limits *lim, size_t n, size_t min_items);
/* fn(ctx, w) for w < workers, via the executor when workers > 1, else on this thread. */
void api_share_run(const api_limits *lim, size_t workers, api_task_fn fn, void *ctx);
/*
 * A worker's own copy of a request that main already decoded and validated: *own initialized
 * (free it with api_ctx_free whatever the result), the request decoded again from root into
 * *req with main's extra members, and main's watched members bound anew in watch[] (as many as
 * main watches). False when that fails, which can only be memory: the worker then takes no items.
 */
bool api_share_decode(const api_request_ctx *main, const cJSON *root, api_request_ctx *own,
                      api_watch *watch, api_request *req);

/* ---- Endpoints ------------------------------------------------------------------------------- */

/*
 * Each solves one request object and writes its answer (or problem document) to out; returns the
 * HTTP status (200, 422, or 503 when memory ran out). api_plan_node also serves each plan of a
 * batch, its pointers under prefix.
 */
int api_plan_node(const cJSON *node, const char *prefix, const api_limits *lim, api_buf *out);
int api_pareto_endpoint(const cJSON *root, const api_limits *lim, api_buf *out);
/* One axis of a sweep. */
typedef struct {
    const char *parameter;
    double *values; /* arena */
    size_t count;
    char pointer[16]; /* of the axis in the request: "/sweep" or "/sweep/1" */
    bool has_values;  /* given as values (else from, to and count) */
} sweep_axis;

/*
 * Decodes the sweep member (one axis object or an array of one or two) into axes[0..*n_axes),
 * binding each axis's member to c->dec.watch[a] (its node; the decoder later finds the slot).
 * Adds a problem, with its pointer, for everything wrong; false when there was any.
 */
bool api_sweep_axes(api_request_ctx *c, const cJSON *root, const cJSON *sweep, sweep_axis *axes,
                    size_t *n_axes);
int api_sweep_endpoint(const cJSON *root, const api_limits *lim, api_buf *out);
int api_batch_endpoint(const cJSON *root, const api_limits *lim, api_buf *out);
int api_inverse_endpoint(const cJSON *root, const api_limits *lim, api_buf *out);
int api_tolerance_endpoint(const cJSON *root, const api_limits *lim, api_buf *out);

/* ---- POST /v1/gearbox (api_gearbox.c solves the rows, api_gearbox_answer.c writes them) ------ */

/* The figures of a row, each read from its plan's answer; the worst of each is reported. */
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
    api_buf json; /* the row's element of the answer */
} gb_row;

typedef struct {
    const api_limits *lim;
    const api_gearbox *g;
    sync_gb_train *train;
    double viscosity[SYNC_GEARBOX_MAX_TEMPERATURES]; /* mm^2/s at each oil temperature */
    gb_row *rows;
    size_t n_rows;
    api_share share;
} gb_job;

int api_gearbox_endpoint(const cJSON *root, const api_limits *lim, api_buf *out);
/* The names of the figures, as the answer's members ("t_s", ..., "safety_min"). */
extern const char *const api_gb_figure_name[GB_FIGURES];
/* A row's element up to its status: shift, synchronizer, oil, speeds, inertia, drag. */
void api_gb_row_head(api_buf *b, const gb_job *job, const gb_row *r);
/* ,"t_s":...,"safety_min":...,"limit_share":{...} of a row (null where a figure is absent). */
void api_gb_row_figures(api_buf *b, const gb_row *r);
/* The answer of a solved gearbox into out: speeds, oil, counts, worst rows, warnings, rows (each
 * row's element moved from its buffer). Returns 200, or 503 when memory ran out. */
int api_gearbox_answer(gb_job *job, api_buf *out);

#endif
