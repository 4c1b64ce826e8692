/* api_batch.c - POST /v1/batch: many plans in one request, each answered in order, within budget.
 */
#include "api_endpoints.h"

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
    api_buf *results;    /* the plan or its problem document */
    api_batch_row *rows; /* for CSV and SVG: each plan's row instead (NULL for JSON) */
    int *status;         /* its status, or BATCH_SKIPPED */
    size_t n;
    api_share share;
} batch_job;

/* The head of result i, as it stands in the answer. */
static void result_head(api_buf *r, size_t i, int status) {
    api_buf_puts(r, i ? ",{\"status\":" : "{\"status\":");
    if (status == 200) {
        api_buf_puts(r, "200,\"plan\":");
    } else {
        api_buf_printf(r, "%d,\"error\":", status);
    }
}

/* Solves plan i into its result: the whole element of the answer, comma included. */
static void solve_one(batch_job *job, size_t i) {
    char prefix[32];
    snprintf(prefix, sizeof prefix, "/plans/%zu", i);
    if (job->rows != NULL) { /* its row; its problem document is not kept */
        api_buf scratch;
        api_buf_init(&scratch);
        job->status[i] = api_plan_row(job->items[i], prefix, job->lim, &scratch, &job->rows[i]);
        if (scratch.failed) {
            job->status[i] = 503;
        }
        api_buf_free(&scratch);
        return;
    }
    api_buf *r = &job->results[i];
    result_head(r, i, 200);
    size_t head = r->len;
    int st = api_plan_node(job->items[i], prefix, job->lim, API_FORMAT_JSON, r);
    job->status[i] = st;
    if (st != 200 && st != 503) { /* a problem document: rewrite the head */
        api_buf doc;
        api_buf_init(&doc);
        result_head(&doc, i, st);
        api_buf_put(&doc, r->data + head, r->len - head);
        api_buf_free(r);
        *r = doc;
    }
    api_buf_putc(r, '}');
}

static void batch_worker(void *ctx, size_t worker) {
    (void)worker;
    batch_job *job = ctx;
    size_t begin, end;
    while (api_share_claim(&job->share, &begin, &end)) {
        for (size_t i = begin; i < end; i++) {
            if (api_share_out_of_time(&job->share, i)) {
                job->status[i] = BATCH_SKIPPED;
            } else {
                solve_one(job, i);
            }
        }
    }
}

/* The answer's elements copied to their places in it, a range per worker, in parallel. */
typedef struct {
    api_buf *results;
    const size_t *offset; /* of element i in the answer */
    char *answer;
    size_t n, workers;
} copy_job;

static void copy_worker(void *ctx, size_t w) {
    copy_job *cj = ctx;
    for (size_t i = cj->n * w / cj->workers; i < cj->n * (w + 1) / cj->workers; i++) {
        memcpy(cj->answer + cj->offset[i], cj->results[i].data, cj->results[i].len);
        api_buf_free(&cj->results[i]);
    }
}

/* A batch as CSV or SVG: a row per plan, the skipped ones refused for the time budget. */
static int render_batch(batch_job *job, api_format fmt, api_buf *out) {
    for (size_t i = 0; i < job->n; i++) {
        if (job->status[i] == 503) {
            return 503;
        }
        if (job->status[i] == BATCH_SKIPPED) {
            job->rows[i] = (api_batch_row){.status = 422, .type = "/problems/work-limit"};
        }
    }
    return api_render_answer(api_render_batch(out, fmt, job->lim, job->rows, job->n), out, out->len,
                             job->lim, "writing its answer");
}

int api_batch_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out) {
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
    if (fmt != API_FORMAT_JSON) {
        job.rows = api_arena_alloc(&c.arena, (total ? total : 1) * sizeof *job.rows);
        if (job.rows == NULL) {
            api_ctx_free(&c);
            return 503;
        }
    }
    size_t i = 0;
    cJSON_ArrayForEach(m, plans) {
        job.items[i] = m;
        api_buf_init(&job.results[i]);
        i++;
    }
    api_share_init(&job.share, lim, total, 1);
    api_share_run(lim, api_share_workers(lim, total, 2), batch_worker, &job);
    size_t solved = 0;
    int status = 200;
    for (i = 0; i < total; i++) {
        solved += job.status[i] != BATCH_SKIPPED;
        status = job.status[i] == 503 || job.results[i].failed ? 503 : status;
    }
    if (fmt != API_FORMAT_JSON) {
        status = status == 200 ? render_batch(&job, fmt, out) : status;
        api_ctx_free(&c);
        return status;
    }
    for (i = 0; i < total && status == 200; i++) {
        if (job.status[i] == BATCH_SKIPPED) { /* out of time: the plans solved are kept */
            result_head(&job.results[i], i, 422);
            api_problem_budget(&job.results[i], lim, solved, total, "plans");
            api_buf_putc(&job.results[i], '}');
            status = job.results[i].failed ? 503 : status;
        }
    }
    static const char open[] = "{\"results\":[";
    size_t *offset = api_arena_alloc(&c.arena, (total ? total : 1) * sizeof *offset);
    size_t bytes = sizeof open - 1;
    for (i = 0; i < total && offset != NULL; i++) {
        offset[i] = out->len + bytes;
        bytes += job.results[i].len;
    }
    if (status != 200 || offset == NULL || !api_buf_reserve(out, bytes + 2)) {
        for (i = 0; i < total; i++) {
            api_buf_free(&job.results[i]);
        }
        api_ctx_free(&c);
        return 503;
    }
    memcpy(out->data + out->len, open, sizeof open - 1);
    size_t workers = api_share_workers(lim, bytes, 256 * 1024); /* worth it for large answers */
    copy_job cj = {job.results, offset, out->data, total, workers};
    api_share_run(lim, workers, copy_worker, &cj);
    out->len += bytes;
    out->data[out->len] = '\0';
    api_buf_puts(out, "]}");
    api_ctx_free(&c);
    return status;
}
