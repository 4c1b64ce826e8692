/* api_optimize_answer.c - /v1/optimize's answer: the optimum request, objective, constraints, KKT.
 */
#include "api_optimize.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void number_or_null(api_buf *out, double v) {
    if (isfinite(v)) {
        api_buf_number(out, v);
    } else {
        api_buf_puts(out, "null");
    }
}

static void key(api_buf *out, const char *k, bool comma) {
    api_buf_puts(out, comma ? ",\"" : "\"");
    api_buf_puts(out, k);
    api_buf_puts(out, "\":");
}

/* Where a number of the shift force scales with it: a number of the profile itself, of its terms
 * array, or a term's value, amplitude or coefficients (never a table's times or a frequency). */
static bool scales(const cJSON *parent, const char *k, int depth) {
    return depth <= 1 ||
           (k != NULL && (strcmp(k, "value") == 0 || strcmp(k, "amplitude") == 0 ||
                          strcmp(k, "coefficients") == 0)) ||
           (parent != NULL && cJSON_IsArray(parent) && parent->string != NULL &&
            (strcmp(parent->string, "value") == 0 || strcmp(parent->string, "coefficients") == 0));
}

/*
 * The request with the best values written in (and without its optimize member); the numbers
 * of /actuation/shift_force times force_scale (depth: within it, -1 outside).
 */
static void write_node(api_buf *out, const cJSON *n, const cJSON *const *vars, const double *x,
                       size_t nv, bool top, double force_scale, int depth, const cJSON *parent) {
    if (cJSON_IsNumber(n)) {
        double v = n->valuedouble;
        for (size_t j = 0; j < nv; j++) {
            v = vars[j] == n ? x[j] : v;
        }
        if (depth >= 0 && scales(parent, n->string, depth)) {
            v *= force_scale;
        }
        api_buf_number(out, v);
    } else if (cJSON_IsString(n)) {
        api_buf_string(out, n->valuestring, strlen(n->valuestring));
    } else if (cJSON_IsBool(n)) {
        api_buf_puts(out, cJSON_IsTrue(n) ? "true" : "false");
    } else if (cJSON_IsArray(n) || cJSON_IsObject(n)) {
        bool object = cJSON_IsObject(n), first = true;
        api_buf_putc(out, object ? '{' : '[');
        const cJSON *c;
        cJSON_ArrayForEach(c, n) {
            if (top && strcmp(c->string, "optimize") == 0) {
                continue;
            }
            if (!first) {
                api_buf_putc(out, ',');
            }
            first = false;
            if (object) {
                api_buf_string(out, c->string, strlen(c->string));
                api_buf_putc(out, ':');
            }
            int inner = depth >= 0 ? depth + 1 : -1;
            if (top && object && strcmp(c->string, "actuation") == 0) {
                inner = -2; /* its shift_force member starts the scaled subtree */
            } else if (depth == -2) {
                inner = strcmp(c->string, "shift_force") == 0 ? 0 : -1;
            }
            write_node(out, c, vars, x, nv, false, force_scale, inner, n);
        }
        api_buf_putc(out, object ? '}' : ']');
    } else {
        api_buf_puts(out, "null");
    }
}

static void figures_member(api_buf *out, const char *name, const double *fx) {
    key(out, name, true);
    if (fx == NULL) {
        api_buf_puts(out, "null");
        return;
    }
    api_buf_putc(out, '{');
    bool first = true;
    for (int f = 0; f < SYNC_FIGURE_COUNT; f++) {
        if (isfinite(fx[f])) {
            key(out, sync_figure_name((sync_figure)f), !first);
            api_buf_number(out, fx[f]);
            first = false;
        }
    }
    api_buf_putc(out, '}');
}

static const char *const method_names[] = {"slsqp", "mma", "cobyla"};

static void write_json(api_buf *out, const api_opt_answer *a) {
    const api_opt_spec *s = a->spec;
    const sync_opt_run *best = &a->job_runs[a->best];
    size_t obj = (size_t)s->objective;
    api_buf_puts(out, "{\"objective\":{\"minimize\":");
    const char *on = sync_figure_name(s->objective);
    api_buf_string(out, on, strlen(on));
    key(out, "unit", true);
    api_buf_string(out, sync_figure_unit(s->objective), strlen(sync_figure_unit(s->objective)));
    if (s->has_target) {
        api_buf_puts(out, ",\"target\":{");
        api_buf_member_number(out, "t_s", s->target, false);
        api_buf_putc(out, '}');
    }
    key(out, "value", true);
    number_or_null(out, a->figures[obj]);
    key(out, "before", true);
    number_or_null(out, a->before ? a->before[obj] : (double)NAN);
    api_buf_printf(out, "},\"feasible\":%s", best->feasible ? "true" : "false");
    key(out, "violation", true);
    api_buf_number(out, best->violation);
    /* the optimum, ready for /v1/plan */
    const cJSON *nodes[SYNC_OPT_MAX_VARIABLES];
    for (size_t j = 0; j < s->n; j++) {
        const char *why;
        nodes[j] = api_pointer_resolve(a->root, s->var[j].parameter, &why);
    }
    key(out, "optimum", true);
    write_node(out, a->root, nodes, a->x, s->n, true, a->figures[SYNC_FIGURE_FORCE_SCALE], -1,
               NULL);
    api_buf_puts(out, ",\"variables\":[");
    for (size_t j = 0; j < s->n; j++) {
        const api_opt_variable *v = &s->var[j];
        api_buf_puts(out, j ? ",{\"parameter\":" : "{\"parameter\":");
        api_buf_string(out, v->parameter, strlen(v->parameter));
        api_buf_member_number(out, "value", a->x[j], true);
        api_buf_member_number(out, "before", v->nominal, true);
        api_buf_member_number(out, "min", v->lower, true);
        api_buf_member_number(out, "max", v->upper, true);
        api_buf_printf(out, ",\"integer\":%s", v->integer ? "true" : "false");
        int at = a->has_kkt ? a->kkt.at_bound[j] : 0;
        api_buf_printf(out, ",\"at_bound\":%s", at < 0 ? "\"min\"" : at > 0 ? "\"max\"" : "null");
        key(out, "gradient", true);
        number_or_null(out, a->has_kkt && !v->integer ? a->kkt.gradient[j] : (double)NAN);
        key(out, "bound_multiplier", true);
        number_or_null(out, a->has_kkt && !v->integer ? a->kkt.bound_multiplier[j] : (double)NAN);
        api_buf_putc(out, '}');
    }
    api_buf_puts(out, "],\"constraints\":[");
    for (size_t i = 0; i < s->m; i++) {
        const api_opt_constraint *k = &s->con[i];
        const char *fn = sync_figure_name(k->figure), *unit = sync_figure_unit(k->figure);
        api_buf_puts(out, i ? ",{\"figure\":" : "{\"figure\":");
        api_buf_string(out, fn, strlen(fn));
        key(out, "unit", true);
        api_buf_string(out, unit, strlen(unit));
        key(out, "given_at", true);
        api_buf_string(out, k->given_at, strlen(k->given_at));
        api_buf_member_number(out, k->sense == SYNC_OPT_AT_MOST ? "max" : "min", k->bound, true);
        key(out, "value", true);
        number_or_null(out, a->figures[k->figure]);
        key(out, "before", true);
        number_or_null(out, a->before ? a->before[k->figure] : (double)NAN);
        sync_opt_constraint c = {(size_t)k->figure, k->sense, k->bound};
        api_buf_printf(out, ",\"met\":%s",
                       sync_opt_violation(&c, a->figures) <= SYNC_OPT_FEASIBLE_RTOL ? "true"
                                                                                    : "false");
        api_buf_printf(out, ",\"active\":%s", a->has_kkt && a->kkt.active[i] ? "true" : "false");
        key(out, "multiplier", true);
        number_or_null(out, a->has_kkt ? a->kkt.multiplier[i] : (double)NAN);
        key(out, "gradient", true);
        api_buf_putc(out, '[');
        for (size_t j = 0; j < s->n; j++) {
            if (j) {
                api_buf_putc(out, ',');
            }
            number_or_null(out, a->has_kkt && !s->var[j].integer ? a->kkt.con_gradient[i][j]
                                                                 : (double)NAN);
        }
        api_buf_puts(out, "]}");
    }
    api_buf_puts(out, "],\"gradient\":[");
    for (size_t j = 0; j < s->n; j++) {
        if (j) {
            api_buf_putc(out, ',');
        }
        number_or_null(out, a->has_kkt && !s->var[j].integer ? a->kkt.gradient[j] : (double)NAN);
    }
    api_buf_putc(out, ']');
    key(out, "stationarity", true);
    number_or_null(out, a->has_kkt ? a->kkt.stationarity : (double)NAN);
    figures_member(out, "figures", a->figures);
    figures_member(out, "figures_before", a->before);
    size_t evals = a->has_kkt ? a->kkt.evaluations : 0, made = 0;
    for (size_t k = 0; k < a->n_runs; k++) {
        evals += a->job_runs[k].evaluations;
        made += a->job_done[k];
    }
    size_t starts = s->starts;
    api_buf_printf(out,
                   ",\"method\":\"%s\",\"seed\":%llu,\"starts\":%zu,\"combinations\":%zu,"
                   "\"runs\":%zu,\"runs_made\":%zu,\"complete\":%s,\"evaluations\":%zu",
                   method_names[s->method], (unsigned long long)s->seed, starts, a->combos,
                   a->n_runs, made, made == a->n_runs ? "true" : "false", evals);
    api_buf_printf(out, ",\"best\":{\"run\":%zu,\"start\":%zu,\"combination\":%zu}", a->best,
                   a->best % starts, a->best / starts);
    api_buf_puts(out, ",\"run_results\":[");
    for (size_t k = 0; k < a->n_runs; k++) {
        const sync_opt_run *r = &a->job_runs[k];
        api_buf_printf(out, "%s{\"start\":%zu,\"combination\":%zu,\"made\":%s", k ? "," : "",
                       k % starts, k / starts, a->job_done[k] ? "true" : "false");
        key(out, "objective", true);
        number_or_null(out, a->job_done[k] && r->found ? r->figures[obj] : (double)NAN);
        api_buf_printf(out, ",\"feasible\":%s,\"evaluations\":%zu,\"nlopt_result\":%d}",
                       a->job_done[k] && r->feasible ? "true" : "false", r->evaluations,
                       r->nlopt_result);
    }
    api_buf_puts(out, "]}");
}

int api_opt_answer_write(api_buf *out, api_format fmt, const api_limits *lim,
                         const api_opt_answer *a, api_arena *arena) {
    size_t start_len = out->len;
    if (api_format_json(fmt)) { /* a bundle: its figure and table after the JSON */
        api_answer_start start = api_answer_begin(out);
        write_json(out, a);
        int status = api_answer_end(out, start, arena, "", "a figure of the optimum");
        if (status != 200 || fmt == API_FORMAT_JSON) {
            return status;
        }
        start_len = start.len;
    }
    const api_opt_spec *s = a->spec;
    api_optimize_view v = {.objective = sync_figure_name(s->objective),
                           .unit = sync_figure_unit(s->objective),
                           .value = a->figures[s->objective],
                           .before = a->before ? a->before[s->objective] : (double)NAN,
                           .n = s->n,
                           .m = s->m};
    for (size_t j = 0; j < s->n; j++) {
        v.var[j] =
            (api_optimize_row){.name = s->var[j].parameter,
                               .value = a->x[j],
                               .before = s->var[j].nominal,
                               .lower = s->var[j].lower,
                               .upper = s->var[j].upper,
                               .multiplier = a->has_kkt ? a->kkt.bound_multiplier[j] : (double)NAN,
                               .active = a->has_kkt && a->kkt.at_bound[j] != 0};
    }
    for (size_t i = 0; i < s->m; i++) {
        const api_opt_constraint *k = &s->con[i];
        v.con[i] = (api_optimize_row){.name = sync_figure_name(k->figure),
                                      .unit = sync_figure_unit(k->figure),
                                      .value = a->figures[k->figure],
                                      .before = a->before ? a->before[k->figure] : (double)NAN,
                                      .bound = k->bound,
                                      .at_most = k->sense == SYNC_OPT_AT_MOST,
                                      .multiplier = a->has_kkt ? a->kkt.multiplier[i] : (double)NAN,
                                      .active = a->has_kkt && a->kkt.active[i]};
    }
    return api_render_answer(api_render_optimize(out, fmt, lim, &v), out, start_len, lim,
                             "writing its answer");
}
