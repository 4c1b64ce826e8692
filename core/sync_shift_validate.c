/* sync_shift_validate.c - a shift's description checked: ranges, self-locking, the positions. */
#include "sync_internal.h"

#include <float.h>
#include <math.h>
#include <stdint.h>

typedef struct {
    sync_shift_issue *out;
    size_t cap, count;
} shift_issues;

static void add(shift_issues *l, sync_shift_field f, sync_status reason, size_t index,
                double bound) {
    if (l->count < l->cap) {
        l->out[l->count] =
            (sync_shift_issue){.field = f, .reason = reason, .index = index, .bound = bound};
    }
    l->count++;
}

/* x > 0 (strict) or x >= 0; false when an issue was added. */
static bool sign_ok(shift_issues *l, sync_shift_field f, double x, bool strict) {
    if (!isfinite(x)) {
        add(l, f, SYNC_ERR_NOT_FINITE, SIZE_MAX, 0.0);
        return false;
    }
    if (strict ? !(x > 0.0) : !(x >= 0.0)) {
        add(l, f, strict ? SYNC_ERR_NOT_POSITIVE : SYNC_ERR_NEGATIVE, SIZE_MAX, 0.0);
        return false;
    }
    return true;
}

/* An angle in (0, limit), limit <= pi/2; false when an issue was added. */
static bool angle_ok(shift_issues *l, sync_shift_field f, double x, double limit) {
    if (!isfinite(x)) {
        add(l, f, SYNC_ERR_NOT_FINITE, SIZE_MAX, 0.0);
        return false;
    }
    if (!(x > 0.0 && x < limit)) {
        add(l, f, SYNC_ERR_ANGLE_RANGE, SIZE_MAX, limit);
        return false;
    }
    return true;
}

static void finite_ok(shift_issues *l, sync_shift_field f, double x) {
    if (!isfinite(x)) {
        add(l, f, SYNC_ERR_NOT_FINITE, SIZE_MAX, 0.0);
    }
}

static void detent_issues(shift_issues *l, const sync_detent *d) {
    switch (d->kind) {
        case SYNC_DETENT_GEOMETRY: {
            finite_ok(l, SYNC_SF_DETENT_OFFSET, d->offset);
            sign_ok(l, SYNC_SF_DETENT_PRELOAD, d->preload, false);
            bool mu = sign_ok(l, SYNC_SF_DETENT_FRICTION, d->friction, false);
            /* phi + atan(mu) < pi/2, or the ball locks on its flank (an infinite force) */
            double limit = 0.5 * SYNC_PI - (mu ? atan(d->friction) : 0.0);
            angle_ok(l, SYNC_SF_DETENT_FLANK_ANGLE, d->flank_angle, limit);
            sign_ok(l, SYNC_SF_DETENT_DEPTH, d->depth, true);
            sign_ok(l, SYNC_SF_DETENT_STIFFNESS, d->stiffness, false);
            break;
        }
        case SYNC_DETENT_PEAK:
            finite_ok(l, SYNC_SF_DETENT_OFFSET, d->offset);
            sign_ok(l, SYNC_SF_DETENT_PEAK_FORCE, d->peak_force, true);
            sign_ok(l, SYNC_SF_DETENT_NOTCH_WIDTH, d->notch_width, true);
            break;
        case SYNC_DETENT_TABLE:
            if (d->n == 0) {
                add(l, SYNC_SF_DETENT_X, SYNC_ERR_TABLE_EMPTY, SIZE_MAX, 0.0);
                break;
            }
            if (d->n_force != d->n) {
                add(l, SYNC_SF_DETENT_FORCE, SYNC_ERR_TABLE_LENGTH, SIZE_MAX, (double)d->n);
            }
            for (size_t i = 0; i < d->n; i++) {
                if (!isfinite(d->x[i])) {
                    add(l, SYNC_SF_DETENT_X, SYNC_ERR_NOT_FINITE, i, 0.0);
                } else if (i > 0 && isfinite(d->x[i - 1]) && !(d->x[i] > d->x[i - 1])) {
                    add(l, SYNC_SF_DETENT_X, SYNC_ERR_TABLE_NOT_INCREASING, i, 0.0);
                }
            }
            for (size_t i = 0; i < d->n_force && i < d->n; i++) {
                if (!isfinite(d->force[i])) {
                    add(l, SYNC_SF_DETENT_FORCE, SYNC_ERR_NOT_FINITE, i, 0.0);
                } else if (!(d->force[i] >= 0.0)) {
                    add(l, SYNC_SF_DETENT_FORCE, SYNC_ERR_NEGATIVE, i, 0.0);
                }
            }
            break;
        default:
            break;
    }
}

static void film_issues(shift_issues *l, const sync_shift_spec *s) {
    if (s->film == SYNC_FILM_DELAY) {
        sign_ok(l, SYNC_SF_FILM_DELAY, s->film_delay, false);
    } else if (s->film == SYNC_FILM_SQUEEZE) {
        sign_ok(l, SYNC_SF_VISCOSITY, s->viscosity, true);
        bool h0 = sign_ok(l, SYNC_SF_FILM_THICKNESS, s->film_thickness, true);
        if (sign_ok(l, SYNC_SF_FILM_FINAL, s->film_final, true) && h0 &&
            !(s->film_final < s->film_thickness)) {
            add(l, SYNC_SF_FILM_FINAL, SYNC_ERR_ABOVE_LIMIT, SIZE_MAX, s->film_thickness);
        }
        sign_ok(l, SYNC_SF_LAND_WIDTH, s->land_width, true);
        double n = s->lands;
        if (!(isfinite(n) && n == floor(n) && n >= 1.0 && n <= 1000.0)) {
            add(l, SYNC_SF_LANDS, SYNC_ERR_COUNT_RANGE, SIZE_MAX, 1000.0);
        }
    }
}

size_t sync_validate_shift(const sync_shift_spec *s, const sync_actuation *a, sync_shift_issue *out,
                           size_t cap) {
    shift_issues l = {.out = out, .cap = out == NULL ? 0 : cap};
    if (s == NULL || a == NULL) {
        return 1;
    }
    sign_ok(&l, SYNC_SF_MASS, s->mass, true);
    sign_ok(&l, SYNC_SF_DAMPING, s->damping, false);
    if (s->actuator == SYNC_ACTUATOR_FORCE) {
        sign_ok(&l, SYNC_SF_FORCE_SCALE, s->force_scale, true);
    } else {
        sign_ok(&l, SYNC_SF_STIFFNESS, s->stiffness, true);
        sign_ok(&l, SYNC_SF_ACTUATOR_DAMPING, s->actuator_damping, false);
        /* the target's terms, by the profile rules (a system with the target as its control) */
        sync_system probe = {.inertia_sleeve = 1,
                             .inertia_ring = 1,
                             .inertia_gear = 1,
                             .omega = 1,
                             .ring_ratio = 1,
                             .gear_step = 2,
                             .control = s->target};
        sync_issue is[8];
        size_t n = sync_validate(&probe, NULL, is, 8);
        for (size_t i = 0; i < n; i++) {
            add(&l, SYNC_SF_TARGET, i < 8 ? is[i].reason : SYNC_ERR_INVALID,
                i < 8 ? is[i].term : SIZE_MAX, 0.0);
        }
        if (s->target.count >= SYNC_MAX_TERMS) { /* phase 3 adds a constant term */
            add(&l, SYNC_SF_TARGET, SYNC_ERR_TOO_MANY_TERMS, SIZE_MAX, SYNC_MAX_TERMS - 1);
        }
    }
    detent_issues(&l, &s->detent);
    bool gaps = sign_ok(&l, SYNC_SF_CONE_GAP, s->cone_gap, true);
    if (sign_ok(&l, SYNC_SF_INDEX_ANGLE, s->index_angle, false) && isfinite(s->ring_angle) &&
        !(fabs(s->ring_angle) <= s->index_angle)) {
        add(&l, SYNC_SF_RING_ANGLE, SYNC_ERR_ABOVE_LIMIT, SIZE_MAX, s->index_angle);
    }
    finite_ok(&l, SYNC_SF_RING_ANGLE, s->ring_angle);
    film_issues(&l, s);
    if (!a->has_blocker) {
        add(&l, SYNC_SF_BLOCKER, SYNC_ERR_INVALID, SIZE_MAX, 0.0);
    }
    gaps &= sign_ok(&l, SYNC_SF_BLOCKER_GAP, s->blocker_gap, true);
    gaps &= sign_ok(&l, SYNC_SF_BLOCKER_DEPTH, s->blocker_depth, true);
    gaps &= sign_ok(&l, SYNC_SF_DOG_GAP, s->dog_gap, false);
    bool mu = sign_ok(&l, SYNC_SF_DOG_FRICTION, s->dog_friction, false);
    /* 1 - mu_d tan gamma > 0, or the sleeve could never index the gear (self-locking) */
    double limit = mu && s->dog_friction > 0.0 ? fmin(0.5 * SYNC_PI, atan(1.0 / s->dog_friction))
                                               : 0.5 * SYNC_PI;
    bool gamma = angle_ok(&l, SYNC_SF_DOG_ANGLE, s->dog_angle, limit);
    bool radius = sign_ok(&l, SYNC_SF_DOG_RADIUS, s->dog_radius, true);
    bool depth = sign_ok(&l, SYNC_SF_DOG_DEPTH, s->dog_depth, true);
    gaps &= depth;
    bool pitch = sign_ok(&l, SYNC_SF_DOG_PITCH, s->dog_pitch, true);
    if (pitch && !(s->dog_pitch <= 2.0 * SYNC_PI)) {
        add(&l, SYNC_SF_DOG_PITCH, SYNC_ERR_ABOVE_LIMIT, SIZE_MAX, 2.0 * SYNC_PI);
        pitch = false;
    }
    if (gamma && radius && depth && pitch) {
        /* both teeth's chamfers side by side fit in one pitch, leaving a gap to enter */
        double most = s->dog_radius * s->dog_pitch / (4.0 * tan(s->dog_angle));
        if (!(s->dog_depth < most)) {
            add(&l, SYNC_SF_DOG_DEPTH, SYNC_ERR_ABOVE_LIMIT, SIZE_MAX, most);
        }
    }
    finite_ok(&l, SYNC_SF_DOG_POSITION, s->dog_position);
    if (sign_ok(&l, SYNC_SF_TRAVEL, s->travel, true) && gaps) {
        double least =
            s->cone_gap + s->blocker_gap + s->blocker_depth + s->dog_gap + 2.0 * s->dog_depth;
        if (!(s->travel > least)) {
            add(&l, SYNC_SF_TRAVEL, SYNC_ERR_ABOVE_LIMIT, SIZE_MAX, least);
        }
    }
    sign_ok(&l, SYNC_SF_BUMP_SHARE, s->bump_share, true);
    return l.count;
}
