/* test_parallel.c - sweeps, batches and studies shared over threads: the same bytes, in order,
 * within the budget, whatever the executor does. */
#include "helpers.h"

#include "../../service/base/svc_base.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SYNC_JSON_INERTIA "\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01}"
#define SYNC_JSON                                                                                  \
    SYNC_JSON_INERTIA ",\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5}"

/* An executor that runs the tasks on the calling thread, last first: an order no pool uses. */
static void backwards(void *pool, size_t tasks, api_task_fn fn, void *ctx) {
    (void)pool;
    for (size_t i = tasks; i-- > 0;) {
        fn(ctx, i);
    }
}

/* Sweep points that fail in different ways, with a short problem list (its first entries must be
 * the first problem points of the whole sweep), a batch with refused plans among solved ones,
 * and a study with failing samples. */
static char *large_sweep(void) {
    char *b = malloc(1024);
    snprintf(
        b, 1024,
        "{" SYNC_JSON_INERTIA ",\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5},"
        "\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":8,"
        "\"angular_frequency\":150}],\"drag\":1,\"control\":60},\"control_max\":95,"
        "\"sweep\":[{\"parameter\":\"/speed/ring_ratio\",\"from\":0.9,\"to\":1.6,\"count\":70},"
        "{\"parameter\":\"/loads/control\",\"from\":-20,\"to\":120,\"count\":100}]}");
    return b;
}

static char *large_batch(void) {
    size_t cap = 400 * 256;
    char *b = malloc(cap), *o = b;
    o += sprintf(o, "{\"plans\":[");
    for (int i = 0; i < 400; i++) {
        double control = i % 7 == 3 ? -5.0 : 30.0 + 0.25 * i; /* every 7th plan has no root */
        o += sprintf(o,
                     "%s{" SYNC_JSON ",\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\","
                     "\"amplitude\":4,\"angular_frequency\":300}],\"drag\":1,\"control\":%g}%s}",
                     i ? "," : "", control, i % 11 == 5 ? ",\"samples\":-1" : ",\"samples\":7");
    }
    sprintf(o, "]}");
    return b;
}

static char *large_study(void) {
    char *b = malloc(1024);
    snprintf(b, 1024,
             "{" SYNC_JSON ",\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":8,"
             "\"angular_frequency\":150}],\"drag\":1,\"control\":60},\"control_max\":62,"
             "\"samples\":0,\"tolerances\":[{\"parameter\":\"/loads/control\",\"minus\":5,"
             "\"plus\":5},{\"parameter\":\"/inertia/sleeve\",\"minus\":0.002,\"plus\":0.002,"
             "\"distribution\":\"normal\"}],\"count\":3000,\"seed\":11}");
    return b;
}

/* A 5-speed layshaft gearbox, all 20 shifts at 4 oil temperatures, the coldest of which leaves
 * some downshifts without a plan (the drag beats the cones). */
static char *large_gearbox(void) {
    char *b = malloc(4096), *o = b;
    o += sprintf(o, "{\"shafts\":[{\"name\":\"in\",\"inertia\":0.01,\"drag\":{\"type\":"
                    "\"viscous\",\"coefficient\":2e-4}},{\"name\":\"lay\",\"inertia\":0.002},"
                    "{\"name\":\"out\",\"inertia\":0.005}],\"gears\":[{\"name\":\"c\","
                    "\"shaft\":\"in\"},{\"name\":\"cl\",\"shaft\":\"lay\"}");
    for (int k = 0; k < 4; k++) {
        o += sprintf(o,
                     ",{\"name\":\"l%d\",\"shaft\":\"lay\"},{\"name\":\"g%d\",\"shaft\":"
                     "\"out\",\"mounting\":\"free\",\"inertia\":0.002}",
                     k, k);
    }
    o += sprintf(o, "],\"meshes\":[{\"gears\":[\"c\",\"cl\"],\"ratio\":2}");
    for (int k = 0; k < 4; k++) {
        o += sprintf(o, ",{\"gears\":[\"l%d\",\"g%d\"],\"ratio\":%g}", k, k, (4.0 - 0.8 * k) / 2.0);
    }
    sprintf(o, "],\"clutch\":{\"shaft\":\"in\"},\"output\":{\"shaft\":\"out\",\"speed\":"
               "100},\"synchronizers\":[{\"name\":\"A\",\"shaft\":\"out\",\"ring_inertia\":"
               "1e-4,\"actuation\":{\"shift_force\":400,\"cones\":{\"count\":1,\"mean_radius\":"
               "0.04,\"half_angle\":0.1134,\"friction\":0.1,\"width\":0.008}},\"sides\":[{"
               "\"speed\":\"1\",\"gear\":\"g0\"},{\"speed\":\"2\",\"gear\":\"g1\"}]},{"
               "\"name\":\"B\",\"shaft\":\"out\",\"ring_inertia\":1e-4,\"actuation\":{"
               "\"shift_force\":300,\"cones\":{\"count\":1,\"mean_radius\":0.04,"
               "\"half_angle\":0.1134,\"friction\":0.1}},\"sides\":[{\"speed\":\"3\","
               "\"gear\":\"g2\"},{\"speed\":\"4\",\"gear\":\"g3\"}]},{\"name\":\"C\","
               "\"shaft\":\"out\",\"ring_inertia\":1e-4,\"actuation\":{\"shift_force\":300,"
               "\"cones\":{\"count\":1,\"mean_radius\":0.04,\"half_angle\":0.1134,"
               "\"friction\":0.1}},\"sides\":[{\"speed\":\"5\",\"gear\":\"c\"}]}],\"oil\":{"
               "\"viscosity_40\":30.8,\"viscosity_100\":5.9,\"temperatures\":[-40,0,40,90]}}");
    return b;
}

static void answer(api_endpoint ep, const char *body, const api_limits *lim, api_response *r) {
    api_handle(ep, body, strlen(body), lim, r);
    assert_int_equal(r->status, 200);
}

static void shared_out_answers_are_byte_identical(void **state) {
    (void)state;
    char *bodies[4] = {large_sweep(), large_batch(), large_study(), large_gearbox()};
    const api_endpoint eps[4] = {API_SWEEP, API_BATCH, API_TOLERANCE, API_GEARBOX};
    api_limits serial = api_limits_default();
    serial.max_request_seconds = 0.0;
    serial.max_problems = 7;
    svc_pool pools[3];
    const unsigned sizes[3] = {2, 3, 8};
    api_executor reverse = {.run = backwards, .workers = 5};
    for (int e = 0; e < 4; e++) {
        api_response ref;
        answer(eps[e], bodies[e], &serial, &ref);
        for (int p = 0; p < 4; p++) {
            api_limits lim = serial;
            if (p < 3) {
                assert_true(svc_pool_start(&pools[p], sizes[p]));
                lim.executor = &pools[p].executor;
            } else {
                lim.executor = &reverse;
            }
            api_response r;
            answer(eps[e], bodies[e], &lim, &r);
            if (r.body.len != ref.body.len || memcmp(r.body.data, ref.body.data, r.body.len)) {
                print_error("%s with executor %d differs from the serial answer\n",
                            api_endpoint_name(eps[e]), p);
                fail();
            }
            api_response_free(&r);
            if (p < 3) {
                svc_pool_stop(&pools[p]);
            }
        }
        /* the answers hold what the test meant them to: failures of several kinds */
        cJSON *d = cJSON_ParseWithLength(ref.body.data, ref.body.len);
        if (eps[e] == API_SWEEP) {
            assert_true(test_num(d, "counts.ok") > 1000);
            assert_true(test_num(d, "counts.invalid") > 100);
            assert_true(test_num(d, "counts.control_above_max") > 100);
            assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItem(d, "point_problems")), 7);
        } else if (eps[e] == API_BATCH) {
            assert_int_equal((int)test_num(d, "results.3.status"), 422);
            assert_int_equal((int)test_num(d, "results.5.status"), 422);
            assert_int_equal((int)test_num(d, "results.4.status"), 200);
        } else if (eps[e] == API_TOLERANCE) {
            assert_true(test_num(d, "failures.control_above_max") > 100);
            assert_true(test_num(d, "t_s.samples") > 1000);
        } else {
            assert_int_equal((int)test_num(d, "counts.rows"), 80);
            assert_true(test_num(d, "counts.not_synchronized") > 0);
            assert_true(test_num(d, "counts.ok") > 40);
        }
        cJSON_Delete(d);
        api_response_free(&ref);
        free(bodies[e]);
    }
}

/* A shift request with the given dog position and extra members (a sweep, tolerances). */
static char *shift_body(const char *position, const char *extra) {
    char *b = malloc(2048);
    snprintf(b, 2048,
             "{" SYNC_JSON ",\"loads\":{\"vehicle\":5,\"drag\":1},\"actuation\":{"
             "\"shift_force\":400,\"cones\":{\"count\":1,\"mean_radius\":0.04,\"half_angle\":"
             "0.1134,\"friction\":0.1,\"width\":0.008},\"blocker\":{\"chamfer_angle\":1.0472,"
             "\"pitch_radius\":0.045,\"friction\":0.1}},\"shift\":{\"mass\":1.5,\"damping\":10,"
             "\"detent\":{\"type\":\"geometry\",\"preload\":60,\"flank_angle\":0.6,"
             "\"friction\":0.1,\"depth\":0.0005,\"offset\":0.0012},\"cone_gap\":0.0012,"
             "\"presync\":{\"index_angle\":0.06},\"blocker_gap\":0.0008,\"blocker_depth\":0.0007,"
             "\"dog\":{\"gap\":0.0015,\"chamfer_angle\":0.9,\"radius\":0.055,\"friction\":0.1,"
             "\"depth\":0.0005,\"teeth\":36,\"position\":%s},\"travel\":0.009,\"samples\":3}%s}",
             position, extra);
    return b;
}

/* Shifts shared out: the second bump over 48 positions, a sweep of 12 shifts and a study of 40,
 * byte for byte the serial answer on pools of 2 and 3 threads and an executor running last
 * first; and the budget stops a distribution's positions on every thread. */
static void shifts_shared_out(void **state) {
    (void)state;
    char *bodies[3] = {
        shift_body("{\"distribution\":\"uniform\",\"samples\":48}", ""),
        shift_body("0.01", ",\"sweep\":{\"parameter\":\"/shift/dog/chamfer_angle\",\"from\":0.6,"
                           "\"to\":1.1,\"count\":12}"),
        shift_body("{\"distribution\":\"uniform\"}",
                   ",\"tolerances\":[{\"parameter\":\"/loads/drag\",\"minus\":0.5,\"plus\":2}],"
                   "\"count\":40,\"seed\":3")};
    const api_endpoint eps[3] = {API_SHIFT, API_SWEEP, API_TOLERANCE};
    api_limits serial = api_limits_default();
    serial.max_request_seconds = 0.0;
    api_executor reverse = {.run = backwards, .workers = 4};
    for (int e = 0; e < 3; e++) {
        api_response ref;
        answer(eps[e], bodies[e], &serial, &ref);
        for (int p = 0; p < 3; p++) {
            svc_pool pool;
            api_limits lim = serial;
            if (p < 2) {
                assert_true(svc_pool_start(&pool, p == 0 ? 2 : 3));
                lim.executor = &pool.executor;
            } else {
                lim.executor = &reverse;
            }
            api_response r;
            answer(eps[e], bodies[e], &lim, &r);
            if (r.body.len != ref.body.len || memcmp(r.body.data, ref.body.data, r.body.len)) {
                print_error("shift %s with executor %d differs from the serial answer\n",
                            api_endpoint_name(eps[e]), p);
                fail();
            }
            api_response_free(&r);
            if (p < 2) {
                svc_pool_stop(&pool);
            }
        }
        cJSON *d = cJSON_ParseWithLength(ref.body.data, ref.body.len);
        if (eps[e] == API_SHIFT) {
            assert_true(test_num(d, "second_bump_distribution.counts.contact") > 0);
            assert_true(test_num(d, "second_bump_distribution.counts.no_contact") > 0);
        } else if (eps[e] == API_TOLERANCE) {
            assert_true(test_num(d, "second_bump_peak.samples") > 0);
        }
        cJSON_Delete(d);
        api_response_free(&ref);
    }
    /* the budget: the first position runs, the rest are time_budget */
    svc_pool pool;
    assert_true(svc_pool_start(&pool, 3));
    api_limits lim = serial;
    lim.executor = &pool.executor;
    lim.max_request_seconds = 1e-9;
    api_response r;
    answer(API_SHIFT, bodies[0], &lim, &r);
    cJSON *d = cJSON_ParseWithLength(r.body.data, r.body.len);
    double solved = test_num(d, "second_bump_distribution.solved");
    assert_true(solved >= 1 && solved <= 3);
    assert_true(test_num(d, "second_bump_distribution.counts.time_budget") == 48 - solved);
    cJSON_Delete(d);
    api_response_free(&r);
    svc_pool_stop(&pool);
    for (int e = 0; e < 3; e++) {
        free(bodies[e]);
    }
}

/* With a pool the budget still holds: point 0 always runs, nothing starts once it is spent. */
static void the_budget_holds_on_every_thread(void **state) {
    (void)state;
    svc_pool pool;
    assert_true(svc_pool_start(&pool, 4));
    api_limits lim = api_limits_default();
    lim.executor = &pool.executor;
    lim.max_request_seconds = 1e-9;
    char *sweep = large_sweep();
    api_response r;
    answer(API_SWEEP, sweep, &lim, &r);
    cJSON *d = cJSON_ParseWithLength(r.body.data, r.body.len);
    double solved = 7000 - test_num(d, "counts.time_budget");
    assert_true(solved >= 1 && solved <= 4); /* at most the one each worker had started */
    const cJSON *first =
        cJSON_GetArrayItem(cJSON_GetArrayItem(cJSON_GetObjectItem(d, "reasons"), 0), 0);
    assert_true(cJSON_IsString(first)); /* point 0 ran: with control -20 it has no root */
    assert_string_equal(first->valuestring, "no_root");
    cJSON_Delete(d);
    api_response_free(&r);
    free(sweep);
    char *batch = large_batch();
    answer(API_BATCH, batch, &lim, &r);
    d = cJSON_ParseWithLength(r.body.data, r.body.len);
    assert_int_equal((int)test_num(d, "results.0.status"), 200);
    assert_int_equal((int)test_num(d, "results.399.status"), 422);
    cJSON_Delete(d);
    api_response_free(&r);
    free(batch);
    char *gearbox =
        large_gearbox(); /* rows not started by then: 422s naming how many were solved */
    answer(API_GEARBOX, gearbox, &lim, &r);
    d = cJSON_ParseWithLength(r.body.data, r.body.len);
    double skipped = test_num(d, "counts.time_budget");
    assert_true(skipped >= 76 && skipped <= 79);
    assert_int_equal((int)test_num(d, "rows.79.status"), 422);
    cJSON_Delete(d);
    api_response_free(&r);
    free(gearbox);
    svc_pool_stop(&pool);
}

/* Optimisations shared out (a gearbox's runs, each worker answering /v1/gearbox on its own copy;
 * a plan's under a lining choice): the bytes of the serial answer on every executor. */
static void optimisations_shared_out(void **state) {
    (void)state;
    const char *files[2] = {"api/examples/optimize-gearbox-s12.json",
                            "api/examples/optimize-linings.json"};
    api_limits serial = api_limits_default();
    serial.max_request_seconds = 0.0;
    api_executor reverse = {.run = backwards, .workers = 5};
    for (int f = 0; f < 2; f++) {
        char *body = test_read_file(files[f], NULL);
        api_response ref;
        answer(API_OPTIMIZE, body, &serial, &ref);
        for (int p = 0; p < 2; p++) {
            svc_pool pool;
            api_limits lim = serial;
            if (p == 0) {
                assert_true(svc_pool_start(&pool, 2));
                lim.executor = &pool.executor;
            } else {
                lim.executor = &reverse;
            }
            api_response r;
            answer(API_OPTIMIZE, body, &lim, &r);
            if (r.body.len != ref.body.len || memcmp(r.body.data, ref.body.data, r.body.len)) {
                print_error("%s with executor %d differs from the serial answer\n", files[f], p);
                fail();
            }
            api_response_free(&r);
            if (p == 0) {
                svc_pool_stop(&pool);
            }
        }
        api_response_free(&ref);
        free(body);
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(shared_out_answers_are_byte_identical),
        cmocka_unit_test(the_budget_holds_on_every_thread),
        cmocka_unit_test(shifts_shared_out),
        cmocka_unit_test(optimisations_shared_out),
    };
    return cmocka_run_group_tests_name("parallel", tests, NULL, NULL);
}
