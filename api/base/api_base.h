/* api_base.h - what every layer of the api shares: buffers, numbers, arenas, names, limits. */
#ifndef API_BASE_H
#define API_BASE_H

/*
 * Contract of every function of the api: no I/O and no globals; reentrant (any thread may call
 * any function); memory is malloc'd and owned as each function says; nothing aborts. When memory
 * runs out, responses become a 503 problem document from static storage. This floor needs only
 * the C library (and the core's promise macros).
 */

#include "../../core/sync_assert.h" /* SYNC_ASSERT, ALWAYS, NEVER: the promises checked */
#include "../../core/sync_limits.h" /* every limit, the api's request limits among them */

#include <stdbool.h>
#include <stddef.h>

/* ---- Buffers --------------------------------------------------------------------------------- */

/*
 * A growable byte buffer. `failed` is set (and further writes are dropped) when malloc fails.
 * `nonfinite` counts the non-finite numbers api_buf_number was given (written as null): an
 * encoder that promises numbers checks it, so that no 200 carries a null where a number belongs.
 */
typedef struct {
    char *data;
    size_t len, cap;
    bool failed;
    size_t nonfinite;
    bool plain; /* api_buf_warning writes "code: message" lines (for a figure), not JSON */
} api_buf;

void api_buf_init(api_buf *b);
/* Frees the buffer's memory; the buffer is empty and usable again afterwards. NULL is allowed. */
void api_buf_free(api_buf *b);
/* api_buf_reserve's slow path: grows the buffer (doubling) to hold `extra` more bytes and a NUL. */
bool api_buf_grow(api_buf *b, size_t extra);
/* The writers below are inline: an encoder calls them for every comma and bracket. */

/* Ensures room for `extra` more bytes (and the NUL kept after them); false (and failed set) when
 * memory runs out. */
static inline bool api_buf_reserve(api_buf *b, size_t extra) {
    return !b->failed && (b->cap - b->len > extra || api_buf_grow(b, extra));
}
/* Appends n bytes at s; the data stays NUL-terminated. */
void api_buf_put(api_buf *b, const char *s, size_t n);
void api_buf_puts(api_buf *b, const char *s);
static inline void api_buf_putc(api_buf *b, char c) {
    if (api_buf_reserve(b, 1)) {
        b->data[b->len++] = c;
        b->data[b->len] = '\0';
    }
}
/* A JSON string literal (quotes and escapes added) of the n bytes at s, which are UTF-8. */
void api_buf_string(api_buf *b, const char *s, size_t n);
/* A JSON number that reads back as exactly v (null for a non-finite v, counted in nonfinite). */
void api_buf_number(api_buf *b, double v);
/* A JSON array of n numbers values[0], values[stride], ... as api_buf_number writes them, with
 * one reservation for the whole array. */
void api_buf_number_array(api_buf *b, const double *values, size_t stride, size_t n);
/* printf-style text, for human-readable details. */
void api_buf_printf(api_buf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* ---- Numbers --------------------------------------------------------------------------------- */

#define API_DOUBLE_MAX 32

/*
 * Writes v as the shortest (or next to shortest) decimal that strtod reads back as exactly v,
 * in JavaScript's Number-to-String layout (150, 0.046851851851851853,
 * 1e-7, 1.7976931348623157e308); "null" for NaN and infinities. Not NUL-terminated; returns the
 * length (< API_DOUBLE_MAX).
 */
size_t api_format_double(double v, char out[API_DOUBLE_MAX]);

typedef enum {
    API_PLAN,
    API_PARETO,
    API_SWEEP,
    API_BATCH,
    API_INVERSE,
    API_TOLERANCE,
    API_GEARBOX,
    API_SHIFT,
    API_OPTIMIZE
} api_endpoint;

#define API_ENDPOINTS 9

/* "plan", "pareto", "sweep", "batch", "inverse", "tolerance", "gearbox",
 * "shift", "optimize" to an endpoint; false for
 * anything else. */
bool api_endpoint_parse(const char *name, api_endpoint *out);
const char *api_endpoint_name(api_endpoint ep);

/* One task of a shared-out request: index is 0 .. tasks - 1. */
typedef void (*api_task_fn)(void *ctx, size_t index);

/*
 * Threads a request's independent items (sweep points, batch plans, tolerance samples) may be
 * shared out over. run(pool, tasks, fn, ctx) calls fn(ctx, i) once for each i < tasks, on the
 * calling thread and up to workers - 1 others, and returns when every call has returned; it must
 * make progress even when the other threads are busy (the caller takes tasks itself). Answers
 * do not depend on it: items are written to their own slots and encoded in order.
 * stop(pool), when set, is asked at every checkpoint of the request's work (between items, t_s
 * searches of the inverse and blocks of rendered rows): true means the request must end now (its
 * client went away, the server drains); it may run other requests' work before it returns (the
 * checkpoints are where a scheduler takes turns). reserve(pool, bytes), when set, is called
 * once the size of the answer is known, before the work: it may wait until the server has
 * memory for it, and false means stop.
 */
typedef struct {
    void (*run)(void *pool, size_t tasks, api_task_fn fn, void *ctx);
    bool (*stop)(void *pool);
    bool (*reserve)(void *pool, size_t bytes);
    void *pool;
    size_t workers; /* threads that may run this request's tasks at once, the caller included */
} api_executor;

/* What one request may ask for. Every request's work and memory are bounded by these. */
typedef struct {
    size_t max_samples;           /* trajectory samples of one plan */
    size_t max_batch;             /* plans in one batch */
    size_t max_sweep_points;      /* points of one sweep (product over its axes) */
    size_t max_table_points;      /* points of one table term */
    size_t max_problems;          /* problems listed in one problem document */
    size_t max_batch_samples;     /* trajectory samples of all plans of one batch together */
    size_t max_tolerance_samples; /* samples of one tolerance study */
    double max_request_seconds;   /* time a request may take, checked between points, plans,
                                     samples, t_s searches and rendered rows, so the first always
                                     runs (each solve is bounded by the core's own caps); 0: none */
    double deadline;              /* api_monotonic_s() after which the request stops; 0: from
                                     when api_handle starts, max_request_seconds later */
    size_t max_answer_bytes;      /* bytes of one answer, bounded before the work; 0: none */
    const api_executor *executor; /* NULL: every item on the calling thread, in order */
} api_limits;

/* The defaults (API_DEFAULT_MAX_*), what each protects and costs: core/sync_limits.h. */

api_limits api_limits_default(void);

/* A response: HTTP status, media type (static) and body (owned; free with api_response_free). */
typedef struct {
    int status;
    const char *content_type;
    api_buf body;
} api_response;
/* Frees the body. The response may be reused afterwards. NULL is allowed. */
void api_response_free(api_response *resp);

/* The forms an answer can take (content negotiation). BUNDLE, asked for only by ?format=bundle
 * (the playground's), is one JSON object {"answer": the JSON, "svg": the SVG, "csv": the CSV}
 * written from one computation. */
typedef enum { API_FORMAT_JSON, API_FORMAT_CSV, API_FORMAT_SVG, API_FORMAT_BUNDLE } api_format;
/* Whether the answer's JSON is written (JSON and BUNDLE), whether a figure and table are. */
static inline bool api_format_json(api_format fmt) {
    return fmt == API_FORMAT_JSON || fmt == API_FORMAT_BUNDLE;
}
static inline bool api_format_rendered(api_format fmt) {
    return fmt != API_FORMAT_JSON;
}

/* "json", "csv", "svg", "bundle" to a format; false for anything else. */
bool api_format_parse(const char *name, api_format *out);
/* The media type of a format: "application/json", "text/csv; charset=utf-8" and so on. */
const char *api_format_media_type(api_format fmt);

/* The unit of the number at a request's JSON Pointer (relative to a plan's request: /speed/omega
 * "rad/s", /loads/vehicle/1/phase "rad", "-" dimensionless), as OpenAPI's x-unit gives it; a
 * static string, or written to out (a polynomial coefficient's N·m/s^3). NULL for a pointer that
 * names no number of the contract. */
#define API_UNIT_BYTES 48
const char *api_unit_of(const char *pointer, char *out, size_t size);
/* A member's name for a column or an axis: "/speed/omega (rad/s)" written to out; the pointer
 * itself when it has no unit or out is too small. */
#define API_UNIT_LABEL_BYTES 1024
const char *api_unit_label(const char *pointer, char *out, size_t size);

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
/* Frees everything allocated so far but keeps the caller's first chunk (emptied), so that an
 * arena can serve one item after another without malloc; failed stays as it was. */
void api_arena_reset(api_arena *a);
void api_arena_free(api_arena *a);

/* ---- JSON members (api_buf.c) ---------------------------------------------------------------- */

/* "k": (the key is written as it is: it must need no escaping). */
void api_buf_key(api_buf *b, const char *k);
/* ,"k":v (no comma when !comma), v written by api_buf_number. */
void api_buf_member_number(api_buf *b, const char *k, double v, bool comma);

/* ,{"code":code,"message":message} into a warnings array (no comma before the first); into a
 * plain buffer, the line "code: message". */
void api_buf_warning(api_buf *b, bool *first, const char *code, const char *message);
/* A number for a human-readable message: exact, and far cheaper than printf's %g. */
void api_buf_message_number(api_buf *m, double v);

/* Seconds on the monotonic clock. */
double api_monotonic_s(void);
/* A checkpoint of a request's work: true when it must stop now, being past lim->deadline or
 * stopped by its executor (which may run other work first). Cheap when nothing waits. */
bool api_stop_requested(const api_limits *lim);

/* The share of max_request_seconds kept for writing the answer: items, searches and samples
 * stop at the work deadline, API_WRITE_SHARE of the budget before lim->deadline, by which the
 * answer must be written. */
#define API_WRITE_SHARE 0.1
/* The work deadline of lim (0: none). */
double api_work_deadline(const api_limits *lim);
/* api_stop_requested for the work: past the work deadline, or stopped by the executor. */
bool api_work_stop_requested(const api_limits *lim);

#endif
