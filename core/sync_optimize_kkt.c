/* sync_optimize_kkt.c - the first-order conditions at an optimum: gradients and multipliers. */
#include "sync_optimize.h"

#include "sync_assert.h"

#include <math.h>
#include <string.h>

#define NV   SYNC_OPT_MAX_VARIABLES
#define NCOL (SYNC_OPT_MAX_CONSTRAINTS + SYNC_OPT_MAX_VARIABLES)

/* Solves the k x k system a y = b by Gaussian elimination with partial pivoting; false when
 * singular. a and b are overwritten. */
static bool solve_dense(size_t k, double a[NCOL][NCOL], double *b, double *y) {
    for (size_t c = 0; c < k; c++) {
        size_t piv = c;
        for (size_t r = c + 1; r < k; r++) {
            piv = fabs(a[r][c]) > fabs(a[piv][c]) ? r : piv;
        }
        if (!(fabs(a[piv][c]) > 1e-13)) {
            return false;
        }
        if (piv != c) {
            for (size_t j = 0; j < k; j++) {
                double t = a[c][j];
                a[c][j] = a[piv][j];
                a[piv][j] = t;
            }
            double t = b[c];
            b[c] = b[piv];
            b[piv] = t;
        }
        for (size_t r = c + 1; r < k; r++) {
            double f = a[r][c] / a[c][c];
            for (size_t j = c; j < k; j++) {
                a[r][j] -= f * a[c][j];
            }
            b[r] -= f * b[c];
        }
    }
    for (size_t c = k; c-- > 0;) {
        double s = b[c];
        for (size_t j = c + 1; j < k; j++) {
            s -= a[c][j] * y[j];
        }
        y[c] = s / a[c][c];
    }
    return true;
}

/* The least squares of columns cols[] of A (n rows) against rhs, by the normal equations (the
 * columns have unit norm); false when they are dependent. */
static bool least_squares(size_t n, double A[NCOL][NV], const size_t *cols, size_t k,
                          const double *rhs, double *y) {
    double g[NCOL][NCOL], b[NCOL];
    for (size_t i = 0; i < k; i++) {
        b[i] = 0.0;
        for (size_t r = 0; r < n; r++) {
            b[i] += A[cols[i]][r] * rhs[r];
        }
        for (size_t j = 0; j < k; j++) {
            g[i][j] = 0.0;
            for (size_t r = 0; r < n; r++) {
                g[i][j] += A[cols[i]][r] * A[cols[j]][r];
            }
        }
    }
    return solve_dense(k, g, b, y);
}

/*
 * Lawson and Hanson's nonnegative least squares (Solving Least Squares Problems, 1974, ch. 23):
 * min |A^T lambda - rhs| over lambda >= 0, for the q columns of A (rows of the array, n values
 * each). A column that would make the passive set dependent is left out.
 */
static void nnls(size_t n, size_t q, double A[NCOL][NV], const double *rhs, double *lambda) {
    bool passive[NCOL] = {false}, skip[NCOL] = {false};
    for (size_t i = 0; i < q; i++) {
        lambda[i] = 0.0;
    }
    for (int iter = 0; iter < 3 * NCOL; iter++) {
        double resid[NV], best = 1e-12;
        size_t pick = q;
        for (size_t r = 0; r < n; r++) {
            resid[r] = rhs[r];
            for (size_t i = 0; i < q; i++) {
                resid[r] -= A[i][r] * lambda[i];
            }
        }
        for (size_t i = 0; i < q; i++) {
            double w = 0.0;
            for (size_t r = 0; r < n; r++) {
                w += A[i][r] * resid[r];
            }
            if (!passive[i] && !skip[i] && w > best) {
                best = w;
                pick = i;
            }
        }
        if (pick == q) {
            return;
        }
        passive[pick] = true;
        for (int inner = 0; inner < 3 * NCOL; inner++) {
            size_t cols[NCOL], k = 0;
            double y[NCOL];
            for (size_t i = 0; i < q; i++) {
                if (passive[i]) {
                    cols[k++] = i;
                }
            }
            if (k > n || !least_squares(n, A, cols, k, rhs, y)) {
                passive[pick] = false;
                skip[pick] = true;
                break;
            }
            double alpha = 1.0;
            bool all_positive = true;
            for (size_t c = 0; c < k; c++) {
                if (y[c] <= 0.0) {
                    all_positive = false;
                    double l = lambda[cols[c]];
                    alpha = fmin(alpha, l / (l - y[c]));
                }
            }
            if (all_positive) {
                for (size_t c = 0; c < k; c++) {
                    lambda[cols[c]] = y[c];
                }
                break;
            }
            for (size_t c = 0; c < k; c++) {
                size_t i = cols[c];
                lambda[i] += alpha * (y[c] - lambda[i]);
                if (lambda[i] <= 1e-15) {
                    lambda[i] = 0.0;
                    passive[i] = false;
                }
            }
        }
    }
}

sync_status sync_opt_kkt_at(const sync_opt_problem *p, const double *x, const double *fx,
                            sync_opt_kkt *out) {
    if (p == NULL || x == NULL || fx == NULL || out == NULL || p->n == 0 || p->n > NV ||
        p->m > SYNC_OPT_MAX_CONSTRAINTS || p->n_figures > SYNC_OPT_MAX_FIGURES) {
        return SYNC_ERR_ARGUMENT;
    }
    memset(out, 0, sizeof *out);
    double xx[NV], col[SYNC_OPT_MAX_FIGURES];
    memcpy(xx, x, p->n * sizeof xx[0]);
    /* the gradients, variable by variable (sync_optimize.c's differences) */
    for (size_t j = 0; j < p->n; j++) {
        sync_status st = sync_opt_fd_column(p, xx, j, fx, col, &out->evaluations);
        if (st != SYNC_OK) {
            return st;
        }
        out->gradient[j] = col[p->objective];
        for (size_t i = 0; i < p->m; i++) {
            out->con_gradient[i][j] = col[p->con[i].figure];
        }
        const sync_opt_variable *v = &p->var[j];
        double range = v->upper - v->lower, eps = 1e-9 * fmax(range, fabs(x[j]));
        if (!v->integer && range > 0.0) {
            out->at_bound[j] = x[j] <= v->lower + eps ? -1 : x[j] >= v->upper - eps ? 1 : 0;
        }
    }
    /* the columns s_i grad c_i of active constraints and -+e_j of active bounds, unit norm */
    double A[NCOL][NV], norm[NCOL], rhs[NV], lambda[NCOL];
    size_t which[NCOL], q = 0;
    for (size_t i = 0; i < p->m; i++) {
        const sync_opt_constraint *c = &p->con[i];
        double scale = c->bound != 0.0 ? fabs(c->bound) : 1.0;
        out->active[i] = fabs(fx[c->figure] - c->bound) <= SYNC_OPT_ACTIVE_RTOL * scale;
        if (!out->active[i]) {
            continue;
        }
        double s = c->sense == SYNC_OPT_AT_MOST ? 1.0 : -1.0, nn = 0.0;
        for (size_t j = 0; j < p->n; j++) {
            A[q][j] = s * out->con_gradient[i][j];
            nn += A[q][j] * A[q][j];
        }
        norm[q] = sqrt(nn);
        which[q++] = i;
    }
    for (size_t j = 0; j < p->n; j++) {
        if (out->at_bound[j] != 0) {
            for (size_t k = 0; k < p->n; k++) {
                A[q][k] = k == j ? (double)out->at_bound[j] : 0.0;
            }
            norm[q] = 1.0;
            which[q++] = SYNC_OPT_MAX_CONSTRAINTS + j;
        }
    }
    double gnorm = 0.0;
    for (size_t j = 0; j < p->n; j++) {
        rhs[j] = -out->gradient[j];
        gnorm += rhs[j] * rhs[j];
    }
    for (size_t k = 0; k < q; k++) {
        for (size_t j = 0; j < p->n; j++) {
            A[k][j] = norm[k] > 0.0 ? A[k][j] / norm[k] : 0.0;
        }
    }
    nnls(p->n, q, A, rhs, lambda);
    double r2 = 0.0;
    for (size_t j = 0; j < p->n; j++) {
        double r = rhs[j];
        for (size_t k = 0; k < q; k++) {
            r -= A[k][j] * lambda[k];
        }
        r2 += r * r;
    }
    for (size_t k = 0; k < q; k++) {
        double l = norm[k] > 0.0 ? lambda[k] / norm[k] : 0.0;
        if (which[k] < SYNC_OPT_MAX_CONSTRAINTS) {
            out->multiplier[which[k]] = l;
        } else {
            out->bound_multiplier[which[k] - SYNC_OPT_MAX_CONSTRAINTS] = l;
        }
    }
    for (size_t k = 0; k < q; k++) {
        SYNC_ASSERT(lambda[k] >= 0.0); /* the least squares keeps every multiplier nonnegative */
    }
    out->stationarity = gnorm > 0.0 ? sqrt(r2 / gnorm) : 0.0;
    return SYNC_OK;
}
