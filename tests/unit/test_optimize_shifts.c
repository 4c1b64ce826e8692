/* test_optimize_shifts.c - /v1/optimize over a shift and a gearbox against grids of the endpoints.
 */
#include "helpers.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static cJSON *read_example(const char *name) {
    char path[128];
    snprintf(path, sizeof path, "api/examples/%s", name);
    char *text = test_read_file(path, NULL);
    cJSON *root = cJSON_Parse(text);
    free(text);
    assert_non_null(root);
    return root;
}

/* The member at a JSON Pointer of plain names and indices (no escapes). */
static cJSON *at(cJSON *root, const char *pointer) {
    char key[64];
    cJSON *n = root;
    for (const char *p = pointer; n != NULL && *p == '/';) {
        size_t len = strcspn(p + 1, "/");
        assert_true(len < sizeof key);
        memcpy(key, p + 1, len);
        key[len] = '\0';
        n = cJSON_IsArray(n) ? cJSON_GetArrayItem(n, atoi(key))
                             : cJSON_GetObjectItemCaseSensitive(n, key);
        p += len + 1;
    }
    assert_non_null(n);
    return n;
}

static cJSON *ask(api_endpoint ep, const cJSON *root, int *st) {
    char *body = cJSON_PrintUnformatted(root);
    cJSON *d = test_ask(ep, body, st);
    cJSON_free(body);
    return d;
}

static cJSON *variable(const char *pointer, double lo, double hi) {
    cJSON *v = cJSON_CreateObject();
    cJSON_AddStringToObject(v, "parameter", pointer);
    cJSON_AddNumberToObject(v, "min", lo);
    cJSON_AddNumberToObject(v, "max", hi);
    return v;
}

static cJSON *constraint(const char *figure, const char *sense, double bound) {
    cJSON *c = cJSON_CreateObject();
    cJSON_AddStringToObject(c, "figure", figure);
    cJSON_AddNumberToObject(c, sense, bound);
    return c;
}

/* The gearbox of the layshaft example cut to S1/2's two shifts (1 -> 2 and 2 -> 1) at -20 degC. */
static cJSON *two_shifts(void) {
    cJSON *g = read_example("gearbox-layshaft.json");
    cJSON *shifts = cJSON_Parse("[{\"from\":\"1\",\"to\":\"2\"},{\"from\":\"2\",\"to\":\"1\"}]");
    cJSON_ReplaceItemInObjectCaseSensitive(g, "shifts", shifts);
    cJSON_ReplaceItemInObjectCaseSensitive(at(g, "/oil"), "temperatures", cJSON_Parse("[-20]"));
    return g;
}

#define F_AT   "/synchronizers/0/actuation/shift_force"
#define R_AT   "/synchronizers/0/actuation/cones/mean_radius"
#define POWER  4.5e5 /* W/m^2: binds on the upshift (the matrix's row 0) */
#define GRID_N 30

/* One design of the two-shift gearbox through /v1/gearbox itself, row by row: the worst t_s and
 * the worst peak power per area over the shifts; the row of each. */
typedef struct {
    double t_s, power;
    int t_row, p_row;
} worst_rows;

static worst_rows rows_of(const cJSON *answer) {
    worst_rows w = {-HUGE_VAL, -HUGE_VAL, -1, -1};
    const cJSON *rows = cJSON_GetObjectItemCaseSensitive(answer, "rows");
    assert_int_equal(cJSON_GetArraySize(rows), 2);
    int i = 0;
    const cJSON *r;
    cJSON_ArrayForEach(r, rows) {
        assert_int_equal(test_num(r, "status"), 200);
        double t = test_num(r, "t_s"), p = test_num(r, "power_per_area_peak");
        if (t > w.t_s) {
            w.t_s = t;
            w.t_row = i;
        }
        if (p > w.power) {
            w.power = p;
            w.p_row = i;
        }
        i++;
    }
    return w;
}

static worst_rows gearbox_at(cJSON *g, double force, double radius) {
    cJSON_SetNumberValue(at(g, F_AT), force);
    cJSON_SetNumberValue(at(g, R_AT), radius);
    int st;
    cJSON *a = ask(API_GEARBOX, g, &st);
    assert_int_equal(st, 200);
    worst_rows w = rows_of(a);
    cJSON_Delete(a);
    return w;
}

/*
 * The least worst-shift t_s of S1/2 over its two shifts with the peak power per area at most
 * POWER on every shift. More force or radius shortens both shifts and heats both cones: the
 * downshift (2 -> 1, row 1) is the slower one, the upshift (1 -> 2, row 0) the one whose power
 * is the higher, so the objective is one shift's and the binding constraint the other's. The
 * answer agrees with a 30 x 30 grid of /v1/gearbox answers, each judged row by row here (never
 * worse than its best feasible point, within one cell of it), and its optimum, sent back to
 * /v1/gearbox, holds the limit on each row with the power active.
 */
static void a_gearbox_optimum_agrees_with_a_grid_of_the_matrix(void **state) {
    (void)state;
    const double f_lo = 200.0, f_hi = 600.0, r_lo = 0.03, r_hi = 0.045;
    cJSON *g = two_shifts();
    cJSON *opt = cJSON_AddObjectToObject(g, "optimize");
    cJSON_AddItemToObject(opt, "objective", cJSON_Parse("{\"minimize\":\"t_s\"}"));
    cJSON *vars = cJSON_AddArrayToObject(opt, "variables");
    cJSON_AddItemToArray(vars, variable(F_AT, f_lo, f_hi));
    cJSON_AddItemToArray(vars, variable(R_AT, r_lo, r_hi));
    cJSON *cons = cJSON_AddArrayToObject(opt, "constraints");
    cJSON_AddItemToArray(cons, constraint("power_per_area", "max", POWER));
    cJSON_AddNumberToObject(opt, "starts", 4);
    int st;
    cJSON *d = ask(API_OPTIMIZE, g, &st);
    assert_int_equal(st, 200);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(d, "feasible")));
    double best = test_num(d, "objective.value");

    /* the grid, each point's rows judged here */
    cJSON *plain = two_shifts();
    double grid_best = HUGE_VAL, step = 0.0, prev = NAN;
    for (int i = 0; i < GRID_N; i++) {
        for (int j = 0; j < GRID_N; j++) {
            double f = f_lo + (f_hi - f_lo) * i / (GRID_N - 1);
            double r = r_lo + (r_hi - r_lo) * j / (GRID_N - 1);
            worst_rows w = gearbox_at(plain, f, r);
            if (isfinite(prev)) {
                step = fmax(step, fabs(w.t_s - prev)); /* the objective's change over one cell */
            }
            prev = j + 1 < GRID_N ? w.t_s : (double)NAN;
            if (w.power <= POWER && w.t_s < grid_best) {
                grid_best = w.t_s;
            }
        }
    }
    assert_true(isfinite(grid_best));
    assert_true(best <= grid_best * (1.0 + 1e-9));
    assert_true(best >= grid_best - step);

    /* the optimum shift by shift: /v1/gearbox's rows of the optimum request */
    cJSON *optimum = cJSON_GetObjectItemCaseSensitive(d, "optimum");
    assert_null(cJSON_GetObjectItemCaseSensitive(optimum, "optimize"));
    cJSON *a = ask(API_GEARBOX, optimum, &st);
    assert_int_equal(st, 200);
    worst_rows w = rows_of(a);
    assert_close(w.t_s, best, 1e-9);
    assert_true(w.power <= POWER * (1.0 + 1e-7));
    assert_close(w.power, POWER, 1e-5); /* the power is active ... */
    assert_int_equal(w.t_row, 1);       /* ... on the upshift, the objective the downshift's */
    assert_int_equal(w.p_row, 0);
    const cJSON *c0 = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(d, "constraints"), 0);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(c0, "active")));
    assert_true(test_num(c0, "multiplier") > 0.0);
    assert_true(test_num(d, "stationarity") < 1e-4);
    cJSON_Delete(a);
    cJSON_Delete(plain);
    cJSON_Delete(d);
    cJSON_Delete(g);
}

/*
 * The least shift time of a whole shift (the triple-cone example, /v1/shift) over the cone angle
 * and the sleeve's mass, with the cone's self-release tan(alpha) - mu >= 0.02 (mu = 0.09, a
 * constant law: alpha >= atan(0.11)). Checked against a 16 x 16 grid of /v1/shift answers, the
 * self-release computed here, and the optimum sent back to /v1/shift.
 */
static void a_shift_optimum_agrees_with_a_grid_of_shifts(void **state) {
    (void)state;
    const double a_lo = 0.09, a_hi = 0.14, m_lo = 1.0, m_hi = 3.0, margin = 0.02, mu = 0.09;
    cJSON *s = read_example("shift-triple-cone.json");
    cJSON_SetNumberValue(at(s, "/shift/samples"), 0);
    cJSON *plain = cJSON_Duplicate(s, true);
    cJSON *opt = cJSON_AddObjectToObject(s, "optimize");
    cJSON_AddItemToObject(opt, "objective", cJSON_Parse("{\"minimize\":\"shift_time\"}"));
    cJSON *vars = cJSON_AddArrayToObject(opt, "variables");
    cJSON_AddItemToArray(vars, variable("/actuation/cones/half_angle", a_lo, a_hi));
    cJSON_AddItemToArray(vars, variable("/shift/mass", m_lo, m_hi));
    cJSON *cons = cJSON_AddArrayToObject(opt, "constraints");
    cJSON_AddItemToArray(cons, constraint("self_release", "min", margin));
    cJSON_AddNumberToObject(opt, "starts", 3);
    int st;
    cJSON *d = ask(API_OPTIMIZE, s, &st);
    assert_int_equal(st, 200);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(d, "feasible")));
    double best = test_num(d, "objective.value");
    assert_true(best < test_num(d, "objective.before"));

    const int n = 16;
    double grid_best = HUGE_VAL, step = 0.0;
    for (int i = 0; i < n; i++) {
        double prev = NAN;
        for (int j = 0; j < n; j++) {
            double alpha = a_lo + (a_hi - a_lo) * i / (n - 1);
            double mass = m_lo + (m_hi - m_lo) * j / (n - 1);
            cJSON_SetNumberValue(at(plain, "/actuation/cones/half_angle"), alpha);
            cJSON_SetNumberValue(at(plain, "/shift/mass"), mass);
            cJSON *a = ask(API_SHIFT, plain, &st);
            assert_int_equal(st, 200);
            double t = test_num(a, "shift_time");
            step = isfinite(prev) ? fmax(step, fabs(t - prev)) : step;
            prev = t;
            if (tan(alpha) - mu >= margin && t < grid_best) {
                grid_best = t;
            }
            cJSON_Delete(a);
        }
    }
    assert_true(best <= grid_best * (1.0 + 1e-9));
    /* the angle's own cell too: the grid's feasible angles start up to one cell above atan */
    assert_true(best >= grid_best - 2.0 * step);

    cJSON *optimum = cJSON_GetObjectItemCaseSensitive(d, "optimum");
    double alpha = test_num(optimum, "actuation.cones.half_angle");
    assert_true(tan(alpha) - mu >= margin * (1.0 - 1e-7));
    cJSON *a = ask(API_SHIFT, optimum, &st);
    assert_int_equal(st, 200);
    assert_close(test_num(a, "shift_time"), best, 1e-12);
    cJSON_Delete(a);
    cJSON_Delete(plain);
    cJSON_Delete(d);
    cJSON_Delete(s);
}

/* Every figure of a shift against /v1/shift's answer of the same request. */
static void a_shifts_figures_are_its_answers(void **state) {
    (void)state;
    cJSON *s = read_example("shift-bump-distribution.json");
    cJSON_SetNumberValue(at(s, "/shift/samples"), 0);
    int st;
    cJSON *shift = ask(API_SHIFT, s, &st);
    assert_int_equal(st, 200);
    cJSON_AddItemToObject(s, "optimize",
                          cJSON_Parse("{\"objective\":{\"minimize\":\"bump_probability\"},"
                                      "\"variables\":[{\"parameter\":\"/shift/dog/chamfer_angle\","
                                      "\"min\":0.85,\"max\":0.95}],\"starts\":1}"));
    cJSON *d = ask(API_OPTIMIZE, s, &st);
    assert_int_equal(st, 200);
    assert_close(test_num(d, "figures_before.shift_time"), test_num(shift, "shift_time"), 1e-15);
    assert_close(test_num(d, "figures_before.sync_force_peak"),
                 test_num(shift, "sync_force_peak.force"), 1e-15);
    assert_close(test_num(d, "figures_before.second_bump_peak"),
                 test_num(shift, "second_bump.peak"), 1e-15);
    assert_close(test_num(d, "figures_before.second_bump_share"),
                 test_num(shift, "second_bump.share"), 1e-15);
    assert_close(test_num(d, "figures_before.bump_probability"),
                 test_num(shift, "second_bump_distribution.bump_probability"), 1e-15);
    assert_close(test_num(d, "figures_before.t_s"), test_num(shift, "synchronization.plan.t_s"),
                 1e-15);
    cJSON_Delete(d);
    cJSON_Delete(shift);
    cJSON_Delete(s);
}

static void bad_problems_are_refused_at_their_pointers(void **state) {
    (void)state;
    const char *r = "{\"parameter\":\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.05}";
    const char *gr = "{\"parameter\":\"" R_AT "\",\"min\":0.03,\"max\":0.05}";
    const struct {
        const char *example, *opt, *pointer;
    } cases[] = {
        /* a plan has no shift figures */
        {"optimize-triple-cone-ramp.json",
         "{\"objective\":{\"minimize\":\"t_s\"},\"variables\":[%s],\"constraints\":[{\"figure\":"
         "\"second_bump_peak\",\"max\":100}]}",
         "/optimize/constraints/0/figure"},
        /* a shift without a distribution has no bump probability, and takes no target */
        {"shift-triple-cone.json",
         "{\"objective\":{\"minimize\":\"bump_probability\"},"
         "\"variables\":[%s]}",
         "/optimize/objective/minimize"},
        {"shift-triple-cone.json",
         "{\"objective\":{\"minimize\":\"shift_force\",\"target\":{\"t_s\":0.1}},"
         "\"variables\":[%s]}",
         "/optimize/objective/target"},
        {"shift-triple-cone.json",
         "{\"objective\":{\"minimize\":\"t_s\"},\"variables\":[{\"parameter\":\"/shift/nope\","
         "\"min\":1,\"max\":2}]}",
         "/optimize/variables/0/parameter"},
        /* a gearbox: only its rows' figures, no target, pointers into it */
        {"gearbox-layshaft.json",
         "{\"objective\":{\"minimize\":\"shift_time\"},\"variables\":[%s]}",
         "/optimize/objective/minimize"},
        {"gearbox-layshaft.json",
         "{\"objective\":{\"minimize\":\"t_s\"},\"variables\":[%s],\"constraints\":[{\"figure\":"
         "\"self_release\",\"min\":0.01}]}",
         "/optimize/constraints/0/figure"},
        {"gearbox-layshaft.json",
         "{\"objective\":{\"minimize\":\"t_s\",\"target\":{\"t_s\":0.2}},\"variables\":[%s]}",
         "/optimize/objective/target"},
        {"gearbox-layshaft.json",
         "{\"objective\":{\"minimize\":\"t_s\"},\"variables\":[{\"parameter\":"
         "\"/synchronizers/9/actuation/shift_force\",\"min\":1,\"max\":2}]}",
         "/optimize/variables/0/parameter"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        cJSON *root = read_example(cases[i].example);
        cJSON_DeleteItemFromObjectCaseSensitive(root, "optimize");
        char opt[1024];
        const char *hole = strstr(cases[i].opt, "%s");
        int head = hole ? (int)(hole - cases[i].opt) : (int)strlen(cases[i].opt);
        snprintf(opt, sizeof opt, "%.*s%s%s", head, cases[i].opt, hole ? (i < 4 ? r : gr) : "",
                 hole ? hole + 2 : "");
        cJSON_AddItemToObject(root, "optimize", cJSON_Parse(opt));
        char *body = cJSON_PrintUnformatted(root);
        test_expect_problem(API_OPTIMIZE, body, cases[i].pointer, i);
        cJSON_free(body);
        cJSON_Delete(root);
    }
    /* a gearbox that /v1/gearbox refuses is refused as it refuses it */
    cJSON *g = read_example("gearbox-layshaft.json");
    cJSON_SetNumberValue(at(g, "/synchronizers/0/ring_inertia"), -1.0);
    char opt[512];
    snprintf(opt, sizeof opt, "{\"objective\":{\"minimize\":\"t_s\"},\"variables\":[%s]}", gr);
    cJSON_AddItemToObject(g, "optimize", cJSON_Parse(opt));
    char *body = cJSON_PrintUnformatted(g);
    test_expect_problem(API_OPTIMIZE, body, "/synchronizers/0/ring_inertia", 99);
    cJSON_free(body);
    cJSON_Delete(g);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_gearbox_optimum_agrees_with_a_grid_of_the_matrix),
        cmocka_unit_test(a_shift_optimum_agrees_with_a_grid_of_shifts),
        cmocka_unit_test(a_shifts_figures_are_its_answers),
        cmocka_unit_test(bad_problems_are_refused_at_their_pointers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
