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
    SVC_ROUTE_GEARBOX,
    SVC_ROUTE_SHIFT,
    SVC_ROUTE_OPTIMIZE,
    SVC_ROUTE_HEALTHZ,
    SVC_ROUTE_READYZ,
    SVC_ROUTE_METRICS,
    SVC_ROUTE_OPENAPI,
    SVC_ROUTE_PROBLEM,    /* GET /problems/<type>: the page of a problem type */
    SVC_ROUTE_PLAYGROUND, /* GET /: the playground */
    SVC_ROUTE_EXAMPLES,   /* GET /examples.json */
    SVC_ROUTE_DOCS,       /* GET /docs: the API reference, api/docs.html */
    SVC_ROUTE_UNMATCHED,
    SVC_ROUTE_COUNT
} svc_route;

#define SVC_STATUS_SLOTS    17
#define SVC_LATENCY_BUCKETS 16

/* Why a request's work was cancelled, and why a connection was closed by the server. */
typedef enum {
    SVC_CANCEL_NONE,
    SVC_CANCEL_CLIENT,
    SVC_CANCEL_DRAIN,
    SVC_CANCEL_REASONS
} svc_cancel;
typedef enum { SVC_CLOSE_HEADER_TIMEOUT, SVC_CLOSE_BODY_RATE, SVC_CLOSE_REASONS } svc_close;

/* Counters shared by all threads; every field is atomic, so any thread may record. */
typedef struct {
    atomic_uint_fast64_t requests[SVC_ROUTE_COUNT][SVC_STATUS_SLOTS];
    atomic_uint_fast64_t latency_bucket[SVC_ROUTE_COUNT][SVC_LATENCY_BUCKETS];
    atomic_uint_fast64_t latency_count[SVC_ROUTE_COUNT];
    atomic_uint_fast64_t latency_sum_ns[SVC_ROUTE_COUNT];
    atomic_uint_fast64_t cancelled[SVC_ROUTE_COUNT][SVC_CANCEL_REASONS];
    atomic_uint_fast64_t work_steps[SVC_ROUTE_COUNT]; /* checkpoints passed by requests' work */
    atomic_uint_fast64_t closed[SVC_CLOSE_REASONS];   /* connections the server closed */
    atomic_uint_fast64_t refused_busy;                /* 503s: queue or bytes in flight full */
    atomic_int_fast64_t in_flight;
    atomic_int_fast64_t queued; /* requests handed to the pool and not answered yet */
    double start_time;          /* s since the epoch */
} svc_metrics;

void svc_metrics_init(svc_metrics *m);
const char *svc_route_name(svc_route r);
void svc_metrics_record(svc_metrics *m, svc_route route, int status, double seconds);
/* Appends the Prometheus text exposition (version 0.0.4) of the counters to out, with the
 * bytes in flight (request bodies and answers being sent) as a gauge. */
void svc_metrics_render(const svc_metrics *m, size_t bytes_in_flight, api_buf *out);

/*
 * The form of an answer: format (a ?format= value, may be NULL) wins, else the Accept header
 * (NULL, empty, the any-type range and application/json give JSON). False when neither allows
 * JSON, CSV or SVG (a 406), or when format names none of them.
 */
bool svc_negotiate(const char *accept, const char *format, api_format *out);

/* `syncplan serve [FLAGS]`; argv[0] is "serve". Serves until SIGTERM or SIGINT, then drains and
 * returns 0 (a second signal exits at once with 1); returns 2 for bad flags and 1 when the
 * server cannot start. SIGHUP reopens --log-file and rereads --token-file. */
int svc_serve_main(int argc, char **argv);

/* The files built into the program, with their validators (a strong ETag, quoted) and the
 * playground's Content-Security-Policy, which pins its one inline script and style by hash. */
extern const char svc_openapi_yaml[];
extern const size_t svc_openapi_yaml_len;
extern const char svc_openapi_yaml_etag[];
extern const char svc_playground_html[];
extern const size_t svc_playground_html_len;
extern const char svc_playground_html_etag[];
extern const char svc_playground_csp[];
extern const char svc_examples_json[];
extern const size_t svc_examples_json_len;
extern const char svc_examples_json_etag[];
extern const char svc_docs_html[];
extern const size_t svc_docs_html_len;
extern const char svc_docs_html_etag[];
extern const char svc_docs_csp[];

/* Bytes received (or four times as many sent) after which freed memory is returned to the OS. */
#define SVC_TRIM_AFTER (256u * 1024u)

/* Seconds with nothing in flight after which a drain takes the open connections as idle. */
#define SVC_DRAIN_QUIET 0.25

/* SVC_DISCARD_LIMIT and SVC_CONNECTION_MEMORY: core/sync_limits.h, with every limit. */

/* Seconds a drain's end gives the 503s of cancelled work to leave before the daemon stops. */
#define SVC_DRAIN_FLUSH 2.0

/* A body above this many bytes may take only three quarters of --max-inflight-bytes, so that
 * large uploads can never keep small requests out. */
#define SVC_LARGE_BODY (64u * 1024u)

/* Seconds between two looks at a working request's socket for a client that went away. */
#define SVC_PEER_CHECK_S 0.01

/* Seconds between two passes of the connection reaper (header deadline, body rate). */
#define SVC_REAP_PERIOD_S 0.25

/* One open connection, from accept to close: the header deadline and the body rate are judged
 * on it (svc_conns.c); `lock` of the registry guards its fields. */
typedef struct svc_conn {
    struct svc_conn *prev, *next;
    int fd;
    double ready_since; /* accepted, or its last answer sent: headers due header-timeout later */
    double body_since;  /* the request's first call: the body's allowance counts from here */
    atomic_size_t received; /* body bytes of the current request (no lock: the reaper reads it) */
    bool in_request;        /* between the first call and the completion of a request */
    atomic_bool receiving;  /* its body is still arriving (no lock either) */
    bool nul_in_target;     /* %00 in the path or query of the request being parsed */
    int closed_why;         /* -1, or the svc_close reason the reaper closed it for */
} svc_conn;

/* The open connections. */
typedef struct {
    pthread_mutex_t lock;
    svc_conn head; /* sentinel */
} svc_conns;

/* The server: configuration, logs, metrics and the secrets, shared by every thread. */
typedef struct {
    svc_config cfg;
    svc_log log;
    svc_metrics metrics;
    atomic_bool draining;
    atomic_bool cancel_all; /* the drain's end: every request's work stops */
    api_limits limits;      /* the configuration's */
    svc_pool pool;          /* --threads slots for every request's work */
    svc_conns conns;
    atomic_size_t bytes_in_flight; /* request bodies held and answers not yet sent */
    pthread_rwlock_t token_lock;   /* SIGHUP replaces the token under it */
    char *token;                   /* the bearer token of every non-open route, or NULL */
    size_t token_len;
    bool tls;
} svc_server;

/* The state of one request, from its first call to its completion callback. */
typedef struct {
    svc_server *srv;
    struct MHD_Connection *conn;
    svc_conn *cc;
    svc_route route;
    api_endpoint endpoint;
    api_format format; /* of a 200 answer: negotiated on the first call */
    double start;
    api_buf body;
    size_t received;
    size_t reserved; /* bytes of body taken from bytes_in_flight */
    bool too_large;
    bool discard;   /* refused before its body: the body is read and dropped */
    bool bad_token; /* a 401 for a wrong token rather than a missing one */
    bool close;     /* answer with Connection: close */
    int refusal;    /* status of a refusal decided on the first call, answered on the last */
    const char *refusal_type, *refusal_title, *refusal_detail, *refusal_allow;
    /* the work on the pool (svc_work.c) */
    svc_task task;
    api_limits limits; /* the server's, with this request's executor and deadline */
    api_response resp; /* what the work answered */
    atomic_int done;   /* the work has finished and the connection was resumed */
    bool queued;       /* counted in the queued gauge (until answered, or completed without it) */
    atomic_int cancel; /* svc_cancel */
    int fd;            /* the connection's socket, watched for a client that went away */
    _Atomic double last_peer_check;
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
/* Whether a route answers without a token when --token-file is set: the probes, /metrics,
 * /openapi.yaml, the playground, /examples.json and the problem pages. */
bool svc_is_open_route(svc_route r);
/* Whether a route is a static page (validated by an ETag) rather than an answer. */
bool svc_is_static_route(svc_route r);
/* The answer of a GET route (health, readiness, metrics, OpenAPI, pages, playground). */
enum MHD_Result svc_answer_get(svc_server *srv, struct MHD_Connection *conn, svc_request *rq);

/* ---- Sending (svc_send.c) -------------------------------------------------------------------- */

/* The CORS headers of an API answer, when --cors-origin is set. */
void svc_cors_headers(const svc_server *srv, struct MHD_Response *resp);
/* Queues body (taking its memory) with status, media type and an Allow header (may be NULL),
 * with the headers every answer has (nosniff, framing, caching); counts its bytes in flight
 * until libmicrohttpd frees it; records status and size for the completion log. MHD_NO when
 * nothing could be queued. */
enum MHD_Result svc_send_body(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                              int status, const char *type, api_buf *body, const char *allow);
/* An RFC 9457 problem document without an errors member. */
enum MHD_Result svc_send_problem(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                                 int status, const char *type, const char *title,
                                 const char *detail, const char *allow);
/* len bytes of static text (copied). */
enum MHD_Result svc_send_text(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                              int status, const char *type, const char *text, size_t len);
/* A static page with its ETag: 304 without a body when If-None-Match names it. The text is
 * copied when copy is set, else it must outlive the server (the embedded files). */
enum MHD_Result svc_send_static(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                                const char *type, const char *text, size_t len, const char *etag,
                                bool copy);
/* The 204 answer of a CORS preflight. */
enum MHD_Result svc_preflight(svc_server *srv, struct MHD_Connection *conn, svc_request *rq);
/* 503 with Retry-After: the queue or the bytes in flight are full, or the server drains. */
enum MHD_Result svc_send_busy(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                              bool draining);

/* ---- Bytes in flight: request bodies held and answers not yet sent (svc_send.c) ----------- */

/* Takes n bytes of --max-inflight-bytes for a body (large: above SVC_LARGE_BODY); false when
 * they are not there. */
bool svc_inflight_take(svc_server *srv, size_t n, bool large);
void svc_inflight_give(svc_server *srv, size_t n);

/* ---- Authentication (svc_auth.c) and secrets (svc_secrets.c) -------------------------------- */

/* Whether the request carries "Authorization: Bearer <token>" with the server's token, compared
 * in time independent of where it differs; *had_token says whether any token was given. */
bool svc_authorized(svc_server *srv, struct MHD_Connection *conn, bool *had_token);
/* A whole file of at most 1 MiB, NUL-terminated, malloc'd (the caller frees); NULL on error. */
char *svc_read_small_file(const char *path, size_t *len);
/* Reads --token-file into srv->token (replacing one read before); NULL when all is well, else
 * why not (static text): unreadable, readable or writable by group or others (as ssh refuses
 * such keys), or not one word of at least 16 characters. The old token stays on failure. */
const char *svc_load_token(svc_server *srv);

/* ---- Framing (svc_framing.c): what libmicrohttpd lets through and a proxy would not ------- */

/* The unescaper of paths and query values (MHD_OPTION_UNESCAPE_CALLBACK): %XX decoded, and a
 * %00 marked on the connection so that its request is refused. */
size_t svc_unescape(void *cls, struct MHD_Connection *conn, char *s);
/* 0 when the request's framing is sound, else its status (400, 501) with *detail: both
 * Content-Length and Transfer-Encoding, differing Content-Lengths, a transfer coding other
 * than chunked, a header folded over lines (obs-fold), NUL in the target. */
int svc_framing_problem(struct MHD_Connection *conn, const svc_conn *cc, const char *version,
                        const char **detail);

/* ---- Connections (svc_conns.c): deadlines for slow clients -------------------------------- */

bool svc_conns_init(svc_conns *cs);
/* MHD_OPTION_NOTIFY_CONNECTION: registers and unregisters each connection. */
void svc_conn_notify(void *cls, struct MHD_Connection *conn, void **socket_context,
                     enum MHD_ConnectionNotificationCode code);
/* The registry entry of a connection (NULL when it has none). */
svc_conn *svc_conn_of(struct MHD_Connection *conn);
/* A request's first call, its body bytes, its body's end and its completion. */
bool svc_conn_request_begins(svc_server *srv, svc_conn *cc, bool has_body);
void svc_conn_body(svc_server *srv, svc_conn *cc, size_t received);
/* Returns why the reaper closed the connection (svc_close), or -1. */
int svc_conn_request_ends(svc_server *srv, svc_conn *cc, bool completed);
/* One pass of the reaper: closes connections whose headers are later than --header-timeout or
 * whose body arrives slower than --min-body-rate (a 408 written first on plain HTTP). */
void svc_conns_reap(svc_server *srv);
/* The client address to log: the connection's peer, or the last X-Forwarded-For entry when
 * the peer is a --trusted-proxy. */
void svc_client_address(const svc_server *srv, struct MHD_Connection *conn, char *out, size_t size);

/* ---- Admission (svc_admit.c): the first call of a request, before its body ------------------ */

/* Framing, route, authentication, method, Accept, Content-Type, declared length and the bytes
 * in flight: a refusal recorded (answered on the last call) or, when the client has sent no
 * body yet, answered at once. */
enum MHD_Result svc_first_call(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                               const char *method, const char *version);

/* ---- The work of a request on the pool (svc_work.c) ---------------------------------------- */

/* Hands a received POST request to the pool (the connection suspended until it is answered);
 * answers 503 at once when the pool's queue is full. */
enum MHD_Result svc_work_start(svc_server *srv, struct MHD_Connection *conn, svc_request *rq);
/* The answer of a request whose work is done (after the connection was resumed). */
enum MHD_Result svc_work_answer(svc_server *srv, struct MHD_Connection *conn, svc_request *rq);
/* Counts a request out of the queued gauge (once; the completion callback calls it too, for a
 * connection that ended before its answer). */
void svc_work_unqueue(svc_server *srv, svc_request *rq);

/* ---- The access handler (svc_handle.c) and the completion callback (svc_complete.c) --------- */

/* libmicrohttpd's access handler: the first call, the body's bytes (counted against
 * --max-body and the bytes in flight), then the work on the pool, then the answer. */
enum MHD_Result svc_handle(void *cls, struct MHD_Connection *conn, const char *url,
                           const char *method, const char *version, const char *upload_data,
                           size_t *upload_data_size, void **con_cls);
/* libmicrohttpd's completion callback: metrics, the request's log line (only when the log level
 * writes it), freeing, and trimming the heap after a large request. */
void svc_completed(void *cls, struct MHD_Connection *conn, void **con_cls,
                   enum MHD_RequestTerminationCode toe);

#endif
