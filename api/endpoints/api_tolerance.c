/* api_tolerance.c - POST /v1/tolerance: t_s and the design checks under parameter scatter. */
#include "api_tolerance.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A coupled sample: t_s, the design figures and the peak surface temperature. */
static sync_status coupled_sample(api_request *req, double *t_s, double *epa, double *safety,
                                  double *surface, bool fails[API_TOL_FAIL_KINDS]) {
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
    fails[API_TOL_FAIL_BLOCKER] = d.has_blocker && !d.blocks;
    fails[API_TOL_FAIL_ENERGY] = !d.within_energy;
    fails[API_TOL_FAIL_POWER] = !d.within_power;
    fails[API_TOL_FAIL_PRESSURE] = !d.within_pressure;
    fails[API_TOL_FAIL_SURFACE] = !d.within_surface;
    fails[API_TOL_FAIL_SLIPS] = !p.holds_all;
    return SYNC_OK;
}

/* Solves one sample as it stands on worker w; fills t_s (or NAN), the design figures and the
 * coupled model's peak surface temperature (a shift: its own figures into *pt, at `position`
 * (rad) when that is finite, with slot). */
static void solve_sample(api_study *run, api_study_worker *w, double *t_s, double *epa,
                         double *safety, double *surface, bool fails[API_TOL_FAIL_KINDS],
                         api_shift_slot *slot, api_shift_point *pt, double position) {
    api_request *req = w->req;
    *t_s = *epa = *safety = *surface = NAN;
    bool valid = api_study_revalidate(run, w);
    api_study_item_done(w);
    if (!valid) {
        fails[API_TOL_FAIL_INVALID] = true;
        return;
    }
    sync_status st;
    if (req->shift != NULL) {
        api_shift_point_solve(req, slot, position, pt);
        st = pt->status;
        *t_s = pt->status == SYNC_OK && pt->has_sync ? pt->t_s : (double)NAN;
        fails[API_TOL_FAIL_CLASH] = st == SYNC_OK && pt->outcome == SYNC_SHIFT_CLASH;
        fails[API_TOL_FAIL_NOT_ENGAGED] = st == SYNC_OK && pt->outcome != SYNC_SHIFT_ENGAGED;
        fails[API_TOL_FAIL_STALL] = st == SYNC_OK && pt->stall;
        fails[API_TOL_FAIL_BUMP_HIGH] = st == SYNC_OK && pt->bump_high;
    } else if (req->cp.coupled) {
        st = coupled_sample(req, t_s, epa, safety, surface, fails);
        if (st == SYNC_ERR_NO_MEMORY) {
            w->c->arena.failed = true;
        }
    } else if (req->act.present) {
        sync_plan plan;
        double mean;
        st = sync_plan_solve(&req->sys, &req->opt, &plan, &mean);
        if (st == SYNC_OK) {
            sync_design d;
            if (sync_design_solve(&plan, &req->act.a, &d) != SYNC_OK) {
                fails[API_TOL_FAIL_OUT_OF_RANGE] = true;
                return;
            }
            *t_s = plan.t_s;
            if (d.has_area) {
                *epa = d.energy_per_area;
            }
            if (d.has_safety) {
                *safety = d.safety_min;
            }
            fails[API_TOL_FAIL_BLOCKER] = d.has_blocker && !d.blocks;
            fails[API_TOL_FAIL_ENERGY] = !d.within_energy;
            fails[API_TOL_FAIL_POWER] = !d.within_power;
            fails[API_TOL_FAIL_PRESSURE] = !d.within_pressure;
            if (d.warnings & SYNC_DESIGN_FORCE_NEGATIVE) { /* the cone cannot pull */
                *t_s = *epa = *safety = NAN;
                fails[API_TOL_FAIL_INVALID] = true;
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
    fails[API_TOL_FAIL_NO_ROOT] = st == SYNC_ERR_NO_ROOT;
    fails[API_TOL_FAIL_CONTROL_ABOVE_MAX] = st == SYNC_ERR_CONTROL_ABOVE_MAX;
    fails[API_TOL_FAIL_WORK_LIMIT] = st == SYNC_ERR_WORK_LIMIT;
    fails[API_TOL_FAIL_OUT_OF_RANGE] |= st == SYNC_ERR_RANGE;
    fails[API_TOL_FAIL_INVALID] |= st == SYNC_ERR_INVALID;
}

typedef struct {
    const api_tolerance_study *s;
    const double *u; /* the hypercube's unit coordinates, m per sample */
    double *ts, *epa, *safety, *surface;
    bool (*fails)[API_TOL_FAIL_KINDS]; /* per sample */
    api_shift_point *pts;              /* a study of shifts: each sample's figures, else NULL */
    api_shift_slot *slots;             /* and each worker's shift memory */
    double pitch;                      /* the dog pitch a sampled position spans, rad */
} tol_job;

/* Sample i's value of tolerance j. */
static double sample_value(const api_tolerance_study *s, const double *u, size_t i, size_t j) {
    const api_tolerance *t = &s->tol[j];
    if (s->corners) {
        return (i >> j) & 1u ? t->nominal + t->plus : t->nominal - t->minus;
    }
    if (t->normal) { /* centred on the interval, 3 sd = half its width */
        double mid = t->nominal + 0.5 * (t->plus - t->minus);
        return mid +
               (t->minus + t->plus) / 6.0 * sync_truncated_normal_quantile(u[i * s->dims + j]);
    }
    return t->nominal - t->minus + u[i * s->dims + j] * (t->minus + t->plus);
}

static void tol_sample(api_study *run, api_study_worker *w, size_t i, bool out_of_time) {
    tol_job *job = run->job;
    for (size_t j = 0; j < job->s->m; j++) {
        *w->c->dec.watch[j].slot = sample_value(job->s, job->u, i, j);
    }
    const api_tolerance_study *s = job->s;
    double position = s->dims > s->m ? job->u[i * s->dims + s->m] * job->pitch : (double)NAN;
    api_shift_point *pt = job->pts ? &job->pts[i] : NULL;
    if (pt != NULL) {
        *pt = (api_shift_point){.status = SYNC_ERR_INVALID};
    }
    if (out_of_time) {
        job->ts[i] = job->epa[i] = job->safety[i] = job->surface[i] = NAN;
        job->fails[i][API_TOL_FAIL_TIME_BUDGET] = true;
    } else {
        solve_sample(run, w, &job->ts[i], &job->epa[i], &job->safety[i], &job->surface[i],
                     job->fails[i], job->slots ? &job->slots[w - run->workers] : NULL, pt,
                     position);
    }
}

/* The study's figure or table: the samples' values, t_s and reasons; a study of shifts drawn
 * as the histogram of its second-bump peaks (scratch: n doubles). */
static api_render_status render_study(api_buf *out, api_format fmt, const api_limits *lim,
                                      const tol_job *job, api_arena *arena, size_t n,
                                      double *scratch) {
    const api_tolerance_study *s = job->s;
    const char *params[API_MAX_TOLERANCES];
    size_t cells = n * s->m;
    double *values = api_arena_alloc(arena, (cells > 0 ? cells : 1) * sizeof *values);
    if (values == NULL) {
        return API_RENDER_NO_MEMORY;
    }
    for (size_t j = 0; j < s->m; j++) {
        params[j] = s->tol[j].parameter;
        for (size_t i = 0; i < n; i++) {
            values[i * s->m + j] = sample_value(s, job->u, i, j);
        }
    }
    api_tolerance_view v = {.t_s = job->ts,
                            .n = n,
                            .m = s->m,
                            .kinds = API_TOL_FAIL_KINDS,
                            .parameter = params,
                            .values = values,
                            .fails = &job->fails[0][0],
                            .reasons = api_tolerance_fail_names};
    const api_shift_point *pts = job->pts;
    if (pts == NULL || fmt == API_FORMAT_CSV) {
        return api_render_tolerance(out, fmt, lim, &v, API_SUMMARY_BINS);
    }
    size_t reached = 0, touched = 0;
    for (size_t i = 0; i < n; i++) {
        bool dogs = pts[i].status == SYNC_OK && pts[i].reached_dogs;
        bool contact = dogs && pts[i].contact;
        reached += dogs;
        touched += contact;
        scratch[i] = contact ? pts[i].bump_peak : (double)NAN;
    }
    double share = reached ? (double)touched / (double)reached : (double)NAN;
    if (fmt == API_FORMAT_BUNDLE) {
        API_RENDER_BUNDLE(out, api_svg_shift_tolerance(&part, scratch, n, API_SUMMARY_BINS, share),
                          api_csv_tolerance(&part, lim, &v));
    }
    return api_svg_shift_tolerance(out, scratch, n, API_SUMMARY_BINS, share);
}

int api_tolerance_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    api_watch watch[API_MAX_TOLERANCES];
    memset(watch, 0, sizeof watch);
    c.dec.watch = watch;
    static const char *const extra[] = {"tolerances", "method", "count", "seed", "shift"};
    c.dec.extra = extra;
    c.dec.n_extra = 5;
    api_tolerance_study s;
    bool ok = api_tolerance_decode(&c, root, &s);
    api_request req;
    bool decoded = api_decode_request(&c.dec, root, API_KIND_PLAN, &req);
    char where[API_MAX_TOLERANCES][24];
    for (size_t j = 0; j < s.m && j < API_MAX_TOLERANCES; j++) {
        snprintf(where[j], sizeof where[j], "/tolerances/%u", (unsigned)j);
    }
    ok = ok && api_study_bound(&c, where, "not samples");
    if (!ok || !decoded || c.probs.count > 0) {
        return api_ctx_refuse(&c, out);
    }
    /* a study of shifts: the dog position, when distributed, one more dimension */
    s.dims = s.m + (req.shift != NULL && req.shift->distribution ? 1 : 0);
    if (s.dims > s.m && s.corners) {
        api_problem_add(&c.probs, "/method",
                        "corners cannot sample the dogs' uniform position: use latin_hypercube");
        return api_ctx_refuse(&c, out);
    }
    /* the nominal plan: its t_s and the gradient of the linear estimate (a shift: the nominal
     * shift, its phase 3's t_s, no linear estimate) */
    sync_plan nominal = {.t_s = NAN};
    sync_coupled_plan cnominal;
    double mean_net = 0.0;
    api_shift_point nominal_shift = {.status = SYNC_OK};
    sync_status st = SYNC_OK;
    if (req.shift != NULL) {
        int refused = api_shift_nominal(&c.arena, &req, out, &nominal_shift, &nominal.t_s);
        if (refused) {
            api_ctx_free(&c);
            return refused;
        }
    } else if (req.cp.coupled) {
        sync_coupled m = api_coupled_model(&req);
        sync_coupled_options o = {.horizon = req.opt.horizon};
        st = sync_coupled_solve(&m, &o, &cnominal, NULL);
        nominal.t_s = cnominal.t_s;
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
    }
    if (st != SYNC_OK) {
        if (st == SYNC_ERR_NO_ROOT) {
            api_problem_no_root(out, req.opt.horizon, mean_net);
        } else if (st == SYNC_ERR_WORK_LIMIT) {
            api_problem_work_limit(out);
        } else if (st == SYNC_ERR_CONTROL_ABOVE_MAX) {
            char ptr[64];
            api_problem_control_above(
                out, &c.arena, api_profile_pointer_at(ptr, sizeof ptr, "", &req, SYNC_LOAD_CONTROL),
                nominal.control_peak, nominal.control_peak_time, req.opt.control_max);
        } else {
            api_problem_range(out, &c.arena, "", "the nominal plan");
        }
        api_ctx_free(&c);
        return 422;
    }
    cJSON *grad =
        req.shift != NULL
            ? NULL
            : api_tolerance_nominal_gradient(&req, &nominal, req.cp.coupled ? &cnominal : NULL);
    for (size_t j = 0; j < s.m; j++) {
        s.tol[j].nominal = *watch[j].slot;
    }
    size_t n = s.count;
    double *u = api_arena_alloc(&c.arena, n * s.dims * sizeof *u);
    size_t *perm = api_arena_alloc(&c.arena, n * sizeof *perm);
    double *ts = api_arena_alloc(&c.arena, 4 * n * sizeof *ts);
    double *sorted = api_arena_alloc(&c.arena, n * sizeof *sorted);
    bool(*sample_fails)[API_TOL_FAIL_KINDS] = api_arena_alloc(&c.arena, n * sizeof *sample_fails);
    tol_job job = {.s = &s, .u = u, .ts = ts, .fails = sample_fails};
    api_study run = {.c = &c, .req = &req, .root = root, .n = n, .job = &job, .item = tol_sample};
    job.pitch = req.shift != NULL ? req.shift->spec.dog_pitch : 0.0;
    bool ready = u != NULL && perm != NULL && ts != NULL && sorted != NULL &&
                 sample_fails != NULL && api_study_begin(&run, 16);
    if (ready && req.shift != NULL) { /* every sample a whole shift */
        ready = api_shift_study_alloc(&c.arena, &req, n, run.n_workers, &job.pts, &job.slots);
    }
    if (!ready) {
        api_study_end(&run);
        cJSON_Delete(grad);
        api_ctx_free(&c);
        return 503;
    }
    double *epa = ts + n, *safety = ts + 2 * n, *surface = ts + 3 * n;
    job.epa = epa;
    job.safety = safety;
    job.surface = surface;
    sync_rng rng;
    sync_rng_seed(&rng, s.seed);
    if (!s.corners) {
        sync_latin_hypercube(&rng, n, s.dims, u, perm);
    }
    api_study_run(&run, 4);
    api_study_end(&run);
    size_t fails[API_TOL_FAIL_KINDS] = {0}, failed = 0;
    for (size_t i = 0; i < n; i++) {
        bool any = false;
        for (int k = 0; k < API_TOL_FAIL_KINDS; k++) {
            fails[k] += sample_fails[i][k];
            any |= sample_fails[i][k];
        }
        failed += any;
    }
    /* CSV and SVG are made from the samples; the JSON's other members are written aside then,
     * for their numbers' check */
    api_buf aside;
    api_buf_init(&aside);
    api_buf *answer = out;
    if (!api_format_json(fmt)) {
        out = &aside;
    }
    api_answer_start start = api_answer_begin(out);
    api_buf_puts(out, "{\"nominal\":{\"t_s\":");
    if (isnan(nominal.t_s)) { /* a nominal shift that did not synchronize */
        api_buf_puts(out, "null");
    } else {
        api_buf_number(out, nominal.t_s);
    }
    if (req.shift != NULL) {
        api_buf_member_number(out, "shift_time", nominal_shift.shift_time, true);
    }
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
        api_encode_summary(out, figs[k].name, sorted, m);
    }
    if (req.shift != NULL) {
        api_shift_study_report(out, job.pts, n, sorted);
        api_buf_puts(out, ",\"linear\":null");
    } else {
        api_tolerance_linear_estimate(out, &s, grad, nominal.t_s, req.cp.coupled);
    }
    api_buf_printf(out, ",\"failures\":{\"samples\":%zu", failed);
    for (int k = 0; k < API_TOL_FAIL_KINDS; k++) {
        bool coupled_kind = k == API_TOL_FAIL_SURFACE || k == API_TOL_FAIL_SLIPS;
        if (k < API_TOL_FAIL_PLAN_KINDS || (coupled_kind && req.cp.coupled) ||
            (k >= API_TOL_FAIL_CLASH && req.shift != NULL)) { /* the model's own failures */
            api_buf_printf(out, ",\"%s\":%zu", api_tolerance_fail_names[k], fails[k]);
        }
    }
    if (out == &aside) {
        int status = c.arena.failed ? 503 : 200;
        bool finite = aside.nonfinite == 0;
        status = aside.failed ? 503 : status;
        api_buf_free(&aside);
        out = answer;
        if (status == 200 && !finite) {
            api_problem_range(out, &c.arena, "", "a number of the answer");
            status = 422;
        } else if (status == 200) {
            status = api_render_answer(render_study(out, fmt, lim, &job, &c.arena, n, sorted), out,
                                       out->len, lim, "writing its answer");
        }
        cJSON_Delete(grad);
        api_ctx_free(&c);
        return status;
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
    api_buf_putc(out, ']');
    if (req.shift != NULL) {
        api_shift_study_samples(out, job.pts, n);
    }
    api_buf_puts(out, "}}");
    cJSON_Delete(grad);
    int status =
        c.arena.failed ? 503 : api_answer_end(out, start, &c.arena, "", "a figure of the study");
    if (status == 200 && fmt == API_FORMAT_BUNDLE) {
        status = api_render_answer(render_study(out, fmt, lim, &job, &c.arena, n, sorted), out,
                                   start.len, lim, "writing its answer");
    }
    api_ctx_free(&c);
    return status;
}
