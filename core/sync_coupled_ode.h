/* sync_coupled_ode.h - the coupled phase's model and integration, private to the core's files. */
#ifndef SYNC_COUPLED_ODE_H
#define SYNC_COUPLED_ODE_H

#include "sync_internal.h"

#include <nvector/nvector_serial.h>
#include <sundials/sundials_linearsolver.h>

/*
 * sync_coupled_phase with forward sensitivities: params (np addresses inside the model's objects,
 * as sync_coupled_gradient takes them) and, when np > 0, ds_dp[np] gets the derivative of the
 * slip w_3 - w_1 at t_stop with respect to each (the initial state's own dependence included:
 * s0 must be sync_coupled_initial_state's). Everything else as sync_coupled_phase.
 */
sync_status sync_coupled_run(const sync_coupled *m, double t0, const sync_coupled_state *s0,
                             double t_end, const sync_phase_options *opt, sync_coupled_state *s1,
                             sync_phase_result *out, double *const *params, size_t np,
                             double *ds_dp);

/* The kernel's rates (1/s) and weights (1/sqrt(s)) for a span (s). */
void sync_flash_kernel(double span, double *rate, double *weight);

/* The value's rate of change dp/dt of a profile at t (N*m/s, or the profile's unit per s); a
 * table's slope is the segment's to the right of t (0 outside the table). */
double sync_profile_rate(const sync_profile *p, double t);

/* The axial force on the cones at t (N): shift_force * ratio * efficiency, before clamping. */
double sync_coupled_axial_force(const sync_coupled *m, double t);

/* ---- The model as the integrator sees it (sync_coupled_model.c) ------------------------------ */

/* States: the speeds, the bulk temperature and the flash (Y_Z + j, with a thermal model). The
 * integrals of the flow (angles, heat, the loads' work, the force's) come from the steps'
 * polynomials afterwards (sync_history_integrals), indexed by Q_*. */
enum { Y_W1, Y_W3, Y_TB, Y_Z };
enum { Q_A1, Q_A3, Q_WORK, Q_LOADS, Q_FORCE, NQ };

/* Root functions, in the order they are set up (only those that apply). */
typedef enum {
    R_SLIP,         /* s = w_3 - w_1, falling: a crossing */
    R_SLIP_RATE,    /* s': its minima (touch) and maxima */
    R_POWER_RATE,   /* P': the peak power */
    R_TORQUE_RATE,  /* M_c': the peak cone torque */
    R_MU_RATE,      /* mu': its extremes */
    R_SURFACE_RATE, /* T_s': the peak surface temperature */
    R_FORCE,        /* F_a: the cone opening */
    R_EVENT,        /* the caller's */
    R_KNOT,         /* v, T_s or p at a knot of the friction table: a kink, restarted at */
    R_KINDS
} root_kind;

#define ODE_MAX_KNOT_ROOTS 16 /* table knots watched (more: error control alone) */
#define ODE_MAX_ROOTS      (R_KINDS + ODE_MAX_KNOT_ROOTS)

typedef struct {
    double fa, fplus, mv, md, slip, ts, v, pressure, k, mc, power;
    sync_mu mu;
    double d_w1, d_w3, d_slip; /* time derivatives */
} ode_point;

typedef struct {
    sync_system sys;
    sync_actuation act;
    sync_friction fr;
    sync_thermal th;
    sync_term *terms; /* vehicle, drag and force terms (heap) */
    sync_profile vehicle, drag, force;
    bool thermal;
    size_t nz, iq, ny; /* flash states; the flow's states (iq = ny) */
    /* derived by derive() */
    double j1, j3, jr, scale, cone, radius, face, area, share, mc, ha, cf, toil;
    double rate[SYNC_FLASH_TERMS], weight[SYNC_FLASH_TERMS], span;
    /* sensitivities: slots in the copy and the parameter vector CVODES perturbs */
    double *slot[SYNC_COUPLED_MAX_PARAMS];
    realtype p[SYNC_COUPLED_MAX_PARAMS];
    size_t np;
    /* roots: their kinds, and for R_KNOT the axis (0 speed, 1 temperature, 2 pressure) and knot */
    root_kind roots[ODE_MAX_ROOTS];
    int knot_axis[ODE_MAX_ROOTS];
    double knot[ODE_MAX_ROOTS];
    int nroots;
    const sync_phase_options *opt;
    int failed; /* a callback met a non-finite number */
    /* the last point evaluated (CVODE asks for the same one of the right side and then of the
     * linear solver): reused while no parameter is perturbed */
    bool cached;
    double cache_at[4];
    ode_point cache;
} ode_ctx;

/* The private copy of the model (its terms on the heap: free c->terms), flash kernel of span. */
sync_status sync_ode_copy(ode_ctx *c, const sync_coupled *m, double span);
/* Where an address of the caller's model lies in the copy (NULL: outside it). */
double *sync_ode_slot(ode_ctx *c, const sync_coupled *m, double *addr);
/* Writes the parameters CVODES perturbs into their slots and derives again (when there are any). */
void sync_ode_unpack(ode_ctx *c);

/* Loads, force, friction, torques and the speeds' rates at (t, w_1, w_3, T_s). */
void sync_ode_point(const ode_ctx *c, double t, double w1, double w3, double ts, ode_point *pt);
/* T_s of a state vector (0 without a thermal model). */
double sync_ode_surface(const ode_ctx *c, const double *y);

typedef struct {
    ode_point pt;
    double d_ts, d_mu, d_mc, d_power, fa_rate;
} ode_rates;

/* The point and the time derivatives of T_s, mu and P along the flow at (t, y). */
void sync_ode_rates(const ode_ctx *c, double t, const double *y, ode_rates *r);

/* The Jacobian of the right side at (t, y) is J = diag(d) + u1 a1^T + u2 a2^T, each c->ny long:
 * a1 = grad M_c, a2 = grad P = s grad M_c + M_c grad s; u1 = (1/J_1, -1/J_3) on the speeds, u2
 * = (gamma/(m c), c_f w_j) on the temperatures; d = (0, 0, -h A_h/(m c), -lambda_j). grad M_c is
 * (dM_c/dw_1, dM_c/dw_3) on the speeds and dM_c/dT_s on every temperature state (T_s is their
 * sum): the numbers that vary, here. */
typedef struct {
    double dmc_dw1, dmc_dw3, dmc_dt; /* N*m s/rad, N*m s/rad, N*m/K */
    double slip, mc;                 /* s (rad/s) and M_c (N*m) at the point */
} ode_gradient;

/* grad M_c, s and M_c at (t, y). */
void sync_ode_gradient(const ode_ctx *c, double t, const double *y, ode_gradient *g);
/* The Jacobian's constant parts: d and u2 (c->ny each). */
void sync_ode_jacobian_constant(const ode_ctx *c, double *d, double *u2);

/* CVODE's callbacks: the right side and the root functions. */
int sync_ode_rhs(realtype t, N_Vector y, N_Vector ydot, void *data);
int sync_ode_roots(realtype t, N_Vector y, realtype *g, void *data);

/* The state of the phase from the flow's states y and the integrals q[NQ] from its start s0. */
void sync_ode_state(const ode_ctx *c, const double *y, const double *q,
                    const sync_coupled_state *s0, sync_coupled_state *s);

/* ---- The accepted points (sync_coupled_history.c) ---------------------------------------------
 */

#define ODE_HISTORY_COMPONENTS 4 /* w_1, w_3, T_b, T_s */

typedef struct {
    double t;
    double y[ODE_HISTORY_COMPONENTS], dy[ODE_HISTORY_COMPONENTS]; /* values and time derivatives */
    double ddy[2]; /* the speeds' second derivatives: their pieces are quintic */
} ode_history_point;

typedef struct {
    ode_history_point *p; /* heap: free p */
    size_t n, cap;
    bool failed; /* out of memory */
    bool kink;   /* the last point is a kink's left side */
} ode_history;

/* Keeps the flow at an accepted point (a step's end or a root) with its rates r; points must come
 * in increasing t (one at a repeated t is ignored, unless after sync_history_kink). */
void sync_history_add(ode_history *h, const ode_ctx *c, double t, const double *y,
                      const ode_rates *r);
/* A kink of the right side at the last point: its derivatives become the left limits, those of
 * the integrator's own interpolant over the step that ended there (mem: CVODE's memory, dky a
 * work vector), and the next point added at the same t holds the right limits. */
void sync_history_kink(ode_history *h, const ode_ctx *c, void *mem, N_Vector dky);
/* The integrals over [t0, t1] (Q_*) of w_1, w_3, P, M_v w_1 + M_d w_3 and F_a^+. */
void sync_history_integrals(const ode_history *h, const ode_ctx *c, double t0, double t1,
                            double out[NQ]);
/* n trajectory rows (SYNC_COLUMNS each) at evenly spaced instants of [t0, t1], from state s0. */
void sync_history_rows(const ode_history *h, const ode_ctx *c, const sync_coupled_state *s0,
                       double t0, double t1, size_t n, double *rows);

/* Gives a serial vector (and every clone of it) the vector operations of sync_coupled_vector.c,
 * the same operations compiled with optimisation. */
void sync_ode_fast_vector(N_Vector v);

/* ---- The linear solver (sync_coupled_solver.c) ----------------------------------------------- */

/*
 * CVODE's Newton systems (I - gamma J) x = b for this model's Jacobian, a diagonal plus two
 * rank-one terms: by Woodbury's identity in O(n) with the Jacobian at the current iterate (a
 * matrix-embedded SUNLinearSolver: CVODE hands it no matrix; it reads gamma, t and y from the
 * integrator). NULL when memory runs out; SUNLinSolFree frees it.
 */
SUNLinearSolver sync_ode_solver(SUNContext sunctx, ode_ctx *c, void **mem);

#endif
