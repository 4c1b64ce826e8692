/* api_shift_check.c - a shift derived from its request and checked, each problem at its pointer. */
#include "api_request.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* The pointer of each sync_shift_field, under /shift. */
static const char *const field_pointer[] = {
    [SYNC_SF_MASS] = "/mass",
    [SYNC_SF_DAMPING] = "/damping",
    [SYNC_SF_FORCE_SCALE] = "", /* the linkage's own problems name it */
    [SYNC_SF_TARGET] = "/actuator/target",
    [SYNC_SF_STIFFNESS] = "/actuator/stiffness",
    [SYNC_SF_ACTUATOR_DAMPING] = "/actuator/damping",
    [SYNC_SF_DETENT_OFFSET] = "/detent/offset",
    [SYNC_SF_DETENT_PRELOAD] = "/detent/preload",
    [SYNC_SF_DETENT_FLANK_ANGLE] = "/detent/flank_angle",
    [SYNC_SF_DETENT_FRICTION] = "/detent/friction",
    [SYNC_SF_DETENT_DEPTH] = "/detent/depth",
    [SYNC_SF_DETENT_STIFFNESS] = "/detent/stiffness",
    [SYNC_SF_DETENT_PEAK_FORCE] = "/detent/peak_force",
    [SYNC_SF_DETENT_NOTCH_WIDTH] = "/detent/notch_width",
    [SYNC_SF_DETENT_X] = "/detent/x",
    [SYNC_SF_DETENT_FORCE] = "/detent/force",
    [SYNC_SF_CONE_GAP] = "/cone_gap",
    [SYNC_SF_INDEX_ANGLE] = "/presync/index_angle",
    [SYNC_SF_RING_ANGLE] = "/presync/ring_angle",
    [SYNC_SF_FILM_DELAY] = "/presync/oil_film/delay",
    [SYNC_SF_VISCOSITY] = "/presync/oil_film/viscosity",
    [SYNC_SF_FILM_THICKNESS] = "/presync/oil_film/thickness",
    [SYNC_SF_FILM_FINAL] = "/presync/oil_film/final_thickness",
    [SYNC_SF_LAND_WIDTH] = "/presync/oil_film/land_width",
    [SYNC_SF_LANDS] = "/presync/oil_film/lands",
    [SYNC_SF_BLOCKER_GAP] = "/blocker_gap",
    [SYNC_SF_BLOCKER_DEPTH] = "/blocker_depth",
    [SYNC_SF_DOG_GAP] = "/dog/gap",
    [SYNC_SF_DOG_ANGLE] = "/dog/chamfer_angle",
    [SYNC_SF_DOG_RADIUS] = "/dog/radius",
    [SYNC_SF_DOG_FRICTION] = "/dog/friction",
    [SYNC_SF_DOG_DEPTH] = "/dog/depth",
    [SYNC_SF_DOG_PITCH] = "/dog/pitch",
    [SYNC_SF_DOG_POSITION] = "/dog/position",
    [SYNC_SF_TRAVEL] = "/travel",
    [SYNC_SF_BUMP_SHARE] = "/bump_share",
    [SYNC_SF_BLOCKER] = ""};

static void message(const sync_shift_issue *is, char *buf, size_t n) {
    char b[API_DOUBLE_MAX + 1];
    b[api_format_double(is->bound, b)] = '\0';
    switch (is->reason) {
        case SYNC_ERR_NOT_FINITE:
            snprintf(buf, n, "must be a finite number");
            return;
        case SYNC_ERR_NOT_POSITIVE:
            snprintf(buf, n, "must be greater than 0");
            return;
        case SYNC_ERR_NEGATIVE:
            snprintf(buf, n, "must be at least 0");
            return;
        case SYNC_ERR_TABLE_EMPTY:
            snprintf(buf, n, "must have at least one point");
            return;
        case SYNC_ERR_TABLE_LENGTH:
            snprintf(buf, n, "must have as many forces as x has positions (%s)", b);
            return;
        case SYNC_ERR_TABLE_NOT_INCREASING:
            snprintf(buf, n, "must be greater than the position before it (strictly increasing)");
            return;
        case SYNC_ERR_COUNT_RANGE:
            snprintf(buf, n, "must be an integer from 1 to %s", b);
            return;
        case SYNC_ERR_ANGLE_RANGE:
            if (is->field == SYNC_SF_DETENT_FLANK_ANGLE) {
                snprintf(buf, n,
                         "must be greater than 0 and less than %s rad, pi/2 less the friction "
                         "angle atan(friction): steeper, the ball locks on its flank",
                         b);
            } else if (is->field == SYNC_SF_DOG_ANGLE) {
                snprintf(buf, n,
                         "must be greater than 0 and less than %s rad: at atan(1/friction) the "
                         "chamfer is self-locking and the sleeve could never index the gear",
                         b);
            } else {
                snprintf(buf, n, "must be greater than 0 and less than pi/2 rad");
            }
            return;
        case SYNC_ERR_ABOVE_LIMIT:
            switch (is->field) {
                case SYNC_SF_RING_ANGLE:
                    snprintf(buf, n, "must lie within the ring's play, +-index_angle (%s rad)", b);
                    return;
                case SYNC_SF_FILM_FINAL:
                    snprintf(buf, n, "must be less than thickness (%s m)", b);
                    return;
                case SYNC_SF_DOG_PITCH:
                    snprintf(buf, n, "must be at most 2 pi rad (one tooth)");
                    return;
                case SYNC_SF_DOG_DEPTH:
                    snprintf(buf, n,
                             "must be less than %s m: the chamfers of a sleeve tooth and a dog "
                             "tooth side by side (4 depth tan(chamfer_angle)) must leave a gap "
                             "in one pitch at the radius",
                             b);
                    return;
                case SYNC_SF_TRAVEL:
                    snprintf(buf, n,
                             "must be greater than %s m, where the dog teeth's chamfers end "
                             "(cone_gap + blocker_gap + blocker_depth + dog.gap + 2 dog.depth)",
                             b);
                    return;
                default:
                    snprintf(buf, n, "must be at most %s", b);
                    return;
            }
        case SYNC_ERR_TOO_MANY_TERMS:
            snprintf(buf, n, "must have at most %s terms (phase 3 adds one)", b);
            return;
        default:
            snprintf(buf, n, "%s", sync_status_name(is->reason));
            return;
    }
}

/* The target's own term problems, at /shift/actuator/target/..., as the loads' are found. */
static void target_issues(api_decoder *d, const api_request *req, size_t decoded) {
    const api_shift *sh = req->shift;
    api_request probe = *req;
    probe.sys.control = sh->target;
    probe.act.present = false;
    probe.control_pointer = "/shift/actuator/target";
    probe.profile_was_number[SYNC_LOAD_CONTROL] = sh->target_was_number;
    probe.term_was_number[SYNC_LOAD_CONTROL] = sh->target_term_was_number;
    sync_issue is[16];
    size_t n = sync_validate(&probe.sys, NULL, is, 16), kept = 0;
    for (size_t i = 0; i < n && i < 16; i++) {
        if ((is[i].field == SYNC_FIELD_TERM || is[i].field == SYNC_FIELD_PROFILE) &&
            is[i].load == SYNC_LOAD_CONTROL) {
            is[kept++] = is[i];
        }
    }
    api_decode_issues(d, &probe, is, kept, decoded);
}

bool api_shift_check(api_decoder *d, api_request *req, size_t decoded) {
    api_shift *sh = req->shift;
    sync_shift_spec *s = &sh->spec;
    size_t before = d->problems->count;
    const sync_actuation *a = &req->act.a;
    s->force = req->act.force;
    s->force_scale = req->act.present ? a->ratio * a->efficiency : 1.0;
    s->target = sh->target;
    if (sh->teeth_given) {
        double z = sh->teeth;
        bool integer = isfinite(z) && z == floor(z) && z >= 1.0 && z <= 10000.0;
        s->dog_pitch = integer ? 2.0 * 3.14159265358979323846 / z : (double)NAN;
        if (!integer) {
            size_t base = d->path.len;
            api_buf_puts(&d->path, "/shift/dog/teeth");
            if (!api_problems_has(d->problems, d->path.data, decoded)) {
                api_problem_add(d->problems, d->path.data, "must be an integer from 1 to 10000");
            }
            api_path_pop(&d->path, base);
        }
    }
    if (s->film == SYNC_FILM_SQUEEZE && s->land_width < 0.0) {
        s->land_width = a->has_width ? a->width : (double)NAN; /* the cone's face width */
    }
    if (s->actuator == SYNC_ACTUATOR_POSITION) {
        target_issues(d, req, decoded);
    }
    sync_shift_issue is[32];
    size_t n = sync_validate_shift(s, a, is, 32);
    size_t base = d->path.len;
    for (size_t i = 0; i < n && i < 32; i++) {
        if (is[i].field == SYNC_SF_FORCE_SCALE || is[i].field == SYNC_SF_TARGET) {
            continue; /* named by the linkage's and the target's own problems */
        }
        if (is[i].field == SYNC_SF_BLOCKER) {
            if (req->act.present) {
                api_buf_puts(&d->path, "/actuation/blocker");
                api_problem_add(d->problems, d->path.data,
                                "is required with a shift: the ring's chamfer blocks the sleeve");
            }
            api_path_pop(&d->path, base);
            continue;
        }
        if (is[i].field == SYNC_SF_DOG_PITCH && sh->teeth_given) {
            continue; /* a bad teeth count is named above */
        }
        if (is[i].field == SYNC_SF_LAND_WIDTH && !isfinite(s->land_width)) {
            api_buf_puts(&d->path, "/shift/presync/oil_film/land_width");
            api_problem_add(d->problems, d->path.data,
                            "is required without actuation.cones.width (the film escapes across "
                            "it)");
            api_path_pop(&d->path, base);
            continue;
        }
        api_buf_puts(&d->path, "/shift");
        api_buf_puts(&d->path, field_pointer[is[i].field]);
        if (is[i].index != SIZE_MAX) {
            api_buf_printf(&d->path, "/%zu", is[i].index);
        }
        if (d->path.data != NULL && !api_problems_has(d->problems, d->path.data, decoded)) {
            char buf[320];
            message(&is[i], buf, sizeof buf);
            api_problem_add(d->problems, d->path.data, "%s", buf);
        }
        api_path_pop(&d->path, base);
    }
    bool ok = d->problems->count == before;
    if (ok && s->actuator == SYNC_ACTUATOR_POSITION) {
        for (size_t i = 0; i < sh->target.count; i++) {
            sync_term_prepare((sync_term *)&sh->target.terms[i]);
        }
        s->target = sh->target;
    }
    return ok;
}
