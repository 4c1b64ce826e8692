/* api_answer_size.c - how large an answer can be, from what its request asks, before any work. */
#include "api_endpoints.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/*
 * Bytes of the widest number syncplan prints (-2.2250738585072014e-308, 24 characters) and its
 * separator; of a point of an SVG polyline ("x,y "), and of a dot or a heat map cell; and what
 * an answer has besides its arrays (members, warnings, design figures, an SVG's axes, ticks and
 * legends). Upper bounds: an answer is never larger than its bound.
 */
#define NUMBER     25
#define SVG_POINT  (2 * NUMBER + 1)
#define SVG_DOT    80
#define SVG_CELL   140
#define SVG_CROSS  320 /* a refused plan's cross, its title and its name in the legend */
#define PLAN_FIXED 8192
#define SVG_FIXED  24576
#define GRADIENT   96   /* a gradient member: its pointer and its number, per number of the plan */
#define PROBLEM    1024 /* a listed point problem of a sweep: index, reason, pointer, detail */
#define CSV_PLAN   (13 * NUMBER + 2)
#define CSV_POINT  (3 * NUMBER + 24)
#define BATCH_ROW  256
#define PARAMETER  320 /* a toleranced parameter's linear estimate */
#define REASONS    192 /* a tolerance sample's failure reasons, all of them joined by ; */
/* A gearbox's row: five names (each at most API_GEARBOX_NAME_MAX bytes, escaped up to six times
 * as long) and its numbers, plus in JSON its plan's warnings or problem document; with
 * "requests", its plan request (the side's actuation, whose members take at most PER_NUMBER
 * bytes for each of its numbers). The rest: the speeds, the worst rows, warnings. */
#define GB_NAME        (6 * API_GEARBOX_NAME_MAX + 3)
#define GB_ROW_JSON    (5 * GB_NAME + 16 * NUMBER + 6144)
#define GB_ROW_REQUEST 1024
#define GB_ROW_CSV     (5 * GB_NAME + 14 * NUMBER + 128)
#define GB_ROW_SVG     (2 * GB_NAME + 6 * 1024)
#define GB_FIXED       (SYNC_GEARBOX_MAX_SPEEDS * (3 * GB_NAME + 256) + 65536)
#define PER_NUMBER     (NUMBER + 80)
#define SHIFT_FIXED    16384 /* a shift's phases, peaks, impacts, phase 3's plan and warnings */
#define SHIFT_COLUMNS  11    /* of its trajectory (and CSV) rows */
#define SHIFT_SERIES   5     /* of its figure: two forces over the travel, three speeds */
#define SHIFT_POINT    (6 * NUMBER) /* a sweep point's shift member: six figures */
#define SUMMARY        2048         /* a summary: statistics, percentiles, a 20-bin histogram */

static const cJSON *member(const cJSON *o, const char *k) {
    return cJSON_IsObject(o) ? cJSON_GetObjectItemCaseSensitive(o, k) : NULL;
}

/* A count a request gives (samples, points, count): its value when it is a plausible one, else
 * the default the decoder would use (a bad value is refused there, after this bound). */
static size_t count_of(const cJSON *n, size_t fallback) {
    if (!cJSON_IsNumber(n) || !(n->valuedouble >= 0.0) || n->valuedouble > 1e15) {
        return fallback;
    }
    return (size_t)n->valuedouble;
}

/* Numbers in a JSON value: what a gradient can have a member for. */
static size_t numbers_in(const cJSON *n) {
    if (cJSON_IsNumber(n)) {
        return 1;
    }
    size_t k = 0;
    const cJSON *c;
    cJSON_ArrayForEach(c, n) {
        k += numbers_in(c);
    }
    return k;
}

/* The bytes of a JSON value written back (the optimum of /v1/optimize): numbers at their widest,
 * strings and keys with every byte escaped (\u00XX), brackets and separators. */
static size_t json_bytes(const cJSON *n) {
    if (cJSON_IsString(n)) {
        return 6 * strlen(n->valuestring) + 2;
    }
    if (!cJSON_IsArray(n) && !cJSON_IsObject(n)) {
        return NUMBER;
    }
    size_t k = 2;
    const cJSON *c;
    cJSON_ArrayForEach(c, n) {
        k += json_bytes(c) + 1 + (c->string != NULL ? 6 * strlen(c->string) + 3 : 0);
    }
    return k;
}

/* What makes the bound up, for the refusal's detail: written only when asked for (why set). */
#define SAY(...)                                                                                   \
    do {                                                                                           \
        if (why != NULL) {                                                                         \
            snprintf(why, size, __VA_ARGS__);                                                      \
        }                                                                                          \
    } while (0)

/* a + b, or SIZE_MAX when it overflows (so that the limit refuses it) */
static size_t add(size_t a, size_t b) {
    return a > SIZE_MAX - b ? SIZE_MAX : a + b;
}
static size_t mul(size_t a, size_t b) {
    return b != 0 && a > SIZE_MAX / b ? SIZE_MAX : a * b;
}

/* One plan object's answer; *samples gets its trajectory's samples. */
static size_t plan_bound(const cJSON *plan, api_format fmt, size_t *samples) {
    *samples = count_of(member(plan, "samples"), 101);
    /* the coupled model's trajectory has 14 columns (slip, friction, power, two temperatures)
     * and a summary per repeated shift */
    const cJSON *dyn = member(plan, "dynamics");
    bool coupled = cJSON_IsString(dyn) && strcmp(dyn->valuestring, "coupled") == 0;
    size_t shifts = coupled ? count_of(member(plan, "repeat"), 1) : 0;
    switch (fmt) {
        case API_FORMAT_CSV:
            return add(512, mul(*samples, coupled ? CSV_PLAN + CSV_PLAN / 13 + 1 : CSV_PLAN));
        case API_FORMAT_SVG:
            return add(SVG_FIXED, mul(*samples > API_FIGURE_SAMPLES ? *samples : API_FIGURE_SAMPLES,
                                      API_FIGURE_SERIES * SVG_POINT));
        default:
            break;
    }
    size_t b =
        add(add(PLAN_FIXED, mul(shifts, 16 * NUMBER)), mul(*samples, (coupled ? 14 : 9) * NUMBER));
    if (cJSON_IsTrue(member(plan, "gradient"))) {
        b = add(b, mul(numbers_in(plan), GRADIENT));
    }
    return b;
}

/* A sweep axis's values: given as values, or by count. */
static size_t axis_count(const cJSON *axis) {
    const cJSON *values = member(axis, "values");
    if (cJSON_IsArray(values)) {
        return (size_t)cJSON_GetArraySize(values);
    }
    return count_of(member(axis, "count"), 0);
}

/* The trajectory rows of a shift (seven phases of shift.samples) and the positions of its
 * second-bump distribution (0 without one). */
static size_t shift_rows(const cJSON *root, size_t *positions) {
    const cJSON *sh = member(root, "shift"), *pos = member(member(sh, "dog"), "position");
    *positions =
        cJSON_IsObject(pos) ? count_of(member(pos, "samples"), API_DEFAULT_BUMP_POSITIONS) : 0;
    return mul(SYNC_PHASES, count_of(member(sh, "samples"), API_DEFAULT_SHIFT_SAMPLES));
}

static size_t shift_bound(const cJSON *root, api_format fmt, char *why, size_t size) {
    size_t positions, rows = shift_rows(root, &positions);
    SAY("%zu trajectory rows x %d columns, %zu positions of the second bump", rows,
        fmt == API_FORMAT_SVG ? SHIFT_SERIES : SHIFT_COLUMNS, positions);
    switch (fmt) {
        case API_FORMAT_CSV:
            return add(512, mul(rows, SHIFT_COLUMNS * NUMBER + 2));
        case API_FORMAT_SVG:
            return add(add(SVG_FIXED, mul(rows, SHIFT_SERIES * SVG_POINT)),
                       add(SYNC_PHASES * 512, mul(positions, SVG_POINT + SVG_DOT)));
        default:
            return add(add(SHIFT_FIXED + 2 * SUMMARY, mul(rows, SHIFT_COLUMNS * NUMBER)),
                       mul(positions, 2 * NUMBER + 16));
    }
}

static size_t sweep_bound(const cJSON *root, api_format fmt, const api_limits *lim, char *why,
                          size_t size) {
    const cJSON *sw = member(root, "sweep");
    size_t n0 = 0, n1 = 0, axes = cJSON_IsArray(sw) ? (size_t)cJSON_GetArraySize(sw) : 1;
    if (cJSON_IsArray(sw)) {
        n0 = axis_count(cJSON_GetArrayItem(sw, 0));
        n1 = axes > 1 ? axis_count(cJSON_GetArrayItem(sw, 1)) : 0;
    } else {
        n0 = axis_count(sw);
    }
    size_t points = axes > 1 ? mul(n0, n1) : n0;
    bool shift = member(root, "shift") != NULL; /* every point a whole shift */
    SAY("%zu points%s", points, shift ? " (shifts)" : "");
    switch (fmt) {
        case API_FORMAT_CSV:
            return add(256, mul(points, CSV_POINT));
        case API_FORMAT_SVG:
            return add(SVG_FIXED,
                       mul(points, axes > 1 ? SVG_CELL : (shift ? 4 : 1) * (SVG_POINT + SVG_DOT)));
        default:
            return add(add(2048 + PROBLEM * lim->max_problems, mul(n0 + n1, NUMBER)),
                       mul(points, 2 * NUMBER + (shift ? SHIFT_POINT : 0)));
    }
}

/* A gearbox's rows: its shifts ("all": every ordered pair of the sides' speeds, or the list)
 * times its oil temperatures, at most SYNC_GEARBOX_MAX_ROWS (more is refused by the decoding). */
static size_t gearbox_rows(const cJSON *root) {
    const cJSON *shifts = member(root, "shifts"), *y,
                *temps = member(member(root, "oil"), "temperatures");
    size_t n = 0;
    if (cJSON_IsArray(shifts)) {
        n = (size_t)cJSON_GetArraySize(shifts);
    } else {
        size_t speeds = 0;
        cJSON_ArrayForEach(y, member(root, "synchronizers")) {
            const cJSON *sides = member(y, "sides");
            speeds += cJSON_IsArray(sides) ? (size_t)cJSON_GetArraySize(sides) : 2;
        }
        n = speeds > 0 ? mul(speeds, speeds - 1) : 0;
    }
    size_t t = cJSON_IsArray(temps) ? (size_t)cJSON_GetArraySize(temps) : 1;
    size_t rows = mul(n, t > 0 ? t : 1);
    return rows < SYNC_GEARBOX_MAX_ROWS ? rows : SYNC_GEARBOX_MAX_ROWS;
}

/* The largest actuation of a gearbox's synchronizers and their sides, as a row's request
 * repeats it. */
static size_t gearbox_actuation(const cJSON *root) {
    size_t most = 0;
    const cJSON *y, *side;
    cJSON_ArrayForEach(y, member(root, "synchronizers")) {
        size_t n = numbers_in(member(y, "actuation"));
        most = n > most ? n : most;
        cJSON_ArrayForEach(side, member(y, "sides")) {
            n = numbers_in(member(side, "actuation"));
            most = n > most ? n : most;
        }
    }
    return mul(most, PER_NUMBER);
}

static size_t gearbox_bound(const cJSON *root, api_format fmt, char *why, size_t size) {
    size_t rows = gearbox_rows(root);
    SAY("%zu rows (shifts x oil temperatures)", rows);
    switch (fmt) {
        case API_FORMAT_CSV:
            return add(1024, mul(rows, GB_ROW_CSV));
        case API_FORMAT_SVG:
            return add(SVG_FIXED, mul(rows, GB_ROW_SVG));
        default:
            break;
    }
    size_t row = GB_ROW_JSON;
    if (cJSON_IsTrue(member(root, "requests"))) {
        row = add(row, add(GB_ROW_REQUEST, gearbox_actuation(root)));
    }
    return add(GB_FIXED, mul(rows, row));
}
static size_t form_bound(api_endpoint ep, api_format fmt, const cJSON *root, const api_limits *lim,
                         char *why, size_t size);

size_t api_answer_bound(api_endpoint ep, api_format fmt, const cJSON *root, const api_limits *lim,
                        char *why, size_t size) {
    if (fmt != API_FORMAT_BUNDLE) {
        return form_bound(ep, fmt, root, lim, why, size);
    }
    /* the JSON, and the SVG and CSV as JSON strings: at most six times their bytes (\u0001) */
    size_t rendered = add(form_bound(ep, API_FORMAT_SVG, root, lim, NULL, 0),
                          form_bound(ep, API_FORMAT_CSV, root, lim, NULL, 0));
    return add(add(form_bound(ep, API_FORMAT_JSON, root, lim, why, size), mul(rendered, 6)), 64);
}

static size_t form_bound(api_endpoint ep, api_format fmt, const cJSON *root, const api_limits *lim,
                         char *why, size_t size) {
    size_t samples;
    switch (ep) {
        case API_PLAN:
        case API_INVERSE: {
            size_t b = plan_bound(root, fmt, &samples);
            SAY("%zu samples x %d columns", samples,
                fmt == API_FORMAT_JSON  ? 9
                : fmt == API_FORMAT_CSV ? 13
                                        : 5);
            if (ep == API_INVERSE && fmt != API_FORMAT_JSON) { /* its 5 figures on every row */
                b = add(b, mul(samples, 5 * NUMBER + 5));
            }
            return ep == API_INVERSE ? add(b, 1024) : b;
        }
        case API_PARETO: {
            size_t points = count_of(member(root, "points"), 51);
            SAY("%zu points of the front", points);
            return fmt == API_FORMAT_JSON  ? add(1024, mul(points, 3 * NUMBER))
                   : fmt == API_FORMAT_CSV ? add(256, mul(add(points, 2), 3 * NUMBER + 24))
                                           : add(SVG_FIXED, mul(points, SVG_POINT));
        }
        case API_SWEEP:
            return sweep_bound(root, fmt, lim, why, size);
        case API_BATCH: {
            const cJSON *plans = member(root, "plans"), *p;
            size_t n = 0, all = 0, b = 64;
            if (!cJSON_IsArray(plans)) {
                plans = NULL;
            }
            cJSON_ArrayForEach(p, plans) {
                n++;
                size_t one = plan_bound(p, API_FORMAT_JSON, &samples);
                all = add(all, samples);
                b = fmt == API_FORMAT_JSON ? add(b, add(one, 32)) : b;
            }
            if (fmt == API_FORMAT_JSON) {
                SAY("%zu plans, %zu trajectory samples in all x 9 columns", n, all);
            } else {
                SAY("%zu plans, a row each", n);
            }
            return fmt == API_FORMAT_JSON ? b
                   : fmt == API_FORMAT_CSV
                       ? add(256, mul(n, BATCH_ROW))
                       : add(SVG_FIXED, mul(n, SVG_POINT + SVG_DOT + SVG_CROSS));
        }
        case API_OPTIMIZE: { /* runs: starts (at most 64) x combinations, a result each */
            SAY("the optimum request, %d runs at most, their results", API_MAX_OPTIMIZE_RUNS);
            return fmt == API_FORMAT_JSON
                       ? add(add(16384, json_bytes(root)), (size_t)API_MAX_OPTIMIZE_RUNS * 160)
                       : (size_t)SVG_FIXED;
        }
        case API_TOLERANCE: {
            const cJSON *tols = member(root, "tolerances"), *method = member(root, "method");
            size_t m = cJSON_IsArray(tols) ? (size_t)cJSON_GetArraySize(tols) : 0;
            bool corners = cJSON_IsString(method) && strcmp(method->valuestring, "corners") == 0;
            size_t count = corners ? (m < 30 ? (size_t)1 << m : SIZE_MAX)
                                   : count_of(member(root, "count"), 1000);
            SAY("%zu samples", count);
            size_t names = 0; /* the CSV's header: each pointer, quoted at worst, and its unit */
            const cJSON *t;
            cJSON_ArrayForEach(t, tols) {
                const cJSON *ptr = member(t, "parameter");
                size_t len = cJSON_IsString(ptr) ? strlen(ptr->valuestring) : 0;
                names = add(names, add(mul(len, 2), API_UNIT_BYTES + 8));
            }
            bool shift = member(root, "shift") != NULL; /* a sample's shift time and bump too */
            return fmt == API_FORMAT_JSON
                       ? add(add(8192 + (shift ? 3 * SUMMARY : 0), mul(m, PARAMETER)),
                             mul(count, (shift ? 3 : 1) * NUMBER))
                   : fmt == API_FORMAT_CSV
                       ? add(add(64, names), mul(count, (m + 1) * NUMBER + 24 + REASONS))
                       : (size_t)SVG_FIXED;
        }
        case API_GEARBOX:
            return gearbox_bound(root, fmt, why, size);
        case API_SHIFT:
            return shift_bound(root, fmt, why, size);
    }
    return 0;
}
