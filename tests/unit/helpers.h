/* helpers.h - small builders and independent references (quadrature, finite differences) for tests.
 */
#ifndef TEST_HELPERS_H
#define TEST_HELPERS_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#include "../../api/api.h"
#include "../../core/sync.h"

#include <cjson/cJSON.h>

/* Fails the test unless |actual - expected| <= rtol * max(|expected|, scale_floor). */
#define assert_close(actual, expected, rtol)                                                       \
    test_assert_close((actual), (expected), (rtol), 0.0, #actual, __FILE__, __LINE__)
#define assert_close_abs(actual, expected, rtol, floor)                                            \
    test_assert_close((actual), (expected), (rtol), (floor), #actual, __FILE__, __LINE__)
void test_assert_close(double actual, double expected, double rtol, double floor, const char *what,
                       const char *file, int line);

/* The contract's example synchronizer with the given profiles (which it points to). */
sync_system test_system(sync_profile vehicle, sync_profile drag, sync_profile control);
sync_term test_constant(double c);
sync_term test_harmonic(double amplitude, double w, double phase);
sync_term test_polynomial(size_t count, const double *coef);
/* A table over caller-owned arrays; cum must hold 2n doubles. Prepared. */
sync_term test_table(size_t n, const double *t, const double *v, double *cum);
sync_options test_options(sync_split split);

/* Adaptive Simpson quadrature of f over [a, b] to tol relative to the integral of |f|
 * (independent of the core's Gauss-Kronrod). */
double test_integrate(double (*f)(void *, double), void *ctx, double a, double b, double tol);

/* A deterministic pseudo-random generator (xorshift64*) for reproducible random cases. */
typedef struct {
    uint64_t s;
} test_rng;
uint64_t test_rng_next(test_rng *r);
double test_rng_uniform(test_rng *r, double lo, double hi);

/* Answers body at endpoint ep through the JSON API (printing a refusal's document); *status gets
 * the HTTP status. The answer is the caller's (cJSON_Delete). */
cJSON *test_ask(api_endpoint ep, const char *body, int *status);

/* The bytes of a file, NUL-terminated (*n without the NUL, when n is not NULL); the caller
 * frees them. Fails the test when the file cannot be read. */
char *test_read_file(const char *path, size_t *n);

/* The number at a dotted path of a document ("results.0.plan.t_s": array indices as numbers);
 * fails the test when it is absent or not a number. */
double test_num(const cJSON *doc, const char *path);

/* Asks ep for body and fails the test unless the answer is a 422 whose errors name pointer
 * (case is the caller's index, for the message). */
void test_expect_problem(api_endpoint ep, const char *body, const char *pointer, size_t which);

/* Whether an answer's top-level warnings hold one of this code. */
bool test_has_warning(const cJSON *doc, const char *code);

#endif
