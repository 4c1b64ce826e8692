/* api_endpoints.h - each endpoint: a request decoded, solved and answered; large ones shared. */
#ifndef API_ENDPOINTS_H
#define API_ENDPOINTS_H

#include "../render/api_render.h"

#include <stdalign.h>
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
    double started, deadline; /* deadline: 0 for none */
    const api_limits *lim;
} api_share;

/* The request's sync_budget callback (api_share.c): true once its work deadline has passed or
 * its client has gone; lim is the request's const api_limits *, given as the budget's ctx. */
bool api_work_budget_stops(void *lim);

void api_share_init(api_share *s, const api_limits *lim, size_t n, size_t chunk);
/* The next chunk [*begin, *end); false when every item has been handed out. */
bool api_share_claim(api_share *s, size_t *begin, size_t *end);
/* Whether item k must not start because the request's time is spent or its executor stops it
 * (never for k = 0). A checkpoint: the executor may run other work in it. */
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

/* ---- A request solved item by item over threads: sweeps and studies (api_study.c) ---------- */

#define API_MAX_WATCH API_MAX_TOLERANCES /* members one sweep or study varies */

/*
 * One worker of a study: a copy of the request of its own (worker 0 uses the endpoint's), whose
 * watched members it sets item by item, and a scratch arena for the problems of one item (they
 * explain that item only, so that an invalid item costs the request no memory).
 */
typedef struct {
    api_request_ctx own;
    api_watch own_watch[API_MAX_WATCH];
    api_request own_req;
    api_request_ctx *c; /* the context and request this worker uses */
    api_request *req;
    bool decoded; /* false: out of memory, the other workers take its items */
    void *data;   /* the endpoint's own per-worker state */
    api_arena scratch;
    alignas(max_align_t) unsigned char scratch_first[1024];
} api_study_worker;

typedef struct api_study api_study;
/* Sets item k's members on worker w and solves it, or (out_of_time) records that it was not. */
typedef void (*api_study_item_fn)(api_study *s, api_study_worker *w, size_t k, bool out_of_time);

struct api_study {
    api_request_ctx *c; /* the endpoint's context and request, decoded and valid */
    api_request *req;
    const cJSON *root;
    size_t n;     /* items */
    bool prepare; /* a watched member lies in a table: prepare the tables for every item */
    void *job;    /* the endpoint's own */
    api_study_item_fn item;
    api_study_worker *workers;
    size_t n_workers;
    api_share share;
};

/*
 * After the request decoded: a problem at where[a] + "/parameter" for each watched member that
 * did not bind to a number t_s depends on (`what` says what that excludes); false when any.
 */
bool api_study_bound(api_request_ctx *c, char (*where)[24], const char *what);
/*
 * Binds d->watch[i] to the number the JSON Pointer `parameter` (a member's value, at the current
 * path's "parameter") names in root; a problem there when it is no string, points under
 * own_prefix (the endpoint's own member: inside_msg), does not resolve, is no number, or names
 * a member watch[0 .. i) has (again_msg). Returns the pointer's text, or NULL after a problem.
 */
const char *api_study_bind(api_decoder *d, const cJSON *root, const cJSON *parameter, size_t i,
                           const char *own_prefix, const char *inside_msg, const char *again_msg);
/*
 * Sets up the workers for n items (at least min_items each): worker 0 the endpoint's own
 * context, the others their own decoded copies. False (and c's arena failed) when memory ran out.
 */
bool api_study_begin(api_study *s, size_t min_items);
/* Calls s->item for every item, in chunks, on every worker; the time budget as api_share says. */
void api_study_run(api_study *s, size_t chunk);
/* Frees the workers' own copies; a worker's memory failure marks the endpoint's arena failed. */
void api_study_end(api_study *s);

/* Revalidates the item as it stands in w's request, its problems in w's scratch arena (read them
 * in c->probs until api_study_item_done). True when valid. */
bool api_study_revalidate(api_study *s, api_study_worker *w);
/* Forgets the item's problems and empties the scratch arena. */
void api_study_item_done(api_study_worker *w);

/* ---- Endpoints ------------------------------------------------------------------------------- */

/*
 * Each solves one request object and writes its answer in the form fmt (JSON, or CSV or SVG
 * made from its results by the renderers), or its problem document (always JSON), to out;
 * returns the HTTP status (200, 422, or 503 when memory ran out). api_plan_node also serves each
 * plan of a batch, its pointers under prefix.
 */
int api_plan_node(const cJSON *node, const char *prefix, const api_limits *lim, api_format fmt,
                  api_buf *out);
/* A plan whose whole work is a closed form of bounded size - constant loads, no actuation, at
 * most API_CLOSED_FORM_SAMPLES samples: microseconds, less than handing it to another thread -
 * answered as api_plan_node would; or a request refused by its decoding (its 422). Returns 0,
 * writing nothing, for every other (valid) plan. */
#define API_CLOSED_FORM_SAMPLES 1000
int api_plan_closed_form(const cJSON *node, const api_limits *lim, api_format fmt, api_buf *out);
/* A plan of a batch as its CSV row and figure need it: solved, checked as its JSON would be
 * (a 422 for a number that would not be finite), *row filled; its problem document, if any,
 * goes to scratch, and with keep_json its plan's JSON answer too. Returns the status. */
int api_plan_row(const cJSON *node, const char *prefix, const api_limits *lim, api_buf *scratch,
                 api_batch_row *row, bool keep_json);
/* Whether every number of /v1/plan's JSON of this solved plan would be finite (the trajectory
 * scanned, not kept): what decides between a 200 and a 422 when the answer is CSV or SVG. */
bool api_plan_numbers_finite(const api_request *req, const sync_plan *plan,
                             const sync_design *design);
/* The status of a rendered answer: 200; 422 (what was written from `start` on replaced by the
 * budget's problem, `what` saying where it ran out) when it was stopped; 503 out of memory. */
int api_render_answer(api_render_status st, api_buf *out, size_t start, const api_limits *lim,
                      const char *what);
/* An upper bound on the bytes of the answer a request asks for, in form fmt, from its members
 * (samples, plans, points, axes, count) before any work; `why` (unless NULL) gets what makes it
 * up. */
size_t api_answer_bound(api_endpoint ep, api_format fmt, const cJSON *root, const api_limits *lim,
                        char *why, size_t why_size);
/* A decoded coupled plan request solved and answered in form fmt (api_plan_coupled.c); status
 * as above; *t_s (when not NULL) the plan's t_s. */
int api_plan_coupled(api_request_ctx *c, api_request *req, const char *prefix,
                     const api_limits *lim, api_format fmt, api_buf *out, double *t_s);
int api_pareto_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out);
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
int api_sweep_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out);
int api_batch_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out);
int api_inverse_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out);
/* The inverse problem of a decoded coupled request, answered in form fmt (api_inverse_coupled.c).
 */
int api_inverse_coupled(api_request_ctx *c, api_request *req, double target, const api_limits *lim,
                        api_format fmt, api_buf *out);
int api_tolerance_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out);
/* The whole shift (api_shift.c): a plan with actuation and the shift member. */
int api_shift_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out);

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
/* The best design within the request's bounds and limits (api_optimize.c). */
int api_optimize_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out);

/* ---- POST /v1/gearbox (api_gearbox.c solves the rows, api_gearbox_answer.c writes them) ------ */

/* A gearbox being solved: its request, train, viscosities and rows (the types: api_render.h). */
typedef struct {
    const api_limits *lim;
    const api_gearbox *g;
    sync_gb_train *train;
    double viscosity[SYNC_GEARBOX_MAX_TEMPERATURES]; /* mm^2/s at each oil temperature */
    gb_row *rows;
    size_t n_rows;
    api_share share;
    api_arena *arena; /* the request's: for the problem of an answer taken back */
} gb_job;

int api_gearbox_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out);
/* A row's element up to its status: shift, synchronizer, oil, speeds, inertia, drag. */
void api_gb_row_head(api_buf *b, const gb_job *job, const gb_row *r);
/* ,"t_s":...,"safety_min":...,"limit_share":{...} of a row (null where a figure is absent). */
void api_gb_row_figures(api_buf *b, const gb_row *r);
/* The answer of a solved gearbox into out in the form fmt: JSON (speeds, oil, counts, worst
 * rows, warnings, rows, each row's element moved from its buffer), or CSV or SVG of its rows.
 * Returns 200, 422 when the time budget ran out while writing, or 503 when memory ran out. */
int api_gearbox_answer(gb_job *job, api_format fmt, api_buf *out);
/* The type of the problem document written to doc from start on ("" if none), into type. */
void api_problem_type_of(const api_buf *doc, size_t start, char *type, size_t size);

#endif
