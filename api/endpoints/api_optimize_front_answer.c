/* api_optimize_front_answer.c - a Pareto front's answer: its points, ends, counts and warnings. */
#include "api_optimize_front.h"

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

static void string_member(api_buf *out, const char *k, const char *v, bool comma) {
    api_buf_printf(out, "%s\"%s\":", comma ? "," : "", k);
    api_buf_string(out, v, strlen(v));
}

/* Bit i: constraint i within SYNC_OPT_ACTIVE_RTOL of its bound at fx; bit m: the level. */
static uint32_t active_of(const api_opt_spec *s, const double *fx, size_t second, double level) {
    uint32_t bits = 0;
    for (size_t i = 0; i <= s->m; i++) {
        bool at_most = i == s->m || s->con[i].sense == SYNC_OPT_AT_MOST;
        double bound = i == s->m ? level : s->con[i].bound;
        double v = fx[i == s->m ? second : (size_t)s->con[i].figure];
        double slack = (at_most ? bound - v : v - bound) / (bound != 0.0 ? fabs(bound) : 1.0);
        if (isfinite(level) || i < s->m) {
            bits |= (uint32_t)(slack <= SYNC_OPT_ACTIVE_RTOL) << i;
        }
    }
    return bits;
}

static void numbers(api_buf *out, const double *v, size_t n) {
    api_buf_putc(out, '[');
    for (size_t k = 0; k < n; k++) {
        if (k) {
            api_buf_putc(out, ',');
        }
        number_or_null(out, v[k]);
    }
    api_buf_putc(out, ']');
}

/* "objectives":[f1,f2],"variables":[...],"feasible":..,"violation":..,"active":[pointers] */
static void point_members(api_buf *out, const api_opt_spec *s, const api_opt_front_result *res,
                          const sync_opt_run *r, uint32_t active) {
    double two[2] = {r->figures[res->first], r->figures[res->second]};
    api_buf_puts(out, "\"objectives\":");
    numbers(out, two, 2);
    api_buf_puts(out, ",\"variables\":");
    numbers(out, r->x, s->n);
    api_buf_printf(out, ",\"feasible\":%s,\"violation\":", r->feasible ? "true" : "false");
    api_buf_number(out, r->violation);
    api_buf_puts(out, ",\"active\":[");
    bool first = true;
    for (size_t i = 0; i < s->m; i++) {
        if (active & (1u << i)) {
            api_buf_puts(out, first ? "" : ",");
            api_buf_string(out, s->con[i].given_at, strlen(s->con[i].given_at));
            first = false;
        }
    }
    api_buf_putc(out, ']');
}

/* The answer's warnings, "code: message\n" each. */
static void warning_lines(api_buf *w, const api_opt_spec *s, const api_opt_front_result *res) {
    if (res->runs_made < res->runs) {
        api_buf_printf(w,
                       "front_incomplete: the time budget ended the runs (%zu of %zu made): the "
                       "front may lack points and its ends may not be the optima\n",
                       res->runs_made, res->runs);
    }
    if (!res->feasible) {
        api_buf_puts(w, "no_feasible_design: no design found meets every constraint: the points "
                        "are the least violating ones\n");
    }
    if (res->n_front == 1 && res->runs_made == res->runs) {
        api_buf_printf(w,
                       "objectives_agree: one design is best in both %s and %s within the "
                       "bounds: the front is a single point\n",
                       sync_figure_name((sync_figure)res->first),
                       sync_figure_name((sync_figure)res->second));
    }
    (void)s;
}

static void write_warnings(api_buf *out, const char *lines) {
    api_buf_puts(out, ",\"warnings\":[");
    for (const char *p = lines; *p;) {
        const char *colon = strchr(p, ':'), *nl = strchr(p, '\n');
        api_buf_puts(out, p == lines ? "{\"code\":" : ",{\"code\":");
        api_buf_string(out, p, (size_t)(colon - p));
        api_buf_puts(out, ",\"message\":");
        api_buf_string(out, colon + 2, (size_t)(nl - colon - 2));
        api_buf_putc(out, '}');
        p = nl + 1;
    }
    api_buf_putc(out, ']');
}

static void write_json(api_buf *out, const api_opt_spec *s, const api_opt_front_result *res,
                       const char *warnings) {
    const char *name[2] = {sync_figure_name((sync_figure)res->first),
                           sync_figure_name((sync_figure)res->second)};
    api_buf_puts(out, "{\"objective\":{\"minimize\":[");
    for (int o = 0; o < 2; o++) {
        api_buf_puts(out, o ? "," : "");
        api_buf_string(out, name[o], strlen(name[o]));
    }
    api_buf_puts(out, "],\"units\":[");
    for (int o = 0; o < 2; o++) {
        const char *u = sync_figure_unit(o ? (sync_figure)res->second : (sync_figure)res->first);
        api_buf_puts(out, o ? "," : "");
        api_buf_string(out, u, strlen(u));
    }
    api_buf_putc(out, ']');
    if (s->has_target) {
        api_buf_puts(out, ",\"target\":{");
        api_buf_member_number(out, "t_s", s->target, false);
        api_buf_putc(out, '}');
    }
    api_buf_printf(out, ",\"points\":%zu},\"front\":[", res->points);
    for (size_t k = 0; k < res->n_front; k++) {
        const sync_opt_run *r = res->front[k];
        double level = res->front_level[k];
        uint32_t act = active_of(s, r->figures, res->second, level);
        api_buf_puts(out, k ? ",{" : "{");
        point_members(out, s, res, r, act);
        api_buf_puts(out, ",\"level\":");
        number_or_null(out, level);
        api_buf_printf(out, ",\"level_active\":%s}", act & (1u << s->m) ? "true" : "false");
    }
    api_buf_printf(out,
                   "],\"count\":%zu,\"removed\":{\"dominated\":%zu,\"infeasible\":%zu,"
                   "\"not_solved\":%zu},\"ends\":[",
                   res->n_front, res->dominated, res->infeasible, res->not_solved);
    for (int o = 0; o < 2; o++) {
        const sync_opt_run *r = &res->end_point[o];
        api_buf_puts(out, o ? ",{" : "{");
        string_member(out, "minimize", name[o], false);
        api_buf_putc(out, ',');
        point_members(out, s, res, r, active_of(s, r->figures, res->second, (double)NAN));
        api_buf_printf(out, ",\"run\":%zu}", res->end[o]);
    }
    api_buf_puts(out, "],\"before\":");
    if (res->has_before) {
        double two[2] = {res->before[res->first], res->before[res->second]};
        api_buf_puts(out, "{\"objectives\":");
        numbers(out, two, 2);
        api_buf_puts(out, ",\"variables\":[");
        for (size_t j = 0; j < s->n; j++) {
            api_buf_puts(out, j ? "," : "");
            api_buf_number(out, s->var[j].nominal);
        }
        api_buf_puts(out, "]}");
    } else {
        api_buf_puts(out, "null");
    }
    api_buf_puts(out, ",\"variables\":[");
    for (size_t j = 0; j < s->n; j++) {
        const api_opt_variable *v = &s->var[j];
        api_buf_puts(out, j ? ",{" : "{");
        string_member(out, "parameter", v->parameter, false);
        api_buf_member_number(out, "min", v->lower, true);
        api_buf_member_number(out, "max", v->upper, true);
        api_buf_printf(out, ",\"integer\":%s}", v->integer ? "true" : "false");
    }
    api_buf_puts(out, "],\"constraints\":[");
    for (size_t i = 0; i < s->m; i++) {
        const api_opt_constraint *k = &s->con[i];
        api_buf_puts(out, i ? ",{" : "{");
        string_member(out, "figure", sync_figure_name(k->figure), false);
        string_member(out, "unit", sync_figure_unit(k->figure), true);
        string_member(out, "given_at", k->given_at, true);
        api_buf_member_number(out, k->sense == SYNC_OPT_AT_MOST ? "max" : "min", k->bound, true);
        api_buf_putc(out, '}');
    }
    size_t evals = res->polish_evaluations;
    for (size_t k = 0; k < 2 * res->combos * res->starts; k++) {
        evals += res->end_done[k] ? res->ends[k].evaluations : 0;
    }
    for (size_t c = 0; c < res->combos; c++) {
        for (size_t k = 0; k < res->chain_made[c]; k++) {
            evals += res->chain[c * res->points + k].evaluations;
        }
    }
    static const char *const methods[] = {"slsqp", "mma", "cobyla"};
    api_buf_printf(out,
                   "],\"feasible\":%s,\"complete\":%s,\"method\":\"%s\",\"seed\":%llu,"
                   "\"starts\":%zu,\"combinations\":%zu,\"runs\":%zu,\"runs_made\":%zu,"
                   "\"evaluations\":%zu",
                   res->feasible ? "true" : "false", res->runs_made == res->runs ? "true" : "false",
                   methods[s->method], (unsigned long long)s->seed, res->starts, res->combos,
                   res->runs, res->runs_made, evals);
    write_warnings(out, warnings);
    api_buf_putc(out, '}');
}

static void view_of(const api_opt_spec *s, const api_opt_front_result *res, const char *warnings,
                    api_front_view *v) {
    memset(v, 0, sizeof *v);
    v->name[0] = sync_figure_name((sync_figure)res->first);
    v->name[1] = sync_figure_name((sync_figure)res->second);
    v->unit[0] = sync_figure_unit((sync_figure)res->first);
    v->unit[1] = sync_figure_unit((sync_figure)res->second);
    v->n = res->n_front;
    v->n_var = s->n;
    v->m = s->m;
    for (size_t j = 0; j < s->n; j++) {
        v->var[j] = s->var[j].parameter;
    }
    for (size_t i = 0; i < s->m; i++) {
        v->con[i] = s->con[i].given_at;
    }
    for (size_t k = 0; k < res->n_front; k++) {
        const sync_opt_run *r = res->front[k];
        v->f[k][0] = r->figures[res->first];
        v->f[k][1] = r->figures[res->second];
        v->level[k] = res->front_level[k];
        v->feasible[k] = r->feasible;
        memcpy(v->x[k], r->x, s->n * sizeof r->x[0]);
        v->active[k] = active_of(s, r->figures, res->second, v->level[k]);
    }
    for (int o = 0; o < 2; o++) {
        v->end[o][0] = res->end_point[o].figures[res->first];
        v->end[o][1] = res->end_point[o].figures[res->second];
    }
    v->has_before = res->has_before;
    v->before[0] = res->before[res->first];
    v->before[1] = res->before[res->second];
    v->warnings = warnings;
}

int api_opt_front_answer(api_buf *out, api_format fmt, const api_limits *lim,
                         const api_opt_spec *spec, const api_opt_front_result *res,
                         const cJSON *root, api_arena *arena) {
    (void)root;
    api_buf w;
    api_buf_init(&w);
    warning_lines(&w, spec, res);
    const char *lines = w.len > 0 ? w.data : "";
    if (w.failed) {
        api_buf_free(&w);
        return 503;
    }
    size_t start_len = out->len;
    int status = 200;
    if (api_format_json(fmt)) { /* a bundle: its figure and table after the JSON */
        api_answer_start start = api_answer_begin(out);
        write_json(out, spec, res, lines);
        status = api_answer_end(out, start, arena, "", "a Pareto front");
        start_len = start.len;
    }
    if (status == 200 && fmt != API_FORMAT_JSON) {
        api_front_view *v = api_arena_alloc(arena, sizeof *v);
        if (v == NULL) {
            status = 503;
        } else {
            view_of(spec, res, lines, v);
            status = api_render_answer(api_render_front(out, fmt, lim, v), out, start_len, lim,
                                       "writing its answer");
        }
    }
    api_buf_free(&w);
    return status;
}
