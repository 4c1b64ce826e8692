/* api_encode_inverse.c - the head of an inverse answer, the same for both models. */
#include "api_encode.h"

#include <math.h>

void api_inverse_head(api_buf *out, double target, const sync_inverse *inv, double control,
                      double shift_force, double t_s) {
    api_buf_puts(out, "{\"target\":{");
    api_buf_member_number(out, "t_s", target, false);
    api_buf_putc(out, '}');
    api_buf_member_number(out, "scale", inv->scale, true);
    if (!isnan(control)) {
        api_buf_member_number(out, "control", control, true);
    }
    if (!isnan(shift_force)) {
        api_buf_member_number(out, "shift_force", shift_force, true);
    }
    api_buf_member_number(out, "t_s", t_s, true);
    api_buf_printf(out, ",\"reached_early\":%s", inv->reached_early ? "true" : "false");
    if (inv->capped || inv->has_max) { /* no max where every scale keeps a zero control */
        api_buf_puts(out, ",\"window\":{");
        api_buf_member_number(out, "min", inv->scale, false);
        if (inv->has_max) {
            api_buf_member_number(out, "max", inv->scale_max, true);
        }
        api_buf_putc(out, '}');
    }
    bool first = true;
    api_buf_puts(out, ",\"warnings\":[");
    if (inv->approximate) {
        api_buf_warning(out, &first, "approximate",
                        "a peak search or bisection of the inverse reached its work limit; the "
                        "scale and its window may be slightly inexact");
    }
    api_buf_putc(out, ']');
    api_buf_puts(out, ",\"plan\":");
}
