/* api_plan_coupled.c - POST /v1/plan with "dynamics": "coupled": solved by CVODE, encoded. */
#include "api_endpoints.h"

#include <stdlib.h>

int api_plan_coupled(api_request_ctx *c, api_request *req, const char *prefix, api_buf *out,
                     double *t_s) {
    sync_coupled m = api_coupled_model(req);
    size_t n = req->samples, shifts_n = req->cp.repeat ? req->cp.repeat : 1;
    double *rows = n ? malloc(n * SYNC_COLUMNS * sizeof *rows) : NULL;
    sync_coupled_shift *shifts = malloc(shifts_n * sizeof *shifts);
    if ((n && rows == NULL) || shifts == NULL) {
        free(rows);
        free(shifts);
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
    size_t start = out->len, nonfinite = out->nonfinite;
    sync_design design;
    switch (st) {
        case SYNC_OK:
            if (sync_coupled_design(&m, &p, &design) != SYNC_OK) {
                api_problem_range(out, &c->arena, prefix, "a thermal or blocking figure");
                break;
            }
            api_encode_coupled(out, req, &p, rows, shifts, &design);
            status = 200;
            if (out->nonfinite != nonfinite) {
                out->len = start;
                out->nonfinite = nonfinite;
                api_problem_range(out, &c->arena, prefix, "a value of the trajectory");
                status = 422;
            }
            break;
        case SYNC_ERR_NO_ROOT:
            api_problem_no_lock(out, req->opt.horizon, (req->sys.gear_step - 1.0) * req->sys.omega,
                                p.slip_end);
            break;
        case SYNC_ERR_WORK_LIMIT:
            api_problem_coupled_work_limit(out);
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
    return status;
}
