/* api_sweep.c - POST /v1/sweep: t_s over one or two axes, every point kept with its reason. */
#include "api_endpoints.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Why a point of the sweep has no t_s (or none: a t_s). Stable codes of the answer. */
typedef enum {
    POINT_OK,
    POINT_NO_ROOT,
    POINT_CONTROL_ABOVE_MAX,
    POINT_WORK_LIMIT,
    POINT_INVALID,
    POINT_OUT_OF_RANGE,
    POINT_TIME_BUDGET,
    POINT_CLASH,       /* a shift: it clashed before synchronizing */
    POINT_NOT_REACHED, /* a shift: the horizon came before its phase 3 */
    POINT_REASONS
} point_reason;

#define PLAN_REASONS (POINT_TIME_BUDGET + 1) /* the reasons a sweep of plans counts */

static const char *const reason_codes[POINT_REASONS] = {
    "ok",          "no_root", "control_above_max", "work_limit", "invalid", "out_of_range",
    "time_budget", "clash",   "not_reached"};

/* One point's explanation: where (index), and what made it invalid or refused. */
typedef struct {
    size_t i, j;
    point_reason reason;
    const char *pointer, *detail; /* arena */
} point_problem;

typedef struct {
    api_request_ctx *c;
    const sweep_axis *axes;
    size_t n_axes;
    double nominal[2];   /* the request's own values of the axes' members */
    point_problem *list; /* the first lim->max_problems */
    size_t count, cap;
} point_problems;

/* The pointer of value k of an axis: the member itself, or the axis for from/to/count. */
static void axis_value_pointer(api_buf *out, const sweep_axis *ax, size_t k) {
    api_buf_puts(out, ax->pointer);
    if (ax->has_values) {
        api_buf_printf(out, "/values/%zu", k);
    }
}

static void point_problem_add(point_problems *pp, size_t i, size_t j, point_reason reason,
                              const char *pointer, const char *detail) {
    size_t k = pp->count++;
    if (k >= pp->cap) {
        return;
    }
    api_arena *arena = &pp->c->arena;
    pp->list[k] = (point_problem){.i = i,
                                  .j = j,
                                  .reason = reason,
                                  .pointer = api_arena_strdup(arena, pointer, strlen(pointer)),
                                  .detail = api_arena_strdup(arena, detail, strlen(detail))};
}

/*
 * Names the sweep value(s) that made point (i, j) invalid: an axis whose value alone, with the
 * request's own value of the other axis, breaks the request; both when only together they do
 * (the first problem names the member, which may be neither axis's: r <= r1 is named on
 * gear_step whichever of the two was swept).
 */
static void blame(point_problems *pp, api_request *req, size_t i, size_t j) {
    api_request_ctx *c = pp->c;
    api_buf ptr, msg, first;
    api_buf_init(&ptr);
    api_buf_init(&msg);
    api_buf_init(&first);
    if (c->probs.cap > 0) {
        api_buf_printf(&first, "%s %s", c->probs.items[0].pointer, c->probs.items[0].detail);
    }
    size_t idx[2] = {i, j}, blamed = 0;
    bool alone[2] = {false, false};
    if (pp->n_axes == 2) {
        for (size_t a = 0; a < 2; a++) {
            double *other = c->dec.watch[1 - a].slot, kept = *other;
            *other = pp->nominal[1 - a];
            c->probs.count = 0;
            alone[a] = !api_revalidate(&c->dec, req, API_KIND_PLAN, false);
            *other = kept;
            blamed += alone[a];
        }
        c->probs.count = 0;
    }
    char num[API_DOUBLE_MAX];
    size_t which = 0;
    for (size_t a = 0; a < pp->n_axes; a++) {
        if (blamed == 1 && !alone[a]) {
            continue;
        }
        which = a;
        const sweep_axis *ax = &pp->axes[a];
        api_buf_puts(&msg, msg.len ? " and " : "");
        api_buf_printf(&msg, "value %zu of %s sets %s to ", idx[a], ax->pointer, ax->parameter);
        api_buf_put(&msg, num, api_format_double(ax->values[idx[a]], num));
    }
    if (pp->n_axes == 1 || blamed == 1) {
        axis_value_pointer(&ptr, &pp->axes[which], idx[which]);
    } else {
        api_buf_puts(&ptr, "/sweep");
    }
    api_buf_puts(&msg, ", and then ");
    api_buf_put(&msg, first.data ? first.data : "", first.len);
    if (ptr.failed || msg.failed || first.failed) {
        c->arena.failed = true;
    } else {
        point_problem_add(pp, i, j, POINT_INVALID, ptr.data, msg.data);
    }
    api_buf_free(&ptr);
    api_buf_free(&msg);
    api_buf_free(&first);
}

/* Whether the paper's model's shift force is negative before t_s (the cone cannot pull: the
 * point is invalid, named at the force). */
static bool force_negative(const api_request *req, double t_s, point_problems *pp, size_t i,
                           size_t j) {
    double least, at;
    bool approx = false;
    sync_control_least(&req->sys, t_s, &least, &at, &approx);
    if (!(least < 0.0)) {
        return false;
    }
    char detail[200], f[API_DOUBLE_MAX + 1], a[API_DOUBLE_MAX + 1];
    f[api_format_double(least / req->act.k, f)] = '\0';
    a[api_format_double(at, a)] = '\0';
    snprintf(detail, sizeof detail,
             "is %s N at t = %s s, below 0: the cone cannot pull (the paper's model; dynamics "
             "coupled opens the cone there)",
             f, a);
    point_problem_add(pp, i, j, POINT_INVALID, "/actuation/shift_force", detail);
    return true;
}

/* A shift's phase 3 t_s, or why it has none. */
static point_reason shift_point(api_request *req, api_shift_slot *slot, api_shift_point *pt,
                                double *t_s) {
    api_shift_point_solve(req, slot, NAN, pt);
    switch (pt->status) {
        case SYNC_OK:
            break;
        case SYNC_ERR_CONTROL_ABOVE_MAX:
            return POINT_CONTROL_ABOVE_MAX;
        case SYNC_ERR_RANGE:
            return POINT_OUT_OF_RANGE;
        default:
            return POINT_WORK_LIMIT; /* work or memory: no figure */
    }
    if (pt->has_sync) {
        *t_s = pt->t_s;
        return POINT_OK;
    }
    return pt->outcome == SYNC_SHIFT_CLASH                           ? POINT_CLASH
           : pt->shift_time >= req->opt.horizon && !pt->reached_dogs ? POINT_NOT_REACHED
                                                                     : POINT_NO_ROOT;
}

/* t_s of the request as it stands on worker w, or why not (a shift: its figures into *pt too,
 * with the worker's shift memory slot). */
static point_reason solve_point(api_study *s, api_study_worker *w, size_t i, size_t j,
                                point_problems *pp, double *t_s, api_shift_slot *slot,
                                api_shift_point *pt) {
    api_request *req = w->req;
    bool valid = api_study_revalidate(s, w);
    if (!valid) {
        blame(pp, req, i, j);
    }
    api_study_item_done(w); /* the next point starts clean, and its problems cost nothing */
    if (!valid) {
        return POINT_INVALID;
    }
    if (req->shift != NULL) {
        return shift_point(req, slot, pt, t_s);
    }
    double mean;
    sync_status st;
    if (req->cp.coupled) {
        sync_coupled m = api_coupled_model(req);
        st = sync_coupled_time(&m, req->opt.horizon, t_s);
        if (st == SYNC_ERR_NO_MEMORY) {
            w->c->arena.failed = true; /* answered 503 */
        }
    } else {
        st = sync_solve_time(&req->sys, req->opt.horizon, false, t_s, &mean);
    }
    switch (st) {
        case SYNC_OK:
            break;
        case SYNC_ERR_NO_ROOT:
            return POINT_NO_ROOT;
        case SYNC_ERR_WORK_LIMIT:
            return POINT_WORK_LIMIT;
        case SYNC_ERR_RANGE:
            return POINT_OUT_OF_RANGE;
        default:
            return POINT_INVALID;
    }
    if (req->act.present && !req->cp.coupled && force_negative(req, *t_s, pp, i, j)) {
        return POINT_INVALID;
    }
    if (req->opt.has_control_max) {
        double peak, at;
        bool approx = false;
        sync_control_peak(&req->sys, *t_s, &peak, &at, &approx);
        if (peak > req->opt.control_max) {
            char detail[160], a[API_DOUBLE_MAX + 1], p[API_DOUBLE_MAX + 1];
            a[api_format_double(at, a)] = '\0';
            p[api_format_double(peak, p)] = '\0';
            snprintf(detail, sizeof detail, "reaches %s N*m at t = %s s, above control_max", p, a);
            char ptr[64];
            point_problem_add(pp, i, j, POINT_CONTROL_ABOVE_MAX,
                              api_profile_pointer_at(ptr, sizeof ptr, "", req, SYNC_LOAD_CONTROL),
                              detail);
            return POINT_CONTROL_ABOVE_MAX;
        }
    }
    return POINT_OK;
}

static void encode_grid(api_buf *out, const double *t_s, const unsigned char *reason, size_t n0,
                        size_t n1, size_t n_axes, bool reasons) {
    api_buf_putc(out, '[');
    for (size_t i = 0; i < n0; i++) {
        if (i) {
            api_buf_putc(out, ',');
        }
        if (n_axes == 2) {
            api_buf_putc(out, '[');
        }
        for (size_t j = 0; j < n1; j++) {
            size_t k = i * n1 + j;
            if (j) {
                api_buf_putc(out, ',');
            }
            if (reason[k] == POINT_OK) {
                if (reasons) {
                    api_buf_puts(out, "null");
                } else {
                    api_buf_number(out, t_s[k]);
                }
            } else if (reasons) {
                api_buf_putc(out, '"');
                api_buf_puts(out, reason_codes[reason[k]]);
                api_buf_putc(out, '"');
            } else {
                api_buf_puts(out, "null");
            }
        }
        if (n_axes == 2) {
            api_buf_putc(out, ']');
        }
    }
    api_buf_putc(out, ']');
}

static void encode_sweep(api_buf *out, const sweep_axis *axes, size_t n_axes, const double *t_s,
                         const unsigned char *reason, const size_t counts[POINT_REASONS],
                         const point_problems *pp, const api_shift_point *shift) {
    size_t n0 = axes[0].count, n1 = n_axes == 2 ? axes[1].count : 1;
    api_buf_puts(out, "{\"axes\":[");
    for (size_t a = 0; a < n_axes; a++) {
        api_buf_puts(out, a ? ",{\"parameter\":" : "{\"parameter\":");
        api_buf_string(out, axes[a].parameter, strlen(axes[a].parameter));
        api_buf_puts(out, ",\"values\":[");
        for (size_t k = 0; k < axes[a].count; k++) {
            if (k) {
                api_buf_putc(out, ',');
            }
            api_buf_number(out, axes[a].values[k]);
        }
        api_buf_puts(out, "]}");
    }
    api_buf_puts(out, "],\"t_s\":");
    encode_grid(out, t_s, reason, n0, n1, n_axes, false);
    api_buf_puts(out, ",\"reasons\":");
    encode_grid(out, t_s, reason, n0, n1, n_axes, true);
    api_buf_puts(out, ",\"counts\":{");
    for (int r = 0; r < (shift ? POINT_REASONS : PLAN_REASONS); r++) {
        api_buf_printf(out, "%s\"%s\":%zu", r ? "," : "", reason_codes[r], counts[r]);
    }
    api_buf_printf(out, "},\"no_root\":%zu,\"point_problems\":[", counts[POINT_NO_ROOT]);
    size_t listed = pp->count < pp->cap ? pp->count : pp->cap;
    for (size_t k = 0; k < listed; k++) {
        const point_problem *q = &pp->list[k];
        api_buf_puts(out, k ? ",{\"index\":" : "{\"index\":");
        if (n_axes == 2) {
            api_buf_printf(out, "[%zu,%zu]", q->i, q->j);
        } else {
            api_buf_printf(out, "%zu", q->i);
        }
        api_buf_printf(out, ",\"reason\":\"%s\",\"pointer\":", reason_codes[q->reason]);
        api_buf_string(out, q->pointer, strlen(q->pointer));
        api_buf_puts(out, ",\"detail\":");
        api_buf_string(out, q->detail, strlen(q->detail));
        api_buf_putc(out, '}');
    }
    api_buf_putc(out, ']');
    if (pp->count > listed) {
        api_buf_printf(out, ",\"point_problems_omitted\":%zu", pp->count - listed);
    }
    if (shift != NULL) {
        api_encode_shift_points(out, shift, n0, n1, n_axes);
    }
    api_buf_putc(out, '}');
}

typedef struct {
    const sweep_axis *axes;
    size_t n_axes, n1;
    double *t_s;
    unsigned char *reason;
    point_problems *pp;     /* per worker: its first max_problems point problems, in index order */
    api_shift_point *shift; /* a sweep of shifts: each point's figures, else NULL */
    api_shift_slot *slots;  /* and each worker's shift memory */
} sweep_job;

static void sweep_point(api_study *s, api_study_worker *w, size_t k, bool out_of_time) {
    sweep_job *job = s->job;
    size_t i = k / job->n1, j = k % job->n1;
    *w->c->dec.watch[0].slot = job->axes[0].values[i];
    if (job->n_axes == 2) {
        *w->c->dec.watch[1].slot = job->axes[1].values[j];
    }
    point_problems *pp = w->data;
    api_shift_point *pt = job->shift ? &job->shift[k] : NULL;
    api_shift_slot *slot = job->slots ? &job->slots[w - s->workers] : NULL;
    if (pt != NULL) {
        *pt = (api_shift_point){.status = SYNC_ERR_INVALID};
    }
    job->reason[k] = out_of_time
                         ? POINT_TIME_BUDGET
                         : (unsigned char)solve_point(s, w, i, j, pp, &job->t_s[k], slot, pt);
}

static int by_index(const void *x, const void *y) {
    const point_problem *p = x, *q = y;
    return p->i != q->i ? (p->i > q->i) - (p->i < q->i) : (p->j > q->j) - (p->j < q->j);
}

/* A one-axis sweep of shifts as CSV, SVG (the figure of its peaks and times) or both. */
static api_render_status shift_sweep_form(api_buf *out, api_format fmt, const api_limits *lim,
                                          const api_sweep_view *v, const api_shift_point *shift) {
    if (fmt == API_FORMAT_BUNDLE) {
        API_RENDER_BUNDLE(out, api_svg_shift_sweep(&part, v, shift), api_csv_sweep(&part, lim, v));
    }
    return fmt == API_FORMAT_SVG ? api_svg_shift_sweep(out, v, shift)
                                 : api_render_sweep(out, fmt, lim, v);
}

/* A sweep as CSV or SVG, from its points: 422 where the JSON would hold a non-finite t_s (a
 * one-axis sweep of shifts: the figure of its peaks and times). */
static int render_sweep(const sweep_axis *axes, size_t n_axes, const double *t_s,
                        const unsigned char *reason, const api_shift_point *shift,
                        api_request_ctx *c, api_format fmt, api_buf *out, size_t start) {
    api_sweep_view v = {.n_axes = n_axes, .t_s = t_s, .reason = reason, .codes = reason_codes};
    size_t n = 1;
    for (size_t a = 0; a < n_axes; a++) {
        v.parameter[a] = axes[a].parameter;
        v.values[a] = axes[a].values;
        v.count[a] = axes[a].count;
        n *= axes[a].count;
    }
    for (size_t k = 0; k < n; k++) {
        if (reason[k] == POINT_OK && !isfinite(t_s[k])) {
            out->len = start; /* a bundle's JSON is dropped */
            out->nonfinite = 0;
            api_problem_range(out, &c->arena, "", "a number of the answer");
            return 422;
        }
    }
    api_render_status st = shift != NULL && n_axes == 1
                               ? shift_sweep_form(out, fmt, c->lim, &v, shift)
                               : api_render_sweep(out, fmt, c->lim, &v);
    return api_render_answer(st, out, start, c->lim, "writing its answer");
}

int api_sweep_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    api_watch watch[2] = {{NULL, NULL}, {NULL, NULL}};
    c.dec.watch = watch;
    static const char *const extra[] = {"sweep", "shift"};
    c.dec.extra = extra;
    c.dec.n_extra = 2;
    sweep_axis axes[2];
    memset(axes, 0, sizeof axes);
    size_t n_axes = 0;
    const cJSON *sw = cJSON_GetObjectItemCaseSensitive(root, "sweep");
    bool ok = true;
    if (sw == NULL) {
        api_problem_add(&c.probs, "/sweep", "is required");
        ok = false;
    } else {
        ok = api_sweep_axes(&c, root, sw, axes, &n_axes);
    }
    api_request req;
    bool decoded = api_decode_request(&c.dec, root, API_KIND_PLAN, &req);
    char where[2][24];
    for (size_t a = 0; a < n_axes; a++) {
        snprintf(where[a], sizeof where[a], "%s", axes[a].pointer);
    }
    ok = ok && api_study_bound(&c, where, "not samples or a flag");
    if (!ok || !decoded || c.probs.count > 0) {
        return api_ctx_refuse(&c, out);
    }
    size_t n0 = axes[0].count, n1 = n_axes == 2 ? axes[1].count : 1, n = n0 * n1;
    double *t_s = api_arena_alloc(&c.arena, n * sizeof *t_s);
    unsigned char *reason = api_arena_alloc(&c.arena, n);
    point_problems pp = {.c = &c, .axes = axes, .n_axes = n_axes, .cap = lim->max_problems};
    for (size_t a = 0; a < n_axes; a++) {
        pp.nominal[a] = *watch[a].slot;
    }
    sweep_job job = {.axes = axes, .n_axes = n_axes, .n1 = n1, .t_s = t_s, .reason = reason};
    /* share the points out: each worker its own copy of the request, every point its own slot */
    api_study study = {
        .c = &c, .req = &req, .root = root, .n = n, .job = &job, .item = sweep_point};
    bool ready = t_s != NULL && reason != NULL && api_study_begin(&study, 64);
    job.pp = ready ? api_arena_alloc(&c.arena, study.n_workers * sizeof *job.pp) : NULL;
    for (size_t w = 0; job.pp != NULL && w < study.n_workers; w++) {
        point_problems *wp = &job.pp[w];
        *wp = pp;
        wp->c = study.workers[w].c; /* its strings in the worker's own arena */
        wp->list = pp.cap ? api_arena_alloc(&c.arena, pp.cap * sizeof *wp->list) : NULL;
        study.workers[w].data = wp;
        ready &= pp.cap == 0 || wp->list != NULL;
    }
    if (ready && req.shift != NULL) { /* every point a whole shift */
        ready = api_shift_study_alloc(&c.arena, &req, n, study.n_workers, &job.shift, &job.slots);
    }
    if (!ready || job.pp == NULL) {
        api_study_end(&study);
        api_ctx_free(&c);
        return 503;
    }
    api_study_run(&study, 16);
    /* the first max_problems problems of the whole sweep are among each worker's first ones */
    size_t workers = study.n_workers, held = 0;
    for (size_t w = 0; w < workers; w++) {
        pp.count += job.pp[w].count;
        held += job.pp[w].count < job.pp[w].cap ? job.pp[w].count : job.pp[w].cap;
    }
    point_problem *merged = held ? api_arena_alloc(&c.arena, held * sizeof *merged) : NULL;
    if (held && merged == NULL) {
        c.arena.failed = true;
    } else {
        size_t m = 0;
        for (size_t w = 0; w < workers; w++) {
            size_t own = job.pp[w].count < job.pp[w].cap ? job.pp[w].count : job.pp[w].cap;
            if (own > 0) {
                memcpy(merged + m, job.pp[w].list, own * sizeof *merged);
                m += own;
            }
        }
        if (held > 1) {
            qsort(merged, held, sizeof *merged, by_index);
        }
        pp.list = merged;
        pp.cap = held < pp.cap ? held : pp.cap;
    }
    size_t counts[POINT_REASONS] = {0};
    for (size_t k = 0; k < n; k++) {
        SYNC_ASSERT(reason[k] < POINT_REASONS); /* every point was given its reason */
        counts[reason[k]]++;
    }
    size_t start = out->len;
    if (api_format_json(fmt)) {
        encode_sweep(out, axes, n_axes, t_s, reason, counts, &pp, job.shift);
    }
    api_study_end(&study); /* the workers' point problems are encoded: their memory may go */
    int status = c.arena.failed ? 503 : 200;
    if (status == 200 && api_format_rendered(fmt)) {
        status = render_sweep(axes, n_axes, t_s, reason, job.shift, &c, fmt, out, start);
    }
    api_ctx_free(&c);
    return status;
}
