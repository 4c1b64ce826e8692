/* test_design.c - shift force and cones to torque, cone heat, pressure and blocking, checked
 * against a direct force balance, the 1/2 J dw^2 limit, a textbook cone clutch and central
 * differences. */
#include "helpers.h"

#include "../../api/api.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A plan request: the contract's synchronizer with vehicle v, drag d and this actuation. */
static void request(char *out, size_t cap, double v, double d, const char *actuation,
                    const char *extra) {
    snprintf(out, cap,
             "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":100,"
             "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":%.17g,\"drag\":%.17g},"
             "\"actuation\":%s,\"samples\":0%s}",
             v, d, actuation, extra ? extra : "");
}

#define CONES(n, mu, alpha, width)                                                                 \
    "\"cones\":{\"count\":" #n ",\"mean_radius\":0.04,\"half_angle\":" #alpha ",\"friction\":" #mu \
    ",\"width\":" #width "}"

static void control_torque_is_n_mu_f_r_over_sin_alpha(void **state) {
    (void)state;
    char body[1024];
    const double n = 3, mu = 0.1, rm = 0.04, alpha = 0.1134, f = 400, ratio = 1.8, eta = 0.9;
    request(body, sizeof body, 5, 1,
            "{\"shift_force\":400,\"linkage\":{\"ratio\":1.8,\"efficiency\":0.9}," CONES(
                3, 0.1, 0.1134, 0.008) "}",
            NULL);
    int st;
    cJSON *d = test_ask(API_PLAN, body, &st);
    assert_int_equal(st, 200);
    double mf = n * mu * (f * ratio * eta) * rm / sin(alpha);
    assert_close(test_num(d, "actuation.control.torque_per_newton"), n * mu * rm / sin(alpha),
                 1e-15);
    assert_close(test_num(d, "actuation.control.mean"), mf, 1e-14);
    assert_close(test_num(d, "actuation.control.max"), mf, 1e-14);
    /* and t_s is eq. (20) with that control */
    assert_close(test_num(d, "t_s"), 100.0 * (0.05 * 0.5 + 0.001 * 0.3) / (mf - 6.0), 1e-14);
    cJSON_Delete(d);
}

/*
 * The index torque by a direct force balance on the sleeve at the chamfer, solved as a linear
 * system: the face runs along d = (cos b, sin b) in (axial, tangential) coordinates, its normal
 * on the ring is nu = (sin b, -cos b); at the verge of sliding the ring gets N nu + mu_b N d. The
 * sleeve's axial balance F = N (nu_x + mu_b d_x) and its tangential support S = -N (nu_y + mu_b
 * d_y) are two equations in N and S; S R_b is the index torque.
 */
static double index_torque_by_force_balance(double f, double beta, double mu, double rb) {
    double dx = cos(beta), dy = sin(beta), nx = sin(beta), ny = -cos(beta);
    /* [a11 a12; a21 a22] [N; S] = [F; 0] */
    double a11 = nx + mu * dx, a12 = 0.0, a21 = ny + mu * dy, a22 = 1.0;
    double det = a11 * a22 - a12 * a21;
    double N = (f * a22 - a12 * 0.0) / det, S = (a11 * 0.0 - a21 * f) / det;
    (void)N;
    return S * rb;
}

static void index_torque_follows_a_direct_force_balance(void **state) {
    (void)state;
    const double betas[] = {0.3, 0.6, 1.0472, 1.3}, mus[] = {0.0, 0.05, 0.1, 0.3};
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            sync_actuation a = {.ratio = 1,
                                .efficiency = 1,
                                .cone_count = 1,
                                .mean_radius = 0.04,
                                .half_angle = 0.1134,
                                .friction = 0.1,
                                .has_blocker = true,
                                .chamfer_angle = betas[i],
                                .pitch_radius = 0.045,
                                .blocker_friction = mus[j]};
            double want = index_torque_by_force_balance(1.0, betas[i], mus[j], 0.045);
            assert_close_abs(sync_index_torque_per_newton(&a), want, 1e-13, 1e-15);
        }
    }
    /* through the API: T_i for 400 N, and S = M_F / T_i */
    char body[1024];
    request(body, sizeof body, 5, 1,
            "{\"shift_force\":400," CONES(1, 0.1, 0.1134,
                                          0.008) ",\"blocker\":{\"chamfer_angle\":"
                                                 "1.0472,\"pitch_radius\":0.045,\"friction\":0.1}}",
            NULL);
    int st;
    cJSON *d = test_ask(API_PLAN, body, &st);
    double ti = index_torque_by_force_balance(400.0, 1.0472, 0.1, 0.045);
    assert_close(test_num(d, "actuation.blocking.index_torque.mean"), ti, 1e-13);
    assert_close(test_num(d, "actuation.blocking.index_torque.max"), ti, 1e-13);
    assert_close(test_num(d, "actuation.blocking.safety_min"), 0.1 * 400 * 0.04 / sin(0.1134) / ti,
                 1e-13);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItem(
        cJSON_GetObjectItem(cJSON_GetObjectItem(d, "actuation"), "blocking"), "blocks")));
    cJSON_Delete(d);
}

/* With constant loads, no vehicle, drag or ring inertia to speak of, the cone turns the sleeve's
 * kinetic energy of slip into heat: W_c = 1/2 J_v ((r - 1) omega)^2, and the per-area figures
 * follow from the area n 2 pi R_m b. More cones: more torque, less time, the same heat. */
static void cone_heat_is_half_j_dw2_and_scales_with_cones(void **state) {
    (void)state;
    const double jv = 0.05, dw = 0.5 * 100.0;
    double w1 = 0, t1 = 0, epa1 = 0, p1 = 0;
    for (int n = 1; n <= 3; n += 2) {
        char cones[256], act[512], body[1024];
        snprintf(cones, sizeof cones,
                 "\"cones\":{\"count\":%d,\"mean_radius\":0.04,\"half_angle\":0.1134,"
                 "\"friction\":0.1,\"width\":0.008}",
                 n);
        snprintf(act, sizeof act, "{\"shift_force\":400,%s}", cones);
        snprintf(body, sizeof body,
                 "{\"inertia\":{\"sleeve\":0.05,\"ring\":1e-12,\"gear\":0.01},\"speed\":{"
                 "\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":0,"
                 "\"drag\":0},\"actuation\":%s,\"samples\":0}",
                 act);
        int st;
        cJSON *d = test_ask(API_PLAN, body, &st);
        assert_int_equal(st, 200);
        double w = test_num(d, "actuation.thermal.friction_work");
        assert_close(w, 0.5 * jv * dw * dw, 1e-9);
        double area = n * 2 * M_PI * 0.04 * 0.008;
        assert_close(test_num(d, "actuation.thermal.area"), area, 1e-15);
        assert_close(test_num(d, "actuation.thermal.energy_per_area"), w / area, 1e-15);
        double t_s = test_num(d, "t_s");
        assert_close(test_num(d, "actuation.thermal.power_per_area_mean"), w / (area * t_s), 1e-14);
        /* the slip falls linearly: the power M_F (w_g - w_s) peaks at t = 0 */
        double mf = n * 0.1 * 400 * 0.04 / sin(0.1134);
        assert_close(test_num(d, "actuation.thermal.power_per_area_peak"), mf * dw / area, 1e-9);
        assert_close_abs(test_num(d, "actuation.thermal.peak_time"), 0.0, 0, 1e-12);
        double p = 400 / (sin(0.1134) * 2 * M_PI * 0.04 * 0.008);
        assert_close(test_num(d, "actuation.thermal.pressure.max"), p, 1e-14);
        if (n == 1) {
            w1 = w, t1 = t_s, epa1 = w / area, p1 = p;
        } else {
            assert_close(w, w1, 1e-9);              /* the same heat */
            assert_close(t_s, t1 / 3, 1e-9);        /* three times the torque */
            assert_close(w / area, epa1 / 3, 1e-9); /* on three times the area */
            assert_close(p, p1, 1e-15);             /* each cone sees the same force */
        }
        cJSON_Delete(d);
    }
}

/* A textbook cone clutch: a 9.375 kg*m^2 rotor from rest to 1440 rpm in 40 s by one cone
 * (alpha 12.5 deg, mu 0.2, mean radius 84.093 mm, axial force 454.83 N) needs 35.343 N*m and
 * turns 1/2 J w^2 = 106.59 kJ into heat. The rotor is the sleeve, from (almost) rest. */
static void a_textbook_cone_clutch(void **state) {
    (void)state;
    double w_end = 1440.0 * 2.0 * M_PI / 60.0, w0 = 1e-3, r = w_end / w0;
    char body[1024];
    snprintf(
        body, sizeof body,
        "{\"inertia\":{\"sleeve\":9.375,\"ring\":1e-9,\"gear\":1},\"speed\":{\"omega\":%.17g,"
        "\"ring_ratio\":1,\"gear_step\":%.17g},\"loads\":{\"vehicle\":0,\"drag\":0},"
        "\"actuation\":{\"shift_force\":454.83,\"cones\":{\"count\":1,\"mean_radius\":0.084093,"
        "\"half_angle\":%.17g,\"friction\":0.2}},\"samples\":0}",
        w0, r, 12.5 * M_PI / 180.0);
    int st;
    cJSON *d = test_ask(API_PLAN, body, &st);
    assert_int_equal(st, 200);
    /* the book gives five significant figures: agreement to half a unit in the last */
    assert_close(test_num(d, "actuation.control.mean"), 35.343, 0.5e-3 / 35.343);
    assert_close(test_num(d, "actuation.thermal.friction_work"), 106.59e3, 0.005e3 / 106.59e3);
    assert_close(test_num(d, "t_s"), 40.0, 0.5e-3 / 40.0);
    cJSON_Delete(d);
}

/* Inertias given as components reflected to the axis: sum J_k ratio_k^2, reported, and the plan
 * is the one of the summed inertia. */
static void reflected_inertia_is_the_sum_of_j_r2(void **state) {
    (void)state;
#define PLAIN                                                                                      \
    "{\"inertia\":{\"sleeve\":%s,\"ring\":0.001,\"gear\":%s},\"speed\":{\"omega\":100,"            \
    "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60},"   \
    "\"samples\":0}"
    char a[1024], b[1024];
    snprintf(a, sizeof a, PLAIN,
             "[{\"inertia\":0.002,\"ratio\":3.5},{\"inertia\":0.0135},{\"inertia\":0.001,"
             "\"ratio\":0.5}]",
             "[{\"inertia\":0.004,\"ratio\":1.5}]");
    double js = 0.002 * 3.5 * 3.5 + 0.0135 + 0.001 * 0.25, jd = 0.004 * 2.25;
    char n1[32], n2[32];
    snprintf(n1, sizeof n1, "%.17g", js);
    snprintf(n2, sizeof n2, "%.17g", jd);
    snprintf(b, sizeof b, PLAIN, n1, n2);
    int st;
    cJSON *da = test_ask(API_PLAN, a, &st), *db = test_ask(API_PLAN, b, &st);
    assert_close(test_num(da, "reflected_inertia.sleeve"), js, 1e-15);
    assert_close(test_num(da, "reflected_inertia.gear"), jd, 1e-15);
    assert_close(test_num(da, "reflected_inertia.ring"), 0.001, 0);
    assert_close(test_num(da, "t_s"), test_num(db, "t_s"), 1e-15);
    assert_null(cJSON_GetObjectItem(db, "reflected_inertia")); /* only when components were given */
    cJSON_Delete(da);
    cJSON_Delete(db);
}

/* ---- gradients against central differences ----------------------------------------------- */

/* A request with every actuation member given, from 12 numbers, so that each can be nudged. */
static const char *const grad_names[] = {
    "/actuation/cones/friction",          "/actuation/cones/half_angle",
    "/actuation/cones/mean_radius",       "/actuation/linkage/ratio",
    "/actuation/linkage/efficiency",      "/actuation/shift_force/0",
    "/actuation/shift_force/1/amplitude", "/actuation/shift_force/1/angular_frequency",
    "/actuation/shift_force/1/phase",     "/actuation/shift_force/2/value/1",
    "/inertia/sleeve/0/inertia",          "/inertia/sleeve/0/ratio"};

static void grad_request(char *out, size_t cap, const double *p) {
    snprintf(
        out, cap,
        "{\"inertia\":{\"sleeve\":[{\"inertia\":%.17g,\"ratio\":%.17g},{\"inertia\":0.02}],"
        "\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":100,\"ring_ratio\":1.2,"
        "\"gear_step\":1.5},\"loads\":{\"vehicle\":5,\"drag\":1},\"actuation\":{"
        "\"shift_force\":[%.17g,{\"type\":\"harmonic\",\"amplitude\":%.17g,"
        "\"angular_frequency\":%.17g,\"phase\":%.17g},{\"type\":\"table\",\"t\":[0,0.5],"
        "\"value\":[0,%.17g]}],\"linkage\":{\"ratio\":%.17g,\"efficiency\":%.17g},"
        "\"cones\":{\"count\":2,\"mean_radius\":%.17g,\"half_angle\":%.17g,\"friction\":%.17g}},"
        "\"samples\":0,\"gradient\":true}",
        p[10], p[11], p[5], p[6], p[7], p[8], p[9], p[3], p[4], p[2], p[1], p[0]);
}

static void actuation_gradient_matches_central_differences(void **state) {
    (void)state;
    const double p0[12] = {0.1, 0.12, 0.04, 1.2, 0.9, 300, 40, 120, 0.4, 200, 0.003, 2.5};
    char body[2048];
    grad_request(body, sizeof body, p0);
    int st;
    cJSON *d = test_ask(API_PLAN, body, &st);
    assert_int_equal(st, 200);
    const cJSON *g = cJSON_GetObjectItem(d, "gradient");
    for (int i = 0; i < 12; i++) {
        const cJSON *gi = cJSON_GetObjectItemCaseSensitive(g, grad_names[i]);
        if (!cJSON_IsNumber(gi)) {
            print_error("no gradient for %s\n", grad_names[i]);
            fail();
        }
        double p[12], h = 1e-6 * fabs(p0[i]);
        memcpy(p, p0, sizeof p);
        p[i] = p0[i] + h;
        grad_request(body, sizeof body, p);
        cJSON *up = test_ask(API_PLAN, body, &st);
        p[i] = p0[i] - h;
        grad_request(body, sizeof body, p);
        cJSON *down = test_ask(API_PLAN, body, &st);
        double fd = (test_num(up, "t_s") - test_num(down, "t_s")) / (2 * h);
        assert_close_abs(gi->valuedouble, fd, 1e-5, 1e-9);
        cJSON_Delete(up);
        cJSON_Delete(down);
    }
    cJSON_Delete(d);
}

/* ---- validation and warnings -------------------------------------------------------------- */

static void every_bad_actuation_member_has_its_pointer(void **state) {
    (void)state;
    const struct {
        const char *actuation, *pointer;
    } cases[] = {
        {"{\"shift_force\":400," CONES(0, 0.1, 0.1134, 0.008) "}", "/actuation/cones/count"},
        {"{\"shift_force\":400," CONES(7, 0.1, 0.1134, 0.008) "}", "/actuation/cones/count"},
        {"{\"shift_force\":400," CONES(1.5, 0.1, 0.1134, 0.008) "}", "/actuation/cones/count"},
        {"{\"shift_force\":400," CONES(1, 0.1, 1.5707963267948966, 0.008) "}",
         "/actuation/cones/half_angle"},
        {"{\"shift_force\":400," CONES(1, 0.1, 0, 0.008) "}", "/actuation/cones/half_angle"},
        {"{\"shift_force\":400," CONES(1, 0, 0.1134, 0.008) "}", "/actuation/cones/friction"},
        {"{\"shift_force\":400," CONES(1, 0.1, 0.1134, -0.008) "}", "/actuation/cones/width"},
        {"{\"shift_force\":400,\"linkage\":{\"efficiency\":1.2}," CONES(1, 0.1, 0.1134, 0.008) "}",
         "/actuation/linkage/efficiency"},
        {"{\"shift_force\":400,\"linkage\":{\"ratio\":0}," CONES(1, 0.1, 0.1134, 0.008) "}",
         "/actuation/linkage/ratio"},
        {"{\"shift_force\":400," CONES(1, 0.1, 0.1134,
                                       0.008) ",\"blocker\":{\"chamfer_angle\":0,"
                                              "\"pitch_radius\":0.045,\"friction\":0.1}}",
         "/actuation/blocker/chamfer_angle"},
        {"{\"shift_force\":400," CONES(1, 0.1, 0.1134,
                                       0.008) ",\"blocker\":{\"chamfer_angle\":1,"
                                              "\"pitch_radius\":0.045,\"friction\":-0.1}}",
         "/actuation/blocker/friction"},
        {"{\"shift_force\":400," CONES(1, 0.1, 0.1134, 0.008) ",\"blocker\":{\"chamfer_angle\":1,"
                                                              "\"friction\":0.1}}",
         "/actuation/blocker/pitch_radius"},
        {"{\"shift_force\":400," CONES(1, 0.1, 0.1134, 0.008) ",\"limits\":{\"pressure\":0}}",
         "/actuation/limits/pressure"},
        {"{\"shift_force\":400," CONES(1, 0.1, 0.1134, 0.008) ",\"limits\":{\"heat\":1}}",
         "/actuation/limits/heat"},
        {"{\"shift_force\":[{\"type\":\"harmonic\",\"amplitude\":1,\"angular_frequency\":-2}]"
         "," CONES(1, 0.1, 0.1134, 0.008) "}",
         "/actuation/shift_force/0/angular_frequency"},
        {"{" CONES(1, 0.1, 0.1134, 0.008) "}", "/actuation/shift_force"},
        {"{\"shift_force\":400}", "/actuation/cones"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char body[1024];
        request(body, sizeof body, 5, 1, cases[i].actuation, NULL);
        test_expect_problem(API_PLAN, body, cases[i].pointer, i);
    }
    /* both the control and the actuation: a problem on each */
    int st;
    cJSON *d =
        test_ask(API_PLAN,
                 "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{"
                 "\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":5,"
                 "\"drag\":1,\"control\":60},\"actuation\":{\"shift_force\":400," CONES(
                     1, 0.1, 0.1134, 0.008) "}}",
                 &st);
    assert_int_equal(st, 422);
    char *text = cJSON_PrintUnformatted(d);
    assert_non_null(strstr(text, "\"pointer\":\"/loads/control\""));
    assert_non_null(strstr(text, "\"pointer\":\"/actuation\""));
    cJSON_free(text);
    cJSON_Delete(d);
}

static void blocking_and_limits_warn_where_actionable(void **state) {
    (void)state;
    char body[1024];
    int st;
    /* a steep chamfer and little cone friction: the ring indexes before synchronization */
    request(body, sizeof body, 5, 1,
            "{\"shift_force\":400," CONES(1, 0.05, 0.1134,
                                          0.008) ",\"blocker\":{\"chamfer_angle\":"
                                                 "0.5,\"pitch_radius\":0.045,\"friction\":0.1}}",
            NULL);
    cJSON *d = test_ask(API_PLAN, body, &st);
    assert_true(test_num(d, "actuation.blocking.safety_min") < 1.0);
    assert_true(cJSON_IsFalse(cJSON_GetObjectItem(
        cJSON_GetObjectItem(cJSON_GetObjectItem(d, "actuation"), "blocking"), "blocks")));
    assert_true(test_has_warning(d, "blocker_indexes_early"));
    cJSON_Delete(d);
    /* mu_b tan(beta) >= 1: self-locking, no safety to speak of */
    request(body, sizeof body, 5, 1,
            "{\"shift_force\":400," CONES(1, 0.1, 0.1134,
                                          0.008) ",\"blocker\":{\"chamfer_angle\":"
                                                 "1.5,\"pitch_radius\":0.045,\"friction\":0.2}}",
            NULL);
    d = test_ask(API_PLAN, body, &st);
    assert_true(test_has_warning(d, "chamfer_self_locking"));
    assert_true(cJSON_IsNull(cJSON_GetObjectItem(
        cJSON_GetObjectItem(cJSON_GetObjectItem(d, "actuation"), "blocking"), "safety_min")));
    cJSON_Delete(d);
    /* an energy limit below the heat: over_limit names energy_per_area, and only it */
    request(body, sizeof body, 5, 1,
            "{\"shift_force\":400," CONES(1, 0.1, 0.1134, 0.008) ",\"limits\":{\"energy_per_area\":"
                                                                 "1000,\"pressure\":1e9}}",
            NULL);
    d = test_ask(API_PLAN, body, &st);
    assert_true(test_has_warning(d, "over_limit"));
    const cJSON *wl = cJSON_GetObjectItem(
        cJSON_GetObjectItem(cJSON_GetObjectItem(d, "actuation"), "thermal"), "within_limits");
    assert_true(cJSON_IsFalse(cJSON_GetObjectItem(wl, "energy_per_area")));
    assert_true(cJSON_IsTrue(cJSON_GetObjectItem(wl, "pressure")));
    assert_null(cJSON_GetObjectItem(wl, "power_per_area"));
    cJSON_Delete(d);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(control_torque_is_n_mu_f_r_over_sin_alpha),
        cmocka_unit_test(index_torque_follows_a_direct_force_balance),
        cmocka_unit_test(cone_heat_is_half_j_dw2_and_scales_with_cones),
        cmocka_unit_test(a_textbook_cone_clutch),
        cmocka_unit_test(reflected_inertia_is_the_sum_of_j_r2),
        cmocka_unit_test(actuation_gradient_matches_central_differences),
        cmocka_unit_test(every_bad_actuation_member_has_its_pointer),
        cmocka_unit_test(blocking_and_limits_warn_where_actionable),
    };
    return cmocka_run_group_tests_name("design", tests, NULL, NULL);
}
