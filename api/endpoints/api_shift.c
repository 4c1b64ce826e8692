/* api_shift.c - POST /v1/shift: the whole shift, and the second bump over the dogs' position. */
#include "api_endpoints.h"

#include <math.h>

static bool trace_alloc(api_arena *a, size_t per_phase, sync_shift_trace *tr) {
    size_t cap = per_phase * SYNC_PHASES;
    *tr = (sync_shift_trace){.per_phase = per_phase, .cap = cap};
    if (per_phase == 0) {
        return true;
    }
    double *v = api_arena_alloc(a, 10 * cap * sizeof *v);
    tr->phase = api_arena_alloc(a, cap);
    if (v == NULL || tr->phase == NULL) {
        return false;
    }
    double **cols[10] = {&tr->t,       &tr->x,        &tr->v,      &tr->force,  &tr->lever,
                         &tr->contact, &tr->w_sleeve, &tr->w_ring, &tr->w_gear, &tr->ring_angle};
    for (int i = 0; i < 10; i++) {
        *cols[i] = v + (size_t)i * cap;
    }
    return true;
}

/* ---- The second bump over one pitch --------------------------------------------------------- */

typedef struct {
    const api_request *req;
    api_bump_distribution *d;
    api_shift_slot *slots; /* one per worker */
    api_share share;
} bump_job;

static unsigned char bump_state(sync_status st, const sync_shift_result *r) {
    if (st != SYNC_OK) {
        return API_BUMP_FAILED;
    }
    if (!r->phase[SYNC_PHASE_SECOND_BUMP].reached) {
        return API_BUMP_NOT_REACHED;
    }
    if (r->warnings & SYNC_SHIFT_WARN_STALL) {
        return API_BUMP_STALL;
    }
    return r->bump_contact ? API_BUMP_CONTACT : API_BUMP_NONE;
}

static void bump_work(void *ctx, size_t w) {
    bump_job *job = ctx;
    api_bump_distribution *d = job->d;
    sync_shift_spec spec = job->req->shift->spec;
    size_t begin, end;
    while (api_share_claim(&job->share, &begin, &end)) {
        for (size_t k = begin; k < end; k++) {
            d->peak[k] = d->impulse[k] = 0.0;
            if (api_share_out_of_time(&job->share, k)) {
                d->state[k] = API_BUMP_TIME_BUDGET;
                continue;
            }
            spec.dog_position = d->position[k];
            sync_status st = api_shift_run(job->req, &spec, &job->slots[w], NULL);
            const sync_shift_result *r = job->slots[w].result;
            d->state[k] = bump_state(st, r);
            if (d->state[k] <= API_BUMP_STALL) {
                d->peak[k] = r->bump_peak;
                d->impulse[k] = r->bump_impulse;
            }
        }
    }
}

/* Every position of the uniform distribution, shared over the executor's threads; the worst
 * (the highest second bump, touching positions first) is the one the answer shows. */
static bool bump_distribution(api_request_ctx *c, const api_request *req,
                              api_bump_distribution *d) {
    size_t n = req->shift->distribution_samples;
    double pitch = req->shift->spec.dog_pitch;
    d->n = n;
    d->position = api_arena_alloc(&c->arena, 3 * n * sizeof *d->position);
    d->state = api_arena_alloc(&c->arena, n);
    if (d->position == NULL || d->state == NULL) {
        return false;
    }
    d->peak = d->position + n;
    d->impulse = d->peak + n;
    for (size_t k = 0; k < n; k++) {
        d->position[k] = pitch * ((double)k + 0.5) / (double)n;
    }
    size_t workers = api_share_workers(c->lim, n, 4);
    bump_job job = {.req = req, .d = d};
    job.slots = api_arena_alloc(&c->arena, workers * sizeof *job.slots);
    if (job.slots == NULL) {
        return false;
    }
    for (size_t w = 0; w < workers; w++) {
        if (!api_shift_slot_alloc(&c->arena, req, &job.slots[w])) {
            return false;
        }
    }
    api_share_init(&job.share, c->lim, n, 1);
    api_share_run(c->lim, workers, bump_work, &job);
    size_t worst = 0;
    int rank = -1; /* contact beats none beats the rest; then the peak */
    for (size_t k = 0; k < n; k++) {
        int r = d->state[k] == API_BUMP_CONTACT || d->state[k] == API_BUMP_STALL ? 2
                : d->state[k] == API_BUMP_NONE                                   ? 1
                                                                                 : 0;
        if (r > rank || (r == rank && d->peak[k] > d->peak[worst])) {
            rank = r;
            worst = k;
        }
    }
    d->worst = worst;
    return true;
}

/* ---- The endpoint ----------------------------------------------------------------------------
 */

static int refuse(api_request_ctx *c, const api_request *req, api_buf *out, sync_status st,
                  const sync_shift_result *r) {
    switch (st) {
        case SYNC_ERR_NO_MEMORY:
            return 503;
        case SYNC_ERR_WORK_LIMIT:
            api_write_problem(out, 422, "/problems/work-limit", "Work limit",
                              "the shift needed more than " SYNC_LIMIT_TEXT(SYNC_SHIFT_MAX_STEPS) " integrator steps or " SYNC_LIMIT_TEXT(
                                  SYNC_SHIFT_MAX_EVENTS) " events (a force that stops and starts "
                                                         "the sleeve again and "
                                                         "again, a table of very many points), or "
                                                         "phase 3's t_s search more "
                                                         "than " SYNC_LIMIT_TEXT(
                                                             SYNC_ROOT_MAX_STEPS) " steps",
                              NULL, NULL);
            return 422;
        case SYNC_ERR_CONTROL_ABOVE_MAX:
            api_problem_control_above(out, &c->arena, "", r->plan.control_peak,
                                      r->phase[SYNC_PHASE_BLOCKING].t0 + r->plan.control_peak_time,
                                      req->opt.control_max);
            return 422;
        case SYNC_ERR_RANGE:
            api_problem_range(out, &c->arena, "", "a figure of the shift");
            return 422;
        default:
            api_write_problem(out, 422, "/problems/invalid-request", "Invalid request",
                              sync_status_name(st), NULL, NULL);
            return 422;
    }
}

/* Whether every number of the JSON answer would be finite (the trajectory scanned, not
 * written): what decides between a 200 and a 422 when the answer is CSV or SVG. */
static bool shift_numbers_finite(const api_request *req, const sync_shift_result *r,
                                 const sync_shift_trace *tr, const api_bump_distribution *dist,
                                 bool *failed) {
    api_buf head;
    api_buf_init(&head);
    api_encode_shift(&head, req, r, NULL, dist);
    bool finite = head.nonfinite == 0;
    *failed = head.failed;
    api_buf_free(&head);
    const double *cols[10] = {tr->t,       tr->x,        tr->v,      tr->force,  tr->lever,
                              tr->contact, tr->w_sleeve, tr->w_ring, tr->w_gear, tr->ring_angle};
    for (size_t i = 0; finite && tr->per_phase > 0 && i < tr->n; i++) {
        for (int k = 0; k < 10; k++) {
            finite &= isfinite(cols[k][i]) != 0;
        }
    }
    return finite;
}

/* The 200 answer of a solved shift in the form fmt, or the 422 of a number that is not finite. */
static int answer(api_request_ctx *c, const api_request *req, const sync_shift_result *r,
                  const sync_shift_trace *tr, const api_bump_distribution *dist, api_format fmt,
                  api_buf *out) {
    if (api_format_rendered(fmt)) { /* CSV, SVG or a bundle: only finite numbers drawn */
        bool failed = false;
        if (!shift_numbers_finite(req, r, tr, dist, &failed)) {
            api_problem_range(out, &c->arena, "", "a figure of the shift");
            return 422;
        }
        if (failed) {
            return 503;
        }
    }
    api_answer_start start = api_answer_begin(out);
    if (api_format_json(fmt)) { /* a bundle: its figure and table after the JSON */
        api_encode_shift(out, req, r, tr->per_phase ? tr : NULL, dist);
        int status = api_answer_end(out, start, &c->arena, "", "a figure of the shift");
        if (status != 200 || fmt == API_FORMAT_JSON) {
            return status;
        }
    }
    api_shift_view v = {.req = req, .r = r, .tr = tr->per_phase ? tr : NULL, .dist = dist};
    return api_render_answer(api_render_shift(out, fmt, c->lim, &v), out, start.len, c->lim,
                             "writing its answer");
}

int api_shift_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    static const char *const extra[] = {"shift"};
    c.dec.extra = extra;
    c.dec.n_extra = 1;
    api_request req;
    bool ok = api_decode_request(&c.dec, root, API_KIND_PLAN, &req);
    if (cJSON_GetObjectItemCaseSensitive(root, "shift") == NULL) {
        api_problem_add(&c.probs, "/shift",
                        "is required: the sleeve's travel (mass, gaps, detent, dog teeth)");
        ok = false;
    }
    if (!ok || c.probs.count > 0 || req.shift == NULL || !req.act.present) {
        return api_ctx_refuse(&c, out);
    }
    api_bump_distribution dist = {0};
    sync_shift_spec spec = req.shift->spec;
    if (req.shift->distribution) {
        if (!bump_distribution(&c, &req, &dist)) {
            api_ctx_free(&c);
            return 503;
        }
        spec.dog_position = dist.position[dist.worst];
    }
    api_shift_slot slot;
    sync_shift_trace tr;
    if (!api_shift_slot_alloc(&c.arena, &req, &slot) ||
        !trace_alloc(&c.arena, req.shift->samples, &tr)) {
        api_ctx_free(&c);
        return 503;
    }
    sync_status st = api_shift_run(&req, &spec, &slot, tr.per_phase ? &tr : NULL);
    int status = st == SYNC_OK ? answer(&c, &req, slot.result, &tr,
                                        req.shift->distribution ? &dist : NULL, fmt, out)
                               : refuse(&c, &req, out, st, slot.result);
    api_ctx_free(&c);
    return status;
}
