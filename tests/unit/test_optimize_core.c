/* test_optimize_core.c - the core's optimiser on problems solved by hand: KKT, integers, budget. */
#include "helpers.h"

#include <math.h>
#include <string.h>

/* figures: 0 = (x - 2)^2 + (y - 1)^2, 1 = x + y, 2 = x y; failing where x > 2.9 */
static sync_status quadratic(void *ctx, const double *x, double *f) {
    size_t *calls = ctx;
    ++*calls;
    if (x[0] > 2.9) {
        return SYNC_ERR_NO_ROOT;
    }
    f[0] = (x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 1.0) * (x[1] - 1.0);
    f[1] = x[0] + x[1];
    f[2] = x[0] * x[1];
    return SYNC_OK;
}

static sync_opt_problem quadratic_problem(const sync_opt_variable *v, const sync_opt_constraint *c,
                                          size_t m, size_t *calls, sync_opt_method method) {
    return (sync_opt_problem){.n = 2,
                              .var = v,
                              .n_figures = 3,
                              .objective = 0,
                              .m = m,
                              .con = c,
                              .eval = quadratic,
                              .ctx = calls,
                              .method = method};
}

/*
 * min (x-2)^2 + (y-1)^2 with x + y <= 2: the projection of (2, 1) on the line, (1.5, 0.5), with
 * grad f = (-1, -1) = -lambda (1, 1), lambda = 1. Each method finds it; the multiplier and the
 * gradient follow.
 */
static void a_linear_constraint_gives_its_projection(void **state) {
    (void)state;
    sync_opt_variable v[2] = {{0.0, 3.0, false}, {0.0, 3.0, false}};
    sync_opt_constraint c[1] = {{1, SYNC_OPT_AT_MOST, 2.0}};
    const sync_opt_method methods[] = {SYNC_OPT_SLSQP, SYNC_OPT_MMA, SYNC_OPT_COBYLA};
    for (int k = 0; k < 3; k++) {
        size_t calls = 0;
        sync_opt_problem p = quadratic_problem(v, c, 1, &calls, methods[k]);
        double x0[2] = {0.2, 0.3};
        sync_opt_run run;
        assert_int_equal(sync_opt_local(&p, x0, &run), SYNC_OK);
        assert_true(run.feasible);
        double tol = methods[k] == SYNC_OPT_COBYLA ? 1e-5 : 1e-7;
        assert_close_abs(run.x[0], 1.5, tol, 1.0);
        assert_close_abs(run.x[1], 0.5, tol, 1.0);
        assert_int_equal(run.evaluations, calls);
        sync_opt_kkt kkt;
        assert_int_equal(sync_opt_kkt_at(&p, run.x, run.figures, &kkt), SYNC_OK);
        assert_true(kkt.active[0]);
        assert_close(kkt.multiplier[0], 1.0, 1e-4);
        assert_close_abs(kkt.gradient[0], 2.0 * (run.x[0] - 2.0), 1e-7, 1.0);
        assert_true(kkt.stationarity < 1e-4);
    }
}

/* x y >= 4 with x, y <= 3 and the objective pulling to (2, 1): on the hyperbola, where
 * grad f = lambda grad(x y); checked by the condition itself, 2(x-2)/y = 2(y-1)/x. */
static void a_curved_constraint_meets_its_kkt_condition(void **state) {
    (void)state;
    sync_opt_variable v[2] = {{0.5, 2.8, false}, {0.5, 3.0, false}};
    sync_opt_constraint c[1] = {{2, SYNC_OPT_AT_LEAST, 4.0}};
    size_t calls = 0;
    sync_opt_problem p = quadratic_problem(v, c, 1, &calls, SYNC_OPT_SLSQP);
    double x0[2] = {0.6, 0.6};
    sync_opt_run run;
    assert_int_equal(sync_opt_local(&p, x0, &run), SYNC_OK);
    assert_true(run.feasible);
    double x = run.x[0], y = run.x[1];
    assert_close(x * y, 4.0, 1e-9);
    double lx = 2.0 * (x - 2.0) / y, ly = 2.0 * (y - 1.0) / x; /* both -lambda */
    assert_close(lx, ly, 1e-6);
    sync_opt_kkt kkt;
    assert_int_equal(sync_opt_kkt_at(&p, run.x, run.figures, &kkt), SYNC_OK);
    assert_close(kkt.multiplier[0], lx, 1e-5);
}

/* An active bound: min (x-2)^2 + (y-1)^2 on [0, 1.5] x [0, 3]: x = 1.5, its bound multiplier
 * 2 (2 - 1.5) = 1, y = 1 free. */
static void an_active_bound_has_its_multiplier(void **state) {
    (void)state;
    sync_opt_variable v[2] = {{0.0, 1.5, false}, {0.0, 3.0, false}};
    size_t calls = 0;
    sync_opt_problem p = quadratic_problem(v, NULL, 0, &calls, SYNC_OPT_SLSQP);
    double x0[2] = {0.1, 2.5};
    sync_opt_run run;
    assert_int_equal(sync_opt_local(&p, x0, &run), SYNC_OK);
    assert_close(run.x[0], 1.5, 1e-12);
    assert_close(run.x[1], 1.0, 1e-7);
    sync_opt_kkt kkt;
    assert_int_equal(sync_opt_kkt_at(&p, run.x, run.figures, &kkt), SYNC_OK);
    assert_int_equal(kkt.at_bound[0], 1);
    assert_int_equal(kkt.at_bound[1], 0);
    assert_close(kkt.bound_multiplier[0], 1.0, 1e-6);
}

/* figures: 0 = (n - 2.4)^2 + (x - 0.3)^2 with n an integer */
static sync_status integer_bowl(void *ctx, const double *x, double *f) {
    (void)ctx;
    f[0] = (x[0] - 2.4) * (x[0] - 2.4) + (x[1] - 0.3) * (x[1] - 0.3);
    return fabs(x[0] - round(x[0])) == 0.0 ? SYNC_OK : SYNC_ERR_INVALID;
}

static void integers_are_enumerated(void **state) {
    (void)state;
    sync_opt_variable v[2] = {{1.0, 4.0, true}, {-1.0, 1.0, false}};
    sync_opt_problem p = {.n = 2, .var = v, .n_figures = 1, .objective = 0, .eval = integer_bowl};
    assert_int_equal(sync_opt_combinations(&p, 100), 4);
    assert_int_equal(sync_opt_combinations(&p, 3), 0);
    double nominal[2] = {1.0, 0.9}, best = HUGE_VAL, best_n = 0.0;
    for (size_t combo = 0; combo < 4; combo++) {
        for (size_t s = 0; s < 3; s++) {
            double x[2];
            sync_opt_start(&p, nominal, 7, 3, combo, s, x);
            assert_true(x[0] == 1.0 + (double)combo);
            assert_true(x[1] >= -1.0 && x[1] <= 1.0);
            if (s == 0) {
                assert_true(x[1] == 0.9);
            }
            sync_opt_run run;
            assert_int_equal(sync_opt_local(&p, x, &run), SYNC_OK);
            assert_true(run.x[0] == x[0]); /* the integer stays */
            if (run.figures[0] < best) {
                best = run.figures[0];
                best_n = run.x[0];
            }
        }
    }
    assert_true(best_n == 2.0);
    assert_close_abs(best, 0.16, 1e-9, 1.0);
}

static bool stop_after(void *ctx) {
    size_t *left = ctx;
    return (*left)-- == 0;
}

/* The budget ends a run with the best point so far; no evaluation after it says stop, and a
 * run's first evaluation is made whatever it says (each run makes progress). */
static void the_budget_stops_a_run(void **state) {
    (void)state;
    sync_opt_variable v[2] = {{0.0, 3.0, false}, {0.0, 3.0, false}};
    size_t calls = 0, left = 7;
    sync_budget b = {.stop = stop_after, .ctx = &left};
    sync_opt_problem p = quadratic_problem(v, NULL, 0, &calls, SYNC_OPT_SLSQP);
    p.budget = &b;
    double x0[2] = {0.2, 0.3};
    sync_opt_run run;
    assert_int_equal(sync_opt_local(&p, x0, &run), SYNC_ERR_STOPPED);
    assert_true(run.stopped && run.found);
    assert_int_equal(calls, 8); /* the first evaluation is never asked about, 7 more were */
}

/* Points without figures are infeasible, not fatal: the run keeps within where they exist. */
static void points_without_figures_are_avoided(void **state) {
    (void)state;
    sync_opt_variable v[2] = {{0.0, 3.5, false}, {0.0, 3.0, false}};
    size_t calls = 0;
    sync_opt_problem p = quadratic_problem(v, NULL, 0, &calls, SYNC_OPT_SLSQP);
    double x0[2] = {3.2, 0.3}; /* the start itself has none */
    sync_opt_run run;
    assert_int_equal(sync_opt_local(&p, x0, &run), SYNC_OK);
    assert_false(run.found);
    x0[0] = 0.5;
    assert_int_equal(sync_opt_local(&p, x0, &run), SYNC_OK);
    assert_true(run.found && run.feasible);
    assert_true(run.x[0] <= 2.9);
    assert_close_abs(run.figures[0], 0.0, 1e-9, 1.0);
}

static void figures_have_names_and_units(void **state) {
    (void)state;
    for (int f = 0; f < SYNC_FIGURE_COUNT; f++) {
        sync_figure g;
        assert_true(sync_figure_parse(sync_figure_name((sync_figure)f), &g));
        assert_int_equal(g, f);
        assert_true(strlen(sync_figure_unit((sync_figure)f)) > 0);
    }
    sync_figure g;
    assert_false(sync_figure_parse("shift-force", &g));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_linear_constraint_gives_its_projection),
        cmocka_unit_test(a_curved_constraint_meets_its_kkt_condition),
        cmocka_unit_test(an_active_bound_has_its_multiplier),
        cmocka_unit_test(integers_are_enumerated),
        cmocka_unit_test(the_budget_stops_a_run),
        cmocka_unit_test(points_without_figures_are_avoided),
        cmocka_unit_test(figures_have_names_and_units),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
