/* api_decode_design.c - decoding of design inputs: inertia components and the actuation member. */
#include "api_request.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void api_decode_inertia(api_decoder *d, const cJSON *node, const char *key, double *dst,
                        api_components *comp) {
    *comp = (api_components){0};
    if (!cJSON_IsArray(node)) {
        api_decode_number(d, node, key, dst, true, 0.0);
        return;
    }
    size_t n = (size_t)cJSON_GetArraySize(node);
    if (n < 1 || n > API_MAX_COMPONENTS) {
        api_decode_problem_at(d, key,
                              "must be a number or an array of 1 to " SYNC_LIMIT_TEXT(
                                  API_MAX_COMPONENTS) " components");
        *dst = NAN;
        return;
    }
    comp->inertia = api_arena_alloc(d->arena, n * sizeof *comp->inertia);
    comp->ratio = api_arena_alloc(d->arena, n * sizeof *comp->ratio);
    comp->ratio_given = api_arena_alloc(d->arena, n);
    if (comp->inertia == NULL || comp->ratio == NULL || comp->ratio_given == NULL) {
        *dst = NAN;
        return;
    }
    static const char *const names[] = {"inertia", "ratio"};
    size_t saved = d->path.len;
    api_path_push_key(&d->path, key);
    size_t k = 0;
    const cJSON *c;
    cJSON_ArrayForEach(c, node) {
        size_t inner = d->path.len;
        api_path_push_index(&d->path, k);
        const cJSON *f[2];
        comp->inertia[k] = NAN;
        comp->ratio[k] = 1.0;
        if (api_decode_members(d, c, NULL, names, 2, f)) {
            api_decode_number(d, f[0], "inertia", &comp->inertia[k], true, 0.0);
            api_decode_number(d, f[1], "ratio", &comp->ratio[k], false, 1.0);
            comp->ratio_given[k] = f[1] != NULL;
        }
        api_path_pop(&d->path, inner);
        k++;
    }
    api_path_pop(&d->path, saved);
    comp->n = n;
    *dst = NAN; /* set by api_derive from the components */
}

/* An optional object of numbers: each member into dst (with its fallback), given[i] set when
 * it was there. Returns whether the object was there. */
static bool number_object(api_decoder *d, const cJSON *node, const char *key,
                          const char *const *names, size_t n, double **dst, const double *fallback,
                          const bool *required, bool *given) {
    const cJSON *f[8];
    for (size_t i = 0; i < n; i++) {
        *dst[i] = fallback[i];
        if (given != NULL) {
            given[i] = false;
        }
    }
    if (node == NULL) {
        return false;
    }
    if (!api_decode_members(d, node, key, names, n, f)) {
        return true;
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, key);
    for (size_t i = 0; i < n; i++) {
        api_decode_number(d, f[i], names[i], dst[i], required[i], fallback[i]);
        if (given != NULL) {
            given[i] = f[i] != NULL;
        }
    }
    api_path_pop(&d->path, saved);
    return true;
}

void api_decode_actuation(api_decoder *d, const cJSON *node, api_request *req, api_kind kind) {
    static const char *const names[] = {"shift_force", "linkage", "cones",
                                        "blocker",     "limits",  "thermal"};
    api_actuation *act = &req->act;
    sync_actuation *a = &act->a;
    *act = (api_actuation){.present = true};
    const cJSON *f[6];
    if (!api_decode_members(d, node, "actuation", names, 6, f)) {
        return;
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, "actuation");
    api_decode_profile(
        d, f[0], "shift_force", &act->force, &req->profile_was_number[SYNC_LOAD_CONTROL],
        &req->term_was_number[SYNC_LOAD_CONTROL], kind == API_KIND_PLAN && !req->shift_by_position);
    if (req->shift_by_position && f[0] != NULL) {
        api_decode_problem_at(d, "shift_force",
                              "is not used with a position actuator (shift.actuator.type is "
                              "position): leave it out");
    }
    {
        static const char *const n[] = {"ratio", "efficiency"};
        double *dst[] = {&a->ratio, &a->efficiency};
        const double fb[] = {1.0, 1.0};
        const bool req_[] = {false, false};
        bool given[2];
        number_object(d, f[1], "linkage", n, 2, dst, fb, req_, given);
        act->ratio_given = given[0];
        act->efficiency_given = given[1];
    }
    {
        /* friction is a number or a law object (api_decode_friction); the rest are numbers */
        static const char *const n[] = {"count", "mean_radius", "half_angle", "friction", "width"};
        double *dst[] = {&a->cone_count, &a->mean_radius, &a->half_angle, &a->width};
        const cJSON *c[5];
        a->cone_count = a->mean_radius = a->half_angle = a->friction = NAN;
        if (f[2] == NULL) {
            api_decode_problem_at(d, "cones",
                                  "is required (count, mean_radius, half_angle, "
                                  "friction and, for the per-area figures, width)");
        } else if (api_decode_members(d, f[2], "cones", n, 5, c)) {
            size_t inner = d->path.len;
            api_path_push_key(&d->path, "cones");
            for (int i = 0; i < 3; i++) {
                api_decode_number(d, c[i], n[i], dst[i], true, 0.0);
            }
            api_decode_friction(d, c[3], req);
            api_decode_number(d, c[4], "width", &a->width, false, 0.0);
            a->has_width = c[4] != NULL;
            api_path_pop(&d->path, inner);
        }
        /* a count of 2.0000000000000001 has the double 2: refused by its literal */
        const cJSON *count =
            cJSON_IsObject(f[2]) ? cJSON_GetObjectItemCaseSensitive(f[2], "count") : NULL;
        if (cJSON_IsNumber(count) && !api_json_integral(count)) {
            size_t at = d->path.len;
            api_path_push_key(&d->path, "cones");
            api_decode_problem_at(d, "count", "must be an integer from 1 to 6");
            api_path_pop(&d->path, at);
        }
    }
    {
        static const char *const n[] = {"chamfer_angle", "pitch_radius", "friction"};
        double *dst[] = {&a->chamfer_angle, &a->pitch_radius, &a->blocker_friction};
        const double fb[] = {NAN, NAN, NAN};
        const bool req_[] = {true, true, true};
        a->has_blocker = number_object(d, f[3], "blocker", n, 3, dst, fb, req_, NULL);
    }
    {
        static const char *const n[] = {"energy_per_area", "power_per_area", "pressure",
                                        "surface_temperature"};
        double *dst[] = {&a->energy_limit, &a->power_limit, &a->pressure_limit, &a->surface_limit};
        const double fb[] = {0.0, 0.0, 0.0, 0.0};
        const bool req_[] = {false, false, false, false};
        bool given[4];
        number_object(d, f[4], "limits", n, 4, dst, fb, req_, given);
        a->has_energy_limit = given[0];
        a->has_power_limit = given[1];
        a->has_pressure_limit = given[2];
        a->has_surface_limit = given[3];
    }
    req->cp.has_thermal = false;
    if (f[5] != NULL) {
        api_decode_thermal(d, f[5], req);
    }
    api_path_pop(&d->path, saved);
    /* room for the control terms derived from the force (api_derive fills them) */
    size_t n = act->force.count;
    act->control = api_arena_alloc(d->arena, (n ? n : 1) * sizeof *act->control);
    act->table_values = api_arena_alloc(d->arena, (n ? n : 1) * sizeof *act->table_values);
    if (act->control == NULL || act->table_values == NULL) {
        return;
    }
    for (size_t i = 0; i < n; i++) {
        const sync_term *t = &act->force.terms[i];
        act->table_values[i] = NULL;
        if (t->kind == SYNC_TERM_TABLE) {
            size_t nv = t->u.table.n_value;
            act->table_values[i] = api_arena_alloc(d->arena, (nv ? nv : 1) * sizeof(double));
        }
    }
    req->sys.control = (sync_profile){act->control, n};
}

/* A copy of force term f scaled by k into c: torque terms from force terms, same structure. */
