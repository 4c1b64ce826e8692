/* svc_send.c - every answer leaves through here: body, headers, CORS, bytes in flight, the log. */
#include "svc_server.h"

#include <stdlib.h>
#include <string.h>

void svc_cors_headers(const svc_server *srv, struct MHD_Response *resp) {
    if (srv->cfg.cors_origin[0] != '\0') {
        MHD_add_response_header(resp, "Access-Control-Allow-Origin", srv->cfg.cors_origin);
        MHD_add_response_header(resp, "Vary", "Origin");
    }
}

bool svc_inflight_take(svc_server *srv, size_t n, bool large) {
    size_t limit = large ? srv->cfg.max_inflight / 4 * 3 : srv->cfg.max_inflight;
    size_t cur = atomic_load_explicit(&srv->bytes_in_flight, memory_order_relaxed);
    do {
        if (n > limit || cur > limit - n) {
            return false;
        }
    } while (!atomic_compare_exchange_weak(&srv->bytes_in_flight, &cur, cur + n));
    return true;
}

void svc_inflight_give(svc_server *srv, size_t n) {
    atomic_fetch_sub_explicit(&srv->bytes_in_flight, n, memory_order_relaxed);
}

/* An answer's memory, counted in flight until libmicrohttpd has sent it and frees it. */
typedef struct {
    svc_server *srv;
    size_t len;
    char *data;
} sent_body;

static void free_sent(void *cls) {
    sent_body *b = cls;
    svc_inflight_give(b->srv, b->len);
    free(b->data);
    free(b);
}

/* The headers every answer carries: no sniffing and no caching of answers and problems (static
 * pages carry their ETag instead, added by their sender); what a browser renders (pages, SVG)
 * a Content-Security-Policy that also forbids framing it. */
static void common_headers(const svc_server *srv, const svc_request *rq, int status,
                           const char *type, struct MHD_Response *resp) {
    MHD_add_response_header(resp, "X-Content-Type-Options", "nosniff");
    bool page = svc_is_static_route(rq->route) && (status == 200 || status == 304);
    if (rq->route == SVC_ROUTE_PLAYGROUND && page) {
        MHD_add_response_header(resp, "Content-Security-Policy", svc_playground_csp);
    } else if (rq->route == SVC_ROUTE_DOCS && page) {
        MHD_add_response_header(resp, "Content-Security-Policy", svc_docs_csp);
    } else if (rq->route == SVC_ROUTE_PROBLEM && page) {
        MHD_add_response_header(resp, "Content-Security-Policy",
                                "default-src 'none'; style-src 'unsafe-inline'; "
                                "frame-ancestors 'none'; base-uri 'none'; form-action 'none'");
    } else if (type != NULL && strncmp(type, "image/svg", 9) == 0) { /* a browser renders it */
        MHD_add_response_header(resp, "Content-Security-Policy",
                                "default-src 'none'; style-src 'unsafe-inline'; "
                                "frame-ancestors 'none'");
    }
    MHD_add_response_header(resp, MHD_HTTP_HEADER_CACHE_CONTROL, page ? "no-cache" : "no-store");
    if (svc_is_post_route(rq->route)) {
        svc_cors_headers(srv, resp);
    }
    if (atomic_load(&srv->draining) || rq->close) {
        MHD_add_response_header(resp, MHD_HTTP_HEADER_CONNECTION, "close");
    }
}

/* Queues resp with its status; one place for every answer. */
static enum MHD_Result queue(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                             int status, const char *type, struct MHD_Response *resp, size_t len) {
    if (type != NULL) {
        MHD_add_response_header(resp, MHD_HTTP_HEADER_CONTENT_TYPE, type);
    }
    common_headers(srv, rq, status, type, resp);
    if (status == 401) {
        MHD_add_response_header(resp, MHD_HTTP_HEADER_WWW_AUTHENTICATE,
                                rq->bad_token ? "Bearer realm=\"syncplan\", error=\"invalid_token\""
                                              : "Bearer realm=\"syncplan\"");
    }
    rq->status = status;
    rq->bytes = len;
    enum MHD_Result r = MHD_queue_response(conn, (unsigned int)status, resp);
    MHD_destroy_response(resp);
    return r;
}

enum MHD_Result svc_send_body(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                              int status, const char *type, api_buf *body, const char *allow) {
    size_t len = body->len;
    struct MHD_Response *resp;
    if (len == 0) {
        api_buf_free(body);
        resp = MHD_create_response_from_buffer(0, (void *)"", MHD_RESPMEM_PERSISTENT);
    } else {
        sent_body *b = malloc(sizeof *b);
        resp = b == NULL ? NULL
                         : MHD_create_response_from_buffer_with_free_callback_cls(len, body->data,
                                                                                  free_sent, b);
        if (resp == NULL) {
            free(b);
            api_buf_free(body);
            return MHD_NO;
        }
        *b = (sent_body){srv, len, body->data};
        atomic_fetch_add_explicit(&srv->bytes_in_flight, len, memory_order_relaxed);
        body->data = NULL; /* free_sent frees it once sent */
    }
    api_buf_init(body);
    if (resp == NULL) {
        return MHD_NO;
    }
    if (allow != NULL) {
        MHD_add_response_header(resp, MHD_HTTP_HEADER_ALLOW, allow);
    }
    return queue(srv, conn, rq, status, type, resp, len);
}

enum MHD_Result svc_send_problem(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                                 int status, const char *type, const char *title,
                                 const char *detail, const char *allow) {
    api_response r;
    api_problem_response(&r, status, type, title, detail);
    if (r.body.failed) {
        api_response_free(&r);
        return MHD_NO;
    }
    return svc_send_body(srv, conn, rq, status, r.content_type, &r.body, allow);
}

enum MHD_Result svc_send_text(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                              int status, const char *type, const char *text, size_t len) {
    api_buf b;
    api_buf_init(&b);
    api_buf_put(&b, text, len);
    if (b.failed) {
        return MHD_NO;
    }
    return svc_send_body(srv, conn, rq, status, type, &b, NULL);
}

/* Whether an If-None-Match list names etag (or is "*"). */
static bool names_etag(const char *list, const char *etag) {
    if (list == NULL) {
        return false;
    }
    size_t n = strlen(etag);
    for (const char *p = list; *p != '\0';) {
        p += strspn(p, " \t,");
        if (*p == '*') {
            return true;
        }
        if (strncmp(p, "W/", 2) == 0) { /* a weak comparison is enough for a GET */
            p += 2;
        }
        if (strncmp(p, etag, n) == 0 && (p[n] == '\0' || p[n] == ',' || p[n] == ' ')) {
            return true;
        }
        p += strcspn(p, ",");
    }
    return false;
}

enum MHD_Result svc_send_static(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                                const char *type, const char *text, size_t len, const char *etag,
                                bool copy) {
    if (names_etag(MHD_lookup_connection_value(conn, MHD_HEADER_KIND, "If-None-Match"), etag)) {
        struct MHD_Response *resp =
            MHD_create_response_from_buffer(0, (void *)"", MHD_RESPMEM_PERSISTENT);
        if (resp == NULL) {
            return MHD_NO;
        }
        MHD_add_response_header(resp, MHD_HTTP_HEADER_ETAG, etag);
        return queue(srv, conn, rq, 304, type, resp, 0);
    }
    struct MHD_Response *resp = MHD_create_response_from_buffer(
        len, (void *)text, copy ? MHD_RESPMEM_MUST_COPY : MHD_RESPMEM_PERSISTENT);
    if (resp == NULL) {
        return MHD_NO;
    }
    MHD_add_response_header(resp, MHD_HTTP_HEADER_ETAG, etag);
    return queue(srv, conn, rq, 200, type, resp, len);
}

enum MHD_Result svc_preflight(svc_server *srv, struct MHD_Connection *conn, svc_request *rq) {
    struct MHD_Response *resp =
        MHD_create_response_from_buffer(0, (void *)"", MHD_RESPMEM_PERSISTENT);
    if (resp == NULL) {
        return MHD_NO;
    }
    MHD_add_response_header(resp, "Access-Control-Allow-Methods", "POST, OPTIONS");
    MHD_add_response_header(resp, "Access-Control-Allow-Headers", "Content-Type, Authorization");
    MHD_add_response_header(resp, "Access-Control-Max-Age", "600");
    return queue(srv, conn, rq, 204, NULL, resp, 0);
}

enum MHD_Result svc_send_busy(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                              bool draining) {
    api_response r;
    if (draining) {
        rq->close = true;
        api_problem_response(&r, 503, "/problems/shutting-down", "Shutting down",
                             "the server is stopping and did not finish this request; send it "
                             "again (to another replica)");
    } else {
        atomic_fetch_add_explicit(&srv->metrics.refused_busy, 1, memory_order_relaxed);
        api_problem_response(&r, 503, "/problems/overloaded", "Overloaded",
                             "the server's queue or its memory for requests in flight is full; "
                             "send it again after Retry-After seconds");
    }
    if (r.body.failed) {
        api_response_free(&r);
        return MHD_NO;
    }
    size_t len = r.body.len;
    struct MHD_Response *resp =
        MHD_create_response_from_buffer(len, r.body.data, MHD_RESPMEM_MUST_COPY);
    api_response_free(&r);
    if (resp == NULL) {
        return MHD_NO;
    }
    MHD_add_response_header(resp, MHD_HTTP_HEADER_RETRY_AFTER, "1");
    return queue(srv, conn, rq, 503, "application/problem+json", resp, len);
}
