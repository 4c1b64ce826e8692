/* test_request_memory.c - a request's memory does not grow with its invalid points: the peak of
 * live heap bytes, counted by wrapping malloc (-Wl,--wrap), of invalid and valid studies. */
#include "helpers.h"

#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- malloc, counted: the api's calls reach these through the linker's --wrap ------------ */

void *__real_malloc(size_t n);
void __real_free(void *p);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t n);
void *__wrap_malloc(size_t n);
void __wrap_free(void *p);
void *__wrap_calloc(size_t n, size_t size);
void *__wrap_realloc(void *p, size_t n);

static size_t live, peak;

static void counted(void *p, long sign) {
    if (p != NULL) {
        size_t n = malloc_usable_size(p);
        live = sign > 0 ? live + n : live - n;
        peak = live > peak ? live : peak;
    }
}

void *__wrap_malloc(size_t n) {
    void *p = __real_malloc(n);
    counted(p, 1);
    return p;
}

void __wrap_free(void *p) {
    counted(p, -1);
    __real_free(p);
}

void *__wrap_calloc(size_t n, size_t size) {
    void *p = __real_calloc(n, size);
    counted(p, 1);
    return p;
}

void *__wrap_realloc(void *p, size_t n) {
    counted(p, -1);
    void *q = __real_realloc(p, n);
    counted(q != NULL ? q : p, 1); /* a failed realloc keeps p */
    return q;
}

/* The peak of live bytes above those live before, while the api answers body at ep. */
static size_t peak_of(api_endpoint ep, const char *body, int *status) {
    api_response r;
    size_t before = live;
    peak = live;
    api_handle(ep, body, strlen(body), NULL, &r);
    size_t rise = peak - before;
    *status = r.status;
    api_response_free(&r);
    return rise;
}

#define SYNC_JSON                                                                                  \
    "\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},"                                  \
    "\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5},"                              \
    "\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},\"samples\":0"

/* A sweep of n values of the sleeve's inertia, all v; with a second axis of m drag values. */
static char *sweep_body(size_t n, const char *v, size_t m) {
    size_t cap = 256 + (n + m) * 8;
    char *b = malloc(cap);
    assert_non_null(b);
    size_t k = (size_t)snprintf(b, cap,
                                "{" SYNC_JSON ",\"sweep\":[{\"parameter\":"
                                "\"/inertia/sleeve\",\"values\":[");
    for (size_t i = 0; i < n; i++) {
        k += (size_t)snprintf(b + k, cap - k, "%s%s", i ? "," : "", v);
    }
    k += (size_t)snprintf(b + k, cap - k, "]}");
    if (m > 0) {
        k += (size_t)snprintf(b + k, cap - k, ",{\"parameter\":\"/loads/drag\",\"values\":[");
        for (size_t j = 0; j < m; j++) {
            k += (size_t)snprintf(b + k, cap - k, "%s1", j ? "," : "");
        }
        k += (size_t)snprintf(b + k, cap - k, "]}");
    }
    snprintf(b + k, cap - k, "]}");
    return b;
}

/* What an invalid point may cost beyond a valid one: nothing that grows with the points (the
 * list of point problems is capped at max_problems, 100, of a few hundred bytes each). */
#define SLACK (64u * 1024u)

static void a_sweep_of_invalid_points_costs_no_more_than_a_valid_one(void **state) {
    (void)state;
    /* 8000 points of one axis, and 100 x 80 of two (an invalid point of two axes is validated
     * three times, to blame the axis that broke it) */
    const size_t shapes[2][2] = {{8000, 0}, {100, 80}};
    for (int s = 0; s < 2; s++) {
        char *valid = sweep_body(shapes[s][0], "0.05", shapes[s][1]);
        char *invalid = sweep_body(shapes[s][0], "-1", shapes[s][1]);
        int st;
        size_t good = peak_of(API_SWEEP, valid, &st);
        assert_int_equal(st, 200);
        size_t bad = peak_of(API_SWEEP, invalid, &st);
        assert_int_equal(st, 200);
        print_message("sweep %zu x %zu: peak %zu bytes valid, %zu invalid\n", shapes[s][0],
                      shapes[s][1], good, bad);
        assert_true(bad <= good + SLACK);
        free(valid);
        free(invalid);
    }
}

static void a_study_of_invalid_samples_costs_no_more_than_a_valid_one(void **state) {
    (void)state;
    char valid[512], invalid[512];
    snprintf(valid, sizeof valid,
             "{" SYNC_JSON ",\"tolerances\":[{\"parameter\":\"/inertia/sleeve\",\"minus\":0.001,"
             "\"plus\":0.001}],\"count\":6000}");
    snprintf(invalid, sizeof invalid,
             "{" SYNC_JSON ",\"tolerances\":[{\"parameter\":\"/inertia/sleeve\",\"minus\":10,"
             "\"plus\":0}],\"count\":6000}"); /* all but the top 0.5 % below 0 */
    int st;
    size_t good = peak_of(API_TOLERANCE, valid, &st);
    assert_int_equal(st, 200);
    size_t bad = peak_of(API_TOLERANCE, invalid, &st);
    assert_int_equal(st, 200);
    print_message("tolerance 6000 samples: peak %zu bytes valid, %zu invalid\n", good, bad);
    assert_true(bad <= good + SLACK);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_sweep_of_invalid_points_costs_no_more_than_a_valid_one),
        cmocka_unit_test(a_study_of_invalid_samples_costs_no_more_than_a_valid_one),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
