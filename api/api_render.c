/* api_render.c - an answer in another form: parse the JSON answer back, render CSV or SVG. */
#include "api_internal.h"

#include <stdalign.h>
#include <stddef.h>
#include <string.h>

bool api_format_parse(const char *name, api_format *out) {
    static const char *const names[] = {"json", "csv", "svg"};
    for (int i = 0; i < 3; i++) {
        if (strcmp(name, names[i]) == 0) {
            *out = (api_format)i;
            return true;
        }
    }
    return false;
}

const char *api_format_media_type(api_format fmt) {
    switch (fmt) {
        case API_FORMAT_CSV:
            return "text/csv; charset=utf-8; header=present";
        case API_FORMAT_SVG:
            return "image/svg+xml";
        default:
            return "application/json";
    }
}

bool api_render_loads(const api_render_input *in, const cJSON *plan, const cJSON *plan_request,
                      double scale, api_arena *arena, double **control, double **comfort,
                      size_t *n) {
    *control = *comfort = NULL;
    *n = 0;
    const cJSON *t =
        cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(plan, "trajectory"), "t");
    if (!cJSON_IsArray(t)) {
        return false;
    }
    static const char *const extra[] = {"target", "tolerances", "method", "count", "seed"};
    api_request_ctx c;
    api_ctx_init(&c, in->lim, "");
    c.dec.extra = in->ep == API_INVERSE ? extra : extra + 1;
    c.dec.n_extra = in->ep == API_INVERSE ? 1 : 0;
    api_request req;
    bool ok = api_decode_request(&c.dec, plan_request, API_KIND_PLAN, &req);
    size_t m = (size_t)cJSON_GetArraySize(t);
    if (ok) {
        if (scale != 1.0) {
            api_scale_control(&req, scale);
            for (size_t i = 0; i < req.sys.control.count; i++) {
                sync_term_prepare((sync_term *)&req.sys.control.terms[i]);
            }
        }
        *control = api_arena_alloc(arena, (m ? m : 1) * sizeof(double));
        *comfort = api_arena_alloc(arena, (m ? m : 1) * sizeof(double));
        ok = *control != NULL && *comfort != NULL;
    }
    if (ok) {
        sync_combo f = {.level = 0, .k_control = 1.0};
        sync_combo q = {.level = 0, .k_control = 1.0, .k_vehicle = -1.0, .k_drag = -1.0};
        size_t i = 0;
        const cJSON *x;
        cJSON_ArrayForEach(x, t) {
            (*control)[i] = sync_combo_eval(&req.sys, &f, x->valuedouble);
            (*comfort)[i] = sync_combo_eval(&req.sys, &q, x->valuedouble);
            i++;
        }
        *n = m;
    }
    api_ctx_free(&c);
    return ok;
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
