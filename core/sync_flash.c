/* sync_flash.c - the thermal model: the ring's heat share, its checks, the flash kernel scaled. */
#include "sync_coupled_ode.h"
#include "sync_flash_kernel.h"
#include "sync_internal.h"

#include <math.h>
#include <stdint.h>

_Static_assert(SYNC_FLASH_TERMS == SYNC_FLASH_KERNEL_TERMS, "the kernel's size is the header's");

double sync_thermal_share(const sync_thermal *th) {
    return th->has_share ? th->share
                         : th->ring_effusivity / (th->ring_effusivity + th->gear_effusivity);
}

void sync_flash_kernel(double span, double *rate, double *weight) {
    double root = sqrt(span);
    for (size_t j = 0; j < SYNC_FLASH_TERMS; j++) {
        rate[j] = sync_flash_rate[j] / span;
        weight[j] = sync_flash_weight[j] / root;
    }
}

size_t sync_validate_thermal(const sync_thermal *th, sync_issue *out, size_t cap) {
    sync_issue_list l = {.out = out, .cap = out == NULL ? 0 : cap};
    if (th == NULL) {
        return 1;
    }
    /* temperatures in degC: at least absolute zero; an initial temperature that is the oil's (its
     * default) is the oil's problem alone */
    bool own_initial = !(th->initial_temperature == th->oil_temperature);
    sync_issue_finite(&l, SYNC_FIELD_THERMAL_OIL, th->oil_temperature);
    if (own_initial) {
        sync_issue_finite(&l, SYNC_FIELD_THERMAL_INITIAL, th->initial_temperature);
    }
    if (isfinite(th->oil_temperature) && th->oil_temperature < -273.15) {
        sync_issue_at(&l, SYNC_FIELD_THERMAL_OIL, SYNC_ERR_BELOW_ABSOLUTE_ZERO, SIZE_MAX, -273.15);
    }
    if (own_initial && isfinite(th->initial_temperature) && th->initial_temperature < -273.15) {
        sync_issue_at(&l, SYNC_FIELD_THERMAL_INITIAL, SYNC_ERR_BELOW_ABSOLUTE_ZERO, SIZE_MAX,
                      -273.15);
    }
    sync_issue_positive(&l, SYNC_FIELD_THERMAL_RING_MASS, th->ring_mass);
    sync_issue_positive(&l, SYNC_FIELD_THERMAL_RING_SPECIFIC_HEAT, th->ring_specific_heat);
    sync_issue_positive(&l, SYNC_FIELD_THERMAL_RING_EFFUSIVITY, th->ring_effusivity);
    if (th->has_share) {
        if (!isfinite(th->share)) {
            sync_issue_at(&l, SYNC_FIELD_THERMAL_SHARE, SYNC_ERR_NOT_FINITE, SIZE_MAX, 0.0);
        } else if (!(th->share >= 0.0 && th->share <= 1.0)) {
            sync_issue_at(&l, SYNC_FIELD_THERMAL_SHARE, SYNC_ERR_SHARE_RANGE, SIZE_MAX, 1.0);
        }
    } else {
        sync_issue_positive(&l, SYNC_FIELD_THERMAL_GEAR_EFFUSIVITY, th->gear_effusivity);
    }
    sync_issue_non_negative(&l, SYNC_FIELD_THERMAL_COOLING_COEFFICIENT, th->cooling_coefficient);
    sync_issue_non_negative(&l, SYNC_FIELD_THERMAL_COOLING_AREA, th->cooling_area);
    return l.count;
}
