/* test_budget.c - every endpoint and form within the request's time, and its answer's size bounded
 * before the work by a bound the answer never exceeds. */
#include "helpers.h"

#include "../../api/endpoints/api_endpoints.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BASE                                                                                       \
    "\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},"                                  \
    "\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5}"

static char *slurp(const char *path, size_t *len) {
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    assert_int_equal(fread(b, 1, (size_t)n, f), (size_t)n);
    b[n] = '\0';
    fclose(f);
    *len = (size_t)n;
    return b;
}

/* Limits whose time was spent before the request began: every checkpoint says stop, and the
 * first item, search or block still runs (a request always makes some progress). */
static api_limits spent(void) {
    api_limits lim = api_limits_default();
    lim.deadline = api_monotonic_s() - 1.0;
    return lim;
}

static void expect_budget_problem(api_endpoint ep, api_format fmt, const char *body,
                                  const char *while_doing) {
    api_limits lim = spent();
    api_response r;
    api_handle_format(ep, fmt, body, strlen(body), &lim, &r);
    if (r.status != 422 || strstr(r.body.data, "/problems/work-limit") == NULL ||
        strstr(r.body.data, while_doing) == NULL) {
        print_error("%s as %d: %d %s\n", api_endpoint_name(ep), (int)fmt, r.status, r.body.data);
        fail();
    }
    api_response_free(&r);
}

/* The inverse's search and the CSV and SVG writers stop at the request's deadline. */
static void searches_and_renderers_keep_the_deadline(void **state) {
    (void)state;
    const char *inverse = "{" BASE ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                          "\"target\":{\"t_s\":0.025}}";
    expect_budget_problem(API_INVERSE, API_FORMAT_JSON, inverse, "searching for the least scale");
    const char *plan = "{" BASE ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                       "\"samples\":100000}";
    expect_budget_problem(API_PLAN, API_FORMAT_CSV, plan, "writing its answer");
    expect_budget_problem(API_PLAN, API_FORMAT_SVG, plan, "writing its answer");
    char sweep[512];
    snprintf(sweep, sizeof sweep,
             "{" BASE ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},\"sweep\":[{"
             "\"parameter\":\"/loads/control\",\"from\":40,\"to\":90,\"count\":100},{"
             "\"parameter\":\"/loads/drag\",\"from\":0,\"to\":2,\"count\":100}]}");
    /* the sweep's points past the first say time_budget; as CSV the writing stops too */
    expect_budget_problem(API_SWEEP, API_FORMAT_CSV, sweep, "writing its answer");
    /* with time left, the same requests are answered */
    api_limits lim = api_limits_default();
    api_response r;
    api_handle_format(API_PLAN, API_FORMAT_CSV, plan, strlen(plan), &lim, &r);
    assert_int_equal(r.status, 200);
    api_response_free(&r);
    api_handle(API_INVERSE, inverse, strlen(inverse), &lim, &r);
    assert_int_equal(r.status, 200);
    api_response_free(&r);
}

/* The bound never falls below the answer, for every example in every form and for requests
 * built to be wide (gradients over many terms, long trajectories, grids, batches). */
static void the_bound_holds_every_answer(void **state) {
    (void)state;
    const char *dir = "api/examples";
    DIR *d = opendir(dir);
    assert_non_null(d);
    struct dirent *e;
    size_t checked = 0;
    while ((e = readdir(d)) != NULL) {
        size_t n = strlen(e->d_name);
        if (n < 6 || strcmp(e->d_name + n - 5, ".json") != 0) {
            continue;
        }
        char path[512];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        size_t len;
        char *body = slurp(path, &len);
        static const char *const prefixes[] = {"pareto",    "sweep",   "batch", "inverse",
                                               "tolerance", "gearbox", "shift", "optimize"};
        static const api_endpoint eps[] = {API_PARETO,    API_SWEEP,   API_BATCH, API_INVERSE,
                                           API_TOLERANCE, API_GEARBOX, API_SHIFT, API_OPTIMIZE};
        api_endpoint ep = API_PLAN;
        for (int k = 0; k < 7; k++) {
            if (strncmp(e->d_name, prefixes[k], strlen(prefixes[k])) == 0) {
                ep = eps[k];
            }
        }
        cJSON *root = cJSON_ParseWithLength(body, len);
        for (int f = 0; f < 3; f++) {
            api_limits lim = api_limits_default();
            api_response r;
            api_handle_format(ep, (api_format)f, body, len, &lim, &r);
            char why[160];
            size_t bound = api_answer_bound(ep, (api_format)f, root, &lim, why, sizeof why);
            if (r.status == 200 && r.body.len > bound) {
                print_error("%s as %d: %zu bytes, bound %zu\n", e->d_name, f, r.body.len, bound);
                fail();
            }
            checked += r.status == 200;
            api_response_free(&r);
        }
        cJSON_Delete(root);
        free(body);
    }
    closedir(d);
    assert_true(checked > 50);
}

/* Asked beyond max-answer-bytes, the request is refused before any work, with the size. */
static void an_answer_too_large_is_refused_with_its_size(void **state) {
    (void)state;
    api_limits lim = api_limits_default();
    lim.max_answer_bytes = 1 << 20;
    const char *plan = "{" BASE ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"
                       "\"samples\":100000}";
    api_response r;
    api_handle(API_PLAN, plan, strlen(plan), &lim, &r);
    assert_int_equal(r.status, 422);
    cJSON *doc = cJSON_ParseWithLength(r.body.data, r.body.len);
    assert_string_equal(cJSON_GetObjectItem(doc, "type")->valuestring,
                        "/problems/answer-too-large");
    double need = test_num(doc, "answer_bytes");
    assert_true(need >= 100000.0 * 9 * 17); /* at least the trajectory's digits */
    assert_int_equal((int)test_num(doc, "max_answer_bytes"), 1 << 20);
    cJSON_Delete(doc);
    api_response_free(&r);
    /* its CSV is larger still; a figure of it fits */
    api_handle_format(API_PLAN, API_FORMAT_CSV, plan, strlen(plan), &lim, &r);
    assert_int_equal(r.status, 422);
    api_response_free(&r);
    lim.max_answer_bytes = 64u << 20;
    api_handle_format(API_PLAN, API_FORMAT_SVG, plan, strlen(plan), &lim, &r);
    assert_int_equal(r.status, 200);
    api_response_free(&r);
}

/* A shift's answer is bounded by its rows (7 x shift.samples) before the shift is solved. */
static void a_shift_too_large_is_refused_before_its_work(void **state) {
    (void)state;
    size_t len;
    char *body = slurp("api/examples/shift-single-cone.json", &len);
    cJSON *root = cJSON_ParseWithLength(body, len);
    cJSON *shift = cJSON_GetObjectItem(root, "shift");
    cJSON_DeleteItemFromObject(shift, "samples");
    cJSON_AddNumberToObject(shift, "samples", 14000);
    char *big = cJSON_PrintUnformatted(root);
    api_limits lim = api_limits_default();
    lim.max_answer_bytes = 1 << 20;
    for (int f = 0; f < 3; f++) {
        api_response r;
        api_handle_format(API_SHIFT, (api_format)f, big, strlen(big), &lim, &r);
        assert_int_equal(r.status, 422);
        cJSON *doc = cJSON_ParseWithLength(r.body.data, r.body.len);
        assert_string_equal(cJSON_GetObjectItem(doc, "type")->valuestring,
                            "/problems/answer-too-large");
        /* at least the trajectory's digits (SVG: its five series' points) */
        assert_true(test_num(doc, "answer_bytes") >= 7.0 * 14000 * (f == 2 ? 5 : 11) * 2);
        cJSON_Delete(doc);
        api_response_free(&r);
    }
    cJSON_free(big);
    cJSON_Delete(root);
    free(body);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(searches_and_renderers_keep_the_deadline),
        cmocka_unit_test(the_bound_holds_every_answer),
        cmocka_unit_test(an_answer_too_large_is_refused_with_its_size),
        cmocka_unit_test(a_shift_too_large_is_refused_before_its_work),
    };
    return cmocka_run_group_tests_name("budget", tests, NULL, NULL);
}
