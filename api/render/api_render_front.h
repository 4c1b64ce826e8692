/* api_render_front.h - a Pareto front of two objectives as the CSV and SVG render it. */
#ifndef API_RENDER_FRONT_H
#define API_RENDER_FRONT_H

#include "api_render.h"

#define API_FRONT_MAX_POINTS API_MAX_OPTIMIZE_FRONT_POINTS

/* A front: its points (the first objective, the second, the level of the second each was
 * solved at), the variables' values, the constraints active at each; the two ends, the
 * request's own design, and the answer's warnings ("code: message\n" lines). */
typedef struct {
    const char *name[2], *unit[2];
    size_t n;
    double f[API_FRONT_MAX_POINTS][2], level[API_FRONT_MAX_POINTS];
    bool feasible[API_FRONT_MAX_POINTS];
    size_t n_var;
    const char *var[SYNC_OPT_MAX_VARIABLES]; /* pointers */
    double x[API_FRONT_MAX_POINTS][SYNC_OPT_MAX_VARIABLES];
    size_t m;
    const char *con[SYNC_OPT_MAX_CONSTRAINTS]; /* given_at pointers */
    uint32_t active[API_FRONT_MAX_POINTS];     /* bit i: constraint i; bit m: the level */
    double end[2][2];                          /* end o's two objectives */
    bool has_before;
    double before[2];
    const char *warnings; /* may be "" */
} api_front_view;

/* CSV: a row per front point (point, both objectives and the level in their units, feasible,
 * each variable under its pointer and unit, the active constraints); SVG: the front over the
 * two objectives, its ends and the request's design marked, the warnings above
 * (api_render_optimize_front.c). */
api_render_status api_render_front(api_buf *out, api_format fmt, const api_limits *lim,
                                   const api_front_view *v);

#endif
