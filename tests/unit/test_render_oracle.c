/* test_render_oracle.c - the fuzz oracle of the CSV and SVG forms can fail, and every example's
 * forms pass it. */
#include "helpers.h"

#include "../fuzz/render_oracle.c"

#include <dirent.h>
#include <stdio.h>
#include <string.h>

static bool csv(const char *s) {
    const char *why;
    size_t at;
    return oracle_csv(s, strlen(s), &why, &at);
}

static bool svg(const char *s) {
    const char *why;
    size_t at;
    return oracle_svg(s, strlen(s), &why, &at);
}

static void the_csv_oracle_refuses_what_rfc_4180_refuses(void **state) {
    (void)state;
    assert_true(csv("a,b (s),c\r\n1,2,3\r\n,\"x,\"\"y\"\"\",\r\n"));
    assert_false(csv(""));
    assert_false(csv("a,b\r\n1,2,3\r\n"));  /* a ragged record */
    assert_false(csv("a,b\r\n1\r\n"));      /* too few fields */
    assert_false(csv("a,b\n1,2\n"));        /* LF alone */
    assert_false(csv("a,b\r\n\"1,2\r\n"));  /* a quote that does not end */
    assert_false(csv("a,b\r\n1\"x,2\r\n")); /* a quote in an unquoted field */
    assert_false(csv("a,b\r\n1,2"));        /* the last record unterminated */
}

static void the_svg_oracle_refuses_malformed_xml_and_infinite_coordinates(void **state) {
    (void)state;
    assert_true(svg("<?xml version=\"1.0\"?>\n<svg a=\"1\"><g><rect x=\"1.5\" y=\"-2e3\"/>"
                    "<text x=\"0\">a &amp; b &#955; &#x3bb;</text></g></svg>\n"));
    assert_false(svg("<svg><g></svg>"));                                /* unbalanced */
    assert_false(svg("<svg><g></h></svg>"));                            /* misnamed end */
    assert_false(svg("<svg><rect x=\"nan\"/></svg>"));                  /* not a number */
    assert_false(svg("<svg><rect width=\"-inf\"/></svg>"));             /* infinite */
    assert_false(svg("<svg><polyline points=\"1,2 1e999,3\"/></svg>")); /* overflows */
    assert_false(svg("<svg><g data-x-min=\"inf\"/></svg>"));            /* a mapping */
    assert_false(svg("<svg><text>a & b</text></svg>"));                 /* a bare & */
    assert_false(svg("<svg><rect x=1/></svg>"));                        /* unquoted */
    assert_false(svg("<svg><rect x=\"1\" x=\"2\"/></svg>"));            /* twice */
    assert_false(svg("<html></html>"));                                 /* not svg */
    assert_false(svg("<svg></svg><svg></svg>"));                        /* two roots */
    assert_false(svg("<svg><text>1 < 2</text></svg>"));                 /* a < in text */
    assert_false(svg("<svg>"));                                         /* left open */
    assert_true(svg("<svg><g data-series=\"inf\"/></svg>"));            /* a name, not a number */
}

/* Every example, every form: the forms pass their oracle (as in the fuzzer). */
static void every_example_renders_to_forms_the_oracle_accepts(void **state) {
    (void)state;
    static const char *const dirs[] = {"api/examples", "tests/fuzz/regressions"};
    size_t checked = 0;
    for (int d = 0; d < 2; d++) {
        DIR *dir = opendir(dirs[d]);
        assert_non_null(dir);
        struct dirent *e;
        while ((e = readdir(dir)) != NULL) {
            if (strstr(e->d_name, ".json") == NULL) {
                continue;
            }
            char path[512];
            snprintf(path, sizeof path, "%s/%s", dirs[d], e->d_name);
            size_t n;
            char *body = test_read_file(path, &n);
            for (int ep = 0; ep < API_ENDPOINTS; ep++) {
                for (int form = 0; form < 2; form++) {
                    api_response r;
                    api_handle_format((api_endpoint)ep, form ? API_FORMAT_SVG : API_FORMAT_CSV,
                                      body, n, NULL, &r);
                    if (r.status == 200) {
                        const char *why = "";
                        size_t at = 0;
                        bool ok = form ? oracle_svg(r.body.data, r.body.len, &why, &at)
                                       : oracle_csv(r.body.data, r.body.len, &why, &at);
                        if (!ok) {
                            print_error("%s as %s %s: %s at byte %zu\n", path,
                                        api_endpoint_name((api_endpoint)ep), form ? "SVG" : "CSV",
                                        why, at);
                        }
                        assert_true(ok);
                        checked++;
                    }
                    api_response_free(&r);
                }
            }
            free(body);
        }
        closedir(dir);
    }
    assert_true(checked >= 40); /* every example answers its own endpoint at least */
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_csv_oracle_refuses_what_rfc_4180_refuses),
        cmocka_unit_test(the_svg_oracle_refuses_malformed_xml_and_infinite_coordinates),
        cmocka_unit_test(every_example_renders_to_forms_the_oracle_accepts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
