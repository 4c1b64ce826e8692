/* test_literals.c - what a number's literal says that its double cannot: fractions, 2^53. */
#include "helpers.h"

#include "../../api/json/api_json.h"

#include <stdio.h>
#include <string.h>

#define BASE                                                                                       \
    "\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},"                                  \
    "\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5},"                              \
    "\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60}"

/* The flags the parser leaves on the number literal text. */
static int flags_of(const char *text) {
    api_syntax_error err;
    assert_true(api_json_check(text, strlen(text), &err));
    cJSON *n = api_json_parse(text, strlen(text));
    assert_non_null(n);
    assert_true(cJSON_IsNumber(n)); /* cJSON's own view is untouched by the flags */
    int f = n->type & (API_JSON_FRACTION | API_JSON_ABOVE_2_53);
    cJSON_Delete(n);
    return f;
}

static void literals_keep_their_fraction_and_size(void **state) {
    (void)state;
    static const struct {
        const char *text;
        int flags;
    } cases[] = {
        {"10000.0000000000001", API_JSON_FRACTION}, /* its double is 10000 */
        {"2.0000000000000001", API_JSON_FRACTION},
        {"10000.0", 0},
        {"10000", 0},
        {"1e4", 0},
        {"1.5e1", 0},
        {"0.5e1", 0},
        {"15e-1", API_JSON_FRACTION},
        {"0.001", API_JSON_FRACTION},
        {"0", 0},
        {"-0.0", 0},
        {"9007199254740992", 0}, /* 2^53 itself */
        {"9007199254740992.0", 0},
        {"9007199254740993", API_JSON_ABOVE_2_53}, /* its double is 2^53 */
        {"-9007199254740993", API_JSON_ABOVE_2_53},
        {"9.007199254740993e15", API_JSON_ABOVE_2_53},
        {"90071992547409921e-1", API_JSON_FRACTION},
        {"1e16", API_JSON_ABOVE_2_53},
        {"12345678901234567890123", API_JSON_ABOVE_2_53},
        {"9007199254740991", 0},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        int got = flags_of(cases[i].text);
        if (got != cases[i].flags) {
            print_error("%s: flags %d, expected %d\n", cases[i].text, got, cases[i].flags);
            fail();
        }
    }
}

/* Integer members given with a fraction, or a seed above 2^53, are refused at their pointer,
 * though their doubles are integers in range. */
static void integer_members_are_judged_by_their_literal(void **state) {
    (void)state;
    static const struct {
        api_endpoint ep;
        const char *extra, *pointer;
    } cases[] = {
        {API_PLAN, "\"samples\":2.0000000000000001", "/samples"},
        {API_TOLERANCE,
         "\"tolerances\":[{\"parameter\":\"/loads/control\",\"minus\":1,\"plus\":1}],"
         "\"count\":10000.0000000000001",
         "/count"},
        {API_TOLERANCE,
         "\"tolerances\":[{\"parameter\":\"/loads/control\",\"minus\":1,\"plus\":1}],"
         "\"seed\":9007199254740993",
         "/seed"},
        {API_SWEEP,
         "\"sweep\":{\"parameter\":\"/loads/control\",\"from\":50,\"to\":60,"
         "\"count\":8.0000000000000001}",
         "/sweep/count"},
        {API_PARETO, "\"control_max\":100,\"points\":51.00000000000001", "/points"},
    };
    char body[1024];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        snprintf(body, sizeof body, "{" BASE ",%s}", cases[i].extra);
        test_expect_problem(cases[i].ep, body, cases[i].pointer, i);
    }
    /* the same values written as integers are answered */
    int status;
    cJSON *d = test_ask(API_TOLERANCE,
                        "{" BASE ",\"tolerances\":[{\"parameter\":\"/loads/control\",\"minus\":1,"
                        "\"plus\":1}],\"count\":10000.0,\"seed\":9007199254740992}",
                        &status);
    assert_int_equal(status, 200);
    assert_int_equal((int)test_num(d, "count"), 10000);
    cJSON_Delete(d);
    d = test_ask(API_PLAN, "{" BASE ",\"samples\":2e0}", &status);
    assert_int_equal(status, 200);
    cJSON_Delete(d);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(literals_keep_their_fraction_and_size),
        cmocka_unit_test(integer_members_are_judged_by_their_literal),
    };
    return cmocka_run_group_tests_name("literals", tests, NULL, NULL);
}
