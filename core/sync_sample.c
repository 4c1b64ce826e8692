/* sync_sample.c - a seeded generator, Latin hypercubes, a truncated normal and sample summaries. */
#include "sync_internal.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

void sync_rng_seed(sync_rng *r, uint64_t seed) {
    r->state = seed;
}

uint64_t sync_rng_next(sync_rng *r) {
    uint64_t z = (r->state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

double sync_rng_uniform(sync_rng *r) {
    return ((double)(sync_rng_next(r) >> 11) + 0.5) * 0x1p-53;
}

/* A uniform index in [0, n) without modulo bias (Lemire's rejection on the top 64 bits). */
static size_t below(sync_rng *r, size_t n) {
    uint64_t bound = (uint64_t)n, threshold = (0 - bound) % bound;
    for (;;) {
        uint64_t x = sync_rng_next(r);
        if (x >= threshold) {
            return (size_t)(x % bound);
        }
    }
}

void sync_latin_hypercube(sync_rng *r, size_t n, size_t m, double *u, size_t *perm) {
    for (size_t j = 0; j < m; j++) {
        for (size_t i = 0; i < n; i++) {
            perm[i] = i;
        }
        for (size_t i = n; i > 1; i--) { /* Fisher-Yates */
            size_t k = below(r, i), t = perm[i - 1];
            perm[i - 1] = perm[k];
            perm[k] = t;
        }
        for (size_t i = 0; i < n; i++) {
            u[i * m + j] = ((double)perm[i] + sync_rng_uniform(r)) / (double)n;
        }
    }
}

static double std_normal_cdf(double z) {
    return 0.5 * erfc(-z / sqrt(2.0));
}

double sync_truncated_normal_quantile(double u) {
    double lo_p = std_normal_cdf(-3.0), hi_p = std_normal_cdf(3.0);
    double p = lo_p + u * (hi_p - lo_p), a = -3.0, b = 3.0;
    for (int i = 0; i < 60 && b - a > 1e-15; i++) {
        double mid = 0.5 * (a + b);
        *(std_normal_cdf(mid) < p ? &a : &b) = mid;
    }
    return 0.5 * (a + b);
}

double sync_truncated_normal_sd(void) {
    double phi3 = exp(-4.5) / sqrt(2.0 * SYNC_PI),
           mass = std_normal_cdf(3.0) - std_normal_cdf(-3.0);
    return sqrt(1.0 - 2.0 * 3.0 * phi3 / mass);
}

static int by_value(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double percentile(const double *x, size_t n, double p) {
    double h = (double)(n - 1) * p, f = floor(h);
    size_t i = (size_t)f;
    return i + 1 < n ? x[i] + (h - f) * (x[i + 1] - x[i]) : x[n - 1];
}

void sync_summarize(double *x, size_t n, sync_summary *out) {
    qsort(x, n, sizeof *x, by_value);
    double sum = 0.0;
    for (size_t i = 0; i < n; i++) {
        sum += x[i];
    }
    double mean = sum / (double)n, ss = 0.0;
    for (size_t i = 0; i < n; i++) {
        ss += (x[i] - mean) * (x[i] - mean);
    }
    *out = (sync_summary){.min = x[0],
                          .max = x[n - 1],
                          .mean = mean,
                          .sd = n > 1 ? sqrt(ss / (double)(n - 1)) : 0.0,
                          .p1 = percentile(x, n, 0.01),
                          .p5 = percentile(x, n, 0.05),
                          .p50 = percentile(x, n, 0.50),
                          .p95 = percentile(x, n, 0.95),
                          .p99 = percentile(x, n, 0.99)};
}

void sync_histogram(const double *sorted, size_t n, size_t bins, double *edges, size_t *counts) {
    double lo = sorted[0], hi = sorted[n - 1], w = (hi - lo) / (double)bins;
    for (size_t b = 0; b <= bins; b++) {
        edges[b] = b == bins ? hi : lo + w * (double)b;
    }
    for (size_t b = 0; b < bins; b++) {
        counts[b] = 0;
    }
    for (size_t i = 0; i < n; i++) {
        size_t b = w > 0.0 ? (size_t)((sorted[i] - lo) / w) : 0;
        counts[b < bins ? b : bins - 1]++;
    }
}
