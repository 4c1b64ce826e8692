/* sync_shift.h - the whole shift from neutral to engaged: sleeve travel, detent, blocker, dogs. */
#ifndef SYNC_SHIFT_H
#define SYNC_SHIFT_H

/*
 * A shift as the designer feels it at the lever, in seven phases (after Lovas et al., Proc.
 * IMechE D 220, 2006, and Kim et al., Proc. IMechE D 217, 2003): 1 free travel and detent,
 * 2 presynchronization (the strut presses the ring onto the cone, the ring turns to its index
 * position), 3 blocking and main synchronization (the paper's model, the same numbers as
 * sync_plan_solve), 4 unblocking (the blocker chamfer turns ring and gear back), 5 free fly,
 * 6 second bump (the dog-tooth chamfers index the gear), 7 engagement to the end of travel.
 * api/README.md ("The whole shift") writes every equation out with its source.
 *
 * The sleeve's axial motion is m x'' = F(t, x, x') - c x' - F_detent(x) - N, N being the axial
 * force of a chamfer in contact; teeth and chamfers are rigid, their impacts plastic (an impulse,
 * reported). The sleeve never moves back: when its speed reaches 0 against more resistance than
 * force, it rests until the force exceeds the resistance (the driver holds the lever).
 *
 * Phases 1, 2 and 4 to 7 are integrated by SUNDIALS CVODES (Adams, relative tolerance
 * SYNC_SHIFT_RTOL) with its root finding for every event (positions, a speed reaching 0, a
 * contact closing or opening, the ring at its stop, the oil film squeezed); phase 3 is the
 * paper's closed form. CVODES allocates its own working memory inside sync_shift_solve and frees
 * it before returning (the one allocation of the core; SYNC_ERR_NO_MEMORY when it fails).
 */

#include "sync_design.h"

#define SYNC_SHIFT_RTOL 1e-10 /* CVODES's relative tolerance (absolute: this times scale) */

/* ---- The detent along the sleeve's travel (sync_detent.c) ----------------------------------- */

typedef enum {
    SYNC_DETENT_NONE = 0,
    SYNC_DETENT_GEOMETRY = 1, /* a spring-loaded ball on the flank of a notch */
    SYNC_DETENT_PEAK = 2,     /* by peak force and notch width, as Simscape's detent */
    SYNC_DETENT_TABLE = 3     /* force over position, piecewise linear, held at its ends */
} sync_detent_kind;

/*
 * The axial force F_detent(x) >= 0 (N) the detent opposes to the sleeve at position x (m from
 * neutral), as x grows:
 * - geometry, u = x - offset: 0 for u < 0; (F_k + k_s u tan phi) tan(phi + atan mu) on the
 *   flank 0 <= u < h / tan phi (the ball climbs a ramp of slope phi against its spring, with
 *   friction mu: the inclined-plane force); mu (F_k + k_s h) beyond, on the land;
 * - peak, u = x - offset (the notch's centre): F_p sin(2 pi u / w) for |u| <= w/2, else 0
 *   (peaks halfway between the centre and the edges, as Simscape's translational detent);
 * - table: linear between the points (x_i, F_i), held at F_0 before x_0 and at the last after.
 */
typedef struct {
    sync_detent_kind kind;
    double offset;       /* m: geometry, where the flank starts; peak, the notch's centre */
    double preload;      /* geometry: F_k >= 0, N, the spring's force on the ball in the notch */
    double flank_angle;  /* geometry: phi in (0, pi/2), rad from the axis; phi + atan mu < pi/2 */
    double friction;     /* geometry: mu >= 0 */
    double depth;        /* geometry: h > 0, m, the notch's radial depth */
    double stiffness;    /* geometry: k_s >= 0, N/m, the spring's rate */
    double peak_force;   /* peak: F_p > 0, N */
    double notch_width;  /* peak: w > 0, m */
    const double *x;     /* table: m, strictly increasing (caller's array) */
    const double *force; /* table: N, >= 0 (caller's array) */
    size_t n, n_force;   /* table: points (>= 1) and values given (validated equal) */
} sync_detent;

/* F_detent(x), N. */
double sync_detent_force(const sync_detent *d, double x);
/*
 * The law is smooth between breakpoints (geometry: offset and the flank's top; peak: the
 * notch's edges; table: its points). Pieces are numbered from 0 (before the first breakpoint);
 * x at a breakpoint belongs to the piece after it. sync_detent_piece_force evaluates piece p's
 * formula at any x (the integrator stays on one formula between events).
 */
size_t sync_detent_piece(const sync_detent *d, double x);
double sync_detent_piece_force(const sync_detent *d, size_t piece, double x);
/* The first breakpoint strictly after x, +HUGE_VAL when none. */
double sync_detent_next_break(const sync_detent *d, double x);
/* The largest F_detent over [a, b] (a <= b), exactly (breakpoints, ends and the sine's crest),
 * and where (m). */
double sync_detent_max(const sync_detent *d, double a, double b, double *at);
/* The peak of the whole law (N): geometry (F_k + k_s h) tan(phi + atan mu), peak F_p, table the
 * largest point. */
double sync_detent_peak(const sync_detent *d);

/* ---- A shift's description ------------------------------------------------------------------ */

typedef enum {
    SYNC_ACTUATOR_FORCE = 0,   /* the shift force at the lever, a profile over time */
    SYNC_ACTUATOR_POSITION = 1 /* F = k (x_target(t) - x) - c_a x' at the sleeve */
} sync_actuator_kind;

typedef enum {
    SYNC_FILM_NONE = 0,   /* the cone grips at contact */
    SYNC_FILM_DELAY = 1,  /* a given delay after contact */
    SYNC_FILM_SQUEEZE = 2 /* the squeeze-film impulse (sync_film_impulse) */
} sync_film_kind;

/*
 * Everything along the sleeve's travel; x is measured from neutral towards the gear (m). The
 * rotating parts, loads and cones are the plan's (sync_system without control, sync_actuation
 * with a blocker). Positions reached in turn: the cone gap closes at x_c = cone_gap; the sleeve
 * meets the blocker chamfer at x_b = x_c + blocker_gap and passes it at x_b + blocker_depth; its
 * teeth reach the dog teeth's tips at x_d = x_b + blocker_depth + dog_gap and the end of their
 * chamfers at x_d + 2 dog_depth; the end of travel is `travel`.
 */
typedef struct {
    double mass;    /* m > 0, kg: sleeve, fork and linkage reflected to the sleeve */
    double damping; /* c >= 0, N*s/m */
    sync_actuator_kind actuator;
    sync_profile force;      /* force: the shift force at the lever over time from neutral, N */
    double force_scale;      /* force: sleeve force per lever force (linkage ratio * efficiency) */
    sync_profile target;     /* position: the sleeve's target position over time, m */
    double stiffness;        /* position: k > 0, N/m */
    double actuator_damping; /* position: c_a >= 0, N*s/m */
    sync_detent detent;
    double cone_gap;    /* > 0, m */
    double index_angle; /* >= 0, rad: the ring's play either side of its centred position */
    double ring_angle;  /* in [-index_angle, index_angle], rad: the ring's angle at neutral */
    sync_film_kind film;
    double film_delay;                 /* delay: >= 0, s */
    double viscosity;                  /* squeeze: eta > 0, Pa*s */
    double film_thickness, film_final; /* squeeze: h0 > h1 > 0, m */
    double land_width;                 /* squeeze: B > 0, m, across which the oil escapes */
    double lands;                      /* squeeze: lands per cone, an integer >= 1 */
    double blocker_gap;                /* > 0, m */
    double blocker_depth;              /* > 0, m */
    double dog_gap;                    /* >= 0, m */
    double dog_angle;    /* gamma in (0, pi/2), rad from the axis; 1 - mu_d tan gamma > 0 */
    double dog_radius;   /* R_d > 0, m */
    double dog_friction; /* mu_d >= 0 */
    double dog_depth;    /* h_d > 0, m: each tooth's chamfer (sleeve and dog teeth alike) */
    double dog_pitch;    /* > 0, rad: 2 pi / teeth; the chamfers leave a gap: 4 h_d tan gamma <
                            R_d pitch */
    double dog_position; /* rad: the sleeve tooth's angle ahead of a dog tooth's tip as the tips
                            reach one plane (any value; taken modulo the pitch) */
    double travel;       /* > x_d + 2 dog_depth, m: the end of travel */
    double bump_share;   /* > 0: second_bump_high above this share of the sync force peak */
} sync_shift_spec;

/* What a shift issue is about (sync_validate_shift). */
typedef enum {
    SYNC_SF_MASS,
    SYNC_SF_DAMPING,
    SYNC_SF_FORCE_SCALE,
    SYNC_SF_TARGET, /* a term of the target profile: index is the term */
    SYNC_SF_STIFFNESS,
    SYNC_SF_ACTUATOR_DAMPING,
    SYNC_SF_DETENT_OFFSET,
    SYNC_SF_DETENT_PRELOAD,
    SYNC_SF_DETENT_FLANK_ANGLE,
    SYNC_SF_DETENT_FRICTION,
    SYNC_SF_DETENT_DEPTH,
    SYNC_SF_DETENT_STIFFNESS,
    SYNC_SF_DETENT_PEAK_FORCE,
    SYNC_SF_DETENT_NOTCH_WIDTH,
    SYNC_SF_DETENT_X,     /* index: the point, SIZE_MAX the array */
    SYNC_SF_DETENT_FORCE, /* index: the point, SIZE_MAX the array */
    SYNC_SF_CONE_GAP,
    SYNC_SF_INDEX_ANGLE,
    SYNC_SF_RING_ANGLE,
    SYNC_SF_FILM_DELAY,
    SYNC_SF_VISCOSITY,
    SYNC_SF_FILM_THICKNESS,
    SYNC_SF_FILM_FINAL,
    SYNC_SF_LAND_WIDTH,
    SYNC_SF_LANDS,
    SYNC_SF_BLOCKER_GAP,
    SYNC_SF_BLOCKER_DEPTH,
    SYNC_SF_DOG_GAP,
    SYNC_SF_DOG_ANGLE,
    SYNC_SF_DOG_RADIUS,
    SYNC_SF_DOG_FRICTION,
    SYNC_SF_DOG_DEPTH,
    SYNC_SF_DOG_PITCH,
    SYNC_SF_DOG_POSITION,
    SYNC_SF_TRAVEL,
    SYNC_SF_BUMP_SHARE,
    SYNC_SF_BLOCKER /* the actuation has no blocker */
} sync_shift_field;

typedef struct {
    sync_shift_field field;
    sync_status reason; /* SYNC_ERR_NOT_FINITE, _NOT_POSITIVE, _NEGATIVE, _ANGLE_RANGE, ... */
    size_t index;       /* SIZE_MAX unless the field is an array or a term */
    double bound;       /* the bound broken, for messages */
} sync_shift_issue;

/*
 * Checks a shift's description with its actuation (which needs a blocker and, for a squeeze
 * film without land_width, a cone width): every range above, the order of the positions
 * (reason SYNC_ERR_ABOVE_LIMIT with the least travel as bound) and, for the self-locking checks,
 * SYNC_ERR_ANGLE_RANGE. Writes at most cap issues; returns how many there are in all.
 */
size_t sync_validate_shift(const sync_shift_spec *s, const sync_actuation *a, sync_shift_issue *out,
                           size_t cap);

/* The squeeze-film impulse (N*s): the axial force's integral over time that squeezes the oil of
 * every cone from h0 to h1, sin(alpha) eta 2 pi R_m lands B^3 (1/h1^2 - 1/h0^2) / 2 (a long
 * parallel strip of width B under the normal force F / sin alpha, Reynolds' equation). */
double sync_film_impulse(const sync_shift_spec *s, const sync_actuation *a);

/* ---- A shift solved (sync_shift.c) ----------------------------------------------------------- */

typedef enum {
    SYNC_PHASE_FREE_TRAVEL = 0,
    SYNC_PHASE_PRESYNC = 1,
    SYNC_PHASE_BLOCKING = 2,
    SYNC_PHASE_UNBLOCKING = 3,
    SYNC_PHASE_FREE_FLY = 4,
    SYNC_PHASE_SECOND_BUMP = 5,
    SYNC_PHASE_ENGAGEMENT = 6,
    SYNC_PHASES = 7
} sync_shift_phase;

/* "free_travel", "presynchronization", ...: the phase's name in answers; static storage. */
const char *sync_shift_phase_name(sync_shift_phase p);

typedef struct {
    bool reached;
    double t0, t1;                  /* s from neutral */
    double x0, x1;                  /* m */
    double v0, v1;                  /* m/s: after the impact that may open the phase, at its end */
    double peak, peak_time, peak_x; /* the largest contact force in the phase, N, and where */
} sync_shift_phase_result;

typedef enum {
    SYNC_IMPACT_RING_STOP = 0, /* the ring at a stop of its play (angular, N*m*s) */
    SYNC_IMPACT_BLOCKER = 1,   /* the sleeve meets the blocked ring's chamfer (N*s) */
    SYNC_IMPACT_CHAMFER = 2,   /* the sleeve meets a chamfer again after leaving it (N*s) */
    SYNC_IMPACT_DOG = 3,       /* the sleeve's teeth meet a dog tooth's chamfer (N*s) */
    SYNC_IMPACT_ENGAGEMENT = 4 /* the dog teeth take the gear along (angular, N*m*s) */
} sync_impact_kind;

typedef struct {
    sync_impact_kind kind;
    sync_shift_phase phase;
    double t, x;    /* s, m */
    double impulse; /* N*s (axial) or N*m*s (angular) */
} sync_impact;

typedef enum {
    SYNC_SHIFT_ENGAGED = 0,    /* the sleeve reached the end of travel */
    SYNC_SHIFT_CLASH = 1,      /* the sleeve passes the ring before synchronization */
    SYNC_SHIFT_NOT_ENGAGED = 2 /* the horizon came first (a stall, a slow synchronization) */
} sync_shift_outcome;

typedef enum {
    SYNC_CLASH_NONE = 0,
    SYNC_CLASH_NOT_INDEXED = 1, /* the ring was not at its index position when the sleeve came */
    SYNC_CLASH_SAFETY = 2       /* the blocking safety M_F / T_i is below 1 */
} sync_clash_cause;

/* Warnings of a shift, bits of sync_shift_result.warnings. */
typedef enum {
    SYNC_SHIFT_WARN_CLASH = 1u << 0,
    SYNC_SHIFT_WARN_BUMP_HIGH = 1u << 1,      /* second-bump peak > bump_share * sync peak */
    SYNC_SHIFT_WARN_STALL = 1u << 2,          /* the sleeve came to rest on a dog chamfer */
    SYNC_SHIFT_WARN_NOT_ENGAGED = 1u << 3,    /* not at the end of travel within the horizon */
    SYNC_SHIFT_WARN_SELF_LOCKING = 1u << 4,   /* the blocker chamfer cannot turn the ring back */
    SYNC_SHIFT_WARN_PRESYNCED = 1u << 5,      /* presynchronization alone synchronized the gear */
    SYNC_SHIFT_WARN_IMPACTS_OMITTED = 1u << 6 /* more impacts than SYNC_SHIFT_MAX_IMPACTS */
} sync_shift_warning;

/* Trajectory rows, sampled evenly in time within each phase reached (both ends included), in
 * caller memory; any array but t may be NULL. */
typedef struct {
    size_t per_phase; /* rows per phase, >= 2 (0: no trajectory) */
    size_t cap;       /* rows the arrays hold: per_phase * SYNC_PHASES is always enough */
    double *t, *x, *v;
    double *force;   /* the actuator's (or driver's) force at the sleeve, N */
    double *lever;   /* the same at the lever (force / force_scale; position: / 1), N */
    double *contact; /* the mechanism's force on the sleeve: detent, chamfers, N */
    double *w_sleeve, *w_ring, *w_gear; /* rad/s */
    double *ring_angle;                 /* the ring's angle to the sleeve, rad */
    unsigned char *phase;               /* sync_shift_phase of each row */
    size_t n;                           /* rows written */
} sync_shift_trace;

typedef struct {
    sync_shift_outcome outcome;
    sync_clash_cause clash_cause;
    sync_shift_phase_result phase[SYNC_PHASES];
    double shift_time; /* s: the end of travel, or where the shift stopped (clash, horizon) */
    double sync_peak, sync_peak_time; /* the largest axial force on the blocker, N (phase 3) */
    double bump_peak, bump_peak_time; /* the largest contact force in phase 6, N */
    bool bump_contact;                /* a dog chamfer was touched */
    double bump_impulse;              /* N*s: the impact on the dog chamfer (0 without) */
    double dog_speed_difference;      /* omega_s - omega_g as the teeth reach the dogs, rad/s */
    double position;                  /* rad, in [0, pitch): the dog position used */
    bool has_safety;                  /* the blocker is not self-locking: */
    double blocking_safety;           /* S = (n mu R_m / sin alpha) / T_i per newton */
    double index_time;                /* s when the ring reached its index stop, or -1 */
    double grip_time;                 /* s when the cone started to grip, or -1 */
    double film_impulse;              /* N*s needed (squeeze film), else 0 */
    /* Phase 3 as a plan: its system (speeds at the phase's start, profiles shifted in time to
     * it), the plan and its design figures. The plan points at plan_sys: a result must not be
     * copied or moved while its plan is used. */
    bool has_plan;
    sync_system plan_sys;
    sync_term plan_terms[3][SYNC_MAX_TERMS + 1]; /* vehicle, drag, control */
    sync_plan plan;
    sync_design design;
    double final_speed; /* rad/s at the end (all three locked when engaged) */
    sync_impact impacts[SYNC_SHIFT_MAX_IMPACTS];
    size_t n_impacts;     /* recorded (the first SYNC_SHIFT_MAX_IMPACTS) */
    unsigned warnings;    /* sync_shift_warning bits */
    size_t steps, events; /* the integrator's steps and the events taken */
} sync_shift_result;

/* Doubles of table workspace sync_shift_solve needs for the profiles shifted to phase 3. */
size_t sync_shift_work_size(const sync_system *sys, const sync_shift_spec *s);

/*
 * Solves the whole shift of a validated system (sync_validate without control), actuation and
 * spec; opt gives the split, the horizon (the latest time of the whole shift) and control_max.
 * The control profile of sys is ignored (phase 3 builds its own from the shift force). work
 * holds sync_shift_work_size doubles; trace may be NULL. On SYNC_OK *out holds the outcome (a
 * clash and a shift not engaged within the horizon are outcomes, with warnings). Errors:
 * SYNC_ERR_INVALID, SYNC_ERR_ARGUMENT, SYNC_ERR_WORK_LIMIT (more than SYNC_SHIFT_MAX_STEPS steps
 * or SYNC_SHIFT_MAX_EVENTS events, or the integrator could not meet its tolerance),
 * SYNC_ERR_NO_MEMORY (CVODES), SYNC_ERR_RANGE, and phase 3's: SYNC_ERR_CONTROL_ABOVE_MAX (the
 * plan is in out->plan), SYNC_ERR_WORK_LIMIT.
 */
sync_status sync_shift_solve(const sync_system *sys, const sync_actuation *act,
                             const sync_options *opt, const sync_shift_spec *spec, double *work,
                             size_t work_len, sync_shift_trace *trace, sync_shift_result *out);

/*
 * The profile p shifted in time by t0 >= 0: out's terms evaluate at tau to p at t0 + tau, for
 * tau >= 0 (constants as they are; harmonics with phase + w t0; polynomials re-expanded about
 * t0; tables with their points moved by -t0, those before t0 replaced by the value at t0),
 * scaled by k. out holds p->count terms; tables take 4 (n + 1) doubles of work each (t, values
 * and the prepared sums). Returns the doubles of work used, or SIZE_MAX when work_len is short.
 */
size_t sync_profile_shift(const sync_profile *p, double t0, double k, sync_term *out, double *work,
                          size_t work_len);

#endif
