/* sync_internal.h - helpers shared by the core's translation units; not part of the API. */
#ifndef SYNC_INTERNAL_H
#define SYNC_INTERNAL_H

#include "sync.h" /* the whole contract: model, design, studies */
#include "sync_assert.h"

#define SYNC_PI 3.14159265358979323846 /* M_PI is not C11 */

/* Whether every v[0 .. n) is finite: what a SYNC_OK result promises of its figures. */
bool sync_all_finite(const double *v, size_t n);

/* x - y, term by term (levels must match). */
sync_combo sync_combo_sub(sync_combo x, const sync_combo *y);

/* Validation issues gathered into a caller's array: the first cap kept, all counted. */
typedef struct {
    sync_issue *out;
    size_t cap, count;
} sync_issue_list;

void sync_issue_add(sync_issue_list *list, sync_issue issue);
/* An issue about a whole field (index SIZE_MAX), with the bound it broke. */
void sync_issue_field(sync_issue_list *list, sync_field field, sync_status reason, double bound);
/* A number that must be finite and > 0: SYNC_ERR_NOT_FINITE or SYNC_ERR_NOT_POSITIVE. */
void sync_issue_positive(sync_issue_list *list, sync_field field, double x);

/*
 * sin(x)/x, (1 - cos x)/x^2 and (x - sin x)/x^3 for |x| < 1, by their Taylor series (through
 * x^20: the next terms are below 1e-19 of the first). A harmonic's integrals are A/w and A/w^2
 * times functions of x = w t that vanish like x and x^2; written with these ratios they are A t
 * and A t^2 times functions near 1/2 or 1, which neither divide by w (A/w^2 overflows for
 * w = 1e-170 while the integral is an ordinary A t^2 / 2) nor lose their digits to underflow.
 */
typedef struct {
    double s1, c2, s3;
} small_x;
small_x sync_small_x_ratios(double x);

/* Sum of a profile's terms at level 0 (value), 1 (first integral) or 2 (second integral). */
double sync_profile_level(const sync_profile *p, int level, double t, bool static_only);
/* The profile's value and first two integrals at n instants t[i], each term evaluated once per
 * instant (harmonic phases once per call): out[i*stride + level], overwritten. */
void sync_profile_sample(const sync_profile *p, const double *t, size_t n, double *out,
                         size_t stride);

/* Value and first integral of a profile at t in one pass; *magnitude += sum of |integrals|. */
void sync_profile_value_integral(const sync_profile *p, double t, bool static_only, double *value,
                                 double *integral1, double *magnitude);

/*
 * Bound on |d^order/dt^order p(t)| over [a, b] for order 0, 1 or 2; +HUGE_VAL where the profile
 * is not that smooth on (a, b) (a table knot inside, for order 2).
 */
double sync_profile_bound(const sync_profile *p, int order, double a, double b, bool static_only);

/*
 * One-sided bounds *lo <= p(t) <= *hi over [a, b] (N*m): tables by their end values and, with a
 * knot inside, their extreme values; polynomials from their Taylor coefficients at a; harmonics
 * by +-|A|. Either may be infinite where a polynomial's bound overflows.
 */
void sync_profile_range(const sync_profile *p, double a, double b, bool static_only, double *lo,
                        double *hi);

/*
 * The same bound, valid on every subinterval of [a, b] that holds no table knot: tables count
 * with their largest value, largest slope and no curvature. One call serves a whole search.
 */
double sync_profile_bound_between_knots(const sync_profile *p, int order, double a, double b);

/* The smallest table knot of the profile strictly after t, or +HUGE_VAL when there is none. */
double sync_profile_next_knot(const sync_profile *p, double t);

/* Number of table knots of the profile in the open interval (a, b). */
size_t sync_profile_knots_between(const sync_profile *p, double a, double b);

/* Whether any term of the profile is harmonic / not constant. */
bool sync_profile_has_harmonic(const sync_profile *p);
bool sync_profile_is_constant(const sync_profile *p, double *sum);

/* Bound on |d^order/dt^order combo| over [a, b] (order 0..2); +HUGE_VAL where unknown. */
double sync_combo_bound(const sync_system *sys, const sync_combo *c, int order, double a, double b);

/* The smallest knot of any of the system's profiles strictly after t (+HUGE_VAL if none). */
double sync_system_next_knot(const sync_system *sys, double t);
size_t sync_system_knots_between(const sync_system *sys, double a, double b);

/* sync_solve_time with the control profile scaled by k >= 0 (the inverse problem's t_s(k)). */
sync_status sync_solve_time_scaled(const sync_system *sys, double horizon, bool static_only,
                                   double k, double *t_s, double *mean_net_torque);

/* A function of t (s) that a search or a polish evaluates, with its context. */
typedef double (*sync_scalar_fn)(const void *ctx, double t);

/*
 * Polishes a root bracketed by g(a) < 0 <= g(b) to full precision: Illinois, with a bisection
 * whenever three steps have not halved the bracket (regula falsi alone can crawl: a root at
 * 2e-51 s bracketed by [0, 0.95] did not move b in 200 steps). SYNC_OK with *root = the final b,
 * where g >= 0, the bracket within 2 ulps of it and the first root of g in (a, b] never passed.
 */
sync_status sync_polish_root(sync_scalar_fn g, const void *ctx, double a, double ga, double b,
                             double gb, double *root);

/* impulse = omega [J_v (r-1) + J_r (r-r1)], the right side of eq. (17). */
double sync_impulse(const sync_system *sys);

/* A function to search or integrate: f, or the product f*g when has_g. */
typedef struct {
    const sync_system *sys;
    sync_combo f, g;
    bool has_g;
    bool linear; /* known to be linear in t (constant loads, levels <= 1): ends suffice */
} sync_target;

double sync_target_eval(const sync_target *tg, double t);

/*
 * Largest value of sign * target over [a, b] (sign +1 or -1), by branch and bound with the
 * derivative bounds; *arg gets where. Sets *approx when the work limit stopped it early.
 * Returns sign * (that largest value), i.e. the max (sign +1) or the min (sign -1) itself.
 */
double sync_extremum(const sync_target *tg, double a, double b, double sign, double *arg,
                     bool *approx);

/* Integral of the target over [a, b] by adaptive Gauss-Kronrod (7, 15); *approx as above. */
double sync_integrate(const sync_target *tg, double a, double b, bool *approx);

/*
 * The independent check: integrates eqs. (1)-(3) with the plan's internal torques from 0 to t_s
 * by Gauss-Kronrod quadrature of the loads' values (the right side depends on t alone), panels
 * ending on table knots. Writes the three speeds (rad/s) at t_s; returns false when
 * SYNC_ODE_MAX_STEPS panels were not enough.
 */
bool sync_ode_check(const sync_plan *plan, double speeds[3]);

#endif
