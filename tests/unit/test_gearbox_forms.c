/* test_gearbox_forms.c - a gearbox's CSV and SVG rows are its JSON rows; its answer bound holds. */
#include "helpers.h"

#include "../../api/endpoints/api_endpoints.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A name of API_GEARBOX_NAME_MAX bytes that JSON writes six times as long (control characters
 * escaped as \u0001), unique by its tag. */
static void wide_name(char *out, const char *tag) {
    size_t n = strlen(tag);
    memset(out, '\x01', API_GEARBOX_NAME_MAX);
    memcpy(out + API_GEARBOX_NAME_MAX - n, tag, n);
    out[API_GEARBOX_NAME_MAX] = '\0';
}

/* The widest answer the limits allow but for its number of rows: a two-shaft box of 16
 * synchronizers with two sides each (32 speeds, all 992 shifts) at 4 oil temperatures (3968
 * rows), every name as long and as escaped as it can be, each row with its plan request. */
static cJSON *wide_gearbox(void) {
    char in[80], out[80], a[80], b[80];
    wide_name(in, "in");
    wide_name(out, "out");
    cJSON *g = cJSON_CreateObject(), *shafts = cJSON_AddArrayToObject(g, "shafts");
    cJSON *gears = cJSON_AddArrayToObject(g, "gears"),
          *meshes = cJSON_AddArrayToObject(g, "meshes");
    cJSON *syncs = cJSON_AddArrayToObject(g, "synchronizers");
    const char *names[2] = {in, out};
    for (int k = 0; k < 2; k++) {
        cJSON *s = cJSON_CreateObject();
        cJSON_AddStringToObject(s, "name", names[k]);
        cJSON_AddNumberToObject(s, "inertia", k ? 2.5e-3 : 8e-4);
        cJSON_AddItemToArray(shafts, s);
    }
    for (int k = 0; k < 32; k++) {
        char tag[16];
        snprintf(tag, sizeof tag, "i%d", k);
        wide_name(a, tag);
        snprintf(tag, sizeof tag, "g%d", k);
        wide_name(b, tag);
        cJSON *fixed = cJSON_CreateObject(), *free_gear = cJSON_CreateObject();
        cJSON_AddStringToObject(fixed, "name", a);
        cJSON_AddStringToObject(fixed, "shaft", in);
        cJSON_AddNumberToObject(fixed, "teeth", 13 + k);
        cJSON_AddStringToObject(free_gear, "name", b);
        cJSON_AddStringToObject(free_gear, "shaft", out);
        cJSON_AddStringToObject(free_gear, "mounting", "free");
        cJSON_AddNumberToObject(free_gear, "teeth", 80 - k);
        cJSON_AddNumberToObject(free_gear, "inertia", 2e-3);
        cJSON_AddItemToArray(gears, fixed);
        cJSON_AddItemToArray(gears, free_gear);
        cJSON *m = cJSON_CreateObject(), *pair = cJSON_AddArrayToObject(m, "gears");
        cJSON_AddItemToArray(pair, cJSON_CreateString(a));
        cJSON_AddItemToArray(pair, cJSON_CreateString(b));
        cJSON_AddItemToArray(meshes, m);
        if (k % 2 == 0) {
            cJSON *y = cJSON_CreateObject();
            snprintf(tag, sizeof tag, "S%d", k);
            wide_name(a, tag);
            cJSON_AddStringToObject(y, "name", a);
            cJSON_AddStringToObject(y, "shaft", out);
            cJSON_AddNumberToObject(y, "ring_inertia", 1e-4);
            cJSON_AddItemToObject(
                y, "actuation",
                cJSON_Parse("{\"shift_force\":320,\"cones\":{\"count\":2,\"mean_radius\":0.041,"
                            "\"half_angle\":0.1134,\"friction\":0.1,\"width\":0.007},\"blocker\":"
                            "{\"chamfer_angle\":1.0472,\"pitch_radius\":0.045,\"friction\":0.1},"
                            "\"limits\":{\"energy_per_area\":100000,\"pressure\":4000000}}"));
            cJSON_AddArrayToObject(y, "sides");
            cJSON_AddItemToArray(syncs, y);
        }
        cJSON *side = cJSON_CreateObject();
        snprintf(tag, sizeof tag, "s%d", k);
        wide_name(a, tag);
        cJSON_AddStringToObject(side, "speed", a);
        cJSON_AddStringToObject(side, "gear", b);
        cJSON_AddItemToArray(cJSON_GetObjectItem(cJSON_GetArrayItem(syncs, k / 2), "sides"), side);
    }
    cJSON *clutch = cJSON_AddObjectToObject(g, "clutch"), *o = cJSON_AddObjectToObject(g, "output");
    cJSON_AddStringToObject(clutch, "shaft", in);
    cJSON_AddNumberToObject(clutch, "disc_inertia", 4.5e-3);
    cJSON_AddStringToObject(o, "shaft", out);
    cJSON_AddNumberToObject(o, "speed", 50);
    cJSON_AddItemToObject(g, "oil",
                          cJSON_Parse("{\"viscosity_40\":47.5,\"viscosity_100\":9.1,"
                                      "\"temperatures\":[-20,20,60,100]}"));
    cJSON_AddTrueToObject(g, "requests");
    return g;
}

static void the_bound_holds_the_widest_gearbox(void **state) {
    (void)state;
    cJSON *g = wide_gearbox();
    char *body = cJSON_PrintUnformatted(g);
    for (int f = 0; f < 3; f++) {
        api_limits lim = api_limits_default();
        lim.max_request_seconds = 600.0; /* every row solved, however loaded the machine */
        api_response r;
        api_handle_format(API_GEARBOX, (api_format)f, body, strlen(body), &lim, &r);
        size_t bound = api_answer_bound(API_GEARBOX, (api_format)f, g, &lim, NULL, 0);
        if (r.status != 200 || r.body.len > bound || bound > lim.max_answer_bytes) {
            print_error("form %d: %d, %zu bytes, bound %zu: %.300s\n", f, r.status, r.body.len,
                        bound, r.body.data);
            fail();
        }
        if (f == API_FORMAT_JSON) {
            cJSON *a = cJSON_ParseWithLength(r.body.data, r.body.len);
            assert_int_equal((int)test_num(a, "counts.rows"), 992 * 4);
            assert_int_equal((int)test_num(a, "counts.ok"), 992 * 4);
            cJSON_Delete(a);
        }
        api_response_free(&r);
    }
    cJSON_free(body);
    cJSON_Delete(g);
}

/* The CSV field k (0-based) of a record, into out (no quoted fields in these examples). */
static void csv_field(const char *rec, size_t k, char *out, size_t size) {
    for (; k > 0 && rec != NULL; k--) {
        rec = strchr(rec, ',');
        rec = rec ? rec + 1 : NULL;
    }
    size_t n = rec ? strcspn(rec, ",\r\n") : 0;
    n = n < size - 1 ? n : size - 1;
    memcpy(out, rec ? rec : "", n);
    out[n] = '\0';
}

/* Each CSV record and SVG cell says what its JSON row says: the status, the problem's type and
 * t_s, also for rows the time budget left unsolved (here all but the first: the request's time
 * was spent before it began). */
static void the_csv_and_svg_rows_are_the_json_rows(void **state) {
    (void)state;
    size_t len;
    char *body = test_read_file("api/examples/gearbox-layshaft.json", &len);
    for (int spent = 0; spent < 2; spent++) {
        api_limits lim = api_limits_default();
        lim.deadline = spent ? api_monotonic_s() - 1.0 : 0.0;
        api_response j, c, s;
        api_handle_format(API_GEARBOX, API_FORMAT_JSON, body, len, &lim, &j);
        api_handle_format(API_GEARBOX, API_FORMAT_CSV, body, len, &lim, &c);
        api_handle_format(API_GEARBOX, API_FORMAT_SVG, body, len, &lim, &s);
        assert_int_equal(j.status, 200);
        assert_int_equal(c.status, 200);
        assert_int_equal(s.status, 200);
        cJSON *a = cJSON_ParseWithLength(j.body.data, j.body.len);
        const cJSON *rows = cJSON_GetObjectItem(a, "rows"), *r;
        const char *rec = strstr(c.body.data, "\r\n") + 2;
        size_t i = 0, skipped = 0;
        cJSON_ArrayForEach(r, rows) {
            char status[16], type[64], t_s[32], want[32], cell[64];
            csv_field(rec, 15, status, sizeof status);
            csv_field(rec, 16, t_s, sizeof t_s);
            csv_field(rec, 22, type, sizeof type);
            assert_int_equal(atoi(status), (int)test_num(r, "status"));
            const cJSON *err = cJSON_GetObjectItem(cJSON_GetObjectItem(r, "error"), "type");
            assert_string_equal(type, err ? err->valuestring : "");
            const cJSON *v = cJSON_GetObjectItem(r, "t_s");
            snprintf(want, sizeof want, "%s", "");
            if (cJSON_IsNumber(v)) {
                want[api_format_double(v->valuedouble, want)] = '\0';
            }
            assert_string_equal(t_s, want);
            skipped += err && strcmp(err->valuestring, "/problems/work-limit") == 0;
            /* the SVG's t_s cell of the row: planned or not, and its value */
            snprintf(cell, sizeof cell, "data-row=\"%zu\" data-figure=\"t_s\"", i);
            const char *at = strstr(s.body.data, cell);
            assert_non_null(at);
            const char *cls = at;
            while (cls > s.body.data && strncmp(cls, "<rect", 5) != 0) {
                cls--;
            }
            bool no_plan = strncmp(cls, "<rect class=\"no-plan\"", 21) == 0;
            assert_int_equal(no_plan, test_num(r, "status") != 200);
            rec = strstr(rec, "\r\n") + 2;
            i++;
        }
        assert_int_equal(*rec, '\0'); /* as many records as rows */
        assert_true(spent ? skipped == i - 1 : skipped == 0);
        cJSON_Delete(a);
        api_response_free(&j);
        api_response_free(&c);
        api_response_free(&s);
    }
    free(body);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_bound_holds_the_widest_gearbox),
        cmocka_unit_test(the_csv_and_svg_rows_are_the_json_rows),
    };
    return cmocka_run_group_tests_name("gearbox_forms", tests, NULL, NULL);
}
