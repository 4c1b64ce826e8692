/* api_validate.c - what is derived before validation (inertias, the control), and revalidation. */
#include "api_request.h"

#include <math.h>

#include <stdint.h>
#include <stdio.h>
#include <string.h>

static bool prepare_tables(sync_profile *p) {
    for (size_t i = 0; i < p->count; i++) {
        if (sync_term_prepare((sync_term *)&p->terms[i]) != SYNC_OK) {
            return false;
        }
    }
    return true;
}

/* Whether one of the first `first` problems is about a member inside pointer. */
static void scale_term(const sync_term *f, double k, sync_term *c, double *values) {
    *c = *f;
    switch (f->kind) {
        case SYNC_TERM_CONSTANT:
            c->u.constant.value = k * f->u.constant.value;
            break;
        case SYNC_TERM_HARMONIC:
            c->u.harmonic.amplitude = k * f->u.harmonic.amplitude;
            break;
        case SYNC_TERM_POLYNOMIAL:
            for (size_t i = 0; i < f->u.polynomial.count; i++) {
                c->u.polynomial.coef[i] = k * f->u.polynomial.coef[i];
            }
            break;
        case SYNC_TERM_TABLE:
            if (values != NULL) {
                for (size_t i = 0; i < f->u.table.n_value; i++) {
                    values[i] = k * f->u.table.value[i];
                }
                c->u.table.value = values; /* t and the workspace are the force's */
            }
            break;
    }
}

static const char *const body_names[3] = {"sleeve", "ring", "gear"};

bool api_derive(api_decoder *d, api_request *req) {
    size_t before = d->problems->count, base = d->path.len;
    double *dst[3] = {&req->sys.inertia_sleeve, &req->sys.inertia_ring, &req->sys.inertia_gear};
    for (int b = 0; b < 3; b++) {
        const api_components *c = &req->components[b];
        if (c->n == 0) {
            continue;
        }
        bool ok = true;
        for (size_t k = 0; k < c->n; k++) {
            const double v[2] = {c->inertia[k], c->ratio[k]};
            static const char *const m[2] = {"inertia", "ratio"};
            for (int j = 0; j < 2; j++) {
                if (!(isfinite(v[j]) && v[j] > 0.0)) {
                    api_buf_printf(&d->path, "/inertia/%s/%zu/%s", body_names[b], k, m[j]);
                    if (!api_problems_has(d->problems, d->path.data, before)) {
                        api_problem_add(d->problems, d->path.data, "must be greater than 0");
                    }
                    api_path_pop(&d->path, base);
                    ok = false;
                }
            }
        }
        *dst[b] = ok ? sync_reflected_inertia(c->inertia, c->ratio, c->n) : (double)NAN;
        if (ok && !(isfinite(*dst[b]) && *dst[b] > 0.0)) {
            api_buf_printf(&d->path, "/inertia/%s", body_names[b]);
            api_problem_add(d->problems, d->path.data,
                            "its components sum to %g kg*m^2, not a finite positive inertia",
                            *dst[b]);
            api_path_pop(&d->path, base);
        }
    }
    api_actuation *act = &req->act;
    if (req->cp.has_thermal && !req->cp.initial_given) { /* the ring starts at the oil's */
        req->cp.thermal.initial_temperature = req->cp.thermal.oil_temperature;
    }
    if (act->present) { /* the friction law and the coefficient of the paper's model */
        sync_friction *f = &req->cp.friction;
        if (!req->cp.friction_object) {
            *f = (sync_friction){
                .law = SYNC_FRICTION_CONSTANT, .mu = act->a.friction, .mu_static = act->a.friction};
        } else {
            double mu = f->law == SYNC_FRICTION_CONSTANT   ? f->mu
                        : f->law == SYNC_FRICTION_STRIBECK ? f->mu_dynamic
                        : f->n_value > 0                   ? f->value[0]
                                                           : 1.0;
            if (f->law == SYNC_FRICTION_CONSTANT && !req->cp.static_given) {
                f->mu_static = f->mu;
            }
            /* the law's own checks name its members; a placeholder keeps the actuation's quiet */
            act->a.friction = isfinite(mu) && mu > 0.0 ? mu : 1.0;
        }
    }
    if (act->present && act->control != NULL) {
        sync_issue is[16];
        size_t n = sync_validate_actuation(&act->a, is, 16);
        api_decode_issues(d, req, is, n < 16 ? n : 16, before);
        /* with a bad actuation the force's own structure is still checked (scale 1) */
        act->k = n == 0 ? sync_control_per_shift_newton(&act->a) : 1.0;
        for (size_t i = 0; i < act->force.count; i++) {
            scale_term(&act->force.terms[i], act->k, &act->control[i], act->table_values[i]);
        }
    }
    return d->problems->count == before;
}

static void refresh_phases(sync_profile *p) {
    for (size_t i = 0; i < p->count; i++) {
        sync_term *t = (sync_term *)&p->terms[i];
        if (t->kind == SYNC_TERM_HARMONIC && t->u.harmonic.cached_phase != t->u.harmonic.phase) {
            sync_term_prepare(t);
        }
    }
}

bool api_revalidate(api_decoder *d, api_request *req, api_kind kind, bool prepare) {
    size_t decoded = d->problems->count;
    api_derive(d, req);
    sync_issue issues[64];
    size_t n = kind == API_KIND_PLAN ? sync_validate(&req->sys, &req->opt, issues, 64)
                                     : sync_validate_pareto(&req->sys, req->control_max,
                                                            req->time_weight, issues, 64);
    api_decode_issues(d, req, issues, n < 64 ? n : 64, d->problems->count);
    if (n > 64) {
        api_problem_add(d->problems, d->path.data ? d->path.data : "",
                        "%zu more problems of the same kinds", n - 64);
    }
    if (req->act.present && (req->cp.coupled || req->cp.friction_object)) {
        sync_coupled m = api_coupled_model(req);
        size_t k = kind == API_KIND_PLAN && req->cp.coupled
                       ? sync_validate_coupled(&m, issues, 64)
                       : sync_validate_friction(&req->cp.friction, issues, 64);
        api_decode_issues(d, req, issues, k < 64 ? k : 64, d->problems->count);
    }
    if (req->shift != NULL) {
        api_shift_check(d, req, decoded);
    }
    if (d->problems->count == 0) {
        if (prepare) {
            prepare_tables(&req->sys.vehicle);
            prepare_tables(&req->sys.drag);
        }
        if (prepare || req->act.present) { /* a derived control changes with the actuation */
            prepare_tables(&req->sys.control);
        }
        refresh_phases(&req->sys.vehicle);
        refresh_phases(&req->sys.drag);
        refresh_phases(&req->sys.control);
    }
    return d->problems->count == 0;
}

bool api_slot_in_table(const api_request *req, const double *p) {
    const sync_profile *ps[3] = {&req->sys.vehicle, &req->sys.drag, &req->sys.control};
    for (int l = 0; l < 3; l++) {
        for (size_t i = 0; i < ps[l]->count; i++) {
            const sync_term *t = &ps[l]->terms[i];
            if (t->kind == SYNC_TERM_TABLE &&
                ((p >= t->u.table.t && p < t->u.table.t + t->u.table.n) ||
                 (p >= t->u.table.value && p < t->u.table.value + t->u.table.n_value))) {
                return true;
            }
        }
    }
    return false;
}

/* Multiplies a profile's terms by k in place (tables: their values). */
static void scale_profile(sync_profile *p, double k) {
    for (size_t i = 0; i < p->count; i++) {
        sync_term *t = (sync_term *)&p->terms[i];
        switch (t->kind) {
            case SYNC_TERM_CONSTANT:
                t->u.constant.value *= k;
                break;
            case SYNC_TERM_HARMONIC:
                t->u.harmonic.amplitude *= k;
                break;
            case SYNC_TERM_POLYNOMIAL:
                for (size_t j = 0; j < t->u.polynomial.count; j++) {
                    t->u.polynomial.coef[j] *= k;
                }
                break;
            case SYNC_TERM_TABLE:
                for (size_t j = 0; j < t->u.table.n_value; j++) {
                    ((double *)t->u.table.value)[j] *= k;
                }
                break;
        }
    }
}

void api_scale_control(api_request *req, double k) {
    scale_profile(&req->sys.control, k);
    if (req->act.present) {
        req->act.k *= k;
    }
}

void api_scale_force(api_request *req, double k) {
    scale_profile(&req->act.force, k);
    prepare_tables(&req->act.force);
}
