/* api_tolerance.h - what POST /v1/tolerance's files share: the study as decoded, its failures. */
#ifndef API_TOLERANCE_H
#define API_TOLERANCE_H

#include "api_endpoints.h"

/* One toleranced parameter: its pointer (into the request's own tree), the interval
 * [nominal - minus, nominal + plus] in the parameter's unit, uniform or a normal truncated at
 * the interval's ends (+-3 sd). */
typedef struct {
    const char *parameter;
    double minus, plus;
    bool normal;
    double nominal;
} api_tolerance;

/* Why a sample fails; t_s may still exist (a design check failed). */
enum {
    API_TOL_FAIL_NO_ROOT,
    API_TOL_FAIL_CONTROL_ABOVE_MAX,
    API_TOL_FAIL_WORK_LIMIT,
    API_TOL_FAIL_INVALID,
    API_TOL_FAIL_OUT_OF_RANGE,
    API_TOL_FAIL_BLOCKER,
    API_TOL_FAIL_ENERGY,
    API_TOL_FAIL_POWER,
    API_TOL_FAIL_PRESSURE,
    API_TOL_FAIL_TIME_BUDGET,
    API_TOL_FAIL_SURFACE, /* the coupled model's: over the surface temperature limit */
    API_TOL_FAIL_SLIPS,   /* the coupled model's: the cone cannot hold after t_s */
    API_TOL_FAIL_CLASH,   /* the failures of a shift (a study of shifts only) */
    API_TOL_FAIL_NOT_ENGAGED,
    API_TOL_FAIL_STALL,
    API_TOL_FAIL_BUMP_HIGH,
    API_TOL_FAIL_KINDS
};
#define API_TOL_FAIL_PLAN_KINDS                                                                    \
    (API_TOL_FAIL_TIME_BUDGET + 1) /* those every study of plans counts */
/* The failure kinds' names as the answer writes them, API_TOL_FAIL_KINDS of them (static storage).
 */
extern const char *const api_tolerance_fail_names[API_TOL_FAIL_KINDS];

/* The study as decoded: m tolerances, the hypercube's dimensions, the method, count and seed. */
typedef struct {
    api_tolerance tol[API_MAX_TOLERANCES];
    size_t m;
    size_t dims; /* of the hypercube: m, and one more for a shift's uniform dog position */
    bool corners;
    size_t count;
    uint64_t seed;
} api_tolerance_study;

/* Decodes the study's members (tolerances, method, count, seed) of root into *s, binding each
 * parameter to the request (c's decoder); false with every problem at its pointer in c. */
bool api_tolerance_decode(api_request_ctx *c, const cJSON *root, api_tolerance_study *s);

/* The nominal plan's (or coupled plan's, when coupled is not NULL) gradient, keyed by pointer
 * as /v1/plan writes it; the caller owns it (cJSON_Delete); NULL when it cannot be written. */
cJSON *api_tolerance_nominal_gradient(api_request *req, const sync_plan *plan,
                                      const sync_coupled_plan *coupled);

/* Writes the answer's "linear" member: t_nom's first-order worst case and sd from the gradient g
 * (may be NULL: "complete": false), with each parameter's derivative, sd and share of variance. */
void api_tolerance_linear_estimate(api_buf *out, const api_tolerance_study *s, const cJSON *g,
                                   double t_nom, bool coupled);

#endif
