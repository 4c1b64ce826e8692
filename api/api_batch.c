/* api_batch.c - POST /v1/batch: many plans in one request, each answered in order, within budget.
 */
#include "api_internal.h"

#include <stdio.h>
#include <string.h>

static size_t plan_samples(const cJSON *plan) {
    const cJSON *s =
        cJSON_IsObject(plan) ? cJSON_GetObjectItemCaseSensitive(plan, "samples") : NULL;
    if (s == NULL) {
        return 101;
    }
    if (!cJSON_IsNumber(s) || !(s->valuedouble >= 0) || s->valuedouble > 1e15) {
        return 0; /* refused by the plan's own decoding */
    }
    return (size_t)s->valuedouble;
}

int api_batch_endpoint(const cJSON *root, const api_limits *lim, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    const cJSON *plans = NULL, *m;
    cJSON_ArrayForEach(m, root) {
        if (strcmp(m->string, "plans") != 0) {
            api_buf path;
            api_buf_init(&path);
            api_path_push_key(&path, m->string);
            api_problem_add(&c.probs, path.data, "unknown member (expected one of: plans)");
            api_buf_free(&path);
        } else if (plans != NULL) {
            api_problem_add(&c.probs, "/plans", "duplicate member");
        } else {
            plans = m;
        }
    }
    if (plans == NULL) {
        api_problem_add(&c.probs, "/plans", "is required");
    } else if (!cJSON_IsArray(plans)) {
        api_problem_add(&c.probs, "/plans", "must be an array of plan requests");
    } else if ((size_t)cJSON_GetArraySize(plans) > lim->max_batch) {
        api_problem_add(&c.probs, "/plans", "must have at most %zu plans (max-batch)",
                        lim->max_batch);
    } else {
        size_t total = 0;
        cJSON_ArrayForEach(m, plans) {
            total += plan_samples(m);
        }
        if (total > lim->max_batch_samples) {
            api_problem_add(&c.probs, "/plans",
                            "asks for %zu trajectory samples in all, more than %zu: ask for fewer "
                            "samples per plan",
                            total, lim->max_batch_samples);
        }
    }
    if (c.probs.count > 0) {
        api_problem_invalid(out, &c.probs);
        api_ctx_free(&c);
        return 422;
    }
    api_buf_puts(out, "{\"results\":[");
    size_t i = 0, total = (size_t)cJSON_GetArraySize(plans);
    char prefix[32];
    int status = 200;
    double started = api_monotonic_s();
    cJSON_ArrayForEach(m, plans) {
        snprintf(prefix, sizeof prefix, "/plans/%zu", i);
        api_buf_puts(out, i ? ",{\"status\":" : "{\"status\":");
        if (i > 0 && api_over_budget(lim, started)) { /* the plans solved so far are kept */
            api_buf_puts(out, "422,\"error\":");
            api_problem_budget(out, lim, i, total, "plans");
            api_buf_putc(out, '}');
            i++;
            continue;
        }
        size_t at = out->len;
        api_buf_puts(out, "200,\"plan\":");
        int st = api_plan_node(m, prefix, lim, out);
        if (st == 503) {
            status = 503;
            break;
        }
        if (st != 200) { /* rewrite the head: status and member name */
            api_buf tail;
            api_buf_init(&tail);
            size_t head = strlen("200,\"plan\":");
            api_buf_put(&tail, out->data + at + head, out->len - at - head);
            out->len = at;
            api_buf_printf(out, "%d,\"error\":", st);
            api_buf_put(out, tail.data, tail.len);
            status = tail.failed ? 503 : status;
            api_buf_free(&tail);
        }
        api_buf_putc(out, '}');
        i++;
    }
    api_buf_puts(out, "]}");
    api_ctx_free(&c);
    return status;
}
