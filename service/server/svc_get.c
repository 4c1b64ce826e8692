/* svc_get.c - the GET answers: probes, metrics, OpenAPI, its docs, problem pages, playground. */
#include "svc_server.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

/* A strong validator of a page made at run time: FNV-1a over its bytes, quoted. */
static void page_etag(const api_buf *b, char out[24]) {
    uint64_t h = 1469598103934665603u;
    for (size_t i = 0; i < b->len; i++) {
        h = (h ^ (unsigned char)b->data[i]) * 1099511628211u;
    }
    snprintf(out, 24, "\"%016llx\"", (unsigned long long)h);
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
            svc_metrics_render(&srv->metrics, atomic_load(&srv->bytes_in_flight), &b);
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
            char etag[24];
            page_etag(&b, etag);
            enum MHD_Result r = svc_send_static(srv, conn, rq, "text/html; charset=utf-8", b.data,
                                                b.len, etag, true);
            api_buf_free(&b); /* libmicrohttpd took a copy */
            return r;
        }
        case SVC_ROUTE_PLAYGROUND:
            return svc_send_static(srv, conn, rq, "text/html; charset=utf-8", svc_playground_html,
                                   svc_playground_html_len, svc_playground_html_etag, false);
        case SVC_ROUTE_DOCS:
            return svc_send_static(srv, conn, rq, "text/html; charset=utf-8", svc_docs_html,
                                   svc_docs_html_len, svc_docs_html_etag, false);
        case SVC_ROUTE_EXAMPLES:
            return svc_send_static(srv, conn, rq, "application/json", svc_examples_json,
                                   svc_examples_json_len, svc_examples_json_etag, false);
        default:
            return svc_send_static(srv, conn, rq, "application/yaml", svc_openapi_yaml,
                                   svc_openapi_yaml_len, svc_openapi_yaml_etag, false);
    }
}
