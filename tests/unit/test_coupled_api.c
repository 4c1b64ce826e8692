/* test_coupled_api.c - the coupled model through the API: problems, sweeps, studies, inverse. */
#include "helpers.h"

#include "../../api/api.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The brass example (api/examples/design-coupled-brass.json) without its trajectory. */
static cJSON *brass(void) {
    FILE *f = fopen("api/examples/design-coupled-brass.json", "rb");
    assert_non_null(f);
    static char buf[16384];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    cJSON *r = cJSON_Parse(buf);
    assert_non_null(r);
    cJSON_DeleteItemFromObjectCaseSensitive(r, "samples");
    cJSON_AddNumberToObject(r, "samples", 0);
    return r;
}

/* The object at a '/'-separated path (without its last member), created as needed. */
static cJSON *parent_of(cJSON *root, const char *path, char *last, size_t cap) {
    char buf[256];
    snprintf(buf, sizeof buf, "%s", path);
    char *slash = strrchr(buf, '/');
    assert_non_null(slash);
    snprintf(last, cap, "%s", slash + 1);
    *slash = '\0';
    cJSON *o = root;
    for (char *key = slash == buf ? NULL : strtok(buf + 1, "/"); key != NULL;
         key = strtok(NULL, "/")) {
        cJSON *next = cJSON_GetObjectItemCaseSensitive(o, key);
        if (next == NULL) {
            next = cJSON_AddObjectToObject(o, key);
        }
        o = next;
    }
    return o;
}

/* root with the member at path set to the JSON text value (or removed, value NULL). */
static void set(cJSON *root, const char *path, const char *value) {
    char last[64];
    cJSON *o = parent_of(root, path, last, sizeof last);
    cJSON_DeleteItemFromObjectCaseSensitive(o, last);
    if (value != NULL) {
        cJSON *v = cJSON_Parse(value);
        assert_non_null(v);
        cJSON_AddItemToObject(o, last, v);
    }
}

static char *text(const cJSON *r) {
    char *s = cJSON_PrintUnformatted(r);
    assert_non_null(s);
    return s;
}

static double t_s_with(const char *path, const char *value) {
    cJSON *r = brass();
    set(r, path, value);
    char *s = text(r);
    int st;
    cJSON *d = test_ask(API_PLAN, s, &st);
    assert_int_equal(st, 200);
    double t = test_num(d, "t_s");
    cJSON_Delete(d);
    cJSON_free(s);
    cJSON_Delete(r);
    return t;
}

static void the_coupled_model_s_problems_name_their_members(void **state) {
    (void)state;
    static const struct {
        const char *path, *value, *pointer;
    } cases[] = {
        {"/dynamics", "\"quantum\"", "/dynamics"},
        {"/dynamics", NULL, "/actuation/cones/friction/law"},
        {"/dynamics", NULL, "/actuation/thermal"},
        {"/actuation/cones/friction", "{\"law\":\"stribeck\",\"static\":0.12,\"stribeck_speed\":1}",
         "/actuation/cones/friction/dynamic"},
        {"/actuation/cones/friction/value", "[[0.1,0.1],[0.1]]", "/actuation/cones/friction/value"},
        {"/actuation/cones/friction/speed", "[0,2,1,4,8]", "/actuation/cones/friction/speed/2"},
        {"/actuation/cones/friction",
         "{\"law\":\"constant\",\"value\":0.1,\"temperature_factor\":"
         "{\"coefficient\":-0.001}}",
         "/actuation/cones/friction/temperature_factor/reference"},
        {"/actuation/thermal", NULL, "/actuation/cones/friction/temperature"},
        {"/actuation/cones/width", NULL, "/actuation/cones/width"},
        {"/actuation/thermal/ring/mass", "-1", "/actuation/thermal/ring/mass"},
        {"/actuation/thermal/share", "0.5", "/actuation/thermal/share"},
        {"/actuation/thermal/oil", "-300", "/actuation/thermal/oil"},
        {"/actuation/limits/surface_temperature", "-400", "/actuation/limits/surface_temperature"},
        {"/repeat", "{\"count\":0,\"interval\":1}", "/repeat/count"},
        {"/repeat", "{\"count\":2,\"interval\":-1}", "/repeat/interval"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        cJSON *r = brass();
        set(r, cases[i].path, cases[i].value);
        char *s = text(r);
        test_expect_problem(API_PLAN, s, cases[i].pointer, i);
        cJSON_free(s);
        cJSON_Delete(r);
    }
    /* one problem, at the oil, when the initial temperature is left to be the oil's */
    cJSON *r = brass();
    set(r, "/actuation/thermal/oil", "-300");
    char *s = text(r);
    int st;
    cJSON *d = test_ask(API_PLAN, s, &st);
    assert_int_equal(st, 422);
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(d, "errors")), 1);
    cJSON_Delete(d);
    cJSON_free(s);
    cJSON_Delete(r);
    /* repeated shifts carry temperatures: without a thermal model they are refused */
    r = brass();
    set(r, "/actuation/thermal", NULL);
    set(r, "/actuation/limits", NULL);
    set(r, "/actuation/cones/friction", "0.1");
    set(r, "/repeat", "{\"count\":3,\"interval\":1}");
    s = text(r);
    test_expect_problem(API_PLAN, s, "/repeat", 0);
    cJSON_free(s);
    cJSON_Delete(r);
}

static void a_coupled_sweep_solves_each_point_like_a_plan(void **state) {
    (void)state;
    cJSON *r = brass();
    set(r, "/sweep",
        "{\"parameter\":\"/actuation/cones/mean_radius\",\"values\":[0.07,0.08,0.09]}");
    char *s = text(r);
    int st;
    cJSON *d = test_ask(API_SWEEP, s, &st);
    assert_int_equal(st, 200);
    static const char *const radius[] = {"0.07", "0.08", "0.09"};
    for (int i = 0; i < 3; i++) {
        char path[16];
        snprintf(path, sizeof path, "t_s.%d", i);
        assert_true(test_num(d, path) == t_s_with("/actuation/cones/mean_radius", radius[i]));
    }
    assert_true(test_num(d, "t_s.0") > test_num(d, "t_s.2")); /* a larger cone is quicker */
    cJSON_Delete(d);
    cJSON_free(s);
    cJSON_Delete(r);
}

static void coupled_tolerance_corners_are_the_plans_at_the_corners(void **state) {
    (void)state;
    cJSON *r = brass();
    set(r, "/method", "\"corners\"");
    set(r, "/tolerances",
        "[{\"parameter\":\"/actuation/cones/mean_radius\",\"minus\":0.01,\"plus\":0.01}]");
    char *s = text(r);
    int st;
    cJSON *d = test_ask(API_TOLERANCE, s, &st);
    assert_int_equal(st, 200);
    assert_true(test_num(d, "t_s.min") == t_s_with("/actuation/cones/mean_radius", "0.09"));
    assert_true(test_num(d, "t_s.max") == t_s_with("/actuation/cones/mean_radius", "0.07"));
    assert_true(test_num(d, "failures.samples") == 0.0);
    assert_true(test_num(d, "surface_temperature_peak.max") >
                test_num(d, "surface_temperature_peak.min"));
    cJSON_Delete(d);
    cJSON_free(s);
    /* a Latin hypercube of the same: every sample within the corners (t_s is monotone in R_m) */
    set(r, "/method", "\"latin_hypercube\"");
    set(r, "/count", "40");
    s = text(r);
    d = test_ask(API_TOLERANCE, s, &st);
    assert_int_equal(st, 200);
    assert_true(test_num(d, "t_s.min") >= t_s_with("/actuation/cones/mean_radius", "0.09"));
    assert_true(test_num(d, "t_s.max") <= t_s_with("/actuation/cones/mean_radius", "0.07"));
    cJSON_Delete(d);
    cJSON_free(s);
    cJSON_Delete(r);
}

static void the_coupled_inverse_finds_the_least_force_for_the_target(void **state) {
    (void)state;
    static const char *const targets[] = {"0.1", "0.12", "0.2"};
    for (int i = 0; i < 3; i++) {
        double target = strtod(targets[i], NULL);
        cJSON *r = brass();
        char member[48];
        snprintf(member, sizeof member, "{\"t_s\":%s}", targets[i]);
        set(r, "/target", member);
        char *s = text(r);
        int st;
        cJSON *d = test_ask(API_INVERSE, s, &st);
        assert_int_equal(st, 200);
        double k = test_num(d, "scale"), t = test_num(d, "t_s");
        assert_close(t, target, 1e-12);
        assert_true(test_num(d, "plan.t_s") == t);
        assert_true(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(d, "reached_early")));
        /* the same force through the linkage: the same t_s; a little less force misses it */
        char ratio[64];
        snprintf(ratio, sizeof ratio, "%.17g", k);
        assert_close(t_s_with("/actuation/linkage/ratio", ratio), target, 1e-12);
        snprintf(ratio, sizeof ratio, "%.17g", k * (1.0 - 1e-6));
        assert_true(t_s_with("/actuation/linkage/ratio", ratio) > target);
        cJSON_Delete(d);
        cJSON_free(s);
        cJSON_Delete(r);
    }
    /* a target the force cannot reach within the pressure limit is refused with the scales */
    cJSON *r = brass();
    set(r, "/target", "{\"t_s\":0.01}");
    set(r, "/actuation/limits/pressure", "2e6");
    char *s = text(r);
    int st;
    cJSON *d = test_ask(API_INVERSE, s, &st);
    assert_int_equal(st, 422);
    assert_string_equal(cJSON_GetObjectItemCaseSensitive(d, "type")->valuestring,
                        "/problems/target-unreachable");
    assert_true(test_num(d, "scale_needed") > test_num(d, "scale_max"));
    cJSON_Delete(d);
    cJSON_free(s);
    cJSON_Delete(r);
}

static void a_batch_mixes_the_two_models(void **state) {
    (void)state;
    cJSON *coupled = brass();
    cJSON *paper = cJSON_Duplicate(coupled, true);
    set(paper, "/dynamics", NULL);
    set(paper, "/actuation/thermal", NULL);
    set(paper, "/actuation/limits", NULL);
    set(paper, "/actuation/cones/friction", "0.1");
    cJSON *batch = cJSON_CreateObject();
    cJSON *plans = cJSON_AddArrayToObject(batch, "plans");
    cJSON_AddItemToArray(plans, cJSON_Duplicate(coupled, true));
    cJSON_AddItemToArray(plans, paper);
    char *s = text(batch);
    int st;
    cJSON *d = test_ask(API_BATCH, s, &st);
    assert_int_equal(st, 200);
    assert_true(test_num(d, "results.0.status") == 200.0);
    assert_true(test_num(d, "results.1.status") == 200.0);
    assert_true(test_num(d, "results.0.plan.t_s") == t_s_with("/dynamics", "\"coupled\""));
    assert_string_equal(
        cJSON_GetObjectItemCaseSensitive(
            cJSON_GetObjectItemCaseSensitive(
                cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(d, "results"), 0), "plan"),
            "dynamics")
            ->valuestring,
        "coupled");
    cJSON_Delete(d);
    cJSON_free(s);
    cJSON_Delete(batch);
    cJSON_Delete(coupled);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_coupled_model_s_problems_name_their_members),
        cmocka_unit_test(a_coupled_sweep_solves_each_point_like_a_plan),
        cmocka_unit_test(coupled_tolerance_corners_are_the_plans_at_the_corners),
        cmocka_unit_test(the_coupled_inverse_finds_the_least_force_for_the_target),
        cmocka_unit_test(a_batch_mixes_the_two_models),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
