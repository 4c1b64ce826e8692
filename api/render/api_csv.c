/* api_csv.c - RFC 4180 CSV of every answer: a header row with units, numbers as in the JSON. */
#include "api_render.h"

#include <string.h>

static const cJSON *get(const cJSON *n, const char *k) {
    return cJSON_GetObjectItemCaseSensitive(n, k);
}

/* A field: a number exactly as the JSON has it, empty for null or absent. */
static void field_number(api_buf *b, const cJSON *n) {
    if (cJSON_IsNumber(n)) {
        char t[API_DOUBLE_MAX];
        api_buf_put(b, t, api_format_double(n->valuedouble, t));
    }
}

static void field_double(api_buf *b, double v) {
    char t[API_DOUBLE_MAX];
    api_buf_put(b, t, api_format_double(v, t));
}

/* A text field, quoted (quotes doubled) when it holds a comma, quote or line break. */
static void field_text(api_buf *b, const char *s) {
    if (strpbrk(s, ",\"\r\n") == NULL) {
        api_buf_puts(b, s);
        return;
    }
    api_buf_putc(b, '"');
    for (; *s; s++) {
        if (*s == '"') {
            api_buf_putc(b, '"');
        }
        api_buf_putc(b, *s);
    }
    api_buf_putc(b, '"');
}

static void header(api_buf *b, const char *const *names, size_t n) {
    for (size_t i = 0; i < n; i++) {
        if (i) {
            api_buf_putc(b, ',');
        }
        field_text(b, names[i]);
    }
    api_buf_puts(b, "\r\n");
}

/* One row per trajectory instant; with actuation the slip power and the blocking safety. */
static bool plan_csv(const api_render_input *in, const cJSON *plan, const cJSON *request,
                     double scale, api_buf *b) {
    static const char *const cols[] = {"t (s)",
                                       "angle_sleeve (rad)",
                                       "angle_ring (rad)",
                                       "angle_gear (rad)",
                                       "speed_sleeve (rad/s)",
                                       "speed_ring (rad/s)",
                                       "speed_gear (rad/s)",
                                       "torque_sleeve_ring (N*m)",
                                       "torque_ring_gear (N*m)",
                                       "control_M_F (N*m)",
                                       "comfort_Q_c (N*m)",
                                       "slip_power (W)",
                                       "blocking_safety (1)"};
    const cJSON *design = get(plan, "actuation");
    header(b, cols, design ? 13 : 11);
    const cJSON *tr = get(plan, "trajectory");
    if (tr == NULL) {
        return true; /* samples 0: the header alone */
    }
    api_arena arena;
    api_arena_init(&arena);
    double *mf = NULL, *qc = NULL;
    size_t n = 0;
    api_render_loads(in, plan, request, scale, &arena, &mf, &qc, &n);
    const cJSON *col[9] = {get(tr, "t"),
                           get(get(tr, "angle"), "sleeve"),
                           get(get(tr, "angle"), "ring"),
                           get(get(tr, "angle"), "gear"),
                           get(get(tr, "speed"), "sleeve"),
                           get(get(tr, "speed"), "ring"),
                           get(get(tr, "speed"), "gear"),
                           get(get(tr, "torque"), "sleeve_ring"),
                           get(get(tr, "torque"), "ring_gear")};
    const cJSON *cell[9];
    for (int j = 0; j < 9; j++) {
        cell[j] = col[j] ? col[j]->child : NULL;
    }
    const cJSON *safety = get(get(design, "blocking"), "safety_min");
    for (size_t i = 0; cell[0] != NULL; i++) {
        for (int j = 0; j < 9; j++) {
            if (j) {
                api_buf_putc(b, ',');
            }
            field_number(b, cell[j]);
        }
        api_buf_putc(b, ',');
        if (mf != NULL && i < n) {
            field_double(b, mf[i]);
        }
        api_buf_putc(b, ',');
        if (qc != NULL && i < n) {
            field_double(b, qc[i]);
        }
        if (design != NULL) {
            api_buf_putc(b, ',');
            if (mf != NULL && i < n && cell[6] && cell[4]) {
                field_double(b, mf[i] * (cell[6]->valuedouble - cell[4]->valuedouble));
            }
            api_buf_putc(b, ',');
            field_number(b, safety);
        }
        api_buf_puts(b, "\r\n");
        for (int j = 0; j < 9; j++) {
            cell[j] = cell[j] ? cell[j]->next : NULL;
        }
    }
    api_arena_free(&arena);
    return true;
}

static void sweep_csv(const cJSON *a, api_buf *b) {
    const cJSON *axes = get(a, "axes"), *ax0 = cJSON_GetArrayItem(axes, 0);
    const cJSON *ax1 = cJSON_GetArrayItem(axes, 1);
    field_text(b, get(ax0, "parameter")->valuestring);
    api_buf_putc(b, ',');
    if (ax1 != NULL) {
        field_text(b, get(ax1, "parameter")->valuestring);
        api_buf_putc(b, ',');
    }
    api_buf_puts(b, "t_s (s),reason\r\n");
    const cJSON *v0, *row = get(a, "t_s")->child, *rrow = get(a, "reasons")->child;
    cJSON_ArrayForEach(v0, get(ax0, "values")) {
        const cJSON *cells = ax1 ? row->child : row, *rcells = ax1 ? rrow->child : rrow;
        const cJSON *v1 = ax1 ? get(ax1, "values")->child : NULL;
        do {
            field_number(b, v0);
            api_buf_putc(b, ',');
            if (ax1 != NULL) {
                field_number(b, v1);
                api_buf_putc(b, ',');
            }
            field_number(b, cells);
            api_buf_putc(b, ',');
            if (cJSON_IsString(rcells)) {
                field_text(b, rcells->valuestring);
            }
            api_buf_puts(b, "\r\n");
            cells = cells->next;
            rcells = rcells->next;
            v1 = v1 ? v1->next : NULL;
        } while (ax1 != NULL && cells != NULL);
        row = row->next;
        rrow = rrow->next;
    }
}

static void pareto_csv(const cJSON *a, api_buf *b) {
    static const char *const cols[] = {"control (N*m)", "t_s (s)", "comfort (N*m)"};
    header(b, cols, 3);
    const cJSON *f = get(a, "front");
    const cJSON *c = get(f, "control")->child, *t = get(f, "t_s")->child;
    const cJSON *q = get(f, "comfort")->child;
    for (; c && t && q; c = c->next, t = t->next, q = q->next) {
        field_number(b, c);
        api_buf_putc(b, ',');
        field_number(b, t);
        api_buf_putc(b, ',');
        field_number(b, q);
        api_buf_puts(b, "\r\n");
    }
}

static void batch_csv(const cJSON *a, api_buf *b) {
    static const char *const cols[] = {"index",
                                       "status",
                                       "t_s (s)",
                                       "comfort_mean (N*m)",
                                       "comfort_max (N*m)",
                                       "torque_sleeve_ring_rms (N*m)",
                                       "torque_ring_gear_rms (N*m)",
                                       "speed_residual (1)",
                                       "problem_type"};
    header(b, cols, 9);
    size_t i = 0;
    const cJSON *r;
    cJSON_ArrayForEach(r, get(a, "results")) {
        const cJSON *p = get(r, "plan");
        api_buf_printf(b, "%zu,%d,", i++, get(r, "status")->valueint);
        field_number(b, get(p, "t_s"));
        api_buf_putc(b, ',');
        field_number(b, get(get(p, "comfort"), "mean"));
        api_buf_putc(b, ',');
        field_number(b, get(get(p, "comfort"), "max"));
        api_buf_putc(b, ',');
        field_number(b, get(get(get(p, "torques"), "sleeve_ring"), "rms"));
        api_buf_putc(b, ',');
        field_number(b, get(get(get(p, "torques"), "ring_gear"), "rms"));
        api_buf_putc(b, ',');
        field_number(b, get(get(p, "check"), "speed_residual"));
        api_buf_putc(b, ',');
        const cJSON *type = get(get(r, "error"), "type");
        if (cJSON_IsString(type)) {
            field_text(b, type->valuestring);
        }
        api_buf_puts(b, "\r\n");
    }
}

static void tolerance_csv(const cJSON *a, api_buf *b) {
    api_buf_puts(b, "sample,t_s (s)\r\n");
    size_t i = 0;
    const cJSON *x;
    cJSON_ArrayForEach(x, get(get(a, "samples"), "t_s")) {
        api_buf_printf(b, "%zu,", i++);
        field_number(b, x);
        api_buf_puts(b, "\r\n");
    }
}

bool api_render_csv(const api_render_input *in, api_buf *out) {
    switch (in->ep) {
        case API_PLAN:
            return plan_csv(in, in->answer, in->request, 1.0, out);
        case API_INVERSE:
            return plan_csv(in, get(in->answer, "plan"), in->request,
                            get(in->answer, "scale")->valuedouble, out);
        case API_SWEEP:
            sweep_csv(in->answer, out);
            return true;
        case API_PARETO:
            pareto_csv(in->answer, out);
            return true;
        case API_BATCH:
            batch_csv(in->answer, out);
            return true;
        case API_TOLERANCE:
            tolerance_csv(in->answer, out);
            return true;
        case API_SHIFT:
            api_csv_shift(in, out);
            return true;
    }
    return false;
}
