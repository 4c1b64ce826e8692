/* api_design.c - the design figures of a plan: cone control, heat, pressure, blocking, warnings. */
#include "api_encode.h"

/* The coupled model's thermal figures: the ring's share and heat, its temperatures. */
static void coupled_thermal(api_buf *b, const sync_coupled_plan *p) {
    api_buf_member_number(b, "share", p->share, true);
    api_buf_member_number(b, "ring_heat", p->share * p->work, true);
    api_buf_puts(b, ",\"bulk_temperature\":{");
    api_buf_member_number(b, "start", p->bulk_start, false);
    api_buf_member_number(b, "end", p->bulk_end, true);
    api_buf_puts(b, "},\"surface_temperature\":{");
    api_buf_member_number(b, "peak", p->surface_peak, false);
    api_buf_member_number(b, "peak_time", p->surface_peak_time, true);
    api_buf_putc(b, '}');
}

/* The answer's actuation member: control, thermal and (with a blocker) blocking figures. */
void api_encode_design(api_buf *b, const sync_actuation *a, const sync_design *d,
                       const sync_coupled_plan *coupled, bool thermal) {
    api_buf_puts(b, ",\"actuation\":{\"control\":{");
    api_buf_member_number(b, "torque_per_newton", d->torque_per_newton, false);
    api_buf_member_number(b, "mean", d->control_mean, true);
    api_buf_member_number(b, "max", d->control_max, true);
    api_buf_puts(b, "},\"thermal\":{");
    api_buf_member_number(b, "friction_work", d->friction_work, false);
    if (coupled != NULL && thermal) {
        coupled_thermal(b, coupled);
    }
    if (d->has_area) {
        api_buf_member_number(b, "area", d->area, true);
        api_buf_member_number(b, "energy_per_area", d->energy_per_area, true);
        api_buf_member_number(b, "power_per_area_mean", d->power_per_area_mean, true);
        api_buf_member_number(b, "power_per_area_peak", d->power_per_area_peak, true);
        api_buf_member_number(b, "peak_time", d->power_peak_time, true);
        api_buf_puts(b, ",\"pressure\":{");
        api_buf_member_number(b, "mean", d->pressure_mean, false);
        api_buf_member_number(b, "max", d->pressure_max, true);
        api_buf_putc(b, '}');
        bool surface = coupled != NULL && thermal && a->has_surface_limit;
        if (a->has_energy_limit || a->has_power_limit || a->has_pressure_limit || surface) {
            api_buf_puts(b, ",\"within_limits\":{");
            const char *sep = "";
            if (a->has_energy_limit) {
                api_buf_printf(b, "\"energy_per_area\":%s", d->within_energy ? "true" : "false");
                sep = ",";
            }
            if (a->has_power_limit) {
                api_buf_printf(b, "%s\"power_per_area\":%s", sep,
                               d->within_power ? "true" : "false");
                sep = ",";
            }
            if (a->has_pressure_limit) {
                api_buf_printf(b, "%s\"pressure\":%s", sep, d->within_pressure ? "true" : "false");
                sep = ",";
            }
            if (surface) {
                api_buf_printf(b, "%s\"surface_temperature\":%s", sep,
                               d->within_surface ? "true" : "false");
            }
            api_buf_putc(b, '}');
        }
    }
    api_buf_putc(b, '}');
    if (d->has_blocker) {
        api_buf_puts(b, ",\"blocking\":{\"index_torque\":{");
        api_buf_member_number(b, "mean", d->index_mean, false);
        api_buf_member_number(b, "max", d->index_max, true);
        api_buf_puts(b, "},\"safety_min\":");
        if (d->has_safety) {
            api_buf_number(b, d->safety_min);
        } else {
            api_buf_puts(b, "null");
        }
        api_buf_printf(b, ",\"blocks\":%s}", d->blocks ? "true" : "false");
    }
    api_buf_putc(b, '}');
}

void api_design_warnings(api_buf *b, bool *first, const sync_actuation *a, const sync_design *d,
                         double surface_peak) {
    if (d->warnings & (SYNC_DESIGN_OVER_ENERGY | SYNC_DESIGN_OVER_POWER |
                       SYNC_DESIGN_OVER_PRESSURE | SYNC_DESIGN_OVER_SURFACE)) {
        api_buf msg;
        api_buf_init(&msg);
        api_buf_puts(&msg, "over the designer's limits:");
        const struct {
            unsigned bit;
            const char *name, *unit;
            double value, limit;
        } over[4] = {
            {SYNC_DESIGN_OVER_ENERGY, "energy_per_area", "J/m^2", d->energy_per_area,
             a->energy_limit},
            {SYNC_DESIGN_OVER_POWER, "power_per_area_peak", "W/m^2", d->power_per_area_peak,
             a->power_limit},
            {SYNC_DESIGN_OVER_PRESSURE, "pressure.max", "Pa", d->pressure_max, a->pressure_limit},
            {SYNC_DESIGN_OVER_SURFACE, "surface_temperature.peak", "degC", surface_peak,
             a->surface_limit}};
        const char *sep = " ";
        for (int i = 0; i < 4; i++) {
            if (d->warnings & over[i].bit) {
                api_buf_printf(&msg, "%s%s ", sep, over[i].name);
                api_buf_message_number(&msg, over[i].value);
                api_buf_printf(&msg, " %s > ", over[i].unit);
                api_buf_message_number(&msg, over[i].limit);
                sep = "; ";
            }
        }
        api_buf_warning(b, first, "over_limit", msg.data ? msg.data : "");
        b->failed |= msg.failed;
        api_buf_free(&msg);
    }
    if (d->warnings & SYNC_DESIGN_INDEXES_EARLY) {
        api_buf msg;
        api_buf_init(&msg);
        api_buf_puts(&msg, "the blocking safety M_F/T_i is ");
        api_buf_message_number(&msg, d->safety_min);
        api_buf_puts(&msg, " < 1: the index torque turns the blocker ring out of its blocking "
                           "position before synchronization, and the sleeve would clash; raise "
                           "the cone torque or the chamfer angle");
        api_buf_warning(b, first, "blocker_indexes_early", msg.data ? msg.data : "");
        b->failed |= msg.failed;
        api_buf_free(&msg);
    }
    if (d->warnings & SYNC_DESIGN_SELF_LOCKING) {
        api_buf_warning(
            b, first, "chamfer_self_locking",
            "1 - mu_b tan(beta) <= 0: the chamfer is self-locking, so the sleeve could not "
            "pass the blocker ring even after synchronization");
    }
    if (d->warnings & SYNC_DESIGN_SLIP_REVERSES) {
        api_buf msg;
        api_buf_init(&msg);
        api_buf_puts(&msg,
                     "with this split the slip w_g - w_s turns negative before t_s (down to ");
        api_buf_message_number(&msg, d->slip_min);
        api_buf_puts(&msg, " rad/s at t = ");
        api_buf_message_number(&msg, d->slip_min_time);
        api_buf_puts(&msg, " s): the friction would reverse there, which the paper's model does "
                           "not know; the heat counts M_F |slip| (dissipation is never negative)");
        api_buf_warning(b, first, "slip_reverses", msg.data ? msg.data : "");
        b->failed |= msg.failed;
        api_buf_free(&msg);
    }
    if (d->warnings & SYNC_DESIGN_APPROXIMATE) {
        api_buf_warning(
            b, first, "approximate",
            "a design integral or extremum reached its work limit; the thermal figures may "
            "be slightly inexact");
    }
}
