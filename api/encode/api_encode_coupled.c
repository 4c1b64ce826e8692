/* api_encode_coupled.c - a coupled plan as the JSON /v1/plan answers: figures, shifts, trajectory.
 */
#include "api_encode.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- The trajectory -------------------------------------------------------------------------- */

static void trajectory(api_buf *b, const api_request *req, const double *rows, size_t n) {
    /* the ring turns with the sleeve: its angle keeps its own offset */
    double *ring = malloc((n ? n : 1) * sizeof *ring);
    if (ring == NULL) {
        b->failed = true;
        return;
    }
    for (size_t i = 0; i < n; i++) {
        ring[i] = req->sys.angle0_ring +
                  (rows[i * SYNC_COLUMNS + SYNC_COL_ANGLE_1] - req->sys.angle0_sleeve);
    }
    const struct {
        const char *key;
        int col;
    } cols[] = {{",\"trajectory\":{\"t\":", SYNC_COL_T},
                {",\"angle\":{\"sleeve\":", SYNC_COL_ANGLE_1},
                {",\"ring\":", -1},
                {",\"gear\":", SYNC_COL_ANGLE_3},
                {"},\"speed\":{\"sleeve\":", SYNC_COL_OMEGA_1},
                {",\"ring\":", SYNC_COL_OMEGA_1},
                {",\"gear\":", SYNC_COL_OMEGA_3},
                {"},\"torque\":{\"sleeve_ring\":", SYNC_COL_TORQUE_SR},
                {",\"ring_gear\":", SYNC_COL_CONE_TORQUE},
                {"},\"slip\":", SYNC_COL_SLIP},
                {",\"friction\":", SYNC_COL_MU},
                {",\"power\":", SYNC_COL_POWER},
                {",\"temperature\":{\"bulk\":", SYNC_COL_BULK},
                {",\"surface\":", SYNC_COL_SURFACE}};
    size_t ncols = req->cp.has_thermal ? sizeof cols / sizeof cols[0] : 12;
    for (size_t k = 0; k < ncols; k++) {
        api_buf_puts(b, cols[k].key);
        if (cols[k].col < 0) {
            api_buf_number_array(b, ring, 1, n);
        } else {
            api_buf_number_array(b, rows + cols[k].col, SYNC_COLUMNS, n);
        }
    }
    api_buf_puts(b, req->cp.has_thermal ? "}}" : "}");
    free(ring);
}

/* ---- The gradient: forward sensitivities of the first shift's t_s ---------------------------- */

#define MAX_KEY 112

typedef struct {
    char key[MAX_KEY];
    double *slot;
    int body;  /* an inertia (0..2, expanded into its components), or -1 */
    int merge; /* the index of a parameter whose derivative adds to this one's, or -1 */
} param;

typedef struct {
    param p[SYNC_COUPLED_MAX_PARAMS];
    size_t n;
    bool full;
} params;

static void add(params *ps, const char *key, double *slot, int body) {
    if (ps->n >= SYNC_COUPLED_MAX_PARAMS) {
        ps->full = true;
        return;
    }
    param *p = &ps->p[ps->n++];
    snprintf(p->key, sizeof p->key, "%s", key);
    p->slot = slot;
    p->body = body;
    p->merge = -1;
}

/* A term's parameters but a table's values (the coupled model's sensitivities perturb copies of
 * the terms, not the caller's tables). */
static void add_terms(params *ps, api_request *req, sync_load load, sync_profile *p) {
    api_buf key;
    api_buf_init(&key);
    for (size_t t = 0; t < p->count; t++) {
        sync_term *tm = (sync_term *)&p->terms[t];
        double *slots[SYNC_POLY_MAX_DEGREE + 1];
        size_t n = 0;
        switch (tm->kind) {
            case SYNC_TERM_CONSTANT:
                slots[n++] = &tm->u.constant.value;
                break;
            case SYNC_TERM_HARMONIC:
                slots[n++] = &tm->u.harmonic.amplitude;
                slots[n++] = &tm->u.harmonic.angular_frequency;
                slots[n++] = &tm->u.harmonic.phase;
                break;
            case SYNC_TERM_POLYNOMIAL:
                for (size_t k = 0; k < tm->u.polynomial.count; k++) {
                    slots[n++] = &tm->u.polynomial.coef[k];
                }
                break;
            case SYNC_TERM_TABLE:
                break;
        }
        for (size_t k = 0; k < n; k++) {
            key.len = 0;
            api_term_param_pointer(&key, req, load, t, k);
            add(ps, key.data ? key.data : "", slots[k], -1);
        }
    }
    api_buf_free(&key);
}

static void add_friction(params *ps, api_request *req) {
    sync_friction *f = &req->cp.friction;
    if (!req->cp.friction_object) {
        add(ps, "/actuation/cones/friction", &f->mu, -1);
        return;
    }
    if (f->law == SYNC_FRICTION_CONSTANT) {
        add(ps, "/actuation/cones/friction/value", &f->mu, -1);
    } else if (f->law == SYNC_FRICTION_STRIBECK) {
        add(ps, "/actuation/cones/friction/dynamic", &f->mu_dynamic, -1);
        add(ps, "/actuation/cones/friction/static", &f->mu_static, -1);
        add(ps, "/actuation/cones/friction/stribeck_speed", &f->stribeck_speed, -1);
        add(ps, "/actuation/cones/friction/exponent", &f->exponent, -1);
    }
    if (f->has_temperature_factor) {
        add(ps, "/actuation/cones/friction/temperature_factor/coefficient",
            &f->temperature_coefficient, -1);
        add(ps, "/actuation/cones/friction/temperature_factor/reference", &f->reference_temperature,
            -1);
    }
}

static void add_thermal(params *ps, api_request *req) {
    sync_thermal *th = &req->cp.thermal;
    add(ps, "/actuation/thermal/oil", &th->oil_temperature, -1);
    size_t oil = ps->n - 1;
    if (req->cp.initial_given) {
        add(ps, "/actuation/thermal/initial", &th->initial_temperature, -1);
    } else { /* the initial temperature is the oil's: its derivative belongs to /oil */
        add(ps, "", &th->initial_temperature, -1);
        ps->p[ps->n - 1].merge = (int)oil;
    }
    add(ps, "/actuation/thermal/ring/mass", &th->ring_mass, -1);
    add(ps, "/actuation/thermal/ring/specific_heat", &th->ring_specific_heat, -1);
    add(ps, "/actuation/thermal/ring/effusivity", &th->ring_effusivity, -1);
    if (th->has_share) {
        add(ps, "/actuation/thermal/share", &th->share, -1);
    } else {
        add(ps, "/actuation/thermal/gear/effusivity", &th->gear_effusivity, -1);
    }
    if (req->cp.cooling_given) {
        add(ps, "/actuation/thermal/cooling/coefficient", &th->cooling_coefficient, -1);
        add(ps, "/actuation/thermal/cooling/area", &th->cooling_area, -1);
    }
}

static void collect(params *ps, api_request *req) {
    sync_system *s = &req->sys;
    add(ps, "", &s->inertia_sleeve, 0);
    add(ps, "", &s->inertia_ring, 1);
    add(ps, "", &s->inertia_gear, 2);
    add(ps, "/speed/omega", &s->omega, -1);
    add(ps, "/speed/gear_step", &s->gear_step, -1);
    add_terms(ps, req, SYNC_LOAD_VEHICLE, &s->vehicle);
    add_terms(ps, req, SYNC_LOAD_DRAG, &s->drag);
    add_terms(ps, req, SYNC_LOAD_CONTROL, &req->act.force);
    sync_actuation *a = &req->act.a;
    if (req->act.ratio_given) {
        add(ps, "/actuation/linkage/ratio", &a->ratio, -1);
    }
    if (req->act.efficiency_given) {
        add(ps, "/actuation/linkage/efficiency", &a->efficiency, -1);
    }
    add(ps, "/actuation/cones/mean_radius", &a->mean_radius, -1);
    add(ps, "/actuation/cones/half_angle", &a->half_angle, -1);
    if (a->has_width) {
        add(ps, "/actuation/cones/width", &a->width, -1);
    }
    add_friction(ps, req);
    if (req->cp.has_thermal) {
        add_thermal(ps, req);
    }
}

/* The gradient's members, or null; returns the core's status for the warnings. */
static sync_status gradient(api_buf *b, api_request *req) {
    params ps = {0};
    collect(&ps, req);
    api_buf_puts(b, ",\"gradient\":");
    if (ps.full) {
        api_buf_puts(b, "null");
        return SYNC_ERR_ARGUMENT;
    }
    double *slots[SYNC_COUPLED_MAX_PARAMS], d[SYNC_COUPLED_MAX_PARAMS];
    for (size_t i = 0; i < ps.n; i++) {
        slots[i] = ps.p[i].slot;
    }
    sync_coupled m = api_coupled_model(req);
    sync_status st = sync_coupled_gradient(&m, req->opt.horizon, slots, ps.n, d);
    if (st != SYNC_OK) {
        api_buf_puts(b, "null");
        return st;
    }
    for (size_t i = 0; i < ps.n; i++) {
        if (ps.p[i].merge >= 0) {
            d[ps.p[i].merge] += d[i];
        }
    }
    api_buf_putc(b, '{');
    bool comma = false;
    for (size_t i = 0; i < ps.n; i++) {
        if (ps.p[i].body >= 0) {
            api_encode_inertia_gradient(b, req, ps.p[i].body, d[i], comma);
        } else if (ps.p[i].merge < 0) {
            api_buf_member_number(b, ps.p[i].key, d[i], comma);
        } else {
            continue;
        }
        comma = true;
    }
    api_buf_putc(b, '}');
    return SYNC_OK;
}

/* ---- Warnings -------------------------------------------------------------------------------- */

static void clamp_axes(api_buf *m, const sync_coupled_plan *p, const api_request *req) {
    static const struct {
        unsigned bits;
        const char *axis, *unit;
    } axes[] = {{SYNC_CLAMP_SPEED_LOW | SYNC_CLAMP_SPEED_HIGH, "speed", "m/s"},
                {SYNC_CLAMP_TEMPERATURE_LOW | SYNC_CLAMP_TEMPERATURE_HIGH, "temperature", "degC"},
                {SYNC_CLAMP_PRESSURE_LOW | SYNC_CLAMP_PRESSURE_HIGH, "pressure", "Pa"}};
    const sync_friction *f = &req->cp.friction;
    const double *ends[3][2] = {
        {f->speed, f->speed ? f->speed + f->n_speed - 1 : NULL},
        {f->temperature, f->temperature ? f->temperature + f->n_temperature - 1 : NULL},
        {f->pressure, f->pressure ? f->pressure + f->n_pressure - 1 : NULL}};
    const double seen[3][2] = {{0.0, p->speed_max},
                               {p->surface_min, p->surface_peak_all},
                               {p->pressure_min, p->pressure_max}};
    const char *sep = "";
    for (int a = 0; a < 3; a++) {
        if (!(p->clamped & axes[a].bits) || ends[a][0] == NULL) {
            continue;
        }
        api_buf_printf(m, "%s%s from ", sep, axes[a].axis);
        api_buf_message_number(m, seen[a][0]);
        api_buf_puts(m, " to ");
        api_buf_message_number(m, seen[a][1]);
        api_buf_printf(m, " %s against the table's ", axes[a].unit);
        api_buf_message_number(m, *ends[a][0]);
        api_buf_puts(m, " to ");
        api_buf_message_number(m, *ends[a][1]);
        sep = "; ";
    }
}

static void warnings(api_buf *b, const api_request *req, const sync_coupled_plan *p,
                     sync_status gst, const sync_design *design) {
    bool first = true;
    api_buf msg;
    api_buf_init(&msg);
    api_buf_puts(b, ",\"warnings\":[");
    if (p->warnings & SYNC_COUPLED_WARN_TOUCH) {
        api_buf_warning(b, &first, "touch_lock_up",
                        "the slip only touched zero at t_s (a minimum within the integrator's "
                        "tolerance, not a crossing): the loads match the cone's torque there, "
                        "a small change can move t_s far, and its gradient is undefined");
    }
    if (gst == SYNC_ERR_RANGE) {
        api_buf_warning(b, &first, "gradient_out_of_range",
                        "a derivative of t_s overflows double precision, so gradient is null");
    } else if (gst == SYNC_ERR_ARGUMENT) {
        api_buf_warning(b, &first, "gradient_too_large",
                        "the coupled gradient takes at most 64 parameters (one sensitivity "
                        "system each); this request has more, so gradient is null");
    } else if (gst == SYNC_ERR_TANGENT_ROOT) {
        api_buf_warning(b, &first, "gradient_undefined",
                        "the slip does not cross zero at t_s (it touches it), so t_s has no "
                        "derivative there and gradient is null");
    } else if (gst == SYNC_ERR_STOPPED) {
        api_buf_warning(b, &first, "gradient_deadline",
                        "the request's time (max-request-seconds) ran out while the "
                        "sensitivities of t_s were integrated, so gradient is null; ask for the "
                        "plan without gradient, or with fewer varying load terms");
    } else if (gst == SYNC_ERR_WORK_LIMIT) {
        api_buf_warning(b, &first, "gradient_work_limit",
                        "the sensitivities needed more integrator steps than the coupled "
                        "model's limit (20000 a shift), so gradient is null; fewer varying "
                        "load terms or a shorter horizon make it computable");
    } else if (gst != SYNC_OK) {
        api_buf_warning(b, &first, "gradient_not_computed",
                        "the sensitivities of t_s could not be integrated, so gradient is null");
    }
    if (p->warnings & SYNC_COUPLED_WARN_SLIPS_AFTER) {
        msg.len = 0;
        api_buf_puts(&msg,
                     "after t_s the cone cannot hold the two sides at one speed: that takes ");
        api_buf_message_number(&msg, p->hold_torque);
        api_buf_puts(&msg, " N*m, and its static capacity n mu_s F_a R_m / sin(alpha) is ");
        api_buf_message_number(&msg, p->hold_capacity);
        api_buf_puts(&msg, " N*m");
        if (p->holds) {
            api_buf_puts(&msg, " in the first shift (a later one of the sequence does not hold)");
        }
        api_buf_puts(&msg, "; the speeds part again unless the sleeve has passed the ring");
        api_buf_warning(b, &first, "cone_slips_after_sync", msg.data ? msg.data : "");
    }
    if (p->warnings & SYNC_COUPLED_WARN_CLAMPED) {
        msg.len = 0;
        api_buf_puts(&msg, "the friction table was held at the end of its range: ");
        clamp_axes(&msg, p, req);
        api_buf_puts(&msg, "; mu outside the table is its nearest value");
        api_buf_warning(b, &first, "friction_table_clamped", msg.data ? msg.data : "");
    }
    if (p->warnings & SYNC_COUPLED_WARN_FACTOR) {
        api_buf_warning(b, &first, "temperature_factor_clamped",
                        "1 + k_T (T - T_ref) reached 0: mu was held at 0 there (no friction)");
    }
    if (p->warnings & SYNC_COUPLED_WARN_CONE_OPEN) {
        api_buf_warning(b, &first, "cone_open",
                        "the axial force is not positive on part of [0, t_s]: the cone is open "
                        "there (it carries no torque; it cannot pull)");
    }
    if (p->warnings & SYNC_COUPLED_WARN_SPAN) {
        msg.len = 0;
        api_buf_puts(&msg, "the shift outlasted the flash kernel's first span; it was solved again "
                           "with a span of ");
        api_buf_message_number(&msg, p->flash_span);
        api_buf_puts(&msg, " s");
        api_buf_warning(b, &first, "flash_span_grown", msg.data ? msg.data : "");
    }
    if (design != NULL) {
        api_design_warnings(b, &first, &req->act.a, design, p->surface_peak_all);
    }
    b->failed |= msg.failed;
    api_buf_free(&msg);
    api_buf_putc(b, ']');
}

/* ---- The answer ------------------------------------------------------------------------------ */

static void repeat(api_buf *b, const api_request *req, const sync_coupled_plan *p,
                   const sync_coupled_shift *sh) {
    api_buf_printf(b, ",\"repeat\":{\"count\":%zu", req->cp.repeat);
    api_buf_member_number(b, "interval", req->cp.interval, true);
    api_buf_puts(b, ",\"shifts\":[");
    for (size_t k = 0; k < p->shifts; k++) {
        api_buf_puts(b, k ? ",{" : "{");
        api_buf_member_number(b, "t_s", sh[k].t_s, false);
        api_buf_member_number(b, "friction_work", sh[k].work, true);
        api_buf_member_number(b, "bulk_start", sh[k].bulk_start, true);
        api_buf_member_number(b, "bulk_end", sh[k].bulk_end, true);
        api_buf_member_number(b, "surface_peak", sh[k].surface_peak, true);
        api_buf_member_number(b, "surface_peak_time", sh[k].surface_peak_time, true);
        api_buf_printf(b, ",\"holds\":%s}", sh[k].holds ? "true" : "false");
    }
    api_buf_puts(b, "]");
    api_buf_member_number(b, "surface_peak", p->surface_peak_all, true);
    api_buf_printf(b, ",\"surface_peak_shift\":%zu}", p->surface_peak_shift);
}

void api_encode_coupled(api_buf *b, api_request *req, const sync_coupled_plan *p,
                        const double *rows, const sync_coupled_shift *shifts,
                        const sync_design *design) {
    const sync_system *s = &req->sys;
    api_buf_puts(b, "{\"dynamics\":\"coupled\"");
    api_buf_member_number(b, "t_s", p->t_s, true);
    api_buf_printf(b, ",\"lock_up\":\"%s\"", p->touch ? "touch" : "crossing");
    api_buf_member_number(b, "speed_final", p->speed_final, true);
    double ring = s->inertia_ring * (p->speed_final - s->omega) / p->t_s; /* J_r mean w_1' */
    api_buf_puts(b, ",\"torques\":{\"sleeve_ring\":{");
    api_buf_member_number(b, "mean", p->cone_torque_mean - ring, false);
    api_buf_puts(b, "},\"ring_gear\":{");
    api_buf_member_number(b, "mean", p->cone_torque_mean, false);
    api_buf_member_number(b, "max", p->cone_torque_max, true);
    api_buf_puts(b, "}},\"cone\":{\"friction\":{");
    api_buf_member_number(b, "start", p->mu_start, false);
    api_buf_member_number(b, "at_sync", p->mu_sync, true);
    api_buf_member_number(b, "min", p->mu_min, true);
    api_buf_member_number(b, "max", p->mu_max, true);
    api_buf_putc(b, '}');
    api_buf_member_number(b, "sliding_speed_max", p->speed_max, true);
    api_buf_puts(b, ",\"hold\":{");
    api_buf_member_number(b, "torque", p->hold_torque, false);
    api_buf_member_number(b, "capacity", p->hold_capacity, true);
    api_buf_printf(b, ",\"holds\":%s}}", p->holds ? "true" : "false");
    if (rows != NULL && req->samples > 0) {
        trajectory(b, req, rows, req->samples);
    }
    if (req->cp.repeat_given) {
        repeat(b, req, p, shifts);
    }
    sync_status gst = SYNC_OK;
    if (req->gradient) {
        gst = gradient(b, req);
    }
    api_buf_puts(b, ",\"check\":{");
    api_buf_member_number(b, "momentum_residual", p->momentum_residual, false);
    api_buf_member_number(b, "energy_residual", p->energy_residual, true);
    if (req->cp.has_thermal) {
        api_buf_printf(b, ",\"flash_kernel\":{\"terms\":%d", SYNC_FLASH_TERMS);
        api_buf_member_number(b, "span", p->flash_span, true);
        api_buf_member_number(b, "error", SYNC_FLASH_KERNEL_ERROR, true);
        api_buf_putc(b, '}');
    }
    api_buf_putc(b, '}');
    if (design != NULL) {
        api_encode_design(b, &req->act.a, design, p, req->cp.has_thermal);
    }
    if (req->components[0].n || req->components[1].n || req->components[2].n) {
        api_buf_puts(b, ",\"reflected_inertia\":{");
        api_buf_member_number(b, "sleeve", s->inertia_sleeve, false);
        api_buf_member_number(b, "ring", s->inertia_ring, true);
        api_buf_member_number(b, "gear", s->inertia_gear, true);
        api_buf_putc(b, '}');
    }
    warnings(b, req, p, gst, design);
    api_buf_putc(b, '}');
}
