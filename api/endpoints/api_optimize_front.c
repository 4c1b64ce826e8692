/* api_optimize_front.c - /v1/optimize with two objectives: ends by multi-start, then the front. */
#include "api_optimize_front.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---- The runs: the ends' multi-start (phase 1), then one chain per combination (phase 2) ---- */

typedef struct {
    const api_opt_spec *spec;
    const api_opt_shape *shape;
    api_opt_front_result *res;
    bool chains;     /* phase 2 */
    double deadline; /* phase 1's: phase 2 keeps the request's one budget */
} front_job;

typedef struct {
    api_study *run;
    const front_job *job;
} front_stop;

static bool front_stops(void *ctx) {
    front_stop *s = ctx;
    return api_share_out_of_time(&s->run->share, 1) ||
           (s->job->deadline > 0.0 && api_monotonic_s() > s->job->deadline);
}

static bool request_stops(void *lim) {
    return api_work_stop_requested(lim);
}

static sync_opt_problem problem(const front_job *job, size_t objective, api_opt_eval *e,
                                const sync_budget *b) {
    const api_opt_spec *s = job->spec;
    return (sync_opt_problem){.n = s->n,
                              .var = job->shape->var,
                              .n_figures = SYNC_FIGURE_COUNT,
                              .objective = objective,
                              .m = s->m,
                              .con = job->shape->con,
                              .eval = job->shape->eval,
                              .ctx = e,
                              .method = s->method,
                              .budget = b};
}

/* The better of two runs for one objective: feasible first, then the least objective, else the
 * least violation; NULL a run not made or without figures. */
static bool better(const sync_opt_run *r, const sync_opt_run *b, size_t obj) {
    if (r == NULL || !r->found) {
        return false;
    }
    return b == NULL || !b->found || (r->feasible && !b->feasible) ||
           (r->feasible && b->feasible && r->figures[obj] < b->figures[obj]) ||
           (!r->feasible && !b->feasible && r->violation < b->violation);
}

/* The best end run of objective o (0, 1) in combination combo (SIZE_MAX: any); false if none. */
static bool best_end(const api_opt_front_result *res, size_t o, size_t combo, size_t *best) {
    size_t per = res->combos * res->starts, obj = o == 0 ? res->first : res->second;
    bool any = false;
    for (size_t k = o * per; k < (o + 1) * per; k++) {
        size_t c = (k - o * per) / res->starts;
        if ((combo == SIZE_MAX || c == combo) && res->end_done[k] &&
            better(&res->ends[k], any ? &res->ends[*best] : NULL, obj)) {
            *best = k;
            any = true;
        }
    }
    return any;
}

static void front_item(api_study *run, api_study_worker *w, size_t k, bool out_of_time) {
    front_job *job = run->job;
    api_opt_front_result *res = job->res;
    if (out_of_time) {
        return;
    }
    front_stop fs = {.run = run, .job = job};
    sync_budget b = {.stop = front_stops, .ctx = &fs};
    api_opt_eval e = {.run = run, .w = w, .spec = job->spec, .budget = &b};
    sync_status st;
    if (!job->chains) { /* an end: objective k / per, combination, start */
        size_t per = res->combos * res->starts, o = k / per, in = k % per;
        sync_opt_problem p = problem(job, o == 0 ? res->first : res->second, &e, &b);
        double x0[SYNC_OPT_MAX_VARIABLES];
        sync_opt_start(&p, job->shape->nominal, job->spec->seed, res->starts, in / res->starts,
                       in % res->starts, x0);
        st = sync_opt_local(&p, x0, &res->ends[k]);
        res->end_done[k] = st == SYNC_OK || st == SYNC_ERR_STOPPED;
    } else { /* combination k's chain, from its best end of the first objective */
        sync_opt_problem p = problem(job, res->first, &e, &b);
        double x0[SYNC_OPT_MAX_VARIABLES];
        size_t best = 0;
        size_t per = res->combos * res->starts;
        if (res->end[0] % per / res->starts == k) { /* the polished end's own combination */
            memcpy(x0, res->end_point[0].x, sizeof x0);
        } else if (best_end(res, 0, k, &best)) {
            memcpy(x0, res->ends[best].x, sizeof x0);
        } else {
            sync_opt_start(&p, job->shape->nominal, job->spec->seed, res->starts, k, 0, x0);
        }
        st = sync_opt_front_chain(&p, res->second, res->levels, res->points, x0,
                                  &res->chain[k * res->points], &res->chain_made[k]);
    }
    if (st == SYNC_ERR_NO_MEMORY) {
        w->c->arena.failed = true;
    }
}

/*
 * Each end as the other objective's least at this one's optimum (a lexicographic optimum: the
 * least force alone leaves the cone's width free, and a wide cone is no point of the front),
 * from the end itself on worker 0; the end as found when that run finds nothing feasible.
 */
static void polish_ends(api_study *run, front_job *job) {
    api_opt_front_result *res = job->res;
    front_stop fs = {.run = run, .job = job};
    sync_budget b = {.stop = front_stops, .ctx = &fs};
    for (int o = 0; o < 2; o++) {
        const sync_opt_run *e = &res->ends[res->end[o]];
        size_t own = o == 0 ? res->first : res->second, other = o == 0 ? res->second : res->first;
        res->end_point[o] = *e;
        if (!e->feasible) {
            continue;
        }
        api_opt_eval ev = {.run = run, .w = &run->workers[0], .spec = job->spec, .budget = &b};
        sync_opt_problem p = problem(job, other, &ev, &b);
        double level = e->figures[own] + SYNC_OPT_FRONT_RTOL * fabs(e->figures[own]);
        sync_opt_run r;
        size_t made = 0;
        sync_status st = sync_opt_front_chain(&p, own, &level, 1, e->x, &r, &made);
        if (st == SYNC_ERR_NO_MEMORY) {
            run->c->arena.failed = true;
        }
        if (made == 1 && r.found && r.feasible && r.figures[other] <= e->figures[other]) {
            res->end_point[o] = r;
        }
        res->polish_evaluations += made == 1 ? r.evaluations : 0;
    }
}

/* Level k's point: the best over the combinations' chains; false when none has figures. */
static bool level_point(const api_opt_front_result *res, size_t k, size_t *which) {
    bool any = false;
    for (size_t c = 0; c < res->combos; c++) {
        const sync_opt_run *r = &res->chain[c * res->points + k];
        if (k < res->chain_made[c] && better(r, any ? &res->chain[*which] : NULL, res->first)) {
            *which = c * res->points + k;
            any = true;
        }
    }
    return any;
}

/* The front from the candidates: the first end, a point per level, the second end (each end
 * at the level it meets: the first's and the last); the infeasible left out when any is
 * feasible, then the dominated and repeated ones (the earlier of a repeat kept). */
static void assemble(api_opt_front_result *res) {
    enum { MAX = API_MAX_OPTIMIZE_FRONT_POINTS + 2 };
    const double *figs[MAX];
    const sync_opt_run *cand[MAX];
    double level[MAX];
    bool keep[MAX];
    size_t n = 0;
    cand[n] = &res->end_point[0];
    level[n++] = res->levels[0];
    for (size_t k = 0; k < res->points; k++) {
        size_t which = 0;
        if (!level_point(res, k, &which)) {
            res->not_solved++;
            continue;
        }
        cand[n] = &res->chain[which];
        level[n++] = res->levels[k];
    }
    cand[n] = &res->end_point[1];
    level[n++] = res->levels[res->points - 1];
    bool any_feasible = false;
    for (size_t k = 0; k < n; k++) {
        figs[k] = cand[k]->figures;
        any_feasible |= cand[k]->feasible;
    }
    for (size_t k = 0; k < n; k++) {
        keep[k] = !any_feasible || cand[k]->feasible;
        res->infeasible += !keep[k];
    }
    res->dominated = sync_opt_front_filter(figs, n, res->first, res->second, keep);
    for (size_t k = 0; k < n; k++) {
        if (keep[k]) {
            res->front[res->n_front] = cand[k];
            res->front_level[res->n_front++] = level[k];
        }
    }
    res->feasible = any_feasible;
}

int api_opt_front(api_request_ctx *c, api_request *req, const cJSON *root, const api_opt_spec *spec,
                  const api_opt_shape *shape, api_format fmt, api_buf *out) {
    const api_limits *lim = c->lim;
    size_t combos = shape->combos, ends = 2 * combos * spec->starts;
    if (combos == 0 || ends + combos * spec->points > API_MAX_OPTIMIZE_RUNS) {
        api_problem_add(&c->probs, "/optimize/objective/points",
                        "and 2 x starts, each times the integer variables' combinations, must "
                        "make at most " SYNC_LIMIT_TEXT(API_MAX_OPTIMIZE_RUNS) " local runs");
        return api_ctx_refuse(c, out);
    }
    if (spec->m >= SYNC_OPT_MAX_CONSTRAINTS) {
        api_problem_add(&c->probs, "/optimize/constraints",
                        "with the request's limits must be under " SYNC_LIMIT_TEXT(
                            SYNC_OPT_MAX_CONSTRAINTS) " for a front: its level takes a slot");
        return api_ctx_refuse(c, out);
    }
    api_opt_front_result res = {.first = (size_t)spec->objective,
                                .second = (size_t)spec->second,
                                .combos = combos,
                                .starts = spec->starts,
                                .points = spec->points};
    res.ends = api_arena_alloc(&c->arena, ends * sizeof *res.ends);
    res.end_done = api_arena_alloc(&c->arena, ends * sizeof *res.end_done);
    res.chain = api_arena_alloc(&c->arena, combos * spec->points * sizeof *res.chain);
    res.chain_made = api_arena_alloc(&c->arena, combos * sizeof *res.chain_made);
    front_job job = {.spec = spec, .shape = shape, .res = &res};
    api_study run = {.c = c, .req = req, .root = root, .n = ends, .job = &job, .item = front_item};
    if (res.ends == NULL || res.end_done == NULL || res.chain == NULL || res.chain_made == NULL ||
        !api_study_begin(&run, 1) || !api_opt_shift_slots(&run)) { /* a shift's memory */
        api_study_end(&run);
        api_ctx_free(c);
        return 503;
    }
    memset(res.end_done, 0, ends * sizeof *res.end_done);
    memset(res.chain_made, 0, combos * sizeof *res.chain_made);
    /* the request's own design first, on worker 0 */
    sync_budget whole = {.stop = request_stops, .ctx = (void *)lim};
    api_opt_eval e0 = {.run = &run, .w = &run.workers[0], .spec = spec, .budget = &whole};
    res.has_before = shape->eval(&e0, shape->nominal, res.before) == SYNC_OK;
    api_study_run(&run, 1);
    job.deadline = run.share.deadline;
    for (size_t o = 0; o < 2; o++) { /* each objective's first run makes progress, as every run */
        size_t k = o * combos * spec->starts;
        if (!res.end_done[k]) {
            front_item(&run, &run.workers[0], k, false);
        }
    }
    bool ok = best_end(&res, 0, SIZE_MAX, &res.end[0]) && best_end(&res, 1, SIZE_MAX, &res.end[1]);
    for (size_t k = 0; k < ends; k++) {
        res.runs_made += res.end_done[k];
    }
    if (ok) { /* the ends polished, the levels of the second objective between them, the chains */
        polish_ends(&run, &job);
        sync_opt_front_levels(res.end_point[0].figures[res.second],
                              res.end_point[1].figures[res.second], res.points, res.levels);
        job.chains = true;
        run.n = combos;
        api_study_run(&run, 1);
        for (size_t k = 0; k < combos; k++) {
            res.runs_made += res.chain_made[k];
        }
        assemble(&res);
    }
    res.runs = ends + combos * spec->points;
    int status;
    if (c->arena.failed) {
        status = 503;
    } else if (!ok && res.runs_made == ends) {
        api_study_end(&run);
        api_problem_add(&c->probs, "/optimize/variables",
                        "no design within the bounds could be solved: every point of every "
                        "start was refused by the model (widen or move the bounds)");
        return api_ctx_refuse(c, out);
    } else if (!ok) {
        api_problem_deadline(out, lim, "optimising, before the front's two ends were found");
        status = 422;
    } else {
        status = api_opt_front_answer(out, fmt, lim, spec, &res, root, &c->arena);
    }
    api_study_end(&run);
    if (c->arena.failed && status == 200) {
        status = 503;
    }
    api_ctx_free(c);
    return status;
}
