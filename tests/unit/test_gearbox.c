/* test_gearbox.c - gear trains against closed forms and hand-built sums; rows against /v1/plan. */
#include "helpers.h"

#include "../../api/json/api_json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* |actual - expected| <= tol, an absolute tolerance for a figure the issue gives rounded. */
#define assert_within(actual, expected, tol)                                                       \
    do {                                                                                           \
        double a_ = (actual), e_ = (expected);                                                     \
        if (!(fabs(a_ - e_) <= (tol))) {                                                           \
            fail_msg("%s = %.17g, not %.17g to %g", #actual, a_, e_, (double)(tol));               \
        }                                                                                          \
    } while (0)

/* ---- The issue's layshaft gearbox: ratios 3.581, 2.022, 1.384, 1.000 ----------------------- */

/* A 4-speed layshaft box: constant mesh 2, so each speed's own mesh is i_k / 2; 4th is direct
 * (the synchronizer engages the input shaft's constant gear). Only the input shaft has inertia
 * (j_in) unless parts are given; the output turns at 100 rad/s. */
static const double ratio4[4] = {3.581, 2.022, 1.384, 1.0};

static cJSON *layshaft4(double j_in, double ring, bool inertias) {
    char body[4096];
    snprintf(
        body, sizeof body,
        "{\"shafts\":[{\"name\":\"input\",\"inertia\":%.17g},{\"name\":\"layshaft\",\"inertia\":%g}"
        ","
        "{\"name\":\"output\",\"inertia\":0.005}],"
        "\"gears\":[{\"name\":\"c_in\",\"shaft\":\"input\",\"inertia\":%g},"
        "{\"name\":\"c_lay\",\"shaft\":\"layshaft\",\"inertia\":%g},"
        "{\"name\":\"lay1\",\"shaft\":\"layshaft\"},{\"name\":\"g1\",\"shaft\":\"output\","
        "\"mounting\":\"free\",\"inertia\":%g},{\"name\":\"lay2\",\"shaft\":\"layshaft\"},"
        "{\"name\":\"g2\",\"shaft\":\"output\",\"mounting\":\"free\",\"inertia\":%g},"
        "{\"name\":\"lay3\",\"shaft\":\"layshaft\"},{\"name\":\"g3\",\"shaft\":\"output\","
        "\"mounting\":\"free\",\"inertia\":%g}],"
        "\"meshes\":[{\"gears\":[\"c_in\",\"c_lay\"],\"ratio\":2},{\"gears\":[\"lay1\",\"g1\"],"
        "\"ratio\":1.7905},{\"gears\":[\"lay2\",\"g2\"],\"ratio\":1.011},"
        "{\"gears\":[\"lay3\",\"g3\"],\"ratio\":0.692}],"
        "\"clutch\":{\"shaft\":\"input\",\"disc_inertia\":%g},"
        "\"output\":{\"shaft\":\"output\",\"speed\":100},"
        "\"synchronizers\":[{\"name\":\"S12\",\"shaft\":\"output\",\"ring_inertia\":%.17g,"
        "\"actuation\":{\"shift_force\":400,\"cones\":{\"count\":1,\"mean_radius\":0.04,"
        "\"half_angle\":0.1134,\"friction\":0.1,\"width\":0.008},\"blocker\":{\"chamfer_angle\":"
        "1.0472,\"pitch_radius\":0.045,\"friction\":0.1}},\"sides\":[{\"speed\":\"1\",\"gear\":"
        "\"g1\"},{\"speed\":\"2\",\"gear\":\"g2\"}]},{\"name\":\"S34\",\"shaft\":\"output\","
        "\"ring_inertia\":%.17g,\"actuation\":{\"shift_force\":300,\"cones\":{\"count\":2,"
        "\"mean_radius\":0.04,\"half_angle\":0.1134,\"friction\":0.1}},\"sides\":[{\"speed\":"
        "\"3\",\"gear\":\"g3\"},{\"speed\":\"4\",\"gear\":\"c_in\"}]}],\"requests\":true}",
        j_in, inertias ? 0.003 : 0.0, inertias ? 0.0004 : 0.0, inertias ? 0.002 : 0.0,
        inertias ? 0.0036 : 0.0, inertias ? 0.0024 : 0.0, inertias ? 0.0014 : 0.0,
        inertias ? 0.005 : 0.0, ring, ring);
    cJSON *g = cJSON_Parse(body);
    assert_non_null(g);
    return g;
}

/* The answer to a gearbox given as a tree (deleted here); the caller deletes the answer. */
static cJSON *ask_gearbox(cJSON *g, int *status) {
    char *text = cJSON_PrintUnformatted(g);
    cJSON_Delete(g);
    cJSON *a = test_ask(API_GEARBOX, text, status);
    cJSON_free(text);
    return a;
}

static const cJSON *row_of(const cJSON *a, const char *from, const char *to) {
    const cJSON *r;
    cJSON_ArrayForEach(r, cJSON_GetObjectItemCaseSensitive(a, "rows")) {
        if (strcmp(cJSON_GetObjectItemCaseSensitive(r, "from")->valuestring, from) == 0 &&
            strcmp(cJSON_GetObjectItemCaseSensitive(r, "to")->valuestring, to) == 0) {
            return r;
        }
    }
    fail_msg("no row %s -> %s", from, to);
    return NULL;
}

static void one_to_two_needs_77_102_rad_s_and_121_52_j(void **state) {
    (void)state;
    int st;
    const double ring = 1e-12; /* the paper's model needs a ring; this one adds 2e-11 J */
    cJSON *a = ask_gearbox(layshaft4(0.01, ring, false), &st);
    assert_int_equal(st, 200);
    const cJSON *r = row_of(a, "1", "2");
    /* before the shift the input turns at i_1 * 100; the 2nd gear at that over i_2 */
    double dw = 100.0 * ratio4[0] / ratio4[1] - 100.0;
    assert_within(test_num(r, "speed.difference"), 77.102, 5e-4);
    assert_close(test_num(r, "speed.difference"), dw, 1e-14);
    assert_close(test_num(r, "speed.sleeve"), 100.0, 1e-15);
    assert_close(test_num(r, "reflected_inertia"), 0.01 * ratio4[1] * ratio4[1], 1e-14);
    /* no drag: the cones take 1/2 J_in i_2^2 dw^2 (the ring's share is 2e-11 J) */
    double energy = 0.5 * 0.01 * ratio4[1] * ratio4[1] * dw * dw;
    assert_within(energy, 121.52, 0.005);
    assert_close(test_num(r, "friction_work"), energy, 1e-9);
    assert_close(test_num(r, "friction_work"),
                 0.5 * (0.01 * ratio4[1] * ratio4[1] + ring) * dw * dw, 1e-12);
    /* and t_s = J dw / M_c, M_c = n mu F R_m / sin(alpha) (eq. 20 without loads) */
    double mc = 0.1 * 400 * 0.04 / sin(0.1134);
    assert_close(test_num(r, "t_s"), (0.01 * ratio4[1] * ratio4[1] + ring) * dw / mc, 1e-13);
    cJSON_Delete(a);
}

/* Every speed's reflected inertia by hand: with gear k engaged the input turns at i_k times the
 * gear, the layshaft at i_k / 2, and the other free gears j at i_k / i_j. */
static void reflected_inertia_of_every_gear_equals_a_hand_built_sum(void **state) {
    (void)state;
    int st;
    cJSON *a = ask_gearbox(layshaft4(0.011, 1e-4, true), &st);
    assert_int_equal(st, 200);
    const double j_input = 0.011 + 0.005 + 0.0004, j_lay = 0.003 + 0.002;
    const double j_free[3] = {0.0036, 0.0024, 0.0014};
    const cJSON *sp;
    size_t k = 0;
    cJSON_ArrayForEach(sp, cJSON_GetObjectItemCaseSensitive(a, "speeds")) {
        double i = ratio4[k], sum = j_input * i * i + j_lay * (i / 2) * (i / 2);
        for (int j = 0; j < 3; j++) {
            sum += j_free[j] * (i / ratio4[j]) * (i / ratio4[j]);
        }
        assert_close(test_num(sp, "ratio"), ratio4[k], 1e-15);
        assert_close(test_num(sp, "reflected_inertia"), sum, 1e-14);
        assert_close(test_num(sp, "held_inertia"), 0.005, 1e-15);
        k++;
    }
    assert_int_equal(k, 4);
    cJSON_Delete(a);
}

static void viscosity_at_80_degrees_is_9_116_by_din_51563(void **state) {
    (void)state;
    assert_within(sync_viscosity(30.8, 5.9, 80.0), 9.116, 5e-4);
    /* the line through both points: it gives them back, and lg lg(nu + 0.8) is linear in lg T */
    assert_close(sync_viscosity(30.8, 5.9, 40.0), 30.8, 1e-13);
    assert_close(sync_viscosity(30.8, 5.9, 100.0), 5.9, 1e-13);
    double w[3], lt[3];
    const double c[3] = {-20.0, 60.0, 150.0};
    for (int i = 0; i < 3; i++) {
        w[i] = log10(log10(sync_viscosity(30.8, 5.9, c[i]) + 0.8));
        lt[i] = log10(c[i] + 273.15);
    }
    assert_close((w[1] - w[0]) / (lt[1] - lt[0]), (w[2] - w[1]) / (lt[2] - lt[1]), 1e-10);
    assert_true(isnan(sync_viscosity(5.9, 30.8, 40.0))); /* thickening with heat: no line */
    assert_true(isnan(sync_viscosity(30.8, 0.1, 40.0)));
}

/* Sets a viscous drag on the input shaft and an oil with temperatures. */
static void with_oil(cJSON *g, double coefficient, const char *temperatures) {
    cJSON *input = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(g, "shafts"), 0);
    cJSON *drag = cJSON_AddObjectToObject(input, "drag");
    cJSON_AddStringToObject(drag, "type", "viscous");
    cJSON_AddNumberToObject(drag, "coefficient", coefficient);
    char oil[256];
    snprintf(oil, sizeof oil, "{\"viscosity_40\":30.8,\"viscosity_100\":5.9,\"temperatures\":%s}",
             temperatures);
    cJSON_AddItemToObject(g, "oil", cJSON_Parse(oil));
}

/* Viscous drag M = c nu omega on the input shaft, reflected to gear k: c nu i_k^2 omega_k, its
 * mean over the linear ramp c nu i_k^2 (a + b) / 2. It helps an upshift (the gear must slow down)
 * and hinders a downshift: t_s = J dw / (M_c +- D). */
static void drag_speeds_upshifts_and_slows_downshifts_by_its_mean(void **state) {
    (void)state;
    cJSON *g = layshaft4(0.01, 1e-4, false);
    with_oil(g, 2e-5, "[0, 80]");
    int st;
    cJSON *a = ask_gearbox(g, &st);
    assert_int_equal(st, 200);
    const double mc = 0.1 * 400 * 0.04 / sin(0.1134), c = 2e-5;
    for (int t = 0; t < 2; t++) {
        double nu = sync_viscosity(30.8, 5.9, t ? 80.0 : 0.0);
        /* 1 -> 2: gear 2 from 100 i_1 / i_2 down to 100 */
        double a12 = 100.0 * ratio4[0] / ratio4[1], j2 = 0.01 * ratio4[1] * ratio4[1] + 1e-4;
        double d12 = c * nu * ratio4[1] * ratio4[1] * (a12 + 100.0) / 2.0;
        const cJSON *r = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(a, "rows"), t);
        assert_close(test_num(r, "viscosity"), nu, 1e-15);
        assert_close(test_num(r, "drag_torque"), d12, 1e-13);
        assert_close(test_num(r, "t_s"), j2 * (a12 - 100.0) / (mc + d12), 1e-12);
        /* 2 -> 1: gear 1 from 100 i_2 / i_1 up to 100 */
        double a21 = 100.0 * ratio4[1] / ratio4[0], j1 = 0.01 * ratio4[0] * ratio4[0] + 1e-4;
        double d21 = c * nu * ratio4[0] * ratio4[0] * (a21 + 100.0) / 2.0;
        r = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(a, "rows"), 6 + t);
        assert_string_equal(cJSON_GetObjectItemCaseSensitive(r, "kind")->valuestring, "down");
        assert_close(test_num(r, "drag_torque"), d21, 1e-13);
        assert_close(test_num(r, "t_s"), j1 * (100.0 - a21) / (mc - d21), 1e-12);
    }
    cJSON_Delete(a);
}

/* A two-shaft train in C: input with a fixed gear, output with a free gear on it, a table drag on
 * the input and a viscous one on the free gear; the output gear is engaged by a synchronizer. */
typedef struct {
    sync_part shafts[2];
    sync_gb_gear gears[2];
    sync_gb_mesh mesh;
    sync_gb_synchronizer sync;
    sync_gearbox gb;
    sync_gb_train train;
} small_train;

static const double table_t[3] = {-10.0, 40.0, 100.0}, table_w[3] = {0.0, 150.0, 400.0};
static const double table_m[9] = {2.0, 3.5, 6.0, 0.6, 1.0, 1.9, 0.3, 0.5, 0.8};

static void small(small_train *s) {
    memset(s, 0, sizeof *s);
    s->shafts[0] = (sync_part){.inertia = 0.01,
                               .drag = {.kind = SYNC_DRAG_TABLE,
                                        .temperature = table_t,
                                        .speed = table_w,
                                        .torque = table_m,
                                        .n_temperature = 3,
                                        .n_speed = 3}};
    s->shafts[1] = (sync_part){.inertia = 0.02};
    s->gears[0] = (sync_gb_gear){.shaft = 0};
    s->gears[1] = (sync_gb_gear){
        .shaft = 1,
        .free = true,
        .part = {.inertia = 0.003, .drag = {.kind = SYNC_DRAG_VISCOUS, .coefficient = 1e-5}}};
    s->mesh = (sync_gb_mesh){.gear = {0, 1}, .ratio = 2.5};
    s->sync = (sync_gb_synchronizer){.shaft = 1, .gear = {1}, .sides = 1};
    s->gb = (sync_gearbox){.shafts = s->shafts,
                           .n_shafts = 2,
                           .gears = s->gears,
                           .n_gears = 2,
                           .meshes = &s->mesh,
                           .n_meshes = 1,
                           .synchronizers = &s->sync,
                           .n_synchronizers = 1,
                           .input = 0,
                           .output = 1};
    assert_int_equal(sync_gearbox_analyze(&s->gb, &s->train, NULL, 0), 0);
}

typedef struct {
    const small_train *s;
    double celsius, nu;
} drag_ctx;

/* The drag on the free gear at its speed w: each part's torque against its own rotation, times
 * its speed over the gear's (power kept), from the laws' point values. */
static double drag_at(void *p, double w) {
    const drag_ctx *c = p;
    double rho_in = -2.5; /* the input turns at -2.5 times the gear (an external mesh) */
    double in = rho_in * w,
           m_in = sync_drag_torque(&c->s->shafts[0].drag, c->celsius, c->nu, fabs(in));
    double m_gear = sync_drag_torque(&c->s->gears[1].part.drag, c->celsius, c->nu, fabs(w));
    return (in > 0 ? 1 : -1) * m_in * rho_in + (w > 0 ? 1 : -1) * m_gear;
}

static void drag_over_the_ramp_equals_a_quadrature_of_the_laws(void **state) {
    (void)state;
    small_train s;
    small(&s);
    assert_close(s.train.speeds[0].inertia_free, 0.01 * 2.5 * 2.5 + 0.003, 1e-15);
    const double cases[][4] = {/* celsius, from, to, clamped */
                               {20.0, 140.0, 60.0, 0},  {-10.0, 30.0, 90.0, 0},
                               {70.0, 150.0, 10.0, 0},  {-30.0, 50.0, 120.0, 1},
                               {40.0, 200.0, 120.0, 1}, {55.0, -40.0, 50.0, 0}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        drag_ctx c = {&s, cases[k][0], sync_viscosity(30.8, 5.9, cases[k][0])};
        bool clamped;
        double d = sync_gearbox_drag(&s.gb, &s.train, 0, c.celsius, c.nu, cases[k][1], cases[k][2],
                                     &clamped);
        double q = test_integrate(drag_at, &c, cases[k][1], cases[k][2], 1e-13) /
                   (cases[k][2] - cases[k][1]);
        assert_close(d, q, 1e-10);
        assert_int_equal(clamped, cases[k][3] != 0);
    }
}

/* Every ordered pair of speeds once: n (n - 1) shifts, each at every temperature; kinds and
 * skips from the ratios. */
static void all_shifts_are_every_up_down_and_skip_shift(void **state) {
    (void)state;
    cJSON *g = layshaft4(0.01, 1e-4, true);
    with_oil(g, 1e-6, "[-10, 40, 90]");
    int st;
    cJSON *a = ask_gearbox(g, &st);
    assert_int_equal(st, 200);
    const cJSON *rows = cJSON_GetObjectItemCaseSensitive(a, "rows"), *r;
    assert_int_equal(cJSON_GetArraySize(rows), 12 * 3);
    int seen[4][4] = {{0}};
    size_t i = 0;
    cJSON_ArrayForEach(r, rows) {
        int from = atoi(cJSON_GetObjectItemCaseSensitive(r, "from")->valuestring) - 1;
        int to = atoi(cJSON_GetObjectItemCaseSensitive(r, "to")->valuestring) - 1;
        assert_true(from != to);
        seen[from][to]++;
        assert_string_equal(cJSON_GetObjectItemCaseSensitive(r, "kind")->valuestring,
                            to > from ? "up" : "down");
        assert_int_equal((int)test_num(r, "skip"), abs(to - from) - 1);
        const double temps[3] = {-10, 40, 90};
        assert_close(test_num(r, "oil_temperature"), temps[i % 3], 0.0);
        i++;
    }
    for (int f = 0; f < 4; f++) {
        for (int t = 0; t < 4; t++) {
            assert_int_equal(seen[f][t], f == t ? 0 : 3);
        }
    }
    cJSON_Delete(a);
}

/* A 422 whose errors name pointer and whose detail there contains text. */
static void expect_refusal(cJSON *g, const char *pointer, const char *text) {
    int st;
    cJSON *a = ask_gearbox(g, &st);
    assert_int_equal(st, 422);
    const cJSON *e;
    bool found = false;
    cJSON_ArrayForEach(e, cJSON_GetObjectItemCaseSensitive(a, "errors")) {
        const char *p = cJSON_GetObjectItemCaseSensitive(e, "pointer")->valuestring;
        const char *d = cJSON_GetObjectItemCaseSensitive(e, "detail")->valuestring;
        found |= strcmp(p, pointer) == 0 && strstr(d, text) != NULL;
    }
    if (!found) {
        char *s = cJSON_PrintUnformatted(a);
        print_error("wanted %s with \"%s\" in %s\n", pointer, text, s);
        cJSON_free(s);
        fail();
    }
    cJSON_Delete(a);
}

static cJSON *item(cJSON *g, const char *member, int i) {
    return cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(g, member), i);
}

static void add_mesh(cJSON *g, const char *a, const char *b, double ratio) {
    char m[160];
    snprintf(m, sizeof m, "{\"gears\":[\"%s\",\"%s\"],\"ratio\":%g}", a, b, ratio);
    cJSON_AddItemToArray(cJSON_GetObjectItemCaseSensitive(g, "meshes"), cJSON_Parse(m));
}

static void add_gear(cJSON *g, const char *name, const char *shaft, bool free) {
    char m[160];
    snprintf(m, sizeof m, "{\"name\":\"%s\",\"shaft\":\"%s\",\"mounting\":\"%s\"}", name, shaft,
             free ? "free" : "fixed");
    cJSON_AddItemToArray(cJSON_GetObjectItemCaseSensitive(g, "gears"), cJSON_Parse(m));
}

static cJSON *side(cJSON *g, int sync, int s) {
    return cJSON_GetArrayItem(
        cJSON_GetObjectItemCaseSensitive(item(g, "synchronizers", sync), "sides"), s);
}

/* A train that is not a tree of shafts is refused at the mesh that closes the loop, naming the
 * path its gears already turn together on; and the other topologies that make no gearbox. */
static void a_loop_is_refused_at_the_mesh_that_closes_it(void **state) {
    (void)state;
    cJSON *g = layshaft4(0.01, 1e-4, false);
    add_gear(g, "c_in2", "input", false);
    add_gear(g, "lay4", "layshaft", false);
    add_mesh(g, "c_in2", "lay4", 2.0); /* the input and layshaft meet twice */
    expect_refusal(g, "/meshes/4", "closes a loop");
    g = layshaft4(0.01, 1e-4, false);
    add_gear(g, "c_in2", "input", false);
    add_gear(g, "lay4", "layshaft", false);
    add_mesh(g, "c_in2", "lay4", 2.0);
    expect_refusal(g, "/meshes/4", "already turn together through mesh 0 (c_in-c_lay)");
    g = layshaft4(0.01, 1e-4, false); /* a gear fixed on the output meshing with the layshaft */
    add_gear(g, "out5", "output", false);
    add_gear(g, "lay5", "layshaft", false);
    add_mesh(g, "lay5", "out5", 1.0);
    expect_refusal(g, "/meshes/4", "turn with the output shaft output in neutral");
    g = layshaft4(0.01, 1e-4, false); /* two fixed gears of one shaft meshing */
    add_mesh(g, "lay1", "lay2", 1.0);
    expect_refusal(g, "/meshes/4", "which turn as one body");
    g = layshaft4(0.01, 1e-4, false); /* a free gear meshing with nothing */
    add_gear(g, "idle", "output", true);
    expect_refusal(g, "/gears/8", "turns with neither the input");
    g = layshaft4(0.01, 1e-4, false); /* a side engaging a gear fixed on its own shaft */
    add_gear(g, "fixed_out", "output", false);
    cJSON_ReplaceItemInObject(side(g, 1, 1), "gear", cJSON_CreateString("fixed_out"));
    expect_refusal(g, "/synchronizers/1/sides/1/gear", "already turns with the synchronizer's");
}

static void bad_members_are_refused_at_their_pointers(void **state) {
    (void)state;
    cJSON *g = layshaft4(0.01, 1e-4, false); /* a side engaging a gear on its own end */
    cJSON_ReplaceItemInObject(item(g, "synchronizers", 1), "shaft", cJSON_CreateString("layshaft"));
    expect_refusal(g, "/synchronizers/1/sides/1/gear", "same end of the train");
    g = layshaft4(0.01, 1e-4, false); /* two speeds with one ratio */
    cJSON_ReplaceItemInObject(item(g, "meshes", 3), "ratio", cJSON_CreateNumber(1.011));
    expect_refusal(g, "/synchronizers/1/sides/0/gear", "same ratio as speed 2");
    g = layshaft4(0.01, 1e-4, false); /* a reverse that is not one */
    cJSON_AddTrueToObject(side(g, 1, 0), "reverse");
    expect_refusal(g, "/synchronizers/1/sides/0/gear", "same way as the forward speed 1");
    g = layshaft4(0.01, 1e-4, false);
    cJSON_ReplaceItemInObject(item(g, "gears", 3), "shaft", cJSON_CreateString("main"));
    expect_refusal(g, "/gears/3/shaft", "names no shaft (the shafts are: input, layshaft, output)");
    g = layshaft4(0.01, 1e-4, false);
    cJSON_ReplaceItemInObject(item(g, "gears", 4), "name", cJSON_CreateString("g1"));
    expect_refusal(g, "/gears/4/name", "repeats the name of gear 3");
    g = layshaft4(0.01, 1e-4, false); /* a design out of range, at its own pointer */
    cJSON_ReplaceItemInObject(
        cJSON_GetObjectItemCaseSensitive(
            cJSON_GetObjectItemCaseSensitive(item(g, "synchronizers", 0), "actuation"), "cones"),
        "friction", cJSON_CreateNumber(0));
    expect_refusal(g, "/synchronizers/0/actuation/cones/friction", "greater than 0");
    g = layshaft4(0.01, 1e-4, false); /* a synchronizer's design no side uses is checked too */
    cJSON_AddItemToObject(
        side(g, 1, 0), "actuation",
        cJSON_Duplicate(cJSON_GetObjectItemCaseSensitive(item(g, "synchronizers", 1), "actuation"),
                        true));
    cJSON_AddItemToObject(
        side(g, 1, 1), "actuation",
        cJSON_Duplicate(cJSON_GetObjectItemCaseSensitive(item(g, "synchronizers", 1), "actuation"),
                        true));
    cJSON_AddNumberToObject(
        cJSON_GetObjectItemCaseSensitive(item(g, "synchronizers", 1), "actuation"), "colour", 1);
    expect_refusal(g, "/synchronizers/1/actuation/colour", "unknown member");
    g = layshaft4(0.01, 1e-4, false); /* a drag without oil */
    cJSON_AddItemToObject(item(g, "shafts", 1), "drag",
                          cJSON_Parse("{\"type\":\"viscous\",\"coefficient\":1e-5}"));
    expect_refusal(g, "/oil", "is required");
    g = layshaft4(0.01, 1e-4, false);
    with_oil(g, 1e-5, "[40, 400]");
    expect_refusal(g, "/oil/temperatures/1", "from -100 to 300");
    g = layshaft4(0.01, 1e-4, false); /* a table with a temperature axis out of order */
    with_oil(g, 1e-5, "[40]");
    cJSON_ReplaceItemInObject(
        item(g, "shafts", 0), "drag",
        cJSON_Parse("{\"type\":\"table\",\"temperature\":[0,40,20],\"speed\":[0,100],"
                    "\"torque\":[[1,2],[1,2],[1,2]]}"));
    expect_refusal(g, "/shafts/0/drag/temperature/2", "greater than the one before");
    g = layshaft4(0.01, 1e-4, false); /* a negative torque, named by its row and column */
    with_oil(g, 1e-5, "[40]");
    cJSON_ReplaceItemInObject(item(g, "shafts", 0), "drag",
                              cJSON_Parse("{\"type\":\"table\",\"temperature\":[0,40],\"speed\":"
                                          "[0,100,200],\"torque\":[[1,2,3],[1,-2,3]]}"));
    expect_refusal(g, "/shafts/0/drag/torque/1/1", "at least 0");
    g = layshaft4(0.01, 1e-4, false);
    cJSON_AddItemToObject(g, "shifts", cJSON_Parse("[{\"from\":\"1\",\"to\":\"7\"}]"));
    expect_refusal(g, "/shifts/0/to", "names no speed");
    g = layshaft4(0.01, 1e-4, false); /* a ratio from teeth needs teeth on both gears */
    cJSON_DeleteItemFromObject(item(g, "meshes", 1), "ratio");
    expect_refusal(g, "/meshes/1", "needs a ratio, or teeth");
}

/* Every row is /v1/plan's answer to its request, bit for bit, refused rows included (a cold oil
 * whose drag the cones of a downshift cannot overcome). */
static void every_row_is_the_plan_of_its_request(void **state) {
    (void)state;
    cJSON *g = layshaft4(0.01, 1e-4, true);
    with_oil(g, 2e-4, "[-30, 40, 90]");
    int st;
    cJSON *a = ask_gearbox(g, &st);
    assert_int_equal(st, 200);
    static const char *const figures[][2] = {
        {"t_s", "t_s"},
        {"friction_work", "actuation.thermal.friction_work"},
        {"energy_per_area", "actuation.thermal.energy_per_area"},
        {"safety_min", "actuation.blocking.safety_min"}};
    const cJSON *r;
    size_t refused = 0, solved = 0;
    cJSON_ArrayForEach(r, cJSON_GetObjectItemCaseSensitive(a, "rows")) {
        api_buf req; /* cJSON's own printer does not give every double back exactly */
        api_buf_init(&req);
        api_json_write(&req, cJSON_GetObjectItemCaseSensitive(r, "request"));
        api_response plan;
        api_handle(API_PLAN, req.data, req.len, NULL, &plan);
        cJSON *p = cJSON_ParseWithLength(plan.body.data, plan.body.len);
        assert_int_equal(plan.status, (int)test_num(r, "status"));
        if (plan.status == 200) {
            solved++;
            for (size_t f = 0; f < sizeof figures / sizeof figures[0]; f++) {
                const cJSON *v = cJSON_GetObjectItemCaseSensitive(r, figures[f][0]);
                if (!cJSON_IsNull(v)) {
                    assert_true(test_num(r, figures[f][0]) == test_num(p, figures[f][1]));
                }
            }
        } else {
            refused++;
            char *want = cJSON_PrintUnformatted(p);
            char *got = cJSON_PrintUnformatted(cJSON_GetObjectItemCaseSensitive(r, "error"));
            assert_string_equal(got, want);
            cJSON_free(want);
            cJSON_free(got);
        }
        cJSON_Delete(p);
        api_response_free(&plan);
        api_buf_free(&req);
    }
    assert_true(refused > 0 && solved > refused);
    assert_true(test_num(a, "counts.not_synchronized") == (double)refused);
    cJSON_Delete(a);
}

/* A reverse through an idler shaft turns the output against the forward speeds: its ratio is
 * negative, "all" leaves it out, a list may shift into it. An internal mesh keeps the sense. */
static void a_reverse_turns_the_output_the_other_way(void **state) {
    (void)state;
    cJSON *g = layshaft4(0.01, 1e-4, false);
    cJSON_AddItemToArray(cJSON_GetObjectItemCaseSensitive(g, "shafts"),
                         cJSON_Parse("{\"name\":\"idler\",\"inertia\":0.001}"));
    add_gear(g, "lay_r", "layshaft", false);
    add_gear(g, "idle", "idler", false);
    add_gear(g, "gr", "output", true);
    add_mesh(g, "lay_r", "idle", 1.2); /* lay -> idler -> reverse gear: one mesh more */
    add_mesh(g, "idle", "gr", 1.5);
    cJSON *sync = cJSON_Parse("{\"name\":\"SR\",\"shaft\":\"output\",\"ring_inertia\":1e-4,"
                              "\"actuation\":{\"shift_force\":300,\"cones\":{\"count\":1,"
                              "\"mean_radius\":0.04,\"half_angle\":0.1134,\"friction\":0.1}},"
                              "\"sides\":[{\"speed\":\"R\",\"gear\":\"gr\",\"reverse\":true}]}");
    cJSON_AddItemToArray(cJSON_GetObjectItemCaseSensitive(g, "synchronizers"), sync);
    cJSON *all = cJSON_Duplicate(g, true);
    int st;
    cJSON *a = ask_gearbox(all, &st);
    assert_int_equal(st, 200);
    /* omega_in / omega_out = 2 (constant) * 1.2 * 1.5, the sense reversed by the idler */
    assert_close(test_num(a, "speeds.4.ratio"), -2.0 * 1.2 * 1.5, 1e-15);
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(a, "rows")), 12);
    cJSON_Delete(a);
    cJSON_AddItemToObject(g, "shifts", cJSON_Parse("[{\"from\":\"1\",\"to\":\"R\"}]"));
    a = ask_gearbox(g, &st);
    assert_int_equal(st, 200);
    /* the reverse gear turns backwards at omega_in / 3.6 while its sleeve turns with the output */
    const cJSON *r = row_of(a, "1", "R");
    assert_close(test_num(r, "speed.gear"), -100.0 * ratio4[0] / 3.6, 1e-14);
    assert_close(test_num(r, "speed.difference"), -100.0 * ratio4[0] / 3.6 - 100.0, 1e-14);
    cJSON_Delete(a);
    /* an internal constant mesh turns the layshaft's speeds against the direct 4th: refused */
    g = layshaft4(0.01, 1e-4, false);
    cJSON_AddTrueToObject(item(g, "meshes", 0), "internal");
    expect_refusal(g, "/synchronizers/1/sides/1/gear",
                   "turns the output the other way than speed 1");
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(one_to_two_needs_77_102_rad_s_and_121_52_j),
        cmocka_unit_test(reflected_inertia_of_every_gear_equals_a_hand_built_sum),
        cmocka_unit_test(viscosity_at_80_degrees_is_9_116_by_din_51563),
        cmocka_unit_test(drag_speeds_upshifts_and_slows_downshifts_by_its_mean),
        cmocka_unit_test(drag_over_the_ramp_equals_a_quadrature_of_the_laws),
        cmocka_unit_test(all_shifts_are_every_up_down_and_skip_shift),
        cmocka_unit_test(a_loop_is_refused_at_the_mesh_that_closes_it),
        cmocka_unit_test(bad_members_are_refused_at_their_pointers),
        cmocka_unit_test(every_row_is_the_plan_of_its_request),
        cmocka_unit_test(a_reverse_turns_the_output_the_other_way),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
