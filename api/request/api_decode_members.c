/* api_decode_members.c - decoding's steps: members, numbers, counts, terms, profiles. */
#include "api_request.h"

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

void api_decode_problem_at(api_decoder *d, const char *key, const char *detail) {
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

void api_decode_type_problem(api_decoder *d, const char *key, const cJSON *n,
                             const char *expected) {
    size_t saved;
    const char *p = path_with(d, key, &saved);
    api_problem_add(d->problems, p, "must be %s, not %s", expected, json_type_name(n));
    api_path_pop(&d->path, saved);
}

/*
 * Checks that node is an object whose members are among names[0..n); writes the first of each
 * to found[] (NULL when absent) and adds a problem for unknown and duplicate members.
 */
bool api_decode_members(api_decoder *d, const cJSON *node, const char *key,
                        const char *const *names, size_t n, const cJSON **found) {
    for (size_t i = 0; i < n; i++) {
        found[i] = NULL;
    }
    if (!cJSON_IsObject(node)) {
        api_decode_type_problem(d, key, node, "an object");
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
            api_decode_problem_at(d, name, "duplicate member");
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
void api_decode_number(api_decoder *d, const cJSON *node, const char *key, double *dst,
                       bool required, double fallback) {
    if (node == NULL) {
        *dst = fallback;
        if (required) {
            api_decode_problem_at(d, key, "is required");
            *dst = NAN;
        }
        return;
    }
    if (!cJSON_IsNumber(node)) {
        api_decode_type_problem(d, key, node, "a number");
        *dst = NAN;
        return;
    }
    *dst = node->valuedouble;
    if (!isfinite(*dst)) {
        api_decode_problem_at(d, key,
                              "must be a finite number (it is out of the range of a double)");
    }
    bind_watch(d, node, dst);
}

/* A non-negative integer from min to max at member key (fallback when absent); a problem naming
 * limit_name when it is above max. */
void api_decode_count(api_decoder *d, const cJSON *node, const char *key, size_t *dst,
                      size_t fallback, size_t min, size_t max, const char *limit_name) {
    *dst = fallback;
    if (node == NULL) {
        return;
    }
    if (!cJSON_IsNumber(node)) {
        api_decode_type_problem(d, key, node, "an integer");
        return;
    }
    double x = node->valuedouble;
    size_t saved;
    const char *p = path_with(d, key, &saved);
    if (!isfinite(x) || x != floor(x) || (node->type & API_JSON_FRACTION) != 0) {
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

/* (api_request.h) */
double *api_decode_number_array(api_decoder *d, const cJSON *node, const char *key, size_t *n,
                                size_t max) {
    *n = 0;
    if (!cJSON_IsArray(node)) {
        api_decode_type_problem(d, key, node, "an array of numbers");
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
    if (key != NULL) {
        api_path_push_key(&d->path, key);
    }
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
        api_decode_type_problem(d, NULL, node, "a term object or a number");
        return false;
    }
    ty = cJSON_GetObjectItemCaseSensitive(node, "type");
    if (ty == NULL) {
        api_decode_problem_at(d, "type", "is required (constant, harmonic, polynomial or table)");
        return false;
    }
    if (!cJSON_IsString(ty)) {
        api_decode_type_problem(d, "type", ty, "a string");
        return false;
    }
    size_t before = d->problems->count;
    const char *kind = ty->valuestring;
    if (strcmp(kind, "constant") == 0) {
        static const char *const names[] = {"type", "value"};
        const cJSON *f[2];
        api_decode_members(d, node, NULL, names, 2, f);
        t->kind = SYNC_TERM_CONSTANT;
        api_decode_number(d, f[1], "value", &t->u.constant.value, true, 0.0);
    } else if (strcmp(kind, "harmonic") == 0) {
        static const char *const names[] = {"type", "amplitude", "angular_frequency", "phase"};
        const cJSON *f[4];
        api_decode_members(d, node, NULL, names, 4, f);
        t->kind = SYNC_TERM_HARMONIC;
        api_decode_number(d, f[1], "amplitude", &t->u.harmonic.amplitude, true, 0.0);
        api_decode_number(d, f[2], "angular_frequency", &t->u.harmonic.angular_frequency, true,
                          0.0);
        api_decode_number(d, f[3], "phase", &t->u.harmonic.phase, false, 0.0);
    } else if (strcmp(kind, "polynomial") == 0) {
        static const char *const names[] = {"type", "coefficients"};
        const cJSON *f[2];
        api_decode_members(d, node, NULL, names, 2, f);
        t->kind = SYNC_TERM_POLYNOMIAL;
        if (f[1] == NULL) {
            api_decode_problem_at(d, "coefficients", "is required");
        } else if (cJSON_IsArray(f[1]) && (cJSON_GetArraySize(f[1]) < 1 ||
                                           cJSON_GetArraySize(f[1]) > SYNC_POLY_MAX_DEGREE + 1)) {
            api_decode_problem_at(d, "coefficients", API_TEXT_COEFFICIENTS);
        } else {
            size_t n;
            double *c =
                api_decode_number_array(d, f[1], "coefficients", &n, SYNC_POLY_MAX_DEGREE + 1);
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
        api_decode_members(d, node, NULL, names, 3, f);
        t->kind = SYNC_TERM_TABLE;
        size_t nt = 0, nv = 0;
        double *ts = NULL, *vs = NULL;
        if (f[1] == NULL) {
            api_decode_problem_at(d, "t", "is required");
        } else {
            ts = api_decode_number_array(d, f[1], "t", &nt, d->limits->max_table_points);
        }
        if (f[2] == NULL) {
            api_decode_problem_at(d, "value", "is required");
        } else {
            vs = api_decode_number_array(d, f[2], "value", &nv, d->limits->max_table_points);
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
        api_decode_problem_at(d, "type", "must be one of: constant, harmonic, polynomial, table");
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

/* A profile: a number (one constant term) or an array of terms, into *p; *was_number and
 * *term_was_number (per term) say which were plain numbers, for pointers. */
void api_decode_profile(api_decoder *d, const cJSON *node, const char *key, sync_profile *p,
                        bool *was_number, unsigned char **term_was_number, bool required) {
    *p = (sync_profile){NULL, 0};
    *was_number = false;
    if (node == NULL) {
        if (required) {
            api_decode_problem_at(d, key, "is required (a number or an array of terms)");
        }
        return;
    }
    if (cJSON_IsNumber(node)) {
        sync_term *t = api_arena_alloc(d->arena, sizeof *t);
        if (t == NULL) {
            return;
        }
        t->kind = SYNC_TERM_CONSTANT;
        api_decode_number(d, node, key, &t->u.constant.value, true, 0.0);
        *was_number = true;
        *p = (sync_profile){t, 1};
        return;
    }
    if (!cJSON_IsArray(node)) {
        api_decode_type_problem(d, key, node, "a number or an array of terms");
        return;
    }
    size_t n = (size_t)cJSON_GetArraySize(node);
    if (n > SYNC_MAX_TERMS) {
        api_decode_problem_at(d, key, API_TEXT_TERMS);
        return;
    }
    sync_term *terms = api_arena_alloc(d->arena, (n ? n : 1) * sizeof *terms);
    unsigned char *plain = api_arena_alloc(d->arena, n ? n : 1);
    if (terms == NULL || plain == NULL) {
        return;
    }
    *term_was_number = plain;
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
            api_decode_number(d, child, NULL, &terms[i].u.constant.value, true, 0.0);
        } else {
            term(d, child, &terms[i]);
        }
        api_path_pop(&d->path, inner);
        i++;
    }
    api_path_pop(&d->path, saved);
    *p = (sync_profile){terms, n};
}

/*
 * An object of three numbers (inertia, speed, angle0) at member key. Required: the object and
 * its members must be there, and are NaN (reported) when not; otherwise both default to 0.
 */
