/* sync_inverse.c - the least control scale for a target synchronization time, and its window. */
#include "sync_internal.h"

#include <float.h>
#include <math.h>

/*
 * Why the bisections may bisect. yes(k) = "t_s(k) <= T" holds exactly when
 * G_k(t) = k C_1(t) - L_1(t) - impulse reaches 0 somewhere in (0, T]. When yes(0) is false,
 * L_1 + impulse > 0 on (0, T], so a witness t of yes(k) has k C_1(t) >= L_1(t) + impulse > 0,
 * hence C_1(t) > 0, and G_k' (t) > G_k(t) >= 0 for every k' > k: yes is monotone in k, and the
 * first root t_s(k') <= t_s(k). The inverse checks that step at every witness it meets
 * (C_1(t_s(k)) > 0); a witness without it would mean the arithmetic, not the lemma, decided,
 * and the answer is marked approximate.
 *
 * The cap is judged on each plan's own interval: scale k is admissible when
 * k * max of M_F on [0, t_s(k)] <= cap. A larger scale shortens t_s and may end the plan before
 * a peak of the control, so the admissible scales need not be one interval; the two searches
 * below skip only scales proven inadmissible.
 */

#define BISECTION_STEPS 200   /* far more than the ~60 that reach 4 ulps from any bracket */
#define CAP_ROUNDS      64    /* rounds of each search for an admissible scale (see below) */
#define STALL           1e-10 /* a round that moves the scale less than this (relative) stalls */

typedef struct {
    const sync_system *sys;
    sync_target mf; /* M_F, for its peaks */
    bool approx;
    const sync_budget *budget; /* NULL: none */
    bool stopped;              /* the budget ended the search */
} inverse_ctx;

/* t_s(k) searched up to `horizon` (sync_solve_time_scaled), unless the caller's budget ends the
 * search first: then SYNC_ERR_STOPPED, remembered in x->stopped. */
static sync_status scaled(inverse_ctx *x, double horizon, double k, double *t_s) {
    if (x->stopped ||
        (x->budget != NULL && x->budget->stop != NULL && x->budget->stop(x->budget->ctx))) {
        x->stopped = true;
        return SYNC_ERR_STOPPED;
    }
    return sync_solve_time_scaled(x->sys, horizon, false, k, t_s, NULL);
}

/* Whether t_s(k) <= target: the t_s search itself, with its first-root guarantee; *t_s gets the
 * root when it does. */
static sync_status reaches(inverse_ctx *x, double target, double k, bool *yes, double *t_s) {
    double t = 0.0;
    sync_status st = scaled(x, target, k, &t);
    *yes = st == SYNC_OK;
    if (*yes) {
        if (t_s != NULL) {
            *t_s = t;
        }
        /* the lemma's step at this witness: C_1(t_s) > 0 (always, but for k = 0) */
        if (k > 0.0 && !(sync_profile_level(&x->sys->control, 1, t, false) > 0.0)) {
            x->approx = true;
        }
    }
    return st == SYNC_OK || st == SYNC_ERR_NO_ROOT ? SYNC_OK : st;
}

/* The peak of the unscaled control on [0, t] (N*m). */
static double peak(inverse_ctx *x, double t) {
    return sync_extremum(&x->mf, 0.0, t, 1.0, NULL, &x->approx);
}

/*
 * The least k >= 0 with t_s(k) <= target, by bisection on the monotone yes(k), and t_s there.
 * SYNC_ERR_TARGET_UNREACHABLE when no control acts before the target (*no_control set),
 * SYNC_ERR_RANGE when the scale needed overflows, SYNC_ERR_WORK_LIMIT from the t_s search.
 */
static sync_status least_scale(inverse_ctx *x, double target, double *scale, double *t_s,
                               bool *no_control) {
    const sync_system *sys = x->sys;
    bool yes;
    sync_status st = reaches(x, target, 0.0, &yes, NULL);
    if (st != SYNC_OK) {
        return st;
    }
    double lo = 0.0, hi = 0.0;
    if (!yes) {
        double c1 = sync_profile_level(&sys->control, 1, target, false);
        double l1 = sync_profile_level(&sys->vehicle, 1, target, false) +
                    sync_profile_level(&sys->drag, 1, target, false);
        if (!(c1 > 0.0)) {
            *no_control = true; /* no control before the target: no scale helps */
            return SYNC_ERR_TARGET_UNREACHABLE;
        }
        /* k = (L_1 + impulse)/C_1 at the target makes G(target) = 0: an upper end, nudged up
         * past rounding (it overflows for a denormal control: no scale is a double then) */
        hi = (l1 + sync_impulse(sys)) / c1;
        for (int i = 0; i < 64 && isfinite(hi); i++) {
            st = reaches(x, target, hi, &yes, NULL);
            if (st != SYNC_OK) {
                return st;
            }
            if (yes) {
                break;
            }
            hi = i < 8 ? hi * (1.0 + 8.0 * DBL_EPSILON) : hi * 2.0;
        }
        if (!yes || !isfinite(hi)) {
            return SYNC_ERR_RANGE;
        }
        /* a lower end that does not reach, found by halving (k* may lie decades below hi); it
         * ends by 0 at the latest, which does not reach */
        lo = 0.5 * hi;
        for (;;) {
            st = reaches(x, target, lo, &yes, NULL);
            if (st != SYNC_OK) {
                return st;
            }
            if (!yes) {
                break;
            }
            SYNC_ASSERT(lo > 0.0); /* yes(0) is false */
            hi = lo;
            lo *= 0.5;
        }
        int i = 0;
        for (; i < BISECTION_STEPS && hi - lo > 2.0 * DBL_EPSILON * hi; i++) {
            double m = (hi / lo > 4.0) ? sqrt(lo * hi) : 0.5 * (lo + hi);
            if (!(m > lo && m < hi)) {
                break; /* the bracket is as small as doubles make it */
            }
            st = reaches(x, target, m, &yes, NULL);
            if (st != SYNC_OK) {
                return st;
            }
            *(yes ? &hi : &lo) = m;
            SYNC_ASSERT(lo < hi); /* the bracket shrinks, its ends keep their answers */
        }
        if (i == BISECTION_STEPS) {
            x->approx = true; /* stopped by its step limit, not at 4 ulps */
        }
    }
    *scale = hi;
    /* t_s at k*, by the very search that decided the predicate (horizon = target): near k* the
     * root can be a touch within rounding, which a search with other steps could pass for a
     * later root */
    st = scaled(x, target, hi, t_s);
    if (st != SYNC_OK) {
        return st == SYNC_ERR_NO_ROOT ? SYNC_ERR_RANGE : st;
    }
    return isfinite(hi) ? SYNC_OK : SYNC_ERR_RANGE;
}

/* The first time M_F exceeds level on [0, t_hi], where it does (peak(t_hi) > level): by
 * bisection on the peak of [0, t], which does not fall as t grows. 0 when M_F(0) does. */
static double first_above(inverse_ctx *x, double level, double t_hi) {
    double lo = 0.0, hi = t_hi;
    if (sync_profile_level(&x->sys->control, 0, 0.0, false) > level) {
        return 0.0;
    }
    for (int i = 0; i < BISECTION_STEPS && hi - lo > 2.0 * DBL_EPSILON * hi; i++) {
        double m = 0.5 * (lo + hi);
        *(peak(x, m) > level ? &hi : &lo) = m;
    }
    return lo;
}

/*
 * The least admissible scale above k_in (which meets the target, t_s(k_in) = t_in, and is not
 * admissible: k_in * peak(t_in) > cap). Any admissible k > k_in keeps M_F <= cap/k <= cap/k_in
 * up to its own t_s, so it synchronizes by t_c, the first time M_F exceeds cap/k_in: k is at
 * least the least scale for the target t_c. Each round moves there and checks it; the rounds
 * skip only scales proven inadmissible, so the first admissible one is the least. False when a
 * round proves none exists (or the rounds ran out: approximate).
 */
static bool least_admissible(inverse_ctx *x, double cap, double k_in, double t_in, double *k_out,
                             double *t_out, double *peak_out) {
    double k = k_in, t = t_in;
    for (int round = 0; round < CAP_ROUNDS; round++) {
        double t_c = first_above(x, cap / k, t);
        double k_next, t_next;
        bool none = false;
        if (!(t_c > 0.0) || least_scale(x, t_c, &k_next, &t_next, &none) != SYNC_OK) {
            return false; /* no scale synchronizes before the control passes cap / k */
        }
        if (!(k_next > k * (1.0 + STALL))) { /* stalled: the rounds approach a limit */
            k_next = k * (1.0 + STALL);
            if (scaled(x, t, k_next, &t_next) != SYNC_OK) {
                x->approx = true; /* a larger scale that does not reach t: rounding decided */
                return false;
            }
        }
        SYNC_ASSERT(k_next > k); /* progress: every round moves up */
        double p = peak(x, t_next);
        if (k_next * p <= cap) {
            *k_out = k_next;
            *t_out = t_next;
            *peak_out = p;
            return true;
        }
        k = k_next;
        t = t_next;
    }
    x->approx = true;
    return false;
}

/*
 * The shortest admissible t_s when no admissible scale meets the target: t_s of the largest
 * admissible scale (t_s does not grow with k). From k_top, above which no scale is admissible,
 * each round goes to h(k) = cap / peak(t_s(k)): every scale in (h(k), k] has a peak on its own
 * interval of at least peak(t_s(k)) (its t_s is no shorter), so none of them is admissible.
 * A round whose scale is admissible ends the search; one that moves less than STALL steps
 * just below the limit the rounds approach.
 */
static bool largest_admissible(inverse_ctx *x, double horizon, double cap, double k_top,
                               double *k_out, double *t_out) {
    double k = k_top;
    for (int round = 0; round < CAP_ROUNDS; round++) {
        double t;
        if (scaled(x, horizon, k, &t) != SYNC_OK) {
            return false; /* k and every smaller scale do not synchronize within the horizon */
        }
        double p = peak(x, t);
        if (k * p <= cap) {
            *k_out = k;
            *t_out = t;
            return true;
        }
        if (!(sync_profile_level(&x->sys->control, 1, t, false) > 0.0)) {
            x->approx = true; /* past the target M_F may dip: t_s(k) need not fall with k */
        }
        double next = cap / p; /* below k, since k p > cap, but for rounding at the limit */
        if (!(k - next > STALL * k)) {
            next = fmin(next, k) * (1.0 - STALL); /* a step too small: just below the limit */
        }
        SYNC_ASSERT(next < k); /* progress: every round moves down */
        k = next;
    }
    x->approx = true;
    return false;
}

sync_status sync_inverse_solve(const sync_system *sys, double target, double horizon, bool has_cap,
                               double cap, sync_inverse *out) {
    return sync_inverse_solve_budget(sys, target, horizon, has_cap, cap, NULL, out);
}

sync_status sync_inverse_solve_budget(const sync_system *sys, double target, double horizon,
                                      bool has_cap, double cap, const sync_budget *budget,
                                      sync_inverse *out) {
    if (sys == NULL || out == NULL || !(target > 0.0 && target <= horizon) ||
        (has_cap && !(cap >= 0.0))) {
        return SYNC_ERR_ARGUMENT;
    }
    *out = (sync_inverse){0};
    inverse_ctx x = {
        .sys = sys, .mf = {.sys = sys, .f = {.level = 0, .k_control = 1.0}}, .budget = budget};
    out->control_min = sync_extremum(&x.mf, 0.0, target, -1.0, &out->control_min_time, &x.approx);
    if (out->control_min < 0.0) {
        out->approximate = x.approx;
        return SYNC_ERR_CONTROL_NEGATIVE; /* then t_s(k) need not fall as k grows */
    }
    double k = 0.0, t_s = 0.0;
    sync_status st = least_scale(&x, target, &k, &t_s, &out->no_control);
    out->approximate = x.approx;
    if (st != SYNC_OK) {
        return st;
    }
    out->scale = k;
    out->t_s = t_s;
    out->reached_early = t_s < target * (1.0 - 1e-9);
    if (!has_cap) {
        return SYNC_OK;
    }
    out->capped = true;
    /* the cap on the plan's own [0, t_s]; every larger scale has a t_s no longer, so the window
     * [k, cap / peak] is admissible throughout (with no control there, it has no upper end) */
    double p = peak(&x, t_s), window = p > 0.0 ? cap / p : HUGE_VAL;
    if (!(k <= window)) {
        double k_a, t_a, p_a;
        if (!least_admissible(&x, cap, k, t_s, &k_a, &t_a, &p_a)) {
            out->has_max = isfinite(window);
            out->scale_max = window;
            double k_s, t_short;
            if (x.stopped) {
                return SYNC_ERR_STOPPED;
            }
            if (largest_admissible(&x, horizon, cap, window, &k_s, &t_short)) {
                out->has_t_s_at_max = true;
                out->t_s_at_max = t_short;
                out->scale_at_max = k_s;
            }
            out->approximate = x.approx;
            return x.stopped ? SYNC_ERR_STOPPED : SYNC_ERR_TARGET_UNREACHABLE;
        }
        out->scale = k_a;
        out->t_s = t_a;
        out->reached_early = t_a < target * (1.0 - 1e-9);
        window = p_a > 0.0 ? cap / p_a : HUGE_VAL;
    }
    out->has_max = isfinite(window);
    out->scale_max = out->has_max ? window : 0.0;
    out->approximate = x.approx;
    SYNC_ASSERT(isfinite(out->scale) && out->scale >= 0.0 && out->t_s > 0.0);
    SYNC_ASSERT(!out->has_max || out->scale <= out->scale_max);
    return SYNC_OK;
}
