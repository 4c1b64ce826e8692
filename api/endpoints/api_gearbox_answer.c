/* api_gearbox_answer.c - a gearbox's answer: its speeds, counts, worst rows, warnings and rows. */
#include "api_endpoints.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define LOW_VISCOSITY 2.0 /* mm^2/s: below it DIN 51563's 0.8 loses accuracy (ASTM D341) */

static void name(api_buf *b, const char *s) {
    api_buf_string(b, s, strlen(s));
}

void api_gb_row_head(api_buf *b, const gb_job *job, const gb_row *r) {
    const api_gearbox *g = job->g;
    const sync_gb_speed *sp = &job->train->speeds[r->to];
    api_buf_puts(b, "{\"from\":");
    name(b, g->speed_name[r->from]);
    api_buf_puts(b, ",\"to\":");
    name(b, g->speed_name[r->to]);
    api_gearbox_view v = {.g = g, .train = job->train};
    api_buf_printf(b, ",\"kind\":\"%s\",\"skip\":%zu,\"synchronizer\":", api_gb_row_kind(&v, r),
                   sync_gearbox_skipped(job->train, r->from, r->to));
    name(b, g->sync_name[sp->synchronizer]);
    api_buf_puts(b, ",\"gear\":");
    name(b, g->gear_name[g->gb.synchronizers[sp->synchronizer].gear[sp->side]]);
    api_buf_puts(b, ",\"oil_temperature\":");
    if (r->temperature != SIZE_MAX) {
        api_buf_number(b, g->temperature[r->temperature]);
        api_buf_puts(b, ",\"viscosity\":");
        api_buf_number(b, job->viscosity[r->temperature]);
    } else {
        api_buf_puts(b, "null,\"viscosity\":null");
    }
    api_buf_puts(b, ",\"speed\":{");
    api_buf_member_number(b, "sleeve", r->kin.speed_sleeve, false);
    api_buf_member_number(b, "gear", r->kin.speed_gear, true);
    api_buf_member_number(b, "difference", r->kin.speed_gear - r->kin.speed_sleeve, true);
    api_buf_printf(b, "},\"synchronized\":\"%s\"", sp->gear_is_free ? "gear" : "sleeve");
    api_buf_member_number(b, "reflected_inertia", sp->inertia_free, true);
    api_buf_member_number(b, "drag_torque", api_gb_row_drag(r), true);
}

void api_gb_row_figures(api_buf *b, const gb_row *r) {
    for (int f = 0; f < GB_FIGURES; f++) {
        api_buf_printf(b, ",\"%s\":", api_gb_figure_name[f]);
        if (r->has[f]) {
            api_buf_number(b, r->value[f]);
        } else {
            api_buf_puts(b, "null");
        }
    }
    api_buf_puts(b, ",\"limit_share\":{");
    bool first = true;
    for (int f = 0; f < GB_FIGURES; f++) {
        if (r->has_share[f]) {
            api_buf_printf(b, "%s\"%s\":", first ? "" : ",", api_gb_figure_name[f]);
            api_buf_number(b, r->share[f]);
            first = false;
        }
    }
    api_buf_putc(b, '}');
}

static void speeds(api_buf *b, const gb_job *job) {
    const api_gearbox *g = job->g;
    size_t order[SYNC_GEARBOX_MAX_SPEEDS], n = sync_gearbox_forward_order(job->train, order);
    for (size_t s = 0; s < job->train->n_speeds; s++) { /* the reverse speeds after */
        if (!(job->train->speeds[s].ratio > 0.0)) {
            order[n++] = s;
        }
    }
    api_buf_puts(b, ",\"speeds\":[");
    for (size_t k = 0; k < n; k++) {
        const sync_gb_speed *sp = &job->train->speeds[order[k]];
        api_buf_puts(b, k ? ",{\"name\":" : "{\"name\":");
        name(b, g->speed_name[order[k]]);
        api_buf_member_number(b, "ratio", sp->ratio, true);
        api_buf_puts(b, ",\"synchronizer\":");
        name(b, g->sync_name[sp->synchronizer]);
        api_buf_puts(b, ",\"gear\":");
        name(b, g->gear_name[g->gb.synchronizers[sp->synchronizer].gear[sp->side]]);
        api_buf_printf(b, ",\"synchronized\":\"%s\"", sp->gear_is_free ? "gear" : "sleeve");
        api_buf_member_number(b, "reflected_inertia", sp->inertia_free, true);
        api_buf_member_number(b, "held_inertia", sp->inertia_held, true);
        api_buf_putc(b, '}');
    }
    api_buf_putc(b, ']');
}

static void oil(api_buf *b, const gb_job *job) {
    const api_gearbox *g = job->g;
    if (!g->has_oil) {
        return;
    }
    api_buf_puts(b, ",\"oil\":{");
    api_buf_member_number(b, "viscosity_40", g->nu40, false);
    api_buf_member_number(b, "viscosity_100", g->nu100, true);
    api_buf_puts(b, ",\"temperatures\":");
    api_buf_number_array(b, g->temperature, 1, g->n_temperatures);
    api_buf_puts(b, ",\"viscosity\":");
    api_buf_number_array(b, job->viscosity, 1, g->n_temperatures);
    api_buf_putc(b, '}');
}

/* The worst row of each figure among rows [0, n) whose synchronizer is sync (SIZE_MAX: any). */
static void worst(api_buf *b, const gb_job *job, size_t sync) {
    for (int f = 0; f < GB_FIGURES; f++) {
        size_t at = SIZE_MAX;
        for (size_t i = 0; i < job->n_rows; i++) {
            const gb_row *r = &job->rows[i];
            if (r->status != 200 || !r->has[f] ||
                (sync != SIZE_MAX && job->train->speeds[r->to].synchronizer != sync)) {
                continue;
            }
            double v = r->value[f], w = at == SIZE_MAX ? 0.0 : job->rows[at].value[f];
            if (at == SIZE_MAX || (f == GB_SAFETY ? v < w : v > w)) {
                at = i;
            }
        }
        api_buf_printf(b, "%s\"%s\":", f ? "," : "", api_gb_figure_name[f]);
        if (at == SIZE_MAX) {
            api_buf_puts(b, "null");
        } else {
            api_buf_printf(b, "{\"row\":%zu", at);
            api_buf_member_number(b, "value", job->rows[at].value[f], true);
            api_buf_putc(b, '}');
        }
    }
}

static void worst_rows(api_buf *b, const gb_job *job) {
    api_buf_puts(b, ",\"worst\":{\"overall\":{");
    worst(b, job, SIZE_MAX);
    api_buf_puts(b, "},\"by_synchronizer\":[");
    for (size_t y = 0; y < job->g->gb.n_synchronizers; y++) {
        api_buf_puts(b, y ? ",{\"synchronizer\":" : "{\"synchronizer\":");
        name(b, job->g->sync_name[y]);
        api_buf_putc(b, ',');
        worst(b, job, y);
        api_buf_putc(b, '}');
    }
    api_buf_puts(b, "]}");
}

/* Which rows a warning is about. */
typedef enum { W_OVER, W_REFUSED, W_BUDGET, W_EARLY, W_CLAMPED, W_VISCOSITY, W_KINDS } warning;

static bool row_has(const gb_job *job, const gb_row *r, warning w) {
    switch (w) {
        case W_OVER:
            for (int f = 0; f < GB_FIGURES; f++) {
                if (r->status == 200 && r->has_share[f] && r->share[f] > 1.0) {
                    return true;
                }
            }
            return false;
        case W_REFUSED:
            return r->status == 422;
        case W_BUDGET:
            return r->status == GB_SKIPPED;
        case W_EARLY:
            return r->blocker_early;
        case W_CLAMPED:
            return r->drag_clamped;
        default:
            return r->temperature != SIZE_MAX && job->viscosity[r->temperature] < LOW_VISCOSITY;
    }
}

static void warning_message(api_buf *m, const gb_job *job, warning w, size_t count) {
    switch (w) {
        case W_OVER:
            api_buf_printf(m, "%zu of %zu rows exceed a designer's limit:", count, job->n_rows);
            for (int f = 0; f < GB_FIGURES; f++) {
                size_t n = 0;
                for (size_t i = 0; i < job->n_rows; i++) {
                    const gb_row *r = &job->rows[i];
                    n += r->status == 200 && r->has_share[f] && r->share[f] > 1.0;
                }
                if (n > 0) {
                    api_buf_printf(m, " %s in %zu;", api_gb_figure_name[f], n);
                }
            }
            api_buf_puts(m, " each row's limit_share says by how much (above 1)");
            return;
        case W_REFUSED:
            api_buf_printf(m,
                           "%zu rows have no plan: /v1/plan refuses their request (no "
                           "synchronization within the horizon, or out of range); each row's "
                           "error is that problem document",
                           count);
            return;
        case W_BUDGET:
            api_buf_printf(m,
                           "%zu rows were not solved: the request's time budget (%g s) ran out "
                           "first; ask for fewer shifts or temperatures",
                           count, job->lim->max_request_seconds);
            return;
        case W_EARLY:
            api_buf_printf(m,
                           "%zu rows have a blocking safety below 1: the sleeve would pass the "
                           "ring before synchronization (a clash)",
                           count);
            return;
        case W_CLAMPED:
            api_buf_printf(m,
                           "%zu rows read a drag table outside its temperatures or speeds, where "
                           "it holds its edge values",
                           count);
            return;
        default:
            api_buf_printf(m,
                           "%zu rows are at an oil temperature where the viscosity is below 2 "
                           "mm^2/s, where DIN 51563's constant 0.8 loses accuracy",
                           count);
            return;
    }
}

static void warnings(api_buf *b, const gb_job *job) {
    static const char *const codes[W_KINDS] = {"over_limit",         "not_synchronized",
                                               "time_budget",        "blocker_indexes_early",
                                               "drag_table_clamped", "viscosity_low"};
    api_buf_puts(b, ",\"warnings\":[");
    bool first = true;
    for (int w = 0; w < W_KINDS; w++) {
        size_t count = 0;
        for (size_t i = 0; i < job->n_rows; i++) {
            count += row_has(job, &job->rows[i], (warning)w);
        }
        if (count == 0) {
            continue;
        }
        api_buf m;
        api_buf_init(&m);
        warning_message(&m, job, (warning)w, count);
        api_buf_printf(b, "%s{\"code\":\"%s\",\"message\":", first ? "" : ",", codes[w]);
        name(b, m.data ? m.data : "");
        b->failed |= m.failed;
        api_buf_free(&m);
        api_buf_puts(b, ",\"rows\":[");
        for (size_t i = 0, k = 0; i < job->n_rows; i++) {
            if (row_has(job, &job->rows[i], (warning)w)) {
                api_buf_printf(b, k++ ? ",%zu" : "%zu", i);
            }
        }
        api_buf_puts(b, "]}");
        first = false;
    }
    api_buf_putc(b, ']');
}

static void counts(api_buf *b, const gb_job *job) {
    size_t ok = 0, refused = 0, skipped = 0, over = 0;
    for (size_t i = 0; i < job->n_rows; i++) {
        const gb_row *r = &job->rows[i];
        ok += r->status == 200;
        refused += r->status == 422;
        skipped += r->status == GB_SKIPPED;
        over += row_has(job, r, W_OVER);
    }
    api_buf_printf(b,
                   ",\"counts\":{\"rows\":%zu,\"ok\":%zu,\"not_synchronized\":%zu,"
                   "\"time_budget\":%zu,\"over_limit\":%zu}",
                   job->n_rows, ok, refused, skipped, over);
}

/* Whether every number the CSV and SVG of the rows print is finite, as a 200 promises (the JSON
 * has api_answer_end for that). */
static bool rows_finite(const gb_job *job) {
    for (size_t i = 0; i < job->n_rows; i++) {
        const gb_row *r = &job->rows[i];
        const sync_gb_speed *sp = &job->train->speeds[r->to];
        bool ok = isfinite(r->kin.speed_sleeve) && isfinite(r->kin.speed_gear) &&
                  isfinite(r->kin.speed_gear - r->kin.speed_sleeve) && isfinite(sp->inertia_free) &&
                  isfinite(r->drag) &&
                  (r->temperature == SIZE_MAX || isfinite(job->viscosity[r->temperature]));
        for (int f = 0; f < GB_FIGURES; f++) {
            ok = ok && (!r->has[f] || isfinite(r->value[f]));
        }
        if (!ok) {
            return false;
        }
    }
    return true;
}

/* A row the time budget left unsolved: its head, no figures, the budget's problem. */
static void skipped_row(const gb_job *job, gb_row *r, size_t solved) {
    api_gb_row_head(&r->json, job, r);
    api_buf_puts(&r->json, ",\"status\":422");
    api_gb_row_figures(&r->json, r);
    api_buf_puts(&r->json, ",\"warnings\":[],\"error\":");
    api_problem_budget(&r->json, job->lim, solved, job->n_rows, "rows");
    api_buf_putc(&r->json, '}');
}

int api_gearbox_answer(gb_job *job, api_format fmt, api_buf *out) {
    size_t solved = 0;
    for (size_t i = 0; i < job->n_rows; i++) {
        if (job->rows[i].status == 503) {
            return 503;
        }
        solved += job->rows[i].status != GB_SKIPPED;
    }
    if (fmt != API_FORMAT_JSON && !rows_finite(job)) {
        api_problem_range(out, job->arena, "", "a figure of the matrix");
        return 422;
    }
    if (fmt != API_FORMAT_JSON) { /* CSV or SVG, from the rows themselves */
        api_gearbox_view v = {.g = job->g,
                              .train = job->train,
                              .viscosity = job->viscosity,
                              .rows = job->rows,
                              .n_rows = job->n_rows};
        size_t start = out->len;
        return api_render_answer(api_render_gearbox(out, fmt, job->lim, &v), out, start, job->lim,
                                 "writing its answer");
    }
    for (size_t i = 0; i < job->n_rows; i++) {
        if (job->rows[i].status == GB_SKIPPED) {
            skipped_row(job, &job->rows[i], solved);
        }
    }
    api_answer_start start = api_answer_begin(out);
    api_buf_puts(out, "{\"output_speed\":");
    api_buf_number(out, job->g->omega_out);
    speeds(out, job);
    oil(out, job);
    counts(out, job);
    worst_rows(out, job);
    warnings(out, job);
    api_buf_puts(out, ",\"rows\":[");
    size_t bytes = 0;
    for (size_t i = 0; i < job->n_rows; i++) {
        bytes += job->rows[i].json.len + 1;
    }
    api_buf_reserve(out, bytes + 4);
    for (size_t i = 0; i < job->n_rows; i++) {
        if (i) {
            api_buf_putc(out, ',');
        }
        api_buf_put(out, job->rows[i].json.data, job->rows[i].json.len);
        out->nonfinite += job->rows[i].json.nonfinite;
        if (job->rows[i].json.failed) {
            return 503;
        }
    }
    api_buf_puts(out, "]}");
    return out->failed ? 503 : api_answer_end(out, start, job->arena, "", "a figure of the matrix");
}
