/* api_service.c - the four endpoints: decode, solve, encode; and the problem documents. */
#include "api_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const char *const json_type = "application/json";
static const char *const problem_type = "application/problem+json";

api_limits api_limits_default(void) {
    return (api_limits){.max_samples = API_DEFAULT_MAX_SAMPLES,
                        .max_batch = API_DEFAULT_MAX_BATCH,
                        .max_sweep_points = API_DEFAULT_MAX_SWEEP_POINTS,
                        .max_table_points = API_DEFAULT_MAX_TABLE_POINTS,
                        .max_problems = API_DEFAULT_MAX_PROBLEMS,
                        .max_batch_samples = API_DEFAULT_MAX_BATCH_SAMPLES,
                        .max_request_seconds = API_DEFAULT_MAX_REQUEST_SECONDS};
}

bool api_endpoint_parse(const char *name, api_endpoint *out) {
    static const char *const names[] = {"plan", "pareto", "sweep", "batch"};
    for (int i = 0; i < 4; i++) {
        if (strcmp(name, names[i]) == 0) {
            *out = (api_endpoint)i;
            return true;
        }
    }
    return false;
}

const char *api_endpoint_name(api_endpoint ep) {
    switch (ep) {
        case API_PLAN:
            return "plan";
        case API_PARETO:
            return "pareto";
        case API_SWEEP:
            return "sweep";
        case API_BATCH:
            return "batch";
    }
    return "";
}

void api_response_free(api_response *resp) {
    if (resp != NULL) {
        api_buf_free(&resp->body);
    }
}

/* ---- Encoding -------------------------------------------------------------------------------- */

static void key(api_buf *b, const char *k) {
    api_buf_putc(b, '"');
    api_buf_puts(b, k);
    api_buf_put(b, "\":", 2);
}

static void num_member(api_buf *b, const char *k, double v, bool comma) {
    if (comma) {
        api_buf_putc(b, ',');
    }
    key(b, k);
    api_buf_number(b, v);
}

static void stats(api_buf *b, const char *k, const sync_stats *s) {
    key(b, k);
    api_buf_putc(b, '{');
    num_member(b, "mean", s->mean, false);
    num_member(b, "min", s->min, true);
    num_member(b, "max", s->max, true);
    num_member(b, "rms", s->rms, true);
    api_buf_putc(b, '}');
}

/* One column of the trajectory: a quantity at each of n evenly spaced instants of [0, t_s]. */
static void column(api_buf *b, const sync_plan *plan, const sync_combo *c, size_t n) {
    api_buf_reserve(b, n * 25 + 2);
    api_buf_putc(b, '[');
    for (size_t i = 0; i < n; i++) {
        double t = (i + 1 == n) ? plan->t_s : plan->t_s * (double)i / (double)(n - 1);
        if (i) {
            api_buf_putc(b, ',');
        }
        api_buf_number(b, c == NULL ? t : sync_combo_eval(plan->sys, c, t));
    }
    api_buf_putc(b, ']');
}

static void trajectory(api_buf *b, const sync_plan *plan, size_t n) {
    static const char *const bodies[] = {"sleeve", "ring", "gear"};
    api_buf_puts(b, ",\"trajectory\":{\"t\":");
    column(b, plan, NULL, n);
    api_buf_puts(b, ",\"angle\":{");
    for (int i = 0; i < 3; i++) {
        sync_combo c = sync_plan_combo(plan, (sync_quantity)(SYNC_Q_ANGLE_SLEEVE + i));
        api_buf_printf(b, "%s\"%s\":", i ? "," : "", bodies[i]);
        column(b, plan, &c, n);
    }
    api_buf_puts(b, "},\"speed\":{");
    for (int i = 0; i < 3; i++) {
        sync_combo c = sync_plan_combo(plan, (sync_quantity)(SYNC_Q_SPEED_SLEEVE + i));
        api_buf_printf(b, "%s\"%s\":", i ? "," : "", bodies[i]);
        column(b, plan, &c, n);
    }
    api_buf_puts(b, "},\"torque\":{\"sleeve_ring\":");
    column(b, plan, &plan->m_s, n);
    api_buf_puts(b, ",\"ring_gear\":");
    column(b, plan, &plan->m_r, n);
    api_buf_puts(b, "}}");
}

static void gradient(api_buf *b, const api_request *req, const sync_plan *plan) {
    sync_gradient_base g;
    api_buf_puts(b, ",\"gradient\":");
    if (sync_plan_gradient_base(plan, &g) != SYNC_OK) {
        api_buf_puts(b, "null");
        return;
    }
    api_buf_putc(b, '{');
    num_member(b, "/inertia/sleeve", g.inertia_sleeve, false);
    num_member(b, "/inertia/ring", g.inertia_ring, true);
    num_member(b, "/speed/omega", g.omega, true);
    num_member(b, "/speed/ring_ratio", g.ring_ratio, true);
    num_member(b, "/speed/gear_step", g.gear_step, true);
    const sync_profile *ps[3] = {&req->sys.vehicle, &req->sys.drag, &req->sys.control};
    api_buf ptr;
    api_buf_init(&ptr);
    for (int l = 0; l < 3; l++) {
        for (size_t t = 0; t < ps[l]->count; t++) {
            size_t n = sync_term_param_count(&ps[l]->terms[t]);
            double small[SYNC_POLY_MAX_DEGREE + 1];
            double *d = n <= SYNC_POLY_MAX_DEGREE + 1 ? small : malloc(n * sizeof *d);
            if (d == NULL) {
                b->failed = true;
                break;
            }
            sync_plan_gradient_term(plan, (sync_load)l, t, d);
            for (size_t k = 0; k < n; k++) {
                ptr.len = 0;
                api_term_param_pointer(&ptr, req, (sync_load)l, t, k);
                api_buf_putc(b, ',');
                api_buf_string(b, ptr.data ? ptr.data : "", ptr.len);
                api_buf_putc(b, ':');
                api_buf_number(b, d[k]);
            }
            if (d != small) {
                free(d);
            }
        }
    }
    api_buf_free(&ptr);
    api_buf_putc(b, '}');
}

static void warning(api_buf *b, bool *first, const char *code, const char *message) {
    api_buf_puts(b, *first ? "{\"code\":" : ",{\"code\":");
    *first = false;
    api_buf_string(b, code, strlen(code));
    api_buf_puts(b, ",\"message\":");
    api_buf_string(b, message, strlen(message));
    api_buf_putc(b, '}');
}

/* A number for a human-readable message: exact, and far cheaper than printf's %g. */
static void message_number(api_buf *m, double v) {
    char t[API_DOUBLE_MAX];
    api_buf_put(m, t, api_format_double(v, t));
}

static void warnings(api_buf *b, const sync_plan *p) {
    bool first = true;
    api_buf msg;
    api_buf_init(&msg);
    api_buf_puts(b, ",\"warnings\":[");
    const struct {
        unsigned bit;
        const char *name;
        double work, pmin, pmax;
    } ifs[2] = {
        {SYNC_WARN_SR_NOT_DISSIPATIVE, "sleeve_ring", p->work_sr, p->power_min_sr, p->power_max_sr},
        {SYNC_WARN_RG_NOT_DISSIPATIVE, "ring_gear", p->work_rg, p->power_min_rg, p->power_max_rg}};
    for (int i = 0; i < 2; i++) {
        if (p->warnings & ifs[i].bit) {
            msg.len = 0;
            api_buf_puts(&msg, ifs[i].name);
            api_buf_puts(&msg, ": friction work ");
            message_number(&msg, ifs[i].work);
            api_buf_puts(&msg, " J, power between ");
            message_number(&msg, ifs[i].pmin);
            api_buf_puts(&msg, " and ");
            message_number(&msg, ifs[i].pmax);
            api_buf_puts(&msg, " W; a friction interface cannot deliver energy, so this split is "
                               "not physical there");
            warning(b, &first, "interface_not_dissipative", msg.data ? msg.data : "");
        }
    }
    if (p->warnings & SYNC_WARN_TANGENT_ROOT) {
        msg.len = 0;
        api_buf_puts(&msg, "eq. (17) only touches its root at t_s (Q_c(t_s) = ");
        message_number(&msg, p->comfort_at_ts);
        api_buf_puts(&msg, " N*m): a small change in the loads can move t_s far, and its gradient "
                           "is undefined");
        warning(b, &first, "tangent_root", msg.data ? msg.data : "");
    }
    if (p->warnings & SYNC_WARN_NO_STATIC_ROOT) {
        warning(b, &first, "no_static_root",
                "without its harmonic terms the load never synchronizes within the horizon, "
                "so t_s_static is null");
    }
    if (p->warnings & SYNC_WARN_APPROXIMATE) {
        warning(b, &first, "approximate",
                "a min/max search or integral reached its work limit; statistics may be "
                "slightly inexact");
    }
    if (p->warnings & SYNC_WARN_CHECK_INCOMPLETE) {
        warning(b, &first, "check_incomplete",
                "the independent ODE check reached its step limit before t_s; "
                "check.speed_residual is null");
    }
    if (msg.failed) {
        b->failed = true;
    }
    api_buf_free(&msg);
    api_buf_putc(b, ']');
}

static const char *split_name(sync_split s) {
    return s == SYNC_SPLIT_CONSTANT  ? "constant"
           : s == SYNC_SPLIT_UNIFORM ? "uniform"
                                     : "gear_steady";
}

static void encode_plan(api_buf *b, const api_request *req, const sync_plan *p) {
    api_buf_putc(b, '{');
    num_member(b, "t_s", p->t_s, false);
    api_buf_puts(b, ",\"t_s_static\":");
    if (p->has_static) {
        api_buf_number(b, p->t_s_static);
    } else {
        api_buf_puts(b, "null");
    }
    num_member(b, "impulse", p->impulse, true);
    num_member(b, "speed_final", p->speed_final, true);
    api_buf_puts(b, ",\"split\":\"");
    api_buf_puts(b, split_name(p->split));
    api_buf_puts(b, "\",\"torques\":{");
    stats(b, "sleeve_ring", &p->torque_sr);
    api_buf_putc(b, ',');
    stats(b, "ring_gear", &p->torque_rg);
    api_buf_puts(b, "},\"comfort\":");
    api_buf_putc(b, '{');
    num_member(b, "mean", p->comfort_mean, false);
    num_member(b, "max", p->comfort_max, true);
    api_buf_puts(b, "},\"friction_work\":");
    api_buf_putc(b, '{');
    num_member(b, "sleeve_ring", p->work_sr, false);
    num_member(b, "ring_gear", p->work_rg, true);
    api_buf_puts(b, "},\"peak_friction_power\":");
    api_buf_putc(b, '{');
    num_member(b, "sleeve_ring", p->peak_power_sr, false);
    num_member(b, "ring_gear", p->peak_power_rg, true);
    api_buf_putc(b, '}');
    if (req->samples > 0) {
        trajectory(b, p, req->samples);
    }
    if (req->gradient) {
        gradient(b, req, p);
    }
    api_buf_puts(b, ",\"check\":{\"speed_residual\":");
    if (p->has_residual) {
        api_buf_number(b, p->speed_residual);
    } else {
        api_buf_puts(b, "null");
    }
    api_buf_putc(b, '}');
    warnings(b, p);
    api_buf_putc(b, '}');
}

/* ---- Problems -------------------------------------------------------------------------------- */

static void invalid(api_buf *out, const api_problems *probs) {
    char detail[64];
    snprintf(detail, sizeof detail, "%zu problem%s in the request", probs->count,
             probs->count == 1 ? "" : "s");
    api_write_problem(out, 422, "/problems/invalid-request", "Invalid request", detail, probs,
                      NULL);
}

static void no_root(api_buf *out, double horizon, double mean_net) {
    char detail[320], extra[160], h[API_DOUBLE_MAX + 1], m[API_DOUBLE_MAX + 1];
    h[api_format_double(horizon, h)] = '\0';
    m[api_format_double(mean_net, m)] = '\0';
    snprintf(detail, sizeof detail,
             "eq. (17) has no root in (0, %s] s: the mean net torque M_F - M_v - M_d over the "
             "horizon is %.6g N*m%s",
             h, mean_net,
             mean_net > 0 ? "; synchronization would take longer than the horizon"
                          : "; the control torque must exceed vehicle + drag on average");
    snprintf(extra, sizeof extra, "\"horizon\":%s,\"mean_net_torque\":%s", h, m);
    api_write_problem(out, 422, "/problems/no-synchronization",
                      "No synchronization within the horizon", detail, NULL, extra);
}

static void work_limit(api_buf *out) {
    char detail[256];
    snprintf(detail, sizeof detail,
             "the search for t_s needed more than %d steps: the loads vary fast compared with "
             "their mean over a long horizon; shorten the horizon or smooth the loads",
             SYNC_ROOT_MAX_STEPS);
    api_write_problem(out, 422, "/problems/work-limit", "Work limit reached", detail, NULL, NULL);
}

static void control_above(api_buf *out, api_arena *arena, const char *prefix, double peak,
                          double at, double max) {
    api_problems probs;
    api_problems_init(&probs, arena, 1);
    char ptr[512];
    snprintf(ptr, sizeof ptr, "%s/loads/control", prefix);
    api_problem_add(&probs, ptr, "reaches %.17g N*m at t = %.17g s, above control_max = %.17g N*m",
                    peak, at, max);
    api_write_problem(out, 422, "/problems/control-above-max", "Control torque above control_max",
                      "the control torque exceeds control_max before synchronization", &probs,
                      NULL);
}

/* ---- Time budget of sweeps and batches --------------------------------------------------------
 */

static double monotonic_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Whether a request that started at `start` has used up the time its limits allow. */
static bool over_budget(const api_limits *lim, double start) {
    return lim->max_request_seconds > 0.0 && monotonic_s() - start > lim->max_request_seconds;
}

static void budget_problem(api_buf *out, const api_limits *lim, size_t done, size_t total,
                           const char *what) {
    char detail[256];
    snprintf(detail, sizeof detail,
             "the request took more than its %g s (max-request-seconds) after %zu of %zu %s; "
             "split it into smaller requests",
             lim->max_request_seconds, done, total, what);
    api_write_problem(out, 422, "/problems/work-limit", "Work limit reached", detail, NULL, NULL);
}

/* ---- Endpoints ------------------------------------------------------------------------------- */

typedef struct {
    const api_limits *lim;
    api_arena arena;
    api_problems probs;
    api_decoder dec;
} request_ctx;

static void ctx_init(request_ctx *c, const api_limits *lim, const char *prefix) {
    c->lim = lim;
    api_arena_init(&c->arena);
    api_problems_init(&c->probs, &c->arena, lim->max_problems);
    c->dec = (api_decoder){.arena = &c->arena, .problems = &c->probs, .limits = lim};
    api_buf_init(&c->dec.path);
    api_buf_puts(&c->dec.path, prefix);
    api_buf_reserve(&c->dec.path, 1);
}

static void ctx_free(request_ctx *c) {
    api_buf_free(&c->dec.path);
    api_arena_free(&c->arena);
}

/* Solves one plan object; writes the plan or its problem to out; returns the status. */
static int plan_node(const cJSON *node, const char *prefix, const api_limits *lim, api_buf *out) {
    request_ctx c;
    ctx_init(&c, lim, prefix);
    api_request req;
    int status = 422;
    if (!api_decode_request(&c.dec, node, API_KIND_PLAN, &req)) {
        if (c.arena.failed) {
            status = 503;
        } else {
            invalid(out, &c.probs);
        }
        ctx_free(&c);
        return status;
    }
    sync_plan plan;
    double mean_net = 0.0;
    sync_status st = sync_plan_solve(&req.sys, &req.opt, &plan, &mean_net);
    switch (st) {
        case SYNC_OK:
            encode_plan(out, &req, &plan);
            status = 200;
            break;
        case SYNC_ERR_NO_ROOT:
            no_root(out, req.opt.horizon, mean_net);
            break;
        case SYNC_ERR_WORK_LIMIT:
            work_limit(out);
            break;
        case SYNC_ERR_CONTROL_ABOVE_MAX:
            control_above(out, &c.arena, prefix, plan.control_peak, plan.control_peak_time,
                          req.opt.control_max);
            break;
        default: /* validated above: cannot happen, but never 500 */
            api_write_problem(out, 422, "/problems/invalid-request", "Invalid request",
                              sync_status_name(st), NULL, NULL);
            break;
    }
    ctx_free(&c);
    return status;
}

static int pareto(const cJSON *root, const api_limits *lim, api_buf *out) {
    request_ctx c;
    ctx_init(&c, lim, "");
    api_request req;
    if (!api_decode_request(&c.dec, root, API_KIND_PARETO, &req)) {
        int status = c.arena.failed ? 503 : 422;
        if (status == 422) {
            invalid(out, &c.probs);
        }
        ctx_free(&c);
        return status;
    }
    sync_pareto p;
    sync_pareto_solve(&req.sys, req.control_max, req.time_weight, &p);
    api_buf_puts(out, "{\"admissible\":{");
    num_member(out, "min_exclusive", p.load, false);
    num_member(out, "max", p.control_max, true);
    api_buf_putc(out, '}');
    num_member(out, "t_s_min", p.t_s_min, true);
    api_buf_puts(out, ",\"paper_optimum\":");
    api_buf_putc(out, '{');
    num_member(out, "control", p.paper_control, false);
    num_member(out, "t_s", p.paper_t_s, true);
    num_member(out, "comfort", p.paper_comfort, true);
    api_buf_printf(out, ",\"admissible\":%s}", p.paper_admissible ? "true" : "false");
    api_buf_puts(out, ",\"optimum\":");
    api_buf_putc(out, '{');
    num_member(out, "control", p.optimum_control, false);
    num_member(out, "t_s", p.optimum_t_s, true);
    num_member(out, "comfort", p.optimum_comfort, true);
    api_buf_printf(out, ",\"on_bound\":%s", p.on_bound ? "true" : "false");
    num_member(out, "time_weight", p.time_weight, true);
    api_buf_puts(out, "},\"front\":{");
    static const char *const cols[] = {"control", "t_s", "comfort"};
    for (int col = 0; col < 3; col++) {
        api_buf_printf(out, "%s\"%s\":[", col ? "," : "", cols[col]);
        for (size_t k = 0; k < req.points; k++) {
            double v[3];
            sync_pareto_front_point(&p, k, req.points, &v[0], &v[1], &v[2]);
            if (k) {
                api_buf_putc(out, ',');
            }
            api_buf_number(out, v[col]);
        }
        api_buf_putc(out, ']');
    }
    api_buf_puts(out, "}}");
    ctx_free(&c);
    return 200;
}

/* ---- Sweep ----------------------------------------------------------------------------------- */

typedef struct {
    const char *parameter;
    double *values; /* arena */
    size_t count;
    char pointer[16]; /* of the axis in the request: "/sweep" or "/sweep/1" */
} sweep_axis;

static bool sweep_axes(request_ctx *c, const cJSON *root, const cJSON *sweep, sweep_axis *axes,
                       size_t *n_axes) {
    api_decoder *d = &c->dec;
    *n_axes = 0;
    const cJSON *items[2] = {NULL, NULL};
    bool array = cJSON_IsArray(sweep);
    if (array) {
        int n = cJSON_GetArraySize(sweep);
        if (n < 1 || n > 2) {
            api_problem_add(d->problems, "/sweep", "must have one or two axes");
            return false;
        }
        items[0] = cJSON_GetArrayItem(sweep, 0);
        items[1] = n == 2 ? cJSON_GetArrayItem(sweep, 1) : NULL;
        *n_axes = (size_t)n;
    } else if (cJSON_IsObject(sweep)) {
        items[0] = sweep;
        *n_axes = 1;
    } else {
        api_problem_add(d->problems, "/sweep", "must be an axis object or an array of one or two");
        return false;
    }
    bool ok = true;
    for (size_t a = 0; a < *n_axes; a++) {
        sweep_axis *ax = &axes[a];
        snprintf(ax->pointer, sizeof ax->pointer, array ? "/sweep/%zu" : "/sweep", a);
        const cJSON *it = items[a];
        if (!cJSON_IsObject(it)) {
            api_problem_add(d->problems, ax->pointer, "must be an axis object");
            ok = false;
            continue;
        }
        char p[64];
        const cJSON *param = NULL, *values = NULL, *from = NULL, *to = NULL, *count = NULL;
        const cJSON *m;
        cJSON_ArrayForEach(m, it) {
            const char *name = m->string;
            const cJSON **slot = strcmp(name, "parameter") == 0 ? &param
                                 : strcmp(name, "values") == 0  ? &values
                                 : strcmp(name, "from") == 0    ? &from
                                 : strcmp(name, "to") == 0      ? &to
                                 : strcmp(name, "count") == 0   ? &count
                                                                : NULL;
            api_buf path;
            api_buf_init(&path);
            api_buf_puts(&path, ax->pointer);
            api_path_push_key(&path, name);
            if (slot == NULL) {
                api_problem_add(d->problems, path.data,
                                "unknown member (expected one of: parameter, values, from, to, "
                                "count)");
                ok = false;
            } else if (*slot != NULL) {
                api_problem_add(d->problems, path.data, "duplicate member");
                ok = false;
            } else {
                *slot = m;
            }
            api_buf_free(&path);
        }
        snprintf(p, sizeof p, "%s/parameter", ax->pointer);
        if (!cJSON_IsString(param)) {
            api_problem_add(d->problems, p, param ? "must be a string" : "is required");
            ok = false;
        } else {
            const char *why = NULL;
            const cJSON *target = api_pointer_resolve(root, param->valuestring, &why);
            if (strncmp(param->valuestring, "/sweep", 6) == 0 &&
                (param->valuestring[6] == '\0' || param->valuestring[6] == '/')) {
                api_problem_add(d->problems, p, "cannot point into the sweep itself");
                ok = false;
            } else if (target == NULL) {
                api_problem_add(d->problems, p, "%s", why);
                ok = false;
            } else if (!cJSON_IsNumber(target)) {
                api_problem_add(d->problems, p, "must point to a number of this request");
                ok = false;
            } else {
                ax->parameter = param->valuestring;
                d->watch[a].node = target;
                d->n_watch = a + 1;
            }
        }
        if (values != NULL && (from || to || count)) {
            api_problem_add(d->problems, ax->pointer,
                            "must have either values or from, to and count, not both");
            ok = false;
            continue;
        }
        if (values != NULL) {
            if (!cJSON_IsArray(values) || cJSON_GetArraySize(values) < 1) {
                snprintf(p, sizeof p, "%s/values", ax->pointer);
                api_problem_add(d->problems, p, "must be a non-empty array of numbers");
                ok = false;
                continue;
            }
            size_t n = (size_t)cJSON_GetArraySize(values);
            if (n > c->lim->max_sweep_points) {
                snprintf(p, sizeof p, "%s/values", ax->pointer);
                api_problem_add(d->problems, p, "must have at most %zu values (max-sweep-points)",
                                c->lim->max_sweep_points);
                ok = false;
                continue;
            }
            ax->values = api_arena_alloc(&c->arena, n * sizeof *ax->values);
            if (ax->values == NULL) {
                return false;
            }
            size_t i = 0;
            const cJSON *v;
            cJSON_ArrayForEach(v, values) {
                if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble)) {
                    snprintf(p, sizeof p, "%s/values/%zu", ax->pointer, i);
                    api_problem_add(d->problems, p, "must be a finite number");
                    ok = false;
                } else {
                    ax->values[i] = v->valuedouble;
                }
                i++;
            }
            ax->count = n;
            continue;
        }
        const cJSON *ends[3] = {from, to, count};
        const char *names[3] = {"from", "to", "count"};
        bool have = true;
        for (int k = 0; k < 3; k++) {
            snprintf(p, sizeof p, "%s/%s", ax->pointer, names[k]);
            if (ends[k] == NULL) {
                api_problem_add(d->problems, p, "is required (or give values)");
                have = false;
            } else if (!cJSON_IsNumber(ends[k]) || !isfinite(ends[k]->valuedouble)) {
                api_problem_add(d->problems, p, "must be a finite number");
                have = false;
            }
        }
        if (!have) {
            ok = false;
            continue;
        }
        double cnt = count->valuedouble;
        if (cnt != floor(cnt) || cnt < 1 || cnt > (double)c->lim->max_sweep_points) {
            snprintf(p, sizeof p, "%s/count", ax->pointer);
            api_problem_add(d->problems, p, "must be an integer from 1 to %zu (max-sweep-points)",
                            c->lim->max_sweep_points);
            ok = false;
            continue;
        }
        size_t n = (size_t)cnt;
        ax->values = api_arena_alloc(&c->arena, n * sizeof *ax->values);
        if (ax->values == NULL) {
            return false;
        }
        double a0 = from->valuedouble, a1 = to->valuedouble;
        for (size_t i = 0; i < n; i++) {
            ax->values[i] =
                n == 1 ? a0 : (i + 1 == n ? a1 : a0 + (a1 - a0) * (double)i / (double)(n - 1));
        }
        ax->count = n;
    }
    if (ok && *n_axes == 2 && d->watch[0].node == d->watch[1].node) {
        api_problem_add(d->problems, "/sweep/1/parameter", "must differ from the first axis");
        ok = false;
    }
    if (ok && *n_axes == 2 && axes[0].count * axes[1].count > c->lim->max_sweep_points) {
        api_problem_add(d->problems, "/sweep", "has %zu points, more than %zu (max-sweep-points)",
                        axes[0].count * axes[1].count, c->lim->max_sweep_points);
        ok = false;
    }
    return ok;
}

/* Whether p points into one of the request's table arrays (a sweep then re-prepares them). */
static bool in_table(const api_request *req, const double *p) {
    const sync_profile *ps[3] = {&req->sys.vehicle, &req->sys.drag, &req->sys.control};
    for (int l = 0; l < 3; l++) {
        for (size_t i = 0; i < ps[l]->count; i++) {
            const sync_term *t = &ps[l]->terms[i];
            if (t->kind == SYNC_TERM_TABLE &&
                ((p >= t->u.table.t && p < t->u.table.t + t->u.table.n) ||
                 (p >= t->u.table.value && p < t->u.table.value + t->u.table.n_value))) {
                return true;
            }
        }
    }
    return false;
}

static int sweep(const cJSON *root, const api_limits *lim, api_buf *out) {
    request_ctx c;
    ctx_init(&c, lim, "");
    api_watch watch[2] = {{NULL, NULL}, {NULL, NULL}};
    c.dec.watch = watch;
    c.dec.allow_sweep = true;
    sweep_axis axes[2];
    memset(axes, 0, sizeof axes);
    size_t n_axes = 0;
    const cJSON *sw = cJSON_GetObjectItemCaseSensitive(root, "sweep");
    bool ok = true;
    if (sw == NULL) {
        api_problem_add(&c.probs, "/sweep", "is required");
        ok = false;
    } else {
        ok = sweep_axes(&c, root, sw, axes, &n_axes);
    }
    api_request req;
    bool decoded = api_decode_request(&c.dec, root, API_KIND_PLAN, &req);
    for (size_t a = 0; ok && a < n_axes; a++) {
        if (watch[a].slot == NULL) {
            char p[64];
            snprintf(p, sizeof p, "%s/parameter", axes[a].pointer);
            api_problem_add(&c.probs, p,
                            "must point to a number t_s depends on (not samples or a flag)");
            ok = false;
        }
    }
    if (!ok || !decoded || c.probs.count > 0) {
        int status = c.arena.failed ? 503 : 422;
        if (status == 422) {
            invalid(out, &c.probs);
        }
        ctx_free(&c);
        return status;
    }
    bool prepare = in_table(&req, watch[0].slot) || (n_axes == 2 && in_table(&req, watch[1].slot));
    size_t n0 = axes[0].count, n1 = n_axes == 2 ? axes[1].count : 1;
    double started = monotonic_s();
    api_buf ts;
    api_buf_init(&ts);
    size_t nulls = 0;
    int status = 200;
    for (size_t i = 0; i < n0 && status == 200; i++) {
        *watch[0].slot = axes[0].values[i];
        if (n_axes == 2) {
            api_buf_puts(&ts, i ? ",[" : "[");
        } else if (i) {
            api_buf_putc(&ts, ',');
        }
        for (size_t j = 0; j < n1; j++) {
            if (over_budget(lim, started)) {
                budget_problem(out, lim, i * n1 + j, n0 * n1, "points");
                status = 422;
                break;
            }
            if (n_axes == 2) {
                *watch[1].slot = axes[1].values[j];
            }
            size_t before = c.probs.count;
            if (!api_revalidate(&c.dec, &req, API_KIND_PLAN, prepare)) {
                /* name the sweep value that made the request invalid */
                api_problems probs;
                api_problems_init(&probs, &c.arena, 1);
                char p[64];
                size_t a = n_axes == 2 ? 1 : 0, k = n_axes == 2 ? j : i;
                snprintf(p, sizeof p, "%s/values/%zu", axes[a].pointer, k);
                const api_problem_item *first = &c.probs.items[before < c.probs.cap ? before : 0];
                api_problem_add(&probs, p, "sets %s to %.17g, and then %s %s", axes[a].parameter,
                                axes[a].values[k], first->pointer, first->detail);
                invalid(out, &probs);
                status = 422;
                break;
            }
            double t_s, mean;
            sync_status st = sync_solve_time(&req.sys, req.opt.horizon, false, &t_s, &mean);
            if (st == SYNC_OK && req.opt.has_control_max) {
                double peak, at;
                bool approx = false;
                sync_control_peak(&req.sys, t_s, &peak, &at, &approx);
                if (peak > req.opt.control_max) {
                    control_above(out, &c.arena, "", peak, at, req.opt.control_max);
                    status = 422;
                    break;
                }
            }
            if (j) {
                api_buf_putc(&ts, ',');
            }
            if (st == SYNC_OK) {
                api_buf_number(&ts, t_s);
            } else if (st == SYNC_ERR_NO_ROOT) {
                api_buf_puts(&ts, "null");
                nulls++;
            } else {
                work_limit(out);
                status = 422;
                break;
            }
        }
        if (n_axes == 2) {
            api_buf_putc(&ts, ']');
        }
    }
    if (status == 200) {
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
        api_buf_puts(out, "],\"t_s\":[");
        api_buf_put(out, ts.data, ts.len);
        api_buf_printf(out, "],\"no_root\":%zu}", nulls);
        if (ts.failed) {
            status = 503;
        }
    }
    api_buf_free(&ts);
    ctx_free(&c);
    return status;
}

/* ---- Batch ----------------------------------------------------------------------------------- */

static size_t plan_samples(const cJSON *plan) {
    const cJSON *s =
        cJSON_IsObject(plan) ? cJSON_GetObjectItemCaseSensitive(plan, "samples") : NULL;
    if (s == NULL) {
        return 101;
    }
    if (!cJSON_IsNumber(s) || !(s->valuedouble >= 0) || s->valuedouble > 1e15) {
        return 0; /* refused by the plan's own decoding */
    }
    return (size_t)s->valuedouble;
}

static int batch(const cJSON *root, const api_limits *lim, api_buf *out) {
    request_ctx c;
    ctx_init(&c, lim, "");
    const cJSON *plans = NULL, *m;
    cJSON_ArrayForEach(m, root) {
        if (strcmp(m->string, "plans") != 0) {
            api_buf path;
            api_buf_init(&path);
            api_path_push_key(&path, m->string);
            api_problem_add(&c.probs, path.data, "unknown member (expected one of: plans)");
            api_buf_free(&path);
        } else if (plans != NULL) {
            api_problem_add(&c.probs, "/plans", "duplicate member");
        } else {
            plans = m;
        }
    }
    if (plans == NULL) {
        api_problem_add(&c.probs, "/plans", "is required");
    } else if (!cJSON_IsArray(plans)) {
        api_problem_add(&c.probs, "/plans", "must be an array of plan requests");
    } else if ((size_t)cJSON_GetArraySize(plans) > lim->max_batch) {
        api_problem_add(&c.probs, "/plans", "must have at most %zu plans (max-batch)",
                        lim->max_batch);
    } else {
        size_t total = 0;
        cJSON_ArrayForEach(m, plans) {
            total += plan_samples(m);
        }
        if (total > lim->max_batch_samples) {
            api_problem_add(&c.probs, "/plans",
                            "asks for %zu trajectory samples in all, more than %zu: ask for fewer "
                            "samples per plan",
                            total, lim->max_batch_samples);
        }
    }
    if (c.probs.count > 0) {
        invalid(out, &c.probs);
        ctx_free(&c);
        return 422;
    }
    api_buf_puts(out, "{\"results\":[");
    size_t i = 0, total = (size_t)cJSON_GetArraySize(plans);
    char prefix[32];
    int status = 200;
    double started = monotonic_s();
    cJSON_ArrayForEach(m, plans) {
        snprintf(prefix, sizeof prefix, "/plans/%zu", i);
        api_buf_puts(out, i ? ",{\"status\":" : "{\"status\":");
        if (over_budget(lim, started)) { /* the plans solved so far are kept */
            api_buf_puts(out, "422,\"error\":");
            budget_problem(out, lim, i, total, "plans");
            api_buf_putc(out, '}');
            i++;
            continue;
        }
        size_t at = out->len;
        api_buf_puts(out, "200,\"plan\":");
        int st = plan_node(m, prefix, lim, out);
        if (st == 503) {
            status = 503;
            break;
        }
        if (st != 200) { /* rewrite the head: status and member name */
            api_buf tail;
            api_buf_init(&tail);
            size_t head = strlen("200,\"plan\":");
            api_buf_put(&tail, out->data + at + head, out->len - at - head);
            out->len = at;
            api_buf_printf(out, "%d,\"error\":", st);
            api_buf_put(out, tail.data, tail.len);
            status = tail.failed ? 503 : status;
            api_buf_free(&tail);
        }
        api_buf_putc(out, '}');
        i++;
    }
    api_buf_puts(out, "]}");
    ctx_free(&c);
    return status;
}

/* ---- Entry ----------------------------------------------------------------------------------- */

static void out_of_memory(api_response *resp) {
    api_buf_free(&resp->body);
    resp->status = 503;
    resp->content_type = problem_type;
    api_write_problem(&resp->body, 503, "/problems/out-of-memory", "Out of memory",
                      "the server ran out of memory for this request; try again or ask for less",
                      NULL, NULL);
    api_buf_putc(&resp->body, '\n');
}

void api_problem_response(api_response *resp, int status, const char *type, const char *title,
                          const char *detail) {
    api_buf_init(&resp->body);
    resp->status = status;
    resp->content_type = problem_type;
    api_write_problem(&resp->body, status, type, title, detail, NULL, NULL);
    api_buf_putc(&resp->body, '\n');
}

void api_handle(api_endpoint ep, const char *body, size_t len, const api_limits *lim,
                api_response *resp) {
    api_limits defaults = api_limits_default();
    if (lim == NULL) {
        lim = &defaults;
    }
    api_buf_init(&resp->body);
    api_syntax_error err;
    if (!api_json_check(body, len, &err)) {
        char detail[160];
        snprintf(detail, sizeof detail, "%s at byte %zu", err.message, err.offset);
        if (err.too_deep) {
            api_problems probs;
            api_arena arena;
            api_arena_init(&arena);
            api_problems_init(&probs, &arena, 1);
            api_problem_add(&probs, "", "%s", detail);
            resp->status = 422;
            resp->content_type = problem_type;
            invalid(&resp->body, &probs);
            api_buf_putc(&resp->body, '\n');
            api_arena_free(&arena);
        } else {
            resp->status = 400;
            resp->content_type = problem_type;
            api_write_problem(&resp->body, 400, "/problems/malformed-json", "Malformed JSON",
                              detail, NULL, NULL);
            api_buf_putc(&resp->body, '\n');
        }
        if (resp->body.failed) {
            out_of_memory(resp);
        }
        return;
    }
    cJSON *root = cJSON_ParseWithLength(body, len);
    if (root == NULL) {
        out_of_memory(resp);
        return;
    }
    if (!cJSON_IsObject(root)) {
        resp->status = 400;
        resp->content_type = problem_type;
        api_write_problem(&resp->body, 400, "/problems/malformed-json", "Malformed JSON",
                          "the body must be one JSON object", NULL, NULL);
        api_buf_putc(&resp->body, '\n');
        cJSON_Delete(root);
        return;
    }
    int status = 200;
    switch (ep) {
        case API_PLAN:
            status = plan_node(root, "", lim, &resp->body);
            break;
        case API_PARETO:
            status = pareto(root, lim, &resp->body);
            break;
        case API_SWEEP:
            status = sweep(root, lim, &resp->body);
            break;
        case API_BATCH:
            status = batch(root, lim, &resp->body);
            break;
    }
    cJSON_Delete(root);
    if (status == 503 || resp->body.failed) {
        out_of_memory(resp);
        return;
    }
    api_buf_putc(&resp->body, '\n');
    resp->status = status;
    resp->content_type = status == 200 ? json_type : problem_type;
}
