/* api_decode.c - strict decoding of requests into core structures, a JSON Pointer per problem. */
#include "api_internal.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* The current pointer with one more key, for a problem about a member. */
static const char *path_with(api_decoder *d, const char *key, size_t *saved) {
    *saved = d->path.len;
    if (key != NULL) {
        api_path_push_key(&d->path, key);
    }
    return d->path.data ? d->path.data : "";
}

static void problem_at(api_decoder *d, const char *key, const char *detail) {
    size_t saved;
    const char *p = path_with(d, key, &saved);
    api_problem_add(d->problems, p, "%s", detail);
    api_path_pop(&d->path, saved);
}

static const char *json_type_name(const cJSON *n) {
    if (cJSON_IsObject(n)) {
        return "an object";
    }
    if (cJSON_IsArray(n)) {
        return "an array";
    }
    if (cJSON_IsString(n)) {
        return "a string";
    }
    if (cJSON_IsNumber(n)) {
        return "a number";
    }
    if (cJSON_IsBool(n)) {
        return "a boolean";
    }
    return "null";
}

static void type_problem(api_decoder *d, const char *key, const cJSON *n, const char *expected) {
    size_t saved;
    const char *p = path_with(d, key, &saved);
    api_problem_add(d->problems, p, "must be %s, not %s", expected, json_type_name(n));
    api_path_pop(&d->path, saved);
}

/*
 * Checks that node is an object whose members are among names[0..n); writes the first of each
 * to found[] (NULL when absent) and adds a problem for unknown and duplicate members.
 */
static bool members(api_decoder *d, const cJSON *node, const char *key, const char *const *names,
                    size_t n, const cJSON **found) {
    for (size_t i = 0; i < n; i++) {
        found[i] = NULL;
    }
    if (!cJSON_IsObject(node)) {
        type_problem(d, key, node, "an object");
        return false;
    }
    size_t saved = d->path.len;
    if (key != NULL) {
        api_path_push_key(&d->path, key);
    }
    const cJSON *child;
    cJSON_ArrayForEach(child, node) {
        const char *name = child->string ? child->string : "";
        size_t i = 0;
        while (i < n && strcmp(names[i], name) != 0) {
            i++;
        }
        if (i == n) {
            char expected[256];
            size_t len = 0;
            for (size_t k = 0; k < n && len + strlen(names[k]) + 3 < sizeof expected; k++) {
                len += (size_t)snprintf(expected + len, sizeof expected - len, "%s%s",
                                        k ? ", " : "", names[k]);
            }
            size_t inner = d->path.len;
            api_path_push_key(&d->path, name);
            api_problem_add(d->problems, d->path.data ? d->path.data : "",
                            "unknown member (expected one of: %s)", expected);
            api_path_pop(&d->path, inner);
        } else if (found[i] != NULL) {
            problem_at(d, name, "duplicate member");
        } else {
            found[i] = child;
        }
    }
    api_path_pop(&d->path, saved);
    return true;
}

static void bind_watch(api_decoder *d, const cJSON *node, double *dst) {
    for (size_t i = 0; i < d->n_watch; i++) {
        if (d->watch[i].node == node) {
            d->watch[i].slot = dst;
        }
    }
}

/* A finite number at member key of the current object; NaN and a problem otherwise. */
static void number(api_decoder *d, const cJSON *node, const char *key, double *dst, bool required,
                   double fallback) {
    if (node == NULL) {
        *dst = fallback;
        if (required) {
            problem_at(d, key, "is required");
            *dst = NAN;
        }
        return;
    }
    if (!cJSON_IsNumber(node)) {
        type_problem(d, key, node, "a number");
        *dst = NAN;
        return;
    }
    *dst = node->valuedouble;
    if (!isfinite(*dst)) {
        problem_at(d, key, "must be a finite number (it is out of the range of a double)");
    }
    bind_watch(d, node, dst);
}

/* A non-negative integer at most max. */
static void count(api_decoder *d, const cJSON *node, const char *key, size_t *dst, size_t fallback,
                  size_t min, size_t max, const char *limit_name) {
    *dst = fallback;
    if (node == NULL) {
        return;
    }
    if (!cJSON_IsNumber(node)) {
        type_problem(d, key, node, "an integer");
        return;
    }
    double x = node->valuedouble;
    size_t saved;
    const char *p = path_with(d, key, &saved);
    if (!isfinite(x) || x != floor(x)) {
        api_problem_add(d->problems, p, "must be an integer");
    } else if (x < (double)min) {
        api_problem_add(d->problems, p, "must be at least %zu", min);
    } else if (x > (double)max) {
        api_problem_add(d->problems, p, "must be at most %zu (%s)", max, limit_name);
    } else {
        *dst = (size_t)x;
    }
    api_path_pop(&d->path, saved);
}

/* An array of finite numbers into arena memory; *n gets its length. */
static double *number_array(api_decoder *d, const cJSON *node, const char *key, size_t *n,
                            size_t max) {
    *n = 0;
    if (!cJSON_IsArray(node)) {
        type_problem(d, key, node, "an array of numbers");
        return NULL;
    }
    size_t len = (size_t)cJSON_GetArraySize(node);
    if (len > max) {
        size_t saved;
        const char *p = path_with(d, key, &saved);
        api_problem_add(d->problems, p, "must have at most %zu elements", max);
        api_path_pop(&d->path, saved);
        return NULL;
    }
    double *out = api_arena_alloc(d->arena, (len ? len : 1) * sizeof *out);
    if (out == NULL) {
        return NULL;
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, key);
    size_t i = 0;
    const cJSON *child;
    cJSON_ArrayForEach(child, node) {
        size_t inner = d->path.len;
        api_path_push_index(&d->path, i);
        if (!cJSON_IsNumber(child)) {
            api_problem_add(d->problems, d->path.data, "must be a number, not %s",
                            json_type_name(child));
            out[i] = NAN;
        } else {
            out[i] = child->valuedouble;
            if (!isfinite(out[i])) {
                api_problem_add(d->problems, d->path.data,
                                "must be a finite number (it is out of the range of a double)");
            }
            bind_watch(d, child, &out[i]);
        }
        api_path_pop(&d->path, inner);
        i++;
    }
    api_path_pop(&d->path, saved);
    *n = len;
    return out;
}

/* One term object at the current path (already pushed); false leaves *t a zero constant. */
static bool term(api_decoder *d, const cJSON *node, sync_term *t) {
    *t = (sync_term){.kind = SYNC_TERM_CONSTANT};
    const cJSON *ty = NULL;
    if (!cJSON_IsObject(node)) {
        type_problem(d, NULL, node, "a term object or a number");
        return false;
    }
    ty = cJSON_GetObjectItemCaseSensitive(node, "type");
    if (ty == NULL) {
        problem_at(d, "type", "is required (constant, harmonic, polynomial or table)");
        return false;
    }
    if (!cJSON_IsString(ty)) {
        type_problem(d, "type", ty, "a string");
        return false;
    }
    size_t before = d->problems->count;
    const char *kind = ty->valuestring;
    if (strcmp(kind, "constant") == 0) {
        static const char *const names[] = {"type", "value"};
        const cJSON *f[2];
        members(d, node, NULL, names, 2, f);
        t->kind = SYNC_TERM_CONSTANT;
        number(d, f[1], "value", &t->u.constant.value, true, 0.0);
    } else if (strcmp(kind, "harmonic") == 0) {
        static const char *const names[] = {"type", "amplitude", "angular_frequency", "phase"};
        const cJSON *f[4];
        members(d, node, NULL, names, 4, f);
        t->kind = SYNC_TERM_HARMONIC;
        number(d, f[1], "amplitude", &t->u.harmonic.amplitude, true, 0.0);
        number(d, f[2], "angular_frequency", &t->u.harmonic.angular_frequency, true, 0.0);
        number(d, f[3], "phase", &t->u.harmonic.phase, false, 0.0);
    } else if (strcmp(kind, "polynomial") == 0) {
        static const char *const names[] = {"type", "coefficients"};
        const cJSON *f[2];
        members(d, node, NULL, names, 2, f);
        t->kind = SYNC_TERM_POLYNOMIAL;
        if (f[1] == NULL) {
            problem_at(d, "coefficients", "is required");
        } else if (cJSON_IsArray(f[1]) && (cJSON_GetArraySize(f[1]) < 1 ||
                                           cJSON_GetArraySize(f[1]) > SYNC_POLY_MAX_DEGREE + 1)) {
            problem_at(d, "coefficients", "must have 1 to 9 coefficients (degree at most 8)");
        } else {
            size_t n;
            double *c = number_array(d, f[1], "coefficients", &n, SYNC_POLY_MAX_DEGREE + 1);
            if (c != NULL) {
                /* The term keeps its own copy; a sweep must write into it, not into c. */
                for (size_t k = 0; k < n; k++) {
                    t->u.polynomial.coef[k] = c[k];
                    for (size_t w = 0; w < d->n_watch; w++) {
                        if (d->watch[w].slot == &c[k]) {
                            d->watch[w].slot = &t->u.polynomial.coef[k];
                        }
                    }
                }
                t->u.polynomial.count = n;
            }
        }
    } else if (strcmp(kind, "table") == 0) {
        static const char *const names[] = {"type", "t", "value"};
        const cJSON *f[3];
        members(d, node, NULL, names, 3, f);
        t->kind = SYNC_TERM_TABLE;
        size_t nt = 0, nv = 0;
        double *ts = NULL, *vs = NULL;
        if (f[1] == NULL) {
            problem_at(d, "t", "is required");
        } else {
            ts = number_array(d, f[1], "t", &nt, d->limits->max_table_points);
        }
        if (f[2] == NULL) {
            problem_at(d, "value", "is required");
        } else {
            vs = number_array(d, f[2], "value", &nv, d->limits->max_table_points);
        }
        if (ts == NULL || vs == NULL) {
            *t = (sync_term){.kind = SYNC_TERM_CONSTANT};
            return false;
        }
        double *cum = api_arena_alloc(d->arena, 2 * (nt ? nt : 1) * sizeof *cum);
        if (cum == NULL) {
            *t = (sync_term){.kind = SYNC_TERM_CONSTANT};
            return false;
        }
        t->u.table.t = ts;
        t->u.table.value = vs;
        t->u.table.n = nt;
        t->u.table.n_value = nv;
        t->u.table.cum1 = cum;
        t->u.table.cum2 = cum + (nt ? nt : 1);
    } else {
        problem_at(d, "type", "must be one of: constant, harmonic, polynomial, table");
        return false;
    }
    if (d->problems->count != before) {
        if (t->kind == SYNC_TERM_TABLE || t->kind == SYNC_TERM_POLYNOMIAL) {
            *t = (sync_term){.kind = SYNC_TERM_CONSTANT}; /* keep core checks off a broken term */
        }
        return false;
    }
    return true;
}

/* A profile: a number (one constant term) or an array of terms. */
static void profile(api_decoder *d, const cJSON *node, const char *key, sync_load load,
                    api_request *req, bool required) {
    sync_profile *p = load == SYNC_LOAD_VEHICLE ? &req->sys.vehicle
                      : load == SYNC_LOAD_DRAG  ? &req->sys.drag
                                                : &req->sys.control;
    *p = (sync_profile){NULL, 0};
    req->profile_was_number[load] = false;
    if (node == NULL) {
        if (required) {
            problem_at(d, key, "is required (a number or an array of terms)");
        }
        return;
    }
    if (cJSON_IsNumber(node)) {
        sync_term *t = api_arena_alloc(d->arena, sizeof *t);
        if (t == NULL) {
            return;
        }
        t->kind = SYNC_TERM_CONSTANT;
        number(d, node, key, &t->u.constant.value, true, 0.0);
        req->profile_was_number[load] = true;
        *p = (sync_profile){t, 1};
        return;
    }
    if (!cJSON_IsArray(node)) {
        type_problem(d, key, node, "a number or an array of terms");
        return;
    }
    size_t n = (size_t)cJSON_GetArraySize(node);
    if (n > SYNC_MAX_TERMS) {
        problem_at(d, key, "must have at most 64 terms");
        return;
    }
    sync_term *terms = api_arena_alloc(d->arena, (n ? n : 1) * sizeof *terms);
    unsigned char *plain = api_arena_alloc(d->arena, n ? n : 1);
    if (terms == NULL || plain == NULL) {
        return;
    }
    req->term_was_number[load] = plain;
    size_t saved = d->path.len;
    api_path_push_key(&d->path, key);
    size_t i = 0;
    const cJSON *child;
    cJSON_ArrayForEach(child, node) {
        size_t inner = d->path.len;
        api_path_push_index(&d->path, i);
        if (cJSON_IsNumber(child)) {
            plain[i] = 1;
            terms[i].kind = SYNC_TERM_CONSTANT;
            number(d, child, NULL, &terms[i].u.constant.value, true, 0.0);
        } else {
            term(d, child, &terms[i]);
        }
        api_path_pop(&d->path, inner);
        i++;
    }
    api_path_pop(&d->path, saved);
    *p = (sync_profile){terms, n};
}

static const char *member_suffix(const sync_issue *is, const sync_term *t, char *buf, size_t n) {
    switch (is->member) {
        case SYNC_MEMBER_NONE:
            return "";
        case SYNC_MEMBER_VALUE:
            if (t != NULL && t->kind == SYNC_TERM_TABLE && is->index != SIZE_MAX) {
                snprintf(buf, n, "/value/%zu", is->index);
                return buf;
            }
            return "/value";
        case SYNC_MEMBER_AMPLITUDE:
            return "/amplitude";
        case SYNC_MEMBER_ANGULAR_FREQUENCY:
            return "/angular_frequency";
        case SYNC_MEMBER_PHASE:
            return "/phase";
        case SYNC_MEMBER_COEFFICIENTS:
            if (is->index == SIZE_MAX) {
                return "/coefficients";
            }
            snprintf(buf, n, "/coefficients/%zu", is->index);
            return buf;
        case SYNC_MEMBER_TABLE_T:
            if (is->index == SIZE_MAX) {
                return "/t";
            }
            snprintf(buf, n, "/t/%zu", is->index);
            return buf;
        case SYNC_MEMBER_TABLE_VALUE_ARRAY:
            return "/value";
    }
    return "";
}

static const char *reason_text(const sync_issue *is, const api_request *req, char *buf, size_t n) {
    switch (is->reason) {
        case SYNC_ERR_NOT_FINITE:
            return "must be a finite number";
        case SYNC_ERR_NOT_POSITIVE:
            return "must be greater than 0";
        case SYNC_ERR_GEAR_STEP_LE_ONE:
            return "must be greater than 1";
        case SYNC_ERR_GEAR_STEP_LE_RATIO:
            snprintf(buf, n, "must be greater than speed.ring_ratio (%.17g)", is->bound);
            return buf;
        case SYNC_ERR_POLY_DEGREE:
            return "must have 1 to 9 coefficients (degree at most 8)";
        case SYNC_ERR_TABLE_EMPTY:
            return "must have at least one point";
        case SYNC_ERR_TABLE_LENGTH: {
            const sync_profile *p = is->load == SYNC_LOAD_VEHICLE ? &req->sys.vehicle
                                    : is->load == SYNC_LOAD_DRAG  ? &req->sys.drag
                                                                  : &req->sys.control;
            const sync_term *t = &p->terms[is->term];
            snprintf(buf, n, "must have as many values as t has times (%zu values, %zu times)",
                     t->u.table.n_value, t->u.table.n);
            return buf;
        }
        case SYNC_ERR_TABLE_NEGATIVE_TIME:
            return "must be at least 0";
        case SYNC_ERR_TABLE_NOT_INCREASING:
            return "must be greater than the time before it (times strictly increase)";
        case SYNC_ERR_NOT_CONSTANT:
            return "must be a constant term: /v1/pareto needs constant vehicle and drag torques";
        case SYNC_ERR_CONTROL_MAX_LE_LOAD:
            snprintf(buf, n,
                     "must be greater than vehicle + drag (%.17g N*m): otherwise no control "
                     "synchronizes (eq. 23)",
                     is->bound);
            return buf;
        case SYNC_ERR_WEIGHT_RANGE:
            return "must be greater than 0 and less than 1";
        case SYNC_ERR_TOO_MANY_TERMS:
            return "must have at most 64 terms";
        case SYNC_ERR_BAD_SPLIT:
            return "must be one of: constant, uniform, gear_steady";
        case SYNC_ERR_ABOVE_LIMIT:
            snprintf(buf, n,
                     "must be at most %g s, the longest horizon searched (it keeps the search's "
                     "derivative bounds finite; a synchronization takes well under a second)",
                     is->bound);
            return buf;
        case SYNC_ERR_IMPULSE_RANGE: {
            char v[API_DOUBLE_MAX + 1];
            v[api_format_double(is->bound, v)] = '\0';
            snprintf(buf, n,
                     "enters the impulse omega*[J_v*(r-1) + J_r*(r-r1)], which comes to %s N*m*s: "
                     "not a finite normal number (it under- or overflows); state the inertias "
                     "and speeds in units closer together",
                     v);
            return buf;
        }
        case SYNC_ERR_SPEED_RANGE:
            return "makes the final speed gear_step*omega overflow double precision";
        default:
            return sync_status_name(is->reason);
    }
}

static void issue_pointer(api_buf *out, const sync_issue *is, const api_request *req) {
    static const char *const fields[] = {"/inertia/sleeve", "/inertia/ring",     "/inertia/gear",
                                         "/speed/omega",    "/speed/ring_ratio", "/speed/gear_step",
                                         "/angle0/sleeve",  "/angle0/ring",      "/angle0/gear"};
    char buf[64];
    switch (is->field) {
        case SYNC_FIELD_TERM: {
            const sync_profile *p = is->load == SYNC_LOAD_VEHICLE ? &req->sys.vehicle
                                    : is->load == SYNC_LOAD_DRAG  ? &req->sys.drag
                                                                  : &req->sys.control;
            api_buf_printf(out, "/loads/%s", api_load_name(is->load));
            if (!req->profile_was_number[is->load]) {
                api_buf_printf(out, "/%zu", is->term);
                const unsigned char *plain = req->term_was_number[is->load];
                if (plain == NULL || !plain[is->term]) {
                    api_buf_puts(out, member_suffix(is, &p->terms[is->term], buf, sizeof buf));
                }
            }
            return;
        }
        case SYNC_FIELD_PROFILE:
            api_buf_printf(out, "/loads/%s", api_load_name(is->load));
            return;
        case SYNC_FIELD_SPLIT:
            api_buf_puts(out, "/split");
            return;
        case SYNC_FIELD_HORIZON:
            api_buf_puts(out, "/horizon");
            return;
        case SYNC_FIELD_CONTROL_MAX:
            api_buf_puts(out, "/control_max");
            return;
        case SYNC_FIELD_TIME_WEIGHT:
            api_buf_puts(out, "/time_weight");
            return;
        default:
            api_buf_puts(out, fields[is->field]);
            return;
    }
}

static bool prepare_tables(sync_profile *p) {
    for (size_t i = 0; i < p->count; i++) {
        if (sync_term_prepare((sync_term *)&p->terms[i]) != SYNC_OK) {
            return false;
        }
    }
    return true;
}

bool api_revalidate(api_decoder *d, api_request *req, api_kind kind, bool prepare) {
    sync_issue issues[64];
    size_t n = kind == API_KIND_PLAN ? sync_validate(&req->sys, &req->opt, issues, 64)
                                     : sync_validate_pareto(&req->sys, req->control_max,
                                                            req->time_weight, issues, 64);
    size_t base = d->path.len, decoded = d->problems->count;
    for (size_t i = 0; i < n && i < 64; i++) {
        issue_pointer(&d->path, &issues[i], req);
        const char *p = d->path.data ? d->path.data : "";
        if (!api_problems_has(d->problems, p, decoded)) { /* already named by the decoding */
            char buf[320];
            api_problem_add(d->problems, p, "%s", reason_text(&issues[i], req, buf, sizeof buf));
        }
        api_path_pop(&d->path, base);
    }
    if (n > 64) {
        api_problem_add(d->problems, d->path.data ? d->path.data : "",
                        "%zu more problems of the same kinds", n - 64);
    }
    if (prepare && d->problems->count == 0) {
        prepare_tables(&req->sys.vehicle);
        prepare_tables(&req->sys.drag);
        prepare_tables(&req->sys.control);
    }
    return d->problems->count == 0;
}

/*
 * An object of three numbers (inertia, speed, angle0) at member key. Required: the object and
 * its members must be there, and are NaN (reported) when not; otherwise both default to 0.
 */
static void number_triple(api_decoder *d, const cJSON *node, const char *key,
                          const char *const names[3], double *dst[3], bool required) {
    const cJSON *g[3];
    if (node == NULL) {
        for (int i = 0; i < 3; i++) {
            *dst[i] = required ? (double)NAN : 0.0;
        }
        if (required) {
            problem_at(d, key, "is required");
        }
        return;
    }
    if (!members(d, node, key, names, 3, g)) {
        return;
    }
    size_t saved = d->path.len;
    api_path_push_key(&d->path, key);
    for (int i = 0; i < 3; i++) {
        number(d, g[i], names[i], dst[i], required, 0.0);
    }
    api_path_pop(&d->path, saved);
}

bool api_decode_request(api_decoder *d, const cJSON *node, api_kind kind, api_request *req) {
    static const char *const plan_names[] = {"inertia",  "speed",   "angle0",  "loads",
                                             "split",    "samples", "horizon", "control_max",
                                             "gradient", "sweep"};
    static const char *const pareto_names[] = {"inertia",     "speed",  "angle0",     "loads",
                                               "control_max", "points", "time_weight"};
    static const char *const inertia_names[] = {"sleeve", "ring", "gear"};
    static const char *const speed_names[] = {"omega", "ring_ratio", "gear_step"};
    static const char *const load_names[] = {"vehicle", "drag", "control"};
    memset(req, 0, sizeof *req);
    req->opt = (sync_options){.split = SYNC_SPLIT_CONSTANT, .horizon = 60.0};
    req->samples = 101;
    req->points = 51;
    req->time_weight = 0.5;
    const cJSON *f[10];
    if (kind == API_KIND_PLAN) {
        if (!members(d, node, NULL, plan_names, d->allow_sweep ? 10 : 9, f)) {
            return false;
        }
    } else if (!members(d, node, NULL, pareto_names, 7, f)) {
        return false;
    }
    double *inertia[3] = {&req->sys.inertia_sleeve, &req->sys.inertia_ring, &req->sys.inertia_gear};
    double *speed[3] = {&req->sys.omega, &req->sys.ring_ratio, &req->sys.gear_step};
    double *angle[3] = {&req->sys.angle0_sleeve, &req->sys.angle0_ring, &req->sys.angle0_gear};
    number_triple(d, f[0], "inertia", inertia_names, inertia, true);
    number_triple(d, f[1], "speed", speed_names, speed, true);
    number_triple(d, f[2], "angle0", inertia_names, angle, false);
    const cJSON *g[3];
    if (f[3] == NULL) {
        problem_at(d, "loads", "is required");
    } else if (members(d, f[3], "loads", load_names, 3, g)) {
        size_t saved = d->path.len;
        api_path_push_key(&d->path, "loads");
        profile(d, g[0], "vehicle", SYNC_LOAD_VEHICLE, req, true);
        profile(d, g[1], "drag", SYNC_LOAD_DRAG, req, true);
        profile(d, g[2], "control", SYNC_LOAD_CONTROL, req, kind == API_KIND_PLAN);
        api_path_pop(&d->path, saved);
    }
    if (kind == API_KIND_PLAN) {
        if (f[4] != NULL) {
            const char *s = cJSON_IsString(f[4]) ? f[4]->valuestring : NULL;
            if (s == NULL) {
                type_problem(d, "split", f[4], "a string");
            } else if (strcmp(s, "constant") == 0) {
                req->opt.split = SYNC_SPLIT_CONSTANT;
            } else if (strcmp(s, "uniform") == 0) {
                req->opt.split = SYNC_SPLIT_UNIFORM;
            } else if (strcmp(s, "gear_steady") == 0) {
                req->opt.split = SYNC_SPLIT_GEAR_STEADY;
            } else {
                problem_at(d, "split", "must be one of: constant, uniform, gear_steady");
            }
        }
        count(d, f[5], "samples", &req->samples, 101, 0, d->limits->max_samples,
              "the server's max-samples");
        if (req->samples == 1) {
            problem_at(d, "samples", "must be 0 (no trajectory) or at least 2 (both ends)");
        }
        number(d, f[6], "horizon", &req->opt.horizon, false, 60.0);
        if (f[7] != NULL) {
            number(d, f[7], "control_max", &req->opt.control_max, false, 0.0);
            req->opt.has_control_max = true;
        }
        if (f[8] != NULL) {
            if (cJSON_IsBool(f[8])) {
                req->gradient = cJSON_IsTrue(f[8]);
            } else {
                type_problem(d, "gradient", f[8], "a boolean");
            }
        }
    } else {
        if (f[4] == NULL) {
            problem_at(d, "control_max", "is required");
            req->control_max = NAN;
        } else {
            number(d, f[4], "control_max", &req->control_max, true, 0.0);
        }
        count(d, f[5], "points", &req->points, 51, 1, d->limits->max_sweep_points,
              "the server's max-sweep-points");
        number(d, f[6], "time_weight", &req->time_weight, false, 0.5);
    }
    if (d->arena->failed) {
        return false;
    }
    return api_revalidate(d, req, kind, true);
}
