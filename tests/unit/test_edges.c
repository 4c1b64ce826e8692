/* test_edges.c - wrong answers at the edges, found by reading (issue 16, section 4): each checked
 * against what is independently true of it (closed forms, the plan of the same scale). */
#include "helpers.h"

#include "../../core/sync_internal.h"

#include <cjson/cJSON.h>
#include <float.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#define SYNC_JSON                                                                                  \
    "\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},"                                  \
    "\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5}"
#define IMPULSE (100.0 * (0.05 * (1.5 - 1.0) + 0.001 * (1.5 - 1.2)))

/* The text of a file of /work/shared/cases kept in the regression corpus (tests/fuzz); the
 * caller frees it. */
static char *read_case(const char *name) {
    char path[256];
    snprintf(path, sizeof path, "tests/fuzz/regressions/%s", name);
    return test_read_file(path, NULL);
}

static const cJSON *member(const cJSON *doc, const char *key) {
    return cJSON_GetObjectItemCaseSensitive(doc, key);
}

static bool has_warning(const cJSON *doc, const char *code) {
    const cJSON *w;
    cJSON_ArrayForEach(w, member(doc, "warnings")) {
        const cJSON *c = member(w, "code");
        if (cJSON_IsString(c) && strcmp(c->valuestring, code) == 0) {
            return true;
        }
    }
    return false;
}

/* ---- 1. The inverse: an unbounded window, and no scale where no control acts --------------- */

static void an_inverse_whose_control_is_zero_answers_without_an_upper_scale(void **state) {
    (void)state;
    /* the loads alone synchronize (an assisting vehicle torque): k* = 0, and a control that is
     * 0 (or a denormal that 100 / it overflows) stays within any cap at every scale */
    const char *controls[] = {"0", "1e-310"};
    for (int i = 0; i < 2; i++) {
        char body[512];
        snprintf(body, sizeof body,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":-500,\"drag\":1,\"control\":%s},"
                 "\"control_max\":100,\"target\":{\"t_s\":0.05},\"samples\":0}",
                 controls[i]);
        int st;
        cJSON *d = test_ask(API_INVERSE, body, &st);
        assert_int_equal(st, 200);
        assert_true(test_num(d, "scale") == 0.0);
        assert_true(test_num(d, "window.min") == 0.0);
        assert_null(member(member(d, "window"), "max"));          /* no scale is too large */
        assert_close(test_num(d, "t_s"), IMPULSE / 499.0, 1e-15); /* eq. (20), Q_c = 500 - 1 */
        cJSON_Delete(d);
    }
}

static void an_inverse_without_control_before_the_target_names_no_scale(void **state) {
    (void)state;
    const char *body = "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":[{\"type\":"
                       "\"table\",\"t\":[0,0.05,0.051],\"value\":[0,0,100]}]},"
                       "\"target\":{\"t_s\":0.02},\"samples\":0}";
    int st;
    cJSON *d = test_ask(API_INVERSE, body, &st);
    assert_int_equal(st, 422);
    assert_string_equal(member(d, "type")->valuestring, "/problems/target-unreachable");
    assert_null(member(d, "scale_needed")); /* no scale helps: none is named */
    assert_null(strstr(member(d, "detail")->valuestring, "scaled by 0"));
    assert_non_null(strstr(member(d, "detail")->valuestring, "zero"));
    cJSON_Delete(d);
}

/* ---- 2. A denormal control is a result out of range, never a caller bug ------------------- */

static void a_denormal_control_is_out_of_range_not_a_bad_argument(void **state) {
    (void)state;
    sync_term v = test_constant(5.0), dr = test_constant(1.0), c = test_constant(1e-310);
    sync_system sys =
        test_system((sync_profile){&v, 1}, (sync_profile){&dr, 1}, (sync_profile){&c, 1});
    assert_int_equal(sync_validate(&sys, NULL, NULL, 0), 0);
    sync_inverse inv;
    /* the scale needed, (L_1 + impulse) / C_1 at the target, is about 1e311: no double */
    assert_int_equal(sync_inverse_solve(&sys, 0.05, 60.0, false, 0.0, &inv), SYNC_ERR_RANGE);
    assert_int_equal(sync_inverse_solve(&sys, 0.05, 60.0, true, 100.0, &inv), SYNC_ERR_RANGE);
    /* a cap of 0 (a pressure limit that underflows) is a cap, not a caller bug */
    sync_term c60 = test_constant(60.0);
    sys.control = (sync_profile){&c60, 1};
    assert_int_equal(sync_inverse_solve(&sys, 0.05, 60.0, true, 0.0, &inv),
                     SYNC_ERR_TARGET_UNREACHABLE);
    /* and through the API: a 422 that says which numbers, not the caller-bug default */
    test_expect_problem(API_INVERSE,
                        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":1e-310},"
                        "\"target\":{\"t_s\":0.05},\"samples\":0}",
                        "/loads", 0);
    /* a control_max of at most 0 cannot cap a control that is at least 0: named as such */
    test_expect_problem(API_INVERSE,
                        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                        "\"control_max\":-1,\"target\":{\"t_s\":0.05},\"samples\":0}",
                        "/control_max", 1);
}

/* ---- 3. A harmonic of tiny frequency is the constant it is on [0, t_s] -------------------- */

static void a_harmonic_of_tiny_frequency_is_the_constant_it_is(void **state) {
    (void)state;
    /* 20 sin(1e-170 t + phi) is 20 sin(phi) to 1e-170 relative on any horizon: eq. (20) */
    const double phases[] = {0.0, 1.5707963267948966, -0.5};
    for (int i = 0; i < 3; i++) {
        char body[512];
        snprintf(body, sizeof body,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":20,"
                 "\"angular_frequency\":1e-170,\"phase\":%.17g}],\"drag\":1,\"control\":60},"
                 "\"samples\":3,\"gradient\":true}",
                 phases[i]);
        int st;
        cJSON *d = test_ask(API_PLAN, body, &st);
        assert_int_equal(st, 200);
        double q = 60.0 - 5.0 - 1.0 - 20.0 * sin(phases[i]);
        double t_s = IMPULSE / q;
        assert_close(test_num(d, "t_s"), t_s, 1e-14);
        assert_close(test_num(d, "comfort.mean"), q, 1e-14);
        /* the gradient in closed form (the vehicle's first integral is
         * A t (sin phi + cos phi x / 2 + ...), x = w t): dt_s/dp = (dI_1/dp) / Q_c(t_s) */
        const cJSON *g = member(d, "gradient");
        assert_true(cJSON_IsObject(g));
        double cp = cos(phases[i]), sp = sin(phases[i]);
        assert_close_abs(member(g, "/loads/vehicle/1/phase")->valuedouble, 20.0 * t_s * cp / q,
                         1e-13, 20.0 * t_s / q);
        assert_close_abs(member(g, "/loads/vehicle/1/amplitude")->valuedouble, t_s * sp / q, 1e-13,
                         t_s / q);
        assert_close_abs(member(g, "/loads/vehicle/1/angular_frequency")->valuedouble,
                         20.0 * t_s * t_s * cp / 2.0 / q, 1e-13, 20.0 * t_s * t_s / q);
        cJSON_Delete(d);
    }
}

/* ---- 4. With actuation, control-above-max names the shift force -------------------------- */

#define ACTUATION                                                                                  \
    "\"actuation\":{\"shift_force\":400,\"cones\":{\"count\":1,\"mean_radius\":0.04,"              \
    "\"half_angle\":0.1134,\"friction\":0.1}}"

static void control_above_max_with_actuation_points_at_the_shift_force(void **state) {
    (void)state;
    /* M_F = 400 * 0.1 * 0.04 / sin(0.1134) = 14.1 N*m, above a control_max of 10 */
    test_expect_problem(API_PLAN,
                        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1}," ACTUATION
                        ",\"control_max\":10,\"samples\":0}",
                        "/actuation/shift_force", 0);
    int st;
    cJSON *d = test_ask(API_BATCH,
                        "{\"plans\":[{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1}," ACTUATION
                        ",\"control_max\":10,\"samples\":0}]}",
                        &st);
    assert_int_equal(st, 200); /* a batch answers each plan; this one's error is the problem */
    const cJSON *e = member(member(cJSON_GetArrayItem(member(d, "results"), 0), "error"), "errors");
    assert_string_equal(member(cJSON_GetArrayItem(e, 0), "pointer")->valuestring,
                        "/plans/0/actuation/shift_force");
    cJSON_Delete(d);
    test_expect_problem(API_TOLERANCE,
                        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1}," ACTUATION
                        ",\"control_max\":10,\"samples\":0,\"tolerances\":[{\"parameter\":"
                        "\"/inertia/sleeve\",\"minus\":0.001,\"plus\":0.001}],\"count\":4}",
                        "/actuation/shift_force", 2);
    d = test_ask(API_SWEEP,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1}," ACTUATION
                 ",\"control_max\":10,\"samples\":0,\"sweep\":{\"parameter\":"
                 "\"/actuation/cones/friction\",\"values\":[0.05,0.1]}}",
                 &st);
    assert_int_equal(st, 200);
    const cJSON *pp = member(d, "point_problems");
    assert_int_equal(cJSON_GetArraySize(pp), 1); /* 0.1 gives 14.1 N*m; 0.05 gives 7.1 */
    assert_string_equal(member(cJSON_GetArrayItem(pp, 0), "pointer")->valuestring,
                        "/actuation/shift_force");
    cJSON_Delete(d);
}

/* ---- 5. The inverse says when a search stopped at its work limit ------------------------- */

static void an_inverse_whose_peak_search_hits_its_limit_says_approximate(void **state) {
    (void)state;
    /* a control ripple of 1e5 rad/s over 0.5 s: the branch and bound for the peak of M_F needs
     * far more than SYNC_EXTREMUM_MAX_EVALS evaluations to reach SYNC_EXTREMUM_RTOL */
    const char *body = "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":[60,{"
                       "\"type\":\"harmonic\",\"amplitude\":10,\"angular_frequency\":100000}]},"
                       "\"control_max\":1000,\"target\":{\"t_s\":0.5},\"horizon\":1,"
                       "\"samples\":0}";
    int st;
    cJSON *d = test_ask(API_INVERSE, body, &st);
    assert_int_equal(st, 200);
    assert_true(has_warning(d, "approximate"));
    cJSON_Delete(d);
}

/* ---- 7. The speed check, the polish and a sweep axis at the edge of double precision ------ */

static void the_speed_check_verdict_does_not_depend_on_the_unit_of_time(void **state) {
    (void)state;
    /* Loads of 1e8 to 1e9 N*m that cancel to a net torque of 2.53: the check's Kronrod-Gauss
     * estimate is rounding noise that never meets 1e-10 * r omega, so no panel is validated.
     * The same plan in picoseconds (torques * 1e12, frequency * 1e12) must get the same
     * verdict: a check that cannot validate its panels says check_incomplete, whatever the
     * unit (it used to accept every panel shorter than 1.4e-14 s unvalidated). */
    const char *sizes[][3] = {{"1e8", "1e20", "2.53e12"}, {"1e9", "1e21", "2.53e12"}};
    for (int i = 0; i < 2; i++) {
        char s_body[512], ps_body[512];
        snprintf(s_body, sizeof s_body,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":[%s,{\"type\":\"harmonic\",\"amplitude\":"
                 "1,\"angular_frequency\":1}],\"drag\":0,\"control\":[%s,2.53]},\"samples\":0}",
                 sizes[i][0], sizes[i][0]);
        snprintf(ps_body, sizeof ps_body,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":[%s,{\"type\":\"harmonic\",\"amplitude\":"
                 "1e12,\"angular_frequency\":1e12}],\"drag\":0,\"control\":[%s,%s]},"
                 "\"samples\":0}",
                 sizes[i][1], sizes[i][1], sizes[i][2]);
        int st;
        cJSON *s = test_ask(API_PLAN, s_body, &st);
        assert_int_equal(st, 200);
        cJSON *ps = test_ask(API_PLAN, ps_body, &st);
        assert_int_equal(st, 200);
        assert_close(test_num(ps, "t_s"), test_num(s, "t_s") * 1e-12, 1e-5);
        bool s_done = cJSON_IsNumber(member(member(s, "check"), "speed_residual"));
        bool ps_done = cJSON_IsNumber(member(member(ps, "check"), "speed_residual"));
        assert_int_equal(s_done, ps_done);
        assert_int_equal(has_warning(s, "check_incomplete"), !s_done);
        assert_int_equal(has_warning(ps, "check_incomplete"), !ps_done);
        cJSON_Delete(s);
        cJSON_Delete(ps);
    }
}

/* 3 (t - 0.3) below 0.3, 0.1 (t - 0.3) above, and not a number on (0.5, 0.95): a function
 * whose value cannot be had on a stretch beyond its first root, as an overflowing closed form */
static double kinked_with_a_hole(const void *ctx, double t) {
    (void)ctx;
    if (t > 0.5 && t < 0.95) {
        return NAN;
    }
    return t < 0.3 ? 3.0 * (t - 0.3) : 0.1 * (t - 0.3);
}

static void a_nan_never_moves_the_polish_past_the_first_root(void **state) {
    (void)state;
    /* regula falsi's first point from [0, 1] is 0.928, in the hole: taking it as "below the
     * root" would move the bracket past 0.3 and polish a later point */
    double root = -1.0;
    sync_status st = sync_polish_root(kinked_with_a_hole, NULL, 0.0, kinked_with_a_hole(NULL, 0.0),
                                      1.0, kinked_with_a_hole(NULL, 1.0), &root);
    assert_int_equal(st, SYNC_OK);
    assert_close(root, 0.3, 4.0 * DBL_EPSILON);
}

static void a_sweep_axis_whose_step_overflows_keeps_finite_values(void **state) {
    (void)state;
    /* to - from = 2e308 overflows; the values are -1e308, 0, 1e308 all the same */
    int st;
    cJSON *d = test_ask(API_SWEEP,
                        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                        "\"angle0\":{\"sleeve\":0},\"samples\":0,\"sweep\":{\"parameter\":\"/"
                        "angle0/sleeve\",\"from\":-1e308,"
                        "\"to\":1e308,\"count\":3}}",
                        &st);
    assert_int_equal(st, 200);
    assert_true(test_num(d, "axes.0.values.0") == -1e308);
    assert_true(test_num(d, "axes.0.values.1") == 0.0);
    assert_true(test_num(d, "axes.0.values.2") == 1e308);
    assert_int_equal((int)test_num(d, "counts.ok"), 3);
    cJSON_Delete(d);
}

/* ---- 8. and 9. The cap judged on each plan's own interval -------------------------------- */

/* The plan of a request at control scale k with control_max = cap: status and its t_s. */
static int plan_at_scale(const char *request, double k, double cap, double *t_s, double *peak) {
    cJSON *r = cJSON_Parse(request);
    assert_non_null(r);
    cJSON_DeleteItemFromObjectCaseSensitive(r, "target");
    cJSON *force = cJSON_GetObjectItemCaseSensitive(member(r, "actuation"), "shift_force");
    cJSON *loads = cJSON_GetObjectItemCaseSensitive(r, "loads");
    cJSON *profile = force != NULL ? force : cJSON_GetObjectItemCaseSensitive(loads, "control");
    const cJSON *term;
    cJSON_ArrayForEach(term, profile) { /* tables: scale their values */
        cJSON *v;
        cJSON_ArrayForEach(v, member(term, "value")) {
            cJSON_SetNumberValue(v, v->valuedouble * k);
        }
    }
    if (cap > 0) {
        cJSON_DeleteItemFromObjectCaseSensitive(r, "control_max");
        cJSON_AddNumberToObject(r, "control_max", cap);
    }
    char *text = cJSON_PrintUnformatted(r);
    int st;
    cJSON *d = test_ask(API_PLAN, text, &st);
    if (st == 200) {
        *t_s = test_num(d, "t_s");
        const cJSON *p = member(member(member(d, "actuation"), "thermal"), "pressure");
        *peak = p != NULL ? test_num(p, "max") : 0.0;
    }
    cJSON_Delete(d);
    cJSON_free(text);
    cJSON_Delete(r);
    return st;
}

static void an_unreachable_target_names_the_shortest_admissible_time(void **state) {
    (void)state;
    /* a shift force that keeps rising after the target (300 N at 0.02 s, 350 N at 1 s) and a
     * pressure limit: the largest admissible scale is the one whose plan meets the limit with
     * the force's final 350 N; below it the cap holds, above it the plan is over the limit */
    char *body = read_case("inverse-unreachable-without-shortest.json");
    int st;
    cJSON *d = test_ask(API_INVERSE, body, &st);
    assert_int_equal(st, 422);
    assert_string_equal(member(d, "type")->valuestring, "/problems/target-unreachable");
    double shortest = test_num(d, "t_s_shortest_admissible");
    double k = test_num(d, "scale_shortest_admissible");
    cJSON *req = cJSON_Parse(body);
    double limit = test_num(req, "actuation.limits.pressure");
    cJSON_Delete(req);
    double t_s, pressure;
    assert_int_equal(plan_at_scale(body, k, 0, &t_s, &pressure), 200);
    assert_close(t_s, shortest, 1e-12);
    assert_true(pressure <= limit * (1.0 + 1e-12));                   /* admissible */
    assert_true(t_s > 1.0 && fabs(pressure - limit) <= 1e-9 * limit); /* on the limit, at 350 N */
    double t_more, p_more;
    assert_int_equal(plan_at_scale(body, k * (1.0 + 1e-6), 0, &t_more, &p_more), 200);
    assert_true(p_more > limit && t_more < t_s); /* a little more force: shorter, over the limit */
    assert_close(shortest, 2.895, 1e-3);         /* the figure from /v1/plan */
    cJSON_Delete(d);
    free(body);
}

static void an_inverse_judges_the_cap_on_the_plans_own_interval(void **state) {
    (void)state;
    /* the control jumps to 200 N*m at 0.04 s, but the least scale synchronizes at 0.0303 s,
     * before it: on its own [0, t_s] its control stays below control_max */
    char *body = read_case("inverse-cap-after-early-root.json");
    int st;
    cJSON *d = test_ask(API_INVERSE, body, &st);
    assert_int_equal(st, 200);
    double k = test_num(d, "scale"), cap = 107.92236372157902;
    assert_close(k, 1.4989, 1e-4);
    assert_true(test_num(d, "t_s") < 0.04);
    double t_s, unused;
    assert_int_equal(plan_at_scale(body, k, cap, &t_s, &unused), 200); /* within the cap */
    assert_close(t_s, test_num(d, "t_s"), 1e-12);
    /* the window holds up to cap over the control's peak on [0, t_s(k*)], 60 k <= cap */
    assert_close(test_num(d, "window.max"), cap / 60.0, 1e-15);
    assert_int_equal(plan_at_scale(body, test_num(d, "window.max"), cap, &t_s, &unused), 200);
    cJSON_Delete(d);
    free(body);
}

/* ---- 10. The heat map ends and draws only finite numbers --------------------------------- */

/* Renders body at ep as SVG in a child process (a loop must not hang the suite); the child
 * fails on a number that is not finite or on a figure over 1 MB. */
static void svg_in_a_child(api_endpoint ep, const char *body) {
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        alarm(20);
        api_response r;
        api_handle_format(ep, API_FORMAT_SVG, body, strlen(body), NULL, &r);
        int bad = r.status != 200 || r.body.len > (1u << 20) || strstr(r.body.data, "nan") ||
                  strstr(r.body.data, "inf");
        if (bad) {
            fprintf(stderr, "svg: status %d, %zu bytes: %.300s\n", r.status, r.body.len,
                    r.body.data);
        }
        api_response_free(&r);
        _exit(bad ? 1 : 0);
    }
    int status;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    if (WIFSIGNALED(status)) {
        print_error("the SVG renderer was stopped by signal %d (SIGALRM: it did not end)\n",
                    WTERMSIG(status));
    }
    assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

static void a_heat_map_whose_ticks_do_not_move_ends(void **state) {
    (void)state;
    char *body = read_case("sweep-svg-heatmap-loop.json");
    svg_in_a_child(API_SWEEP, body);
    free(body);
}

static void a_heat_map_of_equal_axis_values_has_finite_cells(void **state) {
    (void)state;
    svg_in_a_child(API_SWEEP, "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                              "\"samples\":0,\"sweep\":[{\"parameter\":\"/loads/control\","
                              "\"values\":[60,60]},{\"parameter\":\"/loads/drag\",\"values\":"
                              "[1,1,1]}]}");
    svg_in_a_child(API_SWEEP, "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                              "\"samples\":0,\"sweep\":{\"parameter\":\"/loads/control\","
                              "\"values\":[60,60,60]}}");
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(an_inverse_whose_control_is_zero_answers_without_an_upper_scale),
        cmocka_unit_test(an_inverse_without_control_before_the_target_names_no_scale),
        cmocka_unit_test(a_denormal_control_is_out_of_range_not_a_bad_argument),
        cmocka_unit_test(a_harmonic_of_tiny_frequency_is_the_constant_it_is),
        cmocka_unit_test(control_above_max_with_actuation_points_at_the_shift_force),
        cmocka_unit_test(an_inverse_whose_peak_search_hits_its_limit_says_approximate),
        cmocka_unit_test(the_speed_check_verdict_does_not_depend_on_the_unit_of_time),
        cmocka_unit_test(a_nan_never_moves_the_polish_past_the_first_root),
        cmocka_unit_test(a_sweep_axis_whose_step_overflows_keeps_finite_values),
        cmocka_unit_test(an_unreachable_target_names_the_shortest_admissible_time),
        cmocka_unit_test(an_inverse_judges_the_cap_on_the_plans_own_interval),
        cmocka_unit_test(a_heat_map_whose_ticks_do_not_move_ends),
        cmocka_unit_test(a_heat_map_of_equal_axis_values_has_finite_cells),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
