/* sync_inverse.c - the least control scale for a target synchronization time, and its window. */
#include "sync_internal.h"

#include <float.h>
#include <math.h>

#define BISECTION_STEPS 200 /* far more than the ~60 that reach 4 ulps from any bracket */

/* Whether the caller's budget ends the search before the next t_s evaluation. */
static bool stopped(const sync_budget *budget) {
    return budget != NULL && budget->stop != NULL && budget->stop(budget->ctx);
}

/* Whether t_s(k) <= target: the t_s search itself, with its first-root guarantee. */
static sync_status reaches(const sync_system *sys, const sync_budget *budget, double target,
                           double k, bool *yes) {
    double t_s;
    *yes = false;
    if (stopped(budget)) {
        return SYNC_ERR_STOPPED;
    }
    sync_status st = sync_solve_time_scaled(sys, target, false, k, &t_s, NULL);
    *yes = st == SYNC_OK;
    return st == SYNC_OK || st == SYNC_ERR_NO_ROOT ? SYNC_OK : st;
}

sync_status sync_inverse_solve(const sync_system *sys, double target, double horizon, bool has_cap,
                               double cap, sync_inverse *out) {
    return sync_inverse_solve_budget(sys, target, horizon, has_cap, cap, NULL, out);
}

sync_status sync_inverse_solve_budget(const sync_system *sys, double target, double horizon,
                                      bool has_cap, double cap, const sync_budget *budget,
                                      sync_inverse *out) {
    if (sys == NULL || out == NULL || !(target > 0.0 && target <= horizon) ||
        (has_cap && !(cap > 0.0))) {
        return SYNC_ERR_ARGUMENT;
    }
    *out = (sync_inverse){0};
    bool approx = false;
    sync_target mf = {.sys = sys, .f = {.level = 0, .k_control = 1.0}};
    out->control_min = sync_extremum(&mf, 0.0, target, -1.0, &out->control_min_time, &approx);
    if (out->control_min < 0.0) {
        return SYNC_ERR_CONTROL_NEGATIVE; /* then t_s(k) need not fall as k grows */
    }
    double impulse = sync_impulse(sys);
    double c1 = sync_profile_level(&sys->control, 1, target, false);
    double l1 = sync_profile_level(&sys->vehicle, 1, target, false) +
                sync_profile_level(&sys->drag, 1, target, false);
    bool yes;
    sync_status st = reaches(sys, budget, target, 0.0, &yes);
    if (st != SYNC_OK) {
        return st;
    }
    double lo = 0.0, hi = 0.0;
    if (!yes) {
        if (!(c1 > 0.0)) {
            return SYNC_ERR_TARGET_UNREACHABLE; /* no control before the target: no scale helps */
        }
        /* k = (L_1 + impulse)/C_1 at the target makes G(target) = 0: an upper end, nudged up
         * past rounding */
        hi = (l1 + impulse) / c1;
        for (int i = 0; i < 64; i++) {
            st = reaches(sys, budget, target, hi, &yes);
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
        /* a lower end that does not reach, found by halving (k* may lie decades below hi) */
        lo = 0.5 * hi;
        for (int i = 0; i < 2100; i++) {
            st = reaches(sys, budget, target, lo, &yes);
            if (st != SYNC_OK) {
                return st;
            }
            if (!yes) {
                break;
            }
            hi = lo;
            lo *= 0.5;
        }
        for (int i = 0; i < BISECTION_STEPS && hi - lo > 2.0 * DBL_EPSILON * hi; i++) {
            double m = (hi / lo > 4.0) ? sqrt(lo * hi) : 0.5 * (lo + hi);
            st = reaches(sys, budget, target, m, &yes);
            if (st != SYNC_OK) {
                return st;
            }
            *(yes ? &hi : &lo) = m;
        }
    }
    out->scale = hi;
    /* t_s at k*, by the very search that decided the predicate (horizon = target): near k* the
     * root can be a touch within rounding, which a search with other steps could pass for a
     * later root */
    double t_s = 0.0;
    st = sync_solve_time_scaled(sys, target, false, hi, &t_s, NULL);
    if (st != SYNC_OK) {
        return st == SYNC_ERR_NO_ROOT ? SYNC_ERR_RANGE : st;
    }
    out->t_s = t_s;
    out->reached_early = t_s < target * (1.0 - 1e-9);
    if (has_cap) {
        double peak = sync_extremum(&mf, 0.0, target, 1.0, NULL, &approx);
        out->has_max = true;
        out->scale_max = peak > 0.0 ? cap / peak : HUGE_VAL;
        if (out->scale > out->scale_max) {
            /* the shortest admissible t_s: the largest scale whose control stays within the
             * cap up to its own t_s (by bisection, below scale_max) */
            double a = 0.0, b = out->scale_max;
            for (int i = 0; i < BISECTION_STEPS && b - a > 2.0 * DBL_EPSILON * b; i++) {
                double m = i == 0 ? b : 0.5 * (a + b), tm, pm;
                if (stopped(budget)) {
                    return SYNC_ERR_STOPPED;
                }
                bool ok = sync_solve_time_scaled(sys, horizon, false, m, &tm, NULL) == SYNC_OK;
                if (ok) {
                    pm = m * sync_extremum(&mf, 0.0, tm, 1.0, NULL, &approx);
                    ok = pm <= cap;
                }
                if (ok) {
                    out->has_t_s_at_max = true;
                    out->t_s_at_max = tm;
                    a = m;
                    if (i == 0) {
                        break;
                    }
                } else {
                    b = m;
                }
            }
            return SYNC_ERR_TARGET_UNREACHABLE;
        }
    }
    return isfinite(out->scale) ? SYNC_OK : SYNC_ERR_RANGE;
}
