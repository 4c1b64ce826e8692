/* sync_figures.c - the named figures a design optimisation minimises and bounds. */
#include "sync_optimize.h"

#include <math.h>
#include <string.h>

static const struct {
    const char *name, *unit;
} figures[SYNC_FIGURE_COUNT] = {
    [SYNC_FIGURE_T_S] = {"t_s", "s"},
    [SYNC_FIGURE_SHIFT_FORCE] = {"shift_force", "N"},
    [SYNC_FIGURE_ENERGY_PER_AREA] = {"energy_per_area", "J/m^2"},
    [SYNC_FIGURE_POWER_PER_AREA] = {"power_per_area", "W/m^2"},
    [SYNC_FIGURE_PRESSURE] = {"pressure", "Pa"},
    [SYNC_FIGURE_SURFACE_TEMPERATURE] = {"surface_temperature", "degC"},
    [SYNC_FIGURE_BLOCKING_SAFETY] = {"blocking_safety", "1"},
    [SYNC_FIGURE_SELF_RELEASE] = {"self_release", "1"},
    [SYNC_FIGURE_CHAMFER_MARGIN] = {"chamfer_margin", "1"},
    [SYNC_FIGURE_FRICTION_WORK] = {"friction_work", "J"},
    [SYNC_FIGURE_CONE_AREA] = {"cone_area", "m^2"},
    [SYNC_FIGURE_TORQUE_PER_NEWTON] = {"torque_per_newton", "m"},
    [SYNC_FIGURE_FORCE_SCALE] = {"force_scale", "1"},
    [SYNC_FIGURE_SHIFT_TIME] = {"shift_time", "s"},
    [SYNC_FIGURE_SYNC_FORCE_PEAK] = {"sync_force_peak", "N"},
    [SYNC_FIGURE_SECOND_BUMP_PEAK] = {"second_bump_peak", "N"},
    [SYNC_FIGURE_SECOND_BUMP_SHARE] = {"second_bump_share", "1"},
    [SYNC_FIGURE_BUMP_PROBABILITY] = {"bump_probability", "1"},
};

_Static_assert(SYNC_FIGURE_COUNT <= SYNC_OPT_MAX_FIGURES, "an evaluator returns every figure");

const char *sync_figure_name(sync_figure f) {
    return (unsigned)f < SYNC_FIGURE_COUNT ? figures[f].name : "";
}

const char *sync_figure_unit(sync_figure f) {
    return (unsigned)f < SYNC_FIGURE_COUNT ? figures[f].unit : "";
}

bool sync_figure_parse(const char *name, sync_figure *out) {
    for (int f = 0; f < SYNC_FIGURE_COUNT; f++) {
        if (name != NULL && strcmp(name, figures[f].name) == 0) {
            *out = (sync_figure)f;
            return true;
        }
    }
    return false;
}

static void set(sync_figures *out, sync_figure f, bool has, double v) {
    out->has[f] = has && isfinite(v);
    out->value[f] = out->has[f] ? v : (double)NAN;
}

sync_status sync_figures_of_design(double t_s, const sync_design *d, const sync_actuation *a,
                                   double mu_static, sync_figures *out) {
    if (d == NULL || a == NULL || out == NULL) {
        return SYNC_ERR_ARGUMENT;
    }
    double linkage = a->ratio * a->efficiency;
    set(out, SYNC_FIGURE_T_S, true, t_s);
    set(out, SYNC_FIGURE_SHIFT_FORCE, linkage > 0.0, d->force_max / linkage);
    set(out, SYNC_FIGURE_ENERGY_PER_AREA, d->has_area, d->energy_per_area);
    set(out, SYNC_FIGURE_POWER_PER_AREA, d->has_area, d->power_per_area_peak);
    set(out, SYNC_FIGURE_PRESSURE, d->has_area, d->pressure_max);
    set(out, SYNC_FIGURE_SURFACE_TEMPERATURE, false, NAN);
    set(out, SYNC_FIGURE_BLOCKING_SAFETY, d->has_blocker && d->has_safety, d->safety_min);
    set(out, SYNC_FIGURE_SELF_RELEASE, true, tan(a->half_angle) - mu_static);
    set(out, SYNC_FIGURE_CHAMFER_MARGIN, a->has_blocker,
        1.0 - a->blocker_friction * tan(a->chamfer_angle));
    set(out, SYNC_FIGURE_FRICTION_WORK, true, d->friction_work);
    set(out, SYNC_FIGURE_CONE_AREA, d->has_area, d->area);
    set(out, SYNC_FIGURE_TORQUE_PER_NEWTON, true, d->torque_per_newton);
    set(out, SYNC_FIGURE_FORCE_SCALE, true, 1.0);
    for (int f = SYNC_FIGURE_PLAN_COUNT; f < SYNC_FIGURE_COUNT; f++) {
        set(out, (sync_figure)f, false, NAN); /* a whole shift's: its caller's */
    }
    return SYNC_OK;
}
