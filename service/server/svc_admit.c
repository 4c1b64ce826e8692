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

/*
 * The first call of a request, before any body: route, method, media type and declared length.
 * Only a declared length over the limit may be answered at once (the body is then never read
 * and the connection closes); everything else is answered on the last call.
 */
enum MHD_Result svc_first_call(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
                               const char *method) {
    bool cors = srv->cfg.cors_origin[0] != '\0';
    if (rq->route == SVC_ROUTE_UNMATCHED) {
        return refuse(rq, 404, "/problems/not-found", "Not found",
                      "no such resource; see /openapi.yaml", NULL);
    }
    if (!svc_is_post_route(rq->route)) {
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
        if (!svc_authorized(srv, conn, &had_token)) {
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
                return svc_send_problem(srv, conn, rq, 413, "/problems/payload-too-large",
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
