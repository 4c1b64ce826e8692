/* sync_coupled_plan.c - a coupled plan: checks, repeated shifts, the hold check, gradient, inverse.
 */
#include "sync_coupled_ode.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

/* ---- A plan ---------------------------------------------------------------------------------- */

/* The shift force profile as a system's control, for the closed-form extremes of the force. */
static void force_extremes(const sync_coupled *m, double t_s, double *lo, double *hi) {
    sync_system s = *m->sys;
    s.control = *m->shift_force;
    sync_target tg = {.sys = &s, .f = {.level = 0, .k_control = 1.0}};
    bool approx = false;
    double k = m->act->ratio * m->act->efficiency;
    *hi = k * sync_extremum(&tg, 0.0, t_s, 1.0, NULL, &approx);
    *lo = k * sync_extremum(&tg, 0.0, t_s, -1.0, NULL, &approx);
}

/* One shift from bulk temperature tb0: to lock-up within the horizon. */
static sync_status one_shift(const sync_coupled *m, double span, double tb0, double horizon,
                             size_t samples, double *trajectory, sync_coupled_state *s1,
                             sync_phase_result *r, double *const *params, size_t np,
                             double *ds_dp) {
    sync_coupled_state s0;
    sync_coupled_initial_state(m, span, &s0);
    s0.bulk_temperature = tb0;
    sync_phase_options po = {.stop_at_lock = true, .samples = samples, .trajectory = trajectory};
    sync_status st = sync_coupled_run(m, 0.0, &s0, horizon, &po, s1, r, params, np, ds_dp);
    if (st == SYNC_OK && r->end == SYNC_PHASE_T_END) {
        return SYNC_ERR_NO_ROOT;
    }
    return st;
}

/* The first shift, with the flash kernel's span grown once when the shift outlasts it. */
static sync_status first_shift(const sync_coupled *m, double horizon, size_t samples,
                               double *trajectory, sync_coupled_state *s1, sync_phase_result *r,
                               double *span, bool *regrown, double *const *params, size_t np,
                               double *ds_dp) {
    *span = SYNC_FLASH_SPAN; /* not the horizon's: a plan's figures do not depend on it */
    *regrown = false;
    double tb0 = m->thermal != NULL ? m->thermal->initial_temperature : 0.0;
    sync_status st =
        one_shift(m, *span, tb0, horizon, samples, trajectory, s1, r, params, np, ds_dp);
    if (st == SYNC_OK && m->thermal != NULL && r->t_stop > *span) {
        *span = 2.0 * r->t_stop;
        *regrown = true;
        st = one_shift(m, *span, tb0, horizon, samples, trajectory, s1, r, params, np, ds_dp);
    }
    return st;
}

static double cooled(const sync_thermal *th, double tb, double interval) {
    double rate =
        th->cooling_coefficient * th->cooling_area / (th->ring_mass * th->ring_specific_heat);
    return th->oil_temperature + (tb - th->oil_temperature) * exp(-rate * interval);
}

/* The hold check at t_s: the torque that keeps both at one speed against the cone's capacity. */
static void hold_check(const sync_coupled *m, double t_s, double ts_surface, sync_coupled_plan *p) {
    const sync_system *s = m->sys;
    double j1 = s->inertia_sleeve + s->inertia_ring, j3 = s->inertia_gear;
    double mv = sync_profile_level(&s->vehicle, 0, t_s, false);
    double md = sync_profile_level(&s->drag, 0, t_s, false);
    double fa = sync_coupled_axial_force(m, t_s), fplus = fa > 0.0 ? fa : 0.0;
    const sync_actuation *a = m->act;
    double face =
        a->has_width ? sin(a->half_angle) * 2.0 * SYNC_PI * a->mean_radius * a->width : 0.0;
    double pressure = face > 0.0 ? fplus / face : 0.0;
    double mu_s = sync_friction_static(m->friction, ts_surface, pressure);
    p->hold_torque = (j3 * mv - j1 * md) / (j1 + j3);
    p->hold_capacity = a->cone_count * mu_s * fplus * a->mean_radius / sin(a->half_angle);
    p->holds = fabs(p->hold_torque) <= p->hold_capacity;
}

static bool plan_finite(const sync_coupled_plan *p) {
    const double v[] = {p->t_s,
                        p->speed_final,
                        p->work,
                        p->power_peak,
                        p->mu_min,
                        p->mu_max,
                        p->hold_torque,
                        p->hold_capacity,
                        p->surface_peak,
                        p->bulk_end,
                        p->cone_torque_mean,
                        p->momentum_residual,
                        p->energy_residual};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        if (!isfinite(v[i])) {
            return false;
        }
    }
    return p->t_s >= DBL_MIN;
}

/* The first shift's figures into the plan. */
static void first_figures(const sync_coupled *m, const sync_coupled_state *s1,
                          const sync_phase_result *r, sync_coupled_plan *p) {
    const sync_system *s = m->sys;
    double t_s = r->t_stop, j1 = s->inertia_sleeve + s->inertia_ring, j3 = s->inertia_gear;
    double w0 = s->omega, w3 = s->gear_step * s->omega;
    p->t_s = t_s;
    p->touch = r->end == SYNC_PHASE_TOUCH;
    p->speed_final = 0.5 * (s1->omega_1 + s1->omega_3);
    p->slip_rate = p->touch ? 0.0 : r->slip_rate;
    p->slip_end = s1->omega_3 - s1->omega_1;
    p->work = s1->work;
    p->share = m->thermal != NULL ? sync_thermal_share(m->thermal) : 1.0;
    double v1 = sync_profile_level(&s->vehicle, 1, t_s, false);
    double d1 = sync_profile_level(&s->drag, 1, t_s, false);
    p->cone_torque_mean = (j3 * (w3 - s1->omega_3) - d1) / t_s;
    p->cone_torque_max = r->torque_max;
    p->force_mean = r->force_integral / t_s;
    p->power_peak = r->power_peak;
    p->power_peak_time = r->power_peak_time;
    p->mu_min = r->mu_min;
    p->mu_max = r->mu_max;
    p->mu_start = r->mu_start;
    p->mu_sync = r->mu_stop;
    p->speed_max = r->speed_max;
    p->surface_min = r->surface_min;
    p->surface_peak = r->surface_peak;
    p->surface_peak_time = r->surface_peak_time;
    p->bulk_start = m->thermal != NULL ? m->thermal->initial_temperature : 0.0;
    p->bulk_end = s1->bulk_temperature;
    double fmin_, fmax_;
    force_extremes(m, t_s, &fmin_, &fmax_);
    p->force_max = fmax(fmax_, 0.0);
    const sync_actuation *a = m->act;
    if (a->has_width) {
        double face = sin(a->half_angle) * 2.0 * SYNC_PI * a->mean_radius * a->width;
        p->pressure_max = fmax(fmax_, 0.0) / face;
        p->pressure_min = fmax(fmin_, 0.0) / face;
    }
    /* momentum: J_1 w_1 + J_3 w_3 falls by the loads' impulse, which the closed forms give */
    double wf = (j1 * w0 + j3 * w3 - v1 - d1) / (j1 + j3);
    p->momentum_residual = fabs(p->speed_final - wf) / w3;
    double ke0 = 0.5 * (j1 * w0 * w0 + j3 * w3 * w3);
    double ke1 = 0.5 * (j1 * s1->omega_1 * s1->omega_1 + j3 * s1->omega_3 * s1->omega_3);
    double scale = fmax(fmax(fabs(ke0 - ke1), s1->work), DBL_MIN);
    p->energy_residual = fabs(ke0 - ke1 - r->energy_loads - s1->work) / scale;
    hold_check(m, t_s, sync_coupled_surface_temperature(s1), p);
    p->holds_all = p->holds;
    p->surface_peak_all = p->surface_peak;
    p->clamped = r->clamped;
    if (p->touch) {
        p->warnings |= SYNC_COUPLED_WARN_TOUCH;
    }
    if (r->cone_open) {
        p->warnings |= SYNC_COUPLED_WARN_CONE_OPEN;
    }
}

sync_status sync_coupled_solve(const sync_coupled *m, const sync_coupled_options *opt,
                               sync_coupled_plan *plan, sync_coupled_shift *shifts) {
    if (m == NULL || opt == NULL || plan == NULL || !(opt->horizon > 0.0) ||
        opt->repeat > SYNC_REPEAT_MAX || !(opt->interval >= 0.0) ||
        (opt->samples > 0 && opt->trajectory == NULL)) {
        return SYNC_ERR_ARGUMENT;
    }
    if (!sync_coupled_valid(m)) {
        return SYNC_ERR_INVALID;
    }
    *plan = (sync_coupled_plan){0};
    sync_coupled_state s1;
    sync_phase_result r;
    bool regrown;
    double span;
    sync_status st = first_shift(m, opt->horizon, opt->samples, opt->trajectory, &s1, &r, &span,
                                 &regrown, NULL, 0, NULL);
    if (st == SYNC_ERR_NO_ROOT) {
        plan->t_s = r.t_stop;
        plan->slip_end = s1.omega_3 - s1.omega_1;
    }
    if (st != SYNC_OK) {
        return st;
    }
    first_figures(m, &s1, &r, plan);
    plan->flash_span = span;
    if (regrown) {
        plan->warnings |= SYNC_COUPLED_WARN_SPAN;
    }
    plan->steps = r.steps;
    size_t count = opt->repeat > 0 ? opt->repeat : 1;
    if (shifts != NULL) {
        shifts[0] = (sync_coupled_shift){.t_s = plan->t_s,
                                         .work = plan->work,
                                         .bulk_start = plan->bulk_start,
                                         .bulk_end = plan->bulk_end,
                                         .surface_peak = plan->surface_peak,
                                         .surface_peak_time = plan->surface_peak_time,
                                         .holds = plan->holds};
    }
    double tb = plan->bulk_end;
    for (size_t k = 1; k < count && m->thermal != NULL; k++) {
        double start = cooled(m->thermal, tb, opt->interval);
        st = one_shift(m, span, start, opt->horizon, 0, NULL, &s1, &r, NULL, 0, NULL);
        if (st == SYNC_OK && r.t_stop > span) {
            st = SYNC_ERR_WORK_LIMIT; /* a later shift may not outgrow the first's kernel */
        }
        plan->steps += r.steps;
        if (st == SYNC_OK && plan->steps > SYNC_COUPLED_MAX_TOTAL) {
            st = SYNC_ERR_WORK_LIMIT;
        }
        if (st != SYNC_OK) {
            return st;
        }
        sync_coupled_plan p = {0};
        hold_check(m, r.t_stop, sync_coupled_surface_temperature(&s1), &p);
        if (shifts != NULL) {
            shifts[k] = (sync_coupled_shift){.t_s = r.t_stop,
                                             .work = s1.work,
                                             .bulk_start = start,
                                             .bulk_end = s1.bulk_temperature,
                                             .surface_peak = r.surface_peak,
                                             .surface_peak_time = r.surface_peak_time,
                                             .holds = p.holds};
        }
        if (r.surface_peak > plan->surface_peak_all) {
            plan->surface_peak_all = r.surface_peak;
            plan->surface_peak_shift = k;
        }
        plan->holds_all &= p.holds;
        plan->clamped |= r.clamped;
        plan->warnings |= r.cone_open ? SYNC_COUPLED_WARN_CONE_OPEN : 0u;
        tb = s1.bulk_temperature;
    }
    plan->shifts = m->thermal != NULL ? count : 1;
    if (!plan->holds_all) {
        plan->warnings |= SYNC_COUPLED_WARN_SLIPS_AFTER;
    }
    if (plan->clamped & ~(unsigned)SYNC_CLAMP_FACTOR) {
        plan->warnings |= SYNC_COUPLED_WARN_CLAMPED;
    }
    if (plan->clamped & SYNC_CLAMP_FACTOR) {
        plan->warnings |= SYNC_COUPLED_WARN_FACTOR;
    }
    return plan_finite(plan) ? SYNC_OK : SYNC_ERR_RANGE;
}

sync_status sync_coupled_time(const sync_coupled *m, double horizon, double *t_s) {
    if (m == NULL || t_s == NULL || !(horizon > 0.0)) {
        return SYNC_ERR_ARGUMENT;
    }
    if (!sync_coupled_valid(m)) {
        return SYNC_ERR_INVALID;
    }
    sync_coupled_state s1;
    sync_phase_result r;
    double span;
    bool regrown;
    sync_status st = first_shift(m, horizon, 0, NULL, &s1, &r, &span, &regrown, NULL, 0, NULL);
    if (st == SYNC_OK) {
        *t_s = r.t_stop;
    }
    return st == SYNC_OK && !(*t_s >= DBL_MIN) ? SYNC_ERR_RANGE : st;
}

sync_status sync_coupled_design(const sync_coupled *m, const sync_coupled_plan *p,
                                sync_design *out) {
    if (m == NULL || m->act == NULL || p == NULL || out == NULL) {
        return SYNC_ERR_ARGUMENT;
    }
    const sync_actuation *a = m->act;
    double cone = a->cone_count * a->mean_radius / sin(a->half_angle), T = p->t_s;
    *out = (sync_design){.torque_per_newton = cone * p->mu_start,
                         .control_mean = p->cone_torque_mean,
                         .control_max = p->cone_torque_max,
                         .force_mean = p->force_mean,
                         .force_max = p->force_max,
                         .friction_work = p->work,
                         .power_peak = p->power_peak,
                         .power_peak_time = p->power_peak_time,
                         .within_energy = true,
                         .within_power = true,
                         .within_pressure = true,
                         .within_surface = true};
    if (a->has_width) {
        double face = sin(a->half_angle) * 2.0 * SYNC_PI * a->mean_radius * a->width;
        out->has_area = true;
        out->area = a->cone_count * 2.0 * SYNC_PI * a->mean_radius * a->width;
        out->energy_per_area = p->work / out->area;
        out->power_per_area_mean = out->energy_per_area / T;
        out->power_per_area_peak = p->power_peak / out->area;
        out->pressure_mean = p->force_mean / face;
        out->pressure_max = p->force_max / face;
        const struct {
            bool has;
            double value, limit;
            bool *within;
            unsigned bit;
        } checks[] = {{a->has_energy_limit, out->energy_per_area, a->energy_limit,
                       &out->within_energy, SYNC_DESIGN_OVER_ENERGY},
                      {a->has_power_limit, out->power_per_area_peak, a->power_limit,
                       &out->within_power, SYNC_DESIGN_OVER_POWER},
                      {a->has_pressure_limit, out->pressure_max, a->pressure_limit,
                       &out->within_pressure, SYNC_DESIGN_OVER_PRESSURE},
                      {a->has_surface_limit && m->thermal != NULL, p->surface_peak_all,
                       a->surface_limit, &out->within_surface, SYNC_DESIGN_OVER_SURFACE}};
        for (size_t i = 0; i < sizeof checks / sizeof checks[0]; i++) {
            if (checks[i].has && checks[i].value > checks[i].limit) {
                *checks[i].within = false;
                out->warnings |= checks[i].bit;
            }
        }
    }
    if (a->has_blocker) {
        double kb = sync_index_torque_per_newton(a);
        out->has_blocker = true;
        out->index_per_newton = kb;
        out->index_mean = kb * p->force_mean;
        out->index_max = kb >= 0.0 ? kb * p->force_max : 0.0;
        if (kb > 0.0) {
            out->has_safety = true;
            out->safety_min = p->mu_min * cone / kb;
            out->blocks = out->safety_min >= 1.0;
            if (!out->blocks) {
                out->warnings |= SYNC_DESIGN_INDEXES_EARLY;
            }
        } else {
            out->blocks = true;
            out->warnings |= SYNC_DESIGN_SELF_LOCKING;
        }
    }
    const double v[] = {out->energy_per_area, out->power_per_area_peak, out->pressure_max,
                        out->index_max, out->has_safety ? out->safety_min : 0.0};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        if (!isfinite(v[i])) {
            return SYNC_ERR_RANGE;
        }
    }
    return SYNC_OK;
}

/* ---- Gradient -------------------------------------------------------------------------------- */

sync_status sync_coupled_gradient(const sync_coupled *m, double horizon, double *const *params,
                                  size_t n, double *out) {
    if (m == NULL || (n > 0 && (params == NULL || out == NULL)) || n > SYNC_COUPLED_MAX_PARAMS ||
        !(horizon > 0.0)) {
        return SYNC_ERR_ARGUMENT;
    }
    if (n == 0) {
        return SYNC_OK;
    }
    sync_coupled_state s1;
    sync_phase_result r;
    double span, ds[SYNC_COUPLED_MAX_PARAMS];
    bool regrown;
    sync_status st = first_shift(m, horizon, 0, NULL, &s1, &r, &span, &regrown, params, n, ds);
    if (st != SYNC_OK) {
        return st;
    }
    if (r.end == SYNC_PHASE_TOUCH || !(r.slip_rate < 0.0)) {
        return SYNC_ERR_TANGENT_ROOT;
    }
    for (size_t i = 0; i < n; i++) {
        out[i] = -ds[i] / r.slip_rate;
        if (!isfinite(out[i])) {
            return SYNC_ERR_RANGE;
        }
    }
    return SYNC_OK;
}

/* ---- The inverse problem --------------------------------------------------------------------- */

/* Whether the force scaled by k locks up by the target. It integrates up to the horizon, not the
 * target, so that its t_s is the one a plan with that horizon finds: the integrator's path (and
 * so t_s, within its tolerance) depends on where it is told to stop. The budget (NULL: none) is
 * asked first: SYNC_ERR_STOPPED when it says stop. */
static sync_status reaches(const sync_coupled *m, double k, double target, double horizon,
                           bool *yes, double *t_s) {
    *yes = false;
    const sync_budget *b = m->budget;
    if (b != NULL && b->stop != NULL && b->stop(b->ctx)) {
        return SYNC_ERR_STOPPED;
    }
    sync_actuation a = *m->act;
    a.ratio *= k;
    sync_coupled mk = *m;
    mk.act = &a;
    sync_status st = sync_coupled_time(&mk, horizon, t_s);
    *yes = st == SYNC_OK && *t_s <= target;
    return st == SYNC_OK || st == SYNC_ERR_NO_ROOT ? SYNC_OK : st;
}

#define INVERSE_STEPS 200 /* bisection steps: far more than the ~60 that reach 4 ulps */

sync_status sync_coupled_inverse(const sync_coupled *m, double target, double horizon, bool has_cap,
                                 double cap_force, sync_inverse *out) {
    if (m == NULL || out == NULL || !(target > 0.0 && target <= horizon) ||
        (has_cap && !(cap_force > 0.0))) {
        return SYNC_ERR_ARGUMENT;
    }
    if (!sync_coupled_valid(m)) {
        return SYNC_ERR_INVALID;
    }
    *out = (sync_inverse){0};
    double lo = 0.0, hi = 1.0, t_s = 0.0;
    bool yes;
    sync_status st = reaches(m, hi, target, horizon, &yes, &t_s);
    for (int i = 0; st == SYNC_OK && !yes && i < 64; i++) { /* grow until it reaches */
        lo = hi;
        hi *= 2.0;
        st = reaches(m, hi, target, horizon, &yes, &t_s);
    }
    if (st == SYNC_OK && !yes) {
        return SYNC_ERR_TARGET_UNREACHABLE;
    }
    if (st == SYNC_OK && lo == 0.0) { /* shrink until it does not */
        lo = hi;
        for (int i = 0; st == SYNC_OK && yes && i < 1100; i++) {
            hi = lo;
            lo *= 0.5;
            st = reaches(m, lo, target, horizon, &yes, &t_s);
        }
    }
    for (int i = 0; st == SYNC_OK && i < INVERSE_STEPS && hi - lo > 2.0 * DBL_EPSILON * hi; i++) {
        double mid = hi / lo > 4.0 ? sqrt(lo * hi) : 0.5 * (lo + hi);
        st = reaches(m, mid, target, horizon, &yes, &t_s);
        *(yes ? &hi : &lo) = mid;
    }
    if (st != SYNC_OK) {
        return st;
    }
    st = reaches(m, hi, target, horizon, &yes, &t_s);
    if (st != SYNC_OK || !yes) {
        return st != SYNC_OK ? st : SYNC_ERR_RANGE;
    }
    out->scale = hi;
    out->t_s = t_s;
    /* t_s(k) is continuous; within the integration's accuracy of the target it is the target */
    out->reached_early = t_s < target * (1.0 - 1e-6);
    if (has_cap) {
        double flo, fhi;
        force_extremes(m, target, &flo, &fhi);
        out->has_max = true;
        out->scale_max = fhi > 0.0 ? cap_force / fhi : HUGE_VAL;
        if (out->scale > out->scale_max) {
            double tm;
            bool ok;
            if (reaches(m, out->scale_max, horizon, horizon, &ok, &tm) == SYNC_OK && ok) {
                out->has_t_s_at_max = true;
                out->t_s_at_max = tm;
            }
            return SYNC_ERR_TARGET_UNREACHABLE;
        }
    }
    return isfinite(out->scale) ? SYNC_OK : SYNC_ERR_RANGE;
}
