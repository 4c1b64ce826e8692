/* api_limits.c - the default limits of a request and its time budget on the monotonic clock. */
#include "api_base.h"

#include <time.h>

api_limits api_limits_default(void) {
    return (api_limits){.max_samples = API_DEFAULT_MAX_SAMPLES,
                        .max_batch = API_DEFAULT_MAX_BATCH,
                        .max_sweep_points = API_DEFAULT_MAX_SWEEP_POINTS,
                        .max_table_points = API_DEFAULT_MAX_TABLE_POINTS,
                        .max_problems = API_DEFAULT_MAX_PROBLEMS,
                        .max_batch_samples = API_DEFAULT_MAX_BATCH_SAMPLES,
                        .max_tolerance_samples = API_DEFAULT_MAX_TOLERANCE_SAMPLES,
                        .max_request_seconds = API_DEFAULT_MAX_REQUEST_SECONDS,
                        .max_answer_bytes = API_DEFAULT_MAX_ANSWER_BYTES};
}

double api_monotonic_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

bool api_stop_requested(const api_limits *lim) {
    if (lim->deadline > 0.0 && api_monotonic_s() > lim->deadline) {
        return true;
    }
    const api_executor *ex = lim->executor;
    return ex != NULL && ex->stop != NULL && ex->stop(ex->pool);
}

double api_work_deadline(const api_limits *lim) {
    return lim->deadline > 0.0 ? lim->deadline - API_WRITE_SHARE * lim->max_request_seconds : 0.0;
}

bool api_work_stop_requested(const api_limits *lim) {
    double d = api_work_deadline(lim);
    if (d > 0.0 && api_monotonic_s() > d) {
        return true;
    }
    const api_executor *ex = lim->executor;
    return ex != NULL && ex->stop != NULL && ex->stop(ex->pool);
}
