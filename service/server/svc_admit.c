/* svc_admit.c - a request's first call: what is refused before its body, and why. */
#include "svc_server.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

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

/* What the request says of its body: Content-Length (*length, when given and valid), chunked,
 * and whether the client waits for 100 Continue before sending it. */
typedef struct {
    bool has_length, chunked, expects_continue;
    unsigned long long length;
} body_kind;

static body_kind body_of(struct MHD_Connection *conn) {
    body_kind b = {0};
    const char *cl =
        MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_LENGTH);
    if (cl != NULL) {
        char *end;
        errno = 0;
        b.length = strtoull(cl, &end, 10);
        b.has_length = errno == 0 && *end == '\0';
    }
    b.chunked = MHD_lookup_connection_value(conn, MHD_HEADER_KIND,
                                            MHD_HTTP_HEADER_TRANSFER_ENCODING) != NULL;
    const char *expect = MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_EXPECT);
    b.expects_continue = expect != NULL && strcasecmp(expect, "100-continue") == 0;
    return b;
}

/* Whether a refusal is answered at once: when the client waits for 100 Continue, which it then
 * never gets (libmicrohttpd closes a connection answered on the first call, so every other
 * refusal waits for the last). */
static bool nothing_sent(const body_kind *b) {
    return b->expects_continue;
}

/* Records a refusal; it is answered on the request's last call, so that the connection stays
 * open (libmicrohttpd closes a connection answered before its request was complete), or at
 * once when the client has sent nothing of a body yet. */
static enum MHD_Result refuse(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                              const body_kind *b, int status, const char *type, const char *title,
                              const char *detail, const char *allow) {
    if (nothing_sent(b)) {
        return svc_send_problem(srv, conn, rq, status, type, title, detail, allow);
    }
    rq->refusal = status;
    rq->refusal_type = type;
    rq->refusal_title = title;
    rq->refusal_detail = detail;
    rq->refusal_allow = allow;
    rq->discard = true;
    return MHD_YES;
}

/*
 * The first call of a request, before any body. Framing first (a request whose length is in
 * doubt is answered at once and closed), then the token for every route that is not open (so
 * that a 401 comes before any 100 Continue and paths cannot be probed without it), then route,
 * method, media type, declared length and bytes in flight.
 */
enum MHD_Result svc_first_call(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                               const char *method, const char *version) {
    const char *detail;
    int bad = svc_framing_problem(conn, rq->cc, version, &detail);
    if (rq->cc != NULL) {
        rq->cc->nul_in_target = false;
    }
    if (bad != 0) {
        rq->close = true;
        return svc_send_problem(srv, conn, rq, bad,
                                bad == 501 ? "/problems/not-implemented" : "/problems/bad-request",
                                bad == 501 ? "Not implemented" : "Bad request", detail, NULL);
    }
    body_kind b = body_of(conn);
    if (!svc_conn_request_begins(srv, rq->cc, b.chunked || (b.has_length && b.length > 0))) {
        return MHD_NO; /* the reaper closed it meanwhile */
    }
    bool cors = srv->cfg.cors_origin[0] != '\0';
    bool preflight = cors && strcmp(method, "OPTIONS") == 0 && svc_is_post_route(rq->route);
    if (srv->cfg.token_file[0] != '\0' && !svc_is_open_route(rq->route) && !preflight) {
        bool had_token;
        if (!svc_authorized(srv, conn, &had_token)) {
            rq->bad_token = had_token;
            return refuse(srv, conn, rq, &b, 401, "/problems/unauthorized", "Unauthorized",
                          had_token ? "the bearer token is not valid"
                                    : "send Authorization: Bearer <token>",
                          NULL);
        }
    }
    if (rq->route == SVC_ROUTE_UNMATCHED) {
        return refuse(srv, conn, rq, &b, 404, "/problems/not-found", "Not found",
                      "no such resource; see /openapi.yaml", NULL);
    }
    if (!svc_is_post_route(rq->route)) {
        if (strcmp(method, "GET") != 0 && strcmp(method, "HEAD") != 0) {
            return refuse(srv, conn, rq, &b, 405, "/problems/method-not-allowed",
                          "Method not allowed", "use GET or HEAD", "GET, HEAD");
        }
        rq->discard = true;
        return MHD_YES;
    }
    if (preflight) { /* a browser's preflight */
        rq->refusal = 204;
        rq->discard = true;
        return MHD_YES;
    }
    if (strcmp(method, "POST") != 0) {
        return refuse(srv, conn, rq, &b, 405, "/problems/method-not-allowed", "Method not allowed",
                      "use POST", cors ? "POST, OPTIONS" : "POST");
    }
    if (!svc_negotiate(MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_ACCEPT),
                       MHD_lookup_connection_value(conn, MHD_GET_ARGUMENT_KIND, "format"),
                       &rq->format)) {
        return refuse(srv, conn, rq, &b, 406, "/problems/not-acceptable", "Not acceptable",
                      "syncplan answers application/json, text/csv or image/svg+xml (Accept, or "
                      "?format=json|csv|svg)",
                      NULL);
    }
    if (!json_media_type(conn)) {
        return refuse(srv, conn, rq, &b, 415, "/problems/unsupported-media-type",
                      "Unsupported media type",
                      "send the request as Content-Type: application/json", NULL);
    }
    if (b.has_length && b.length > srv->cfg.max_body) {
        /* At once when the client waits for 100 Continue (it has sent nothing yet) or the body
         * is beyond what is worth dropping; otherwise the body is read and dropped, so that
         * closing on unread bytes cannot reset the connection under the answer. */
        if (b.expects_continue || b.length > SVC_DISCARD_LIMIT) {
            char text[96];
            snprintf(text, sizeof text, "the body is over the limit of %zu bytes",
                     srv->cfg.max_body);
            return svc_send_problem(srv, conn, rq, 413, "/problems/payload-too-large",
                                    "Payload too large", text, NULL);
        }
        rq->too_large = true;
        return MHD_YES;
    }
    if (b.has_length && b.length > 0) {
        size_t n = (size_t)b.length;
        if (!svc_inflight_take(srv, n, n > SVC_LARGE_BODY)) {
            if (b.expects_continue) {
                return svc_send_busy(srv, conn, rq, false);
            }
            rq->refusal = 503; /* read and dropped, then answered */
            rq->discard = true;
            return MHD_YES;
        }
        rq->reserved = n;
        api_buf_reserve(&rq->body, n);
    }
    return MHD_YES; /* the body follows */
}
