/* api_handle.c - the entry of every request: syntax, parse, dispatch, forms, memory failures. */
#include "api.h"
#include "endpoints/api_endpoints.h"
#include "json/api_json.h"
#include "render/api_render.h"

#include <stdalign.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

static const char *const json_type = "application/json";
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
        case API_SHIFT:
            status = api_shift_endpoint(root, lim, &resp->body);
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

void api_init(void) {
    api_json_pool_install();
}

void api_handle_format(api_endpoint ep, api_format fmt, const char *body, size_t len,
                       const api_limits *lim, api_response *resp) {
    api_handle(ep, body, len, lim, resp);
    if (fmt == API_FORMAT_JSON || resp->status != 200) {
        return; /* problem documents stay JSON */
    }
    api_limits defaults = api_limits_default();
    alignas(max_align_t) unsigned char first_block[8192];
    api_json_pool pool;
    api_json_pool_begin(&pool, first_block, sizeof first_block);
    /* both texts are valid JSON: the answer is syncplan's, the request passed api_json_check */
    cJSON *answer = api_json_parse(resp->body.data, resp->body.len);
    cJSON *request = api_json_parse(body, len);
    api_buf out;
    api_buf_init(&out);
    api_render_input in = {
        .ep = ep, .request = request, .answer = answer, .lim = lim ? lim : &defaults};
    bool ok = answer != NULL && request != NULL &&
              (fmt == API_FORMAT_CSV ? api_render_csv(&in, &out) : api_render_svg(&in, &out)) &&
              !out.failed;
    api_json_delete(&pool, answer);
    api_json_delete(&pool, request);
    api_json_pool_end(&pool);
    api_buf_free(&resp->body);
    if (!ok) {
        api_buf_free(&out);
        api_problem_response(resp, 503, "/problems/out-of-memory", "Out of memory",
                             "the server ran out of memory for this request; try again or ask "
                             "for less");
        return;
    }
    resp->body = out;
    resp->content_type = api_format_media_type(fmt);
}
