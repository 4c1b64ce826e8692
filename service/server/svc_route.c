/* svc_route.c - which route a URL is: the POST endpoints, the GET pages, which are open. */
#include "svc_server.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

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
                  {"/v1/gearbox", SVC_ROUTE_GEARBOX, API_GEARBOX},
                  {"/v1/shift", SVC_ROUTE_SHIFT, API_SHIFT},
                  {"/v1/optimize", SVC_ROUTE_OPTIMIZE, API_OPTIMIZE},
                  {"/healthz", SVC_ROUTE_HEALTHZ, API_PLAN},
                  {"/readyz", SVC_ROUTE_READYZ, API_PLAN},
                  {"/metrics", SVC_ROUTE_METRICS, API_PLAN},
                  {"/openapi.yaml", SVC_ROUTE_OPENAPI, API_PLAN},
                  {"/", SVC_ROUTE_PLAYGROUND, API_PLAN},
                  {"/examples.json", SVC_ROUTE_EXAMPLES, API_PLAN},
                  {"/docs", SVC_ROUTE_DOCS, API_PLAN}};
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
    return r <= SVC_ROUTE_OPTIMIZE;
}

bool svc_is_open_route(svc_route r) {
    return r > SVC_ROUTE_OPTIMIZE && r != SVC_ROUTE_UNMATCHED;
}

bool svc_is_static_route(svc_route r) {
    return r == SVC_ROUTE_OPENAPI || r == SVC_ROUTE_PROBLEM || r == SVC_ROUTE_PLAYGROUND ||
           r == SVC_ROUTE_EXAMPLES || r == SVC_ROUTE_DOCS;
}
