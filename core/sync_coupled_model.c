/* sync_coupled_model.c - the coupled model as CVODE sees it: the copy, right side, Jacobian,
 * events. */
#include "sync_coupled_ode.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- The model's private copy ----------------------------------------------------------------
 * Parameters are perturbed (sensitivities) in this copy, never in the caller's objects. */

double *sync_ode_slot(ode_ctx *c, const sync_coupled *m, double *addr) {
    size_t nv = c->vehicle.count, nd = c->drag.count;
    const struct {
        const void *from;
        void *to;
        size_t size;
    } objs[] = {{m->sys, &c->sys, sizeof *m->sys},
                {m->act, &c->act, sizeof *m->act},
                {m->friction, &c->fr, sizeof *m->friction},
                {m->thermal, &c->th, m->thermal ? sizeof *m->thermal : 0},
                {m->sys->vehicle.terms, c->terms, nv * sizeof(sync_term)},
                {m->sys->drag.terms, c->terms + nv, nd * sizeof(sync_term)},
                {m->shift_force->terms, c->terms + nv + nd, c->force.count * sizeof(sync_term)}};
    const char *a = (const char *)addr;
    for (size_t i = 0; i < sizeof objs / sizeof objs[0]; i++) {
        const char *from = objs[i].from;
        if (from != NULL && objs[i].size > 0 && a >= from && a < from + objs[i].size) {
            size_t off = (size_t)(a - from);
            return (double *)(void *)((char *)objs[i].to + off);
        }
    }
    return NULL;
}

/* The quantities the right side uses, from the (possibly perturbed) copy. */
static void derive(ode_ctx *c) {
    const sync_system *s = &c->sys;
    const sync_actuation *a = &c->act;
    c->j1 = s->inertia_sleeve + s->inertia_ring;
    c->j3 = s->inertia_gear;
    c->jr = s->inertia_ring;
    c->scale = a->ratio * a->efficiency;
    c->radius = a->mean_radius;
    c->cone = a->cone_count * a->mean_radius / sin(a->half_angle);
    c->face = a->has_width ? sin(a->half_angle) * 2.0 * SYNC_PI * a->mean_radius * a->width : 0.0;
    c->area = a->has_width ? a->cone_count * 2.0 * SYNC_PI * a->mean_radius * a->width : 0.0;
    if (c->thermal) {
        c->share = sync_thermal_share(&c->th);
        c->mc = c->th.ring_mass * c->th.ring_specific_heat;
        c->ha = c->th.cooling_coefficient * c->th.cooling_area;
        c->toil = c->th.oil_temperature;
        c->cf = c->share / (c->area * c->th.ring_effusivity * sqrt(SYNC_PI));
    }
}

void sync_ode_unpack(ode_ctx *c) {
    if (c->np > 0) {
        for (size_t i = 0; i < c->np; i++) {
            *c->slot[i] = c->p[i];
        }
        derive(c);
    }
}

sync_status sync_ode_copy(ode_ctx *c, const sync_coupled *m, double span) {
    c->sys = *m->sys;
    c->act = *m->act;
    c->fr = *m->friction;
    c->thermal = m->thermal != NULL;
    if (c->thermal) {
        c->th = *m->thermal;
    }
    size_t nv = m->sys->vehicle.count, nd = m->sys->drag.count, nf = m->shift_force->count;
    c->terms = malloc((nv + nd + nf + 1) * sizeof *c->terms);
    if (c->terms == NULL) {
        return SYNC_ERR_NO_MEMORY;
    }
    if (nv) {
        memcpy(c->terms, m->sys->vehicle.terms, nv * sizeof *c->terms);
    }
    if (nd) {
        memcpy(c->terms + nv, m->sys->drag.terms, nd * sizeof *c->terms);
    }
    if (nf) {
        memcpy(c->terms + nv + nd, m->shift_force->terms, nf * sizeof *c->terms);
    }
    c->vehicle = (sync_profile){c->terms, nv};
    c->drag = (sync_profile){c->terms + nv, nd};
    c->force = (sync_profile){c->terms + nv + nd, nf};
    c->nz = c->thermal ? SYNC_FLASH_TERMS : 0;
    c->iq = c->thermal ? Y_Z + c->nz : 2;
    c->ny = c->iq;
    c->span = span;
    sync_flash_kernel(span, c->rate, c->weight);
    derive(c);
    return SYNC_OK;
}

/* ---- The right side ------------------------------------------------------------------------- */

void sync_ode_point(const ode_ctx *c, double t, double w1, double w3, double ts, ode_point *pt) {
    if (c->cached && c->np == 0 && c->cache_at[0] == t && c->cache_at[1] == w1 &&
        c->cache_at[2] == w3 && c->cache_at[3] == ts) {
        *pt = c->cache;
        return;
    }
    if (c->cached && c->np == 0 && c->cache_at[0] == t) {
        /* the loads and the force depend on t alone: CVODE's Newton iterations, the Jacobian and
         * the root functions ask at one t for several states */
        pt->fa = c->cache.fa;
        pt->mv = c->cache.mv;
        pt->md = c->cache.md;
    } else {
        pt->fa = c->scale * sync_profile_level(&c->force, 0, t, false);
        pt->mv = sync_profile_level(&c->vehicle, 0, t, false);
        pt->md = sync_profile_level(&c->drag, 0, t, false);
    }
    pt->fplus = pt->fa > 0.0 ? pt->fa : 0.0;
    pt->slip = w3 - w1;
    pt->ts = ts;
    pt->v = c->radius * fabs(pt->slip);
    pt->pressure = c->face > 0.0 ? pt->fplus / c->face : 0.0;
    pt->mu = sync_friction_eval(&c->fr, pt->v, ts, pt->pressure);
    pt->k = c->cone * pt->fplus; /* M_c per unit of mu */
    /* the slip is positive until lock-up; the torque keeps its sign past it so that the right
     * side stays smooth where the root is located */
    pt->mc = pt->k * pt->mu.mu;
    pt->power = pt->mc * pt->slip;
    pt->d_w1 = (pt->mc - pt->mv) / c->j1;
    pt->d_w3 = (-pt->mc - pt->md) / c->j3;
    pt->d_slip = pt->d_w3 - pt->d_w1;
    ode_ctx *m = (ode_ctx *)c; /* the cache is the context's own scratch, not the model */
    m->cached = true;
    m->cache_at[0] = t;
    m->cache_at[1] = w1;
    m->cache_at[2] = w3;
    m->cache_at[3] = ts;
    m->cache = *pt;
}

double sync_ode_surface(const ode_ctx *c, const double *y) {
    if (!c->thermal) {
        return 0.0;
    }
    double ts = y[Y_TB];
    for (size_t j = 0; j < c->nz; j++) {
        ts += y[Y_Z + j];
    }
    return ts;
}

int sync_ode_rhs(realtype t, N_Vector yv, N_Vector ydot, void *data) {
    ode_ctx *c = data;
    sync_ode_unpack(c);
    const double *y = N_VGetArrayPointer(yv);
    double *f = N_VGetArrayPointer(ydot);
    ode_point pt;
    sync_ode_point(c, t, y[Y_W1], y[Y_W3], sync_ode_surface(c, y), &pt);
    f[Y_W1] = pt.d_w1;
    f[Y_W3] = pt.d_w3;
    if (c->thermal) {
        f[Y_TB] = (c->share * pt.power - c->ha * (y[Y_TB] - c->toil)) / c->mc;
        double drive = c->cf * pt.power;
        for (size_t j = 0; j < c->nz; j++) {
            f[Y_Z + j] = -c->rate[j] * y[Y_Z + j] + c->weight[j] * drive;
        }
    }
    for (size_t i = 0; i < c->ny; i++) {
        if (!isfinite(f[i])) {
            c->failed = 1;
            return -1;
        }
    }
    return 0;
}

/*
 * M_c depends on w_1, w_3 (through v) and on T_s = T_b + sum z; P = M_c s. The speeds' rows are
 * grad M_c / J_1 and -grad M_c / J_3, the temperatures' rows multiples of grad P, plus the
 * diagonal of the cooling and the kernel's rates.
 */
void sync_ode_gradient(const ode_ctx *c, double t, const double *y, ode_gradient *g) {
    ode_point pt;
    sync_ode_point(c, t, y[Y_W1], y[Y_W3], sync_ode_surface(c, y), &pt);
    double sg = pt.slip >= 0.0 ? 1.0 : -1.0;
    g->dmc_dw3 = pt.k * pt.mu.d_speed * c->radius * sg;
    g->dmc_dw1 = -g->dmc_dw3;
    g->dmc_dt = c->thermal ? pt.k * pt.mu.d_temperature : 0.0;
    g->slip = pt.slip;
    g->mc = pt.mc;
}

void sync_ode_jacobian_constant(const ode_ctx *c, double *d, double *u2) {
    for (size_t k = 0; k < c->iq; k++) {
        d[k] = u2[k] = 0.0;
    }
    if (c->thermal) {
        u2[Y_TB] = c->share / c->mc;
        d[Y_TB] = -c->ha / c->mc;
        for (size_t j = 0; j < c->nz; j++) {
            u2[Y_Z + j] = c->weight[j] * c->cf;
            d[Y_Z + j] = -c->rate[j];
        }
    }
}

/* ---- Rates along the trajectory and the root functions -------------------------------------- */

void sync_ode_rates(const ode_ctx *c, double t, const double *y, ode_rates *r) {
    ode_point *pt = &r->pt;
    sync_ode_point(c, t, y[Y_W1], y[Y_W3], sync_ode_surface(c, y), pt);
    r->d_ts = 0.0;
    if (c->thermal) {
        double s = (c->share * pt->power - c->ha * (y[Y_TB] - c->toil)) / c->mc;
        double drive = c->cf * pt->power;
        for (size_t j = 0; j < c->nz; j++) {
            s += -c->rate[j] * y[Y_Z + j] + c->weight[j] * drive;
        }
        r->d_ts = s;
    }
    r->fa_rate = c->scale * sync_profile_rate(&c->force, t);
    double d_fplus = pt->fa > 0.0 ? r->fa_rate : 0.0;
    double d_v = c->radius * (pt->slip >= 0.0 ? 1.0 : -1.0) * pt->d_slip;
    double d_p = c->face > 0.0 ? d_fplus / c->face : 0.0;
    r->d_mu = pt->mu.d_speed * d_v + pt->mu.d_temperature * r->d_ts + pt->mu.d_pressure * d_p;
    r->d_mc = c->cone * (d_fplus * pt->mu.mu + pt->fplus * r->d_mu);
    r->d_power = r->d_mc * pt->slip + pt->mc * pt->d_slip;
}

void sync_ode_state(const ode_ctx *c, const double *y, const double *q,
                    const sync_coupled_state *s0, sync_coupled_state *s) {
    s->omega_1 = y[Y_W1];
    s->omega_3 = y[Y_W3];
    s->angle_1 = s0->angle_1 + q[Q_A1];
    s->angle_3 = s0->angle_3 + q[Q_A3];
    s->work = s0->work + q[Q_WORK];
    s->bulk_temperature = c->thermal ? y[Y_TB] : 0.0;
    s->flash_span = c->span;
    for (size_t j = 0; j < SYNC_FLASH_TERMS; j++) {
        s->flash[j] = j < c->nz ? y[Y_Z + j] : 0.0;
    }
}

int sync_ode_roots(realtype t, N_Vector yv, realtype *g, void *data) {
    ode_ctx *c = data;
    sync_ode_unpack(c);
    const double *y = N_VGetArrayPointer(yv);
    ode_rates r;
    sync_ode_rates(c, t, y, &r);
    for (int i = 0; i < c->nroots; i++) {
        switch (c->roots[i]) {
            case R_SLIP:
                g[i] = r.pt.slip;
                break;
            case R_SLIP_RATE:
                g[i] = r.pt.d_slip;
                break;
            case R_POWER_RATE:
                g[i] = r.d_power;
                break;
            case R_TORQUE_RATE:
                g[i] = r.d_mc;
                break;
            case R_MU_RATE:
                g[i] = r.d_mu;
                break;
            case R_SURFACE_RATE:
                g[i] = r.d_ts;
                break;
            case R_FORCE:
                g[i] = r.pt.fa;
                break;
            case R_KNOT: {
                const double at[3] = {r.pt.v, r.pt.ts, r.pt.pressure};
                g[i] = at[c->knot_axis[i]] - c->knot[i];
                break;
            }
            case R_EVENT: {
                /* the event sees the flow; the integrals (angles, heat) are known only after
                 * the phase, and read 0 here */
                sync_coupled_state s, s0 = {0};
                const double q[NQ] = {0};
                sync_ode_state(c, y, q, &s0, &s);
                g[i] = c->opt->event(c->opt->event_ctx, t, &s);
                break;
            }
            default:
                g[i] = 1.0;
                break;
        }
        if (!isfinite(g[i])) {
            c->failed = 1;
            return -1;
        }
        /* a function that is exactly 0 on an interval (P' and M_c' while the cone is open, mu'
         * where a table is flat, s' with no torque at all) would stop CVODE ("root at and very near
         * t"): an exact zero counts as positive, so a sign change is found where the zero begins or
         * ends, never inside it */
        if (g[i] == 0.0) {
            g[i] = DBL_MIN;
        }
    }
    return 0;
}

/* ---- Profiles' rates ------------------------------------------------------------------------- */

double sync_profile_rate(const sync_profile *p, double t) {
    double sum = 0.0;
    for (size_t i = 0; i < p->count; i++) {
        const sync_term *tm = &p->terms[i];
        switch (tm->kind) {
            case SYNC_TERM_CONSTANT:
                break;
            case SYNC_TERM_HARMONIC: {
                double w = tm->u.harmonic.angular_frequency;
                sum += tm->u.harmonic.amplitude * w * cos(w * t + tm->u.harmonic.phase);
                break;
            }
            case SYNC_TERM_POLYNOMIAL: {
                const double *c = tm->u.polynomial.coef;
                double d = 0.0;
                for (size_t k = tm->u.polynomial.count; k-- > 1;) {
                    d = d * t + (double)k * c[k];
                }
                sum += d;
                break;
            }
            case SYNC_TERM_TABLE: {
                const double *ts = tm->u.table.t, *vs = tm->u.table.value;
                size_t n = tm->u.table.n;
                if (n < 2 || t < ts[0] || t >= ts[n - 1]) {
                    break;
                }
                size_t lo = 0, hi = n - 1; /* ts[lo] <= t < ts[hi] */
                while (hi - lo > 1) {
                    size_t mid = lo + (hi - lo) / 2;
                    if (ts[mid] <= t) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                sum += (vs[lo + 1] - vs[lo]) / (ts[lo + 1] - ts[lo]);
                break;
            }
        }
    }
    return sum;
}

double sync_coupled_axial_force(const sync_coupled *m, double t) {
    return m->act->ratio * m->act->efficiency * sync_profile_level(m->shift_force, 0, t, false);
}
