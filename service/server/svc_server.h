/* svc_server.h - what the server's translation units share: its state, a request's, the steps. */
#ifndef SVC_SERVER_H
#define SVC_SERVER_H

#include "../base/svc_base.h"

#include <microhttpd.h>

/* ---- Metrics --------------------------------------------------------------------------------- */

typedef enum {
    SVC_ROUTE_PLAN,
    SVC_ROUTE_PARETO,
    SVC_ROUTE_SWEEP,
    SVC_ROUTE_BATCH,
    SVC_ROUTE_INVERSE,
    SVC_ROUTE_TOLERANCE,
    SVC_ROUTE_SHIFT,
    SVC_ROUTE_HEALTHZ,
    SVC_ROUTE_READYZ,
    SVC_ROUTE_METRICS,
    SVC_ROUTE_OPENAPI,
    SVC_ROUTE_PROBLEM,    /* GET /problems/<type>: the page of a problem type */
    SVC_ROUTE_PLAYGROUND, /* GET /: the playground */
    SVC_ROUTE_EXAMPLES,   /* GET /examples.json */
    SVC_ROUTE_UNMATCHED,
    SVC_ROUTE_COUNT
} svc_route;

#define SVC_STATUS_SLOTS    13
#define SVC_LATENCY_BUCKETS 16

/* Counters shared by all threads; every field is atomic, so any thread may record. */
typedef struct {
    atomic_uint_fast64_t requests[SVC_ROUTE_COUNT][SVC_STATUS_SLOTS];
    atomic_uint_fast64_t latency_bucket[SVC_ROUTE_COUNT][SVC_LATENCY_BUCKETS];
    atomic_uint_fast64_t latency_count[SVC_ROUTE_COUNT];
    atomic_uint_fast64_t latency_sum_ns[SVC_ROUTE_COUNT];
    atomic_int_fast64_t in_flight;
    double start_time; /* s since the epoch */
} svc_metrics;

void svc_metrics_init(svc_metrics *m);
const char *svc_route_name(svc_route r);
void svc_metrics_record(svc_metrics *m, svc_route route, int status, double seconds);
/* Appends the Prometheus text exposition (version 0.0.4) of the counters to out. */
void svc_metrics_render(const svc_metrics *m, api_buf *out);

/*
 * The form of an answer: format (a ?format= value, may be NULL) wins, else the Accept header
 * (NULL, empty, the any-type range and application/json give JSON). False when neither allows
 * JSON, CSV or SVG (a 406), or when format names none of them.
 */
bool svc_negotiate(const char *accept, const char *format, api_format *out);

/* `syncplan serve [FLAGS]`; argv[0] is "serve". Serves until SIGTERM or SIGINT, then drains and
 * returns 0; returns 2 for bad flags and 1 when the server cannot start. */
int svc_serve_main(int argc, char **argv);

/* The OpenAPI document built into the program (api/openapi.yaml). */
extern const char svc_openapi_yaml[];
extern const size_t svc_openapi_yaml_len;
/* GET /: the playground page (HTML, CSS, JavaScript in one file); GET /examples.json: every
 * example of api/examples as one object, by file name. */
extern const char svc_playground_html[];
extern const size_t svc_playground_html_len;
extern const char svc_examples_json[];
extern const size_t svc_examples_json_len;

/* Bytes received (or four times as many sent) after which freed memory is returned to the OS. */
#define SVC_TRIM_AFTER (256u * 1024u)

/* Seconds with nothing in flight after which a drain takes the open connections as idle. */
#define SVC_DRAIN_QUIET 0.25

/* Bytes of an over-limit body read and dropped before the connection is closed instead. */
#define SVC_DISCARD_LIMIT (64u * 1024u * 1024u)

/* Bytes of libmicrohttpd's per-connection pool (headers and the read buffer; its default is
 * 32 kB). It clears the pool for every request, so a smaller one costs less per request. */
#define SVC_CONNECTION_MEMORY (16u * 1024u)

/* The server: configuration, logs, metrics and the secrets, shared by every thread. */
typedef struct {
    svc_config cfg;
    svc_log log;
    svc_metrics metrics;
    atomic_bool draining;
    api_limits limits; /* the configuration's, with the pool as executor */
    svc_pool pool;     /* large requests' items share --threads threads */
    char *token;       /* the bearer token that the API routes require, or NULL */
    size_t token_len;
} svc_server;

/* The state of one request, from its first call to its completion callback. */
typedef struct {
    svc_route route;
    api_endpoint endpoint;
    api_format format; /* of a 200 answer: negotiated on the first call */
    double start;
    api_buf body;
    size_t received;
    bool too_large;
    bool discard;   /* refused before its body: the body is read and dropped */
    bool bad_token; /* a 401 for a wrong token rather than a missing one */
    int refusal;    /* status of a refusal decided on the first call, answered on the last */
    const char *refusal_type, *refusal_title, *refusal_detail, *refusal_allow;
    int status;
    size_t bytes;
    char method[16];
    char path[160];
} svc_request;

/* ---- Routes (svc_route.c) and the GET answers (svc_get.c) ---------------------------------- */

/* The route of a URL path; for the API routes also its endpoint. */
svc_route svc_route_of(const char *url, api_endpoint *ep);
/* Whether a route is one of the POST endpoints. */
bool svc_is_post_route(svc_route r);
/* The answer of a GET route (health, readiness, metrics, OpenAPI, pages, playground). */
enum MHD_Result svc_answer_get(svc_server *srv, struct MHD_Connection *conn, svc_request *rq);

/* ---- Sending (svc_send.c) -------------------------------------------------------------------- */

/* The CORS headers of an API answer, when --cors-origin is set. */
void svc_cors_headers(const svc_server *srv, struct MHD_Response *resp);
/* Queues body (taking its memory) with status, media type and an Allow header (may be NULL);
 * records status and size for the completion log. MHD_NO when nothing could be queued. */
enum MHD_Result svc_send_body(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                              int status, const char *type, api_buf *body, const char *allow);
/* An RFC 9457 problem document without an errors member. */
enum MHD_Result svc_send_problem(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                                 int status, const char *type, const char *title,
                                 const char *detail, const char *allow);
/* len bytes of static text (copied). */
enum MHD_Result svc_send_text(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                              int status, const char *type, const char *text, size_t len);
/* The 204 answer of a CORS preflight. */
enum MHD_Result svc_preflight(svc_server *srv, struct MHD_Connection *conn, svc_request *rq);

/* ---- Authentication (svc_auth.c) and secrets (svc_secrets.c) -------------------------------- */

/* Whether the request carries "Authorization: Bearer <token>" with the server's token, compared
 * in time independent of where it differs; *had_token says whether any token was given. */
bool svc_authorized(const svc_server *srv, struct MHD_Connection *conn, bool *had_token);
/* A whole file of at most 1 MiB, NUL-terminated, malloc'd (the caller frees); NULL on error. */
char *svc_read_small_file(const char *path, size_t *len);
/* Reads --token-file into srv->token; NULL when all is well, else why not (static text). */
const char *svc_load_token(svc_server *srv);

/* ---- Admission (svc_admit.c): the first call of a request, before its body ------------------ */

/* Route, method, authentication, Accept, Content-Type and declared length: a refusal recorded
 * (answered on the last call) or, for an oversized declared body, answered at once. */
enum MHD_Result svc_first_call(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                               const char *method);

/* ---- The access handler (svc_handle.c) and the completion callback (svc_complete.c) --------- */

/* libmicrohttpd's access handler: the first call, the body's bytes (counted against
 * --max-body), then the answer. */
enum MHD_Result svc_handle(void *cls, struct MHD_Connection *conn, const char *url,
                           const char *method, const char *version, const char *upload_data,
                           size_t *upload_data_size, void **con_cls);
/* libmicrohttpd's completion callback: metrics, the request's log line (only when the log level
 * writes it), freeing, and trimming the heap after a large request. */
void svc_completed(void *cls, struct MHD_Connection *conn, void **con_cls,
                   enum MHD_RequestTerminationCode toe);

#endif
