/* fuzz_api.c - libFuzzer harness: decode, solve and encode one request to FUZZ_ENDPOINT. */
#include "../../api/api.h"

#include <cjson/cJSON.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef FUZZ_ENDPOINT
#define FUZZ_ENDPOINT API_PLAN
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Smaller limits than the server's, so that time goes into finding bugs, not printing. */
static api_limits fuzz_limits(void) {
    api_limits l = api_limits_default();
    l.max_samples = 2000;
    l.max_batch = 16;
    l.max_sweep_points = 200;
    l.max_table_points = 2000;
    l.max_batch_samples = 4000;
    return l;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    api_limits lim = fuzz_limits();
    api_response r;
    api_handle(FUZZ_ENDPOINT, (const char *)data, size, &lim, &r);
    /* what the service promises of every answer */
    if (r.status != 200 && r.status != 400 && r.status != 422 && r.status != 503) {
        fprintf(stderr, "status %d\n", r.status);
        abort();
    }
    if (r.body.len == 0 || r.body.data[r.body.len - 1] != '\n') {
        abort();
    }
    cJSON *doc = cJSON_ParseWithLength(r.body.data, r.body.len);
    if (doc == NULL || !cJSON_IsObject(doc)) {
        fprintf(stderr, "not JSON: %.200s\n", r.body.data);
        abort();
    }
    if (r.status != 200) {
        const cJSON *st = cJSON_GetObjectItemCaseSensitive(doc, "status");
        if (!cJSON_IsNumber(st) || st->valueint != r.status ||
            !cJSON_IsString(cJSON_GetObjectItemCaseSensitive(doc, "type"))) {
            abort();
        }
    }
    cJSON_Delete(doc);
    api_response_free(&r);
    return 0;
}
