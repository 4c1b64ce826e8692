/* sync_coupled_solver.c - CVODE's Newton systems for the coupled model in O(n), by Woodbury. */
#include "sync_coupled_ode.h"

#include <cvodes/cvodes.h>

#include <math.h>
#include <stdlib.h>

#define MAX_STATES (Y_Z + SYNC_FLASH_TERMS)

typedef struct {
    ode_ctx *c;
    void **mem; /* where the CVODE memory is (set after the solver is made) */
    /* what depends on gamma alone while no parameter is perturbed (the diagonal and u_1, u_2 are
     * the model's constants), kept for the gamma it was made for: B^-1, V_2 = B^-1 u_2 and the
     * sum of V_2 (V_1 = u_1: the speeds' diagonal is 0) */
    bool have;
    double gamma, inv[MAX_STATES], v2[MAX_STATES], v2_sum;
} solver_content;

static SUNLinearSolver_Type solver_type(SUNLinearSolver s) {
    (void)s;
    return SUNLINEARSOLVER_MATRIX_EMBEDDED;
}

static SUNLinearSolver_ID solver_id(SUNLinearSolver s) {
    (void)s;
    return SUNLINEARSOLVER_CUSTOM;
}

/* B^-1, V_2 and its sum for gamma, from the constant parts of the Jacobian. */
static void solver_prepare(solver_content *sc, const ode_ctx *c, double gamma) {
    double d[MAX_STATES], u2[MAX_STATES];
    sync_ode_jacobian_constant(c, d, u2);
    sc->v2_sum = 0.0;
    for (size_t k = 0; k < c->iq; k++) {
        sc->inv[k] = 1.0 / (1.0 - gamma * d[k]);
        sc->v2[k] = sc->inv[k] * u2[k];
        sc->v2_sum += k >= Y_TB ? sc->v2[k] : 0.0;
    }
    sc->have = c->np == 0;
    sc->gamma = gamma;
}

/*
 * (I - gamma J) x = b with J = D + u1 a1^T + u2 a2^T at the current iterate: with B = I - gamma D,
 * V_k = B^-1 u_k and C = I - gamma [a_i . V_k], x = B^-1 b + gamma (V_1 s_1 + V_2 s_2) where
 * C s = (a_1 . B^-1 b, a_2 . B^-1 b). The structure makes it a few operations a state: u_1 and
 * D's speed entries live on the speeds alone (D is 0 there, so V_1 = u_1), u_2 on the
 * temperatures alone, and past the speeds a_1 = dM_c/dT_s and a_2 = s dM_c/dT_s are one number
 * each (T_s is the sum of the temperature states).
 */
static int solver_solve(SUNLinearSolver s, SUNMatrix a, N_Vector xv, N_Vector bv, realtype tol) {
    (void)a;
    (void)tol;
    solver_content *sc = s->content;
    ode_ctx *c = sc->c;
    realtype gamma, t;
    N_Vector yv;
    if (CVodeGetCurrentGamma(*sc->mem, &gamma) != CV_SUCCESS ||
        CVodeGetCurrentTime(*sc->mem, &t) != CV_SUCCESS ||
        CVodeGetCurrentState(*sc->mem, &yv) != CV_SUCCESS) {
        return SUNLS_MEM_FAIL;
    }
    sync_ode_unpack(c);
    if (!sc->have || sc->gamma != gamma || c->np > 0) {
        solver_prepare(sc, c, gamma);
    }
    ode_gradient g;
    sync_ode_gradient(c, t, N_VGetArrayPointer(yv), &g);
    const double *b = N_VGetArrayPointer(bv);
    double *x = N_VGetArrayPointer(xv);
    size_t n = c->iq;
    /* the speeds' rows: a_1 = (dM_c/dw_1, dM_c/dw_3), a_2 = grad P there */
    double a1_1 = g.dmc_dw1, a1_3 = g.dmc_dw3;
    double a2_1 = g.dmc_dw1 * g.slip - g.mc, a2_3 = g.dmc_dw3 * g.slip + g.mc;
    double v1_1 = 1.0 / c->j1, v1_3 = -1.0 / c->j3;
    double rest = 0.0; /* the sum of B^-1 b over the temperatures */
    for (size_t k = Y_TB; k < n; k++) {
        x[k] = sc->inv[k] * b[k];
        rest += x[k];
    }
    double y1 = b[Y_W1], y3 = b[Y_W3];
    double c11 = 1.0 - gamma * (a1_1 * v1_1 + a1_3 * v1_3);
    double c12 = -gamma * g.dmc_dt * sc->v2_sum;
    double c21 = -gamma * (a2_1 * v1_1 + a2_3 * v1_3);
    double c22 = 1.0 - gamma * g.dmc_dt * g.slip * sc->v2_sum;
    double r1 = a1_1 * y1 + a1_3 * y3 + g.dmc_dt * rest;
    double r2 = a2_1 * y1 + a2_3 * y3 + g.dmc_dt * g.slip * rest;
    double det = c11 * c22 - c12 * c21;
    if (!(fabs(det) > 0.0) || !isfinite(det)) {
        return SUNLS_PACKAGE_FAIL_REC; /* CVODE retries with a smaller step */
    }
    double s1 = (c22 * r1 - c12 * r2) / det, s2 = (c11 * r2 - c21 * r1) / det;
    x[Y_W1] = y1 + gamma * v1_1 * s1;
    x[Y_W3] = y3 + gamma * v1_3 * s1;
    for (size_t k = Y_TB; k < n; k++) {
        x[k] += gamma * sc->v2[k] * s2;
    }
    for (size_t k = 0; k < n; k++) {
        if (!isfinite(x[k])) {
            return SUNLS_PACKAGE_FAIL_REC;
        }
    }
    return SUNLS_SUCCESS;
}

static int solver_free(SUNLinearSolver s) {
    if (s != NULL) {
        free(s->content);
        s->content = NULL;
        SUNLinSolFreeEmpty(s);
    }
    return SUNLS_SUCCESS;
}

SUNLinearSolver sync_ode_solver(SUNContext sunctx, ode_ctx *c, void **mem) {
    SUNLinearSolver s = SUNLinSolNewEmpty(sunctx);
    solver_content *sc = malloc(sizeof *sc);
    if (s == NULL || sc == NULL) {
        free(sc);
        SUNLinSolFreeEmpty(s);
        return NULL;
    }
    *sc = (solver_content){.c = c, .mem = mem, .have = false};
    s->content = sc;
    s->ops->gettype = solver_type;
    s->ops->getid = solver_id;
    s->ops->solve = solver_solve;
    s->ops->free = solver_free;
    return s;
}
