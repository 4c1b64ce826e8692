/* api_decode_coupled.c - decoding of the coupled model: dynamics, friction laws, thermal, repeat.
 */
#include "api_request.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A number member into dst, required or with its fallback; given (when not NULL) says whether it
 * was there. */
static void member_number(api_decoder *d, const cJSON *node, const char *key, double *dst,
                          bool required, double fallback, bool *given) {
    api_decode_number(d, node, key, dst, required, fallback);
    if (given != NULL) {
        *given = node != NULL;
    }
}

/* An object member's numbers, each required. False when it is not an object. */
static bool numbers_of(api_decoder *d, const cJSON *node, const char *key, const char *const *names,
                       double **dst, size_t n) {
    const cJSON *f[4];
    if (!api_decode_members(d, node, key, names, n, f)) {
        for (size_t i = 0; i < n; i++) {
            *dst[i] = NAN;
        }
        return false;
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, key);
    for (size_t i = 0; i < n; i++) {
        api_decode_number(d, f[i], names[i], dst[i], true, 0.0);
    }
    api_path_pop(&d->path, saved);
    return true;
}

static void temperature_factor(api_decoder *d, const cJSON *node, sync_friction *f) {
    f->has_temperature_factor = node != NULL;
    if (node == NULL) {
        return;
    }
    static const char *const names[] = {"coefficient", "reference"};
    double *dst[] = {&f->temperature_coefficient, &f->reference_temperature};
    numbers_of(d, node, "temperature_factor", names, dst, 2);
}

/*
 * The table's values, nested as its axes are given (speed outermost): value[i_v], value[i_v][i_T],
 * value[i_v][i_p] or value[i_v][i_T][i_p], into the core's flat order (speed fastest). Each
 * element is a number member of its own (sweepable); a wrong shape is a problem at its array.
 */
typedef struct {
    const size_t *dims; /* length at each level */
    int axis[3];        /* the axis of each level: 0 speed, 1 temperature, 2 pressure */
    size_t depth;
    double *flat;
    const sync_friction *f;
} nesting;

static void table_values(api_decoder *d, const cJSON *node, const nesting *ns, size_t level,
                         size_t *idx) {
    static const char *const what[] = {"one per speed", "one per temperature", "one per pressure"};
    const size_t *dims = ns->dims, depth = ns->depth;
    const sync_friction *f = ns->f;
    int axis = ns->axis[level];
    if (!cJSON_IsArray(node) || (size_t)cJSON_GetArraySize(node) != dims[level]) {
        char detail[96];
        snprintf(detail, sizeof detail, "must be an array of %zu %s (%s)", dims[level],
                 level + 1 < depth ? "arrays" : "numbers", what[axis]);
        api_decode_problem_at(d, NULL, detail);
        return;
    }
    size_t i = 0;
    const cJSON *child;
    cJSON_ArrayForEach(child, node) {
        size_t saved = d->path.len;
        api_path_push_index(&d->path, i);
        idx[axis] = i;
        if (level + 1 < depth) {
            table_values(d, child, ns, level + 1, idx);
        } else {
            size_t nt = f->n_temperature ? f->n_temperature : 1;
            size_t k = (idx[2] * nt + idx[1]) * f->n_speed + idx[0];
            api_decode_number(d, child, NULL, &ns->flat[k], true, 0.0);
        }
        api_path_pop(&d->path, saved);
        i++;
    }
}

static void friction_table(api_decoder *d, const cJSON *const *m, api_coupled *cp) {
    sync_friction *f = &cp->friction;
    size_t max = SYNC_FRICTION_MAX_AXIS;
    f->speed = m[0] ? api_decode_number_array(d, m[0], "speed", &f->n_speed, max) : NULL;
    if (m[0] == NULL) {
        api_decode_problem_at(d, "speed", "is required (the sliding speeds, m/s)");
    }
    if (m[1] != NULL) {
        f->temperature = api_decode_number_array(d, m[1], "temperature", &f->n_temperature, max);
    }
    if (m[2] != NULL) {
        f->pressure = api_decode_number_array(d, m[2], "pressure", &f->n_pressure, max);
    }
    size_t depth = 0, n = 1;
    size_t lens[3] = {f->n_speed, f->n_temperature, f->n_pressure};
    bool axes_ok = f->speed != NULL && f->n_speed > 0 && (m[1] == NULL || f->temperature) &&
                   (m[2] == NULL || f->pressure);
    nesting ns = {.dims = cp->value_dims, .f = f};
    for (int a = 0; a < 3; a++) {
        if (a == 0 || m[a] != NULL) {
            ns.axis[depth] = a;
            cp->value_dims[depth++] = lens[a];
            n *= lens[a] ? lens[a] : 1;
        }
    }
    ns.depth = depth;
    if (m[3] == NULL) {
        api_decode_problem_at(d, "value", "is required (mu at each point of the axes)");
        return;
    }
    if (!axes_ok || n > SYNC_FRICTION_MAX_VALUES) {
        if (n > SYNC_FRICTION_MAX_VALUES) {
            api_decode_problem_at(d, "value", "must have at most 100000 values in all");
        }
        return;
    }
    double *flat = api_arena_alloc(d->arena, n * sizeof *flat);
    if (flat == NULL) {
        return;
    }
    for (size_t i = 0; i < n; i++) {
        flat[i] = NAN;
    }
    size_t saved = d->path.len, before = d->problems->count, idx[3] = {0, 0, 0};
    ns.flat = flat;
    api_path_push_key(&d->path, "value");
    table_values(d, m[3], &ns, 0, idx);
    api_path_pop(&d->path, saved);
    if (d->problems->count == before) {
        f->value = flat;
        f->n_value = n;
    }
}

void api_decode_friction(api_decoder *d, const cJSON *node, api_request *req) {
    api_coupled *cp = &req->cp;
    sync_friction *f = &cp->friction;
    *f = (sync_friction){.law = SYNC_FRICTION_CONSTANT};
    cp->friction_object = false;
    if (node == NULL) {
        api_decode_problem_at(d, "friction", "is required (a number, or a friction law object)");
        req->act.a.friction = NAN;
        return;
    }
    if (!cJSON_IsObject(node)) { /* a number: mu, the paper's constant */
        api_decode_number(d, node, "friction", &req->act.a.friction, true, 0.0);
        return;
    }
    cp->friction_object = true;
    req->act.a.friction = NAN; /* derived from the law (api_derive) */
    const cJSON *law = cJSON_GetObjectItemCaseSensitive(node, "law");
    const char *name = cJSON_IsString(law) ? law->valuestring : NULL;
    size_t saved = d->path.len;
    api_path_push_key(&d->path, "friction");
    if (law == NULL || name == NULL) {
        if (law == NULL) {
            api_decode_problem_at(d, "law", "is required (constant, stribeck or table)");
        } else {
            api_decode_type_problem(d, "law", law, "a string");
        }
        api_path_pop(&d->path, saved);
        return;
    }
    const cJSON *m[6];
    if (strcmp(name, "constant") == 0) {
        static const char *const names[] = {"law", "value", "static", "temperature_factor"};
        api_decode_members(d, node, NULL, names, 4, m);
        member_number(d, m[1], "value", &f->mu, true, 0.0, NULL);
        member_number(d, m[2], "static", &f->mu_static, false, f->mu, &cp->static_given);
        temperature_factor(d, m[3], f);
    } else if (strcmp(name, "stribeck") == 0) {
        static const char *const names[] = {
            "law", "dynamic", "static", "stribeck_speed", "exponent", "temperature_factor"};
        api_decode_members(d, node, NULL, names, 6, m);
        f->law = SYNC_FRICTION_STRIBECK;
        member_number(d, m[1], "dynamic", &f->mu_dynamic, true, 0.0, NULL);
        member_number(d, m[2], "static", &f->mu_static, true, 0.0, NULL);
        member_number(d, m[3], "stribeck_speed", &f->stribeck_speed, true, 0.0, NULL);
        member_number(d, m[4], "exponent", &f->exponent, false, 2.0, NULL);
        temperature_factor(d, m[5], f);
    } else if (strcmp(name, "table") == 0) {
        static const char *const names[] = {"law",      "speed", "temperature",
                                            "pressure", "value", "temperature_factor"};
        const cJSON *t[6];
        api_decode_members(d, node, NULL, names, 6, t);
        f->law = SYNC_FRICTION_TABLE;
        const cJSON *axes[4] = {t[1], t[2], t[3], t[4]};
        friction_table(d, axes, cp);
        temperature_factor(d, t[5], f);
    } else {
        api_decode_problem_at(d, "law", "must be one of: constant, stribeck, table");
    }
    api_path_pop(&d->path, saved);
}

void api_decode_thermal(api_decoder *d, const cJSON *node, api_request *req) {
    api_coupled *cp = &req->cp;
    sync_thermal *th = &cp->thermal;
    *th = (sync_thermal){0};
    cp->has_thermal = true;
    static const char *const names[] = {"oil", "initial", "ring", "gear", "share", "cooling"};
    const cJSON *m[6];
    if (!api_decode_members(d, node, "thermal", names, 6, m)) {
        return;
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, "thermal");
    api_decode_number(d, m[0], "oil", &th->oil_temperature, true, 0.0);
    member_number(d, m[1], "initial", &th->initial_temperature, false, th->oil_temperature,
                  &cp->initial_given);
    static const char *const ring[] = {"mass", "specific_heat", "effusivity"};
    double *rd[] = {&th->ring_mass, &th->ring_specific_heat, &th->ring_effusivity};
    if (m[2] == NULL) {
        api_decode_problem_at(d, "ring", "is required (mass, specific_heat, effusivity)");
        th->ring_mass = NAN;
    } else {
        numbers_of(d, m[2], "ring", ring, rd, 3);
    }
    th->has_share = m[4] != NULL;
    if (m[3] != NULL && m[4] != NULL) {
        api_decode_problem_at(d, "share", "give either share or gear (whose effusivity sets it)");
    } else if (m[3] != NULL) {
        static const char *const gear[] = {"effusivity"};
        double *gd[] = {&th->gear_effusivity};
        numbers_of(d, m[3], "gear", gear, gd, 1);
    } else if (m[4] != NULL) {
        api_decode_number(d, m[4], "share", &th->share, true, 0.0);
    } else {
        api_decode_problem_at(d, "gear",
                              "is required, or share: the part of the heat the ring takes");
    }
    cp->cooling_given = m[5] != NULL;
    if (m[5] != NULL) {
        static const char *const cool[] = {"coefficient", "area"};
        double *cd[] = {&th->cooling_coefficient, &th->cooling_area};
        numbers_of(d, m[5], "cooling", cool, cd, 2);
    }
    api_path_pop(&d->path, saved);
}

/* A problem at a member given by its pointer below the request (prefix included). */
static void problem_below(api_decoder *d, const char *pointer, const char *detail) {
    size_t saved = d->path.len;
    api_buf_puts(&d->path, pointer);
    api_problem_add(d->problems, d->path.data ? d->path.data : "", "%s", detail);
    api_path_pop(&d->path, saved);
}

void api_decode_dynamics(api_decoder *d, const cJSON *dynamics, const cJSON *repeat,
                         api_request *req) {
    api_coupled *cp = &req->cp;
    cp->repeat = 1;
    cp->interval = 0.0;
    cp->repeat_given = repeat != NULL;
    if (dynamics != NULL) {
        const char *s = cJSON_IsString(dynamics) ? dynamics->valuestring : NULL;
        if (s == NULL) {
            api_decode_type_problem(d, "dynamics", dynamics, "a string");
        } else if (strcmp(s, "coupled") == 0) {
            cp->coupled = true;
        } else if (strcmp(s, "triple_body") != 0) {
            api_decode_problem_at(d, "dynamics", "must be one of: triple_body, coupled");
        }
    }
    if (repeat != NULL) {
        static const char *const names[] = {"count", "interval"};
        const cJSON *m[2];
        if (api_decode_members(d, repeat, "repeat", names, 2, m)) {
            size_t saved = d->path.len;
            api_path_push_key(&d->path, "repeat");
            if (m[0] == NULL) {
                api_decode_problem_at(d, "count", "is required (shifts in all)");
            }
            api_decode_count(d, m[0], "count", &cp->repeat, 1, 1, SYNC_REPEAT_MAX,
                             "the most shifts of one sequence");
            api_decode_number(d, m[1], "interval", &cp->interval, true, 0.0);
            if (isfinite(cp->interval) && cp->interval < 0.0) {
                api_decode_problem_at(d, "interval", "must be at least 0");
            }
            api_path_pop(&d->path, saved);
        }
    }
    const sync_friction *f = &cp->friction;
    if (cp->coupled) {
        if (!req->act.present) {
            api_decode_problem_at(d, "dynamics",
                                  "coupled needs actuation: the coupled model's torque is the "
                                  "cones' friction (their geometry, friction and shift force)");
        }
        if (req->opt.has_control_max) {
            api_decode_problem_at(d, "control_max",
                                  "is not taken with dynamics coupled: the cone's torque is not "
                                  "a given profile there (bound the force with "
                                  "actuation.limits.pressure)");
        }
        if (repeat != NULL && !cp->has_thermal) {
            api_decode_problem_at(d, "repeat",
                                  "needs actuation.thermal: repeated shifts carry the ring's "
                                  "temperature from one to the next");
        }
        return;
    }
    static const char *const why = "needs \"dynamics\": \"coupled\": in the paper's model the "
                                   "cone's slip depends on the split chosen, so a friction that "
                                   "changes with slip or temperature, and the cone's "
                                   "temperatures, have no unique meaning there";
    if (req->act.present && cp->friction_object && f->law != SYNC_FRICTION_CONSTANT) {
        problem_below(d, "/actuation/cones/friction/law", why);
    }
    if (req->act.present && cp->friction_object && f->has_temperature_factor) {
        problem_below(d, "/actuation/cones/friction/temperature_factor", why);
    }
    if (req->act.present && cp->has_thermal) {
        problem_below(d, "/actuation/thermal", why);
    }
    if (req->act.present && req->act.a.has_surface_limit) {
        problem_below(d, "/actuation/limits/surface_temperature", why);
    }
    if (repeat != NULL) {
        api_decode_problem_at(d, "repeat", why);
    }
}

sync_coupled api_coupled_model(const api_request *req) {
    return (sync_coupled){.sys = &req->sys,
                          .act = &req->act.a,
                          .shift_force = &req->act.force,
                          .friction = &req->cp.friction,
                          .thermal = req->cp.has_thermal ? &req->cp.thermal : NULL,
                          .budget = req->cp.budget};
}
