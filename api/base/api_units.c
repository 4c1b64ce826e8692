/* api_units.c - the unit of every number a request may hold, by JSON Pointer (OpenAPI's x-unit). */
#include "api_base.h"

#include <stdio.h>
#include <string.h>

/*
 * One row per numeric member of a plan's request (and the own members of Pareto, inverse and
 * tolerance requests, and a shift's),
 * "*" standing for one token (an array index, a profile's term, an inertia's component). Units
 * are spelt as everywhere else (UTF-8): N·m, rad/s, kg·m², degC; "-" is dimensionless. "^k" is
 * a polynomial coefficient's power of s, the index of the coefficient. tests/openapi/units.py
 * checks this table against the x-unit of every member in api/openapi.yaml, both ways.
 */
/* clang-format off */
#define PROFILE_ROWS(p, u)                                                                         \
    {p, u}, {p "/*", u}, {p "/*/value", u}, {p "/*/amplitude", u},                                 \
    {p "/*/angular_frequency", "rad/s"}, {p "/*/phase", "rad"},                                    \
    {p "/*/coefficients/*", u "/s^k"}, {p "/*/t/*", "s"}, {p "/*/value/*", u}
/* clang-format on */

static const struct {
    const char *pattern, *unit;
} units[] = {
    {"/inertia/sleeve", "kg·m²"},
    {"/inertia/ring", "kg·m²"},
    {"/inertia/gear", "kg·m²"},
    {"/inertia/sleeve/*/inertia", "kg·m²"},
    {"/inertia/sleeve/*/ratio", "-"},
    {"/inertia/ring/*/inertia", "kg·m²"},
    {"/inertia/ring/*/ratio", "-"},
    {"/inertia/gear/*/inertia", "kg·m²"},
    {"/inertia/gear/*/ratio", "-"},
    {"/speed/omega", "rad/s"},
    {"/speed/ring_ratio", "-"},
    {"/speed/gear_step", "-"},
    {"/angle0/sleeve", "rad"},
    {"/angle0/ring", "rad"},
    {"/angle0/gear", "rad"},
    PROFILE_ROWS("/loads/vehicle", "N·m"),
    PROFILE_ROWS("/loads/drag", "N·m"),
    PROFILE_ROWS("/loads/control", "N·m"),
    {"/samples", "-"},
    {"/horizon", "s"},
    {"/control_max", "N·m"},
    PROFILE_ROWS("/actuation/shift_force", "N"),
    {"/actuation/linkage/ratio", "-"},
    {"/actuation/linkage/efficiency", "-"},
    {"/actuation/cones/count", "-"},
    {"/actuation/cones/mean_radius", "m"},
    {"/actuation/cones/half_angle", "rad"},
    {"/actuation/cones/friction", "-"},
    {"/actuation/cones/friction/value", "-"},
    {"/actuation/cones/friction/static", "-"},
    {"/actuation/cones/friction/dynamic", "-"},
    {"/actuation/cones/friction/stribeck_speed", "m/s"},
    {"/actuation/cones/friction/exponent", "-"},
    {"/actuation/cones/friction/speed/*", "m/s"},
    {"/actuation/cones/friction/temperature/*", "degC"},
    {"/actuation/cones/friction/pressure/*", "Pa"},
    {"/actuation/cones/friction/temperature_factor/coefficient", "1/K"},
    {"/actuation/cones/friction/temperature_factor/reference", "degC"},
    {"/actuation/cones/width", "m"},
    {"/actuation/blocker/chamfer_angle", "rad"},
    {"/actuation/blocker/pitch_radius", "m"},
    {"/actuation/blocker/friction", "-"},
    {"/actuation/limits/energy_per_area", "J/m²"},
    {"/actuation/limits/power_per_area", "W/m²"},
    {"/actuation/limits/pressure", "Pa"},
    {"/actuation/limits/surface_temperature", "degC"},
    {"/actuation/thermal/oil", "degC"},
    {"/actuation/thermal/initial", "degC"},
    {"/actuation/thermal/ring/mass", "kg"},
    {"/actuation/thermal/ring/specific_heat", "J/(kg·K)"},
    {"/actuation/thermal/ring/effusivity", "W·s^0.5/(m²·K)"},
    {"/actuation/thermal/gear/effusivity", "W·s^0.5/(m²·K)"},
    {"/actuation/thermal/share", "-"},
    {"/actuation/thermal/cooling/coefficient", "W/(m²·K)"},
    {"/actuation/thermal/cooling/area", "m²"},
    {"/repeat/count", "-"},
    {"/repeat/interval", "s"},
    {"/points", "-"},      /* pareto */
    {"/time_weight", "-"}, /* pareto */
    {"/target/t_s", "s"},  /* inverse */
    {"/count", "-"},       /* tolerance */
    {"/seed", "-"},        /* tolerance */
    /* a sweep's or a study's shift (and /v1/shift's) */
    {"/shift/actuator/damping", "N·s/m"},
    {"/shift/actuator/stiffness", "N/m"},
    {"/shift/blocker_depth", "m"},
    {"/shift/blocker_gap", "m"},
    {"/shift/bump_share", "-"},
    {"/shift/cone_gap", "m"},
    {"/shift/damping", "N·s/m"},
    {"/shift/detent/depth", "m"},
    {"/shift/detent/flank_angle", "rad"},
    {"/shift/detent/force/*", "N"},
    {"/shift/detent/friction", "-"},
    {"/shift/detent/notch_width", "m"},
    {"/shift/detent/offset", "m"},
    {"/shift/detent/peak_force", "N"},
    {"/shift/detent/preload", "N"},
    {"/shift/detent/stiffness", "N/m"},
    {"/shift/detent/x/*", "m"},
    {"/shift/dog/chamfer_angle", "rad"},
    {"/shift/dog/depth", "m"},
    {"/shift/dog/friction", "-"},
    {"/shift/dog/gap", "m"},
    {"/shift/dog/pitch", "rad"},
    {"/shift/dog/position", "rad"},
    {"/shift/dog/position/samples", "-"},
    {"/shift/dog/radius", "m"},
    {"/shift/dog/teeth", "-"},
    {"/shift/mass", "kg"},
    {"/shift/presync/index_angle", "rad"},
    {"/shift/presync/oil_film/delay", "s"},
    {"/shift/presync/oil_film/final_thickness", "m"},
    {"/shift/presync/oil_film/land_width", "m"},
    {"/shift/presync/oil_film/lands", "-"},
    {"/shift/presync/oil_film/thickness", "m"},
    {"/shift/presync/oil_film/viscosity", "Pa·s"},
    {"/shift/presync/ring_angle", "rad"},
    {"/shift/samples", "-"},
    {"/shift/travel", "m"},
    PROFILE_ROWS("/shift/actuator/target", "m"),
};

/* Whether pointer matches pattern token by token ("*" any one token); *last gets the pointer's
 * last token (the index of a polynomial's coefficient). */
static bool matches(const char *pattern, const char *pointer, const char **last) {
    while (*pattern == '/' && *pointer == '/') {
        pattern++, pointer++;
        *last = pointer;
        size_t pn = strcspn(pattern, "/"), tn = strcspn(pointer, "/");
        if (!(pn == 1 && *pattern == '*') && (pn != tn || memcmp(pattern, pointer, pn) != 0)) {
            return false;
        }
        pattern += pn, pointer += tn;
    }
    return *pattern == '\0' && *pointer == '\0';
}

const char *api_unit_of(const char *pointer, char *out, size_t size) {
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++) {
        const char *last = pointer;
        if (!matches(units[i].pattern, pointer, &last)) {
            continue;
        }
        const char *k = strstr(units[i].unit, "^k");
        if (k == NULL) {
            return units[i].unit;
        }
        /* c_k t^k: the coefficient's unit is the profile's per s^k (per s^0: the profile's) */
        int n = (int)(k - units[i].unit) - 2;
        if (strcmp(last, "0") == 0) {
            snprintf(out, size, "%.*s", n, units[i].unit);
        } else if (strcmp(last, "1") == 0) {
            snprintf(out, size, "%.*s/s", n, units[i].unit);
        } else {
            snprintf(out, size, "%.*s/s^%s", n, units[i].unit, last);
        }
        return out;
    }
    return NULL;
}

const char *api_unit_label(const char *pointer, char *out, size_t size) {
    char scratch[API_UNIT_BYTES];
    const char *unit = api_unit_of(pointer, scratch, sizeof scratch);
    int n = unit != NULL ? snprintf(out, size, "%s (%s)", pointer, unit) : -1;
    return n > 0 && (size_t)n < size ? out : pointer;
}
