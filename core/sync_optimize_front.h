/* sync_optimize_front.h - two figures' Pareto front by the epsilon-constraint method on NLopt. */
#ifndef SYNC_OPTIMIZE_FRONT_H
#define SYNC_OPTIMIZE_FRONT_H

#include "sync_optimize.h"

/*
 * The levels of the second figure between the two single-objective ends: count values (>= 2)
 * from at_first (its value where the first figure is least) down to at_second (its own least),
 * evenly spaced, into levels (count values; the first and last the ends' own values).
 */
void sync_opt_front_levels(double at_first, double at_second, size_t count, double *levels);

/*
 * One chain of the epsilon-constraint method: for each level k in order, one local run of p
 * (minimising p->objective under p's constraints and figure `second` <= levels[k]), warm-started
 * from the last level's feasible point (the first from x0, and from x0 again while no level has
 * had a feasible one). p->m must be below SYNC_OPT_MAX_CONSTRAINTS (the level takes a slot).
 * out[k] is level k's run, its `feasible` judged on p's own constraints and the level; *made the
 * levels run. Returns SYNC_OK, SYNC_ERR_STOPPED when p->budget stopped a run (the later levels not
 * run), SYNC_ERR_NO_MEMORY, or SYNC_ERR_ARGUMENT for NULL or a problem out of its ranges.
 */
sync_status sync_opt_front_chain(const sync_opt_problem *p, size_t second, const double *levels,
                                 size_t count, const double *x0, sync_opt_run *out, size_t *made);

/*
 * Whether the figures a dominate b in figures i and j (both minimised): no worse in both and
 * better in one, each by more than SYNC_OPT_FRONT_RTOL of the value (within it, a tie).
 */
#define SYNC_OPT_FRONT_RTOL 1e-9
bool sync_opt_dominates(const double *a, const double *b, size_t i, size_t j);

/*
 * Of n points (figures[k], each with the figures i and j), sets keep[k] false for each one that
 * another kept point dominates or repeats (a tie in both: the earlier is kept); points with
 * keep[k] already false are left out. Returns how many it set false.
 */
size_t sync_opt_front_filter(const double *const *figures, size_t n, size_t i, size_t j,
                             bool *keep);

#endif
