/* sync_detent.c - the detent's force along the sleeve's travel, and the squeeze-film impulse. */
#include "sync_internal.h"

#include <math.h>

/* The breakpoints of a geometry or peak law (two of them). */
static void two_breaks(const sync_detent *d, double *b0, double *b1) {
    if (d->kind == SYNC_DETENT_GEOMETRY) {
        *b0 = d->offset;
        *b1 = d->offset + d->depth / tan(d->flank_angle);
    } else {
        *b0 = d->offset - 0.5 * d->notch_width;
        *b1 = d->offset + 0.5 * d->notch_width;
    }
}

/* Points x[i] <= x: the table's piece of x (0 before the first point, n after the last). */
static size_t table_piece(const sync_detent *d, double x) {
    size_t lo = 0, hi = d->n; /* the answer is in [lo, hi] */
    while (lo < hi) {
        SYNC_ASSERT(hi <= d->n); /* the bracket [lo, hi] shrinks every round */
        size_t mid = lo + (hi - lo) / 2;
        if (d->x[mid] <= x) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    return lo;
}

size_t sync_detent_piece(const sync_detent *d, double x) {
    switch (d->kind) {
        case SYNC_DETENT_GEOMETRY:
        case SYNC_DETENT_PEAK: {
            double b0, b1;
            two_breaks(d, &b0, &b1);
            return x < b0 ? 0 : x < b1 ? 1 : 2;
        }
        case SYNC_DETENT_TABLE:
            return table_piece(d, x);
        default:
            return 0;
    }
}

double sync_detent_piece_force(const sync_detent *d, size_t piece, double x) {
    switch (d->kind) {
        case SYNC_DETENT_GEOMETRY: {
            double tf = tan(d->flank_angle), lift = tan(d->flank_angle + atan(d->friction));
            if (piece == 0) {
                return 0.0;
            }
            if (piece == 1) {
                return (d->preload + d->stiffness * (x - d->offset) * tf) * lift;
            }
            return d->friction * (d->preload + d->stiffness * d->depth);
        }
        case SYNC_DETENT_PEAK:
            return piece == 1
                       ? d->peak_force * sin(2.0 * SYNC_PI * (x - d->offset) / d->notch_width)
                       : 0.0;
        case SYNC_DETENT_TABLE: {
            if (piece == 0) {
                return d->force[0];
            }
            if (piece >= d->n) {
                return d->force[d->n - 1];
            }
            double x0 = d->x[piece - 1], x1 = d->x[piece];
            double f0 = d->force[piece - 1], f1 = d->force[piece];
            return f0 + (f1 - f0) * ((x - x0) / (x1 - x0));
        }
        default:
            return 0.0;
    }
}

double sync_detent_force(const sync_detent *d, double x) {
    return sync_detent_piece_force(d, sync_detent_piece(d, x), x);
}

double sync_detent_next_break(const sync_detent *d, double x) {
    switch (d->kind) {
        case SYNC_DETENT_GEOMETRY:
        case SYNC_DETENT_PEAK: {
            double b0, b1;
            two_breaks(d, &b0, &b1);
            return x < b0 ? b0 : x < b1 ? b1 : HUGE_VAL;
        }
        case SYNC_DETENT_TABLE: {
            size_t p = table_piece(d, x);
            return p < d->n ? d->x[p] : HUGE_VAL;
        }
        default:
            return HUGE_VAL;
    }
}

/* The start of piece p (-inf for the first). */
static double piece_start(const sync_detent *d, size_t p) {
    if (p == 0) {
        return -HUGE_VAL;
    }
    if (d->kind == SYNC_DETENT_TABLE) {
        return d->x[p - 1];
    }
    double b0, b1;
    two_breaks(d, &b0, &b1);
    return p == 1 ? b0 : b1;
}

static void consider(double f, double x, double *best, double *at) {
    if (f > *best) {
        *best = f;
        *at = x;
    }
}

double sync_detent_max(const sync_detent *d, double a, double b, double *at) {
    double best = sync_detent_force(d, a), where = a;
    size_t p = sync_detent_piece(d, a), last = sync_detent_piece(d, b);
    for (;; p++) {
        SYNC_ASSERT(p <= last); /* the pieces from a's to b's, each once */
        /* piece p over [max(a, start), min(b, end)]: each formula is monotone there, except the
         * sine, whose crest is at the centre plus a quarter of the width */
        double lo = fmax(a, piece_start(d, p));
        double hi = p < last ? fmin(b, piece_start(d, p + 1)) : b;
        consider(sync_detent_piece_force(d, p, lo), lo, &best, &where);
        consider(sync_detent_piece_force(d, p, hi), hi, &best, &where);
        if (d->kind == SYNC_DETENT_PEAK && p == 1) {
            double crest = d->offset + 0.25 * d->notch_width;
            if (crest >= lo && crest <= hi) {
                consider(d->peak_force, crest, &best, &where);
            }
        }
        if (p >= last) {
            break;
        }
    }
    if (at != NULL) {
        *at = where;
    }
    return best;
}

double sync_detent_peak(const sync_detent *d) {
    switch (d->kind) {
        case SYNC_DETENT_GEOMETRY:
            return (d->preload + d->stiffness * d->depth) * tan(d->flank_angle + atan(d->friction));
        case SYNC_DETENT_PEAK:
            return d->peak_force;
        case SYNC_DETENT_TABLE: {
            double m = 0.0;
            for (size_t i = 0; i < d->n; i++) {
                m = fmax(m, d->force[i]);
            }
            return m;
        }
        default:
            return 0.0;
    }
}

double sync_film_impulse(const sync_shift_spec *s, const sync_actuation *a) {
    if (s->film != SYNC_FILM_SQUEEZE) {
        return 0.0;
    }
    double b = s->land_width;
    double inv =
        1.0 / (s->film_final * s->film_final) - 1.0 / (s->film_thickness * s->film_thickness);
    return sin(a->half_angle) * s->viscosity * 2.0 * SYNC_PI * a->mean_radius * s->lands * b * b *
           b * inv * 0.5;
}
