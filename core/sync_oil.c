/* sync_oil.c - oil viscosity by Ubbelohde-Walther (DIN 51563) and the drag laws of the parts. */
#include "sync_gearbox.h"

#include "sync_assert.h"

#include <math.h>

#define KELVIN 273.15

/* W = lg lg(nu + 0.8), DIN 51563's ordinate of the viscosity-temperature sheet. */
static double walther(double nu) {
    return log10(log10(nu + 0.8));
}

double sync_viscosity(double nu40, double nu100, double celsius) {
    if (!(isfinite(nu40) && isfinite(nu100) && isfinite(celsius) && nu100 > 0.2 && nu40 > nu100 &&
          celsius > -KELVIN)) {
        return NAN;
    }
    double lt1 = log10(40.0 + KELVIN), lt2 = log10(100.0 + KELVIN);
    double w1 = walther(nu40), w2 = walther(nu100);
    double m = (w1 - w2) / (lt2 - lt1); /* the slope m of DIN 51563, > 0 */
    double w = w1 - m * (log10(celsius + KELVIN) - lt1);
    double nu = pow(10.0, pow(10.0, w)) - 0.8;
    return isfinite(nu) ? nu : (double)NAN;
}

/* The piecewise-linear row f(v) through (speed[k], row[k]), held beyond its ends: its integral
 * over [lo, hi], 0 <= lo <= hi. */
static double row_integral(const double *speed, const double *row, size_t n, double lo, double hi) {
    double sum = 0.0;
    if (lo < speed[0]) { /* held at row[0] below the first speed */
        double e = fmin(hi, speed[0]);
        sum += row[0] * (e - lo);
        lo = e;
    }
    for (size_t k = 0; k + 1 < n && lo < hi; k++) {
        double a = speed[k], b = speed[k + 1];
        if (hi <= a || lo >= b) {
            continue;
        }
        double p = fmax(lo, a), q = fmin(hi, b), slope = (row[k + 1] - row[k]) / (b - a);
        sum += (q - p) * (row[k] + slope * (0.5 * (p + q) - a)); /* exact for a linear f */
        lo = q;
    }
    if (hi > lo && hi > speed[n - 1]) {
        sum += row[n - 1] * (hi - fmax(lo, speed[n - 1]));
    }
    return sum;
}

/* The table's rows around `celsius` and their weights (held at the first and last rows). */
static void temperature_weights(const sync_drag *d, double celsius, size_t *j, double *w_next) {
    size_t n = d->n_temperature;
    *j = 0;
    *w_next = 0.0;
    if (n == 1 || celsius <= d->temperature[0]) {
        return;
    }
    if (celsius >= d->temperature[n - 1]) {
        *j = n - 1;
        return;
    }
    size_t lo = 0, hi = n - 1; /* temperature[lo] < celsius < temperature[hi] */
    while (hi - lo > 1) {      /* the bracket halves: at most log2(n) + 1 steps */
        SYNC_ASSERT(lo < hi && hi < n);
        size_t mid = lo + (hi - lo) / 2;
        if (d->temperature[mid] <= celsius) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    *j = lo;
    *w_next = (celsius - d->temperature[lo]) / (d->temperature[lo + 1] - d->temperature[lo]);
}

/* The integral of the table's torque over speeds [x1, x2] (signed: negative when x2 < x1). */
static double table_integral(const sync_drag *d, double celsius, double x1, double x2) {
    double lo = fmin(x1, x2), hi = fmax(x1, x2);
    size_t j;
    double w;
    temperature_weights(d, celsius, &j, &w);
    size_t n = d->n_speed;
    double v = row_integral(d->speed, d->torque + j * n, n, lo, hi) * (1.0 - w);
    if (w > 0.0) {
        v += row_integral(d->speed, d->torque + (j + 1) * n, n, lo, hi) * w;
    }
    return x2 >= x1 ? v : -v;
}

double sync_drag_torque(const sync_drag *d, double celsius, double nu, double speed) {
    switch (d->kind) {
        case SYNC_DRAG_VISCOUS:
            return d->coefficient * nu * speed;
        case SYNC_DRAG_TABLE: {
            size_t j, n = d->n_speed;
            double w;
            temperature_weights(d, celsius, &j, &w);
            /* the value of a row at speed: its integral's derivative, read off directly */
            double value[2];
            for (int r = 0; r < (w > 0.0 ? 2 : 1); r++) {
                const double *row = d->torque + (j + (size_t)r) * n;
                if (speed <= d->speed[0]) {
                    value[r] = row[0];
                } else if (speed >= d->speed[n - 1]) {
                    value[r] = row[n - 1];
                } else {
                    size_t k = 0;
                    while (d->speed[k + 1] < speed) { /* speed < speed[n - 1] stops it */
                        SYNC_ASSERT(k + 2 < n);
                        k++;
                    }
                    double f = (speed - d->speed[k]) / (d->speed[k + 1] - d->speed[k]);
                    value[r] = row[k] + f * (row[k + 1] - row[k]);
                }
            }
            return w > 0.0 ? value[0] * (1.0 - w) + value[1] * w : value[0];
        }
        default:
            return 0.0;
    }
}

/* Whether a table is read outside its range over temperature celsius and speeds [lo, hi]. */
static bool table_clamped(const sync_drag *d, double celsius, double lo, double hi) {
    bool t = d->n_temperature > 1 &&
             (celsius < d->temperature[0] || celsius > d->temperature[d->n_temperature - 1]);
    bool s = d->n_speed > 1 && (lo < d->speed[0] || hi > d->speed[d->n_speed - 1]);
    return t || s;
}

/* The drag of one part on body `body` while the free member goes from a to b: its contribution
 * to the integral over the ramp of sum_k M_k rho_k, rho_k = omega_k / omega_free. */
static double part_drag(const sync_part *p, double rho, double celsius, double nu, double a,
                        double b, bool *clamped) {
    switch (p->drag.kind) {
        case SYNC_DRAG_VISCOUS: /* M rho = c nu rho^2 omega: its integral over [a, b] */
            return p->drag.coefficient * nu * rho * rho * 0.5 * (a + b) * (b - a);
        case SYNC_DRAG_TABLE: {
            /* integral over [a, b] of rho sgn(rho w) g(|rho w|) dw = H(|rho b|) - H(|rho a|),
             * H(x) the integral of g from 0 to x (an even function of the signed speed) */
            double x1 = fabs(rho * a), x2 = fabs(rho * b);
            double lo = (a > 0) == (b > 0) ? fmin(x1, x2) : 0.0;
            if (table_clamped(&p->drag, celsius, lo, fmax(x1, x2)) && clamped != NULL) {
                *clamped = true;
            }
            return table_integral(&p->drag, celsius, x1, x2);
        }
        default:
            return 0.0;
    }
}

/* Part k of the gearbox (shafts, then gears, then the clutch disc) and, with a train, its body. */
static const sync_part *part_of(const sync_gearbox *gb, const sync_gb_train *train, size_t k,
                                size_t *body) {
    if (k < gb->n_shafts) {
        *body = k;
        return &gb->shafts[k];
    }
    if (k < gb->n_shafts + gb->n_gears) {
        *body = train != NULL ? train->body_of_gear[k - gb->n_shafts] : 0;
        return &gb->gears[k - gb->n_shafts].part;
    }
    *body = gb->input;
    return &gb->clutch_disc;
}

double sync_gearbox_drag(const sync_gearbox *gb, const sync_gb_train *train, size_t s,
                         double celsius, double nu, double from, double to, bool *clamped) {
    const sync_gb_speed *sp = &train->speeds[s];
    double sum = 0.0;
    if (clamped != NULL) {
        *clamped = false;
    }
    for (size_t k = 0; k < gb->n_shafts + gb->n_gears + 1; k++) {
        size_t body;
        const sync_part *p = part_of(gb, train, k, &body);
        if (p->drag.kind == SYNC_DRAG_NONE || train->end[body] != SYNC_END_INPUT) {
            continue; /* the held side keeps its speed whatever its drag */
        }
        sum += part_drag(p, train->rho[body] / sp->rho_free, celsius, nu, from, to, clamped);
    }
    return sum / (to - from) + 0.0; /* + 0.0: no -0 */
}

bool sync_gearbox_has_drag(const sync_gearbox *gb, sync_drag_kind kind) {
    for (size_t k = 0; k < gb->n_shafts + gb->n_gears + 1; k++) {
        size_t body;
        const sync_part *p = part_of(gb, NULL, k, &body);
        if (kind == SYNC_DRAG_NONE ? p->drag.kind != SYNC_DRAG_NONE : p->drag.kind == kind) {
            return true;
        }
    }
    return false;
}
