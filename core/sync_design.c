/* sync_design.c - shift force and cones to control torque; cone heat, pressure and blocking. */
#include "sync_internal.h"

#include <float.h>
#include <math.h>
#include <stdint.h>

static void acute(sync_issue_list *l, sync_field f, double x) {
    if (!isfinite(x)) {
        sync_issue_field(l, f, SYNC_ERR_NOT_FINITE, 0.0);
    } else if (!(x > 0.0 && x < 0.5 * SYNC_PI)) {
        sync_issue_field(l, f, SYNC_ERR_ANGLE_RANGE, 0.5 * SYNC_PI);
    }
}

size_t sync_validate_actuation(const sync_actuation *a, sync_issue *out, size_t cap) {
    sync_issue_list l = {.out = out, .cap = out == NULL ? 0 : cap};
    if (a == NULL) {
        return 1;
    }
    sync_issue_positive(&l, SYNC_FIELD_LINKAGE_RATIO, a->ratio);
    if (!isfinite(a->efficiency)) {
        sync_issue_field(&l, SYNC_FIELD_LINKAGE_EFFICIENCY, SYNC_ERR_NOT_FINITE, 0.0);
    } else if (!(a->efficiency > 0.0 && a->efficiency <= 1.0)) {
        sync_issue_field(&l, SYNC_FIELD_LINKAGE_EFFICIENCY, SYNC_ERR_EFFICIENCY_RANGE, 1.0);
    }
    double n = a->cone_count;
    if (!(isfinite(n) && n == floor(n) && n >= 1.0 && n <= SYNC_MAX_CONES)) {
        sync_issue_field(&l, SYNC_FIELD_CONE_COUNT, SYNC_ERR_COUNT_RANGE, SYNC_MAX_CONES);
    }
    sync_issue_positive(&l, SYNC_FIELD_CONE_MEAN_RADIUS, a->mean_radius);
    acute(&l, SYNC_FIELD_CONE_HALF_ANGLE, a->half_angle);
    sync_issue_positive(&l, SYNC_FIELD_CONE_FRICTION, a->friction);
    if (a->has_width) {
        sync_issue_positive(&l, SYNC_FIELD_CONE_WIDTH, a->width);
    }
    if (a->has_blocker) {
        acute(&l, SYNC_FIELD_BLOCKER_CHAMFER_ANGLE, a->chamfer_angle);
        sync_issue_positive(&l, SYNC_FIELD_BLOCKER_PITCH_RADIUS, a->pitch_radius);
        if (!isfinite(a->blocker_friction)) {
            sync_issue_field(&l, SYNC_FIELD_BLOCKER_FRICTION, SYNC_ERR_NOT_FINITE, 0.0);
        } else if (!(a->blocker_friction >= 0.0)) {
            sync_issue_field(&l, SYNC_FIELD_BLOCKER_FRICTION, SYNC_ERR_NEGATIVE, 0.0);
        }
    }
    if (a->has_energy_limit) {
        sync_issue_positive(&l, SYNC_FIELD_LIMIT_ENERGY, a->energy_limit);
    }
    if (a->has_power_limit) {
        sync_issue_positive(&l, SYNC_FIELD_LIMIT_POWER, a->power_limit);
    }
    if (a->has_pressure_limit) {
        sync_issue_positive(&l, SYNC_FIELD_LIMIT_PRESSURE, a->pressure_limit);
    }
    return l.count;
}

double sync_cone_torque_per_newton(const sync_actuation *a) {
    return a->cone_count * a->friction * a->mean_radius / sin(a->half_angle);
}

double sync_control_per_shift_newton(const sync_actuation *a) {
    return sync_cone_torque_per_newton(a) * a->ratio * a->efficiency;
}

double sync_index_torque_per_newton(const sync_actuation *a) {
    double tb = tan(a->chamfer_angle), mu = a->blocker_friction;
    return a->pitch_radius * (1.0 - mu * tb) / (mu + tb);
}

double sync_reflected_inertia(const double *inertia, const double *ratio, size_t n) {
    double sum = 0.0;
    for (size_t k = 0; k < n; k++) {
        sum += inertia[k] * ratio[k] * ratio[k];
    }
    return sum;
}

/* w_g - w_s of a plan: the slip the cones work against, (r - 1) omega at 0 and 0 at t_s. */
static sync_combo cone_slip(const sync_plan *plan) {
    sync_combo s = sync_plan_combo(plan, SYNC_Q_SPEED_SLEEVE);
    return sync_combo_sub(sync_plan_combo(plan, SYNC_Q_SPEED_GEAR), &s);
}

double sync_cone_pressure_area(const sync_actuation *a) {
    return sin(a->half_angle) * 2.0 * SYNC_PI * a->mean_radius * a->width;
}

static bool design_finite(const sync_design *d) {
    const double v[] = {d->torque_per_newton,
                        d->control_mean,
                        d->control_max,
                        d->control_min,
                        d->force_mean,
                        d->force_max,
                        d->friction_work,
                        d->power_peak,
                        d->power_peak_time,
                        d->area,
                        d->energy_per_area,
                        d->power_per_area_mean,
                        d->power_per_area_peak,
                        d->pressure_mean,
                        d->pressure_max,
                        d->index_per_newton,
                        d->index_mean,
                        d->index_max,
                        d->has_safety ? d->safety_min : 0.0};
    return sync_all_finite(v, sizeof v / sizeof v[0]);
}

sync_status sync_design_solve(const sync_plan *plan, const sync_actuation *a, sync_design *out) {
    if (plan == NULL || plan->sys == NULL || a == NULL || out == NULL) {
        return SYNC_ERR_ARGUMENT;
    }
    if (sync_validate_actuation(a, NULL, 0) != 0) {
        return SYNC_ERR_INVALID;
    }
    const sync_system *sys = plan->sys;
    double T = plan->t_s, kc = sync_cone_torque_per_newton(a);
    *out = (sync_design){.torque_per_newton = kc,
                         .within_energy = true,
                         .within_power = true,
                         .within_pressure = true};
    bool approx = false;
    sync_target mf = {.sys = sys, .f = {.level = 0, .k_control = 1.0}};
    out->control_mean = sync_profile_level(&sys->control, 1, T, false) / T;
    out->control_max = sync_extremum(&mf, 0.0, T, 1.0, NULL, &approx);
    out->control_min = sync_extremum(&mf, 0.0, T, -1.0, NULL, &approx);
    out->force_mean = out->control_mean / kc;
    out->force_max = out->control_max / kc;
    sync_target heat = {.sys = sys, .f = mf.f, .g = cone_slip(plan), .has_g = true};
    out->friction_work = sync_integrate(&heat, 0.0, T, &approx);
    out->power_peak = sync_extremum(&heat, 0.0, T, 1.0, &out->power_peak_time, &approx);
    if (a->has_width) {
        out->has_area = true;
        out->area = a->cone_count * 2.0 * SYNC_PI * a->mean_radius * a->width;
        out->energy_per_area = out->friction_work / out->area;
        out->power_per_area_mean = out->energy_per_area / T;
        out->power_per_area_peak = out->power_peak / out->area;
        double face = sync_cone_pressure_area(a);
        out->pressure_mean = out->force_mean / face;
        out->pressure_max = out->force_max / face;
        if (a->has_energy_limit && out->energy_per_area > a->energy_limit) {
            out->within_energy = false;
            out->warnings |= SYNC_DESIGN_OVER_ENERGY;
        }
        if (a->has_power_limit && out->power_per_area_peak > a->power_limit) {
            out->within_power = false;
            out->warnings |= SYNC_DESIGN_OVER_POWER;
        }
        if (a->has_pressure_limit && out->pressure_max > a->pressure_limit) {
            out->within_pressure = false;
            out->warnings |= SYNC_DESIGN_OVER_PRESSURE;
        }
    }
    if (a->has_blocker) {
        out->has_blocker = true;
        double kb = sync_index_torque_per_newton(a), q = kb / kc; /* T_i = q M_F */
        out->index_per_newton = kb;
        out->index_mean = q * out->control_mean;
        out->index_max = q >= 0.0 ? q * out->control_max : q * out->control_min;
        if (kb > 0.0) {
            out->has_safety = true;
            out->safety_min = kc / kb;
            out->blocks = out->safety_min >= 1.0;
            if (!out->blocks) {
                out->warnings |= SYNC_DESIGN_INDEXES_EARLY;
            }
        } else {
            out->blocks = true; /* the chamfer cannot turn the ring at all */
            out->warnings |= SYNC_DESIGN_SELF_LOCKING;
        }
    }
    if (approx) {
        out->warnings |= SYNC_DESIGN_APPROXIMATE;
    }
    return design_finite(out) ? SYNC_OK : SYNC_ERR_RANGE;
}

sync_status sync_plan_gradient_actuation(const sync_plan *plan, const sync_actuation *a,
                                         sync_gradient_actuation *out) {
    sync_gradient_base base; /* its errors are ours: a touching root, NULL */
    sync_status st = sync_plan_gradient_base(plan, &base);
    if (st != SYNC_OK && st != SYNC_ERR_RANGE) {
        return st;
    }
    if (a == NULL || out == NULL) {
        return SYNC_ERR_ARGUMENT;
    }
    /* G = k F_1(t) - ...: dG/dp = (dk/dp / k) C_1(t_s), C_1 the control's first integral */
    double c1 = sync_profile_level(&plan->sys->control, 1, plan->t_s, false);
    double r = -c1 / plan->comfort_at_ts; /* dt_s / d(ln k) */
    out->friction = r / a->friction;
    out->mean_radius = r / a->mean_radius;
    out->half_angle = -r * cos(a->half_angle) / sin(a->half_angle);
    out->ratio = r / a->ratio;
    out->efficiency = r / a->efficiency;
    const double v[] = {out->friction, out->mean_radius, out->half_angle, out->ratio,
                        out->efficiency};
    return sync_all_finite(v, sizeof v / sizeof v[0]) ? SYNC_OK : SYNC_ERR_RANGE;
}
