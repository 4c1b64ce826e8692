/* test_root.c - t_s is the first root of eq. (17): early excursions, touches, no root, work limits.
 */
#include "helpers.h"

#include <math.h>

#define P_IMPULSE (100.0 * (0.05 * 0.5 + 0.001 * 0.3))

/* Loads with Q_c = m + A cos(w t): vehicle 0, drag 0, control m + A sin(w t + pi/2). */
typedef struct {
    sync_term f[2], zero;
    sync_system sys;
} cosine_fixture;

static void cosine(cosine_fixture *fx, double m, double a, double w) {
    fx->f[0] = test_constant(m);
    fx->f[1] = test_harmonic(a, w, M_PI / 2);
    fx->zero = test_constant(0.0);
    fx->sys = test_system((sync_profile){&fx->zero, 1}, (sync_profile){&fx->zero, 1},
                          (sync_profile){fx->f, 2});
}

/* The independent G(t) of that load, and its first root by a fine scan plus bisection. */
static double g_cos(double m, double a, double w, double t) {
    return m * t + a / w * sin(w * t) - P_IMPULSE;
}

static double first_root(double m, double a, double w, double t_max, int n) {
    double prev = 0.0;
    for (int k = 1; k <= n; k++) {
        double t = t_max * k / n;
        if (g_cos(m, a, w, t) >= 0) {
            double lo = prev, hi = t;
            for (int i = 0; i < 200; i++) {
                double mid = 0.5 * (lo + hi);
                if (g_cos(m, a, w, mid) >= 0) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return hi;
        }
        prev = t;
    }
    return NAN;
}

static void brief_early_excursion_is_found_before_the_mean_crossing(void **state) {
    (void)state;
    /* mean net torque 0.1 N*m would cross at ~25 s; G pokes above 0 once near 31 ms */
    const double m = 0.1, a = 127.0, w = 50.0;
    cosine_fixture fx;
    cosine(&fx, m, a, w);
    double t_s;
    assert_int_equal(sync_solve_time(&fx.sys, 60.0, false, &t_s, NULL), SYNC_OK);
    double expected = first_root(m, a, w, 0.2, 200000);
    assert_close(t_s, expected, 1e-12);
    assert_true(t_s < 0.05);
    /* and the same with the excursion much later than the start */
    cosine(&fx, 0.001, 2.6, 1.0);
    assert_int_equal(sync_solve_time(&fx.sys, 60.0, false, &t_s, NULL), SYNC_OK);
    assert_close(t_s, first_root(0.001, 2.6, 1.0, 10.0, 200000), 1e-12);
    assert_true(t_s < 2.0);
}

/* The amplitude at which G only touches 0 (G = G' = 0 at one instant), by bisection. */
static double touching_amplitude(double m, double w, double *t_touch) {
    double lo = m * 1.0001, hi = 100.0;
    for (int i = 0; i < 200; i++) {
        double a = 0.5 * (lo + hi);
        double u = M_PI - acos(m / a); /* cos u = -m/a with u in (pi/2, pi): the peak of G */
        if (m * u / w + a / w * sin(u) - P_IMPULSE >= 0) {
            hi = a;
        } else {
            lo = a;
        }
    }
    *t_touch = (M_PI - acos(m / hi)) / w;
    return hi;
}

static void near_tangent_touch_is_not_skipped(void **state) {
    (void)state;
    const double m = 0.1, w = 1.0;
    double t_touch, a = touching_amplitude(m, w, &t_touch);
    cosine_fixture fx;
    /* a hair above the touch: two roots close together; the first is the answer */
    cosine(&fx, m, a * (1 + 1e-9), w);
    double t_s;
    assert_int_equal(sync_solve_time(&fx.sys, 60.0, false, &t_s, NULL), SYNC_OK);
    assert_close(t_s, t_touch, 1e-4);
    assert_true(t_s < 5.0);
    /* at the touch itself */
    cosine(&fx, m, a, w);
    sync_plan plan;
    sync_options o = test_options(SYNC_SPLIT_CONSTANT);
    assert_int_equal(sync_plan_solve(&fx.sys, &o, &plan, NULL), SYNC_OK);
    assert_close(plan.t_s, t_touch, 1e-6);
    assert_true(plan.warnings & SYNC_WARN_TANGENT_ROOT);
    sync_gradient_base g;
    assert_int_equal(sync_plan_gradient_base(&plan, &g), SYNC_ERR_TANGENT_ROOT);
    /* a little below: no touch, so the root is a later crossing (the next period's peak) */
    cosine(&fx, m, a * (1 - 1e-6), w);
    assert_int_equal(sync_solve_time(&fx.sys, 60.0, false, &t_s, NULL), SYNC_OK);
    assert_true(t_s > t_touch + 1.0);
    assert_close(t_s, first_root(m, a * (1 - 1e-6), w, 60.0, 600000), 1e-12);
}

static void no_root_within_the_horizon_reports_the_mean_net_torque(void **state) {
    (void)state;
    sync_term v = test_constant(5.0), d = test_constant(1.0), f = test_constant(4.0);
    sync_system s =
        test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){&f, 1});
    double t_s, mean = 0;
    assert_int_equal(sync_solve_time(&s, 60.0, false, &t_s, &mean), SYNC_ERR_NO_ROOT);
    assert_close(mean, -2.0, 1e-15);
    /* enough torque, too short a horizon */
    f = test_constant(60.0);
    assert_int_equal(sync_solve_time(&s, 0.01, false, &t_s, &mean), SYNC_ERR_NO_ROOT);
    assert_close(mean, 54.0, 1e-15);
    /* with a harmonic: the mean over the horizon, from the closed form */
    cosine_fixture fx;
    cosine(&fx, -0.5, 3.0, 7.0);
    assert_int_equal(sync_solve_time(&fx.sys, 10.0, false, &t_s, &mean), SYNC_ERR_NO_ROOT);
    assert_close(mean, (g_cos(-0.5, 3.0, 7.0, 10.0) + P_IMPULSE) / 10.0, 1e-12);
    sync_plan p;
    sync_options o = test_options(SYNC_SPLIT_CONSTANT);
    o.horizon = 10.0;
    assert_int_equal(sync_plan_solve(&fx.sys, &o, &p, &mean), SYNC_ERR_NO_ROOT);
}

static void root_at_the_horizon_itself_counts(void **state) {
    (void)state;
    sync_term v = test_constant(5.0), d = test_constant(1.0), f = test_constant(60.0);
    sync_system s =
        test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){&f, 1});
    double t_s, horizon = P_IMPULSE / 54.0;
    assert_int_equal(sync_solve_time(&s, horizon, false, &t_s, NULL), SYNC_OK);
    assert_true(t_s == horizon);
}

static void ramps_match_their_quadratic_roots(void **state) {
    (void)state;
    /* M_F = 1000 t: 500 t^2 - 6 t = impulse */
    const double c[] = {0.0, 1000.0};
    sync_term v = test_constant(5.0), d = test_constant(1.0), f = test_polynomial(2, c);
    sync_system s =
        test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){&f, 1});
    double t_s;
    assert_int_equal(sync_solve_time(&s, 60.0, false, &t_s, NULL), SYNC_OK);
    assert_close(t_s, (6.0 + sqrt(36.0 + 2000.0 * P_IMPULSE)) / 1000.0, 1e-14);
    /* the same ramp as a table that then holds 90 N*m */
    const double tt[] = {0.0, 0.09}, tv[] = {0.0, 90.0};
    double cum[4];
    sync_term ft = test_table(2, tt, tv, cum);
    s.control = (sync_profile){&ft, 1};
    assert_int_equal(sync_solve_time(&s, 60.0, false, &t_s, NULL), SYNC_OK);
    assert_close(t_s, (6.0 + sqrt(36.0 + 2000.0 * P_IMPULSE)) / 1000.0, 1e-14);
    /* a late table: holds 0 until 1 s, then a step to 60 N*m within 1 ms */
    const double t2[] = {1.0, 1.001}, v2[] = {0.0, 60.0};
    double cum2[4];
    sync_term f2 = test_table(2, t2, v2, cum2);
    sync_term zero = test_constant(0.0);
    s.vehicle = (sync_profile){&zero, 1};
    s.drag = (sync_profile){&zero, 1};
    s.control = (sync_profile){&f2, 1};
    assert_int_equal(sync_solve_time(&s, 60.0, false, &t_s, NULL), SYNC_OK);
    assert_close(t_s, 1.001 + (P_IMPULSE - 0.03) / 60.0, 1e-13);
}

static void fast_vibration_over_a_long_horizon_hits_the_work_limit(void **state) {
    (void)state;
    cosine_fixture fx;
    cosine(&fx, 0.001, 100.0, 1e4);
    double t_s;
    assert_int_equal(sync_solve_time(&fx.sys, 1e6, false, &t_s, NULL), SYNC_ERR_WORK_LIMIT);
}

static void invalid_systems_are_refused_with_every_issue(void **state) {
    (void)state;
    sync_term v = test_constant(5.0), d = test_constant(1.0);
    sync_term f[2] = {test_constant(NAN), test_harmonic(1.0, -3.0, 0.0)};
    sync_system s = test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){f, 2});
    s.inertia_ring = 0.0;
    s.gear_step = 1.1; /* below ring_ratio 1.2 */
    sync_issue issues[8];
    size_t n = sync_validate(&s, NULL, issues, 8);
    assert_int_equal(n, 4);
    assert_int_equal(issues[0].field, SYNC_FIELD_INERTIA_RING);
    assert_int_equal(issues[0].reason, SYNC_ERR_NOT_POSITIVE);
    assert_int_equal(issues[1].field, SYNC_FIELD_GEAR_STEP);
    assert_int_equal(issues[1].reason, SYNC_ERR_GEAR_STEP_LE_RATIO);
    assert_int_equal(issues[2].field, SYNC_FIELD_TERM);
    assert_int_equal(issues[2].reason, SYNC_ERR_NOT_FINITE);
    assert_int_equal(issues[3].member, SYNC_MEMBER_ANGULAR_FREQUENCY);
    assert_int_equal(issues[3].term, 1);
    sync_plan p;
    sync_options o = test_options(SYNC_SPLIT_CONSTANT);
    assert_int_equal(sync_plan_solve(&s, &o, &p, NULL), SYNC_ERR_INVALID);
}

static void control_above_its_maximum_is_refused(void **state) {
    (void)state;
    sync_term v = test_constant(5.0), d = test_constant(1.0);
    sync_term f[2] = {test_constant(60.0), test_harmonic(10.0, 100.0, 0.0)};
    sync_system s = test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){f, 2});
    sync_options o = test_options(SYNC_SPLIT_CONSTANT);
    o.has_control_max = true;
    o.control_max = 65.0;
    sync_plan p;
    assert_int_equal(sync_plan_solve(&s, &o, &p, NULL), SYNC_ERR_CONTROL_ABOVE_MAX);
    assert_close(p.control_peak, 70.0, 1e-9); /* sin peaks at w t = pi/2, inside [0, t_s] */
    assert_close(p.control_peak_time, M_PI / 200.0, 1e-4);
    o.control_max = 70.0 + 1e-6;
    assert_int_equal(sync_plan_solve(&s, &o, &p, NULL), SYNC_OK);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(brief_early_excursion_is_found_before_the_mean_crossing),
        cmocka_unit_test(near_tangent_touch_is_not_skipped),
        cmocka_unit_test(no_root_within_the_horizon_reports_the_mean_net_torque),
        cmocka_unit_test(root_at_the_horizon_itself_counts),
        cmocka_unit_test(ramps_match_their_quadratic_roots),
        cmocka_unit_test(fast_vibration_over_a_long_horizon_hits_the_work_limit),
        cmocka_unit_test(invalid_systems_are_refused_with_every_issue),
        cmocka_unit_test(control_above_its_maximum_is_refused),
    };
    return cmocka_run_group_tests_name("first root", tests, NULL, NULL);
}
