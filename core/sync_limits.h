/* sync_limits.h - every limit on the work and memory of one request, with what it protects. */
#ifndef SYNC_LIMITS_H
#define SYNC_LIMITS_H

/* ---- Limits on the work of one call ---------------------------------------------------------- */

#define SYNC_POLY_MAX_DEGREE          8     /* highest degree of a polynomial term */
#define SYNC_ROOT_MAX_STEPS           20000 /* steps of the t_s search before SYNC_ERR_WORK_LIMIT */
#define SYNC_EXTREMUM_MAX_EVALS       4000  /* evaluations of one min/max search */
#define SYNC_QUADRATURE_MAX_INTERVALS 400   /* subintervals of one adaptive quadrature */
#define SYNC_ODE_MAX_STEPS            20000 /* quadrature panels of the independent speed check */
/*
 * The latest horizon accepted, s (about 11.6 days; a synchronization takes well under a second).
 * With it t^8 <= 1e48 over the horizon, so the derivative bounds of the t_s search stay finite
 * for polynomial coefficients up to about 1e260 N*m/s^k; beyond that, or wherever a bound is not
 * finite, the search shrinks its step instead of skipping ahead (first root still guaranteed,
 * SYNC_ERR_WORK_LIMIT at worst).
 */
#define SYNC_HORIZON_MAX 1e6

#define SYNC_MAX_TERMS 64 /* terms per profile */

/* ---- The whole shift (sync_shift.h) ---------------------------------------------------------- */

/* Integrator steps of one shift (table knots of the profiles each restart it); past them the
 * shift is SYNC_ERR_WORK_LIMIT. A shift takes a few hundred. */
#define SYNC_SHIFT_MAX_STEPS 100000
/* Events of one shift (positions reached, rests, contacts opening and closing, impacts); a shift
 * has 10 to 30. Bounds a force that makes the sleeve stop and start again and again. */
#define SYNC_SHIFT_MAX_EVENTS 256

#endif
