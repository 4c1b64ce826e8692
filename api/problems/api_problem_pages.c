/* api_problem_pages.c - the page behind each problem type URI: what it means, how to fix it. */
#include "api_problems.h"

#include <string.h>

typedef struct {
    const char *name, *title;
    int status;
    const char *meaning, *fix;
} problem_page;

static const problem_page pages[] = {
    {"invalid-request", "Invalid request", 422,
     "The body is JSON, but it breaks the contract: a member is missing, unknown, of the wrong "
     "type, duplicated or out of range (an inertia of 0, a gear step not above the ring ratio, a "
     "horizon above 1e6 s, an impulse that under- or overflows). <code>errors</code> lists every "
     "problem found, each with the JSON Pointer of the member it is about.",
     "Correct each member that an <code>errors[].pointer</code> names, as its "
     "<code>detail</code> says; the others are fine. The API reference, <a "
     "href=\"/docs\">/docs</a>, gives every member's range and unit."},
    {"malformed-json", "Malformed JSON", 400,
     "The body is not exactly one JSON object (RFC 8259): a syntax error, invalid UTF-8, a byte "
     "order mark, trailing bytes after the object, or a value that is not an object. "
     "<code>detail</code> gives the byte offset.",
     "Send one JSON object, encoded in UTF-8, with nothing after it; check the byte named in "
     "<code>detail</code>."},
    {"no-synchronization", "No synchronization within the horizon", 422,
     "Eq. (17) has no root in (0, horizon]: the control torque does not overcome vehicle "
     "resistance and drag enough, soon enough. <code>mean_net_torque</code> is the mean of "
     "M_F - M_v - M_d over the horizon.",
     "Raise the control torque (or the shift force), lower the loads, or lengthen "
     "<code>horizon</code> (at most 1e6 s) when the mean net torque is positive."},
    {"work-limit", "Work limit reached", 422,
     "The search for t_s needed more steps than its bound (loads that vary fast against their "
     "mean over a long horizon), or a sweep or batch used up the request's time budget "
     "(max-request-seconds).",
     "Shorten the horizon, smooth the loads, or split a large sweep or batch into smaller "
     "requests."},
    {"control-above-max", "Control torque above control_max", 422,
     "The control torque profile exceeds <code>control_max</code> somewhere on [0, t_s]; "
     "<code>errors</code> says where and by how much.",
     "Lower the control profile, or raise <code>control_max</code> if the actuator allows."},
    {"out-of-range", "Result out of range", 422,
     "A result of the request (t_s, a statistic, a trajectory value, a point of the Pareto "
     "front) over- or underflows double precision: the scales of inertias, speeds and torques "
     "are too far apart (say inertias of 1e-300 kg*m^2 with torques of 1e300 N*m).",
     "State the quantities in SI units of ordinary size; the members named in "
     "<code>errors</code> set the scales."},
    {"target-unreachable", "Target unreachable", 422,
     "/v1/inverse: meeting the target t_s needs the control (or shift force) scaled by more than "
     "the largest scale whose control stays within control_max (or the cones' pressure limit) "
     "on [0, target]. <code>scale_needed</code> and <code>scale_max</code> say by how much; "
     "<code>t_s_shortest_admissible</code> is the shortest t_s within the cap.",
     "Relax the target to at least <code>t_s_shortest_admissible</code>, raise "
     "<code>control_max</code> or the pressure limit, or change the design (more cones, higher "
     "friction, a larger radius)."},
    {"out-of-memory", "Out of memory", 503,
     "The server could not get the memory this request needed. Nothing is wrong with the request "
     "itself.",
     "Try again, or ask for less (fewer samples, a smaller sweep or batch)."},
    {"not-found", "Not found", 404, "No resource has this path.",
     "See the API reference, <a href=\"/docs\">/docs</a> (or <a "
     "href=\"/openapi.yaml\">/openapi.yaml</a>), for every path syncplan serves."},
    {"method-not-allowed", "Method not allowed", 405,
     "The path exists but not for this method; the <code>Allow</code> header lists the methods "
     "it takes.",
     "POST to /v1/*; GET (or HEAD) the others."},
    {"not-acceptable", "Not acceptable", 406,
     "The request's <code>Accept</code> header (or <code>?format=</code>) allows none of the "
     "forms syncplan answers in: application/json, text/csv and image/svg+xml.",
     "Accept one of them, or leave Accept out (or send */*) for JSON; "
     "<code>?format=json|csv|svg</code> chooses directly."},
    {"payload-too-large", "Payload too large", 413,
     "The body is longer than the server's max-body (1 MiB by default), by Content-Length or by "
     "the bytes received.",
     "Send a smaller body: fewer table points or plans per request; or ask the operator to raise "
     "--max-body."},
    {"unsupported-media-type", "Unsupported media type", 415,
     "A POST body must be sent as <code>Content-Type: application/json</code>.",
     "Add the header <code>Content-Type: application/json</code>."},
    {"unauthorized", "Unauthorized", 401,
     "This server requires a bearer token (--token-file) on every path but the open ones (the "
     "probes, /metrics, /openapi.yaml, /docs, the playground, /examples.json and these pages), "
     "and the "
     "request had none or a wrong one.",
     "Send <code>Authorization: Bearer &lt;token&gt;</code> with the token the operator gave "
     "you."},
    {"answer-too-large", "Answer too large", 422,
     "The answer this request asks for (samples times plans times columns, points, samples) "
     "would be larger than the server's max-answer-bytes; it was refused before any work. "
     "<code>answer_bytes</code> says how large it could be, <code>max_answer_bytes</code> the "
     "limit.",
     "Ask for fewer samples, points or plans, split the request, or ask for CSV or SVG when "
     "that is what you need (their size depends on other things)."},
    {"bad-request", "Bad request", 400,
     "The HTTP message itself is unsound: Content-Length together with Transfer-Encoding, two "
     "different Content-Lengths, a header folded over two lines, more than one "
     "Transfer-Encoding, or a NUL byte (%00) in the path or query. A proxy in front could read "
     "such a message otherwise than syncplan, so it is refused and the connection closed.",
     "Send one Content-Length or Transfer-Encoding: chunked, one header per line, and no %00."},
    {"not-implemented", "Not implemented", 501,
     "The request's body uses a transfer coding syncplan does not read (anything but "
     "<code>chunked</code>).",
     "Send the body as it is, with Content-Length, or with Transfer-Encoding: chunked."},
    {"request-timeout", "Request timeout", 408,
     "The request's headers did not arrive within the server's header-timeout, or its body came "
     "slower than its min-body-rate; the connection was closed.",
     "Send the request in one go; a client on a slow link can ask the operator to raise "
     "--header-timeout or lower --min-body-rate."},
    {"overloaded", "Overloaded", 503,
     "The server's queue of requests (max-queue) or its memory for request bodies and answers "
     "in flight (max-inflight-bytes) is full. Nothing is wrong with the request.",
     "Send it again after the <code>Retry-After</code> seconds, or to another replica."},
    {"shutting-down", "Shutting down", 503,
     "The server is stopping: this request was still waiting or computing when its drain time "
     "ran out, so its work was cancelled. The connection is closed.",
     "Send it again (a load balancer sends it to another replica)."},
};

#define N_PAGES (sizeof pages / sizeof pages[0])

size_t api_problem_type_count(void) {
    return N_PAGES;
}

const char *api_problem_type_name(size_t i) {
    return i < N_PAGES ? pages[i].name : NULL;
}

bool api_problem_page(const char *name, api_buf *out) {
    for (size_t i = 0; i < N_PAGES; i++) {
        const problem_page *p = &pages[i];
        if (strcmp(name, p->name) != 0) {
            continue;
        }
        api_buf_puts(out, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                          "<meta name=\"viewport\" content=\"width=device-width\"><title>");
        api_buf_puts(out, p->title);
        api_buf_puts(out, " - syncplan</title><style>body{font:16px/1.5 system-ui,sans-serif;"
                          "max-width:44em;margin:2em auto;padding:0 1em}code{background:#eee;"
                          "padding:0 .2em}</style></head><body>\n<h1>");
        api_buf_puts(out, p->title);
        api_buf_printf(out,
                       "</h1>\n<p>Problem type <code>/problems/%s</code>, HTTP status %d "
                       "(RFC 9457 problem document).</p>\n<h2>What it means</h2>\n<p>",
                       p->name, p->status);
        api_buf_puts(out, p->meaning);
        api_buf_puts(out, "</p>\n<h2>How to fix the request</h2>\n<p>");
        api_buf_puts(out, p->fix);
        api_buf_puts(out, "</p>\n</body></html>\n");
        return true;
    }
    return false;
}
