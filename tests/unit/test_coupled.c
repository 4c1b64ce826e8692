/* test_coupled.c - the coupled model against its closed forms, the kernel's stated error, central
 * differences, and the paper's model's three fixes (negative heat, negative force). */
#include "helpers.h"

#include "../../core/sync_coupled_ode.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A coupled model over its own storage: the contract's synchronizer, one cone of the design
 * examples, a constant friction law and (optionally) a thermal model. */
typedef struct {
    sync_term vt, dt, ft;
    double fcum[8], ftt[4], ftv[4];
    sync_system sys;
    sync_actuation act;
    sync_profile force;
    sync_friction fr;
    sync_thermal th;
    sync_coupled m;
} fixture;

static void fixture_init(fixture *f, double vehicle, double drag, double force, double mu,
                         bool thermal) {
    memset(f, 0, sizeof *f);
    f->vt = test_constant(vehicle);
    f->dt = test_constant(drag);
    f->ft = test_constant(force);
    f->sys =
        test_system((sync_profile){&f->vt, 1}, (sync_profile){&f->dt, 1}, (sync_profile){NULL, 0});
    f->act = (sync_actuation){.ratio = 1.0,
                              .efficiency = 1.0,
                              .cone_count = 1,
                              .mean_radius = 0.04,
                              .half_angle = 0.1134,
                              .friction = mu,
                              .has_width = true,
                              .width = 0.008};
    f->force = (sync_profile){&f->ft, 1};
    f->fr = (sync_friction){.law = SYNC_FRICTION_CONSTANT, .mu = mu, .mu_static = mu};
    f->th = (sync_thermal){.oil_temperature = 80.0,
                           .initial_temperature = 80.0,
                           .ring_mass = 0.06,
                           .ring_specific_heat = 380.0,
                           .ring_effusivity = 18850.0,
                           .has_share = true,
                           .share = 0.6};
    f->m = (sync_coupled){&f->sys, &f->act, &f->force, &f->fr, thermal ? &f->th : NULL, NULL};
}

static double j1_of(const fixture *f) {
    return f->sys.inertia_sleeve + f->sys.inertia_ring;
}

static double cone_torque(const fixture *f, double force) {
    return f->act.cone_count * f->fr.mu * force * f->act.mean_radius / sin(f->act.half_angle);
}

/* |actual - expected| within rel |expected| + abs: the kernel's and the integrator's shares. */
static void assert_within(double actual, double expected, double rel, double abs,
                          const char *what) {
    if (!(fabs(actual - expected) <= rel * fabs(expected) + abs)) {
        fail_msg("%s: %.12g, expected %.12g (allowed %.3g)", what, actual, expected,
                 rel * fabs(expected) + abs);
    }
}

static sync_coupled_plan solve_ok(fixture *f, size_t samples, double *rows) {
    sync_coupled_options o = {.horizon = 60.0, .samples = samples, .trajectory = rows};
    sync_coupled_plan p;
    assert_int_equal(sync_coupled_solve(&f->m, &o, &p, NULL), SYNC_OK);
    return p;
}

/* Constant mu and loads: M_c constant, the slip falls linearly. */
static void constant_mu_and_loads_give_the_closed_form_t_s_and_heat(void **state) {
    (void)state;
    const double loads[][2] = {{5.0, 1.0}, {0.0, 0.0}, {-3.0, 2.5}, {12.0, 0.0}};
    for (size_t k = 0; k < sizeof loads / sizeof loads[0]; k++) {
        fixture f;
        fixture_init(&f, loads[k][0], loads[k][1], 400.0, 0.1, k % 2 == 0);
        sync_coupled_plan p = solve_ok(&f, 0, NULL);
        double j1 = j1_of(&f), j3 = f.sys.inertia_gear, mc = cone_torque(&f, 400.0);
        double dw0 = (f.sys.gear_step - 1.0) * f.sys.omega;
        double t_s = dw0 / (mc * (1.0 / j1 + 1.0 / j3) - loads[k][0] / j1 + loads[k][1] / j3);
        assert_close(p.t_s, t_s, 1e-8);
        assert_close(p.work, mc * dw0 * t_s / 2.0, 1e-7);
        /* the final speed: momentum falls by the loads' impulse */
        double wf = (j1 * f.sys.omega + j3 * f.sys.gear_step * f.sys.omega -
                     (loads[k][0] + loads[k][1]) * t_s) /
                    (j1 + j3);
        assert_close(p.speed_final, wf, 1e-9);
        assert_close(p.cone_torque_mean, mc, 1e-8);
        assert_false(p.touch);
    }
}

/* With no loads the heat is the kinetic energy two free bodies lose, whatever mu(v) is. */
static void zero_loads_lose_half_j_eff_dw0_squared_for_any_friction_law(void **state) {
    (void)state;
    static const double speed[] = {0.0, 0.4, 1.1, 2.5, 6.0};
    static const double value[] = {0.14, 0.12, 0.11, 0.095, 0.08};
    for (int law = 0; law < 3; law++) {
        fixture f;
        fixture_init(&f, 0.0, 0.0, 400.0, 0.1, law == 2);
        if (law == 0) {
            f.fr = (sync_friction){.law = SYNC_FRICTION_STRIBECK,
                                   .mu_dynamic = 0.08,
                                   .mu_static = 0.13,
                                   .stribeck_speed = 0.7,
                                   .exponent = 1.6};
        } else {
            f.fr = (sync_friction){.law = SYNC_FRICTION_TABLE,
                                   .speed = speed,
                                   .n_speed = 5,
                                   .value = value,
                                   .n_value = 5};
        }
        sync_coupled_plan p = solve_ok(&f, 0, NULL);
        double j1 = j1_of(&f), j3 = f.sys.inertia_gear;
        double dw0 = (f.sys.gear_step - 1.0) * f.sys.omega;
        assert_close(p.work, 0.5 * j1 * j3 / (j1 + j3) * dw0 * dw0, 3e-7);
        if (!(p.momentum_residual < 1e-10 && p.energy_residual < 3e-7)) {
            fail_msg("law %d: momentum %.3g, energy %.3g", law, p.momentum_residual,
                     p.energy_residual);
        }
    }
}

/* A flux falling linearly to 0 at t_s (constant mu and force, no loads) gives the flash
 * 2 q0 sqrt(t/pi) (1 - 2t/(3 t_s)) / e_r, largest at t_s/2; with h = 0 the bulk rises by
 * gamma W / (m c). */
static void a_linearly_falling_flux_gives_its_flash_and_the_bulk_its_share(void **state) {
    (void)state;
    fixture f;
    fixture_init(&f, 0.0, 0.0, 400.0, 0.1, true);
    f.th.ring_mass = 1e9; /* the bulk stays: the surface's peak is the flash's, at t_s/2 */
    enum { N = 201 };
    static double rows[N * SYNC_COLUMNS];
    sync_coupled_plan p = solve_ok(&f, N, rows);
    double dw0 = (f.sys.gear_step - 1.0) * f.sys.omega, mc = cone_torque(&f, 400.0);
    double area = 2.0 * M_PI * 0.04 * 0.008, q0 = f.th.share * mc * dw0 / area;
    double worst = 0.0, peak_flash = 4.0 / 3.0 * q0 * sqrt(p.t_s / (2.0 * M_PI)) / 18850.0;
    for (size_t i = 1; i < N; i++) {
        const double *r = rows + i * SYNC_COLUMNS;
        double t = r[SYNC_COL_T];
        double flash = 2.0 * q0 * sqrt(t / M_PI) * (1.0 - 2.0 * t / (3.0 * p.t_s)) / 18850.0;
        worst = fmax(worst, fabs(r[SYNC_COL_SURFACE] - r[SYNC_COL_BULK] - flash));
    }
    /* the kernel's share, and the integrator's absolute tolerance on the flash's 25 states */
    assert_true(worst < 3.0 * SYNC_FLASH_KERNEL_ERROR * peak_flash + 1e-4); /* K */
    assert_within(p.surface_peak - 80.0, peak_flash, 3.0 * SYNC_FLASH_KERNEL_ERROR, 1e-4, "peak");
    assert_close(p.surface_peak_time, p.t_s / 2.0, 1e-3); /* a flat maximum: sqrt(tolerance) */
    /* and with a real ring and no cooling: the bulk takes gamma W / (m c) */
    fixture_init(&f, 5.0, 1.0, 400.0, 0.1, true);
    p = solve_ok(&f, 0, NULL);
    assert_close(p.bulk_end - 80.0, 0.6 * p.work / (0.06 * 380.0), 1e-8);
}

/* A constant flux q0 (a slip that hardly changes: huge inertias) gives 2 q0 sqrt(t/pi) / e_r:
 * the phase integrated from its state to a time, no lock-up. */
static void a_constant_flux_gives_two_q0_sqrt_t_over_pi_over_e(void **state) {
    (void)state;
    fixture f;
    fixture_init(&f, 0.0, 0.0, 400.0, 0.1, true);
    f.sys.inertia_sleeve = f.sys.inertia_gear = 1e12;
    f.th.ring_mass = 1e12;
    sync_coupled_state s0, s1;
    sync_coupled_initial_state(&f.m, 4.0, &s0);
    enum { N = 41 };
    static double rows[N * SYNC_COLUMNS];
    sync_phase_options po = {.stop_at_lock = true, .samples = N, .trajectory = rows};
    sync_phase_result r;
    assert_int_equal(sync_coupled_phase(&f.m, 0.0, &s0, 0.5, &po, &s1, &r), SYNC_OK);
    assert_int_equal(r.end, SYNC_PHASE_T_END);
    double dw0 = 50.0, q0 = 0.6 * cone_torque(&f, 400.0) * dw0 / (2.0 * M_PI * 0.04 * 0.008);
    for (size_t i = 1; i < N; i++) {
        const double *row = rows + i * SYNC_COLUMNS;
        double t = row[SYNC_COL_T], flash = 2.0 * q0 * sqrt(t / M_PI) / 18850.0;
        assert_within(row[SYNC_COL_SURFACE] - row[SYNC_COL_BULK], flash,
                      3.0 * SYNC_FLASH_KERNEL_ERROR, 1e-4, "flash");
    }
    double end = 2.0 * q0 * sqrt(0.5 / M_PI) / 18850.0;
    assert_within(sync_coupled_surface_temperature(&s1) - s1.bulk_temperature, end,
                  3.0 * SYNC_FLASH_KERNEL_ERROR, 1e-4, "flash at the end");
}

/* The kernel's stated error, checked on a grid ten times finer than its fit's, at three spans. */
static void the_flash_kernel_keeps_its_stated_error(void **state) {
    (void)state;
    const double spans[] = {1.0, 4.0, 0.05};
    for (size_t s = 0; s < 3; s++) {
        double rate[SYNC_FLASH_TERMS], weight[SYNC_FLASH_TERMS], worst = 0.0;
        sync_flash_kernel(spans[s], rate, weight);
        for (int i = 0; i <= 30000; i++) {
            double t = spans[s] * pow(10.0, -7.0 + 7.0 * i / 30000.0), step = 0.0;
            for (size_t j = 0; j < SYNC_FLASH_TERMS; j++) {
                step += weight[j] / rate[j] * -expm1(-rate[j] * t);
            }
            worst = fmax(worst, fabs(step / (2.0 * sqrt(t)) - 1.0));
        }
        assert_true(worst <= SYNC_FLASH_KERNEL_ERROR);
        assert_true(worst > 0.5 * SYNC_FLASH_KERNEL_ERROR); /* the bound is the fit's, not loose */
    }
}

/* Repeated shifts: the bulk carried over, cooled over the interval in closed form. */
static void repeated_shifts_carry_the_bulk_and_cool_it_between(void **state) {
    (void)state;
    fixture f;
    fixture_init(&f, 5.0, 1.0, 400.0, 0.1, true);
    sync_coupled_shift sh[6];
    sync_coupled_options o = {.horizon = 60.0, .repeat = 6, .interval = 0.0};
    sync_coupled_plan p;
    assert_int_equal(sync_coupled_solve(&f.m, &o, &p, sh), SYNC_OK);
    for (size_t k = 0; k < 6; k++) { /* no cooling: each shift adds gamma W / (m c) */
        assert_close(sh[k].bulk_start, 80.0 + 0.6 * (double)k * p.work / (0.06 * 380.0), 1e-8);
        assert_close(sh[k].t_s, p.t_s, 1e-9); /* mu does not depend on T here */
    }
    f.th.cooling_coefficient = 300.0;
    f.th.cooling_area = 0.004;
    o.interval = 2.0;
    assert_int_equal(sync_coupled_solve(&f.m, &o, &p, sh), SYNC_OK);
    double rate = 300.0 * 0.004 / (0.06 * 380.0);
    for (size_t k = 1; k < 6; k++) {
        assert_close(sh[k].bulk_start, 80.0 + (sh[k - 1].bulk_end - 80.0) * exp(-rate * 2.0),
                     1e-12);
        assert_true(sh[k].bulk_start > sh[k - 1].bulk_start);
    }
    assert_int_equal(p.shifts, 6);
    assert_true(p.surface_peak_all >= p.surface_peak);
}

/* After t_s the cone holds when (J_3 M_v - J_1 M_d)/(J_1 + J_3) is within its static capacity. */
static void the_hold_check_is_the_torque_that_keeps_one_speed(void **state) {
    (void)state;
    fixture f;
    fixture_init(&f, 5.0, 1.0, 400.0, 0.1, false);
    sync_coupled_plan p = solve_ok(&f, 0, NULL);
    double j1 = j1_of(&f), j3 = f.sys.inertia_gear;
    assert_close(p.hold_torque, (j3 * 5.0 - j1 * 1.0) / (j1 + j3), 1e-14);
    assert_close(p.hold_capacity, cone_torque(&f, 400.0), 1e-14);
    assert_true(p.holds);
    /* a static friction below the dynamic one (mu_s = 0.05, mu = 0.1) against a vehicle torque
     * whose share J_3 M_v / (J_1 + J_3) lies between the two capacities: it locks, then slips */
    fixture_init(&f, 60.0, 0.0, 400.0, 0.1, false);
    f.fr.mu_static = 0.05;
    p = solve_ok(&f, 0, NULL);
    assert_close(p.hold_torque, j3 * 60.0 / (j1 + j3), 1e-14);
    assert_close(p.hold_capacity, 0.5 * cone_torque(&f, 400.0), 1e-14);
    assert_false(p.holds);
    assert_true(p.warnings & SYNC_COUPLED_WARN_SLIPS_AFTER);
}

/* A force falling linearly to 0 exactly when the slip reaches 0 (no loads): the slip only
 * touches zero, which is a lock-up too. */
static void a_touch_of_zero_slip_is_a_lock_up(void **state) {
    (void)state;
    fixture f;
    fixture_init(&f, 0.0, 0.0, 0.0, 0.1, false);
    double big_t = 0.05, j1 = j1_of(&f), j3 = f.sys.inertia_gear, dw0 = 50.0;
    double per = f.act.cone_count * 0.1 * f.act.mean_radius / sin(f.act.half_angle);
    double f0 = 2.0 * dw0 / ((1.0 / j1 + 1.0 / j3) * per * big_t);
    const double coef[2] = {f0, -f0 / big_t};
    f.ft = test_polynomial(2, coef);
    sync_coupled_plan p = solve_ok(&f, 0, NULL);
    assert_close(p.t_s, big_t, 1e-4); /* a touch is located to sqrt(tolerance) */
    assert_true(p.warnings & SYNC_COUPLED_WARN_CONE_OPEN || p.t_s <= big_t);
}

/* dt_s/dp by forward sensitivities against central differences of whole solves. */
static void the_gradient_of_t_s_matches_central_differences(void **state) {
    (void)state;
    fixture f;
    fixture_init(&f, 5.0, 1.0, 400.0, 0.1, true);
    double ftt[3] = {0.0, 0.015, 1.0}, ftv[3] = {0.0, 450.0, 450.0}, cum[6];
    f.ft = test_table(3, ftt, ftv, cum);
    f.fr = (sync_friction){.law = SYNC_FRICTION_STRIBECK,
                           .mu_dynamic = 0.09,
                           .mu_static = 0.12,
                           .stribeck_speed = 0.8,
                           .exponent = 1.7,
                           .has_temperature_factor = true,
                           .temperature_coefficient = -2e-3,
                           .reference_temperature = 60.0};
    f.th.ring_effusivity = 4000.0; /* a hot lining: the temperature matters */
    f.th.has_share = false;
    f.th.gear_effusivity = 13000.0;
    f.th.cooling_coefficient = 200.0;
    f.th.cooling_area = 0.003;
    double *params[] = {&f.sys.inertia_sleeve,
                        &f.sys.inertia_gear,
                        &f.sys.omega,
                        &f.sys.gear_step,
                        &f.vt.u.constant.value,
                        &f.dt.u.constant.value,
                        &f.act.mean_radius,
                        &f.act.half_angle,
                        &f.act.width,
                        &f.act.ratio,
                        &f.fr.mu_dynamic,
                        &f.fr.mu_static,
                        &f.fr.stribeck_speed,
                        &f.fr.exponent,
                        &f.fr.temperature_coefficient,
                        &f.fr.reference_temperature,
                        &f.th.oil_temperature,
                        &f.th.initial_temperature,
                        &f.th.ring_mass,
                        &f.th.ring_specific_heat,
                        &f.th.ring_effusivity,
                        &f.th.gear_effusivity,
                        &f.th.cooling_coefficient,
                        &f.th.cooling_area};
    size_t n = sizeof params / sizeof params[0];
    double g[sizeof params / sizeof params[0]], t0;
    assert_int_equal(sync_coupled_gradient(&f.m, 60.0, params, n, g), SYNC_OK);
    assert_int_equal(sync_coupled_time(&f.m, 60.0, &t0), SYNC_OK);
    for (size_t i = 0; i < n; i++) {
        double p0 = *params[i], h = 1e-3 * fmax(fabs(p0), 1e-3), tp, tm;
        *params[i] = p0 + h;
        assert_int_equal(sync_coupled_time(&f.m, 60.0, &tp), SYNC_OK);
        *params[i] = p0 - h;
        assert_int_equal(sync_coupled_time(&f.m, 60.0, &tm), SYNC_OK);
        *params[i] = p0;
        double fd = (tp - tm) / (2.0 * h);
        /* central differences err by O(h^2) and by the solves' own noise (about 4e-8 t_s: each
         * solve steps differently) over 2h; SciPy's tighter differences check the sensitivities
         * to 1e-5 (tests/scipy/coupled_check.py) */
        double tol = 2e-3 * fabs(fd) + 1e-7 * t0 / h;
        if (fabs(g[i] - fd) > tol) {
            fail_msg("parameter %zu: gradient %.9g, central difference %.9g", i, g[i], fd);
        }
    }
}

/* The core's validation names what the coupled model needs. */
static void a_law_that_depends_on_temperature_needs_a_thermal_model(void **state) {
    (void)state;
    fixture f;
    fixture_init(&f, 5.0, 1.0, 400.0, 0.1, false);
    f.fr.has_temperature_factor = true;
    f.fr.temperature_coefficient = -1e-3;
    f.fr.reference_temperature = 80.0;
    sync_issue is[4];
    assert_int_equal(sync_validate_coupled(&f.m, is, 4), 1);
    assert_int_equal(is[0].reason, SYNC_ERR_NEEDS_THERMAL);
    double t;
    assert_int_equal(sync_coupled_time(&f.m, 60.0, &t), SYNC_ERR_INVALID);
    f.m.thermal = &f.th;
    f.act.has_width = false;
    assert_int_equal(sync_validate_coupled(&f.m, is, 4), 1);
    assert_int_equal(is[0].reason, SYNC_ERR_NEEDS_WIDTH);
}

/* ---- The paper's model's fixes, through the API (the cases kept in tests/fuzz/regressions) -- */

static char *slurp(const char *path) {
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    static char buf[8192];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return buf;
}

static void the_uniform_split_s_reversing_slip_never_makes_heat_negative(void **state) {
    (void)state;
    int st;
    cJSON *d =
        test_ask(API_PLAN, slurp("tests/fuzz/regressions/design-negative-heat-uniform.json"), &st);
    assert_int_equal(st, 200);
    assert_true(test_num(d, "actuation.thermal.friction_work") > 0.0);
    assert_true(test_num(d, "actuation.thermal.energy_per_area") > 1000.0); /* its limit */
    const cJSON *w = cJSON_GetObjectItemCaseSensitive(d, "warnings"), *x;
    bool reverses = false, over = false;
    cJSON_ArrayForEach(x, w) {
        const char *code = cJSON_GetObjectItemCaseSensitive(x, "code")->valuestring;
        reverses |= strcmp(code, "slip_reverses") == 0;
        over |= strcmp(code, "over_limit") == 0;
    }
    assert_true(reverses && over);
    const cJSON *within = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(
            cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(d, "actuation"),
                                             "thermal"),
            "within_limits"),
        "energy_per_area");
    assert_true(cJSON_IsFalse(within));
    cJSON_Delete(d);
}

static void
a_negative_shift_force_is_refused_by_the_paper_s_model_and_opens_the_coupled_cone(void **state) {
    (void)state;
    const char *body = slurp("tests/fuzz/regressions/design-negative-shift-force.json");
    test_expect_problem(API_PLAN, body, "/actuation/shift_force", 0);
    /* the coupled model: the cone is open while the force is negative (here until about 18 ms) */
    cJSON *req = cJSON_Parse(body);
    cJSON_AddStringToObject(req, "dynamics", "coupled");
    cJSON *act = cJSON_GetObjectItemCaseSensitive(req, "actuation");
    cJSON_ReplaceItemInObjectCaseSensitive(
        act, "shift_force",
        cJSON_Parse("[{\"type\":\"table\",\"t\":[0,0.01,0.02],\"value\":[-100,-100,400]}]"));
    char *text = cJSON_PrintUnformatted(req);
    int st;
    cJSON *d = test_ask(API_PLAN, text, &st);
    assert_int_equal(st, 200);
    bool open = false;
    const cJSON *x;
    cJSON_ArrayForEach(x, cJSON_GetObjectItemCaseSensitive(d, "warnings")) {
        open |= strcmp(cJSON_GetObjectItemCaseSensitive(x, "code")->valuestring, "cone_open") == 0;
    }
    assert_true(open);
    const cJSON *tr = cJSON_GetObjectItemCaseSensitive(d, "trajectory");
    cJSON_ArrayForEach(x, cJSON_GetObjectItemCaseSensitive(
                              cJSON_GetObjectItemCaseSensitive(tr, "torque"), "ring_gear")) {
        assert_true(x->valuedouble >= 0.0); /* the cone never pulls */
    }
    cJSON_Delete(d);
    cJSON_free(text);
    cJSON_Delete(req);
}

/* The model's budget: asked within an integration (every SYNC_COUPLED_BUDGET_STEPS steps), so a
 * solve, a gradient and an inverse all end with SYNC_ERR_STOPPED once it says stop, and a budget
 * that never says stop changes nothing. */
typedef struct {
    int asked, stop_after;
} counting_budget;

static bool budget_says_stop(void *ctx) {
    counting_budget *b = ctx;
    return ++b->asked > b->stop_after;
}

static void a_budget_stops_the_integration_its_gradient_and_the_inverse(void **state) {
    (void)state;
    fixture f;
    fixture_init(&f, 5.0, 1.0, 400.0, 0.1, true);
    sync_coupled_options o = {.horizon = 60.0, .repeat = 50, .interval = 1.0};
    sync_coupled_shift sh[50];
    sync_coupled_plan free_run, p;
    assert_int_equal(sync_coupled_solve(&f.m, &o, &free_run, sh), SYNC_OK);
    assert_true(free_run.steps > 4 * SYNC_COUPLED_BUDGET_STEPS); /* asked several times */
    counting_budget never = {.stop_after = 1 << 30};
    sync_budget b = {.stop = budget_says_stop, .ctx = &never};
    f.m.budget = &b;
    assert_int_equal(sync_coupled_solve(&f.m, &o, &p, sh), SYNC_OK);
    assert_true(never.asked > 0);
    assert_true(p.t_s == free_run.t_s && p.steps == free_run.steps); /* the same integration */
    counting_budget soon = {.stop_after = 2};
    b.ctx = &soon;
    assert_int_equal(sync_coupled_solve(&f.m, &o, &p, sh), SYNC_ERR_STOPPED);
    assert_int_equal(soon.asked, 3);           /* no question after the one that said stop */
    soon = (counting_budget){.stop_after = 0}; /* the first shift alone: stop at the first ask */
    double *params[] = {&f.act.mean_radius};
    double g;
    assert_int_equal(sync_coupled_gradient(&f.m, 60.0, params, 1, &g), SYNC_ERR_STOPPED);
    soon = (counting_budget){.stop_after = 0};
    sync_inverse inv;
    assert_int_equal(sync_coupled_inverse(&f.m, 0.5 * free_run.t_s, 60.0, false, 0.0, &inv),
                     SYNC_ERR_STOPPED);
    assert_int_equal(soon.asked, 1); /* asked before the first solve */
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(constant_mu_and_loads_give_the_closed_form_t_s_and_heat),
        cmocka_unit_test(zero_loads_lose_half_j_eff_dw0_squared_for_any_friction_law),
        cmocka_unit_test(a_linearly_falling_flux_gives_its_flash_and_the_bulk_its_share),
        cmocka_unit_test(a_constant_flux_gives_two_q0_sqrt_t_over_pi_over_e),
        cmocka_unit_test(the_flash_kernel_keeps_its_stated_error),
        cmocka_unit_test(repeated_shifts_carry_the_bulk_and_cool_it_between),
        cmocka_unit_test(the_hold_check_is_the_torque_that_keeps_one_speed),
        cmocka_unit_test(a_touch_of_zero_slip_is_a_lock_up),
        cmocka_unit_test(the_gradient_of_t_s_matches_central_differences),
        cmocka_unit_test(a_law_that_depends_on_temperature_needs_a_thermal_model),
        cmocka_unit_test(the_uniform_split_s_reversing_slip_never_makes_heat_negative),
        cmocka_unit_test(
            a_negative_shift_force_is_refused_by_the_paper_s_model_and_opens_the_coupled_cone),
        cmocka_unit_test(a_budget_stops_the_integration_its_gradient_and_the_inverse),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
