/* api_problems.c - the problem documents of solving: invalid, no root, work limit, out of range. */
#include "api_problems.h"

#include "../../core/sync_limits.h"

#include <stdio.h>

void api_problem_invalid(api_buf *out, const api_problems *probs) {
    char detail[64];
    snprintf(detail, sizeof detail, "%zu problem%s in the request", probs->count,
             probs->count == 1 ? "" : "s");
    api_write_problem(out, 422, "/problems/invalid-request", "Invalid request", detail, probs,
                      NULL);
}

void api_problem_no_root(api_buf *out, double horizon, double mean_net) {
    char detail[320], extra[160], h[API_DOUBLE_MAX + 1], m[API_DOUBLE_MAX + 1];
    h[api_format_double(horizon, h)] = '\0';
    m[api_format_double(mean_net, m)] = '\0';
    snprintf(detail, sizeof detail,
             "eq. (17) has no root in (0, %s] s: the mean net torque M_F - M_v - M_d over the "
             "horizon is %.6g N*m%s",
             h, mean_net,
             mean_net > 0 ? "; synchronization would take longer than the horizon"
                          : "; the control torque must exceed vehicle + drag on average");
    snprintf(extra, sizeof extra, "\"horizon\":%s,\"mean_net_torque\":%s", h, m);
    api_write_problem(out, 422, "/problems/no-synchronization",
                      "No synchronization within the horizon", detail, NULL, extra);
}

void api_problem_work_limit(api_buf *out) {
    char detail[256];
    snprintf(detail, sizeof detail,
             "the search for t_s needed more than %d steps: the loads vary fast compared with "
             "their mean over a long horizon; shorten the horizon or smooth the loads",
             SYNC_ROOT_MAX_STEPS);
    api_write_problem(out, 422, "/problems/work-limit", "Work limit reached", detail, NULL, NULL);
}

void api_problem_control_above(api_buf *out, api_arena *arena, const char *pointer, double peak,
                               double at, double max) {
    api_problems probs;
    api_problems_init(&probs, arena, 1);
    api_problem_add(&probs, pointer,
                    "reaches %.17g N*m at t = %.17g s, above control_max = %.17g N*m", peak, at,
                    max);
    api_write_problem(out, 422, "/problems/control-above-max", "Control torque above control_max",
                      "the control torque exceeds control_max before synchronization", &probs,
                      NULL);
}

void api_problem_budget(api_buf *out, const api_limits *lim, size_t done, size_t total,
                        const char *what) {
    char detail[256];
    snprintf(detail, sizeof detail,
             "the request took more than its %g s (max-request-seconds) after %zu of %zu %s; "
             "split it into smaller requests",
             lim->max_request_seconds, done, total, what);
    api_write_problem(out, 422, "/problems/work-limit", "Work limit reached", detail, NULL, NULL);
}

void api_problem_deadline(api_buf *out, const api_limits *lim, const char *what) {
    char detail[256];
    snprintf(detail, sizeof detail,
             "the request took more than its %g s (max-request-seconds) while %s; ask for less "
             "or split it into smaller requests",
             lim->max_request_seconds, what);
    api_write_problem(out, 422, "/problems/work-limit", "Work limit reached", detail, NULL, NULL);
}

void api_problem_answer_size(api_buf *out, const api_limits *lim, size_t bytes, const char *why) {
    char detail[320], extra[96];
    snprintf(detail, sizeof detail,
             "the answer could take up to %zu bytes (%s), more than the server's %zu "
             "(max-answer-bytes); ask for less or split the request",
             bytes, why, lim->max_answer_bytes);
    snprintf(extra, sizeof extra, "\"answer_bytes\":%zu,\"max_answer_bytes\":%zu", bytes,
             lim->max_answer_bytes);
    api_write_problem(out, 422, "/problems/answer-too-large", "Answer too large", detail, NULL,
                      extra);
}

void api_problem_range(api_buf *out, api_arena *arena, const char *prefix, const char *what) {
    static const char *const members[] = {"/inertia", "/speed", "/loads"};
    api_problems probs;
    api_problems_init(&probs, arena, 3);
    char ptr[512];
    for (int i = 0; i < 3; i++) {
        snprintf(ptr, sizeof ptr, "%s%s", prefix, members[i]);
        api_problem_add(&probs, ptr, "sets a scale of the result that over- or underflows");
    }
    char detail[320];
    snprintf(detail, sizeof detail,
             "%s over- or underflows double precision: the scales of the inertias, speeds and "
             "torques are too far apart for this plan; state them in units closer together",
             what);
    api_write_problem(out, 422, "/problems/out-of-range", "Result out of range", detail, &probs,
                      NULL);
}

api_answer_start api_answer_begin(const api_buf *out) {
    return (api_answer_start){out->len, out->nonfinite};
}

int api_answer_end(api_buf *out, api_answer_start start, api_arena *arena, const char *prefix,
                   const char *what) {
    if (out->nonfinite == start.nonfinite) {
        return 200;
    }
    out->len = start.len;
    out->nonfinite = start.nonfinite;
    api_problem_range(out, arena, prefix, what);
    return 422;
}

void api_problem_response(api_response *resp, int status, const char *type, const char *title,
                          const char *detail) {
    api_buf_init(&resp->body);
    resp->status = status;
    resp->content_type = "application/problem+json";
    api_write_problem(&resp->body, status, type, title, detail, NULL, NULL);
    api_buf_putc(&resp->body, '\n');
}
