/* sync_friction.c - cone friction laws: constant, Stribeck, tables over v, T and p; validation. */
#include "sync_internal.h"

#include <math.h>
#include <stdint.h>

/* The cell of a lookup on one axis: lower index i and weight u of x[i + 1] (0 <= u <= 1). Held
 * at the ends outside the range, with the clamp bit set; a one-point axis is constant. */
static void axis_cell(const double *x, size_t n, double v, size_t *i, double *u, double *inv_h,
                      unsigned *clamped, unsigned low, unsigned high) {
    *inv_h = 0.0;
    if (n < 2) {
        *i = 0;
        *u = 0.0;
        return;
    }
    if (!(v >= x[0])) {
        *i = 0;
        *u = 0.0;
        if (v < x[0]) {
            *clamped |= low;
        }
        return;
    }
    if (v >= x[n - 1]) {
        *i = n - 2;
        *u = 1.0;
        if (v > x[n - 1]) {
            *clamped |= high;
        }
        return;
    }
    size_t lo = 0, hi = n - 1; /* x[lo] <= v < x[hi] */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (x[mid] <= v) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    *i = lo;
    *inv_h = 1.0 / (x[lo + 1] - x[lo]);
    *u = (v - x[lo]) * *inv_h;
}

/* Multilinear interpolation over the table's axes, with partials. */
static sync_mu table_eval(const sync_friction *f, double v, double T, double p) {
    sync_mu r = {0};
    size_t nv = f->n_speed, nt = f->n_temperature ? f->n_temperature : 1;
    size_t np = f->n_pressure ? f->n_pressure : 1;
    size_t iv, it = 0, ip = 0;
    double uv, ut = 0.0, up = 0.0, hv, ht = 0.0, hp = 0.0;
    axis_cell(f->speed, nv, v, &iv, &uv, &hv, &r.clamped, SYNC_CLAMP_SPEED_LOW,
              SYNC_CLAMP_SPEED_HIGH);
    if (f->n_temperature) {
        axis_cell(f->temperature, nt, T, &it, &ut, &ht, &r.clamped, SYNC_CLAMP_TEMPERATURE_LOW,
                  SYNC_CLAMP_TEMPERATURE_HIGH);
    }
    if (f->n_pressure) {
        axis_cell(f->pressure, np, p, &ip, &up, &hp, &r.clamped, SYNC_CLAMP_PRESSURE_LOW,
                  SYNC_CLAMP_PRESSURE_HIGH);
    }
    /* the corners of the cell: 2 per axis that has two points or more */
    size_t dv = nv > 1, dt = nt > 1, dp = np > 1;
    if (!dp) { /* no pressure axis (the usual table): the same sums without its weight of 1 */
        const double *row = f->value + it * nv + iv;
        for (size_t b = 0; b <= dt; b++, row += nv) {
            double wt = b ? ut : 1.0 - ut, gt = b ? ht : -ht;
            for (size_t c = 0; c <= dv; c++) {
                double wv = c ? uv : 1.0 - uv, gv = c ? hv : -hv;
                double x = row[c];
                r.mu += wt * wv * x;
                r.d_speed += wt * gv * x;
                r.d_temperature += gt * wv * x;
            }
        }
        return r;
    }
    for (size_t a = 0; a <= dp; a++) {
        double wp = a ? up : 1.0 - up, gp = a ? hp : -hp;
        for (size_t b = 0; b <= dt; b++) {
            double wt = b ? ut : 1.0 - ut, gt = b ? ht : -ht;
            for (size_t c = 0; c <= dv; c++) {
                double wv = c ? uv : 1.0 - uv, gv = c ? hv : -hv;
                double x = f->value[((ip + a) * nt + (it + b)) * nv + (iv + c)];
                r.mu += wp * wt * wv * x;
                r.d_speed += wp * wt * gv * x;
                r.d_temperature += wp * gt * wv * x;
                r.d_pressure += gp * wt * wv * x;
            }
        }
    }
    return r;
}

static sync_mu law_eval(const sync_friction *f, double v, double T, double p) {
    switch (f->law) {
        case SYNC_FRICTION_CONSTANT:
            return (sync_mu){.mu = f->mu};
        case SYNC_FRICTION_STRIBECK: {
            double x = v / f->stribeck_speed, d = f->exponent, drop = f->mu_static - f->mu_dynamic;
            double xd = pow(x, d), e = exp(-xd);
            sync_mu r = {.mu = f->mu_dynamic + drop * e};
            /* d/dv of exp(-x^d) = -d x^(d-1) e / v_s; at v = 0 it is left 0 (exact for d > 1;
             * only the Jacobian uses it, and the value itself is exact) */
            if (x > 0.0) {
                r.d_speed = -drop * e * d * xd / x / f->stribeck_speed;
            }
            return r;
        }
        case SYNC_FRICTION_TABLE:
            break;
    }
    return table_eval(f, v, T, p);
}

sync_mu sync_friction_eval(const sync_friction *f, double v, double T, double p) {
    sync_mu r = law_eval(f, v, T, p);
    if (f->has_temperature_factor) {
        double phi = 1.0 + f->temperature_coefficient * (T - f->reference_temperature);
        if (phi > 0.0) {
            r.d_temperature = r.d_temperature * phi + r.mu * f->temperature_coefficient;
            r.d_speed *= phi;
            r.d_pressure *= phi;
            r.mu *= phi;
        } else {
            r = (sync_mu){.clamped = r.clamped | SYNC_CLAMP_FACTOR};
        }
    }
    return r;
}

double sync_friction_static(const sync_friction *f, double T, double p) {
    if (f->law == SYNC_FRICTION_TABLE) {
        return sync_friction_eval(f, 0.0, T, p).mu;
    }
    sync_friction s = *f;
    s.law = SYNC_FRICTION_CONSTANT;
    s.mu = f->mu_static;
    return sync_friction_eval(&s, 0.0, T, p).mu;
}

bool sync_friction_uses_temperature(const sync_friction *f) {
    return f->has_temperature_factor || (f->law == SYNC_FRICTION_TABLE && f->n_temperature > 1);
}

bool sync_friction_is_constant(const sync_friction *f) {
    if (f->has_temperature_factor && f->temperature_coefficient != 0.0) {
        return false;
    }
    if (f->law == SYNC_FRICTION_CONSTANT) {
        return true;
    }
    if (f->law == SYNC_FRICTION_STRIBECK) {
        return f->mu_static == f->mu_dynamic;
    }
    for (size_t i = 1; i < f->n_value; i++) {
        if (f->value[i] != f->value[0]) {
            return false;
        }
    }
    return true;
}

/* ---- Validation ------------------------------------------------------------------------------ */

/* An axis: 1 to SYNC_FRICTION_MAX_AXIS finite points, strictly increasing. */
static void axis(sync_issue_list *l, sync_field field, const double *x, size_t n,
                 bool non_negative) {
    if (n == 0 || x == NULL) {
        sync_issue_at(l, field, SYNC_ERR_TABLE_EMPTY, SIZE_MAX, 0.0);
        return;
    }
    if (n > SYNC_FRICTION_MAX_AXIS) {
        sync_issue_at(l, field, SYNC_ERR_ABOVE_LIMIT, SIZE_MAX, SYNC_FRICTION_MAX_AXIS);
        return;
    }
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i])) {
            sync_issue_at(l, field, SYNC_ERR_NOT_FINITE, i, 0.0);
        } else if (i == 0 && non_negative && x[0] < 0.0) {
            sync_issue_at(l, field, SYNC_ERR_NEGATIVE, 0, 0.0);
        } else if (i > 0 && isfinite(x[i - 1]) && !(x[i] > x[i - 1])) {
            sync_issue_at(l, field, SYNC_ERR_TABLE_NOT_INCREASING, i, 0.0);
        }
    }
}

size_t sync_validate_friction(const sync_friction *f, sync_issue *out, size_t cap) {
    sync_issue_list l = {.out = out, .cap = out == NULL ? 0 : cap};
    if (f == NULL) {
        return 1;
    }
    switch (f->law) {
        case SYNC_FRICTION_CONSTANT:
            sync_issue_positive(&l, SYNC_FIELD_FRICTION_MU, f->mu);
            if (!(f->mu_static == f->mu)) { /* else named once, as mu */
                sync_issue_positive(&l, SYNC_FIELD_FRICTION_STATIC, f->mu_static);
            }
            break;
        case SYNC_FRICTION_STRIBECK:
            sync_issue_positive(&l, SYNC_FIELD_FRICTION_DYNAMIC, f->mu_dynamic);
            sync_issue_positive(&l, SYNC_FIELD_FRICTION_STATIC, f->mu_static);
            sync_issue_positive(&l, SYNC_FIELD_FRICTION_STRIBECK_SPEED, f->stribeck_speed);
            sync_issue_positive(&l, SYNC_FIELD_FRICTION_EXPONENT, f->exponent);
            break;
        case SYNC_FRICTION_TABLE: {
            axis(&l, SYNC_FIELD_FRICTION_SPEED, f->speed, f->n_speed, true);
            if (f->n_temperature) {
                axis(&l, SYNC_FIELD_FRICTION_TEMPERATURE, f->temperature, f->n_temperature, false);
            }
            if (f->n_pressure) {
                axis(&l, SYNC_FIELD_FRICTION_PRESSURE, f->pressure, f->n_pressure, true);
            }
            size_t n = f->n_speed * (f->n_temperature ? f->n_temperature : 1) *
                       (f->n_pressure ? f->n_pressure : 1);
            if (f->n_value != n || f->value == NULL) {
                sync_issue_at(&l, SYNC_FIELD_FRICTION_VALUE, SYNC_ERR_TABLE_LENGTH, SIZE_MAX,
                              (double)n);
            } else if (n > SYNC_FRICTION_MAX_VALUES) {
                sync_issue_at(&l, SYNC_FIELD_FRICTION_VALUE, SYNC_ERR_ABOVE_LIMIT, SIZE_MAX,
                              SYNC_FRICTION_MAX_VALUES);
            } else {
                for (size_t i = 0; i < n; i++) {
                    if (!isfinite(f->value[i])) {
                        sync_issue_at(&l, SYNC_FIELD_FRICTION_VALUE, SYNC_ERR_NOT_FINITE, i, 0.0);
                    } else if (!(f->value[i] > 0.0)) {
                        sync_issue_at(&l, SYNC_FIELD_FRICTION_VALUE, SYNC_ERR_NOT_POSITIVE, i, 0.0);
                    }
                }
            }
            break;
        }
        default:
            sync_issue_at(&l, SYNC_FIELD_FRICTION_MU, SYNC_ERR_ARGUMENT, SIZE_MAX, 0.0);
            break;
    }
    if (f->has_temperature_factor) {
        if (!isfinite(f->temperature_coefficient)) {
            sync_issue_at(&l, SYNC_FIELD_FRICTION_COEFFICIENT, SYNC_ERR_NOT_FINITE, SIZE_MAX, 0.0);
        }
        if (!isfinite(f->reference_temperature)) {
            sync_issue_at(&l, SYNC_FIELD_FRICTION_REFERENCE, SYNC_ERR_NOT_FINITE, SIZE_MAX, 0.0);
        }
    }
    return l.count;
}
