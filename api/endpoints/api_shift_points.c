/* api_shift_points.c - a whole shift as one point of a sweep or one sample of a tolerance study. */
#include "api_endpoints.h"

#include <math.h>
#include <string.h>

bool api_shift_slot_alloc(api_arena *a, const api_request *req, api_shift_slot *s) {
    s->work_len = sync_shift_work_size(&req->sys, &req->shift->spec);
    s->result = api_arena_alloc(a, sizeof *s->result);
    s->work = api_arena_alloc(a, s->work_len * sizeof *s->work);
    return s->result != NULL && s->work != NULL;
}

bool api_shift_study_alloc(api_arena *a, const api_request *req, size_t n, size_t workers,
                           api_shift_point **pts, api_shift_slot **slots) {
    *pts = api_arena_alloc(a, (n ? n : 1) * sizeof **pts);
    *slots = api_arena_alloc(a, workers * sizeof **slots);
    bool ok = *pts != NULL && *slots != NULL;
    for (size_t w = 0; w < workers && ok; w++) {
        ok = api_shift_slot_alloc(a, req, &(*slots)[w]);
    }
    return ok;
}

sync_status api_shift_run(const api_request *req, const sync_shift_spec *spec, api_shift_slot *s,
                          sync_shift_trace *tr) {
    return sync_shift_solve(&req->sys, &req->act.a, &req->opt, spec, s->work, s->work_len, tr,
                            s->result);
}

/* The figures of one solved shift into p (the peaks of the worst position so far kept). */
static void take(const sync_shift_result *r, api_shift_point *p) {
    p->status = SYNC_OK;
    p->outcome = (unsigned char)r->outcome;
    p->shift_time = r->shift_time;
    p->has_sync = r->has_plan;
    p->t_s = r->has_plan ? r->plan.t_s : (double)NAN;
    p->sync_peak = r->has_plan ? r->sync_peak : (double)NAN;
    p->reached_dogs = r->phase[SYNC_PHASE_SECOND_BUMP].reached;
    p->bump_peak = p->reached_dogs ? r->bump_peak : (double)NAN;
    p->contact = r->bump_contact;
    p->stall = (r->warnings & SYNC_SHIFT_WARN_STALL) != 0;
    p->bump_high = (r->warnings & SYNC_SHIFT_WARN_BUMP_HIGH) != 0;
}

void api_shift_point_solve(const api_request *req, api_shift_slot *s, double position,
                           api_shift_point *p) {
    sync_shift_spec spec = req->shift->spec;
    *p = (api_shift_point){
        .t_s = NAN, .sync_peak = NAN, .bump_peak = NAN, .bump_probability = NAN, .shift_time = NAN};
    if (!req->shift->distribution || isfinite(position)) { /* one shift */
        if (isfinite(position)) {
            spec.dog_position = position;
        }
        p->status = api_shift_run(req, &spec, s, NULL);
        if (p->status == SYNC_OK) {
            take(s->result, p);
        }
        return;
    }
    /* the uniform distribution at this point: every position, the highest bump shown */
    size_t n = req->shift->distribution_samples, touched = 0, reached = 0;
    bool any = false;
    for (size_t k = 0; k < n; k++) {
        spec.dog_position = spec.dog_pitch * ((double)k + 0.5) / (double)n;
        sync_status st = api_shift_run(req, &spec, s, NULL);
        if (st != SYNC_OK) {
            p->status = st;
            return;
        }
        const sync_shift_result *r = s->result;
        bool dogs = r->phase[SYNC_PHASE_SECOND_BUMP].reached;
        reached += dogs;
        touched += dogs && r->bump_contact;
        double peak = dogs ? r->bump_peak : -HUGE_VAL;
        if (!any || (r->bump_contact && !p->contact) ||
            (r->bump_contact == p->contact && peak > p->bump_peak)) {
            take(r, p);
            any = true;
        }
    }
    p->bump_probability = reached > 0 ? (double)touched / (double)reached : (double)NAN;
}

static const char *const outcome_names[3] = {"engaged", "clash", "not_engaged"};

/* An array (rows of n1 for two axes) of one figure of the points, null where it has none. */
static void grid(api_buf *out, const api_shift_point *pts, size_t n0, size_t n1, size_t n_axes,
                 int which) {
    api_buf_putc(out, '[');
    for (size_t i = 0; i < n0; i++) {
        api_buf_puts(out, i ? "," : "");
        api_buf_puts(out, n_axes == 2 ? "[" : "");
        for (size_t j = 0; j < n1; j++) {
            const api_shift_point *p = &pts[i * n1 + j];
            api_buf_puts(out, j ? "," : "");
            if (p->status != SYNC_OK) {
                api_buf_puts(out, "null");
                continue;
            }
            double v = which == 0   ? p->shift_time
                       : which == 1 ? p->sync_peak
                       : which == 2 ? p->bump_peak
                                    : p->bump_probability;
            if (which == 4) {
                api_buf_printf(out, "\"%s\"", outcome_names[p->outcome % 3]);
            } else if (which == 5) {
                api_buf_puts(out, p->reached_dogs ? (p->contact ? "true" : "false") : "null");
            } else if (isfinite(v)) {
                api_buf_number(out, v);
            } else {
                api_buf_puts(out, "null");
            }
        }
        api_buf_puts(out, n_axes == 2 ? "]" : "");
    }
    api_buf_putc(out, ']');
}

void api_encode_shift_points(api_buf *out, const api_shift_point *pts, size_t n0, size_t n1,
                             size_t n_axes) {
    static const char *const keys[6] = {"shift_time",       "sync_force_peak",
                                        "second_bump_peak", "bump_probability",
                                        "outcome",          "second_bump_contact"};
    api_buf_puts(out, ",\"shift\":{");
    for (int k = 0; k < 6; k++) {
        api_buf_printf(out, "%s\"%s\":", k ? "," : "", keys[k]);
        grid(out, pts, n0, n1, n_axes, k);
    }
    api_buf_putc(out, '}');
}

/* x of each point with it (has(p)) into scratch; how many. */
static size_t gather(const api_shift_point *pts, size_t n, int which, double *scratch) {
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        const api_shift_point *p = &pts[i];
        if (p->status != SYNC_OK) {
            continue;
        }
        double v = which == 0 ? p->shift_time : which == 1 ? p->sync_peak : p->bump_peak;
        if ((which != 2 || p->contact) && isfinite(v)) {
            scratch[m++] = v;
        }
    }
    return m;
}

void api_shift_study_report(api_buf *out, const api_shift_point *pts, size_t n, double *scratch) {
    api_encode_summary(out, "shift_time", scratch, gather(pts, n, 0, scratch));
    api_encode_summary(out, "sync_force_peak", scratch, gather(pts, n, 1, scratch));
    api_encode_summary(out, "second_bump_peak", scratch, gather(pts, n, 2, scratch));
    size_t reached = 0, touched = 0;
    for (size_t i = 0; i < n; i++) {
        reached += pts[i].status == SYNC_OK && pts[i].reached_dogs;
        touched += pts[i].status == SYNC_OK && pts[i].reached_dogs && pts[i].contact;
    }
    api_buf_puts(out, ",\"bump_probability\":");
    if (reached > 0) {
        api_buf_number(out, (double)touched / (double)reached);
    } else {
        api_buf_puts(out, "null");
    }
}

void api_shift_study_samples(api_buf *out, const api_shift_point *pts, size_t n) {
    static const char *const keys[2] = {",\"shift_time\":[", ",\"second_bump_peak\":["};
    for (int k = 0; k < 2; k++) {
        api_buf_puts(out, keys[k]);
        for (size_t i = 0; i < n; i++) {
            const api_shift_point *p = &pts[i];
            double v = k == 0 ? p->shift_time : p->bump_peak;
            api_buf_puts(out, i ? "," : "");
            if (p->status == SYNC_OK && isfinite(v) && (k == 0 || p->reached_dogs)) {
                api_buf_number(out, v);
            } else {
                api_buf_puts(out, "null");
            }
        }
        api_buf_putc(out, ']');
    }
}

int api_shift_nominal(api_arena *a, const api_request *req, api_buf *out, api_shift_point *p,
                      double *t_s) {
    api_shift_slot slot;
    if (!api_shift_slot_alloc(a, req, &slot)) {
        return 503;
    }
    api_shift_point_solve(req, &slot, NAN, p);
    if (p->status == SYNC_ERR_NO_MEMORY) {
        return 503;
    }
    if (p->status != SYNC_OK) {
        api_problem_range(out, a, "", "the nominal shift (or its work limit)");
        return 422;
    }
    *t_s = p->has_sync ? p->t_s : (double)NAN;
    return 0;
}
