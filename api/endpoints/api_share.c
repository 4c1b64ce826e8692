/* api_share.c - a request's independent items shared out over threads, budget and order kept. */
#include "api_endpoints.h"

void api_share_init(api_share *s, const api_limits *lim, size_t n, size_t chunk) {
    atomic_init(&s->next, 0);
    atomic_init(&s->out_of_time, false);
    s->n = n;
    s->chunk = chunk > 0 ? chunk : 1;
    s->started = api_monotonic_s();
    s->lim = lim;
    /* the request's work deadline, else (an endpoint called directly) its budget from now */
    s->deadline = lim->deadline > 0.0              ? api_work_deadline(lim)
                  : lim->max_request_seconds > 0.0 ? s->started + lim->max_request_seconds
                                                   : 0.0;
}

bool api_share_claim(api_share *s, size_t *begin, size_t *end) {
    size_t b = atomic_fetch_add(&s->next, s->chunk);
    if (b >= s->n) {
        return false;
    }
    *begin = b;
    *end = s->n - b < s->chunk ? s->n : b + s->chunk;
    return true;
}

bool api_share_out_of_time(api_share *s, size_t k) {
    if (k == 0) {
        return false;
    }
    if (atomic_load_explicit(&s->out_of_time, memory_order_relaxed)) {
        return true;
    }
    const api_executor *ex = s->lim->executor;
    if ((s->deadline > 0.0 && api_monotonic_s() > s->deadline) ||
        (ex != NULL && ex->stop != NULL && ex->stop(ex->pool))) {
        atomic_store(&s->out_of_time, true);
        return true;
    }
    return false;
}

size_t api_share_workers(const api_limits *lim, size_t n, size_t min_items) {
    const api_executor *ex = lim->executor;
    if (ex == NULL || ex->run == NULL || ex->workers <= 1) {
        return 1;
    }
    size_t by_items = min_items > 0 ? n / min_items : n;
    size_t w = by_items < ex->workers ? by_items : ex->workers;
    return w > 1 ? w : 1;
}

void api_share_run(const api_limits *lim, size_t workers, api_task_fn fn, void *ctx) {
    if (workers > 1) {
        lim->executor->run(lim->executor->pool, workers, fn, ctx);
        return;
    }
    fn(ctx, 0);
}

bool api_share_decode(const api_request_ctx *main, const cJSON *root, api_request_ctx *own,
                      api_watch *watch, api_request *req) {
    api_ctx_init(own, main->lim, "");
    for (size_t j = 0; j < main->dec.n_watch; j++) {
        watch[j] = (api_watch){main->dec.watch[j].node, NULL};
    }
    own->dec.watch = watch;
    own->dec.n_watch = main->dec.n_watch;
    own->dec.extra = main->dec.extra;
    own->dec.n_extra = main->dec.n_extra;
    if (!api_decode_request(&own->dec, root, API_KIND_PLAN, req) || own->probs.count > 0) {
        return false;
    }
    for (size_t j = 0; j < main->dec.n_watch; j++) {
        if (watch[j].slot == NULL) {
            return false;
        }
    }
    return true;
}

bool api_work_budget_stops(void *lim) {
    return api_work_stop_requested(lim);
}
