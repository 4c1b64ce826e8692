/* api_encode_plan.c - a solved plan as the JSON /v1/plan answers: every number exact. */
#include "api_encode.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void stats(api_buf *b, const char *k, const sync_stats *s) {
    api_buf_key(b, k);
    api_buf_putc(b, '{');
    api_buf_member_number(b, "mean", s->mean, false);
    api_buf_member_number(b, "min", s->min, true);
    api_buf_member_number(b, "max", s->max, true);
    api_buf_member_number(b, "rms", s->rms, true);
    api_buf_putc(b, '}');
}

#define TRAJECTORY_COLUMNS 8 /* three angles, three speeds, two torques */

static double instant(const sync_plan *plan, size_t i, size_t n) {
    return (i + 1 == n) ? plan->t_s : plan->t_s * (double)i / (double)(n - 1);
}

void api_trajectory_rows(const sync_plan *plan, size_t n, size_t begin, size_t m, double *rows) {
    sync_combo combos[TRAJECTORY_COLUMNS];
    for (int q = 0; q < 6; q++) {
        combos[q] = sync_plan_combo(plan, (sync_quantity)(SYNC_Q_ANGLE_SLEEVE + q));
    }
    combos[6] = plan->m_s;
    combos[7] = plan->m_r;
    double t[API_TRAJECTORY_BLOCK], loads[9 * API_TRAJECTORY_BLOCK];
    for (size_t i = 0; i < m; i++) {
        t[i] = instant(plan, begin + i, n);
    }
    sync_loads_sample(plan->sys, t, m, loads);
    for (size_t i = 0; i < m; i++) {
        double *row = rows + i * API_TRAJECTORY_COLUMNS;
        row[0] = t[i];
        for (int q = 0; q < TRAJECTORY_COLUMNS; q++) {
            row[q + 1] = sync_combo_from_loads(&combos[q], t[i], loads + 9 * i);
        }
    }
}

bool api_trajectory_finite(const sync_plan *plan, size_t n) {
    double rows[API_TRAJECTORY_BLOCK * API_TRAJECTORY_COLUMNS];
    for (size_t start = 0; start < n; start += API_TRAJECTORY_BLOCK) {
        size_t m = n - start < API_TRAJECTORY_BLOCK ? n - start : API_TRAJECTORY_BLOCK;
        api_trajectory_rows(plan, n, start, m, rows);
        for (size_t k = 0; k < m * API_TRAJECTORY_COLUMNS; k++) {
            if (!isfinite(rows[k])) {
                return false;
            }
        }
    }
    return true;
}

/* The trajectory at n evenly spaced instants of [0, t_s]: the loads are evaluated once per instant
 * (sync_loads_sample) and every column combines them; 9 n doubles are held while encoding (the
 * JSON is by column, the rows come by instant). */
static void trajectory(api_buf *b, const sync_plan *plan, size_t n) {
    static const char *const keys[TRAJECTORY_COLUMNS] = {
        ",\"angle\":{\"sleeve\":",        ",\"ring\":",     ",\"gear\":",
        "},\"speed\":{\"sleeve\":",       ",\"ring\":",     ",\"gear\":",
        "},\"torque\":{\"sleeve_ring\":", ",\"ring_gear\":"};
    double *values = malloc(n * API_TRAJECTORY_COLUMNS * sizeof *values);
    if (values == NULL) {
        b->failed = true; /* answered 503 like any buffer that runs out of memory */
        return;
    }
    for (size_t start = 0; start < n; start += API_TRAJECTORY_BLOCK) {
        size_t m = n - start < API_TRAJECTORY_BLOCK ? n - start : API_TRAJECTORY_BLOCK;
        api_trajectory_rows(plan, n, start, m, values + start * API_TRAJECTORY_COLUMNS);
    }
    api_buf_puts(b, ",\"trajectory\":{\"t\":");
    api_buf_number_array(b, values, API_TRAJECTORY_COLUMNS, n);
    for (int q = 0; q < TRAJECTORY_COLUMNS; q++) {
        api_buf_puts(b, keys[q]);
        api_buf_number_array(b, values + q + 1, API_TRAJECTORY_COLUMNS, n);
    }
    api_buf_puts(b, "}}");
    free(values);
}

/* dt_s/dJ of one body's inertia: its own key, or one per component given (J_k and ratio_k). */
static void inertia_gradient(api_buf *b, const api_request *req, int body, double dj, bool comma) {
    static const char *const names[3] = {"sleeve", "ring", "gear"};
    const api_components *c = &req->components[body];
    if (c->n == 0) {
        api_buf_printf(b, "%s\"/inertia/%s\":", comma ? "," : "", names[body]);
        api_buf_number(b, dj);
        return;
    }
    for (size_t k = 0; k < c->n; k++) { /* J = sum J_k r_k^2 */
        api_buf_printf(b, "%s\"/inertia/%s/%zu/inertia\":", comma || k ? "," : "", names[body], k);
        api_buf_number(b, dj * c->ratio[k] * c->ratio[k]);
        if (c->ratio_given[k]) {
            api_buf_printf(b, ",\"/inertia/%s/%zu/ratio\":", names[body], k);
            api_buf_number(b, dj * 2.0 * c->inertia[k] * c->ratio[k]);
        }
    }
}

/*
 * The gradient's members, or null when t_s has no derivative (a touching root) or one overflows;
 * returns the core's status for the warnings.
 */
static sync_status gradient(api_buf *b, const api_request *req, const sync_plan *plan) {
    sync_gradient_base g;
    api_buf_puts(b, ",\"gradient\":");
    sync_status st = sync_plan_gradient_base(plan, &g);
    size_t start = b->len;
    if (st == SYNC_OK) {
        api_buf_putc(b, '{');
        inertia_gradient(b, req, 0, g.inertia_sleeve, false);
        inertia_gradient(b, req, 1, g.inertia_ring, true);
        api_buf_member_number(b, "/speed/omega", g.omega, true);
        api_buf_member_number(b, "/speed/ring_ratio", g.ring_ratio, true);
        api_buf_member_number(b, "/speed/gear_step", g.gear_step, true);
    }
    const sync_profile *ps[3] = {&req->sys.vehicle, &req->sys.drag, &req->sys.control};
    api_buf ptr;
    api_buf_init(&ptr);
    for (int l = 0; l < 3 && st == SYNC_OK; l++) {
        for (size_t t = 0; t < ps[l]->count && st == SYNC_OK; t++) {
            size_t n = sync_term_param_count(&ps[l]->terms[t]);
            double small[SYNC_POLY_MAX_DEGREE + 1];
            double *d = n <= SYNC_POLY_MAX_DEGREE + 1 ? small : malloc(n * sizeof *d);
            if (d == NULL) {
                b->failed = true;
                break;
            }
            st = sync_plan_gradient_term(plan, (sync_load)l, t, d);
            for (size_t k = 0; k < n && st == SYNC_OK; k++) {
                ptr.len = 0;
                api_term_param_pointer(&ptr, req, (sync_load)l, t, k);
                api_buf_putc(b, ',');
                api_buf_string(b, ptr.data ? ptr.data : "", ptr.len);
                api_buf_putc(b, ':');
                /* a shift-force term: d(control param)/d(force param) is k where the control
                 * is linear in the parameter (all but a harmonic's frequency and phase) */
                bool scaled = l == SYNC_LOAD_CONTROL && req->act.present &&
                              !(ps[l]->terms[t].kind == SYNC_TERM_HARMONIC && k > 0);
                api_buf_number(b, scaled ? d[k] * req->act.k : d[k]);
            }
            if (d != small) {
                free(d);
            }
        }
    }
    api_buf_free(&ptr);
    if (st == SYNC_OK && req->act.present) {
        sync_gradient_actuation ga;
        st = sync_plan_gradient_actuation(plan, &req->act.a, &ga);
        api_buf_member_number(b, "/actuation/cones/friction", ga.friction, true);
        api_buf_member_number(b, "/actuation/cones/half_angle", ga.half_angle, true);
        api_buf_member_number(b, "/actuation/cones/mean_radius", ga.mean_radius, true);
        if (req->act.ratio_given) {
            api_buf_member_number(b, "/actuation/linkage/ratio", ga.ratio, true);
        }
        if (req->act.efficiency_given) {
            api_buf_member_number(b, "/actuation/linkage/efficiency", ga.efficiency, true);
        }
    }
    if (st == SYNC_OK) {
        api_buf_putc(b, '}');
    } else {
        b->len = start;
        api_buf_puts(b, "null");
    }
    return st;
}

static void warnings(api_buf *b, const sync_plan *p, sync_status gradient_status,
                     const api_request *req, const sync_design *design) {
    bool first = true;
    api_buf msg;
    api_buf_init(&msg);
    api_buf_puts(b, ",\"warnings\":[");
    if (p->warnings & SYNC_WARN_TANGENT_ROOT) {
        msg.len = 0;
        api_buf_puts(&msg, "eq. (17) only touches its root at t_s (Q_c(t_s) = ");
        api_buf_message_number(&msg, p->comfort_at_ts);
        api_buf_puts(&msg, " N*m): a small change in the loads can move t_s far, and its gradient "
                           "is undefined");
        api_buf_warning(b, &first, "tangent_root", msg.data ? msg.data : "");
    }
    if (gradient_status == SYNC_ERR_RANGE) {
        api_buf_warning(
            b, &first, "gradient_out_of_range",
            "a derivative of t_s overflows double precision (Q_c(t_s) is tiny against the "
            "parameters), so gradient is null");
    }
    if (p->warnings & SYNC_WARN_NO_STATIC_ROOT) {
        api_buf_warning(
            b, &first, "no_static_root",
            "without its harmonic terms the load never synchronizes within the horizon, "
            "so t_s_static is null");
    }
    if (p->warnings & SYNC_WARN_APPROXIMATE) {
        api_buf_warning(b, &first, "approximate",
                        "a min/max search or integral reached its work limit; statistics may be "
                        "slightly inexact");
    }
    if (p->warnings & SYNC_WARN_CHECK_INCOMPLETE) {
        api_buf_warning(b, &first, "check_incomplete",
                        "the independent ODE check reached its step limit before t_s; "
                        "check.speed_residual is null");
    }
    if (design != NULL) {
        api_design_warnings(b, &first, &req->act.a, design);
    }
    if (msg.failed) {
        b->failed = true;
    }
    api_buf_free(&msg);
    api_buf_putc(b, ']');
}

static const char *split_name(sync_split s) {
    return s == SYNC_SPLIT_CONSTANT  ? "constant"
           : s == SYNC_SPLIT_UNIFORM ? "uniform"
                                     : "gear_steady";
}

void api_encode_plan(api_buf *b, const api_request *req, const sync_plan *p,
                     const sync_design *design) {
    api_buf_putc(b, '{');
    api_buf_member_number(b, "t_s", p->t_s, false);
    api_buf_puts(b, ",\"t_s_static\":");
    if (p->has_static) {
        api_buf_number(b, p->t_s_static);
    } else {
        api_buf_puts(b, "null");
    }
    api_buf_member_number(b, "impulse", p->impulse, true);
    api_buf_member_number(b, "speed_final", p->speed_final, true);
    api_buf_puts(b, ",\"split\":\"");
    api_buf_puts(b, split_name(p->split));
    api_buf_puts(b, "\",\"torques\":{");
    stats(b, "sleeve_ring", &p->torque_sr);
    api_buf_putc(b, ',');
    stats(b, "ring_gear", &p->torque_rg);
    api_buf_puts(b, "},\"comfort\":{");
    api_buf_member_number(b, "mean", p->comfort_mean, false);
    api_buf_member_number(b, "max", p->comfort_max, true);
    api_buf_puts(b, "},\"friction_work\":{");
    api_buf_member_number(b, "sleeve_ring", p->work_sr, false);
    api_buf_member_number(b, "ring_gear", p->work_rg, true);
    api_buf_puts(b, "},\"peak_friction_power\":{");
    api_buf_member_number(b, "sleeve_ring", p->peak_power_sr, false);
    api_buf_member_number(b, "ring_gear", p->peak_power_rg, true);
    api_buf_putc(b, '}');
    if (req->samples > 0) {
        trajectory(b, p, req->samples);
    }
    sync_status gst = SYNC_OK;
    if (req->gradient) {
        gst = gradient(b, req, p);
    }
    api_buf_puts(b, ",\"check\":{\"speed_residual\":");
    if (p->has_residual) {
        api_buf_number(b, p->speed_residual);
    } else {
        api_buf_puts(b, "null");
    }
    api_buf_putc(b, '}');
    if (design != NULL) {
        api_encode_design(b, &req->act.a, design);
    }
    if (req->components[0].n || req->components[1].n || req->components[2].n) {
        api_buf_puts(b, ",\"reflected_inertia\":{");
        api_buf_member_number(b, "sleeve", req->sys.inertia_sleeve, false);
        api_buf_member_number(b, "ring", req->sys.inertia_ring, true);
        api_buf_member_number(b, "gear", req->sys.inertia_gear, true);
        api_buf_putc(b, '}');
    }
    warnings(b, p, gst, req, design);
    api_buf_putc(b, '}');
}
