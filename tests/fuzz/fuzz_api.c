/* fuzz_api.c - libFuzzer harness: decode, solve and encode one request to FUZZ_ENDPOINT, then
 * check what the answer promises (shape, status) and what it means (the semantic oracle), and
 * what its CSV and SVG forms must be (render_oracle.c). */
#include "../../api/api.h"
#include "../../api/json/api_json.h"
#include "../../api/request/api_request.h"
#include "render_oracle.h"

#include <cjson/cJSON.h>
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef FUZZ_ENDPOINT
#define FUZZ_ENDPOINT API_PLAN
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Smaller limits than the server's, so that time goes into finding bugs, not printing. */
static api_limits fuzz_limits(void) {
    api_limits l = api_limits_default();
    l.max_samples = 2000;
    l.max_batch = 16;
    l.max_sweep_points = 200;
    l.max_table_points = 2000;
    l.max_batch_samples = 4000;
    l.max_tolerance_samples = 200;
    return l;
}

#define SCAN_POINTS 512 /* the fine scan of [0, t_s) for a skipped earlier root */

static void fail_oracle(const char *what, double a, double b) {
    fprintf(stderr, "oracle: %s (%.17g, %.17g)\n", what, a, b);
    abort();
}

/* No null anywhere in n except as the value of one of the keys listed (NULL-terminated), and
 * (when arrays_may_hold_null) as an element of an array. */
static void no_stray_null(const cJSON *n, const char *const *allowed, bool arrays_may_hold_null,
                          bool in_array) {
    if (cJSON_IsNull(n)) {
        if (in_array && arrays_may_hold_null) {
            return;
        }
        for (size_t i = 0; allowed[i] != NULL; i++) {
            if (n->string != NULL && strcmp(n->string, allowed[i]) == 0) {
                return;
            }
        }
        fprintf(stderr, "oracle: null at %s\n", n->string ? n->string : "(array element)");
        abort();
    }
    if (cJSON_IsNumber(n) && !isfinite(n->valuedouble)) {
        fail_oracle("a non-finite number", n->valuedouble, 0);
    }
    const cJSON *c;
    cJSON_ArrayForEach(c, n) {
        no_stray_null(c, allowed, arrays_may_hold_null, cJSON_IsArray(n));
    }
}

/* G(t) = integral of M_F - M_v - M_d over [0, t] - impulse (eq. 17) from the terms' closed-form
 * integrals, with the magnitude of what it sums (for its rounding error). */
static double g_of(const sync_system *s, double t, double *magnitude) {
    const sync_profile *ps[3] = {&s->control, &s->vehicle, &s->drag};
    double impulse = s->omega * (s->inertia_sleeve * (s->gear_step - 1.0) +
                                 s->inertia_ring * (s->gear_step - s->ring_ratio));
    double g = -impulse, m = impulse;
    for (int l = 0; l < 3; l++) {
        for (size_t i = 0; i < ps[l]->count; i++) {
            double v, i1;
            sync_term_eval(&ps[l]->terms[i], t, &v, &i1, NULL);
            g += l == 0 ? i1 : -i1;
            m += fabs(i1) + fabs(v) * t;
        }
    }
    *magnitude = m;
    return g;
}

/* The array at a dotted path of a plan ("trajectory.slip"), or NULL. */
static const cJSON *path_of(const cJSON *n, const char *a, const char *b, const char *c) {
    n = cJSON_GetObjectItemCaseSensitive(n, a);
    n = b ? cJSON_GetObjectItemCaseSensitive(n, b) : n;
    return c ? cJSON_GetObjectItemCaseSensitive(n, c) : n;
}

/* What a coupled plan promises: t_s in (0, horizon], the slip positive before it and zero at it,
 * the cone never pulling, mu never negative, heat never negative, momentum kept to the loads'
 * impulse. */
static void check_coupled_plan(const cJSON *plan, const api_request *req) {
    static const char *const nullable[] = {"gradient", NULL};
    no_stray_null(plan, nullable, false, false);
    const sync_system *s = &req->sys;
    double t_s = cJSON_GetObjectItemCaseSensitive(plan, "t_s")->valuedouble;
    if (!(t_s >= DBL_MIN && t_s <= req->opt.horizon)) {
        fail_oracle("coupled: t_s outside (0, horizon]", t_s, req->opt.horizon);
    }
    double w3 = s->gear_step * s->omega, tol = 1e-6 * w3;
    double work = path_of(plan, "actuation", "thermal", "friction_work")->valuedouble;
    if (work < -1e-9 * s->inertia_gear * w3 * w3) {
        fail_oracle("coupled: negative heat", work, 0);
    }
    double mres = path_of(plan, "check", "momentum_residual", NULL)->valuedouble;
    if (!(mres <= 1e-6)) {
        fail_oracle("coupled: momentum not kept to the loads' impulse", mres, 1e-6);
    }
    const cJSON *slip = path_of(plan, "trajectory", "slip", NULL);
    const cJSON *mc = path_of(plan, "trajectory", "torque", "ring_gear");
    const cJSON *mu = path_of(plan, "trajectory", "friction", NULL), *x;
    int n = cJSON_GetArraySize(slip), i = 0;
    cJSON_ArrayForEach(x, slip) {
        if ((i + 1 < n && x->valuedouble < -tol) || (i + 1 == n && fabs(x->valuedouble) > tol)) {
            fail_oracle("coupled: the slip is not positive before t_s and zero at it",
                        x->valuedouble, (double)i);
        }
        i++;
    }
    cJSON_ArrayForEach(x, mc) {
        if (x->valuedouble < 0.0) {
            fail_oracle("coupled: the cone pulls", x->valuedouble, 0);
        }
    }
    cJSON_ArrayForEach(x, mu) {
        if (x->valuedouble < 0.0) {
            fail_oracle("coupled: negative friction", x->valuedouble, 0);
        }
    }
}

/* The oracle for one plan answer of a request that decodes to req. */
static void check_plan(const cJSON *plan, const api_request *req) {
    if (req->cp.coupled) {
        check_coupled_plan(plan, req);
        return;
    }
    /* the members the contract makes nullable (safety_min: a self-locking chamfer) */
    static const char *const nullable[] = {"t_s_static", "speed_residual", "gradient", "safety_min",
                                           NULL};
    no_stray_null(plan, nullable, false, false);
    const sync_system *s = &req->sys;
    double t_s = cJSON_GetObjectItemCaseSensitive(plan, "t_s")->valuedouble;
    if (!(t_s >= DBL_MIN && t_s <= req->opt.horizon)) {
        fail_oracle("t_s outside (0, horizon]", t_s, req->opt.horizon);
    }
    double speed_final = cJSON_GetObjectItemCaseSensitive(plan, "speed_final")->valuedouble;
    if (speed_final != s->gear_step * s->omega) {
        fail_oracle("speed_final is not r*omega", speed_final, s->gear_step * s->omega);
    }
    double m, g = g_of(s, t_s, &m), tol = 256.0 * DBL_EPSILON * m;
    if (fabs(g) > tol) {
        fail_oracle("|G(t_s)| beyond rounding", g, tol);
    }
    for (int k = 0; k < SCAN_POINTS; k++) {
        double t = t_s * (double)k / SCAN_POINTS, mk, gk = g_of(s, t, &mk);
        if (gk > 256.0 * DBL_EPSILON * mk) {
            fail_oracle("G >= 0 before t_s: an earlier root was skipped", t, gk);
        }
    }
    const cJSON *tr = cJSON_GetObjectItemCaseSensitive(plan, "trajectory");
    if (tr != NULL) {
        static const char *const bodies[] = {"sleeve", "ring", "gear"};
        const cJSON *sp = cJSON_GetObjectItemCaseSensitive(tr, "speed");
        for (int b = 0; b < 3; b++) {
            const cJSON *col = cJSON_GetObjectItemCaseSensitive(sp, bodies[b]);
            double last = cJSON_GetArrayItem(col, cJSON_GetArraySize(col) - 1)->valuedouble;
            /* eqs. (14)-(16): every body ends at r*omega; the closed forms cancel terms of the
             * size of omega and of (integral of the loads)/J */
            double scale =
                speed_final + m / fmin(s->inertia_sleeve, fmin(s->inertia_ring, s->inertia_gear));
            if (fabs(last - speed_final) > 1e-9 * scale) {
                fail_oracle("a final speed is not r*omega", last, speed_final);
            }
        }
    }
}

static bool decode(const cJSON *node, const char *prefix, const api_limits *lim, api_kind kind,
                   api_request_ctx *c, api_request *req) {
    static const char *const extra[] = {"target", "tolerances", "method", "count", "seed"};
    api_ctx_init(c, lim, prefix);
    /* the endpoint's own members are not the plan's */
    c->dec.extra = FUZZ_ENDPOINT == API_INVERSE ? extra : extra + 1;
    c->dec.n_extra = FUZZ_ENDPOINT == API_INVERSE ? 1 : FUZZ_ENDPOINT == API_TOLERANCE ? 4 : 0;
    api_watch none[16];
    memset(none, 0, sizeof none);
    c->dec.watch = none;
    c->dec.n_watch = 0;
    bool ok = api_decode_request(&c->dec, node, kind, req);
    c->dec.watch = NULL;
    return ok;
}

static void oracle_plan(const cJSON *answer, const cJSON *request, const char *prefix,
                        const api_limits *lim) {
    api_request_ctx c;
    api_request req;
    if (!decode(request, prefix, lim, API_KIND_PLAN, &c, &req)) {
        fail_oracle("a 200 for a request that does not decode", 0, 0);
    }
    check_plan(answer, &req);
    api_ctx_free(&c);
}

static void oracle_sweep(const cJSON *answer, const cJSON *request, const api_limits *lim) {
    static const char *const none[] = {NULL};
    const cJSON *ts = cJSON_GetObjectItemCaseSensitive(answer, "t_s");
    const cJSON *reasons = cJSON_GetObjectItemCaseSensitive(answer, "reasons");
    no_stray_null(cJSON_GetObjectItemCaseSensitive(answer, "axes"), none, false, false);
    no_stray_null(cJSON_GetObjectItemCaseSensitive(answer, "counts"), none, false, false);
    double horizon = 60.0;
    const cJSON *h = cJSON_GetObjectItemCaseSensitive(request, "horizon");
    if (cJSON_IsNumber(h)) {
        horizon = h->valuedouble;
    }
    const cJSON *sw = cJSON_GetObjectItemCaseSensitive(request, "sweep");
    bool swept_horizon = false; /* a swept horizon changes the bound point by point */
    const cJSON *ax, *axes = cJSON_IsArray(sw) ? sw : NULL;
    cJSON_ArrayForEach(ax, axes) {
        const cJSON *p = cJSON_GetObjectItemCaseSensitive(ax, "parameter");
        swept_horizon |= cJSON_IsString(p) && strcmp(p->valuestring, "/horizon") == 0;
    }
    const cJSON *p = cJSON_IsObject(sw) ? cJSON_GetObjectItemCaseSensitive(sw, "parameter") : NULL;
    swept_horizon |= cJSON_IsString(p) && strcmp(p->valuestring, "/horizon") == 0;
    double points = 0, ok = 0;
    const cJSON *row, *rrow = reasons ? reasons->child : NULL;
    cJSON_ArrayForEach(row, ts) {
        const cJSON *cells = cJSON_IsArray(row) ? row->child : row;
        const cJSON *rcells = cJSON_IsArray(rrow) ? rrow->child : rrow;
        for (; cells != NULL; cells = cJSON_IsArray(row) ? cells->next : NULL) {
            points++;
            if (cJSON_IsNumber(cells)) {
                ok++;
                if (!(cells->valuedouble >= DBL_MIN) ||
                    (!swept_horizon && cells->valuedouble > horizon)) {
                    fail_oracle("a sweep t_s outside (0, horizon]", cells->valuedouble, horizon);
                }
                if (!cJSON_IsNull(rcells)) {
                    fail_oracle("a t_s with a reason", cells->valuedouble, 0);
                }
            } else if (!cJSON_IsString(rcells)) {
                fail_oracle("a null t_s without a reason", points, 0);
            }
            rcells = rcells ? rcells->next : NULL;
        }
        rrow = rrow ? rrow->next : NULL;
    }
    double counted = 0;
    const cJSON *cnt;
    cJSON_ArrayForEach(cnt, cJSON_GetObjectItemCaseSensitive(answer, "counts")) {
        counted += cnt->valuedouble;
    }
    if (counted != points ||
        cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(answer, "counts"), "ok")
                ->valuedouble != ok) {
        fail_oracle("counts do not add up to the points", counted, points);
    }
    (void)lim;
}

static void oracle_pareto(const cJSON *answer) {
    static const char *const none[] = {NULL};
    no_stray_null(answer, none, false, false);
    const cJSON *tmin = cJSON_GetObjectItemCaseSensitive(answer, "t_s_min");
    const cJSON *opt = cJSON_GetObjectItemCaseSensitive(answer, "optimum");
    double t_opt = cJSON_GetObjectItemCaseSensitive(opt, "t_s")->valuedouble;
    if (!(tmin->valuedouble >= DBL_MIN) || t_opt < tmin->valuedouble * (1.0 - 1e-12)) {
        fail_oracle("pareto: t_s_min not positive or above the optimum's t_s", tmin->valuedouble,
                    t_opt);
    }
}

static void oracle_batch(const cJSON *answer, const cJSON *request, const api_limits *lim) {
    const cJSON *plans = cJSON_GetObjectItemCaseSensitive(request, "plans");
    const cJSON *res, *req = plans ? plans->child : NULL;
    size_t i = 0;
    cJSON_ArrayForEach(res, cJSON_GetObjectItemCaseSensitive(answer, "results")) {
        const cJSON *st = cJSON_GetObjectItemCaseSensitive(res, "status");
        if (st->valueint == 200) {
            char prefix[32];
            snprintf(prefix, sizeof prefix, "/plans/%zu", i);
            oracle_plan(cJSON_GetObjectItemCaseSensitive(res, "plan"), req, prefix, lim);
        }
        req = req ? req->next : NULL;
        i++;
    }
}

/* A 200 of /v1/inverse: the plan at k* is a plan of the scaled request, and synchronizes by the
 * target. */
static void oracle_inverse(const cJSON *answer, const cJSON *request, const api_limits *lim) {
    double k = cJSON_GetObjectItemCaseSensitive(answer, "scale")->valuedouble;
    double t_s = cJSON_GetObjectItemCaseSensitive(answer, "t_s")->valuedouble;
    double target =
        cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(answer, "target"), "t_s")
            ->valuedouble;
    if (!(k >= 0.0) || !(t_s <= target * (1.0 + 1e-9))) {
        fail_oracle("inverse: a negative scale, or t_s after the target", k, t_s);
    }
    api_request_ctx c;
    api_request req;
    if (!decode(request, "", lim, API_KIND_PLAN, &c, &req)) {
        fail_oracle("a 200 for a request that does not decode", 0, 0);
    }
    api_scale_control(&req, k);
    for (size_t i = 0; i < req.sys.control.count; i++) {
        sync_term_prepare((sync_term *)&req.sys.control.terms[i]);
    }
    req.opt.horizon = req.cp.coupled ? target : req.opt.horizon; /* its plan's horizon */
    check_plan(cJSON_GetObjectItemCaseSensitive(answer, "plan"), &req);
    api_ctx_free(&c);
}

/* A 200 of /v1/tolerance: summaries ordered and counted, every sample inside its summary. */
static void oracle_tolerance(const cJSON *answer) {
    static const char *const nullable[] = {"energy_per_area", "safety_min", "derivative", "share",
                                           /* a study of shifts */
                                           "t_s", "linear", "shift_time", "sync_force_peak",
                                           "second_bump_peak", "bump_probability", NULL};
    /* samples.t_s holds null for each failed sample; nothing else holds null */
    cJSON *copy = cJSON_Duplicate(answer, true);
    cJSON_DeleteItemFromObjectCaseSensitive(copy, "samples");
    if (cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(copy, "t_s"))) {
        cJSON_DeleteItemFromObjectCaseSensitive(copy, "t_s"); /* no sample synchronized */
    }
    no_stray_null(copy, nullable, false, false);
    cJSON_Delete(copy);
    const cJSON *ts = cJSON_GetObjectItemCaseSensitive(answer, "t_s");
    const cJSON *samples = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(answer, "samples"), "t_s");
    double count = cJSON_GetObjectItemCaseSensitive(answer, "count")->valuedouble, with = 0;
    const cJSON *x;
    cJSON_ArrayForEach(x, samples) {
        with += cJSON_IsNumber(x);
    }
    if ((double)cJSON_GetArraySize(samples) != count) {
        fail_oracle("tolerance: samples.t_s is not one per sample", count, 0);
    }
    if (cJSON_IsNull(ts)) {
        if (with != 0) {
            fail_oracle("tolerance: t_s null with solved samples", with, 0);
        }
        return;
    }
    const char *order[] = {"p1", "p5", "p50", "p95", "p99"};
    const cJSON *pc = cJSON_GetObjectItemCaseSensitive(ts, "percentiles");
    double prev = cJSON_GetObjectItemCaseSensitive(ts, "min")->valuedouble;
    double max = cJSON_GetObjectItemCaseSensitive(ts, "max")->valuedouble;
    for (int i = 0; i < 5; i++) {
        double v = cJSON_GetObjectItemCaseSensitive(pc, order[i])->valuedouble;
        if (v < prev) {
            fail_oracle("tolerance: percentiles out of order", prev, v);
        }
        prev = v;
    }
    if (max < prev) {
        fail_oracle("tolerance: max below p99", max, prev);
    }
    double binned = 0;
    cJSON_ArrayForEach(x, cJSON_GetObjectItemCaseSensitive(
                              cJSON_GetObjectItemCaseSensitive(ts, "histogram"), "counts")) {
        binned += x->valuedouble;
    }
    if (binned != with || cJSON_GetObjectItemCaseSensitive(ts, "samples")->valuedouble != with) {
        fail_oracle("tolerance: histogram or samples do not count the solved samples", binned,
                    with);
    }
    double lo = cJSON_GetObjectItemCaseSensitive(ts, "min")->valuedouble;
    cJSON_ArrayForEach(x, samples) {
        if (cJSON_IsNumber(x) && (x->valuedouble < lo || x->valuedouble > max)) {
            fail_oracle("tolerance: a sample outside [min, max]", x->valuedouble, lo);
        }
    }
}

#include "oracle_gearbox.h"
#include "oracle_optimize.h"
#include "oracle_shift.h"
/*
 * The CSV and SVG forms of a request answered 200 in JSON: 200 too (or 503), they end, they are
 * no larger than a bound of the JSON answer (a renderer that loops or grows without end is
 * stopped by libFuzzer's -timeout or by this bound), every CSV record has the header's fields,
 * and the SVG is well-formed XML with finite coordinates.
 */
static void check_forms(const uint8_t *data, size_t size, const api_limits *lim, size_t json_len) {
    static const api_format forms[2] = {API_FORMAT_CSV, API_FORMAT_SVG};
    for (int f = 0; f < 2; f++) {
        api_response r;
        api_handle_format(FUZZ_ENDPOINT, forms[f], (const char *)data, size, lim, &r);
        const char *name = f ? "SVG" : "CSV", *why = NULL;
        size_t at = 0;
        if (r.status != 200 && r.status != 503) {
            fprintf(stderr, "oracle: %s answered %d where JSON answered 200\n", name, r.status);
            abort();
        }
        if (r.status == 200) {
            if (r.body.len > 8 * json_len + 65536) {
                fprintf(stderr, "oracle: %s of %zu bytes for a JSON answer of %zu\n", name,
                        r.body.len, json_len);
                abort();
            }
            bool ok = f ? oracle_svg(r.body.data, r.body.len, &why, &at)
                        : oracle_csv(r.body.data, r.body.len, &why, &at);
            if (!ok) {
                size_t from = at > 80 ? at - 80 : 0;
                fprintf(stderr, "oracle: %s: %s at byte %zu: ...%.160s\n", name, why, at,
                        r.body.data + from);
                abort();
            }
        }
        api_response_free(&r);
    }
}

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerInitialize(int *argc, char ***argv) {
    (void)argc;
    (void)argv;
    api_init(); /* the server's allocation path */
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    api_limits lim = fuzz_limits();
    api_response r;
    api_handle(FUZZ_ENDPOINT, (const char *)data, size, &lim, &r);
    /* what the service promises of every answer */
    if (r.status != 200 && r.status != 400 && r.status != 422 && r.status != 503) {
        fprintf(stderr, "status %d\n", r.status);
        abort();
    }
    if (r.body.len == 0 || r.body.data[r.body.len - 1] != '\n') {
        abort();
    }
    cJSON *doc = cJSON_ParseWithLength(r.body.data, r.body.len);
    if (doc == NULL || !cJSON_IsObject(doc)) {
        fprintf(stderr, "not JSON: %.200s\n", r.body.data);
        abort();
    }
    if (r.status != 200) {
        const cJSON *st = cJSON_GetObjectItemCaseSensitive(doc, "status");
        if (!cJSON_IsNumber(st) || st->valueint != r.status ||
            !cJSON_IsString(cJSON_GetObjectItemCaseSensitive(doc, "type"))) {
            abort();
        }
    } else { /* what a 200 means */
        cJSON *request = cJSON_ParseWithLength((const char *)data, size);
        if (request == NULL) {
            abort(); /* a 200 for a body that is not JSON */
        }
        switch (FUZZ_ENDPOINT) {
            case API_PLAN:
                oracle_plan(doc, request, "", &lim);
                break;
            case API_SWEEP:
                oracle_sweep(doc, request, &lim);
                break;
            case API_PARETO:
                oracle_pareto(doc);
                break;
            case API_BATCH:
                oracle_batch(doc, request, &lim);
                break;
            case API_INVERSE:
                oracle_inverse(doc, request, &lim);
                break;
            case API_TOLERANCE:
                oracle_tolerance(doc);
                break;
            case API_GEARBOX:
                oracle_gearbox(doc, request, &lim);
                break;
            case API_SHIFT:
                oracle_shift(doc, request, &lim);
                break;
            case API_OPTIMIZE:
                oracle_optimize(doc);
                break;
        }
        cJSON_Delete(request);
        check_forms(data, size, &lim, r.body.len);
    }
    cJSON_Delete(doc);
    api_response_free(&r);
    return 0;
}
