/* api_optimize_gearbox.c - /v1/optimize over a gearbox: every shift's figures, the worst binds. */
#include "api_optimize.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/*
 * Each evaluation is /v1/gearbox's own answer to the request with the variables written in (the
 * same code, on the worker's thread alone): a design's figures are the matrix's worst rows
 * (`worst.overall`), so a constraint holds over every row and the objective is the worst row's.
 */

/* The figures a gearbox has, each the worst of its rows: the matrix's name of it. */
static const struct {
    sync_figure figure;
    int gb; /* index into api_gb_figure_name */
} gb_figures[GB_FIGURES] = {
    {SYNC_FIGURE_T_S, GB_T_S},
    {SYNC_FIGURE_FRICTION_WORK, GB_WORK},
    {SYNC_FIGURE_ENERGY_PER_AREA, GB_ENERGY},
    {SYNC_FIGURE_POWER_PER_AREA, GB_POWER},
    {SYNC_FIGURE_PRESSURE, GB_PRESSURE},
    {SYNC_FIGURE_BLOCKING_SAFETY, GB_SAFETY},
};

#define GB_FIGURE_NAMES                                                                            \
    "t_s, friction_work, energy_per_area, power_per_area, pressure or blocking_safety (each the "  \
    "worst row's)"

/* One worker: its own copy of the gearbox request (without optimize) and its variables' nodes. */
typedef struct {
    cJSON *root;
    cJSON *node[SYNC_OPT_MAX_VARIABLES];
    api_buf answer;
    api_limits lim; /* the request's, its rows on this thread alone */
    api_executor alone;
    size_t calls;
} gb_worker;

typedef struct {
    const api_opt_spec *spec;
    sync_opt_variable var[SYNC_OPT_MAX_VARIABLES];
    sync_opt_constraint con[SYNC_OPT_MAX_CONSTRAINTS];
    double nominal[SYNC_OPT_MAX_VARIABLES];
    sync_opt_run *runs;
    bool *done;
    size_t starts, n_runs;
    gb_worker *workers;
    api_share share;
    _Atomic bool failed; /* a worker ran out of memory */
} gb_opt_job;

typedef struct {
    gb_opt_job *job;
    gb_worker *w;
    const sync_budget *budget;
} gb_eval;

static double number_at(const cJSON *root, const char *pointer) {
    const char *why;
    const cJSON *n = api_pointer_resolve(root, pointer, &why);
    return cJSON_IsNumber(n) ? n->valuedouble : (double)NAN;
}

/* The worst rows' figures of the gearbox answer `a` into fig (NaN where none); false when a row
 * has no plan (refused, or left by the time budget): the design has no figures. */
static bool read_worst(const cJSON *a, double *fig) {
    if (number_at(a, "/counts/ok") != number_at(a, "/counts/rows")) {
        return false;
    }
    for (int k = 0; k < SYNC_FIGURE_COUNT; k++) {
        fig[k] = (double)NAN;
    }
    char ptr[64];
    for (int f = 0; f < GB_FIGURES; f++) {
        snprintf(ptr, sizeof ptr, "/worst/overall/%s/value", api_gb_figure_name[gb_figures[f].gb]);
        fig[gb_figures[f].figure] = number_at(a, ptr);
    }
    fig[SYNC_FIGURE_FORCE_SCALE] = 1.0;
    return true;
}

static sync_status evaluate(void *ctx, const double *x, double *fig) {
    gb_eval *e = ctx;
    gb_worker *w = e->w;
    if (w->calls++ > 0 && e->budget != NULL && e->budget->stop(e->budget->ctx)) {
        return SYNC_ERR_STOPPED;
    }
    for (size_t j = 0; j < e->job->spec->n; j++) {
        w->node[j]->type = cJSON_Number; /* no literal's flags: the value is the variable's */
        cJSON_SetNumberValue(w->node[j], x[j]);
    }
    w->answer.len = 0;
    w->answer.nonfinite = 0;
    int status = api_gearbox_endpoint(w->root, &w->lim, API_FORMAT_JSON, &w->answer);
    if (status == 503 || w->answer.failed) {
        e->job->failed = true;
        return SYNC_ERR_NO_MEMORY;
    }
    if (status != 200) {
        return SYNC_ERR_INVALID; /* the design refused: an infeasible point */
    }
    cJSON *a = api_json_parse(w->answer.data, w->answer.len);
    if (a == NULL) {
        e->job->failed = true;
        return SYNC_ERR_NO_MEMORY;
    }
    bool ok = read_worst(a, fig);
    cJSON_Delete(a);
    return ok ? SYNC_OK : SYNC_ERR_INVALID;
}

static bool share_stops(void *share) {
    return api_share_out_of_time(share, 1);
}

static sync_opt_problem problem_of(gb_opt_job *job, gb_eval *e, const sync_budget *b) {
    return api_opt_problem(job->spec, job->var, job->con, evaluate, e, b);
}

static void work(void *ctx, size_t index) {
    gb_opt_job *job = ctx;
    gb_worker *w = &job->workers[index];
    sync_budget b = {.stop = share_stops, .ctx = &job->share};
    size_t begin, end;
    while (api_share_claim(&job->share, &begin, &end)) {
        for (size_t k = begin; k < end; k++) {
            if (api_share_out_of_time(&job->share, k)) {
                continue;
            }
            gb_eval e = {.job = job, .w = w, .budget = &b};
            w->calls = 0;
            sync_opt_problem p = problem_of(job, &e, &b);
            double x0[SYNC_OPT_MAX_VARIABLES];
            sync_opt_start(&p, job->nominal, job->spec->seed, job->starts, k / job->starts,
                           k % job->starts, x0);
            sync_status st = sync_opt_local(&p, x0, &job->runs[k]);
            job->done[k] = st == SYNC_OK || st == SYNC_ERR_STOPPED;
        }
    }
}

/* Worker w's copy of the request; false when memory ran out. */
static bool worker_init(gb_worker *w, const cJSON *root, const api_opt_spec *s,
                        const api_limits *lim) {
    memset(w, 0, sizeof *w);
    api_buf_init(&w->answer);
    w->lim = *lim;
    if (lim->executor != NULL) {
        w->alone = *lim->executor;
        w->alone.workers = 1;
        w->lim.executor = &w->alone;
    }
    w->root = cJSON_Duplicate(root, true);
    if (w->root == NULL) {
        return false;
    }
    cJSON_DeleteItemFromObjectCaseSensitive(w->root, "optimize");
    for (size_t j = 0; j < s->n; j++) {
        const char *why;
        w->node[j] = (cJSON *)api_pointer_resolve(w->root, s->var[j].parameter, &why);
        if (!cJSON_IsNumber(w->node[j])) {
            return false; /* cannot be: the pointer resolved to a number in root */
        }
    }
    return true;
}

static void worker_free(gb_worker *w) {
    cJSON_Delete(w->root);
    api_buf_free(&w->answer);
}

/* The objective and constraints against what a gearbox has; a problem at each pointer. */
static bool check_figures(api_request_ctx *c, const api_opt_spec *s, const double *before) {
    api_problems *p = c->dec.problems;
    size_t count = p->count;
    char ptr[64];
    for (size_t i = 0; i <= s->m; i++) { /* i == m: the objective */
        sync_figure f = i < s->m ? s->con[i].figure : s->objective;
        bool known = false;
        for (int g = 0; g < GB_FIGURES; g++) {
            known |= gb_figures[g].figure == f;
        }
        snprintf(ptr, sizeof ptr, "%s", i < s->m ? s->con[i].given_at : "/optimize/objective");
        strcat(ptr, i < s->m ? "/figure" : "/minimize");
        if (!known) {
            api_problem_add(p, ptr, "%s is not a figure of a gearbox: one of " GB_FIGURE_NAMES,
                            sync_figure_name(f));
        } else if (before != NULL && !isfinite(before[f])) {
            api_problem_add(p, ptr,
                            "%s: no row of this gearbox has it (per-area figures need every "
                            "design's cones.width, the safety a blocker)",
                            sync_figure_name(f));
        }
    }
    if (s->has_target) {
        api_problem_add(p, "/optimize/objective/target",
                        "is not available with a gearbox: each shift's force is its "
                        "synchronizer's own (leave the target out)");
    }
    return p->count == count;
}

/* The gearbox's limits.t_s as a constraint at its own pointer. */
static bool add_t_s_limit(api_request_ctx *c, const cJSON *root, api_opt_spec *s) {
    double limit = number_at(root, "/limits/t_s");
    if (!isfinite(limit)) {
        return true;
    }
    if (s->m == SYNC_OPT_MAX_CONSTRAINTS) {
        api_problem_add(c->dec.problems, "/optimize/constraints",
                        "with the gearbox's limits.t_s makes more than " SYNC_LIMIT_TEXT(
                            SYNC_OPT_MAX_CONSTRAINTS) " constraints");
        return false;
    }
    s->con[s->m++] = (api_opt_constraint){.figure = SYNC_FIGURE_T_S,
                                          .sense = SYNC_OPT_AT_MOST,
                                          .bound = limit,
                                          .given_at = "/limits/t_s"};
    return true;
}

/* The runs over the workers, then the answer; the job's workers initialized. */
static int optimise(api_request_ctx *c, gb_opt_job *job, const cJSON *root, const double *before,
                    size_t combos, api_format fmt, api_buf *out) {
    const api_limits *lim = c->lim;
    size_t workers = api_share_workers(lim, job->n_runs, 1);
    job->runs = api_arena_alloc(&c->arena, job->n_runs * sizeof *job->runs);
    job->done = api_arena_alloc(&c->arena, job->n_runs * sizeof *job->done);
    gb_worker *more = api_arena_alloc(&c->arena, workers * sizeof *more);
    if (job->runs == NULL || job->done == NULL || more == NULL) {
        return 503;
    }
    memset(job->done, 0, job->n_runs * sizeof *job->done);
    more[0] = job->workers[0];
    bool ok = true;
    size_t made = 1;
    for (; made < workers && ok; made++) {
        ok = worker_init(&more[made], root, job->spec, lim);
    }
    job->workers = more;
    int status = 503;
    if (ok) {
        api_share_init(&job->share, lim, job->n_runs, 1);
        api_share_run(lim, workers, work, job);
        size_t best = 0, runs_made = 0;
        for (size_t k = 0; k < job->n_runs; k++) {
            runs_made += job->done[k];
        }
        if (job->failed) {
            status = 503;
        } else if (!api_opt_best_run(job->spec, job->runs, job->done, job->n_runs, &best)) {
            if (runs_made == job->n_runs) {
                api_problem_add(&c->probs, "/optimize/variables",
                                "no design within the bounds could be solved: every point of "
                                "every start left a row of the gearbox without a plan (widen or "
                                "move the bounds)");
                api_problem_invalid(out, &c->probs);
                status = 422;
            } else {
                api_problem_deadline(out, lim, "optimising, before any run found a design");
                status = 422;
            }
        } else {
            const sync_opt_run *r = &job->runs[best];
            gb_eval e = {.job = job, .w = &job->workers[0]};
            sync_opt_problem p = problem_of(job, &e, NULL);
            double fx[SYNC_OPT_MAX_FIGURES];
            api_opt_answer ans = {.spec = job->spec,
                                  .root = root,
                                  .job_runs = job->runs,
                                  .job_done = job->done,
                                  .n_runs = job->n_runs,
                                  .combos = combos,
                                  .best = best,
                                  .x = r->x,
                                  .figures = r->figures,
                                  .before = before};
            ans.has_kkt = evaluate(&e, r->x, fx) == SYNC_OK &&
                          sync_opt_kkt_at(&p, r->x, r->figures, &ans.kkt) == SYNC_OK;
            status = job->failed ? 503 : api_opt_answer_write(out, fmt, lim, &ans, &c->arena);
        }
    }
    for (size_t w = 1; w < made; w++) {
        worker_free(&job->workers[w]);
    }
    return status;
}

int api_optimize_gearbox(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    api_watch watch[SYNC_OPT_MAX_VARIABLES];
    memset(watch, 0, sizeof watch);
    c.dec.watch = watch;
    api_opt_spec spec;
    if (!api_opt_decode(&c, root, &spec) || !check_figures(&c, &spec, NULL) ||
        !add_t_s_limit(&c, root, &spec)) {
        return api_ctx_refuse(&c, out);
    }
    if (spec.has_second) {
        api_problem_add(&c.probs, "/optimize/objective/minimize",
                        "must be one figure for a gearbox (its worst shift's): a Pareto front of "
                        "two objectives takes a plan or a shift request");
        return api_ctx_refuse(&c, out);
    }
    gb_opt_job job = {.spec = &spec, .starts = spec.starts};
    for (size_t j = 0; j < spec.n; j++) {
        job.nominal[j] = watch[j].node->valuedouble;
    }
    size_t combos;
    job.n_runs = api_opt_runs(&c, &spec, job.nominal, job.var, job.con, &combos);
    if (job.n_runs == 0) {
        return api_ctx_refuse(&c, out);
    }
    /* the request's own gearbox first: refused as /v1/gearbox refuses it, else the figures
     * before */
    gb_worker first;
    job.workers = &first;
    if (!worker_init(&first, root, &spec, lim)) {
        worker_free(&first);
        api_ctx_free(&c);
        return 503;
    }
    int status = api_gearbox_endpoint(first.root, lim, API_FORMAT_JSON, out);
    double before[SYNC_OPT_MAX_FIGURES];
    if (status == 200) {
        out->len = 0;
        out->nonfinite = 0;
        gb_eval e0 = {.job = &job, .w = &first};
        sync_status st = evaluate(&e0, job.nominal, before);
        status = st == SYNC_ERR_NO_MEMORY ? 503 : 0;
        bool has_before = st == SYNC_OK;
        if (status == 0 && !check_figures(&c, &spec, has_before ? before : NULL)) {
            status = api_ctx_refuse(&c, out);
            worker_free(&first);
            return status;
        }
        if (status == 0) {
            status = optimise(&c, &job, root, has_before ? before : NULL, combos, fmt, out);
        }
    }
    worker_free(&job.workers[0]);
    api_ctx_free(&c);
    return status;
}
