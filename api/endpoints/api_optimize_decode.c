/* api_optimize_decode.c - the optimize member: variables, objective, constraints, every pointer. */
#include "api_optimize.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define FIGURE_NAMES API_OPT_FIGURE_NAMES

static bool decode_variable(api_request_ctx *c, const cJSON *root, const cJSON *v, size_t i,
                            api_opt_spec *s) {
    api_decoder *d = &c->dec;
    static const char *const names[] = {"parameter", "min", "max", "integer"};
    const cJSON *f[4];
    char base[40];
    snprintf(base, sizeof base, "/optimize/variables/%zu", i);
    size_t saved = d->path.len, before = d->problems->count;
    api_buf_puts(&d->path, base);
    api_opt_variable *x = &s->var[i];
    if (api_decode_members(d, v, NULL, names, 4, f)) {
        api_decode_number(d, f[1], "min", &x->lower, true, 0.0);
        api_decode_number(d, f[2], "max", &x->upper, true, 0.0);
        if (f[3] != NULL && !cJSON_IsBool(f[3])) {
            api_decode_type_problem(d, "integer", f[3], "true or false");
        }
        x->integer = cJSON_IsTrue(f[3]);
        if (d->problems->count == before) {
            if (x->integer && !(x->lower == floor(x->lower) && x->upper == floor(x->upper))) {
                api_decode_problem_at(d, x->lower == floor(x->lower) ? "max" : "min",
                                      "must be an integer for an integer variable");
            } else if (!(x->lower < x->upper) && !(x->integer && x->lower == x->upper)) {
                api_decode_problem_at(d, "max", "must be greater than min");
            }
        }
        x->parameter =
            api_study_bind(d, root, f[0], i, "/optimize", "cannot point into the optimize member",
                           "is already a variable");
    }
    api_path_pop(&d->path, saved);
    return d->problems->count == before;
}

static bool decode_objective(api_request_ctx *c, const cJSON *o, api_opt_spec *s) {
    api_decoder *d = &c->dec;
    static const char *const names[] = {"minimize", "target", "points"};
    const cJSON *f[3];
    size_t saved = d->path.len, before = d->problems->count;
    if (o == NULL) {
        api_problem_add(d->problems, "/optimize/objective",
                        "is required ({\"minimize\": figure, \"target\": {\"t_s\": s}})");
        return false;
    }
    api_buf_puts(&d->path, "/optimize");
    if (api_decode_members(d, o, "objective", names, 3, f)) {
        api_path_push_key(&d->path, "objective");
        if (cJSON_IsArray(f[0])) {
            api_opt_decode_front(d, f[0], f[2], s);
        } else if (!cJSON_IsString(f[0]) || !sync_figure_parse(f[0]->valuestring, &s->objective)) {
            api_decode_problem_at(d, "minimize",
                                  f[0] ? "must be one of " FIGURE_NAMES
                                         " or an array of two of them (a Pareto front)"
                                       : "is required (a figure: " FIGURE_NAMES ")");
        } else if (f[2] != NULL) {
            api_decode_problem_at(d, "points", "is for two objectives (a Pareto front) only");
        }
        if (f[1] != NULL) {
            static const char *const tnames[] = {"t_s"};
            const cJSON *t[1];
            if (api_decode_members(d, f[1], "target", tnames, 1, t)) {
                api_path_push_key(&d->path, "target");
                api_decode_number(d, t[0], "t_s", &s->target, true, 0.0);
                s->has_target = true;
            }
        }
    }
    api_path_pop(&d->path, saved);
    bool ok = d->problems->count == before;
    bool force = s->objective == SYNC_FIGURE_SHIFT_FORCE ||
                 (s->has_second && s->second == SYNC_FIGURE_SHIFT_FORCE);
    bool time = s->objective == SYNC_FIGURE_T_S || (s->has_second && s->second == SYNC_FIGURE_T_S);
    if (ok && force && !s->has_target) {
        api_problem_add(d->problems, "/optimize/objective/target",
                        "is required with shift_force: the least shift force for a target t_s "
                        "({\"t_s\": s}); without one the force is the request's own");
        ok = false;
    }
    if (ok && time && s->has_target) {
        api_problem_add(d->problems, "/optimize/objective/target",
                        "must be left out with t_s: the least t_s is sought at the request's "
                        "shift force");
        ok = false;
    }
    return ok;
}

static bool decode_constraint(api_request_ctx *c, const cJSON *k, size_t i, api_opt_spec *s) {
    api_decoder *d = &c->dec;
    static const char *const names[] = {"figure", "min", "max"};
    const cJSON *f[3];
    api_opt_constraint *x = &s->con[s->m];
    snprintf(x->given_at, sizeof x->given_at, "/optimize/constraints/%zu", i);
    size_t saved = d->path.len, before = d->problems->count;
    api_buf_puts(&d->path, x->given_at);
    if (api_decode_members(d, k, NULL, names, 3, f)) {
        if (!cJSON_IsString(f[0]) || !sync_figure_parse(f[0]->valuestring, &x->figure)) {
            api_decode_problem_at(d, "figure",
                                  f[0] ? "must be one of " FIGURE_NAMES
                                       : "is required (one of " FIGURE_NAMES ")");
        }
        if ((f[1] == NULL) == (f[2] == NULL)) {
            api_decode_problem_at(d, NULL, "must have exactly one of min and max");
        } else {
            x->sense = f[1] != NULL ? SYNC_OPT_AT_LEAST : SYNC_OPT_AT_MOST;
            api_decode_number(d, f[1] != NULL ? f[1] : f[2], f[1] != NULL ? "min" : "max",
                              &x->bound, true, 0.0);
        }
    }
    api_path_pop(&d->path, saved);
    if (d->problems->count == before) {
        s->m++;
        return true;
    }
    return false;
}

static bool decode_settings(api_request_ctx *c, const cJSON *method, const cJSON *starts,
                            const cJSON *seed, api_opt_spec *s) {
    api_problems *p = c->dec.problems;
    size_t before = p->count;
    if (method != NULL) {
        static const char *const names[] = {"slsqp", "mma", "cobyla"};
        bool found = false;
        for (int k = 0; k < 3 && cJSON_IsString(method); k++) {
            if (strcmp(method->valuestring, names[k]) == 0) {
                s->method = (sync_opt_method)k;
                found = true;
            }
        }
        if (!found) {
            api_problem_add(p, "/optimize/method", "must be slsqp, mma or cobyla");
        }
    }
    if (starts != NULL) {
        if (!api_json_integral(starts) || starts->valuedouble < 1 ||
            starts->valuedouble > API_MAX_OPTIMIZE_STARTS) {
            api_problem_add(
                p, "/optimize/starts",
                "must be an integer from 1 to " SYNC_LIMIT_TEXT(API_MAX_OPTIMIZE_STARTS));
        } else {
            s->starts = (size_t)starts->valuedouble;
        }
    }
    if (seed != NULL) {
        if (!api_json_integral(seed) || seed->valuedouble < 0 ||
            seed->valuedouble > 9007199254740992.0) {
            api_problem_add(p, "/optimize/seed", "must be an integer from 0 to 2^53");
        } else {
            s->seed = (uint64_t)seed->valuedouble;
        }
    }
    return p->count == before;
}

bool api_opt_decode(api_request_ctx *c, const cJSON *root, api_opt_spec *s) {
    api_decoder *d = &c->dec;
    memset(s, 0, sizeof *s);
    s->starts = 8;
    s->seed = 1;
    s->method = SYNC_OPT_SLSQP;
    const cJSON *o = cJSON_GetObjectItemCaseSensitive(root, "optimize");
    static const char *const names[] = {"variables", "objective", "constraints",
                                        "method",    "starts",    "seed"};
    const cJSON *f[6];
    if (o == NULL) {
        api_problem_add(d->problems, "/optimize",
                        "is required ({\"variables\": [...], \"objective\": {...}})");
        return false;
    }
    if (!api_decode_members(d, o, "optimize", names, 6, f)) {
        return false;
    }
    bool ok = decode_settings(c, f[3], f[4], f[5], s);
    ok = decode_objective(c, f[1], s) && ok;
    const cJSON *vars = f[0], *cons = f[2];
    if (!cJSON_IsArray(vars) || cJSON_GetArraySize(vars) < 1 ||
        cJSON_GetArraySize(vars) > SYNC_OPT_MAX_VARIABLES) {
        api_problem_add(d->problems, "/optimize/variables",
                        "%s an array of 1 to " SYNC_LIMIT_TEXT(
                            SYNC_OPT_MAX_VARIABLES) " variables ({\"parameter\": pointer, "
                                                    "\"min\": a, \"max\": b})",
                        vars == NULL ? "is required:" : "must be");
        return false;
    }
    const cJSON *v;
    cJSON_ArrayForEach(v, vars) {
        ok = decode_variable(c, root, v, s->n, s) && ok;
        s->n++;
    }
    d->n_watch = s->n;
    if (cons != NULL &&
        (!cJSON_IsArray(cons) || cJSON_GetArraySize(cons) > SYNC_OPT_MAX_CONSTRAINTS)) {
        api_problem_add(d->problems, "/optimize/constraints",
                        "must be an array of at most " SYNC_LIMIT_TEXT(
                            SYNC_OPT_MAX_CONSTRAINTS) " constraints ({\"figure\": name, "
                                                      "\"max\": b} or \"min\")");
        return false;
    }
    size_t i = 0;
    cJSON_ArrayForEach(v, cons) {
        ok = decode_constraint(c, v, i++, s) && ok;
    }
    return ok;
}

/* Whether the request's design has figure f; why not, when it has not. */
static bool available(const api_request *req, sync_figure f, const char **why) {
    const sync_actuation *a = &req->act.a;
    switch (f) {
        case SYNC_FIGURE_ENERGY_PER_AREA:
        case SYNC_FIGURE_POWER_PER_AREA:
        case SYNC_FIGURE_PRESSURE:
        case SYNC_FIGURE_CONE_AREA:
            *why = "needs the cones' width (/actuation/cones/width)";
            return a->has_width;
        case SYNC_FIGURE_BLOCKING_SAFETY:
        case SYNC_FIGURE_CHAMFER_MARGIN:
            *why = "needs a blocker (/actuation/blocker)";
            return a->has_blocker;
        case SYNC_FIGURE_SURFACE_TEMPERATURE:
            *why = "needs the coupled model with a thermal member (\"dynamics\": \"coupled\", "
                   "/actuation/thermal)";
            return req->cp.coupled && req->cp.has_thermal;
        case SYNC_FIGURE_SHIFT_TIME:
        case SYNC_FIGURE_SYNC_FORCE_PEAK:
        case SYNC_FIGURE_SECOND_BUMP_PEAK:
        case SYNC_FIGURE_SECOND_BUMP_SHARE:
            *why = "is a figure of the whole shift: it needs the shift member (/shift, as "
                   "/v1/shift takes it)";
            return req->shift != NULL;
        case SYNC_FIGURE_BUMP_PROBABILITY:
            *why = "needs a shift with a uniform dog position (/shift/dog/position: "
                   "{\"distribution\": \"uniform\"})";
            return req->shift != NULL && req->shift->distribution;
        default:
            return true;
    }
}

/* The request's limits, each a constraint at its own pointer. */
static bool add_limits(api_request_ctx *c, const api_request *req, api_opt_spec *s) {
    const sync_actuation *a = &req->act.a;
    const struct {
        bool given;
        double v;
        sync_figure f;
        const char *name;
    } lim[4] = {
        {a->has_pressure_limit, a->pressure_limit, SYNC_FIGURE_PRESSURE, "pressure"},
        {a->has_energy_limit, a->energy_limit, SYNC_FIGURE_ENERGY_PER_AREA, "energy_per_area"},
        {a->has_power_limit, a->power_limit, SYNC_FIGURE_POWER_PER_AREA, "power_per_area"},
        {a->has_surface_limit && req->cp.coupled, a->surface_limit, SYNC_FIGURE_SURFACE_TEMPERATURE,
         "surface_temperature"}};
    for (int k = 0; k < 4; k++) {
        if (!lim[k].given) {
            continue;
        }
        if (s->m == SYNC_OPT_MAX_CONSTRAINTS) {
            api_problem_add(c->dec.problems, "/optimize/constraints",
                            "with the request's limits makes more than " SYNC_LIMIT_TEXT(
                                SYNC_OPT_MAX_CONSTRAINTS) " constraints");
            return false;
        }
        api_opt_constraint *x = &s->con[s->m++];
        *x = (api_opt_constraint){.figure = lim[k].f, .sense = SYNC_OPT_AT_MOST, .bound = lim[k].v};
        snprintf(x->given_at, sizeof x->given_at, "/actuation/limits/%s", lim[k].name);
    }
    return true;
}

bool api_opt_check(api_request_ctx *c, const api_request *req, api_opt_spec *s) {
    api_problems *p = c->dec.problems;
    size_t before = p->count;
    if (!req->act.present) {
        api_problem_add(p, "/actuation",
                        "is required for an optimisation: its figures are the design's (shift "
                        "force, cones, blocker)");
        return false;
    }
    if (s->has_target && !(s->target > 0.0 && s->target <= req->opt.horizon)) {
        api_problem_add(p, "/optimize/objective/target/t_s",
                        "must be greater than 0 and at most the horizon (%g s)", req->opt.horizon);
    }
    if (s->has_target && req->shift != NULL) {
        api_problem_add(p, "/optimize/objective/target",
                        "is not available with a whole shift: its force is the actuator's; "
                        "minimise its figures at the request's shift force (leave the target "
                        "out)");
    }
    if (s->has_target && req->cp.coupled) {
        api_problem_add(p, "/optimize/objective/target",
                        "is not available with the coupled model yet: minimise its figures at "
                        "the request's shift force (leave the target out)");
    }
    const char *why = "";
    for (int o = 0; o < (s->has_second ? 2 : 1); o++) { /* a front's at minimize/0 and /1 */
        sync_figure f = o == 0 ? s->objective : s->second;
        if (!available(req, f, &why)) {
            api_problem_add(p,
                            s->has_second ? (o ? "/optimize/objective/minimize/1"
                                               : "/optimize/objective/minimize/0")
                                          : "/optimize/objective/minimize",
                            "%s %s", sync_figure_name(f), why);
        }
    }
    for (size_t i = 0; i < s->m; i++) {
        if (!available(req, s->con[i].figure, &why)) {
            char ptr[64];
            snprintf(ptr, sizeof ptr, "%s/figure", s->con[i].given_at);
            api_problem_add(p, ptr, "%s %s", sync_figure_name(s->con[i].figure), why);
        }
    }
    return p->count == before && add_limits(c, req, s);
}
