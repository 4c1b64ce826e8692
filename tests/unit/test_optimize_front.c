/* test_optimize_front.c - /v1/optimize's Pareto front against its closed form and a brute grid. */
#include "helpers.h"
#include "optimize_fixture.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/*
 * The system of test_optimize.c: constant loads L = 6 N*m, so the least control torque for a
 * target T is M_F = L + impulse / T (eqs. 14-16 with constant profiles). A design of n cones of
 * mean radius R, width b, half angle alpha and friction mu then needs the shift force
 *     F(R, alpha) = M_F sin(alpha) / (n mu R * linkage)
 * (falling with the design's n mu R / sin(alpha)); its cone area is A = 2 pi n R b and its
 * contact pressure p = M_F / (2 pi n mu R^2 b) (the axial force over sin(alpha) 2 pi R b).
 *
 * The front of (least F, least A) under p <= p_max over R in [R_lo, R_hi], b in [b_lo, b_hi],
 * alpha in [a_lo, a_hi]: F wants alpha = a_lo whatever else (A and p do not depend on alpha).
 * At fixed R the least area is at the least b the pressure allows, b = max(b_lo, c / R^2) with
 * c = M_F / (2 pi n mu p_max), so A(R) = 2 pi n max(R b_lo, c / R): falling in R below
 * R_p = sqrt(c / b_lo), rising above. The least area is at R_p (the pressure limit active), the
 * least force at R_hi; between them b = b_lo and F A = M_F sin(a_lo) 2 pi b_lo / (mu linkage):
 * the front is that hyperbola for R in [R_p, R_hi].
 */

static const double T = 0.2, N = 3.0, MU = 0.09, R_LO = 0.03, R_HI = 0.05, B_LO = 0.004,
                    B_HI = 0.01, A_LO = 0.1, A_HI = 0.2, R_P = 0.04;

static double mf(void) {
    return LOAD + IMPULSE / T;
}
static double p_max(void) { /* the pressure limit that puts R_p at 0.04 */
    return mf() / (2.0 * M_PI * N * MU * R_P * R_P * B_LO);
}
static double force(double R, double alpha) {
    return mf() * sin(alpha) / (N * MU * R * LINKAGE);
}
static double area(double R, double b) {
    return 2.0 * M_PI * N * R * b;
}
static double pressure(double R, double b) {
    return mf() / (2.0 * M_PI * N * MU * R * R * b);
}

/* The front's request: points levels, starts, the budget's deadline when spent. */
static cJSON *front_answer(int points, bool spent, api_format fmt, char **text) {
    char body[2048];
    snprintf(body, sizeof body,
             "{" SYS_JSON ",\"actuation\":{\"shift_force\":200,\"linkage\":{\"ratio\":1.5,"
             "\"efficiency\":0.92},\"cones\":{\"count\":3,\"mean_radius\":0.045,\"half_angle\":"
             "0.15,\"friction\":0.09,\"width\":0.006},\"limits\":{\"pressure\":%.17g}},"
             "\"optimize\":{\"objective\":{\"minimize\":[\"shift_force\",\"cone_area\"],"
             "\"target\":{\"t_s\":%.17g},\"points\":%d},\"variables\":["
             "{\"parameter\":\"/actuation/cones/mean_radius\",\"min\":%g,\"max\":%g},"
             "{\"parameter\":\"/actuation/cones/width\",\"min\":%g,\"max\":%g},"
             "{\"parameter\":\"/actuation/cones/half_angle\",\"min\":%g,\"max\":%g}],"
             "\"starts\":3}}",
             p_max(), T, points, R_LO, R_HI, B_LO, B_HI, A_LO, A_HI);
    api_limits lim = api_limits_default();
    if (spent) {
        lim.deadline = api_monotonic_s() - 1.0;
    }
    api_response r;
    api_handle_format(API_OPTIMIZE, fmt, body, strlen(body), &lim, &r);
    assert_int_equal(r.status, 200);
    cJSON *d = NULL;
    if (fmt == API_FORMAT_JSON) {
        d = cJSON_ParseWithLength(r.body.data, r.body.len);
        assert_non_null(d);
    } else {
        *text = strndup(r.body.data, r.body.len);
    }
    api_response_free(&r);
    return d;
}

static double at(const cJSON *point, const char *member, int k) {
    return cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(point, member), k)->valuedouble;
}

static void every_point_lies_on_the_closed_form_front(void **state) {
    (void)state;
    cJSON *d = front_answer(9, false, API_FORMAT_JSON, NULL);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(d, "complete")));
    const cJSON *front = cJSON_GetObjectItemCaseSensitive(d, "front");
    int n = cJSON_GetArraySize(front);
    assert_true(n >= 8); /* nine levels, none dominated on a hyperbola (a repeat at most) */
    assert_true(test_num(d, "count") == n);
    double product = mf() * sin(A_LO) * 2.0 * M_PI * B_LO / (MU * LINKAGE);
    const cJSON *p;
    cJSON_ArrayForEach(p, front) {
        double F = at(p, "objectives", 0), A = at(p, "objectives", 1);
        double R = at(p, "variables", 0), b = at(p, "variables", 1), alpha = at(p, "variables", 2);
        assert_close(F * A, product, 1e-6);
        assert_close(b, B_LO, 1e-6);
        assert_close(alpha, A_LO, 1e-6);
        assert_true(R >= R_P * (1.0 - 1e-6) && R <= R_HI * (1.0 + 1e-9));
        assert_close(F, force(R, alpha), 1e-6); /* the program's figures are the closed forms' */
        assert_close(A, area(R, b), 1e-9);
        assert_true(A <= test_num(p, "level") * (1.0 + 1e-7)); /* its level met */
        assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(p, "feasible")));
    }
    /* the ends: the least force at R_hi (b at b_lo: the lexicographic end, not any width), the
     * least area at R_p with the pressure limit active there and nowhere else on the front */
    const cJSON *ends = cJSON_GetObjectItemCaseSensitive(d, "ends");
    const cJSON *e0 = cJSON_GetArrayItem(ends, 0), *e1 = cJSON_GetArrayItem(ends, 1);
    assert_close(at(e0, "objectives", 0), force(R_HI, A_LO), 1e-6);
    assert_close(at(e0, "objectives", 1), area(R_HI, B_LO), 1e-6);
    assert_close(at(e1, "objectives", 1), area(R_P, B_LO), 1e-6);
    assert_close(at(e1, "objectives", 0), force(R_P, A_LO), 1e-6);
    assert_string_equal(
        cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(e1, "active"), 0)->valuestring,
        "/actuation/limits/pressure");
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(e0, "active")), 0);
    /* the front spans the two ends */
    assert_close(at(cJSON_GetArrayItem(front, 0), "objectives", 0), force(R_HI, A_LO), 1e-6);
    assert_close(at(cJSON_GetArrayItem(front, n - 1), "objectives", 1), area(R_P, B_LO), 1e-6);
    cJSON_Delete(d);
}

static bool dominates(double f0, double a0, double f1, double a1, double rtol) {
    return f0 <= f1 && a0 <= a1 && (f0 < f1 * (1.0 - rtol) || a0 < a1 * (1.0 - rtol));
}

static void no_point_of_the_answer_dominates_another(void **state) {
    (void)state;
    cJSON *d = front_answer(17, false, API_FORMAT_JSON, NULL);
    const cJSON *front = cJSON_GetObjectItemCaseSensitive(d, "front");
    int n = cJSON_GetArraySize(front);
    assert_true(n >= 2);
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            const cJSON *a = cJSON_GetArrayItem(front, i), *b = cJSON_GetArrayItem(front, j);
            if (i != j) {
                assert_false(dominates(at(a, "objectives", 0), at(a, "objectives", 1),
                                       at(b, "objectives", 0), at(b, "objectives", 1), 1e-9));
            }
        }
    }
    /* what was removed is counted: the candidates (a point per level, the two ends) are the
     * points and the removed (the ends repeat the first and last level's points) */
    assert_true(test_num(d, "removed.dominated") >= 2.0);
    assert_true(test_num(d, "count") + test_num(d, "removed.dominated") +
                    test_num(d, "removed.infeasible") + test_num(d, "removed.not_solved") ==
                17.0 + 2.0);
    cJSON_Delete(d);
}

/*
 * A brute-force grid of 22^3 designs, each judged by the closed forms: its feasible points'
 * non-dominated set is never better than the front, i.e. no grid point dominates a front point
 * by more than the front's tolerance (the grid's points lie on or above the hyperbola).
 */
static void a_brute_force_grid_never_beats_the_front(void **state) {
    (void)state;
    cJSON *d = front_answer(9, false, API_FORMAT_JSON, NULL);
    const cJSON *front = cJSON_GetObjectItemCaseSensitive(d, "front");
    int n = cJSON_GetArraySize(front), k = 22, feasible = 0, nondominated = 0;
    double *gf = malloc(sizeof(double) * (size_t)(k * k * k));
    double *ga = malloc(sizeof(double) * (size_t)(k * k * k));
    assert_non_null(gf);
    assert_non_null(ga);
    for (int i = 0; i < k; i++) {
        for (int j = 0; j < k; j++) {
            for (int l = 0; l < k; l++) {
                double R = R_LO + (R_HI - R_LO) * i / (k - 1.0);
                double b = B_LO + (B_HI - B_LO) * j / (k - 1.0);
                double alpha = A_LO + (A_HI - A_LO) * l / (k - 1.0);
                if (pressure(R, b) <= p_max()) {
                    gf[feasible] = force(R, alpha);
                    ga[feasible++] = area(R, b);
                }
            }
        }
    }
    assert_true(feasible > 1000);
    for (int g = 0; g < feasible; g++) {
        bool dominated = false;
        for (int h = 0; h < feasible && !dominated; h++) {
            dominated = h != g && dominates(gf[h], ga[h], gf[g], ga[g], 0.0) &&
                        (gf[h] < gf[g] || ga[h] < ga[g]);
        }
        if (dominated) {
            continue;
        }
        nondominated++;
        for (int q = 0; q < n; q++) {
            const cJSON *p = cJSON_GetArrayItem(front, q);
            assert_false(
                dominates(gf[g], ga[g], at(p, "objectives", 0), at(p, "objectives", 1), 1e-7));
        }
    }
    assert_true(nondominated >= 3); /* the grid has a front of its own to compare */
    free(gf);
    free(ga);
    cJSON_Delete(d);
}

/* A spent budget: the ends' first runs make progress, the rest is counted out and said. */
static void a_spent_budget_cuts_the_front_short_and_says_so(void **state) {
    (void)state;
    cJSON *d = front_answer(9, true, API_FORMAT_JSON, NULL);
    assert_false(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(d, "complete")));
    assert_true(test_num(d, "runs_made") < test_num(d, "runs"));
    assert_true(test_has_warning(d, "front_incomplete"));
    cJSON_Delete(d);
    char *svg = NULL;
    front_answer(9, true, API_FORMAT_SVG, &svg);
    assert_non_null(strstr(svg, "class=\"warning\" data-code=\"front_incomplete\""));
    free(svg);
}

/* The CSV: a row a point, units in the header, the JSON's numbers; the SVG: every series. */
static void the_csv_and_figure_show_the_front(void **state) {
    (void)state;
    cJSON *d = front_answer(9, false, API_FORMAT_JSON, NULL);
    char *csv = NULL, *svg = NULL;
    front_answer(9, false, API_FORMAT_CSV, &csv);
    front_answer(9, false, API_FORMAT_SVG, &svg);
    const char *head =
        "point,shift_force (N),cone_area (m\u00b2),level_cone_area (m\u00b2),feasible,"
        "/actuation/cones/mean_radius (m),/actuation/cones/width (m),"
        "/actuation/cones/half_angle (rad),active\r\n";
    assert_memory_equal(csv, head, strlen(head));
    const cJSON *front = cJSON_GetObjectItemCaseSensitive(d, "front");
    int rows = 0;
    for (const char *s = csv + strlen(head); *s; s = strchr(s, '\n') + 1) {
        const cJSON *p = cJSON_GetArrayItem(front, rows);
        assert_non_null(p);
        char *end;
        assert_true(strtod(s, &end) == rows);
        assert_true(strtod(end + 1, &end) == at(p, "objectives", 0));
        assert_true(strtod(end + 1, &end) == at(p, "objectives", 1));
        rows++;
    }
    assert_int_equal(rows, cJSON_GetArraySize(front));
    assert_non_null(strstr(csv, ",/actuation/limits/pressure;level\r\n")); /* the area end */
    const char *must[] = {"data-series=\"front\"",
                          "data-series=\"end: least shift_force\"",
                          "data-series=\"end: least cone_area\"",
                          "data-series=\"the request's design\"",
                          "shift_force (N)",
                          "cone_area (m\u00b2)"};
    for (size_t i = 0; i < sizeof must / sizeof must[0]; i++) {
        if (strstr(svg, must[i]) == NULL) {
            fail_msg("the figure lacks %s", must[i]);
        }
    }
    assert_null(strstr(svg, "class=\"warning\"")); /* a complete front warns of nothing */
    /* every front point is drawn: as many dots in the front's series as points */
    const char *series = strstr(svg, "data-series=\"front\""), *close = strstr(series, "</g>");
    int dots = 0;
    for (const char *s = series; (s = strstr(s, "<circle")) != NULL && s < close; s++) {
        dots++;
    }
    assert_int_equal(dots, cJSON_GetArraySize(front));
    free(csv);
    free(svg);
    cJSON_Delete(d);
}

static void bad_fronts_are_refused_at_their_pointers(void **state) {
    (void)state;
    const char *act = "\"actuation\":{\"shift_force\":200,\"cones\":{\"count\":3,\"mean_radius\":"
                      "0.04,\"half_angle\":0.2,\"friction\":0.09}}";
    const char *var = "\"variables\":[{\"parameter\":\"/actuation/cones/mean_radius\",\"min\":"
                      "0.03,\"max\":0.05},{\"parameter\":\"/actuation/cones/count\",\"min\":1,"
                      "\"max\":2,\"integer\":true}]";
    const struct {
        const char *objective, *pointer;
    } cases[] = {
        {"{\"minimize\":[\"t_s\"]}", "/optimize/objective/minimize"},
        {"{\"minimize\":[\"t_s\",\"friction_work\",\"pressure\"]}", "/optimize/objective/minimize"},
        {"{\"minimize\":[\"t_s\",\"speed\"]}", "/optimize/objective/minimize/1"},
        {"{\"minimize\":[3,\"t_s\"]}", "/optimize/objective/minimize/0"},
        {"{\"minimize\":[\"t_s\",\"t_s\"]}", "/optimize/objective/minimize/1"},
        {"{\"minimize\":[\"t_s\",\"friction_work\"],\"points\":1}", "/optimize/objective/points"},
        {"{\"minimize\":[\"t_s\",\"friction_work\"],\"points\":65}", "/optimize/objective/points"},
        {"{\"minimize\":[\"t_s\",\"friction_work\"],\"points\":2.5}", "/optimize/objective/points"},
        {"{\"minimize\":\"t_s\",\"points\":5}", "/optimize/objective/points"},
        {"{\"minimize\":[\"shift_force\",\"t_s\"],\"target\":{\"t_s\":0.2}}",
         "/optimize/objective/minimize"},
        {"{\"minimize\":[\"friction_work\",\"shift_force\"]}", "/optimize/objective/target"},
        {"{\"minimize\":[\"t_s\",\"cone_area\"]}", "/optimize/objective/minimize/1"},
        {"{\"minimize\":[\"pressure\",\"t_s\"]}", "/optimize/objective/minimize/0"},
        {"{\"minimize\":[\"t_s\",\"friction_work\"],\"points\":64}", "/optimize/objective/points"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char body[1024];
        snprintf(body, sizeof body,
                 "{" SYS_JSON ",%s,\"optimize\":{\"objective\":%s,%s,\"starts\":%d}}", act,
                 cases[i].objective, var, i + 1 == sizeof cases / sizeof cases[0] ? 40 : 2);
        test_expect_problem(API_OPTIMIZE, body, cases[i].pointer, i);
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_point_lies_on_the_closed_form_front),
        cmocka_unit_test(no_point_of_the_answer_dominates_another),
        cmocka_unit_test(a_brute_force_grid_never_beats_the_front),
        cmocka_unit_test(a_spent_budget_cuts_the_front_short_and_says_so),
        cmocka_unit_test(the_csv_and_figure_show_the_front),
        cmocka_unit_test(bad_fronts_are_refused_at_their_pointers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
