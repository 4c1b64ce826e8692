/* api_decode_gearbox.c - a /v1/gearbox request decoded: shafts, gears, meshes, synchronizers. */
#include "api_request.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define TEMPERATURE_MIN -100.0 /* degC: no gear oil flows below, none is stable above the max */
#define TEMPERATURE_MAX 300.0

/* A name: a string of 1 to API_GEARBOX_NAME_MAX bytes at member key; NULL with a problem. */
static const char *name_at(api_decoder *d, const cJSON *node, const char *key) {
    if (node == NULL) {
        api_decode_problem_at(d, key, "is required");
        return NULL;
    }
    if (!cJSON_IsString(node)) {
        api_decode_type_problem(d, key, node, "a string");
        return NULL;
    }
    size_t n = strlen(node->valuestring);
    if (n < 1 || n > API_GEARBOX_NAME_MAX) {
        api_decode_problem_at(d, key, "must have 1 to 64 bytes");
        return NULL;
    }
    return node->valuestring; /* the tree outlives the request's decoding and solving */
}

/* Which of names[0..n) node names; SIZE_MAX with a problem listing them. names NULL: the list
 * itself was refused, and what a name names is not known (no second problem for it). */
static size_t resolve(api_decoder *d, const cJSON *node, const char *key, const char *const *names,
                      size_t n, const char *what) {
    const char *s = name_at(d, node, key);
    if (s == NULL || names == NULL) {
        return SIZE_MAX;
    }
    for (size_t i = 0; i < n; i++) {
        if (names[i] != NULL && strcmp(names[i], s) == 0) {
            return i;
        }
    }
    api_buf list;
    api_buf_init(&list);
    for (size_t i = 0; i < n && list.len < 400; i++) {
        if (names[i] != NULL) {
            api_buf_printf(&list, "%s%s", list.len ? ", " : "", names[i]);
        }
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, key);
    api_problem_add(d->problems, d->path.data, "names no %s (the %ss are: %s)", what, what,
                    list.data ? list.data : "none");
    api_path_pop(&d->path, saved);
    d->arena->failed |= list.failed;
    api_buf_free(&list);
    return SIZE_MAX;
}

/* A problem when names[i] repeats one before it. */
static void unique(api_decoder *d, const char *const *names, size_t i, const char *key,
                   const char *what) {
    for (size_t j = 0; names[i] != NULL && j < i; j++) {
        if (names[j] != NULL && strcmp(names[j], names[i]) == 0) {
            size_t saved = d->path.len;
            api_path_push_key(&d->path, key);
            api_problem_add(d->problems, d->path.data,
                            "repeats the name of %s %zu: names are unique", what, j);
            api_path_pop(&d->path, saved);
            return;
        }
    }
}

/* An array member of 1 (min) to max elements; NULL with a problem. */
static const cJSON *array_at(api_decoder *d, const cJSON *node, const char *key, size_t min,
                             size_t max, bool required) {
    if (node == NULL) {
        if (required) {
            api_decode_problem_at(d, key, "is required");
        }
        return NULL;
    }
    if (!cJSON_IsArray(node)) {
        api_decode_type_problem(d, key, node, "an array");
        return NULL;
    }
    size_t n = (size_t)cJSON_GetArraySize(node);
    if (n < min || n > max) {
        size_t saved = d->path.len;
        api_path_push_key(&d->path, key);
        api_problem_add(d->problems, d->path.data, "must have %zu to %zu elements", min, max);
        api_path_pop(&d->path, saved);
        return NULL;
    }
    return node;
}

/* A drag law: {"type": "viscous", "coefficient"} or {"type": "table", temperature, speed,
 * torque: rows by temperature}. */
static void decode_drag(api_decoder *d, const cJSON *node, sync_drag *out) {
    *out = (sync_drag){.kind = SYNC_DRAG_NONE};
    if (node == NULL) {
        return;
    }
    const cJSON *ty = cJSON_IsObject(node) ? cJSON_GetObjectItemCaseSensitive(node, "type") : NULL;
    if (!cJSON_IsObject(node)) {
        api_decode_type_problem(d, "drag", node, "an object");
        return;
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, "drag");
    if (cJSON_IsString(ty) && strcmp(ty->valuestring, "viscous") == 0) {
        static const char *const names[] = {"type", "coefficient"};
        const cJSON *f[2];
        api_decode_members(d, node, NULL, names, 2, f);
        out->kind = SYNC_DRAG_VISCOUS;
        api_decode_number(d, f[1], "coefficient", &out->coefficient, true, 0.0);
    } else if (cJSON_IsString(ty) && strcmp(ty->valuestring, "table") == 0) {
        static const char *const names[] = {"type", "temperature", "speed", "torque"};
        const cJSON *f[4];
        api_decode_members(d, node, NULL, names, 4, f);
        size_t nt = 0, ns = 0, before = d->problems->count;
        const double *t = NULL, *s = NULL;
        if (array_at(d, f[1], "temperature", 1, SYNC_DRAG_TABLE_MAX_POINTS, true)) {
            t = api_decode_number_array(d, f[1], "temperature", &nt, SYNC_DRAG_TABLE_MAX_POINTS);
        }
        if (array_at(d, f[2], "speed", 1, SYNC_DRAG_TABLE_MAX_POINTS, true)) {
            s = api_decode_number_array(d, f[2], "speed", &ns, SYNC_DRAG_TABLE_MAX_POINTS);
        }
        const cJSON *rows = array_at(d, f[3], "torque", 1, SYNC_DRAG_TABLE_MAX_POINTS, true);
        double *torque =
            t && s && rows ? api_arena_alloc(d->arena, nt * ns * sizeof *torque) : NULL;
        if (torque != NULL && (size_t)cJSON_GetArraySize(rows) != nt) {
            api_decode_problem_at(d, "torque", "must have one row per temperature");
            torque = NULL;
        }
        size_t i = 0, at = d->path.len;
        const cJSON *row;
        api_path_push_key(&d->path, "torque");
        const cJSON *walk = torque != NULL ? rows : (const cJSON *)NULL;
        cJSON_ArrayForEach(row, walk) {
            size_t inner = d->path.len, n = 0;
            api_path_push_index(&d->path, i);
            const double *r = api_decode_number_array(d, row, NULL, &n, SYNC_DRAG_TABLE_MAX_POINTS);
            if (r != NULL && n != ns) {
                api_problem_add(d->problems, d->path.data,
                                "must have one torque per speed (%zu, not %zu)", ns, n);
            } else if (r != NULL) {
                memcpy(torque + i * ns, r, ns * sizeof *r);
            }
            api_path_pop(&d->path, inner);
            i++;
        }
        api_path_pop(&d->path, at);
        if (d->problems->count == before && torque != NULL) {
            *out = (sync_drag){.kind = SYNC_DRAG_TABLE,
                               .temperature = t,
                               .speed = s,
                               .torque = torque,
                               .n_temperature = nt,
                               .n_speed = ns};
        }
    } else if (ty == NULL) {
        api_decode_problem_at(d, "type", "is required (viscous or table)");
    } else {
        api_decode_problem_at(d, "type", "must be one of: viscous, table");
    }
    api_path_pop(&d->path, saved);
}

/* The members of element i of an array member key, at /key/i. */
static bool element(api_decoder *d, const cJSON *node, const char *key, size_t i,
                    const char *const *names, size_t n, const cJSON **f, size_t *saved) {
    *saved = d->path.len;
    api_path_push_key(&d->path, key);
    api_path_push_index(&d->path, i);
    return api_decode_members(d, node, NULL, names, n, f);
}

static void decode_shafts(api_decoder *d, const cJSON *arr, api_gearbox *g, sync_part *shafts) {
    static const char *const names[] = {"name", "inertia", "drag"};
    size_t i = 0, saved;
    const cJSON *s;
    cJSON_ArrayForEach(s, arr) {
        const cJSON *f[3];
        shafts[i] = (sync_part){0};
        if (element(d, s, "shafts", i, names, 3, f, &saved)) {
            g->shaft_name[i] = name_at(d, f[0], "name");
            unique(d, g->shaft_name, i, "name", "shaft");
            api_decode_number(d, f[1], "inertia", &shafts[i].inertia, true, 0.0);
            decode_drag(d, f[2], &shafts[i].drag);
        }
        api_path_pop(&d->path, saved);
        i++;
    }
}

static void decode_gears(api_decoder *d, const cJSON *arr, api_gearbox *g, sync_gb_gear *gears,
                         double *teeth) {
    static const char *const names[] = {"name", "shaft", "mounting", "teeth", "inertia", "drag"};
    size_t i = 0, saved;
    const cJSON *s;
    cJSON_ArrayForEach(s, arr) {
        const cJSON *f[6];
        gears[i] = (sync_gb_gear){.shaft = SIZE_MAX};
        teeth[i] = NAN;
        if (element(d, s, "gears", i, names, 6, f, &saved)) {
            g->gear_name[i] = name_at(d, f[0], "name");
            unique(d, g->gear_name, i, "name", "gear");
            gears[i].shaft = resolve(d, f[1], "shaft", g->shaft_name, g->gb.n_shafts, "shaft");
            if (f[2] != NULL) {
                bool fixed = cJSON_IsString(f[2]) && strcmp(f[2]->valuestring, "fixed") == 0;
                gears[i].free = cJSON_IsString(f[2]) && strcmp(f[2]->valuestring, "free") == 0;
                if (!fixed && !gears[i].free) {
                    api_decode_problem_at(d, "mounting", "must be one of: fixed, free");
                }
            }
            if (f[3] != NULL) {
                size_t z = 0;
                api_decode_count(d, f[3], "teeth", &z, 0, 1, 10000, "a gear's teeth");
                teeth[i] = z > 0 ? (double)z : (double)NAN;
            }
            api_decode_number(d, f[4], "inertia", &gears[i].part.inertia, false, 0.0);
            decode_drag(d, f[5], &gears[i].part.drag);
        }
        api_path_pop(&d->path, saved);
        i++;
    }
}

static void decode_meshes(api_decoder *d, const cJSON *arr, api_gearbox *g, sync_gb_mesh *meshes,
                          const double *teeth) {
    static const char *const names[] = {"gears", "ratio", "internal"};
    size_t i = 0, saved;
    const cJSON *s;
    cJSON_ArrayForEach(s, arr) {
        const cJSON *f[3];
        meshes[i] = (sync_gb_mesh){.gear = {SIZE_MAX, SIZE_MAX}, .ratio = NAN};
        if (element(d, s, "meshes", i, names, 3, f, &saved)) {
            const cJSON *pair = array_at(d, f[0], "gears", 2, 2, true);
            if (pair != NULL) {
                size_t at = d->path.len;
                api_path_push_key(&d->path, "gears");
                for (int k = 0; k < 2; k++) { /* the key "0" is the pointer of element 0 */
                    meshes[i].gear[k] = resolve(d, cJSON_GetArrayItem(pair, k), k ? "1" : "0",
                                                g->gear_name, g->gb.n_gears, "gear");
                }
                api_path_pop(&d->path, at);
            }
            g->ratio_given[i] = f[1] != NULL;
            if (f[1] != NULL) {
                api_decode_number(d, f[1], "ratio", &meshes[i].ratio, true, 0.0);
            } else if (meshes[i].gear[0] != SIZE_MAX && meshes[i].gear[1] != SIZE_MAX) {
                double z0 = teeth[meshes[i].gear[0]], z1 = teeth[meshes[i].gear[1]];
                if (isnan(z0) || isnan(z1)) {
                    api_decode_problem_at(d, NULL, "needs a ratio, or teeth on both of its gears");
                }
                meshes[i].ratio = z1 / z0; /* |omega_0 / omega_1| = z_1 / z_0 */
            }
            if (f[2] != NULL) {
                if (cJSON_IsBool(f[2])) {
                    meshes[i].internal = cJSON_IsTrue(f[2]);
                } else {
                    api_decode_type_problem(d, "internal", f[2], "a boolean");
                }
            }
        }
        api_path_pop(&d->path, saved);
        i++;
    }
}

/* The designs of one synchronizer or side: ring inertia and actuation, inherited when absent. */
typedef struct {
    double ring_inertia;
    const cJSON *actuation;
    const char *actuation_at;
} side_design;

static void decode_design(api_decoder *d, const cJSON *ring, const cJSON *actuation,
                          const side_design *inherit, side_design *out) {
    *out = inherit ? *inherit : (side_design){.ring_inertia = NAN};
    if (ring != NULL) {
        api_decode_number(d, ring, "ring_inertia", &out->ring_inertia, true, 0.0);
        if (isfinite(out->ring_inertia) && !(out->ring_inertia > 0.0)) {
            api_decode_problem_at(d, "ring_inertia", "must be greater than 0");
        }
    }
    if (actuation != NULL) {
        out->actuation = actuation;
        out->actuation_at = api_arena_strdup(d->arena, d->path.data, d->path.len);
    }
}

static void decode_synchronizers(api_decoder *d, const cJSON *arr, api_gearbox *g,
                                 sync_gb_synchronizer *syncs) {
    static const char *const names[] = {"name", "shaft", "ring_inertia", "actuation", "sides"};
    static const char *const side_names[] = {"speed", "gear", "reverse", "ring_inertia",
                                             "actuation"};
    size_t i = 0, saved;
    const cJSON *s;
    g->n_speeds = 0;
    cJSON_ArrayForEach(s, arr) {
        const cJSON *f[5];
        syncs[i] = (sync_gb_synchronizer){.shaft = SIZE_MAX};
        if (element(d, s, "synchronizers", i, names, 5, f, &saved)) {
            g->sync_name[i] = name_at(d, f[0], "name");
            unique(d, g->sync_name, i, "name", "synchronizer");
            syncs[i].shaft = resolve(d, f[1], "shaft", g->shaft_name, g->gb.n_shafts, "shaft");
            side_design common;
            decode_design(d, f[2], f[3], NULL, &common);
            g->sync_actuation[i] = common.actuation; /* checked even where no side uses it */
            g->sync_actuation_at[i] = common.actuation_at;
            const cJSON *sides = array_at(d, f[4], "sides", 1, 2, true), *e;
            size_t k = 0, inner;
            cJSON_ArrayForEach(e, sides) {
                const cJSON *h[5];
                size_t sp = g->n_speeds++;
                syncs[i].sides = k + 1;
                syncs[i].gear[k] = SIZE_MAX;
                g->speed_name[sp] = NULL;
                if (element(d, e, "sides", k, side_names, 5, h, &inner)) {
                    g->speed_name[sp] = name_at(d, h[0], "speed");
                    unique(d, g->speed_name, sp, "speed", "speed (synchronizer side)");
                    syncs[i].gear[k] =
                        resolve(d, h[1], "gear", g->gear_name, g->gb.n_gears, "gear");
                    if (h[2] != NULL && !cJSON_IsBool(h[2])) {
                        api_decode_type_problem(d, "reverse", h[2], "a boolean");
                    }
                    syncs[i].reverse[k] = cJSON_IsTrue(h[2]);
                    side_design own;
                    decode_design(d, h[3], h[4], &common, &own);
                    if (!isfinite(own.ring_inertia) && h[3] == NULL) {
                        api_decode_problem_at(d, "ring_inertia",
                                              "is required (here or on the synchronizer): the "
                                              "blocker ring's inertia");
                    }
                    if (own.actuation == NULL) {
                        api_decode_problem_at(d, "actuation",
                                              "is required (here or on the synchronizer): the "
                                              "side's design, as a plan's actuation");
                    }
                    g->ring_inertia[sp] = own.ring_inertia;
                    g->actuation[sp] = own.actuation;
                    g->actuation_at[sp] = own.actuation_at;
                }
                api_path_pop(&d->path, inner);
                k++;
            }
        }
        api_path_pop(&d->path, saved);
        i++;
    }
}

static void decode_clutch(api_decoder *d, const cJSON *node, api_gearbox *g) {
    static const char *const names[] = {"shaft", "disc_inertia", "drag"};
    const cJSON *f[3];
    g->gb.input = SIZE_MAX;
    if (node == NULL) {
        api_decode_problem_at(d, "clutch", "is required (its shaft: the input)");
        return;
    }
    if (!api_decode_members(d, node, "clutch", names, 3, f)) {
        return;
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, "clutch");
    g->gb.input = resolve(d, f[0], "shaft", g->shaft_name, g->gb.n_shafts, "shaft");
    api_decode_number(d, f[1], "disc_inertia", &g->gb.clutch_disc.inertia, false, 0.0);
    decode_drag(d, f[2], &g->gb.clutch_disc.drag);
    api_path_pop(&d->path, saved);
}

/* The output: its shaft, its speed held or from the vehicle's, the vehicle's inertia. */
static void decode_output(api_decoder *d, const cJSON *node, api_gearbox *g) {
    static const char *const names[] = {"shaft", "speed", "vehicle", "inertia"};
    static const char *const vehicle_names[] = {"speed", "tyre_radius", "final_drive", "mass"};
    const cJSON *f[4], *v[4];
    g->gb.output = SIZE_MAX;
    g->omega_out = NAN;
    if (node == NULL) {
        api_decode_problem_at(d, "output",
                              "is required (its shaft, and its speed or the vehicle's)");
        return;
    }
    if (!api_decode_members(d, node, "output", names, 4, f)) {
        return;
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, "output");
    g->gb.output = resolve(d, f[0], "shaft", g->shaft_name, g->gb.n_shafts, "shaft");
    api_decode_number(d, f[3], "inertia", &g->gb.output_inertia, false, 0.0);
    if ((f[1] == NULL) == (f[2] == NULL)) {
        api_decode_problem_at(d, f[1] ? "vehicle" : NULL,
                              "give either speed (the output shaft's, rad/s) or vehicle (speed, "
                              "tyre_radius, final_drive)");
    } else if (f[1] != NULL) {
        api_decode_number(d, f[1], "speed", &g->omega_out, true, 0.0);
        if (isfinite(g->omega_out) && !(g->omega_out > 0.0)) {
            api_decode_problem_at(d, "speed", "must be greater than 0");
        }
    } else if (api_decode_members(d, f[2], "vehicle", vehicle_names, 4, v)) {
        double speed, radius, drive, mass;
        api_path_push_key(&d->path, "vehicle");
        api_decode_number(d, v[0], "speed", &speed, true, 0.0);
        api_decode_number(d, v[1], "tyre_radius", &radius, true, 0.0);
        api_decode_number(d, v[2], "final_drive", &drive, false, 1.0);
        api_decode_number(d, v[3], "mass", &mass, false, 0.0);
        const char *const m[4] = {"speed", "tyre_radius", "final_drive", "mass"};
        const double x[4] = {speed, radius, drive, mass + (v[3] == NULL)};
        for (int k = 0; k < 4; k++) {
            if (isfinite(x[k]) && !(x[k] > 0.0)) {
                api_decode_problem_at(d, m[k], "must be greater than 0");
            }
        }
        g->omega_out = speed * drive / radius; /* the wheels' speed times the final drive */
        /* the vehicle's mass seen at the output shaft: m R^2 / i_f^2 (kinetic energy kept) */
        double reflected = mass * (radius / drive) * (radius / drive);
        g->gb.output_inertia += reflected;
        if ((!isfinite(g->omega_out) || !isfinite(g->gb.output_inertia)) &&
            isfinite(speed + radius + drive + mass)) {
            api_decode_problem_at(d, NULL, "gives an output speed or inertia that overflows");
        }
    }
    api_path_pop(&d->path, saved);
}

static void decode_oil(api_decoder *d, const cJSON *node, api_gearbox *g) {
    static const char *const names[] = {"viscosity_40", "viscosity_100", "temperatures"};
    const cJSON *f[3];
    g->has_oil = node != NULL;
    if (node == NULL || !api_decode_members(d, node, "oil", names, 3, f)) {
        return;
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, "oil");
    api_decode_number(d, f[0], "viscosity_40", &g->nu40, true, 0.0);
    api_decode_number(d, f[1], "viscosity_100", &g->nu100, true, 0.0);
    if (isfinite(g->nu100) && !(g->nu100 > 0.2)) {
        api_decode_problem_at(d, "viscosity_100",
                              "must be greater than 0.2 mm^2/s (lg lg(nu + 0.8) must exist)");
    } else if (isfinite(g->nu40) && isfinite(g->nu100) && !(g->nu40 > g->nu100)) {
        api_decode_problem_at(d, "viscosity_40",
                              "must be greater than viscosity_100: oil thins as it warms");
    }
    if (array_at(d, f[2], "temperatures", 1, SYNC_GEARBOX_MAX_TEMPERATURES, true)) {
        size_t n = 0;
        const double *t =
            api_decode_number_array(d, f[2], "temperatures", &n, SYNC_GEARBOX_MAX_TEMPERATURES);
        size_t at = d->path.len;
        for (size_t k = 0; t != NULL && k < n; k++) {
            g->temperature[k] = t[k];
            if (isfinite(t[k]) && !(t[k] >= TEMPERATURE_MIN && t[k] <= TEMPERATURE_MAX)) {
                api_path_push_key(&d->path, "temperatures");
                api_path_push_index(&d->path, k);
                api_problem_add(d->problems, d->path.data,
                                "must be from -100 to 300 degC (no gear oil flows below, none "
                                "lasts above)");
                api_path_pop(&d->path, at);
            }
        }
        g->n_temperatures = t != NULL ? n : 0;
    }
    api_path_pop(&d->path, saved);
}

/* "all" or a list of {from, to} speed names (not checked when the synchronizers were refused). */
static void decode_shifts(api_decoder *d, const cJSON *node, api_gearbox *g, bool speeds_known) {
    const char *const *speeds = speeds_known ? g->speed_name : NULL;
    g->all_shifts = node == NULL || (cJSON_IsString(node) && strcmp(node->valuestring, "all") == 0);
    if (g->all_shifts) {
        return;
    }
    if (cJSON_IsString(node)) {
        api_decode_problem_at(d, "shifts", "must be \"all\" or an array of {from, to}");
        return;
    }
    const cJSON *arr = array_at(d, node, "shifts", 1, SYNC_GEARBOX_MAX_SHIFTS, true), *e;
    size_t n = arr ? (size_t)cJSON_GetArraySize(arr) : 0, i = 0, saved;
    g->shift_from = api_arena_alloc(d->arena, (n ? n : 1) * sizeof *g->shift_from);
    g->shift_to = api_arena_alloc(d->arena, (n ? n : 1) * sizeof *g->shift_to);
    if (g->shift_from == NULL || g->shift_to == NULL) {
        return;
    }
    static const char *const names[] = {"from", "to"};
    cJSON_ArrayForEach(e, arr) {
        const cJSON *f[2];
        g->shift_from[i] = g->shift_to[i] = SIZE_MAX;
        if (element(d, e, "shifts", i, names, 2, f, &saved)) {
            g->shift_from[i] = resolve(d, f[0], "from", speeds, g->n_speeds, "speed");
            g->shift_to[i] = resolve(d, f[1], "to", speeds, g->n_speeds, "speed");
            if (g->shift_from[i] != SIZE_MAX && g->shift_from[i] == g->shift_to[i]) {
                api_decode_problem_at(d, "to", "must differ from from: a shift changes the speed");
            }
        }
        api_path_pop(&d->path, saved);
        i++;
    }
    g->n_shifts = n;
}

/* An array member decoded element by element into arena memory of `size` bytes each. */
static void *members_of(api_decoder *d, const cJSON *arr, size_t size, size_t *n) {
    *n = arr ? (size_t)cJSON_GetArraySize(arr) : 0;
    return api_arena_alloc(d->arena, (*n ? *n : 1) * size);
}

bool api_decode_gearbox(api_decoder *d, const cJSON *root, api_gearbox *g) {
    static const char *const names[] = {"shafts", "oil",     "gears",         "meshes",
                                        "clutch", "output",  "synchronizers", "shifts",
                                        "limits", "horizon", "requests"};
    memset(g, 0, sizeof *g);
    const cJSON *f[11];
    if (!api_decode_members(d, root, NULL, names, 11, f)) {
        return false;
    }
    size_t before = d->problems->count, n;
    const cJSON *shafts = array_at(d, f[0], "shafts", 2, SYNC_GEARBOX_MAX_SHAFTS, true);
    const cJSON *gears = array_at(d, f[2], "gears", 1, SYNC_GEARBOX_MAX_GEARS, true);
    const cJSON *meshes = array_at(d, f[3], "meshes", 1, SYNC_GEARBOX_MAX_MESHES, true);
    const cJSON *syncs =
        array_at(d, f[6], "synchronizers", 1, SYNC_GEARBOX_MAX_SYNCHRONIZERS, true);
    sync_part *shaft = members_of(d, shafts, sizeof *shaft, &g->gb.n_shafts);
    g->shaft_name = members_of(d, shafts, sizeof *g->shaft_name, &n);
    sync_gb_gear *gear = members_of(d, gears, sizeof *gear, &g->gb.n_gears);
    g->gear_name = members_of(d, gears, sizeof *g->gear_name, &n);
    double *teeth = members_of(d, gears, sizeof *teeth, &n);
    sync_gb_mesh *mesh = members_of(d, meshes, sizeof *mesh, &g->gb.n_meshes);
    g->ratio_given = members_of(d, meshes, sizeof *g->ratio_given, &n);
    sync_gb_synchronizer *sync = members_of(d, syncs, sizeof *sync, &g->gb.n_synchronizers);
    g->sync_name = members_of(d, syncs, sizeof *g->sync_name, &n);
    if (d->arena->failed) {
        return false;
    }
    /* a list that was refused names nothing: names into it are not checked */
    g->shaft_name = shafts != NULL ? g->shaft_name : NULL;
    g->gear_name = gears != NULL ? g->gear_name : NULL;
    g->gb.shafts = shaft;
    g->gb.gears = gear;
    g->gb.meshes = mesh;
    g->gb.synchronizers = sync;
    decode_shafts(d, shafts, g, shaft);
    decode_gears(d, gears, g, gear, teeth);
    decode_meshes(d, meshes, g, mesh, teeth);
    decode_clutch(d, f[4], g);
    decode_output(d, f[5], g);
    decode_synchronizers(d, syncs, g, sync);
    decode_oil(d, f[1], g);
    if (!g->has_oil && sync_gearbox_has_drag(&g->gb, SYNC_DRAG_NONE)) {
        api_decode_problem_at(d, "oil", "is required: the parts' drag laws need its temperatures");
    }
    decode_shifts(d, f[7], g, syncs != NULL);
    if (f[8] != NULL) {
        static const char *const limit_names[] = {"t_s"};
        const cJSON *l[1];
        if (api_decode_members(d, f[8], "limits", limit_names, 1, l) && l[0] != NULL) {
            size_t saved = d->path.len;
            api_path_push_key(&d->path, "limits");
            g->has_t_s_limit = true;
            api_decode_number(d, l[0], "t_s", &g->t_s_limit, true, 0.0);
            if (isfinite(g->t_s_limit) && !(g->t_s_limit > 0.0)) {
                api_decode_problem_at(d, "t_s", "must be greater than 0");
            }
            api_path_pop(&d->path, saved);
        }
    }
    if (f[9] != NULL) {
        g->has_horizon = true;
        api_decode_number(d, f[9], "horizon", &g->horizon, true, 0.0);
        if (isfinite(g->horizon) && !(g->horizon > 0.0 && g->horizon <= SYNC_HORIZON_MAX)) {
            api_decode_problem_at(d, "horizon", "must be greater than 0 and at most 1e6 s");
        }
    }
    if (f[10] != NULL) {
        if (cJSON_IsBool(f[10])) {
            g->requests = cJSON_IsTrue(f[10]);
        } else {
            api_decode_type_problem(d, "requests", f[10], "a boolean");
        }
    }
    return d->problems->count == before && !d->arena->failed;
}
