/* api_tolerance_decode.c - a tolerance study's members decoded: tolerances, method, count, seed. */
#include "api_tolerance.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <string.h>

const char *const api_tolerance_fail_names[API_TOL_FAIL_KINDS] = {
    "no_root",      "control_above_max",     "work_limit",           "invalid",
    "out_of_range", "blocker_indexes_early", "energy_per_area",      "power_per_area",
    "pressure",     "time_budget",           "surface_temperature",  "cone_slips_after_sync",
    "clash",        "not_engaged",           "tooth_on_tooth_stall", "second_bump_high"};

bool api_tolerance_decode(api_request_ctx *c, const cJSON *root, api_tolerance_study *s) {
    api_decoder *d = &c->dec;
    *s = (api_tolerance_study){.count = 1000, .seed = 1};
    const cJSON *tols = cJSON_GetObjectItemCaseSensitive(root, "tolerances");
    const cJSON *method = cJSON_GetObjectItemCaseSensitive(root, "method");
    const cJSON *count = cJSON_GetObjectItemCaseSensitive(root, "count");
    const cJSON *seed = cJSON_GetObjectItemCaseSensitive(root, "seed");
    bool ok = true;
    if (method != NULL) {
        if (cJSON_IsString(method) && strcmp(method->valuestring, "corners") == 0) {
            s->corners = true;
        } else if (!(cJSON_IsString(method) &&
                     strcmp(method->valuestring, "latin_hypercube") == 0)) {
            api_problem_add(d->problems, "/method", "must be latin_hypercube or corners");
            ok = false;
        }
    }
    if (count != NULL) {
        double n = count->valuedouble;
        if (s->corners) {
            api_problem_add(d->problems, "/count",
                            "must be left out with corners (all 2^m vertices are solved)");
            ok = false;
        } else if (!api_json_integral(count) || n < 1 ||
                   n > (double)c->lim->max_tolerance_samples) {
            api_problem_add(d->problems, "/count",
                            "must be an integer from 1 to %zu (max-tolerance-samples)",
                            c->lim->max_tolerance_samples);
            ok = false;
        } else {
            s->count = (size_t)n;
        }
    }
    if (seed != NULL) {
        double x = seed->valuedouble;
        if (!api_json_integral(seed) || x < 0 || x > 9007199254740992.0) {
            api_problem_add(d->problems, "/seed", "must be an integer from 0 to 2^53");
            ok = false;
        } else {
            s->seed = (uint64_t)x;
        }
    }
    if (!cJSON_IsArray(tols) || cJSON_GetArraySize(tols) < 1 ||
        cJSON_GetArraySize(tols) > API_MAX_TOLERANCES) {
        api_problem_add(d->problems, "/tolerances",
                        tols == NULL ? "is required (an array of 1 to " SYNC_LIMIT_TEXT(
                                           API_MAX_TOLERANCES) " tolerances)"
                                     : "must be an array of 1 to " SYNC_LIMIT_TEXT(
                                           API_MAX_TOLERANCES) " tolerances");
        return false;
    }
    s->m = (size_t)cJSON_GetArraySize(tols);
    if (s->corners && s->m > API_MAX_CORNER_TOLERANCES) {
        api_problem_add(
            d->problems, "/method",
            "corners takes at most " SYNC_LIMIT_TEXT(
                API_MAX_CORNER_TOLERANCES) " parameters (2^" SYNC_LIMIT_TEXT(API_MAX_CORNER_TOLERANCES) " vertices); use latin_hypercube");
        ok = false;
    }
    if (s->corners) {
        s->count = (size_t)1 << s->m;
        if (s->count > c->lim->max_tolerance_samples) {
            api_problem_add(d->problems, "/tolerances",
                            "has 2^%zu corners, more than %zu (max-tolerance-samples)", s->m,
                            c->lim->max_tolerance_samples);
            ok = false;
        }
    }
    static const char *const names[] = {"parameter", "minus", "plus", "distribution"};
    size_t i = 0;
    const cJSON *t;
    cJSON_ArrayForEach(t, tols) {
        char base[32];
        snprintf(base, sizeof base, "/tolerances/%zu", i);
        size_t saved = d->path.len;
        api_buf_puts(&d->path, base);
        const cJSON *f[4];
        api_tolerance *tl = &s->tol[i];
        if (!api_decode_members(d, t, NULL, names, 4, f)) {
            ok = false;
        } else {
            size_t before = d->problems->count;
            api_decode_number(d, f[1], "minus", &tl->minus, true, 0.0);
            api_decode_number(d, f[2], "plus", &tl->plus, true, 0.0);
            if (d->problems->count == before && !(tl->minus >= 0 && tl->plus >= 0)) {
                api_decode_problem_at(d, tl->minus < 0 ? "minus" : "plus", "must be at least 0");
            }
            if (f[3] != NULL) {
                if (cJSON_IsString(f[3]) && strcmp(f[3]->valuestring, "normal") == 0) {
                    tl->normal = true;
                } else if (!(cJSON_IsString(f[3]) && strcmp(f[3]->valuestring, "uniform") == 0)) {
                    api_decode_problem_at(d, "distribution", "must be uniform or normal");
                }
            }
            tl->parameter =
                api_study_bind(d, root, f[0], i, "/tolerances", "cannot point into the tolerances",
                               "is already toleranced");
            ok = ok && d->problems->count == before;
        }
        api_path_pop(&d->path, saved);
        i++;
    }
    d->n_watch = s->m;
    return ok;
}
