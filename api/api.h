/* api.h - syncplan's JSON face: strict decoding, exact encoding, RFC 9457 problem documents. */
#ifndef API_H
#define API_H

/*
 * Contract of every function here: no I/O and no globals; reentrant (any thread may call any
 * function); memory is malloc'd and owned as each function says; nothing aborts. When memory
 * runs out, responses become a 503 problem document from static storage.
 */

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

/* ---- Strict JSON syntax ---------------------------------------------------------------------- */

#define API_MAX_DEPTH         64 /* nesting of arrays and objects */
#define API_MAX_NUMBER_LENGTH 63 /* characters of one number literal */

typedef struct {
    size_t offset;       /* byte where the problem is */
    const char *message; /* static English text */
    bool too_deep;       /* nesting beyond API_MAX_DEPTH (valid JSON, refused as 422) */
} api_syntax_error;

/*
 * Checks that s[0..len) is exactly one JSON value (RFC 8259) with optional white space around
 * it: valid UTF-8, no byte order mark, no control characters or \u0000 in strings, no lone
 * surrogates, numbers in the JSON grammar and at most API_MAX_NUMBER_LENGTH long, nesting at
 * most API_MAX_DEPTH. Returns true if so; otherwise fills *err.
 */
bool api_json_check(const char *s, size_t len, api_syntax_error *err);

/* ---- Requests and responses ------------------------------------------------------------------ */

typedef enum {
    API_PLAN,
    API_PARETO,
    API_SWEEP,
    API_BATCH,
    API_INVERSE,
    API_TOLERANCE
} api_endpoint;

#define API_ENDPOINTS 6

/* "plan", "pareto", "sweep", "batch", "inverse", "tolerance" to an endpoint; false for anything
 * else. */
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
 */
typedef struct {
    void (*run)(void *pool, size_t tasks, api_task_fn fn, void *ctx);
    void *pool;
    size_t workers; /* threads that may run this request's tasks at once, the caller included */
} api_executor;

/*
 * Once per process, before any thread handles a request: lets cJSON take a request's nodes from
 * a block per request instead of one malloc each (about 30 for a small plan). Optional: without
 * it everything works the same, a little slower. Not thread-safe (it sets cJSON's hooks).
 */
void api_init(void);

/* What one request may ask for. Every request's work and memory are bounded by these. */
typedef struct {
    size_t max_samples;           /* trajectory samples of one plan */
    size_t max_batch;             /* plans in one batch */
    size_t max_sweep_points;      /* points of one sweep (product over its axes) */
    size_t max_table_points;      /* points of one table term */
    size_t max_problems;          /* problems listed in one problem document */
    size_t max_batch_samples;     /* trajectory samples of all plans of one batch together */
    size_t max_tolerance_samples; /* samples of one tolerance study */
    double max_request_seconds;   /* time a sweep or batch may take, checked between points and
                                     plans, so the first always runs (each solve is bounded by the
                                     core's own caps); 0: none */
    const api_executor *executor; /* NULL: every item on the calling thread, in order */
} api_limits;

#define API_DEFAULT_MAX_SAMPLES           100000
#define API_DEFAULT_MAX_BATCH             1000
#define API_DEFAULT_MAX_SWEEP_POINTS      10000
#define API_DEFAULT_MAX_TABLE_POINTS      100000
#define API_DEFAULT_MAX_PROBLEMS          100
#define API_DEFAULT_MAX_BATCH_SAMPLES     1000000
#define API_DEFAULT_MAX_REQUEST_SECONDS   10.0
#define API_DEFAULT_MAX_TOLERANCE_SAMPLES 10000

api_limits api_limits_default(void);

/* A response: HTTP status, media type (static) and body (owned; free with api_response_free). */
typedef struct {
    int status;
    const char *content_type;
    api_buf body;
} api_response;

/*
 * Decodes the body as a request to `ep`, solves it and encodes the answer into *resp: 200 with
 * the result, 400 for a body that is not one JSON value, 422 for JSON that breaks the contract
 * (every problem, each with its JSON Pointer) or a plan without synchronization, 503 when
 * memory ran out. The body need not be NUL-terminated. Bodies end with a newline.
 */
void api_handle(api_endpoint ep, const char *body, size_t len, const api_limits *lim,
                api_response *resp);

/* The forms an answer can take (content negotiation). */
typedef enum { API_FORMAT_JSON, API_FORMAT_CSV, API_FORMAT_SVG } api_format;

/* "json", "csv", "svg" to a format; false for anything else. */
bool api_format_parse(const char *name, api_format *out);
/* The media type of a format: "application/json", "text/csv; charset=utf-8" and so on. */
const char *api_format_media_type(api_format fmt);

/*
 * api_handle, answering a 200 in the given form: RFC 4180 CSV with a header row and units in
 * the column names, or an SVG figure of about 800 x 500 with axes, ticks and a legend, every
 * number exactly the JSON's. Problem documents stay JSON whatever the format.
 */
void api_handle_format(api_endpoint ep, api_format fmt, const char *body, size_t len,
                       const api_limits *lim, api_response *resp);

/*
 * A problem document with no `errors` member: status, a stable type ("/problems/not-found"),
 * its title and a detail (may be NULL). For the service's own refusals (401, 404, 405, 413, 415).
 */
void api_problem_response(api_response *resp, int status, const char *type, const char *title,
                          const char *detail);

/*
 * The HTML page of a problem type ("invalid-request" for /problems/invalid-request): what it
 * means and how to fix the request, appended to out. Returns false (nothing written) for a name
 * that is not a problem type syncplan answers with.
 */
bool api_problem_page(const char *name, api_buf *out);
/* The problem types with a page: count, and name i (NULL past the end); static storage. */
size_t api_problem_type_count(void);
const char *api_problem_type_name(size_t i);

/* Frees the body. The response may be reused afterwards. NULL is allowed. */
void api_response_free(api_response *resp);

#endif
