/* test_tolerance.c - tolerance studies: corners give the closed form's exact extremes, the same
 * seed the same bytes, the linear estimate the corners for small tolerances, and failures are
 * counted by reason. */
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

/* t_s = impulse / (M_F - M_v - M_d) for constant loads (eq. 20), written out. */
static double closed_form(double jv, double mf, double mv) {
    return 100.0 * (jv * (1.5 - 1.0) + 0.001 * (1.5 - 1.2)) / (mf - mv - 1.0);
}

static void corners_give_the_exact_extremes_of_a_monotone_t_s(void **state) {
    (void)state;
    const double dj = 0.002, dc = 3.0, dvm = 1.0, dvp = 2.0;
    char body[1024];
    snprintf(body, sizeof body,
             "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},\"tolerances\":["
             "{\"parameter\":\"/inertia/sleeve\",\"minus\":%g,\"plus\":%g},"
             "{\"parameter\":\"/loads/control\",\"minus\":%g,\"plus\":%g},"
             "{\"parameter\":\"/loads/vehicle\",\"minus\":%g,\"plus\":%g}],\"method\":\"corners\"}",
             dj, dj, dc, dc, dvm, dvp);
    int st;
    cJSON *d = test_ask(API_TOLERANCE, body, &st);
    assert_int_equal(st, 200);
    assert_int_equal((int)test_num(d, "count"), 8);
    /* t_s grows with J_v and M_v and falls with M_F: its extremes are two corners */
    double lo = closed_form(0.05 - dj, 60 + dc, 5 - dvm),
           hi = closed_form(0.05 + dj, 60 - dc, 5 + dvp);
    assert_close(test_num(d, "t_s.min"), lo, 1e-15);
    assert_close(test_num(d, "t_s.max"), hi, 1e-15);
    /* and the mean is the mean of the eight corners */
    double mean = 0.0;
    for (int i = 0; i < 8; i++) {
        mean += closed_form(i & 1 ? 0.05 + dj : 0.05 - dj, i & 2 ? 60 + dc : 60 - dc,
                            i & 4 ? 5 + dvp : 5 - dvm) /
                8.0;
    }
    assert_close(test_num(d, "t_s.mean"), mean, 1e-14);
    cJSON_Delete(d);
}

static void the_same_seed_gives_the_same_bytes(void **state) {
    (void)state;
#define SEEDED                                                                                     \
    "{" SYNC_JSON ",\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":8,"             \
    "\"angular_frequency\":150,\"phase\":0}],\"drag\":1,\"control\":60},\"tolerances\":[{"         \
    "\"parameter\":"                                                                               \
    "\"/loads/vehicle/1/phase\",\"minus\":3.1,\"plus\":3.1},{\"parameter\":\"/inertia/sleeve\","   \
    "\"minus\":0.001,\"plus\":0.001,\"distribution\":\"normal\"}],\"count\":300,\"seed\":%d}"
    char body[1024];
    api_response r[3];
    for (int i = 0; i < 3; i++) {
        snprintf(body, sizeof body, SEEDED, i < 2 ? 7 : 8);
        api_handle(API_TOLERANCE, body, strlen(body), NULL, &r[i]);
        assert_int_equal(r[i].status, 200);
    }
    assert_int_equal(r[0].body.len, r[1].body.len);
    assert_memory_equal(r[0].body.data, r[1].body.data, r[0].body.len);
    assert_true(r[0].body.len != r[2].body.len ||
                memcmp(r[0].body.data, r[2].body.data, r[0].body.len) != 0);
    for (int i = 0; i < 3; i++) {
        api_response_free(&r[i]);
    }
}

static void the_linear_estimate_matches_the_corners_for_small_tolerances(void **state) {
    (void)state;
    int st;
    cJSON *d =
        test_ask(API_TOLERANCE,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                 "\"tolerances\":[{\"parameter\":\"/inertia/sleeve\",\"minus\":1e-5,\"plus\":1e-5},"
                 "{\"parameter\":\"/loads/control\",\"minus\":0.006,\"plus\":0.006}],"
                 "\"method\":\"corners\"}",
                 &st);
    assert_int_equal(st, 200);
    const cJSON *lin = cJSON_GetObjectItem(d, "linear");
    double span = test_num(d, "t_s.max") - test_num(d, "t_s.min");
    /* first order in tolerances of 2e-4 and 1e-4 relative: the gap is second order, below
     * 1e-3 of the span */
    assert_true(fabs(test_num(lin, "worst_case.min") - test_num(d, "t_s.min")) < 1e-3 * span);
    assert_true(fabs(test_num(lin, "worst_case.max") - test_num(d, "t_s.max")) < 1e-3 * span);
    /* and the variance shares add up to 1 */
    double shares = 0.0;
    const cJSON *p;
    cJSON_ArrayForEach(p, cJSON_GetObjectItem(lin, "parameters")) {
        shares += cJSON_GetObjectItem(p, "share")->valuedouble;
    }
    assert_close(shares, 1.0, 1e-14);
    cJSON_Delete(d);
}

static void failures_are_counted_by_reason_never_fatal(void **state) {
    (void)state;
    int st;
    /* the control spans 3 to 63: below M_v + M_d = 6 no root; above 50 over control_max */
    cJSON *d = test_ask(API_TOLERANCE,
                        "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":33},"
                        "\"control_max\":50,\"tolerances\":[{\"parameter\":\"/loads/control\","
                        "\"minus\":30,\"plus\":30}],\"count\":600,\"seed\":3}",
                        &st);
    assert_int_equal(st, 200);
    const cJSON *f = cJSON_GetObjectItem(d, "failures");
    /* the Latin hypercube puts exactly one sample in each of 600 strata of width 0.1 N*m: the
     * strata below 6 N*m (30 of them) have no root, those above 50 N*m (130) exceed the cap;
     * the stratum across each boundary (at 6 and at 50, both edges) holds one either way */
    double no_root = test_num(f, "no_root"), above = test_num(f, "control_above_max");
    assert_true(no_root >= 30 && no_root <= 31);
    assert_true(above >= 129 && above <= 130);
    assert_close(test_num(f, "samples"), no_root + above, 0);
    assert_close(test_num(d, "t_s.samples"), 600 - no_root - above, 0);
    cJSON_Delete(d);
}

static void bad_tolerances_have_their_pointers(void **state) {
    (void)state;
    const struct {
        const char *extra, *pointer;
    } cases[] = {
        {"\"tolerances\":[{\"parameter\":\"/inertia/shaft\",\"minus\":1,\"plus\":1}]",
         "/tolerances/0/parameter"},
        {"\"tolerances\":[{\"parameter\":\"/inertia/sleeve\",\"minus\":-1,\"plus\":1}]",
         "/tolerances/0/minus"},
        {"\"tolerances\":[{\"parameter\":\"/inertia/sleeve\",\"minus\":1,\"plus\":1,"
         "\"distribution\":\"cauchy\"}]",
         "/tolerances/0/distribution"},
        {"\"tolerances\":[]", "/tolerances"},
        {"\"tolerances\":[{\"parameter\":\"/inertia/sleeve\",\"minus\":1,\"plus\":1}],\"count\":0",
         "/count"},
        {"\"tolerances\":[{\"parameter\":\"/inertia/sleeve\",\"minus\":1,\"plus\":1}],"
         "\"method\":\"sobol\"",
         "/method"},
        {"\"tolerances\":[{\"parameter\":\"/inertia/sleeve\",\"minus\":1,\"plus\":1}],"
         "\"method\":\"corners\",\"count\":4",
         "/count"},
        {"\"tolerances\":[{\"parameter\":\"/inertia/sleeve\",\"minus\":1,\"plus\":1},"
         "{\"parameter\":\"/inertia/sleeve\",\"minus\":1,\"plus\":1}]",
         "/tolerances/1/parameter"},
        {"\"tolerances\":[{\"parameter\":\"/samples\",\"minus\":1,\"plus\":1}]",
         "/tolerances/0/parameter"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char body[1024];
        snprintf(body, sizeof body,
                 "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},%s}",
                 cases[i].extra);
        test_expect_problem(API_TOLERANCE, body, cases[i].pointer, i);
    }
}

/* The documented generator: SplitMix64's published first outputs for seed 0, and a Latin
 * hypercube that uses each stratum once. */
static void the_generator_and_the_hypercube_are_what_they_say(void **state) {
    (void)state;
    sync_rng r;
    sync_rng_seed(&r, 0);
    assert_true(sync_rng_next(&r) == 0xe220a8397b1dcdafull);
    assert_true(sync_rng_next(&r) == 0x6e789e6aa1b965f4ull);
    assert_true(sync_rng_next(&r) == 0x06c45d188009454full);
    enum { N = 97, M = 3 };
    double u[N * M];
    size_t perm[N];
    sync_rng_seed(&r, 5);
    sync_latin_hypercube(&r, N, M, u, perm);
    for (int j = 0; j < M; j++) {
        int seen[N] = {0};
        for (int i = 0; i < N; i++) {
            assert_true(u[i * M + j] > 0.0 && u[i * M + j] < 1.0);
            seen[(int)(u[i * M + j] * N)]++;
        }
        for (int i = 0; i < N; i++) {
            assert_int_equal(seen[i], 1);
        }
    }
    /* the truncated normal: symmetric, within [-3, 3], its median 0 */
    assert_close_abs(sync_truncated_normal_quantile(0.5), 0.0, 1.0, 1e-14);
    assert_close(sync_truncated_normal_quantile(0.999999999), 3.0, 1e-6);
    assert_close(sync_truncated_normal_quantile(0.25), -sync_truncated_normal_quantile(0.75),
                 1e-13);
    /* SciPy: truncnorm(-3, 3).std() and .ppf(0.25) */
    assert_close(sync_truncated_normal_sd(), 0.9865783925581086, 1e-14);
    assert_close(sync_truncated_normal_quantile(0.25), -0.6723672950630585, 1e-13);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(corners_give_the_exact_extremes_of_a_monotone_t_s),
        cmocka_unit_test(the_same_seed_gives_the_same_bytes),
        cmocka_unit_test(the_linear_estimate_matches_the_corners_for_small_tolerances),
        cmocka_unit_test(failures_are_counted_by_reason_never_fatal),
        cmocka_unit_test(bad_tolerances_have_their_pointers),
        cmocka_unit_test(the_generator_and_the_hypercube_are_what_they_say),
    };
    return cmocka_run_group_tests_name("tolerance", tests, NULL, NULL);
}
