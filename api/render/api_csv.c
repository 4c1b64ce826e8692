/* api_csv.c - RFC 4180 CSV of every answer: a header row with units, numbers as in the JSON. */
#include "api_render.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Rows between two looks at the request's deadline. */
#define CHECK_ROWS 1024

/* A field: the double exactly as the JSON prints it. */
static void field_double(api_buf *b, double v) {
    char t[API_DOUBLE_MAX];
    api_buf_put(b, t, api_format_double(v, t));
}

/* A header row: names[0 .. n), then more[0 .. n_more) (NULL: none). */
static void header_of(api_buf *b, const char *const *names, size_t n, const char *const *more,
                      size_t n_more) {
    for (size_t i = 0; i < n + n_more; i++) {
        if (i) {
            api_buf_putc(b, ',');
        }
        api_csv_text(b, i < n ? names[i] : more[i - n]);
    }
    api_buf_puts(b, "\r\n");
}

static void header(api_buf *b, const char *const *names, size_t n) {
    header_of(b, names, n, NULL, 0);
}

/* The columns both models' trajectories begin with: time, angles, speeds, M_s. */
static const char *const motion_cols[8] = {"t (s)",
                                           "angle_sleeve (rad)",
                                           "angle_ring (rad)",
                                           "angle_gear (rad)",
                                           "speed_sleeve (rad/s)",
                                           "speed_ring (rad/s)",
                                           "speed_gear (rad/s)",
                                           "torque_sleeve_ring (N*m)"};

/* Whether the request must stop before row k (every CHECK_ROWS rows). */
static bool stop_at(const api_limits *lim, size_t k) {
    return k > 0 && k % CHECK_ROWS == 0 && api_stop_requested(lim);
}

static api_render_status ended(const api_buf *b) {
    return b->failed ? API_RENDER_NO_MEMORY : API_RENDER_DONE;
}

/* A coupled plan: one row per trajectory instant, every column of its trajectory (the ring
 * turns with the sleeve, its angle keeping its own offset), the temperatures with a thermal
 * model. */
static api_render_status coupled_csv(api_buf *b, const api_limits *lim, const api_plan_view *v) {
    static const char *const cols[] = {"cone_torque_ring_gear (N*m)",
                                       "slip (rad/s)",
                                       "friction (1)",
                                       "power (W)",
                                       "bulk_temperature (degC)",
                                       "surface_temperature (degC)"};
    const api_request *req = v->req;
    size_t n_cols = req->cp.has_thermal ? 14 : 12, n = req->samples;
    header_of(b, motion_cols, 8, cols, n_cols - 8);
    for (size_t i = 0; i < n; i++) {
        if (stop_at(lim, i)) {
            return API_RENDER_STOPPED;
        }
        const double *r = v->coupled + i * SYNC_COLUMNS;
        double ring = req->sys.angle0_ring + (r[SYNC_COL_ANGLE_1] - req->sys.angle0_sleeve);
        const double cells[14] = {
            r[SYNC_COL_T],       r[SYNC_COL_ANGLE_1],   ring,
            r[SYNC_COL_ANGLE_3], r[SYNC_COL_OMEGA_1],   r[SYNC_COL_OMEGA_1],
            r[SYNC_COL_OMEGA_3], r[SYNC_COL_TORQUE_SR], r[SYNC_COL_CONE_TORQUE],
            r[SYNC_COL_SLIP],    r[SYNC_COL_MU],        r[SYNC_COL_POWER],
            r[SYNC_COL_BULK],    r[SYNC_COL_SURFACE]};
        for (size_t j = 0; j < n_cols; j++) {
            if (j) {
                api_buf_putc(b, ',');
            }
            field_double(b, cells[j]);
        }
        api_buf_puts(b, "\r\n");
    }
    return ended(b);
}

api_render_status api_csv_plan(api_buf *b, const api_limits *lim, const api_plan_view *v) {
    if (v->coupled != NULL) {
        return coupled_csv(b, lim, v);
    }
    static const char *const cols[] = {"torque_ring_gear (N*m)", "control_M_F (N*m)",
                                       "comfort_Q_c (N*m)", "slip_power (W)",
                                       "blocking_safety (1)"};
    const sync_design *d = v->design;
    header_of(b, motion_cols, 8, cols, d ? 5 : 3);
    size_t n = v->req->samples; /* 0: the header alone */
    double rows[API_TRAJECTORY_BLOCK * API_TRAJECTORY_COLUMNS];
    for (size_t start = 0; start < n; start += API_TRAJECTORY_BLOCK) {
        if (stop_at(lim, start)) {
            return API_RENDER_STOPPED;
        }
        size_t m = n - start < API_TRAJECTORY_BLOCK ? n - start : API_TRAJECTORY_BLOCK;
        api_trajectory_rows(v->plan, n, start, m, rows);
        for (size_t i = 0; i < m; i++) {
            const double *r = rows + i * API_TRAJECTORY_COLUMNS;
            for (int j = 0; j < API_TRAJECTORY_COLUMNS; j++) {
                if (j) {
                    api_buf_putc(b, ',');
                }
                field_double(b, r[j]);
            }
            double mf, qc;
            api_render_loads_at(v->req, r[0], &mf, &qc);
            api_buf_putc(b, ',');
            field_double(b, mf);
            api_buf_putc(b, ',');
            field_double(b, qc);
            if (d != NULL) {
                api_buf_putc(b, ',');
                field_double(b, mf * (r[6] - r[4])); /* M_F (omega_gear - omega_sleeve) */
                api_buf_putc(b, ',');
                if (d->has_blocker && d->has_safety) {
                    field_double(b, d->safety_min);
                }
            }
            api_buf_puts(b, "\r\n");
        }
    }
    return ended(b);
}

api_render_status api_csv_sweep(api_buf *b, const api_limits *lim, const api_sweep_view *v) {
    api_csv_text(b, v->parameter[0]);
    api_buf_putc(b, ',');
    if (v->n_axes == 2) {
        api_csv_text(b, v->parameter[1]);
        api_buf_putc(b, ',');
    }
    api_buf_puts(b, "t_s (s),reason\r\n");
    size_t n1 = v->n_axes == 2 ? v->count[1] : 1;
    for (size_t i = 0; i < v->count[0]; i++) {
        for (size_t j = 0; j < n1; j++) {
            size_t k = i * n1 + j;
            if (stop_at(lim, k)) {
                return API_RENDER_STOPPED;
            }
            field_double(b, v->values[0][i]);
            api_buf_putc(b, ',');
            if (v->n_axes == 2) {
                field_double(b, v->values[1][j]);
                api_buf_putc(b, ',');
            }
            if (v->reason[k] == 0) {
                field_double(b, v->t_s[k]);
            }
            api_buf_putc(b, ',');
            if (v->reason[k] != 0) {
                api_csv_text(b, v->codes[v->reason[k]]);
            }
            api_buf_puts(b, "\r\n");
        }
    }
    return ended(b);
}

api_render_status api_csv_pareto(api_buf *b, const api_limits *lim, const sync_pareto *p,
                                 size_t points) {
    static const char *const cols[] = {"control (N*m)", "t_s (s)", "comfort (N*m)"};
    header(b, cols, 3);
    for (size_t k = 0; k < points; k++) {
        if (stop_at(lim, k)) {
            return API_RENDER_STOPPED;
        }
        double c, t, q;
        sync_pareto_front_point(p, k, points, &c, &t, &q);
        field_double(b, c);
        api_buf_putc(b, ',');
        field_double(b, t);
        api_buf_putc(b, ',');
        field_double(b, q);
        api_buf_puts(b, "\r\n");
    }
    return ended(b);
}

api_render_status api_csv_batch(api_buf *b, const api_limits *lim, const api_batch_row *rows,
                                size_t n) {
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
    for (size_t i = 0; i < n; i++) {
        if (stop_at(lim, i)) {
            return API_RENDER_STOPPED;
        }
        const api_batch_row *r = &rows[i];
        api_buf_printf(b, "%zu,%d,", i, r->status);
        if (r->status == 200) {
            const double f[5] = {r->t_s, r->comfort_mean, r->comfort_max, r->rms_sleeve_ring,
                                 r->rms_ring_gear};
            for (int k = 0; k < 5; k++) {
                field_double(b, f[k]);
                api_buf_putc(b, ',');
            }
            if (r->has_residual) {
                field_double(b, r->speed_residual);
            }
            api_buf_putc(b, ',');
        } else {
            api_buf_puts(b, ",,,,,,");
            api_csv_text(b, r->type);
        }
        api_buf_puts(b, "\r\n");
    }
    return ended(b);
}

api_render_status api_csv_tolerance(api_buf *b, const api_limits *lim, const double *t_s,
                                    size_t n) {
    api_buf_puts(b, "sample,t_s (s)\r\n");
    for (size_t i = 0; i < n; i++) {
        if (stop_at(lim, i)) {
            return API_RENDER_STOPPED;
        }
        api_buf_printf(b, "%zu,", i);
        if (!isnan(t_s[i])) {
            field_double(b, t_s[i]);
        }
        api_buf_puts(b, "\r\n");
    }
    return ended(b);
}
