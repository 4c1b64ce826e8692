/* sync_shift_ode.c - the shift integrated by CVODES between events: roots, stretches, samples. */
#include "sync_shift_internal.h"

#include <cvodes/cvodes.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

/* The events a stretch watches (root functions). */
enum {
    R_END,      /* x reaches the phase's end */
    R_BREAK,    /* x reaches the detent's next breakpoint */
    R_STOP,     /* the sleeve's speed falls to 0 */
    R_RESUME,   /* at rest, its acceleration rises above 0 */
    R_RING_UP,  /* the ring reaches its index stop */
    R_RING_LOW, /* the ring reaches the other stop */
    R_FILM,     /* the oil film is squeezed (or its delay over) */
    R_SLIP,     /* presynchronization: the gear no longer faster than the ring */
    R_SEPARATE, /* the chamfer's force falls to 0: the contact opens */
    R_GAP_LOW,  /* the face of the tooth below the sleeve tooth (tooth cell, side +1) closes */
    R_GAP_HIGH  /* the face of the tooth above it (tooth cell + 1, side -1) closes */
};

static const int root_direction[] = {1, 1, -1, 1, 1, -1, 1, -1, -1, -1, -1};

/* ---- Events --------------------------------------------------------------------------------- */

static double root_value(const shift_engine *e, int kind, double t, const double *y) {
    const sync_shift_spec *s = e->sp;
    switch (kind) {
        case R_END:
            return y[Y_X] - e->x_end;
        case R_BREAK:
            return y[Y_X] - e->next_break;
        case R_STOP:
            return y[Y_V];
        case R_RESUME:
            return sync_shift_accel_from_rest(e, &e->mode, t, y, NULL);
        case R_RING_UP:
            return y[Y_RING] - s->index_angle;
        case R_RING_LOW:
            return y[Y_RING] + s->index_angle;
        case R_FILM:
            return s->film == SYNC_FILM_SQUEEZE ? y[Y_FILM] - e->film_impulse : t - e->grip_at;
        case R_SLIP:
            return y[Y_WG] - y[Y_WR];
        case R_SEPARATE: {
            double dy[Y_N], n;
            sync_shift_derive(e, &e->mode, t, y, dy, &n);
            return n;
        }
        default: /* the two faces the sleeve tooth lies between: linear, so no root is missed */
            return kind == R_GAP_LOW ? sync_shift_face_gap(e, e->cell, 1, y)
                                     : sync_shift_face_gap(e, e->cell + 1, -1, y);
    }
}

static int rhs_fn(sunrealtype t, N_Vector y, N_Vector ydot, void *user) {
    const shift_engine *e = user;
    sync_shift_derive(e, &e->mode, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), NULL);
    return 0;
}

static int root_fn(sunrealtype t, N_Vector y, sunrealtype *g, void *user) {
    const shift_engine *e = user;
    const double *v = N_VGetArrayPointer(y);
    /* always SHIFT_MAX_ROOTS functions (CVODES's arrays are made once): those the stretch does
     * not watch, and all while a phase is sampled again, stay at 1 */
    for (int i = 0; i < SHIFT_MAX_ROOTS; i++) {
        g[i] = i < e->n_roots && !e->replaying ? root_value(e, e->roots[i], t, v) : 1.0;
    }
    return 0;
}

static void silent(int code, const char *module, const char *function, char *msg, void *data) {
    (void)code, (void)module, (void)function, (void)msg, (void)data; /* the core writes nothing */
}

/* The events the current mode watches. */
static void choose_roots(shift_engine *e) {
    shift_mode *m = &e->mode;
    int n = 0;
    e->mode.piece = sync_detent_piece(&e->sp->detent, e->y[Y_X]); /* x only grows */
    e->next_break = sync_detent_next_break(&e->sp->detent, e->y[Y_X]);
    if (!m->rest) {
        e->roots[n++] = R_END;
        if (e->next_break < e->x_end) {
            e->roots[n++] = R_BREAK;
        }
        e->roots[n++] = R_STOP;
    } else {
        e->roots[n++] = R_RESUME;
    }
    if (m->phase <= SYNC_PHASE_PRESYNC && m->ring == RING_FREE) {
        e->roots[n++] = R_RING_UP;
        e->roots[n++] = R_RING_LOW;
    }
    if (m->phase == SYNC_PHASE_PRESYNC) {
        if (m->film_pending) {
            e->roots[n++] = R_FILM;
        }
        if (m->cone_on) {
            e->roots[n++] = R_SLIP;
        }
    }
    if (m->phase == SYNC_PHASE_UNBLOCKING || m->phase == SYNC_PHASE_SECOND_BUMP) {
        if (m->contact) {
            e->roots[n++] = R_SEPARATE;
        } else {
            e->cell = e->pitch > 0.0 ? (long)floor(e->y[Y_S] / e->pitch) : 0;
            e->roots[n++] = R_GAP_LOW;
            if (m->phase == SYNC_PHASE_SECOND_BUMP) {
                e->roots[n++] = R_GAP_HIGH;
            }
        }
    }
    e->n_roots = n;
}

/* The next time at which a profile bends (a table's point), or the horizon. */
static double next_stop(const shift_engine *e, double t) {
    const sync_shift_spec *s = e->sp;
    const sync_profile *drive = s->actuator == SYNC_ACTUATOR_POSITION ? &s->target : &s->force;
    double k = fmin(sync_profile_next_knot(drive, t), sync_profile_next_knot(&e->sys->vehicle, t));
    k = fmin(k, sync_profile_next_knot(&e->sys->drag, t));
    return fmin(k, e->horizon);
}

/* Restarts CVODES at e->t, e->y (a new stretch, a profile's point). */
static sync_status restart(shift_engine *e, bool with_roots) {
    N_Vector nv = e->nv;
    double *v = N_VGetArrayPointer(nv);
    for (int i = 0; i < Y_N; i++) {
        v[i] = e->y[i];
    }
    if (CVodeReInit(e->cv, e->t, nv) != CV_SUCCESS) {
        return SYNC_ERR_WORK_LIMIT;
    }
    int dirs[SHIFT_MAX_ROOTS];
    e->replaying = !with_roots;
    for (int i = 0; i < SHIFT_MAX_ROOTS; i++) {
        dirs[i] = i < e->n_roots ? root_direction[e->roots[i]] : 0;
    }
    if (CVodeSetRootDirection(e->cv, dirs) != CV_SUCCESS) {
        return SYNC_ERR_WORK_LIMIT;
    }
    return CVodeSetStopTime(e->cv, next_stop(e, e->t)) == CV_SUCCESS ? SYNC_OK
                                                                     : SYNC_ERR_WORK_LIMIT;
}

sync_status sync_shift_engine_open(shift_engine *e) {
    SUNContext ctx;
    if (SUNContext_Create(NULL, &ctx) != 0) {
        return SYNC_ERR_NO_MEMORY;
    }
    e->ctx = ctx;
    N_Vector nv = N_VNew_Serial(Y_N, ctx), tmp = N_VNew_Serial(Y_N, ctx);
    N_Vector atol = N_VNew_Serial(Y_N, ctx);
    e->nv = nv;
    e->tmp = tmp;
    void *cv = CVodeCreate(CV_ADAMS, ctx);
    e->cv = cv;
    if (nv == NULL || tmp == NULL || atol == NULL || cv == NULL) {
        if (atol != NULL) {
            N_VDestroy(atol);
        }
        return SYNC_ERR_NO_MEMORY;
    }
    double *v = N_VGetArrayPointer(nv), *a = N_VGetArrayPointer(atol);
    for (int i = 0; i < Y_N; i++) {
        v[i] = e->y[i];
        a[i] = e->atol[i];
    }
    /* a non-stiff problem: Adams with functional (fixed-point) iteration, no Jacobian */
    SUNNonlinearSolver nls = SUNNonlinSol_FixedPoint(nv, 0, ctx);
    e->nls = nls;
    bool ok = nls != NULL && CVodeSetErrHandlerFn(cv, silent, NULL) == CV_SUCCESS &&
              CVodeInit(cv, rhs_fn, e->t, nv) == CV_SUCCESS &&
              CVodeSVtolerances(cv, SYNC_SHIFT_RTOL, atol) == CV_SUCCESS &&
              CVodeSetUserData(cv, e) == CV_SUCCESS &&
              CVodeSetNonlinearSolver(cv, nls) == CV_SUCCESS &&
              CVodeSetMaxNumSteps(cv, SYNC_SHIFT_MAX_STEPS) == CV_SUCCESS &&
              CVodeRootInit(cv, SHIFT_MAX_ROOTS, root_fn) == CV_SUCCESS &&
              CVodeSetNoInactiveRootWarn(cv) == CV_SUCCESS;
    N_VDestroy(atol);
    return ok ? SYNC_OK : SYNC_ERR_NO_MEMORY;
}

void sync_shift_engine_close(shift_engine *e) {
    if (e->cv != NULL) {
        CVodeFree(&e->cv);
    }
    if (e->nls != NULL) {
        SUNNonlinSolFree(e->nls);
    }
    if (e->nv != NULL) {
        N_VDestroy(e->nv);
    }
    if (e->tmp != NULL) {
        N_VDestroy(e->tmp);
    }
    if (e->ctx != NULL) {
        SUNContext ctx = e->ctx;
        SUNContext_Free(&ctx);
    }
    e->cv = e->nls = e->nv = e->tmp = e->ctx = NULL;
}

/* ---- The peak of the contact force ---------------------------------------------------------- */

static void peak_candidate(shift_engine *e, double c, double t, double x) {
    if (c > e->peak) {
        e->peak = c;
        e->peak_t = t;
        e->peak_x = x;
    }
}

/* The contact force at tau inside CVODES's last step, from its interpolant. */
static double contact_at(shift_engine *e, double tau, double *x) {
    if (CVodeGetDky(e->cv, tau, 0, e->tmp) != CV_SUCCESS) {
        *x = e->y[Y_X];
        return -HUGE_VAL;
    }
    const double *v = N_VGetArrayPointer(e->tmp);
    *x = v[Y_X];
    return sync_shift_contact(e, &e->mode, tau, v);
}

/*
 * The largest contact force over the step [a, b] just taken (b is CVODES's current point): five
 * points, and where the largest is inside, a golden-section search of its neighbourhood on the
 * interpolant (the force is smooth between events).
 */
static void track_step(shift_engine *e, double a, double b) {
    const double *y = N_VGetArrayPointer(e->nv);
    peak_candidate(e, sync_shift_contact(e, &e->mode, b, y), b, y[Y_X]);
    if (!(b > a) || (!e->mode.rest && !e->mode.contact)) {
        return; /* moving free, the force is the detent's: close_leg takes its exact largest */
    }
    double tau[5], c[5], xs[5];
    int best = 0;
    for (int i = 0; i < 5; i++) {
        tau[i] = a + (b - a) * 0.25 * i;
        c[i] = contact_at(e, tau[i], &xs[i]);
        if (c[i] > c[best]) {
            best = i;
        }
    }
    peak_candidate(e, c[best], tau[best], xs[best]);
    double lo, hi;
    if (best > 0 && best < 4) {
        lo = tau[best - 1], hi = tau[best + 1];
    } else {
        /* largest at an end: inside only if the parabola through the three points nearest
         * that end turns there */
        int j = best == 0 ? 0 : 2;
        double h = tau[1] - tau[0], d1 = c[j + 1] - c[j], d2 = c[j + 2] - 2.0 * c[j + 1] + c[j];
        if (!(d2 < 0.0)) {
            return;
        }
        double vertex = tau[j] + h * (0.5 - d1 / d2); /* of the parabola through j, j+1, j+2 */
        if (best == 0 ? !(vertex > tau[0] && vertex < tau[1])
                      : !(vertex > tau[3] && vertex < tau[4])) {
            return;
        }
        lo = best == 0 ? tau[0] : tau[3];
        hi = best == 0 ? tau[1] : tau[4];
    }
    const double g = 0.6180339887498949;
    double x = xs[best];
    double p = hi - g * (hi - lo), q = lo + g * (hi - lo), xp, xq;
    double cp = contact_at(e, p, &xp), cq = contact_at(e, q, &xq);
    for (int it = 0; it < 60 && hi - lo > 1e-15 * fmax(fabs(hi), 1e-300); it++) {
        if (cp >= cq) {
            hi = q, q = p, cq = cp, xq = xp;
            p = hi - g * (hi - lo);
            cp = contact_at(e, p, &xp);
        } else {
            lo = p, p = q, cp = cq, xp = xq;
            q = lo + g * (hi - lo);
            cq = contact_at(e, q, &xq);
        }
    }
    (void)x;
    peak_candidate(e, cp, p, xp);
    peak_candidate(e, cq, q, xq);
}

/* ---- Handling events ----------------------------------------------------------------------- */

/* Handles the events found at e->t; *done when the phase's end was reached. */
static void handle(shift_engine *e, const int *found, bool *done) {
    shift_mode *m = &e->mode;
    bool hit[R_GAP_HIGH + 1] = {false};
    for (int i = 0; i < e->n_roots; i++) {
        if (found[i] != 0) {
            hit[e->roots[i]] = true;
        }
    }
    e->events++;
    if (hit[R_RING_UP] || hit[R_RING_LOW]) {
        sync_shift_ring_stop(e, hit[R_RING_UP]);
    }
    if (hit[R_FILM]) {
        m->film_pending = false;
        m->cone_on = e->y[Y_WG] > e->y[Y_WR];
        e->out->grip_time = e->t;
    }
    if (hit[R_SLIP]) {
        m->cone_on = false;
        e->out->warnings |= SYNC_SHIFT_WARN_PRESYNCED;
    }
    if (m->phase == SYNC_PHASE_PRESYNC && m->cone_on && m->ring == RING_BACK) {
        m->ring = RING_FREE; /* the cone pulls the ring off the far stop */
    }
    if (hit[R_BREAK]) {
        double b = e->next_break;
        e->y[Y_X] = b;
        m->piece = sync_detent_piece(&e->sp->detent, b);
    }
    if (hit[R_SEPARATE]) {
        m->contact = false;
        if (m->rest) {
            sync_shift_settle(e);
        }
    }
    if (hit[R_GAP_LOW] || hit[R_GAP_HIGH]) {
        bool low = hit[R_GAP_LOW];
        double p = sync_shift_impact(e, low ? e->cell : e->cell + 1, low ? 1 : -1);
        bool dog = m->phase == SYNC_PHASE_SECOND_BUMP;
        sync_shift_record(e, dog ? SYNC_IMPACT_DOG : SYNC_IMPACT_CHAMFER, p);
        if (dog) {
            if (!e->out->bump_contact || p > e->out->bump_impulse) {
                e->out->bump_impulse = p;
            }
            e->out->bump_contact = true;
        }
    }
    if (hit[R_STOP]) {
        e->y[Y_V] = 0.0;
        sync_shift_settle(e);
    }
    if (hit[R_RESUME]) {
        m->rest = false;
    }
    if (hit[R_END]) {
        e->y[Y_X] = e->x_end;
        *done = true;
    }
}

/* ---- Integrating a phase ------------------------------------------------------------------- */

static sync_status cvode_status(int flag) {
    return flag == CV_MEM_FAIL ? SYNC_ERR_NO_MEMORY : SYNC_ERR_WORK_LIMIT;
}

static void open_leg(shift_engine *e) {
    shift_leg *l = &e->legs[e->n_legs++];
    l->t0 = l->t1 = e->t;
    l->mode = e->mode;
    for (int i = 0; i < Y_N; i++) {
        l->y0[i] = e->y[i];
    }
    peak_candidate(e, sync_shift_contact(e, &e->mode, e->t, e->y), e->t, e->y[Y_X]);
}

/* Closes the open stretch at e->t (the state before the events there). */
static void close_leg(shift_engine *e) {
    shift_leg *l = &e->legs[e->n_legs - 1];
    l->t1 = e->t;
    if (!l->mode.rest && !l->mode.contact) { /* the detent's force over the ground covered */
        double at, f = sync_detent_max(&e->sp->detent, l->y0[Y_X], e->y[Y_X], &at);
        (void)at;
        if (f > e->peak) {
            e->peak = f;
            e->peak_x = at;
            e->peak_t = e->t; /* where along the stretch is not kept; its end */
        }
    }
}

sync_status sync_shift_run(shift_engine *e, shift_stop *stop) {
    for (;;) {
        if (e->n_legs >= sizeof e->legs / sizeof e->legs[0] || e->events > SYNC_SHIFT_MAX_EVENTS) {
            return SYNC_ERR_WORK_LIMIT;
        }
        if (e->t >= e->horizon) {
            *stop = LEG_HORIZON;
            return SYNC_OK;
        }
        choose_roots(e);
        size_t legs = e->n_legs;
        open_leg(e);
        SYNC_ASSERT(e->n_legs == legs + 1); /* every round a leg: bounded by the legs' array */
        sync_status st = restart(e, true);
        if (st != SYNC_OK) {
            return st;
        }
        double before = e->t;
        for (;;) {
            sunrealtype tret;
            int flag = CVode(e->cv, e->horizon, e->nv, &tret, CV_ONE_STEP);
            if (++e->steps > SYNC_SHIFT_MAX_STEPS) {
                return SYNC_ERR_WORK_LIMIT;
            }
            if (flag < 0) {
                return cvode_status(flag);
            }
            SYNC_ASSERT(tret >= before); /* time goes on, step by counted step */
            track_step(e, before, tret);
            before = tret;
            const double *v = N_VGetArrayPointer(e->nv);
            for (int i = 0; i < Y_N; i++) {
                e->y[i] = v[i];
            }
            e->t = tret;
            if (flag == CV_SUCCESS && !e->mode.rest && e->y[Y_V] < 0.0) {
                /* the speed's fall through 0 lost in the integrator's noise (a sleeve creeping
                 * at 1e-17 m/s onto its rest): it stops here, as the root would have */
                close_leg(e);
                e->events++;
                e->y[Y_V] = 0.0;
                sync_shift_settle(e);
                break;
            }
            if (flag == CV_TSTOP_RETURN) {
                if (e->t >= e->horizon) {
                    close_leg(e);
                    *stop = LEG_HORIZON;
                    return SYNC_OK;
                }
                st = restart(e, true); /* a profile's point: the same stretch goes on */
                if (st != SYNC_OK) {
                    return st;
                }
                continue;
            }
            if (flag == CV_ROOT_RETURN) {
                int found[SHIFT_MAX_ROOTS] = {0};
                CVodeGetRootInfo(e->cv, found);
                close_leg(e);
                bool done = false;
                handle(e, found, &done);
                if (done) {
                    *stop = LEG_END;
                    return SYNC_OK;
                }
                break;
            }
        }
    }
}

/* ---- Sampling a phase ----------------------------------------------------------------------- */

sync_status sync_shift_sample(shift_engine *e, double t0, double t1, const double *y_end,
                              sync_shift_trace *tr) {
    size_t n = tr->per_phase, k = 0, leg = 0;
    shift_mode saved = e->mode;
    double t_saved = e->t, y_saved[Y_N];
    for (int i = 0; i < Y_N; i++) {
        y_saved[i] = e->y[i];
    }
    sync_status st = SYNC_OK;
    size_t rounds = 0;
    while (k + 1 < n && leg < e->n_legs && st == SYNC_OK) {
        rounds++;
        SYNC_ASSERT(rounds <= n + e->n_legs); /* each round takes a sample or leaves a leg */
        const shift_leg *l = &e->legs[leg];
        double tk = k == 0 ? t0 : t0 + (t1 - t0) * ((double)k / (double)(n - 1));
        if (tk >= l->t1 && leg + 1 < e->n_legs) {
            leg++;
            continue;
        }
        if (tk <= l->t0) {
            sync_shift_row(e, &l->mode, tk, l->y0, tr);
            k++;
            continue;
        }
        /* integrate this stretch again from its start to each sample in it */
        e->mode = l->mode;
        e->t = l->t0;
        for (int i = 0; i < Y_N; i++) {
            e->y[i] = l->y0[i];
        }
        st = restart(e, false);
        double t_last = l->t0;
        while (st == SYNC_OK && k + 1 < n && tk < l->t1) {
            sunrealtype tret;
            int flag = CVode(e->cv, tk, e->nv, &tret, CV_NORMAL);
            if (flag < 0) {
                st = cvode_status(flag);
                break;
            }
            /* progress: the sample reached, or a profile's point past the last return */
            SYNC_ASSERT(tret >= tk || tret > t_last);
            t_last = tret;
            if (tret >= tk) {
                sync_shift_row(e, &l->mode, tk, N_VGetArrayPointer(e->nv), tr);
                k++;
                tk = t0 + (t1 - t0) * ((double)k / (double)(n - 1));
            }
            if (flag == CV_TSTOP_RETURN) { /* a profile's point: restart there, as the run did */
                const double *v = N_VGetArrayPointer(e->nv);
                for (int i = 0; i < Y_N; i++) {
                    e->y[i] = v[i];
                }
                e->t = tret;
                st = restart(e, false);
            }
        }
        leg++;
    }
    e->mode = saved;
    e->t = t_saved;
    for (int i = 0; i < Y_N; i++) {
        e->y[i] = y_saved[i];
    }
    while (k < n) { /* the phase's end, as recorded (and what a short phase lacks) */
        sync_shift_row(e, &saved, k + 1 == n ? t1 : t0, y_end, tr);
        k++;
    }
    /* the sleeve never moves back: the interpolant's noise (1e-16 of x) clipped to that */
    for (size_t i = tr->n >= n ? tr->n - n : 0; i < tr->n; i++) {
        if (tr->x != NULL) {
            double lo = i > 0 ? tr->x[i - 1] : 0.0;
            tr->x[i] = fmin(fmax(tr->x[i], lo), y_end[Y_X]);
        }
        if (tr->v != NULL) {
            tr->v[i] = fmax(tr->v[i], 0.0);
        }
    }
    return st;
}
