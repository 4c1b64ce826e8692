/* svc_send.c - every answer leaves through here: body, headers, CORS, status for the log. */
#include "svc_server.h"

void svc_cors_headers(const svc_server *srv, struct MHD_Response *resp) {
    if (srv->cfg.cors_origin[0] != '\0') {
        MHD_add_response_header(resp, "Access-Control-Allow-Origin", srv->cfg.cors_origin);
        MHD_add_response_header(resp, "Vary", "Origin");
    }
}

/* Queues body (taking its memory) with status and media type; one place for every answer. */
enum MHD_Result svc_send_body(svc_server *srv, struct MHD_Connection *conn, svc_request *rq,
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
    if (svc_is_post_route(rq->route)) {
        svc_cors_headers(srv, resp);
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

enum MHD_Result svc_preflight(svc_server *srv, struct MHD_Connection *conn, svc_request *rq) {
    struct MHD_Response *resp =
        MHD_create_response_from_buffer(0, (void *)"", MHD_RESPMEM_PERSISTENT);
    if (resp == NULL) {
        return MHD_NO;
    }
    svc_cors_headers(srv, resp);
    MHD_add_response_header(resp, "Access-Control-Allow-Methods", "POST, OPTIONS");
    MHD_add_response_header(resp, "Access-Control-Allow-Headers", "Content-Type, Authorization");
    MHD_add_response_header(resp, "Access-Control-Max-Age", "600");
    rq->status = 204;
    enum MHD_Result r = MHD_queue_response(conn, 204, resp);
    MHD_destroy_response(resp);
    return r;
}
