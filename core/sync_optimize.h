/* sync_optimize.h - design optimisation: named figures, bounded variables, NLopt underneath. */
#ifndef SYNC_OPTIMIZE_H
#define SYNC_OPTIMIZE_H

#include "sync_design.h"
#include "sync_study.h"

#include <stdint.h>

/* ---- The figures a design is judged by (sync_figures.c) -------------------------------------- */

/*
 * Every figure an optimisation may minimise or bound, by name. A figure belongs to a kind of
 * request: these are a plan's (paper or coupled model); the whole shift and the gearbox matrix
 * add theirs after SYNC_FIGURE_PLAN_COUNT without renumbering these.
 */
typedef enum {
    SYNC_FIGURE_T_S,                 /* "t_s", s */
    SYNC_FIGURE_SHIFT_FORCE,         /* "shift_force": the shift force's peak on [0, t_s], N */
    SYNC_FIGURE_ENERGY_PER_AREA,     /* "energy_per_area", J/m^2 */
    SYNC_FIGURE_POWER_PER_AREA,      /* "power_per_area": the peak, W/m^2 */
    SYNC_FIGURE_PRESSURE,            /* "pressure": the contact pressure's peak, Pa */
    SYNC_FIGURE_SURFACE_TEMPERATURE, /* "surface_temperature": the peak (coupled), degC */
    SYNC_FIGURE_BLOCKING_SAFETY,     /* "blocking_safety": S = M_F / T_i (>= 1 blocks), 1 */
    SYNC_FIGURE_SELF_RELEASE,        /* "self_release": tan(alpha) - mu_static (> 0 releases) */
    SYNC_FIGURE_CHAMFER_MARGIN,      /* "chamfer_margin": 1 - mu_b tan(beta) (> 0 passes) */
    SYNC_FIGURE_FRICTION_WORK,       /* "friction_work": W_c, J */
    SYNC_FIGURE_CONE_AREA,           /* "cone_area": n 2 pi R_m b, m^2 */
    SYNC_FIGURE_TORQUE_PER_NEWTON,   /* "torque_per_newton": n mu R_m / sin(alpha), m */
    SYNC_FIGURE_FORCE_SCALE,         /* "force_scale": the inverse's scale of the force (1) */
    SYNC_FIGURE_PLAN_COUNT,
    /* the whole shift's (/v1/shift; a shift that does not engage has no figures) */
    SYNC_FIGURE_SHIFT_TIME = SYNC_FIGURE_PLAN_COUNT, /* "shift_time": neutral to engaged, s */
    SYNC_FIGURE_SYNC_FORCE_PEAK,   /* "sync_force_peak": on the blocker in phase 3, N */
    SYNC_FIGURE_SECOND_BUMP_PEAK,  /* "second_bump_peak": phase 6's contact force, N (0: none) */
    SYNC_FIGURE_SECOND_BUMP_SHARE, /* "second_bump_share": its peak over the sync peak, 1 */
    SYNC_FIGURE_BUMP_PROBABILITY,  /* "bump_probability": with a uniform dog position, 1 */
    SYNC_FIGURE_COUNT
} sync_figure;

/* Values of the figures of one design; has[f] false where the design has no such figure (no
 * width: no per-area figures; no blocker: no safety; not coupled: no surface temperature). */
typedef struct {
    double value[SYNC_FIGURE_COUNT];
    bool has[SYNC_FIGURE_COUNT];
} sync_figures;

/* The figure's name ("t_s") and unit ("s"); "" for a value out of range. Static storage. */
const char *sync_figure_name(sync_figure f);
const char *sync_figure_unit(sync_figure f);
/* The figure of a name; false for an unknown one. */
bool sync_figure_parse(const char *name, sync_figure *out);

/*
 * The figures of a solved design: t_s (s), the design's figures (sync_design_solve or
 * sync_coupled_design), the actuation it was solved with and its static friction mu_static
 * (the constant law's mu, else the law at rest). Everything but surface_temperature, which the
 * caller sets from a coupled plan, and force_scale, which it sets to 1 (the inverse's caller to its
 * scale). Returns SYNC_ERR_ARGUMENT for NULL.
 */
sync_status sync_figures_of_design(double t_s, const sync_design *d, const sync_actuation *a,
                                   double mu_static, sync_figures *out);

/* ---- The optimiser (sync_optimize.c) --------------------------------------------------------- */

/* A variable: its bounds, and whether it takes integer values only (then every integer in the
 * bounds is tried: the cone count). lower <= upper, both finite. */
typedef struct {
    double lower, upper;
    bool integer;
} sync_opt_variable;

typedef enum { SYNC_OPT_AT_MOST, SYNC_OPT_AT_LEAST } sync_opt_sense;

/* A constraint: figure index (into the evaluator's figures) at most or at least bound. */
typedef struct {
    size_t figure;
    sync_opt_sense sense;
    double bound;
} sync_opt_constraint;

/*
 * The local method. SLSQP and MMA take gradients: the figures' central finite differences (in
 * each variable's unit interval, step SYNC_OPT_FD_STEP, second-order one-sided at a bound), since
 * the inverse and the coupled model have no exact gradients of every figure. COBYLA takes none.
 */
typedef enum { SYNC_OPT_SLSQP, SYNC_OPT_MMA, SYNC_OPT_COBYLA } sync_opt_method;

#define SYNC_OPT_FD_STEP 1e-5 /* relative to the variable's scale (sync_optimize.c) */

/*
 * The figures at x: figures[0 .. n_figures). SYNC_OK, or any error: the point has no figures
 * and counts as infeasible (an inverse that cannot reach its target, a design the model
 * refuses); SYNC_ERR_STOPPED ends the run. Called on the optimising thread only.
 */
typedef sync_status (*sync_opt_eval_fn)(void *ctx, const double *x, double *figures);

typedef struct {
    size_t n;                     /* variables, 1 .. SYNC_OPT_MAX_VARIABLES */
    const sync_opt_variable *var; /* n */
    size_t n_figures;             /* 1 .. SYNC_OPT_MAX_FIGURES */
    size_t objective;             /* the figure minimised */
    size_t m;                     /* constraints, 0 .. SYNC_OPT_MAX_CONSTRAINTS */
    const sync_opt_constraint *con;
    sync_opt_eval_fn eval;
    void *ctx;
    sync_opt_method method;
    size_t max_evals;          /* NLopt evaluations of one local run (each with a gradient: n + 1 to
                                  2n + 1 figure evaluations); 0: SYNC_OPT_MAX_EVALUATIONS */
    double xtol;               /* relative tolerance on the unit coordinates; 0: 1e-10 */
    const sync_budget *budget; /* asked before every figure evaluation but a run's first (so
                                  that each run makes progress); NULL: none */
} sync_opt_problem;

/* A constraint counts as met when its violation, relative to max(|bound|, 1e-300), is at most
 * this; active when its slack is at most SYNC_OPT_ACTIVE_RTOL of the same. */
#define SYNC_OPT_FEASIBLE_RTOL 1e-7
#define SYNC_OPT_ACTIVE_RTOL   1e-5

/* What one local run found: the best feasible point it evaluated (or, when it found none, the
 * least violating one). */
typedef struct {
    double x[SYNC_OPT_MAX_VARIABLES];
    double figures[SYNC_OPT_MAX_FIGURES];
    bool found;         /* some point had figures */
    bool feasible;      /* ... and met every constraint */
    double violation;   /* the largest relative violation of x (0 when feasible) */
    size_t evaluations; /* figure evaluations, finite differences included */
    bool stopped;       /* the budget stopped it */
    int nlopt_result;   /* NLopt's nlopt_result, for diagnostics */
} sync_opt_run;

/*
 * One local run of p's method from x0 (n values; integer variables stay at x0's, rounded and
 * clipped to their bounds; the others clipped). Returns SYNC_OK (see out->found, feasible),
 * SYNC_ERR_STOPPED when the budget stopped it (out holds the best so far), SYNC_ERR_NO_MEMORY
 * when NLopt could not allocate, SYNC_ERR_ARGUMENT for a problem out of its ranges.
 */
sync_status sync_opt_local(const sync_opt_problem *p, const double *x0, sync_opt_run *out);

/* The combinations of the integer variables (the product of their counts of integers); 0 when
 * it exceeds limit. */
size_t sync_opt_combinations(const sync_opt_problem *p, size_t limit);
/*
 * Start points for combination `combo` of the integer variables: start s of `count` (s >= 1 a
 * Latin hypercube point of the continuous variables drawn from seed, the same for every combo;
 * s = 0 the given nominal x, clipped) into x (n values).
 */
void sync_opt_start(const sync_opt_problem *p, const double *nominal, uint64_t seed, size_t count,
                    size_t combo, size_t s, double *x);

/* The first-order conditions at a point. */
typedef struct {
    double gradient[SYNC_OPT_MAX_VARIABLES]; /* d objective / dx; 0 for integer variables */
    double con_gradient[SYNC_OPT_MAX_CONSTRAINTS][SYNC_OPT_MAX_VARIABLES]; /* d figure / dx */
    double multiplier[SYNC_OPT_MAX_CONSTRAINTS]; /* >= 0, objective units per figure unit; 0
                                                    for an inactive constraint */
    bool active[SYNC_OPT_MAX_CONSTRAINTS];
    int at_bound[SYNC_OPT_MAX_VARIABLES];            /* -1 lower, +1 upper, 0 inside (or integer) */
    double bound_multiplier[SYNC_OPT_MAX_VARIABLES]; /* >= 0 at an active bound */
    double stationarity; /* |grad f + sum lambda_i s_i grad c_i - bound terms| / |grad f|: the
                            residual of the multipliers' nonnegative least squares */
    size_t evaluations;
} sync_opt_kkt;

/*
 * The gradients at x (figures there: fx) by the finite differences above, and the multipliers
 * that best satisfy grad f + sum_i lambda_i s_i grad c_i = 0 over the active constraints and
 * bounds (s_i = +1 for at most, -1 for at least; bound terms likewise), lambda >= 0 (an active
 * set nonnegative least squares). Errors: those of p->eval at a neighbour, SYNC_ERR_ARGUMENT.
 */
sync_status sync_opt_kkt_at(const sync_opt_problem *p, const double *x, const double *fx,
                            sync_opt_kkt *out);

/*
 * d figures / d x_j at x (figures fx there) into col[n_figures]: central where both neighbours
 * lie in the bounds, second-order one-sided at a bound (or where a neighbour has no figures); 0
 * for an integer variable or one whose range is under 4 steps. x is changed and restored;
 * *evals counts the evaluations. Errors: p->eval's at a neighbour.
 */
sync_status sync_opt_fd_column(const sync_opt_problem *p, double *x, size_t j, const double *fx,
                               double *col, size_t *evals);

/* The relative violation of constraint c at figures fx (0 when met, > 0 by how much). */
double sync_opt_violation(const sync_opt_constraint *c, const double *fx);

#endif
