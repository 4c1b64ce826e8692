/* api_endpoint.c - the entry of every request: syntax, parse, dispatch, limits, memory failures. */
#include "api_internal.h"

#include <stdalign.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

static const char *const json_type = "application/json";
static const char *const problem_type = "application/problem+json";

api_limits api_limits_default(void) {
    return (api_limits){.max_samples = API_DEFAULT_MAX_SAMPLES,
                        .max_batch = API_DEFAULT_MAX_BATCH,
                        .max_sweep_points = API_DEFAULT_MAX_SWEEP_POINTS,
                        .max_table_points = API_DEFAULT_MAX_TABLE_POINTS,
                        .max_problems = API_DEFAULT_MAX_PROBLEMS,
                        .max_batch_samples = API_DEFAULT_MAX_BATCH_SAMPLES,
                        .max_tolerance_samples = API_DEFAULT_MAX_TOLERANCE_SAMPLES,
                        .max_request_seconds = API_DEFAULT_MAX_REQUEST_SECONDS};
}

static const char *const endpoint_names[API_ENDPOINTS] = {"plan",  "pareto",  "sweep",
                                                          "batch", "inverse", "tolerance"};

bool api_endpoint_parse(const char *name, api_endpoint *out) {
    for (int i = 0; i < API_ENDPOINTS; i++) {
        if (strcmp(name, endpoint_names[i]) == 0) {
            *out = (api_endpoint)i;
            return true;
        }
    }
    return false;
}

const char *api_endpoint_name(api_endpoint ep) {
    return (unsigned)ep < API_ENDPOINTS ? endpoint_names[ep] : "";
}

void api_response_free(api_response *resp) {
    if (resp != NULL) {
        api_buf_free(&resp->body);
    }
}

void api_ctx_init(api_request_ctx *c, const api_limits *lim, const char *prefix) {
    api_ctx_init_buffer(c, lim, prefix, NULL, 0);
}

void api_ctx_init_buffer(api_request_ctx *c, const api_limits *lim, const char *prefix, void *buf,
                         size_t size) {
    c->lim = lim;
    api_arena_init_buffer(&c->arena, buf, size);
    api_problems_init(&c->probs, &c->arena, lim->max_problems);
    c->dec = (api_decoder){.arena = &c->arena, .problems = &c->probs, .limits = lim};
    api_buf_init(&c->dec.path);
    api_buf_puts(&c->dec.path, prefix);
    api_buf_reserve(&c->dec.path, 1);
}

void api_ctx_free(api_request_ctx *c) {
    api_buf_free(&c->dec.path);
    api_arena_free(&c->arena);
}

double api_monotonic_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

bool api_over_budget(const api_limits *lim, double start) {
    return lim->max_request_seconds > 0.0 && api_monotonic_s() - start > lim->max_request_seconds;
}

static void out_of_memory(api_response *resp) {
    api_buf_free(&resp->body);
    resp->status = 503;
    resp->content_type = problem_type;
    api_write_problem(&resp->body, 503, "/problems/out-of-memory", "Out of memory",
                      "the server ran out of memory for this request; try again or ask for less",
                      NULL, NULL);
    api_buf_putc(&resp->body, '\n');
}

void api_problem_response(api_response *resp, int status, const char *type, const char *title,
                          const char *detail) {
    api_buf_init(&resp->body);
    resp->status = status;
    resp->content_type = problem_type;
    api_write_problem(&resp->body, status, type, title, detail, NULL, NULL);
    api_buf_putc(&resp->body, '\n');
}

/* A body that is not one JSON value: 400, or 422 for valid JSON nested too deep. */
static void syntax_problem(api_response *resp, const api_syntax_error *err) {
    char detail[160];
    snprintf(detail, sizeof detail, "%s at byte %zu", err->message, err->offset);
    resp->content_type = problem_type;
    if (err->too_deep) {
        api_problems probs;
        api_arena arena;
        api_arena_init(&arena);
        api_problems_init(&probs, &arena, 1);
        api_problem_add(&probs, "", "%s", detail);
        resp->status = 422;
        api_problem_invalid(&resp->body, &probs);
        api_arena_free(&arena);
    } else {
        resp->status = 400;
        api_write_problem(&resp->body, 400, "/problems/malformed-json", "Malformed JSON", detail,
                          NULL, NULL);
    }
    api_buf_putc(&resp->body, '\n');
}

static void finish(api_response *resp, int status);

void api_handle(api_endpoint ep, const char *body, size_t len, const api_limits *lim,
                api_response *resp) {
    api_limits defaults = api_limits_default();
    if (lim == NULL) {
        lim = &defaults;
    }
    api_buf_init(&resp->body);
    api_buf_reserve(&resp->body, 2048); /* a small plan's answer in one allocation */
    api_syntax_error err;
    if (!api_json_check(body, len, &err)) {
        syntax_problem(resp, &err);
        if (resp->body.failed) {
            out_of_memory(resp);
        }
        return;
    }
    int status = 200;
    /* the tree's nodes come from this block (and more only for large requests) */
    alignas(max_align_t) unsigned char first_block[8192];
    api_json_pool pool;
    api_json_pool_begin(&pool, first_block, sizeof first_block);
    cJSON *root = api_json_parse(body, len); /* api_json_check accepted it */
    if (root == NULL) {
        api_json_pool_end(&pool);
        out_of_memory(resp);
        return;
    }
    if (!cJSON_IsObject(root)) {
        resp->status = 400;
        resp->content_type = problem_type;
        api_write_problem(&resp->body, 400, "/problems/malformed-json", "Malformed JSON",
                          "the body must be one JSON object", NULL, NULL);
        api_buf_putc(&resp->body, '\n');
        api_json_delete(&pool, root);
        api_json_pool_end(&pool);
        return;
    }
    switch (ep) {
        case API_PLAN:
            status = api_plan_node(root, "", lim, &resp->body);
            break;
        case API_PARETO:
            status = api_pareto_endpoint(root, lim, &resp->body);
            break;
        case API_SWEEP:
            status = api_sweep_endpoint(root, lim, &resp->body);
            break;
        case API_BATCH:
            status = api_batch_endpoint(root, lim, &resp->body);
            break;
        case API_INVERSE:
            status = api_inverse_endpoint(root, lim, &resp->body);
            break;
        case API_TOLERANCE:
            status = api_tolerance_endpoint(root, lim, &resp->body);
            break;
    }
    api_json_delete(&pool, root);
    api_json_pool_end(&pool);
    finish(resp, status);
}

/* The common end of an answer: a non-finite number never leaves in a 200, memory failures are
 * 503, and the body ends with a newline. */
static void finish(api_response *resp, int status) {
    if (status == 200 && resp->body.nonfinite > 0) {
        /* every encoder checks its own numbers; this is the last line, never a null in a 200 */
        api_arena arena;
        api_arena_init(&arena);
        resp->body.len = 0;
        resp->body.nonfinite = 0;
        api_problem_range(&resp->body, &arena, "", "a number of the answer");
        api_arena_free(&arena);
        status = 422;
    }
    if (status == 503 || resp->body.failed) {
        out_of_memory(resp);
        return;
    }
    api_buf_putc(&resp->body, '\n');
    resp->status = status;
    resp->content_type = status == 200 ? json_type : problem_type;
}
