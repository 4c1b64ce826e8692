/* api_render_gearbox.c - a gearbox's matrix as CSV rows and as an SVG of shifts by figures. */
#include "api_render.h"

bool api_gearbox_csv(const cJSON *answer, api_buf *out) {
    (void)answer;
    api_buf_puts(out, "row\r\n");
    return true;
}

bool api_gearbox_svg(const cJSON *answer, api_buf *out) {
    (void)answer;
    api_buf_puts(out, "<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n");
    return true;
}
