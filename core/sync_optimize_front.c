/* sync_optimize_front.c - epsilon-constraint chains of local runs, and the non-dominated filter. */
#include "sync_optimize_front.h"

#include <math.h>
#include <string.h>

void sync_opt_front_levels(double at_first, double at_second, size_t count, double *levels) {
    if (levels == NULL || count == 0) {
        return;
    }
    levels[0] = at_first;
    for (size_t k = 1; k < count; k++) {
        double u = (double)k / (double)(count - 1);
        levels[k] = k + 1 == count ? at_second : at_first + u * (at_second - at_first);
    }
}

sync_status sync_opt_front_chain(const sync_opt_problem *p, size_t second, const double *levels,
                                 size_t count, const double *x0, sync_opt_run *out, size_t *made) {
    if (p == NULL || levels == NULL || x0 == NULL || out == NULL || made == NULL ||
        p->m >= SYNC_OPT_MAX_CONSTRAINTS || second >= p->n_figures || p->n == 0 ||
        p->n > SYNC_OPT_MAX_VARIABLES) {
        return SYNC_ERR_ARGUMENT;
    }
    *made = 0;
    sync_opt_constraint con[SYNC_OPT_MAX_CONSTRAINTS];
    if (p->m > 0) {
        memcpy(con, p->con, p->m * sizeof *con);
    }
    sync_opt_problem q = *p;
    q.con = con;
    q.m = p->m + 1;
    double start[SYNC_OPT_MAX_VARIABLES];
    memcpy(start, x0, p->n * sizeof *start);
    for (size_t k = 0; k < count; k++) {
        con[p->m] = (sync_opt_constraint){second, SYNC_OPT_AT_MOST, levels[k]};
        sync_status st = sync_opt_local(&q, start, &out[k]);
        if (st != SYNC_OK && st != SYNC_ERR_STOPPED) {
            return st;
        }
        ++*made;
        if (out[k].found && out[k].feasible) { /* the next level starts where this one ended */
            memcpy(start, out[k].x, p->n * sizeof *start);
        }
        if (st == SYNC_ERR_STOPPED) {
            return st;
        }
    }
    return SYNC_OK;
}

static double tol_of(double v) {
    return SYNC_OPT_FRONT_RTOL * fmax(fabs(v), 1e-300);
}

bool sync_opt_dominates(const double *a, const double *b, size_t i, size_t j) {
    double ti = tol_of(b[i]), tj = tol_of(b[j]);
    bool no_worse = a[i] <= b[i] + ti && a[j] <= b[j] + tj;
    return no_worse && (a[i] < b[i] - ti || a[j] < b[j] - tj);
}

/* Whether a and b tie in both figures (within the tolerance). */
static bool ties(const double *a, const double *b, size_t i, size_t j) {
    return fabs(a[i] - b[i]) <= tol_of(b[i]) && fabs(a[j] - b[j]) <= tol_of(b[j]);
}

size_t sync_opt_front_filter(const double *const *figures, size_t n, size_t i, size_t j,
                             bool *keep) {
    if (figures == NULL || keep == NULL) {
        return 0;
    }
    size_t removed = 0;
    for (size_t k = 0; k < n; k++) {
        if (!keep[k]) {
            continue;
        }
        for (size_t l = 0; l < n && keep[k]; l++) {
            if (l == k || !keep[l]) {
                continue;
            }
            if (sync_opt_dominates(figures[l], figures[k], i, j) ||
                (l < k && ties(figures[l], figures[k], i, j))) {
                keep[k] = false;
                removed++;
            }
        }
    }
    return removed;
}
