/* api_render_loads.c - M_F and Q_c at a plan's instants, from the request as it was solved. */
#include "api_render.h"

void api_render_loads_at(const api_request *req, double t, double *control, double *comfort) {
    static const sync_combo f = {.level = 0, .k_control = 1.0};
    static const sync_combo q = {.level = 0, .k_control = 1.0, .k_vehicle = -1.0, .k_drag = -1.0};
    *control = sync_combo_eval(&req->sys, &f, t);
    *comfort = sync_combo_eval(&req->sys, &q, t);
}
