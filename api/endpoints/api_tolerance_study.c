/* api_tolerance_study.c - a tolerance study's members decoded, its samples, summaries, estimate. */
#include "api_tolerance.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

bool api_tol_decode_study(api_request_ctx *c, const cJSON *root, study *s) {
    api_decoder *d = &c->dec;
    *s = (study){.count = 1000, .seed = 1};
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
        } else if (!cJSON_IsNumber(count) || n != floor(n) || n < 1 ||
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
        if (!cJSON_IsNumber(seed) || x != floor(x) || x < 0 || x > 9007199254740992.0) {
            api_problem_add(d->problems, "/seed", "must be an integer from 0 to 2^53");
            ok = false;
        } else {
            s->seed = (uint64_t)x;
        }
    }
    if (!cJSON_IsArray(tols) || cJSON_GetArraySize(tols) < 1 ||
        cJSON_GetArraySize(tols) > TOL_MAX_PARAMETERS) {
        api_problem_add(d->problems, "/tolerances",
                        tols == NULL ? "is required (an array of 1 to 16 tolerances)"
                                     : "must be an array of 1 to 16 tolerances");
        return false;
    }
    s->m = (size_t)cJSON_GetArraySize(tols);
    if (s->corners && s->m > TOL_MAX_CORNER_PARAMETERS) {
        api_problem_add(d->problems, "/method",
                        "corners takes at most 12 parameters (2^12 vertices); use latin_hypercube");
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
        tolerance *tl = &s->tol[i];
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
            const char *why = NULL;
            const cJSON *target = NULL;
            if (!cJSON_IsString(f[0])) {
                api_decode_problem_at(d, "parameter",
                                      f[0] ? "must be a string (a JSON Pointer)" : "is required");
            } else if (strncmp(f[0]->valuestring, "/tolerances", 11) == 0) {
                api_decode_problem_at(d, "parameter", "cannot point into the tolerances");
            } else if ((target = api_pointer_resolve(root, f[0]->valuestring, &why)) == NULL) {
                api_decode_problem_at(d, "parameter", why);
            } else if (!cJSON_IsNumber(target)) {
                api_decode_problem_at(d, "parameter", "must point to a number of this request");
            } else {
                for (size_t k = 0; k < i; k++) {
                    if (d->watch[k].node == target) {
                        api_decode_problem_at(d, "parameter", "is already toleranced");
                    }
                }
                tl->parameter = f[0]->valuestring;
                d->watch[i].node = target;
            }
            ok = ok && d->problems->count == before;
        }
        api_path_pop(&d->path, saved);
        i++;
    }
    d->n_watch = s->m;
    return ok;
}

/* A summary member: samples, statistics, percentiles and a histogram; null without samples. */
void api_tol_summary(api_buf *out, const char *name, double *x, size_t n, api_arena *arena) {
    api_buf_printf(out, ",\"%s\":", name);
    if (n == 0) {
        api_buf_puts(out, "null");
        return;
    }
    sync_summary s;
    sync_summarize(x, n, &s);
    double edges[TOL_BINS + 1];
    size_t counts[TOL_BINS];
    sync_histogram(x, n, TOL_BINS, edges, counts);
    (void)arena;
    api_buf_printf(out, "{\"samples\":%zu", n);
    api_buf_member_number(out, "min", s.min, true);
    api_buf_member_number(out, "max", s.max, true);
    api_buf_member_number(out, "mean", s.mean, true);
    api_buf_member_number(out, "sd", s.sd, true);
    api_buf_puts(out, ",\"percentiles\":{");
    api_buf_member_number(out, "p1", s.p1, false);
    api_buf_member_number(out, "p5", s.p5, true);
    api_buf_member_number(out, "p50", s.p50, true);
    api_buf_member_number(out, "p95", s.p95, true);
    api_buf_member_number(out, "p99", s.p99, true);
    api_buf_puts(out, "},\"histogram\":{\"edges\":[");
    for (size_t b = 0; b <= TOL_BINS; b++) {
        if (b) {
            api_buf_putc(out, ',');
        }
        api_buf_number(out, edges[b]);
    }
    api_buf_puts(out, "],\"counts\":[");
    for (size_t b = 0; b < TOL_BINS; b++) {
        api_buf_printf(out, "%s%zu", b ? "," : "", counts[b]);
    }
    api_buf_puts(out, "]}}");
}

/* The standard deviation of a parameter's distribution. */
static double tol_sd(const tolerance *t) {
    double w = t->minus + t->plus;
    return t->normal ? w / 6.0 * sync_truncated_normal_sd() : w / sqrt(12.0);
}

void api_tol_linear_estimate(api_buf *out, const study *s, const cJSON *g, double t_nom,
                             bool coupled) {
    double lo = t_nom, hi = t_nom, var = 0.0;
    double der[TOL_MAX_PARAMETERS];
    bool known[TOL_MAX_PARAMETERS], complete = g != NULL;
    for (size_t j = 0; j < s->m; j++) {
        const cJSON *d = g ? cJSON_GetObjectItemCaseSensitive(g, s->tol[j].parameter) : NULL;
        /* t_s does not depend on the gear's inertia, the angles, the blocker, the limits or
         * the cones' width (they change the design checks, not the synchronization) */
        static const char *const none[] = {"/inertia/gear", "/angle0", "/actuation/blocker",
                                           "/actuation/limits", "/actuation/cones/width"};
        /* the coupled model's t_s depends on the gear and the width, not on the ring ratio, the
         * blocker, the limits, the angles, or the sequence of shifts after the first */
        static const char *const none_coupled[] = {
            "/speed/ring_ratio", "/angle0", "/actuation/blocker", "/actuation/limits", "/repeat"};
        const char *const *list = coupled ? none_coupled : none;
        size_t nlist =
            coupled ? sizeof none_coupled / sizeof none_coupled[0] : sizeof none / sizeof none[0];
        bool independent = false;
        for (size_t k = 0; k < nlist; k++) {
            independent |= strncmp(s->tol[j].parameter, list[k], strlen(list[k])) == 0;
        }
        known[j] = cJSON_IsNumber(d) || independent;
        der[j] = cJSON_IsNumber(d) ? d->valuedouble : 0.0;
        if (!known[j]) {
            complete = false;
            continue;
        }
        double a = -der[j] * s->tol[j].minus, b = der[j] * s->tol[j].plus;
        lo += fmin(a, b);
        hi += fmax(a, b);
        double sd = tol_sd(&s->tol[j]);
        var += der[j] * der[j] * sd * sd;
    }
    api_buf_puts(out, ",\"linear\":{");
    api_buf_member_number(out, "t_s", t_nom, false);
    api_buf_puts(out, ",\"worst_case\":{");
    api_buf_member_number(out, "min", lo, false);
    api_buf_member_number(out, "max", hi, true);
    api_buf_putc(out, '}');
    api_buf_member_number(out, "sd", sqrt(var), true);
    api_buf_printf(out, ",\"complete\":%s,\"parameters\":[", complete ? "true" : "false");
    for (size_t j = 0; j < s->m; j++) {
        double sd = tol_sd(&s->tol[j]);
        api_buf_puts(out, j ? ",{\"parameter\":" : "{\"parameter\":");
        api_buf_string(out, s->tol[j].parameter, strlen(s->tol[j].parameter));
        api_buf_puts(out, ",\"derivative\":");
        if (known[j]) {
            api_buf_number(out, der[j]);
        } else {
            api_buf_puts(out, "null");
        }
        api_buf_member_number(out, "sd", sd, true);
        api_buf_puts(out, ",\"share\":");
        if (known[j] && var > 0.0) {
            api_buf_number(out, der[j] * der[j] * sd * sd / var);
        } else {
            api_buf_puts(out, known[j] ? "0" : "null");
        }
        api_buf_putc(out, '}');
    }
    api_buf_puts(out, "]}");
}

/* Solves one sample as it stands in req; fills t_s (or NAN) and the design figures. */
/* Sample i's value of tolerance j. */
double api_tol_sample_value(const study *s, const double *u, size_t i, size_t j) {
    const tolerance *t = &s->tol[j];
    if (s->corners) {
        return (i >> j) & 1u ? t->nominal + t->plus : t->nominal - t->minus;
    }
    if (t->normal) { /* centred on the interval, 3 sd = half its width */
        double mid = t->nominal + 0.5 * (t->plus - t->minus);
        return mid + (t->minus + t->plus) / 6.0 * sync_truncated_normal_quantile(u[i * s->m + j]);
    }
    return t->nominal - t->minus + u[i * s->m + j] * (t->minus + t->plus);
}
