/* api_plan.c - POST /v1/plan: a request decoded, solved and encoded (also each plan of a batch). */
#include "api_endpoints.h"

#include <stdalign.h>
#include <stddef.h>
#include <stdio.h>

/* The paper's model takes M_F = k F as given, so a shift force below 0 would pull the cone:
 * refused, naming the force, where and how far it is negative. */
static void api_problem_force_negative(api_buf *out, api_arena *arena, const char *prefix,
                                       const api_request *req, const sync_design *d) {
    api_problems probs;
    api_problems_init(&probs, arena, 1);
    char ptr[512];
    snprintf(ptr, sizeof ptr, "%s/actuation/shift_force", prefix);
    api_problem_add(&probs, ptr,
                    "is negative on [0, t_s] (down to %.17g N at t = %.17g s): the cone cannot "
                    "pull, and the paper's model takes the cone's torque n mu F R_m / sin(alpha) "
                    "as given; keep the force at or above 0, or use \"dynamics\": \"coupled\", "
                    "in which the cone is open wherever the force is not positive",
                    d->control_min / req->act.k, d->control_min_time);
    api_problem_invalid(out, &probs);
}

int api_plan_node(const cJSON *node, const char *prefix, const api_limits *lim, api_buf *out) {
    alignas(max_align_t) unsigned char first_chunk[4096]; /* a small plan's whole arena */
    api_request_ctx c;
    api_ctx_init_buffer(&c, lim, prefix, first_chunk, sizeof first_chunk);
    api_request req;
    int status = 422;
    if (!api_decode_request(&c.dec, node, API_KIND_PLAN, &req)) {
        if (c.arena.failed) {
            status = 503;
        } else {
            api_problem_invalid(out, &c.probs);
        }
        api_ctx_free(&c);
        return status;
    }
    if (req.cp.coupled) {
        status = api_plan_coupled(&c, &req, prefix, out, NULL);
        api_ctx_free(&c);
        return status;
    }
    sync_plan plan;
    double mean_net = 0.0;
    sync_status st = sync_plan_solve(&req.sys, &req.opt, &plan, &mean_net);
    size_t start = out->len, nonfinite = out->nonfinite;
    switch (st) {
        case SYNC_OK: {
            sync_design design;
            bool has_design = req.act.present;
            if (has_design && sync_design_solve(&plan, &req.act.a, &design) != SYNC_OK) {
                api_problem_range(out, &c.arena, prefix, "a thermal or blocking figure");
                break;
            }
            if (has_design && (design.warnings & SYNC_DESIGN_FORCE_NEGATIVE)) {
                api_problem_force_negative(out, &c.arena, prefix, &req, &design);
                break;
            }
            api_encode_plan(out, &req, &plan, has_design ? &design : NULL);
            status = 200;
            if (out->nonfinite != nonfinite) { /* a trajectory value overflowed */
                out->len = start;
                out->nonfinite = nonfinite;
                api_problem_range(out, &c.arena, prefix, "a value of the trajectory");
                status = 422;
            }
            break;
        }
        case SYNC_ERR_NO_ROOT:
            api_problem_no_root(out, req.opt.horizon, mean_net);
            break;
        case SYNC_ERR_WORK_LIMIT:
            api_problem_work_limit(out);
            break;
        case SYNC_ERR_CONTROL_ABOVE_MAX:
            api_problem_control_above(out, &c.arena, prefix, plan.control_peak,
                                      plan.control_peak_time, req.opt.control_max);
            break;
        case SYNC_ERR_RANGE:
            api_problem_range(out, &c.arena, prefix, "t_s or a statistic of the plan");
            break;
        default: /* validated above: cannot happen, but never 500 */
            api_write_problem(out, 422, "/problems/invalid-request", "Invalid request",
                              sync_status_name(st), NULL, NULL);
            break;
    }
    api_ctx_free(&c);
    return status;
}
