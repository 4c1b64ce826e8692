/* api_decode_shift.c - decoding of the shift member: sleeve, actuator, detent, gaps, dog teeth. */
#include "api_request.h"

#include <math.h>
#include <string.h>

/* The member `type` of an object, when it is a string. */
static const char *type_of(const cJSON *node) {
    const cJSON *t = cJSON_IsObject(node) ? cJSON_GetObjectItemCaseSensitive(node, "type") : NULL;
    return cJSON_IsString(t) ? t->valuestring : NULL;
}

bool api_shift_by_position(const cJSON *shift) {
    const cJSON *a =
        cJSON_IsObject(shift) ? cJSON_GetObjectItemCaseSensitive(shift, "actuator") : NULL;
    const char *t = type_of(a);
    return t != NULL && strcmp(t, "position") == 0;
}

/* Numbers of an object: names[i] into dst[i] (required[i], else fallback[i]). */
static void numbers(api_decoder *d, const cJSON *const *f, const char *const *names, size_t n,
                    double *const *dst, const bool *required, const double *fallback) {
    for (size_t i = 0; i < n; i++) {
        api_decode_number(d, f[i], names[i], dst[i], required[i], fallback[i]);
    }
}

/* An object member at key: its members found (false, with a problem, when it is no object). */
static bool object_at(api_decoder *d, const cJSON *node, const char *key, const char *const *names,
                      size_t n, const cJSON **f, size_t *saved) {
    if (!api_decode_members(d, node, key, names, n, f)) {
        return false;
    }
    *saved = d->path.len;
    api_path_push_key(&d->path, key);
    return true;
}

/* An array of numbers (each one watchable by sweeps) into arena memory. */
static double *number_array(api_decoder *d, const cJSON *node, const char *key, size_t *n) {
    *n = 0;
    if (node == NULL) {
        api_decode_problem_at(d, key, "is required");
        return NULL;
    }
    if (!cJSON_IsArray(node)) {
        api_decode_type_problem(d, key, node, "an array of numbers");
        return NULL;
    }
    size_t len = (size_t)cJSON_GetArraySize(node);
    if (len > d->limits->max_table_points) {
        size_t saved = d->path.len;
        api_path_push_key(&d->path, key);
        api_problem_add(d->problems, d->path.data,
                        "must have at most %zu points (max table points)",
                        d->limits->max_table_points);
        api_path_pop(&d->path, saved);
        return NULL;
    }
    double *v = api_arena_alloc(d->arena, (len ? len : 1) * sizeof *v);
    if (v == NULL) {
        return NULL;
    }
    size_t saved = d->path.len, i = 0;
    api_path_push_key(&d->path, key);
    const cJSON *x;
    cJSON_ArrayForEach(x, node) {
        size_t inner = d->path.len;
        api_path_push_index(&d->path, i);
        api_decode_number(d, x, NULL, &v[i], true, 0.0);
        api_path_pop(&d->path, inner);
        i++;
    }
    api_path_pop(&d->path, saved);
    *n = len;
    return v;
}

static void decode_actuator(api_decoder *d, const cJSON *node, api_request *req, api_shift *sh) {
    sync_shift_spec *s = &sh->spec;
    s->actuator = SYNC_ACTUATOR_FORCE;
    if (node == NULL) {
        return;
    }
    static const char *const names[] = {"type", "target", "stiffness", "damping"};
    const cJSON *f[4];
    size_t saved;
    if (!object_at(d, node, "actuator", names, 4, f, &saved)) {
        return;
    }
    const char *t = cJSON_IsString(f[0]) ? f[0]->valuestring : NULL;
    if (t != NULL && strcmp(t, "force") == 0) {
        for (int i = 1; i < 4; i++) {
            if (f[i] != NULL) {
                api_decode_problem_at(d, names[i], "belongs to a position actuator only");
            }
        }
    } else if (t != NULL && strcmp(t, "position") == 0) {
        s->actuator = SYNC_ACTUATOR_POSITION;
        api_decode_profile(d, f[1], "target", &sh->target, &sh->target_was_number,
                           &sh->target_term_was_number, true);
        api_decode_number(d, f[2], "stiffness", &s->stiffness, true, 0.0);
        api_decode_number(d, f[3], "damping", &s->actuator_damping, false, 0.0);
    } else {
        api_decode_problem_at(d, "type",
                              f[0] == NULL ? "is required (force or position)"
                                           : "must be force or position");
    }
    (void)req;
    api_path_pop(&d->path, saved);
}

static void decode_detent(api_decoder *d, const cJSON *node, sync_detent *dt) {
    *dt = (sync_detent){.kind = SYNC_DETENT_NONE};
    if (node == NULL) {
        return;
    }
    static const char *const names[] = {"type",        "preload",   "flank_angle", "friction",
                                        "depth",       "stiffness", "offset",      "peak_force",
                                        "notch_width", "x",         "force"};
    const cJSON *f[11];
    size_t saved;
    if (!object_at(d, node, "detent", names, 11, f, &saved)) {
        return;
    }
    const char *t = cJSON_IsString(f[0]) ? f[0]->valuestring : NULL;
    static const bool uses[3][11] = {
        {1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0}, /* geometry */
        {1, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0}, /* peak */
        {1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1}  /* table */
    };
    int kind = t == NULL                    ? -1
               : strcmp(t, "geometry") == 0 ? 0
               : strcmp(t, "peak") == 0     ? 1
               : strcmp(t, "table") == 0    ? 2
                                            : -1;
    if (kind < 0) {
        api_decode_problem_at(d, "type",
                              f[0] == NULL ? "is required (geometry, peak or table)"
                                           : "must be geometry, peak or table");
        api_path_pop(&d->path, saved);
        return;
    }
    for (int i = 1; i < 11; i++) {
        if (f[i] != NULL && !uses[kind][i]) {
            api_decode_problem_at(d, names[i], "belongs to another type of detent");
        }
    }
    if (kind == 0) {
        dt->kind = SYNC_DETENT_GEOMETRY;
        double *dst[] = {&dt->preload, &dt->flank_angle, &dt->friction,
                         &dt->depth,   &dt->stiffness,   &dt->offset};
        static const bool req[] = {true, true, true, true, false, false};
        static const double fb[] = {0, 0, 0, 0, 0, 0};
        numbers(d, f + 1, names + 1, 6, dst, req, fb);
    } else if (kind == 1) {
        dt->kind = SYNC_DETENT_PEAK;
        api_decode_number(d, f[6], "offset", &dt->offset, false, 0.0);
        api_decode_number(d, f[7], "peak_force", &dt->peak_force, true, 0.0);
        api_decode_number(d, f[8], "notch_width", &dt->notch_width, true, 0.0);
    } else {
        dt->kind = SYNC_DETENT_TABLE;
        dt->x = number_array(d, f[9], "x", &dt->n);
        dt->force = number_array(d, f[10], "force", &dt->n_force);
        if (dt->x == NULL || dt->force == NULL) {
            dt->kind = SYNC_DETENT_NONE; /* its problem is reported */
        }
    }
    api_path_pop(&d->path, saved);
}

static void decode_presync(api_decoder *d, const cJSON *node, sync_shift_spec *s) {
    s->film = SYNC_FILM_NONE;
    if (node == NULL) {
        return; /* the ring sits at its index position from the start */
    }
    static const char *const names[] = {"index_angle", "ring_angle", "oil_film"};
    const cJSON *f[3];
    size_t saved;
    if (!object_at(d, node, "presync", names, 3, f, &saved)) {
        return;
    }
    api_decode_number(d, f[0], "index_angle", &s->index_angle, true, 0.0);
    api_decode_number(d, f[1], "ring_angle", &s->ring_angle, false, 0.0);
    if (f[2] != NULL) {
        static const char *const fn[] = {"delay",           "viscosity",  "thickness",
                                         "final_thickness", "land_width", "lands"};
        const cJSON *g[6];
        size_t inner;
        if (object_at(d, f[2], "oil_film", fn, 6, g, &inner)) {
            if (g[0] != NULL) {
                s->film = SYNC_FILM_DELAY;
                api_decode_number(d, g[0], "delay", &s->film_delay, true, 0.0);
                for (int i = 1; i < 6; i++) {
                    if (g[i] != NULL) {
                        api_decode_problem_at(d, fn[i],
                                              "give either delay or the squeeze film's members");
                    }
                }
            } else {
                s->film = SYNC_FILM_SQUEEZE;
                double *dst[] = {&s->viscosity, &s->film_thickness, &s->film_final, &s->land_width,
                                 &s->lands};
                static const bool req[] = {true, true, true, false, false};
                static const double fb[] = {0, 0, 0, -1.0, 1.0};
                numbers(d, g + 1, fn + 1, 5, dst, req, fb);
            }
            api_path_pop(&d->path, inner);
        }
    }
    api_path_pop(&d->path, saved);
}

static void decode_dog(api_decoder *d, const cJSON *node, api_shift *sh) {
    sync_shift_spec *s = &sh->spec;
    static const char *const names[] = {"gap",   "chamfer_angle", "radius", "friction",
                                        "depth", "teeth",         "pitch",  "position"};
    const cJSON *f[8];
    size_t saved;
    if (node == NULL) {
        api_decode_problem_at(d, "dog",
                              "is required (gap, chamfer_angle, radius, friction, depth, teeth "
                              "or pitch, position)");
        s->dog_angle = NAN;
        return;
    }
    if (!object_at(d, node, "dog", names, 8, f, &saved)) {
        return;
    }
    double *dst[] = {&s->dog_gap, &s->dog_angle, &s->dog_radius, &s->dog_friction, &s->dog_depth};
    static const bool req[] = {true, true, true, true, true};
    static const double fb[] = {0, 0, 0, 0, 0};
    numbers(d, f, names, 5, dst, req, fb);
    if ((f[5] == NULL) == (f[6] == NULL)) {
        api_decode_problem_at(d, f[5] ? "pitch" : NULL,
                              f[5] ? "give either teeth or pitch, not both"
                                   : "needs teeth (a count) or pitch (rad)");
        s->dog_pitch = NAN;
    } else if (f[5] != NULL) {
        sh->teeth_given = true;
        api_decode_number(d, f[5], "teeth", &sh->teeth, true, 0.0);
    } else {
        api_decode_number(d, f[6], "pitch", &s->dog_pitch, true, 0.0);
    }
    const cJSON *p = f[7];
    if (p == NULL) {
        api_decode_problem_at(d, "position",
                              "is required: the sleeve tooth's angle ahead of a dog tooth's tip "
                              "(rad), or {\"distribution\": \"uniform\"} over one pitch");
        s->dog_position = NAN;
    } else if (cJSON_IsObject(p)) {
        static const char *const pn[] = {"distribution", "samples"};
        const cJSON *g[2];
        size_t inner;
        if (object_at(d, p, "position", pn, 2, g, &inner)) {
            if (!(cJSON_IsString(g[0]) && strcmp(g[0]->valuestring, "uniform") == 0)) {
                api_decode_problem_at(d, "distribution",
                                      g[0] == NULL ? "is required (uniform)" : "must be uniform");
            }
            api_decode_count(d, g[1], "samples", &sh->distribution_samples,
                             API_DEFAULT_BUMP_POSITIONS, 1, d->limits->max_tolerance_samples,
                             "the server's max-tolerance-samples");
            sh->distribution = true;
            s->dog_position = 0.0;
            api_path_pop(&d->path, inner);
        }
    } else {
        api_decode_number(d, p, "position", &s->dog_position, true, 0.0);
    }
    api_path_pop(&d->path, saved);
}

void api_decode_shift(api_decoder *d, const cJSON *node, api_request *req) {
    api_shift *sh = api_arena_alloc(d->arena, sizeof *sh);
    req->shift = sh;
    if (sh == NULL) {
        return;
    }
    static const char *const names[] = {"mass",     "damping", "actuator",    "detent",
                                        "cone_gap", "presync", "blocker_gap", "blocker_depth",
                                        "dog",      "travel",  "samples",     "bump_share"};
    const cJSON *f[12];
    if (!api_decode_members(d, node, "shift", names, 12, f)) {
        req->shift = NULL;
        return;
    }
    sync_shift_spec *s = &sh->spec;
    size_t saved = d->path.len;
    api_path_push_key(&d->path, "shift");
    api_decode_number(d, f[0], "mass", &s->mass, true, 0.0);
    api_decode_number(d, f[1], "damping", &s->damping, false, 0.0);
    decode_actuator(d, f[2], req, sh);
    decode_detent(d, f[3], &s->detent);
    api_decode_number(d, f[4], "cone_gap", &s->cone_gap, true, 0.0);
    decode_presync(d, f[5], s);
    api_decode_number(d, f[6], "blocker_gap", &s->blocker_gap, true, 0.0);
    api_decode_number(d, f[7], "blocker_depth", &s->blocker_depth, true, 0.0);
    decode_dog(d, f[8], sh);
    api_decode_number(d, f[9], "travel", &s->travel, true, 0.0);
    size_t most = d->limits->max_samples / SYNC_PHASES;
    api_decode_count(d, f[10], "samples", &sh->samples, API_DEFAULT_SHIFT_SAMPLES, 0,
                     most > 1 ? most : 2, "the server's max-samples (over seven phases)");
    if (sh->samples == 1) {
        api_decode_problem_at(d, "samples", "must be 0 (no trajectory) or at least 2 (per phase)");
    }
    api_decode_number(d, f[11], "bump_share", &s->bump_share, false, 1.0 / 3.0);
    api_path_pop(&d->path, saved);
}
