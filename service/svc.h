/* svc.h - the syncplan program's parts: configuration, logs, metrics, the solve command, the
 * server. */
#ifndef SVC_H
#define SVC_H

#include "../api/api.h"

#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* ---- Configuration --------------------------------------------------------------------------- */

typedef enum { SVC_LOG_DEBUG, SVC_LOG_INFO, SVC_LOG_WARN, SVC_LOG_ERROR } svc_log_level;

/* Everything `syncplan serve` can be told; svc_config_default gives the documented defaults. */
typedef struct {
    api_limits limits;
    size_t max_body;          /* bytes of one request body */
    char bind[64];            /* numeric IPv4 or IPv6 address */
    unsigned port;            /* 0 picks a free port */
    unsigned threads;         /* worker threads; 0 means one per core */
    unsigned timeout;         /* idle connection timeout, s */
    unsigned max_connections; /* open connections in all */
    unsigned max_per_ip;      /* open connections from one address */
    unsigned drain_timeout;   /* s to let requests in flight finish after SIGTERM */
    char cors_origin[256];    /* empty: CORS off */
    svc_log_level log_level;
    char token_file[512]; /* empty: no authentication */
    char tls_cert[512];   /* PEM files; both or neither */
    char tls_key[512];
} svc_config;

#define SVC_DEFAULT_MAX_BODY (1024u * 1024u)

svc_config svc_config_default(void);

/*
 * Fills *cfg from SYNCPLAN_* environment variables, then from the flags in argv[1..argc), which
 * win. Returns 0 when all is well, 1 when --help was asked (help printed to stdout), and 2 on a
 * bad value or flag (the reason printed to stderr).
 */
int svc_config_parse(svc_config *cfg, int argc, char **argv);

/* The flags and their variables, for `syncplan serve --help`. */
void svc_config_help(void);

/* ---- Logs: one JSON object per line on stderr ------------------------------------------------ */

typedef struct {
    svc_log_level level;
} svc_log;

/* Writes {"ts":…,"level":…,"msg":msg <fields>} where fields_json is "" or ,"k":v… (raw JSON). */
void svc_log_line(const svc_log *log, svc_log_level level, const char *msg,
                  const char *fields_json);

/* ---- Metrics --------------------------------------------------------------------------------- */

typedef enum {
    SVC_ROUTE_PLAN,
    SVC_ROUTE_PARETO,
    SVC_ROUTE_SWEEP,
    SVC_ROUTE_BATCH,
    SVC_ROUTE_INVERSE,
    SVC_ROUTE_TOLERANCE,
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

/* ---- Commands -------------------------------------------------------------------------------- */

/*
 * The form of an answer: format (a ?format= value, may be NULL) wins, else the Accept header
 * (NULL, empty, the any-type range and application/json give JSON). False when neither allows
 * JSON, CSV or SVG (a 406), or when format names none of them.
 */
bool svc_negotiate(const char *accept, const char *format, api_format *out);

/* `syncplan solve ENDPOINT [FILE]`; argv[0] is "solve". Returns the process exit status:
 * 0 answered, 1 the request was refused (its problem document printed), 2 bad usage or I/O. */
int svc_solve_main(int argc, char **argv);

/* `syncplan serve [FLAGS]`; argv[0] is "serve". Serves until SIGTERM or SIGINT, then drains and
 * returns 0; returns 2 for bad flags and 1 when the server cannot start. */
int svc_serve_main(int argc, char **argv);

/* `syncplan health [--port PORT]`: 0 when GET /healthz on 127.0.0.1 (port from SYNCPLAN_PORT,
 * default 8080) answers 200 within 2 s, 1 otherwise, 2 for bad usage. For HEALTHCHECK. */
int svc_health_main(int argc, char **argv);

/* The OpenAPI document built into the program (api/openapi.yaml). */
extern const char svc_openapi_yaml[];
extern const size_t svc_openapi_yaml_len;
/* GET /: the playground page (HTML, CSS, JavaScript in one file); GET /examples.json: every
 * example of api/examples as one object, by file name. */
extern const char svc_playground_html[];
extern const size_t svc_playground_html_len;
extern const char svc_examples_json[];
extern const size_t svc_examples_json_len;

#endif
