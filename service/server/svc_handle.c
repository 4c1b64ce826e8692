/* svc_handle.c - libmicrohttpd's access handler: a request's calls, its body, its work, its answer.
 */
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

/* n more body bytes: kept (within --max-body and the bytes in flight) or dropped. */
static enum MHD_Result body_bytes(svc_server *srv, svc_request *rq, const char *data, size_t n) {
    rq->received += n;
    svc_conn_body(srv, rq->cc, rq->received);
    if (!rq->too_large && !rq->discard && rq->received > srv->cfg.max_body) {
        rq->too_large = true;
        api_buf_free(&rq->body);
    }
    if (!rq->too_large && !rq->discard && rq->received > rq->reserved) {
        /* a chunked body takes its bytes in flight as they come */
        size_t more = rq->received - rq->reserved;
        if (!svc_inflight_take(srv, more, rq->received > SVC_LARGE_BODY)) {
            rq->refusal = 503;
            rq->discard = true;
            api_buf_free(&rq->body);
        } else {
            rq->reserved += more;
        }
    }
    if (!rq->too_large && !rq->discard) {
        api_buf_put(&rq->body, data, n);
        if (rq->body.failed) {
            return MHD_NO;
        }
    } else if (rq->received > SVC_DISCARD_LIMIT ||
               (rq->refusal != 0 && rq->received > srv->cfg.max_body)) {
        return MHD_NO; /* not worth reading on (a refused body: at most max-body): close */
    }
    return MHD_YES;
}

enum MHD_Result svc_handle(void *cls, struct MHD_Connection *conn, const char *url,
                           const char *method, const char *version, const char *upload_data,
                           size_t *upload_data_size, void **con_cls) {
    svc_server *srv = cls;
    svc_request *rq = *con_cls;
    if (rq == NULL) {
        rq = calloc(1, sizeof *rq);
        if (rq == NULL) {
            return MHD_NO;
        }
        *con_cls = rq;
        rq->start = api_monotonic_s();
        rq->srv = srv;
        rq->fd = -1;
        api_buf_init(&rq->body);
        copy_bounded(rq->method, sizeof rq->method, method);
        copy_bounded(rq->path, sizeof rq->path, url);
        atomic_fetch_add(&srv->metrics.in_flight, 1);
        rq->route = svc_route_of(url, &rq->endpoint);
        rq->cc = svc_conn_of(conn);
        return svc_first_call(srv, conn, rq, method, version);
    }
    if (atomic_load(&rq->done)) { /* the work is done and the connection resumed */
        return svc_work_answer(srv, conn, rq);
    }
    if (*upload_data_size > 0) { /* body bytes: counted here, whatever Content-Length said */
        enum MHD_Result r = body_bytes(srv, rq, upload_data, *upload_data_size);
        *upload_data_size = 0;
        return r;
    }
    svc_conn_body(srv, rq->cc, SIZE_MAX); /* the body is complete */
    if (rq->status != 0) {
        return MHD_YES; /* answered on the first call */
    }
    if (rq->refusal == 204) {
        return svc_preflight(srv, conn, rq);
    }
    if (rq->refusal == 503) {
        return svc_send_busy(srv, conn, rq, false);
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
    if (rq->body.len <= API_SMALL_BODY &&
        api_handle_small(rq->endpoint, rq->format, rq->body.data ? rq->body.data : "", rq->body.len,
                         &srv->limits, &rq->resp)) {
        /* a closed form of bounded size, or a refusal: cheaper here than handed over */
        return svc_send_body(srv, conn, rq, rq->resp.status, rq->resp.content_type, &rq->resp.body,
                             NULL);
    }
    return svc_work_start(srv, conn, rq); /* off this thread: it only reads and writes */
}
