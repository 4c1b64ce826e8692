/* api_request_pointers.c - the JSON Pointers of a request's profiles and term parameters. */
#include "api_request.h"

#include <stdio.h>

const char *api_load_name(sync_load load) {
    switch (load) {
        case SYNC_LOAD_VEHICLE:
            return "vehicle";
        case SYNC_LOAD_DRAG:
            return "drag";
        case SYNC_LOAD_CONTROL:
            return "control";
    }
    return "";
}

void api_profile_pointer(api_buf *out, const api_request *req, sync_load load) {
    if (load == SYNC_LOAD_CONTROL && req->control_pointer != NULL) {
        api_buf_puts(out, req->control_pointer);
    } else if (load == SYNC_LOAD_CONTROL && req->act.present) {
        api_buf_puts(out, "/actuation/shift_force");
    } else {
        api_buf_printf(out, "/loads/%s", api_load_name(load));
    }
}

const char *api_profile_pointer_at(char *out, size_t cap, const char *prefix,
                                   const api_request *req, sync_load load) {
    bool shift_force = load == SYNC_LOAD_CONTROL && req->act.present;
    snprintf(out, cap, shift_force ? "%s/actuation/shift_force" : "%s/loads/%s", prefix,
             api_load_name(load));
    return out;
}

void api_term_param_pointer(api_buf *out, const api_request *req, sync_load load, size_t term,
                            size_t param) {
    api_profile_pointer(out, req, load);
    if (req->profile_was_number[load]) {
        return;
    }
    const sync_profile *p = sync_system_profile(&req->sys, load);
    const sync_term *t = &p->terms[term];
    api_buf_printf(out, "/%zu", term);
    if (req->term_was_number[load] != NULL && req->term_was_number[load][term]) {
        return;
    }
    switch (t->kind) {
        case SYNC_TERM_CONSTANT:
            api_buf_puts(out, "/value");
            break;
        case SYNC_TERM_HARMONIC:
            api_buf_puts(out, param == 0   ? "/amplitude"
                              : param == 1 ? "/angular_frequency"
                                           : "/phase");
            break;
        case SYNC_TERM_POLYNOMIAL:
            api_buf_printf(out, "/coefficients/%zu", param);
            break;
        case SYNC_TERM_TABLE:
            api_buf_printf(out, "/value/%zu", param);
            break;
    }
}
