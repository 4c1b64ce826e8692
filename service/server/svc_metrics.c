/* svc_metrics.c - request counters and latency histograms, rendered in Prometheus text format. */
#include "svc_server.h"

#include <stdio.h>
#include <time.h>

static const int status_codes[SVC_STATUS_SLOTS] = {200, 204, 304, 400, 401, 404, 405, 406, 408,
                                                   413, 415, 422, 431, 499, 501, 503, 0};
static const double bucket_le[SVC_LATENCY_BUCKETS - 1] = {0.00005, 0.0001, 0.00025, 0.0005, 0.001,
                                                          0.0025,  0.005,  0.01,    0.025,  0.05,
                                                          0.1,     0.25,   1.0,     5.0,    10.0};

void svc_metrics_init(svc_metrics *m) {
    for (int r = 0; r < SVC_ROUTE_COUNT; r++) {
        for (int s = 0; s < SVC_STATUS_SLOTS; s++) {
            atomic_init(&m->requests[r][s], 0);
        }
        for (int b = 0; b < SVC_LATENCY_BUCKETS; b++) {
            atomic_init(&m->latency_bucket[r][b], 0);
        }
        atomic_init(&m->latency_count[r], 0);
        atomic_init(&m->latency_sum_ns[r], 0);
        for (int c = 0; c < SVC_CANCEL_REASONS; c++) {
            atomic_init(&m->cancelled[r][c], 0);
        }
        atomic_init(&m->work_steps[r], 0);
    }
    for (int c = 0; c < SVC_CLOSE_REASONS; c++) {
        atomic_init(&m->closed[c], 0);
    }
    atomic_init(&m->refused_busy, 0);
    atomic_init(&m->in_flight, 0);
    atomic_init(&m->queued, 0);
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    m->start_time = (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

const char *svc_route_name(svc_route r) {
    static const char *const names[SVC_ROUTE_COUNT] = {
        "/v1/plan",       "/v1/pareto",  "/v1/sweep",     "/v1/batch",    "/v1/inverse",
        "/v1/tolerance",  "/v1/gearbox", "/v1/shift",     "/v1/optimize", "/healthz",
        "/readyz",        "/metrics",    "/openapi.yaml", "/problems/*",  "/",
        "/examples.json", "/docs",       "unmatched"};
    return names[r];
}

void svc_metrics_record(svc_metrics *m, svc_route route, int status, double seconds) {
    int slot = SVC_STATUS_SLOTS - 1;
    for (int s = 0; s < SVC_STATUS_SLOTS - 1; s++) {
        if (status_codes[s] == status) {
            slot = s;
        }
    }
    atomic_fetch_add_explicit(&m->requests[route][slot], 1, memory_order_relaxed);
    int b = 0;
    while (b < SVC_LATENCY_BUCKETS - 1 && seconds > bucket_le[b]) {
        b++;
    }
    atomic_fetch_add_explicit(&m->latency_bucket[route][b], 1, memory_order_relaxed);
    atomic_fetch_add_explicit(&m->latency_count[route], 1, memory_order_relaxed);
    atomic_fetch_add_explicit(&m->latency_sum_ns[route], (uint_fast64_t)(seconds * 1e9),
                              memory_order_relaxed);
}

/* The counters that are not requests by route and status: cancellations, the work's
 * checkpoints, closed connections, refusals for want of room. */
static void render_work(const svc_metrics *m, api_buf *out) {
    static const char *const cancel_names[SVC_CANCEL_REASONS] = {"", "client_gone", "drain"};
    api_buf_puts(out, "# HELP syncplan_requests_cancelled_total Requests whose work stopped "
                      "before its answer, by route and reason.\n"
                      "# TYPE syncplan_requests_cancelled_total counter\n");
    for (int r = 0; r <= SVC_ROUTE_OPTIMIZE; r++) {
        for (int c = SVC_CANCEL_CLIENT; c < SVC_CANCEL_REASONS; c++) {
            api_buf_printf(out,
                           "syncplan_requests_cancelled_total{route=\"%s\",reason=\"%s\"} %llu\n",
                           svc_route_name((svc_route)r), cancel_names[c],
                           (unsigned long long)atomic_load_explicit(&m->cancelled[r][c],
                                                                    memory_order_relaxed));
        }
    }
    api_buf_puts(out, "# HELP syncplan_work_steps_total Checkpoints passed by requests' work "
                      "(items, t_s searches, blocks of rendered rows), by route.\n"
                      "# TYPE syncplan_work_steps_total counter\n");
    for (int r = 0; r <= SVC_ROUTE_OPTIMIZE; r++) {
        api_buf_printf(
            out, "syncplan_work_steps_total{route=\"%s\"} %llu\n", svc_route_name((svc_route)r),
            (unsigned long long)atomic_load_explicit(&m->work_steps[r], memory_order_relaxed));
    }
    static const char *const close_names[SVC_CLOSE_REASONS] = {"header_timeout", "body_rate"};
    api_buf_puts(out, "# HELP syncplan_connections_closed_total Connections the server closed "
                      "for slowness (408), by reason.\n"
                      "# TYPE syncplan_connections_closed_total counter\n");
    for (int c = 0; c < SVC_CLOSE_REASONS; c++) {
        api_buf_printf(
            out, "syncplan_connections_closed_total{reason=\"%s\"} %llu\n", close_names[c],
            (unsigned long long)atomic_load_explicit(&m->closed[c], memory_order_relaxed));
    }
    api_buf_printf(out,
                   "# HELP syncplan_requests_refused_busy_total Requests answered 503 because "
                   "the queue or the bytes in flight were full.\n"
                   "# TYPE syncplan_requests_refused_busy_total counter\n"
                   "syncplan_requests_refused_busy_total %llu\n"
                   "# HELP syncplan_requests_queued Requests handed to the compute pool and not "
                   "answered yet.\n"
                   "# TYPE syncplan_requests_queued gauge\n"
                   "syncplan_requests_queued %lld\n",
                   (unsigned long long)atomic_load_explicit(&m->refused_busy, memory_order_relaxed),
                   (long long)atomic_load_explicit(&m->queued, memory_order_relaxed));
}

void svc_metrics_render(const svc_metrics *m, size_t bytes_in_flight, api_buf *out) {
    api_buf_puts(out, "# HELP syncplan_requests_total Requests answered, by route and status.\n"
                      "# TYPE syncplan_requests_total counter\n");
    for (int r = 0; r < SVC_ROUTE_COUNT; r++) {
        for (int s = 0; s < SVC_STATUS_SLOTS; s++) {
            uint_fast64_t n = atomic_load_explicit(&m->requests[r][s], memory_order_relaxed);
            if (n == 0 && !(s == 0 && r != SVC_ROUTE_UNMATCHED)) { /* every route's 200 */
                continue;
            }
            char code[8];
            snprintf(code, sizeof code, "%d", status_codes[s]);
            api_buf_printf(out, "syncplan_requests_total{route=\"%s\",status=\"%s\"} %llu\n",
                           svc_route_name((svc_route)r), s == SVC_STATUS_SLOTS - 1 ? "other" : code,
                           (unsigned long long)n);
        }
    }
    api_buf_puts(out, "# HELP syncplan_request_duration_seconds Time from the request's first byte "
                      "to its answer, by route.\n"
                      "# TYPE syncplan_request_duration_seconds histogram\n");
    for (int r = 0; r < SVC_ROUTE_COUNT; r++) {
        const char *route = svc_route_name((svc_route)r);
        uint_fast64_t cum = 0;
        for (int b = 0; b < SVC_LATENCY_BUCKETS; b++) {
            cum += atomic_load_explicit(&m->latency_bucket[r][b], memory_order_relaxed);
            if (b < SVC_LATENCY_BUCKETS - 1) {
                char le[API_DOUBLE_MAX + 1];
                le[api_format_double(bucket_le[b], le)] = '\0';
                api_buf_printf(
                    out, "syncplan_request_duration_seconds_bucket{route=\"%s\",le=\"%s\"} %llu\n",
                    route, le, (unsigned long long)cum);
            } else {
                api_buf_printf(
                    out,
                    "syncplan_request_duration_seconds_bucket{route=\"%s\",le=\"+Inf\"} %llu\n",
                    route, (unsigned long long)cum);
            }
        }
        double sum =
            (double)atomic_load_explicit(&m->latency_sum_ns[r], memory_order_relaxed) * 1e-9;
        api_buf_printf(out, "syncplan_request_duration_seconds_sum{route=\"%s\"} ", route);
        api_buf_number(out, sum);
        api_buf_printf(
            out, "\nsyncplan_request_duration_seconds_count{route=\"%s\"} %llu\n", route,
            (unsigned long long)atomic_load_explicit(&m->latency_count[r], memory_order_relaxed));
    }
    render_work(m, out);
    api_buf_printf(out,
                   "# HELP syncplan_bytes_in_flight Bytes of request bodies held and answers not "
                   "yet sent.\n"
                   "# TYPE syncplan_bytes_in_flight gauge\n"
                   "syncplan_bytes_in_flight %zu\n",
                   bytes_in_flight);
    api_buf_printf(out,
                   "# HELP syncplan_requests_in_flight Requests being received or answered.\n"
                   "# TYPE syncplan_requests_in_flight gauge\n"
                   "syncplan_requests_in_flight %lld\n"
                   "# HELP process_start_time_seconds Start time of the process since the epoch, "
                   "in seconds.\n"
                   "# TYPE process_start_time_seconds gauge\n"
                   "process_start_time_seconds ",
                   (long long)atomic_load_explicit(&m->in_flight, memory_order_relaxed));
    api_buf_number(out, m->start_time);
    api_buf_putc(out, '\n');
}
