/* svc_work.c - a request's work on the pool: suspended, computed, cancelled, resumed, answered. */
#define _GNU_SOURCE /* POLLRDHUP: the client shut its side, whatever it sent before */
#include "svc_server.h"

#include <poll.h>
#include <stddef.h>
#include <stdlib.h>

static svc_request *request_of(svc_task *t) {
    return (svc_request *)(void *)((char *)t - offsetof(svc_request, task));
}

/* Whether the client of a request has gone away: its side shut, reset or in error. */
static bool client_gone(int fd) {
    if (fd < 0) {
        return false;
    }
    struct pollfd p = {.fd = fd, .events = POLLRDHUP};
    return poll(&p, 1, 0) == 1 && (p.revents & (POLLRDHUP | POLLHUP | POLLERR | POLLNVAL)) != 0;
}

/* Checkpoints passed on this thread and not yet added to the metrics (one atomic add per
 * SVC_STEP_BATCH of them, so that shared-out items do not fight over one counter; a request's
 * first checkpoint on a thread is added at once, so that work under way shows from its start
 * even when its checkpoints are few and far apart, as an inverse's t_s searches are). */
#define SVC_STEP_BATCH 64
static _Thread_local struct {
    svc_metrics *m;
    svc_route route;
    const svc_request *rq;
    uint_fast64_t n;
} steps;

static void steps_flush(void) {
    if (steps.n > 0 && steps.m != NULL) {
        atomic_fetch_add_explicit(&steps.m->work_steps[steps.route], steps.n, memory_order_relaxed);
    }
    steps.n = 0;
}

static void count_step(svc_request *rq) {
    bool first = steps.rq != rq;
    if (first || steps.m != &rq->srv->metrics || steps.route != rq->route) {
        steps_flush();
        steps.m = &rq->srv->metrics;
        steps.route = rq->route;
        steps.rq = rq;
    }
    if (++steps.n >= SVC_STEP_BATCH || first) {
        steps_flush();
    }
}

/* svc_task.stop, asked at every checkpoint of the request's work on any of its threads: the
 * drain's end, or a client that went away (looked at every SVC_PEER_CHECK_S). */
static bool request_stop(svc_task *t) {
    svc_request *rq = request_of(t);
    count_step(rq);
    if (atomic_load_explicit(&rq->cancel, memory_order_relaxed) != SVC_CANCEL_NONE) {
        return true;
    }
    if (atomic_load_explicit(&rq->srv->cancel_all, memory_order_relaxed)) {
        int none = SVC_CANCEL_NONE;
        atomic_compare_exchange_strong(&rq->cancel, &none, SVC_CANCEL_DRAIN);
        return true;
    }
    double now = api_monotonic_s();
    double last = atomic_load_explicit(&rq->last_peer_check, memory_order_relaxed);
    if (now - last >= SVC_PEER_CHECK_S &&
        atomic_compare_exchange_strong(&rq->last_peer_check, &last, now) && client_gone(rq->fd)) {
        int none = SVC_CANCEL_NONE;
        atomic_compare_exchange_strong(&rq->cancel, &none, SVC_CANCEL_CLIENT);
        return true;
    }
    return false;
}

/* svc_task.run: the request solved and answered in its form, unless it was cancelled while it
 * waited; the body goes back to the bytes in flight either way. */
static void request_run(svc_task *t) {
    svc_request *rq = request_of(t);
    if (!request_stop(t)) { /* a look at the client when it waited SVC_PEER_CHECK_S or more */
        api_handle_format(rq->endpoint, rq->format, rq->body.data ? rq->body.data : "",
                          rq->body.len, &rq->limits, &rq->resp);
    }
    steps_flush();
    api_buf_free(&rq->body);
    svc_inflight_give(rq->srv, rq->reserved);
    rq->reserved = 0;
}

/* svc_task.done: the connection resumes, and libmicrohttpd calls the handler again. */
static void request_done(svc_task *t) {
    svc_request *rq = request_of(t);
    atomic_store(&rq->done, 1);
    MHD_resume_connection(rq->conn);
}

enum MHD_Result svc_work_start(svc_server *srv, struct MHD_Connection *conn, svc_request *rq) {
    if (atomic_load(&srv->cancel_all) || !svc_pool_admit(&srv->pool)) {
        return svc_send_busy(srv, conn, rq, atomic_load(&srv->cancel_all));
    }
    rq->srv = srv;
    rq->conn = conn;
    rq->limits = srv->limits;
    rq->limits.executor = &rq->task.executor; /* filled by svc_pool_submit */
    double now = api_monotonic_s();
    if (rq->limits.max_request_seconds > 0.0) { /* from now, the body's arrival */
        rq->limits.deadline = now + rq->limits.max_request_seconds;
    }
    const union MHD_ConnectionInfo *ci =
        MHD_get_connection_info(conn, MHD_CONNECTION_INFO_CONNECTION_FD);
    rq->fd = ci != NULL ? ci->connect_fd : -1;
    atomic_store_explicit(&rq->last_peer_check, now, memory_order_relaxed);
    rq->task.run = request_run;
    rq->task.stop = request_stop;
    rq->task.done = request_done;
    atomic_fetch_add_explicit(&srv->metrics.queued, 1, memory_order_relaxed);
    rq->queued = true;
    MHD_suspend_connection(conn); /* before the work can end and resume it */
    svc_pool_submit(&srv->pool, &rq->task);
    return MHD_YES;
}

void svc_work_unqueue(svc_server *srv, svc_request *rq) {
    if (rq->queued) {
        rq->queued = false;
        atomic_fetch_sub_explicit(&srv->metrics.queued, 1, memory_order_relaxed);
    }
}

enum MHD_Result svc_work_answer(svc_server *srv, struct MHD_Connection *conn, svc_request *rq) {
    svc_work_unqueue(srv, rq);
    int why = atomic_load(&rq->cancel);
    if (why != SVC_CANCEL_NONE) {
        atomic_fetch_add_explicit(&srv->metrics.cancelled[rq->route][why], 1, memory_order_relaxed);
        api_response_free(&rq->resp);
        if (why == SVC_CANCEL_CLIENT) {
            rq->status = 499; /* nobody to answer: close (nginx's code for it in the log) */
            return MHD_NO;
        }
        return svc_send_busy(srv, conn, rq, true); /* the drain's end: 503 and close */
    }
    return svc_send_body(srv, conn, rq, rq->resp.status, rq->resp.content_type, &rq->resp.body,
                         NULL);
}
