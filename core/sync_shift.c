/* sync_shift.c - the whole shift phase by phase: the integrator between, the paper's phase 3. */
#include "sync_shift_internal.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

const char *sync_shift_phase_name(sync_shift_phase p) {
    static const char *const names[SYNC_PHASES] = {
        "free_travel", "presynchronization", "blocking",  "unblocking",
        "free_fly",    "second_bump",        "engagement"};
    return (unsigned)p < SYNC_PHASES ? names[p] : "";
}

static size_t table_work(const sync_profile *p) {
    size_t n = 0;
    for (size_t i = 0; i < p->count; i++) {
        if (p->terms[i].kind == SYNC_TERM_TABLE) {
            n += 4 * (p->terms[i].u.table.n + 1);
        }
    }
    return n;
}

size_t sync_shift_work_size(const sync_system *sys, const sync_shift_spec *s) {
    const sync_profile *drive = s->actuator == SYNC_ACTUATOR_POSITION ? &s->target : &s->force;
    return table_work(&sys->vehicle) + table_work(&sys->drag) + table_work(drive) + 1;
}

/* ---- Phases --------------------------------------------------------------------------------- */

static void phase_begin(shift_engine *e, sync_shift_phase p, double x_end) {
    e->mode.phase = p;
    e->x_end = x_end;
    e->n_legs = 0;
    e->peak = -HUGE_VAL;
    e->peak_t = e->t;
    e->peak_x = e->y[Y_X];
    e->out->phase[p] = (sync_shift_phase_result){.reached = true,
                                                 .t0 = e->t,
                                                 .t1 = e->t,
                                                 .x0 = e->y[Y_X],
                                                 .x1 = e->y[Y_X],
                                                 .v0 = e->y[Y_V],
                                                 .v1 = e->y[Y_V],
                                                 .peak = 0.0,
                                                 .peak_time = e->t,
                                                 .peak_x = e->y[Y_X]};
}

/* Closes phase p at the engine's state; samples it when a trace is asked for. */
static sync_status phase_close(shift_engine *e, sync_shift_phase p, sync_shift_trace *tr) {
    sync_shift_phase_result *r = &e->out->phase[p];
    r->t1 = e->t;
    r->x1 = e->y[Y_X];
    r->v1 = e->y[Y_V];
    if (e->peak > -HUGE_VAL) {
        r->peak = e->peak;
        r->peak_time = e->peak_t;
        r->peak_x = e->peak_x;
    }
    if (tr != NULL && tr->per_phase >= 2) {
        return sync_shift_sample(e, r->t0, r->t1, e->y, tr);
    }
    return SYNC_OK;
}

/* Integrates phase p to x_end; *horizon when the horizon came first. */
static sync_status run_phase(shift_engine *e, sync_shift_phase p, double x_end,
                             sync_shift_trace *tr, bool *horizon) {
    phase_begin(e, p, x_end);
    shift_stop stop = LEG_END;
    sync_status st = sync_shift_run(e, &stop);
    if (st != SYNC_OK) {
        return st;
    }
    *horizon = stop == LEG_HORIZON;
    return phase_close(e, p, tr);
}

/* The shift force of phase 3 as a control torque of the plan, shifted to start at t2. */
static sync_status phase3_system(shift_engine *e, double t2, double *work, size_t work_len) {
    sync_shift_result *o = e->out;
    const sync_system *s = e->sys;
    const sync_shift_spec *sp = e->sp;
    sync_system *ps = &o->plan_sys;
    *ps = (sync_system){.inertia_sleeve = s->inertia_sleeve,
                        .inertia_ring = s->inertia_ring,
                        .inertia_gear = s->inertia_gear,
                        .omega = e->y[Y_WS],
                        .ring_ratio = e->y[Y_WR] / e->y[Y_WS],
                        .gear_step = e->y[Y_WG] / e->y[Y_WS]};
    size_t used = 0, u;
    const sync_profile *from[3] = {&s->vehicle, &s->drag, NULL};
    for (int i = 0; i < 2; i++) {
        u = sync_profile_shift(from[i], t2, 1.0, o->plan_terms[i], work + used, work_len - used);
        if (u == SIZE_MAX) {
            return SYNC_ERR_ARGUMENT;
        }
        used += u;
    }
    ps->vehicle = (sync_profile){o->plan_terms[0], s->vehicle.count};
    ps->drag = (sync_profile){o->plan_terms[1], s->drag.count};
    size_t n;
    if (sp->actuator == SYNC_ACTUATOR_FORCE) {
        /* M_F = n mu R_m ratio efficiency / sin(alpha) times the lever force, as /v1/plan */
        u = sync_profile_shift(&sp->force, t2, sync_control_per_shift_newton(e->act),
                               o->plan_terms[2], work + used, work_len - used);
        n = sp->force.count;
    } else {
        /* the sleeve at rest at x_b: F = k (x_target(t) - x_b) */
        double k = e->k_cone * sp->stiffness;
        u = sync_profile_shift(&sp->target, t2, k, o->plan_terms[2], work + used, work_len - used);
        n = sp->target.count;
        o->plan_terms[2][n++] =
            (sync_term){.kind = SYNC_TERM_CONSTANT, .u.constant.value = -k * e->y[Y_X]};
    }
    if (u == SIZE_MAX) {
        return SYNC_ERR_ARGUMENT;
    }
    ps->control = (sync_profile){o->plan_terms[2], n};
    return SYNC_OK;
}

/* The trace of phase 3: the plan's speeds, the sleeve at rest on the chamfer. */
static void phase3_trace(shift_engine *e, double t2, sync_shift_trace *tr) {
    const sync_plan *pl = &e->out->plan;
    shift_mode m = e->mode;
    m.phase = SYNC_PHASE_BLOCKING;
    m.rest = true;
    size_t n = tr->per_phase;
    for (size_t k = 0; k < n; k++) {
        double tau = pl->t_s * ((double)k / (double)(n - 1));
        double y[Y_N];
        memcpy(y, e->y, sizeof y);
        y[Y_V] = 0.0;
        y[Y_WS] = sync_plan_value(pl, SYNC_Q_SPEED_SLEEVE, tau);
        y[Y_WR] = sync_plan_value(pl, SYNC_Q_SPEED_RING, tau);
        y[Y_WG] = sync_plan_value(pl, SYNC_Q_SPEED_GEAR, tau);
        y[Y_RING] = e->sp->index_angle;
        sync_shift_row(e, &m, k + 1 == n ? t2 + pl->t_s : t2 + tau, y, tr);
    }
}

/* All three bodies locked as one (momentum kept). */
static void lock_all(shift_engine *e) {
    const sync_system *s = e->sys;
    double j1 = s->inertia_sleeve + s->inertia_ring, j3 = s->inertia_gear;
    double w = (j1 * e->y[Y_WS] + j3 * e->y[Y_WG]) / (j1 + j3);
    e->y[Y_WS] = e->y[Y_WR] = e->y[Y_WG] = w;
}

/* Blocking and main synchronization (phase 3): *stop when the shift ends in it. */
static sync_status blocking(shift_engine *e, const sync_options *opt, double *work, size_t work_len,
                            sync_shift_trace *tr, bool *stop) {
    sync_shift_result *o = e->out;
    double t2 = e->t;
    phase_begin(e, SYNC_PHASE_BLOCKING, e->y[Y_X]);
    e->mode.rest = true;
    if (o->has_safety && o->blocking_safety < 1.0) {
        o->outcome = SYNC_SHIFT_CLASH; /* the chamfer turns the ring out before synchronization */
        o->clash_cause = SYNC_CLASH_SAFETY;
        *stop = true;
        return phase_close(e, SYNC_PHASE_BLOCKING, tr);
    }
    if (!(e->y[Y_WG] > e->y[Y_WS])) { /* presynchronization got there already */
        lock_all(e);
        o->warnings |= SYNC_SHIFT_WARN_PRESYNCED;
        return phase_close(e, SYNC_PHASE_BLOCKING, tr);
    }
    sync_status st = phase3_system(e, t2, work, work_len);
    if (st != SYNC_OK) {
        return st;
    }
    sync_options o3 = *opt;
    o3.horizon = opt->horizon - t2;
    if (sync_validate(&o->plan_sys, &o3, NULL, 0) != 0) {
        return SYNC_ERR_RANGE; /* speeds too close together to make an impulse of */
    }
    double mean;
    st = sync_plan_solve(&o->plan_sys, &o3, &o->plan, &mean);
    if (st == SYNC_ERR_NO_ROOT) {
        o->outcome = SYNC_SHIFT_NOT_ENGAGED; /* synchronization outlasts the horizon */
        e->t = opt->horizon;
        *stop = true;
        o->phase[SYNC_PHASE_BLOCKING].t1 = e->t;
        return SYNC_OK;
    }
    if (st != SYNC_OK) {
        return st;
    }
    o->has_plan = true;
    if (sync_design_solve(&o->plan, e->act, &o->design) != SYNC_OK) {
        return SYNC_ERR_RANGE;
    }
    o->sync_peak = o->design.force_max;
    o->sync_peak_time = t2 + o->plan.control_peak_time;
    if (tr != NULL && tr->per_phase >= 2) {
        phase3_trace(e, t2, tr);
    }
    e->t = t2 + o->plan.t_s;
    e->y[Y_WS] = e->y[Y_WR] = e->y[Y_WG] = o->plan.speed_final;
    sync_shift_phase_result *r = &o->phase[SYNC_PHASE_BLOCKING];
    r->t1 = e->t;
    r->peak = fmax(o->sync_peak, 0.0);
    r->peak_time = o->sync_peak_time;
    r->peak_x = e->y[Y_X];
    return SYNC_OK;
}

/* The chamfer of phase 4 (the blocker's, turning ring and gear) or 6 (the dogs', the gear). */
static void chamfer(shift_engine *e, double j_s, double j_b, double radius, double angle, double mu,
                    double x0, double pitch) {
    double tn = tan(angle);
    e->j_s = j_s;
    e->j_b = j_b;
    e->radius = radius;
    e->tan_a = tn;
    e->k_index = radius * (1.0 - mu * tn) / (mu + tn);
    e->x0 = x0;
    e->pitch = pitch;
}

/* The dog ring's relative position as the tips meet, and tooth on tooth at once. */
static void dog_start(shift_engine *e, bool *stalled) {
    const sync_shift_spec *sp = e->sp;
    double pos = fmod(sp->dog_position, sp->dog_pitch);
    if (pos < 0.0) {
        pos += sp->dog_pitch;
    }
    e->out->position = pos;
    double s = sp->dog_radius * pos;
    if (s > 0.5 * e->pitch) {
        s -= e->pitch;
    }
    e->y[Y_S] = s;
    *stalled = false;
    if (s != 0.0) {
        return;
    }
    /* tip on tip: the side the relative motion (or, at rest, the loads) takes it to */
    double rel = e->y[Y_WS] - e->y[Y_WG];
    double mv = sync_profile_level(&e->sys->vehicle, 0, e->t, false);
    double md = sync_profile_level(&e->sys->drag, 0, e->t, false);
    double drift = rel != 0.0 ? rel : md / e->j_b - mv / e->j_s;
    if (drift == 0.0) {
        e->y[Y_V] = 0.0;
        *stalled = true;
        return;
    }
    int side = drift > 0.0 ? 1 : -1;
    if (e->y[Y_V] * e->tan_a - side * e->radius * rel > 0.0) {
        double p = sync_shift_impact(e, 0, side);
        e->out->bump_contact = true;
        e->out->bump_impulse = p;
        sync_shift_record(e, SYNC_IMPACT_DOG, p);
    }
}

static void finish(shift_engine *e) {
    sync_shift_result *o = e->out;
    o->shift_time = e->t;
    o->final_speed = e->y[Y_WS];
    o->steps = e->steps;
    o->events = e->events;
    if (o->outcome == SYNC_SHIFT_CLASH) {
        o->warnings |= SYNC_SHIFT_WARN_CLASH;
    }
    if (o->outcome != SYNC_SHIFT_ENGAGED) {
        o->warnings |= SYNC_SHIFT_WARN_NOT_ENGAGED;
    }
    if (e->stalled_on_dog) {
        o->warnings |= SYNC_SHIFT_WARN_STALL;
    }
    if (o->phase[SYNC_PHASE_SECOND_BUMP].reached) {
        o->bump_peak = o->phase[SYNC_PHASE_SECOND_BUMP].peak;
        o->bump_peak_time = o->phase[SYNC_PHASE_SECOND_BUMP].peak_time;
        if (o->bump_contact && o->bump_peak > e->sp->bump_share * o->sync_peak) {
            o->warnings |= SYNC_SHIFT_WARN_BUMP_HIGH;
        }
    }
}

/* The engine at neutral: state, the ring in its play, tolerances. */
static void neutral(shift_engine *e) {
    const sync_system *s = e->sys;
    const sync_shift_spec *sp = e->sp;
    double w = s->omega;
    double y0[Y_N] = {0.0, 0.0, w, s->ring_ratio * w, s->gear_step * w, sp->ring_angle, 0.0, 0.0};
    memcpy(e->y, y0, sizeof y0);
    double rel = e->y[Y_WR] - e->y[Y_WS], jv = s->inertia_sleeve, jr = s->inertia_ring;
    e->mode = (shift_mode){.phase = SYNC_PHASE_FREE_TRAVEL,
                           .ring = RING_FREE,
                           .piece = sync_detent_piece(&sp->detent, 0.0)};
    bool up = sp->ring_angle >= sp->index_angle, low = sp->ring_angle <= -sp->index_angle;
    if (sp->index_angle == 0.0 || (up && rel >= 0.0) || (low && !up && rel <= 0.0)) {
        /* held at a stop of its play (always, without play) */
        up = up || sp->index_angle == 0.0;
        e->y[Y_WS] = e->y[Y_WR] = (jv * e->y[Y_WS] + jr * e->y[Y_WR]) / (jv + jr);
        e->mode.ring = up ? RING_INDEXED : RING_BACK;
        if (up) {
            e->out->index_time = 0.0;
        }
    }
    double travel = sp->travel, speed = s->gear_step * w;
    double atol[Y_N] = {travel, 1.0, speed, speed, speed, 1.0, sp->dog_radius, 1.0};
    for (int i = 0; i < Y_N; i++) {
        e->atol[i] = SYNC_SHIFT_RTOL * atol[i] * (i == Y_RING || i == Y_S ? 0.01 : 1.0);
    }
    e->atol[Y_FILM] = SYNC_SHIFT_RTOL * fmax(e->film_impulse, 1e-6);
}

/* Phases 4 to 7; the shift stops early on a stall or at the horizon. */
static sync_status after_sync(shift_engine *e, sync_shift_trace *tr) {
    const sync_system *s = e->sys;
    const sync_shift_spec *sp = e->sp;
    const sync_actuation *a = e->act;
    sync_shift_result *o = e->out;
    bool horizon = false;
    double xb = e->y[Y_X];
    if (!o->has_safety) { /* a self-locking chamfer: the sleeve can never pass the ring */
        phase_begin(e, SYNC_PHASE_UNBLOCKING, xb);
        o->warnings |= SYNC_SHIFT_WARN_SELF_LOCKING;
        e->t = e->horizon;
        o->outcome = SYNC_SHIFT_NOT_ENGAGED;
        return phase_close(e, SYNC_PHASE_UNBLOCKING, NULL);
    }
    chamfer(e, s->inertia_sleeve, s->inertia_ring + s->inertia_gear, a->pitch_radius,
            a->chamfer_angle, a->blocker_friction, xb, 0.0);
    e->y[Y_S] = 0.0;
    e->mode.phase = SYNC_PHASE_UNBLOCKING; /* what settle and the impacts see */
    e->mode.piece = sync_detent_piece(&sp->detent, xb);
    e->mode.contact = true;
    e->mode.tooth = 0;
    e->mode.side = 1;
    e->y[Y_V] = 0.0;
    sync_shift_settle(e);
    sync_status st = run_phase(e, SYNC_PHASE_UNBLOCKING, xb + sp->blocker_depth, tr, &horizon);
    if (st != SYNC_OK || horizon) {
        return st;
    }
    /* the sleeve passed the ring's teeth: the ring goes with the sleeve, the cone lets go */
    double jv = s->inertia_sleeve, jr = s->inertia_ring;
    e->y[Y_WS] = e->y[Y_WR] = (jv * e->y[Y_WS] + jr * e->y[Y_WG]) / (jv + jr);
    e->mode.contact = false;
    double xd = xb + sp->blocker_depth + sp->dog_gap;
    st = run_phase(e, SYNC_PHASE_FREE_FLY, xd, tr, &horizon);
    if (st != SYNC_OK || horizon) {
        return st;
    }
    o->dog_speed_difference = e->y[Y_WS] - e->y[Y_WG];
    chamfer(e, jv + jr, s->inertia_gear, sp->dog_radius, sp->dog_angle, sp->dog_friction, xd,
            sp->dog_radius * sp->dog_pitch);
    e->mode.phase = SYNC_PHASE_SECOND_BUMP;
    e->mode.piece = sync_detent_piece(&sp->detent, xd);
    bool stalled;
    dog_start(e, &stalled);
    if (stalled) { /* tooth on tooth with nothing to move the gear: it stays there */
        phase_begin(e, SYNC_PHASE_SECOND_BUMP, xd);
        e->stalled_on_dog = true;
        o->bump_contact = true;
        e->t = e->horizon;
        return phase_close(e, SYNC_PHASE_SECOND_BUMP, NULL);
    }
    st = run_phase(e, SYNC_PHASE_SECOND_BUMP, xd + 2.0 * sp->dog_depth, tr, &horizon);
    if (st != SYNC_OK || horizon) {
        return st;
    }
    /* the sleeve's teeth between the dogs: the gear turns with it */
    double j1 = jv + jr, j3 = s->inertia_gear;
    double w = (j1 * e->y[Y_WS] + j3 * e->y[Y_WG]) / (j1 + j3);
    e->mode.phase = SYNC_PHASE_ENGAGEMENT;
    sync_shift_record(e, SYNC_IMPACT_ENGAGEMENT, j3 * fabs(e->y[Y_WG] - w));
    e->y[Y_WS] = e->y[Y_WR] = e->y[Y_WG] = w;
    e->mode.contact = false;
    st = run_phase(e, SYNC_PHASE_ENGAGEMENT, sp->travel, tr, &horizon);
    if (st == SYNC_OK && !horizon) {
        o->outcome = SYNC_SHIFT_ENGAGED;
    }
    return st;
}

static sync_status shift_phases(shift_engine *e, const sync_options *opt, double *work,
                                size_t work_len, sync_shift_trace *tr) {
    const sync_shift_spec *sp = e->sp;
    sync_shift_result *o = e->out;
    bool horizon = false;
    o->outcome = SYNC_SHIFT_NOT_ENGAGED;
    double kb = sync_index_torque_per_newton(e->act);
    o->has_safety = kb > 0.0;
    o->blocking_safety = o->has_safety ? e->k_cone / kb : 0.0;
    sync_shift_settle(e);
    sync_status st = run_phase(e, SYNC_PHASE_FREE_TRAVEL, sp->cone_gap, tr, &horizon);
    if (st != SYNC_OK || horizon) {
        return st;
    }
    /* presynchronization: the cone grips once the oil film is gone */
    shift_mode *m = &e->mode;
    m->film_pending = sp->film != SYNC_FILM_NONE &&
                      !(sp->film == SYNC_FILM_DELAY && sp->film_delay <= 0.0) &&
                      !(sp->film == SYNC_FILM_SQUEEZE && e->film_impulse <= 0.0);
    e->grip_at = e->t + (sp->film == SYNC_FILM_DELAY ? sp->film_delay : 0.0);
    m->cone_on = !m->film_pending && e->y[Y_WG] > e->y[Y_WR];
    if (!m->film_pending) {
        o->grip_time = e->t;
    }
    if (m->cone_on && m->ring == RING_BACK) {
        m->ring = RING_FREE;
    }
    st = run_phase(e, SYNC_PHASE_PRESYNC, sp->cone_gap + sp->blocker_gap, tr, &horizon);
    if (st != SYNC_OK || horizon) {
        return st;
    }
    if (m->ring != RING_INDEXED) { /* the sleeve's teeth meet a ring not in blocking position */
        o->outcome = SYNC_SHIFT_CLASH;
        o->clash_cause = SYNC_CLASH_NOT_INDEXED;
        return SYNC_OK;
    }
    sync_shift_record(e, SYNC_IMPACT_BLOCKER, sp->mass * e->y[Y_V]);
    e->y[Y_V] = 0.0;
    m->cone_on = false;
    m->film_pending = false;
    bool stop = false;
    st = blocking(e, opt, work, work_len, tr, &stop);
    if (st != SYNC_OK || stop) {
        return st;
    }
    m->rest = false;
    return after_sync(e, tr);
}

sync_status sync_shift_solve(const sync_system *sys, const sync_actuation *act,
                             const sync_options *opt, const sync_shift_spec *spec, double *work,
                             size_t work_len, sync_shift_trace *trace, sync_shift_result *out) {
    if (sys == NULL || act == NULL || opt == NULL || spec == NULL || out == NULL ||
        (work == NULL && work_len > 0)) {
        return SYNC_ERR_ARGUMENT;
    }
    memset(out, 0, sizeof *out);
    out->index_time = out->grip_time = -1.0;
    if (sync_validate(sys, opt, NULL, 0) != 0 || sync_validate_actuation(act, NULL, 0) != 0 ||
        sync_validate_shift(spec, act, NULL, 0) != 0) {
        return SYNC_ERR_INVALID;
    }
    if (work_len < sync_shift_work_size(sys, spec)) {
        return SYNC_ERR_ARGUMENT;
    }
    if (trace != NULL) {
        trace->n = 0;
        if (trace->per_phase == 1 || trace->cap < trace->per_phase * SYNC_PHASES ||
            (trace->per_phase > 0 && trace->t == NULL)) {
            return SYNC_ERR_ARGUMENT;
        }
    }
    shift_engine e;
    memset(&e, 0, sizeof e);
    e.sys = sys;
    e.act = act;
    e.sp = spec;
    e.out = out;
    e.horizon = opt->horizon;
    e.k_cone = sync_cone_torque_per_newton(act);
    e.film_impulse = sync_film_impulse(spec, act);
    out->film_impulse = e.film_impulse;
    neutral(&e);
    sync_status st = sync_shift_engine_open(&e);
    if (st == SYNC_OK) {
        st = shift_phases(&e, opt, work, work_len, trace);
    }
    sync_shift_engine_close(&e);
    if (st == SYNC_OK || st == SYNC_ERR_CONTROL_ABOVE_MAX) {
        finish(&e);
    }
    if (st == SYNC_OK) { /* the promises of a shift: finite, and its phases contiguous */
        SYNC_ASSERT(isfinite(out->shift_time) && out->shift_time >= 0.0);
        double end = 0.0;
        for (int p = 0; p < SYNC_PHASES; p++) {
            if (out->phase[p].reached) {
                SYNC_ASSERT(out->phase[p].t0 == end && out->phase[p].t1 >= out->phase[p].t0);
                end = out->phase[p].t1;
            }
        }
    }
    return st;
}
