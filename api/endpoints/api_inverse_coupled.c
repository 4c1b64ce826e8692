/* api_inverse_coupled.c - POST /v1/inverse with the coupled model: the least shift force scale. */
#include "api_endpoints.h"

#include <math.h>
#include <stdio.h>

static void unreachable(api_buf *out, const sync_inverse *inv, double target) {
    char detail[320], extra[256], k[API_DOUBLE_MAX + 1], m[API_DOUBLE_MAX + 1];
    k[api_format_double(inv->scale, k)] = '\0';
    m[api_format_double(inv->scale_max, m)] = '\0';
    if (inv->has_max) {
        snprintf(detail, sizeof detail,
                 "t_s = %g s needs the shift force scaled by %s, above %s, the largest scale "
                 "whose force stays within the pressure limit on [0, target]",
                 target, k, m);
    } else {
        snprintf(detail, sizeof detail,
                 "t_s = %g s is not reached by scaling the shift force (up to 2^64 times)", target);
    }
    size_t n = (size_t)snprintf(extra, sizeof extra, "\"scale_needed\":%s", k);
    if (inv->has_max) { /* the OpenAPI document says number: left out when there is no cap */
        n += (size_t)snprintf(extra + n, sizeof extra - n, ",\"scale_max\":%s", m);
    }
    if (inv->has_t_s_at_max) {
        char t[API_DOUBLE_MAX + 1];
        t[api_format_double(inv->t_s_at_max, t)] = '\0';
        snprintf(extra + n, sizeof extra - n, ",\"t_s_shortest_admissible\":%s", t);
    }
    api_write_problem(out, 422, "/problems/target-unreachable", "Target unreachable", detail, NULL,
                      extra);
}

int api_inverse_coupled(api_request_ctx *c, api_request *req, double target, const api_limits *lim,
                        api_format fmt, api_buf *out) {
    const sync_actuation *a = &req->act.a;
    bool has_cap = a->has_width && a->has_pressure_limit;
    double cap = has_cap ? a->pressure_limit * sin(a->half_angle) * 2.0 * 3.14159265358979323846 *
                               a->mean_radius * a->width
                         : 0.0;
    sync_budget budget = {.stop = api_work_budget_stops, .ctx = (void *)lim};
    req->cp.budget = &budget; /* the search's solves and the plan at k* below */
    sync_coupled m = api_coupled_model(req);
    sync_inverse inv;
    sync_status st = sync_coupled_inverse(&m, target, req->opt.horizon, has_cap, cap, &inv);
    switch (st) {
        case SYNC_OK:
            break;
        case SYNC_ERR_TARGET_UNREACHABLE:
            unreachable(out, &inv, target);
            return 422;
        case SYNC_ERR_WORK_LIMIT:
            api_problem_coupled_work_limit(out);
            return 422;
        case SYNC_ERR_STOPPED:
            api_problem_deadline(out, lim, "searching for the least scale");
            return 422;
        case SYNC_ERR_NO_MEMORY:
            return 503;
        default:
            api_problem_range(out, &c->arena, "", "the scale or its t_s");
            return 422;
    }
    /* the plan at k*, as /v1/plan gives it, with the request's horizon: the force scaled in the
     * profile rounds apart from the scaled linkage the bisection used, and t_s(k*) lies within
     * those roundings of the target, so the target as horizon could just miss the lock-up */
    double f0 = 0.0;
    bool constant = req->act.force.count > 0;
    for (size_t i = 0; i < req->act.force.count; i++) {
        constant &= req->act.force.terms[i].kind == SYNC_TERM_CONSTANT;
        f0 += req->act.force.terms[i].u.constant.value;
    }
    api_scale_force(req, inv.scale);
    double t_plan = inv.t_s;
    if (fmt != API_FORMAT_JSON) { /* CSV and SVG: the plan at the least scale */
        return api_plan_coupled(c, req, "", lim, fmt, out, &t_plan);
    }
    api_buf plan;
    api_buf_init(&plan);
    int status = api_plan_coupled(c, req, "", lim, API_FORMAT_JSON, &plan, &t_plan);
    if (status == 200 && !plan.failed) {
        api_inverse_head(out, target, &inv, (double)NAN, constant ? inv.scale * f0 : (double)NAN,
                         t_plan);
        api_buf_put(out, plan.data, plan.len);
        api_buf_putc(out, '}');
    } else if (status == 200) {
        status = 503;
    } else {
        api_buf_put(out, plan.data ? plan.data : "", plan.len);
    }
    api_buf_free(&plan);
    return status;
}
