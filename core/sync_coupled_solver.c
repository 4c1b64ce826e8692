/* sync_coupled_solver.c - CVODE's Newton systems for the coupled model in O(n), by Woodbury. */
#include "sync_coupled_ode.h"

#include <cvodes/cvodes.h>

#include <math.h>
#include <stdlib.h>

#define MAX_STATES (Y_Z + SYNC_FLASH_TERMS)

typedef struct {
    ode_ctx *c;
    void **mem; /* where the CVODE memory is (set after the solver is made) */
    /* B^-1 = 1/(1 - gamma d) and V_k = B^-1 u_k depend on gamma alone (d and u are the model's
     * constants) while no parameter is perturbed: kept for the gamma they were made for */
    bool have;
    double gamma, inv[MAX_STATES], v1[MAX_STATES], v2[MAX_STATES];
} solver_content;

static SUNLinearSolver_Type solver_type(SUNLinearSolver s) {
    (void)s;
    return SUNLINEARSOLVER_MATRIX_EMBEDDED;
}

static SUNLinearSolver_ID solver_id(SUNLinearSolver s) {
    (void)s;
    return SUNLINEARSOLVER_CUSTOM;
}

/*
 * (I - gamma J) x = b with J = D + u1 a1^T + u2 a2^T at the current iterate: with B = I - gamma D,
 * V_k = B^-1 u_k and C = I - gamma [a_i . V_k], x = B^-1 b + gamma (V_1 s_1 + V_2 s_2) where
 * C s = (a_1 . B^-1 b, a_2 . B^-1 b).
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
    size_t n = c->iq;
    double d[MAX_STATES], u1[MAX_STATES], a1[MAX_STATES], u2[MAX_STATES], a2[MAX_STATES];
    sync_ode_jacobian(c, t, N_VGetArrayPointer(yv), d, u1, a1, u2, a2);
    const double *b = N_VGetArrayPointer(bv);
    double *x = N_VGetArrayPointer(xv);
    if (!sc->have || sc->gamma != gamma || c->np > 0) {
        for (size_t k = 0; k < n; k++) {
            sc->inv[k] = 1.0 / (1.0 - gamma * d[k]);
            sc->v1[k] = sc->inv[k] * u1[k];
            sc->v2[k] = sc->inv[k] * u2[k];
        }
        sc->have = c->np == 0;
        sc->gamma = gamma;
    }
    const double *v1 = sc->v1, *v2 = sc->v2; /* V_1, V_2 */
    double c11 = 1.0, c12 = 0.0, c21 = 0.0, c22 = 1.0, r1 = 0.0, r2 = 0.0;
    for (size_t k = 0; k < n; k++) {
        double y0 = sc->inv[k] * b[k];
        x[k] = y0;
        c11 -= gamma * a1[k] * v1[k];
        c12 -= gamma * a1[k] * v2[k];
        c21 -= gamma * a2[k] * v1[k];
        c22 -= gamma * a2[k] * v2[k];
        r1 += a1[k] * y0;
        r2 += a2[k] * y0;
    }
    double det = c11 * c22 - c12 * c21;
    if (!(fabs(det) > 0.0) || !isfinite(det)) {
        return SUNLS_PACKAGE_FAIL_REC; /* CVODE retries with a smaller step */
    }
    double s1 = (c22 * r1 - c12 * r2) / det, s2 = (c11 * r2 - c21 * r1) / det;
    for (size_t k = 0; k < n; k++) {
        x[k] += gamma * (v1[k] * s1 + v2[k] * s2);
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
