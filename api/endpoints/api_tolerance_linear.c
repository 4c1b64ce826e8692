/* api_tolerance_linear.c - a tolerance study's first-order estimate from the nominal gradient. */
#include "api_tolerance.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <string.h>

/* The nominal plan's gradient, as /v1/plan would key it, parsed for lookups. */
cJSON *api_tolerance_nominal_gradient(api_request *req, const sync_plan *plan,
                                      const sync_coupled_plan *coupled) {
    api_buf b;
    api_buf_init(&b);
    bool was = req->gradient;
    req->gradient = true;
    size_t keep = req->samples;
    req->samples = 0;
    if (coupled != NULL) {
        api_encode_coupled(&b, req, coupled, NULL, NULL, NULL);
    } else {
        api_encode_plan(&b, req, plan, NULL);
    }
    req->gradient = was;
    req->samples = keep;
    cJSON *doc = b.failed ? NULL : cJSON_ParseWithLength(b.data, b.len);
    api_buf_free(&b);
    cJSON *g = doc ? cJSON_DetachItemFromObjectCaseSensitive(doc, "gradient") : NULL;
    cJSON_Delete(doc);
    return g;
}

/* The standard deviation of a parameter's distribution. */
static double tol_sd(const api_tolerance *t) {
    double w = t->minus + t->plus;
    return t->normal ? w / 6.0 * sync_truncated_normal_sd() : w / sqrt(12.0);
}

void api_tolerance_linear_estimate(api_buf *out, const api_tolerance_study *s, const cJSON *g,
                                   double t_nom, bool coupled) {
    double lo = t_nom, hi = t_nom, var = 0.0;
    double der[API_MAX_TOLERANCES];
    bool known[API_MAX_TOLERANCES], complete = g != NULL;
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
