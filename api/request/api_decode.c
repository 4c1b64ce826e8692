/* api_decode.c - strict decoding of requests into core structures, a JSON Pointer per problem. */
#include "api_request.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static void number_triple(api_decoder *d, const cJSON *node, const char *key,
                          const char *const names[3], double *dst[3], bool required) {
    const cJSON *g[3];
    if (node == NULL) {
        for (int i = 0; i < 3; i++) {
            *dst[i] = required ? (double)NAN : 0.0;
        }
        if (required) {
            api_decode_problem_at(d, key, "is required");
        }
        return;
    }
    if (!api_decode_members(d, node, key, names, 3, g)) {
        return;
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, key);
    for (int i = 0; i < 3; i++) {
        api_decode_number(d, g[i], names[i], dst[i], required, 0.0);
    }
    api_path_pop(&d->path, saved);
}

bool api_decode_request(api_decoder *d, const cJSON *node, api_kind kind, api_request *req) {
    static const char *const plan_names[] = {"inertia",  "speed",     "angle0",   "loads",
                                             "split",    "samples",   "horizon",  "control_max",
                                             "gradient", "actuation", "dynamics", "repeat"};
    static const char *const pareto_names[] = {"inertia",     "speed",  "angle0",      "loads",
                                               "control_max", "points", "time_weight", "actuation"};
    static const char *const inertia_names[] = {"sleeve", "ring", "gear"};
    static const char *const speed_names[] = {"omega", "ring_ratio", "gear_step"};
    static const char *const load_names[] = {"vehicle", "drag", "control"};
    memset(req, 0, sizeof *req);
    req->opt = (sync_options){.split = SYNC_SPLIT_CONSTANT, .horizon = 60.0};
    req->samples = 101;
    req->points = 51;
    req->time_weight = 0.5;
    const cJSON *f[12 + API_MAX_EXTRA];
    const cJSON *actuation = NULL, *shift = NULL;
    if (kind == API_KIND_PLAN) {
        /* the plan's members and those the endpoint handles itself (sweep, target, ...) */
        const char *names[12 + API_MAX_EXTRA];
        size_t n = 0;
        for (; n < 12; n++) {
            names[n] = plan_names[n];
        }
        for (size_t i = 0; i < d->n_extra && i < API_MAX_EXTRA; i++) {
            names[n++] = d->extra[i];
        }
        if (!api_decode_members(d, node, NULL, names, n, f)) {
            return false;
        }
        actuation = f[9];
        for (size_t i = 0; i < d->n_extra && i < API_MAX_EXTRA; i++) {
            if (strcmp(d->extra[i], "shift") == 0) {
                shift = f[12 + i];
            }
        }
        req->shift_by_position = shift != NULL && api_shift_by_position(shift);
    } else {
        if (!api_decode_members(d, node, NULL, pareto_names, 8, f)) {
            return false;
        }
        actuation = f[7];
    }
    double *inertia[3] = {&req->sys.inertia_sleeve, &req->sys.inertia_ring, &req->sys.inertia_gear};
    double *speed[3] = {&req->sys.omega, &req->sys.ring_ratio, &req->sys.gear_step};
    double *angle[3] = {&req->sys.angle0_sleeve, &req->sys.angle0_ring, &req->sys.angle0_gear};
    if (f[0] == NULL) {
        api_decode_problem_at(d, "inertia", "is required");
        for (int i = 0; i < 3; i++) {
            *inertia[i] = NAN;
        }
    } else {
        const cJSON *gi[3];
        if (api_decode_members(d, f[0], "inertia", inertia_names, 3, gi)) {
            size_t saved = d->path.len;
            api_path_push_key(&d->path, "inertia");
            for (int i = 0; i < 3; i++) {
                api_decode_inertia(d, gi[i], inertia_names[i], inertia[i], &req->components[i]);
            }
            api_path_pop(&d->path, saved);
        } else {
            for (int i = 0; i < 3; i++) {
                *inertia[i] = NAN;
            }
        }
    }
    number_triple(d, f[1], "speed", speed_names, speed, true);
    number_triple(d, f[2], "angle0", inertia_names, angle, false);
    const cJSON *g[3];
    if (f[3] == NULL) {
        api_decode_problem_at(d, "loads", "is required");
    } else if (api_decode_members(d, f[3], "loads", load_names, 3, g)) {
        size_t saved = d->path.len;
        api_path_push_key(&d->path, "loads");
        api_decode_profile(d, g[0], "vehicle", &req->sys.vehicle,
                           &req->profile_was_number[SYNC_LOAD_VEHICLE],
                           &req->term_was_number[SYNC_LOAD_VEHICLE], true);
        api_decode_profile(d, g[1], "drag", &req->sys.drag,
                           &req->profile_was_number[SYNC_LOAD_DRAG],
                           &req->term_was_number[SYNC_LOAD_DRAG], true);
        if (actuation != NULL && g[2] != NULL) {
            api_decode_problem_at(d, "control",
                                  "give either loads.control or actuation (which produces it), "
                                  "not both");
        } else {
            api_decode_profile(d, g[2], "control", &req->sys.control,
                               &req->profile_was_number[SYNC_LOAD_CONTROL],
                               &req->term_was_number[SYNC_LOAD_CONTROL],
                               kind == API_KIND_PLAN && actuation == NULL);
        }
        api_path_pop(&d->path, saved);
        if (actuation != NULL && g[2] != NULL) {
            api_decode_problem_at(d, "actuation",
                                  "give either actuation or loads.control, not both");
        }
    }
    if (actuation != NULL && !(f[3] != NULL && cJSON_IsObject(f[3]) &&
                               cJSON_GetObjectItemCaseSensitive(f[3], "control") != NULL)) {
        api_decode_actuation(d, actuation, req, kind);
    }
    if (kind == API_KIND_PLAN) {
        if (f[4] != NULL) {
            const char *s = cJSON_IsString(f[4]) ? f[4]->valuestring : NULL;
            if (s == NULL) {
                api_decode_type_problem(d, "split", f[4], "a string");
            } else if (strcmp(s, "constant") == 0) {
                req->opt.split = SYNC_SPLIT_CONSTANT;
            } else if (strcmp(s, "uniform") == 0) {
                req->opt.split = SYNC_SPLIT_UNIFORM;
            } else if (strcmp(s, "gear_steady") == 0) {
                req->opt.split = SYNC_SPLIT_GEAR_STEADY;
            } else {
                api_decode_problem_at(d, "split", "must be one of: constant, uniform, gear_steady");
            }
        }
        api_decode_count(d, f[5], "samples", &req->samples, 101, 0, d->limits->max_samples,
                         "the server's max-samples");
        if (req->samples == 1) {
            api_decode_problem_at(d, "samples",
                                  "must be 0 (no trajectory) or at least 2 (both ends)");
        }
        api_decode_number(d, f[6], "horizon", &req->opt.horizon, false, 60.0);
        if (f[7] != NULL) {
            api_decode_number(d, f[7], "control_max", &req->opt.control_max, false, 0.0);
            req->opt.has_control_max = true;
        }
        if (f[8] != NULL) {
            if (cJSON_IsBool(f[8])) {
                req->gradient = cJSON_IsTrue(f[8]);
            } else {
                api_decode_type_problem(d, "gradient", f[8], "a boolean");
            }
        }
        api_decode_dynamics(d, f[10], f[11], req);
    } else {
        if (f[4] == NULL) {
            api_decode_problem_at(d, "control_max", "is required");
            req->control_max = NAN;
        } else {
            api_decode_number(d, f[4], "control_max", &req->control_max, true, 0.0);
        }
        api_decode_count(d, f[5], "points", &req->points, 51, 1, d->limits->max_sweep_points,
                         "the server's max-sweep-points");
        api_decode_number(d, f[6], "time_weight", &req->time_weight, false, 0.5);
        api_decode_dynamics(d, NULL, NULL, req); /* Pareto is the paper's closed form */
    }
    if (shift != NULL) {
        if (actuation == NULL) {
            api_decode_problem_at(d, "actuation",
                                  "is required with a shift: its cones, its blocker and (for a "
                                  "force actuator) the shift force at the lever");
        }
        api_decode_shift(d, shift, req);
        if (f[4] == NULL) {
            /* phase 3's ring is indexed to the sleeve (r1 = 1): of the paper's splits only the
             * uniform one keeps the two on one speed, so it is a shift's default */
            req->opt.split = SYNC_SPLIT_UNIFORM;
        }
    }
    if (d->arena->failed) {
        return false;
    }
    return api_revalidate(d, req, kind, true);
}
