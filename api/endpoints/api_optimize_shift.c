/* api_optimize_shift.c - /v1/optimize over a whole shift: its figures and each worker's memory. */
#include "api_optimize.h"

#include <math.h>

bool api_opt_shift_slots(api_study *run) {
    if (run->req->shift == NULL) {
        return true;
    }
    for (size_t w = 0; w < run->n_workers; w++) {
        api_study_worker *wk = &run->workers[w];
        api_shift_slot *slot = api_arena_alloc(&run->c->arena, sizeof *slot);
        if (slot == NULL || !api_shift_slot_alloc(&run->c->arena, run->req, slot)) {
            return false;
        }
        wk->data = slot;
    }
    return true;
}

static void set(sync_figures *out, sync_figure f, bool has, double v) {
    out->has[f] = has && isfinite(v);
    out->value[f] = out->has[f] ? v : (double)NAN;
}

sync_status api_opt_shift_figures(const api_request *req, api_shift_slot *slot, sync_figures *out) {
    api_shift_point pt;
    api_shift_point_solve(req, slot, (double)NAN, &pt);
    if (pt.status != SYNC_OK) {
        return pt.status;
    }
    if (pt.outcome != SYNC_SHIFT_ENGAGED || !pt.has_sync) {
        return SYNC_ERR_INVALID; /* a clash, a stall, the horizon first: no design to judge */
    }
    /* phase 3 does not depend on the dogs' position: the last shift solved holds its design */
    const sync_shift_result *r = slot->result;
    const sync_friction *fr = &req->cp.friction;
    double temperature = req->cp.has_thermal ? req->cp.thermal.initial_temperature : 20.0;
    sync_figures_of_design(r->plan.t_s, &r->design, &req->act.a,
                           sync_friction_static(fr, temperature, 0.0), out);
    bool touched = pt.reached_dogs && pt.contact;
    set(out, SYNC_FIGURE_SHIFT_TIME, true, pt.shift_time);
    set(out, SYNC_FIGURE_SYNC_FORCE_PEAK, true, pt.sync_peak);
    set(out, SYNC_FIGURE_SECOND_BUMP_PEAK, true, touched ? pt.bump_peak : 0.0);
    set(out, SYNC_FIGURE_SECOND_BUMP_SHARE, pt.sync_peak > 0.0,
        (touched ? pt.bump_peak : 0.0) / pt.sync_peak);
    set(out, SYNC_FIGURE_BUMP_PROBABILITY, req->shift->distribution, pt.bump_probability);
    return SYNC_OK;
}
