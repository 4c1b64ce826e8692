/* sync_shift_internal.h - the shift's integrator: state, modes, events; not part of the API. */
#ifndef SYNC_SHIFT_INTERNAL_H
#define SYNC_SHIFT_INTERNAL_H

#include "sync_internal.h"

/* The state the integrator carries through phases 1, 2 and 4 to 7. */
enum {
    Y_X,    /* sleeve position, m */
    Y_V,    /* its speed, m/s */
    Y_WS,   /* sleeve side's speed (with the ring when it is held), rad/s */
    Y_WR,   /* ring's speed */
    Y_WG,   /* gear's speed (with the ring in phase 4) */
    Y_RING, /* the ring's angle to the sleeve, rad */
    Y_S,    /* phases 4 and 6: the sleeve tooth's offset ahead of the body's tooth, m */
    Y_FILM, /* phase 2: the presynchronization force's impulse, N*s */
    Y_N
};

typedef enum { RING_FREE, RING_BACK, RING_INDEXED } shift_ring;

/* What holds between two events; it decides the equations and the events watched. */
typedef struct {
    sync_shift_phase phase;
    bool rest;         /* the sleeve rests (x' = v = 0) */
    bool contact;      /* a chamfer face is in contact (phases 4, 6) */
    long tooth;        /* the face: g = side (s - tooth P) - (x - x0) tan(angle) */
    int side;          /* +1: the contact drives s up (the body back), -1 down */
    shift_ring ring;   /* phases 1, 2 */
    bool film_pending; /* phase 2: the oil film not yet squeezed */
    bool cone_on;      /* phase 2: the cone grips (film gone, gear still faster) */
    size_t piece;      /* the detent's piece */
} shift_mode;

/* One stretch between events, kept so that the samples can integrate it again. */
typedef struct {
    double t0, t1;
    double y0[Y_N];
    shift_mode mode;
} shift_leg;

#define SHIFT_MAX_ROOTS 8

/* The integrator of one shift and what its phases need. */
typedef struct {
    const sync_system *sys;
    const sync_actuation *act;
    const sync_shift_spec *sp;
    double horizon;
    double k_cone;       /* n mu R_m / sin alpha, N*m per N */
    double film_impulse; /* squeeze: N*s */
    double grip_at;      /* delay: when the cone grips, s */
    /* the chamfer of phases 4 and 6 */
    double j_s, j_b;   /* sleeve side and body, kg*m^2 */
    double radius;     /* R, m */
    double tan_a;      /* tan of the chamfer angle */
    double k_index;    /* R (1 - mu tan) / (mu + tan): torque per axial force, m */
    double x0;         /* where the chamfers' tips meet, m */
    double pitch;      /* P, m (phase 6) */
    double x_end;      /* the position that ends the phase, m */
    double next_break; /* the detent's next breakpoint ahead of the open stretch, m */
    long cell;         /* phases 4, 6 without contact: the sleeve tooth lies between the teeth
                          cell and cell + 1 (cell P <= s < (cell + 1) P) */
    shift_mode mode;
    double t;
    double y[Y_N];
    /* CVODES */
    void *ctx, *cv, *nv, *nls, *tmp;
    int roots[SHIFT_MAX_ROOTS];
    int n_roots;
    bool replaying; /* sampling a phase again: no event is watched */
    double atol[Y_N];
    size_t steps, events;
    /* this phase: its stretches and its peak contact force */
    shift_leg legs[SYNC_SHIFT_MAX_EVENTS + 2];
    size_t n_legs;
    double peak, peak_t, peak_x;
    sync_shift_result *out;
    bool stalled_on_dog; /* the sleeve rested on a dog chamfer */
} shift_engine;

/* What ended a phase's integration. */
typedef enum { LEG_END, LEG_HORIZON } shift_stop;

/* Creates CVODES for the engine (its state in e->y at e->t); SYNC_ERR_NO_MEMORY on failure. */
sync_status sync_shift_engine_open(shift_engine *e);
void sync_shift_engine_close(shift_engine *e);
/*
 * Integrates from e->t, e->y in e->mode until x reaches e->x_end (LEG_END: the state there) or
 * the horizon (LEG_HORIZON), handling every event on the way (rests, the ring's stops, the film,
 * contacts and impacts) and recording the phase's stretches and peak. Errors: work limit, memory.
 */
sync_status sync_shift_run(shift_engine *e, shift_stop *stop);
/* The derivatives of state y at t in mode m (sync_shift_eq.c); *normal (may be NULL) gets the
 * chamfer's axial force N in phases 4 and 6 (at rest in contact: the force that holds the body,
 * negative when the face would have to pull). */
void sync_shift_derive(const shift_engine *e, const shift_mode *m, double t, const double *y,
                       double *dy, double *normal);
/* The sleeve's acceleration if it moved off from rest now (v taken as 0); *normal (may be NULL)
 * the chamfer's force at rest in contact. */
double sync_shift_accel_from_rest(const shift_engine *e, const shift_mode *m, double t,
                                  const double *y, double *normal);
/* The gap of chamfer face (tooth, side), m (>= 0 while open). */
double sync_shift_face_gap(const shift_engine *e, long tooth, int side, const double *y);
/* An impact of the given kind at the engine's state (kept in the result, the first few). */
void sync_shift_record(shift_engine *e, sync_impact_kind kind, double impulse);
/* The ring meets its index stop (index) or the other one: it takes the sleeve's speed. */
void sync_shift_ring_stop(shift_engine *e, bool index);
/* The sleeve force of the actuator, N, and the mechanism's contact force, N, in state y. */
double sync_shift_applied(const shift_engine *e, double t, const double *y);
double sync_shift_contact(const shift_engine *e, const shift_mode *m, double t, const double *y);
/* Sets e->mode.rest from the sleeve's acceleration at rest (v must be 0); in contact at rest a
 * face that would have to pull lets go. */
void sync_shift_settle(shift_engine *e);
/* An impact of the sleeve on the face (tooth, side) now: the plastic impulse (N*s) is applied to
 * e->y and returned; the mode gets the contact (and the rest, when the sleeve stops). */
double sync_shift_impact(shift_engine *e, long tooth, int side);
/*
 * Samples the phase just run into the trace at n evenly spaced instants of [t0, t1] by
 * integrating its recorded stretches again (the end is the state recorded at t1).
 */
sync_status sync_shift_sample(shift_engine *e, double t0, double t1, const double *y_end,
                              sync_shift_trace *tr);
/* The row of state y at t in the trace. */
void sync_shift_row(const shift_engine *e, const shift_mode *m, double t, const double *y,
                    sync_shift_trace *tr);

#endif
