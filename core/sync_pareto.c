/* sync_pareto.c - the time-comfort Pareto problem of section 4.2 (eqs. 23, 24, 34, 36). */
#include "sync_internal.h"

#include <float.h>
#include <math.h>

sync_status sync_pareto_solve(const sync_system *sys, double control_max, double time_weight,
                              sync_pareto *out) {
    if (sys == NULL || out == NULL) {
        return SYNC_ERR_ARGUMENT;
    }
    if (sync_validate_pareto(sys, control_max, time_weight, NULL, 0) != 0) {
        return SYNC_ERR_INVALID;
    }
    double v = 0.0, d = 0.0;
    sync_profile_is_constant(&sys->vehicle, &v);
    sync_profile_is_constant(&sys->drag, &d);
    double load = v + d, impulse = sync_impulse(sys), span = control_max - load;
    out->load = load;
    out->control_max = control_max;
    out->impulse = impulse;
    out->t_s_min = impulse / span; /* eq. (24) */
    double root = sqrt(control_max * span);
    out->paper_control = load + root; /* eq. (36) */
    out->paper_t_s = impulse / root;
    out->paper_comfort = root;
    out->paper_admissible = out->paper_control > load && out->paper_control <= control_max;
    out->time_weight = time_weight;
    /* minimiser of w span/x + (1-w) x/M over x = M_F0 - load in (0, span] */
    double x = sqrt(time_weight / (1.0 - time_weight) * control_max * span);
    out->on_bound = x >= span;
    if (out->on_bound) {
        x = span;
    }
    out->optimum_control = out->on_bound ? control_max : load + x;
    out->optimum_t_s = impulse / x;
    out->optimum_comfort = x;
    const double results[] = {load,
                              span,
                              out->t_s_min,
                              out->paper_control,
                              out->paper_t_s,
                              out->optimum_t_s,
                              out->optimum_control};
    if (!sync_all_finite(results, sizeof results / sizeof results[0])) {
        return SYNC_ERR_RANGE;
    }
    if (!(out->t_s_min >= DBL_MIN && out->paper_t_s >= DBL_MIN)) {
        return SYNC_ERR_RANGE; /* a time that underflows is no answer */
    }
    SYNC_ASSERT(out->optimum_t_s >= out->t_s_min * (1.0 - 4.0 * DBL_EPSILON)); /* x <= span */
    return SYNC_OK;
}

void sync_pareto_front_point(const sync_pareto *pareto, size_t k, size_t points, double *control,
                             double *t_s, double *comfort) {
    double span = pareto->control_max - pareto->load;
    double x = (k + 1 == points) ? span : span * (double)(k + 1) / (double)points;
    *control = (k + 1 == points) ? pareto->control_max : pareto->load + x;
    *t_s = pareto->impulse / x;
    *comfort = x;
}
