/* api_encode_summary.c - a sample's statistics, percentiles and histogram as the answers show them.
 */
#include "api_encode.h"

void api_encode_summary(api_buf *out, const char *name, double *x, size_t n) {
    api_buf_printf(out, ",\"%s\":", name);
    if (n == 0) {
        api_buf_puts(out, "null");
        return;
    }
    sync_summary s;
    sync_summarize(x, n, &s);
    double edges[API_SUMMARY_BINS + 1];
    size_t counts[API_SUMMARY_BINS];
    sync_histogram(x, n, API_SUMMARY_BINS, edges, counts);
    api_buf_printf(out, "{\"samples\":%zu", n);
    api_buf_member_number(out, "min", s.min, true);
    api_buf_member_number(out, "max", s.max, true);
    api_buf_member_number(out, "mean", s.mean, true);
    api_buf_member_number(out, "sd", s.sd, true);
    api_buf_puts(out, ",\"percentiles\":{");
    api_buf_member_number(out, "p1", s.p1, false);
    api_buf_member_number(out, "p5", s.p5, true);
    api_buf_member_number(out, "p50", s.p50, true);
    api_buf_member_number(out, "p95", s.p95, true);
    api_buf_member_number(out, "p99", s.p99, true);
    api_buf_puts(out, "},\"histogram\":{\"edges\":[");
    for (size_t b = 0; b <= API_SUMMARY_BINS; b++) {
        if (b) {
            api_buf_putc(out, ',');
        }
        api_buf_number(out, edges[b]);
    }
    api_buf_puts(out, "],\"counts\":[");
    for (size_t b = 0; b < API_SUMMARY_BINS; b++) {
        api_buf_printf(out, "%s%zu", b ? "," : "", counts[b]);
    }
    api_buf_puts(out, "]}}");
}
