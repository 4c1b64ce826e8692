/* api_inverse.c - POST /v1/inverse: the least control (or shift force) for a target t_s. */
#include "api_endpoints.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* The target member: {"t_s": T}, T in (0, horizon]. */
static bool decode_target(api_decoder *d, const cJSON *node, const api_request *req, double *t) {
    static const char *const names[] = {"t_s"};
    const cJSON *f[1];
    *t = NAN;
    if (node == NULL) {
        api_decode_problem_at(d, "target", "is required ({\"t_s\": seconds})");
        return false;
    }
    if (!api_decode_members(d, node, "target", names, 1, f)) {
        return false;
    }
    size_t saved = d->path.len, before = d->problems->count;
    api_path_push_key(&d->path, "target");
    api_decode_number(d, f[0], "t_s", t, true, 0.0);
    if (d->problems->count == before && !(*t > 0.0 && *t <= req->opt.horizon)) {
        char detail[160];
        snprintf(detail, sizeof detail, "must be greater than 0 and at most the horizon (%g s)",
                 req->opt.horizon);
        api_decode_problem_at(d, "t_s", detail);
    }
    api_path_pop(&d->path, saved);
    return d->problems->count == before;
}

/* The constant a profile is, if it is one (a number, or constant terms only). */
static bool constant_of(const sync_profile *p, double *c) {
    *c = 0.0;
    for (size_t i = 0; i < p->count; i++) {
        if (p->terms[i].kind != SYNC_TERM_CONSTANT) {
            return false;
        }
        *c += p->terms[i].u.constant.value;
    }
    return p->count > 0;
}

static void unreachable(api_buf *out, const sync_inverse *inv, double target) {
    char detail[320], extra[256], k[API_DOUBLE_MAX + 1], m[API_DOUBLE_MAX + 1];
    k[api_format_double(inv->scale, k)] = '\0';
    m[api_format_double(inv->scale_max, m)] = '\0';
    snprintf(detail, sizeof detail,
             "t_s = %g s needs the control scaled by %s, above %s, the largest scale whose "
             "control stays within control_max (or the pressure limit) on [0, target]",
             target, k, m);
    size_t n = (size_t)snprintf(extra, sizeof extra, "\"scale_needed\":%s,\"scale_max\":%s", k, m);
    if (inv->has_t_s_at_max) {
        char t[API_DOUBLE_MAX + 1];
        t[api_format_double(inv->t_s_at_max, t)] = '\0';
        snprintf(extra + n, sizeof extra - n, ",\"t_s_shortest_admissible\":%s", t);
    }
    api_write_problem(out, 422, "/problems/target-unreachable", "Target unreachable", detail, NULL,
                      extra);
}

int api_inverse_endpoint(const cJSON *root, const api_limits *lim, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    static const char *const extra[] = {"target"};
    c.dec.extra = extra;
    c.dec.n_extra = 1;
    api_request req;
    bool ok = api_decode_request(&c.dec, root, API_KIND_PLAN, &req);
    double target = NAN;
    bool target_ok =
        decode_target(&c.dec, cJSON_GetObjectItemCaseSensitive(root, "target"), &req, &target);
    if (!ok || !target_ok) {
        int status = c.arena.failed ? 503 : 422;
        if (status == 422) {
            api_problem_invalid(out, &c.probs);
        }
        api_ctx_free(&c);
        return status;
    }
    if (req.cp.coupled) {
        int status = api_inverse_coupled(&c, &req, target, out);
        api_ctx_free(&c);
        return status;
    }
    /* the cap: control_max, and the force the pressure limit allows through the cones */
    bool has_cap = req.opt.has_control_max;
    double cap = req.opt.control_max;
    const sync_actuation *a = &req.act.a;
    if (req.act.present && a->has_width && a->has_pressure_limit) {
        double f_max = a->pressure_limit * sin(a->half_angle) * 2.0 * 3.14159265358979323846 *
                       a->mean_radius * a->width;
        double c_max = sync_cone_torque_per_newton(a) * f_max;
        cap = has_cap ? fmin(cap, c_max) : c_max;
        has_cap = true;
    }
    sync_inverse inv;
    sync_status st = sync_inverse_solve(&req.sys, target, req.opt.horizon, has_cap, cap, &inv);
    int status = 422;
    switch (st) {
        case SYNC_OK:
            status = 200;
            break;
        case SYNC_ERR_CONTROL_NEGATIVE: {
            api_problems probs;
            api_problems_init(&probs, &c.arena, 1);
            api_buf ptr;
            api_buf_init(&ptr);
            api_profile_pointer(&ptr, &req, SYNC_LOAD_CONTROL);
            api_problem_add(&probs, ptr.data,
                            "must be at least 0 on [0, target] for the inverse problem (it is %g "
                            "at t = %g s): only then does t_s fall as the scale grows",
                            inv.control_min, inv.control_min_time);
            api_buf_free(&ptr);
            api_problem_invalid(out, &probs);
            break;
        }
        case SYNC_ERR_TARGET_UNREACHABLE:
            unreachable(out, &inv, target);
            break;
        case SYNC_ERR_WORK_LIMIT:
            api_problem_work_limit(out);
            break;
        default:
            api_problem_range(out, &c.arena, "", "the scale or its t_s");
            break;
    }
    if (status != 200) {
        api_ctx_free(&c);
        return status;
    }
    /* the whole plan at k*, as /v1/plan gives it */
    double c0 = 0.0, f0 = 0.0;
    bool control_constant = !req.act.present && constant_of(&req.sys.control, &c0);
    bool force_constant = req.act.present && constant_of(&req.act.force, &f0);
    /*
     * The plan at k*, with horizon = target (t_s(k*) <= target). Where the ratio's minimum lies
     * inside the interval, the root at k* is a touch within rounding, and the plan's own
     * arithmetic (scaled terms) may not reach it: nudge k up by growing ulps (at most 1e-9
     * relative) until the plan itself synchronizes by the target, and report that k.
     */
    sync_plan plan;
    double mean_net, k = 1.0, applied = 1.0;
    sync_design design;
    req.opt.horizon = target;
    st = SYNC_ERR_NO_ROOT;
    for (int i = 0; i < 40 && st == SYNC_ERR_NO_ROOT; i++) {
        k = inv.scale * (1.0 + (i == 0 ? 0.0 : ldexp(DBL_EPSILON, i - 1)));
        if (i > 0 && k / inv.scale - 1.0 > 1e-9) {
            break;
        }
        api_scale_control(&req, k / applied); /* valid before, so valid now unless it */
        applied = k;                          /* overflows, which the solve reports */
        for (size_t j = 0; j < req.sys.control.count; j++) {
            sync_term_prepare((sync_term *)&req.sys.control.terms[j]);
        }
        st = sync_plan_solve(&req.sys, &req.opt, &plan, &mean_net);
    }
    inv.scale = k;
    if (st != SYNC_OK || (req.act.present && sync_design_solve(&plan, a, &design) != SYNC_OK)) {
        api_problem_range(out, &c.arena, "", "the plan at the least scale");
        api_ctx_free(&c);
        return 422;
    }
    size_t start = out->len, nonfinite = out->nonfinite;
    api_inverse_head(out, target, &inv, control_constant ? inv.scale * c0 : (double)NAN,
                     force_constant ? inv.scale * f0 : (double)NAN, plan.t_s);
    api_encode_plan(out, &req, &plan, req.act.present ? &design : NULL);
    api_buf_putc(out, '}');
    status = 200;
    if (out->nonfinite != nonfinite) {
        out->len = start;
        out->nonfinite = nonfinite;
        api_problem_range(out, &c.arena, "", "a value of the plan at the least scale");
        status = 422;
    }
    api_ctx_free(&c);
    return status;
}
