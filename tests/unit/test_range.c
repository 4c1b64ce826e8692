/* test_range.c - numbers at the edges of double precision: 422s instead of zeros and nulls, the
 * first root whatever the horizon, and no non-finite number in a 200. */
#include "helpers.h"

#include "../../api/api.h"

#include <cjson/cJSON.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* G(t) = 0.1 t + (127/50) sin(50 t) - impulse for control 0.1 + 127 sin(50 t + pi/2), no load
 * (written out here, independent of the core). */
static double issue8_g(double t, double impulse) {
    return 0.1 * t + 127.0 / 50.0 * sin(50.0 * t) - impulse;
}

/* The first t > 0 with G(t) >= 0 by a dense scan (step 1e-5 s) and bisection. */
static double issue8_first_root(double impulse) {
    double h = 1e-5, a = 0.0;
    while (issue8_g(a + h, impulse) < 0.0) {
        a += h;
    }
    double b = a + h;
    for (int i = 0; i < 200; i++) {
        double m = 0.5 * (a + b);
        *(issue8_g(m, impulse) < 0.0 ? &a : &b) = m;
    }
    return b;
}

static void a_huge_horizon_still_gives_the_first_root(void **state) {
    (void)state;
    const double coef[9] = {0.1, 0, 0, 0, 0, 0, 0, 0, 0};
    sync_term f[2] = {test_polynomial(9, coef), test_harmonic(127.0, 50.0, M_PI / 2)};
    sync_system s =
        test_system((sync_profile){NULL, 0}, (sync_profile){NULL, 0}, (sync_profile){f, 2});
    double impulse = 100.0 * (0.05 * 0.5 + 0.001 * 0.3), expected = issue8_first_root(impulse);
    assert_true(expected < 0.03); /* the first root, not the later one near 13.4557 s */
    /* the core's search itself, at horizons whose bounds overflow (h^8 > DBL_MAX) and at the limit
     */
    const double horizons[] = {60.0, SYNC_HORIZON_MAX, 1e39, 1e300, DBL_MAX};
    for (size_t i = 0; i < sizeof horizons / sizeof horizons[0]; i++) {
        double t_s = 0.0;
        assert_int_equal(sync_solve_time(&s, horizons[i], false, &t_s, NULL), SYNC_OK);
        assert_close(t_s, expected, 1e-9);
    }
    /* a non-zero top coefficient whose bound is infinite (not NaN) over the long windows: the
     * step shrinks, never skips; 1e-30 t^8 adds nothing measurable before 0.03 s */
    const double tiny_top[9] = {0.1, 0, 0, 0, 0, 0, 0, 0, 1e-30};
    f[0] = test_polynomial(9, tiny_top);
    for (size_t i = 2; i < sizeof horizons / sizeof horizons[0]; i++) {
        double t_s = 0.0;
        assert_int_equal(sync_solve_time(&s, horizons[i], false, &t_s, NULL), SYNC_OK);
        assert_close(t_s, expected, 1e-9);
    }
    /* the horizon above the limit is refused by validation, naming the horizon */
    sync_options o = test_options(SYNC_SPLIT_CONSTANT);
    o.horizon = 1e39;
    sync_issue is[4];
    assert_int_equal(sync_validate(&s, &o, is, 4), 1);
    assert_int_equal(is[0].field, SYNC_FIELD_HORIZON);
    assert_int_equal(is[0].reason, SYNC_ERR_ABOVE_LIMIT);
    o.horizon = SYNC_HORIZON_MAX;
    assert_int_equal(sync_validate(&s, &o, is, 4), 0);
}

/* Found by the fuzz oracle: a drag spike of 1.1e300 made the safe step too small to move t at
 * a knot, and the search took the knot for a root (G = -548 there). The step's first-order bound
 * is one-sided now, and a step that cannot move t is never a root unless G is zero there. */
static void a_load_spike_is_no_false_root(void **state) {
    (void)state;
    const double ts[9] = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.08, 0.10};
    const double vs[9] = {1.20, 1.15, 1.05, 0.98, 0.95, 0.97, 1.42, 1.11e300, 1.12};
    const double ct[2] = {0.0, 0.015}, cv[2] = {0.0, 79.0};
    double cum[18], ccum[4];
    sync_term v = test_constant(5.0), d = test_table(9, ts, vs, cum),
              f = test_table(2, ct, cv, ccum);
    sync_system s =
        test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){&f, 1});
    s.inertia_sleeve = 0.055;
    s.inertia_ring = 5.001;
    s.ring_ratio = 0.3;
    s.gear_step = 1.4;
    /* G at the knot 0.06, by hand: 100 [0.055 (0.4) + 5.001 (1.1)] = 552.31 against
     * integral of Q_c of about 3.8: far from zero; past 0.06 the spike drives G to about -1e298 */
    double t_s, mean = 0.0;
    assert_int_equal(sync_solve_time(&s, 60.0, false, &t_s, &mean), SYNC_ERR_NO_ROOT);
    assert_true(mean < -1e295);
}

/* Found by the fuzz oracle: with Q_c(t) = q < 0 and a large curvature bound, the second-order
 * step -2G/(q + sqrt(q^2 - 2 L2 G)) divided by an exact 0 (q^2 - 2 L2 G rounds to q^2) and the
 * search jumped from 0 to 364 603 s. A harmonic of amplitude 1.2e36 swings G by 2A/w = 5e34
 * within its first period, far past the impulse of 10: the first root lies in that period. */
static void a_falling_start_does_not_overflow_the_step(void **state) {
    (void)state;
    const double c[9] = {0.1, 0, 0, 0, 0, 8, 0, 0, 0};
    sync_term f[2] = {test_polynomial(9, c),
                      test_harmonic(1.2222222222222222e36, 50.0, 41.1159265332)};
    sync_system s =
        test_system((sync_profile){NULL, 0}, (sync_profile){NULL, 0}, (sync_profile){f, 2});
    s.omega = 403.0;
    assert_true(f[1].u.harmonic.amplitude * sin(41.1159265332) < 0.0); /* Q_c(0) < 0 */
    double t_s;
    assert_int_equal(sync_solve_time(&s, SYNC_HORIZON_MAX, false, &t_s, NULL), SYNC_OK);
    assert_true(t_s > 0.0 && t_s < 2.0 * M_PI / 50.0);
}

/* Found by the fuzz oracle: 1e307 t^5 puts the root at 2e-51 s; the quadratic step overflowed
 * to an infinite "safe" step, and the regula falsi polish of [0, 0.95] crawled for its 200 steps
 * without moving its upper end, answering 0.95 s. G = 1e307 t^6/6 - impulse rules there (the
 * other terms add below 1e-49 N*m*s), so t_s = (6 impulse / 1e307)^(1/6). */
static void a_root_decades_below_its_bracket_is_polished(void **state) {
    (void)state;
    const double c[7] = {0.1, 0, 0, 0, 0, 1e307, 4};
    sync_term f[2] = {test_polynomial(7, c), test_harmonic(127.0, 50.0, 1451.19265332)};
    sync_system s =
        test_system((sync_profile){NULL, 0}, (sync_profile){NULL, 0}, (sync_profile){f, 2});
    s.inertia_sleeve = 2.05;
    double impulse = 100.0 * (2.05 * 0.5 + 0.001 * 0.3), t_s;
    assert_int_equal(sync_solve_time(&s, SYNC_HORIZON_MAX, false, &t_s, NULL), SYNC_OK);
    assert_close(t_s, pow(6.0 * impulse / 1e307, 1.0 / 6.0), 1e-12);
}

static void an_impulse_that_underflows_or_overflows_is_invalid(void **state) {
    (void)state;
    sync_term v = test_constant(5.0), d = test_constant(1.0), f = test_constant(60.0);
    sync_system s =
        test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){&f, 1});
    sync_options o = test_options(SYNC_SPLIT_CONSTANT);
    const struct {
        double jv, jr, w;
    } cases[] = {{5e-324, 5e-324, 100.0}, {1e-300, 1e-300, 1e-10}, {1e300, 1e300, 1e300}};
    for (size_t c = 0; c < 3; c++) {
        s.inertia_sleeve = cases[c].jv;
        s.inertia_ring = cases[c].jr;
        s.omega = cases[c].w;
        double impulse = cases[c].w * (cases[c].jv * 0.5 + cases[c].jr * 0.3);
        assert_false(isfinite(impulse) && impulse >= DBL_MIN); /* the premise of the case */
        sync_issue is[8];
        assert_int_equal(sync_validate(&s, &o, is, 8), 5);
        const sync_field want[5] = {SYNC_FIELD_INERTIA_SLEEVE, SYNC_FIELD_INERTIA_RING,
                                    SYNC_FIELD_OMEGA, SYNC_FIELD_RING_RATIO, SYNC_FIELD_GEAR_STEP};
        for (int k = 0; k < 5; k++) {
            assert_int_equal(is[k].field, want[k]);
            assert_int_equal(is[k].reason, SYNC_ERR_IMPULSE_RANGE);
        }
        sync_plan p;
        assert_int_equal(sync_plan_solve(&s, &o, &p, NULL), SYNC_ERR_INVALID);
    }
    /* r * omega overflows while the impulse does not */
    s.inertia_sleeve = 1e-300;
    s.inertia_ring = 1e-300;
    s.omega = 1e300;
    s.gear_step = 1e10;
    sync_issue is[8];
    assert_int_equal(sync_validate(&s, &o, is, 8), 2);
    assert_int_equal(is[0].reason, SYNC_ERR_SPEED_RANGE);
}

static void a_t_s_that_underflows_is_out_of_range(void **state) {
    (void)state;
    /* impulse about 1e-300 N*m*s against 1e300 N*m: t_s = 1e-600 s is 0 in double */
    sync_term v = test_constant(0.0), d = test_constant(0.0), f = test_constant(1e300);
    sync_system s =
        test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){&f, 1});
    s.inertia_sleeve = 1e-300;
    s.inertia_ring = 1e-300;
    s.omega = 1.0;
    sync_options o = test_options(SYNC_SPLIT_CONSTANT);
    assert_int_equal(sync_validate(&s, &o, NULL, 0), 0);
    sync_plan p;
    assert_int_equal(sync_plan_solve(&s, &o, &p, NULL), SYNC_ERR_RANGE);
    double t_s;
    assert_int_equal(sync_solve_time(&s, 60.0, false, &t_s, NULL), SYNC_ERR_RANGE);
    /* constants whose sum overflows */
    sync_term two[2] = {test_constant(DBL_MAX), test_constant(DBL_MAX)};
    s = test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){two, 2});
    assert_int_equal(sync_solve_time(&s, 60.0, false, &t_s, NULL), SYNC_ERR_RANGE);
}

/* Every number of an answer with status 200 is finite (no null where a number belongs). */
static void assert_no_null_numbers(const cJSON *n, const char *where) {
    if (cJSON_IsNull(n)) {
        print_error("null at %s\n", where);
        fail();
    }
    const cJSON *c;
    cJSON_ArrayForEach(c, n) {
        assert_no_null_numbers(c, c->string ? c->string : where);
    }
}

static int answer(api_endpoint ep, const char *body, cJSON **doc) {
    api_response r;
    api_handle(ep, body, strlen(body), NULL, &r);
    int st = r.status;
    *doc = cJSON_ParseWithLength(r.body.data, r.body.len);
    api_response_free(&r);
    assert_non_null(*doc);
    return st;
}

static void extreme_requests_are_422s_never_200s_with_nulls(void **state) {
    (void)state;
    const struct {
        const char *body, *type, *pointer;
    } cases[] = {
        /* item 2 of issue 8: the impulse underflows to 0 */
        {"{\"inertia\":{\"sleeve\":5e-324,\"ring\":5e-324,\"gear\":0.01},\"speed\":{\"omega\":100,"
         "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60}"
         "}",
         "/problems/invalid-request", "/inertia/sleeve"},
        /* ... and overflows */
        {"{\"inertia\":{\"sleeve\":1e300,\"ring\":1e300,\"gear\":0.01},\"speed\":{\"omega\":1e300,"
         "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60}"
         "}",
         "/problems/invalid-request", "/speed/omega"},
        /* item 3: the horizon of the report */
        {"{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":100,"
         "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":0,\"drag\":0,\"control\":["
         "{\"type\":\"polynomial\",\"coefficients\":[0.1,0,0,0,0,0,0,0,0]},{\"type\":\"harmonic\","
         "\"amplitude\":127,\"angular_frequency\":50,\"phase\":1.5707963267948966}]},"
         "\"horizon\":1e39}",
         "/problems/invalid-request", "/horizon"},
        /* t_s underflows */
        {"{\"inertia\":{\"sleeve\":1e-300,\"ring\":1e-300,\"gear\":0.01},\"speed\":{\"omega\":1,"
         "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":0,\"drag\":0,"
         "\"control\":1e300}}",
         "/problems/out-of-range", "/inertia"},
        /* the gear's speed overflows in the trajectory (a tiny gear inertia against its torque) */
        {"{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":1e-320},\"speed\":{\"omega\":100,"
         "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":5,\"drag\":1e299,"
         "\"control\":1e300},\"split\":\"uniform\"}",
         "/problems/out-of-range", "/loads"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        cJSON *d;
        int st = answer(API_PLAN, cases[i].body, &d);
        if (st == 200) {
            assert_no_null_numbers(d, "");
            print_error("case %zu: 200 where a 422 %s was due\n", i, cases[i].type);
            fail();
        }
        assert_int_equal(st, 422);
        assert_string_equal(cJSON_GetObjectItem(d, "type")->valuestring, cases[i].type);
        char *text = cJSON_PrintUnformatted(d);
        char quoted[80];
        snprintf(quoted, sizeof quoted, "\"pointer\":\"%s\"", cases[i].pointer);
        if (strstr(text, quoted) == NULL) {
            print_error("case %zu: wanted %s in %s\n", i, quoted, text);
            fail();
        }
        cJSON_free(text);
        cJSON_Delete(d);
    }
    /* and at the horizon limit the report's request is a 200 with the first root */
    cJSON *d;
    assert_int_equal(
        answer(
            API_PLAN,
            "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":100,"
            "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":0,\"drag\":0,"
            "\"control\":[{\"type\":\"polynomial\",\"coefficients\":[0.1,0,0,0,0,0,0,0,0]},"
            "{\"type\":\"harmonic\",\"amplitude\":127,\"angular_frequency\":50,\"phase\":"
            "1.5707963267948966}]},\"horizon\":1e6,\"samples\":5,\"gradient\":true}",
            &d),
        200);
    assert_no_null_numbers(cJSON_GetObjectItem(d, "trajectory"), "trajectory");
    assert_close(cJSON_GetObjectItem(d, "t_s")->valuedouble, issue8_first_root(2.53), 1e-9);
    cJSON_Delete(d);
}

/* Item 5 of issue 8: value may be NULL in sync_term_eval, whatever the kind. */
static void term_eval_allows_every_output_to_be_null(void **state) {
    (void)state;
    const double c[3] = {1, 2, 3}, ts[2] = {0, 1}, vs[2] = {0, 2};
    double cum[4];
    sync_term terms[4] = {test_constant(2.0), test_harmonic(3.0, 5.0, 0.5), test_polynomial(3, c),
                          test_table(2, ts, vs, cum)};
    for (int k = 0; k < 4; k++) {
        double i1 = NAN, i2 = NAN;
        sync_term_eval(&terms[k], 0.5, NULL, NULL, NULL);
        sync_term_eval(&terms[k], 0.5, NULL, &i1, NULL);
        sync_term_eval(&terms[k], 0.5, NULL, NULL, &i2);
        assert_true(isfinite(i1) && isfinite(i2));
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_huge_horizon_still_gives_the_first_root),
        cmocka_unit_test(a_load_spike_is_no_false_root),
        cmocka_unit_test(a_falling_start_does_not_overflow_the_step),
        cmocka_unit_test(a_root_decades_below_its_bracket_is_polished),
        cmocka_unit_test(an_impulse_that_underflows_or_overflows_is_invalid),
        cmocka_unit_test(a_t_s_that_underflows_is_out_of_range),
        cmocka_unit_test(extreme_requests_are_422s_never_200s_with_nulls),
        cmocka_unit_test(term_eval_allows_every_output_to_be_null),
    };
    return cmocka_run_group_tests_name("range", tests, NULL, NULL);
}
