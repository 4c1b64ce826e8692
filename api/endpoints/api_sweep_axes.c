/* api_sweep_axes.c - a sweep's axes: values or from/to/count, the member each sets, the limits. */
#include "api_endpoints.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

bool api_sweep_axes(api_request_ctx *c, const cJSON *root, const cJSON *sweep, sweep_axis *axes,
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
            ax->has_values = true;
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
        if (!api_json_integral(count) || cnt < 1 || cnt > (double)c->lim->max_sweep_points) {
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
        double a0 = from->valuedouble, a1 = to->valuedouble, step = a1 - a0;
        for (size_t i = 0; i < n; i++) {
            double u = n == 1 ? 0.0 : (double)i / (double)(n - 1);
            /* a step that overflows (from -1e308 to 1e308): the convex combination of the ends,
             * which stays between them */
            ax->values[i] = i == 0           ? a0
                            : i + 1 == n     ? a1
                            : isfinite(step) ? a0 + step * u
                                             : (1.0 - u) * a0 + u * a1;
            SYNC_ASSERT(isfinite(ax->values[i]));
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
