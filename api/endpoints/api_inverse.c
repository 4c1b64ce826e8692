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

/* ,"key":v into a problem's extension members. */
static void extra_number(api_buf *x, const char *key, double v) {
    api_buf_puts(x, x->len ? ",\"" : "\"");
    api_buf_puts(x, key);
    api_buf_puts(x, "\":");
    api_buf_number(x, v);
}

static void unreachable(api_buf *out, const sync_inverse *inv, double target) {
    api_buf detail, extra;
    api_buf_init(&detail);
    api_buf_init(&extra);
    api_buf_puts(&detail, "t_s = ");
    api_buf_message_number(&detail, target);
    if (inv->no_control) {
        api_buf_puts(&detail, " s cannot be met by scaling the control: it is zero on [0, target] "
                              "(its integral there is 0), so no scale of it acts before the "
                              "target");
    } else {
        api_buf_puts(&detail, " s needs the control scaled by ");
        api_buf_message_number(&detail, inv->scale);
        api_buf_puts(&detail, ", whose plan exceeds control_max (or the pressure limit) on its own "
                              "[0, t_s]: within the cap the scale is at most ");
        api_buf_message_number(&detail, inv->scale_max);
        api_buf_puts(&detail, " there, and no larger scale that meets the target ends before the "
                              "control passes the cap");
        extra_number(&extra, "scale_needed", inv->scale);
        extra_number(&extra, "scale_max", inv->scale_max);
        if (inv->has_t_s_at_max) {
            extra_number(&extra, "t_s_shortest_admissible", inv->t_s_at_max);
            extra_number(&extra, "scale_shortest_admissible", inv->scale_at_max);
        }
    }
    if (inv->approximate) {
        api_buf_puts(&extra, extra.len ? ",\"approximate\":true" : "\"approximate\":true");
    }
    api_write_problem(out, 422, "/problems/target-unreachable", "Target unreachable",
                      detail.data ? detail.data : "", NULL, extra.len ? extra.data : NULL);
    out->failed |= detail.failed || extra.failed;
    api_buf_free(&detail);
    api_buf_free(&extra);
}

int api_inverse_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    static const char *const extra[] = {"target"};
    c.dec.extra = extra;
    c.dec.n_extra = 1;
    api_request req;
    bool ok = api_decode_request(&c.dec, root, API_KIND_PLAN, &req);
    if (ok && req.opt.has_control_max && !(req.opt.control_max > 0.0)) {
        api_problem_add(&c.probs, "/control_max",
                        "must be greater than 0 for the inverse problem: the scaled control is at "
                        "least 0, so it could never stay within it");
        ok = false;
    }
    double target = NAN;
    bool target_ok =
        decode_target(&c.dec, cJSON_GetObjectItemCaseSensitive(root, "target"), &req, &target);
    if (!ok || !target_ok) {
        return api_ctx_refuse(&c, out);
    }
    if (req.cp.coupled) {
        int status = api_inverse_coupled(&c, &req, target, lim, fmt, out);
        api_ctx_free(&c);
        return status;
    }
    /* the cap: control_max, and the force the pressure limit allows through the cones */
    bool has_cap = req.opt.has_control_max;
    double cap = req.opt.control_max;
    const sync_actuation *a = &req.act.a;
    if (req.act.present && a->has_width && a->has_pressure_limit) {
        double c_max =
            sync_cone_torque_per_newton(a) * a->pressure_limit * sync_cone_pressure_area(a);
        cap = has_cap ? fmin(cap, c_max) : c_max;
        has_cap = true;
    }
    sync_inverse inv;
    sync_budget budget = {.stop = api_work_budget_stops, .ctx = (void *)lim};
    sync_status st =
        sync_inverse_solve_budget(&req.sys, target, req.opt.horizon, has_cap, cap, &budget, &inv);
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
        case SYNC_ERR_STOPPED:
            api_problem_deadline(out, lim, "searching for the least scale");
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
    /* CSV and SVG are made from the plan; the JSON is written aside then without the
     * trajectory, for its numbers' check */
    api_buf aside;
    api_buf_init(&aside);
    api_buf *answer = out;
    size_t samples = req.samples;
    if (!api_format_json(fmt)) {
        out = &aside;
        req.samples = 0;
    }
    api_answer_start start = api_answer_begin(out);
    api_inverse_head(out, target, &inv, control_constant ? inv.scale * c0 : (double)NAN,
                     force_constant ? inv.scale * f0 : (double)NAN, plan.t_s);
    const sync_design *d = req.act.present ? &design : NULL;
    api_encode_plan(out, &req, &plan, d);
    api_buf_putc(out, '}');
    status = 200;
    bool finite = out->nonfinite == start.nonfinite;
    if (out == &aside) {
        req.samples = samples;
        finite = finite && api_trajectory_finite(&plan, samples);
        status = aside.failed ? 503 : 200;
        api_buf_free(&aside);
        out = answer;
        start = api_answer_begin(out);
    }
    if (!finite) {
        out->len = start.len;
        out->nonfinite = start.nonfinite;
        api_problem_range(out, &c.arena, "", "a value of the plan at the least scale");
        status = 422;
    } else if (status == 200 && api_format_rendered(fmt)) {
        bool window = inv.capped || inv.has_max; /* as api_inverse_head writes it */
        api_plan_view v = {.req = &req,
                           .plan = &plan,
                           .design = d,
                           .target = target,
                           .inverse = true,
                           .scale = inv.scale,
                           .required_force = force_constant ? inv.scale * f0 : (double)NAN,
                           .window_min = window ? inv.scale : (double)NAN,
                           .window_max = inv.has_max ? inv.scale_max : (double)NAN};
        status = api_render_answer(api_render_plan(out, fmt, lim, &v), out, start.len, lim,
                                   "writing its answer");
    }
    api_ctx_free(&c);
    return status;
}
