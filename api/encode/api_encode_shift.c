/* api_encode_shift.c - a solved shift as the JSON /v1/shift answers: phases, peaks, trajectory. */
#include "api_encode.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void number_or_null(api_buf *b, const char *k, double v, bool has, bool comma) {
    if (has) {
        api_buf_member_number(b, k, v, comma);
    } else {
        api_buf_printf(b, "%s\"%s\":null", comma ? "," : "", k);
    }
}

static const char *outcome_name(sync_shift_outcome o) {
    return o == SYNC_SHIFT_ENGAGED ? "engaged" : o == SYNC_SHIFT_CLASH ? "clash" : "not_engaged";
}

static const char *impact_name(sync_impact_kind k) {
    static const char *const names[] = {"ring_stop", "blocker", "chamfer", "dog", "engagement"};
    return (unsigned)k < 5 ? names[k] : "";
}

static void phases(api_buf *b, const sync_shift_result *r) {
    api_buf_puts(b, ",\"phases\":[");
    bool first = true;
    for (int p = 0; p < SYNC_PHASES; p++) {
        const sync_shift_phase_result *q = &r->phase[p];
        if (!q->reached) {
            continue;
        }
        api_buf_printf(b, "%s{\"phase\":%d,\"name\":\"%s\"", first ? "" : ",", p + 1,
                       sync_shift_phase_name((sync_shift_phase)p));
        first = false;
        api_buf_member_number(b, "start", q->t0, true);
        api_buf_member_number(b, "end", q->t1, true);
        api_buf_member_number(b, "x_start", q->x0, true);
        api_buf_member_number(b, "x_end", q->x1, true);
        api_buf_member_number(b, "speed_start", q->v0, true);
        api_buf_member_number(b, "speed_end", q->v1, true);
        api_buf_member_number(b, "peak_force", q->peak, true);
        api_buf_member_number(b, "peak_time", q->peak_time, true);
        api_buf_member_number(b, "peak_x", q->peak_x, true);
        api_buf_putc(b, '}');
    }
    api_buf_putc(b, ']');
}

/* Phase 3 as /v1/plan answers it for the system it starts with (no trajectory, no gradient). */
static void synchronization(api_buf *b, const api_request *req, const sync_shift_result *r) {
    api_buf_puts(b, ",\"synchronization\":");
    if (!r->has_plan) {
        api_buf_puts(b, "null");
        return;
    }
    api_buf_putc(b, '{');
    api_buf_member_number(b, "start", r->phase[SYNC_PHASE_BLOCKING].t0, false);
    api_buf_puts(b, ",\"speed\":{");
    api_buf_member_number(b, "omega", r->plan_sys.omega, false);
    api_buf_member_number(b, "ring_ratio", r->plan_sys.ring_ratio, true);
    api_buf_member_number(b, "gear_step", r->plan_sys.gear_step, true);
    api_buf_puts(b, "},\"plan\":");
    api_request plan_req = *req;
    plan_req.sys = r->plan_sys;
    plan_req.samples = 0;
    plan_req.gradient = false;
    api_encode_plan(b, &plan_req, &r->plan, &r->design);
    api_buf_putc(b, '}');
}

static void trajectory(api_buf *b, const sync_shift_trace *tr) {
    size_t n = tr->n;
    api_buf_puts(b, ",\"trajectory\":{\"t\":");
    api_buf_number_array(b, tr->t, 1, n);
    api_buf_puts(b, ",\"phase\":[");
    for (size_t i = 0; i < n; i++) {
        api_buf_printf(b, "%s%d", i ? "," : "", tr->phase[i] + 1);
    }
    const struct {
        const char *key;
        const double *column;
    } cols[9] = {{"],\"x\":", tr->x},
                 {",\"v\":", tr->v},
                 {",\"force\":{\"sleeve\":", tr->force},
                 {",\"lever\":", tr->lever},
                 {",\"contact\":", tr->contact},
                 {"},\"speed\":{\"sleeve\":", tr->w_sleeve},
                 {",\"ring\":", tr->w_ring},
                 {",\"gear\":", tr->w_gear},
                 {"},\"ring_angle\":", tr->ring_angle}};
    for (int k = 0; k < 9; k++) {
        api_buf_puts(b, cols[k].key);
        api_buf_number_array(b, cols[k].column, 1, n);
    }
    api_buf_putc(b, '}');
}

static void distribution(api_buf *b, const api_bump_distribution *d) {
    size_t n = d->n, counts[6] = {0}, solved = 0;
    double *peaks = malloc((n ? n : 1) * 2 * sizeof *peaks);
    if (peaks == NULL) {
        b->failed = true;
        return;
    }
    double *impulses = peaks + n;
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        counts[d->state[i]]++;
        if (d->state[i] == API_BUMP_CONTACT || d->state[i] == API_BUMP_STALL) {
            peaks[m] = d->peak[i];
            impulses[m++] = d->impulse[i];
        }
        solved += d->state[i] <= API_BUMP_NOT_REACHED;
    }
    double reached =
        (double)(counts[API_BUMP_NONE] + counts[API_BUMP_CONTACT] + counts[API_BUMP_STALL]);
    api_buf_printf(b, ",\"second_bump_distribution\":{\"samples\":%zu,\"solved\":%zu", n, solved);
    api_buf_puts(b, ",\"bump_probability\":");
    if (reached > 0) {
        api_buf_number(b, (double)(counts[API_BUMP_CONTACT] + counts[API_BUMP_STALL]) / reached);
        api_buf_puts(b, ",\"stall_probability\":");
        api_buf_number(b, (double)counts[API_BUMP_STALL] / reached);
    } else {
        api_buf_puts(b, "null,\"stall_probability\":null");
    }
    api_buf_printf(b,
                   ",\"counts\":{\"no_contact\":%zu,\"contact\":%zu,\"stall\":%zu,"
                   "\"not_reached\":%zu,\"failed\":%zu,\"time_budget\":%zu}",
                   counts[API_BUMP_NONE], counts[API_BUMP_CONTACT] + counts[API_BUMP_STALL],
                   counts[API_BUMP_STALL], counts[API_BUMP_NOT_REACHED], counts[API_BUMP_FAILED],
                   counts[API_BUMP_TIME_BUDGET]);
    api_buf_member_number(b, "worst_position", d->position[d->worst], true);
    api_encode_summary(b, "peak", peaks, m);
    api_encode_summary(b, "impulse", impulses, m);
    api_buf_puts(b, ",\"positions\":{\"position\":");
    api_buf_number_array(b, d->position, 1, n);
    api_buf_puts(b, ",\"peak\":[");
    static const char *const states[] = {"no_contact",  "contact", "stall",
                                         "not_reached", "failed",  "time_budget"};
    for (size_t i = 0; i < n; i++) {
        if (i) {
            api_buf_putc(b, ',');
        }
        if (d->state[i] <= API_BUMP_STALL) {
            api_buf_number(b, d->peak[i]);
        } else {
            api_buf_puts(b, "null");
        }
    }
    api_buf_puts(b, "],\"state\":[");
    for (size_t i = 0; i < n; i++) {
        api_buf_printf(b, "%s\"%s\"", i ? "," : "", states[d->state[i]]);
    }
    api_buf_puts(b, "]}}");
    free(peaks);
}

void api_shift_warnings(api_buf *b, bool *first_, const api_request *req,
                        const sync_shift_result *r) {
    bool first = *first_;
    api_buf m;
    api_buf_init(&m);
    if (r->warnings & SYNC_SHIFT_WARN_CLASH) {
        if (r->clash_cause == SYNC_CLASH_SAFETY) {
            api_buf_puts(&m, "the ring indexed early: the blocking safety M_F/T_i is ");
            api_buf_message_number(&m, r->blocking_safety);
            api_buf_puts(&m, " < 1, so the chamfer turns the ring out of its blocking position "
                             "before synchronization and the sleeve would pass onto a gear ");
        } else {
            api_buf_puts(&m, "the ring was not at its index position when the sleeve reached its "
                             "chamfer, so nothing blocked the sleeve from a gear ");
        }
        const sync_shift_phase_result *q = &r->phase[SYNC_PHASE_PRESYNC];
        (void)q;
        api_buf_puts(&m, "still turning at a different speed (a clash); the shift is not "
                         "followed further");
        api_buf_warning(b, &first, "clash", m.data ? m.data : "");
    }
    if (r->warnings & SYNC_SHIFT_WARN_BUMP_HIGH) {
        m.len = 0;
        api_buf_puts(&m, "the second bump's peak, ");
        api_buf_message_number(&m, r->bump_peak);
        api_buf_puts(&m, " N, is above bump_share ");
        api_buf_message_number(&m, req->shift->spec.bump_share);
        api_buf_puts(&m, " of the sync force peak, ");
        api_buf_message_number(&m, r->sync_peak);
        api_buf_puts(&m, " N: the driver feels it; a larger dog chamfer angle, less gear "
                         "inertia or drag, or a position that misses the chamfers lower it");
        api_buf_warning(b, &first, "second_bump_high", m.data ? m.data : "");
    }
    if (r->warnings & SYNC_SHIFT_WARN_STALL) {
        api_buf_warning(b, &first, "tooth_on_tooth_stall",
                        "the sleeve came to rest on a dog tooth's chamfer: the force could not "
                        "turn the gear against its load there (tooth on tooth)");
    }
    if (r->warnings & SYNC_SHIFT_WARN_SELF_LOCKING) {
        api_buf_warning(b, &first, "chamfer_self_locking",
                        "the blocker's chamfer is self-locking (1 - mu_b tan(beta) <= 0): after "
                        "synchronization the sleeve cannot turn the ring back and pass it");
    }
    if (r->warnings & SYNC_SHIFT_WARN_NOT_ENGAGED) {
        m.len = 0;
        if (r->outcome == SYNC_SHIFT_CLASH) {
            api_buf_puts(&m, "the shift stops at the clash, before the end of travel");
        } else {
            api_buf_puts(&m, "the sleeve did not reach the end of travel within the horizon (");
            api_buf_message_number(&m, req->opt.horizon);
            api_buf_puts(&m, " s)");
        }
        api_buf_warning(b, &first, "not_engaged", m.data ? m.data : "");
    }
    if (r->warnings & SYNC_SHIFT_WARN_PRESYNCED) {
        api_buf_warning(b, &first, "presynchronized",
                        "presynchronization alone brought the gear to the sleeve's speed: phase "
                        "3 takes no time");
    }
    if (r->warnings & SYNC_SHIFT_WARN_IMPACTS_OMITTED) {
        api_buf_warning(b, &first, "impacts_omitted",
                        "more impacts than the 16 listed in impacts happened");
    }
    if (m.failed) {
        b->failed = true;
    }
    api_buf_free(&m);
    *first_ = first;
}

static void warnings(api_buf *b, const api_request *req, const sync_shift_result *r) {
    bool first = true;
    api_buf_puts(b, ",\"warnings\":[");
    api_shift_warnings(b, &first, req, r);
    api_buf_putc(b, ']');
}

void api_encode_shift(api_buf *b, const api_request *req, const sync_shift_result *r,
                      const sync_shift_trace *tr, const api_bump_distribution *dist) {
    api_buf_printf(b, "{\"outcome\":\"%s\"", outcome_name(r->outcome));
    api_buf_member_number(b, "shift_time", r->shift_time, true);
    api_buf_puts(b, ",\"sync_force_peak\":{");
    bool synced = r->has_plan;
    number_or_null(b, "force", r->sync_peak, synced, false);
    number_or_null(b, "time", r->sync_peak_time, synced, true);
    api_buf_puts(b, "},\"second_bump\":");
    if (r->phase[SYNC_PHASE_SECOND_BUMP].reached) {
        api_buf_puts(b, "{");
        api_buf_member_number(b, "peak", r->bump_peak, false);
        api_buf_member_number(b, "time", r->bump_peak_time, true);
        api_buf_printf(b, ",\"contact\":%s", r->bump_contact ? "true" : "false");
        api_buf_member_number(b, "impulse", r->bump_impulse, true);
        api_buf_member_number(b, "position", r->position, true);
        api_buf_member_number(b, "speed_difference", r->dog_speed_difference, true);
        number_or_null(b, "share", r->bump_peak / r->sync_peak, synced && r->sync_peak > 0, true);
        api_buf_putc(b, '}');
    } else {
        api_buf_puts(b, "null");
    }
    phases(b, r);
    api_buf_puts(b, ",\"presynchronization\":{");
    number_or_null(b, "index_time", r->index_time, r->index_time >= 0, false);
    number_or_null(b, "grip_time", r->grip_time, r->grip_time >= 0, true);
    if (req->shift->spec.film == SYNC_FILM_SQUEEZE) {
        api_buf_member_number(b, "film_impulse", r->film_impulse, true);
    }
    api_buf_puts(b, "},\"blocking\":{");
    number_or_null(b, "safety", r->blocking_safety, r->has_safety, false);
    api_buf_puts(b, ",\"clash\":");
    if (r->outcome == SYNC_SHIFT_CLASH) {
        const sync_shift_phase_result *q = r->phase[SYNC_PHASE_BLOCKING].reached
                                               ? &r->phase[SYNC_PHASE_BLOCKING]
                                               : &r->phase[SYNC_PHASE_PRESYNC];
        api_buf_printf(b, "{\"cause\":\"%s\"",
                       r->clash_cause == SYNC_CLASH_SAFETY ? "blocking_safety" : "not_indexed");
        api_buf_member_number(b, "time", q->t1, true);
        api_buf_member_number(b, "x", q->x1, true);
        api_buf_putc(b, '}');
    } else {
        api_buf_puts(b, "null");
    }
    api_buf_putc(b, '}');
    synchronization(b, req, r);
    api_buf_puts(b, ",\"impacts\":[");
    for (size_t i = 0; i < r->n_impacts; i++) {
        const sync_impact *im = &r->impacts[i];
        api_buf_printf(b, "%s{\"kind\":\"%s\",\"phase\":%d", i ? "," : "", impact_name(im->kind),
                       (int)im->phase + 1);
        api_buf_member_number(b, "time", im->t, true);
        api_buf_member_number(b, "x", im->x, true);
        api_buf_member_number(b, "impulse", im->impulse, true);
        api_buf_putc(b, '}');
    }
    api_buf_putc(b, ']');
    api_buf_member_number(b, "final_speed", r->final_speed, true);
    if (tr != NULL && tr->n > 0) {
        trajectory(b, tr);
    }
    if (dist != NULL) {
        distribution(b, dist);
    }
    api_buf_printf(b, ",\"work\":{\"steps\":%zu,\"events\":%zu}", r->steps, r->events);
    warnings(b, req, r);
    api_buf_putc(b, '}');
}
