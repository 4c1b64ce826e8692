/* test_shift.c - the whole shift against each phase's closed form, /v1/plan and its invariants. */
#include "helpers.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A shift request: the design synchronizer with these loads, force and shift members. */
static char *shift_request(const char *loads, const char *force, const char *shift_members) {
    static char body[8192];
    snprintf(body, sizeof body,
             "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},"
             "\"speed\":{\"omega\":100,\"ring_ratio\":1,\"gear_step\":1.5},\"loads\":%s,"
             "\"actuation\":{\"shift_force\":%s,\"linkage\":{\"ratio\":1.5,\"efficiency\":0.9},"
             "\"cones\":{\"count\":1,\"mean_radius\":0.04,\"half_angle\":0.1134,\"friction\":0.1,"
             "\"width\":0.008},\"blocker\":{\"chamfer_angle\":1.0472,\"pitch_radius\":0.045,"
             "\"friction\":0.1}},\"samples\":0,\"shift\":{\"mass\":1.5,\"cone_gap\":0.0012,"
             "\"blocker_gap\":0.0008,\"blocker_depth\":0.0007,\"travel\":0.009,%s}}",
             loads, force, shift_members);
    return body;
}

#define DOG(position)                                                                              \
    "\"dog\":{\"gap\":0.0015,\"chamfer_angle\":0.9,\"radius\":0.055,\"friction\":0.1,\"depth\":"   \
    "0.0005,\"teeth\":36,\"position\":" position "}"

static cJSON *shift(const char *body) {
    int st;
    cJSON *d = test_ask(API_SHIFT, body, &st);
    assert_int_equal(st, 200);
    return d;
}

static const cJSON *phase_of(const cJSON *d, int number) {
    const cJSON *p;
    cJSON_ArrayForEach(p, cJSON_GetObjectItem(d, "phases")) {
        if ((int)cJSON_GetObjectItem(p, "phase")->valuedouble == number) {
            return p;
        }
    }
    fail_msg("phase %d not reached", number);
    return NULL;
}

static double member(const cJSON *o, const char *k) {
    const cJSON *v = cJSON_GetObjectItem(o, k);
    assert_non_null(v);
    assert_true(cJSON_IsNumber(v));
    return v->valuedouble;
}

/* No detent, a constant force, no damping: x = F t^2 / (2 m), so the cone gap x_c closes at
 * sqrt(2 m x_c / F). */
static void cone_gap_closes_at_sqrt_2_m_xc_over_f(void **state) {
    (void)state;
    cJSON *d = shift(shift_request("{\"vehicle\":0,\"drag\":0}", "300", DOG("0.08")));
    double f = 300 * 1.5 * 0.9;
    assert_close(member(phase_of(d, 1), "end"), sqrt(2 * 1.5 * 0.0012 / f), 1e-9);
    assert_close(member(phase_of(d, 1), "speed_end"), sqrt(2 * f * 0.0012 / 1.5), 1e-9);
    cJSON_Delete(d);
}

/* The ball on the flank, k_s = 0: F_k tan(phi + atan mu) over the whole flank, the detent's peak;
 * mu (F_k) on the land. */
static void detent_peak_by_geometry(void **state) {
    (void)state;
    const double fk = 60, phi = 0.6, mu = 0.1, depth = 0.0005;
    sync_detent g = {.kind = SYNC_DETENT_GEOMETRY,
                     .preload = fk,
                     .flank_angle = phi,
                     .friction = mu,
                     .depth = depth,
                     .offset = 0.0002};
    double peak = fk * tan(phi + atan(mu));
    assert_close(sync_detent_peak(&g), peak, 1e-15);
    assert_close(sync_detent_force(&g, 0.0002 + 0.5 * depth / tan(phi)), peak, 1e-15);
    assert_close(sync_detent_force(&g, 0.0002 + 1.01 * depth / tan(phi)), mu * fk, 1e-15);
    assert_true(sync_detent_force(&g, 0.0001) == 0.0);
    /* with a spring rate the force rises along the flank to (F_k + k_s h) tan(phi + atan mu) */
    g.stiffness = 4e4;
    assert_close(sync_detent_max(&g, 0.0, 0.01, NULL), (fk + 4e4 * depth) * tan(phi + atan(mu)),
                 1e-14);
    /* and the shift feels it: the phase over the flank peaks at it */
    cJSON *d =
        shift(shift_request("{\"vehicle\":0,\"drag\":0.5}", "300",
                            "\"detent\":{\"type\":\"geometry\",\"preload\":60,"
                            "\"flank_angle\":0.6,\"friction\":0.1,\"depth\":0.0005},"
                            "\"presync\":{\"index_angle\":0.05,\"ring_angle\":0.05}," DOG("0.08")));
    assert_close(member(phase_of(d, 1), "peak_force"), peak, 1e-12);
    cJSON_Delete(d);
}

/* Simscape's parameterization: F_p sin(2 pi u / w), its crest at a quarter of the width. */
static void detent_by_peak_force_and_notch_width(void **state) {
    (void)state;
    sync_detent p = {.kind = SYNC_DETENT_PEAK, .peak_force = 50, .notch_width = 0.004};
    double at;
    assert_close(sync_detent_max(&p, 0.0, 0.01, &at), 50.0, 1e-15);
    assert_close(at, 0.001, 1e-15);
    assert_close(sync_detent_force(&p, 0.0005), 50.0 * sin(M_PI / 4), 1e-15);
    assert_true(sync_detent_force(&p, 0.0021) == 0.0);
    const double x[3] = {0.001, 0.002, 0.003}, f[3] = {10, 30, 5};
    sync_detent t = {.kind = SYNC_DETENT_TABLE, .x = x, .force = f, .n = 3, .n_force = 3};
    assert_close(sync_detent_force(&t, 0.0015), 20.0, 1e-15);
    assert_true(sync_detent_force(&t, 0.0) == 10.0 && sync_detent_force(&t, 0.01) == 5.0);
    assert_close(sync_detent_max(&t, 0.0025, 0.01, NULL), 17.5, 1e-14);
}

/* Phase 3 is /v1/plan: without loads or presynchronization the shift's phase 3 is the request's
 * own plan; with them, /v1/plan of the speeds phase 3 starts with. t_s and heat to 1e-12. */
static void phase3_equals_plan(void **state) {
    (void)state;
    const char *design =
        "\"actuation\":{\"shift_force\":300,\"linkage\":{\"ratio\":1.5,\"efficiency\":0.9},"
        "\"cones\":{\"count\":1,\"mean_radius\":0.04,\"half_angle\":0.1134,\"friction\":0.1,"
        "\"width\":0.008},\"blocker\":{\"chamfer_angle\":1.0472,\"pitch_radius\":0.045,"
        "\"friction\":0.1}},\"samples\":0,\"split\":\"uniform\"";
    char plan[2048];
    snprintf(plan, sizeof plan,
             "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":100,"
             "\"ring_ratio\":1,\"gear_step\":1.5},\"loads\":{\"vehicle\":0,\"drag\":0},%s}",
             design);
    int st;
    cJSON *p = test_ask(API_PLAN, plan, &st);
    assert_int_equal(st, 200);
    cJSON *d = shift(shift_request("{\"vehicle\":0,\"drag\":0}", "300", DOG("0.08")));
    assert_close(test_num(d, "synchronization.plan.t_s"), test_num(p, "t_s"), 1e-12);
    assert_close(test_num(d, "synchronization.plan.actuation.thermal.friction_work"),
                 test_num(p, "actuation.thermal.friction_work"), 1e-12);
    assert_close(member(phase_of(d, 3), "end") - member(phase_of(d, 3), "start"),
                 test_num(p, "t_s"), 1e-12);
    cJSON_Delete(p);
    cJSON_Delete(d);
    /* with loads, a detent pressing the ring and a ring that must turn to its index first */
    d = shift(shift_request("{\"vehicle\":2,\"drag\":1.5}", "300",
                            "\"detent\":{\"type\":\"geometry\",\"preload\":60,\"flank_angle\":0.6,"
                            "\"friction\":0.1,\"depth\":0.0005,\"offset\":0.0012},\"presync\":{"
                            "\"index_angle\":0.0002,\"ring_angle\":-0.0002}," DOG("0.08")));
    assert_true(test_num(d, "presynchronization.index_time") > member(phase_of(d, 2), "start"));
    snprintf(
        plan, sizeof plan,
        "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":%.17g,"
        "\"ring_ratio\":%.17g,\"gear_step\":%.17g},\"loads\":{\"vehicle\":2,\"drag\":1.5},%s}",
        test_num(d, "synchronization.speed.omega"), test_num(d, "synchronization.speed.ring_ratio"),
        test_num(d, "synchronization.speed.gear_step"), design);
    p = test_ask(API_PLAN, plan, &st);
    assert_int_equal(st, 200);
    assert_true(test_num(d, "synchronization.speed.gear_step") < 1.5); /* presynchronized some */
    assert_close(test_num(d, "synchronization.plan.t_s"), test_num(p, "t_s"), 1e-12);
    assert_close(test_num(d, "synchronization.plan.actuation.thermal.friction_work"),
                 test_num(p, "actuation.thermal.friction_work"), 1e-12);
    assert_close(test_num(d, "sync_force_peak.force"), 300 * 1.5 * 0.9, 1e-15);
    cJSON_Delete(p);
    cJSON_Delete(d);
}

/* The trajectory's first and last rows of a phase. */
static void phase_rows(const cJSON *d, int number, size_t *first, size_t *last) {
    const cJSON *ph = cJSON_GetObjectItem(cJSON_GetObjectItem(d, "trajectory"), "phase");
    size_t i = 0;
    bool seen = false;
    const cJSON *x;
    cJSON_ArrayForEach(x, ph) {
        if ((int)x->valuedouble == number) {
            if (!seen) {
                *first = i;
            }
            seen = true;
            *last = i;
        }
        i++;
    }
    assert_true(seen);
}

static double column(const cJSON *d, const char *group, const char *name, size_t i) {
    const cJSON *tr = cJSON_GetObjectItem(d, "trajectory");
    const cJSON *c = group ? cJSON_GetObjectItem(cJSON_GetObjectItem(tr, group), name)
                           : cJSON_GetObjectItem(tr, name);
    return cJSON_GetArrayItem(c, (int)i)->valuedouble;
}

/* Free fly without vehicle load: J_d w_g' = -M_d, the sleeve side keeps its speed, so the speed
 * difference grows by M_d t / J_d. */
static void free_fly_speed_difference_grows_by_md_t_over_jd(void **state) {
    (void)state;
    cJSON *d =
        shift(shift_request("{\"vehicle\":0,\"drag\":2.5}", "300", "\"samples\":5," DOG("0.08")));
    size_t i0 = 0, i1 = 0;
    phase_rows(d, 5, &i0, &i1);
    double t0 = column(d, NULL, "t", i0), t1 = column(d, NULL, "t", i1);
    double dw0 = column(d, "speed", "sleeve", i0) - column(d, "speed", "gear", i0);
    double dw1 = column(d, "speed", "sleeve", i1) - column(d, "speed", "gear", i1);
    assert_true(t1 > t0);
    assert_close(dw1 - dw0, 2.5 * (t1 - t0) / 0.01, 1e-9);
    assert_close(t0, member(phase_of(d, 5), "start"), 0.0);
    assert_close(t1, member(phase_of(d, 5), "end"), 0.0);
    cJSON_Delete(d);
}

/*
 * The second bump with a constant force and drag, no damping, detent or vehicle load: on the
 * face q the sleeve's acceleration a = (F + q (J/k) E) / (m + J tan(g) / (k R)) and the chamfer's
 * force N = J / (k R) (a tan(g) - q R E) are constant, E = M_d / J_d (J the reduced inertia of
 * the sleeve side and the gear, k = R (1 - mu tan g) / (mu + tan g)).
 */
static void second_bump_force_formula(void **state) {
    (void)state;
    const double md = 1.5, f = 300 * 1.5 * 0.9, m = 1.5, g = 0.9, mu = 0.1, r = 0.055;
    cJSON *d = shift(shift_request("{\"vehicle\":0,\"drag\":1.5}", "300", DOG("0.005")));
    assert_true(
        cJSON_IsTrue(cJSON_GetObjectItem(cJSON_GetObjectItem(d, "second_bump"), "contact")));
    double j1 = 0.05 + 0.001, j3 = 0.01, jr = j1 * j3 / (j1 + j3), tn = tan(g);
    double k = r * (1 - mu * tn) / (mu + tn), e = md / j3;
    /* the sleeve tooth sits just above a dog tooth's tip: it meets that tooth's face, q = +1 */
    double a = (f + (jr / k) * e) / (m + jr * tn / (k * r));
    double n = jr / (k * r) * (a * tn - r * e);
    assert_close(test_num(d, "second_bump.peak"), n, 1e-9);
    assert_true(test_num(d, "second_bump.impulse") > 0.0);
    cJSON_Delete(d);
}

/*
 * With frictionless chamfers the constrained motion must conserve energy: over a phase in
 * contact, the kinetic energy of sleeve, sleeve side and body changes by the work of F less the
 * drag's, F dx - M_d dtheta_g (F, M_d constant, no damping or vehicle load; the accelerations
 * are constant, so dtheta_g is the trapezoid of the speeds). Independent of the equations'
 * derivation: a check of d'Alembert's constraint forces by the energy principle.
 */
static void frictionless_chamfers_conserve_energy(void **state) {
    (void)state;
    char *b = shift_request("{\"vehicle\":0,\"drag\":0.5}", "300",
                            "\"samples\":3,\"dog\":{\"gap\":0.0015,\"chamfer_angle\":0.9,"
                            "\"radius\":0.055,\"friction\":0,\"depth\":0.0005,\"teeth\":36,"
                            "\"position\":0}");
    memcpy(strstr(b, "\"friction\":0.1}}"), "\"friction\":0.0}}", 16); /* the blocker's */
    cJSON *d = shift(b);
    const double f = 300 * 1.5 * 0.9, m = 1.5, md = 0.5;
    const double jb[2] = {0.001 + 0.01, 0.01}, js[2] = {0.05, 0.05 + 0.001};
    for (int k = 0; k < 2; k++) {
        int number = k == 0 ? 4 : 6;
        size_t i0 = 0, i1 = 0;
        phase_rows(d, number, &i0, &i1);
        double v0 = column(d, NULL, "v", i0), v1 = column(d, NULL, "v", i1);
        double s0 = column(d, "speed", "sleeve", i0), s1 = column(d, "speed", "sleeve", i1);
        double g0 = column(d, "speed", "gear", i0), g1 = column(d, "speed", "gear", i1);
        double dx = column(d, NULL, "x", i1) - column(d, NULL, "x", i0);
        double dt = column(d, NULL, "t", i1) - column(d, NULL, "t", i0);
        double dke = 0.5 * m * (v1 * v1 - v0 * v0) + 0.5 * js[k] * (s1 * s1 - s0 * s0) +
                     0.5 * jb[k] * (g1 * g1 - g0 * g0);
        double work = f * dx - md * 0.5 * (g0 + g1) * dt;
        assert_close(dke, work, 1e-8);
        assert_true(f * dx > 0.05 && fabs(dke) > 1e-3); /* not a vacuous balance */
    }
    cJSON_Delete(d);
}

/* Phases follow each other without a gap, and the sleeve never moves back. */
static void phases_contiguous_and_position_monotone(void **state) {
    (void)state;
    test_rng rng = {0x5eed5eedULL};
    for (int c = 0; c < 12; c++) {
        char members[1024], loads[128], force[128];
        snprintf(loads, sizeof loads, "{\"vehicle\":%.6f,\"drag\":%.6f}",
                 test_rng_uniform(&rng, 0, 3), test_rng_uniform(&rng, 0.2, 3));
        snprintf(
            force, sizeof force, "[{\"type\":\"table\",\"t\":[0,%.6f,9],\"value\":[0,%.3f,%.3f]}]",
            test_rng_uniform(&rng, 0.001, 0.02), 200 + 100 * test_rng_uniform(&rng, 0, 1), 250.0);
        snprintf(
            members, sizeof members,
            "\"damping\":%.3f,\"detent\":{\"type\":\"peak\",\"peak_force\":%.3f,"
            "\"notch_width\":0.003,\"offset\":0.0012},\"presync\":{\"index_angle\":0.04,"
            "\"ring_angle\":%.4f},\"samples\":9,\"dog\":{\"gap\":0.0015,\"chamfer_angle\":0.9,"
            "\"radius\":0.055,\"friction\":0.1,\"depth\":0.0005,\"teeth\":36,\"position\":%.6f}",
            test_rng_uniform(&rng, 0, 20), test_rng_uniform(&rng, 30, 80),
            test_rng_uniform(&rng, -0.04, 0.04), test_rng_uniform(&rng, 0, 0.2));
        cJSON *d = shift(shift_request(loads, force, members));
        const cJSON *p, *prev = NULL;
        cJSON_ArrayForEach(p, cJSON_GetObjectItem(d, "phases")) {
            assert_true(member(p, "end") >= member(p, "start"));
            assert_true(member(p, "x_end") >= member(p, "x_start"));
            if (prev != NULL) {
                assert_true(member(p, "start") == member(prev, "end"));
                assert_true(member(p, "x_start") == member(prev, "x_end"));
                assert_int_equal((int)member(p, "phase"), (int)member(prev, "phase") + 1);
            }
            prev = p;
        }
        const cJSON *x = cJSON_GetObjectItem(cJSON_GetObjectItem(d, "trajectory"), "x");
        const cJSON *t = cJSON_GetObjectItem(cJSON_GetObjectItem(d, "trajectory"), "t");
        for (int i = 1; i < cJSON_GetArraySize(x); i++) {
            assert_true(cJSON_GetArrayItem(x, i)->valuedouble >=
                        cJSON_GetArrayItem(x, i - 1)->valuedouble);
            assert_true(cJSON_GetArrayItem(t, i)->valuedouble >=
                        cJSON_GetArrayItem(t, i - 1)->valuedouble);
        }
        cJSON_Delete(d);
    }
}

static void clashes_and_stalls(void **state) {
    (void)state;
    /* no presynchronization force and a ring off its index: nothing turns it, a clash at x_b */
    cJSON *d =
        shift(shift_request("{\"vehicle\":0,\"drag\":1}", "300",
                            "\"presync\":{\"index_angle\":0.05,\"ring_angle\":0}," DOG("0.08")));
    assert_string_equal(cJSON_GetObjectItem(d, "outcome")->valuestring, "clash");
    assert_true(test_has_warning(d, "clash") && test_has_warning(d, "not_engaged"));
    assert_close(test_num(d, "blocking.clash.x"), 0.002, 1e-15);
    cJSON_Delete(d);
    /* a blocking safety below 1 (the plan's blocker_indexes_early): a clash at once */
    char *b = shift_request("{\"vehicle\":0,\"drag\":1}", "300", DOG("0.08"));
    char *beta = strstr(b, "1.0472");
    memcpy(beta, "0.4000", 6);
    d = shift(b);
    assert_string_equal(cJSON_GetObjectItem(d, "outcome")->valuestring, "clash");
    assert_true(test_num(d, "blocking.safety") < 1.0);
    cJSON_Delete(d);
    /* cold oil: 25 N*m of drag; the sleeve tooth meets the face that must turn the gear ahead
     * against it, which takes J E / k = 597 N held, more than the 405 N there are: a stall */
    b = shift_request("{\"vehicle\":0,\"drag\":25}", "300", DOG("0.1735"));
    memcpy(strstr(b, "\"count\":1"), "\"count\":3", 9);
    d = shift(b);
    assert_string_equal(cJSON_GetObjectItem(d, "outcome")->valuestring, "not_engaged");
    assert_true(test_has_warning(d, "tooth_on_tooth_stall") && test_has_warning(d, "not_engaged"));
    assert_true(
        cJSON_IsTrue(cJSON_GetObjectItem(cJSON_GetObjectItem(d, "second_bump"), "contact")));
    cJSON_Delete(d);
}

/* Without speed difference or load the sleeve tooth meets a chamfer iff it starts within the
 * chamfers' width w = 2 h tan(gamma) of a tip: the share of the uniform positions is 2w/P. */
static void bump_probability_is_the_chamfers_share(void **state) {
    (void)state;
    cJSON *d = shift(shift_request("{\"vehicle\":0,\"drag\":0}", "300",
                                   DOG("{\"distribution\":\"uniform\",\"samples\":360}")));
    double w = 2 * 0.0005 * tan(0.9), pitch = 0.055 * 2 * M_PI / 36;
    size_t inside = 0;
    for (int k = 0; k < 360; k++) {
        double s = pitch * (k + 0.5) / 360;
        inside += s < w || s > pitch - w;
    }
    assert_close(test_num(d, "second_bump_distribution.bump_probability"), (double)inside / 360.0,
                 1e-15);
    assert_close(test_num(d, "second_bump.peak"), test_num(d, "second_bump_distribution.peak.max"),
                 0.0);
    cJSON_Delete(d);
}

/* Profiles moved in time: their values at t0 + tau, integrals included (checked by quadrature). */
static void profile_shift_in_time(void **state) {
    (void)state;
    const double c[4] = {3, -2, 0.5, 0.25}, t[4] = {0.0, 0.1, 0.25, 0.4}, v[4] = {0, 8, 5, 6};
    double cum[8];
    sync_term terms[3] = {test_polynomial(4, c), test_table(4, t, v, cum),
                          test_harmonic(2, 30, 0.4)};
    sync_profile p = {terms, 3};
    sync_term out[3];
    double work[64];
    size_t used = sync_profile_shift(&p, 0.17, 2.0, out, work, 64);
    assert_true(used != SIZE_MAX && used <= 64);
    sync_profile q = {out, 3};
    for (double tau = 0.0; tau < 0.6; tau += 0.013) {
        double expect = 0.0;
        for (int i = 0; i < 3; i++) {
            double x;
            sync_term_eval(&terms[i], 0.17 + tau, &x, NULL, NULL);
            expect += 2.0 * x;
        }
        double got = 0.0;
        for (int i = 0; i < 3; i++) {
            double x;
            sync_term_eval(&out[i], tau, &x, NULL, NULL);
            got += x;
        }
        assert_close_abs(got, expect, 1e-14, 10.0);
    }
    assert_true(sync_profile_shift(&p, 0.17, 2.0, out, work, 10) == SIZE_MAX);
    (void)q;
}

/* The squeeze film: the impulse for two cones' lands, by Reynolds' long-strip formula. */
static void squeeze_film_impulse(void **state) {
    (void)state;
    sync_shift_spec s = {.film = SYNC_FILM_SQUEEZE,
                         .viscosity = 0.02,
                         .film_thickness = 1e-5,
                         .film_final = 1e-6,
                         .land_width = 0.001,
                         .lands = 3};
    sync_actuation a = {.half_angle = 0.12, .mean_radius = 0.04};
    double expect = sin(0.12) * 0.02 * 2 * M_PI * 0.04 * 3 * 1e-9 * (1e12 - 1e10) / 2;
    assert_close(sync_film_impulse(&s, &a), expect, 1e-14);
    /* in a shift the cone grips when the presynchronization force's impulse reaches it */
    cJSON *d = shift(shift_request(
        "{\"vehicle\":0,\"drag\":1}", "300",
        "\"detent\":{\"type\":\"geometry\",\"preload\":50,\"flank_angle\":0.6,\"friction\":0.1,"
        "\"depth\":0.0006,\"offset\":0.0012},\"presync\":{\"index_angle\":0.05,\"ring_angle\":"
        "0.05,\"oil_film\":{\"viscosity\":0.02,\"thickness\":1e-5,\"final_thickness\":3e-6,"
        "\"land_width\":0.0005}}," DOG("0.08")));
    double f = 50 * tan(0.6 + atan(0.1)), need = sin(0.1134) * 0.02 * 2 * M_PI * 0.04 *
                                                 (0.0005 * 0.0005 * 0.0005) *
                                                 (1 / 9e-12 - 1 / 1e-10) / 2;
    assert_close(test_num(d, "presynchronization.film_impulse"), need, 1e-14);
    assert_close(test_num(d, "presynchronization.grip_time") - member(phase_of(d, 2), "start"),
                 need / f, 1e-9);
    cJSON_Delete(d);
}

static void bad_shifts_name_their_members(void **state) {
    (void)state;
    static const struct {
        const char *members, *pointer;
    } cases[] = {
        {"\"damping\":-1," DOG("0.1"), "/shift/damping"},
        {"\"detent\":{\"type\":\"geometry\",\"preload\":60,\"flank_angle\":1.55,\"friction\":0.1,"
         "\"depth\":0.0005}," DOG("0.1"),
         "/shift/detent/flank_angle"},
        {"\"detent\":{\"type\":\"table\",\"x\":[0.001,0.001],\"force\":[1,2]}," DOG("0.1"),
         "/shift/detent/x/1"},
        {"\"detent\":{\"type\":\"spring\"}," DOG("0.1"), "/shift/detent/type"},
        {"\"presync\":{\"index_angle\":0.01,\"ring_angle\":0.02}," DOG("0.1"),
         "/shift/presync/ring_angle"},
        {"\"dog\":{\"gap\":0.0015,\"chamfer_angle\":1.5,\"radius\":0.055,\"friction\":0.1,"
         "\"depth\":0.0005,\"teeth\":36,\"position\":0}",
         "/shift/dog/chamfer_angle"},
        {"\"dog\":{\"gap\":0.0015,\"chamfer_angle\":0.9,\"radius\":0.055,\"friction\":0.1,"
         "\"depth\":0.005,\"teeth\":36,\"position\":0}",
         "/shift/dog/depth"},
        {"\"dog\":{\"gap\":0.0015,\"chamfer_angle\":0.9,\"radius\":0.055,\"friction\":0.1,"
         "\"depth\":0.0005,\"teeth\":3.5,\"position\":0}",
         "/shift/dog/teeth"},
        {"\"dog\":{\"gap\":0.0015,\"chamfer_angle\":0.9,\"radius\":0.055,\"friction\":0.1,"
         "\"depth\":0.0005,\"teeth\":36}",
         "/shift/dog/position"},
        {"\"actuator\":{\"type\":\"position\",\"target\":0.01,\"stiffness\":0}," DOG("0.1"),
         "/shift/actuator/stiffness"},
        {"\"actuator\":{\"type\":\"position\",\"target\":[{\"type\":\"table\",\"t\":[0,-1],"
         "\"value\":[0,0.01]}],\"stiffness\":1e5}," DOG("0.1"),
         "/shift/actuator/target/0/t/1"},
        {"\"samples\":1," DOG("0.1"), "/shift/samples"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        test_expect_problem(API_SHIFT,
                            shift_request("{\"vehicle\":0,\"drag\":1}", "300", cases[i].members),
                            cases[i].pointer, i);
    }
    /* a travel too short, and a position actuator that still names a shift force */
    char *b = shift_request("{\"vehicle\":0,\"drag\":1}", "300", DOG("0.1"));
    memcpy(strstr(b, "\"travel\":0.009"), "\"travel\":0.005", 14);
    test_expect_problem(API_SHIFT, b, "/shift/travel", 100);
    test_expect_problem(
        API_SHIFT,
        shift_request(
            "{\"vehicle\":0,\"drag\":1}", "300",
            "\"actuator\":{\"type\":\"position\",\"target\":0.01,\"stiffness\":1e5}," DOG("0.1")),
        "/actuation/shift_force", 101);
    test_expect_problem(API_SHIFT,
                        "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},"
                        "\"speed\":{\"omega\":100,\"ring_ratio\":1,\"gear_step\":1.5},"
                        "\"loads\":{\"vehicle\":0,\"drag\":1,\"control\":10}}",
                        "/shift", 102);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cone_gap_closes_at_sqrt_2_m_xc_over_f),
        cmocka_unit_test(detent_peak_by_geometry),
        cmocka_unit_test(detent_by_peak_force_and_notch_width),
        cmocka_unit_test(phase3_equals_plan),
        cmocka_unit_test(free_fly_speed_difference_grows_by_md_t_over_jd),
        cmocka_unit_test(second_bump_force_formula),
        cmocka_unit_test(frictionless_chamfers_conserve_energy),
        cmocka_unit_test(phases_contiguous_and_position_monotone),
        cmocka_unit_test(clashes_and_stalls),
        cmocka_unit_test(bump_probability_is_the_chamfers_share),
        cmocka_unit_test(profile_shift_in_time),
        cmocka_unit_test(squeeze_film_impulse),
        cmocka_unit_test(bad_shifts_name_their_members),
    };
    return cmocka_run_group_tests_name("shift", tests, NULL, NULL);
}
