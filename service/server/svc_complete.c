/* svc_complete.c - a request's end: metrics, its log line, freeing, trimming the heap. */
#include "svc_server.h"

#include <arpa/inet.h>
#include <malloc.h>
#include <stdlib.h>
#include <string.h>

void svc_completed(void *cls, struct MHD_Connection *conn, void **con_cls,
                   enum MHD_RequestTerminationCode toe) {
    svc_server *srv = cls;
    svc_request *rq = *con_cls;
    if (rq == NULL) {
        return;
    }
    *con_cls = NULL;
    if (svc_conn_request_ends(srv, rq->cc, toe == MHD_REQUEST_TERMINATED_COMPLETED_OK) ==
        SVC_CLOSE_BODY_RATE) {
        rq->status = 408; /* the reaper closed it (and wrote the 408 on plain HTTP) */
    }
    double seconds = api_monotonic_s() - rq->start;
    svc_metrics_record(&srv->metrics, rq->route, rq->status, seconds);
    atomic_fetch_sub(&srv->metrics.in_flight, 1);
    svc_work_unqueue(srv, rq);
    int why = atomic_load(&rq->cancel);
    svc_log_level level = rq->status >= 500 || rq->status == 0 ? SVC_LOG_WARN : SVC_LOG_INFO;
    if (level >= srv->log.level) { /* the line is formatted only when it is written */
        api_buf f;
        api_buf_init(&f);
        api_buf_puts(&f, ",\"method\":");
        api_buf_string(&f, rq->method, strlen(rq->method));
        api_buf_puts(&f, ",\"path\":");
        api_buf_string(&f, rq->path, strlen(rq->path));
        api_buf_printf(&f,
                       ",\"status\":%d,\"bytes\":%zu,\"received\":%zu,\"duration_ms\":", rq->status,
                       rq->bytes, rq->received);
        api_buf_number(&f, (double)(long long)(seconds * 1e6) / 1000.0);
        char remote[INET6_ADDRSTRLEN] = "";
        svc_client_address(srv, conn, remote, sizeof remote);
        api_buf_puts(&f, ",\"remote\":");
        api_buf_string(&f, remote, strlen(remote));
        if (why != SVC_CANCEL_NONE) {
            api_buf_puts(&f, why == SVC_CANCEL_CLIENT ? ",\"cancelled\":\"client_gone\""
                                                      : ",\"cancelled\":\"drain\"");
        }
        if (toe != MHD_REQUEST_TERMINATED_COMPLETED_OK) {
            static const char *const reason[] = {"completed", "error",      "timeout",
                                                 "shutdown",  "read_error", "client_abort"};
            api_buf_printf(&f, ",\"terminated\":\"%s\"", (unsigned)toe < 6 ? reason[toe] : "other");
        }
        if (!f.failed) {
            svc_log_line(&srv->log, level, "request", f.data);
        }
        api_buf_free(&f);
    }
    bool large = rq->received > SVC_TRIM_AFTER || rq->bytes > 4 * SVC_TRIM_AFTER;
    api_buf_free(&rq->body);
    api_response_free(&rq->resp);
    svc_inflight_give(srv, rq->reserved);
    free(rq);
    if (large) {
        /* A large request leaves large free blocks that glibc keeps; give them back, so that
         * resident memory stays flat between requests (and under a container's limit). */
        malloc_trim(0);
    }
}
