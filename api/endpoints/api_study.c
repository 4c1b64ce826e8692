/* api_study.c - a request solved item by item over threads: the skeleton of sweeps and studies. */
#include "api_endpoints.h"

#include <stdio.h>
#include <string.h>

bool api_study_bound(api_request_ctx *c, char (*where)[24], const char *what) {
    bool ok = true;
    for (size_t a = 0; a < c->dec.n_watch; a++) {
        if (c->dec.watch[a].slot == NULL) {
            char p[48];
            snprintf(p, sizeof p, "%s/parameter", where[a]);
            api_problem_add(&c->probs, p, "must point to a number t_s depends on (%s)", what);
            ok = false;
        }
    }
    return ok;
}

const char *api_study_bind(api_decoder *d, const cJSON *root, const cJSON *parameter, size_t i,
                           const char *own_prefix, const char *inside_msg, const char *again_msg) {
    const char *why = NULL;
    const cJSON *target = NULL;
    if (!cJSON_IsString(parameter)) {
        api_decode_problem_at(d, "parameter",
                              parameter ? "must be a string (a JSON Pointer)" : "is required");
    } else if (strncmp(parameter->valuestring, own_prefix, strlen(own_prefix)) == 0) {
        api_decode_problem_at(d, "parameter", inside_msg);
    } else if ((target = api_pointer_resolve(root, parameter->valuestring, &why)) == NULL) {
        api_decode_problem_at(d, "parameter", why);
    } else if (!cJSON_IsNumber(target)) {
        api_decode_problem_at(d, "parameter", "must point to a number of this request");
    } else {
        for (size_t k = 0; k < i; k++) {
            if (d->watch[k].node == target) {
                api_decode_problem_at(d, "parameter", again_msg);
                return NULL;
            }
        }
        d->watch[i].node = target;
        return parameter->valuestring;
    }
    return NULL;
}

static void worker_init(api_study_worker *w) {
    api_arena_init_buffer(&w->scratch, w->scratch_first, sizeof w->scratch_first);
}

bool api_study_begin(api_study *s, size_t min_items) {
    api_request_ctx *c = s->c;
    s->prepare = false;
    for (size_t a = 0; a < c->dec.n_watch; a++) {
        s->prepare |= api_slot_in_table(s->req, c->dec.watch[a].slot);
    }
    s->n_workers = api_share_workers(c->lim, s->n, min_items);
    s->workers = api_arena_alloc(&c->arena, s->n_workers * sizeof *s->workers);
    if (s->workers == NULL) {
        s->n_workers = 0;
        return false;
    }
    s->workers[0].c = c;
    s->workers[0].req = s->req;
    s->workers[0].decoded = true;
    worker_init(&s->workers[0]);
    for (size_t w = 1; w < s->n_workers; w++) {
        api_study_worker *wk = &s->workers[w];
        wk->c = &wk->own;
        wk->req = &wk->own_req;
        worker_init(wk);
        wk->decoded = api_share_decode(c, s->root, &wk->own, wk->own_watch, &wk->own_req);
    }
    return true;
}

static void study_work(void *ctx, size_t w) {
    api_study *s = ctx;
    api_study_worker *wk = &s->workers[w];
    if (!wk->decoded) { /* out of memory: the other workers take its items */
        return;
    }
    size_t begin, end;
    while (api_share_claim(&s->share, &begin, &end)) {
        for (size_t k = begin; k < end; k++) {
            s->item(s, wk, k, api_share_out_of_time(&s->share, k));
        }
    }
}

void api_study_run(api_study *s, size_t chunk) {
    api_share_init(&s->share, s->c->lim, s->n, chunk);
    api_share_run(s->c->lim, s->n_workers, study_work, s);
}

void api_study_end(api_study *s) {
    for (size_t w = 0; w < s->n_workers; w++) {
        api_study_worker *wk = &s->workers[w];
        s->c->arena.failed |= wk->scratch.failed;
        api_arena_free(&wk->scratch);
        if (w > 0) {
            s->c->arena.failed |= wk->own.arena.failed;
            api_ctx_free(&wk->own);
        }
    }
    s->n_workers = 0;
}

bool api_study_revalidate(api_study *s, api_study_worker *w) {
    w->c->probs.arena = &w->scratch;
    return api_revalidate(&w->c->dec, w->req, API_KIND_PLAN, s->prepare);
}

void api_study_item_done(api_study_worker *w) {
    api_request_ctx *c = w->c;
    c->probs.count = 0;
    c->probs.arena = &c->arena;
    bool failed = w->scratch.failed;
    api_arena_reset(&w->scratch);
    w->scratch.failed = failed;
}
