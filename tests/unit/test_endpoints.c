/* test_endpoints.c - the shapes of plan, pareto, sweep and batch answers, and what they contain. */
#include "helpers.h"

#include "../../api/api.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SYNC_JSON                                                                                  \
    "\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},"                                  \
    "\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5}"
#define IMPULSE (100.0 * (0.05 * 0.5 + 0.001 * 0.3))

static void plan_has_every_member_of_the_contract(void **state) {
    (void)state;
    int st;
    cJSON *d =
        test_ask(API_PLAN,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":3,"
                 "\"angular_frequency\":200}],\"drag\":1,\"control\":60},\"samples\":11,"
                 "\"gradient\":true}",
                 &st);
    assert_int_equal(st, 200);
    const char *members[] = {
        "t_s",      "t_s_static", "impulse",       "speed_final",         "split",
        "torques",  "comfort",    "friction_work", "peak_friction_power", "trajectory",
        "gradient", "check",      "warnings"};
    for (size_t i = 0; i < sizeof members / sizeof members[0]; i++) {
        assert_non_null(cJSON_GetObjectItemCaseSensitive(d, members[i]));
    }
    double ts = test_num(d, "t_s");
    assert_close(test_num(d, "t_s_static"), IMPULSE / 54.0, 1e-15);
    assert_close(test_num(d, "impulse"), IMPULSE, 1e-15);
    assert_close(test_num(d, "speed_final"), 150.0, 0);
    assert_close(test_num(d, "comfort.mean"), IMPULSE / ts, 1e-15);
    const cJSON *traj = cJSON_GetObjectItemCaseSensitive(d, "trajectory");
    const char *cols[] = {"t",          "angle.sleeve",       "angle.ring",
                          "angle.gear", "speed.sleeve",       "speed.ring",
                          "speed.gear", "torque.sleeve_ring", "torque.ring_gear"};
    for (size_t i = 0; i < 9; i++) {
        char path[64];
        snprintf(path, sizeof path, "%s.10", cols[i]);
        test_num(traj, path); /* 11 samples: index 10 exists */
        snprintf(path, sizeof path, "%s", cols[i]);
        const cJSON *arr = traj;
        for (char *tok = strtok(path, "."); tok; tok = strtok(NULL, ".")) {
            arr = cJSON_GetObjectItemCaseSensitive(arr, tok);
        }
        assert_int_equal(cJSON_GetArraySize(arr), 11);
    }
    assert_true(test_num(traj, "t.0") == 0.0 && test_num(traj, "t.10") == ts);
    assert_close(test_num(traj, "speed.sleeve.10"), 150.0, 1e-12);
    assert_close(test_num(traj, "speed.ring.10"), 150.0, 1e-12);
    assert_close(test_num(traj, "speed.gear.10"), 150.0, 1e-12);
    assert_close(test_num(traj, "speed.sleeve.0"), 100.0, 0);
    assert_close(test_num(traj, "speed.ring.0"), 120.0, 0);
    const cJSON *g = cJSON_GetObjectItemCaseSensitive(d, "gradient");
    const char *keys[] = {"/inertia/sleeve",
                          "/inertia/ring",
                          "/speed/omega",
                          "/speed/ring_ratio",
                          "/speed/gear_step",
                          "/loads/vehicle/0",
                          "/loads/vehicle/1/amplitude",
                          "/loads/vehicle/1/angular_frequency",
                          "/loads/vehicle/1/phase",
                          "/loads/drag",
                          "/loads/control"};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        if (cJSON_GetObjectItemCaseSensitive(g, keys[i]) == NULL) {
            print_error("gradient lacks %s\n", keys[i]);
            fail();
        }
    }
    assert_null(cJSON_GetObjectItemCaseSensitive(g, "/inertia/gear")); /* t_s ignores J_d */
    assert_true(test_num(d, "check.speed_residual") < 1e-10);
    cJSON_Delete(d);
}

static void samples_zero_leaves_the_trajectory_out(void **state) {
    (void)state;
    int st;
    cJSON *d = test_ask(
        API_PLAN,
        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},\"samples\":0}", &st);
    assert_int_equal(st, 200);
    assert_null(cJSON_GetObjectItemCaseSensitive(d, "trajectory"));
    assert_null(cJSON_GetObjectItemCaseSensitive(d, "gradient"));
    cJSON_Delete(d);
}

static void pareto_reports_the_paper_optimum_honestly(void **state) {
    (void)state;
    int st;
    cJSON *d = test_ask(API_PARETO,
                        "{" SYNC_JSON
                        ",\"loads\":{\"vehicle\":5,\"drag\":1},\"control_max\":100,\"points\":5}",
                        &st);
    assert_int_equal(st, 200);
    assert_close(test_num(d, "admissible.min_exclusive"), 6.0, 0);
    assert_close(test_num(d, "admissible.max"), 100.0, 0);
    assert_close(test_num(d, "t_s_min"), IMPULSE / 94.0, 1e-15);
    assert_close(test_num(d, "paper_optimum.control"), 6.0 + sqrt(9400.0), 1e-15);
    assert_true(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(d, "paper_optimum"), "admissible")));
    assert_close(test_num(d, "optimum.control"), 100.0, 0);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(d, "optimum"), "on_bound")));
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(
                         cJSON_GetObjectItemCaseSensitive(d, "front"), "control")),
                     5);
    assert_close(test_num(d, "front.control.4"), 100.0, 0);
    assert_close(test_num(d, "front.t_s.0"), IMPULSE / (94.0 / 5.0), 1e-14);
    cJSON_Delete(d);
    /* non-constant loads and an empty U_F are refused with pointers */
    d = test_ask(API_PARETO,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":[{\"type\":\"harmonic\",\"amplitude\":1,"
                 "\"angular_frequency\":3}],\"drag\":1},\"control_max\":100}",
                 &st);
    assert_int_equal(st, 422);
    char *text = cJSON_PrintUnformatted(d);
    assert_non_null(strstr(text, "/loads/vehicle/0"));
    cJSON_free(text); /* cJSON's memory goes back through cJSON */
    cJSON_Delete(d);
    d = test_ask(API_PARETO,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1},\"control_max\":6}", &st);
    assert_int_equal(st, 422);
    cJSON_Delete(d);
}

static void plan_ts(const char *phase_json, double *ts) {
    char body[512];
    snprintf(body, sizeof body,
             "{" SYNC_JSON ",\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":10,"
             "\"angular_frequency\":150,\"phase\":%s}],\"drag\":1,\"control\":60},\"samples\":0}",
             phase_json);
    int st;
    cJSON *d = test_ask(API_PLAN, body, &st);
    assert_int_equal(st, 200);
    *ts = test_num(d, "t_s");
    cJSON_Delete(d);
}

static void sweep_solves_each_point_like_a_plan(void **state) {
    (void)state;
    int st;
    cJSON *d = test_ask(
        API_SWEEP,
        "{" SYNC_JSON ",\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":10,"
        "\"angular_frequency\":150,\"phase\":0}],\"drag\":1,\"control\":60},"
        "\"sweep\":{\"parameter\":\"/loads/vehicle/1/phase\",\"from\":0,\"to\":6,\"count\":7}}",
        &st);
    assert_int_equal(st, 200);
    for (int i = 0; i < 7; i++) {
        char phase[32], path[32];
        snprintf(phase, sizeof phase, "%d", i);
        snprintf(path, sizeof path, "t_s.%d", i);
        double ts;
        plan_ts(phase, &ts);
        assert_true(test_num(d, path) == ts);
    }
    assert_int_equal((int)test_num(d, "no_root"), 0);
    cJSON_Delete(d);
    /* two axes: rows by the first axis; points without a root are null and counted */
    d = test_ask(API_SWEEP,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                 "\"sweep\":[{\"parameter\":\"/loads/control\",\"values\":[3,60,100]},"
                 "{\"parameter\":\"/inertia/sleeve\",\"values\":[0.05,0.1]}]}",
                 &st);
    assert_int_equal(st, 200);
    const cJSON *rows = cJSON_GetObjectItemCaseSensitive(d, "t_s");
    assert_int_equal(cJSON_GetArraySize(rows), 3);
    assert_true(cJSON_IsNull(cJSON_GetArrayItem(cJSON_GetArrayItem(rows, 0), 1)));
    assert_close(test_num(d, "t_s.1.1"), 100.0 * (0.1 * 0.5 + 0.001 * 0.3) / 54.0, 1e-15);
    assert_close(test_num(d, "t_s.2.0"), IMPULSE / 94.0, 1e-15);
    assert_int_equal((int)test_num(d, "no_root"), 2);
    cJSON_Delete(d);
}

static void sweep_refuses_bad_axes_with_pointers(void **state) {
    (void)state;
    const struct {
        const char *sweep, *pointer;
    } cases[] = {
        {"{\"parameter\":\"/loads/brake\",\"values\":[1]}", "/sweep/parameter"},
        {"{\"parameter\":\"/samples\",\"values\":[1]}", "/sweep/parameter"},
        {"{\"parameter\":\"/speed/omega\",\"from\":1,\"to\":2}", "/sweep/count"},
        {"{\"parameter\":\"/speed/omega\",\"from\":1,\"to\":2,\"count\":100000}", "/sweep/count"},
        {"[{\"parameter\":\"/speed/omega\",\"values\":[1]},{\"parameter\":\"/speed/"
         "omega\",\"values\":[2]}]",
         "/sweep/1/parameter"},
        {"{\"parameter\":\"/sweep/values/0\",\"values\":[1]}", "/sweep/parameter"}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char body[512];
        snprintf(body, sizeof body,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},\"sweep\":%s}",
                 cases[i].sweep);
        int st;
        cJSON *d = test_ask(API_SWEEP, body, &st);
        assert_int_equal(st, 422);
        char *text = cJSON_PrintUnformatted(d);
        if (strstr(text, cases[i].pointer) == NULL) {
            print_error("wanted %s in %s\n", cases[i].pointer, text);
            fail();
        }
        cJSON_free(text); /* cJSON's memory goes back through cJSON */
        cJSON_Delete(d);
    }
}

static void batch_keeps_going_past_a_bad_plan(void **state) {
    (void)state;
    int st;
    cJSON *d = test_ask(
        API_BATCH,
        "{\"plans\":[{" SYNC_JSON
        ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},\"samples\":0},"
        "{\"inertia\":{\"sleeve\":0.05,\"ring\":0,\"gear\":0.01},\"speed\":{\"omega\":100,"
        "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":"
        "60}},"
        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":3}},"
        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":100},\"samples\":0}]}",
        &st);
    assert_int_equal(st, 200);
    const cJSON *results = cJSON_GetObjectItemCaseSensitive(d, "results");
    assert_int_equal(cJSON_GetArraySize(results), 4);
    assert_int_equal((int)test_num(d, "results.0.status"), 200);
    assert_close(test_num(d, "results.0.plan.t_s"), IMPULSE / 54.0, 0);
    assert_int_equal((int)test_num(d, "results.1.status"), 422);
    char *text = cJSON_PrintUnformatted(cJSON_GetArrayItem(results, 1));
    assert_non_null(strstr(text, "\"/plans/1/inertia/ring\""));
    cJSON_free(text); /* cJSON's memory goes back through cJSON */
    assert_int_equal((int)test_num(d, "results.2.status"), 422);
    assert_close(test_num(d, "results.2.error.mean_net_torque"), -3.0, 0);
    assert_close(test_num(d, "results.3.plan.t_s"), IMPULSE / 94.0, 0);
    cJSON_Delete(d);
    d = test_ask(API_BATCH, "{\"plans\":{}}", &st);
    assert_int_equal(st, 422);
    cJSON_Delete(d);
}

static void sweeps_and_batches_stop_at_their_time_budget(void **state) {
    (void)state;
    api_limits lim = api_limits_default();
    lim.max_request_seconds = 1e-9; /* spent by the first point or plan, which always runs */
    const char *sweep = "{" SYNC_JSON ",\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\","
                        "\"amplitude\":3,\"angular_frequency\":400}],\"drag\":1,\"control\":60},"
                        "\"sweep\":{\"parameter\":\"/loads/control\",\"from\":20,\"to\":90,"
                        "\"count\":50}}";
    api_response r;
    api_handle(API_SWEEP, sweep, strlen(sweep), &lim, &r);
    assert_int_equal(r.status, 200); /* every point is kept: solved, or why not */
    cJSON *d = cJSON_ParseWithLength(r.body.data, r.body.len);
    assert_true(cJSON_IsNumber(cJSON_GetArrayItem(cJSON_GetObjectItem(d, "t_s"), 0)));
    assert_int_equal((int)test_num(d, "counts.ok"), 1);
    assert_int_equal((int)test_num(d, "counts.time_budget"), 49);
    assert_string_equal(cJSON_GetArrayItem(cJSON_GetObjectItem(d, "reasons"), 49)->valuestring,
                        "time_budget");
    cJSON_Delete(d);
    api_response_free(&r);
    const char *batch =
        "{\"plans\":[{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
        "\"samples\":0},{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":70}}]}";
    api_handle(API_BATCH, batch, strlen(batch), &lim, &r);
    assert_int_equal(r.status, 200); /* the batch answers; its unsolved plans say why */
    d = cJSON_ParseWithLength(r.body.data, r.body.len);
    assert_int_equal((int)test_num(d, "results.0.status"), 200);
    assert_int_equal((int)test_num(d, "results.1.status"), 422);
    assert_non_null(strstr(r.body.data, "after 1 of 2 plans"));
    cJSON_Delete(d);
    api_response_free(&r);
    /* without a budget both are solved */
    lim.max_request_seconds = 0.0;
    api_handle(API_BATCH, batch, strlen(batch), &lim, &r);
    d = cJSON_ParseWithLength(r.body.data, r.body.len);
    assert_int_equal((int)test_num(d, "results.1.status"), 200);
    cJSON_Delete(d);
    api_response_free(&r);
}

/* Item 6 of issue 8: no point of a sweep is thrown away; each says why it has no t_s. */
static void sweep_keeps_every_point_with_its_reason(void **state) {
    (void)state;
    int st;
    cJSON *d = test_ask(API_SWEEP,
                        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                        "\"control_max\":80,\"sweep\":{\"parameter\":\"/loads/control\","
                        "\"values\":[60,3,90,1e308,70]}}",
                        &st);
    assert_int_equal(st, 200);
    const char *want[] = {NULL, "no_root", "control_above_max", "control_above_max", NULL};
    const cJSON *reasons = cJSON_GetObjectItem(d, "reasons"), *ts = cJSON_GetObjectItem(d, "t_s");
    for (int i = 0; i < 5; i++) {
        const cJSON *r = cJSON_GetArrayItem(reasons, i), *t = cJSON_GetArrayItem(ts, i);
        if (want[i] == NULL) {
            assert_true(cJSON_IsNull(r));
            assert_true(cJSON_IsNumber(t));
        } else {
            assert_string_equal(r->valuestring, want[i]);
            assert_true(cJSON_IsNull(t));
        }
    }
    assert_close(test_num(d, "t_s.0"), IMPULSE / 54.0, 0);
    assert_close(test_num(d, "t_s.4"), IMPULSE / 64.0, 0);
    assert_int_equal((int)test_num(d, "counts.ok"), 2);
    assert_int_equal((int)test_num(d, "counts.no_root"), 1);
    assert_int_equal((int)test_num(d, "counts.control_above_max"), 2);
    cJSON_Delete(d);
    /* an invalid value of a values axis is named by its own pointer */
    d = test_ask(API_SWEEP,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                 "\"sweep\":{\"parameter\":\"/speed/gear_step\",\"values\":[1.5,0.5]}}",
                 &st);
    assert_int_equal(st, 200);
    assert_string_equal(cJSON_GetArrayItem(cJSON_GetObjectItem(d, "reasons"), 1)->valuestring,
                        "invalid");
    const cJSON *pp = cJSON_GetArrayItem(cJSON_GetObjectItem(d, "point_problems"), 0);
    assert_string_equal(cJSON_GetObjectItem(pp, "pointer")->valuestring, "/sweep/values/1");
    assert_int_equal((int)test_num(d, "point_problems.0.index"), 1);
    cJSON_Delete(d);
}

/* Item 5 of issue 8: a two-axis sweep blames the axis whose value broke the request, and a
 * from/to/count axis is named by the axis (its values are not members of the request). */
static void two_axis_sweep_blames_the_right_axis(void **state) {
    (void)state;
    int st;
    cJSON *d = test_ask(API_SWEEP,
                        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                        "\"sweep\":[{\"parameter\":\"/loads/control\",\"values\":[60,70]},"
                        "{\"parameter\":\"/inertia/sleeve\",\"from\":0.05,\"to\":-0.05,"
                        "\"count\":2}]}",
                        &st);
    assert_int_equal(st, 200);
    assert_int_equal((int)test_num(d, "counts.invalid"), 2); /* sleeve -0.05, for each control */
    const cJSON *pp = cJSON_GetObjectItem(d, "point_problems");
    assert_int_equal(cJSON_GetArraySize(pp), 2);
    for (int k = 0; k < 2; k++) {
        const cJSON *q = cJSON_GetArrayItem(pp, k);
        assert_string_equal(cJSON_GetObjectItem(q, "pointer")->valuestring, "/sweep/1");
        assert_int_equal(cJSON_GetArrayItem(cJSON_GetObjectItem(q, "index"), 1)->valueint, 1);
        assert_non_null(strstr(cJSON_GetObjectItem(q, "detail")->valuestring, "/inertia/sleeve"));
        assert_null(strstr(cJSON_GetObjectItem(q, "detail")->valuestring, "/loads/control"));
    }
    cJSON_Delete(d);
    /* a bad value of the first axis is blamed on the first axis */
    d = test_ask(API_SWEEP,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                 "\"sweep\":[{\"parameter\":\"/speed/omega\",\"values\":[100,-1]},"
                 "{\"parameter\":\"/loads/control\",\"values\":[60,70]}]}",
                 &st);
    assert_int_equal(st, 200);
    const cJSON *q = cJSON_GetArrayItem(cJSON_GetObjectItem(d, "point_problems"), 0);
    assert_string_equal(cJSON_GetObjectItem(q, "pointer")->valuestring, "/sweep/0/values/1");
    cJSON_Delete(d);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(plan_has_every_member_of_the_contract),
        cmocka_unit_test(samples_zero_leaves_the_trajectory_out),
        cmocka_unit_test(pareto_reports_the_paper_optimum_honestly),
        cmocka_unit_test(sweep_solves_each_point_like_a_plan),
        cmocka_unit_test(sweep_refuses_bad_axes_with_pointers),
        cmocka_unit_test(batch_keeps_going_past_a_bad_plan),
        cmocka_unit_test(sweeps_and_batches_stop_at_their_time_budget),
        cmocka_unit_test(sweep_keeps_every_point_with_its_reason),
        cmocka_unit_test(two_axis_sweep_blames_the_right_axis),
    };
    return cmocka_run_group_tests_name("endpoints", tests, NULL, NULL);
}
