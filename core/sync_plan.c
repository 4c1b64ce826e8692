/* sync_plan.c - a whole plan: t_s, the split's internal torques, statistics, check, gradient. */
#include "sync_internal.h"

#include <float.h>
#include <math.h>

sync_combo sync_combo_sub(sync_combo x, const sync_combo *y) {
    x.c0 -= y->c0;
    x.c1 -= y->c1;
    x.c2 -= y->c2;
    x.k_control -= y->k_control;
    x.k_vehicle -= y->k_vehicle;
    x.k_drag -= y->k_drag;
    return x;
}

/* The next integral of a level-1 combination whose value at 0 is c0 (for angles). */
static sync_combo combo_integrate(sync_combo x, double c0) {
    x.level++;
    x.c2 = 0.5 * x.c1;
    x.c1 = x.c0;
    x.c0 = c0;
    return x;
}

/* Speed of a body as level 1: omega0 + (integral of its net torque) / J (eq. 12). */
static sync_combo speed_combo(const sync_plan *plan, int body) {
    const sync_system *sys = plan->sys;
    const sync_combo *s = &plan->m_s, *r = &plan->m_r;
    sync_combo c = {.level = 1};
    double j;
    switch (body) {
        case 0: /* J_v w_s' = M_s - M_v + M_F */
            j = sys->inertia_sleeve;
            c.c0 = sys->omega;
            c.c1 = s->c0 / j;
            c.k_control = (s->k_control + 1.0) / j;
            c.k_vehicle = (s->k_vehicle - 1.0) / j;
            c.k_drag = s->k_drag / j;
            break;
        case 1: /* J_r w_r' = M_r - M_s */
            j = sys->inertia_ring;
            c.c0 = sys->ring_ratio * sys->omega;
            c.c1 = (r->c0 - s->c0) / j;
            c.k_control = (r->k_control - s->k_control) / j;
            c.k_vehicle = (r->k_vehicle - s->k_vehicle) / j;
            c.k_drag = (r->k_drag - s->k_drag) / j;
            break;
        default: /* J_d w_g' = -M_d - M_r */
            j = sys->inertia_gear;
            c.c0 = sys->gear_step * sys->omega;
            c.c1 = -r->c0 / j;
            c.k_control = -r->k_control / j;
            c.k_vehicle = -r->k_vehicle / j;
            c.k_drag = (-1.0 - r->k_drag) / j;
            break;
    }
    return c;
}

sync_combo sync_plan_combo(const sync_plan *plan, sync_quantity q) {
    const sync_system *sys = plan->sys;
    switch (q) {
        case SYNC_Q_ANGLE_SLEEVE:
            return combo_integrate(speed_combo(plan, 0), sys->angle0_sleeve);
        case SYNC_Q_ANGLE_RING:
            return combo_integrate(speed_combo(plan, 1), sys->angle0_ring);
        case SYNC_Q_ANGLE_GEAR:
            return combo_integrate(speed_combo(plan, 2), sys->angle0_gear);
        case SYNC_Q_SPEED_SLEEVE:
            return speed_combo(plan, 0);
        case SYNC_Q_SPEED_RING:
            return speed_combo(plan, 1);
        case SYNC_Q_SPEED_GEAR:
            return speed_combo(plan, 2);
        case SYNC_Q_TORQUE_SR:
            return plan->m_s;
        case SYNC_Q_TORQUE_RG:
            return plan->m_r;
        case SYNC_Q_COMFORT:
            return (sync_combo){.level = 0, .k_control = 1.0, .k_vehicle = -1.0, .k_drag = -1.0};
        case SYNC_Q_SLIP_SR: {
            sync_combo r = speed_combo(plan, 1), s = speed_combo(plan, 0);
            return sync_combo_sub(r, &s);
        }
        case SYNC_Q_SLIP_RG: {
            sync_combo g = speed_combo(plan, 2), r = speed_combo(plan, 1);
            return sync_combo_sub(g, &r);
        }
    }
    return (sync_combo){.level = 0};
}

double sync_plan_value(const sync_plan *plan, sync_quantity q, double t) {
    sync_combo c = sync_plan_combo(plan, q);
    return sync_combo_eval(plan->sys, &c, t);
}

/* The split's internal torques (contract: constant, uniform, gear_steady). */
static void split_torques(sync_plan *plan) {
    const sync_system *sys = plan->sys;
    double T = plan->t_s;
    double pv = sys->inertia_sleeve * sys->omega * (sys->gear_step - 1.0);
    double pr = sys->inertia_ring * sys->omega * (sys->gear_step - sys->ring_ratio);
    sync_combo s = {.level = 0}, r = {.level = 0};
    switch (plan->split) {
        case SYNC_SPLIT_CONSTANT:
            r.c0 = -sync_profile_level(&sys->drag, 1, T, false) / T;
            s.c0 = r.c0 - pr / T;
            break;
        case SYNC_SPLIT_UNIFORM:
            s.c0 = pv / T;
            s.k_vehicle = 1.0;
            s.k_control = -1.0;
            r = s;
            r.c0 = s.c0 + pr / T;
            break;
        case SYNC_SPLIT_GEAR_STEADY:
            r.k_drag = -1.0;
            s.k_drag = -1.0;
            s.c0 = -pr / T;
            break;
    }
    plan->m_s = s;
    plan->m_r = r;
}

static bool combo_is_constant(const sync_combo *c) {
    return c->level == 0 && c->k_control == 0.0 && c->k_vehicle == 0.0 && c->k_drag == 0.0;
}

static sync_stats torque_stats(const sync_plan *plan, const sync_combo *m, bool *approx) {
    double T = plan->t_s;
    if (combo_is_constant(m)) {
        return (sync_stats){m->c0, m->c0, m->c0, fabs(m->c0)};
    }
    sync_combo m1 = *m;
    m1.level = 1;
    m1.c1 = m->c0;
    m1.c0 = 0.0;
    sync_stats st;
    st.mean = sync_combo_eval(plan->sys, &m1, T) / T;
    sync_target tg = {.sys = plan->sys, .f = *m, .has_g = false};
    st.max = sync_extremum(&tg, 0.0, T, 1.0, NULL, approx);
    st.min = sync_extremum(&tg, 0.0, T, -1.0, NULL, approx);
    tg.g = *m;
    tg.has_g = true;
    st.rms = sqrt(fmax(0.0, sync_integrate(&tg, 0.0, T, approx)) / T);
    return st;
}

static bool loads_constant(const sync_system *sys) {
    return sync_profile_is_constant(&sys->control, NULL) &&
           sync_profile_is_constant(&sys->vehicle, NULL) &&
           sync_profile_is_constant(&sys->drag, NULL);
}

/* Friction work and the extremes of the power M * slip of one interface. */
static void interface_energy(const sync_plan *plan, const sync_combo *m, sync_quantity slip_q,
                             double *work, double *pmin, double *pmax, bool *approx) {
    double T = plan->t_s;
    sync_combo slip = sync_plan_combo(plan, slip_q);
    if (combo_is_constant(m)) {
        sync_combo angle = combo_integrate(slip, 0.0);
        *work = m->c0 * sync_combo_eval(plan->sys, &angle, T);
        /* with constant loads a level-1 combination is linear in t */
        sync_target tg = {
            .sys = plan->sys, .f = slip, .has_g = false, .linear = loads_constant(plan->sys)};
        double smax = sync_extremum(&tg, 0.0, T, 1.0, NULL, approx);
        double smin = sync_extremum(&tg, 0.0, T, -1.0, NULL, approx);
        *pmax = fmax(m->c0 * smax, m->c0 * smin);
        *pmin = fmin(m->c0 * smax, m->c0 * smin);
        return;
    }
    sync_target tg = {.sys = plan->sys, .f = *m, .g = slip, .has_g = true};
    *work = sync_integrate(&tg, 0.0, T, approx);
    *pmax = sync_extremum(&tg, 0.0, T, 1.0, NULL, approx);
    *pmin = sync_extremum(&tg, 0.0, T, -1.0, NULL, approx);
}

void sync_control_peak(const sync_system *sys, double t_s, double *peak, double *at, bool *approx) {
    sync_target tf = {.sys = sys, .f = {.level = 0, .k_control = 1.0}};
    *peak = sync_extremum(&tf, 0.0, t_s, 1.0, at, approx);
}

/* Whether every number of a solved plan is finite (the contract of SYNC_OK). */
static bool plan_in_range(const sync_plan *p) {
    const double v[] = {p->t_s,
                        p->has_static ? p->t_s_static : 0.0,
                        p->impulse,
                        p->speed_final,
                        p->torque_sr.mean,
                        p->torque_sr.min,
                        p->torque_sr.max,
                        p->torque_sr.rms,
                        p->torque_rg.mean,
                        p->torque_rg.min,
                        p->torque_rg.max,
                        p->torque_rg.rms,
                        p->comfort_mean,
                        p->comfort_max,
                        p->comfort_at_ts,
                        p->work_sr,
                        p->work_rg,
                        p->peak_power_sr,
                        p->peak_power_rg,
                        p->power_min_sr,
                        p->power_max_sr,
                        p->power_min_rg,
                        p->power_max_rg,
                        p->control_peak,
                        p->control_peak_time,
                        p->has_residual ? p->speed_residual : 0.0};
    return sync_all_finite(v, sizeof v / sizeof v[0]) && p->t_s >= DBL_MIN;
}

static bool system_has_harmonic(const sync_system *sys) {
    return sync_profile_has_harmonic(&sys->control) || sync_profile_has_harmonic(&sys->vehicle) ||
           sync_profile_has_harmonic(&sys->drag);
}

sync_status sync_plan_solve(const sync_system *sys, const sync_options *opt, sync_plan *plan,
                            double *mean_net_torque) {
    if (sys == NULL || opt == NULL || plan == NULL) {
        return SYNC_ERR_ARGUMENT;
    }
    if (sync_validate(sys, opt, NULL, 0) != 0) {
        return SYNC_ERR_INVALID;
    }
    *plan = (sync_plan){.sys = sys, .split = opt->split};
    double t_s;
    sync_status st = sync_solve_time(sys, opt->horizon, false, &t_s, mean_net_torque);
    if (st != SYNC_OK) {
        return st;
    }
    plan->t_s = t_s;
    plan->impulse = sync_impulse(sys);
    plan->speed_final = sys->gear_step * sys->omega;
    bool approx = false;
    if (opt->has_control_max) {
        sync_control_peak(sys, t_s, &plan->control_peak, &plan->control_peak_time, &approx);
        if (plan->control_peak > opt->control_max) {
            return SYNC_ERR_CONTROL_ABOVE_MAX;
        }
    }
    split_torques(plan);
    plan->torque_sr = torque_stats(plan, &plan->m_s, &approx);
    plan->torque_rg = torque_stats(plan, &plan->m_r, &approx);

    sync_target qc = {
        .sys = sys, .f = sync_plan_combo(plan, SYNC_Q_COMFORT), .linear = loads_constant(sys)};
    plan->comfort_mean = plan->impulse / t_s;
    double qmax = sync_extremum(&qc, 0.0, t_s, 1.0, NULL, &approx);
    double qmin = sync_extremum(&qc, 0.0, t_s, -1.0, NULL, &approx);
    plan->comfort_max = fmax(fabs(qmax), fabs(qmin));
    plan->comfort_at_ts = sync_target_eval(&qc, t_s);
    double g_error = 8.0 * DBL_EPSILON * (plan->impulse + plan->comfort_max * t_s);
    double slope_bound = sync_combo_bound(sys, &qc.f, 1, 0.0, t_s);
    if (fabs(plan->comfort_at_ts) <= SYNC_TANGENT_FACTOR * sqrt(g_error * slope_bound)) {
        plan->warnings |= SYNC_WARN_TANGENT_ROOT;
    }

    interface_energy(plan, &plan->m_s, SYNC_Q_SLIP_SR, &plan->work_sr, &plan->power_min_sr,
                     &plan->power_max_sr, &approx);
    interface_energy(plan, &plan->m_r, SYNC_Q_SLIP_RG, &plan->work_rg, &plan->power_min_rg,
                     &plan->power_max_rg, &approx);
    plan->peak_power_sr = fmax(fabs(plan->power_min_sr), fabs(plan->power_max_sr));
    plan->peak_power_rg = fmax(fabs(plan->power_min_rg), fabs(plan->power_max_rg));

    if (system_has_harmonic(sys)) {
        double ts0;
        if (sync_solve_time(sys, opt->horizon, true, &ts0, NULL) == SYNC_OK) {
            plan->t_s_static = ts0;
            plan->has_static = true;
        } else {
            plan->warnings |= SYNC_WARN_NO_STATIC_ROOT;
        }
    } else {
        plan->t_s_static = t_s;
        plan->has_static = true;
    }

    double speeds[3];
    if (sync_ode_check(plan, speeds)) {
        double res = 0.0;
        for (int i = 0; i < 3; i++) { /* a NaN speed must not vanish in fmax */
            double r = fabs(speeds[i] - plan->speed_final) / plan->speed_final;
            res = isfinite(r) ? fmax(res, r) : r;
        }
        plan->speed_residual = res;
        plan->has_residual = isfinite(res);
    }
    if (!plan->has_residual) {
        plan->warnings |= SYNC_WARN_CHECK_INCOMPLETE;
    }
    if (approx) {
        plan->warnings |= SYNC_WARN_APPROXIMATE;
    }
    if (!plan_in_range(plan)) {
        return SYNC_ERR_RANGE;
    }
    SYNC_ASSERT(plan->t_s <= opt->horizon && (!plan->has_static || plan->t_s_static > 0.0));
    return SYNC_OK;
}

/* ---- Gradient -------------------------------------------------------------------------------- */

/* Whether the gradient can be asked of a plan: SYNC_OK, or why not. */
static sync_status gradient_defined(const sync_plan *plan, const void *out) {
    if (plan == NULL || plan->sys == NULL || out == NULL) {
        return SYNC_ERR_ARGUMENT;
    }
    if ((plan->warnings & SYNC_WARN_TANGENT_ROOT) != 0 || plan->comfort_at_ts == 0.0) {
        return SYNC_ERR_TANGENT_ROOT;
    }
    return SYNC_OK;
}

/* SYNC_OK only when every derivative is finite (SYNC_ERR_RANGE otherwise). */
static sync_status all_finite(const double *v, size_t n) {
    return sync_all_finite(v, n) ? SYNC_OK : SYNC_ERR_RANGE;
}

sync_status sync_plan_gradient_base(const sync_plan *plan, sync_gradient_base *out) {
    sync_status st = gradient_defined(plan, out);
    if (st != SYNC_OK) {
        return st;
    }
    const sync_system *s = plan->sys;
    double q = plan->comfort_at_ts, r = s->gear_step, r1 = s->ring_ratio, w = s->omega;
    /* dt_s/dp = -(dG/dp)/Q_c(t_s), with dG/dp = -d(impulse)/dp for these parameters. */
    out->inertia_sleeve = w * (r - 1.0) / q;
    out->inertia_ring = w * (r - r1) / q;
    out->omega = (s->inertia_sleeve * (r - 1.0) + s->inertia_ring * (r - r1)) / q;
    out->ring_ratio = -w * s->inertia_ring / q;
    out->gear_step = w * (s->inertia_sleeve + s->inertia_ring) / q;
    const double v[] = {out->inertia_sleeve, out->inertia_ring, out->omega, out->ring_ratio,
                        out->gear_step};
    return all_finite(v, sizeof v / sizeof v[0]);
}

sync_status sync_plan_gradient_term(const sync_plan *plan, sync_load load, size_t term,
                                    double *out) {
    sync_status st = gradient_defined(plan, out);
    if (st != SYNC_OK) {
        return st;
    }
    const sync_system *s = plan->sys;
    const sync_profile *p = sync_system_profile(s, load);
    if (term >= p->count) {
        return SYNC_ERR_ARGUMENT;
    }
    double sign = load == SYNC_LOAD_CONTROL ? 1.0 : -1.0;
    const sync_term *tm = &p->terms[term];
    sync_term_integral_partials(tm, plan->t_s, out);
    size_t n = sync_term_param_count(tm);
    for (size_t i = 0; i < n; i++) {
        out[i] = -sign * out[i] / plan->comfort_at_ts;
    }
    return all_finite(out, n);
}
