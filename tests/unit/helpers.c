/* helpers.c - builders and independent numerical references shared by the unit tests. */
#include "helpers.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <float.h>
#include <math.h>
#include <stdio.h>

void test_assert_close(double actual, double expected, double rtol, double floor, const char *what,
                       const char *file, int line) {
    double scale = fmax(fabs(expected), floor);
    double err = fabs(actual - expected);
    if (!(err <= rtol * scale) && !(actual == expected)) {
        print_error("%s:%d: %s = %.17g, expected %.17g (error %.3g, allowed %.3g)\n", file, line,
                    what, actual, expected, err, rtol * scale);
        fail();
    }
}

sync_system test_system(sync_profile vehicle, sync_profile drag, sync_profile control) {
    return (sync_system){.inertia_sleeve = 0.05,
                         .inertia_ring = 0.001,
                         .inertia_gear = 0.01,
                         .omega = 100.0,
                         .ring_ratio = 1.2,
                         .gear_step = 1.5,
                         .vehicle = vehicle,
                         .drag = drag,
                         .control = control};
}

sync_term test_constant(double c) {
    return (sync_term){.kind = SYNC_TERM_CONSTANT, .u.constant.value = c};
}

sync_term test_harmonic(double amplitude, double w, double phase) {
    return (sync_term){.kind = SYNC_TERM_HARMONIC, .u.harmonic = {amplitude, w, phase}};
}

sync_term test_polynomial(size_t count, const double *coef) {
    sync_term t = {.kind = SYNC_TERM_POLYNOMIAL};
    for (size_t i = 0; i < count; i++) {
        t.u.polynomial.coef[i] = coef[i];
    }
    t.u.polynomial.count = count;
    return t;
}

sync_term test_table(size_t n, const double *t, const double *v, double *cum) {
    sync_term term = {.kind = SYNC_TERM_TABLE};
    term.u.table.t = t;
    term.u.table.value = v;
    term.u.table.n = n;
    term.u.table.n_value = n;
    term.u.table.cum1 = cum;
    term.u.table.cum2 = cum + n;
    assert_int_equal(sync_term_prepare(&term), SYNC_OK);
    return term;
}

sync_options test_options(sync_split split) {
    return (sync_options){.split = split, .horizon = 60.0};
}

static double simpson(double (*f)(void *, double), void *ctx, double a, double b, double fa,
                      double fm, double fb, double whole, double tol, int depth) {
    double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    double flm = f(ctx, lm), frm = f(ctx, rm);
    double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
    double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
    double delta = left + right - whole;
    if (depth <= 0 || fabs(delta) <= 15.0 * tol) {
        return left + right + delta / 15.0;
    }
    return simpson(f, ctx, a, m, fa, flm, fm, left, 0.5 * tol, depth - 1) +
           simpson(f, ctx, m, b, fm, frm, fb, right, 0.5 * tol, depth - 1);
}

double test_integrate(double (*f)(void *, double), void *ctx, double a, double b, double tol) {
    /* 64 panels first, so that no feature is missed by the first estimates; tol is relative to
     * the integral of |f| estimated on them, and never below what rounding allows */
    const int panels = 64;
    double x[65], fx[65], fm[64], scale = 0.0;
    for (int i = 0; i <= panels; i++) {
        x[i] = a + (b - a) * i / panels;
        fx[i] = f(ctx, x[i]);
    }
    for (int i = 0; i < panels; i++) {
        fm[i] = f(ctx, 0.5 * (x[i] + x[i + 1]));
        scale += (x[i + 1] - x[i]) / 6.0 * (fabs(fx[i]) + 4.0 * fabs(fm[i]) + fabs(fx[i + 1]));
    }
    double abs_tol = fmax(tol, 4.0 * DBL_EPSILON) * fmax(scale, DBL_MIN);
    double sum = 0.0;
    for (int i = 0; i < panels; i++) {
        double whole = (x[i + 1] - x[i]) / 6.0 * (fx[i] + 4.0 * fm[i] + fx[i + 1]);
        sum +=
            simpson(f, ctx, x[i], x[i + 1], fx[i], fm[i], fx[i + 1], whole, abs_tol / panels, 30);
    }
    return sum;
}

uint64_t test_rng_next(test_rng *r) {
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return r->s * UINT64_C(2685821657736338717);
}

double test_rng_uniform(test_rng *r, double lo, double hi) {
    return lo + (hi - lo) * (double)(test_rng_next(r) >> 11) * 0x1.0p-53;
}

cJSON *test_ask(api_endpoint ep, const char *body, int *status) {
    api_response r;
    api_handle(ep, body, strlen(body), NULL, &r);
    *status = r.status;
    cJSON *doc = cJSON_ParseWithLength(r.body.data, r.body.len);
    if (r.status != 200) {
        print_message("%s", r.body.data);
    }
    api_response_free(&r);
    assert_non_null(doc);
    return doc;
}

char *test_read_file(const char *path, size_t *n) {
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        print_error("cannot read %s\n", path);
        fail();
    }
    size_t cap = 1 << 16, len = 0, got;
    char *buf = malloc(cap + 1);
    assert_non_null(buf);
    while ((got = fread(buf + len, 1, cap - len, f)) > 0) {
        len += got;
        if (len == cap) {
            buf = realloc(buf, (cap *= 2) + 1);
            assert_non_null(buf);
        }
    }
    fclose(f);
    buf[len] = '\0';
    if (n != NULL) {
        *n = len;
    }
    return buf;
}

double test_num(const cJSON *doc, const char *path) {
    const cJSON *n = doc;
    char buf[160];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *tok = strtok(buf, "."); tok; tok = strtok(NULL, ".")) {
        n = cJSON_IsArray(n) ? cJSON_GetArrayItem(n, atoi(tok))
                             : cJSON_GetObjectItemCaseSensitive(n, tok);
        if (n == NULL) {
            print_error("no %s\n", path);
            fail();
        }
    }
    assert_true(cJSON_IsNumber(n));
    return n->valuedouble;
}

void test_expect_problem(api_endpoint ep, const char *body, const char *pointer, size_t which) {
    int st;
    cJSON *d = test_ask(ep, body, &st);
    assert_int_equal(st, 422);
    char *text = cJSON_PrintUnformatted(d);
    char want[160];
    snprintf(want, sizeof want, "\"pointer\":\"%s\"", pointer);
    if (text == NULL || strstr(text, want) == NULL) {
        print_error("case %zu: wanted %s in %s\n", which, want, text ? text : "(nothing)");
        fail();
    }
    cJSON_free(text);
    cJSON_Delete(d);
}

/* Every test binary runs with cJSON's hooks installed, as syncplan does (api_init). */
__attribute__((constructor)) static void install_api_hooks(void) {
    api_init();
}

bool test_has_warning(const cJSON *doc, const char *code) {
    const cJSON *w;
    cJSON_ArrayForEach(w, cJSON_GetObjectItem(doc, "warnings")) {
        const cJSON *c = cJSON_GetObjectItem(w, "code");
        if (cJSON_IsString(c) && strcmp(c->valuestring, code) == 0) {
            return true;
        }
    }
    return false;
}
