/* test_identities.c - eqs. (14)-(16), final speeds r*omega and eq. (33) for every split and load
 * kind. */
#include "helpers.h"

#include "../../core/sync_internal.h" /* sync_ode_check, to feed it wrong plans */

#include <math.h>

enum { KIND_CONSTANT, KIND_HARMONIC, KIND_POLYNOMIAL, KIND_TABLE, KIND_MIXED, KIND_COUNT };

typedef struct {
    sync_term v[3], d[2], f[2];
    double tt[5], tv[5], cum[10];
    double ft[4], fv[4], fcum[8];
    sync_system sys;
} fixture;

static void build(fixture *fx, int kind) {
    size_t nv = 1, nd = 1, nf = 1;
    fx->v[0] = test_constant(5.0);
    fx->d[0] = test_constant(1.0);
    fx->f[0] = test_constant(60.0);
    switch (kind) {
        case KIND_HARMONIC:
            fx->v[1] = test_harmonic(8.0, 250.0, 0.4);
            fx->v[2] = test_harmonic(3.0, 900.0, -1.0);
            fx->d[1] = test_harmonic(0.5, 60.0, 2.0);
            nv = 3;
            nd = 2;
            break;
        case KIND_POLYNOMIAL: {
            const double c[] = {2.0, -30.0, 400.0};
            const double cf[] = {0.0, 800.0, -2000.0, 1e4};
            fx->d[0] = test_polynomial(3, c);
            fx->f[1] = test_polynomial(4, cf);
            nf = 2;
            break;
        }
        case KIND_TABLE: {
            const double t[] = {0.0, 0.01, 0.02, 0.035, 0.05}, v[] = {0.5, 1.5, 0.8, 2.0, 1.0};
            for (int i = 0; i < 5; i++) {
                fx->tt[i] = t[i];
                fx->tv[i] = v[i];
            }
            fx->d[0] = test_table(5, fx->tt, fx->tv, fx->cum);
            const double ft[] = {0.005, 0.02, 0.03, 0.06}, fv[] = {10.0, 70.0, 65.0, 80.0};
            for (int i = 0; i < 4; i++) {
                fx->ft[i] = ft[i];
                fx->fv[i] = fv[i];
            }
            fx->f[0] = test_table(4, fx->ft, fx->fv, fx->fcum);
            break;
        }
        case KIND_MIXED: {
            const double c[] = {0.0, 100.0};
            const double t[] = {0.0, 0.02, 0.04}, v[] = {0.0, 1.0, 0.5};
            for (int i = 0; i < 3; i++) {
                fx->tt[i] = t[i];
                fx->tv[i] = v[i];
            }
            fx->v[1] = test_harmonic(6.0, 400.0, 1.0);
            fx->v[2] = test_polynomial(2, c);
            fx->d[1] = test_table(3, fx->tt, fx->tv, fx->cum);
            fx->f[1] = test_harmonic(4.0, 700.0, 0.0);
            nv = 3;
            nd = 2;
            nf = 2;
            break;
        }
        default:
            break;
    }
    fx->sys = test_system((sync_profile){fx->v, nv}, (sync_profile){fx->d, nd},
                          (sync_profile){fx->f, nf});
}

/* Loads, evaluated term by term through sync_term_eval (not through the plan). */
static double load(const sync_profile *p, double t) {
    double s = 0.0;
    for (size_t i = 0; i < p->count; i++) {
        double v;
        sync_term_eval(&p->terms[i], t, &v, NULL, NULL);
        s += v;
    }
    return s;
}

typedef struct {
    const sync_plan *plan;
    int which;
} integrand;

static double eq_integrand(void *ctx, double t) {
    const integrand *in = ctx;
    const sync_system *s = in->plan->sys;
    double ms = sync_plan_value(in->plan, SYNC_Q_TORQUE_SR, t);
    double mr = sync_plan_value(in->plan, SYNC_Q_TORQUE_RG, t);
    switch (in->which) {
        case 14:
            return ms - load(&s->vehicle, t) + load(&s->control, t);
        case 15:
            return mr - ms;
        case 16:
            return -load(&s->drag, t) - mr;
        default: /* speed_sleeve, for the angle check */
            return sync_plan_value(in->plan, SYNC_Q_SPEED_SLEEVE, t);
    }
}

static const char *kind_name(int k) {
    static const char *const n[] = {"constant", "harmonic", "polynomial", "table", "mixed"};
    return n[k];
}

static void every_split_satisfies_eqs14_to_16(void **state) {
    (void)state;
    for (int kind = 0; kind < KIND_COUNT; kind++) {
        for (int split = 0; split < 3; split++) {
            fixture fx;
            build(&fx, kind);
            sync_options o = test_options((sync_split)split);
            sync_plan p;
            assert_int_equal(sync_plan_solve(&fx.sys, &o, &p, NULL), SYNC_OK);
            const sync_system *s = &fx.sys;
            double pv = s->inertia_sleeve * s->omega * (s->gear_step - 1);
            double pr = s->inertia_ring * s->omega * (s->gear_step - s->ring_ratio);
            integrand in = {&p, 14};
            print_message("  %s loads, split %d: t_s = %.17g\n", kind_name(kind), split, p.t_s);
            assert_close_abs(test_integrate(eq_integrand, &in, 0, p.t_s, 1e-14), pv, 1e-12,
                             p.impulse);
            in.which = 15;
            assert_close_abs(test_integrate(eq_integrand, &in, 0, p.t_s, 1e-14), pr, 1e-12,
                             p.impulse);
            in.which = 16;
            assert_close_abs(test_integrate(eq_integrand, &in, 0, p.t_s, 1e-14), 0.0, 1e-12,
                             p.impulse);
            /* eq. (10): all three bodies end at r*omega */
            double rw = s->gear_step * s->omega;
            assert_close(sync_plan_value(&p, SYNC_Q_SPEED_SLEEVE, p.t_s), rw, 1e-12);
            assert_close(sync_plan_value(&p, SYNC_Q_SPEED_RING, p.t_s), rw, 1e-12);
            assert_close(sync_plan_value(&p, SYNC_Q_SPEED_GEAR, p.t_s), rw, 1e-12);
            /* the independent ODE check agrees */
            assert_true(p.has_residual);
            assert_true(p.speed_residual < 1e-9);
            /* angles are the integrals of the speeds (eq. 13 against eq. 12) */
            in.which = 0;
            double angle = sync_plan_value(&p, SYNC_Q_ANGLE_SLEEVE, p.t_s) - s->angle0_sleeve;
            assert_close(angle, test_integrate(eq_integrand, &in, 0, p.t_s, 1e-14), 1e-12);
        }
    }
}

/* Total angular momentum J_v w_s + J_r w_r + J_d w_g; its derivative is Q_c (eq. 33). */
static double momentum(const sync_plan *p, double t) {
    const sync_system *s = p->sys;
    return s->inertia_sleeve * sync_plan_value(p, SYNC_Q_SPEED_SLEEVE, t) +
           s->inertia_ring * sync_plan_value(p, SYNC_Q_SPEED_RING, t) +
           s->inertia_gear * sync_plan_value(p, SYNC_Q_SPEED_GEAR, t);
}

static void comfort_load_does_not_depend_on_the_split(void **state) {
    (void)state;
    for (int kind = 0; kind < KIND_COUNT; kind++) {
        sync_plan plans[3];
        fixture fx;
        build(&fx, kind);
        for (int split = 0; split < 3; split++) {
            sync_options o = test_options((sync_split)split);
            assert_int_equal(sync_plan_solve(&fx.sys, &o, &plans[split], NULL), SYNC_OK);
        }
        for (int k = 1; k < 40; k++) {
            double t = plans[0].t_s * (k + 0.37) / 41.0, h = 1e-6 * plans[0].t_s;
            double q = load(&fx.sys.control, t) - load(&fx.sys.vehicle, t) - load(&fx.sys.drag, t);
            for (int split = 0; split < 3; split++) {
                double dq =
                    (momentum(&plans[split], t + h) - momentum(&plans[split], t - h)) / (2 * h);
                assert_close_abs(dq, q, 1e-6, 10.0);
            }
        }
        assert_true(plans[0].t_s == plans[1].t_s && plans[1].t_s == plans[2].t_s);
        assert_close(plans[1].comfort_max, plans[0].comfort_max, 1e-12);
    }
}

static void constant_split_has_the_least_rms_and_peak(void **state) {
    (void)state;
    for (int kind = 0; kind < KIND_COUNT; kind++) {
        fixture fx;
        build(&fx, kind);
        sync_plan c, u, g;
        sync_options o = test_options(SYNC_SPLIT_CONSTANT);
        assert_int_equal(sync_plan_solve(&fx.sys, &o, &c, NULL), SYNC_OK);
        o.split = SYNC_SPLIT_UNIFORM;
        assert_int_equal(sync_plan_solve(&fx.sys, &o, &u, NULL), SYNC_OK);
        o.split = SYNC_SPLIT_GEAR_STEADY;
        assert_int_equal(sync_plan_solve(&fx.sys, &o, &g, NULL), SYNC_OK);
        /* every split has the same means (eqs. 15-16), so the constant one has the least RMS */
        assert_close(u.torque_sr.mean, c.torque_sr.mean, 1e-11);
        assert_close(g.torque_rg.mean, c.torque_rg.mean, 1e-11);
        assert_true(c.torque_sr.rms <= u.torque_sr.rms * (1 + 1e-12));
        assert_true(c.torque_sr.rms <= g.torque_sr.rms * (1 + 1e-12));
        assert_true(c.torque_rg.rms <= u.torque_rg.rms * (1 + 1e-12));
        assert_true(c.torque_rg.rms <= g.torque_rg.rms * (1 + 1e-12));
        double cpk = fmax(fabs(c.torque_sr.min), fabs(c.torque_sr.max));
        assert_true(cpk <= fmax(fabs(u.torque_sr.min), fabs(u.torque_sr.max)) * (1 + 1e-9));
    }
}

/* Statistics against a dense scan and Simpson, independently of the branch and bound. */
static double torque_sq(void *ctx, double t) {
    double m = sync_plan_value(ctx, SYNC_Q_TORQUE_SR, t);
    return m * m;
}

static double power_sr(void *ctx, double t) {
    return sync_plan_value(ctx, SYNC_Q_TORQUE_SR, t) * sync_plan_value(ctx, SYNC_Q_SLIP_SR, t);
}

static void statistics_match_a_dense_scan(void **state) {
    (void)state;
    for (int kind = 0; kind < KIND_COUNT; kind++) {
        for (int split = 0; split < 3; split++) {
            fixture fx;
            build(&fx, kind);
            sync_options o = test_options((sync_split)split);
            sync_plan p;
            assert_int_equal(sync_plan_solve(&fx.sys, &o, &p, NULL), SYNC_OK);
            double mn = INFINITY, mx = -INFINITY, qmax = 0.0, pmax = 0.0;
            const int n = 200000;
            /* the scan visits every table knot too: piecewise-linear loads peak there */
            double knots[9] = {0};
            int nk = 0;
            for (int i = 0; i < 5 && kind == KIND_TABLE; i++) {
                knots[nk++] = fx.tt[i];
            }
            for (int i = 0; i < 4 && kind == KIND_TABLE; i++) {
                knots[nk++] = fx.ft[i];
            }
            for (int i = 0; i < 3 && kind == KIND_MIXED; i++) {
                knots[nk++] = fx.tt[i];
            }
            for (int k = 0; k <= n + nk; k++) {
                double t = k <= n ? p.t_s * k / n : fmin(knots[k - n - 1], p.t_s);
                double m = sync_plan_value(&p, SYNC_Q_TORQUE_SR, t);
                mn = fmin(mn, m);
                mx = fmax(mx, m);
                qmax = fmax(qmax, fabs(sync_plan_value(&p, SYNC_Q_COMFORT, t)));
                pmax = fmax(pmax, fabs(power_sr(&p, t)));
            }
            /* the scan can only fall short of the true extremes */
            assert_true(p.torque_sr.max >= mx - 1e-9 * fabs(mx));
            assert_true(p.torque_sr.min <= mn + 1e-9 * fabs(mn));
            assert_close_abs(p.torque_sr.max, mx, 1e-6, 1.0);
            assert_close_abs(p.torque_sr.min, mn, 1e-6, 1.0);
            assert_close(p.comfort_max, qmax, 1e-6);
            assert_close(p.peak_power_sr, pmax, 1e-6);
            double rms = sqrt(test_integrate(torque_sq, &p, 0, p.t_s, 1e-14) / p.t_s);
            assert_close(p.torque_sr.rms, rms, 1e-10);
            double work = test_integrate(power_sr, &p, 0, p.t_s, 1e-14);
            assert_close_abs(p.work_sr, work, 1e-10, 1e-3);
        }
    }
}

/* The check integrates only the loads' values: it confirms a right plan to its tolerance and
 * exposes a t_s one part in 10^6 off, or a split's torque off by 0.1 % of the control load. */
static void the_check_confirms_right_plans_and_exposes_wrong_ones(void **state) {
    (void)state;
    for (int kind = 0; kind < KIND_COUNT; kind++) {
        for (int split = 0; split < 3; split++) {
            fixture fx;
            build(&fx, kind);
            sync_options o = test_options((sync_split)split);
            sync_plan p;
            assert_int_equal(sync_plan_solve(&fx.sys, &o, &p, NULL), SYNC_OK);
            double speeds[3], rw = p.speed_final;
            assert_true(sync_ode_check(&p, speeds));
            for (int i = 0; i < 3; i++) {
                assert_close(speeds[i], rw, 1e-10);
            }
            sync_plan late = p, skewed = p;
            late.t_s *= 1.0 + 1e-6;
            skewed.m_s.c0 += 0.06; /* 0.1 % of the 60 N*m control load */
            const sync_plan *wrong[2] = {&late, &skewed};
            for (int w = 0; w < 2; w++) {
                assert_true(sync_ode_check(wrong[w], speeds));
                double worst = 0.0;
                for (int i = 0; i < 3; i++) {
                    worst = fmax(worst, fabs(speeds[i] - rw) / rw);
                }
                if (!(worst > 1e-8)) {
                    print_error("%s split %d wrong plan %d: residual %g\n", kind_name(kind), split,
                                w, worst);
                    fail();
                }
            }
        }
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_split_satisfies_eqs14_to_16),
        cmocka_unit_test(comfort_load_does_not_depend_on_the_split),
        cmocka_unit_test(constant_split_has_the_least_rms_and_peak),
        cmocka_unit_test(statistics_match_a_dense_scan),
        cmocka_unit_test(the_check_confirms_right_plans_and_exposes_wrong_ones),
    };
    return cmocka_run_group_tests_name("identities", tests, NULL, NULL);
}
