/* sync_profile.c - torque terms: values, closed-form integrals, partials and derivative bounds. */
#include "sync_internal.h"

#include <math.h>
#include <stdint.h>

/* Index of the last knot <= t of a table (t >= t[0]), by binary search. */
static size_t table_segment(const double *ts, size_t n, double t) {
    size_t lo = 0, hi = n - 1;
    while (lo < hi) {
        size_t mid = lo + (hi - lo + 1) / 2;
        if (ts[mid] <= t) {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    return lo;
}

sync_status sync_term_prepare(sync_term *term) {
    if (term == NULL) {
        return SYNC_ERR_ARGUMENT;
    }
    if (term->kind == SYNC_TERM_HARMONIC) {
        double phi = term->u.harmonic.phase;
        term->u.harmonic.cached = true;
        term->u.harmonic.cached_phase = phi;
        term->u.harmonic.sin_phase = sin(phi);
        term->u.harmonic.cos_phase = cos(phi);
        return SYNC_OK;
    }
    if (term->kind != SYNC_TERM_TABLE) {
        return SYNC_OK;
    }
    const double *ts = term->u.table.t, *vs = term->u.table.value;
    double *c1 = term->u.table.cum1, *c2 = term->u.table.cum2;
    size_t n = term->u.table.n;
    if (ts == NULL || vs == NULL || c1 == NULL || c2 == NULL || n == 0) {
        return SYNC_ERR_ARGUMENT;
    }
    double max_v = fabs(vs[0]), max_s = 0.0, lo = vs[0], hi = vs[0];
    c1[0] = vs[0] * ts[0];
    c2[0] = 0.5 * vs[0] * ts[0] * ts[0];
    for (size_t i = 0; i + 1 < n; i++) {
        double h = ts[i + 1] - ts[i];
        double slope = (vs[i + 1] - vs[i]) / h;
        c1[i + 1] = c1[i] + h * (vs[i] + 0.5 * slope * h);
        c2[i + 1] = c2[i] + h * (c1[i] + h * (0.5 * vs[i] + slope * h / 6.0));
        max_v = fmax(max_v, fabs(vs[i + 1]));
        max_s = fmax(max_s, fabs(slope));
        lo = fmin(lo, vs[i + 1]);
        hi = fmax(hi, vs[i + 1]);
    }
    term->u.table.max_abs_value = max_v;
    term->u.table.max_abs_slope = max_s;
    term->u.table.min_value = lo;
    term->u.table.max_value = hi;
    return SYNC_OK;
}

/* x - sin x without cancellation for small |x|; sx is sin x. */
static double x_minus_sin(double x, double sx) {
    if (fabs(x) >= 1.0) {
        return x - sx;
    }
    static const double ratio[9] = {1.0 / 20,  1.0 / 42,  1.0 / 72,  1.0 / 110, 1.0 / 156,
                                    1.0 / 210, 1.0 / 272, 1.0 / 342, 1.0 / 420};
    double x2 = x * x, term = x * x2 / 6.0, sum = 0.0;
    for (int k = 0; k < 9; k++) { /* x^3/3! - x^5/5! + ... through x^19/19! */
        sum += term;
        term *= -x2 * ratio[k]; /* 1 / ((2k + 4)(2k + 5)) */
    }
    return sum;
}

/* sync_small_x_ratios (sync_internal.h says why): a harmonic's integrals where x or w is tiny. */
small_x sync_small_x_ratios(double x) {
    double u = -x * x, p = 1.0, f1 = 1.0, f2 = 0.5, f3 = 1.0 / 6.0; /* 1/1!, 1/2!, 1/3! */
    small_x r = {0.0, 0.0, 0.0};
    for (int k = 0; k <= 10; k++) { /* (-x^2)^k over (2k+1)!, (2k+2)!, (2k+3)! */
        r.s1 += p * f1;
        r.c2 += p * f2;
        r.s3 += p * f3;
        p *= u;
        double n = 2.0 * k + 2.0;
        f1 /= n * (n + 1.0);
        f2 /= (n + 1.0) * (n + 2.0);
        f3 /= (n + 2.0) * (n + 3.0);
    }
    return r;
}

/* A sin(w t + phi) and its first two integrals from 0, given sin phi, cos phi, A/w and A/w^2
 * (computed once per term when sampling); one sine and one cosine (of w t / 2: sin x = 2 sh ch
 * and 1 - cos x = 2 sh^2, free of cancellation). Where x or w is so small that those forms
 * under- or overflow, the integrals come from sync_small_x_ratios, scaled by t, not divided by w.
 */
static inline void harmonic_eval_sc(double a, double w, double sp, double cp, double a_w,
                                    double a_w2, double t, double *value, double *i1, double *i2) {
    double x = w * t, sh, ch;
#if defined(__GNUC__) && !defined(__clang__)
    __builtin_sincos(0.5 * x, &sh, &ch); /* one call for both (glibc's sincos) */
#else
    sh = sin(0.5 * x);
    ch = cos(0.5 * x);
#endif
    double sx = 2.0 * sh * ch, one_minus_cos = 2.0 * sh * sh;
    if (value != NULL) {
        *value = a * (sx * cp + (1.0 - one_minus_cos) * sp); /* sin(x + phi) */
    }
    /* the closed forms below lose their range only for a frequency so low that A/w or A/w^2
     * overflows (their other factors then underflow: inf * 0); there the scaled forms */
    if (fabs(x) < 1.0 && !(isfinite(a_w) && isfinite(a_w2))) {
        small_x r = sync_small_x_ratios(x);
        if (i1 != NULL) { /* A t (cos phi (1 - cos x)/x + sin phi sin x / x) */
            *i1 = a * t * (cp * r.c2 * x + sp * r.s1);
        }
        if (i2 != NULL) { /* A t^2 (cos phi (x - sin x)/x^2 + sin phi (1 - cos x)/x^2) */
            *i2 = a * t * t * (cp * r.s3 * x + sp * r.c2);
        }
        return;
    }
    if (i1 != NULL) { /* A/w (cos phi - cos(x + phi)) */
        *i1 = a_w * (cp * one_minus_cos + sp * sx);
    }
    if (i2 != NULL) { /* A/w^2 (x cos phi - sin(x + phi) + sin phi) */
        *i2 = a_w2 * (cp * x_minus_sin(x, sx) + sp * one_minus_cos);
    }
}

/* sin and cos of a harmonic term's phase: from sync_term_prepare's cache while it is current. */
static void harmonic_phase(const sync_term *term, double *sp, double *cp) {
    if (term->u.harmonic.cached && term->u.harmonic.cached_phase == term->u.harmonic.phase) {
        *sp = term->u.harmonic.sin_phase;
        *cp = term->u.harmonic.cos_phase;
    } else {
        *sp = sin(term->u.harmonic.phase);
        *cp = cos(term->u.harmonic.phase);
    }
}

static void harmonic_eval(const sync_term *term, double t, double *value, double *i1, double *i2) {
    double a = term->u.harmonic.amplitude, w = term->u.harmonic.angular_frequency;
    if (i1 == NULL && i2 == NULL) { /* the common case of the check and the extrema */
        if (value != NULL) {
            *value = a * sin(w * t + term->u.harmonic.phase);
        }
        return;
    }
    double sp, cp;
    harmonic_phase(term, &sp, &cp);
    harmonic_eval_sc(a, w, sp, cp, a / w, i2 != NULL ? a / (w * w) : 0.0, t, value, i1, i2);
}

static void polynomial_eval(const double *c, size_t count, double t, double *value, double *i1,
                            double *i2) {
    double v = 0.0, s1 = 0.0, s2 = 0.0;
    for (size_t k = count; k-- > 0;) {
        double kk = (double)k;
        v = v * t + c[k];
        s1 = s1 * t + c[k] / (kk + 1.0);
        s2 = s2 * t + c[k] / ((kk + 1.0) * (kk + 2.0));
    }
    if (value != NULL) {
        *value = v;
    }
    if (i1 != NULL) {
        *i1 = s1 * t;
    }
    if (i2 != NULL) {
        *i2 = s2 * t * t;
    }
}

static void table_eval(const sync_term *term, double t, double *value, double *i1, double *i2) {
    const double *ts = term->u.table.t, *vs = term->u.table.value;
    const double *c1 = term->u.table.cum1, *c2 = term->u.table.cum2;
    size_t n = term->u.table.n;
    double v, a1, a2;
    if (t < ts[0]) {
        v = vs[0];
        a1 = vs[0] * t;
        a2 = 0.5 * vs[0] * t * t;
    } else {
        size_t i = table_segment(ts, n, t);
        double x = t - ts[i];
        double slope = (i + 1 < n) ? (vs[i + 1] - vs[i]) / (ts[i + 1] - ts[i]) : 0.0;
        v = vs[i] + slope * x;
        a1 = c1[i] + x * (vs[i] + 0.5 * slope * x);
        a2 = c2[i] + x * (c1[i] + x * (0.5 * vs[i] + slope * x / 6.0));
    }
    if (value != NULL) {
        *value = v;
    }
    if (i1 != NULL) {
        *i1 = a1;
    }
    if (i2 != NULL) {
        *i2 = a2;
    }
}

void sync_term_eval(const sync_term *term, double t, double *value, double *integral1,
                    double *integral2) {
    switch (term->kind) {
        case SYNC_TERM_CONSTANT: {
            double c = term->u.constant.value;
            if (value != NULL) {
                *value = c;
            }
            if (integral1 != NULL) {
                *integral1 = c * t;
            }
            if (integral2 != NULL) {
                *integral2 = 0.5 * c * t * t;
            }
            return;
        }
        case SYNC_TERM_HARMONIC:
            harmonic_eval(term, t, value, integral1, integral2);
            return;
        case SYNC_TERM_POLYNOMIAL:
            polynomial_eval(term->u.polynomial.coef, term->u.polynomial.count, t, value, integral1,
                            integral2);
            return;
        case SYNC_TERM_TABLE:
            table_eval(term, t, value, integral1, integral2);
            return;
    }
}

/* A term's value alone: what sync_term_eval writes to *value, bit for bit, without the
 * integrals (the check, the extrema and the root search evaluate values most). */
static double term_value(const sync_term *term, double t) {
    switch (term->kind) {
        case SYNC_TERM_CONSTANT:
            return term->u.constant.value;
        case SYNC_TERM_HARMONIC:
            return term->u.harmonic.amplitude *
                   sin(term->u.harmonic.angular_frequency * t + term->u.harmonic.phase);
        case SYNC_TERM_POLYNOMIAL: {
            const double *c = term->u.polynomial.coef;
            double v = 0.0;
            for (size_t k = term->u.polynomial.count; k-- > 0;) {
                v = v * t + c[k];
            }
            return v;
        }
        case SYNC_TERM_TABLE:
            break;
    }
    double v;
    table_eval(term, t, &v, NULL, NULL);
    return v;
}

double sync_profile_level(const sync_profile *p, int level, double t, bool static_only) {
    double sum = 0.0;
    if (level == 0) {
        for (size_t i = 0; i < p->count; i++) {
            if (!static_only || p->terms[i].kind != SYNC_TERM_HARMONIC) {
                sum += term_value(&p->terms[i], t);
            }
        }
        return sum;
    }
    for (size_t i = 0; i < p->count; i++) {
        const sync_term *term = &p->terms[i];
        if (static_only && term->kind == SYNC_TERM_HARMONIC) {
            continue;
        }
        double x = 0.0;
        sync_term_eval(term, t, level == 0 ? &x : NULL, level == 1 ? &x : NULL,
                       level == 2 ? &x : NULL);
        sum += x;
    }
    return sum;
}

void sync_profile_value_integral(const sync_profile *p, double t, bool static_only, double *value,
                                 double *integral1, double *magnitude) {
    double v = 0.0, s = 0.0, m = 0.0;
    for (size_t i = 0; i < p->count; i++) {
        const sync_term *term = &p->terms[i];
        if (static_only && term->kind == SYNC_TERM_HARMONIC) {
            continue;
        }
        double a, b;
        sync_term_eval(term, t, &a, &b, NULL);
        v += a;
        s += b;
        m += fabs(b);
    }
    *value = v;
    *integral1 = s;
    *magnitude += m;
}

void sync_profile_sample(const sync_profile *p, const double *t, size_t n, double *out,
                         size_t stride) {
    for (size_t i = 0; i < n; i++) {
        out[i * stride] = out[i * stride + 1] = out[i * stride + 2] = 0.0;
    }
    for (size_t k = 0; k < p->count; k++) {
        const sync_term *term = &p->terms[k];
        if (term->kind == SYNC_TERM_HARMONIC) { /* the phase's sine and cosine once per term */
            double a = term->u.harmonic.amplitude, w = term->u.harmonic.angular_frequency;
            double sp, cp, a_w = a / w, a_w2 = a / (w * w);
            harmonic_phase(term, &sp, &cp);
            for (size_t i = 0; i < n; i++) {
                double v, a1, a2, *o = out + i * stride;
                harmonic_eval_sc(a, w, sp, cp, a_w, a_w2, t[i], &v, &a1, &a2);
                o[0] += v;
                o[1] += a1;
                o[2] += a2;
            }
            continue;
        }
        if (term->kind == SYNC_TERM_CONSTANT) { /* as sync_term_eval, without the call */
            double c = term->u.constant.value;
            for (size_t i = 0; i < n; i++) {
                double *o = out + i * stride;
                o[0] += c;
                o[1] += c * t[i];
                o[2] += 0.5 * c * t[i] * t[i];
            }
            continue;
        }
        for (size_t i = 0; i < n; i++) {
            double v, a1, a2, *o = out + i * stride;
            sync_term_eval(term, t[i], &v, &a1, &a2);
            o[0] += v;
            o[1] += a1;
            o[2] += a2;
        }
    }
}

/* The Taylor coefficients of a polynomial at a: q[k] of p(a + s) = sum q[k] s^k. */
static void taylor_shift(const double *c, size_t count, double a, double *q) {
    for (size_t k = 0; k < count; k++) {
        q[k] = c[k];
    }
    for (size_t i = 0; i + 1 < count; i++) { /* repeated synthetic division */
        for (size_t k = count - 1; k > i; k--) {
            q[k - 1] += a * q[k];
        }
    }
}

void sync_profile_range(const sync_profile *p, double a, double b, bool static_only, double *lo,
                        double *hi) {
    double l = 0.0, u = 0.0, h = b - a;
    for (size_t i = 0; i < p->count; i++) {
        const sync_term *term = &p->terms[i];
        switch (term->kind) {
            case SYNC_TERM_CONSTANT:
                l += term->u.constant.value;
                u += term->u.constant.value;
                break;
            case SYNC_TERM_HARMONIC:
                if (!static_only) {
                    l -= fabs(term->u.harmonic.amplitude);
                    u += fabs(term->u.harmonic.amplitude);
                }
                break;
            case SYNC_TERM_POLYNOMIAL: {
                double q[SYNC_POLY_MAX_DEGREE + 1];
                size_t count = term->u.polynomial.count;
                taylor_shift(term->u.polynomial.coef, count, a, q);
                l += q[0];
                u += q[0];
                for (size_t j = 1; j < count; j++) {
                    if (q[j] == 0.0) {
                        continue;
                    }
                    double x = q[j] * pow(h, (double)j);
                    if (x > 0.0) {
                        u += x;
                    } else {
                        l += x;
                    }
                }
                break;
            }
            case SYNC_TERM_TABLE: {
                double va, vb;
                table_eval(term, a, &va, NULL, NULL);
                table_eval(term, b, &vb, NULL, NULL);
                double tl = fmin(va, vb), tu = fmax(va, vb);
                if (sync_profile_knots_between(&(sync_profile){.terms = term, .count = 1}, a, b) >
                    0) {
                    tl = fmin(tl, term->u.table.min_value);
                    tu = fmax(tu, term->u.table.max_value);
                }
                l += tl;
                u += tu;
                break;
            }
        }
    }
    *lo = l;
    *hi = u;
}

/* Bound on |p^(order)(a + s)| for s in [0, h] from the Taylor coefficients of p at a. */
static double polynomial_bound(const double *c, size_t count, int order, double a, double h) {
    double q[SYNC_POLY_MAX_DEGREE + 1];
    taylor_shift(c, count, a, q);
    double bound = 0.0;
    for (size_t j = (size_t)order; j < count; j++) {
        if (q[j] == 0.0) {
            continue; /* 0 * h^k is 0 even where h^k overflows */
        }
        double factor = 1.0;
        for (size_t m = 0; m < (size_t)order; m++) {
            factor *= (double)(j - m);
        }
        bound += fabs(q[j]) * factor * pow(h, (double)(j - (size_t)order));
    }
    return bound;
}

double sync_profile_bound(const sync_profile *p, int order, double a, double b, bool static_only) {
    double bound = 0.0, h = b - a;
    for (size_t i = 0; i < p->count; i++) {
        const sync_term *term = &p->terms[i];
        switch (term->kind) {
            case SYNC_TERM_CONSTANT:
                if (order == 0) {
                    bound += fabs(term->u.constant.value);
                }
                break;
            case SYNC_TERM_HARMONIC:
                if (!static_only) {
                    double w = term->u.harmonic.angular_frequency;
                    double scale = order == 0 ? 1.0 : order == 1 ? w : w * w;
                    bound += fabs(term->u.harmonic.amplitude) * scale;
                }
                break;
            case SYNC_TERM_POLYNOMIAL:
                bound += polynomial_bound(term->u.polynomial.coef, term->u.polynomial.count, order,
                                          a, h);
                break;
            case SYNC_TERM_TABLE: {
                const double *ts = term->u.table.t, *vs = term->u.table.value;
                size_t n = term->u.table.n;
                bool inside = a < ts[n - 1] && b > ts[0]; /* (a, b) may hold a knot */
                size_t knots = inside ? sync_profile_knots_between(
                                            &(sync_profile){.terms = term, .count = 1}, a, b)
                                      : 0;
                if (order == 0) {
                    if (knots == 0) { /* linear on [a, b]: the larger end */
                        double va, vb;
                        table_eval(term, a, &va, NULL, NULL);
                        table_eval(term, b, &vb, NULL, NULL);
                        bound += fmax(fabs(va), fabs(vb));
                    } else {
                        bound += term->u.table.max_abs_value;
                    }
                } else if (order == 1) {
                    if (knots == 0) {
                        size_t s = a < ts[0] ? n : table_segment(ts, n, a);
                        bound +=
                            (s + 1 < n) ? fabs((vs[s + 1] - vs[s]) / (ts[s + 1] - ts[s])) : 0.0;
                    } else {
                        bound += term->u.table.max_abs_slope;
                    }
                } else if (knots > 0) {
                    return HUGE_VAL;
                }
                break;
            }
        }
    }
    return bound;
}

double sync_profile_bound_between_knots(const sync_profile *p, int order, double a, double b) {
    double bound = 0.0;
    for (size_t i = 0; i < p->count; i++) {
        const sync_term *term = &p->terms[i];
        if (term->kind == SYNC_TERM_TABLE) {
            bound += order == 0   ? term->u.table.max_abs_value
                     : order == 1 ? term->u.table.max_abs_slope
                                  : 0.0;
        } else {
            bound +=
                sync_profile_bound(&(sync_profile){.terms = term, .count = 1}, order, a, b, false);
        }
    }
    return bound;
}

size_t sync_profile_knots_between(const sync_profile *p, double a, double b) {
    size_t count = 0;
    for (size_t i = 0; i < p->count; i++) {
        const sync_term *term = &p->terms[i];
        if (term->kind != SYNC_TERM_TABLE) {
            continue;
        }
        const double *ts = term->u.table.t;
        size_t n = term->u.table.n;
        if (b <= ts[0] || a >= ts[n - 1]) {
            continue;
        }
        /* first index with ts > a, and first index with ts >= b */
        size_t lo = (a < ts[0]) ? 0 : table_segment(ts, n, a) + 1;
        size_t hi = (b > ts[n - 1]) ? n : table_segment(ts, n, b);
        if (hi < n && ts[hi] < b) {
            hi++;
        }
        if (hi > lo) {
            count += hi - lo;
        }
    }
    return count;
}

double sync_profile_next_knot(const sync_profile *p, double t) {
    double next = HUGE_VAL;
    for (size_t i = 0; i < p->count; i++) {
        const sync_term *term = &p->terms[i];
        if (term->kind != SYNC_TERM_TABLE) {
            continue;
        }
        const double *ts = term->u.table.t;
        size_t n = term->u.table.n;
        if (t >= ts[n - 1]) {
            continue;
        }
        size_t k = (t < ts[0]) ? 0 : table_segment(ts, n, t) + 1;
        next = fmin(next, ts[k]);
    }
    return next;
}

const sync_profile *sync_system_profile(const sync_system *sys, sync_load load) {
    switch (load) {
        case SYNC_LOAD_VEHICLE:
            return &sys->vehicle;
        case SYNC_LOAD_DRAG:
            return &sys->drag;
        case SYNC_LOAD_CONTROL:
            break;
    }
    return &sys->control;
}

bool sync_profile_has_harmonic(const sync_profile *p) {
    for (size_t i = 0; i < p->count; i++) {
        if (p->terms[i].kind == SYNC_TERM_HARMONIC) {
            return true;
        }
    }
    return false;
}

bool sync_profile_is_constant(const sync_profile *p, double *sum) {
    double s = 0.0;
    for (size_t i = 0; i < p->count; i++) {
        if (p->terms[i].kind != SYNC_TERM_CONSTANT) {
            return false;
        }
        s += p->terms[i].u.constant.value;
    }
    if (sum != NULL) {
        *sum = s;
    }
    return true;
}
