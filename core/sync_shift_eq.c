/* sync_shift_eq.c - the shift's equations between events, and what an event does to the state. */
#include "sync_shift_internal.h"

#include <math.h>

/* ---- The equations ----------------------------------------------------------------------- */

double sync_shift_applied(const shift_engine *e, double t, const double *y) {
    const sync_shift_spec *s = e->sp;
    if (s->actuator == SYNC_ACTUATOR_POSITION) {
        return s->stiffness * (sync_profile_level(&s->target, 0, t, false) - y[Y_X]) -
               s->actuator_damping * y[Y_V];
    }
    return s->force_scale * sync_profile_level(&s->force, 0, t, false);
}

static double reduced(const shift_engine *e) {
    return e->j_s * e->j_b / (e->j_s + e->j_b);
}

/*
 * The derivatives of the state in mode m; *normal gets the chamfer's axial force N (phases 4
 * and 6 in contact; at rest the force that holds the body, which may be negative: it lets go).
 */
void sync_shift_derive(const shift_engine *e, const shift_mode *m, double t, const double *y,
                       double *dy, double *normal) {
    const sync_system *s = e->sys;
    const sync_shift_spec *sp = e->sp;
    double mv = sync_profile_level(&s->vehicle, 0, t, false);
    double md = sync_profile_level(&s->drag, 0, t, false);
    double fd = sync_detent_piece_force(&sp->detent, m->piece, y[Y_X]);
    double fnet = sync_shift_applied(e, t, y) - sp->damping * y[Y_V] - fd;
    double a = fnet / sp->mass, n = 0.0;
    for (int i = 0; i < Y_N; i++) {
        dy[i] = 0.0;
    }
    switch (m->phase) {
        case SYNC_PHASE_FREE_TRAVEL:
        case SYNC_PHASE_PRESYNC: {
            /* the strut presses the ring onto the cone with the detent's force */
            double fp = m->phase == SYNC_PHASE_PRESYNC ? fmax(fd, 0.0) : 0.0;
            double mp = m->cone_on ? e->k_cone * fp : 0.0;
            double js = s->inertia_sleeve + (m->ring != RING_FREE ? s->inertia_ring : 0.0);
            dy[Y_WS] = ((m->ring == RING_INDEXED ? mp : 0.0) - mv) / js;
            if (m->ring == RING_FREE) {
                dy[Y_WR] = mp / s->inertia_ring;
                dy[Y_RING] = y[Y_WR] - y[Y_WS];
            } else {
                dy[Y_WR] = dy[Y_WS];
            }
            dy[Y_WG] = (-mp - md) / s->inertia_gear;
            if (m->phase == SYNC_PHASE_PRESYNC && m->film_pending) {
                dy[Y_FILM] = fp;
            }
            break;
        }
        case SYNC_PHASE_UNBLOCKING:
        case SYNC_PHASE_SECOND_BUMP: {
            /* the body (ring and gear, or the gear) turned by the chamfer, g'' = 0 in contact */
            double jr = reduced(e), k = e->k_index, r = e->radius, tn = e->tan_a;
            double ex = md / e->j_b - mv / e->j_s;
            if (m->contact && !m->rest) {
                a = (fnet + m->side * (jr / k) * ex) / (sp->mass + jr * tn / (k * r));
                n = jr / (k * r) * (a * tn - m->side * r * ex);
                dy[Y_WS] = (m->side * k * n - mv) / e->j_s;
                dy[Y_WG] = (-m->side * k * n - md) / e->j_b;
            } else if (m->contact) {
                n = -m->side * (jr / k) * ex;
                dy[Y_WS] = dy[Y_WG] = -(mv + md) / (e->j_s + e->j_b);
            } else {
                dy[Y_WS] = -mv / e->j_s;
                dy[Y_WG] = -md / e->j_b;
            }
            dy[Y_S] = r * (y[Y_WS] - y[Y_WG]);
            if (m->phase == SYNC_PHASE_UNBLOCKING) { /* the ring turns back with the gear */
                dy[Y_WR] = dy[Y_WG];
                dy[Y_RING] = y[Y_WG] - y[Y_WS];
            } else {
                dy[Y_WR] = dy[Y_WS];
            }
            break;
        }
        case SYNC_PHASE_FREE_FLY: {
            double js = s->inertia_sleeve + s->inertia_ring;
            dy[Y_WS] = dy[Y_WR] = -mv / js;
            dy[Y_WG] = -md / s->inertia_gear;
            break;
        }
        default: { /* engagement: all three locked */
            double j = s->inertia_sleeve + s->inertia_ring + s->inertia_gear;
            dy[Y_WS] = dy[Y_WR] = dy[Y_WG] = -(mv + md) / j;
            break;
        }
    }
    if (!m->rest) {
        dy[Y_X] = y[Y_V];
        dy[Y_V] = a;
    }
    if (normal != NULL) {
        *normal = n;
    }
}

/* The sleeve's acceleration if it moved off from rest now (v taken as 0), and the chamfer's
 * force then (at rest in contact: what holds the body). */
double sync_shift_accel_from_rest(const shift_engine *e, const shift_mode *m, double t,
                                  const double *y, double *normal) {
    shift_mode moving = *m;
    moving.rest = false;
    double y0[Y_N], dy[Y_N];
    for (int i = 0; i < Y_N; i++) {
        y0[i] = y[i];
    }
    y0[Y_V] = 0.0;
    sync_shift_derive(e, &moving, t, y0, dy, NULL);
    if (normal != NULL) {
        shift_mode held = *m;
        held.rest = true;
        double dz[Y_N];
        sync_shift_derive(e, &held, t, y0, dz, normal);
    }
    return dy[Y_V];
}

double sync_shift_contact(const shift_engine *e, const shift_mode *m, double t, const double *y) {
    if (m->rest) {
        return fmax(sync_shift_applied(e, t, y), 0.0); /* all of it, whatever holds the sleeve */
    }
    double fd = sync_detent_piece_force(&e->sp->detent, m->piece, y[Y_X]);
    if (m->contact) {
        double dy[Y_N], n;
        sync_shift_derive(e, m, t, y, dy, &n);
        return fd + n;
    }
    return fd;
}

/* The gap of face (tooth, side), m: >= 0 while open. */
double sync_shift_face_gap(const shift_engine *e, long tooth, int side, const double *y) {
    return side * (y[Y_S] - (double)tooth * e->pitch) - (y[Y_X] - e->x0) * e->tan_a;
}

/* ---- Events on the state ------------------------------------------------------------------ */

void sync_shift_record(shift_engine *e, sync_impact_kind kind, double impulse) {
    sync_shift_result *o = e->out;
    if (o->n_impacts < SYNC_SHIFT_MAX_IMPACTS) {
        o->impacts[o->n_impacts++] = (sync_impact){
            .kind = kind, .phase = e->mode.phase, .t = e->t, .x = e->y[Y_X], .impulse = impulse};
    } else {
        o->warnings |= SYNC_SHIFT_WARN_IMPACTS_OMITTED;
    }
}

/* The ring meets a stop of its play: it takes the sleeve's speed (a plastic impact). */
void sync_shift_ring_stop(shift_engine *e, bool index) {
    double jv = e->sys->inertia_sleeve, jr = e->sys->inertia_ring;
    double w = (jv * e->y[Y_WS] + jr * e->y[Y_WR]) / (jv + jr);
    sync_shift_record(e, SYNC_IMPACT_RING_STOP, jr * fabs(e->y[Y_WR] - w));
    e->y[Y_WS] = e->y[Y_WR] = w;
    e->y[Y_RING] = index ? e->sp->index_angle : -e->sp->index_angle;
    e->mode.ring = index ? RING_INDEXED : RING_BACK;
    if (index && e->out->index_time < 0.0) {
        e->out->index_time = e->t;
    }
}

/* Body and sleeve side turn as one (their momentum kept). */
static void lock_rotation(shift_engine *e) {
    double w = (e->j_s * e->y[Y_WS] + e->j_b * e->y[Y_WG]) / (e->j_s + e->j_b);
    e->y[Y_WS] = e->y[Y_WG] = w;
    if (e->mode.phase == SYNC_PHASE_UNBLOCKING) {
        e->y[Y_WR] = w;
    } else {
        e->y[Y_WR] = e->y[Y_WS];
    }
}

void sync_shift_settle(shift_engine *e) {
    shift_mode *m = &e->mode;
    m->rest = false;
    double held = 0.0;
    double a = sync_shift_accel_from_rest(e, m, e->t, e->y, &held);
    if (m->contact) {
        /* moving off: the contact's force as it moves; staying: the force that holds the body.
         * Either below 0: the face would have to pull, so it lets go */
        double n = held, dy[Y_N], y0[Y_N];
        if (a > 0.0) {
            for (int i = 0; i < Y_N; i++) {
                y0[i] = e->y[i];
            }
            y0[Y_V] = 0.0;
            sync_shift_derive(e, m, e->t, y0, dy, &n);
        }
        if (!(n >= 0.0)) {
            m->contact = false;
            a = sync_shift_accel_from_rest(e, m, e->t, e->y, NULL);
        }
    }
    if (a == 0.0) {
        /* exactly balanced: which way it goes next decides (the integrator sees no root at the
         * start of a stretch, so a rest that ends at once must not begin) */
        double later = e->t + 1e-9 * fmax(e->t, 1e-3);
        a = sync_shift_accel_from_rest(e, m, later, e->y, NULL);
    }
    if (a <= 0.0) {
        m->rest = true;
        if (m->contact) {
            lock_rotation(e);
            if (m->phase == SYNC_PHASE_SECOND_BUMP) {
                e->stalled_on_dog = true;
            }
        }
    }
}

double sync_shift_impact(shift_engine *e, long tooth, int side) {
    double *y = e->y, jr = reduced(e), k = e->k_index, r = e->radius, tn = e->tan_a;
    double closing = y[Y_V] * tn - side * r * (y[Y_WS] - y[Y_WG]);
    double p = 0.0;
    e->mode.contact = true;
    e->mode.tooth = tooth;
    e->mode.side = side;
    e->mode.rest = false;
    if (closing > 0.0) {
        p = closing / (r * k / jr + tn / e->sp->mass);
        double v = y[Y_V] - p / e->sp->mass;
        if (v >= 0.0) {
            y[Y_V] = v;
            y[Y_WS] += side * k * p / e->j_s;
            y[Y_WG] -= side * k * p / e->j_b;
            if (e->mode.phase == SYNC_PHASE_UNBLOCKING) {
                y[Y_WR] = y[Y_WG];
            } else {
                y[Y_WR] = y[Y_WS];
            }
        } else { /* the body comes on so fast it would throw the sleeve back: the lever holds it */
            p = jr * fabs(y[Y_WS] - y[Y_WG]) / k;
            y[Y_V] = 0.0;
            lock_rotation(e);
        }
    }
    if (y[Y_V] <= 0.0) {
        y[Y_V] = 0.0;
        sync_shift_settle(e);
    }
    return p;
}

void sync_shift_row(const shift_engine *e, const shift_mode *m, double t, const double *y,
                    sync_shift_trace *tr) {
    if (tr->n >= tr->cap) {
        return;
    }
    size_t i = tr->n++;
    double f = sync_shift_applied(e, t, y);
    tr->t[i] = t;
    if (tr->x)
        tr->x[i] = y[Y_X];
    if (tr->v)
        tr->v[i] = y[Y_V];
    if (tr->force)
        tr->force[i] = f;
    if (tr->lever)
        tr->lever[i] = f / e->sp->force_scale;
    if (tr->contact)
        tr->contact[i] = sync_shift_contact(e, m, t, y);
    if (tr->w_sleeve)
        tr->w_sleeve[i] = y[Y_WS];
    if (tr->w_ring)
        tr->w_ring[i] = y[Y_WR];
    if (tr->w_gear)
        tr->w_gear[i] = y[Y_WG];
    if (tr->ring_angle)
        tr->ring_angle[i] = y[Y_RING];
    if (tr->phase)
        tr->phase[i] = (unsigned char)m->phase;
}
