/* api_plan.c - POST /v1/plan: a request decoded, solved and encoded (also each plan of a batch). */
#include "api_endpoints.h"

#include <stdalign.h>
#include <stddef.h>

int api_plan_node(const cJSON *node, const char *prefix, const api_limits *lim, api_buf *out) {
    alignas(max_align_t) unsigned char first_chunk[4096]; /* a small plan's whole arena */
    api_request_ctx c;
    api_ctx_init_buffer(&c, lim, prefix, first_chunk, sizeof first_chunk);
    api_request req;
    int status = 422;
    if (!api_decode_request(&c.dec, node, API_KIND_PLAN, &req)) {
        return api_ctx_refuse(&c, out);
    }
    sync_plan plan;
    double mean_net = 0.0;
    sync_status st = sync_plan_solve(&req.sys, &req.opt, &plan, &mean_net);
    api_answer_start start = api_answer_begin(out);
    switch (st) {
        case SYNC_OK: {
            sync_design design;
            bool has_design = req.act.present;
            if (has_design && sync_design_solve(&plan, &req.act.a, &design) != SYNC_OK) {
                api_problem_range(out, &c.arena, prefix, "a thermal or blocking figure");
                break;
            }
            api_encode_plan(out, &req, &plan, has_design ? &design : NULL);
            status = api_answer_end(out, start, &c.arena, prefix, "a value of the trajectory");
            break;
        }
        case SYNC_ERR_NO_ROOT:
            api_problem_no_root(out, req.opt.horizon, mean_net);
            break;
        case SYNC_ERR_WORK_LIMIT:
            api_problem_work_limit(out);
            break;
        case SYNC_ERR_CONTROL_ABOVE_MAX: {
            char ptr[512];
            api_problem_control_above(
                out, &c.arena,
                api_profile_pointer_at(ptr, sizeof ptr, prefix, &req, SYNC_LOAD_CONTROL),
                plan.control_peak, plan.control_peak_time, req.opt.control_max);
        } break;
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
