/* test_json_parse.c - syncplan's one-pass parser builds cJSON's own tree, node for node and bit for
 * bit, from generated documents, every example and every fuzz regression. */
#include "helpers.h"

#include "../../api/api.h"
#include "../../api/json/api_json.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Whether two trees are the same: types, keys, strings, numbers (bits), order. */
static bool same_tree(const cJSON *a, const cJSON *b, char *where, size_t n) {
    for (; a != NULL || b != NULL; a = a->next, b = b->next) {
        if (a == NULL || b == NULL) {
            snprintf(where, n, "one list is longer");
            return false;
        }
        if ((a->type & 0xFF) != (b->type & 0xFF) || (a->string == NULL) != (b->string == NULL) ||
            (a->string != NULL && strcmp(a->string, b->string) != 0)) {
            snprintf(where, n, "type %d/%d or key %s/%s", a->type, b->type,
                     a->string ? a->string : "-", b->string ? b->string : "-");
            return false;
        }
        if (cJSON_IsString(a) && strcmp(a->valuestring, b->valuestring) != 0) {
            snprintf(where, n, "string \"%s\" / \"%s\"", a->valuestring, b->valuestring);
            return false;
        }
        if (cJSON_IsNumber(a) && (memcmp(&a->valuedouble, &b->valuedouble, sizeof(double)) != 0 ||
                                  a->valueint != b->valueint)) {
            snprintf(where, n, "number %.17g / %.17g", a->valuedouble, b->valuedouble);
            return false;
        }
        if (!same_tree(a->child, b->child, where, n)) {
            return false;
        }
    }
    return true;
}

static int compared;

static void expect_same(const char *text, size_t len, const char *name) {
    api_syntax_error err;
    if (!api_json_check(text, len, &err)) {
        return; /* the parser is only ever given checked text */
    }
    cJSON *ours = api_json_parse(text, len), *theirs = cJSON_ParseWithLength(text, len);
    assert_non_null(ours);
    assert_non_null(theirs);
    char where[256] = "";
    if (!same_tree(ours, theirs, where, sizeof where)) {
        print_error("%s: the trees differ: %s\n", name, where);
        fail();
    }
    compared++;
    cJSON_Delete(ours);
    cJSON_Delete(theirs);
}

/* ---- Generated documents --------------------------------------------------------------------- */

typedef struct {
    char *s;
    size_t len, cap;
} text;

static void put(text *t, const char *s) {
    size_t n = strlen(s);
    if (t->len + n + 1 > t->cap) {
        t->cap = (t->len + n + 1) * 2;
        t->s = realloc(t->s, t->cap);
    }
    memcpy(t->s + t->len, s, n + 1);
    t->len += n;
}

/* A number in one of the forms that exercise both conversion paths and their edges. */
static void gen_number(text *t, test_rng *r) {
    static const char *const edges[] = {"0",
                                        "-0",
                                        "0.0",
                                        "-0.0e5",
                                        "1e22",
                                        "1e23",
                                        "9007199254740992",
                                        "9007199254740993",
                                        "9007199254740991.5",
                                        "123456789012345678",
                                        "1234567890123456789",
                                        "12345678901234567890",
                                        "0.1",
                                        "0.3",
                                        "2.2250738585072014e-308",
                                        "4.9e-324",
                                        "1.7976931348623157e308",
                                        "1e309",
                                        "-1e-400",
                                        "5e-324",
                                        "0.000001",
                                        "1.00000000000000000000000000001",
                                        "100000000000000000000000",
                                        "3.0e-22",
                                        "7e-23",
                                        "2147483647",
                                        "2147483648",
                                        "-2147483649",
                                        "1E+2",
                                        "1e-0",
                                        "0.05",
                                        "150.0"};
    char buf[80];
    switch (test_rng_next(r) % 5) {
        case 0:
            put(t, edges[test_rng_next(r) % (sizeof edges / sizeof edges[0])]);
            return;
        case 1: { /* a decimal with up to 25 digits and an exponent */
            int digits = 1 + (int)(test_rng_next(r) % 25), point = (int)(test_rng_next(r) % 27);
            size_t n = 0;
            if (test_rng_next(r) % 3 == 0) {
                buf[n++] = '-';
            }
            for (int i = 0; i < digits; i++) {
                if (i == point && i > 0) {
                    buf[n++] = '.';
                }
                buf[n++] =
                    (char)('0' + (i == 0 ? 1 + test_rng_next(r) % 9 : test_rng_next(r) % 10));
            }
            buf[n] = '\0';
            if (test_rng_next(r) % 2) {
                snprintf(buf + n, sizeof buf - n, "e%d", (int)(test_rng_next(r) % 700) - 350);
            }
            put(t, buf);
            return;
        }
        case 2: { /* a random double as %.17g prints it */
            uint64_t bits = test_rng_next(r);
            double v;
            memcpy(&v, &bits, sizeof v);
            if (!isfinite(v)) {
                v = 1.5;
            }
            snprintf(buf, sizeof buf, "%.17g", v);
            put(t, buf);
            return;
        }
        case 3: /* short decimals, the usual request numbers */
            snprintf(buf, sizeof buf, "%.*f", (int)(test_rng_next(r) % 8),
                     test_rng_uniform(r, -1000.0, 1000.0));
            put(t, buf);
            return;
        default:
            snprintf(buf, sizeof buf, "%d", (int)(test_rng_next(r) % 2000001) - 1000000);
            put(t, buf);
            return;
    }
}

static void gen_string(text *t, test_rng *r) {
    static const char *const pieces[] = {"a",
                                         "sleeve",
                                         "\\n",
                                         "\\\"",
                                         "\\\\",
                                         "\\/",
                                         "\\u00e9",
                                         "\\u20AC",
                                         "\\ud83d\\ude00",
                                         "\xc3\xa9",
                                         "\xe2\x82\xac",
                                         "\xf0\x9f\x98\x80",
                                         "\\t\\b\\f\\r",
                                         " ",
                                         "/loads/0"};
    put(t, "\"");
    int n = (int)(test_rng_next(r) % 6);
    for (int i = 0; i < n; i++) {
        put(t, pieces[test_rng_next(r) % (sizeof pieces / sizeof pieces[0])]);
    }
    put(t, "\"");
}

static void gen_value(text *t, test_rng *r, int depth) {
    int kind = (int)(test_rng_next(r) % (depth < 6 ? 8 : 5));
    static const char *const ws[] = {"", " ", "\n", "\t ", "\r\n"};
    put(t, ws[test_rng_next(r) % 5]);
    switch (kind) {
        case 0:
        case 1:
            gen_number(t, r);
            break;
        case 2:
            gen_string(t, r);
            break;
        case 3:
            put(t, test_rng_next(r) % 2 ? "true" : "false");
            break;
        case 4:
            put(t, "null");
            break;
        case 5:
        case 6: {
            put(t, "{");
            int n = (int)(test_rng_next(r) % 5);
            for (int i = 0; i < n; i++) {
                put(t, i ? "," : "");
                gen_string(t, r);
                put(t, ws[test_rng_next(r) % 5]);
                put(t, ":");
                gen_value(t, r, depth + 1);
            }
            put(t, "}");
            break;
        }
        default: {
            put(t, "[");
            int n = (int)(test_rng_next(r) % 5);
            for (int i = 0; i < n; i++) {
                put(t, i ? "," : "");
                gen_value(t, r, depth + 1);
            }
            put(t, ws[test_rng_next(r) % 5]);
            put(t, "]");
            break;
        }
    }
    put(t, ws[test_rng_next(r) % 5]);
}

static void generated_documents_parse_as_cjson_parses_them(void **state) {
    (void)state;
    test_rng r = {20261214};
    text t = {NULL, 0, 0};
    compared = 0;
    for (int i = 0; i < 20000; i++) {
        t.len = 0;
        put(&t, "");
        gen_value(&t, &r, 0);
        char name[32];
        snprintf(name, sizeof name, "document %d", i);
        expect_same(t.s, t.len, name);
    }
    free(t.s);
    print_message("  %d generated documents compared\n", compared);
    assert_true(compared >= 19000); /* nearly all are valid JSON (a few numbers overflow) */
}

static void every_example_and_regression_parses_as_cjson_parses_it(void **state) {
    (void)state;
    static const char *const dirs[] = {"api/examples", "tests/fuzz/regressions"};
    compared = 0;
    for (int d = 0; d < 2; d++) {
        DIR *dir = opendir(dirs[d]);
        assert_non_null(dir);
        struct dirent *e;
        while ((e = readdir(dir)) != NULL) {
            if (e->d_name[0] == '.') {
                continue;
            }
            char path[512];
            snprintf(path, sizeof path, "%s/%s", dirs[d], e->d_name);
            FILE *f = fopen(path, "rb");
            assert_non_null(f);
            static char buf[1 << 20];
            size_t n = fread(buf, 1, sizeof buf, f);
            fclose(f);
            expect_same(buf, n, path);
        }
        closedir(dir);
    }
    print_message("  %d files compared\n", compared);
    assert_true(compared >= 18); /* the examples at least */
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(generated_documents_parse_as_cjson_parses_them),
        cmocka_unit_test(every_example_and_regression_parses_as_cjson_parses_it),
    };
    return cmocka_run_group_tests_name("json_parse", tests, NULL, NULL);
}
