/* sync_coupled_ode.c - the coupled cone phase by CVODES: set-up, the step loop, the history. */
#include "sync_coupled_ode.h"

#include <cvodes/cvodes.h>

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static void silent(int code, const char *module, const char *function, char *msg, void *data) {
    (void)code;
    (void)module;
    (void)function;
    (void)msg;
    (void)data; /* the core prints nothing; failures come back as statuses */
}

static double fastest_period(const sync_profile *p, double period) {
    for (size_t i = 0; i < p->count; i++) {
        if (p->terms[i].kind == SYNC_TERM_HARMONIC) {
            period = fmin(period, 2.0 * SYNC_PI / p->terms[i].u.harmonic.angular_frequency);
        }
    }
    return period;
}

/* ---- One phase ------------------------------------------------------------------------------- */

/* What the phase saw, updated at every step end and every root of a rate. */
static void track(sync_phase_result *out, const ode_ctx *c, double t, const double *y,
                  ode_history *h) {
    ode_rates r;
    sync_ode_rates(c, t, y, &r);
    sync_history_add(h, c, t, y, &r);
    const ode_point *pt = &r.pt;
    out->torque_max = fmax(out->torque_max, pt->mc);
    if (pt->power > out->power_peak) {
        out->power_peak = pt->power;
        out->power_peak_time = t;
    }
    out->mu_min = fmin(out->mu_min, pt->mu.mu);
    out->mu_max = fmax(out->mu_max, pt->mu.mu);
    if (pt->ts > out->surface_peak) {
        out->surface_peak = pt->ts;
        out->surface_peak_time = t;
    }
    out->surface_min = fmin(out->surface_min, pt->ts);
    out->speed_max = fmax(out->speed_max, pt->v);
    out->clamped |= pt->mu.clamped;
    out->cone_open |= pt->fa < 0.0;
}

typedef struct {
    SUNContext ctx;
    void *mem;
    N_Vector y, atol, dky, *ys;
    SUNLinearSolver ls;
    int ns;
} cvode_objects;

static void cvode_free(cvode_objects *o) {
    if (o->mem != NULL) {
        CVodeFree(&o->mem);
    }
    if (o->ls != NULL) {
        SUNLinSolFree(o->ls);
    }
    N_Vector *v[] = {&o->y, &o->atol, &o->dky};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        if (*v[i] != NULL) {
            N_VDestroy(*v[i]);
        }
    }
    if (o->ys != NULL) {
        N_VDestroyVectorArray(o->ys, o->ns);
    }
    if (o->ctx != NULL) {
        SUNContext_Free(&o->ctx);
    }
}

/* The initial states from the copy (for the sensitivities' initial values). */
static void initial_y(const ode_ctx *c, double *y) {
    y[Y_W1] = c->sys.omega;
    y[Y_W3] = c->sys.gear_step * c->sys.omega;
    if (c->thermal) {
        y[Y_TB] = c->th.initial_temperature;
        for (size_t j = 0; j < c->nz; j++) {
            y[Y_Z + j] = 0.0;
        }
    }
}

static sync_status setup_sensitivities(ode_ctx *c, cvode_objects *o, const sync_coupled *m,
                                       double *const *params, size_t np) {
    realtype pbar[SYNC_COUPLED_MAX_PARAMS];
    for (size_t i = 0; i < np; i++) {
        c->slot[i] = sync_ode_slot(c, m, params[i]);
        if (c->slot[i] == NULL) {
            return SYNC_ERR_ARGUMENT;
        }
        c->p[i] = *c->slot[i];
        pbar[i] = c->p[i] != 0.0 ? fabs(c->p[i]) : 1.0;
    }
    o->ns = (int)np;
    o->ys = N_VCloneVectorArray(o->ns, o->y);
    if (o->ys == NULL) {
        return SYNC_ERR_NO_MEMORY;
    }
    double lo[Y_Z + SYNC_FLASH_TERMS], hi[Y_Z + SYNC_FLASH_TERMS];
    for (size_t i = 0; i < np; i++) { /* d y0 / dp: the initial state is linear in p */
        double keep = *c->slot[i], h = pbar[i] * 1e-6;
        *c->slot[i] = keep - h;
        initial_y(c, lo);
        *c->slot[i] = keep + h;
        initial_y(c, hi);
        *c->slot[i] = keep;
        double *s = N_VGetArrayPointer(o->ys[i]);
        for (size_t k = 0; k < c->ny; k++) {
            s[k] = (hi[k] - lo[k]) / (2.0 * h);
        }
    }
    c->np = np;
    bool ok = CVodeSensInit(o->mem, o->ns, CV_STAGGERED, NULL, o->ys) == CV_SUCCESS &&
              CVodeSetSensParams(o->mem, c->p, pbar, NULL) == CV_SUCCESS &&
              CVodeSensEEtolerances(o->mem) == CV_SUCCESS &&
              CVodeSetSensErrCon(o->mem, SUNTRUE) == CV_SUCCESS &&
              CVodeSetSensDQMethod(o->mem, CV_CENTERED, 0.0) == CV_SUCCESS;
    return ok ? SYNC_OK : SYNC_ERR_NO_MEMORY;
}

static void add_root(ode_ctx *c, int *dirs, root_kind k, int dir) {
    c->roots[c->nroots] = k;
    dirs[c->nroots] = dir;
    c->nroots++;
}

/* The friction table's interior knots as root functions, when there are few: where v, T_s or p
 * crosses one, mu kinks, and the integration restarts there instead of stepping across. */
static void add_knot_roots(ode_ctx *c, int *dirs) {
    const sync_friction *f = &c->fr;
    if (f->law != SYNC_FRICTION_TABLE) {
        return;
    }
    const double *axes[3] = {f->speed, f->temperature, f->pressure};
    size_t lens[3] = {f->n_speed, c->thermal ? f->n_temperature : 0,
                      c->face > 0.0 ? f->n_pressure : 0};
    size_t interior = 0;
    for (int a = 0; a < 3; a++) {
        interior += lens[a] > 2 ? lens[a] - 2 : 0;
    }
    if (interior > ODE_MAX_KNOT_ROOTS) {
        return;
    }
    for (int a = 0; a < 3; a++) {
        for (size_t k = 1; k + 1 < lens[a]; k++) {
            c->knot_axis[c->nroots] = a;
            c->knot[c->nroots] = axes[a][k];
            add_root(c, dirs, R_KNOT, 0);
        }
    }
}

/* The next knot of the loads' and the force's tables after t (a kink of the right side in t),
 * or t_end. */
static double next_time_knot(const ode_ctx *c, double t, double t_end) {
    double k = sync_profile_next_knot(&c->force, t);
    k = fmin(k, sync_profile_next_knot(&c->vehicle, t));
    k = fmin(k, sync_profile_next_knot(&c->drag, t));
    return k < t_end ? k : t_end;
}

/* CVODE set up for the phase: the copy in c, the state s0 at t0. */
static sync_status setup(ode_ctx *c, cvode_objects *o, const sync_coupled_state *s0, double t0,
                         double t_end) {
    if (SUNContext_Create(NULL, &o->ctx) != 0) {
        return SYNC_ERR_NO_MEMORY;
    }
    sunindextype ny = (sunindextype)c->ny;
    o->y = N_VNew_Serial(ny, o->ctx);
    o->atol = N_VNew_Serial(ny, o->ctx);
    /* the flash's fast exponentials make the thermal model stiff (BDF); without them the two
     * speeds are not, and Adams-Moulton takes far fewer steps */
    o->mem = CVodeCreate(c->thermal ? CV_BDF : CV_ADAMS, o->ctx);
    o->dky = N_VNew_Serial(ny, o->ctx);
    if (o->y == NULL || o->atol == NULL || o->dky == NULL || o->mem == NULL) {
        return SYNC_ERR_NO_MEMORY;
    }
    N_Vector fast[] = {o->y, o->atol, o->dky};
    for (size_t i = 0; i < sizeof fast / sizeof fast[0]; i++) {
        sync_ode_fast_vector(fast[i]);
    }
    o->ls = sync_ode_solver(o->ctx, c, &o->mem);
    if (o->ls == NULL) {
        return SYNC_ERR_NO_MEMORY;
    }
    double *y = N_VGetArrayPointer(o->y), *at = N_VGetArrayPointer(o->atol);
    double speed = fmax(fabs(s0->omega_1), fabs(s0->omega_3));
    speed = speed > 0.0 ? speed : 1.0;
    y[Y_W1] = s0->omega_1;
    y[Y_W3] = s0->omega_3;
    at[Y_W1] = at[Y_W3] = SYNC_COUPLED_ATOL_SPEED * speed;
    if (c->thermal) {
        y[Y_TB] = s0->bulk_temperature;
        at[Y_TB] = SYNC_COUPLED_ATOL_TEMPERATURE;
        for (size_t j = 0; j < c->nz; j++) {
            y[Y_Z + j] = s0->flash[j];
            at[Y_Z + j] = SYNC_COUPLED_ATOL_TEMPERATURE;
        }
    }
    double hmax = fastest_period(&c->vehicle, HUGE_VAL);
    hmax = fastest_period(&c->drag, hmax);
    hmax = fastest_period(&c->force, hmax) / 8.0;
    hmax = fmin(hmax, t_end - t0);
    bool ok = CVodeInit(o->mem, sync_ode_rhs, t0, o->y) == CV_SUCCESS &&
              CVodeSVtolerances(o->mem, SYNC_COUPLED_RTOL, o->atol) == CV_SUCCESS &&
              CVodeSetUserData(o->mem, c) == CV_SUCCESS &&
              CVodeSetErrHandlerFn(o->mem, silent, NULL) == CV_SUCCESS &&
              CVodeSetMaxNumSteps(o->mem, SYNC_COUPLED_MAX_STEPS) == CV_SUCCESS &&
              CVodeSetStopTime(o->mem, next_time_knot(c, t0, t_end)) == CV_SUCCESS &&
              CVodeSetMaxStep(o->mem, hmax) == CV_SUCCESS &&
              CVodeSetLinearSolver(o->mem, o->ls, NULL) == CV_SUCCESS && true;
    if (!ok) {
        return SYNC_ERR_NO_MEMORY;
    }
    int dirs[ODE_MAX_ROOTS];
    c->nroots = 0;
    if (c->opt->stop_at_lock) {
        add_root(c, dirs, R_SLIP, -1);
    }
    add_root(c, dirs, R_SLIP_RATE, 0);
    add_root(c, dirs, R_POWER_RATE, -1);
    add_root(c, dirs, R_TORQUE_RATE, -1);
    if (!sync_friction_is_constant(&c->fr)) {
        add_root(c, dirs, R_MU_RATE, 0);
    }
    if (c->thermal) {
        add_root(c, dirs, R_SURFACE_RATE, 0);
    }
    double flo, fhi;
    sync_profile_range(&c->force, t0, t_end, false, &flo, &fhi);
    if (!(flo > 0.0)) {
        add_root(c, dirs, R_FORCE, 0);
    }
    if (c->opt->event != NULL) {
        add_root(c, dirs, R_EVENT, 0);
    }
    add_knot_roots(c, dirs);
    ok = CVodeRootInit(o->mem, c->nroots, sync_ode_roots) == CV_SUCCESS &&
         CVodeSetRootDirection(o->mem, dirs) == CV_SUCCESS &&
         CVodeSetNoInactiveRootWarn(o->mem) == CV_SUCCESS;
    return ok ? SYNC_OK : SYNC_ERR_NO_MEMORY;
}

/* CVODE begun again at t from the state it returned (a kink of the right side lies there). */
static sync_status restart(ode_ctx *c, cvode_objects *o, double t, size_t np) {
    (void)c;
    realtype ts;
    if (np > 0 && CVodeGetSens(o->mem, &ts, o->ys) != CV_SUCCESS) {
        return SYNC_ERR_RANGE;
    }
    /* the step the integrator had reached, a quarter of it: beyond the kink the flow is as
     * smooth as before it, and CVODE's own first guess (for a start from rest) is far smaller */
    realtype h = 0.0;
    CVodeGetCurrentStep(o->mem, &h);
    if (CVodeReInit(o->mem, t, o->y) != CV_SUCCESS ||
        (np > 0 && CVodeSensReInit(o->mem, CV_STAGGERED, o->ys) != CV_SUCCESS) ||
        CVodeSetInitStep(o->mem, 0.25 * h) != CV_SUCCESS) {
        return SYNC_ERR_RANGE;
    }
    return SYNC_OK;
}

/* Handles the roots CVODE reported at t; returns how the phase ends there (T_END: it goes on). */
static sync_phase_end on_roots(ode_ctx *c, void *mem, double t, const double *y,
                               sync_phase_result *out, ode_history *h, bool *kink) {
    int found[ODE_MAX_ROOTS] = {0};
    CVodeGetRootInfo(mem, found);
    sync_phase_end end = SYNC_PHASE_T_END;
    track(out, c, t, y, h);
    for (int i = 0; i < c->nroots; i++) {
        if (found[i] == 0) {
            continue;
        }
        switch (c->roots[i]) {
            case R_SLIP:
                end = SYNC_PHASE_CROSSING;
                break;
            case R_SLIP_RATE: {
                /* a minimum of the slip within the tolerance of zero is a lock-up too */
                double slip = y[Y_W3] - y[Y_W1];
                double tol = SYNC_COUPLED_TOUCH *
                             (2.0 * SYNC_COUPLED_ATOL_SPEED * fmax(fabs(y[Y_W1]), fabs(y[Y_W3])) +
                              SYNC_COUPLED_RTOL * (fabs(y[Y_W1]) + fabs(y[Y_W3])));
                if (c->opt->stop_at_lock && found[i] > 0 && slip <= tol &&
                    end != SYNC_PHASE_CROSSING) {
                    end = SYNC_PHASE_TOUCH;
                }
                break;
            }
            case R_FORCE:
                out->cone_open = true;
                *kink = true;
                break;
            case R_KNOT:
                *kink = true;
                break;
            case R_EVENT:
                if (end == SYNC_PHASE_T_END) {
                    end = SYNC_PHASE_EVENT;
                }
                break;
            default:
                break;
        }
    }
    return end;
}

sync_status sync_coupled_run(const sync_coupled *m, double t0, const sync_coupled_state *s0,
                             double t_end, const sync_phase_options *opt, sync_coupled_state *s1,
                             sync_phase_result *out, double *const *params, size_t np,
                             double *ds_dp) {
    if (m == NULL || m->sys == NULL || m->act == NULL || m->shift_force == NULL ||
        m->friction == NULL || s0 == NULL || opt == NULL || s1 == NULL || out == NULL ||
        !(t_end > t0) || np > SYNC_COUPLED_MAX_PARAMS || (np > 0 && ds_dp == NULL) ||
        !(s0->flash_span > 0.0) || (opt->samples > 0 && opt->samples < 2)) {
        return SYNC_ERR_ARGUMENT;
    }
    if (!sync_coupled_valid(m)) {
        return SYNC_ERR_INVALID;
    }
    ode_ctx c = {.opt = opt};
    cvode_objects o = {0};
    ode_history h = {0};
    sync_status st = sync_ode_copy(&c, m, s0->flash_span);
    if (st == SYNC_OK) {
        st = setup(&c, &o, s0, t0, t_end);
    }
    if (st == SYNC_OK && np > 0) {
        st = setup_sensitivities(&c, &o, m, params, np);
    }
    *out = (sync_phase_result){.mu_min = HUGE_VAL,
                               .mu_max = -HUGE_VAL,
                               .surface_peak = -HUGE_VAL,
                               .surface_min = HUGE_VAL};
    double t = t0;
    sync_phase_end end = SYNC_PHASE_T_END;
    if (st == SYNC_OK) {
        double *y = N_VGetArrayPointer(o.y);
        track(out, &c, t0, y, &h);
        ode_rates r0;
        sync_ode_rates(&c, t0, y, &r0);
        out->mu_start = r0.pt.mu.mu;
        double restarted = t0; /* where the integration last began */
        for (;;) {
            int flag = CVode(o.mem, t_end, o.y, &t, CV_ONE_STEP);
            if (flag < 0) {
                st = flag == CV_TOO_MUCH_WORK ? SYNC_ERR_WORK_LIMIT
                     : flag == CV_MEM_FAIL    ? SYNC_ERR_NO_MEMORY
                                              : SYNC_ERR_RANGE;
                break;
            }
            bool kink = false;
            if (flag == CV_ROOT_RETURN) {
                end = on_roots(&c, o.mem, t, y, out, &h, &kink);
                if (end != SYNC_PHASE_T_END) {
                    break;
                }
                /* a root just after a restart is the kink itself seen again */
                kink &= t - restarted > 64.0 * DBL_EPSILON * (fabs(t) + fabs(t - t0));
            } else {
                track(out, &c, t, y, &h);
                if (t >= t_end) {
                    break;
                }
                if (++out->steps >= SYNC_COUPLED_MAX_STEPS) {
                    st = SYNC_ERR_WORK_LIMIT;
                    break;
                }
                if (out->steps % SYNC_COUPLED_BUDGET_STEPS == 0 && m->budget != NULL &&
                    m->budget->stop != NULL && m->budget->stop(m->budget->ctx)) {
                    st = SYNC_ERR_STOPPED;
                    break;
                }
                kink = flag == CV_TSTOP_RETURN; /* a knot of a table in t */
            }
            if (kink) { /* begin again from here; the point is kept with both sides' rates */
                sync_history_kink(&h, &c, o.mem, o.dky);
                st = restart(&c, &o, t, np);
                if (st == SYNC_OK) {
                    track(out, &c, t, y, &h);
                }
                restarted = t;
                if (st != SYNC_OK ||
                    CVodeSetStopTime(o.mem, next_time_knot(&c, t, t_end)) != CV_SUCCESS) {
                    st = st != SYNC_OK ? st : SYNC_ERR_RANGE;
                    break;
                }
            }
        }
    }
    if (st == SYNC_OK && h.failed) {
        st = SYNC_ERR_NO_MEMORY;
    }
    if (st == SYNC_OK) {
        const double *y = N_VGetArrayPointer(o.y);
        double q[NQ];
        sync_history_integrals(&h, &c, t0, t, q);
        sync_ode_state(&c, y, q, s0, s1);
        ode_point pt;
        sync_ode_point(&c, t, y[Y_W1], y[Y_W3], sync_ode_surface(&c, y), &pt);
        out->t_stop = t;
        out->end = end;
        out->slip_rate = pt.d_slip;
        out->mu_stop = pt.mu.mu;
        out->energy_loads = q[Q_LOADS];
        out->force_integral = q[Q_FORCE];
        if (!c.thermal) {
            out->surface_peak = out->surface_min = c.toil;
            out->surface_peak_time = t0;
        }
        if (opt->trajectory != NULL && opt->samples > 0) {
            sync_history_rows(&h, &c, s0, t0, t, opt->samples, opt->trajectory);
        }
        if (np > 0) {
            realtype ts;
            st = CVodeGetSens(o.mem, &ts, o.ys) == CV_SUCCESS ? SYNC_OK : SYNC_ERR_RANGE;
            for (size_t i = 0; i < np && st == SYNC_OK; i++) {
                const double *s = N_VGetArrayPointer(o.ys[i]);
                ds_dp[i] = s[Y_W3] - s[Y_W1];
            }
        }
    }
    if (c.failed && st == SYNC_OK) {
        st = SYNC_ERR_RANGE;
    }
    cvode_free(&o);
    free(h.p);
    free(c.terms);
    return st;
}

sync_status sync_coupled_phase(const sync_coupled *m, double t0, const sync_coupled_state *s0,
                               double t_end, const sync_phase_options *opt, sync_coupled_state *s1,
                               sync_phase_result *out) {
    return sync_coupled_run(m, t0, s0, t_end, opt, s1, out, NULL, 0, NULL);
}
