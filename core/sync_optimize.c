/* sync_optimize.c - local runs of NLopt over a design's figures, starts, first-order conditions. */
#include "sync_optimize.h"

#include "sync_assert.h"

#include <float.h>
#include <math.h>
#include <nlopt.h>
#include <string.h>

/*
 * NLopt works in unit coordinates u in [0, 1]^nc of the continuous variables (x = lower + u
 * (upper - lower)), on the objective divided by its value at the start and on constraints
 * s (c - bound) / |bound| <= 0: every quantity near 1, whatever the units (Pa and s side by
 * side), which SLSQP's quadratic subproblems need. Integer variables stay fixed in a run.
 */

#define NF SYNC_OPT_MAX_FIGURES
#define NV SYNC_OPT_MAX_VARIABLES

static double con_scale(const sync_opt_constraint *c) {
    return c->bound != 0.0 ? fabs(c->bound) : 1.0;
}

/* s (c - bound) / scale: <= 0 where the constraint holds. */
static double con_value(const sync_opt_constraint *c, const double *fx) {
    double s = c->sense == SYNC_OPT_AT_MOST ? 1.0 : -1.0;
    return s * (fx[c->figure] - c->bound) / con_scale(c);
}

double sync_opt_violation(const sync_opt_constraint *c, const double *fx) {
    double v = con_value(c, fx);
    return v > 0.0 ? v : isnan(v) ? HUGE_VAL : 0.0;
}

static double max_violation(const sync_opt_problem *p, const double *fx) {
    double v = 0.0;
    for (size_t i = 0; i < p->m; i++) {
        v = fmax(v, sync_opt_violation(&p->con[i], fx));
    }
    return v;
}

static bool evaluator_ok(const sync_opt_problem *p) {
    if (p == NULL || p->eval == NULL || p->n == 0 || p->n > NV || p->n_figures == 0 ||
        p->n_figures > NF || p->objective >= p->n_figures || p->m > SYNC_OPT_MAX_CONSTRAINTS ||
        (p->m > 0 && p->con == NULL) || p->var == NULL) {
        return false;
    }
    for (size_t i = 0; i < p->m; i++) {
        if (p->con[i].figure >= p->n_figures || !isfinite(p->con[i].bound)) {
            return false;
        }
    }
    for (size_t j = 0; j < p->n; j++) {
        if (!(isfinite(p->var[j].lower) && isfinite(p->var[j].upper) &&
              p->var[j].lower <= p->var[j].upper)) {
            return false;
        }
    }
    return true;
}

/* The figures at x, the budget asked first (but for a run's first evaluation: every run makes
 * some progress); counts the evaluation. */
static sync_status evaluate(const sync_opt_problem *p, const double *x, double *fx, size_t *evals) {
    if (*evals > 0 && p->budget != NULL && p->budget->stop != NULL &&
        p->budget->stop(p->budget->ctx)) {
        return SYNC_ERR_STOPPED;
    }
    ++*evals;
    for (size_t f = 0; f < p->n_figures; f++) {
        fx[f] = NAN;
    }
    sync_status st = p->eval(p->ctx, x, fx);
    if (st == SYNC_OK && !isfinite(fx[p->objective])) {
        st = SYNC_ERR_RANGE;
    }
    for (size_t i = 0; st == SYNC_OK && i < p->m; i++) {
        st = isfinite(fx[p->con[i].figure]) ? SYNC_OK : SYNC_ERR_RANGE;
    }
    return st;
}

/* The step of variable j's finite differences at x (0: the variable cannot move). */
static double fd_step(const sync_opt_variable *v, double x) {
    double range = v->upper - v->lower;
    double h = SYNC_OPT_FD_STEP * fmax(fabs(x), 1e-2 * range);
    return v->integer || !(range >= 4.0 * h) || !(h > 0.0) ? 0.0 : h;
}

sync_status sync_opt_fd_column(const sync_opt_problem *p, double *x, size_t j, const double *fx,
                               double *col, size_t *evals) {
    const sync_opt_variable *v = &p->var[j];
    double x0 = x[j], h = fd_step(v, x0);
    double a[NF], b[NF];
    for (size_t f = 0; f < p->n_figures; f++) {
        col[f] = 0.0;
    }
    if (h == 0.0) {
        return SYNC_OK;
    }
    sync_status st;
    int dir = x0 + h > v->upper ? -1 : x0 - h < v->lower ? 1 : 0;
    if (dir == 0) {
        x[j] = x0 + h;
        st = evaluate(p, x, a, evals);
        x[j] = x0 - h;
        if (st == SYNC_OK) {
            st = evaluate(p, x, b, evals);
        }
        x[j] = x0;
        if (st == SYNC_OK) {
            double dx = (x0 + h) - (x0 - h);
            for (size_t f = 0; f < p->n_figures; f++) {
                col[f] = (a[f] - b[f]) / dx;
            }
            return SYNC_OK;
        }
        if (st == SYNC_ERR_STOPPED) {
            return st;
        }
        dir = x0 + h <= v->upper && x0 + 2.0 * h <= v->upper ? 1 : -1; /* one side failed */
    }
    double s = (double)dir;
    x[j] = x0 + s * h;
    st = evaluate(p, x, a, evals);
    x[j] = x0 + s * 2.0 * h;
    if (st == SYNC_OK) {
        st = evaluate(p, x, b, evals);
    }
    x[j] = x0;
    if (st == SYNC_OK) {
        for (size_t f = 0; f < p->n_figures; f++) {
            col[f] = s * (-3.0 * fx[f] + 4.0 * a[f] - b[f]) / (2.0 * h);
        }
    }
    return st;
}

/* ---- One local run -------------------------------------------------------------------------- */

typedef struct {
    const sync_opt_problem *p;
    size_t nc, idx[NV]; /* the continuous variables */
    double x[NV];       /* the full point: integer variables fixed */
    double fscale;
    bool scaled;
    /* the last centre evaluated: u, its status, figures and (when asked) their Jacobian */
    bool have, have_jac;
    double u[NV], fx[NF], jac[NV][NF];
    sync_status st;
    nlopt_opt opt;
    sync_opt_run *out;
    bool best_feasible;
    double best_f;
} run_state;

static void point_of(run_state *r, const double *u) {
    for (size_t k = 0; k < r->nc; k++) {
        const sync_opt_variable *v = &r->p->var[r->idx[k]];
        double x = v->lower + u[k] * (v->upper - v->lower);
        r->x[r->idx[k]] = fmin(fmax(x, v->lower), v->upper);
    }
}

static void adopt(run_state *r, bool feasible, double viol);

/* Keeps the point if it is the run's best so far: feasible and lower, or less violating. */
static void consider(run_state *r) {
    const sync_opt_problem *p = r->p;
    double viol = max_violation(p, r->fx), f = r->fx[p->objective];
    bool feasible = viol <= SYNC_OPT_FEASIBLE_RTOL;
    sync_opt_run *o = r->out;
    bool better = !o->found || (feasible && (!r->best_feasible || f < r->best_f)) ||
                  (!feasible && !r->best_feasible && viol < o->violation);
    if (better) {
        adopt(r, feasible, viol);
    }
}

/* Takes the cached centre as the run's answer. */
static void adopt(run_state *r, bool feasible, double viol) {
    const sync_opt_problem *p = r->p;
    sync_opt_run *o = r->out;
    double f = r->fx[p->objective];
    for (size_t j = 0; j < p->n; j++) { /* every point NLopt asks for lies in the box */
        SYNC_ASSERT(r->x[j] >= p->var[j].lower && r->x[j] <= p->var[j].upper);
    }
    SYNC_ASSERT(isfinite(f));
    o->found = true;
    o->feasible = r->best_feasible = feasible;
    o->violation = feasible ? 0.0 : viol;
    r->best_f = f;
    memcpy(o->x, r->x, p->n * sizeof o->x[0]);
    memcpy(o->figures, r->fx, p->n_figures * sizeof o->figures[0]);
}

/* Evaluates the centre u (and its Jacobian when asked) unless it is the cached one. */
static void centre(run_state *r, const double *u, bool want_jac) {
    bool same = r->have && memcmp(u, r->u, r->nc * sizeof *u) == 0;
    if (same && (r->have_jac || !want_jac || r->st != SYNC_OK)) {
        return;
    }
    const sync_opt_problem *p = r->p;
    if (!same) {
        memcpy(r->u, u, r->nc * sizeof *u);
        point_of(r, u);
        r->have = true;
        r->have_jac = false;
        r->st = evaluate(p, r->x, r->fx, &r->out->evaluations);
        if (r->st == SYNC_OK) {
            if (!r->scaled) {
                r->fscale = fabs(r->fx[p->objective]) > 0.0 ? fabs(r->fx[p->objective]) : 1.0;
                r->scaled = true;
            }
            consider(r);
        }
    }
    for (size_t k = 0; want_jac && r->st == SYNC_OK && k < r->nc; k++) {
        size_t j = r->idx[k];
        double col[NF];
        sync_status st = sync_opt_fd_column(p, r->x, j, r->fx, col, &r->out->evaluations);
        if (st == SYNC_ERR_STOPPED) {
            r->st = st;
            break;
        }
        double w = p->var[j].upper - p->var[j].lower; /* dx/du */
        for (size_t f = 0; f < p->n_figures; f++) {
            r->jac[k][f] = st == SYNC_OK ? col[f] * w : 0.0;
        }
    }
    r->have_jac = want_jac && r->st == SYNC_OK;
    if (r->st == SYNC_ERR_STOPPED) {
        r->out->stopped = true;
        nlopt_force_stop(r->opt);
    }
}

static double objective_fn(unsigned n, const double *u, double *grad, void *data) {
    run_state *r = data;
    centre(r, u, grad != NULL);
    size_t o = r->p->objective;
    for (unsigned k = 0; grad != NULL && k < n; k++) {
        grad[k] = r->st == SYNC_OK ? r->jac[k][o] / r->fscale : 0.0;
    }
    return r->st == SYNC_OK ? r->fx[o] / r->fscale : HUGE_VAL;
}

static void constraints_fn(unsigned m, double *result, unsigned n, const double *u, double *grad,
                           void *data) {
    run_state *r = data;
    centre(r, u, grad != NULL);
    for (unsigned i = 0; i < m; i++) {
        const sync_opt_constraint *c = &r->p->con[i];
        result[i] = r->st == SYNC_OK ? con_value(c, r->fx) : HUGE_VAL;
        double s = (c->sense == SYNC_OPT_AT_MOST ? 1.0 : -1.0) / con_scale(c);
        for (unsigned k = 0; grad != NULL && k < n; k++) {
            grad[i * n + k] = r->st == SYNC_OK ? s * r->jac[k][c->figure] : 0.0;
        }
    }
}

sync_status sync_opt_local(const sync_opt_problem *p, const double *x0, sync_opt_run *out) {
    if (!evaluator_ok(p) || x0 == NULL || out == NULL) {
        return SYNC_ERR_ARGUMENT;
    }
    memset(out, 0, sizeof *out);
    run_state r = {.p = p, .out = out};
    double u[NV], lb[NV], ub[NV], tol[SYNC_OPT_MAX_CONSTRAINTS];
    for (size_t j = 0; j < p->n; j++) {
        const sync_opt_variable *v = &p->var[j];
        double x = fmin(fmax(isfinite(x0[j]) ? x0[j] : v->lower, v->lower), v->upper);
        if (v->integer) {
            x = fmin(fmax(round(x), ceil(v->lower)), floor(v->upper));
        } else if (v->upper > v->lower) {
            u[r.nc] = (x - v->lower) / (v->upper - v->lower);
            lb[r.nc] = 0.0;
            ub[r.nc] = 1.0;
            r.idx[r.nc++] = j;
        }
        r.x[j] = x;
    }
    if (r.nc == 0) { /* nothing moves: the point itself */
        double none[1] = {0.0};
        centre(&r, none, false);
        return out->stopped ? SYNC_ERR_STOPPED : SYNC_OK;
    }
    static const nlopt_algorithm algo[] = {NLOPT_LD_SLSQP, NLOPT_LD_MMA, NLOPT_LN_COBYLA};
    r.opt = nlopt_create(algo[p->method], (unsigned)r.nc);
    if (r.opt == NULL) {
        return SYNC_ERR_NO_MEMORY;
    }
    for (size_t i = 0; i < p->m; i++) {
        tol[i] = 1e-12;
    }
    double xtol = p->xtol > 0.0 ? p->xtol : 1e-10;
    size_t max_evals = p->max_evals > 0 && p->max_evals < SYNC_OPT_MAX_EVALUATIONS
                           ? p->max_evals
                           : SYNC_OPT_MAX_EVALUATIONS;
    bool ok = nlopt_set_lower_bounds(r.opt, lb) > 0 && nlopt_set_upper_bounds(r.opt, ub) > 0 &&
              nlopt_set_min_objective(r.opt, objective_fn, &r) > 0 &&
              (p->m == 0 || nlopt_add_inequality_mconstraint(r.opt, (unsigned)p->m, constraints_fn,
                                                             &r, tol) > 0) &&
              nlopt_set_xtol_rel(r.opt, xtol) > 0 && nlopt_set_xtol_abs1(r.opt, xtol) > 0 &&
              nlopt_set_ftol_rel(r.opt, 1e-14) > 0 && nlopt_set_maxeval(r.opt, (int)max_evals) > 0;
    if (ok && p->method == SYNC_OPT_COBYLA) {
        ok = nlopt_set_initial_step1(r.opt, 0.1) > 0;
    }
    if (!ok) {
        nlopt_destroy(r.opt);
        return SYNC_ERR_NO_MEMORY;
    }
    double fmin_found = HUGE_VAL;
    out->nlopt_result = (int)nlopt_optimize(r.opt, u, &fmin_found);
    /*
     * NLopt's own answer, when it is feasible and within 1e-6 of the best point seen: the best
     * seen may be a point infeasible within SYNC_OPT_FEASIBLE_RTOL whose objective is lower by
     * as much, an answer biased towards the constraints' outside.
     */
    if (!out->stopped && out->nlopt_result > 0) {
        centre(&r, u, false);
        double viol = r.st == SYNC_OK ? max_violation(p, r.fx) : HUGE_VAL;
        double f = r.st == SYNC_OK ? r.fx[p->objective] : HUGE_VAL;
        if (viol <= SYNC_OPT_FEASIBLE_RTOL &&
            f <= r.best_f + 1e-6 * fmax(fabs(r.best_f), r.fscale)) {
            adopt(&r, true, viol);
        }
    }
    nlopt_destroy(r.opt);
    if (out->nlopt_result == NLOPT_OUT_OF_MEMORY) {
        return SYNC_ERR_NO_MEMORY;
    }
    return out->stopped ? SYNC_ERR_STOPPED : SYNC_OK;
}

/* ---- Starts and the integer variables' combinations ----------------------------------------- */

size_t sync_opt_combinations(const sync_opt_problem *p, size_t limit) {
    size_t total = 1;
    for (size_t j = 0; j < p->n; j++) {
        const sync_opt_variable *v = &p->var[j];
        if (!v->integer) {
            continue;
        }
        double count = floor(v->upper) - ceil(v->lower) + 1.0;
        if (!(count >= 1.0) || count > (double)limit || (double)total * count > (double)limit) {
            return 0;
        }
        total *= (size_t)count;
    }
    return total;
}

void sync_opt_start(const sync_opt_problem *p, const double *nominal, uint64_t seed, size_t count,
                    size_t combo, size_t s, double *x) {
    size_t nc = 0, idx[NV];
    for (size_t j = 0; j < p->n; j++) {
        const sync_opt_variable *v = &p->var[j];
        x[j] = fmin(fmax(isfinite(nominal[j]) ? nominal[j] : v->lower, v->lower), v->upper);
        if (v->integer) {
            double lo = ceil(v->lower), k = floor(v->upper) - lo + 1.0;
            x[j] = lo + fmod((double)combo, k);
            combo /= (size_t)k;
        } else {
            idx[nc++] = j;
        }
    }
    if (s == 0 || nc == 0 || count < 2) {
        return;
    }
    /* the hypercube of count - 1 points, drawn afresh (cheap) so that starts are independent */
    enum { MAX_POINTS = 64 };
    double u[MAX_POINTS * NV];
    size_t perm[MAX_POINTS], pts = count - 1 < MAX_POINTS ? count - 1 : MAX_POINTS;
    sync_rng rng;
    sync_rng_seed(&rng, seed);
    sync_latin_hypercube(&rng, pts, nc, u, perm);
    size_t row = (s - 1) % pts;
    for (size_t k = 0; k < nc; k++) {
        const sync_opt_variable *v = &p->var[idx[k]];
        x[idx[k]] = v->lower + u[row * nc + k] * (v->upper - v->lower);
    }
}
