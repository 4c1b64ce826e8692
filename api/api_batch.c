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

#define BATCH_SKIPPED 0 /* not solved: the time budget was spent first */

/* The plans of one batch: each answered into its own buffer, on whichever worker takes it. */
typedef struct {
    const api_limits *lim;
    const cJSON **items;
    api_buf *results; /* the plan or its problem document */
    int *status;      /* its status, or BATCH_SKIPPED */
    size_t n;
    api_share share;
} batch_job;

static void batch_worker(void *ctx, size_t worker) {
    (void)worker;
    batch_job *job = ctx;
    size_t begin, end;
    char prefix[32];
    while (api_share_claim(&job->share, &begin, &end)) {
        for (size_t i = begin; i < end; i++) {
            if (api_share_out_of_time(&job->share, i)) {
                job->status[i] = BATCH_SKIPPED;
                continue;
            }
            snprintf(prefix, sizeof prefix, "/plans/%zu", i);
            job->status[i] = api_plan_node(job->items[i], prefix, job->lim, &job->results[i]);
        }
    }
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
    size_t total = (size_t)cJSON_GetArraySize(plans);
    batch_job job = {.lim = lim, .n = total};
    job.items = api_arena_alloc(&c.arena, (total ? total : 1) * sizeof *job.items);
    job.results = api_arena_alloc(&c.arena, (total ? total : 1) * sizeof *job.results);
    job.status = api_arena_alloc(&c.arena, (total ? total : 1) * sizeof *job.status);
    if (job.items == NULL || job.results == NULL || job.status == NULL) {
        api_ctx_free(&c);
        return 503;
    }
    size_t i = 0;
    cJSON_ArrayForEach(m, plans) {
        job.items[i] = m;
        api_buf_init(&job.results[i]);
        i++;
    }
    api_share_init(&job.share, lim, total, 1);
    api_share_run(lim, api_share_workers(lim, total, 2), batch_worker, &job);
    size_t solved = 0, bytes = 16;
    for (i = 0; i < total; i++) {
        solved += job.status[i] != BATCH_SKIPPED;
        bytes += job.results[i].len + 1;
    }
    int status = 200;
    api_buf_reserve(out, bytes);
    api_buf_puts(out, "{\"results\":[");
    for (i = 0; i < total; i++) {
        api_buf_puts(out, i ? ",{\"status\":" : "{\"status\":");
        if (job.status[i] == BATCH_SKIPPED) { /* out of time: the plans solved are kept */
            api_buf_puts(out, "422,\"error\":");
            api_problem_budget(out, lim, solved, total, "plans");
        } else if (job.status[i] == 503 || job.results[i].failed) {
            status = 503;
        } else {
            api_buf_printf(out, "%d,\"%s\":", job.status[i],
                           job.status[i] == 200 ? "plan" : "error");
            api_buf_put(out, job.results[i].data, job.results[i].len);
        }
        api_buf_putc(out, '}');
        api_buf_free(&job.results[i]);
    }
    api_buf_puts(out, "]}");
    api_ctx_free(&c);
    return status;
}
