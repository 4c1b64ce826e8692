/* sync_numeric.c - combinations of profiles, global extrema, adaptive quadrature, the ODE check. */
#include "sync_internal.h"

#include <float.h>
#include <math.h>

/* ---- Combinations ---------------------------------------------------------------------------- */

double sync_combo_eval(const sync_system *sys, const sync_combo *c, double t) {
    double v = c->c0 + t * (c->c1 + t * c->c2);
    if (c->k_control != 0.0) {
        v += c->k_control * sync_profile_level(&sys->control, c->level, t, false);
    }
    if (c->k_vehicle != 0.0) {
        v += c->k_vehicle * sync_profile_level(&sys->vehicle, c->level, t, false);
    }
    if (c->k_drag != 0.0) {
        v += c->k_drag * sync_profile_level(&sys->drag, c->level, t, false);
    }
    return v;
}

void sync_loads_sample(const sync_system *sys, const double *t, size_t n, double *loads) {
    sync_profile_sample(&sys->control, t, n, loads, 9);
    sync_profile_sample(&sys->vehicle, t, n, loads + 3, 9);
    sync_profile_sample(&sys->drag, t, n, loads + 6, 9);
}

/* Bound on |d^order/dt^order| of a profile's level-th integral over [a, b]; with between_knots,
 * valid on the knot-free subintervals of [a, b] (see sync_profile_bound_between_knots). */
static double level_bound(const sync_profile *p, int level, int order, double a, double b,
                          bool between_knots) {
    int d = order - level;
    if (d >= 0) {
        if (d > 2) {
            return HUGE_VAL;
        }
        return between_knots ? sync_profile_bound_between_knots(p, d, a, b)
                             : sync_profile_bound(p, d, a, b, false);
    }
    double h = b - a;
    double b0 = between_knots ? sync_profile_bound_between_knots(p, 0, a, b)
                              : sync_profile_bound(p, 0, a, b, false);
    if (d == -1) {
        return fabs(sync_profile_level(p, level - order, a, false)) + h * b0;
    }
    return fabs(sync_profile_level(p, 2, a, false)) + h * fabs(sync_profile_level(p, 1, a, false)) +
           0.5 * h * h * b0;
}

static double combo_bound(const sync_system *sys, const sync_combo *c, int order, double a,
                          double b, bool between_knots) {
    double poly;
    if (order == 0) {
        double pa = c->c0 + a * (c->c1 + a * c->c2), pb = c->c0 + b * (c->c1 + b * c->c2);
        poly = fmax(fabs(pa), fabs(pb));
        if (c->c2 != 0.0) {
            double v = -c->c1 / (2.0 * c->c2);
            if (v > a && v < b) {
                poly = fmax(poly, fabs(c->c0 + v * (c->c1 + v * c->c2)));
            }
        }
    } else if (order == 1) {
        poly = fmax(fabs(c->c1 + 2.0 * c->c2 * a), fabs(c->c1 + 2.0 * c->c2 * b));
    } else {
        poly = order == 2 ? fabs(2.0 * c->c2) : 0.0;
    }
    double sum = poly;
    if (c->k_control != 0.0) {
        sum +=
            fabs(c->k_control) * level_bound(&sys->control, c->level, order, a, b, between_knots);
    }
    if (c->k_vehicle != 0.0) {
        sum +=
            fabs(c->k_vehicle) * level_bound(&sys->vehicle, c->level, order, a, b, between_knots);
    }
    if (c->k_drag != 0.0) {
        sum += fabs(c->k_drag) * level_bound(&sys->drag, c->level, order, a, b, between_knots);
    }
    return isnan(sum) ? HUGE_VAL : sum;
}

bool sync_all_finite(const double *v, size_t n) {
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(v[i])) {
            return false;
        }
    }
    return true;
}

double sync_combo_bound(const sync_system *sys, const sync_combo *c, int order, double a,
                        double b) {
    return combo_bound(sys, c, order, a, b, false);
}

double sync_target_eval(const sync_target *tg, double t) {
    double f = sync_combo_eval(tg->sys, &tg->f, t);
    return tg->has_g ? f * sync_combo_eval(tg->sys, &tg->g, t) : f;
}

static double safe_mul(double x, double y) {
    double p = x * y;
    return isnan(p) ? HUGE_VAL : p;
}

/* Bound on the order-th derivative of the target on the knot-free subintervals of [a, b]. */
static double target_bound(const sync_target *tg, int order, double a, double b) {
    const sync_system *s = tg->sys;
    double f0 = combo_bound(s, &tg->f, 0, a, b, true);
    if (!tg->has_g) {
        return order == 0 ? f0 : combo_bound(s, &tg->f, order, a, b, true);
    }
    double g0 = combo_bound(s, &tg->g, 0, a, b, true);
    if (order == 0) {
        return safe_mul(f0, g0);
    }
    double f1 = combo_bound(s, &tg->f, 1, a, b, true);
    double g1 = combo_bound(s, &tg->g, 1, a, b, true);
    if (order == 1) {
        return safe_mul(f1, g0) + safe_mul(f0, g1);
    }
    double f2 = combo_bound(s, &tg->f, 2, a, b, true);
    double g2 = combo_bound(s, &tg->g, 2, a, b, true);
    return safe_mul(f2, g0) + 2.0 * safe_mul(f1, g1) + safe_mul(f0, g2);
}

/* ---- Global extremum by branch and bound ----------------------------------------------------- */

#define EXT_HEAP_CAP     SYNC_EXTREMUM_HEAP
#define EXT_SEED_KNOTS   SYNC_EXTREMUM_SEED_KNOTS
#define EXT_SEED_UNIFORM 8

typedef struct {
    double a, b, fa, fb, ub;
} ext_interval;

typedef struct {
    ext_interval items[EXT_HEAP_CAP];
    size_t n;
} ext_heap;

/* What sync_limits.h says of the search's stack frame. */
_Static_assert(sizeof(ext_interval) == 40 &&
                   sizeof(ext_heap) + sizeof(double) * (EXT_SEED_KNOTS + EXT_SEED_UNIFORM + 2) <=
                       SYNC_FRAME_MAX,
               "the search's heap and seeds fit SYNC_FRAME_MAX");

static bool heap_push(ext_heap *h, ext_interval iv) {
    if (h->n >= EXT_HEAP_CAP) {
        return false;
    }
    size_t i = h->n++;
    while (i > 0) {
        size_t parent = (i - 1) / 2;
        if (h->items[parent].ub >= iv.ub) {
            break;
        }
        h->items[i] = h->items[parent];
        i = parent;
    }
    h->items[i] = iv;
    return true;
}

static ext_interval heap_pop(ext_heap *h) {
    ext_interval top = h->items[0], last = h->items[--h->n];
    size_t i = 0;
    for (;;) {
        size_t l = 2 * i + 1, r = l + 1, m = i;
        double mub = last.ub;
        if (l < h->n && h->items[l].ub > mub) {
            m = l;
            mub = h->items[l].ub;
        }
        if (r < h->n && h->items[r].ub > mub) {
            m = r;
        }
        if (m == i) {
            break;
        }
        h->items[i] = h->items[m];
        i = m;
    }
    if (h->n > 0) {
        h->items[i] = last;
    }
    return top;
}

/* Derivative bounds of one search, taken once over its whole interval. */
typedef struct {
    const sync_target *tg;
    double l1, l2;    /* |f'| and, between knots, |f''| */
    bool knot_checks; /* intervals may hold knots (too many to seed): check each */
} ext_bounds;

/* Upper bound of sign*f over [a, b] from its ends and the derivative bounds. */
static double interval_ub(const ext_bounds *eb, double a, double b, double fa, double fb) {
    double h = b - a;
    double ub = 0.5 * (fa + fb) + 0.5 * eb->l1 * h;
    if (!eb->knot_checks || sync_system_knots_between(eb->tg->sys, a, b) == 0) {
        ub = fmin(ub, fmax(fa, fb) + 0.125 * eb->l2 * h * h);
    }
    return isnan(ub) ? HUGE_VAL : ub;
}

double sync_extremum(const sync_target *tg, double a, double b, double sign, double *arg,
                     bool *approx) {
    ext_heap heap;
    heap.n = 0;
    double best = -HUGE_VAL, best_t = a, scale = 0.0;
    int evals = 0;
    if (tg->linear) {
        double fa = sign * sync_target_eval(tg, a), fb = sign * sync_target_eval(tg, b);
        if (arg != NULL) {
            *arg = fb > fa ? b : a;
        }
        return sign * fmax(fa, fb);
    }
    size_t knots = sync_system_knots_between(tg->sys, a, b);
    ext_bounds eb = {tg, target_bound(tg, 1, a, b), target_bound(tg, 2, a, b),
                     knots > EXT_SEED_KNOTS};
    if (knots == 0 && eb.l2 == 0.0) { /* linear: the larger end */
        double fa = sign * sync_target_eval(tg, a), fb = sign * sync_target_eval(tg, b);
        if (arg != NULL) {
            *arg = fb > fa ? b : a;
        }
        return sign * fmax(fa, fb);
    }
    /* Seed: the ends, table knots inside (when few), and a uniform split. */
    double points[EXT_SEED_KNOTS + EXT_SEED_UNIFORM + 2];
    size_t np = 0;
    points[np++] = a;
    if (knots > 0 && knots <= EXT_SEED_KNOTS) {
        for (double k = sync_system_next_knot(tg->sys, a); k < b && np < EXT_SEED_KNOTS + 1;
             k = sync_system_next_knot(tg->sys, k)) {
            SYNC_ASSERT(k > points[np - 1]); /* progress: knots strictly increase */
            points[np++] = k;
        }
    } else {
        for (int i = 1; i < EXT_SEED_UNIFORM; i++) {
            points[np++] = a + (b - a) * (double)i / EXT_SEED_UNIFORM;
        }
    }
    points[np++] = b;
    double prev_t = points[0], prev_f = sign * sync_target_eval(tg, prev_t);
    evals++;
    best = prev_f;
    best_t = prev_t;
    scale = fabs(prev_f);
    for (size_t i = 1; i < np; i++) {
        double t = points[i], f = sign * sync_target_eval(tg, t);
        evals++;
        scale = fmax(scale, fabs(f));
        if (f > best) {
            best = f;
            best_t = t;
        }
        if (t > prev_t) {
            ext_interval iv = {prev_t, t, prev_f, f, interval_ub(&eb, prev_t, t, prev_f, f)};
            if (!heap_push(&heap, iv)) {
                *approx = true;
            }
        }
        prev_t = t;
        prev_f = f;
    }
    while (heap.n > 0) {
        ext_interval iv = heap_pop(&heap);
        double tol = SYNC_EXTREMUM_RTOL * fmax(scale, DBL_MIN);
        if (iv.ub <= best + tol) {
            break;
        }
        double m = 0.5 * (iv.a + iv.b);
        if (!(m > iv.a && m < iv.b)) {
            continue; /* cannot split further: its ends are known */
        }
        if (evals >= SYNC_EXTREMUM_MAX_EVALS || heap.n + 2 > EXT_HEAP_CAP) {
            *approx = true;
            break;
        }
        double fm = sign * sync_target_eval(tg, m);
        evals++; /* the loop is bounded by SYNC_EXTREMUM_MAX_EVALS and the heap's room */
        SYNC_ASSERT(evals <= SYNC_EXTREMUM_MAX_EVALS && heap.n + 2 <= EXT_HEAP_CAP);
        scale = fmax(scale, fabs(fm));
        if (fm > best) {
            best = fm;
            best_t = m;
        }
        heap_push(&heap, (ext_interval){iv.a, m, iv.fa, fm, interval_ub(&eb, iv.a, m, iv.fa, fm)});
        heap_push(&heap, (ext_interval){m, iv.b, fm, iv.fb, interval_ub(&eb, m, iv.b, fm, iv.fb)});
    }
    if (arg != NULL) {
        *arg = best_t;
    }
    return sign * best;
}

/* ---- Adaptive Gauss-Kronrod (7, 15) quadrature ----------------------------------------------- */

static const double gk_x[8] = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
static const double gk_wk[8] = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
static const double gk_wg[4] = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

typedef struct {
    double a, b, value, err, abs_value;
} quad_interval;

static quad_interval gk15(const sync_target *tg, double a, double b) {
    double c = 0.5 * (a + b), h = 0.5 * (b - a);
    double fc = sync_target_eval(tg, c);
    double k = gk_wk[7] * fc, g = gk_wg[3] * fc, ak = gk_wk[7] * fabs(fc);
    for (int j = 0; j < 7; j++) {
        double dx = h * gk_x[j];
        double f1 = sync_target_eval(tg, c - dx), f2 = sync_target_eval(tg, c + dx);
        k += gk_wk[j] * (f1 + f2);
        ak += gk_wk[j] * (fabs(f1) + fabs(f2));
        if (j % 2 == 1) {
            g += gk_wg[j / 2] * (f1 + f2);
        }
    }
    return (quad_interval){a, b, k * h, fabs((k - g) * h), ak * fabs(h)};
}

#define QUAD_SEED_KNOTS   SYNC_QUADRATURE_SEED_KNOTS
#define QUAD_SEED_UNIFORM 4
_Static_assert(sizeof(quad_interval) * SYNC_QUADRATURE_MAX_INTERVALS <= SYNC_FRAME_MAX,
               "a quadrature's intervals fit SYNC_FRAME_MAX");

double sync_integrate(const sync_target *tg, double a, double b, bool *approx) {
    quad_interval ivs[SYNC_QUADRATURE_MAX_INTERVALS];
    size_t n = 0;
    if (!(b > a)) {
        return 0.0;
    }
    size_t knots = sync_system_knots_between(tg->sys, a, b);
    double prev = a;
    if (knots > 0 && knots <= QUAD_SEED_KNOTS) {
        for (double k = sync_system_next_knot(tg->sys, a); k < b;
             k = sync_system_next_knot(tg->sys, k)) {
            SYNC_ASSERT(k > prev); /* progress: knots strictly increase */
            if (NEVER(n + 1 >= SYNC_QUADRATURE_MAX_INTERVALS)) {
                break; /* more knots than counted: keep to the array */
            }
            ivs[n++] = gk15(tg, prev, k);
            prev = k;
        }
    } else {
        for (int i = 1; i < QUAD_SEED_UNIFORM; i++) {
            double t = a + (b - a) * (double)i / QUAD_SEED_UNIFORM;
            ivs[n++] = gk15(tg, prev, t);
            prev = t;
        }
    }
    ivs[n++] = gk15(tg, prev, b);
    for (;;) {
        double total = 0.0, err = 0.0, abs_total = 0.0;
        size_t worst = 0;
        for (size_t i = 0; i < n; i++) {
            total += ivs[i].value;
            err += ivs[i].err;
            abs_total += ivs[i].abs_value;
            if (ivs[i].err > ivs[worst].err) {
                worst = i;
            }
        }
        if (err <= SYNC_QUADRATURE_RTOL * abs_total || err <= DBL_MIN) {
            return total;
        }
        double m = 0.5 * (ivs[worst].a + ivs[worst].b);
        if (n >= SYNC_QUADRATURE_MAX_INTERVALS || !(m > ivs[worst].a && m < ivs[worst].b)) {
            *approx = true;
            return total;
        }
        double hi = ivs[worst].b;
        ivs[worst] = gk15(tg, ivs[worst].a, m);
        ivs[n++] = gk15(tg, m, hi); /* progress: one more interval, at most the limit */
        SYNC_ASSERT(n <= SYNC_QUADRATURE_MAX_INTERVALS);
    }
}

/* ---- The independent check: eqs. (1)-(3) integrated by Gauss-Kronrod quadrature ------------ */

/*
 * The right side of eqs. (1)-(3) depends on t alone (the split's torques are combinations of the
 * loads' values), so integrating the equations of motion from 0 to t_s is quadrature of the three
 * load profiles' values: omega_i(t_s) = omega_i(0) + (1/J_i) * integral of body i's net torque.
 * The check evaluates only the loads' values (level 0, never the closed-form integrals that t_s,
 * the speeds and the angles come from): two-point Gauss-Legendre from knot to knot when every
 * term is a cubic or less between knots (exact), else Gauss-Kronrod (7, 15) on panels that end
 * on every table knot and span at most one period of the fastest harmonic, halving a panel until
 * the Kronrod-Gauss difference, carried through to each body's speed, is within its share of
 * SYNC_ODE_RTOL * r omega. A wrong closed form, root or split shows up as a residual far above
 * that tolerance.
 */

/* Whether every term is a polynomial of degree <= 3 between knots (constants, tables, short
 * polynomials): then two-point Gauss-Legendre is exact on each knot-free panel. */
static bool cubic_between_knots(const sync_profile *p) {
    for (size_t i = 0; i < p->count; i++) {
        const sync_term *t = &p->terms[i];
        if (t->kind == SYNC_TERM_HARMONIC ||
            (t->kind == SYNC_TERM_POLYNOMIAL && t->u.polynomial.count > 4)) {
            return false;
        }
    }
    return true;
}

/* Two-point Gauss-Legendre integrals of the three loads' values over [a, b]: exact for cubics. */
static void check_panel_exact(const sync_system *sys, double a, double b, double k[3]) {
    static const double node = 0.577350269189625764509148780501957; /* 1 / sqrt(3) */
    double c = 0.5 * (a + b), h = 0.5 * (b - a);
    double t[2] = {c - h * node, c + h * node};
    for (int p = 0; p < 3; p++) {
        k[p] = 0.0;
    }
    for (int j = 0; j < 2; j++) {
        k[0] += sync_profile_level(&sys->control, 0, t[j], false);
        k[1] += sync_profile_level(&sys->vehicle, 0, t[j], false);
        k[2] += sync_profile_level(&sys->drag, 0, t[j], false);
    }
    for (int p = 0; p < 3; p++) {
        k[p] *= h;
    }
}

static double fastest_harmonic(const sync_profile *p, double w) {
    for (size_t i = 0; i < p->count; i++) {
        if (p->terms[i].kind == SYNC_TERM_HARMONIC) {
            w = fmax(w, fabs(p->terms[i].u.harmonic.angular_frequency));
        }
    }
    return w;
}

/* Kronrod integrals of the three loads' values over [a, b] and |Kronrod - Gauss| of each. */
static void check_panel(const sync_system *sys, double a, double b, double k[3], double err[3]) {
    double c = 0.5 * (a + b), h = 0.5 * (b - a);
    double kron[3] = {0, 0, 0}, gauss[3] = {0, 0, 0};
    for (int j = 0; j < 15; j++) {
        int idx = j < 8 ? j : 14 - j;
        double t = j < 8 ? c - h * gk_x[idx] : c + h * gk_x[idx];
        double v[3] = {sync_profile_level(&sys->control, 0, t, false),
                       sync_profile_level(&sys->vehicle, 0, t, false),
                       sync_profile_level(&sys->drag, 0, t, false)};
        for (int p = 0; p < 3; p++) {
            kron[p] += gk_wk[idx] * v[p];
            if (idx % 2 == 1) { /* the Gauss nodes: x[1], x[3], x[5] and the centre x[7] */
                gauss[p] += gk_wg[idx / 2] * v[p];
            }
        }
    }
    for (int p = 0; p < 3; p++) {
        k[p] = h * kron[p];
        err[p] = h * fabs(kron[p] - gauss[p]);
    }
}

bool sync_ode_check(const sync_plan *plan, double speeds[3]) {
    const sync_system *sys = plan->sys;
    const sync_combo *s = &plan->m_s, *r = &plan->m_r;
    /* body i's net torque = c0[i] + sum_p coef[i][p] * load_p (control, vehicle, drag) */
    const double c0[3] = {s->c0, r->c0 - s->c0, -r->c0};
    const double coef[3][3] = {
        {s->k_control + 1.0, s->k_vehicle - 1.0, s->k_drag},
        {r->k_control - s->k_control, r->k_vehicle - s->k_vehicle, r->k_drag - s->k_drag},
        {-r->k_control, -r->k_vehicle, -1.0 - r->k_drag}};
    const double inertia[3] = {sys->inertia_sleeve, sys->inertia_ring, sys->inertia_gear};
    const double omega0[3] = {sys->omega, sys->ring_ratio * sys->omega,
                              sys->gear_step * sys->omega};
    double t_end = plan->t_s, tol = SYNC_ODE_RTOL * plan->speed_final;
    double w = fastest_harmonic(&sys->control,
                                fastest_harmonic(&sys->vehicle, fastest_harmonic(&sys->drag, 0)));
    double h_max = w > 0.0 ? fmin(t_end, 2.0 * SYNC_PI / w) : t_end;
    double integral[3] = {0, 0, 0}, t = 0.0, h = h_max;
    bool exact = cubic_between_knots(&sys->control) && cubic_between_knots(&sys->vehicle) &&
                 cubic_between_knots(&sys->drag);
    for (int panels = 0; t < t_end; panels++) {
        if (panels >= SYNC_ODE_MAX_STEPS) {
            return false;
        }
        double knot = fmin(t_end, sync_system_next_knot(sys, t));
        double b = fmin(t + h, knot);
        if (!(b > t)) {
            return false;
        }
        if (knot - b < 1e-3 * h) { /* no sliver before a knot */
            b = knot;
        }
        double k[3], err[3] = {0, 0, 0};
        if (exact) {
            check_panel_exact(sys, t, b, k);
        } else {
            check_panel(sys, t, b, k, err);
        }
        bool ok = true; /* a NaN error fails its test below; a NaN or inf integral shows in the
                           speeds, which the plan checks */
        for (int i = 0; i < 3 && ok; i++) {
            double e = 0.0;
            for (int p = 0; p < 3; p++) {
                e += fabs(coef[i][p]) * err[p];
            }
            ok = e / inertia[i] <= tol * (b - t) / t_end;
        }
        if (!ok) {
            /* a panel is accepted only when it met its share of the tolerance: one that did not
             * is halved, down to 64 ulps of where it ends (relative, so that a t_s of 1e-12 s
             * is checked as closely as one of 1 s); one that still fails there cannot be
             * checked to SYNC_ODE_RTOL (rounding noise swamps the estimate): the check is
             * incomplete, never passed */
            if (b - t > 64.0 * DBL_EPSILON * b) {
                h = 0.5 * (b - t);
                continue;
            }
            return false;
        }
        for (int p = 0; p < 3; p++) {
            integral[p] += k[p];
        }
        SYNC_ASSERT(b > t); /* progress: each accepted panel moves t; the panels are counted */
        t = b;
        h = fmin(h_max, 2.0 * h);
    }
    for (int i = 0; i < 3; i++) {
        double net = c0[i] * t_end;
        for (int p = 0; p < 3; p++) {
            net += coef[i][p] * integral[p];
        }
        speeds[i] = omega0[i] + net / inertia[i];
    }
    return true;
}
