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
/* The whole shift (api_shift.c): a plan with actuation and the shift member. */
int api_shift_endpoint(const cJSON *root, const api_limits *lim, api_buf *out);

/* ---- A shift as a point of a sweep or a sample of a study (api_shift_points.c) ------------- */

/* One shift's working memory: its result and the profiles' workspace (arena). */
typedef struct {
    sync_shift_result *result;
    double *work;
    size_t work_len;
} api_shift_slot;

bool api_shift_slot_alloc(api_arena *a, const api_request *req, api_shift_slot *s);
/* sync_shift_solve of the request as it stands, with spec (the request's, or a copy). */
sync_status api_shift_run(const api_request *req, const sync_shift_spec *spec, api_shift_slot *s,
                          sync_shift_trace *tr);

/* What a sweep or a study keeps of one shift. */
typedef struct {
    sync_status status;    /* SYNC_OK, or why there is no shift */
    unsigned char outcome; /* sync_shift_outcome */
    bool has_sync;         /* phase 3 had a plan: t_s */
    bool reached_dogs, contact, stall, bump_high;
    double t_s, shift_time, sync_peak, bump_peak; /* s, s, N, N (NaN where none) */
    double bump_probability; /* with a distribution at the point: the touching share */
} api_shift_point;

/* A study's shift memory (arena): a point for each of n items, a slot for each worker. */
bool api_shift_study_alloc(api_arena *a, const api_request *req, size_t n, size_t workers,
                           api_shift_point **pts, api_shift_slot **slots);

/*
 * Solves the request's shift (validated) into p: at `position` (rad) when it is finite, else at
 * the request's own; with a uniform distribution, every position of it and the worst one's
 * figures (the highest bump, touching positions first) with the bump probability.
 */
void api_shift_point_solve(const api_request *req, api_shift_slot *s, double position,
                           api_shift_point *p);
/* ,"shift":{shift_time, sync_force_peak, second_bump_peak, bump_probability, outcome,
 * second_bump_contact}: arrays shaped like a sweep's t_s (rows of n1 for two axes). */
void api_encode_shift_points(api_buf *out, const api_shift_point *pts, size_t n0, size_t n1,
                             size_t n_axes);
/* A study of shifts: ,"shift_time", "sync_force_peak" and "second_bump_peak" (over the samples
 * that touched a dog chamfer) summaries and ,"bump_probability" (scratch: n doubles). */
void api_shift_study_report(api_buf *out, const api_shift_point *pts, size_t n, double *scratch);
/* The nominal shift of a study into *p and its phase 3's t_s (NaN without one); 0, or the status
 * of the refusal written to out (422 work or range, 503 memory). */
int api_shift_nominal(api_arena *a, const api_request *req, api_buf *out, api_shift_point *p,
                      double *t_s);
/* ,"shift_time":[...],"second_bump_peak":[...]: each sample's, null without it. */
void api_shift_study_samples(api_buf *out, const api_shift_point *pts, size_t n);

#endif
