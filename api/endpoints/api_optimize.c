/* api_optimize.c - POST /v1/optimize: multi-start NLopt runs over a request's design, shared out.
 */
#include "api_optimize.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

sync_status api_opt_figures(api_request *req, const api_opt_spec *s, const sync_budget *budget,
                            sync_figures *out) {
    const sync_friction *fr = &req->cp.friction;
    double temperature = req->cp.has_thermal ? req->cp.thermal.initial_temperature : 20.0;
    double mu_static = sync_friction_static(fr, temperature, 0.0);
    sync_design d;
    if (req->cp.coupled) {
        sync_coupled m = api_coupled_model(req);
        sync_coupled_options o = {
            .horizon = req->opt.horizon, .repeat = req->cp.repeat, .interval = req->cp.interval};
        sync_coupled_plan p;
        sync_status st = sync_coupled_solve(&m, &o, &p, NULL);
        if (st != SYNC_OK) {
            return st;
        }
        if (sync_coupled_design(&m, &p, &d) != SYNC_OK) {
            return SYNC_ERR_RANGE;
        }
        sync_figures_of_design(p.t_s, &d, &req->act.a, mu_static, out);
        out->has[SYNC_FIGURE_SURFACE_TEMPERATURE] = req->cp.has_thermal;
        out->value[SYNC_FIGURE_SURFACE_TEMPERATURE] =
            req->cp.has_thermal ? p.surface_peak_all : (double)NAN;
        return SYNC_OK;
    }
    double scale = 1.0;
    if (s->has_target) { /* the least control scale for the target, the pressure a constraint */
        sync_inverse inv;
        sync_status st = sync_inverse_solve_budget(&req->sys, s->target, req->opt.horizon, false,
                                                   0.0, budget, &inv);
        if (st != SYNC_OK) {
            return st;
        }
        api_scale_control(req, inv.scale);
        scale = inv.scale;
        for (size_t j = 0; j < req->sys.control.count; j++) {
            sync_term_prepare((sync_term *)&req->sys.control.terms[j]);
        }
    }
    sync_plan plan;
    double mean;
    sync_status st = sync_plan_solve(&req->sys, &req->opt, &plan, &mean);
    if (st != SYNC_OK) {
        return st;
    }
    if (sync_design_solve(&plan, &req->act.a, &d) != SYNC_OK) {
        return SYNC_ERR_RANGE;
    }
    if (d.warnings & SYNC_DESIGN_FORCE_NEGATIVE) {
        return SYNC_ERR_INVALID; /* the cone cannot pull */
    }
    sync_figures_of_design(plan.t_s, &d, &req->act.a, mu_static, out);
    out->value[SYNC_FIGURE_FORCE_SCALE] = scale;
    return SYNC_OK;
}

/* ---- The evaluator of the core's optimiser: a worker's own request ------------------------- */

typedef api_opt_eval opt_eval;

static sync_status evaluate(void *ctx, const double *x, double *fig) {
    opt_eval *e = ctx;
    api_study_worker *w = e->w;
    for (size_t j = 0; j < e->spec->n; j++) {
        *w->c->dec.watch[j].slot = x[j];
    }
    bool valid = api_study_revalidate(e->run, w);
    api_study_item_done(w);
    if (!valid) {
        return SYNC_ERR_INVALID;
    }
    sync_figures f;
    const sync_budget *b = e->calls++ == 0 ? NULL : e->budget;
    sync_status st = w->req->shift != NULL ? api_opt_shift_figures(w->req, w->data, &f)
                                           : api_opt_figures(w->req, e->spec, b, &f);
    if (st == SYNC_ERR_NO_MEMORY) {
        w->c->arena.failed = true;
    }
    for (int k = 0; st == SYNC_OK && k < SYNC_FIGURE_COUNT; k++) {
        fig[k] = f.has[k] ? f.value[k] : (double)NAN;
    }
    return st;
}

static bool share_stops(void *share) {
    return api_share_out_of_time(share, 1);
}

static bool request_stops(void *lim) {
    return api_work_stop_requested(lim);
}

typedef struct {
    const api_opt_spec *spec;
    sync_opt_variable var[SYNC_OPT_MAX_VARIABLES];
    sync_opt_constraint con[SYNC_OPT_MAX_CONSTRAINTS];
    double nominal[SYNC_OPT_MAX_VARIABLES];
    sync_opt_run *runs; /* one a run */
    bool *done;         /* the run was made (not skipped for time) */
    size_t starts;
} opt_job;

sync_opt_problem api_opt_problem(const api_opt_spec *s, const sync_opt_variable *var,
                                 const sync_opt_constraint *con, sync_opt_eval_fn eval, void *ctx,
                                 const sync_budget *b) {
    return (sync_opt_problem){.n = s->n,
                              .var = var,
                              .n_figures = SYNC_FIGURE_COUNT,
                              .objective = (size_t)s->objective,
                              .m = s->m,
                              .con = con,
                              .eval = eval,
                              .ctx = ctx,
                              .method = s->method,
                              .budget = b};
}

static sync_opt_problem problem_of(const opt_job *job, opt_eval *e, const sync_budget *b) {
    return api_opt_problem(job->spec, job->var, job->con, evaluate, e, b);
}

static void opt_item(api_study *run, api_study_worker *w, size_t k, bool out_of_time) {
    opt_job *job = run->job;
    if (out_of_time) {
        return;
    }
    sync_budget b = {.stop = share_stops, .ctx = &run->share};
    opt_eval e = {.run = run, .w = w, .spec = job->spec, .budget = &b};
    sync_opt_problem p = problem_of(job, &e, &b);
    double x0[SYNC_OPT_MAX_VARIABLES];
    sync_opt_start(&p, job->nominal, job->spec->seed, job->starts, k / job->starts, k % job->starts,
                   x0);
    sync_status st = sync_opt_local(&p, x0, &job->runs[k]);
    if (st == SYNC_ERR_NO_MEMORY) {
        w->c->arena.failed = true;
    }
    job->done[k] = st == SYNC_OK || st == SYNC_ERR_STOPPED;
}

size_t api_opt_runs(api_request_ctx *c, api_opt_spec *spec, const double *nominal,
                    sync_opt_variable *var, sync_opt_constraint *con, size_t *combos) {
    for (size_t j = 0; j < spec->n; j++) {
        spec->var[j].nominal = nominal[j];
        var[j] = (sync_opt_variable){spec->var[j].lower, spec->var[j].upper, spec->var[j].integer};
    }
    for (size_t i = 0; i < spec->m; i++) {
        con[i] = (sync_opt_constraint){(size_t)spec->con[i].figure, spec->con[i].sense,
                                       spec->con[i].bound};
    }
    sync_opt_problem shape = api_opt_problem(spec, var, con, NULL, NULL, NULL);
    *combos = sync_opt_combinations(&shape, API_MAX_OPTIMIZE_RUNS);
    size_t n_runs = *combos * spec->starts;
    if (*combos == 0 || n_runs > API_MAX_OPTIMIZE_RUNS) {
        api_problem_add(
            &c->probs, "/optimize/starts",
            "times the integer variables' combinations must be at most " SYNC_LIMIT_TEXT(
                API_MAX_OPTIMIZE_RUNS) " local runs");
        return 0;
    }
    return n_runs;
}

bool api_opt_best_run(const api_opt_spec *s, const sync_opt_run *runs, const bool *done, size_t n,
                      size_t *best) {
    bool any = false;
    size_t objective = (size_t)s->objective;
    for (size_t k = 0; k < n; k++) {
        const sync_opt_run *r = &runs[k];
        if (!done[k] || !r->found) {
            continue;
        }
        const sync_opt_run *b = any ? &runs[*best] : NULL;
        bool better =
            b == NULL || (r->feasible && !b->feasible) ||
            (r->feasible && b->feasible && r->figures[objective] < b->figures[objective]) ||
            (!r->feasible && !b->feasible && r->violation < b->violation);
        if (better) {
            *best = k;
            any = true;
        }
    }
    return any;
}

int api_optimize_request(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    api_watch watch[SYNC_OPT_MAX_VARIABLES];
    memset(watch, 0, sizeof watch);
    c.dec.watch = watch;
    static const char *const extra[] = {"optimize", "shift"};
    c.dec.extra = extra;
    c.dec.n_extra = 2;
    api_opt_spec spec;
    bool ok = api_opt_decode(&c, root, &spec);
    api_request req;
    bool decoded = api_decode_request(&c.dec, root, API_KIND_PLAN, &req);
    char where[SYNC_OPT_MAX_VARIABLES][24];
    for (size_t j = 0; j < SYNC_OPT_MAX_VARIABLES; j++) {
        snprintf(where[j], sizeof where[j], "/optimize/variables/%u", (unsigned)j);
    }
    ok = ok && api_study_bound(&c, where, "not a design variable");
    if (!ok || !decoded || c.probs.count > 0 || !api_opt_check(&c, &req, &spec)) {
        return api_ctx_refuse(&c, out);
    }
    opt_job job = {.spec = &spec, .starts = spec.starts};
    for (size_t j = 0; j < spec.n; j++) {
        job.nominal[j] = *watch[j].slot;
    }
    size_t combos, n_runs = api_opt_runs(&c, &spec, job.nominal, job.var, job.con, &combos);
    if (n_runs > 0 && spec.has_second) { /* two objectives: the Pareto front */
        api_opt_shape front = {.combos = combos, .eval = evaluate};
        memcpy(front.var, job.var, sizeof front.var);
        memcpy(front.con, job.con, sizeof front.con);
        memcpy(front.nominal, job.nominal, sizeof front.nominal);
        return api_opt_front(&c, &req, root, &spec, &front, fmt, out);
    }
    if (n_runs == 0) {
        return api_ctx_refuse(&c, out);
    }
    job.runs = api_arena_alloc(&c.arena, n_runs * sizeof *job.runs);
    job.done = api_arena_alloc(&c.arena, n_runs * sizeof *job.done);
    api_study run = {
        .c = &c, .req = &req, .root = root, .n = n_runs, .job = &job, .item = opt_item};
    if (job.runs == NULL || job.done == NULL || !api_study_begin(&run, 1) ||
        !api_opt_shift_slots(&run)) {
        api_study_end(&run);
        api_ctx_free(&c);
        return 503;
    }
    memset(job.done, 0, n_runs * sizeof *job.done);
    /* the request's own design first, on worker 0: the figures before */
    sync_budget whole = {.stop = request_stops, .ctx = (void *)lim};
    opt_eval e0 = {.run = &run, .w = &run.workers[0], .spec = &spec, .budget = &whole};
    double before[SYNC_OPT_MAX_FIGURES];
    bool has_before = evaluate(&e0, job.nominal, before) == SYNC_OK;
    api_study_run(&run, 1);
    size_t best = 0;
    bool found = api_opt_best_run(&spec, job.runs, job.done, n_runs, &best);
    api_opt_answer ans = {.spec = &spec,
                          .job_runs = job.runs,
                          .job_done = job.done,
                          .n_runs = n_runs,
                          .combos = combos,
                          .before = has_before ? before : NULL};
    int status;
    size_t made = 0;
    for (size_t k = 0; k < n_runs; k++) {
        made += job.done[k];
    }
    if (c.arena.failed) {
        status = 503;
    } else if (!found && made == n_runs) { /* every run made: no design of the box solves */
        api_study_end(&run);
        api_problem_add(&c.probs, "/optimize/variables",
                        "no design within the bounds could be solved: every point of every "
                        "start was refused by the model (widen or move the bounds)");
        return api_ctx_refuse(&c, out);
    } else if (!found) {
        api_problem_deadline(out, lim, "optimising, before any run found a design");
        status = 422;
    } else {
        /* the optimum on worker 0: its figures again, the first-order conditions there */
        const sync_opt_run *r = &job.runs[best];
        opt_eval eb = {.run = &run, .w = &run.workers[0], .spec = &spec, .budget = NULL};
        sync_opt_problem p = problem_of(&job, &eb, NULL);
        double fx[SYNC_OPT_MAX_FIGURES];
        ans.best = best;
        ans.x = r->x;
        ans.figures = r->figures;
        ans.has_kkt = evaluate(&eb, r->x, fx) == SYNC_OK &&
                      sync_opt_kkt_at(&p, r->x, r->figures, &ans.kkt) == SYNC_OK;
        ans.root = root;
        status = api_opt_answer_write(out, fmt, lim, &ans, &c.arena);
    }
    api_study_end(&run);
    if (c.arena.failed && status == 200) {
        status = 503;
    }
    api_ctx_free(&c);
    return status;
}
