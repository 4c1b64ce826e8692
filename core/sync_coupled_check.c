/* sync_coupled_check.c - the coupled model's checks and its state at the start of a shift. */
#include "sync_coupled_ode.h"

#include <stdint.h>
#include <string.h>

/* ---- Validation ------------------------------------------------------------------------------ */

size_t sync_validate_coupled(const sync_coupled *m, sync_issue *out, size_t cap) {
    if (m == NULL || m->friction == NULL || m->act == NULL) {
        return 1;
    }
    size_t n = sync_validate_friction(m->friction, out, cap);
    if (m->thermal != NULL) {
        size_t k = n < cap ? n : cap;
        n += sync_validate_thermal(m->thermal, out == NULL ? NULL : out + k, cap - k);
    }
    const sync_friction *f = m->friction;
    sync_issue more[3];
    size_t extra = 0;
    if (sync_friction_uses_temperature(f) && m->thermal == NULL) {
        more[extra++] =
            (sync_issue){.field = f->has_temperature_factor ? SYNC_FIELD_FRICTION_COEFFICIENT
                                                            : SYNC_FIELD_FRICTION_TEMPERATURE,
                         .reason = SYNC_ERR_NEEDS_THERMAL,
                         .index = SIZE_MAX};
    }
    bool pressure_axis = f->law == SYNC_FRICTION_TABLE && f->n_pressure > 1;
    if ((m->thermal != NULL || pressure_axis) && !m->act->has_width) {
        more[extra++] = (sync_issue){
            .field = SYNC_FIELD_CONE_WIDTH, .reason = SYNC_ERR_NEEDS_WIDTH, .index = SIZE_MAX};
    }
    for (size_t i = 0; i < extra; i++, n++) {
        if (out != NULL && n < cap) {
            out[n] = more[i];
        }
    }
    return n;
}

bool sync_coupled_valid(const sync_coupled *m) {
    if (m == NULL || m->sys == NULL || m->act == NULL || m->shift_force == NULL ||
        m->friction == NULL) {
        return false;
    }
    sync_system s = *m->sys;
    s.control = *m->shift_force;
    return sync_validate(&s, NULL, NULL, 0) == 0 && sync_validate_actuation(m->act, NULL, 0) == 0 &&
           sync_validate_coupled(m, NULL, 0) == 0;
}

/* ---- States ---------------------------------------------------------------------------------- */

void sync_coupled_initial_state(const sync_coupled *m, double flash_span, sync_coupled_state *s) {
    const sync_system *sys = m->sys;
    memset(s, 0, sizeof *s);
    s->omega_1 = sys->omega;
    s->omega_3 = sys->gear_step * sys->omega;
    s->angle_1 = sys->angle0_sleeve;
    s->angle_3 = sys->angle0_gear;
    s->bulk_temperature = m->thermal != NULL ? m->thermal->initial_temperature : 0.0;
    s->flash_span = flash_span;
}

double sync_coupled_surface_temperature(const sync_coupled_state *s) {
    double t = s->bulk_temperature;
    for (size_t j = 0; j < SYNC_FLASH_TERMS; j++) {
        t += s->flash[j];
    }
    return t;
}
