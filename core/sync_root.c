/* sync_root.c - t_s: the smallest root of eq. (17) in (0, horizon], never a later one. */
#include "sync_internal.h"

#include <float.h>
#include <math.h>

double sync_impulse(const sync_system *sys) {
    return sys->omega * (sys->inertia_sleeve * (sys->gear_step - 1.0) +
                         sys->inertia_ring * (sys->gear_step - sys->ring_ratio));
}

typedef struct {
    const sync_system *sys;
    bool static_only;
    double impulse;
    double k; /* the control profile's scale (1 but for the inverse problem), >= 0 */
} net_ctx;

/*
 * Q_c(t) = M_F - M_v - M_d and G(t) = integral of Q_c over [0, t] - impulse (eq. 17); *scale
 * gets the magnitude of the sum behind G, which bounds its rounding error over DBL_EPSILON.
 */
static void net_eval(const net_ctx *c, double t, double *q, double *g, double *scale) {
    double fv, fi, vv, vi, dv, di, mf = 0.0, m = c->impulse;
    sync_profile_value_integral(&c->sys->control, t, c->static_only, &fv, &fi, &mf);
    sync_profile_value_integral(&c->sys->vehicle, t, c->static_only, &vv, &vi, &m);
    sync_profile_value_integral(&c->sys->drag, t, c->static_only, &dv, &di, &m);
    m += c->k * mf;
    *q = c->k * fv - vv - dv;
    *g = (c->k * fi - vi - di) - c->impulse;
    if (scale != NULL) {
        *scale = m;
    }
}

/* An upper bound of Q_c = M_F - M_v - M_d over [a, b]: G grows no faster than that. */
static double net_upper(const net_ctx *c, double a, double b) {
    double lo, hi, fu, vl, dl;
    sync_profile_range(&c->sys->control, a, b, c->static_only, &lo, &fu);
    sync_profile_range(&c->sys->vehicle, a, b, c->static_only, &vl, &hi);
    sync_profile_range(&c->sys->drag, a, b, c->static_only, &dl, &hi);
    return c->k * fu - vl - dl;
}

/* Bound on |Q_c^(order)| over [a, b]. */
static double net_bound(const net_ctx *c, int order, double a, double b) {
    return c->k * sync_profile_bound(&c->sys->control, order, a, b, c->static_only) +
           sync_profile_bound(&c->sys->vehicle, order, a, b, c->static_only) +
           sync_profile_bound(&c->sys->drag, order, a, b, c->static_only);
}

static bool all_constant(const sync_system *sys, bool static_only, double k, double *q) {
    double f = 0.0, v = 0.0, d = 0.0;
    if (static_only) {
        /* harmonics are left out: constant if nothing else varies */
        const sync_profile *ps[3] = {&sys->control, &sys->vehicle, &sys->drag};
        double *sums[3] = {&f, &v, &d};
        for (int l = 0; l < 3; l++) {
            for (size_t i = 0; i < ps[l]->count; i++) {
                const sync_term *term = &ps[l]->terms[i];
                if (term->kind == SYNC_TERM_CONSTANT) {
                    *sums[l] += term->u.constant.value;
                } else if (term->kind != SYNC_TERM_HARMONIC) {
                    return false;
                }
            }
        }
    } else if (!sync_profile_is_constant(&sys->control, &f) ||
               !sync_profile_is_constant(&sys->vehicle, &v) ||
               !sync_profile_is_constant(&sys->drag, &d)) {
        return false;
    }
    *q = k * f - v - d;
    return true;
}

/* The polish itself, inline so that the t_s search gets it with its own G inlined too. */
static inline sync_status polish(sync_scalar_fn g, const void *ctx, double a, double ga, double b,
                                 double gb, double *root) {
    SYNC_ASSERT(a < b && ga < 0.0 && gb >= 0.0);
    int side = 0;
    double checkpoint = b - a;
    double hole = HUGE_VAL; /* the lowest point of (a, b) where g was not a number */
    for (int i = 0; i < SYNC_POLISH_MAX_STEPS && b - a > 2.0 * DBL_EPSILON * b; i++) {
        double m = (a * gb - b * ga) / (gb - ga);
        if (i % 3 == 2) {
            if (b - a > 0.5 * checkpoint) {
                m = 0.5 * (a + b);
            }
            checkpoint = b - a;
        }
        if (!(m > a && m < b)) {
            m = 0.5 * (a + b);
        }
        if (m >= hole) { /* look between a and the hole: the first root may lie there */
            m = 0.5 * (a + hole);
            if (!(m > a && m < hole)) {
                return SYNC_ERR_RANGE; /* g cannot be told right after a: no root is sure */
            }
        }
        double gm = g(ctx, m);
        if (isnan(gm)) { /* a NaN tells neither side: it never moves the bracket */
            hole = m;
            continue;
        }
        double a0 = a, b0 = b;
        if (gm >= 0.0) {
            b = m;
            gb = gm;
            if (side == 1) {
                ga *= 0.5;
            }
            side = 1;
        } else {
            a = m;
            ga = gm;
            if (side == -1) {
                gb *= 0.5;
            }
            side = -1;
        }
        /* progress: one end moved strictly inward (the width as a double may not change) */
        SYNC_ASSERT(((a > a0 && b == b0) || (b < b0 && a == a0)) && ga <= 0.0 && gb >= 0.0);
    }
    if (hole < b) {
        return SYNC_ERR_RANGE; /* steps ran out with a stretch of (a, b) not known */
    }
    *root = b;
    return SYNC_OK;
}

sync_status sync_polish_root(sync_scalar_fn g, const void *ctx, double a, double ga, double b,
                             double gb, double *root) {
    return polish(g, ctx, a, ga, b, gb, root);
}

static double net_g(const void *ctx, double t) {
    double q, g;
    net_eval(ctx, t, &q, &g, NULL);
    return g;
}

sync_status sync_solve_time(const sync_system *sys, double horizon, bool static_only, double *t_s,
                            double *mean_net_torque) {
    return sync_solve_time_scaled(sys, horizon, static_only, 1.0, t_s, mean_net_torque);
}

sync_status sync_solve_time_scaled(const sync_system *sys, double horizon, bool static_only,
                                   double k, double *t_s, double *mean_net_torque) {
    if (sys == NULL || t_s == NULL || !(horizon > 0.0) || !(k >= 0.0 && isfinite(k))) {
        return SYNC_ERR_ARGUMENT;
    }
    net_ctx c = {.sys = sys, .static_only = static_only, .impulse = sync_impulse(sys), .k = k};
    double qconst;
    if (all_constant(sys, static_only, k, &qconst)) { /* eq. (20) exactly */
        if (!isfinite(qconst)) {
            return SYNC_ERR_RANGE; /* the constant loads' sum overflows */
        }
        double t = c.impulse / qconst;
        if (qconst > 0.0 && t <= horizon) {
            if (!(t >= DBL_MIN)) {
                return SYNC_ERR_RANGE;
            }
            *t_s = t;
            SYNC_ASSERT(isfinite(t) && t <= horizon); /* SYNC_OK: t_s in [DBL_MIN, horizon] */
            return SYNC_OK;
        }
        if (mean_net_torque != NULL) {
            *mean_net_torque = qconst;
        }
        return SYNC_ERR_NO_ROOT;
    }
    /*
     * Safe stepping: while G(t) < 0, no root lies in [t, t + h) when h is below the smallest
     * root of either bound G(t) + U h (Q_c <= U, a one-sided bound: a window where U <= 0 holds
     * no root at all) or G(t) + Q_c(t) h + L2 h^2 / 2 (|Q_c'| <= L2), each bound taken over the
     * window it is used on. The second window stops at the next table knot, where Q_c' jumps.
     * A bound that is not finite (it overflowed over a long window) and a trial point where G or
     * its rounding scale is not finite both halve the window: the search never steps past a
     * stretch it could not bound. A step too small to move t is a root only where G is zero
     * within its rounding; anywhere else it is the work limit, never a root.
     */
    double t = 0.0, q, g, scale;
    net_eval(&c, t, &q, &g, &scale);
    double window = horizon;
    for (int step = 0; step < SYNC_ROOT_MAX_STEPS; step++) {
        double b = fmin(t + window, horizon);
        if (!(b > t)) {
            return SYNC_ERR_RANGE; /* not even the smallest step can be bounded */
        }
        double u1 = net_upper(&c, t, b);
        if (!isfinite(u1) || !isfinite(q)) {
            window = 0.5 * (b - t);
            continue;
        }
        double h1 = u1 > 0.0 ? fmin(-g / u1, b - t) : b - t;
        double knot = fmin(b, sync_system_next_knot(sys, t));
        double l2 = net_bound(&c, 1, t, knot);
        double h2 = 0.0;
        if (isfinite(l2)) {
            if (l2 > 0.0) {
                /* the positive root of G + q h + l2 h^2 / 2, in the form without cancellation
                 * for the sign of q (for q < 0 the other form divides by ~0) */
                double disc = sqrt(q * q - 2.0 * l2 * g);
                h2 = q >= 0.0 ? -2.0 * g / (q + disc) : (disc - q) / l2;
                if (!isfinite(h2)) {
                    h2 = 0.0; /* an overflowed bound allows no step */
                }
            } else {
                h2 = q > 0.0 ? -g / q : HUGE_VAL;
            }
            h2 = fmin(h2, knot - t);
        }
        double h = fmax(h1, h2);
        if (-g <= 8.0 * DBL_EPSILON * scale) {
            if (!(t >= DBL_MIN)) {
                return SYNC_ERR_RANGE;
            }
            *t_s = t; /* G(t) is zero within its rounding: a touching (or reached) root */
            SYNC_ASSERT(isfinite(t) && t <= horizon);
            return SYNC_OK;
        }
        if (!(h > 0.0) || t + h <= t) {
            return SYNC_ERR_WORK_LIMIT; /* the bounds allow no step that moves t */
        }
        double t_new = fmin(t + h, horizon);
        double q_new, g_new, scale_new;
        net_eval(&c, t_new, &q_new, &g_new, &scale_new);
        if (!isfinite(g_new) || !isfinite(scale_new)) {
            window = 0.5 * h; /* G cannot be told there: look closer first */
            continue;
        }
        window = (h >= b - t) ? 2.0 * window : 2.0 * h;
        if (g_new >= 0.0) {
            double root;
            sync_status ps = polish(net_g, &c, t, g, t_new, g_new, &root);
            if (ps != SYNC_OK) {
                return ps;
            }
            if (!(root >= DBL_MIN)) {
                return SYNC_ERR_RANGE;
            }
            *t_s = root;
            SYNC_ASSERT(isfinite(root) && root > t && root <= t_new); /* in the bracket */
            return SYNC_OK;
        }
        if (t_new >= horizon) {
            if (mean_net_torque != NULL) {
                *mean_net_torque = (g_new + c.impulse) / horizon;
            }
            return SYNC_ERR_NO_ROOT;
        }
        SYNC_ASSERT(t_new > t && g_new < 0.0); /* progress: t only grows, while G < 0 */
        t = t_new;
        q = q_new;
        g = g_new;
        scale = scale_new;
    }
    return SYNC_ERR_WORK_LIMIT; /* the loop is bounded by its count of steps */
}

double sync_system_next_knot(const sync_system *sys, double t) {
    return fmin(
        sync_profile_next_knot(&sys->control, t),
        fmin(sync_profile_next_knot(&sys->vehicle, t), sync_profile_next_knot(&sys->drag, t)));
}

size_t sync_system_knots_between(const sync_system *sys, double a, double b) {
    return sync_profile_knots_between(&sys->control, a, b) +
           sync_profile_knots_between(&sys->vehicle, a, b) +
           sync_profile_knots_between(&sys->drag, a, b);
}
