/* test_integrals.c - closed-form integrals against quadrature; partials and gradient against finite
 * differences. */
#include "helpers.h"

#include <math.h>
#include <string.h>

typedef struct {
    const sync_term *term;
    int level;
} term_ctx;

static double term_level(void *ctx, double t) {
    const term_ctx *c = ctx;
    double v, i1, i2;
    sync_term_eval(c->term, t, &v, &i1, &i2);
    return c->level == 0 ? v : c->level == 1 ? i1 : i2;
}

/* I1 = integral of the value, I2 = integral of I1, at several t, against adaptive Simpson. */
static void check_integrals(const sync_term *term, double t_max) {
    for (int k = 1; k <= 7; k++) {
        double t = t_max * k / 7.0;
        double v, i1, i2;
        sync_term_eval(term, t, &v, &i1, &i2);
        term_ctx c0 = {term, 0}, c1 = {term, 1};
        double q1 = test_integrate(term_level, &c0, 0.0, t, 1e-14);
        double q2 = test_integrate(term_level, &c1, 0.0, t, 1e-14);
        assert_close_abs(i1, q1, 1e-12, 1e-9);
        assert_close_abs(i2, q2, 1e-12, 1e-9);
    }
}

static void every_term_kind_integrates_in_closed_form(void **state) {
    (void)state;
    test_rng rng = {42};
    for (int i = 0; i < 20; i++) {
        sync_term c = test_constant(test_rng_uniform(&rng, -100, 100));
        check_integrals(&c, 2.0);
        sync_term h =
            test_harmonic(test_rng_uniform(&rng, -50, 50), test_rng_uniform(&rng, 0.5, 500),
                          test_rng_uniform(&rng, -7, 7));
        check_integrals(&h, 0.3);
        double coef[9];
        size_t n = 1 + (size_t)(test_rng_next(&rng) % 9);
        for (size_t k = 0; k < n; k++) {
            coef[k] = test_rng_uniform(&rng, -10, 10);
        }
        sync_term p = test_polynomial(n, coef);
        check_integrals(&p, 1.5);
        double ts[12], vs[12], cum[24];
        double t = test_rng_uniform(&rng, 0, 0.2);
        for (int k = 0; k < 12; k++) {
            ts[k] = t;
            vs[k] = test_rng_uniform(&rng, -20, 20);
            t += test_rng_uniform(&rng, 0.01, 0.2);
        }
        sync_term tb = test_table(12, ts, vs, cum);
        check_integrals(&tb, t + 0.5); /* before t0, through every knot, after the end */
    }
}

static void slow_harmonics_keep_full_precision(void **state) {
    (void)state;
    /* w t tiny: A/w^2 (x cos phi - sin(x + phi) + sin phi) cancels badly if done naively */
    sync_term h = test_harmonic(3.0, 1e-7, 0.7);
    double t = 0.5, i1, i2;
    sync_term_eval(&h, t, NULL, &i1, &i2);
    long double x = 1e-7L * 0.5L, a = 3.0L, w = 1e-7L, phi = 0.7L;
    long double e1 =
        a / w * (cosl(phi) * (x * x / 2 - x * x * x * x / 24) + sinl(phi) * (x - x * x * x / 6));
    long double e2 =
        a / (w * w) * (cosl(phi) * (x * x * x / 6) + sinl(phi) * (x * x / 2 - x * x * x * x / 24));
    assert_close(i1, (double)e1, 1e-13);
    assert_close(i2, (double)e2, 1e-12);
}

static void tables_hold_their_end_values(void **state) {
    (void)state;
    const double ts[] = {1.0, 2.0, 4.0}, vs[] = {3.0, 5.0, -1.0};
    double cum[6], v, i1, i2;
    sync_term t = test_table(3, ts, vs, cum);
    sync_term_eval(&t, 0.5, &v, &i1, &i2);
    assert_close(v, 3.0, 0);
    assert_close(i1, 1.5, 1e-14);
    assert_close(i2, 0.375, 1e-14);
    sync_term_eval(&t, 3.0, &v, NULL, NULL);
    assert_close(v, 2.0, 1e-14);
    sync_term_eval(&t, 10.0, &v, &i1, NULL);
    assert_close(v, -1.0, 0);
    /* 3 (hold to 1) + 4 (1..2) + 4 (2..4) - 6 (4..10) */
    assert_close(i1, 3.0 + 4.0 + 4.0 - 6.0, 1e-14);
    /* one point: a constant */
    const double t1[] = {0.3}, v1[] = {7.0};
    double c1[2];
    sync_term one = test_table(1, t1, v1, c1);
    sync_term_eval(&one, 2.0, &v, &i1, &i2);
    assert_close(v, 7.0, 0);
    assert_close(i1, 14.0, 1e-14);
    assert_close(i2, 14.0, 1e-14);
}

static void large_tables_evaluate_like_a_linear_scan(void **state) {
    (void)state;
    enum { N = 1000 };
    static double ts[N], vs[N], cum[2 * N];
    test_rng rng = {7};
    double t = 0.0;
    for (int k = 0; k < N; k++) {
        ts[k] = t;
        vs[k] = test_rng_uniform(&rng, -5, 5);
        t += test_rng_uniform(&rng, 1e-4, 1e-3);
    }
    sync_term tb = test_table(N, ts, vs, cum);
    for (int i = 0; i < 2000; i++) {
        double x = test_rng_uniform(&rng, 0, t);
        int k = 0;
        while (k + 1 < N && ts[k + 1] <= x) {
            k++;
        }
        double ref =
            k + 1 < N ? vs[k] + (vs[k + 1] - vs[k]) * (x - ts[k]) / (ts[k + 1] - ts[k]) : vs[k];
        double v;
        sync_term_eval(&tb, x, &v, NULL, NULL);
        assert_close_abs(v, ref, 1e-12, 1.0);
    }
}

/* Partials of I1 against central finite differences, for every parameter of every kind. */
static void set_param(sync_term *t, size_t k, double x) {
    switch (t->kind) {
        case SYNC_TERM_CONSTANT:
            t->u.constant.value = x;
            break;
        case SYNC_TERM_HARMONIC:
            if (k == 0) {
                t->u.harmonic.amplitude = x;
            } else if (k == 1) {
                t->u.harmonic.angular_frequency = x;
            } else {
                t->u.harmonic.phase = x;
            }
            break;
        case SYNC_TERM_POLYNOMIAL:
            t->u.polynomial.coef[k] = x;
            break;
        case SYNC_TERM_TABLE:
            ((double *)t->u.table.value)[k] = x;
            sync_term_prepare(t);
            break;
    }
}

static double get_param(const sync_term *t, size_t k) {
    switch (t->kind) {
        case SYNC_TERM_CONSTANT:
            return t->u.constant.value;
        case SYNC_TERM_HARMONIC:
            return k == 0   ? t->u.harmonic.amplitude
                   : k == 1 ? t->u.harmonic.angular_frequency
                            : t->u.harmonic.phase;
        case SYNC_TERM_POLYNOMIAL:
            return t->u.polynomial.coef[k];
        case SYNC_TERM_TABLE:
            return t->u.table.value[k];
    }
    return 0;
}

static void check_partials(sync_term *t, double at) {
    double d[16];
    size_t n = sync_term_param_count(t);
    sync_term_integral_partials(t, at, d);
    for (size_t k = 0; k < n; k++) {
        double p = get_param(t, k), h = 1e-5 * fmax(fabs(p), 1.0), hi, lo;
        set_param(t, k, p + h);
        sync_term_eval(t, at, NULL, &hi, NULL);
        set_param(t, k, p - h);
        sync_term_eval(t, at, NULL, &lo, NULL);
        set_param(t, k, p);
        assert_close_abs(d[k], (hi - lo) / (2 * h), 1e-6, 1e-6);
    }
}

static void term_partials_match_finite_differences(void **state) {
    (void)state;
    sync_term c = test_constant(4.0);
    check_partials(&c, 0.7);
    sync_term h = test_harmonic(5.0, 30.0, 0.4);
    check_partials(&h, 0.11);
    const double coef[] = {1, -2, 3, 0.5, -0.25};
    sync_term p = test_polynomial(5, coef);
    check_partials(&p, 0.9);
    double ts[] = {0.1, 0.3, 0.35, 0.8}, vs[] = {1, 4, -2, 3}, cum[8];
    sync_term tb = test_table(4, ts, vs, cum);
    check_partials(&tb, 0.05);
    check_partials(&tb, 0.33);
    check_partials(&tb, 1.2);
}

/* The gradient of t_s against central differences of solved t_s, over every parameter. */
typedef struct {
    sync_term v[3], d[2], f[2];
    double tt[4], tv[4], cum[8];
    sync_system sys;
} grad_fixture;

static void grad_build(grad_fixture *g) {
    const double coef[] = {0.5, 20.0};
    g->v[0] = test_constant(5.0);
    g->v[1] = test_harmonic(8.0, 250.0, 0.4);
    g->v[2] = test_polynomial(2, coef);
    const double tt[] = {0.0, 0.02, 0.03, 0.06}, tv[] = {1.0, 1.5, 0.5, 1.0};
    memcpy(g->tt, tt, sizeof tt);
    memcpy(g->tv, tv, sizeof tv);
    g->d[0] = test_table(4, g->tt, g->tv, g->cum);
    g->d[1] = test_harmonic(0.7, 90.0, -1.2);
    g->f[0] = test_constant(60.0);
    g->f[1] = test_harmonic(3.0, 500.0, 2.0);
    g->sys = test_system((sync_profile){g->v, 3}, (sync_profile){g->d, 2}, (sync_profile){g->f, 2});
}

static double solve_ts(const sync_system *s) {
    double t;
    assert_int_equal(sync_solve_time(s, 60.0, false, &t, NULL), SYNC_OK);
    return t;
}

static void fd_check(grad_fixture *g, double *param, double analytic) {
    double p = *param, h = 1e-5 * fmax(fabs(p), 1e-2);
    *param = p + h;
    sync_term_prepare(&g->d[0]);
    double hi = solve_ts(&g->sys);
    *param = p - h;
    sync_term_prepare(&g->d[0]);
    double lo = solve_ts(&g->sys);
    *param = p;
    sync_term_prepare(&g->d[0]);
    assert_close_abs(analytic, (hi - lo) / (2 * h), 1e-6, 1e-9);
}

static void ts_gradient_matches_central_differences(void **state) {
    (void)state;
    grad_fixture g;
    grad_build(&g);
    sync_plan plan;
    sync_options o = test_options(SYNC_SPLIT_CONSTANT);
    assert_int_equal(sync_plan_solve(&g.sys, &o, &plan, NULL), SYNC_OK);
    sync_gradient_base b;
    assert_int_equal(sync_plan_gradient_base(&plan, &b), SYNC_OK);
    fd_check(&g, &g.sys.inertia_sleeve, b.inertia_sleeve);
    fd_check(&g, &g.sys.inertia_ring, b.inertia_ring);
    fd_check(&g, &g.sys.omega, b.omega);
    fd_check(&g, &g.sys.ring_ratio, b.ring_ratio);
    fd_check(&g, &g.sys.gear_step, b.gear_step);
    sync_term *groups[3] = {g.v, g.d, g.f};
    size_t counts[3] = {3, 2, 2};
    sync_load loads[3] = {SYNC_LOAD_VEHICLE, SYNC_LOAD_DRAG, SYNC_LOAD_CONTROL};
    for (int l = 0; l < 3; l++) {
        for (size_t t = 0; t < counts[l]; t++) {
            sync_term *term = &groups[l][t];
            double d[16];
            assert_int_equal(sync_plan_gradient_term(&plan, loads[l], t, d), SYNC_OK);
            for (size_t k = 0; k < sync_term_param_count(term); k++) {
                double *slot = NULL;
                switch (term->kind) {
                    case SYNC_TERM_CONSTANT:
                        slot = &term->u.constant.value;
                        break;
                    case SYNC_TERM_HARMONIC:
                        slot = k == 0   ? &term->u.harmonic.amplitude
                               : k == 1 ? &term->u.harmonic.angular_frequency
                                        : &term->u.harmonic.phase;
                        break;
                    case SYNC_TERM_POLYNOMIAL:
                        slot = &term->u.polynomial.coef[k];
                        break;
                    case SYNC_TERM_TABLE:
                        slot = &g.tv[k];
                        break;
                }
                fd_check(&g, slot, d[k]);
            }
        }
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_term_kind_integrates_in_closed_form),
        cmocka_unit_test(slow_harmonics_keep_full_precision),
        cmocka_unit_test(tables_hold_their_end_values),
        cmocka_unit_test(large_tables_evaluate_like_a_linear_scan),
        cmocka_unit_test(term_partials_match_finite_differences),
        cmocka_unit_test(ts_gradient_matches_central_differences),
    };
    return cmocka_run_group_tests_name("integrals and gradients", tests, NULL, NULL);
}
