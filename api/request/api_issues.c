/* api_issues.c - the core's validation issues as problems, each at its member's pointer. */
#include "api_request.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

static const char *member_suffix(const sync_issue *is, const sync_term *t, char *buf, size_t n) {
    switch (is->member) {
        case SYNC_MEMBER_NONE:
            return "";
        case SYNC_MEMBER_VALUE:
            if (t != NULL && t->kind == SYNC_TERM_TABLE && is->index != SIZE_MAX) {
                snprintf(buf, n, "/value/%zu", is->index);
                return buf;
            }
            return "/value";
        case SYNC_MEMBER_AMPLITUDE:
            return "/amplitude";
        case SYNC_MEMBER_ANGULAR_FREQUENCY:
            return "/angular_frequency";
        case SYNC_MEMBER_PHASE:
            return "/phase";
        case SYNC_MEMBER_COEFFICIENTS:
            if (is->index == SIZE_MAX) {
                return "/coefficients";
            }
            snprintf(buf, n, "/coefficients/%zu", is->index);
            return buf;
        case SYNC_MEMBER_TABLE_T:
            if (is->index == SIZE_MAX) {
                return "/t";
            }
            snprintf(buf, n, "/t/%zu", is->index);
            return buf;
        case SYNC_MEMBER_TABLE_VALUE_ARRAY:
            return "/value";
    }
    return "";
}

static const char *reason_text(const sync_issue *is, const api_request *req, char *buf, size_t n) {
    switch (is->reason) {
        case SYNC_ERR_NOT_FINITE:
            return "must be a finite number";
        case SYNC_ERR_NOT_POSITIVE:
            return "must be greater than 0";
        case SYNC_ERR_GEAR_STEP_LE_ONE:
            return "must be greater than 1";
        case SYNC_ERR_GEAR_STEP_LE_RATIO:
            snprintf(buf, n, "must be greater than speed.ring_ratio (%.17g)", is->bound);
            return buf;
        case SYNC_ERR_POLY_DEGREE:
            return API_TEXT_COEFFICIENTS;
        case SYNC_ERR_TABLE_EMPTY:
            return "must have at least one point";
        case SYNC_ERR_TABLE_LENGTH: {
            const sync_profile *p = sync_system_profile(&req->sys, is->load);
            const sync_term *t = &p->terms[is->term];
            snprintf(buf, n, "must have as many values as t has times (%zu values, %zu times)",
                     t->u.table.n_value, t->u.table.n);
            return buf;
        }
        case SYNC_ERR_TABLE_NEGATIVE_TIME:
            return "must be at least 0";
        case SYNC_ERR_TABLE_NOT_INCREASING:
            return "must be greater than the time before it (times strictly increase)";
        case SYNC_ERR_NOT_CONSTANT:
            return "must be a constant term: /v1/pareto needs constant vehicle and drag torques";
        case SYNC_ERR_CONTROL_MAX_LE_LOAD:
            snprintf(buf, n,
                     "must be greater than vehicle + drag (%.17g N*m): otherwise no control "
                     "synchronizes (eq. 23)",
                     is->bound);
            return buf;
        case SYNC_ERR_WEIGHT_RANGE:
            return "must be greater than 0 and less than 1";
        case SYNC_ERR_TOO_MANY_TERMS:
            return API_TEXT_TERMS;
        case SYNC_ERR_BAD_SPLIT:
            return "must be one of: constant, uniform, gear_steady";
        case SYNC_ERR_ABOVE_LIMIT:
            snprintf(buf, n,
                     "must be at most %g s, the longest horizon searched (it keeps the search's "
                     "derivative bounds finite; a synchronization takes well under a second)",
                     is->bound);
            return buf;
        case SYNC_ERR_IMPULSE_RANGE: {
            char v[API_DOUBLE_MAX + 1];
            v[api_format_double(is->bound, v)] = '\0';
            snprintf(buf, n,
                     "enters the impulse omega*[J_v*(r-1) + J_r*(r-r1)], which comes to %s N*m*s: "
                     "not a finite normal number (it under- or overflows); state the inertias "
                     "and speeds in units closer together",
                     v);
            return buf;
        }
        case SYNC_ERR_SPEED_RANGE:
            return "makes the final speed gear_step*omega overflow double precision";
        case SYNC_ERR_NEGATIVE:
            return "must be at least 0";
        case SYNC_ERR_ANGLE_RANGE:
            return "must be greater than 0 and less than pi/2 (1.5707963267948966) rad";
        case SYNC_ERR_EFFICIENCY_RANGE:
            return "must be greater than 0 and at most 1";
        case SYNC_ERR_COUNT_RANGE:
            snprintf(buf, n, "must be an integer from 1 to %g", is->bound);
            return buf;
        default:
            return sync_status_name(is->reason);
    }
}

static void issue_pointer(api_buf *out, const sync_issue *is, const api_request *req) {
    static const char *const fields[] = {"/inertia/sleeve", "/inertia/ring",     "/inertia/gear",
                                         "/speed/omega",    "/speed/ring_ratio", "/speed/gear_step",
                                         "/angle0/sleeve",  "/angle0/ring",      "/angle0/gear"};
    char buf[64];
    switch (is->field) {
        case SYNC_FIELD_TERM: {
            const sync_profile *p = sync_system_profile(&req->sys, is->load);
            api_profile_pointer(out, req, is->load);
            if (!req->profile_was_number[is->load]) {
                api_buf_printf(out, "/%zu", is->term);
                const unsigned char *plain = req->term_was_number[is->load];
                if (plain == NULL || !plain[is->term]) {
                    api_buf_puts(out, member_suffix(is, &p->terms[is->term], buf, sizeof buf));
                }
            }
            return;
        }
        case SYNC_FIELD_PROFILE:
            api_profile_pointer(out, req, is->load);
            return;
        case SYNC_FIELD_SPLIT:
            api_buf_puts(out, "/split");
            return;
        case SYNC_FIELD_HORIZON:
            api_buf_puts(out, "/horizon");
            return;
        case SYNC_FIELD_CONTROL_MAX:
            api_buf_puts(out, "/control_max");
            return;
        case SYNC_FIELD_TIME_WEIGHT:
            api_buf_puts(out, "/time_weight");
            return;
        case SYNC_FIELD_LINKAGE_RATIO:
        case SYNC_FIELD_LINKAGE_EFFICIENCY:
        case SYNC_FIELD_CONE_COUNT:
        case SYNC_FIELD_CONE_MEAN_RADIUS:
        case SYNC_FIELD_CONE_HALF_ANGLE:
        case SYNC_FIELD_CONE_FRICTION:
        case SYNC_FIELD_CONE_WIDTH:
        case SYNC_FIELD_BLOCKER_CHAMFER_ANGLE:
        case SYNC_FIELD_BLOCKER_PITCH_RADIUS:
        case SYNC_FIELD_BLOCKER_FRICTION:
        case SYNC_FIELD_LIMIT_ENERGY:
        case SYNC_FIELD_LIMIT_POWER:
        case SYNC_FIELD_LIMIT_PRESSURE: {
            static const char *const act[] = {
                "/linkage/ratio",     "/linkage/efficiency",     "/cones/count",
                "/cones/mean_radius", "/cones/half_angle",       "/cones/friction",
                "/cones/width",       "/blocker/chamfer_angle",  "/blocker/pitch_radius",
                "/blocker/friction",  "/limits/energy_per_area", "/limits/power_per_area",
                "/limits/pressure"};
            api_buf_puts(out, "/actuation");
            api_buf_puts(out, act[is->field - SYNC_FIELD_LINKAGE_RATIO]);
            return;
        }
        default:
            api_buf_puts(out, fields[is->field]);
            return;
    }
}

static bool names_inside(const api_problems *p, const char *pointer, size_t first) {
    size_t n = first < p->cap ? first : p->cap, len = strlen(pointer);
    for (size_t i = 0; i < n; i++) {
        if (strncmp(p->items[i].pointer, pointer, len) == 0 && p->items[i].pointer[len] == '/') {
            return true;
        }
    }
    return false;
}

void api_decode_issues(api_decoder *d, const api_request *req, const sync_issue *issues, size_t n,
                       size_t decoded) {
    size_t base = d->path.len;
    for (size_t i = 0; i < n; i++) {
        issue_pointer(&d->path, &issues[i], req);
        const char *p = d->path.data;
        /* already named by the decoding, at that member, above or inside it */
        if (p != NULL && !api_problems_has(d->problems, p, decoded) &&
            !names_inside(d->problems, p, decoded)) {
            char buf[320];
            api_problem_add(d->problems, p, "%s", reason_text(&issues[i], req, buf, sizeof buf));
        }
        api_path_pop(&d->path, base);
    }
}

/* Harmonic terms whose phase was changed (a swept or toleranced phase) get their cached sine and
 * cosine again: O(terms), and the evaluations after it read the cache instead of two more calls. */
