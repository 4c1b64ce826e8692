/* api_optimize_front_decode.c - a Pareto front's objective: two figures and the front's levels. */
#include "api_optimize.h"

#define DEFAULT_POINTS 11

void api_opt_decode_front(api_decoder *d, const cJSON *minimize, const cJSON *points,
                          api_opt_spec *s) {
    static const char *const at[2] = {"/optimize/objective/minimize/0",
                                      "/optimize/objective/minimize/1"};
    if (cJSON_GetArraySize(minimize) != 2) {
        api_problem_add(d->problems, "/optimize/objective/minimize",
                        "must be one figure or an array of exactly two (a Pareto front), not %d",
                        cJSON_GetArraySize(minimize));
        return;
    }
    sync_figure f[2] = {SYNC_FIGURE_T_S, SYNC_FIGURE_T_S};
    bool ok = true;
    for (int k = 0; k < 2; k++) {
        const cJSON *n = cJSON_GetArrayItem(minimize, k);
        if (!cJSON_IsString(n) || !sync_figure_parse(n->valuestring, &f[k])) {
            api_problem_add(d->problems, at[k], "must be one of " API_OPT_FIGURE_NAMES);
            ok = false;
        }
    }
    if (ok && f[0] == f[1]) {
        api_problem_add(d->problems, at[1], "must differ from the first objective");
        ok = false;
    }
    bool force = f[0] == SYNC_FIGURE_SHIFT_FORCE || f[1] == SYNC_FIGURE_SHIFT_FORCE;
    bool time = f[0] == SYNC_FIGURE_T_S || f[1] == SYNC_FIGURE_T_S;
    if (ok && force && time) {
        api_problem_add(d->problems, "/optimize/objective/minimize",
                        "cannot pair shift_force and t_s: the least force is sought for a target "
                        "t_s, the least t_s at the request's own force");
        ok = false;
    }
    s->points = DEFAULT_POINTS;
    if (points != NULL) {
        if (!api_json_integral(points) || points->valuedouble < 2 ||
            points->valuedouble > API_MAX_OPTIMIZE_FRONT_POINTS) {
            api_problem_add(
                d->problems, "/optimize/objective/points",
                "must be an integer from 2 to " SYNC_LIMIT_TEXT(API_MAX_OPTIMIZE_FRONT_POINTS));
            ok = false;
        } else {
            s->points = (size_t)points->valuedouble;
        }
    }
    if (ok) {
        s->objective = f[0];
        s->second = f[1];
        s->has_second = true;
    }
}
