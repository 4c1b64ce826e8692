/* api_pareto.c - POST /v1/pareto: the time-comfort front, the paper's optimum and the weighted one.
 */
#include "api_endpoints.h"

int api_pareto_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    api_request req;
    if (!api_decode_request(&c.dec, root, API_KIND_PARETO, &req)) {
        return api_ctx_refuse(&c, out);
    }
    sync_pareto p;
    if (sync_pareto_solve(&req.sys, req.control_max, req.time_weight, &p) != SYNC_OK) {
        api_problem_range(out, &c.arena, "", "t_s_min or an optimum");
        api_ctx_free(&c);
        return 422;
    }
    /* CSV and SVG are made from p; the JSON is written aside then, for its numbers' check */
    api_buf aside;
    api_buf_init(&aside);
    api_buf *answer = out;
    if (fmt != API_FORMAT_JSON) {
        out = &aside;
    }
    size_t start = out->len, nonfinite = out->nonfinite;
    api_buf_puts(out, "{\"admissible\":{");
    api_buf_member_number(out, "min_exclusive", p.load, false);
    api_buf_member_number(out, "max", p.control_max, true);
    api_buf_putc(out, '}');
    api_buf_member_number(out, "t_s_min", p.t_s_min, true);
    api_buf_puts(out, ",\"paper_optimum\":{");
    api_buf_member_number(out, "control", p.paper_control, false);
    api_buf_member_number(out, "t_s", p.paper_t_s, true);
    api_buf_member_number(out, "comfort", p.paper_comfort, true);
    if (req.act.present) { /* the shift force that produces it: M_F0 / k */
        api_buf_member_number(out, "shift_force", p.paper_control / req.act.k, true);
    }
    api_buf_printf(out, ",\"admissible\":%s}", p.paper_admissible ? "true" : "false");
    api_buf_puts(out, ",\"optimum\":{");
    api_buf_member_number(out, "control", p.optimum_control, false);
    api_buf_member_number(out, "t_s", p.optimum_t_s, true);
    api_buf_member_number(out, "comfort", p.optimum_comfort, true);
    if (req.act.present) {
        api_buf_member_number(out, "shift_force", p.optimum_control / req.act.k, true);
    }
    api_buf_printf(out, ",\"on_bound\":%s", p.on_bound ? "true" : "false");
    api_buf_member_number(out, "time_weight", p.time_weight, true);
    api_buf_puts(out, "},\"front\":{");
    static const char *const cols[] = {"control", "t_s", "comfort"};
    for (int col = 0; col < 3; col++) {
        api_buf_printf(out, "%s\"%s\":[", col ? "," : "", cols[col]);
        for (size_t k = 0; k < req.points; k++) {
            double v[3];
            sync_pareto_front_point(&p, k, req.points, &v[0], &v[1], &v[2]);
            if (k) {
                api_buf_putc(out, ',');
            }
            api_buf_number(out, v[col]);
        }
        api_buf_putc(out, ']');
    }
    api_buf_puts(out, "}}");
    int status = 200;
    bool finite = out->nonfinite == nonfinite;
    if (out == &aside) {
        status = aside.failed ? 503 : 200;
        api_buf_free(&aside);
        out = answer;
        start = out->len;
    }
    if (!finite) { /* a point of the front overflows */
        out->len = start;
        out->nonfinite = nonfinite;
        api_problem_range(out, &c.arena, "", "a point of the front");
        status = 422;
    } else if (status == 200 && fmt != API_FORMAT_JSON) {
        status = api_render_answer(api_render_pareto(out, fmt, lim, &p, req.points), out, start,
                                   lim, "writing its answer");
    }
    api_ctx_free(&c);
    return status;
}
