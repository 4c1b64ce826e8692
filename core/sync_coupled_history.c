/* sync_coupled_history.c - the accepted points of a phase: trajectories, heat and angles. */
#include "sync_coupled_ode.h"

#include <cvodes/cvodes.h>

#include <stdlib.h>

/*
 * Every accepted point of the integrator (each step's end, each root) is kept with the flow's
 * values and rates there, so that after the phase the flow is known everywhere by piecewise
 * Hermite interpolation: quintic for the speeds (values, rates and their rates, which the model
 * gives in closed form), cubic for the temperatures; it needs none of CVODE's interpolation calls
 * but at kinks. The heat, the loads' work, the force's integral and the angles are integrals of
 * functions of the flow, taken from these pieces by 3-point Gauss-Legendre quadrature (exact for
 * the speeds' quintics, so for the angles; for the heat, a smooth function within a piece, its
 * error is of the sixth order in the step, far below the integrator's tolerances at its steps:
 * five points changed the brass example's heat by 2e-13 relative, measured, not a bound, and
 * cost two point evaluations more a step)
 * rather than integrated as states whose tolerances would drive the step size. Kinks of the right
 * side lie on points (the integration begins again there), never inside a piece, and a kink's point
 * is kept twice: with its left and its right derivatives.
 */

static const double gl_x[3] = {-0.774596669241483377035853079956480, 0.0,
                               0.774596669241483377035853079956480};
static const double gl_w[3] = {0.555555555555555555555555555555556,
                               0.888888888888888888888888888888889,
                               0.555555555555555555555555555555556};

void sync_history_add(ode_history *h, const ode_ctx *c, double t, const double *y,
                      const ode_rates *r) {
    bool right_of_kink = h->kink && h->n > 0 && t == h->p[h->n - 1].t;
    if (h->failed || (h->n > 0 && !(t > h->p[h->n - 1].t) && !right_of_kink)) {
        return;
    }
    h->kink = false;
    if (h->n == h->cap) {
        size_t cap = h->cap ? 2 * h->cap : 128;
        ode_history_point *p = realloc(h->p, cap * sizeof *p);
        if (p == NULL) {
            h->failed = true;
            return;
        }
        h->p = p;
        h->cap = cap;
    }
    ode_history_point *p = &h->p[h->n++];
    double tb = c->thermal ? y[Y_TB] : 0.0;
    double d_tb = c->thermal ? (c->share * r->pt.power - c->ha * (tb - c->toil)) / c->mc : 0.0;
    double dmv = sync_profile_rate(&c->vehicle, t), dmd = sync_profile_rate(&c->drag, t);
    *p = (ode_history_point){.t = t,
                             .y = {y[Y_W1], y[Y_W3], tb, r->pt.ts},
                             .dy = {r->pt.d_w1, r->pt.d_w3, d_tb, r->d_ts},
                             .ddy = {(r->d_mc - dmv) / c->j1, (-r->d_mc - dmd) / c->j3}};
}

void sync_history_kink(ode_history *h, const ode_ctx *c, void *mem, N_Vector dky) {
    if (h->failed || h->n == 0) {
        return;
    }
    ode_history_point *p = &h->p[h->n - 1];
    if (CVodeGetDky(mem, p->t, 1, dky) == CV_SUCCESS) {
        const double *d = N_VGetArrayPointer(dky);
        p->dy[0] = d[Y_W1];
        p->dy[1] = d[Y_W3];
        if (c->thermal) {
            double z = 0.0;
            for (size_t j = 0; j < c->nz; j++) {
                z += d[Y_Z + j];
            }
            p->dy[2] = d[Y_TB];
            p->dy[3] = d[Y_TB] + z;
        }
    }
    if (CVodeGetDky(mem, p->t, 2, dky) == CV_SUCCESS) { /* at order 1 the closed form stays */
        const double *d = N_VGetArrayPointer(dky);
        p->ddy[0] = d[Y_W1];
        p->ddy[1] = d[Y_W3];
    }
    h->kink = true;
}

/* The piece that holds t: the last point at or before t (so [p[k].t, p[k + 1].t]). */
static size_t piece_at(const ode_history *h, double t) {
    size_t lo = 0, hi = h->n - 1;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (h->p[mid].t <= t) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    return lo;
}

static void eval_piece(const ode_history *h, size_t k, double t, double x[ODE_HISTORY_COMPONENTS]) {
    const ode_history_point *a = &h->p[k], *b = &h->p[k + 1 < h->n ? k + 1 : k];
    double len = b->t - a->t;
    if (!(len > 0.0)) {
        for (int i = 0; i < ODE_HISTORY_COMPONENTS; i++) {
            x[i] = a->y[i];
        }
        return;
    }
    double s = (t - a->t) / len, s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    /* cubic Hermite for the temperatures */
    double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    for (int i = 2; i < ODE_HISTORY_COMPONENTS; i++) {
        x[i] = h00 * a->y[i] + h10 * len * a->dy[i] + h01 * b->y[i] + h11 * len * b->dy[i];
    }
    /* quintic Hermite for the speeds */
    double q0 = 1 - 10 * s3 + 15 * s4 - 6 * s5, q1 = s - 6 * s3 + 8 * s4 - 3 * s5;
    double q2 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5), q3 = 10 * s3 - 15 * s4 + 6 * s5;
    double q4 = -4 * s3 + 7 * s4 - 3 * s5, q5 = 0.5 * (s3 - 2 * s4 + s5), l2 = len * len;
    for (int i = 0; i < 2; i++) {
        x[i] = q0 * a->y[i] + q1 * len * a->dy[i] + q2 * l2 * a->ddy[i] + q3 * b->y[i] +
               q4 * len * b->dy[i] + q5 * l2 * b->ddy[i];
    }
}

/* The integrals of w_1, w_3, P, M_v w_1 + M_d w_3 and F_a^+ over [a, b] within piece k. */
static void integrate_piece(const ode_history *h, const ode_ctx *c, size_t k, double a, double b,
                            double out[NQ]) {
    double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (int q = 0; q < NQ; q++) {
        out[q] = 0.0;
    }
    for (int j = 0; j < 3; j++) {
        double t = mid + half * gl_x[j], x[ODE_HISTORY_COMPONENTS];
        eval_piece(h, k, t, x);
        ode_point pt;
        sync_ode_point(c, t, x[0], x[1], x[3], &pt);
        double w = half * gl_w[j];
        out[Q_A1] += w * x[0];
        out[Q_A3] += w * x[1];
        out[Q_WORK] += w * pt.power;
        out[Q_LOADS] += w * (pt.mv * x[0] + pt.md * x[1]);
        out[Q_FORCE] += w * pt.fplus;
    }
}

void sync_history_integrals(const ode_history *h, const ode_ctx *c, double t0, double t1,
                            double out[NQ]) {
    for (int q = 0; q < NQ; q++) {
        out[q] = 0.0;
    }
    for (size_t k = 0; k + 1 < h->n; k++) {
        double a = h->p[k].t > t0 ? h->p[k].t : t0;
        double b = h->p[k + 1].t < t1 ? h->p[k + 1].t : t1;
        if (b > a) {
            double part[NQ];
            integrate_piece(h, c, k, a, b, part);
            for (int q = 0; q < NQ; q++) {
                out[q] += part[q];
            }
        }
    }
}

void sync_history_rows(const ode_history *h, const ode_ctx *c, const sync_coupled_state *s0,
                       double t0, double t1, size_t n, double *rows) {
    double angle1 = s0->angle_1, angle3 = s0->angle_3;
    size_t done = 0; /* pieces wholly integrated into angle1, angle3 */
    for (size_t i = 0; i < n; i++) {
        double t = (i + 1 == n) ? t1 : t0 + (t1 - t0) * (double)i / (double)(n - 1);
        size_t k = h->n > 1 ? piece_at(h, t) : 0;
        for (; done < k; done++) {
            double part[NQ];
            integrate_piece(h, c, done, h->p[done].t, h->p[done + 1].t, part);
            angle1 += part[Q_A1];
            angle3 += part[Q_A3];
        }
        double part[NQ] = {0}, x[ODE_HISTORY_COMPONENTS];
        if (h->n > 1 && t > h->p[k].t) {
            integrate_piece(h, c, k, h->p[k].t, t, part);
        }
        eval_piece(h, k, t, x);
        ode_point pt;
        sync_ode_point(c, t, x[0], x[1], x[3], &pt);
        double *r = rows + i * SYNC_COLUMNS;
        r[SYNC_COL_T] = t;
        r[SYNC_COL_ANGLE_1] = angle1 + part[Q_A1];
        r[SYNC_COL_ANGLE_3] = angle3 + part[Q_A3];
        r[SYNC_COL_OMEGA_1] = x[0];
        r[SYNC_COL_OMEGA_3] = x[1];
        r[SYNC_COL_SLIP] = pt.slip;
        r[SYNC_COL_MU] = pt.mu.mu;
        r[SYNC_COL_CONE_TORQUE] = pt.mc;
        r[SYNC_COL_TORQUE_SR] = pt.mc - c->jr * pt.d_w1;
        r[SYNC_COL_POWER] = pt.power;
        r[SYNC_COL_BULK] = c->thermal ? x[2] : c->toil;
        r[SYNC_COL_SURFACE] = c->thermal ? x[3] : c->toil;
    }
}
