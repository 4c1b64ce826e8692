/* sync_timeshift.c - a torque profile moved in time, so that a later phase starts at its 0. */
#include "sync_internal.h"

#include <math.h>
#include <stdint.h>

/* A table's value at t (held at its end values), as sync_term_eval gives it. */
static double table_value(const sync_term *term, double t) {
    double v;
    sync_term_eval(term, t, &v, NULL, NULL);
    return v;
}

/* Polynomial coefficients of p(t0 + tau) in tau (Horner's synthetic division, repeated). */
static void polynomial_shift(const double *c, size_t count, double t0, double *q) {
    for (size_t i = 0; i < count; i++) {
        q[i] = c[i];
    }
    for (size_t j = 0; j + 1 < count; j++) {
        for (size_t i = count - 1; i > j; i--) {
            q[i - 1] += t0 * q[i];
        }
    }
}

size_t sync_profile_shift(const sync_profile *p, double t0, double k, sync_term *out, double *work,
                          size_t work_len) {
    size_t used = 0;
    for (size_t i = 0; i < p->count; i++) {
        const sync_term *in = &p->terms[i];
        sync_term *o = &out[i];
        *o = *in;
        switch (in->kind) {
            case SYNC_TERM_CONSTANT:
                o->u.constant.value = k * in->u.constant.value;
                break;
            case SYNC_TERM_HARMONIC: {
                double ph = in->u.harmonic.phase + in->u.harmonic.angular_frequency * t0;
                o->u.harmonic.amplitude = k * in->u.harmonic.amplitude;
                o->u.harmonic.phase = fmod(ph, 2.0 * SYNC_PI);
                o->u.harmonic.cached = false;
                sync_term_prepare(o);
                break;
            }
            case SYNC_TERM_POLYNOMIAL: {
                size_t n = in->u.polynomial.count;
                polynomial_shift(in->u.polynomial.coef, n, t0, o->u.polynomial.coef);
                for (size_t j = 0; j < n; j++) {
                    o->u.polynomial.coef[j] *= k;
                }
                break;
            }
            case SYNC_TERM_TABLE: {
                size_t n = in->u.table.n, first = 0;
                while (first < n && in->u.table.t[first] <= t0) {
                    first++;
                }
                bool lead = first > 0; /* the points up to t0 become one point at 0 */
                size_t m = n - first + (lead ? 1 : 0);
                if (work_len - used < 4 * m || used > work_len) {
                    return SIZE_MAX;
                }
                double *t = work + used, *v = t + m, *c1 = v + m, *c2 = c1 + m;
                used += 4 * m;
                size_t j = 0;
                if (lead) {
                    t[0] = 0.0;
                    v[0] = k * table_value(in, t0);
                    j = 1;
                }
                for (size_t q = first; q < n; q++, j++) {
                    t[j] = in->u.table.t[q] - t0;
                    v[j] = k * in->u.table.value[q];
                }
                o->u.table.t = t;
                o->u.table.value = v;
                o->u.table.cum1 = c1;
                o->u.table.cum2 = c2;
                o->u.table.n = m;
                o->u.table.n_value = m;
                sync_term_prepare(o);
                break;
            }
        }
    }
    return used;
}
