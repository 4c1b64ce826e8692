/* api_tolerance.h - a tolerance study's definition, decoding, sampling and summaries (private). */
#ifndef API_TOLERANCE_H
#define API_TOLERANCE_H

#include "api_endpoints.h"

#define TOL_MAX_PARAMETERS        16
#define TOL_MAX_CORNER_PARAMETERS 12
#define TOL_BINS                  20

typedef struct {
    const char *parameter;
    double minus, plus;
    bool normal;
    double nominal;
} tolerance;

typedef struct {
    tolerance tol[TOL_MAX_PARAMETERS];
    size_t m;
    bool corners;
    size_t count;
    uint64_t seed;
} study;

/* The study's members (tolerances, method, count, seed) into *s, each watched parameter bound in
 * c->dec.watch; a problem for everything wrong, false when there was any. */
bool api_tol_decode_study(api_request_ctx *c, const cJSON *root, study *s);
/* Sample i's value of tolerance j (corners, or the hypercube's unit coordinates u). */
double api_tol_sample_value(const study *s, const double *u, size_t i, size_t j);
/* ,"name":{samples, statistics, percentiles, histogram} of x[0 .. n) (sorted here), or null. */
void api_tol_summary(api_buf *out, const char *name, double *x, size_t n, api_arena *arena);
/* ,"linear":{...}: the first-order estimate from the nominal gradient g (keyed as /v1/plan's). */
void api_tol_linear_estimate(api_buf *out, const study *s, const cJSON *g, double t_nom,
                             bool coupled);

#endif
