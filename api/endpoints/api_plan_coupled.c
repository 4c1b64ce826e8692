/* api_plan_coupled.c - POST /v1/plan with "dynamics": "coupled": solved by CVODE, encoded. */
#include "api_endpoints.h"

#include <stdlib.h>

/* The answer of a solved coupled plan in form fmt: JSON encoded, or CSV and SVG rendered from
 * its rows once its JSON (written aside, or the bundle's own) has proved every number finite. */
static int coupled_answer(api_request_ctx *c, api_request *req, const char *prefix,
                          const api_limits *lim, api_format fmt, api_buf *out,
                          const sync_coupled_plan *p, const double *rows,
                          const sync_coupled_shift *shifts, const sync_design *design) {
    api_answer_start start = api_answer_begin(out);
    if (api_format_json(fmt)) {
        api_encode_coupled(out, req, p, rows, shifts, design);
        int status = api_answer_end(out, start, &c->arena, prefix, "a value of the trajectory");
        if (status != 200 || fmt == API_FORMAT_JSON) {
            return status;
        }
    }
    if (!api_format_json(fmt)) {
        api_buf aside;
        api_buf_init(&aside);
        bool gradient = req->gradient; /* CSV and SVG carry no gradient: not computed for them */
        req->gradient = false;
        api_encode_coupled(&aside, req, p, rows, shifts, design);
        req->gradient = gradient;
        bool failed = aside.failed, finite = aside.nonfinite == 0;
        api_buf_free(&aside);
        if (failed) {
            return 503;
        }
        if (!finite) {
            api_problem_range(out, &c->arena, prefix, "a value of the trajectory");
            return 422;
        }
    }
    api_plan_view v = {.req = req,
                       .design = design,
                       .coupled = rows,
                       .coupled_t_s = p->t_s,
                       .coupled_surface_peak = p->surface_peak_all};
    return api_render_answer(api_render_plan(out, fmt, lim, &v), out, start.len, lim,
                             "writing its answer");
}

int api_plan_coupled(api_request_ctx *c, api_request *req, const char *prefix,
                     const api_limits *lim, api_format fmt, api_buf *out, double *t_s) {
    /* the request's budget, asked within the integration and its gradient's (unless the caller
     * has set one already) */
    sync_budget budget = {.stop = api_work_budget_stops, .ctx = (void *)lim};
    const sync_budget *callers = req->cp.budget;
    if (callers == NULL) {
        req->cp.budget = &budget;
    }
    sync_coupled m = api_coupled_model(req);
    size_t n = req->samples, shifts_n = req->cp.repeat ? req->cp.repeat : 1;
    double *rows = n ? malloc(n * SYNC_COLUMNS * sizeof *rows) : NULL;
    sync_coupled_shift *shifts = malloc(shifts_n * sizeof *shifts);
    if ((n && rows == NULL) || shifts == NULL) {
        free(rows);
        free(shifts);
        req->cp.budget = callers;
        return 503;
    }
    sync_coupled_options o = {.horizon = req->opt.horizon,
                              .samples = n,
                              .trajectory = rows,
                              .repeat = shifts_n,
                              .interval = req->cp.interval};
    sync_coupled_plan p;
    sync_status st = sync_coupled_solve(&m, &o, &p, shifts);
    if (t_s != NULL) {
        *t_s = p.t_s;
    }
    int status = 422;
    sync_design design;
    switch (st) {
        case SYNC_OK:
            if (sync_coupled_design(&m, &p, &design) != SYNC_OK) {
                api_problem_range(out, &c->arena, prefix, "a thermal or blocking figure");
                break;
            }
            status = coupled_answer(c, req, prefix, lim, fmt, out, &p, rows, shifts, &design);
            break;
        case SYNC_ERR_NO_ROOT:
            api_problem_no_lock(out, req->opt.horizon, (req->sys.gear_step - 1.0) * req->sys.omega,
                                p.slip_end);
            break;
        case SYNC_ERR_WORK_LIMIT:
            api_problem_coupled_work_limit(out);
            break;
        case SYNC_ERR_STOPPED:
            api_problem_deadline(out, lim, "integrating the coupled model");
            break;
        case SYNC_ERR_NO_MEMORY:
            status = 503;
            break;
        default: /* SYNC_ERR_RANGE: the integrator failed (a state overflowed) */
            api_problem_range(out, &c->arena, prefix, "the coupled model's integration");
            break;
    }
    free(rows);
    free(shifts);
    req->cp.budget = callers; /* the local budget ends here */
    return status;
}
