/* api_handle.c - the entry of every request: syntax, parse, dispatch, forms, memory failures. */
#include "api.h"
#include "endpoints/api_endpoints.h"
#include "json/api_json.h"

#include <stdalign.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

static const char *const problem_type = "application/problem+json";

static void out_of_memory(api_response *resp) {
    api_buf_free(&resp->body);
    resp->status = 503;
    resp->content_type = problem_type;
    api_write_problem(&resp->body, 503, "/problems/out-of-memory", "Out of memory",
                      "the server ran out of memory for this request; try again or ask for less",
                      NULL, NULL);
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

static void finish(api_response *resp, int status, api_format fmt);

/* What decides before the work: the answer's size against max-answer-bytes, then the
 * executor's say on memory for it. 0 when the work may go on, else the status written. */
static int before_work(api_endpoint ep, api_format fmt, const cJSON *root, const api_limits *lim,
                       api_buf *out) {
    char why[160];
    size_t bytes = api_answer_bound(ep, fmt, root, lim, NULL, 0);
    if (lim->max_answer_bytes > 0 && bytes > lim->max_answer_bytes) {
        api_answer_bound(ep, fmt, root, lim, why, sizeof why);
        api_problem_answer_size(out, lim, bytes, why);
        return 422;
    }
    const api_executor *ex = lim->executor;
    if (ex != NULL && ex->reserve != NULL && !ex->reserve(ex->pool, bytes)) {
        api_problem_deadline(out, lim, "waiting for memory for its answer");
        return 422;
    }
    return 0;
}

/* Every request: syntax, parse, the answer's bound, dispatch, its form, memory failures. */
static void handle(api_endpoint ep, api_format fmt, const char *body, size_t len,
                   const api_limits *given, api_response *resp) {
    api_limits lim = given != NULL ? *given : api_limits_default();
    if (lim.deadline <= 0.0 && lim.max_request_seconds > 0.0) { /* from now */
        lim.deadline = api_monotonic_s() + lim.max_request_seconds;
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
    int status = before_work(ep, fmt, root, &lim, &resp->body);
    switch (status != 0 ? API_ENDPOINTS : (int)ep) {
        case API_PLAN:
            status = api_plan_node(root, "", &lim, fmt, &resp->body);
            break;
        case API_PARETO:
            status = api_pareto_endpoint(root, &lim, fmt, &resp->body);
            break;
        case API_SWEEP:
            status = api_sweep_endpoint(root, &lim, fmt, &resp->body);
            break;
        case API_BATCH:
            status = api_batch_endpoint(root, &lim, fmt, &resp->body);
            break;
        case API_INVERSE:
            status = api_inverse_endpoint(root, &lim, fmt, &resp->body);
            break;
        case API_TOLERANCE:
            status = api_tolerance_endpoint(root, &lim, fmt, &resp->body);
            break;
        case API_GEARBOX:
            status = api_gearbox_endpoint(root, &lim, fmt, &resp->body);
            break;
        case API_SHIFT:
            status = api_shift_endpoint(root, &lim, fmt, &resp->body);
            break;
        case API_OPTIMIZE:
            status = api_optimize_endpoint(root, &lim, fmt, &resp->body);
            break;
        default: /* refused before the work */
            break;
    }
    api_json_delete(&pool, root);
    api_json_pool_end(&pool);
    finish(resp, status, fmt);
}

bool api_handle_small(api_endpoint ep, api_format fmt, const char *body, size_t len,
                      const api_limits *given, api_response *resp) {
    if (ep != API_PLAN || fmt == API_FORMAT_SVG || fmt == API_FORMAT_BUNDLE ||
        len > API_SMALL_BODY) {
        return false;
    }
    api_syntax_error err;
    if (!api_json_check(body, len, &err)) {
        api_buf_init(&resp->body);
        syntax_problem(resp, &err);
        if (resp->body.failed) {
            out_of_memory(resp);
        }
        return true;
    }
    api_limits lim = given != NULL ? *given : api_limits_default();
    alignas(max_align_t) unsigned char first_block[8192];
    api_json_pool pool;
    api_json_pool_begin(&pool, first_block, sizeof first_block);
    cJSON *root = api_json_parse(body, len);
    int status = 0;
    api_buf out;
    api_buf_init(&out);
    api_buf_reserve(&out, 2048);
    if (root != NULL && cJSON_IsObject(root)) {
        status = before_work(ep, fmt, root, &lim, &out);
        status = status != 0 ? status : api_plan_closed_form(root, &lim, fmt, &out);
    }
    api_json_delete(&pool, root);
    api_json_pool_end(&pool);
    if (status == 0) { /* for the pool, as any request */
        api_buf_free(&out);
        return false;
    }
    resp->body = out;
    finish(resp, status, fmt);
    return true;
}

void api_handle(api_endpoint ep, const char *body, size_t len, const api_limits *lim,
                api_response *resp) {
    handle(ep, API_FORMAT_JSON, body, len, lim, resp);
}

void api_handle_format(api_endpoint ep, api_format fmt, const char *body, size_t len,
                       const api_limits *lim, api_response *resp) {
    handle(ep, fmt, body, len, lim, resp);
}

/* A bundle's body, its JSON answer then ,"svg":…,"csv":…, made one object:
 * {"answer":…,"svg":…,"csv":…}. False when memory ran out. */
static bool bundle_wrap(api_buf *body) {
    static const char head[] = "{\"answer\":";
    size_t n = sizeof head - 1;
    if (!api_buf_reserve(body, n + 2)) {
        return false;
    }
    memmove(body->data + n, body->data, body->len);
    memcpy(body->data, head, n);
    body->len += n;
    api_buf_putc(body, '}');
    return !body->failed;
}

/* The common end of an answer: a non-finite number never leaves in a 200, memory failures are
 * 503, and a JSON body ends with a newline (CSV and SVG end with their own line ends). */
static void finish(api_response *resp, int status, api_format fmt) {
    bool json = status != 200 || api_format_json(fmt);
    if (status == 200 && json && resp->body.nonfinite > 0) {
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
    if (status == 200 && fmt == API_FORMAT_BUNDLE && !bundle_wrap(&resp->body)) {
        out_of_memory(resp);
        return;
    }
    if (json) {
        api_buf_putc(&resp->body, '\n');
    }
    resp->status = status;
    resp->content_type = status != 200 ? problem_type : api_format_media_type(fmt);
}

void api_init(void) {
    api_json_pool_install();
}
