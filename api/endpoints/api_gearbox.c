/* api_gearbox.c - POST /v1/gearbox: every shift of a gear train at every oil temperature. */
#include "api_endpoints.h"

#include <math.h>
#include <stdalign.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/*
 * Each row (a shift at an oil temperature) is solved by building the /v1/plan request a user
 * would send for it and answering it with api_plan_node, the plan endpoint itself; the row's
 * figures are read from that answer. So a row is /v1/plan's answer to its request, by
 * construction, and `"requests": true` shows the request.
 */

/* The JSON Pointer in a plan answer of each figure, and of the design limit it is judged by. */
static const char *const figure_at[GB_FIGURES][2] = {
    {"/t_s", NULL},
    {"/actuation/thermal/friction_work", NULL},
    {"/actuation/thermal/energy_per_area", "/limits/energy_per_area"},
    {"/actuation/thermal/power_per_area_peak", "/limits/power_per_area"},
    {"/actuation/thermal/pressure/max", "/limits/pressure"},
    {"/actuation/blocking/safety_min", NULL}};

static double number_at(const cJSON *root, const char *pointer, bool *found) {
    const char *why;
    const cJSON *n = api_pointer_resolve(root, pointer, &why);
    *found = cJSON_IsNumber(n);
    return *found ? n->valuedouble : (double)NAN;
}

/* The plan request of a row: what a user would send to /v1/plan for this shift (see README). */
static cJSON *plan_request(const gb_job *job, const gb_row *r) {
    const api_gearbox *g = job->g;
    const sync_gb_speed *sp = &job->train->speeds[r->to];
    double w_free = r->kin.speed_free, w_held = r->kin.speed_held;
    double slip = fabs(w_held - w_free), omega = fmin(fabs(w_free), fabs(w_held));
    /* the drag works against the free member's motion towards the held speed: a load on the
     * sleeve body of the paper's model where it slows synchronization, an aid where it helps */
    double vehicle = (w_held > w_free ? 1.0 : -1.0) * r->drag + 0.0;
    cJSON *req = cJSON_CreateObject();
    cJSON *inertia = cJSON_AddObjectToObject(req, "inertia");
    cJSON *speed = cJSON_AddObjectToObject(req, "speed");
    cJSON *loads = cJSON_AddObjectToObject(req, "loads");
    cJSON *act = cJSON_CreateObjectReference(g->actuation[r->to]->child);
    bool ok = req && inertia && speed && loads && act &&
              cJSON_AddNumberToObject(inertia, "sleeve", sp->inertia_free) &&
              cJSON_AddNumberToObject(inertia, "ring", g->ring_inertia[r->to]) &&
              cJSON_AddNumberToObject(inertia, "gear", sp->inertia_held) &&
              cJSON_AddNumberToObject(speed, "omega", omega) &&
              cJSON_AddNumberToObject(speed, "ring_ratio", 1.0) &&
              cJSON_AddNumberToObject(speed, "gear_step", 1.0 + slip / omega) &&
              cJSON_AddNumberToObject(loads, "vehicle", vehicle) &&
              cJSON_AddNumberToObject(loads, "drag", 0.0) &&
              cJSON_AddItemToObject(req, "actuation", act) && (act = NULL, true) &&
              cJSON_AddNumberToObject(req, "samples", 0.0) &&
              (!g->has_horizon || cJSON_AddNumberToObject(req, "horizon", g->horizon));
    if (!ok) {
        cJSON_Delete(act);
        cJSON_Delete(req);
        return NULL;
    }
    return req;
}

/* The figures of a plan answer into the row, and their shares of the designer's limits. */
static void read_figures(const gb_job *job, gb_row *r, const cJSON *plan) {
    const cJSON *act = job->g->actuation[r->to];
    for (int f = 0; f < GB_FIGURES; f++) {
        bool found, limited = false;
        r->value[f] = number_at(plan, figure_at[f][0], &found);
        r->has[f] = found;
        double limit = figure_at[f][1] ? number_at(act, figure_at[f][1], &limited) : 0.0;
        if (f == GB_T_S && job->g->has_t_s_limit) {
            limit = job->g->t_s_limit;
            limited = true;
        }
        r->has_share[f] = found && (limited || f == GB_SAFETY);
        /* the blocking safety M_F/T_i must be at least 1: its share of that limit is 1/S */
        r->share[f] = f == GB_SAFETY ? 1.0 / r->value[f] : r->value[f] / limit;
        r->has_share[f] = r->has_share[f] && isfinite(r->share[f]);
    }
}

/* Solves row i: its plan request answered by the plan endpoint, then the row's element. */
static int solve_row(gb_job *job, size_t i, api_buf *answer) {
    gb_row *r = &job->rows[i];
    alignas(max_align_t) unsigned char block[16384];
    api_json_pool pool;
    api_json_pool_begin(&pool, block, sizeof block);
    cJSON *req = plan_request(job, r), *plan = NULL;
    int status = 503;
    answer->len = 0;
    answer->nonfinite = 0;
    if (req != NULL) {
        status = api_plan_node(req, "", job->lim, API_FORMAT_JSON, answer);
    }
    api_buf *b = &r->json;
    api_buf_reserve(b, 1024 + (job->g->requests ? 1024 : 0)); /* a row's element, about 800 B */
    if (status == 200 || status == 422) {
        plan = status == 200 ? api_json_parse(answer->data, answer->len) : NULL;
        api_gb_row_head(b, job, r);
        api_buf_printf(b, ",\"status\":%d", status);
        if (plan != NULL) {
            read_figures(job, r, plan);
        }
        api_gb_row_figures(b, r);
        api_buf_puts(b, ",\"warnings\":");
        const cJSON *w = plan ? cJSON_GetObjectItemCaseSensitive(plan, "warnings") : NULL;
        bool first = true;
        api_buf_putc(b, '[');
        for (const cJSON *x = w ? w->child : NULL; x != NULL; x = x->next) {
            api_buf_puts(b, first ? "" : ",");
            api_json_write(b, x);
            first = false;
            const cJSON *code = cJSON_GetObjectItemCaseSensitive(x, "code");
            r->blocker_early |=
                cJSON_IsString(code) && strcmp(code->valuestring, "blocker_indexes_early") == 0;
        }
        if (r->drag_clamped) {
            api_buf_warning(b, &first, "drag_table_clamped",
                            "a drag table was read outside its temperatures or speeds: it holds "
                            "its edge values there");
        }
        api_buf_putc(b, ']');
        if (status == 422) {
            api_problem_type_of(answer, 0, r->type, sizeof r->type);
            api_buf_puts(b, ",\"error\":");
            api_buf_put(b, answer->data, answer->len);
        }
        if (job->g->requests) {
            api_buf_puts(b, ",\"request\":");
            api_json_write(b, req);
        }
        api_buf_putc(b, '}');
        if (status == 200 && plan == NULL) {
            status = 503;
        }
    }
    api_json_delete(&pool, plan);
    api_json_delete(&pool, req);
    api_json_pool_end(&pool);
    return b->failed || answer->failed ? 503 : status;
}

static void gearbox_worker(void *ctx, size_t worker) {
    (void)worker;
    gb_job *job = ctx;
    api_buf answer;
    api_buf_init(&answer);
    size_t begin, end;
    while (api_share_claim(&job->share, &begin, &end)) {
        for (size_t i = begin; i < end; i++) {
            job->rows[i].status =
                api_share_out_of_time(&job->share, i) ? GB_SKIPPED : solve_row(job, i, &answer);
        }
    }
    api_buf_free(&answer);
}

/* The rows: every shift (all or the list) at every oil temperature, with its kinematics and
 * drag. False (a problem added) when there are more than SYNC_GEARBOX_MAX_ROWS. */
static bool make_rows(api_request_ctx *c, gb_job *job) {
    const api_gearbox *g = job->g;
    size_t order[SYNC_GEARBOX_MAX_SPEEDS], n_fwd = sync_gearbox_forward_order(job->train, order);
    size_t shifts = g->all_shifts ? n_fwd * (n_fwd - (n_fwd > 0)) : g->n_shifts;
    size_t temps = g->has_oil ? g->n_temperatures : 1;
    if (shifts * temps > SYNC_GEARBOX_MAX_ROWS || shifts == 0) {
        api_problem_add(&c->probs, g->all_shifts ? "/synchronizers" : "/shifts",
                        shifts == 0 ? "make no shift: \"all\" needs two forward speeds"
                                    : "make %zu rows (shifts x oil temperatures), more than %d",
                        shifts * temps, SYNC_GEARBOX_MAX_ROWS);
        return false;
    }
    job->n_rows = shifts * temps;
    job->rows = api_arena_alloc(&c->arena, job->n_rows * sizeof *job->rows);
    if (job->rows == NULL) {
        return false;
    }
    size_t k = 0;
    for (size_t s = 0; s < shifts; s++) { /* all: the s-th pair (from, to) of distinct speeds */
        size_t from = g->all_shifts ? order[s / (n_fwd - 1)] : g->shift_from[s];
        size_t to = g->all_shifts ? order[s % (n_fwd - 1) + (s % (n_fwd - 1) >= s / (n_fwd - 1))]
                                  : g->shift_to[s];
        for (size_t t = 0; t < temps; t++) {
            SYNC_ASSERT(k < job->n_rows);
            gb_row *r = &job->rows[k++];
            *r = (gb_row){.from = from, .to = to, .temperature = g->has_oil ? t : SIZE_MAX};
            api_buf_init(&r->json);
            sync_gearbox_shift(job->train, from, to, g->omega_out, &r->kin);
            double celsius = g->has_oil ? g->temperature[t] : 20.0;
            double nu = g->has_oil ? job->viscosity[t] : 0.0;
            r->drag = sync_gearbox_drag(&g->gb, job->train, to, celsius, nu, r->kin.speed_free,
                                        r->kin.speed_held, &r->drag_clamped);
        }
    }
    return true;
}

/* A row whose speeds or drag over- or underflow has no plan request: the whole request is a 422
 * out-of-range naming what sets those scales (the output's speed and every drag law). */
static bool rows_in_range(const gb_job *job, api_arena *arena, api_buf *out) {
    for (size_t i = 0; i < job->n_rows; i++) {
        const gb_row *r = &job->rows[i];
        if (isfinite(r->kin.speed_free) && isfinite(r->kin.speed_held) && isfinite(r->drag) &&
            r->kin.speed_free != r->kin.speed_held) {
            continue;
        }
        const sync_gearbox *gb = &job->g->gb;
        api_problems probs;
        api_problems_init(&probs, arena, 1 + gb->n_shafts + gb->n_gears + 1);
        api_problem_add(&probs, "/output", "sets the speeds, which with the ratios overflow");
        char ptr[64];
        for (size_t k = 0; k < gb->n_shafts + gb->n_gears + 1; k++) {
            const sync_drag *d = k < gb->n_shafts ? &gb->shafts[k].drag
                                 : k < gb->n_shafts + gb->n_gears
                                     ? &gb->gears[k - gb->n_shafts].part.drag
                                     : &gb->clutch_disc.drag;
            if (d->kind != SYNC_DRAG_NONE) {
                snprintf(ptr, sizeof ptr,
                         k < gb->n_shafts                 ? "/shafts/%zu/drag"
                         : k < gb->n_shafts + gb->n_gears ? "/gears/%zu/drag"
                                                          : "/clutch/drag",
                         k < gb->n_shafts ? k : k - gb->n_shafts);
                api_problem_add(&probs, ptr, "sets the drag, whose mean over- or underflows");
            }
        }
        char detail[200];
        snprintf(detail, sizeof detail,
                 "the speeds or the drag of row %zu over- or underflow double precision: state "
                 "the speeds and drag laws in units closer together",
                 i);
        api_write_problem(out, 422, "/problems/out-of-range", "Result out of range", detail, &probs,
                          NULL);
        return false;
    }
    return true;
}

int api_gearbox_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    api_gearbox g;
    gb_job job = {.lim = lim, .g = &g};
    sync_gb_issue issues[32];
    job.arena = &c.arena;
    job.train = api_arena_alloc(&c.arena, sizeof *job.train);
    bool ok = job.train != NULL && api_decode_gearbox(&c.dec, root, &g);
    if (ok) {
        size_t n = sync_gearbox_analyze(&g.gb, job.train, issues, 32);
        api_gearbox_issues(&c.dec, &g, issues, n < 32 ? n : 32);
        ok = n == 0 && api_gearbox_validate_designs(&c.dec, &g);
    }
    for (size_t t = 0; ok && g.has_oil && t < g.n_temperatures; t++) {
        job.viscosity[t] = sync_viscosity(g.nu40, g.nu100, g.temperature[t]);
    }
    if (!(ok && make_rows(&c, &job))) {
        return api_ctx_refuse(&c, out); /* 422 with its problems, or 503 */
    }
    if (!rows_in_range(&job, &c.arena, out)) {
        api_ctx_free(&c);
        return 422;
    }
    api_share_init(&job.share, lim, job.n_rows, 1);
    api_share_run(lim, api_share_workers(lim, job.n_rows, 4), gearbox_worker, &job);
    int status = api_gearbox_answer(&job, fmt, out);
    for (size_t i = 0; i < job.n_rows; i++) {
        api_buf_free(&job.rows[i].json);
    }
    api_ctx_free(&c);
    return status;
}
