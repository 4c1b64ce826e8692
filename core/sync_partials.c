/* sync_partials.c - a term's parameters: how many, and the partials of its first integral. */
#include "sync_internal.h"

#include <math.h>

size_t sync_term_param_count(const sync_term *term) {
    switch (term->kind) {
        case SYNC_TERM_CONSTANT:
            return 1;
        case SYNC_TERM_HARMONIC:
            return 3;
        case SYNC_TERM_POLYNOMIAL:
            return term->u.polynomial.count;
        case SYNC_TERM_TABLE:
            return term->u.table.n;
    }
    return 0;
}

void sync_term_integral_partials(const sync_term *term, double t, double *out) {
    switch (term->kind) {
        case SYNC_TERM_CONSTANT:
            out[0] = t;
            return;
        case SYNC_TERM_HARMONIC: {
            double a = term->u.harmonic.amplitude, w = term->u.harmonic.angular_frequency;
            double phi = term->u.harmonic.phase, x = w * t;
            double sp = sin(phi), cp = cos(phi);
            if (fabs(x) < 1.0) { /* as harmonic_eval_sc: scaled by t, never divided by w */
                small_x r = sync_small_x_ratios(x);
                out[0] = t * (cp * r.c2 * x + sp * r.s1);
                /* x cos x - sin x = x^3 (s3 - c2) */
                out[1] = a * t * t * (cp * (r.s1 - r.c2) + sp * x * (r.s3 - r.c2));
                out[2] = a * t * (cp * r.s1 - sp * r.c2 * x);
                return;
            }
            double sx = sin(x), half = sin(0.5 * x);
            double omc = 2.0 * half * half;
            double g = cp * omc + sp * sx; /* cos phi - cos(x + phi) */
            out[0] = g / w;
            out[1] = a / w * (t * sin(x + phi) - g / w);
            out[2] = a / w * (cp * sx - sp * omc);
            return;
        }
        case SYNC_TERM_POLYNOMIAL: {
            double p = t;
            for (size_t k = 0; k < term->u.polynomial.count; k++) {
                out[k] = p / (double)(k + 1);
                p *= t;
            }
            return;
        }
        case SYNC_TERM_TABLE: {
            const double *ts = term->u.table.t;
            size_t n = term->u.table.n;
            for (size_t j = 0; j < n; j++) {
                out[j] = 0.0;
            }
            out[0] += fmin(t, ts[0]);
            for (size_t i = 0; i + 1 < n && t > ts[i]; i++) {
                double h = ts[i + 1] - ts[i];
                double x = fmin(t, ts[i + 1]) - ts[i];
                double tail = 0.5 * x * x / h;
                out[i] += x - tail;
                out[i + 1] += tail;
            }
            if (t > ts[n - 1]) {
                out[n - 1] += t - ts[n - 1];
            }
            return;
        }
    }
}
