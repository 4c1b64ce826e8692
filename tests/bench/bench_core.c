/* bench_core.c - ns per solve, per trajectory sample and per encoded number; prints, asserts
 * nothing. */
#include "../../api/api.h"
#include "../../api/request/api_request.h"
#include "../../core/sync.h"
#include "../../service/base/svc_base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* The best of 7 rounds of `reps` calls: ns per call. */
#define MEASURE(result, reps, ...)                                                                 \
    do {                                                                                           \
        double best_ = INFINITY;                                                                   \
        for (int round_ = 0; round_ < 7; round_++) {                                               \
            double t0_ = now_ns();                                                                 \
            for (long rep_ = 0; rep_ < (reps); rep_++) {                                           \
                __VA_ARGS__;                                                                       \
            }                                                                                      \
            double dt_ = (now_ns() - t0_) / (double)(reps);                                        \
            best_ = dt_ < best_ ? dt_ : best_;                                                     \
        }                                                                                          \
        (result) = best_;                                                                          \
    } while (0)

static volatile double sink;

typedef struct {
    const char *name;
    sync_term v[4], d[1], f[1];
    size_t nv;
    double *tt, *tv, *cum;
    sync_system sys;
} scenario;

static void build(scenario *s, int kind) {
    memset(s, 0, sizeof *s);
    s->v[0] = (sync_term){.kind = SYNC_TERM_CONSTANT, .u.constant.value = 5.0};
    s->d[0] = (sync_term){.kind = SYNC_TERM_CONSTANT, .u.constant.value = 1.0};
    s->f[0] = (sync_term){.kind = SYNC_TERM_CONSTANT, .u.constant.value = 60.0};
    s->nv = 1;
    s->name = "constant";
    if (kind == 1) {
        s->name = "3-harmonic";
        s->v[1] = (sync_term){.kind = SYNC_TERM_HARMONIC, .u.harmonic = {8.0, 150.0, 0.3}};
        s->v[2] = (sync_term){.kind = SYNC_TERM_HARMONIC, .u.harmonic = {4.0, 420.0, -1.0}};
        s->v[3] = (sync_term){.kind = SYNC_TERM_HARMONIC, .u.harmonic = {2.0, 1100.0, 2.0}};
        s->nv = 4;
    } else if (kind == 2) {
        s->name = "1000-point table";
        size_t n = 1000;
        s->tt = malloc(n * sizeof(double));
        s->tv = malloc(n * sizeof(double));
        s->cum = malloc(2 * n * sizeof(double));
        for (size_t i = 0; i < n; i++) {
            s->tt[i] = 1e-4 * (double)i;
            s->tv[i] = 1.0 + 0.3 * sin(0.05 * (double)i);
        }
        s->d[0] = (sync_term){.kind = SYNC_TERM_TABLE};
        s->d[0].u.table.t = s->tt;
        s->d[0].u.table.value = s->tv;
        s->d[0].u.table.n = s->d[0].u.table.n_value = n;
        s->d[0].u.table.cum1 = s->cum;
        s->d[0].u.table.cum2 = s->cum + n;
        sync_term_prepare(&s->d[0]);
    }
    for (size_t i = 0; i < s->nv; i++) { /* as the API's decoder prepares every term */
        sync_term_prepare(&s->v[i]);
    }
    s->sys = (sync_system){.inertia_sleeve = 0.05,
                           .inertia_ring = 0.001,
                           .inertia_gear = 0.01,
                           .omega = 100.0,
                           .ring_ratio = 1.2,
                           .gear_step = 1.5,
                           .vehicle = {s->v, s->nv},
                           .drag = {s->d, 1},
                           .control = {s->f, 1}};
}

static char *plan_json(int samples, int kind) {
    char *b = malloc(4096);
    const char *vehicle =
        kind == 1
            ? "[5,{\"type\":\"harmonic\",\"amplitude\":8,\"angular_frequency\":150,\"phase\":0.3},"
              "{\"type\":\"harmonic\",\"amplitude\":4,\"angular_frequency\":420,\"phase\":-1},"
              "{\"type\":\"harmonic\",\"amplitude\":2,\"angular_frequency\":1100,\"phase\":2}]"
            : "5";
    snprintf(b, 4096,
             "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":100,"
             "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":%s,\"drag\":1,"
             "\"control\":60},"
             "\"samples\":%d}",
             vehicle, samples);
    return b;
}

static char *read_file(const char *path, size_t *len) {
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        return NULL;
    }
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    *len = b ? fread(b, 1, (size_t)n, f) : 0;
    fclose(f);
    return b;
}

/* Large requests on one thread and shared over a pool of 2, side by side: ms (best of 15) and the
 * speed-up; the answers must be byte-identical. */
static int threads_section(const char *dir) {
    static const struct {
        const char *file;
        api_endpoint ep;
    } large[4] = {{"large-sweep.json", API_SWEEP},
                  {"large-batch.json", API_BATCH},
                  {"large-tolerance.json", API_TOLERANCE},
                  {"large-gearbox.json", API_GEARBOX}}; /* 6 speeds, 30 shifts, 3 oils */
    svc_pool pool;
    svc_pool_start(&pool, 2);
    api_limits one = api_limits_default(), two = one;
    one.max_request_seconds = two.max_request_seconds = 0.0; /* the whole request, always */
    two.executor = &pool.executor;
    printf("threads\trequest\tms_1_thread\tms_%zu_threads\tspeedup\tidentical\n",
           pool.executor.workers);
    int rc = 0;
    for (int k = 0; k < 4; k++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", dir, large[k].file);
        size_t len;
        char *body = read_file(path, &len);
        if (body == NULL) {
            fprintf(stderr, "cannot read %s\n", path);
            rc = 1;
            break;
        }
        api_response r1, r2;
        api_handle(large[k].ep, body, len, &one, &r1);
        api_handle(large[k].ep, body, len, &two, &r2);
        bool same = r1.status == 200 && r2.status == 200 && r1.body.len == r2.body.len &&
                    memcmp(r1.body.data, r2.body.data, r1.body.len) == 0;
        api_response_free(&r1);
        api_response_free(&r2);
        double t1 = INFINITY, t2 = INFINITY;
        for (int round = 0; round < 15; round++) { /* alternate, so that both see the same load */
            api_response r;
            double t0 = now_ns();
            api_handle(large[k].ep, body, len, &one, &r);
            t1 = fmin(t1, now_ns() - t0);
            api_response_free(&r);
            t0 = now_ns();
            api_handle(large[k].ep, body, len, &two, &r);
            t2 = fmin(t2, now_ns() - t0);
            api_response_free(&r);
        }
        printf("threads\t%s\t%.1f\t%.1f\t%.2f\t%s\n", large[k].file, t1 / 1e6, t2 / 1e6, t1 / t2,
               same ? "yes" : "NO");
        rc |= !same;
        free(body);
    }
    svc_pool_stop(&pool);
    return rc;
}

/* The coupled model's bench: the brass example (a 20-point mu(v, T) table, the thermal model),
 * the core's solve alone and the whole request with a 101-instant trajectory; then a 1000-sample
 * tolerance study of it on one thread and on two. */
/* One request on one thread and on two (alternating, so that both see the same load), the best
 * of three each: "threads<TAB>label<TAB>ms<TAB>ms<TAB>ratio<TAB>same bytes"; 1 when they differ. */
static int one_vs_two(api_endpoint ep, const char *body, const char *label) {
    svc_pool pool;
    svc_pool_start(&pool, 2);
    api_limits one = api_limits_default(), two = one;
    one.max_request_seconds = two.max_request_seconds = 0.0;
    two.executor = &pool.executor;
    double t1 = INFINITY, t2 = INFINITY;
    bool same = true;
    for (int round = 0; round < 3; round++) {
        api_response a, b;
        double t0 = now_ns();
        api_handle(ep, body, strlen(body), &one, &a);
        t1 = fmin(t1, now_ns() - t0);
        t0 = now_ns();
        api_handle(ep, body, strlen(body), &two, &b);
        t2 = fmin(t2, now_ns() - t0);
        if (a.status != 200) {
            fprintf(stderr, "%s: %d %.300s\n", label, a.status, a.body.data);
        }
        same &= a.status == 200 && b.status == 200 && a.body.len == b.body.len &&
                memcmp(a.body.data, b.body.data, a.body.len) == 0;
        api_response_free(&a);
        api_response_free(&b);
    }
    svc_pool_stop(&pool);
    printf("threads\t%s\t%.1f\t%.1f\t%.2f\t%s\n", label, t1 / 1e6, t2 / 1e6, t1 / t2,
           same ? "yes" : "NO");
    return same ? 0 : 1;
}

static const char coupled_plan[] =
    "{\"dynamics\":\"coupled\",\"inertia\":{\"sleeve\":4.0,\"ring\":0.004,\"gear\":0.35},"
    "\"speed\":{\"omega\":160.0,\"ring_ratio\":1.0,\"gear_step\":1.5},\"loads\":{\"vehicle\":"
    "20.0,\"drag\":4.0},\"actuation\":{\"shift_force\":[{\"type\":\"table\",\"t\":[0,0.015,2],"
    "\"value\":[0,2500,2500]}],\"cones\":{\"count\":1,\"mean_radius\":0.080,\"half_angle\":"
    "0.1222,\"width\":0.015,\"friction\":{\"law\":\"table\",\"speed\":[0,1,2,4,8],"
    "\"temperature\":[40,100,200,300],\"value\":[[0.118,0.114,0.104,0.090],[0.112,0.109,0.100,"
    "0.087],[0.107,0.104,0.096,0.084],[0.101,0.099,0.092,0.081],[0.095,0.093,0.087,0.077]]}},"
    "\"blocker\":{\"chamfer_angle\":1.0472,\"pitch_radius\":0.085,\"friction\":0.08},"
    "\"thermal\":{\"oil\":80.0,\"ring\":{\"mass\":0.30,\"specific_heat\":380.0,\"effusivity\":"
    "18850.0},\"gear\":{\"effusivity\":12880.0}}},\"samples\":%d%s}";

static int coupled_section(void) {
    char body[4096];
    printf("coupled\tscenario\tus\n");
    snprintf(body, sizeof body, coupled_plan, 0, "");
    api_request_ctx c;
    api_limits lim = api_limits_default();
    api_ctx_init(&c, &lim, "");
    api_request req;
    cJSON *root = cJSON_Parse(body);
    if (root == NULL || !api_decode_request(&c.dec, root, API_KIND_PLAN, &req)) {
        fprintf(stderr, "coupled: the request does not decode\n");
        return 1;
    }
    sync_coupled m = api_coupled_model(&req);
    sync_coupled_options o = {.horizon = 60.0};
    sync_coupled_plan p;
    double us;
    MEASURE(us, 200, {
        sync_coupled_solve(&m, &o, &p, NULL);
        sink = p.t_s;
    });
    printf("coupled\t20-point mu(v,T) table + temperature: the solve\t%.1f\n", us / 1000.0);
    printf("coupled\tits integrator steps\t%ld\n", p.steps);
    api_ctx_free(&c);
    cJSON_Delete(root);
    snprintf(body, sizeof body, coupled_plan, 101, "");
    api_response r;
    MEASURE(us, 200, {
        api_handle(API_PLAN, body, strlen(body), NULL, &r);
        sink = (double)r.body.len;
        api_response_free(&r);
    });
    printf("coupled\tthe same, decode + solve + 101 instants + encode\t%.1f\n", us / 1000.0);
    /* 1000 samples: mean radius, oil temperature and the gear's inertia scattered */
    snprintf(body, sizeof body, coupled_plan, 0,
             ",\"tolerances\":[{\"parameter\":\"/actuation/cones/mean_radius\",\"minus\":0.001,"
             "\"plus\":0.001},{\"parameter\":\"/actuation/thermal/oil\",\"minus\":20,\"plus\":20},"
             "{\"parameter\":\"/inertia/gear\",\"minus\":0.02,\"plus\":0.02}],\"count\":1000");
    return one_vs_two(API_TOLERANCE, body, "coupled tolerance, 1000 samples");
}

/* A 4-variable optimisation (api/examples/optimize-triple-cone-ramp.json: mean radius, cone angle,
 * width and the cone count 1..3, 4 starts each: 12 SLSQP runs through the inverse), on one
 * thread and on two, the answers compared byte for byte. Target: <= 1 s on two threads. */
static const char optimize_body[] =
    "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":100.0,"
    "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":5.0,\"drag\":1.0},"
    "\"actuation\":{\"shift_force\":[{\"type\":\"table\",\"t\":[0.0,0.02,1.0],\"value\":[0.0,"
    "300.0,300.0]}],\"linkage\":{\"ratio\":1.5,\"efficiency\":0.92},\"cones\":{\"count\":3,"
    "\"mean_radius\":0.036,\"half_angle\":0.1134,\"friction\":0.09,\"width\":0.006},"
    "\"blocker\":{\"chamfer_angle\":1.0472,\"pitch_radius\":0.042,\"friction\":0.10},"
    "\"limits\":{\"pressure\":3.0e6,\"energy_per_area\":25000.0}},\"samples\":11,"
    "\"optimize\":{\"objective\":{\"minimize\":\"shift_force\",\"target\":{\"t_s\":0.1}},"
    "\"variables\":[{\"parameter\":\"/actuation/cones/mean_radius\",\"min\":0.03,\"max\":0.042},"
    "{\"parameter\":\"/actuation/cones/half_angle\",\"min\":0.09,\"max\":0.14},"
    "{\"parameter\":\"/actuation/cones/width\",\"min\":0.004,\"max\":0.008},"
    "{\"parameter\":\"/actuation/cones/count\",\"min\":1,\"max\":3,\"integer\":true}],"
    "\"constraints\":[{\"figure\":\"self_release\",\"min\":0.015},{\"figure\":"
    "\"blocking_safety\",\"min\":1.2}],\"starts\":4,\"seed\":1}}";

static char *slurp(const char *path);

/* Then one synchronizer over its two shifts (api/examples/optimize-gearbox-s12.json: S1/2 of the
 * layshaft box, 1 -> 2 and 2 -> 1 at three oil temperatures; shift force, cone radius, angle and
 * width; 8 SLSQP runs, each point a whole /v1/gearbox answer). Target: <= 1 s on two threads. */
static int optimize_section(void) {
    int rc = one_vs_two(API_OPTIMIZE, optimize_body,
                        "optimize, 4 variables, 12 runs (target <= 1000 ms on 2)");
    char *gearbox = slurp("api/examples/optimize-gearbox-s12.json");
    if (gearbox == NULL) {
        fprintf(stderr, "cannot read api/examples/optimize-gearbox-s12.json (run from the top)\n");
        return 1;
    }
    rc |= one_vs_two(API_OPTIMIZE, gearbox,
                     "optimize S1/2 over its 2 shifts x 3 oil temperatures, 4 variables, 8 runs "
                     "(target <= 1000 ms on 2)");
    free(gearbox);
    return rc;
}

/* A file's bytes, NUL-terminated (the caller frees); NULL when it cannot be read. */
static char *slurp(const char *path) {
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        return NULL;
    }
    char *b = malloc(1 << 16);
    size_t n = b ? fread(b, 1, (1 << 16) - 1, f) : 0;
    fclose(f);
    if (b != NULL) {
        b[n] = '\0';
    }
    return b;
}

/* One whole shift (the single-cone example: seven phases, CVODES between, the plan in phase 3):
 * the answer without trajectory (about the core alone), with its 21 rows per phase, and a
 * position of the second bump's distribution (72 positions over a pitch). */
static int shift_section(void) {
    printf("shift\tscenario\tus_per_shift\n");
    static const char *const files[2] = {"api/examples/shift-single-cone.json",
                                         "api/examples/shift-bump-distribution.json"};
    for (int k = 0; k < 2; k++) {
        char *body = slurp(files[k]);
        if (body == NULL) {
            fprintf(stderr, "cannot read %s (run from the repository's top)\n", files[k]);
            return 1;
        }
        for (int rows = 0; rows < 2; rows++) {
            char *s = strstr(body, "\"samples\": 21");
            if (s != NULL) {
                memcpy(s, rows ? "\"samples\": 21" : "\"samples\":  0", 13);
            }
            api_response r;
            double us;
            long reps = k == 0 ? 400 : 10;
            int status = 0;
            MEASURE(us, reps, {
                api_handle(API_SHIFT, body, strlen(body), NULL, &r);
                status = r.status;
                api_response_free(&r);
            });
            if (status != 200) {
                fprintf(stderr, "shift %s: status %d\n", files[k], status);
                return 1;
            }
            if (k == 0) {
                printf("shift\t%s\t%.1f\n", rows ? "single cone, 21 rows a phase" : "single cone",
                       us / 1000.0);
            } else if (rows) {
                printf("shift\tdistribution, per position\t%.1f\n", us / 1000.0 / 73.0);
            }
        }
        free(body);
    }
    return 0;
}

int main(int argc, char **argv) {
    printf("solve\tscenario\tns_per_plan\tns_per_ts_only\n");
    sync_options opt = {.split = SYNC_SPLIT_CONSTANT, .horizon = 60.0};
    for (int kind = 0; kind < 3; kind++) {
        scenario s;
        build(&s, kind);
        sync_plan p;
        double full, ts_only, t;
        long reps = kind == 0 ? 200000 : kind == 1 ? 2000 : 200;
        MEASURE(full, reps, {
            sync_plan_solve(&s.sys, &opt, &p, NULL);
            sink = p.t_s;
        });
        MEASURE(ts_only, reps * 5, {
            sync_solve_time(&s.sys, 60.0, false, &t, NULL);
            sink = t;
        });
        printf("solve\t%s\t%.0f\t%.0f\n", s.name, full, ts_only);
        if (kind == 1) { /* the whole plan and its 101-instant trajectory, as /v1/plan computes */
            double with_samples, t101[101], loads[9 * 101];
            sync_combo c[8];
            MEASURE(with_samples, reps, {
                sync_plan_solve(&s.sys, &opt, &p, NULL);
                for (int q = 0; q < 8; q++) {
                    c[q] = sync_plan_combo(&p, (sync_quantity)q);
                }
                for (int i = 0; i < 101; i++) {
                    t101[i] = p.t_s * (double)i / 100.0;
                }
                sync_loads_sample(&s.sys, t101, 101, loads);
                double acc = 0.0;
                for (int i = 0; i < 101; i++) {
                    for (int q = 0; q < 8; q++) {
                        acc += sync_combo_from_loads(&c[q], t101[i], loads + 9 * i);
                    }
                }
                sink = acc;
            });
            printf("solve\t3-harmonic + 101 instants\t%.0f\t-\n", with_samples);
        }
        if (kind == 1) { /* a trajectory instant: the loads once, then the eight columns */
            double per, t101[101], loads[9 * 101];
            sync_combo c[8];
            for (int q = 0; q < 8; q++) {
                c[q] = sync_plan_combo(&p, (sync_quantity)q);
            }
            for (int i = 0; i < 101; i++) {
                t101[i] = p.t_s * (double)i / 100.0;
            }
            MEASURE(per, 200, {
                double acc = 0.0;
                sync_loads_sample(&s.sys, t101, 101, loads);
                for (int i = 0; i < 101; i++) {
                    for (int q = 0; q < 8; q++) {
                        acc += sync_combo_from_loads(&c[q], t101[i], loads + 9 * i);
                    }
                }
                sink = acc;
            });
            printf("sample\t3-harmonic\t%.0f\n", per / 101.0);
        }
        free(s.tt);
        free(s.tv);
        free(s.cum);
    }
    printf("encode\tsamples\tus_per_plan\tns_per_number\tbytes\n");
    int sizes[2] = {101, 10000};
    for (int i = 0; i < 2; i++) {
        char *body = plan_json(sizes[i], 0);
        api_response r;
        size_t bytes = 0;
        double us;
        long reps = sizes[i] == 101 ? 2000 : 40;
        MEASURE(us, reps, {
            api_handle(API_PLAN, body, strlen(body), NULL, &r);
            bytes = r.body.len;
            api_response_free(&r);
        });
        /* numbers in a plan: 9 trajectory columns plus the scalars (about 30) */
        double numbers = 9.0 * sizes[i] + 30.0;
        printf("encode\t%d\t%.1f\t%.1f\t%zu\n", sizes[i], us / 1000.0, us / numbers, bytes);
        free(body);
    }
    char buf[API_DOUBLE_MAX];
    double per, x = 0.1234567890123;
    MEASURE(per, 1000000, {
        x = x * 1.0000001 + 1e-9;
        sink = (double)api_format_double(x, buf);
    });
    printf("number\tformat\t%.1f\n", per);
    MEASURE(per, 1000000, {
        x = x * 1.0000001 + 1e-9;
        sink = (double)snprintf(buf, sizeof buf, "%.17g", x);
    });
    printf("number\tsnprintf %%.17g\t%.1f\n", per);

    /* a tolerance study's cost per sample: 2000 Latin hypercube samples of two members, with
     * constant loads (eq. 20 per sample), a 3-harmonic vehicle load, and a design (cones and
     * blocker: a whole plan and its thermal figures per sample) */
    printf("tolerance\tscenario\tus_per_sample\n");
    static const char *const tol[3][2] = {
        {"constant", "\"loads\":{\"vehicle\":5,\"drag\":1,\"control\":60}"},
        {"3-harmonic",
         "\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\",\"amplitude\":8,\"angular_frequency\":"
         "150,\"phase\":0},{\"type\":\"harmonic\",\"amplitude\":3,\"angular_frequency\":410},{"
         "\"type\":"
         "\"harmonic\",\"amplitude\":2,\"angular_frequency\":900}],\"drag\":1,\"control\":60}"},
        {"design",
         "\"loads\":{\"vehicle\":5,\"drag\":1},\"actuation\":{\"shift_force\":400,\"cones\":{"
         "\"count\":1,\"mean_radius\":0.04,\"half_angle\":0.1134,\"friction\":0.1,\"width\":"
         "0.008},\"blocker\":{\"chamfer_angle\":1.0472,\"pitch_radius\":0.045,\"friction\":0.1}}"}};
    static const char *const tol_params[3] = {"/loads/control", "/loads/control",
                                              "/actuation/cones/friction"};
    static const double tol_width[3] = {5.0, 5.0, 0.02};
    for (int k = 0; k < 3; k++) {
        char req[2048];
        snprintf(req, sizeof req,
                 "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{"
                 "\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5},%s,\"samples\":0,"
                 "\"tolerances\":[{\"parameter\":\"%s\",\"minus\":%g,\"plus\":%g},{"
                 "\"parameter\":\"/inertia/sleeve\",\"minus\":0.002,\"plus\":0.002}],"
                 "\"count\":2000,\"seed\":1}",
                 tol[k][1], tol_params[k], tol_width[k], tol_width[k]);
        double us = INFINITY; /* best of 5 studies */
        for (int round = 0; round < 5; round++) {
            double t0 = now_ns();
            api_response r;
            api_handle(API_TOLERANCE, req, strlen(req), NULL, &r);
            us = fmin(us, (now_ns() - t0) / 1000.0 / 2000.0);
            if (r.status != 200) {
                fprintf(stderr, "tolerance %s: status %d\n", tol[k][0], r.status);
                return 1;
            }
            api_response_free(&r);
        }
        printf("tolerance\t%s\t%.2f\n", tol[k][0], us);
    }
    int rc = coupled_section() | optimize_section() | shift_section();
    return (argc > 1 ? threads_section(argv[1]) : 0) | rc;
}
