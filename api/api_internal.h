/* api_internal.h - what the api layer's translation units share; not part of the API. */
#ifndef API_INTERNAL_H
#define API_INTERNAL_H

#include "api.h"
#include "../core/sync.h"

#include <cjson/cJSON.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>

/* ---- Arena: many small allocations freed together ------------------------------------------- */

typedef struct api_arena_chunk api_arena_chunk;

typedef struct {
    api_arena_chunk *head;
    bool failed;
} api_arena;

void api_arena_init(api_arena *a);
/* An arena whose first chunk is the caller's size bytes at buf (usually on its stack), which
 * must outlive the arena; more chunks come from malloc as usual. */
void api_arena_init_buffer(api_arena *a, void *buf, size_t size);
/* Zeroed memory that lives until api_arena_free; NULL (and failed set) when memory runs out. */
void *api_arena_alloc(api_arena *a, size_t bytes);
char *api_arena_strdup(api_arena *a, const char *s, size_t n);
void api_arena_free(api_arena *a);

/* ---- Parsing (api_json_parse.c) ------------------------------------------------------------ */

/*
 * The tree of a text that api_json_check accepted (anything else is undefined): the same nodes,
 * strings and numbers as cJSON_ParseWithLength gives, in one pass and mostly without strtod.
 * NULL when memory runs out. Free it with cJSON_Delete (or with its pool).
 */
cJSON *api_json_parse(const char *s, size_t len);

/* ---- cJSON's allocations of one request (api_json_pool.c) ---------------------------------- */

/*
 * Between begin and end, cJSON's allocations on this thread come from `first` (size bytes,
 * owned by the caller, usually on its stack) and then from 64 kB blocks, and its frees cost
 * nothing; end frees the blocks. Trees parsed inside must be deleted (or no longer used) by end.
 * Pools nest. Without api_init (which installs the hooks) cJSON uses malloc as before.
 */
typedef struct api_json_pool {
    unsigned char *base;
    size_t used, cap;
    struct api_json_block *blocks;
    struct api_json_pool *outer;
    bool served; /* it gave cJSON memory: the hooks are installed */
} api_json_pool;

void api_json_pool_begin(api_json_pool *p, void *first, size_t size);
/* Deletes a tree parsed while p was active on this thread: nothing to walk when the pool holds
 * it (api_json_pool_end frees it with the pool), cJSON_Delete otherwise. */
void api_json_delete(api_json_pool *p, cJSON *tree);
void api_json_pool_end(api_json_pool *p);

/* ---- Problems -------------------------------------------------------------------------------- */

typedef struct {
    const char *pointer;
    const char *detail;
} api_problem_item;

typedef struct {
    api_problem_item *items; /* the first `cap` problems */
    size_t count, cap;       /* count: all found, listed or not */
    api_arena *arena;
} api_problems;

void api_problems_init(api_problems *p, api_arena *arena, size_t cap);
/* Adds a problem (copied into the arena). A NULL pointer (a path whose buffer ran out of memory)
 * marks the arena failed, so that the request is answered 503. */
void api_problem_add(api_problems *p, const char *pointer, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Whether one of the first `first` problems names pointer or a member above it. */
bool api_problems_has(const api_problems *p, const char *pointer, size_t first);

/* Writes an RFC 9457 document; `errors` may be NULL; `extra` (may be NULL) is raw JSON members
 * ("\"horizon\":60") added at the end. */
void api_write_problem(api_buf *out, int status, const char *type, const char *title,
                       const char *detail, const api_problems *errors, const char *extra);

/* ---- Decoded requests ------------------------------------------------------------------------ */

typedef enum { API_KIND_PLAN, API_KIND_PARETO } api_kind;

/* An inertia given as components reflected to the synchronizer's axis (sum J_k ratio_k^2). */
typedef struct {
    double *inertia, *ratio;    /* arena, n each; ratio 1 where not given */
    unsigned char *ratio_given; /* per component */
    size_t n;                   /* 0: the inertia was one number */
} api_components;

/* The actuation member: what produces loads.control, and the design checks it asks for. */
typedef struct {
    bool present;
    sync_actuation a;
    sync_profile force; /* shift_force, N: terms in the arena */
    bool ratio_given, efficiency_given;
    double k;              /* N*m of control per N of shift force, set by api_revalidate */
    sync_term *control;    /* the control terms derived from force (arena, force.count) */
    double **table_values; /* per control term: its scaled table values (arena), or NULL */
} api_actuation;

typedef struct {
    sync_system sys;
    sync_options opt;
    api_components components[3]; /* sleeve, ring, gear */
    api_actuation act;
    size_t samples;
    bool gradient;
    bool profile_was_number[3];        /* by sync_load: the profile was one number */
    unsigned char *term_was_number[3]; /* by sync_load, per term: a number in the terms array */
    double control_max;                /* pareto */
    double time_weight;
    size_t points;
} api_request;

/* Where a sweep writes: the cJSON node it names and the double it decodes into. */
typedef struct {
    const cJSON *node;
    double *slot;
} api_watch;

#define API_MAX_EXTRA 4 /* endpoint-specific top-level members of a plan request */

typedef struct {
    api_arena *arena;
    api_problems *problems;
    const api_limits *limits;
    api_buf path; /* the JSON Pointer of the node being decoded */
    api_watch *watch;
    size_t n_watch;
    const char *const *extra; /* top-level members the endpoint handles itself ("sweep", ...) */
    size_t n_extra;           /* at most API_MAX_EXTRA */
} api_decoder;

/*
 * Decodes a plan or pareto request object at the decoder's current path into *req (terms and
 * tables in the arena), adds a problem for everything wrong with it, types and ranges alike,
 * and prepares its tables when it is valid. Returns true when no problem was found.
 */
bool api_decode_request(api_decoder *d, const cJSON *node, api_kind kind, api_request *req);

/* ---- Decoding helpers (api_decode.c), shared with api_decode_design.c ------------------------ */

#define API_MAX_COMPONENTS 64 /* components of one reflected inertia */

/* A problem at the current path plus key (NULL: the path itself). */
void api_decode_problem_at(api_decoder *d, const char *key, const char *detail);
/* "must be <expected>, not <what n is>" at the current path plus key. */
void api_decode_type_problem(api_decoder *d, const char *key, const cJSON *n, const char *expected);
/* Checks node is an object whose members are among names[0..n); found[i] gets each (or NULL);
 * unknown and duplicate members are problems. False when node is not an object. */
bool api_decode_members(api_decoder *d, const cJSON *node, const char *key,
                        const char *const *names, size_t n, const cJSON **found);
/* A finite number at member key (bound to a sweep's watch); NaN and a problem otherwise. */
void api_decode_number(api_decoder *d, const cJSON *node, const char *key, double *dst,
                       bool required, double fallback);
/* A profile (a number or an array of terms) at member key into *p. */
void api_decode_profile(api_decoder *d, const cJSON *node, const char *key, sync_profile *p,
                        bool *was_number, unsigned char **term_was_number, bool required);
/* Adds the core's issues as problems at the current path (skipping members the first `decoded`
 * problems already name). */
void api_decode_issues(api_decoder *d, const api_request *req, const sync_issue *issues, size_t n,
                       size_t decoded);

/* An inertia at member key: a number, or an array of {inertia, ratio} components. */
void api_decode_inertia(api_decoder *d, const cJSON *node, const char *key, double *dst,
                        api_components *comp);
/* The actuation member: shift force, linkage, cones, blocker, limits. */
void api_decode_actuation(api_decoder *d, const cJSON *node, api_request *req, api_kind kind);
/* What is derived before validation: inertias from their components, the control profile from
 * the shift force (scaled by n mu R_m ratio efficiency / sin alpha). False with problems added
 * when a component or the actuation is invalid. */
bool api_derive(api_decoder *d, api_request *req);

/* Validates a decoded request again (after a sweep changed it); adds problems to d; prepares the
 * tables again when `prepare` and it is valid. */
bool api_revalidate(api_decoder *d, api_request *req, api_kind kind, bool prepare);

/* Pointer tokens. */
void api_path_push_key(api_buf *path, const char *key);
void api_path_push_index(api_buf *path, size_t index);
void api_path_pop(api_buf *path, size_t len);

/* Resolves a JSON Pointer in a document; NULL with *why set when it does not resolve. */
const cJSON *api_pointer_resolve(const cJSON *root, const char *pointer, const char **why);

/* The pointer of a profile: "/loads/vehicle", or "/actuation/shift_force" for a control that an
 * actuation produces. */
void api_profile_pointer(api_buf *out, const api_request *req, sync_load load);

/* The pointer of a term parameter for gradients: "/loads/vehicle/1/phase" and the like. */
void api_term_param_pointer(api_buf *out, const api_request *req, sync_load load, size_t term,
                            size_t param);

const char *api_load_name(sync_load load);

/* ---- JSON members (api_buf.c) ---------------------------------------------------------------- */

/* "k": (the key is written as it is: it must need no escaping). */
void api_buf_key(api_buf *b, const char *k);
/* ,"k":v (no comma when !comma), v written by api_buf_number. */
void api_buf_member_number(api_buf *b, const char *k, double v, bool comma);

/* ,{"code":code,"message":message} into a warnings array (no comma before the first). */
void api_buf_warning(api_buf *b, bool *first, const char *code, const char *message);
/* A number for a human-readable message: exact, and far cheaper than printf's %g. */
void api_buf_message_number(api_buf *m, double v);

/* ---- Design figures (api_design.c) ----------------------------------------------------------- */

/* ,"actuation":{control, thermal, blocking} of a plan's design. */
void api_encode_design(api_buf *b, const sync_actuation *a, const sync_design *d);
/* The design's warnings (over_limit, blocker_indexes_early, chamfer_self_locking, approximate). */
void api_design_warnings(api_buf *b, bool *first, const sync_actuation *a, const sync_design *d);

/* ---- One request's working state (api_endpoint.c) -------------------------------------------- */

typedef struct {
    const api_limits *lim;
    api_arena arena;
    api_problems probs;
    api_decoder dec;
} api_request_ctx;

/* Sets up a context whose JSON Pointers start with prefix ("" or "/plans/3"); free with
 * api_ctx_free. */
void api_ctx_init(api_request_ctx *c, const api_limits *lim, const char *prefix);
/* The same, with the arena's first chunk the caller's (api_arena_init_buffer). */
void api_ctx_init_buffer(api_request_ctx *c, const api_limits *lim, const char *prefix, void *buf,
                         size_t size);
void api_ctx_free(api_request_ctx *c);

/* Seconds on the monotonic clock. */
double api_monotonic_s(void);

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
/* Whether a request that started at `start` (api_monotonic_s) has used up its time budget. */
bool api_over_budget(const api_limits *lim, double start);

/* ---- Problem documents of solving (api_problems.c) ------------------------------------------- */

/* 422 invalid-request listing every problem. */
void api_problem_invalid(api_buf *out, const api_problems *probs);
/* 422 no-synchronization with the horizon (s) and the mean net torque (N*m) over it. */
void api_problem_no_root(api_buf *out, double horizon, double mean_net);
/* 422 work-limit: the t_s search ran out of steps. */
void api_problem_work_limit(api_buf *out);
/* 422 control-above-max: the control reaches peak (N*m) at `at` (s), above max. */
void api_problem_control_above(api_buf *out, api_arena *arena, const char *prefix, double peak,
                               double at, double max);
/* 422 work-limit: the request's time budget ran out after `done` of `total` `what`. */
void api_problem_budget(api_buf *out, const api_limits *lim, size_t done, size_t total,
                        const char *what);
/* 422 out-of-range: a result over- or underflows double precision; names the members under
 * prefix that set the scales (inertia, speed, loads). */
void api_problem_range(api_buf *out, api_arena *arena, const char *prefix, const char *what);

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

/* A plan's answer object (api_plan.c): what /v1/plan returns for a solved plan, with its design
 * figures when design is not NULL. */
void api_encode_plan(api_buf *b, const api_request *req, const sync_plan *p,
                     const sync_design *design);
/* Whether p points into one of the request's table arrays (then tables must be prepared again
 * after writing through it). */
bool api_slot_in_table(const api_request *req, const double *p);
/* Multiplies the control profile's terms by k in place (tables: their values; prepared again
 * by the caller); with actuation the shift force's scale follows. */
void api_scale_control(api_request *req, double k);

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

#endif
