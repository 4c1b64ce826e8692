/* api_tolerance.c - POST /v1/tolerance: t_s and the design checks under parameter scatter. */
#include "api_tolerance.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Why a sample fails; t_s may still exist (a design check failed). */
enum {
    FAIL_NO_ROOT,
    FAIL_CONTROL_ABOVE_MAX,
    FAIL_WORK_LIMIT,
    FAIL_INVALID,
    FAIL_OUT_OF_RANGE,
    FAIL_BLOCKER,
    FAIL_ENERGY,
    FAIL_POWER,
    FAIL_PRESSURE,
    FAIL_TIME_BUDGET,
    FAIL_SURFACE, /* the coupled model's: over the surface temperature limit */
    FAIL_SLIPS,   /* the coupled model's: the cone cannot hold after t_s */
    FAIL_KINDS
};
static const char *const fail_names[FAIL_KINDS] = {
    "no_root",      "control_above_max",     "work_limit",          "invalid",
    "out_of_range", "blocker_indexes_early", "energy_per_area",     "power_per_area",
    "pressure",     "time_budget",           "surface_temperature", "cone_slips_after_sync"};

/* The nominal plan's gradient, as /v1/plan would key it, parsed for lookups. */
static cJSON *nominal_gradient(api_request *req, const sync_plan *plan,
                               const sync_coupled_plan *coupled) {
    api_buf b;
    api_buf_init(&b);
    bool was = req->gradient;
    req->gradient = true;
    size_t keep = req->samples;
    req->samples = 0;
    if (coupled != NULL) {
        api_encode_coupled(&b, req, coupled, NULL, NULL, NULL);
    } else {
        api_encode_plan(&b, req, plan, NULL);
    }
    req->gradient = was;
    req->samples = keep;
    cJSON *doc = b.failed ? NULL : cJSON_ParseWithLength(b.data, b.len);
    api_buf_free(&b);
    cJSON *g = doc ? cJSON_DetachItemFromObjectCaseSensitive(doc, "gradient") : NULL;
    cJSON_Delete(doc);
    return g;
}

/* A coupled sample: t_s, the design figures and the peak surface temperature. */
static sync_status coupled_sample(api_request *req, double *t_s, double *epa, double *safety,
                                  double *surface, bool fails[FAIL_KINDS]) {
    sync_coupled m = api_coupled_model(req);
    sync_coupled_options o = {
        .horizon = req->opt.horizon, .repeat = req->cp.repeat, .interval = req->cp.interval};
    sync_coupled_plan p;
    sync_status st = sync_coupled_solve(&m, &o, &p, NULL);
    sync_design d;
    if (st != SYNC_OK) {
        return st;
    }
    if (sync_coupled_design(&m, &p, &d) != SYNC_OK) {
        return SYNC_ERR_RANGE;
    }
    *t_s = p.t_s;
    *epa = d.has_area ? d.energy_per_area : (double)NAN;
    *safety = d.has_safety ? d.safety_min : (double)NAN;
    *surface = req->cp.has_thermal ? p.surface_peak_all : (double)NAN;
    fails[FAIL_BLOCKER] = d.has_blocker && !d.blocks;
    fails[FAIL_ENERGY] = !d.within_energy;
    fails[FAIL_POWER] = !d.within_power;
    fails[FAIL_PRESSURE] = !d.within_pressure;
    fails[FAIL_SURFACE] = !d.within_surface;
    fails[FAIL_SLIPS] = !p.holds_all;
    return SYNC_OK;
}

static void solve_sample(api_request_ctx *c, api_request *req, bool prepare, double *t_s,
                         double *epa, double *safety, double *surface, bool fails[FAIL_KINDS]) {
    *t_s = *epa = *safety = *surface = NAN;
    if (!api_revalidate(&c->dec, req, API_KIND_PLAN, prepare)) {
        c->probs.count = 0;
        fails[FAIL_INVALID] = true;
        return;
    }
    sync_status st;
    if (req->cp.coupled) {
        st = coupled_sample(req, t_s, epa, safety, surface, fails);
        if (st == SYNC_ERR_NO_MEMORY) {
            c->arena.failed = true;
        }
    } else if (req->act.present) {
        sync_plan plan;
        double mean;
        st = sync_plan_solve(&req->sys, &req->opt, &plan, &mean);
        if (st == SYNC_OK) {
            sync_design d;
            if (sync_design_solve(&plan, &req->act.a, &d) != SYNC_OK) {
                fails[FAIL_OUT_OF_RANGE] = true;
                return;
            }
            *t_s = plan.t_s;
            if (d.has_area) {
                *epa = d.energy_per_area;
            }
            if (d.has_safety) {
                *safety = d.safety_min;
            }
            fails[FAIL_BLOCKER] = d.has_blocker && !d.blocks;
            fails[FAIL_ENERGY] = !d.within_energy;
            fails[FAIL_POWER] = !d.within_power;
            fails[FAIL_PRESSURE] = !d.within_pressure;
            if (d.warnings & SYNC_DESIGN_FORCE_NEGATIVE) { /* the cone cannot pull */
                *t_s = *epa = *safety = NAN;
                fails[FAIL_INVALID] = true;
            }
        }
    } else {
        double t, mean;
        st = sync_solve_time(&req->sys, req->opt.horizon, false, &t, &mean);
        if (st == SYNC_OK && req->opt.has_control_max) {
            double peak, at;
            bool approx = false;
            sync_control_peak(&req->sys, t, &peak, &at, &approx);
            st = peak > req->opt.control_max ? SYNC_ERR_CONTROL_ABOVE_MAX : SYNC_OK;
        }
        if (st == SYNC_OK) {
            *t_s = t;
        }
    }
    fails[FAIL_NO_ROOT] = st == SYNC_ERR_NO_ROOT;
    fails[FAIL_CONTROL_ABOVE_MAX] = st == SYNC_ERR_CONTROL_ABOVE_MAX;
    fails[FAIL_WORK_LIMIT] = st == SYNC_ERR_WORK_LIMIT;
    fails[FAIL_OUT_OF_RANGE] |= st == SYNC_ERR_RANGE;
    fails[FAIL_INVALID] |= st == SYNC_ERR_INVALID;
}

/* One worker's own decoded copy of the request (worker 0 uses the endpoint's). */
typedef struct {
    api_request_ctx own;
    api_watch own_watch[TOL_MAX_PARAMETERS];
    api_request own_req;
    api_request_ctx *c;
    api_request *req;
    bool decoded;
} tol_worker;

typedef struct {
    const study *s;
    const double *u; /* the hypercube's unit coordinates, m per sample */
    bool prepare;
    double *ts, *epa, *safety, *surface;
    bool (*fails)[FAIL_KINDS]; /* per sample */
    tol_worker *workers;
    api_share share;
} tol_job;

static bool tol_worker_decode(const cJSON *root, tol_worker *wk, const api_request_ctx *main) {
    wk->c = &wk->own;
    wk->req = &wk->own_req;
    return api_share_decode(main, root, &wk->own, wk->own_watch, &wk->own_req);
}

static void tol_work(void *ctx, size_t w) {
    tol_job *job = ctx;
    tol_worker *wk = &job->workers[w];
    if (!wk->decoded) { /* out of memory: the other workers take its samples */
        return;
    }
    size_t begin, end;
    while (api_share_claim(&job->share, &begin, &end)) {
        for (size_t i = begin; i < end; i++) {
            for (size_t j = 0; j < job->s->m; j++) {
                *wk->c->dec.watch[j].slot = api_tol_sample_value(job->s, job->u, i, j);
            }
            if (api_share_out_of_time(&job->share, i)) {
                job->ts[i] = job->epa[i] = job->safety[i] = job->surface[i] = NAN;
                job->fails[i][FAIL_TIME_BUDGET] = true;
            } else {
                solve_sample(wk->c, wk->req, job->prepare, &job->ts[i], &job->epa[i],
                             &job->safety[i], &job->surface[i], job->fails[i]);
            }
        }
    }
}

int api_tolerance_endpoint(const cJSON *root, const api_limits *lim, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    api_watch watch[TOL_MAX_PARAMETERS];
    memset(watch, 0, sizeof watch);
    c.dec.watch = watch;
    static const char *const extra[] = {"tolerances", "method", "count", "seed"};
    c.dec.extra = extra;
    c.dec.n_extra = 4;
    study s;
    bool ok = api_tol_decode_study(&c, root, &s);
    api_request req;
    bool decoded = api_decode_request(&c.dec, root, API_KIND_PLAN, &req);
    for (size_t j = 0; ok && j < s.m; j++) {
        if (watch[j].slot == NULL) {
            char p[48];
            snprintf(p, sizeof p, "/tolerances/%zu/parameter", j);
            api_problem_add(&c.probs, p, "must point to a number t_s depends on (not samples)");
            ok = false;
        }
    }
    if (!ok || !decoded || c.probs.count > 0) {
        int status = c.arena.failed ? 503 : 422;
        if (status == 422) {
            api_problem_invalid(out, &c.probs);
        }
        api_ctx_free(&c);
        return status;
    }
    /* the nominal plan: its t_s and the gradient of the linear estimate */
    sync_plan nominal;
    sync_coupled_plan cnominal;
    double mean_net = 0.0, t_nominal = 0.0;
    sync_status st;
    if (req.cp.coupled) {
        sync_coupled m = api_coupled_model(&req);
        sync_coupled_options o = {.horizon = req.opt.horizon};
        st = sync_coupled_solve(&m, &o, &cnominal, NULL);
        t_nominal = cnominal.t_s;
        if (st == SYNC_ERR_NO_ROOT) {
            api_problem_no_lock(out, req.opt.horizon, (req.sys.gear_step - 1.0) * req.sys.omega,
                                cnominal.slip_end);
            api_ctx_free(&c);
            return 422;
        }
        if (st == SYNC_ERR_WORK_LIMIT) {
            api_problem_coupled_work_limit(out);
            api_ctx_free(&c);
            return 422;
        }
        if (st == SYNC_ERR_NO_MEMORY) {
            api_ctx_free(&c);
            return 503;
        }
    } else {
        st = sync_plan_solve(&req.sys, &req.opt, &nominal, &mean_net);
        t_nominal = nominal.t_s;
    }
    if (st != SYNC_OK) {
        if (st == SYNC_ERR_NO_ROOT) {
            api_problem_no_root(out, req.opt.horizon, mean_net);
        } else if (st == SYNC_ERR_WORK_LIMIT) {
            api_problem_work_limit(out);
        } else if (st == SYNC_ERR_CONTROL_ABOVE_MAX) {
            api_problem_control_above(out, &c.arena, "", nominal.control_peak,
                                      nominal.control_peak_time, req.opt.control_max);
        } else {
            api_problem_range(out, &c.arena, "", "the nominal plan");
        }
        api_ctx_free(&c);
        return 422;
    }
    cJSON *grad = nominal_gradient(&req, &nominal, req.cp.coupled ? &cnominal : NULL);
    bool prepare = false;
    for (size_t j = 0; j < s.m; j++) {
        s.tol[j].nominal = *watch[j].slot;
        prepare |= api_slot_in_table(&req, watch[j].slot);
    }
    size_t n = s.count;
    double *u = api_arena_alloc(&c.arena, n * s.m * sizeof *u);
    size_t *perm = api_arena_alloc(&c.arena, n * sizeof *perm);
    double *ts = api_arena_alloc(&c.arena, 4 * n * sizeof *ts);
    double *sorted = api_arena_alloc(&c.arena, n * sizeof *sorted);
    if (u == NULL || perm == NULL || ts == NULL || sorted == NULL) {
        cJSON_Delete(grad);
        api_ctx_free(&c);
        return 503;
    }
    double *epa = ts + n, *safety = ts + 2 * n, *surface = ts + 3 * n;
    sync_rng rng;
    sync_rng_seed(&rng, s.seed);
    if (!s.corners) {
        sync_latin_hypercube(&rng, n, s.m, u, perm);
    }
    bool(*sample_fails)[FAIL_KINDS] = api_arena_alloc(&c.arena, n * sizeof *sample_fails);
    size_t workers = api_share_workers(lim, n, 16);
    tol_worker *wks = api_arena_alloc(&c.arena, workers * sizeof *wks);
    if (sample_fails == NULL || wks == NULL) {
        cJSON_Delete(grad);
        api_ctx_free(&c);
        return 503;
    }
    wks[0] = (tol_worker){.c = &c, .req = &req, .decoded = true};
    for (size_t w = 1; w < workers; w++) {
        wks[w].decoded = tol_worker_decode(root, &wks[w], &c);
    }
    tol_job job = {.s = &s,
                   .u = u,
                   .prepare = prepare,
                   .ts = ts,
                   .epa = epa,
                   .safety = safety,
                   .surface = surface,
                   .fails = sample_fails,
                   .workers = wks};
    api_share_init(&job.share, lim, n, 4);
    api_share_run(lim, workers, tol_work, &job);
    for (size_t w = 1; w < workers; w++) {
        c.arena.failed |= wks[w].own.arena.failed;
        api_ctx_free(&wks[w].own);
    }
    size_t fails[FAIL_KINDS] = {0}, failed = 0;
    for (size_t i = 0; i < n; i++) {
        bool any = false;
        for (int k = 0; k < FAIL_KINDS; k++) {
            fails[k] += sample_fails[i][k];
            any |= sample_fails[i][k];
        }
        failed += any;
    }
    size_t start = out->len;
    api_buf_puts(out, "{\"nominal\":{");
    api_buf_member_number(out, "t_s", t_nominal, false);
    api_buf_printf(out, "},\"method\":\"%s\",\"count\":%zu",
                   s.corners ? "corners" : "latin_hypercube", n);
    api_buf_printf(out, ",\"seed\":%llu", (unsigned long long)s.seed);
    const struct {
        const char *name;
        const double *x;
        bool shown;
    } figs[4] = {{"t_s", ts, true},
                 {"energy_per_area", epa, req.act.present && req.act.a.has_width},
                 {"safety_min", safety, req.act.present && req.act.a.has_blocker},
                 {"surface_temperature_peak", surface, req.cp.coupled && req.cp.has_thermal}};
    for (int k = 0; k < 4; k++) {
        if (!figs[k].shown) {
            continue;
        }
        size_t m = 0;
        for (size_t i = 0; i < n; i++) {
            if (!isnan(figs[k].x[i])) {
                sorted[m++] = figs[k].x[i];
            }
        }
        api_tol_summary(out, figs[k].name, sorted, m, &c.arena);
    }
    api_tol_linear_estimate(out, &s, grad, t_nominal, req.cp.coupled);
    api_buf_printf(out, ",\"failures\":{\"samples\":%zu", failed);
    for (int k = 0; k < FAIL_KINDS; k++) {
        if (k < FAIL_SURFACE || req.cp.coupled) { /* the coupled model's own failures */
            api_buf_printf(out, ",\"%s\":%zu", fail_names[k], fails[k]);
        }
    }
    api_buf_puts(out, "},\"samples\":{\"t_s\":[");
    for (size_t i = 0; i < n; i++) {
        if (i) {
            api_buf_putc(out, ',');
        }
        if (isnan(ts[i])) {
            api_buf_puts(out, "null");
        } else {
            api_buf_number(out, ts[i]);
        }
    }
    api_buf_puts(out, "]}}");
    cJSON_Delete(grad);
    int status = c.arena.failed ? 503 : 200;
    (void)start;
    api_ctx_free(&c);
    return status;
}
