/* test_decode.c - each class of bad input gets its status and names its JSON Pointer. */
#include "helpers.h"

#include "../../api/api.h"
#include "../../api/request/api_request.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BASE_INERTIA "\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01}"
#define BASE_SPEED   "\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5}"
#define BASE_LOADS   "\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60}"
#define BASE         BASE_INERTIA "," BASE_SPEED "," BASE_LOADS

typedef struct {
    int status;
    cJSON *doc;
    char *text;
} answer;

static answer ask_n(api_endpoint ep, const char *body, size_t len) {
    api_response r;
    api_handle(ep, body, len, NULL, &r);
    answer a = {r.status, cJSON_ParseWithLength(r.body.data, r.body.len), strdup(r.body.data)};
    assert_non_null(a.doc); /* every answer is JSON */
    assert_true(r.body.len > 0 && r.body.data[r.body.len - 1] == '\n');
    if (r.status != 200) {
        assert_string_equal(r.content_type, "application/problem+json");
        const cJSON *st = cJSON_GetObjectItemCaseSensitive(a.doc, "status");
        assert_true(cJSON_IsNumber(st) && st->valueint == r.status);
        assert_true(cJSON_IsString(cJSON_GetObjectItemCaseSensitive(a.doc, "type")));
        assert_true(cJSON_IsString(cJSON_GetObjectItemCaseSensitive(a.doc, "title")));
    }
    api_response_free(&r);
    return a;
}

static answer ask(api_endpoint ep, const char *body) {
    return ask_n(ep, body, strlen(body));
}

static void done(answer *a) {
    cJSON_Delete(a->doc);
    free(a->text);
}

/* The detail given for a pointer in errors[], or NULL when the pointer is not named. */
static const char *detail_for(const answer *a, const char *pointer) {
    const cJSON *e, *errors = cJSON_GetObjectItemCaseSensitive(a->doc, "errors");
    cJSON_ArrayForEach(e, errors) {
        const cJSON *p = cJSON_GetObjectItemCaseSensitive(e, "pointer");
        if (cJSON_IsString(p) && strcmp(p->valuestring, pointer) == 0) {
            return cJSON_GetObjectItemCaseSensitive(e, "detail")->valuestring;
        }
    }
    return NULL;
}

static void expect_problem(const char *body, int status, const char *pointer, const char *needle) {
    answer a = ask(API_PLAN, body);
    if (a.status != status) {
        print_error("body %s\nanswer %s\n", body, a.text);
    }
    assert_int_equal(a.status, status);
    if (pointer != NULL) {
        const char *d = detail_for(&a, pointer);
        if (d == NULL || (needle && strstr(d, needle) == NULL)) {
            print_error("wanted %s (%s) in %s\n", pointer, needle ? needle : "", a.text);
            fail();
        }
    }
    done(&a);
}

static void syntax_errors_are_400_malformed_json(void **state) {
    (void)state;
    const char *bodies[] = {"{" BASE "} x",
                            "{" BASE ",}",
                            "[1,2]",
                            "\"plan\"",
                            "{\"a\":01}",
                            "{\"a\":.5}",
                            "{\"a\":1.}",
                            "{\"a\":+1}",
                            "{\"a\":\"\x01\"}",
                            "{\"a\":\"\\ud800\"}",
                            "{\"a\":\"\\udc00x\"}",
                            "{\"a\":\"\xc3\x28\"}",
                            "\xef\xbb\xbf{}",
                            "{\"a\":tru}",
                            "",
                            "{\"a\":1e}",
                            "{\"a\":\"\\x\"}",
                            "{\"a\" 1}",
                            "{'a':1}",
                            "{\"a\":NaN}",
                            "{\"a\":\"\\u0000\"}",
                            "{\"a\":[1,2}",
                            "{\"a\":1}}"};
    for (size_t i = 0; i < sizeof bodies / sizeof bodies[0]; i++) {
        answer a = ask(API_PLAN, bodies[i]);
        assert_int_equal(a.status, 400);
        assert_string_equal(cJSON_GetObjectItemCaseSensitive(a.doc, "type")->valuestring,
                            "/problems/malformed-json");
        done(&a);
    }
    /* an embedded NUL byte is not JSON either */
    const char nul[] = "{\"a\":1}\0";
    answer a = ask_n(API_PLAN, nul, sizeof nul - 1);
    assert_int_equal(a.status, 400);
    done(&a);
}

static void deep_nesting_is_refused_without_recursion_trouble(void **state) {
    (void)state;
    size_t n = 100000;
    char *body = malloc(2 * n + 1);
    memset(body, '[', n);
    memset(body + n, ']', n);
    body[2 * n] = '\0';
    answer a = ask(API_PLAN, body);
    assert_int_equal(a.status, 422);
    assert_non_null(strstr(a.text, "nesting deeper than 64"));
    done(&a);
    free(body);
}

static void contract_breaks_name_their_pointers(void **state) {
    (void)state;
    expect_problem("{" BASE_INERTIA "," BASE_SPEED "}", 422, "/loads", "is required");
    expect_problem("{" BASE ",\"Split\":\"constant\"}", 422, "/Split", "unknown member");
    /* RFC 6901: '~' and '/' in a member name are written ~0 and ~1 in its pointer */
    expect_problem("{" BASE ",\"a/b~c\":1}", 422, "/a~1b~0c", "unknown member");
    expect_problem("{\"inertia\":{\"Sleeve\":0.05,\"ring\":0.001,\"gear\":0.01}," BASE_SPEED
                   "," BASE_LOADS "}",
                   422, "/inertia/Sleeve", "unknown member");
    expect_problem(
        "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01,\"ring\":2}," BASE_SPEED
        "," BASE_LOADS "}",
        422, "/inertia/ring", "duplicate");
    expect_problem(
        "{" BASE_INERTIA
        ",\"speed\":{\"omega\":\"fast\",\"ring_ratio\":1.2,\"gear_step\":1.5}," BASE_LOADS "}",
        422, "/speed/omega", "must be a number, not a string");
    expect_problem("{\"inertia\":{\"sleeve\":1e400,\"ring\":0.001,\"gear\":0.01}," BASE_SPEED
                   "," BASE_LOADS "}",
                   422, "/inertia/sleeve", "finite");
    expect_problem("{\"inertia\":{\"sleeve\":-0,\"ring\":0.001,\"gear\":0.01}," BASE_SPEED
                   "," BASE_LOADS "}",
                   422, "/inertia/sleeve", "greater than 0");
    expect_problem("{" BASE_INERTIA
                   ",\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":0.9}," BASE_LOADS
                   "}",
                   422, "/speed/gear_step", "greater than 1");
    expect_problem("{" BASE_INERTIA
                   ",\"speed\":{\"omega\":100,\"ring_ratio\":1.6,\"gear_step\":1.5}," BASE_LOADS
                   "}",
                   422, "/speed/gear_step", "ring_ratio");
    expect_problem("{" BASE ",\"samples\":1}", 422, "/samples", "at least 2");
    expect_problem("{" BASE ",\"samples\":2.5}", 422, "/samples", "integer");
    expect_problem("{" BASE ",\"samples\":100001}", 422, "/samples", "at most 100000");
    expect_problem("{" BASE ",\"split\":\"even\"}", 422, "/split", "one of");
    expect_problem("{" BASE ",\"gradient\":1}", 422, "/gradient", "boolean");
    expect_problem("{" BASE ",\"horizon\":0}", 422, "/horizon", "greater than 0");
    expect_problem("{" BASE ",\"sweep\":{}}", 422, "/sweep", "unknown member");
}

static void term_problems_point_into_the_term(void **state) {
    (void)state;
    expect_problem("{" BASE_INERTIA "," BASE_SPEED
                   ",\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\","
                   "\"amplitude\":2,\"angular_frequency\":0}],\"drag\":1,\"control\":60}}",
                   422, "/loads/vehicle/1/angular_frequency", "greater than 0");
    expect_problem("{" BASE_INERTIA "," BASE_SPEED
                   ",\"loads\":{\"vehicle\":5,\"drag\":[{\"type\":\"table\","
                   "\"t\":[0,1,1],\"value\":[1,2,3]}],\"control\":60}}",
                   422, "/loads/drag/0/t/2", "strictly increase");
    expect_problem("{" BASE_INERTIA "," BASE_SPEED
                   ",\"loads\":{\"vehicle\":5,\"drag\":[{\"type\":\"table\","
                   "\"t\":[0,1,2],\"value\":[1,2]}],\"control\":60}}",
                   422, "/loads/drag/0/value", "as many values");
    expect_problem("{" BASE_INERTIA "," BASE_SPEED
                   ",\"loads\":{\"vehicle\":5,\"drag\":[{\"type\":\"table\","
                   "\"t\":[-1,1],\"value\":[1,2]}],\"control\":60}}",
                   422, "/loads/drag/0/t/0", "at least 0");
    expect_problem("{" BASE_INERTIA "," BASE_SPEED
                   ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":"
                   "[{\"type\":\"polynomial\",\"coefficients\":[1,2,3,4,5,6,7,8,9,10]}]}}",
                   422, "/loads/control/0/coefficients", "degree at most 8");
    expect_problem("{" BASE_INERTIA "," BASE_SPEED
                   ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":"
                   "[{\"type\":\"ramp\"}]}}",
                   422, "/loads/control/0/type", "one of");
    expect_problem("{" BASE_INERTIA "," BASE_SPEED
                   ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":"
                   "[{\"type\":\"constant\",\"value\":60,\"phase\":1}]}}",
                   422, "/loads/control/0/phase", "unknown member");
    expect_problem("{" BASE_INERTIA "," BASE_SPEED
                   ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":"
                   "[{\"value\":60}]}}",
                   422, "/loads/control/0/type", "is required");
    expect_problem("{" BASE_INERTIA "," BASE_SPEED
                   ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":"
                   "{\"type\":\"constant\",\"value\":60}}}",
                   422, "/loads/control", "a number or an array");
}

static void a_number_among_terms_is_pointed_to_itself(void **state) {
    (void)state;
    expect_problem("{" BASE_INERTIA "," BASE_SPEED ",\"loads\":{\"vehicle\":[5,1e999],\"drag\":1,"
                   "\"control\":60}}",
                   422, "/loads/vehicle/1", "finite");
}

static void a_missing_object_is_one_problem_not_one_per_member(void **state) {
    (void)state;
    answer a = ask(API_PLAN, "{\"inertia\": {\"sleeve\": 0}}");
    assert_int_equal(a.status, 422);
    assert_non_null(detail_for(&a, "/speed"));
    assert_null(detail_for(&a, "/speed/omega"));
    assert_null(detail_for(&a, "/speed/gear_step"));
    assert_non_null(detail_for(&a, "/inertia/ring"));
    assert_non_null(detail_for(&a, "/inertia/sleeve"));
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(a.doc, "errors")), 5);
    done(&a);
}

static void every_problem_is_listed_at_once(void **state) {
    (void)state;
    answer a = ask(API_PLAN,
                   "{\"inertia\":{\"sleeve\":0,\"ring\":-1,\"gear\":\"x\"},"
                   "\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1},"
                   "\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":[{\"type\":\"harmonic\","
                   "\"amplitude\":1e999,\"angular_frequency\":-2}]},\"samples\":-3,\"extra\":1}");
    assert_int_equal(a.status, 422);
    const char *pointers[] = {"/inertia/sleeve",
                              "/inertia/ring",
                              "/inertia/gear",
                              "/speed/gear_step",
                              "/loads/control/0/amplitude",
                              "/loads/control/0/angular_frequency",
                              "/samples",
                              "/extra"};
    for (size_t i = 0; i < sizeof pointers / sizeof pointers[0]; i++) {
        if (detail_for(&a, pointers[i]) == NULL) {
            print_error("missing %s in %s\n", pointers[i], a.text);
            fail();
        }
    }
    /* gear_step 1 breaks two rules: r > 1 and r > r1 */
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(a.doc, "errors")), 9);
    assert_string_equal(cJSON_GetObjectItemCaseSensitive(a.doc, "detail")->valuestring,
                        "9 problems in the request");
    done(&a);
}

static void no_synchronization_is_422_with_the_mean_net_torque(void **state) {
    (void)state;
    answer a = ask(API_PLAN, "{" BASE_INERTIA "," BASE_SPEED
                             ",\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":4}}");
    assert_int_equal(a.status, 422);
    assert_string_equal(cJSON_GetObjectItemCaseSensitive(a.doc, "type")->valuestring,
                        "/problems/no-synchronization");
    assert_true(cJSON_GetObjectItemCaseSensitive(a.doc, "mean_net_torque")->valuedouble == -2.0);
    assert_true(cJSON_GetObjectItemCaseSensitive(a.doc, "horizon")->valuedouble == 60.0);
    assert_non_null(strstr(cJSON_GetObjectItemCaseSensitive(a.doc, "detail")->valuestring, "-2"));
    done(&a);
}

static void problem_lists_are_bounded(void **state) {
    (void)state;
    char *body = malloc(200000);
    size_t n = (size_t)sprintf(body, "{" BASE);
    for (int i = 0; i < 5000; i++) {
        n += (size_t)sprintf(body + n, ",\"x%d\":1", i);
    }
    strcpy(body + n, "}");
    answer a = ask(API_PLAN, body);
    assert_int_equal(a.status, 422);
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(a.doc, "errors")), 100);
    assert_int_equal(cJSON_GetObjectItemCaseSensitive(a.doc, "errors_omitted")->valueint, 4900);
    done(&a);
    free(body);
}

/* Item 5 of issue 8: a path buffer whose growth failed hands api_problem_add a NULL pointer;
 * that is out of memory (503), never a strlen(NULL). */
static void a_null_pointer_from_a_failed_path_is_out_of_memory(void **state) {
    (void)state;
    api_arena arena;
    api_arena_init(&arena);
    api_problems probs;
    api_problems_init(&probs, &arena, 4);
    api_problem_add(&probs, NULL, "must be %s", "anything");
    assert_true(arena.failed);
    assert_int_equal(probs.count, 1);
    assert_string_equal(probs.items[0].pointer, "");
    api_arena_free(&arena);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(syntax_errors_are_400_malformed_json),
        cmocka_unit_test(deep_nesting_is_refused_without_recursion_trouble),
        cmocka_unit_test(contract_breaks_name_their_pointers),
        cmocka_unit_test(term_problems_point_into_the_term),
        cmocka_unit_test(a_number_among_terms_is_pointed_to_itself),
        cmocka_unit_test(a_missing_object_is_one_problem_not_one_per_member),
        cmocka_unit_test(every_problem_is_listed_at_once),
        cmocka_unit_test(no_synchronization_is_422_with_the_mean_net_torque),
        cmocka_unit_test(problem_lists_are_bounded),
        cmocka_unit_test(a_null_pointer_from_a_failed_path_is_out_of_memory),
    };
    return cmocka_run_group_tests_name("decoding", tests, NULL, NULL);
}
