/* test_closed_forms.c - the paper's closed forms: eqs. (20)-(22), (24), (27)-(29), (31), (32),
 * (34), (36). */
#include "helpers.h"

#include <math.h>

#define P_IMPULSE (100.0 * (0.05 * 0.5 + 0.001 * 0.3)) /* omega [J_v (r-1) + J_r (r-r1)] */

static void constant_loads_give_eq20_exactly(void **state) {
    (void)state;
    const double mv[] = {5.0, -3.0, 0.0, 40.0}, md[] = {1.0, 2.0, 0.0, -7.5};
    const double mf[] = {60.0, 10.0, 0.001, 33.25};
    for (int i = 0; i < 4; i++) {
        sync_term v = test_constant(mv[i]), d = test_constant(md[i]), f = test_constant(mf[i]);
        sync_system s =
            test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){&f, 1});
        sync_options o = test_options(SYNC_SPLIT_CONSTANT);
        o.horizon = SYNC_HORIZON_MAX;
        sync_plan p;
        assert_int_equal(sync_plan_solve(&s, &o, &p, NULL), SYNC_OK);
        double expected =
            100.0 * (0.05 * (1.5 - 1.0) + 0.001 * (1.5 - 1.2)) / (mf[i] - mv[i] - md[i]);
        assert_true(p.t_s == expected); /* eq. (20), bit for bit */
        assert_true(p.t_s_static == expected);
    }
}

static void constant_split_torques_and_angles_follow_eqs21_22(void **state) {
    (void)state;
    const double jv = 0.05, jr = 0.001, r = 1.5, r1 = 1.2, w = 100.0;
    const double mv0 = 5.0, md0 = 1.0, mf0 = 60.0;
    sync_term v = test_constant(mv0), d = test_constant(md0), f = test_constant(mf0);
    sync_system s =
        test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){&f, 1});
    s.angle0_sleeve = 0.3;
    s.angle0_ring = -1.1;
    s.angle0_gear = 2.0;
    sync_options o = test_options(SYNC_SPLIT_CONSTANT);
    sync_plan p;
    assert_int_equal(sync_plan_solve(&s, &o, &p, NULL), SYNC_OK);
    double ms0 =
        (jv * (1 - r) * md0 + jr * (r1 - r) * (mf0 - mv0)) / (jv * (r - 1) + jr * (r - r1));
    assert_close(p.torque_rg.mean, -md0, 1e-14); /* eq. (21) */
    assert_close(p.torque_rg.rms, md0, 1e-14);
    assert_close(p.torque_sr.mean, ms0, 1e-14); /* eq. (22) */
    assert_close(p.torque_sr.min, ms0, 1e-14);
    assert_close(p.torque_sr.max, ms0, 1e-14);
    for (int k = 0; k <= 10; k++) {
        double t = p.t_s * k / 10.0;
        double ts = t * t * (ms0 - mv0 + mf0) / (2 * jv) + w * t + 0.3;
        double tr = t * t * (-md0 - ms0) / (2 * jr) + r1 * w * t - 1.1;
        double tg = r * w * t + 2.0;
        assert_close_abs(sync_plan_value(&p, SYNC_Q_ANGLE_SLEEVE, t), ts, 1e-13, 1.0);
        assert_close_abs(sync_plan_value(&p, SYNC_Q_ANGLE_RING, t), tr, 1e-13, 1.0);
        assert_close_abs(sync_plan_value(&p, SYNC_Q_ANGLE_GEAR, t), tg, 1e-13, 1.0);
    }
    /* eq. (34): the comfort index is M_F0 - M_v0 - M_d0 */
    assert_close(p.comfort_mean, mf0 - mv0 - md0, 1e-14);
    assert_close(p.comfort_max, mf0 - mv0 - md0, 1e-14);
}

/* G(t) for M_F0 - M_v0 - M_d0 = q and M_v = M_v0 + A sin(w t + phi) (eq. 26), independently. */
static double g_harmonic(double q, double a, double w, double phi, double t) {
    return q * t - a / w * (cos(phi) - cos(w * t + phi)) - P_IMPULSE;
}

static double harmonic_ts(double a, double w, double phi, sync_plan *p) {
    sync_term v[2] = {test_constant(5.0), test_harmonic(a, w, phi)};
    sync_term d = test_constant(1.0), f = test_constant(60.0);
    static sync_system s;
    static sync_term vs[2], ds, fs;
    vs[0] = v[0];
    vs[1] = v[1];
    ds = d;
    fs = f;
    s = test_system((sync_profile){vs, 2}, (sync_profile){&ds, 1}, (sync_profile){&fs, 1});
    sync_options o = test_options(SYNC_SPLIT_CONSTANT);
    assert_int_equal(sync_plan_solve(&s, &o, p, NULL), SYNC_OK);
    return p->t_s;
}

/* No root of G lies before t: a scan of the independent G on a fine grid. */
static void assert_first_root(double q, double a, double w, double phi, double t) {
    for (int k = 1; k < 20000; k++) {
        double x = t * k / 20000.0;
        assert_true(g_harmonic(q, a, w, phi, x) < 0.0);
    }
}

static void zero_phase_vibration_lengthens_ts_eq29(void **state) {
    (void)state;
    const double q = 54.0, ts0 = P_IMPULSE / q;
    const double amps[] = {1.0, 10.0, 30.0}, freqs[] = {20.0, 150.0, 900.0};
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            sync_plan p;
            double a = amps[i], w = freqs[j];
            double ts = harmonic_ts(a, w, 0.0, &p);
            assert_close(p.t_s_static, ts0, 1e-15);             /* eq. (27) */
            double rhs = ts0 + a * (1 - cos(w * ts)) / (w * q); /* eq. (29) */
            assert_close(ts, rhs, 1e-13);
            assert_true(ts > ts0);
            assert_first_root(q, a, w, 0.0, ts);
        }
    }
}

static void general_phase_follows_eq28(void **state) {
    (void)state;
    const double q = 54.0, ts0 = P_IMPULSE / q;
    for (int k = 0; k < 16; k++) {
        double phi = 2.0 * M_PI * k / 16.0, a = 20.0, w = 300.0;
        sync_plan p;
        double ts = harmonic_ts(a, w, phi, &p);
        double rhs = ts0 + a * (cos(phi) - cos(w * ts + phi)) / (w * q); /* eq. (28) */
        assert_close(ts, rhs, 1e-13);
        assert_first_root(q, a, w, phi, ts);
    }
}

static void cosine_vibration_can_shorten_ts_eq31_eq32(void **state) {
    (void)state;
    const double q = 54.0, ts0 = P_IMPULSE / q;
    sync_plan p;
    double a = 10.0, w = 20.0; /* M_v = M_v0 - A cos(w t) */
    double ts = harmonic_ts(a, w, -M_PI / 2, &p);
    assert_close(ts, ts0 - a * sin(w * ts) / (w * q), 1e-13); /* eq. (31) */
    assert_true(ts < ts0);
    /* eq. (32): for w t_s << 1, t_s = t_s0 - A t_s / Q, i.e. t_s = t_s0 / (1 + A/Q) */
    double slow = harmonic_ts(a, 1e-3, -M_PI / 2, &p);
    double wt = 1e-3 * slow;
    assert_close(slow, ts0 / (1.0 + a / q), 2.0 * wt * wt);
}

static void pareto_matches_eqs23_24_36(void **state) {
    (void)state;
    sync_term v = test_constant(5.0), d = test_constant(1.0);
    sync_system s = test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){0});
    sync_pareto p;
    assert_int_equal(sync_pareto_solve(&s, 100.0, 0.5, &p), SYNC_OK);
    double load = 6.0, root = sqrt(100.0 * (100.0 - load));
    assert_close(p.load, load, 0);
    assert_close(p.t_s_min, P_IMPULSE / (100.0 - load), 1e-15); /* eq. (24) */
    assert_close(p.paper_control, load + root, 1e-15);          /* eq. (36) */
    assert_close(p.paper_t_s, P_IMPULSE / root, 1e-15);
    assert_close(p.paper_comfort, root, 1e-15);
    assert_false(p.paper_admissible); /* above M_F^max since M_v0 + M_d0 > 0 */
    assert_true(p.on_bound);
    assert_close(p.optimum_control, 100.0, 0);
    /* a negative load makes eq. (36) admissible */
    sync_term vn = test_constant(-20.0);
    s.vehicle = (sync_profile){&vn, 1};
    assert_int_equal(sync_pareto_solve(&s, 100.0, 0.5, &p), SYNC_OK);
    assert_true(p.paper_admissible);
    assert_close(p.optimum_control, p.paper_control, 1e-15);
}

/* Independent minimiser: golden-section search of the weighted objective over (load, M]. */
static double objective(double m, double load, double mmax, double w) {
    double tsmin = P_IMPULSE / (mmax - load);
    return w * (P_IMPULSE / (m - load)) / tsmin + (1 - w) * (m - load) / mmax;
}

static void weighted_optimum_minimises_the_objective(void **state) {
    (void)state;
    sync_term v = test_constant(5.0), d = test_constant(1.0);
    sync_system s = test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){0});
    const double weights[] = {0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99};
    for (int i = 0; i < 7; i++) {
        sync_pareto p;
        double w = weights[i], load = 6.0, mmax = 100.0;
        assert_int_equal(sync_pareto_solve(&s, mmax, w, &p), SYNC_OK);
        double lo = load + 1e-9, hi = mmax, g = (sqrt(5.0) - 1) / 2;
        for (int k = 0; k < 200; k++) {
            double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
            if (objective(x1, load, mmax, w) < objective(x2, load, mmax, w)) {
                hi = x2;
            } else {
                lo = x1;
            }
        }
        assert_close(p.optimum_control, 0.5 * (lo + hi), 1e-7);
        assert_close(p.optimum_t_s, P_IMPULSE / (p.optimum_control - load), 1e-14);
        assert_close(p.optimum_comfort, p.optimum_control - load, 1e-14);
        assert_true(p.on_bound == (p.optimum_control >= mmax));
    }
}

static void pareto_front_spans_the_admissible_set(void **state) {
    (void)state;
    sync_term v = test_constant(5.0), d = test_constant(1.0);
    sync_system s = test_system((sync_profile){&v, 1}, (sync_profile){&d, 1}, (sync_profile){0});
    sync_pareto p;
    assert_int_equal(sync_pareto_solve(&s, 100.0, 0.5, &p), SYNC_OK);
    double prev_ts = INFINITY, prev_q = 0.0;
    for (size_t k = 0; k < 51; k++) {
        double c, ts, q;
        sync_pareto_front_point(&p, k, 51, &c, &ts, &q);
        assert_true(c > 6.0 && c <= 100.0);
        assert_close(ts, P_IMPULSE / (c - 6.0), 1e-13); /* eq. (20) */
        assert_close(q, c - 6.0, 1e-13);                /* eq. (34) */
        assert_true(ts < prev_ts && q > prev_q);        /* a front: faster costs comfort */
        prev_ts = ts;
        prev_q = q;
    }
    double c, ts, q;
    sync_pareto_front_point(&p, 50, 51, &c, &ts, &q);
    assert_true(c == 100.0);
    assert_close(ts, p.t_s_min, 1e-15);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(constant_loads_give_eq20_exactly),
        cmocka_unit_test(constant_split_torques_and_angles_follow_eqs21_22),
        cmocka_unit_test(zero_phase_vibration_lengthens_ts_eq29),
        cmocka_unit_test(general_phase_follows_eq28),
        cmocka_unit_test(cosine_vibration_can_shorten_ts_eq31_eq32),
        cmocka_unit_test(pareto_matches_eqs23_24_36),
        cmocka_unit_test(weighted_optimum_minimises_the_objective),
        cmocka_unit_test(pareto_front_spans_the_admissible_set),
    };
    return cmocka_run_group_tests_name("closed forms", tests, NULL, NULL);
}
