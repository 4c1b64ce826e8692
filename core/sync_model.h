/* sync_model.h - the model: profiles, the synchronizer, validation, plans, gradients, Pareto. */
#ifndef SYNC_MODEL_H
#define SYNC_MODEL_H

/*
 * The model is the paper's (equation numbers refer to it): a sleeve B1 (J_v), a blocker ring B2
 * (J_r) and a gearwheel B3 (J_d) rotate about one axis; the vehicle resistance M_v and the control
 * torque M_F act on the sleeve, the drag M_d on the gear, and the internal torques M_s
 * (sleeve_ring) and M_r (ring_gear) act between them (eqs. 1-3).
 *
 * Units are SI throughout: kg*m^2, rad/s, rad, N*m, s, J, W.
 *
 * Contract of every function here:
 * - No I/O, no allocation, no globals, no aborts. Every function is reentrant: any thread may call
 *   any function at any time, provided no two threads write the same object. (The one exception
 *   to "no allocation" is the coupled model's solves in sync_coupled.h: they allocate CVODE's
 *   memory and free all of it before they return.)
 * - Memory is the caller's: the core never frees or keeps a pointer beyond what a function
 *   documents (a solved plan keeps a pointer to its system, and a system to its terms).
 * - Failures are reported through sync_status; the core never returns a non-finite number where
 *   it returned SYNC_OK.
 * - The work of one call is bounded by the SYNC_MAX_* constants below, whatever the input.
 */

#include "sync_limits.h"

#include <stdbool.h>
#include <stddef.h>

/* Relative tolerances of the numerical parts (the closed forms are exact to rounding). */
#define SYNC_EXTREMUM_RTOL   1e-10 /* min/max searches: relative to the function's scale */
#define SYNC_QUADRATURE_RTOL 1e-12
#define SYNC_ODE_RTOL        1e-10
/*
 * A root is taken as touching (SYNC_WARN_TANGENT_ROOT, no gradient) when |Q_c(t_s)| is below
 * SYNC_TANGENT_FACTOR * sqrt(e * max|Q_c'|), e being the rounding error of G near t_s: there a
 * touch and a crossing cannot be told apart in double precision.
 */
#define SYNC_TANGENT_FACTOR 4.0

/* ---- Status ---------------------------------------------------------------------------------- */

/* Every result and every validation reason. Stable: values are never renumbered. */
typedef enum {
    SYNC_OK = 0,
    /* Validation reasons (see sync_issue). */
    SYNC_ERR_NOT_FINITE = 1,          /* a number is NaN or infinite */
    SYNC_ERR_NOT_POSITIVE = 2,        /* must be > 0 */
    SYNC_ERR_GEAR_STEP_LE_ONE = 3,    /* gear_step r must be > 1 (eq. 6) */
    SYNC_ERR_GEAR_STEP_LE_RATIO = 4,  /* gear_step r must be > ring_ratio r1 (eq. 6) */
    SYNC_ERR_POLY_DEGREE = 5,         /* more than SYNC_POLY_MAX_DEGREE + 1 coefficients, or none */
    SYNC_ERR_TABLE_EMPTY = 6,         /* a table without points */
    SYNC_ERR_TABLE_LENGTH = 7,        /* t and value differ in length */
    SYNC_ERR_TABLE_NEGATIVE_TIME = 8, /* t0 < 0 */
    SYNC_ERR_TABLE_NOT_INCREASING = 9, /* t[i] <= t[i-1] */
    SYNC_ERR_NOT_CONSTANT = 10,        /* a term that must be constant (Pareto loads) is not */
    SYNC_ERR_CONTROL_MAX_LE_LOAD = 11, /* control_max <= M_v0 + M_d0: U_F is empty (eq. 23) */
    SYNC_ERR_WEIGHT_RANGE = 12,        /* time_weight outside (0, 1) */
    SYNC_ERR_BAD_SPLIT = 13,           /* split is not one of sync_split */
    SYNC_ERR_TOO_MANY_TERMS = 14,      /* a profile with more than SYNC_MAX_TERMS terms */
    SYNC_ERR_ABOVE_LIMIT = 15,         /* above a documented limit (bound: the limit) */
    SYNC_ERR_IMPULSE_RANGE = 16,       /* the impulse is not a finite normal double (bound: it):
                                          reported on every member it is made of */
    SYNC_ERR_SPEED_RANGE = 17,         /* r*omega overflows (reported on omega and gear_step) */
    SYNC_ERR_NEGATIVE = 18,            /* must be >= 0 */
    SYNC_ERR_ANGLE_RANGE = 19,         /* an angle must lie in (0, pi/2) */
    SYNC_ERR_EFFICIENCY_RANGE = 20,    /* an efficiency must lie in (0, 1] */
    SYNC_ERR_COUNT_RANGE = 21,         /* an integer from 1 to bound */
    SYNC_ERR_NEEDS_THERMAL = 22,       /* the friction depends on T, but no thermal model */
    SYNC_ERR_NEEDS_WIDTH = 23,         /* a thermal model or a pressure axis needs cones.width */
    SYNC_ERR_SHARE_RANGE = 24,         /* a heat share outside [0, 1] */
    SYNC_ERR_BELOW_ABSOLUTE_ZERO = 25, /* a temperature below -273.15 degC */
    /* Solve results. */
    SYNC_ERR_NO_ROOT = 32,            /* eq. (17) has no root in (0, horizon] */
    SYNC_ERR_WORK_LIMIT = 33,         /* the t_s search needed more than SYNC_ROOT_MAX_STEPS */
    SYNC_ERR_CONTROL_ABOVE_MAX = 34,  /* the control profile exceeds control_max on [0, t_s] */
    SYNC_ERR_INVALID = 35,            /* the input did not pass sync_validate */
    SYNC_ERR_ARGUMENT = 36,           /* a NULL or inconsistent argument: a caller bug */
    SYNC_ERR_TANGENT_ROOT = 37,       /* G only touches 0 at t_s: t_s has no derivative */
    SYNC_ERR_RANGE = 38,              /* a result over- or underflows double precision (t_s below
                                         DBL_MIN, a statistic infinite): the input's scales are
                                         too far apart for this plan */
    SYNC_ERR_CONTROL_NEGATIVE = 39,   /* the inverse problem needs M_F >= 0 on [0, target] */
    SYNC_ERR_TARGET_UNREACHABLE = 40, /* the target needs a scale above the largest admissible */
    SYNC_ERR_STOPPED = 41,            /* the caller's sync_budget asked a long search to stop */
    SYNC_ERR_NO_MEMORY =
        42 /* the coupled solver or a library it calls (CVODES) ran out of memory */
} sync_status;

/* A short English name of a status ("no root in horizon"); never NULL, static storage. */
const char *sync_status_name(sync_status status);

/* ---- Torque profiles ------------------------------------------------------------------------- */

typedef enum {
    SYNC_TERM_CONSTANT = 0,   /* c */
    SYNC_TERM_HARMONIC = 1,   /* A*sin(w*t + phi) */
    SYNC_TERM_POLYNOMIAL = 2, /* sum c_k t^k, k <= SYNC_POLY_MAX_DEGREE */
    SYNC_TERM_TABLE = 3       /* piecewise-linear through (t_i, v_i), held at its end values */
} sync_term_kind;

/*
 * One term of a torque profile, N*m as a function of t in s. A table refers to the caller's
 * arrays t[n], value[n] (s, N*m) and to caller-given workspace cum1[n], cum2[n] that
 * sync_term_prepare fills; all four must outlive the term. Parameters of a term, in the order
 * sync_term_integral_partials reports them: constant {value}; harmonic {amplitude,
 * angular_frequency, phase}; polynomial {c_0 .. c_deg}; table {value_0 .. value_n-1}.
 */
typedef struct {
    sync_term_kind kind;
    union {
        struct {
            double value;
        } constant;
        struct {
            double amplitude;         /* N*m */
            double angular_frequency; /* rad/s, > 0 */
            double phase;             /* rad */
            /* filled by sync_term_prepare: sin and cos of cached_phase, used only while phase
             * equals it (a changed phase is evaluated from scratch, never from a stale cache) */
            bool cached;
            double cached_phase, sin_phase, cos_phase;
        } harmonic;
        struct {
            double coef[SYNC_POLY_MAX_DEGREE + 1]; /* N*m / s^k */
            size_t count;                          /* 1 .. SYNC_POLY_MAX_DEGREE + 1 */
        } polynomial;
        struct {
            const double *t;     /* s, strictly increasing, t[0] >= 0 */
            const double *value; /* N*m */
            double *cum1;        /* workspace: integral from 0 to t[i] */
            double *cum2;        /* workspace: second integral from 0 to t[i] */
            size_t n;            /* points, >= 1 */
            size_t n_value;      /* length of value[], validated equal to n */
            double max_abs_value;
            double max_abs_slope;
            double min_value, max_value; /* of value[], N*m: one-sided bounds */
        } table;
    } u;
} sync_term;

/* A torque profile: the sum of count terms (count 0 is the zero torque). Terms are the caller's. */
typedef struct {
    const sync_term *terms;
    size_t count;
} sync_profile;

/*
 * Prepares a term for evaluation. A table: fills cum1, cum2 and the bounds in O(n); must be
 * called after the table's arrays are set or changed, and only on a term that passed validation.
 * A harmonic: caches the phase's sine and cosine (optional: an unprepared or since changed phase
 * costs two more trigonometric calls per evaluation, with the same result). Other kinds are left
 * as they are. Returns SYNC_ERR_ARGUMENT for NULL.
 */
sync_status sync_term_prepare(sync_term *term);

/*
 * Value (N*m), first integral from 0 to t (N*m*s) and second integral from 0 to t (N*m*s^2) of a
 * term at t >= 0 s, in closed form; tables in O(log n). Any output may be NULL.
 */
void sync_term_eval(const sync_term *term, double t, double *value, double *integral1,
                    double *integral2);

/* Number of parameters of a term, as listed for sync_term. */
size_t sync_term_param_count(const sync_term *term);

/*
 * Partial derivatives of the term's first integral from 0 to t with respect to its parameters,
 * in the order listed for sync_term, written to out[0 .. sync_term_param_count - 1]; out must
 * hold that many doubles. Table times are not parameters here.
 */
void sync_term_integral_partials(const sync_term *term, double t, double *out);

/* ---- The synchronizer ------------------------------------------------------------------------ */

/* The system of eqs. (1)-(9). Profiles refer to the caller's terms. */
typedef struct {
    double inertia_sleeve; /* J_v, kg*m^2, > 0 */
    double inertia_ring;   /* J_r, kg*m^2, > 0 */
    double inertia_gear;   /* J_d, kg*m^2, > 0 */
    double omega;          /* initial sleeve speed, rad/s, > 0 */
    double ring_ratio;     /* r1 > 0: initial ring speed r1*omega */
    double gear_step;      /* r > 1 and r > r1: initial gear speed r*omega */
    double angle0_sleeve;  /* rad */
    double angle0_ring;
    double angle0_gear;
    sync_profile vehicle; /* M_v(t), on the sleeve */
    sync_profile drag;    /* M_d(t), on the gear */
    sync_profile control; /* M_F(t), on the sleeve */
} sync_system;

/* ---- Which profile is which ------------------------------------------------------------------ */

typedef enum { SYNC_LOAD_VEHICLE = 0, SYNC_LOAD_DRAG = 1, SYNC_LOAD_CONTROL = 2 } sync_load;

/* The system's profile of a load (vehicle, drag or control); sys must not be NULL. */
const sync_profile *sync_system_profile(const sync_system *sys, sync_load load);

/* Which internal torques (the paper shows they are not unique). */
typedef enum {
    SYNC_SPLIT_CONSTANT = 0,   /* constant M_s, M_r (eqs. 21-22 for any loads); least RMS */
    SYNC_SPLIT_UNIFORM = 1,    /* sleeve and ring speeds ramp linearly */
    SYNC_SPLIT_GEAR_STEADY = 2 /* gear speed stays r*omega: M_r = -M_d */
} sync_split;

typedef struct {
    sync_split split;
    double horizon;       /* s, > 0: latest t_s searched */
    bool has_control_max; /* when set, M_F(t) <= control_max on [0, t_s] is required */
    double control_max;   /* N*m */
} sync_options;

/* ---- Validation ------------------------------------------------------------------------------ */

/* Which field of the input a validation issue is about. */
typedef enum {
    SYNC_FIELD_INERTIA_SLEEVE,
    SYNC_FIELD_INERTIA_RING,
    SYNC_FIELD_INERTIA_GEAR,
    SYNC_FIELD_OMEGA,
    SYNC_FIELD_RING_RATIO,
    SYNC_FIELD_GEAR_STEP,
    SYNC_FIELD_ANGLE0_SLEEVE,
    SYNC_FIELD_ANGLE0_RING,
    SYNC_FIELD_ANGLE0_GEAR,
    SYNC_FIELD_TERM,    /* a term of a profile: see load, term, member, index */
    SYNC_FIELD_PROFILE, /* a whole profile (too many terms) */
    SYNC_FIELD_SPLIT,
    SYNC_FIELD_HORIZON,
    SYNC_FIELD_CONTROL_MAX,
    SYNC_FIELD_TIME_WEIGHT,
    /* sync_actuation (sync_validate_actuation) */
    SYNC_FIELD_LINKAGE_RATIO,
    SYNC_FIELD_LINKAGE_EFFICIENCY,
    SYNC_FIELD_CONE_COUNT,
    SYNC_FIELD_CONE_MEAN_RADIUS,
    SYNC_FIELD_CONE_HALF_ANGLE,
    SYNC_FIELD_CONE_FRICTION,
    SYNC_FIELD_CONE_WIDTH,
    SYNC_FIELD_BLOCKER_CHAMFER_ANGLE,
    SYNC_FIELD_BLOCKER_PITCH_RADIUS,
    SYNC_FIELD_BLOCKER_FRICTION,
    SYNC_FIELD_LIMIT_ENERGY,
    SYNC_FIELD_LIMIT_POWER,
    SYNC_FIELD_LIMIT_PRESSURE,
    /* sync_friction (sync_validate_friction): index is the array element or SIZE_MAX */
    SYNC_FIELD_FRICTION_MU,
    SYNC_FIELD_FRICTION_STATIC,
    SYNC_FIELD_FRICTION_DYNAMIC,
    SYNC_FIELD_FRICTION_STRIBECK_SPEED,
    SYNC_FIELD_FRICTION_EXPONENT,
    SYNC_FIELD_FRICTION_SPEED,       /* the table's speed axis */
    SYNC_FIELD_FRICTION_TEMPERATURE, /* its temperature axis */
    SYNC_FIELD_FRICTION_PRESSURE,    /* its pressure axis */
    SYNC_FIELD_FRICTION_VALUE,       /* its values (index: the flat index, speed fastest) */
    SYNC_FIELD_FRICTION_COEFFICIENT, /* the temperature factor's k_T */
    SYNC_FIELD_FRICTION_REFERENCE,   /* its T_ref */
    /* sync_thermal (sync_validate_thermal) */
    SYNC_FIELD_THERMAL_OIL,
    SYNC_FIELD_THERMAL_INITIAL,
    SYNC_FIELD_THERMAL_RING_MASS,
    SYNC_FIELD_THERMAL_RING_SPECIFIC_HEAT,
    SYNC_FIELD_THERMAL_RING_EFFUSIVITY,
    SYNC_FIELD_THERMAL_GEAR_EFFUSIVITY,
    SYNC_FIELD_THERMAL_SHARE,
    SYNC_FIELD_THERMAL_COOLING_COEFFICIENT,
    SYNC_FIELD_THERMAL_COOLING_AREA,
    SYNC_FIELD_LIMIT_SURFACE_TEMPERATURE
} sync_field;

/* The member of a term an issue is about. */
typedef enum {
    SYNC_MEMBER_NONE,  /* the term as a whole */
    SYNC_MEMBER_VALUE, /* constant value, or table value[index] */
    SYNC_MEMBER_AMPLITUDE,
    SYNC_MEMBER_ANGULAR_FREQUENCY,
    SYNC_MEMBER_PHASE,
    SYNC_MEMBER_COEFFICIENTS, /* index: which coefficient, or SIZE_MAX for the array */
    SYNC_MEMBER_TABLE_T,      /* index: which time, or SIZE_MAX for the array */
    SYNC_MEMBER_TABLE_VALUE_ARRAY
} sync_member;

/* One validation issue: what is wrong (reason) with which field. */
typedef struct {
    sync_field field;
    sync_status reason;
    sync_load load;     /* SYNC_FIELD_TERM, SYNC_FIELD_PROFILE */
    size_t term;        /* SYNC_FIELD_TERM */
    sync_member member; /* SYNC_FIELD_TERM */
    size_t index;       /* SYNC_FIELD_TERM with an array member; SIZE_MAX otherwise */
    double bound;       /* the bound broken, for messages (r1 for GEAR_STEP_LE_RATIO, ...) */
} sync_issue;

/*
 * Checks a system (and options, when not NULL) against eqs. (4)-(6) and the term rules. Writes
 * at most cap issues to out (which may be NULL when cap is 0) and returns how many there are in
 * all, so 0 means valid. Finds every issue, not just the first.
 */
size_t sync_validate(const sync_system *sys, const sync_options *opt, sync_issue *out, size_t cap);

/* ---- Solving a plan -------------------------------------------------------------------------- */

/* Mean, min, max and RMS of one function over [0, t_s]. */
typedef struct {
    double mean, min, max, rms;
} sync_stats;

/* Warnings of a solved plan, as bits of sync_plan.warnings. */
/*
 * Bits 0 and 1 are retired (they flagged negative interface friction work, which the paper's
 * model gives by construction whenever drag > 0: the gear ends at the speed it started with, so
 * the ring must on average drive it; the warning told nobody anything). They are never set.
 */
typedef enum {
    SYNC_WARN_TANGENT_ROOT = 1u << 2,     /* G touches 0 at t_s: Q_c(t_s) ~ 0, no gradient */
    SYNC_WARN_APPROXIMATE = 1u << 3,      /* an extremum or integral hit its work limit */
    SYNC_WARN_CHECK_INCOMPLETE = 1u << 4, /* the speed check hit SYNC_ODE_MAX_STEPS */
    SYNC_WARN_NO_STATIC_ROOT = 1u << 5    /* without harmonics eq. (17) has no root */
} sync_warning;

/* A linear combination c0 + c1 t + c2 t^2 + kF F_k + kV V_k + kD D_k at integration level k. */
typedef struct {
    int level; /* 0: values, 1: first integrals, 2: second integrals */
    double c0, c1, c2;
    double k_control, k_vehicle, k_drag;
} sync_combo;

/* A solved plan. Keeps a pointer to its system, which must outlive it and stay unchanged. */
typedef struct {
    const sync_system *sys;
    sync_split split;
    double t_s;        /* s: smallest root of eq. (17) in (0, horizon] */
    double t_s_static; /* s: the same without harmonic terms (eq. 27), if has_static */
    bool has_static;
    double impulse;     /* omega [J_v (r-1) + J_r (r-r1)], N*m*s */
    double speed_final; /* r omega, rad/s */
    sync_stats torque_sr, torque_rg;
    double comfort_mean, comfort_max; /* Q_c = M_F - M_v - M_d (eqs. 33-34), N*m */
    double comfort_at_ts;             /* Q_c(t_s), N*m */
    /* Work of each internal torque on its interface's slip, J: integral of M_s (w_r - w_s) and
     * M_r (w_g - w_r) over [0, t_s]; > 0 dissipates. The model gives < 0 whenever the interface
     * must on average drive the body beyond it (drag > 0): reported with its sign, as it is. */
    double work_sr, work_rg;
    double peak_power_sr, peak_power_rg; /* max |power| per interface, W */
    double power_min_sr, power_max_sr, power_min_rg, power_max_rg;
    bool has_residual;
    double speed_residual; /* max_i |omega_i(t_s) - r omega| / (r omega), by quadrature of the loads
                              (eqs. 1-3) */
    double control_peak;   /* max M_F on [0, t_s], N*m */
    double control_peak_time;
    unsigned warnings;   /* sync_warning bits */
    sync_combo m_s, m_r; /* the split's internal torques as level-0 combinations */
} sync_plan;

/*
 * Solves eq. (17) for t_s and everything of a plan for a validated system. On SYNC_OK fills
 * *plan, every number of it finite and t_s in [DBL_MIN, horizon]. On SYNC_ERR_NO_ROOT writes the
 * mean net torque (1/horizon) * integral of Q_c over [0, horizon] to *mean_net_torque (when not
 * NULL). On SYNC_ERR_CONTROL_ABOVE_MAX the plan holds t_s and control_peak/control_peak_time.
 * Other errors: SYNC_ERR_WORK_LIMIT, SYNC_ERR_INVALID, SYNC_ERR_RANGE (a result is not finite
 * or t_s underflows; the plan is then not usable).
 */
sync_status sync_plan_solve(const sync_system *sys, const sync_options *opt, sync_plan *plan,
                            double *mean_net_torque);

/*
 * Only t_s (s) of a validated system, the fast path sweeps use; with static_only, harmonic terms
 * are left out (t_s_static). On SYNC_OK t_s is in [DBL_MIN, horizon]. Errors: SYNC_ERR_NO_ROOT,
 * SYNC_ERR_WORK_LIMIT, SYNC_ERR_RANGE (the root underflows), SYNC_ERR_ARGUMENT.
 */
sync_status sync_solve_time(const sync_system *sys, double horizon, bool static_only, double *t_s,
                            double *mean_net_torque);

/*
 * The largest control torque M_F on [0, t_s] (N*m) and where it is (s), by branch and bound to
 * SYNC_EXTREMUM_RTOL; *approx is set when the work limit stopped the search early.
 */
void sync_control_peak(const sync_system *sys, double t_s, double *peak, double *at, bool *approx);
/* The least control torque on [0, t_s] and where, the same way. */
void sync_control_least(const sync_system *sys, double t_s, double *least, double *at,
                        bool *approx);

/* What sync_plan_value evaluates (eqs. 12-13 and the internal torques). */
typedef enum {
    SYNC_Q_ANGLE_SLEEVE,
    SYNC_Q_ANGLE_RING,
    SYNC_Q_ANGLE_GEAR,
    SYNC_Q_SPEED_SLEEVE,
    SYNC_Q_SPEED_RING,
    SYNC_Q_SPEED_GEAR,
    SYNC_Q_TORQUE_SR,
    SYNC_Q_TORQUE_RG,
    SYNC_Q_COMFORT, /* Q_c */
    SYNC_Q_SLIP_SR, /* omega_r - omega_s */
    SYNC_Q_SLIP_RG  /* omega_g - omega_r */
} sync_quantity;

/* The linear combination that gives a quantity of a solved plan. */
sync_combo sync_plan_combo(const sync_plan *plan, sync_quantity q);

/* Value of a combination at t (s) for a system: O(terms), tables O(log n). */
double sync_combo_eval(const sync_system *sys, const sync_combo *combo, double t);

/* The three load profiles' levels at n instants t[i] (s): loads[9*i + 3*p + level] with p = 0
 * control, 1 vehicle, 2 drag and level 0 value (N*m), 1 its integral from 0 (N*m*s), 2 the double
 * integral (N*m*s^2). Each term is evaluated once per instant, so a trajectory of many columns
 * costs one evaluation of the loads per instant; the caller owns t and loads (9 n doubles). */
void sync_loads_sample(const sync_system *sys, const double *t, size_t n, double *loads);

/* A combination's value at t (s) from the loads sync_loads_sample gave at t: a few flops, inline
 * because a trajectory calls it for every column at every instant. sync_combo_eval's result,
 * except that a harmonic term's value (level 0) may differ from it in the last bit. */
static inline double sync_combo_from_loads(const sync_combo *c, double t, const double loads[9]) {
    double v = c->c0 + t * (c->c1 + t * c->c2);
    if (c->k_control != 0.0) {
        v += c->k_control * loads[c->level];
    }
    if (c->k_vehicle != 0.0) {
        v += c->k_vehicle * loads[3 + c->level];
    }
    if (c->k_drag != 0.0) {
        v += c->k_drag * loads[6 + c->level];
    }
    return v;
}

/* A quantity of a solved plan at t (s); units as the quantity (rad, rad/s, N*m). */
double sync_plan_value(const sync_plan *plan, sync_quantity q, double t);

/* ---- Sensitivities --------------------------------------------------------------------------- */

/* dt_s/dp for the synchronizer's own parameters (s per unit of p). */
typedef struct {
    double inertia_sleeve, inertia_ring, omega, ring_ratio, gear_step;
} sync_gradient_base;

/*
 * The gradient of t_s by implicit differentiation of eq. (17): dt_s/dp = -(dG/dp) / Q_c(t_s).
 * Returns SYNC_ERR_TANGENT_ROOT when the plan has a touching root (Q_c(t_s) ~ 0: no derivative),
 * SYNC_ERR_RANGE when a derivative overflows, SYNC_ERR_ARGUMENT for NULL. t_s does not depend on
 * J_d, the initial angles or the split.
 */
sync_status sync_plan_gradient_base(const sync_plan *plan, sync_gradient_base *out);

/*
 * dt_s/dp for each parameter of term index `term` of profile `load`, written to
 * out[0 .. sync_term_param_count - 1]. Same errors as sync_plan_gradient_base (SYNC_ERR_ARGUMENT
 * also for a term index out of range).
 */
sync_status sync_plan_gradient_term(const sync_plan *plan, sync_load load, size_t term,
                                    double *out);

/* ---- Time-comfort Pareto optimum (section 4.2) ----------------------------------------------- */

typedef struct {
    double load;          /* M_v0 + M_d0, N*m: the open lower end of U_F (eq. 23) */
    double control_max;   /* M_F^max, N*m */
    double impulse;       /* N*m*s */
    double t_s_min;       /* eq. (24), s */
    double paper_control; /* eq. (36) as printed, N*m */
    double paper_t_s, paper_comfort;
    bool paper_admissible;  /* paper_control in U_F */
    double time_weight;     /* w in (0, 1) */
    double optimum_control; /* minimiser of w t_s/t_s_min + (1-w) Q_c/M_F^max over U_F */
    double optimum_t_s, optimum_comfort;
    bool on_bound; /* the unconstrained minimiser was clamped to control_max */
} sync_pareto;

/*
 * Solves the Pareto problem for a system whose vehicle and drag profiles are constant (sums of
 * constant terms); the control profile is ignored. control_max must be > 0 and > M_v0 + M_d0.
 * Returns SYNC_ERR_INVALID for a system or weight that does not pass sync_validate_pareto, and
 * SYNC_ERR_RANGE when a result is not finite or a time underflows.
 */
sync_status sync_pareto_solve(const sync_system *sys, double control_max, double time_weight,
                              sync_pareto *out);

/* Like sync_validate, for the Pareto problem (the control profile is not checked). */
size_t sync_validate_pareto(const sync_system *sys, double control_max, double time_weight,
                            sync_issue *out, size_t cap);

/*
 * Point k (0-based) of a front of `points` controls evenly spaced over U_F without its open end:
 * control = load + (control_max - load) (k+1)/points, with its t_s (eq. 20) and Q_c (eq. 34).
 */
void sync_pareto_front_point(const sync_pareto *pareto, size_t k, size_t points, double *control,
                             double *t_s, double *comfort);

#endif
