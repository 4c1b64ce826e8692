/* sync_study.h - studies over many plans: the inverse problem and tolerance sampling. */
#ifndef SYNC_STUDY_H
#define SYNC_STUDY_H

#include "sync_model.h"

#include <stdint.h>

/* ---- The inverse problem: the least control for a target time (sync_inverse.c) --------------- */

/* The least scale k of the control profile for which t_s(k) <= target, and its window. */
typedef struct {
    double scale;        /* k* = min over t in (0, target] of (L_1(t) + impulse) / C_1(t), with
                            C_1, L_1 the integrals of M_F and of M_v + M_d; 0 when the loads alone
                            synchronize by the target */
    double t_s;          /* t_s at k* (s), searched over (0, target]: the target, or earlier
                            when reached_early */
    bool reached_early;  /* the minimum lies inside (0, target): t_s jumps there, and the target
                            itself cannot be met exactly by scaling */
    bool has_max;        /* with a cap on the control: */
    double scale_max;    /* the largest k whose control stays within the cap on [0, target] */
    bool has_t_s_at_max; /* for SYNC_ERR_TARGET_UNREACHABLE: the shortest admissible t_s, */
    double t_s_at_max;   /* s, reached by the largest scale whose control stays within the cap
                            up to its own t_s */
    double control_min, control_min_time; /* for SYNC_ERR_CONTROL_NEGATIVE: where M_F < 0 */
} sync_inverse;

/*
 * Solves the inverse problem for a validated system: t_s(k) is the smallest root of
 * k C_1(t) - L_1(t) - impulse = 0, which does not increase with k when M_F >= 0 on [0, target].
 * k* is found by bisection on the predicate "t_s(k) <= target", each evaluated by the t_s search
 * with its first-root guarantee, so the minimum is global (a local minimiser of the ratio could
 * miss it); to about 4 ulps. With has_cap, scale_max = cap / max of M_F over [0, target]. Errors:
 * SYNC_ERR_CONTROL_NEGATIVE (control_min and its time set), SYNC_ERR_TARGET_UNREACHABLE (k* >
 * scale_max; t_s_at_max set when some scale synchronizes within horizon), SYNC_ERR_WORK_LIMIT,
 * SYNC_ERR_RANGE, SYNC_ERR_ARGUMENT (target not in (0, horizon], cap not > 0).
 */
sync_status sync_inverse_solve(const sync_system *sys, double target, double horizon, bool has_cap,
                               double cap, sync_inverse *out);

/*
 * A caller's say over a long search: stop(ctx) is asked before every t_s evaluation of the
 * search (each bounded by SYNC_ROOT_MAX_STEPS steps); when it returns true the search ends with
 * SYNC_ERR_STOPPED. The callback may take its time (a server runs other work in it), must not
 * touch the system being solved, and is called on the solving thread.
 */
typedef struct {
    bool (*stop)(void *ctx);
    void *ctx;
} sync_budget;

/* sync_inverse_solve under a budget (NULL: none), which may end it with SYNC_ERR_STOPPED. */
sync_status sync_inverse_solve_budget(const sync_system *sys, double target, double horizon,
                                      bool has_cap, double cap, const sync_budget *budget,
                                      sync_inverse *out);

/* ---- Sampling and summaries for tolerance studies (sync_sample.c) -----------------------------
 */

/*
 * The generator of tolerance studies: SplitMix64 (Steele, Lea and Flood 2014; the seeding
 * generator of Java's SplittableRandom and of xoshiro), so that one seed gives the same samples
 * on every machine and replica.
 */
typedef struct {
    uint64_t state;
} sync_rng;

void sync_rng_seed(sync_rng *r, uint64_t seed);
uint64_t sync_rng_next(sync_rng *r);
/* A uniform double in (0, 1): ((x >> 11) + 0.5) * 2^-53. */
double sync_rng_uniform(sync_rng *r);

/*
 * A Latin hypercube of n points in m dimensions: u[i * m + j] in (0, 1), each dimension cut into
 * n equal strata, each stratum used once (a Fisher-Yates permutation of the strata per
 * dimension, dimension by dimension, then a uniform point within the stratum). perm is caller
 * workspace of n entries.
 */
void sync_latin_hypercube(sync_rng *r, size_t n, size_t m, double *u, size_t *perm);

/* The quantile at u in (0, 1) of the standard normal truncated to [-3, 3], by bisection of
 * erfc to 1e-15; and that distribution's standard deviation (0.98658...). */
double sync_truncated_normal_quantile(double u);
double sync_truncated_normal_sd(void);

typedef struct {
    double min, max, mean, sd; /* sd: the sample standard deviation (n - 1) */
    double p1, p5, p50, p95, p99;
} sync_summary;

/*
 * Sorts x[0 .. n) ascending in place and summarizes it; percentiles interpolate linearly
 * between order statistics at (n - 1) p (NumPy's default). n >= 1.
 */
void sync_summarize(double *x, size_t n, sync_summary *out);

/* A histogram of sorted x[0 .. n): bins equal-width bins from x[0] to x[n-1] (edges[bins + 1],
 * the last bin closed), counts[bins]. */
void sync_histogram(const double *sorted, size_t n, size_t bins, double *edges, size_t *counts);

#endif
