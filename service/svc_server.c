/* svc_server.c - `syncplan serve`: the HTTP API on libmicrohttpd, with logs, metrics and draining.
 */
#include "svc.h"
#include "svc_version.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <malloc.h>
#include <microhttpd.h>
#include <netinet/in.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

/* Bytes received (or four times as many sent) after which freed memory is returned to the OS. */
#define SVC_TRIM_AFTER (256u * 1024u)

/* Seconds with nothing in flight after which a drain takes the open connections as idle. */
#define SVC_DRAIN_QUIET 0.25

/* Bytes of an over-limit body read and dropped before the connection is closed instead. */
#define SVC_DISCARD_LIMIT (64u * 1024u * 1024u)

typedef struct {
    svc_config cfg;
    svc_log log;
    svc_metrics metrics;
    atomic_bool draining;
    api_limits limits;
    char *token; /* the bearer token that the API routes require, or NULL */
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
    char remote[64];
} svc_request;

static double now_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static svc_route route_of(const char *url, api_endpoint *ep) {
    static const struct {
        const char *path;
        svc_route route;
        api_endpoint ep;
    } routes[] = {{"/v1/plan", SVC_ROUTE_PLAN, API_PLAN},
                  {"/v1/pareto", SVC_ROUTE_PARETO, API_PARETO},
                  {"/v1/sweep", SVC_ROUTE_SWEEP, API_SWEEP},
                  {"/v1/batch", SVC_ROUTE_BATCH, API_BATCH},
                  {"/v1/inverse", SVC_ROUTE_INVERSE, API_INVERSE},
                  {"/v1/tolerance", SVC_ROUTE_TOLERANCE, API_TOLERANCE},
                  {"/healthz", SVC_ROUTE_HEALTHZ, API_PLAN},
                  {"/readyz", SVC_ROUTE_READYZ, API_PLAN},
                  {"/metrics", SVC_ROUTE_METRICS, API_PLAN},
                  {"/openapi.yaml", SVC_ROUTE_OPENAPI, API_PLAN},
                  {"/", SVC_ROUTE_PLAYGROUND, API_PLAN},
                  {"/examples.json", SVC_ROUTE_EXAMPLES, API_PLAN}};
    for (size_t i = 0; i < sizeof routes / sizeof routes[0]; i++) {
        if (strcmp(url, routes[i].path) == 0) {
            *ep = routes[i].ep;
            return routes[i].route;
        }
    }
    *ep = API_PLAN;
    if (strncmp(url, "/problems/", 10) == 0) {
        for (size_t i = 0; i < api_problem_type_count(); i++) {
            if (strcmp(url + 10, api_problem_type_name(i)) == 0) {
                return SVC_ROUTE_PROBLEM;
            }
        }
    }
    return SVC_ROUTE_UNMATCHED;
}

static bool is_post_route(svc_route r) {
    return r <= SVC_ROUTE_TOLERANCE;
}

static void cors_headers(const svc_server *srv, struct MHD_Response *resp) {
    if (srv->cfg.cors_origin[0] != '\0') {
        MHD_add_response_header(resp, "Access-Control-Allow-Origin", srv->cfg.cors_origin);
        MHD_add_response_header(resp, "Vary", "Origin");
    }
}

/* Queues body (taking its memory) with status and media type; one place for every answer. */
static enum MHD_Result send_body(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                                 int status, const char *type, api_buf *body, const char *allow) {
    size_t len = body->len;
    struct MHD_Response *resp = MHD_create_response_from_buffer(
        len, len ? body->data : (void *)"", len ? MHD_RESPMEM_MUST_FREE : MHD_RESPMEM_PERSISTENT);
    if (resp == NULL) {
        api_buf_free(body);
        return MHD_NO;
    }
    if (len) {
        body->data = NULL; /* libmicrohttpd frees it now */
    }
    api_buf_init(body);
    if (type != NULL) {
        MHD_add_response_header(resp, MHD_HTTP_HEADER_CONTENT_TYPE, type);
    }
    if (allow != NULL) {
        MHD_add_response_header(resp, MHD_HTTP_HEADER_ALLOW, allow);
    }
    if (status == 401) {
        MHD_add_response_header(resp, MHD_HTTP_HEADER_WWW_AUTHENTICATE,
                                rq->bad_token ? "Bearer realm=\"syncplan\", error=\"invalid_token\""
                                              : "Bearer realm=\"syncplan\"");
    }
    if (is_post_route(rq->route)) {
        cors_headers(srv, resp);
    }
    if (atomic_load(&srv->draining)) {
        MHD_add_response_header(resp, MHD_HTTP_HEADER_CONNECTION, "close");
    }
    rq->status = status;
    rq->bytes = len;
    enum MHD_Result r = MHD_queue_response(conn, (unsigned int)status, resp);
    MHD_destroy_response(resp);
    return r;
}

static enum MHD_Result send_problem(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                                    int status, const char *type, const char *title,
                                    const char *detail, const char *allow) {
    api_response r;
    api_problem_response(&r, status, type, title, detail);
    if (r.body.failed) {
        api_response_free(&r);
        return MHD_NO;
    }
    return send_body(srv, conn, rq, status, r.content_type, &r.body, allow);
}

static enum MHD_Result send_text(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                                 int status, const char *type, const char *text, size_t len) {
    api_buf b;
    api_buf_init(&b);
    api_buf_put(&b, text, len);
    if (b.failed) {
        return MHD_NO;
    }
    return send_body(srv, conn, rq, status, type, &b, NULL);
}

/* Whether the request's Content-Type is application/json (parameters allowed). */
static bool json_media_type(struct MHD_Connection *conn) {
    const char *ct =
        MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_TYPE);
    if (ct == NULL) {
        return false;
    }
    while (*ct == ' ' || *ct == '\t') {
        ct++;
    }
    size_t n = strlen("application/json");
    if (strncasecmp(ct, "application/json", n) != 0) {
        return false;
    }
    char next = ct[n];
    return next == '\0' || next == ';' || next == ' ' || next == '\t';
}

static enum MHD_Result answer_get(svc_server *srv, struct MHD_Connection *conn, svc_request *rq) {
    char text[160];
    switch (rq->route) {
        case SVC_ROUTE_HEALTHZ: {
            int n = snprintf(text, sizeof text, "{\"status\":\"ok\",\"version\":\"%s\"}\n",
                             SVC_VERSION);
            return send_text(srv, conn, rq, 200, "application/json", text, (size_t)n);
        }
        case SVC_ROUTE_READYZ: {
            bool draining = atomic_load(&srv->draining);
            int n = snprintf(text, sizeof text, "{\"status\":\"%s\"}\n",
                             draining ? "draining" : "ready");
            return send_text(srv, conn, rq, draining ? 503 : 200, "application/json", text,
                             (size_t)n);
        }
        case SVC_ROUTE_METRICS: {
            api_buf b;
            api_buf_init(&b);
            svc_metrics_render(&srv->metrics, &b);
            if (b.failed) {
                api_buf_free(&b);
                return MHD_NO;
            }
            return send_body(srv, conn, rq, 200, "text/plain; version=0.0.4; charset=utf-8", &b,
                             NULL);
        }
        case SVC_ROUTE_PROBLEM: {
            api_buf b;
            api_buf_init(&b);
            api_problem_page(rq->path + strlen("/problems/"), &b);
            if (b.failed) {
                api_buf_free(&b);
                return MHD_NO;
            }
            return send_body(srv, conn, rq, 200, "text/html; charset=utf-8", &b, NULL);
        }
        case SVC_ROUTE_PLAYGROUND:
            return send_text(srv, conn, rq, 200, "text/html; charset=utf-8", svc_playground_html,
                             svc_playground_html_len);
        case SVC_ROUTE_EXAMPLES:
            return send_text(srv, conn, rq, 200, "application/json", svc_examples_json,
                             svc_examples_json_len);
        default:
            return send_text(srv, conn, rq, 200, "application/yaml", svc_openapi_yaml,
                             svc_openapi_yaml_len);
    }
}

/* Whether a and b hold the same n and m bytes, in time that depends only on m (the given one). */
static bool same_secret(const char *secret, size_t n, const char *given, size_t m) {
    volatile unsigned char diff = (unsigned char)(n != m);
    for (size_t i = 0; i < m; i++) {
        diff |= (unsigned char)(given[i] ^ secret[n ? i % n : 0]);
    }
    return diff == 0 && n > 0;
}

/* Whether the request carries "Authorization: Bearer <token>" with the right token. */
static bool authorized(const svc_server *srv, struct MHD_Connection *conn, bool *had_token) {
    const char *h =
        MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_AUTHORIZATION);
    *had_token = false;
    if (h == NULL || strncasecmp(h, "Bearer ", 7) != 0) {
        return false;
    }
    const char *tok = h + 7;
    while (*tok == ' ') {
        tok++;
    }
    size_t m = strlen(tok);
    while (m > 0 && (tok[m - 1] == ' ' || tok[m - 1] == '\t')) {
        m--;
    }
    *had_token = m > 0;
    return same_secret(srv->token, srv->token_len, tok, m);
}

/* Records a refusal; it is answered on the request's last call, so that the connection stays
 * open (libmicrohttpd closes a connection answered before its request was complete). */
static enum MHD_Result refuse(svc_request *rq, int status, const char *type, const char *title,
                              const char *detail, const char *allow) {
    rq->refusal = status;
    rq->refusal_type = type;
    rq->refusal_title = title;
    rq->refusal_detail = detail;
    rq->refusal_allow = allow;
    rq->discard = true;
    return MHD_YES;
}

static enum MHD_Result preflight(svc_server *srv, struct MHD_Connection *conn, svc_request *rq) {
    struct MHD_Response *resp =
        MHD_create_response_from_buffer(0, (void *)"", MHD_RESPMEM_PERSISTENT);
    if (resp == NULL) {
        return MHD_NO;
    }
    cors_headers(srv, resp);
    MHD_add_response_header(resp, "Access-Control-Allow-Methods", "POST, OPTIONS");
    MHD_add_response_header(resp, "Access-Control-Allow-Headers", "Content-Type, Authorization");
    MHD_add_response_header(resp, "Access-Control-Max-Age", "600");
    rq->status = 204;
    enum MHD_Result r = MHD_queue_response(conn, 204, resp);
    MHD_destroy_response(resp);
    return r;
}

/*
 * The first call of a request, before any body: route, method, media type and declared length.
 * Only a declared length over the limit may be answered at once (the body is then never read
 * and the connection closes); everything else is answered on the last call.
 */
static enum MHD_Result first_call(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                                  const char *method) {
    bool cors = srv->cfg.cors_origin[0] != '\0';
    if (rq->route == SVC_ROUTE_UNMATCHED) {
        return refuse(rq, 404, "/problems/not-found", "Not found",
                      "no such resource; see /openapi.yaml", NULL);
    }
    if (!is_post_route(rq->route)) {
        if (strcmp(method, "GET") != 0 && strcmp(method, "HEAD") != 0) {
            return refuse(rq, 405, "/problems/method-not-allowed", "Method not allowed",
                          "use GET or HEAD", "GET, HEAD");
        }
        rq->discard = true;
        return MHD_YES;
    }
    if (cors && strcmp(method, "OPTIONS") == 0) { /* a browser's preflight */
        rq->refusal = 204;
        rq->discard = true;
        return MHD_YES;
    }
    if (srv->token != NULL) {
        bool had_token;
        if (!authorized(srv, conn, &had_token)) {
            rq->bad_token = had_token;
            return refuse(rq, 401, "/problems/unauthorized", "Unauthorized",
                          had_token ? "the bearer token is not valid"
                                    : "send Authorization: Bearer <token>",
                          NULL);
        }
    }
    if (strcmp(method, "POST") != 0) {
        return refuse(rq, 405, "/problems/method-not-allowed", "Method not allowed", "use POST",
                      cors ? "POST, OPTIONS" : "POST");
    }
    if (!svc_negotiate(MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_ACCEPT),
                       MHD_lookup_connection_value(conn, MHD_GET_ARGUMENT_KIND, "format"),
                       &rq->format)) {
        return refuse(rq, 406, "/problems/not-acceptable", "Not acceptable",
                      "syncplan answers application/json, text/csv or image/svg+xml (Accept, or "
                      "?format=json|csv|svg)",
                      NULL);
    }
    if (!json_media_type(conn)) {
        return refuse(rq, 415, "/problems/unsupported-media-type", "Unsupported media type",
                      "send the request as Content-Type: application/json", NULL);
    }
    const char *cl =
        MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_LENGTH);
    if (cl != NULL) {
        char *end;
        errno = 0;
        unsigned long long n = strtoull(cl, &end, 10);
        if (errno == 0 && *end == '\0' && n > srv->cfg.max_body) {
            /* At once when the client waits for 100 Continue (it has sent nothing yet) or the
             * body is beyond what is worth dropping; otherwise the body is read and dropped, so
             * that closing on unread bytes cannot reset the connection under the answer. */
            const char *expect =
                MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_EXPECT);
            if ((expect != NULL && strcasecmp(expect, "100-continue") == 0) ||
                n > SVC_DISCARD_LIMIT) {
                char detail[96];
                snprintf(detail, sizeof detail, "the body is over the limit of %zu bytes",
                         srv->cfg.max_body);
                return send_problem(srv, conn, rq, 413, "/problems/payload-too-large",
                                    "Payload too large", detail, NULL);
            }
            rq->too_large = true;
            return MHD_YES;
        }
        if (errno == 0 && *end == '\0' && n > 0) {
            api_buf_reserve(&rq->body, (size_t)n);
        }
    }
    return MHD_YES; /* the body follows */
}

static enum MHD_Result handle(void *cls, struct MHD_Connection *conn, const char *url,
                              const char *method, const char *version, const char *upload_data,
                              size_t *upload_data_size, void **con_cls) {
    (void)version;
    svc_server *srv = cls;
    svc_request *rq = *con_cls;
    if (rq == NULL) {
        rq = calloc(1, sizeof *rq);
        if (rq == NULL) {
            return MHD_NO;
        }
        *con_cls = rq;
        rq->start = now_s();
        api_buf_init(&rq->body);
        snprintf(rq->method, sizeof rq->method, "%s", method);
        snprintf(rq->path, sizeof rq->path, "%s", url);
        const union MHD_ConnectionInfo *ci =
            MHD_get_connection_info(conn, MHD_CONNECTION_INFO_CLIENT_ADDRESS);
        if (ci != NULL && ci->client_addr != NULL) {
            const struct sockaddr *sa = ci->client_addr;
            if (sa->sa_family == AF_INET) {
                inet_ntop(AF_INET, &((const struct sockaddr_in *)(const void *)sa)->sin_addr,
                          rq->remote, sizeof rq->remote);
            } else if (sa->sa_family == AF_INET6) {
                inet_ntop(AF_INET6, &((const struct sockaddr_in6 *)(const void *)sa)->sin6_addr,
                          rq->remote, sizeof rq->remote);
            }
        }
        atomic_fetch_add(&srv->metrics.in_flight, 1);
        rq->route = route_of(url, &rq->endpoint);
        return first_call(srv, conn, rq, method);
    }
    if (*upload_data_size > 0) { /* body bytes: counted here, whatever Content-Length said */
        size_t n = *upload_data_size;
        rq->received += n;
        if (!rq->too_large && !rq->discard && rq->received > srv->cfg.max_body) {
            rq->too_large = true;
            api_buf_free(&rq->body);
        }
        if (!rq->too_large && !rq->discard) {
            api_buf_put(&rq->body, upload_data, n);
            if (rq->body.failed) {
                return MHD_NO;
            }
        } else if (rq->received > SVC_DISCARD_LIMIT ||
                   (rq->refusal != 0 && rq->received > srv->cfg.max_body)) {
            return MHD_NO; /* not worth reading on (a refused body: at most max-body): close */
        }
        *upload_data_size = 0;
        return MHD_YES;
    }
    if (rq->status != 0) {
        return MHD_YES; /* answered on the first call */
    }
    if (rq->refusal == 204) {
        return preflight(srv, conn, rq);
    }
    if (rq->refusal != 0) {
        return send_problem(srv, conn, rq, rq->refusal, rq->refusal_type, rq->refusal_title,
                            rq->refusal_detail, rq->refusal_allow);
    }
    if (!is_post_route(rq->route)) {
        return answer_get(srv, conn, rq);
    }
    if (rq->too_large) {
        char detail[96];
        snprintf(detail, sizeof detail, "the body is over the limit of %zu bytes",
                 srv->cfg.max_body);
        return send_problem(srv, conn, rq, 413, "/problems/payload-too-large", "Payload too large",
                            detail, NULL);
    }
    api_response resp;
    api_handle_format(rq->endpoint, rq->format, rq->body.data ? rq->body.data : "", rq->body.len,
                      &srv->limits, &resp);
    api_buf_free(&rq->body);
    return send_body(srv, conn, rq, resp.status, resp.content_type, &resp.body, NULL);
}

static void completed(void *cls, struct MHD_Connection *conn, void **con_cls,
                      enum MHD_RequestTerminationCode toe) {
    (void)conn;
    svc_server *srv = cls;
    svc_request *rq = *con_cls;
    if (rq == NULL) {
        return;
    }
    *con_cls = NULL;
    double seconds = now_s() - rq->start;
    svc_metrics_record(&srv->metrics, rq->route, rq->status, seconds);
    atomic_fetch_sub(&srv->metrics.in_flight, 1);
    api_buf f;
    api_buf_init(&f);
    api_buf_puts(&f, ",\"method\":");
    api_buf_string(&f, rq->method, strlen(rq->method));
    api_buf_puts(&f, ",\"path\":");
    api_buf_string(&f, rq->path, strlen(rq->path));
    api_buf_printf(&f, ",\"status\":%d,\"bytes\":%zu,\"received\":%zu,\"duration_ms\":", rq->status,
                   rq->bytes, rq->received);
    api_buf_number(&f, (double)(long long)(seconds * 1e6) / 1000.0);
    api_buf_puts(&f, ",\"remote\":");
    api_buf_string(&f, rq->remote, strlen(rq->remote));
    if (toe != MHD_REQUEST_TERMINATED_COMPLETED_OK) {
        static const char *const why[] = {"completed", "error",      "timeout",
                                          "shutdown",  "read_error", "client_abort"};
        api_buf_printf(&f, ",\"terminated\":\"%s\"", (unsigned)toe < 6 ? why[toe] : "other");
    }
    if (!f.failed) {
        svc_log_line(&srv->log, rq->status >= 500 || rq->status == 0 ? SVC_LOG_WARN : SVC_LOG_INFO,
                     "request", f.data);
    }
    api_buf_free(&f);
    bool large = rq->received > SVC_TRIM_AFTER || rq->bytes > 4 * SVC_TRIM_AFTER;
    api_buf_free(&rq->body);
    free(rq);
    if (large) {
        /* A large request leaves large free blocks that glibc keeps; give them back, so that
         * resident memory stays flat between requests (and under a container's limit). */
        malloc_trim(0);
    }
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
static void mhd_logger(void *cls, const char *fmt, va_list ap) {
    svc_server *srv = cls;
    char text[512];
    vsnprintf(text, sizeof text, fmt, ap);
    size_t n = strlen(text);
    while (n > 0 && (text[n - 1] == '\n' || text[n - 1] == '\r')) {
        text[--n] = '\0';
    }
    api_buf f;
    api_buf_init(&f);
    api_buf_puts(&f, ",\"detail\":");
    api_buf_string(&f, text, n);
    if (!f.failed) {
        svc_log_line(&srv->log, SVC_LOG_WARN, "libmicrohttpd", f.data);
    }
    api_buf_free(&f);
}
#pragma GCC diagnostic pop

/* Accepts every connection waiting on the (quiesced) listening socket and hands it to the
 * daemon; returns how many. */
static size_t adopt_backlog(struct MHD_Daemon *d, MHD_socket listen_fd) {
    int fl = fcntl(listen_fd, F_GETFL);
    if (fl < 0 || fcntl(listen_fd, F_SETFL, fl | O_NONBLOCK) < 0) {
        return 0;
    }
    size_t n = 0;
    for (;;) {
        struct sockaddr_storage ss;
        socklen_t len = sizeof ss;
        int fd = accept(listen_fd, (struct sockaddr *)&ss, &len);
        if (fd < 0) {
            if (errno == EINTR) {
                continue;
            }
            return n; /* EAGAIN: the backlog is empty */
        }
        if (MHD_add_connection(d, fd, (struct sockaddr *)&ss, len) == MHD_YES) {
            n++;
        } else {
            close(fd);
        }
    }
}

static void log_config(svc_server *srv, unsigned port, unsigned threads) {
    const svc_config *c = &srv->cfg;
    api_buf f;
    api_buf_init(&f);
    api_buf_puts(&f, ",\"version\":\"" SVC_VERSION "\",\"bind\":");
    api_buf_string(&f, c->bind, strlen(c->bind));
    api_buf_printf(
        &f,
        ",\"port\":%u,\"threads\":%u,\"max_body\":%zu,\"max_samples\":%zu,\"max_batch\":%zu,"
        "\"max_sweep_points\":%zu,\"timeout\":%u,\"max_connections\":%u,\"max_per_ip\":%u,"
        "\"drain_timeout\":%u,\"cors_origin\":",
        port, threads, c->max_body, c->limits.max_samples, c->limits.max_batch,
        c->limits.max_sweep_points, c->timeout, c->max_connections, c->max_per_ip,
        c->drain_timeout);
    if (c->cors_origin[0]) {
        api_buf_string(&f, c->cors_origin, strlen(c->cors_origin));
    } else {
        api_buf_puts(&f, "null");
    }
    static const char *const levels[] = {"debug", "info", "warn", "error"};
    api_buf_printf(&f, ",\"log_level\":\"%s\",\"auth\":%s,\"tls\":%s", levels[c->log_level],
                   c->token_file[0] ? "\"bearer\"" : "null", c->tls_cert[0] ? "true" : "false");
    svc_log_line(&srv->log, SVC_LOG_INFO, "start", f.data ? f.data : "");
    api_buf_free(&f);
}

/* Reads a whole small file (at most 1 MiB) into a NUL-terminated malloc'd buffer; NULL on error. */
static char *read_small_file(const char *path, size_t *len) {
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        return NULL;
    }
    char *buf = malloc(1024 * 1024 + 1);
    size_t n = buf ? fread(buf, 1, 1024 * 1024 + 1, f) : 0;
    fclose(f);
    if (buf == NULL || n > 1024 * 1024) {
        free(buf);
        return NULL;
    }
    buf[n] = '\0';
    *len = n;
    return buf;
}

static int fail_start(svc_server *srv, const char *what, const char *path) {
    api_buf f;
    api_buf_init(&f);
    api_buf_puts(&f, ",\"file\":");
    api_buf_string(&f, path, strlen(path));
    api_buf_puts(&f, ",\"error\":");
    api_buf_string(&f, what, strlen(what));
    svc_log_line(&srv->log, SVC_LOG_ERROR, "cannot start the server", f.data ? f.data : "");
    api_buf_free(&f);
    fprintf(stderr, "syncplan serve: %s: %s\n", path, what);
    return 1;
}

int svc_serve_main(int argc, char **argv) {
    static svc_server srv; /* lives as long as the daemon's threads */
    srv.cfg = svc_config_default();
    int rc = svc_config_parse(&srv.cfg, argc, argv);
    if (rc != 0) {
        return rc == 1 ? 0 : 2;
    }
    srv.log.level = srv.cfg.log_level;
    srv.limits = srv.cfg.limits;
    /* Blocks of 256 kB and more (bodies, answers with trajectories) always come from mmap and go
     * back to the OS when freed. Left dynamic, glibc raises the threshold to the largest block
     * freed so far, and later answers of that size stay resident in the heap. */
    mallopt(M_MMAP_THRESHOLD, 256 * 1024);
    svc_metrics_init(&srv.metrics);
    atomic_init(&srv.draining, false);
    if (srv.cfg.token_file[0] != '\0') {
        size_t n;
        srv.token = read_small_file(srv.cfg.token_file, &n);
        if (srv.token == NULL) {
            return fail_start(&srv, "cannot read the token file", srv.cfg.token_file);
        }
        while (n > 0 && (srv.token[n - 1] == '\n' || srv.token[n - 1] == '\r' ||
                         srv.token[n - 1] == ' ' || srv.token[n - 1] == '\t')) {
            srv.token[--n] = '\0';
        }
        if (n < 16 || strpbrk(srv.token, " \t\r\n") != NULL) {
            return fail_start(&srv, "the token must be one word of at least 16 characters",
                              srv.cfg.token_file);
        }
        srv.token_len = n;
    }
    char *tls_cert = NULL, *tls_key = NULL;
    if (srv.cfg.tls_cert[0] != '\0') {
        size_t n;
        if (MHD_is_feature_supported(MHD_FEATURE_TLS) != MHD_YES) {
            return fail_start(&srv, "this libmicrohttpd has no TLS support", srv.cfg.tls_cert);
        }
        tls_cert = read_small_file(srv.cfg.tls_cert, &n);
        if (tls_cert == NULL) {
            return fail_start(&srv, "cannot read the certificate", srv.cfg.tls_cert);
        }
        tls_key = read_small_file(srv.cfg.tls_key, &n);
        if (tls_key == NULL) {
            return fail_start(&srv, "cannot read the private key", srv.cfg.tls_key);
        }
    }

    struct sockaddr_storage addr;
    memset(&addr, 0, sizeof addr);
    struct sockaddr_in *a4 = (struct sockaddr_in *)(void *)&addr;
    struct sockaddr_in6 *a6 = (struct sockaddr_in6 *)(void *)&addr;
    unsigned flags = MHD_USE_EPOLL_INTERNAL_THREAD | MHD_USE_ITC | MHD_USE_ERROR_LOG;
    if (tls_cert != NULL) {
        flags |= MHD_USE_TLS;
    }
    if (inet_pton(AF_INET, srv.cfg.bind, &a4->sin_addr) == 1) {
        a4->sin_family = AF_INET;
        a4->sin_port = htons((uint16_t)srv.cfg.port);
    } else {
        inet_pton(AF_INET6, srv.cfg.bind, &a6->sin6_addr);
        a6->sin6_family = AF_INET6;
        a6->sin6_port = htons((uint16_t)srv.cfg.port);
        flags |= MHD_USE_IPv6;
    }
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    unsigned threads = srv.cfg.threads ? srv.cfg.threads : (unsigned)(cores > 0 ? cores : 1);

    /* SIGTERM and SIGINT go to this thread's sigwait: block them before any thread starts. */
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGTERM);
    sigaddset(&stop, SIGINT);
    pthread_sigmask(SIG_BLOCK, &stop, NULL);
    signal(SIGPIPE, SIG_IGN);

    struct MHD_Daemon *d = MHD_start_daemon(
        flags, (uint16_t)srv.cfg.port, NULL, NULL, handle, &srv, MHD_OPTION_EXTERNAL_LOGGER,
        mhd_logger, &srv, MHD_OPTION_SOCK_ADDR, (struct sockaddr *)&addr,
        MHD_OPTION_THREAD_POOL_SIZE, threads, MHD_OPTION_CONNECTION_TIMEOUT, srv.cfg.timeout,
        MHD_OPTION_CONNECTION_LIMIT, srv.cfg.max_connections, MHD_OPTION_PER_IP_CONNECTION_LIMIT,
        srv.cfg.max_per_ip, MHD_OPTION_NOTIFY_COMPLETED, completed, &srv,
        MHD_OPTION_STRICT_FOR_CLIENT, 1, /* e.g. HTTP/1.1 without Host is a 400 */
        /* the TLS files; without TLS the list ends here instead */
        tls_cert != NULL ? MHD_OPTION_HTTPS_MEM_CERT : MHD_OPTION_END, tls_cert,
        MHD_OPTION_HTTPS_MEM_KEY, tls_key, MHD_OPTION_END);
    if (d == NULL) {
        char f[160];
        snprintf(f, sizeof f, ",\"bind\":\"%s\",\"port\":%u,\"error\":\"%s\"", srv.cfg.bind,
                 srv.cfg.port, strerror(errno));
        svc_log_line(&srv.log, SVC_LOG_ERROR, "cannot start the server", f);
        return 1;
    }
    const union MHD_DaemonInfo *info = MHD_get_daemon_info(d, MHD_DAEMON_INFO_BIND_PORT);
    unsigned port = info != NULL ? info->port : srv.cfg.port;
    log_config(&srv, port, threads);
    printf("syncplan listening on %s://%s%s%s:%u\n", tls_cert ? "https" : "http",
           strchr(srv.cfg.bind, ':') ? "[" : "", srv.cfg.bind, strchr(srv.cfg.bind, ':') ? "]" : "",
           port);
    fflush(stdout);

    /* Wait for SIGTERM or SIGINT; once a second, hand memory that connections and requests
     * freed back to the OS, so that resident memory follows the load down again. */
    int sig = 0;
    for (;;) {
        struct timespec tick = {1, 0};
        sig = sigtimedwait(&stop, NULL, &tick);
        if (sig == SIGTERM || sig == SIGINT) {
            break;
        }
        malloc_trim(0);
    }
    /* Drain: /readyz turns 503, no new connections, requests in flight finish. */
    atomic_store(&srv.draining, true);
    char f[96];
    snprintf(f, sizeof f, ",\"signal\":\"%s\",\"in_flight\":%lld",
             sig == SIGTERM ? "SIGTERM" : "SIGINT", (long long)atomic_load(&srv.metrics.in_flight));
    svc_log_line(&srv.log, SVC_LOG_INFO, "draining", f);
    MHD_socket listen_fd = MHD_quiesce_daemon(d);
    if (listen_fd != MHD_INVALID_SOCKET) {
        /* Connections that came before the signal but wait in the backlog (every worker was
         * busy) are clients already talking to us: serve them. Then stop the listening: the
         * descriptor must stay open until MHD_stop_daemon, but on Linux shutdown() ends it. */
        size_t adopted = adopt_backlog(d, listen_fd);
        shutdown(listen_fd, SHUT_RDWR);
        if (adopted > 0) {
            snprintf(f, sizeof f, ",\"adopted\":%zu", adopted);
            svc_log_line(&srv.log, SVC_LOG_DEBUG, "backlog served", f);
        }
    }
    /*
     * Requests in flight finish. A connection accepted while every worker was busy has not
     * started its request yet, so in_flight alone can read 0 too early: stop when no connection
     * is open, or when nothing has been in flight for SVC_DRAIN_QUIET s (idle workers would have
     * started any waiting request by then), and at the latest after --drain-timeout.
     */
    double deadline = now_s() + srv.cfg.drain_timeout, quiet_since = -1.0;
    for (;;) {
        double t = now_s();
        const union MHD_DaemonInfo *ci =
            MHD_get_daemon_info(d, MHD_DAEMON_INFO_CURRENT_CONNECTIONS);
        bool busy = atomic_load(&srv.metrics.in_flight) > 0;
        if (busy) {
            quiet_since = -1.0;
        } else if (quiet_since < 0.0) {
            quiet_since = t;
        }
        if ((ci != NULL && ci->num_connections == 0) || t >= deadline ||
            (!busy && t - quiet_since >= SVC_DRAIN_QUIET)) {
            break;
        }
        struct timespec ts = {0, 10 * 1000 * 1000};
        nanosleep(&ts, NULL);
    }
    long long left = (long long)atomic_load(&srv.metrics.in_flight);
    MHD_stop_daemon(d);
    if (listen_fd != MHD_INVALID_SOCKET) {
        close(listen_fd);
    }
    snprintf(f, sizeof f, ",\"unfinished\":%lld", left);
    svc_log_line(&srv.log, SVC_LOG_INFO, "stopped", f);
    free(tls_cert);
    free(tls_key);
    free(srv.token);
    return 0;
}
