/* api_svg_plan_data.c - the columns a plan figure draws, from the plan (or resolved anew). */
#include "api_svg_parts.h"

#include <math.h>

/* n doubles of arena memory (NULL, and the arena failed, when it ran out). */
static double *column(api_arena *a, size_t n) {
    return api_arena_alloc(a, (n ? n : 1) * sizeof(double));
}

/* M_v and M_d of the request at t, N·m. */
static void loads_at(const api_request *req, double t, double *vehicle, double *drag) {
    static const sync_combo v = {.level = 0, .k_vehicle = 1.0};
    static const sync_combo d = {.level = 0, .k_drag = 1.0};
    *vehicle = sync_combo_eval(&req->sys, &v, t);
    *drag = sync_combo_eval(&req->sys, &d, t);
}

/* One coupled row into the columns at k: the ring turns with the sleeve. */
static void coupled_row(const api_plan_view *v, const double *r, size_t k, api_plan_columns *c) {
    c->t[k] = r[SYNC_COL_T];
    c->w[0][k] = c->w[1][k] = r[SYNC_COL_OMEGA_1];
    c->w[2][k] = r[SYNC_COL_OMEGA_3];
    c->ms[k] = r[SYNC_COL_TORQUE_SR];
    c->mr[k] = r[SYNC_COL_CONE_TORQUE]; /* M_r is the cone's own torque M_c */
    c->mf[k] = NAN;                     /* no M_F profile: the cone's torque is M_r */
    c->power[k] = r[SYNC_COL_POWER];
    loads_at(v->req, c->t[k], &c->mv[k], &c->md[k]);
}

api_render_status api_plan_columns_of(const api_plan_view *v, const api_limits *lim, api_arena *a,
                                      api_plan_columns *c) {
    size_t n = v->req->samples;
    c->resolved = n == 0 && v->plan != NULL; /* a coupled plan (plan NULL) has only its rows */
    if (c->resolved) {
        n = API_FIGURE_SAMPLES;
    }
    c->n = n;
    if (n == 0) {
        return API_RENDER_DONE;
    }
    double **cols[] = {&c->t,  &c->w[0], &c->w[1], &c->w[2],  &c->ms,     &c->mr,
                       &c->mf, &c->mv,   &c->md,   &c->power, &c->safety, &c->clash};
    for (size_t i = 0; i < sizeof cols / sizeof cols[0]; i++) {
        *cols[i] = column(a, n);
    }
    if (a->failed) {
        return API_RENDER_NO_MEMORY;
    }
    const sync_design *d = v->design;
    double safety = d != NULL && d->has_blocker && d->has_safety ? d->safety_min : (double)NAN;
    for (size_t k = 0; v->plan == NULL && k < n; k++) {
        coupled_row(v, v->coupled + k * SYNC_COLUMNS, k, c);
        c->safety[k] = safety;
        c->clash[k] = 1.0;
    }
    double rows[API_TRAJECTORY_BLOCK * API_TRAJECTORY_COLUMNS];
    for (size_t start = 0; v->plan != NULL && start < n; start += API_TRAJECTORY_BLOCK) {
        if (start > 0 && start % 1024 == 0 && api_stop_requested(lim)) {
            return API_RENDER_STOPPED;
        }
        size_t m = n - start < API_TRAJECTORY_BLOCK ? n - start : API_TRAJECTORY_BLOCK;
        api_trajectory_rows(v->plan, n, start, m, rows);
        for (size_t i = 0; i < m; i++) {
            const double *r = rows + i * API_TRAJECTORY_COLUMNS;
            size_t k = start + i;
            double qc;
            c->t[k] = r[0];
            for (int q = 0; q < 3; q++) {
                c->w[q][k] = r[4 + q];
            }
            c->ms[k] = r[7];
            c->mr[k] = r[8];
            api_render_loads_at(v->req, r[0], &c->mf[k], &qc);
            loads_at(v->req, r[0], &c->mv[k], &c->md[k]);
            c->power[k] = c->mf[k] * (r[6] - r[4]); /* M_F (omega_gear - omega_sleeve), as CSV */
            c->safety[k] = safety;
            c->clash[k] = 1.0;
        }
    }
    return API_RENDER_DONE;
}

void api_plan_warnings_of(api_buf *lines, const api_plan_view *v) {
    if (v->plan != NULL) {
        api_plan_warning_lines(lines, v->req, v->plan, v->design);
    } else if (v->design != NULL) {
        bool first = true;
        lines->plain = true;
        api_design_warnings(lines, &first, &v->req->act.a, v->design, v->coupled_surface_peak);
    }
}
