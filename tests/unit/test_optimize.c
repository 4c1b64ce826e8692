/* test_optimize.c - /v1/optimize against closed forms derived here, a brute-force grid and KKT. */
#include "helpers.h"
#include "optimize_fixture.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/*
 * The system: constant loads M_v + M_d = L = 6 N*m and a constant shift force F. For constant
 * torques the paper's t_s is the root of M_F t = L t + impulse (eqs. 14-16 with constant
 * profiles), impulse = omega [J_v (r - 1) + J_r (r - r1)], so
 *     t_s = impulse / (M_F - L),   M_F = (n mu R / sin alpha) * ratio * eff * F,
 * and the least M_F for a target T is L + impulse / T. The cones' contact pressure is the axial
 * force over sin(alpha) 2 pi R b, their area n 2 pi R b.
 */

static cJSON *optimize(const char *body, int *st) {
    return test_ask(API_OPTIMIZE, body, st);
}

static double var_value(const cJSON *d, int j) {
    char path[48];
    snprintf(path, sizeof path, "variables.%d.value", j);
    return test_num(d, path);
}

static const cJSON *constraint(const cJSON *d, int i) {
    return cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(d, "constraints"), i);
}

static bool flag(const cJSON *o, const char *k) {
    return cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(o, k));
}

/*
 * Without limits the least shift force for a target T is F = (L + impulse/T) sin(alpha) /
 * (n mu R * linkage): it falls with n, mu and R and rises with alpha, so the optimum sits at the
 * bounds that maximise n mu R / sin(alpha): n = 4 (the integer enumerated), mu = 0.12,
 * R = 0.05, alpha = 0.1, whatever the starts.
 */
static void without_limits_the_optimum_sits_at_the_bounds(void **state) {
    (void)state;
    const double T = 0.2;
    char body[2048];
    snprintf(body, sizeof body,
             "{" SYS_JSON ",\"actuation\":{\"shift_force\":200,\"linkage\":{\"ratio\":1.5,"
             "\"efficiency\":0.92},\"cones\":{\"count\":2,\"mean_radius\":0.04,\"half_angle\":"
             "0.15,\"friction\":0.08}},\"optimize\":{\"objective\":{\"minimize\":\"shift_force\","
             "\"target\":{\"t_s\":%.17g}},\"variables\":["
             "{\"parameter\":\"/actuation/cones/count\",\"min\":1,\"max\":4,\"integer\":true},"
             "{\"parameter\":\"/actuation/cones/friction\",\"min\":0.06,\"max\":0.12},"
             "{\"parameter\":\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.05},"
             "{\"parameter\":\"/actuation/cones/half_angle\",\"min\":0.1,\"max\":0.2}],"
             "\"starts\":3}}",
             T);
    int st;
    cJSON *d = optimize(body, &st);
    assert_int_equal(st, 200);
    assert_true(var_value(d, 0) == 4.0);
    assert_close(var_value(d, 1), 0.12, 1e-12);
    assert_close(var_value(d, 2), 0.05, 1e-12);
    assert_close(var_value(d, 3), 0.1, 1e-12);
    double force = (LOAD + IMPULSE / T) * sin(0.1) / (4.0 * 0.12 * 0.05 * LINKAGE);
    assert_close(test_num(d, "objective.value"), force, 1e-9);
    assert_close(test_num(d, "figures.t_s"), T, 1e-9);
    /* the optimum request holds that force and, sent to /v1/plan, synchronizes at the target */
    cJSON *opt = cJSON_GetObjectItemCaseSensitive(d, "optimum");
    cJSON *sf = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(opt, "actuation"),
                                                 "shift_force");
    assert_close(sf->valuedouble, force, 1e-9);
    assert_null(cJSON_GetObjectItemCaseSensitive(opt, "optimize"));
    char *again = cJSON_PrintUnformatted(opt);
    cJSON *plan = test_ask(API_PLAN, again, &st);
    assert_int_equal(st, 200);
    assert_close(test_num(plan, "t_s"), T, 1e-9);
    cJSON_free(again);
    cJSON_Delete(plan);
    cJSON_Delete(d);
}

/*
 * Least shift force for a target with only the pressure limit: at the least force for T,
 * M_F = L + impulse/T is fixed, F_axial = M_F sin(alpha) / (n mu R), so the pressure is
 * M_F / (2 pi n mu R^2 b): independent of alpha and least at the largest R. The force wants
 * alpha low and R high too, so the optimum sits on the bounds (alpha = 0.1, R = 0.05) and the
 * pressure limit is inactive there (multiplier 0) whenever any design meets it; when the limit is
 * below the pressure at R = 0.05, no design of the box meets it and the answer says infeasible.
 */
static void the_pressure_limit_is_inactive_at_the_least_force(void **state) {
    (void)state;
    const double T = 0.2, b = 0.006, n = 3.0, mu = 0.09, R = 0.05;
    double mf = LOAD + IMPULSE / T, p_best = mf / (2.0 * M_PI * n * mu * R * R * b);
    const double factors[2] = {1.5, 0.8};
    for (int k = 0; k < 2; k++) {
        char body[2048];
        snprintf(body, sizeof body,
                 "{" SYS_JSON ",\"actuation\":{\"shift_force\":200,\"linkage\":{\"ratio\":1.5,"
                 "\"efficiency\":0.92},\"cones\":{\"count\":3,\"mean_radius\":0.04,\"half_angle\":"
                 "0.15,\"friction\":0.09,\"width\":0.006},\"limits\":{\"pressure\":%.17g}},"
                 "\"optimize\":{\"objective\":{\"minimize\":\"shift_force\",\"target\":{\"t_s\":"
                 "%.17g}},\"variables\":["
                 "{\"parameter\":\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.05},"
                 "{\"parameter\":\"/actuation/cones/half_angle\",\"min\":0.1,\"max\":0.2}]}}",
                 factors[k] * p_best, T);
        int st;
        cJSON *d = optimize(body, &st);
        assert_int_equal(st, 200);
        const cJSON *p = constraint(d, 0);
        assert_string_equal(cJSON_GetObjectItemCaseSensitive(p, "given_at")->valuestring,
                            "/actuation/limits/pressure");
        if (k == 0) {
            assert_true(flag(d, "feasible"));
            assert_close(var_value(d, 0), R, 1e-12);
            assert_close(var_value(d, 1), 0.1, 1e-12);
            double force = mf * sin(0.1) / (n * mu * R * LINKAGE);
            assert_close(test_num(d, "objective.value"), force, 1e-9);
            assert_close(test_num(p, "value"), p_best, 1e-9);
            assert_false(flag(p, "active"));
            assert_true(test_num(p, "multiplier") == 0.0);
        } else {
            assert_false(flag(d, "feasible"));
            assert_false(flag(p, "met"));
            /* the least violating design is the least pressure's: R at its bound */
            assert_close(var_value(d, 0), R, 1e-9);
        }
        cJSON_Delete(d);
    }
}

/*
 * Least t_s at a given force with the pressure limit: t_s = impulse / (k F_a - L) falls with
 * k = n mu R / sin(alpha), while the pressure F_a / (sin(alpha) 2 pi R b) rises as alpha falls.
 * Both want R high, so R = 0.05 and alpha sits on the pressure limit:
 * sin(alpha*) = F_a / (2 pi b p_lim R) (0.1220 here, inside [0.1, 0.3]).
 */
static void least_time_at_a_force_sits_on_the_pressure_limit(void **state) {
    (void)state;
    const double F = 200.0, b = 0.006, n = 3.0, mu = 0.09, R = 0.05, p_lim = 1.2e6;
    double fa = F * LINKAGE, s = fa / (2.0 * M_PI * b * p_lim * R), alpha = asin(s);
    double t_s = IMPULSE / (n * mu * R / s * fa - LOAD);
    char body[2048];
    snprintf(body, sizeof body,
             "{" SYS_JSON ",\"actuation\":{\"shift_force\":%.17g,\"linkage\":{\"ratio\":1.5,"
             "\"efficiency\":0.92},\"cones\":{\"count\":3,\"mean_radius\":0.04,\"half_angle\":0.2,"
             "\"friction\":0.09,\"width\":0.006},\"limits\":{\"pressure\":%.17g}},"
             "\"optimize\":{\"objective\":{\"minimize\":\"t_s\"},\"variables\":["
             "{\"parameter\":\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.05},"
             "{\"parameter\":\"/actuation/cones/half_angle\",\"min\":0.1,\"max\":0.3}]}}",
             F, p_lim);
    int st;
    cJSON *d = optimize(body, &st);
    assert_int_equal(st, 200);
    assert_true(flag(d, "feasible"));
    assert_close(var_value(d, 0), R, 1e-12);
    assert_close(var_value(d, 1), alpha, 1e-7);
    assert_close(test_num(d, "objective.value"), t_s, 1e-7);
    const cJSON *p = constraint(d, 0);
    assert_true(flag(p, "active"));
    assert_true(test_num(p, "multiplier") > 0.0);
    cJSON_Delete(d);
}

/* ---- Three variables, two active constraints: a grid of 22^3 points and the KKT conditions -- */

typedef struct {
    double t_s, pressure, area;
} design3;

#define F3     200.0
#define N3     3.0
#define MU3    0.09
#define P_LIM3 1.2e6
#define A_MAX3 0.0045

/* The closed forms at (R, alpha, b). */
static design3 closed3(double R, double alpha, double b) {
    double fa = F3 * LINKAGE, k = N3 * MU3 * R / sin(alpha);
    return (design3){.t_s = IMPULSE / (k * fa - LOAD),
                     .pressure = fa / (sin(alpha) * 2.0 * M_PI * R * b),
                     .area = N3 * 2.0 * M_PI * R * b};
}

/* Their exact gradients in (R, alpha, b). */
static void gradients3(double R, double alpha, double b, double gt[3], double gp[3], double ga[3]) {
    double fa = F3 * LINKAGE, s = sin(alpha), c = cos(alpha);
    double k = N3 * MU3 * R / s, den = k * fa - LOAD;
    double dk[3] = {N3 * MU3 / s, -N3 * MU3 * R * c / (s * s), 0.0};
    double p = fa / (s * 2.0 * M_PI * R * b);
    for (int j = 0; j < 3; j++) {
        gt[j] = -IMPULSE * fa * dk[j] / (den * den);
    }
    gp[0] = -p / R;
    gp[1] = -p * c / s;
    gp[2] = -p / b;
    ga[0] = N3 * 2.0 * M_PI * b;
    ga[1] = 0.0;
    ga[2] = N3 * 2.0 * M_PI * R;
}

static const double lo3[3] = {0.03, 0.1, 0.004}, hi3[3] = {0.05, 0.3, 0.010};

/*
 * min t_s over R in [0.03, 0.05], alpha in [0.1, 0.3], b in [0.004, 0.010] with pressure <= 1.2
 * MPa and cone_area <= 0.0045 m^2. Independently of the program: a grid of 22^3 = 10 648
 * points of the closed forms, and the first-order conditions from their exact gradients.
 * Derived: both constraints active (R b = A / (2 pi n), sin alpha = F_a n / (p A)), R on its
 * upper bound.
 */
static void three_variables_agree_with_the_grid_and_kkt(void **state) {
    (void)state;
    char body[2048];
    snprintf(body, sizeof body,
             "{" SYS_JSON ",\"actuation\":{\"shift_force\":%.17g,\"linkage\":{\"ratio\":1.5,"
             "\"efficiency\":0.92},\"cones\":{\"count\":3,\"mean_radius\":0.04,\"half_angle\":0.2,"
             "\"friction\":0.09,\"width\":0.006}},"
             "\"optimize\":{\"objective\":{\"minimize\":\"t_s\"},\"variables\":["
             "{\"parameter\":\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.05},"
             "{\"parameter\":\"/actuation/cones/half_angle\",\"min\":0.1,\"max\":0.3},"
             "{\"parameter\":\"/actuation/cones/width\",\"min\":0.004,\"max\":0.010}],"
             "\"constraints\":[{\"figure\":\"pressure\",\"max\":%.17g},"
             "{\"figure\":\"cone_area\",\"max\":%.17g}],\"starts\":6}}",
             F3, P_LIM3, A_MAX3);
    int st;
    cJSON *d = optimize(body, &st);
    assert_int_equal(st, 200);
    assert_true(flag(d, "feasible"));
    double x[3] = {var_value(d, 0), var_value(d, 1), var_value(d, 2)};
    design3 at = closed3(x[0], x[1], x[2]);
    assert_close(test_num(d, "objective.value"), at.t_s, 1e-9); /* the model is the closed form */
    /* the grid: its best feasible point, and the objective's largest change over one cell */
    const int G = 22;
    double best = HUGE_VAL, bx[3] = {0, 0, 0}, h[3];
    for (int j = 0; j < 3; j++) {
        h[j] = (hi3[j] - lo3[j]) / (G - 1);
    }
    for (int i = 0; i < G; i++) {
        for (int j = 0; j < G; j++) {
            for (int k = 0; k < G; k++) {
                double g[3] = {lo3[0] + i * h[0], lo3[1] + j * h[1], lo3[2] + k * h[2]};
                design3 q = closed3(g[0], g[1], g[2]);
                if (q.pressure <= P_LIM3 && q.area <= A_MAX3 && q.t_s < best) {
                    best = q.t_s;
                    memcpy(bx, g, sizeof bx);
                }
            }
        }
    }
    assert_true(isfinite(best));
    double gt[3], gp[3], ga[3];
    gradients3(x[0], x[1], x[2], gt, gp, ga);
    double resolution = 0.0;
    for (int j = 0; j < 3; j++) {
        resolution += fabs(gt[j]) * h[j];
    }
    assert_true(at.t_s <= best * (1.0 + 1e-12)); /* never worse than the grid */
    assert_true(best - at.t_s <= resolution);    /* and within its resolution */
    for (int j = 0; j < 3; j++) {
        assert_true(fabs(x[j] - bx[j]) <= h[j]);
    }
    /* feasibility and complementary slackness: both constraints active, within 1e-6 */
    assert_true(at.pressure <= P_LIM3 * (1.0 + 1e-7) && at.area <= A_MAX3 * (1.0 + 1e-7));
    assert_true(fabs(at.pressure - P_LIM3) <= 1e-6 * P_LIM3);
    assert_true(fabs(at.area - A_MAX3) <= 1e-6 * A_MAX3);
    assert_close(x[0], hi3[0], 1e-12);
    /* stationarity with the answer's multipliers and the exact gradients:
     * grad t + l_p grad p + l_a grad A + mu_R e_R = 0, every multiplier >= 0 */
    double lp = test_num(constraint(d, 0), "multiplier"),
           la = test_num(constraint(d, 1), "multiplier");
    double mr = test_num(d, "variables.0.bound_multiplier");
    assert_true(lp > 0.0 && la > 0.0 && mr >= 0.0);
    assert_true(flag(constraint(d, 0), "active") && flag(constraint(d, 1), "active"));
    double r2 = 0.0, g2 = 0.0;
    for (int j = 0; j < 3; j++) {
        double r = gt[j] + lp * gp[j] + la * ga[j] + (j == 0 ? mr : 0.0);
        r2 += r * r;
        g2 += gt[j] * gt[j];
    }
    assert_true(sqrt(r2 / g2) <= 1e-6);
    /* the answer's gradient is the exact one */
    for (int j = 0; j < 3; j++) {
        char path[32];
        snprintf(path, sizeof path, "gradient.%d", j);
        assert_close_abs(test_num(d, path), gt[j], 1e-6, sqrt(g2));
    }
    cJSON_Delete(d);
}

/* With its time spent before it began, the first run still makes progress (its start is
 * evaluated) and the others are counted out: a 200 that says so. */
static void a_spent_budget_ends_the_runs_with_progress(void **state) {
    (void)state;
    size_t len;
    char *body = test_read_file("api/examples/optimize-triple-cone-ramp.json", &len);
    api_limits lim = api_limits_default();
    lim.deadline = api_monotonic_s() - 1.0;
    api_response r;
    api_handle(API_OPTIMIZE, body, len, &lim, &r);
    assert_int_equal(r.status, 200);
    cJSON *d = cJSON_ParseWithLength(r.body.data, r.body.len);
    assert_false(flag(d, "complete"));
    assert_true(test_num(d, "runs_made") == 1.0 && test_num(d, "runs") == 12.0);
    /* run 0 is one cone from the request's other values: its start evaluated, nothing after */
    assert_true(test_num(d, "variables.3.value") == 1.0);
    assert_true(test_num(d, "run_results.0.evaluations") >= 1.0);
    assert_true(isfinite(test_num(d, "objective.value")));
    cJSON_Delete(d);
    api_response_free(&r);
    free(body);
}

static void bad_problems_are_refused_at_their_pointers(void **state) {
    (void)state;
    const char *act = "\"actuation\":{\"shift_force\":200,\"cones\":{\"count\":3,\"mean_radius\":"
                      "0.04,\"half_angle\":0.2,\"friction\":0.09}}";
    const struct {
        const char *opt, *pointer;
    } cases[] = {
        {"{\"objective\":{\"minimize\":\"t_s\"}}", "/optimize/variables"},
        {"{\"objective\":{\"minimize\":\"speed\"},\"variables\":[{\"parameter\":"
         "\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.05}]}",
         "/optimize/objective/minimize"},
        {"{\"objective\":{\"minimize\":\"shift_force\"},\"variables\":[{\"parameter\":"
         "\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.05}]}",
         "/optimize/objective/target"},
        {"{\"objective\":{\"minimize\":\"t_s\"},\"variables\":[{\"parameter\":"
         "\"/actuation/cones/nope\",\"min\":0.03,\"max\":0.05}]}",
         "/optimize/variables/0/parameter"},
        {"{\"objective\":{\"minimize\":\"t_s\"},\"variables\":[{\"parameter\":"
         "\"/actuation/cones/mean_radius\",\"min\":0.05,\"max\":0.03}]}",
         "/optimize/variables/0/max"},
        {"{\"objective\":{\"minimize\":\"t_s\"},\"variables\":[{\"parameter\":"
         "\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.05}],\"constraints\":[{"
         "\"figure\":\"pressure\",\"max\":1e6}]}",
         "/optimize/constraints/0/figure"},
        {"{\"objective\":{\"minimize\":\"t_s\"},\"variables\":[{\"parameter\":"
         "\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.05}],\"starts\":65}",
         "/optimize/starts"},
        {"{\"objective\":{\"minimize\":\"t_s\"},\"variables\":[{\"parameter\":"
         "\"/actuation/cones/count\",\"min\":1.5,\"max\":3,\"integer\":true}]}",
         "/optimize/variables/0/min"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char body[1024];
        snprintf(body, sizeof body, "{" SYS_JSON ",%s,\"optimize\":%s}", act, cases[i].opt);
        test_expect_problem(API_OPTIMIZE, body, cases[i].pointer, i);
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(without_limits_the_optimum_sits_at_the_bounds),
        cmocka_unit_test(the_pressure_limit_is_inactive_at_the_least_force),
        cmocka_unit_test(least_time_at_a_force_sits_on_the_pressure_limit),
        cmocka_unit_test(three_variables_agree_with_the_grid_and_kkt),
        cmocka_unit_test(a_spent_budget_ends_the_runs_with_progress),
        cmocka_unit_test(bad_problems_are_refused_at_their_pointers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
