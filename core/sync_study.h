/* sync_study.h - studies over many plans: the inverse problem and tolerance sampling. */
#ifndef SYNC_STUDY_H
#define SYNC_STUDY_H

#include "sync_model.h"

#include <stdint.h>

/* ---- The inverse problem: the least control for a target time (sync_inverse.c) --------------- */

/*
 * The least scale k of the control profile for which t_s(k) <= target (within the cap, when
 * there is one), and its window. A scale is admissible when its plan keeps k M_F within the cap
 * on its own [0, t_s(k)].
 */
typedef struct {
    double scale;        /* without a cap (or when k* is admissible), k* = min over t in
                            (0, target] of (L_1(t) + impulse) / C_1(t), with C_1, L_1 the
                            integrals of M_F and of M_v + M_d; 0 when the loads alone synchronize
                            by the target. With a cap that k* breaks, the least admissible scale
                            above it. For SYNC_ERR_TARGET_UNREACHABLE: k* */
    double t_s;          /* t_s at scale (s): the target, or earlier when reached_early */
    bool reached_early;  /* t_s < target: the ratio's minimum lies inside (0, target), or a
                            larger scale was needed to end before a peak of the control */
    bool capped;         /* there was a cap */
    bool has_max;        /* ... and a finite upper end of the window: */
    double scale_max;    /* cap / max M_F on [0, t_s]: every scale in [scale, scale_max] meets
                            the target within the cap (t_s(k) does not grow with k). For
                            SYNC_ERR_TARGET_UNREACHABLE the same of k*, below k* */
    bool has_t_s_at_max; /* for SYNC_ERR_TARGET_UNREACHABLE: the shortest admissible t_s, */
    double t_s_at_max;   /* s, the t_s of the largest admissible scale, */
    double scale_at_max; /* that scale */
    bool no_control;     /* for SYNC_ERR_TARGET_UNREACHABLE: C_1 = 0 on [0, target], no scale
                            acts; scale and scale_max are meaningless */
    bool approximate;    /* a peak search stopped at its work limit, a bisection or a search for
                            an admissible scale at its step limit, or a step of the monotonicity
                            argument was decided by rounding */
    double control_min, control_min_time; /* for SYNC_ERR_CONTROL_NEGATIVE: where M_F < 0 */
} sync_inverse;

/*
 * Solves the inverse problem for a validated system: t_s(k) is the smallest root of
 * k C_1(t) - L_1(t) - impulse = 0. "t_s(k) <= target" is monotone in k whenever the loads alone
 * do not synchronize by the target (sync_inverse.c says why), so k* is found by bisection on it,
 * each step the t_s search with its first-root guarantee: the minimum is global (a local
 * minimiser of the ratio could miss it), to about 4 ulps. With has_cap, a scale must keep the
 * control within cap (N*m, >= 0) on its own [0, t_s]; when k* does not, the least scale above it
 * that does is searched, skipping only scales proven inadmissible. Errors:
 * SYNC_ERR_CONTROL_NEGATIVE (control_min and its time set), SYNC_ERR_TARGET_UNREACHABLE (no
 * control before the target, or no admissible scale meets it; then the shortest admissible t_s
 * when one exists within horizon), SYNC_ERR_WORK_LIMIT, SYNC_ERR_RANGE (the scale needed is no
 * double: a denormal control), SYNC_ERR_ARGUMENT (target not in (0, horizon], cap not >= 0).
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
