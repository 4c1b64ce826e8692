/* test_numbers.c - every number syncplan prints reads back as exactly the same double. */
#include "helpers.h"

#include "../../api/api.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double parse(const char *s, size_t n) {
    char buf[API_DOUBLE_MAX + 1];
    memcpy(buf, s, n);
    buf[n] = '\0';
    char *end;
    double v = strtod(buf, &end);
    assert_true(*end == '\0');
    return v;
}

static void assert_round_trip(double v) {
    char out[API_DOUBLE_MAX];
    size_t n = api_format_double(v, out);
    assert_true(n > 0 && n < API_DOUBLE_MAX);
    double back = parse(out, n);
    if (memcmp(&back, &v, sizeof v) != 0) {
        print_error("%.17g printed as %.*s, read back as %.17g\n", v, (int)n, out, back);
        fail();
    }
}

static void a_million_random_doubles_round_trip_exactly(void **state) {
    (void)state;
    test_rng rng = {0x9e3779b97f4a7c15u};
    long not_shortest = 0;
    for (long i = 0; i < 1000000; i++) {
        uint64_t bits = test_rng_next(&rng);
        double v;
        memcpy(&v, &bits, sizeof v);
        if (!isfinite(v)) {
            continue;
        }
        assert_round_trip(v);
        if (i % 10 == 0) { /* compare with the shortest %.Ng that round-trips */
            char out[API_DOUBLE_MAX], ref[40];
            size_t n = api_format_double(v, out);
            int digits = 1;
            for (; digits <= 17; digits++) {
                snprintf(ref, sizeof ref, "%.*g", digits, v);
                if (strtod(ref, NULL) == v) {
                    break;
                }
            }
            /* significant digits: no sign, point, exponent, leading or trailing zeros */
            char sig[API_DOUBLE_MAX];
            size_t m = 0;
            for (size_t k = 0; k < n && out[k] != 'e'; k++) {
                if (out[k] >= '0' && out[k] <= '9' && (m > 0 || out[k] != '0')) {
                    sig[m++] = out[k];
                }
            }
            while (m > 1 && sig[m - 1] == '0') {
                m--;
            }
            not_shortest += m > (size_t)digits;
        }
    }
    print_message("  digits longer than the shortest in %ld of 100000 sampled\n", not_shortest);
    assert_true(not_shortest == 0); /* Ryu is always shortest */
}

static void random_values_of_every_scale_round_trip(void **state) {
    (void)state;
    test_rng rng = {12345};
    for (int i = 0; i < 200000; i++) {
        double m = test_rng_uniform(&rng, 1.0, 10.0);
        int e = (int)(test_rng_next(&rng) % 600) - 300;
        assert_round_trip(m * pow(10.0, e));
        assert_round_trip(-m * pow(10.0, e));
        assert_round_trip((double)(test_rng_next(&rng) >> (test_rng_next(&rng) % 64)));
    }
}

static void edge_values_round_trip(void **state) {
    (void)state;
    const double values[] = {0.0,
                             -0.0,
                             DBL_MIN,
                             DBL_MAX,
                             -DBL_MAX,
                             DBL_TRUE_MIN,
                             DBL_MIN / 3,
                             DBL_EPSILON,
                             0.1,
                             0.2,
                             0.30000000000000004,
                             1.0 / 3.0,
                             2.0 / 3.0,
                             1e21,
                             1e22,
                             1e-7,
                             123456789012345678.0,
                             9007199254740993.0,
                             5e-324,
                             1.7976931348623157e308,
                             2.2250738585072009e-308,
                             0.046851851851851853,
                             150.0,
                             1e23,
                             8.41e21,
                             5.0e-310};
    for (size_t i = 0; i < sizeof values / sizeof values[0]; i++) {
        assert_round_trip(values[i]);
    }
    for (int e = -1074; e <= 1023; e++) {
        assert_round_trip(ldexp(1.0, e));
        assert_round_trip(nextafter(ldexp(1.0, e), 0.0));
        assert_round_trip(nextafter(ldexp(1.0, e), INFINITY));
    }
}

static void numbers_print_in_javascript_layout(void **state) {
    (void)state;
    const struct {
        double v;
        const char *s;
    } cases[] = {{150.0, "150"},
                 {0.5, "0.5"},
                 {-2.25, "-2.25"},
                 {1e-7, "1e-7"},
                 {1e21, "1e21"},
                 {1e20, "100000000000000000000"},
                 {0.0, "0"},
                 {-0.0, "-0"},
                 {0.000001, "0.000001"},
                 {123.456, "123.456"},
                 {DBL_MAX, "1.7976931348623157e308"},
                 {5e-324, "5e-324"},
                 {0.1, "0.1"}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char out[API_DOUBLE_MAX + 1];
        out[api_format_double(cases[i].v, out)] = '\0';
        assert_string_equal(out, cases[i].s);
    }
    char out[API_DOUBLE_MAX + 1];
    out[api_format_double(NAN, out)] = '\0';
    assert_string_equal(out, "null");
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_million_random_doubles_round_trip_exactly),
        cmocka_unit_test(random_values_of_every_scale_round_trip),
        cmocka_unit_test(edge_values_round_trip),
        cmocka_unit_test(numbers_print_in_javascript_layout),
    };
    return cmocka_run_group_tests_name("numbers", tests, NULL, NULL);
}
