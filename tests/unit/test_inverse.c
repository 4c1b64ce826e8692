/* test_inverse.c - the least control for a target time: the closed form for constant loads, a
 * dense scan of the ratio and a scan of k with the plan solver for varying loads, the jump of
 * reached_early, the design window and the refusals. */
#include "helpers.h"

#include "../../api/api.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define SYNC_JSON                                                                                  \
    "\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},"                                  \
    "\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5}"
/* omega [J_v (r - 1) + J_r (r - r1)], with r - r1 as the double 1.5 - 1.2 */
#define IMPULSE (100.0 * (0.05 * (1.5 - 1.0) + 0.001 * (1.5 - 1.2)))

/* t_s of a plan with the given loads JSON, or -1 without synchronization within horizon. */
static double plan_t_s(const char *loads, double horizon) {
    char body[1024];
    snprintf(body, sizeof body, "{" SYNC_JSON ",\"loads\":%s,\"samples\":0,\"horizon\":%.17g}",
             loads, horizon);
    int st;
    cJSON *d = test_ask(API_PLAN, body, &st);
    double t = st == 200 ? test_num(d, "t_s") : -1.0;
    cJSON_Delete(d);
    return t;
}

static void constant_loads_give_the_closed_form(void **state) {
    (void)state;
    const double targets[] = {0.01, 0.025, 0.04, 0.3};
    for (int i = 0; i < 4; i++) {
        char body[512];
        snprintf(body, sizeof body,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                 "\"target\":{\"t_s\":%.17g},\"samples\":0}",
                 targets[i]);
        int st;
        cJSON *d = test_ask(API_INVERSE, body, &st);
        assert_int_equal(st, 200);
        double m_f0 = IMPULSE / targets[i] + 5.0 + 1.0; /* M_F0 = impulse/target + M_v0 + M_d0 */
        assert_close(test_num(d, "control"), m_f0, 4e-16);
        assert_close(test_num(d, "scale"), m_f0 / 60.0, 4e-16);
        assert_close(test_num(d, "t_s"), targets[i], 4e-15);
        assert_true(cJSON_IsFalse(cJSON_GetObjectItem(d, "reached_early")));
        assert_close(test_num(d, "plan.t_s"), test_num(d, "t_s"), 0);
        cJSON_Delete(d);
    }
}

/* The ratio (L_1(t) + impulse) / C_1(t) for control c0 and vehicle 5 + A sin(w t), drag 1,
 * written out here. */
static double ratio(double t, double c0, double a, double w) {
    double l1 = 6.0 * t + a / w * (1.0 - cos(w * t));
    return (l1 + IMPULSE) / (c0 * t);
}

static void a_harmonic_load_agrees_with_a_dense_scan_and_the_plan_solver(void **state) {
    (void)state;
    const double c0 = 60.0, a = 20.0, w = 150.0, target = 0.04;
    char loads[256], body[1024];
    snprintf(loads, sizeof loads,
             "{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":20,\"angular_frequency\":150}],"
             "\"drag\":1,\"control\":%%.17g}");
    snprintf(body, sizeof body,
             "{" SYNC_JSON ",\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":20,"
             "\"angular_frequency\":150}],\"drag\":1,\"control\":60},\"target\":{\"t_s\":0.04},"
             "\"samples\":0}");
    int st;
    cJSON *d = test_ask(API_INVERSE, body, &st);
    assert_int_equal(st, 200);
    double k = test_num(d, "scale");
    /* (a) the ratio's minimum over (0, target] on a grid of 10^6 points bounds k* from above,
     * and the grid's resolution bounds the gap (the ratio's slope is below 1e4 there) */
    double best = HUGE_VAL;
    for (int i = 1; i <= 1000000; i++) {
        best = fmin(best, ratio(target * i / 1e6, c0, a, w));
    }
    assert_true(k <= best * (1 + 1e-15));
    assert_true(k >= best - 1e4 * target / 1e6);
    /* (b) the plan solver: just above k* it synchronizes by the target, just below it does not */
    char ctl[128];
    snprintf(ctl, sizeof ctl,
             "{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":20,\"angular_frequency\":150}],"
             "\"drag\":1,\"control\":%.17g}",
             c0 * k * (1 + 1e-12));
    double up = plan_t_s(ctl, 60.0);
    snprintf(ctl, sizeof ctl,
             "{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":20,\"angular_frequency\":150}],"
             "\"drag\":1,\"control\":%.17g}",
             c0 * k * (1 - 1e-12));
    double down = plan_t_s(ctl, 60.0);
    assert_true(up > 0 && up <= target);
    assert_true(down > target);
    (void)loads;
    cJSON_Delete(d);
}

static void a_table_control_agrees_with_the_plan_solver(void **state) {
    (void)state;
    int st;
    cJSON *d = test_ask(API_INVERSE,
                        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":[{\"type\":"
                        "\"table\",\"t\":[0,0.01],\"value\":[0,60]}]},\"target\":{\"t_s\":0.05},"
                        "\"samples\":0}",
                        &st);
    assert_int_equal(st, 200);
    double k = test_num(d, "scale");
    const double f[2] = {1 + 1e-12, 1 - 1e-12};
    for (int i = 0; i < 2; i++) {
        char loads[256];
        snprintf(loads, sizeof loads,
                 "{\"vehicle\":5,\"drag\":1,\"control\":[{\"type\":\"table\",\"t\":[0,0.01],"
                 "\"value\":[0,%.17g]}]}",
                 60.0 * k * f[i]);
        double t = plan_t_s(loads, 60.0);
        assert_true(i == 0 ? (t > 0 && t <= 0.05) : t > 0.05);
    }
    /* the ramp's closed form: C_1 = 60k (t - 0.005) past 0.01, so k* = (6 T + I)/(60 (T - 0.005))
     */
    assert_close(k, (6 * 0.05 + IMPULSE) / (60 * (0.05 - 0.005)), 1e-14);
    cJSON_Delete(d);
}

/* A pulse of control that stops at 0.02 s: the ratio is least inside (0, target), so t_s jumps
 * there and the target cannot be met exactly: reached_early. */
static void a_minimum_inside_the_interval_reaches_early(void **state) {
    (void)state;
    int st;
    cJSON *d =
        test_ask(API_INVERSE,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":[{\"type\":"
                 "\"table\",\"t\":[0,0.01,0.02],\"value\":[200,200,0]}]},\"target\":{\"t_s\":"
                 "0.05},\"samples\":0}",
                 &st);
    assert_int_equal(st, 200);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItem(d, "reached_early")));
    /* the ratio (6 t + I) / C_1(t) by a dense scan, with C_1 the pulse's integral written out:
     * 200 t up to 0.01, then 2 + 200 x - 10^4 x^2 (x = t - 0.01) up to 0.02, then 3 */
    double best = HUGE_VAL, at = 0.0;
    for (int i = 1; i <= 1000000; i++) {
        double t = 0.05 * i / 1e6, x = t - 0.01;
        double c1 = t <= 0.01 ? 200 * t : t <= 0.02 ? 2 + 200 * x - 1e4 * x * x : 3.0;
        double r = (6 * t + IMPULSE) / c1;
        if (r < best) {
            best = r;
            at = t;
        }
    }
    double k = test_num(d, "scale");
    assert_true(k <= best * (1 + 1e-15) && k >= best * (1 - 1e-9));
    assert_true(at > 0.01 && at < 0.02); /* inside the ramp, well before the target */
    assert_close(test_num(d, "t_s"), at, 1e-4);
    cJSON_Delete(d);
}

static void control_max_gives_the_window_and_its_limit(void **state) {
    (void)state;
    int st;
    cJSON *d = test_ask(API_INVERSE,
                        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                        "\"control_max\":150,\"target\":{\"t_s\":0.025},\"samples\":0}",
                        &st);
    assert_int_equal(st, 200);
    assert_close(test_num(d, "window.max"), 150.0 / 60.0, 1e-16);
    assert_close(test_num(d, "window.min"), test_num(d, "scale"), 0);
    cJSON_Delete(d);
    /* a target that needs more than control_max allows: 422, with the shortest admissible t_s
     * impulse / (control_max - 6) */
    d = test_ask(API_INVERSE,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                 "\"control_max\":90,\"target\":{\"t_s\":0.025}}",
                 &st);
    assert_int_equal(st, 422);
    assert_string_equal(cJSON_GetObjectItem(d, "type")->valuestring,
                        "/problems/target-unreachable");
    assert_close(test_num(d, "t_s_shortest_admissible"), IMPULSE / 84.0, 1e-12);
    assert_close(test_num(d, "scale_max"), 1.5, 1e-16);
    cJSON_Delete(d);
}

static void a_negative_control_or_bad_target_is_refused(void **state) {
    (void)state;
    int st;
    cJSON *d =
        test_ask(API_INVERSE,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":[60,{\"type\":"
                 "\"harmonic\",\"amplitude\":80,\"angular_frequency\":100}]},\"target\":{\"t_s\":"
                 "0.05}}",
                 &st);
    assert_int_equal(st, 422);
    char *text = cJSON_PrintUnformatted(d);
    assert_non_null(strstr(text, "\"pointer\":\"/loads/control\""));
    cJSON_free(text);
    cJSON_Delete(d);
    const char *bad[] = {"{\"t_s\":0}", "{\"t_s\":100}", "{\"time\":1}", "3"};
    for (int i = 0; i < 4; i++) {
        char body[512];
        snprintf(body, sizeof body,
                 "{" SYNC_JSON
                 ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},\"target\":%s}",
                 bad[i]);
        d = test_ask(API_INVERSE, body, &st);
        assert_int_equal(st, 422);
        text = cJSON_PrintUnformatted(d);
        assert_non_null(strstr(text, "\"pointer\":\"/target"));
        cJSON_free(text);
        cJSON_Delete(d);
    }
}

static void a_shift_force_is_scaled_the_same_way(void **state) {
    (void)state;
    int st;
    cJSON *d =
        test_ask(API_INVERSE,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1},\"actuation\":{"
                 "\"shift_force\":400,\"cones\":{\"count\":1,\"mean_radius\":0.04,\"half_angle\":"
                 "0.1134,\"friction\":0.1}},\"target\":{\"t_s\":0.1},\"samples\":0}",
                 &st);
    assert_int_equal(st, 200);
    /* the closed form in force: F = (impulse/T + 6) sin(alpha) / (n mu R_m) */
    double f = (IMPULSE / 0.1 + 6.0) * sin(0.1134) / (0.1 * 0.04);
    assert_close(test_num(d, "shift_force"), f, 1e-14);
    assert_close(test_num(d, "plan.t_s"), 0.1, 1e-13);
    cJSON_Delete(d);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(constant_loads_give_the_closed_form),
        cmocka_unit_test(a_harmonic_load_agrees_with_a_dense_scan_and_the_plan_solver),
        cmocka_unit_test(a_table_control_agrees_with_the_plan_solver),
        cmocka_unit_test(a_minimum_inside_the_interval_reaches_early),
        cmocka_unit_test(control_max_gives_the_window_and_its_limit),
        cmocka_unit_test(a_negative_control_or_bad_target_is_refused),
        cmocka_unit_test(a_shift_force_is_scaled_the_same_way),
    };
    return cmocka_run_group_tests_name("inverse", tests, NULL, NULL);
}
