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

/* ---- Limits of one gearbox (sync_gearbox.h, POST /v1/gearbox) ------------------------------- */

/*
 * A passenger-car or truck transmission has 2-5 shafts, 10-40 gears, 3-10 synchronizers; these
 * bound the train's arrays (sync_gb_train is a fixed-size struct, about 6 kB) and the work of
 * sync_gearbox_analyze, which is O(bodies * meshes) at worst.
 */
#define SYNC_GEARBOX_MAX_SHAFTS        16
#define SYNC_GEARBOX_MAX_GEARS         64
#define SYNC_GEARBOX_MAX_MESHES        64
#define SYNC_GEARBOX_MAX_SYNCHRONIZERS 16
#define SYNC_GEARBOX_MAX_SPEEDS        (2 * SYNC_GEARBOX_MAX_SYNCHRONIZERS) /* one per side */
#define SYNC_GEARBOX_MAX_BODIES        (SYNC_GEARBOX_MAX_SHAFTS + SYNC_GEARBOX_MAX_GEARS)
/* Points of one drag table per axis: the cost of one drag evaluation is O(speeds). */
#define SYNC_DRAG_TABLE_MAX_POINTS 256
/*
 * The answer's matrix: at most this many shifts in a list (all 992 shifts of 32 speeds fit), oil
 * temperatures, and rows (shifts x temperatures), each row a whole plan solved (tens of
 * microseconds) and about 1 kB of answer: 4096 rows are about 0.1 s of work and 4 MB.
 */
#define SYNC_GEARBOX_MAX_SHIFTS       1024
#define SYNC_GEARBOX_MAX_TEMPERATURES 16
#define SYNC_GEARBOX_MAX_ROWS         4096

#endif
