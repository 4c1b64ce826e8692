/* api_gearbox_issues.c - a gear train's problems at their members; each side's design checked. */
#include "api_request.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

static const char *const member_key[] = {"shafts",        "gears",  "meshes",
                                         "synchronizers", "clutch", "output"};

/* The pointer of a part's field: /shafts/2/drag/torque/1/3 and the like. */
static void field_pointer(api_buf *p, const api_gearbox *g, const sync_gb_issue *is) {
    switch (is->field) {
        case SYNC_GB_FIELD_INERTIA:
            api_buf_puts(p, is->member == SYNC_GB_CLUTCH ? "/disc_inertia" : "/inertia");
            return;
        case SYNC_GB_FIELD_DRAG_COEFFICIENT:
            api_buf_puts(p, "/drag/coefficient");
            return;
        case SYNC_GB_FIELD_DRAG_TEMPERATURE:
        case SYNC_GB_FIELD_DRAG_SPEED:
            api_buf_printf(p, "/drag/%s/%zu",
                           is->field == SYNC_GB_FIELD_DRAG_SPEED ? "speed" : "temperature",
                           is->field_index);
            return;
        case SYNC_GB_FIELD_DRAG_TORQUE: {
            /* a drag field is a shaft's, a gear's or the clutch disc's */
            const sync_drag *drag = is->member == SYNC_GB_SHAFT  ? &g->gb.shafts[is->index].drag
                                    : is->member == SYNC_GB_GEAR ? &g->gb.gears[is->index].part.drag
                                                                 : &g->gb.clutch_disc.drag;
            if (is->field_index == SIZE_MAX || drag->n_speed == 0) {
                api_buf_puts(p, "/drag/torque");
            } else {
                api_buf_printf(p, "/drag/torque/%zu/%zu", is->field_index / drag->n_speed,
                               is->field_index % drag->n_speed);
            }
            return;
        }
        case SYNC_GB_FIELD_RATIO:
            api_buf_puts(p, g->ratio_given[is->index] ? "/ratio" : "/gears");
            return;
        case SYNC_GB_FIELD_SHAFT:
            api_buf_puts(p, "/shaft");
            return;
        case SYNC_GB_FIELD_GEAR:
            if (is->member == SYNC_GB_MESH) {
                api_buf_printf(p, "/gears/%zu", is->side);
            } else {
                api_buf_printf(p, "/sides/%zu/gear", is->side);
            }
            return;
        case SYNC_GB_FIELD_SIDES:
            api_buf_puts(p, "/sides");
            return;
        default:
            return;
    }
}

static void pointer(api_buf *p, const api_gearbox *g, const sync_gb_issue *is) {
    api_buf_printf(p, "/%s", member_key[is->member]);
    if (is->member != SYNC_GB_CLUTCH && is->member != SYNC_GB_OUTPUT &&
        is->reason != SYNC_GB_TOO_MANY) {
        api_buf_printf(p, "/%zu", is->index);
    }
    field_pointer(p, g, is);
}

/* "gear 3rd_lay (fixed on layshaft)" */
static void gear_text(api_buf *m, const api_gearbox *g, size_t gear) {
    const sync_gb_gear *x = &g->gb.gears[gear];
    api_buf_printf(m, "%s (%s on %s)", g->gear_name[gear], x->free ? "free" : "fixed",
                   g->shaft_name[x->shaft]);
}

/* ", which already turn together through meshes 0 (a-b), 2 (c-d)" for a loop's mesh. */
static void loop_text(api_buf *m, const api_gearbox *g, size_t mesh) {
    const sync_gb_mesh *me = &g->gb.meshes[mesh];
    size_t path[SYNC_GEARBOX_MAX_MESHES];
    size_t n = sync_gearbox_path(&g->gb, sync_gearbox_body_of_gear(&g->gb, me->gear[0]),
                                 sync_gearbox_body_of_gear(&g->gb, me->gear[1]), mesh, path,
                                 SYNC_GEARBOX_MAX_MESHES);
    api_buf_puts(m, "closes a loop: its gears ");
    gear_text(m, g, me->gear[0]);
    api_buf_puts(m, " and ");
    gear_text(m, g, me->gear[1]);
    api_buf_puts(m, " already turn together through mesh");
    for (size_t k = 0; k < n; k++) {
        const sync_gb_mesh *x = &g->gb.meshes[path[k]];
        api_buf_printf(m, "%s %zu (%s-%s)",
                       k       ? ","
                       : n > 1 ? "es"
                               : "",
                       path[k], g->gear_name[x->gear[0]], g->gear_name[x->gear[1]]);
    }
    api_buf_puts(m, "; a gear train must be a tree of shafts: leave one mesh out or mount a "
                    "gear free on its shaft");
}

/* The name of the speed a synchronizer's side makes. */
static const char *speed_of(const api_gearbox *g, size_t sync, size_t side) {
    size_t first = 0;
    for (size_t k = 0; k < sync; k++) {
        first += g->gb.synchronizers[k].sides;
    }
    return g->speed_name[first + side];
}

static void message(api_buf *m, const api_gearbox *g, const sync_gb_issue *is) {
    const sync_gb_synchronizer *y =
        is->member == SYNC_GB_SYNCHRONIZER ? &g->gb.synchronizers[is->index] : NULL;
    switch (is->reason) {
        case SYNC_GB_NOT_FINITE:
            api_buf_puts(m, "must be a finite number");
            return;
        case SYNC_GB_NEGATIVE:
            api_buf_puts(m, "must be at least 0");
            return;
        case SYNC_GB_NOT_POSITIVE:
            api_buf_puts(m, "must be greater than 0");
            return;
        case SYNC_GB_NOT_INCREASING:
            api_buf_puts(m, "must be greater than the one before it (the axis increases strictly)");
            return;
        case SYNC_GB_TABLE_SIZE:
            api_buf_puts(m, "must have one row per temperature and one torque per speed");
            return;
        case SYNC_GB_TOO_MANY:
            api_buf_puts(m, "has more members than the limit allows");
            return;
        case SYNC_GB_INDEX:
            api_buf_puts(m, "names nothing");
            return;
        case SYNC_GB_SAME_BODY: {
            const sync_gb_mesh *me = &g->gb.meshes[is->index];
            api_buf_puts(m, "pairs ");
            gear_text(m, g, me->gear[0]);
            api_buf_puts(m, " with ");
            gear_text(m, g, me->gear[1]);
            api_buf_puts(m, ", which turn as one body: a mesh pairs gears of two bodies");
            return;
        }
        case SYNC_GB_LOOP:
            loop_text(m, g, is->index);
            return;
        case SYNC_GB_ENDS_JOINED:
            api_buf_printf(m,
                           "makes the input shaft %s turn with the output shaft %s in neutral: "
                           "every speed must be engaged by a synchronizer, so one gear on the way "
                           "must turn free on its shaft",
                           g->shaft_name[g->gb.input], g->shaft_name[g->gb.output]);
            return;
        case SYNC_GB_INPUT_IS_OUTPUT:
            api_buf_puts(m, "must not be the output shaft");
            return;
        case SYNC_GB_UNDETERMINED:
            api_buf_puts(m, "turns with neither the input (the clutch's shaft) nor the output in "
                            "neutral, so its speed is not determined: mesh it with the train or "
                            "leave it out");
            return;
        case SYNC_GB_SIDE_SAME_BODY:
            api_buf_puts(m, "names ");
            gear_text(m, g, y->gear[is->side]);
            api_buf_printf(m,
                           ", which already turns with the synchronizer's shaft %s: a side "
                           "engages a gear that turns freely relative to it",
                           g->shaft_name[y->shaft]);
            return;
        case SYNC_GB_SIDE_SAME_END:
            api_buf_puts(m, "names ");
            gear_text(m, g, y->gear[is->side]);
            api_buf_printf(m,
                           ", which turns with the same end of the train as the synchronizer's "
                           "shaft %s in neutral: engaging it would lock the train or transmit "
                           "nothing; a side joins a member on the input's side to one on the "
                           "output's",
                           g->shaft_name[y->shaft]);
            return;
        case SYNC_GB_SAME_RATIO:
            api_buf_printf(m,
                           "makes a speed with the same ratio as speed %s (to 1e-9): a shift "
                           "between them synchronizes nothing",
                           speed_of(g, is->other, is->other_side));
            return;
        case SYNC_GB_NO_FREE_INERTIA:
            api_buf_puts(m, "makes a speed whose synchronized member has no inertia turning with "
                            "it: give the shafts and gears on the input's side their inertia");
            return;
        case SYNC_GB_NO_HELD_INERTIA:
            api_buf_puts(m, "makes a speed whose held member has no inertia turning with it: give "
                            "the output shaft (or output.inertia) an inertia; the plan's gear "
                            "body needs one, though t_s does not depend on it");
            return;
        case SYNC_GB_SENSE:
            if (y->reverse[is->side]) {
                api_buf_printf(m,
                               "makes a reverse speed that turns the output the same way as the "
                               "forward speed %s: a reverse needs one more mesh (an idler)",
                               speed_of(g, is->other, is->other_side));
            } else {
                api_buf_printf(m,
                               "makes a speed that turns the output the other way than speed %s: "
                               "mark it \"reverse\": true, or check its meshes",
                               speed_of(g, is->other, is->other_side));
            }
            return;
        case SYNC_GB_RANGE:
            api_buf_puts(m, "makes a speed whose ratio or reflected inertia overflows double "
                            "precision: the train's ratios are too far apart");
            return;
    }
}

void api_gearbox_issues(api_decoder *d, const api_gearbox *g, const sync_gb_issue *issues,
                        size_t n) {
    api_buf p, m;
    api_buf_init(&p);
    api_buf_init(&m);
    for (size_t i = 0; i < n; i++) {
        p.len = m.len = 0;
        pointer(&p, g, &issues[i]);
        message(&m, g, &issues[i]);
        if (p.failed || m.failed) {
            d->arena->failed = true;
            break;
        }
        api_problem_add(d->problems, p.data, "%s", m.data ? m.data : "");
    }
    api_buf_free(&p);
    api_buf_free(&m);
}

bool api_gearbox_validate_designs(api_decoder *d, const api_gearbox *g) {
    size_t before = d->problems->count, n_sync = g->gb.n_synchronizers;
    /* every design once: the synchronizers' (used by their sides or not), then the sides' own */
    for (size_t k = 0; k < n_sync + g->n_speeds; k++) {
        const cJSON *node = k < n_sync ? g->sync_actuation[k] : g->actuation[k - n_sync];
        const char *at = k < n_sync ? g->sync_actuation_at[k] : g->actuation_at[k - n_sync];
        bool seen = false;
        for (size_t j = 0; j < n_sync && !seen && k >= n_sync; j++) {
            seen = g->sync_actuation[j] == node;
        }
        for (size_t j = n_sync; j < k && !seen; j++) {
            seen = g->actuation[j - n_sync] == node;
        }
        if (node == NULL || seen) {
            continue;
        }
        /* a plan that is valid but for its actuation, decoded at the design's own pointer */
        cJSON *plan = cJSON_CreateObject();
        cJSON *inertia = cJSON_AddObjectToObject(plan, "inertia");
        cJSON *speed = cJSON_AddObjectToObject(plan, "speed");
        cJSON *loads = cJSON_AddObjectToObject(plan, "loads");
        cJSON *ref = cJSON_CreateObjectReference(node->child);
        if (plan == NULL || inertia == NULL || speed == NULL || loads == NULL || ref == NULL ||
            !cJSON_AddNumberToObject(inertia, "sleeve", 1.0) ||
            !cJSON_AddNumberToObject(inertia, "ring", 1.0) ||
            !cJSON_AddNumberToObject(inertia, "gear", 1.0) ||
            !cJSON_AddNumberToObject(speed, "omega", 1.0) ||
            !cJSON_AddNumberToObject(speed, "ring_ratio", 1.0) ||
            !cJSON_AddNumberToObject(speed, "gear_step", 2.0) ||
            !cJSON_AddNumberToObject(loads, "vehicle", 0.0) ||
            !cJSON_AddNumberToObject(loads, "drag", 0.0) ||
            !cJSON_AddItemToObject(plan, "actuation", ref)) {
            cJSON_Delete(plan);
            d->arena->failed = true;
            return false;
        }
        size_t saved = d->path.len;
        api_buf_puts(&d->path, at);
        api_request scratch;
        if (cJSON_IsObject(node)) {
            api_decode_request(d, plan, API_KIND_PLAN, &scratch);
        } else {
            api_decode_type_problem(d, "actuation", node, "an object");
        }
        api_path_pop(&d->path, saved);
        cJSON_Delete(plan);
    }
    return d->problems->count == before;
}
