/* sync_coupled_vector.c - the serial vector operations CVODE spends its time in, compiled here. */
#include "sync_coupled_ode.h"

#include <math.h>

/*
 * Debian 12's libsundials is built without optimisation (its N_VWrmsNorm_Serial keeps its loop
 * counter and sum on the stack: objdump shows it), and the vector operations are most of a
 * coupled solve's time. N_Vector is SUNDIALS's documented extension point: these are the same
 * operations on the same serial vectors (NV_CONTENT_S), each loop here at -O2; the serial
 * implementation keeps the rest (clone, destroy, the rare norms). Clones copy the table, so every
 * vector CVODE makes from ours uses them too. The element-wise loops take two elements a step,
 * both read before either is written: exact for the in-place calls CVODE makes (z == x or y), and
 * paired into SSE2 instructions by -O2 (it does not vectorise a plain loop that may alias): bit
 * for bit the plain loop's results. The weighted sum of squares (every error norm) adds even and
 * odd elements apart, two chains of additions instead of one: a different rounding, no less exact.
 */

static double *data(N_Vector v) {
    return NV_DATA_S(v);
}

static sunindextype length(N_Vector v) {
    return NV_LENGTH_S(v);
}

static void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
    const double *xd = data(x), *yd = data(y);
    double *zd = data(z);
    sunindextype i = 0, n = length(x);
    for (; i + 1 < n; i += 2) {
        double x0 = xd[i], x1 = xd[i + 1], y0 = yd[i], y1 = yd[i + 1];
        zd[i] = a * x0 + b * y0;
        zd[i + 1] = a * x1 + b * y1;
    }
    for (; i < n; i++) {
        zd[i] = a * xd[i] + b * yd[i];
    }
}

static void constant(realtype c, N_Vector z) {
    double *zd = data(z);
    for (sunindextype i = 0, n = length(z); i < n; i++) {
        zd[i] = c;
    }
}

static void product(N_Vector x, N_Vector y, N_Vector z) {
    const double *xd = data(x), *yd = data(y);
    double *zd = data(z);
    sunindextype i = 0, n = length(x);
    for (; i + 1 < n; i += 2) {
        double x0 = xd[i], x1 = xd[i + 1], y0 = yd[i], y1 = yd[i + 1];
        zd[i] = x0 * y0;
        zd[i + 1] = x1 * y1;
    }
    for (; i < n; i++) {
        zd[i] = xd[i] * yd[i];
    }
}

static void quotient(N_Vector x, N_Vector y, N_Vector z) {
    const double *xd = data(x), *yd = data(y);
    double *zd = data(z);
    sunindextype i = 0, n = length(x);
    for (; i + 1 < n; i += 2) {
        double x0 = xd[i], x1 = xd[i + 1], y0 = yd[i], y1 = yd[i + 1];
        zd[i] = x0 / y0;
        zd[i + 1] = x1 / y1;
    }
    for (; i < n; i++) {
        zd[i] = xd[i] / yd[i];
    }
}

static void scale(realtype c, N_Vector x, N_Vector z) {
    const double *xd = data(x);
    double *zd = data(z);
    sunindextype i = 0, n = length(x);
    for (; i + 1 < n; i += 2) {
        double x0 = xd[i], x1 = xd[i + 1];
        zd[i] = c * x0;
        zd[i + 1] = c * x1;
    }
    for (; i < n; i++) {
        zd[i] = c * xd[i];
    }
}

static void absolute(N_Vector x, N_Vector z) {
    const double *xd = data(x);
    double *zd = data(z);
    for (sunindextype i = 0, n = length(x); i < n; i++) {
        zd[i] = fabs(xd[i]);
    }
}

static void inverse(N_Vector x, N_Vector z) {
    const double *xd = data(x);
    double *zd = data(z);
    sunindextype i = 0, n = length(x);
    for (; i + 1 < n; i += 2) {
        double x0 = xd[i], x1 = xd[i + 1];
        zd[i] = 1.0 / x0;
        zd[i + 1] = 1.0 / x1;
    }
    for (; i < n; i++) {
        zd[i] = 1.0 / xd[i];
    }
}

static void add_constant(N_Vector x, realtype b, N_Vector z) {
    const double *xd = data(x);
    double *zd = data(z);
    for (sunindextype i = 0, n = length(x); i < n; i++) {
        zd[i] = xd[i] + b;
    }
}

static realtype dot(N_Vector x, N_Vector y) {
    const double *xd = data(x), *yd = data(y);
    double s = 0.0;
    for (sunindextype i = 0, n = length(x); i < n; i++) {
        s += xd[i] * yd[i];
    }
    return s;
}

static realtype max_norm(N_Vector x) {
    const double *xd = data(x);
    double m = 0.0;
    for (sunindextype i = 0, n = length(x); i < n; i++) {
        m = fabs(xd[i]) > m ? fabs(xd[i]) : m;
    }
    return m;
}

static realtype weighted_square_sum(N_Vector x, N_Vector w) {
    const double *xd = data(x), *wd = data(w);
    double s0 = 0.0, s1 = 0.0;
    sunindextype i = 0, n = length(x);
    for (; i + 1 < n; i += 2) {
        double p0 = xd[i] * wd[i], p1 = xd[i + 1] * wd[i + 1];
        s0 += p0 * p0;
        s1 += p1 * p1;
    }
    for (; i < n; i++) {
        double p = xd[i] * wd[i];
        s0 += p * p;
    }
    return s0 + s1;
}

static realtype wrms_norm(N_Vector x, N_Vector w) {
    return sqrt(weighted_square_sum(x, w) / (double)length(x));
}

static realtype weighted_square_sum_mask(N_Vector x, N_Vector w, N_Vector id) {
    const double *xd = data(x), *wd = data(w), *idd = data(id);
    double s = 0.0;
    for (sunindextype i = 0, n = length(x); i < n; i++) {
        if (idd[i] > 0.0) {
            double p = xd[i] * wd[i];
            s += p * p;
        }
    }
    return s;
}

static realtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
    return sqrt(weighted_square_sum_mask(x, w, id) / (double)length(x));
}

static realtype minimum(N_Vector x) {
    const double *xd = data(x);
    double m = xd[0];
    for (sunindextype i = 1, n = length(x); i < n; i++) {
        m = xd[i] < m ? xd[i] : m;
    }
    return m;
}

static void compare(realtype c, N_Vector x, N_Vector z) {
    const double *xd = data(x);
    double *zd = data(z);
    for (sunindextype i = 0, n = length(x); i < n; i++) {
        zd[i] = fabs(xd[i]) >= c ? 1.0 : 0.0;
    }
}

static booleantype inverse_test(N_Vector x, N_Vector z) {
    const double *xd = data(x);
    double *zd = data(z);
    booleantype ok = SUNTRUE;
    for (sunindextype i = 0, n = length(x); i < n; i++) {
        if (xd[i] == 0.0) {
            ok = SUNFALSE;
        } else {
            zd[i] = 1.0 / xd[i];
        }
    }
    return ok;
}

static int linear_combination(int nv, realtype *c, N_Vector *x, N_Vector z) {
    double *zd = data(z);
    sunindextype n = length(z);
    sunindextype i = 0;
    for (; i + 1 < n; i += 2) {
        double s0 = 0.0, s1 = 0.0;
        for (int k = 0; k < nv; k++) {
            const double *xk = data(x[k]);
            s0 += c[k] * xk[i];
            s1 += c[k] * xk[i + 1];
        }
        zd[i] = s0;
        zd[i + 1] = s1;
    }
    for (; i < n; i++) {
        double s = 0.0;
        for (int k = 0; k < nv; k++) {
            s += c[k] * data(x[k])[i];
        }
        zd[i] = s;
    }
    return 0;
}

static int scale_add_multi(int nv, realtype *a, N_Vector x, N_Vector *y, N_Vector *z) {
    const double *xd = data(x);
    sunindextype n = length(x);
    for (int k = 0; k < nv; k++) {
        const double *yd = data(y[k]);
        double *zd = data(z[k]);
        sunindextype i = 0;
        for (; i + 1 < n; i += 2) {
            double x0 = xd[i], x1 = xd[i + 1], y0 = yd[i], y1 = yd[i + 1];
            zd[i] = a[k] * x0 + y0;
            zd[i + 1] = a[k] * x1 + y1;
        }
        for (; i < n; i++) {
            zd[i] = a[k] * xd[i] + yd[i];
        }
    }
    return 0;
}

static int dot_multi(int nv, N_Vector x, N_Vector *y, realtype *d) {
    for (int k = 0; k < nv; k++) {
        d[k] = dot(x, y[k]);
    }
    return 0;
}

void sync_ode_fast_vector(N_Vector v) {
    N_Vector_Ops o = v->ops;
    o->nvlinearsum = linear_sum;
    o->nvconst = constant;
    o->nvprod = product;
    o->nvdiv = quotient;
    o->nvscale = scale;
    o->nvabs = absolute;
    o->nvinv = inverse;
    o->nvaddconst = add_constant;
    o->nvdotprod = dot;
    o->nvdotprodlocal = dot;
    o->nvmaxnorm = max_norm;
    o->nvmaxnormlocal = max_norm;
    o->nvwrmsnorm = wrms_norm;
    o->nvwrmsnormmask = wrms_norm_mask;
    o->nvwsqrsumlocal = weighted_square_sum;
    o->nvwsqrsummasklocal = weighted_square_sum_mask;
    o->nvmin = minimum;
    o->nvminlocal = minimum;
    o->nvcompare = compare;
    o->nvinvtest = inverse_test;
    o->nvinvtestlocal = inverse_test;
    o->nvlinearcombination = linear_combination;
    o->nvscaleaddmulti = scale_add_multi;
    o->nvdotprodmulti = dot_multi;
}
