/* api_names.c - the names of endpoints and of the forms an answer takes. */
#include "api_base.h"

#include <string.h>

static const char *const endpoint_names[API_ENDPOINTS] = {
    "plan", "pareto", "sweep", "batch", "inverse", "tolerance", "gearbox", "shift", "optimize"};

bool api_endpoint_parse(const char *name, api_endpoint *out) {
    for (int i = 0; i < API_ENDPOINTS; i++) {
        if (strcmp(name, endpoint_names[i]) == 0) {
            *out = (api_endpoint)i;
            return true;
        }
    }
    return false;
}

const char *api_endpoint_name(api_endpoint ep) {
    return (unsigned)ep < API_ENDPOINTS ? endpoint_names[ep] : "";
}

bool api_format_parse(const char *name, api_format *out) {
    static const char *const names[] = {"json", "csv", "svg", "bundle"};
    for (int i = 0; i < 4; i++) {
        if (strcmp(name, names[i]) == 0) {
            *out = (api_format)i;
            return true;
        }
    }
    return false;
}

const char *api_format_media_type(api_format fmt) {
    switch (fmt) {
        case API_FORMAT_CSV:
            return "text/csv; charset=utf-8; header=present";
        case API_FORMAT_SVG:
            return "image/svg+xml";
        default:
            return "application/json";
    }
}
