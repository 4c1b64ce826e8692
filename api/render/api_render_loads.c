/* api_render_loads.c - M_F and Q_c at a plan answer's instants, from the request decoded again. */
#include "api_render.h"

bool api_render_loads(const api_render_input *in, const cJSON *plan, const cJSON *plan_request,
                      double scale, api_arena *arena, double **control, double **comfort,
                      size_t *n) {
    *control = *comfort = NULL;
    *n = 0;
    const cJSON *t =
        cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(plan, "trajectory"), "t");
    if (!cJSON_IsArray(t)) {
        return false;
    }
    static const char *const extra[] = {"target", "tolerances", "method", "count", "seed"};
    api_request_ctx c;
    api_ctx_init(&c, in->lim, "");
    c.dec.extra = in->ep == API_INVERSE ? extra : extra + 1;
    c.dec.n_extra = in->ep == API_INVERSE ? 1 : 0;
    api_request req;
    bool ok = api_decode_request(&c.dec, plan_request, API_KIND_PLAN, &req);
    size_t m = (size_t)cJSON_GetArraySize(t);
    if (ok) {
        if (scale != 1.0) {
            api_scale_control(&req, scale);
            for (size_t i = 0; i < req.sys.control.count; i++) {
                sync_term_prepare((sync_term *)&req.sys.control.terms[i]);
            }
        }
        *control = api_arena_alloc(arena, (m ? m : 1) * sizeof(double));
        *comfort = api_arena_alloc(arena, (m ? m : 1) * sizeof(double));
        ok = *control != NULL && *comfort != NULL;
    }
    if (ok) {
        sync_combo f = {.level = 0, .k_control = 1.0};
        sync_combo q = {.level = 0, .k_control = 1.0, .k_vehicle = -1.0, .k_drag = -1.0};
        size_t i = 0;
        const cJSON *x;
        cJSON_ArrayForEach(x, t) {
            (*control)[i] = sync_combo_eval(&req.sys, &f, x->valuedouble);
            (*comfort)[i] = sync_combo_eval(&req.sys, &q, x->valuedouble);
            i++;
        }
        *n = m;
    }
    api_ctx_free(&c);
    return ok;
}
