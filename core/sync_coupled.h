/* sync_coupled.h - the coupled model: friction laws, cone temperatures, the cone phase by CVODE. */
#ifndef SYNC_COUPLED_H
#define SYNC_COUPLED_H

#include "sync_design.h"
#include "sync_study.h"

/*
 * The coupled model ("dynamics": "coupled"): the cone's torque is the friction of the cone, so it
 * depends on the state, and the internal torques are no longer free. During blocking the ring is
 * held at its index position and turns with the sleeve; the cone is the ring-gear interface:
 *
 *     J_1 w_1' = M_c - M_v(t)        J_1 = J_v + J_r, w_1(0) = omega       (sleeve and ring)
 *     J_3 w_3' = -M_c - M_d(t)       J_3 = J_d,       w_3(0) = r omega     (gear)
 *     M_c = n mu(v, T_s, p) F_a(t)^+ R_m / sin(alpha),   F_a = shift_force * ratio * efficiency
 *     v = R_m |w_3 - w_1| (m/s),     p = F_a^+ / (sin(alpha) 2 pi R_m b) (Pa)
 *
 * F_a^+ = max(F_a, 0): where the axial force is <= 0 the cone is open (M_c = 0; the cone cannot
 * pull). The ring ratio r1 plays no part (the ring is indexed). t_s is the first t > 0 at which
 * the slip w_3 - w_1 reaches zero; the final speed is what the dynamics give. The cone's heat is
 * P = M_c (w_3 - w_1) >= 0, W = integral of P; a share gamma of it goes to the ring:
 *
 *     m c T_b' = gamma P - h A_h (T_b - T_oil)                        (bulk ring temperature)
 *     T_s = T_b + 1/(e_r sqrt(pi)) integral_0^t q(tau)/sqrt(t - tau) dtau,  q = gamma P / A
 *
 * with A = n 2 pi R_m b and e = sqrt(k rho c) the effusivities (Duhamel's integral: the flash
 * temperature of a semi-infinite body). The kernel 1/sqrt(u) is a sum of SYNC_FLASH_TERMS
 * exponentials (sync_flash_kernel.h, fitted by core/gen_flash_kernel.py), each an ODE state
 * z_j' = -lambda_j z_j + w_j q / (e_r sqrt(pi)), T_s = T_b + sum z_j. Its step response is within
 * SYNC_FLASH_KERNEL_ERROR (relative) of 2 sqrt(t) on [SYNC_FLASH_T_MIN s, s] for the kernel span
 * s; by parts, for a flux of total variation V (q(0) included) the surface temperature's error
 * at t <= s is at most (2 sqrt(t) V SYNC_FLASH_KERNEL_ERROR + (4/3) (SYNC_FLASH_T_MIN s)^(3/2)
 * max|q'|) / (e_r sqrt(pi)): about 1e-6 of the flash rise for shifts of milliseconds and more.
 *
 * Units are SI, temperatures in degrees Celsius (differences in K).
 *
 * The integrator is SUNDIALS CVODES 6.4 (BDF or Adams, root finding for the events, forward
 * sensitivities for gradients); its Newton systems are solved by a linear solver of this model's
 * own, in O(n) (the exact Jacobian is diagonal plus two rank-one terms: sync_coupled_solver.c).
 * Contract of every function here, as the rest of the core, except for allocation:
 * - No I/O (CVODE's error handler is replaced by one that prints nothing), no globals (a
 *   SUNContext per call), no aborts; reentrant: any thread may call any function at any time,
 *   provided no two threads write the same object. The caller's objects are only read.
 * - Allocation happens only inside sync_coupled_phase, sync_coupled_solve, sync_coupled_gradient
 *   and sync_coupled_inverse (CVODE's memory, vectors, the dense output of a step history), and
 *   all of it is freed before they return, whatever the result; SYNC_ERR_NO_MEMORY when it fails.
 * - Work is bounded: at most SYNC_COUPLED_MAX_STEPS integrator steps per shift (then
 *   SYNC_ERR_WORK_LIMIT), SYNC_REPEAT_MAX shifts, SYNC_COUPLED_MAX_PARAMS gradient parameters.
 *
 * Tolerances: relative SYNC_COUPLED_RTOL on every state; absolute SYNC_COUPLED_ATOL_SPEED times
 * the initial gear speed on the speeds and SYNC_COUPLED_ATOL_TEMPERATURE (K) on the bulk and each
 * flash state. BDF (orders 1-5) with a thermal model (its fast exponentials are stiff), Adams-
 * Moulton (1-12) without; CVODE begins again at every kink of the right side (a knot of a table
 * of the loads or the force, the cone opening, a knot of the friction table crossed when it has
 * at most 16 interior knots). Measured against SciPy (tests/scipy/coupled_check.py): t_s within a
 * few 1e-7 relative (3.4e-7 at most over 16 random cases), the heat within 7e-7 relative, the
 * peak surface temperature within 1e-4 K. The angles, the heat and the force's integral are
 * integrals of the flow over its accepted points (quintic Hermite pieces for the speeds from
 * their first and second derivatives, cubic for the temperatures; 5-point Gauss-Legendre), not
 * states of the integrator; a trajectory's instants are the same pieces.
 *
 * What is guaranteed about "first": t_s is the first zero of the slip s = w_3 - w_1 that the
 * integrator resolves: a sign change of s (CVODE's root finding, located to about 1e-14 of t), or
 * a touch: a local minimum of s (a root of s', found the same way) no higher than
 * SYNC_COUPLED_TOUCH times the slip's absolute tolerance counts as lock-up too (lock_touch). A
 * zero can only be passed unseen if s or s' changed sign twice within one integrator step; steps
 * are at most an eighth of the fastest harmonic period of the loads and the force, and error
 * control keeps them short where the slip turns.
 */

#define SYNC_FLASH_TERMS 25   /* exponentials of the flash kernel (sync_flash_kernel.h) */
#define SYNC_FLASH_T_MIN 1e-7 /* its fit holds on [SYNC_FLASH_T_MIN s, s] of its span s */

/* ---- Tolerances ------------------------------------------------------------------------------ */

#define SYNC_COUPLED_RTOL             1e-9   /* relative, every state */
#define SYNC_COUPLED_ATOL_SPEED       1e-12  /* absolute on w_1, w_3, times r omega */
#define SYNC_COUPLED_ATOL_TEMPERATURE 1e-5   /* absolute on T_b and each flash state, K */
#define SYNC_COUPLED_TOUCH            10.0   /* a slip minimum below this many tolerances locks */
#define SYNC_FLASH_KERNEL_ERROR       1.4e-6 /* the kernel fit's bound (see above) */
#define SYNC_FLASH_SPAN               4.0    /* s: the kernel span the plan solver starts with */

/* ---- Friction laws (sync_friction.c) --------------------------------------------------------- */

typedef enum {
    SYNC_FRICTION_CONSTANT = 0, /* mu */
    SYNC_FRICTION_STRIBECK = 1, /* mu_d + (mu_s - mu_d) exp(-(v/v_s)^delta) */
    SYNC_FRICTION_TABLE = 2     /* multilinear over speed, optionally temperature and pressure */
} sync_friction_law;

/*
 * A cone's friction coefficient. Tables refer to the caller's arrays, which must outlive the
 * law: value[(i_p * n_temperature + i_T) * n_speed + i_v] (speed fastest), axes strictly
 * increasing; n_temperature or n_pressure 0 leaves that axis out. Outside an axis's range the
 * value is held at its end (clamped). The temperature factor multiplies any law:
 * mu * max(0, 1 + k_T (T - T_ref)).
 */
typedef struct {
    sync_friction_law law;
    double mu;             /* constant: > 0 */
    double mu_static;      /* constant and stribeck: at rest (> 0), the hold check's */
    double mu_dynamic;     /* stribeck: > 0 */
    double stribeck_speed; /* stribeck: v_s > 0, m/s */
    double exponent;       /* stribeck: delta > 0 */
    const double *speed, *temperature, *pressure, *value; /* table: m/s, degC, Pa, 1 */
    size_t n_speed, n_temperature, n_pressure, n_value;
    bool has_temperature_factor;
    double temperature_coefficient; /* k_T, 1/K */
    double reference_temperature;   /* T_ref, degC */
} sync_friction;

/* Where a table lookup was held at an end of its range, as bits. */
typedef enum {
    SYNC_CLAMP_SPEED_LOW = 1u << 0,
    SYNC_CLAMP_SPEED_HIGH = 1u << 1,
    SYNC_CLAMP_TEMPERATURE_LOW = 1u << 2,
    SYNC_CLAMP_TEMPERATURE_HIGH = 1u << 3,
    SYNC_CLAMP_PRESSURE_LOW = 1u << 4,
    SYNC_CLAMP_PRESSURE_HIGH = 1u << 5,
    SYNC_CLAMP_FACTOR = 1u << 6 /* 1 + k_T (T - T_ref) <= 0: held at 0 */
} sync_clamp;

/* mu and its partial derivatives at one point; clamped: the sync_clamp bits of that lookup. */
typedef struct {
    double mu, d_speed, d_temperature, d_pressure; /* 1, s/m, 1/K, 1/Pa */
    unsigned clamped;
} sync_mu;

/* mu at speed v >= 0 (m/s), temperature T (degC) and pressure p (Pa) of a validated law; O(log n)
 * for tables. Partials are zero along a clamped axis and one-sided at a table knot. */
sync_mu sync_friction_eval(const sync_friction *f, double v, double T, double p);
/* mu at rest (v = 0): mu_static for constant and Stribeck laws, the table at v = 0. */
double sync_friction_static(const sync_friction *f, double T, double p);
/* Whether mu depends on the temperature (a table with a temperature axis, or the factor). */
bool sync_friction_uses_temperature(const sync_friction *f);
/* Whether mu changes at all with v, T or p. */
bool sync_friction_is_constant(const sync_friction *f);
/* Checks a law (fields SYNC_FIELD_FRICTION_*, index = the array element or SIZE_MAX); returns
 * how many issues there are in all, as sync_validate. */
size_t sync_validate_friction(const sync_friction *f, sync_issue *out, size_t cap);

/* ---- The thermal model (sync_flash.c) -------------------------------------------------------- */

typedef struct {
    double oil_temperature;     /* T_oil, degC */
    double initial_temperature; /* T_b at the start of the first shift, degC */
    double ring_mass;           /* m, kg, > 0 */
    double ring_specific_heat;  /* c, J/(kg K), > 0 */
    double ring_effusivity;     /* e_r of the ring's friction surface, W s^0.5/(m^2 K), > 0 */
    bool has_share;             /* gamma given; else gamma = e_r / (e_r + e_g) */
    double share;               /* gamma in [0, 1] */
    double gear_effusivity;     /* e_g > 0 when !has_share */
    double cooling_coefficient; /* h, W/(m^2 K), >= 0 */
    double cooling_area;        /* A_h, m^2, >= 0 */
} sync_thermal;

/* gamma: the share of the cone's heat that goes to the ring. */
double sync_thermal_share(const sync_thermal *th);
/* Fields SYNC_FIELD_THERMAL_*; as sync_validate. */
size_t sync_validate_thermal(const sync_thermal *th, sync_issue *out, size_t cap);

/* ---- The coupled synchronizer ---------------------------------------------------------------- */

/*
 * A coupled model: every object is the caller's and only read. sys gives the inertias (J_1 =
 * J_v + J_r, J_3 = J_d), omega, r, the initial angles and the vehicle and drag profiles (its
 * control profile is not used); act the linkage, the cones' geometry (count, mean radius, half
 * angle, width: needed with a thermal model or a pressure axis) and the limits; shift_force the
 * shift force profile (N). thermal NULL: no temperatures (then mu must not depend on T).
 * budget (NULL: none) is the caller's say over a long integration: it is asked every
 * SYNC_COUPLED_BUDGET_STEPS integrator steps of every phase (sensitivities included), and when it
 * says stop the phase ends with SYNC_ERR_STOPPED.
 */
typedef struct {
    const sync_system *sys;
    const sync_actuation *act;
    const sync_profile *shift_force;
    const sync_friction *friction;
    const sync_thermal *thermal;
    const sync_budget *budget;
} sync_coupled;

/* What the coupled model adds to the paper's checks (sync_validate of sys with the shift force
 * as its control, sync_validate_actuation): the friction law, the thermal model, and what they
 * need of each other and of the cones (a law that depends on T needs a thermal model; a thermal
 * model or a pressure axis needs the cones' width). As sync_validate. */
size_t sync_validate_coupled(const sync_coupled *m, sync_issue *out, size_t cap);
/* Whether the whole model is valid: sync_validate, sync_validate_actuation and the above. */
bool sync_coupled_valid(const sync_coupled *m);

/* The state of the coupled phase at one instant. */
typedef struct {
    double omega_1, omega_3;        /* rad/s */
    double angle_1, angle_3;        /* rad */
    double work;                    /* J: the cone's heat so far */
    double bulk_temperature;        /* degC */
    double flash_span;              /* s: the span of the flash kernel, > 0 */
    double flash[SYNC_FLASH_TERMS]; /* K: the Duhamel memory; T_s = T_b + sum */
} sync_coupled_state;

/* The model's state at the start of a shift: omega, r omega, the initial angles (ring with the
 * sleeve), no heat, T_b = initial_temperature (or T_oil without a thermal model), no flash. */
void sync_coupled_initial_state(const sync_coupled *m, double flash_span, sync_coupled_state *s);
/* T_s of a state, degC. */
double sync_coupled_surface_temperature(const sync_coupled_state *s);

/* Columns of a trajectory row. */
enum {
    SYNC_COL_T,           /* s */
    SYNC_COL_ANGLE_1,     /* sleeve (and ring), rad */
    SYNC_COL_ANGLE_3,     /* gear, rad */
    SYNC_COL_OMEGA_1,     /* rad/s */
    SYNC_COL_OMEGA_3,     /* rad/s */
    SYNC_COL_SLIP,        /* w_3 - w_1, rad/s */
    SYNC_COL_MU,          /* 1 */
    SYNC_COL_CONE_TORQUE, /* M_c = M_r (ring_gear), N*m */
    SYNC_COL_TORQUE_SR,   /* M_s = M_c - J_r w_1' (sleeve_ring), N*m */
    SYNC_COL_POWER,       /* P, W */
    SYNC_COL_BULK,        /* T_b, degC */
    SYNC_COL_SURFACE,     /* T_s, degC */
    SYNC_COLUMNS
};

/* A stop of the integration other than lock-up and t_end: the first sign change of event(ctx, t,
 * state) (state as sync_coupled_state, flash included). */
typedef double (*sync_coupled_event_fn)(void *ctx, double t, const sync_coupled_state *s);

typedef struct {
    bool stop_at_lock;           /* stop at the slip's first zero (crossing or touch) */
    sync_coupled_event_fn event; /* optional */
    void *event_ctx;
    size_t samples;     /* trajectory rows, evenly spaced over [t0, t_stop], ends in */
    double *trajectory; /* caller's, samples * SYNC_COLUMNS doubles, or NULL */
} sync_phase_options;

typedef enum {
    SYNC_PHASE_T_END = 0, /* reached t_end */
    SYNC_PHASE_CROSSING,  /* the slip crossed zero */
    SYNC_PHASE_TOUCH,     /* the slip touched zero (a minimum within the tolerance) */
    SYNC_PHASE_EVENT      /* the caller's event */
} sync_phase_end;

/* What a phase saw over [t0, t_stop]. */
typedef struct {
    double t_stop; /* s */
    sync_phase_end end;
    double slip_rate;                         /* s' at t_stop, rad/s^2 */
    double power_peak, power_peak_time;       /* max of P, W, s */
    double mu_min, mu_max, mu_start, mu_stop; /* mu along the way */
    double surface_peak, surface_peak_time;   /* max of T_s, degC, s */
    double surface_min;                       /* min of T_s, degC */
    double speed_max;                         /* max of v, m/s */
    double energy_loads;   /* J: integral of M_v w_1 + M_d w_3 (the energy check's) */
    double force_integral; /* N*s: integral of F_a^+ */
    double torque_max;     /* max of M_c, N*m */
    bool cone_open;        /* F_a <= 0 somewhere: the cone was open there */
    unsigned clamped;      /* sync_clamp bits of the friction along the accepted steps */
    long steps;            /* integrator steps */
} sync_phase_result;

/*
 * Integrates the coupled equations from state s0 at t0 (s) to the first of: lock-up (when
 * opt->stop_at_lock), the caller's event, t_end (s, > t0). Writes the state at t_stop to *s1 and
 * what the phase saw to *out, and when opt->trajectory is not NULL its rows. Errors:
 * SYNC_ERR_ARGUMENT, SYNC_ERR_INVALID (the model does not validate), SYNC_ERR_WORK_LIMIT (more
 * than SYNC_COUPLED_MAX_STEPS steps), SYNC_ERR_RANGE (the integrator failed: a state overflowed
 * or the step size underflowed), SYNC_ERR_NO_MEMORY, SYNC_ERR_STOPPED (m->budget said stop).
 */
sync_status sync_coupled_phase(const sync_coupled *m, double t0, const sync_coupled_state *s0,
                               double t_end, const sync_phase_options *opt, sync_coupled_state *s1,
                               sync_phase_result *out);

/* ---- A coupled plan, repeated shifts (sync_coupled_plan.c) ----------------------------------- */

typedef struct {
    double horizon;     /* s: latest t_s of each shift */
    size_t samples;     /* trajectory rows of the first shift (0: none) */
    double *trajectory; /* caller's, samples * SYNC_COLUMNS doubles, or NULL */
    size_t repeat;      /* shifts in all, 1 .. SYNC_REPEAT_MAX (0 counts as 1) */
    double interval;    /* s >= 0: from one shift's t_s to the next shift's start */
} sync_coupled_options;

/* One shift of a repeated sequence. */
typedef struct {
    double t_s, work;            /* s, J */
    double bulk_start, bulk_end; /* T_b at its start and at its t_s, degC */
    double surface_peak, surface_peak_time;
    bool holds;
} sync_coupled_shift;

/* Warnings of a coupled plan, as bits of sync_coupled_plan.warnings. */
typedef enum {
    SYNC_COUPLED_WARN_TOUCH = 1u << 0,       /* lock-up by a touch: t_s has no derivative */
    SYNC_COUPLED_WARN_SLIPS_AFTER = 1u << 1, /* the cone cannot hold the speeds together */
    SYNC_COUPLED_WARN_CLAMPED = 1u << 2,     /* a friction table was held at its range's end */
    SYNC_COUPLED_WARN_CONE_OPEN = 1u << 3,   /* F_a <= 0 somewhere before t_s */
    SYNC_COUPLED_WARN_FACTOR = 1u << 4,      /* the temperature factor reached 0 */
    SYNC_COUPLED_WARN_SPAN = 1u << 5         /* t_s outran the flash kernel: solved again */
} sync_coupled_warning;

/* A solved coupled plan: the first shift, and the sequence when repeated. */
typedef struct {
    double t_s;                         /* s */
    bool touch;                         /* lock-up by a touch rather than a crossing */
    double speed_final;                 /* w_1(t_s) = w_3(t_s), rad/s */
    double slip_rate;                   /* s'(t_s), rad/s^2 (0 at a touch) */
    double slip_end;                    /* s at t_s (~0), or at the horizon for SYNC_ERR_NO_ROOT */
    double work;                        /* W, J */
    double share;                       /* gamma (1 without a thermal model) */
    double cone_torque_mean;            /* (1/t_s) integral of M_c, N*m */
    double cone_torque_max;             /* N*m */
    double force_mean, force_max;       /* F_a^+ over [0, t_s], N */
    double power_peak, power_peak_time; /* W, s */
    double mu_min, mu_max, mu_start, mu_sync;
    double hold_torque;   /* (J_3 M_v - J_1 M_d)/(J_1 + J_3) at t_s, N*m: what keeps one speed */
    double hold_capacity; /* n mu_static F_a^+ R_m / sin(alpha) at t_s, N*m */
    bool holds;           /* |hold_torque| <= hold_capacity */
    double speed_max;     /* max sliding speed v, m/s */
    double pressure_min, pressure_max; /* of p over [0, t_s], Pa (0 without a width) */
    double surface_min, surface_peak, surface_peak_time; /* T_s, degC, s */
    double bulk_start, bulk_end;                         /* T_b, degC */
    double momentum_residual;  /* |w(t_s) - (J_1 w + J_3 r w - V_1 - D_1)/(J_1 + J_3)| / (r w) */
    double energy_residual;    /* |KE(0) - KE(t_s) - E_loads - W| / KE(0) */
    double flash_span;         /* s: the kernel span used */
    unsigned clamped;          /* sync_clamp bits over every shift */
    size_t shifts;             /* shifts solved */
    double surface_peak_all;   /* the largest peak of every shift, degC */
    size_t surface_peak_shift; /* which (0-based) */
    bool holds_all;
    long steps;        /* integrator steps in all */
    unsigned warnings; /* sync_coupled_warning bits */
} sync_coupled_plan;

/*
 * Solves a validated coupled model: each shift from the initial state (the bulk temperature
 * carried from the shift before, cooled over the interval: T_oil + (T_b - T_oil)
 * exp(-h A_h interval / (m c)); the flash of a shift is taken to have spread into the ring by the
 * next), to lock-up within the horizon. shifts: the caller's array of opt->repeat entries (or
 * NULL). The flash kernel spans SYNC_FLASH_SPAN; a shift that outlasts it is solved
 * again with the span 2 t_s (warning SYNC_COUPLED_WARN_SPAN). Errors: those of
 * sync_coupled_phase, SYNC_ERR_NO_ROOT (a shift does not lock within the horizon: plan->t_s is
 * then the horizon and plan->slip_end the slip there, rad/s).
 */
sync_status sync_coupled_solve(const sync_coupled *m, const sync_coupled_options *opt,
                               sync_coupled_plan *plan, sync_coupled_shift *shifts);

/*
 * The design figures of a solved coupled plan in the paper's model's terms (control = the cone's
 * torque M_c; friction work, area, energy and power per area, pressure from F_a^+, the limits,
 * the surface temperature limit against the hottest shift, and the blocking safety
 * min mu (n R_m / sin alpha) / (R_b (1 - mu_b tan beta) / (mu_b + tan beta))). Errors:
 * SYNC_ERR_ARGUMENT, SYNC_ERR_RANGE.
 */
sync_status sync_coupled_design(const sync_coupled *m, const sync_coupled_plan *p,
                                sync_design *out);

/* Only t_s of the first shift (s): what sweeps and inverse steps need. Errors as
 * sync_coupled_solve. */
sync_status sync_coupled_time(const sync_coupled *m, double horizon, double *t_s);

/*
 * dt_s/dp of the first shift for n parameters, each given by the address of a double inside
 * the model's own objects: a member of *sys, *act, *friction or *thermal, or a parameter of a
 * term of sys->vehicle, sys->drag or *shift_force (not a table's values or times). Forward
 * sensitivity analysis (CVODES, staggered, difference-quotient sensitivity right-hand sides,
 * error control on the sensitivities), then implicit differentiation at the event:
 * dt_s/dp = -(ds/dp)(t_s) / s'(t_s), s the slip. out[i] for params[i]. Errors: those of
 * sync_coupled_solve; SYNC_ERR_TANGENT_ROOT at a touch (s' = 0: no derivative); SYNC_ERR_ARGUMENT
 * for an address outside the model or more than SYNC_COUPLED_MAX_PARAMS.
 */
sync_status sync_coupled_gradient(const sync_coupled *m, double horizon, double *const *params,
                                  size_t n, double *out);

/*
 * The least scale k of the shift force for which t_s(k) <= target (s), by bisection on that
 * predicate, each step a coupled solve over the horizon (s); the model's budget is asked before
 * each and within each (SYNC_ERR_STOPPED). With
 * has_cap, k_max = cap_force (N) / max of the axial force over [0, target] bounds it
 * (SYNC_ERR_TARGET_UNREACHABLE beyond; t_s_at_max is then t_s at k_max within horizon, when it
 * synchronizes). The least k is found when t_s falls as k grows (the cone's torque grows with the
 * force; a law whose mu falls faster than 1/F with pressure or heat can break that, and then k is
 * one scale at which the predicate changes). Fills the fields of sync_inverse it shares with the
 * paper's model (scale, t_s, reached_early, has_max, scale_max, control_min for a negative force).
 */
sync_status sync_coupled_inverse(const sync_coupled *m, double target, double horizon, bool has_cap,
                                 double cap_force, sync_inverse *out);

#endif
