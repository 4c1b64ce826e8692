/* svc_handle.c - libmicrohttpd's access handler: a request's calls, its body, its answer. */
#include "svc_server.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* src into dst[size], cut to fit and NUL-terminated (what snprintf("%s") did, without it). */
static void copy_bounded(char *dst, size_t size, const char *src) {
    size_t n = strnlen(src, size - 1);
    memcpy(dst, src, n);
    dst[n] = '\0';
}

enum MHD_Result svc_handle(void *cls, struct MHD_Connection *conn, const char *url,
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
        rq->start = api_monotonic_s();
        api_buf_init(&rq->body);
        copy_bounded(rq->method, sizeof rq->method, method);
        copy_bounded(rq->path, sizeof rq->path, url);
        atomic_fetch_add(&srv->metrics.in_flight, 1);
        rq->route = svc_route_of(url, &rq->endpoint);
        return svc_first_call(srv, conn, rq, method);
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
        return svc_preflight(srv, conn, rq);
    }
    if (rq->refusal != 0) {
        return svc_send_problem(srv, conn, rq, rq->refusal, rq->refusal_type, rq->refusal_title,
                                rq->refusal_detail, rq->refusal_allow);
    }
    if (!svc_is_post_route(rq->route)) {
        return svc_answer_get(srv, conn, rq);
    }
    if (rq->too_large) {
        char detail[96];
        snprintf(detail, sizeof detail, "the body is over the limit of %zu bytes",
                 srv->cfg.max_body);
        return svc_send_problem(srv, conn, rq, 413, "/problems/payload-too-large",
                                "Payload too large", detail, NULL);
    }
    api_response resp;
    api_handle_format(rq->endpoint, rq->format, rq->body.data ? rq->body.data : "", rq->body.len,
                      &srv->limits, &resp);
    api_buf_free(&rq->body);
    return svc_send_body(srv, conn, rq, resp.status, resp.content_type, &resp.body, NULL);
}
