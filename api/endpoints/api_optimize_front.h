/* api_optimize_front.h - what the Pareto front's files share: its runs, front and answer. */
#ifndef API_OPTIMIZE_FRONT_H
#define API_OPTIMIZE_FRONT_H

#include "api_optimize.h"

/* The runs of one front and the front made of them (arrays in the request's arena). */
typedef struct {
    size_t first, second;  /* the two objectives' figures */
    size_t combos, starts; /* of the integer variables; of each end's multi-start */
    size_t points;         /* levels */
    sync_opt_run *ends;    /* 2 combos starts: objective k / (combos starts), then as /optimize */
    bool *end_done;        /* the run was made */
    size_t end[2];         /* the best end run of each objective */
    sync_opt_run end_point[2]; /* each end polished: the other objective least at its optimum */
    double
        levels[API_MAX_OPTIMIZE_FRONT_POINTS]; /* of the second objective, the first's end's down */
    sync_opt_run *chain; /* combos x points: combination c's level k at c points + k */
    size_t *chain_made;  /* levels run of each combination's chain */
    /* the front: its points' runs (a level's best, or an end) and the level each was solved at */
    const sync_opt_run *front[API_MAX_OPTIMIZE_FRONT_POINTS + 2];
    double front_level[API_MAX_OPTIMIZE_FRONT_POINTS + 2];
    size_t n_front, dominated, infeasible, not_solved, runs, runs_made;
    size_t polish_evaluations; /* of the two ends' polishing runs */
    bool feasible; /* the front's points meet every constraint (else: the least violating) */
    bool has_before;
    double before[SYNC_OPT_MAX_FIGURES]; /* the request's own design's figures */
} api_opt_front_result;

/* Writes the front's answer in form fmt (api_optimize_front_answer.c); the status: 200, 422 for
 * a number that is not finite or a stopped render, 503 out of memory. */
int api_opt_front_answer(api_buf *out, api_format fmt, const api_limits *lim,
                         const api_opt_spec *spec, const api_opt_front_result *res,
                         const cJSON *root, api_arena *arena);

#endif
