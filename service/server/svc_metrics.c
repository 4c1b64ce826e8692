/* svc_metrics.c - request counters and latency histograms, rendered in Prometheus text format. */
#include "svc_server.h"

#include <stdio.h>
#include <time.h>

static const int status_codes[SVC_STATUS_SLOTS] = {200, 204, 400, 401, 404, 405, 406,
                                                   413, 415, 422, 431, 503, 0};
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
    }
    atomic_init(&m->in_flight, 0);
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    m->start_time = (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

const char *svc_route_name(svc_route r) {
    static const char *const names[SVC_ROUTE_COUNT] = {
        "/v1/plan",      "/v1/pareto",  "/v1/sweep", "/v1/batch",      "/v1/inverse",
        "/v1/tolerance", "/v1/shift",   "/healthz",  "/readyz",        "/metrics",
        "/openapi.yaml", "/problems/*", "/",         "/examples.json", "unmatched"};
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

void svc_metrics_render(const svc_metrics *m, api_buf *out) {
    api_buf_puts(out, "# HELP syncplan_requests_total Requests answered, by route and status.\n"
                      "# TYPE syncplan_requests_total counter\n");
    for (int r = 0; r < SVC_ROUTE_COUNT; r++) {
        for (int s = 0; s < SVC_STATUS_SLOTS; s++) {
            uint_fast64_t n = atomic_load_explicit(&m->requests[r][s], memory_order_relaxed);
            if (n == 0 && !(s == 0 && r <= SVC_ROUTE_BATCH)) {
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
