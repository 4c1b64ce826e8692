/* api_plan.c - POST /v1/plan: a request decoded, solved and answered (also each plan of a batch).
 */
#include "api_endpoints.h"

#include <stdalign.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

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

/* A plan decoded and solved, with what its answer is made of. */
typedef struct {
    api_request_ctx c;
    api_request req;
    sync_plan plan;
    sync_design design;
    bool has_design;
} plan_state;

/* Decodes the plan at node: 0 with s->req ready, else the problem document written to out and
 * its status (422, or 503 when memory ran out). */
static int plan_decode(const cJSON *node, plan_state *s, api_buf *out) {
    s->has_design = false;
    if (!api_decode_request(&s->c.dec, node, API_KIND_PLAN, &s->req)) {
        if (s->c.arena.failed) {
            return 503;
        }
        api_problem_invalid(out, &s->c.probs);
        return 422;
    }
    return 0;
}

/* Solves a decoded plan: 200 with *s ready, else the problem written to out and its status. */
static int plan_solved(const char *prefix, plan_state *s, api_buf *out) {
    double mean_net = 0.0;
    sync_status st = sync_plan_solve(&s->req.sys, &s->req.opt, &s->plan, &mean_net);
    switch (st) {
        case SYNC_OK:
            s->has_design = s->req.act.present;
            if (s->has_design &&
                sync_design_solve(&s->plan, &s->req.act.a, &s->design) != SYNC_OK) {
                api_problem_range(out, &s->c.arena, prefix, "a thermal or blocking figure");
                return 422;
            }
            if (s->has_design && (s->design.warnings & SYNC_DESIGN_FORCE_NEGATIVE)) {
                api_problem_force_negative(out, &s->c.arena, prefix, &s->req, &s->design);
                return 422;
            }
            return 200;
        case SYNC_ERR_NO_ROOT:
            api_problem_no_root(out, s->req.opt.horizon, mean_net);
            return 422;
        case SYNC_ERR_WORK_LIMIT:
            api_problem_work_limit(out);
            return 422;
        case SYNC_ERR_CONTROL_ABOVE_MAX: {
            char ptr[512];
            api_problem_control_above(
                out, &s->c.arena,
                api_profile_pointer_at(ptr, sizeof ptr, prefix, &s->req, SYNC_LOAD_CONTROL),
                s->plan.control_peak, s->plan.control_peak_time, s->req.opt.control_max);
            return 422;
        }
        case SYNC_ERR_RANGE:
            api_problem_range(out, &s->c.arena, prefix, "t_s or a statistic of the plan");
            return 422;
        default: /* validated above: cannot happen, but never 500 */
            api_write_problem(out, 422, "/problems/invalid-request", "Invalid request",
                              sync_status_name(st), NULL, NULL);
            return 422;
    }
}

/* Whether a profile is constant terms only: its integrals are polynomials of degree 2 or less,
 * t_s is eq. (20) and every statistic a closed form. */
static bool constant(const sync_profile *p) {
    for (size_t i = 0; i < p->count; i++) {
        if (p->terms[i].kind != SYNC_TERM_CONSTANT) {
            return false;
        }
    }
    return true;
}

/* A plan whose work is a closed form of bounded size: constant loads, no actuation, at most
 * API_CLOSED_FORM_SAMPLES samples. */
static bool closed_form(const api_request *req) {
    return !req->act.present && !req->cp.coupled && req->samples <= API_CLOSED_FORM_SAMPLES &&
           constant(&req->sys.vehicle) && constant(&req->sys.drag) && constant(&req->sys.control);
}

/* The answer of a JSON or CSV plan from its state (encoded, or written by the renderer). */
static int plan_answer(plan_state *s, const char *prefix, const api_limits *lim, api_format fmt,
                       int status, api_buf *out);

int api_plan_closed_form(const cJSON *node, const api_limits *lim, api_format fmt, api_buf *out) {
    alignas(max_align_t) unsigned char first_chunk[4096];
    plan_state s;
    api_ctx_init_buffer(&s.c, lim, "", first_chunk, sizeof first_chunk);
    int status = plan_decode(node, &s, out);
    if (status == 0 && !closed_form(&s.req)) { /* valid, but not for here */
        api_ctx_free(&s.c);
        return 0;
    }
    if (status == 0) {
        status = plan_answer(&s, "", lim, fmt, plan_solved("", &s, out), out);
    }
    api_ctx_free(&s.c);
    return status;
}

bool api_plan_numbers_finite(const api_request *req, const sync_plan *plan,
                             const sync_design *design) {
    api_buf head; /* the answer without its trajectory, for the count of non-finite numbers */
    api_buf_init(&head);
    api_request summary = *req;
    summary.samples = 0;
    api_encode_plan(&head, &summary, plan, design);
    bool finite = head.nonfinite == 0 && !head.failed;
    api_buf_free(&head);
    return finite && api_trajectory_finite(plan, req->samples);
}

static int plan_answer(plan_state *s, const char *prefix, const api_limits *lim, api_format fmt,
                       int status, api_buf *out) {
    const sync_design *design = s->has_design ? &s->design : NULL;
    api_answer_start start = api_answer_begin(out);
    if (status == 200 && fmt == API_FORMAT_JSON) {
        api_encode_plan(out, &s->req, &s->plan, design);
        status = api_answer_end(out, start, &s->c.arena, prefix, "a value of the trajectory");
    } else if (status == 200) { /* CSV or SVG, from the plan itself */
        if (!api_plan_numbers_finite(&s->req, &s->plan, design)) {
            api_problem_range(out, &s->c.arena, prefix, "a value of the trajectory");
            status = 422;
        } else {
            api_plan_view v = {.req = &s->req, .plan = &s->plan, .design = design};
            status = api_render_answer(api_render_plan(out, fmt, lim, &v), out, start.len, lim,
                                       "writing its answer");
        }
    }
    return status;
}

int api_plan_node(const cJSON *node, const char *prefix, const api_limits *lim, api_format fmt,
                  api_buf *out) {
    alignas(max_align_t) unsigned char first_chunk[4096]; /* a small plan's whole arena */
    plan_state s;
    api_ctx_init_buffer(&s.c, lim, prefix, first_chunk, sizeof first_chunk);
    int status = plan_decode(node, &s, out);
    if (status == 0 && s.req.cp.coupled) {
        status = api_plan_coupled(&s.c, &s.req, prefix, lim, fmt, out, NULL);
    } else if (status == 0) {
        status = plan_answer(&s, prefix, lim, fmt, plan_solved(prefix, &s, out), out);
    }
    api_ctx_free(&s.c);
    return status;
}

/* The problem document at doc was written by api_write_problem: its type comes first. */
void api_problem_type_of(const api_buf *doc, size_t start, char *type, size_t size) {
    static const char key[] = "{\"type\":\"";
    type[0] = '\0';
    if (doc->data == NULL || doc->len - start < sizeof key ||
        memcmp(doc->data + start, key, sizeof key - 1) != 0) {
        return;
    }
    const char *t = doc->data + start + sizeof key - 1;
    const char *end = memchr(t, '"', doc->len - start - (sizeof key - 1));
    size_t n = end != NULL ? (size_t)(end - t) : 0;
    n = n < size - 1 ? n : size - 1;
    memcpy(type, t, n);
    type[n] = '\0';
}

int api_plan_row(const cJSON *node, const char *prefix, const api_limits *lim, api_buf *scratch,
                 api_batch_row *row) {
    alignas(max_align_t) unsigned char first_chunk[4096];
    plan_state s;
    api_ctx_init_buffer(&s.c, lim, prefix, first_chunk, sizeof first_chunk);
    size_t start = scratch->len;
    int status = plan_decode(node, &s, scratch);
    if (status == 0 && s.req.cp.coupled) { /* its t_s; no comfort index in the coupled model */
        double t_s = NAN;
        status = api_plan_coupled(&s.c, &s.req, prefix, lim, API_FORMAT_JSON, scratch, &t_s);
        *row = (api_batch_row){.status = status,
                               .t_s = t_s,
                               .comfort_mean = NAN,
                               .comfort_max = NAN,
                               .rms_sleeve_ring = NAN,
                               .rms_ring_gear = NAN};
        if (status == 200) {
            scratch->len = start; /* the row keeps its figures, not the plan's JSON */
        } else {
            api_problem_type_of(scratch, start, row->type, sizeof row->type);
        }
        api_ctx_free(&s.c);
        return status;
    }
    if (status == 0) {
        status = plan_solved(prefix, &s, scratch);
    }
    const sync_design *design = s.has_design ? &s.design : NULL;
    if (status == 200 && !api_plan_numbers_finite(&s.req, &s.plan, design)) {
        api_problem_range(scratch, &s.c.arena, prefix, "a value of the trajectory");
        status = 422;
    }
    *row = (api_batch_row){.status = status};
    if (status == 200) {
        row->t_s = s.plan.t_s;
        row->comfort_mean = s.plan.comfort_mean;
        row->comfort_max = s.plan.comfort_max;
        row->rms_sleeve_ring = s.plan.torque_sr.rms;
        row->rms_ring_gear = s.plan.torque_rg.rms;
        row->has_residual = s.plan.has_residual;
        row->speed_residual = s.plan.speed_residual;
    } else {
        api_problem_type_of(scratch, start, row->type, sizeof row->type);
    }
    api_ctx_free(&s.c);
    return status;
}
