/* svc_routes.c - which route a URL is, and the answers of the GET routes. */
#include "svc_server.h"
#include "svc_version.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

double svc_now_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

svc_route svc_route_of(const char *url, api_endpoint *ep) {
    static const struct {
        const char *path;
        svc_route route;
        api_endpoint ep;
    } routes[] = {{"/v1/plan", SVC_ROUTE_PLAN, API_PLAN},
                  {"/v1/pareto", SVC_ROUTE_PARETO, API_PARETO},
                  {"/v1/sweep", SVC_ROUTE_SWEEP, API_SWEEP},
                  {"/v1/batch", SVC_ROUTE_BATCH, API_BATCH},
                  {"/v1/inverse", SVC_ROUTE_INVERSE, API_INVERSE},
                  {"/v1/tolerance", SVC_ROUTE_TOLERANCE, API_TOLERANCE},
                  {"/healthz", SVC_ROUTE_HEALTHZ, API_PLAN},
                  {"/readyz", SVC_ROUTE_READYZ, API_PLAN},
                  {"/metrics", SVC_ROUTE_METRICS, API_PLAN},
                  {"/openapi.yaml", SVC_ROUTE_OPENAPI, API_PLAN},
                  {"/", SVC_ROUTE_PLAYGROUND, API_PLAN},
                  {"/examples.json", SVC_ROUTE_EXAMPLES, API_PLAN}};
    for (size_t i = 0; i < sizeof routes / sizeof routes[0]; i++) {
        if (strcmp(url, routes[i].path) == 0) {
            *ep = routes[i].ep;
            return routes[i].route;
        }
    }
    *ep = API_PLAN;
    if (strncmp(url, "/problems/", 10) == 0) {
        for (size_t i = 0; i < api_problem_type_count(); i++) {
            if (strcmp(url + 10, api_problem_type_name(i)) == 0) {
                return SVC_ROUTE_PROBLEM;
            }
        }
    }
    return SVC_ROUTE_UNMATCHED;
}

bool svc_is_post_route(svc_route r) {
    return r <= SVC_ROUTE_TOLERANCE;
}

enum MHD_Result svc_answer_get(svc_server *srv, struct MHD_Connection *conn, svc_request *rq) {
    char text[160];
    switch (rq->route) {
        case SVC_ROUTE_HEALTHZ: {
            int n = snprintf(text, sizeof text, "{\"status\":\"ok\",\"version\":\"%s\"}\n",
                             SVC_VERSION);
            return svc_send_text(srv, conn, rq, 200, "application/json", text, (size_t)n);
        }
        case SVC_ROUTE_READYZ: {
            bool draining = atomic_load(&srv->draining);
            int n = snprintf(text, sizeof text, "{\"status\":\"%s\"}\n",
                             draining ? "draining" : "ready");
            return svc_send_text(srv, conn, rq, draining ? 503 : 200, "application/json", text,
                                 (size_t)n);
        }
        case SVC_ROUTE_METRICS: {
            api_buf b;
            api_buf_init(&b);
            svc_metrics_render(&srv->metrics, &b);
            if (b.failed) {
                api_buf_free(&b);
                return MHD_NO;
            }
            return svc_send_body(srv, conn, rq, 200, "text/plain; version=0.0.4; charset=utf-8", &b,
                                 NULL);
        }
        case SVC_ROUTE_PROBLEM: {
            api_buf b;
            api_buf_init(&b);
            api_problem_page(rq->path + strlen("/problems/"), &b);
            if (b.failed) {
                api_buf_free(&b);
                return MHD_NO;
            }
            return svc_send_body(srv, conn, rq, 200, "text/html; charset=utf-8", &b, NULL);
        }
        case SVC_ROUTE_PLAYGROUND:
            return svc_send_text(srv, conn, rq, 200, "text/html; charset=utf-8",
                                 svc_playground_html, svc_playground_html_len);
        case SVC_ROUTE_EXAMPLES:
            return svc_send_text(srv, conn, rq, 200, "application/json", svc_examples_json,
                                 svc_examples_json_len);
        default:
            return svc_send_text(srv, conn, rq, 200, "application/yaml", svc_openapi_yaml,
                                 svc_openapi_yaml_len);
    }
}
