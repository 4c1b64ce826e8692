/* api_optimize.h - what POST /v1/optimize's files share: the problem as decoded, its evaluator. */
#ifndef API_OPTIMIZE_H
#define API_OPTIMIZE_H

#include "api_endpoints.h"

/* Every figure by name, for the problems that list them. */
#define API_OPT_FIGURE_NAMES                                                                       \
    "t_s, shift_force, energy_per_area, power_per_area, pressure, surface_temperature, "           \
    "blocking_safety, self_release, chamfer_margin, friction_work, cone_area, "                    \
    "torque_per_newton, force_scale (a plan's); shift_time, sync_force_peak, second_bump_peak, "   \
    "second_bump_share or bump_probability (a shift's)"

/* A variable: a number of the request by JSON Pointer, its bounds, integer or not. */
typedef struct {
    const char *parameter;
    double lower, upper, nominal;
    bool integer;
} api_opt_variable;

/* A constraint on a figure, given in /optimize/constraints or by the request's own limits. */
typedef struct {
    sync_figure figure;
    sync_opt_sense sense;
    double bound;
    char given_at[48]; /* its JSON Pointer: "/optimize/constraints/2", "/actuation/limits/pressure"
                        */
} api_opt_constraint;

/*
 * The optimisation a request asks for. The objective and the constraints name figures
 * (sync_figure); a plan request's are the core's, and the shift and gearbox requests will add
 * theirs by name without changing this structure.
 */
typedef struct {
    api_opt_variable var[SYNC_OPT_MAX_VARIABLES];
    size_t n;
    sync_figure objective;
    bool has_second; /* two objectives: the Pareto front of objective and second */
    sync_figure second;
    size_t points;   /* the front's levels */
    bool has_target; /* the design is first scaled by the inverse to reach t_s = target */
    double target;
    api_opt_constraint con[SYNC_OPT_MAX_CONSTRAINTS];
    size_t m;
    sync_opt_method method;
    size_t starts;
    uint64_t seed;
} api_opt_spec;

/*
 * Decodes the "optimize" member of root into *s (variables bound to c->dec.watch, in order);
 * every problem at its pointer. The request's own limits are added as constraints later
 * (api_opt_limits), once it is decoded.
 */
bool api_opt_decode(api_request_ctx *c, const cJSON *root, api_opt_spec *s);
/* After the request decoded: its actuation's limits as constraints, the target against the
 * horizon, every figure against what the design has; problems at their pointers. */
bool api_opt_check(api_request_ctx *c, const api_request *req, api_opt_spec *s);

/* The figures of a request as it stands (validated): a plan (with a target: at the least
 * control scale for it, through the inverse; the control is left scaled), its design and
 * figures; or the coupled model's. Errors: the solver's. */
sync_status api_opt_figures(api_request *req, const api_opt_spec *s, const sync_budget *budget,
                            sync_figures *out);

/* A whole shift (api_optimize_shift.c): each worker's shift memory in its data (false: out of
 * memory; nothing to do for a plan), and the figures of the request's shift as it stands
 * (validated): phase 3's design figures and the shift's own. A shift that does not engage (a
 * clash, a stall, the horizon first) has none: SYNC_ERR_INVALID. Errors: the shift's. */
bool api_opt_shift_slots(api_study *run);
sync_status api_opt_shift_figures(const api_request *req, api_shift_slot *slot, sync_figures *out);
/* POST /v1/optimize with a gearbox request (api_optimize_gearbox.c): the figures of every row,
 * the worst binding. */
int api_optimize_gearbox(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out);

/* The core's problem of spec over var and con, figures by eval(ctx, ...), budget b. */
sync_opt_problem api_opt_problem(const api_opt_spec *s, const sync_opt_variable *var,
                                 const sync_opt_constraint *con, sync_opt_eval_fn eval, void *ctx,
                                 const sync_budget *b);
/* The core's variables and constraints of spec into var and con (each variable's nominal value
 * from nominal) and the local runs they take: starts times the integer variables'
 * combinations (*combos); 0, a problem at /optimize/starts added, when over
 * API_MAX_OPTIMIZE_RUNS. */
size_t api_opt_runs(api_request_ctx *c, api_opt_spec *spec, const double *nominal,
                    sync_opt_variable *var, sync_opt_constraint *con, size_t *combos);
/* The best of runs[0 .. n) that were made (done) and found a point: feasible with the least
 * objective, else the least violating; false when none. */
bool api_opt_best_run(const api_opt_spec *s, const sync_opt_run *runs, const bool *done, size_t n,
                      size_t *best);
/* One optimisation of a plan or shift request without a choice of lining (api_optimize.c); what
 * api_optimize_endpoint (api_optimize_lining.c) answers for one lining (a gearbox's:
 * api_optimize_gearbox). */
int api_optimize_request(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out);

/* The evaluator of the core's optimiser on a worker's own request (api_optimize.c). */
typedef struct {
    api_study *run;
    api_study_worker *w;
    const api_opt_spec *spec;
    const sync_budget *budget; /* for every evaluation but the first: each run makes progress */
    size_t calls;
} api_opt_eval;

/* Two objectives (api_optimize_front_decode.c): "minimize": [a, b] at the current path (the
 * objective) with its "points" (NULL: the default); problems at their pointers. */
void api_opt_decode_front(api_decoder *d, const cJSON *minimize, const cJSON *points,
                          api_opt_spec *s);

/* The problem's variables and constraints as the core takes them, and the request's values. */
typedef struct {
    sync_opt_variable var[SYNC_OPT_MAX_VARIABLES];
    sync_opt_constraint con[SYNC_OPT_MAX_CONSTRAINTS];
    double nominal[SYNC_OPT_MAX_VARIABLES];
    size_t combos; /* of the integer variables */
    /* the evaluator (ctx an api_opt_eval): the request's variables set to x, revalidated, its
     * figures into fig (NaN where the design has none); SYNC_ERR_INVALID for a design the
     * decoder refuses, else the solver's errors */
    sync_opt_eval_fn eval;
} api_opt_shape;

/* POST /v1/optimize with two objectives: the Pareto front (api_optimize_front.c). Takes c (its
 * request req decoded and checked) and frees it; returns the status as the endpoint does. */
int api_opt_front(api_request_ctx *c, api_request *req, const cJSON *root, const api_opt_spec *spec,
                  const api_opt_shape *shape, api_format fmt, api_buf *out);

/* What the answer is made of (api_optimize_answer.c). */
typedef struct {
    const api_opt_spec *spec;
    const cJSON *root;            /* the request: the optimum is it with the best values in */
    const sync_opt_run *job_runs; /* n_runs: combination k / starts, start k % starts */
    const bool *job_done;
    size_t n_runs, combos, best;
    const double *x, *figures; /* the best run's point and figures */
    const double *before;      /* the figures of the request's own design, or NULL */
    bool has_kkt;
    sync_opt_kkt kkt;
} api_opt_answer;

/* Writes the answer in form fmt; returns the status (200, 422 for a number that is not finite
 * or a stopped render, 503 out of memory). */
int api_opt_answer_write(api_buf *out, api_format fmt, const api_limits *lim,
                         const api_opt_answer *a, api_arena *arena);

#endif
