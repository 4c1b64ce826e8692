/* test_optimize_linings.c - /v1/optimize's choice among named linings against closed forms here. */
#include "helpers.h"
#include "optimize_fixture.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/*
 * Constant loads L = 6 N*m and a constant shift force: t_s = impulse / (M_F - L), with
 * M_F = (n mu R / sin alpha) * linkage * F (test_optimize.c derives it), so the least force for
 * a target T is F = (L + impulse/T) sin(alpha) / (n mu R linkage), least at the largest R. The
 * cones' peak pressure there is p = (L + impulse/T) / (2 pi n mu R^2 b), whatever alpha: a lining
 * with more friction needs less force and less pressure. Lining "brass" (mu 0.08, no limit of its
 * own), "carbon" (mu 0.12, a pressure limit): carbon wins when its limit allows p at R = 0.05,
 * and loses to brass (its designs all over the limit) when it does not.
 */

static void the_best_lining_wins_by_the_closed_form(void **state) {
    (void)state;
    const double T = 0.2, n = 2.0, R = 0.05, b = 0.006, alpha = 0.15;
    const double mf = LOAD + IMPULSE / T;
    const double mu[2] = {0.08, 0.12};
    double p_carbon = mf / (2.0 * M_PI * n * mu[1] * R * R * b);
    const double factors[2] = {1.2, 0.9}; /* carbon's limit over its pressure at the optimum */
    for (int k = 0; k < 2; k++) {
        char body[2048];
        snprintf(body, sizeof body,
                 "{" SYS_JSON ",\"actuation\":{\"shift_force\":200,\"linkage\":{\"ratio\":1.5,"
                 "\"efficiency\":0.92},\"cones\":{\"count\":2,\"mean_radius\":0.04,\"half_angle\":"
                 "0.15,\"friction\":0.1,\"width\":0.006}},\"optimize\":{\"objective\":{"
                 "\"minimize\":\"shift_force\",\"target\":{\"t_s\":%.17g}},\"variables\":["
                 "{\"parameter\":\"/actuation\",\"linings\":[{\"name\":\"brass\",\"friction\":"
                 "0.08},{\"name\":\"carbon\",\"friction\":{\"law\":\"constant\",\"value\":0.12},"
                 "\"limits\":{\"pressure\":%.17g}}]},"
                 "{\"parameter\":\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.05}],"
                 "\"starts\":2}}",
                 T, factors[k] * p_carbon);
        int st;
        cJSON *d = test_ask(API_OPTIMIZE, body, &st);
        assert_int_equal(st, 200);
        int won = k == 0 ? 1 : 0;
        const cJSON *lining = cJSON_GetObjectItemCaseSensitive(d, "lining");
        assert_string_equal(cJSON_GetObjectItemCaseSensitive(lining, "name")->valuestring,
                            won ? "carbon" : "brass");
        assert_true(test_num(lining, "index") == won);
        double force = mf * sin(alpha) / (n * mu[won] * R * LINKAGE);
        assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(d, "feasible")));
        assert_close(test_num(d, "objective.value"), force, 1e-9);
        assert_close(test_num(d, "variables.0.value"), R, 1e-12);
        /* each lining's own result: brass always feasible at its closed form, carbon over its
         * limit in the second case */
        assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(
            cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(d, "linings"), 0), "feasible")));
        assert_close(test_num(d, "linings.0.objective"),
                     mf * sin(alpha) / (n * mu[0] * R * LINKAGE), 1e-9);
        const cJSON *carbon = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(d, "linings"), 1);
        assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(carbon, "feasible")) == (k == 0));
        /* the optimum carries the winner's law and, for carbon, its limit */
        const cJSON *opt = cJSON_GetObjectItemCaseSensitive(d, "optimum");
        const cJSON *act = cJSON_GetObjectItemCaseSensitive(opt, "actuation");
        const cJSON *limits = cJSON_GetObjectItemCaseSensitive(act, "limits");
        assert_true((limits != NULL) == (won == 1));
        char *text = cJSON_PrintUnformatted(opt);
        int status;
        cJSON *plan = test_ask(API_PLAN, text, &status);
        cJSON_free(text);
        assert_int_equal(status, 200);
        assert_close(test_num(plan, "t_s"), T, 1e-9);
        cJSON_Delete(plan);
        cJSON_Delete(d);
    }
}

static void bad_linings_are_refused_at_their_pointers(void **state) {
    (void)state;
    const char *head = "{" SYS_JSON ",\"actuation\":{\"shift_force\":200,\"cones\":{\"count\":2,"
                       "\"mean_radius\":0.04,\"half_angle\":0.15,\"friction\":0.1}},\"optimize\":{"
                       "\"objective\":{\"minimize\":\"t_s\"},\"variables\":[{\"parameter\":"
                       "\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.05},";
    const struct {
        const char *lining, *pointer;
    } cases[] = {
        {"{\"parameter\":\"/actuation\",\"linings\":[{\"name\":\"a\",\"friction\":-1}]}",
         "/optimize/variables/1/linings/0/friction"},
        {"{\"parameter\":\"/actuation\",\"linings\":[{\"name\":\"a\",\"friction\":0.1},{\"name\":"
         "\"a\",\"friction\":0.1}]}",
         "/optimize/variables/1/linings/1"},
        {"{\"parameter\":\"/actuation\",\"linings\":[{\"name\":\"a\"}]}",
         "/optimize/variables/1/linings/0"},
        {"{\"parameter\":\"/inertia\",\"linings\":[{\"name\":\"a\",\"friction\":0.1}]}",
         "/optimize/variables/1/parameter"},
        {"{\"parameter\":\"/actuation\",\"linings\":[]}", "/optimize/variables/1/linings"},
        {"{\"parameter\":\"/actuation\",\"linings\":[{\"name\":\"a\",\"friction\":0.1,"
         "\"limits\":{\"pressure\":\"high\"}}]}",
         "/optimize/variables/1/linings/0/limits/pressure"},
        {"{\"parameter\":\"/actuation\",\"min\":1,\"linings\":[{\"name\":\"a\",\"friction\":0.1}]}",
         "/optimize/variables/1/min"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char body[2048];
        snprintf(body, sizeof body, "%s%s]}}", head, cases[i].lining);
        test_expect_problem(API_OPTIMIZE, body, cases[i].pointer, i);
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_best_lining_wins_by_the_closed_form),
        cmocka_unit_test(bad_linings_are_refused_at_their_pointers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
