/* api_render_answer.c - the status of a CSV or SVG answer as its renderer left it. */
#include "api_endpoints.h"

int api_render_answer(api_render_status st, api_buf *out, size_t start, const api_limits *lim,
                      const char *what) {
    if (st == API_RENDER_DONE && !out->failed) {
        return 200;
    }
    out->len = start; /* what was written is dropped */
    if (st == API_RENDER_STOPPED) {
        api_problem_deadline(out, lim, what);
        return 422;
    }
    return 503;
}
