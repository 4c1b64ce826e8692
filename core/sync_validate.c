/* sync_validate.c - checks a system against eqs. (4)-(6) and the term rules; names every issue. */
#include "sync_internal.h"

#include <float.h>
#include <math.h>
#include <stdint.h>

typedef sync_issue_list issue_list;

void sync_issue_add(issue_list *list, sync_issue issue) {
    if (list->count < list->cap) {
        list->out[list->count] = issue;
    }
    list->count++;
}

void sync_issue_field(issue_list *list, sync_field field, sync_status reason, double bound) {
    sync_issue_add(
        list, (sync_issue){.field = field, .reason = reason, .index = SIZE_MAX, .bound = bound});
}

static void add_term(issue_list *list, sync_load load, size_t term, sync_member member,
                     size_t index, sync_status reason) {
    sync_issue_add(list, (sync_issue){.field = SYNC_FIELD_TERM,
                                      .reason = reason,
                                      .load = load,
                                      .term = term,
                                      .member = member,
                                      .index = index});
}

void sync_issue_at(issue_list *list, sync_field field, sync_status reason, size_t index,
                   double bound) {
    sync_issue_add(list,
                   (sync_issue){.field = field, .reason = reason, .index = index, .bound = bound});
}

void sync_issue_finite(issue_list *list, sync_field field, double x) {
    if (!isfinite(x)) {
        sync_issue_field(list, field, SYNC_ERR_NOT_FINITE, 0.0);
    }
}

void sync_issue_non_negative(issue_list *list, sync_field field, double x) {
    if (!isfinite(x)) {
        sync_issue_field(list, field, SYNC_ERR_NOT_FINITE, 0.0);
    } else if (!(x >= 0.0)) {
        sync_issue_field(list, field, SYNC_ERR_NEGATIVE, 0.0);
    }
}

void sync_issue_positive(issue_list *list, sync_field field, double x) {
    if (!isfinite(x)) {
        sync_issue_field(list, field, SYNC_ERR_NOT_FINITE, 0.0);
    } else if (!(x > 0.0)) {
        sync_issue_field(list, field, SYNC_ERR_NOT_POSITIVE, 0.0);
    }
}

static void check_term_number(issue_list *list, sync_load load, size_t i, sync_member member,
                              size_t index, double x) {
    if (!isfinite(x)) {
        add_term(list, load, i, member, index, SYNC_ERR_NOT_FINITE);
    }
}

static void check_profile(issue_list *list, const sync_profile *p, sync_load load) {
    if (p->count > SYNC_MAX_TERMS) {
        sync_issue_add(list, (sync_issue){.field = SYNC_FIELD_PROFILE,
                                          .reason = SYNC_ERR_TOO_MANY_TERMS,
                                          .load = load,
                                          .index = SIZE_MAX,
                                          .bound = SYNC_MAX_TERMS});
        return;
    }
    for (size_t i = 0; i < p->count; i++) {
        const sync_term *term = &p->terms[i];
        switch (term->kind) {
            case SYNC_TERM_CONSTANT:
                check_term_number(list, load, i, SYNC_MEMBER_VALUE, SIZE_MAX,
                                  term->u.constant.value);
                break;
            case SYNC_TERM_HARMONIC: {
                double w = term->u.harmonic.angular_frequency;
                check_term_number(list, load, i, SYNC_MEMBER_AMPLITUDE, SIZE_MAX,
                                  term->u.harmonic.amplitude);
                if (!isfinite(w)) {
                    add_term(list, load, i, SYNC_MEMBER_ANGULAR_FREQUENCY, SIZE_MAX,
                             SYNC_ERR_NOT_FINITE);
                } else if (!(w > 0.0)) {
                    add_term(list, load, i, SYNC_MEMBER_ANGULAR_FREQUENCY, SIZE_MAX,
                             SYNC_ERR_NOT_POSITIVE);
                }
                check_term_number(list, load, i, SYNC_MEMBER_PHASE, SIZE_MAX,
                                  term->u.harmonic.phase);
                break;
            }
            case SYNC_TERM_POLYNOMIAL: {
                size_t count = term->u.polynomial.count;
                if (count == 0 || count > SYNC_POLY_MAX_DEGREE + 1) {
                    add_term(list, load, i, SYNC_MEMBER_COEFFICIENTS, SIZE_MAX,
                             SYNC_ERR_POLY_DEGREE);
                    break;
                }
                for (size_t k = 0; k < count; k++) {
                    check_term_number(list, load, i, SYNC_MEMBER_COEFFICIENTS, k,
                                      term->u.polynomial.coef[k]);
                }
                break;
            }
            case SYNC_TERM_TABLE: {
                size_t n = term->u.table.n;
                const double *ts = term->u.table.t, *vs = term->u.table.value;
                if (n == 0) {
                    add_term(list, load, i, SYNC_MEMBER_TABLE_T, SIZE_MAX, SYNC_ERR_TABLE_EMPTY);
                }
                if (term->u.table.n_value != n) {
                    add_term(list, load, i, SYNC_MEMBER_TABLE_VALUE_ARRAY, SIZE_MAX,
                             SYNC_ERR_TABLE_LENGTH);
                }
                for (size_t k = 0; k < n; k++) {
                    if (!isfinite(ts[k])) {
                        add_term(list, load, i, SYNC_MEMBER_TABLE_T, k, SYNC_ERR_NOT_FINITE);
                    } else if (k == 0 && ts[0] < 0.0) {
                        add_term(list, load, i, SYNC_MEMBER_TABLE_T, 0,
                                 SYNC_ERR_TABLE_NEGATIVE_TIME);
                    } else if (k > 0 && isfinite(ts[k - 1]) && !(ts[k] > ts[k - 1])) {
                        add_term(list, load, i, SYNC_MEMBER_TABLE_T, k,
                                 SYNC_ERR_TABLE_NOT_INCREASING);
                    }
                }
                for (size_t k = 0; k < term->u.table.n_value; k++) {
                    check_term_number(list, load, i, SYNC_MEMBER_VALUE, k, vs[k]);
                }
                break;
            }
        }
    }
}

/*
 * Quantities made of several members, once each member is valid: the impulse must be a finite
 * normal double (a denormal or zero impulse would give t_s = 0, an infinite one no answer), and
 * so must the final speed r*omega. Each issue is reported on every member the quantity is made of.
 */
static void check_derived(issue_list *list, const sync_system *sys) {
    double jv = sys->inertia_sleeve, jr = sys->inertia_ring, w = sys->omega;
    double r1 = sys->ring_ratio, r = sys->gear_step;
    const double members[] = {jv, jr, w, r1, r};
    for (size_t i = 0; i < sizeof members / sizeof members[0]; i++) {
        if (!isfinite(members[i]) || !(members[i] > 0.0)) {
            return; /* already named as it is */
        }
    }
    if (!(r > 1.0 && r > r1)) {
        return;
    }
    double impulse = sync_impulse(sys);
    if (!(isfinite(impulse) && impulse >= DBL_MIN)) {
        static const sync_field fields[] = {SYNC_FIELD_INERTIA_SLEEVE, SYNC_FIELD_INERTIA_RING,
                                            SYNC_FIELD_OMEGA, SYNC_FIELD_RING_RATIO,
                                            SYNC_FIELD_GEAR_STEP};
        for (size_t i = 0; i < sizeof fields / sizeof fields[0]; i++) {
            sync_issue_field(list, fields[i], SYNC_ERR_IMPULSE_RANGE, impulse);
        }
    }
    double final_speed = r * w;
    if (!isfinite(final_speed)) {
        sync_issue_field(list, SYNC_FIELD_OMEGA, SYNC_ERR_SPEED_RANGE, final_speed);
        sync_issue_field(list, SYNC_FIELD_GEAR_STEP, SYNC_ERR_SPEED_RANGE, final_speed);
    }
}

static void check_synchronizer(issue_list *list, const sync_system *sys) {
    sync_issue_positive(list, SYNC_FIELD_INERTIA_SLEEVE, sys->inertia_sleeve);
    sync_issue_positive(list, SYNC_FIELD_INERTIA_RING, sys->inertia_ring);
    sync_issue_positive(list, SYNC_FIELD_INERTIA_GEAR, sys->inertia_gear);
    sync_issue_positive(list, SYNC_FIELD_OMEGA, sys->omega);
    sync_issue_positive(list, SYNC_FIELD_RING_RATIO, sys->ring_ratio);
    double r = sys->gear_step, r1 = sys->ring_ratio;
    if (!isfinite(r)) {
        sync_issue_field(list, SYNC_FIELD_GEAR_STEP, SYNC_ERR_NOT_FINITE, 0.0);
    } else {
        if (!(r > 1.0)) {
            sync_issue_field(list, SYNC_FIELD_GEAR_STEP, SYNC_ERR_GEAR_STEP_LE_ONE, 1.0);
        }
        if (isfinite(r1) && r1 > 0.0 && !(r > r1)) {
            sync_issue_field(list, SYNC_FIELD_GEAR_STEP, SYNC_ERR_GEAR_STEP_LE_RATIO, r1);
        }
    }
    check_derived(list, sys);
    sync_issue_finite(list, SYNC_FIELD_ANGLE0_SLEEVE, sys->angle0_sleeve);
    sync_issue_finite(list, SYNC_FIELD_ANGLE0_RING, sys->angle0_ring);
    sync_issue_finite(list, SYNC_FIELD_ANGLE0_GEAR, sys->angle0_gear);
    check_profile(list, &sys->vehicle, SYNC_LOAD_VEHICLE);
    check_profile(list, &sys->drag, SYNC_LOAD_DRAG);
}

size_t sync_validate(const sync_system *sys, const sync_options *opt, sync_issue *out, size_t cap) {
    issue_list list = {.out = out, .cap = out == NULL ? 0 : cap, .count = 0};
    if (sys == NULL) {
        return 1;
    }
    check_synchronizer(&list, sys);
    check_profile(&list, &sys->control, SYNC_LOAD_CONTROL);
    if (opt != NULL) {
        if (opt->split != SYNC_SPLIT_CONSTANT && opt->split != SYNC_SPLIT_UNIFORM &&
            opt->split != SYNC_SPLIT_GEAR_STEADY) {
            sync_issue_field(&list, SYNC_FIELD_SPLIT, SYNC_ERR_BAD_SPLIT, 0.0);
        }
        sync_issue_positive(&list, SYNC_FIELD_HORIZON, opt->horizon);
        if (isfinite(opt->horizon) && opt->horizon > SYNC_HORIZON_MAX) {
            sync_issue_field(&list, SYNC_FIELD_HORIZON, SYNC_ERR_ABOVE_LIMIT, SYNC_HORIZON_MAX);
        }
        if (opt->has_control_max) {
            sync_issue_finite(&list, SYNC_FIELD_CONTROL_MAX, opt->control_max);
        }
    }
    return list.count;
}

static void check_constant_profile(issue_list *list, const sync_profile *p, sync_load load) {
    for (size_t i = 0; i < p->count && i < SYNC_MAX_TERMS; i++) {
        if (p->terms[i].kind != SYNC_TERM_CONSTANT) {
            add_term(list, load, i, SYNC_MEMBER_NONE, SIZE_MAX, SYNC_ERR_NOT_CONSTANT);
        }
    }
}

size_t sync_validate_pareto(const sync_system *sys, double control_max, double time_weight,
                            sync_issue *out, size_t cap) {
    issue_list list = {.out = out, .cap = out == NULL ? 0 : cap, .count = 0};
    if (sys == NULL) {
        return 1;
    }
    check_synchronizer(&list, sys);
    check_constant_profile(&list, &sys->vehicle, SYNC_LOAD_VEHICLE);
    check_constant_profile(&list, &sys->drag, SYNC_LOAD_DRAG);
    double load = 0.0, v = 0.0, d = 0.0;
    bool constant = sync_profile_is_constant(&sys->vehicle, &v) &&
                    sync_profile_is_constant(&sys->drag, &d) && list.count == 0;
    load = v + d;
    if (!isfinite(control_max)) {
        sync_issue_field(&list, SYNC_FIELD_CONTROL_MAX, SYNC_ERR_NOT_FINITE, 0.0);
    } else if (!(control_max > 0.0)) {
        sync_issue_field(&list, SYNC_FIELD_CONTROL_MAX, SYNC_ERR_NOT_POSITIVE, 0.0);
    } else if (constant && isfinite(load) && !(control_max > load)) {
        sync_issue_field(&list, SYNC_FIELD_CONTROL_MAX, SYNC_ERR_CONTROL_MAX_LE_LOAD, load);
    }
    if (!isfinite(time_weight) || !(time_weight > 0.0 && time_weight < 1.0)) {
        sync_issue_field(&list, SYNC_FIELD_TIME_WEIGHT, SYNC_ERR_WEIGHT_RANGE, 0.0);
    }
    return list.count;
}

const char *sync_status_name(sync_status status) {
    switch (status) {
        case SYNC_OK:
            return "ok";
        case SYNC_ERR_NOT_FINITE:
            return "not a finite number";
        case SYNC_ERR_NOT_POSITIVE:
            return "not greater than 0";
        case SYNC_ERR_GEAR_STEP_LE_ONE:
            return "gear step not greater than 1";
        case SYNC_ERR_GEAR_STEP_LE_RATIO:
            return "gear step not greater than the ring ratio";
        case SYNC_ERR_POLY_DEGREE:
            return "polynomial degree out of range";
        case SYNC_ERR_TABLE_EMPTY:
            return "empty table";
        case SYNC_ERR_TABLE_LENGTH:
            return "table lengths differ";
        case SYNC_ERR_TABLE_NEGATIVE_TIME:
            return "table starts before 0";
        case SYNC_ERR_TABLE_NOT_INCREASING:
            return "table times not strictly increasing";
        case SYNC_ERR_NOT_CONSTANT:
            return "term not constant";
        case SYNC_ERR_CONTROL_MAX_LE_LOAD:
            return "control_max not above vehicle + drag";
        case SYNC_ERR_WEIGHT_RANGE:
            return "time weight outside (0, 1)";
        case SYNC_ERR_BAD_SPLIT:
            return "unknown split";
        case SYNC_ERR_TOO_MANY_TERMS:
            return "too many terms";
        case SYNC_ERR_ABOVE_LIMIT:
            return "above its limit";
        case SYNC_ERR_IMPULSE_RANGE:
            return "impulse out of range";
        case SYNC_ERR_SPEED_RANGE:
            return "final speed out of range";
        case SYNC_ERR_NEGATIVE:
            return "negative";
        case SYNC_ERR_ANGLE_RANGE:
            return "angle outside (0, pi/2)";
        case SYNC_ERR_EFFICIENCY_RANGE:
            return "efficiency outside (0, 1]";
        case SYNC_ERR_COUNT_RANGE:
            return "count out of range";
        case SYNC_ERR_NEEDS_THERMAL:
            return "friction depends on temperature without a thermal model";
        case SYNC_ERR_NEEDS_WIDTH:
            return "needs the cones' width";
        case SYNC_ERR_SHARE_RANGE:
            return "share outside [0, 1]";
        case SYNC_ERR_BELOW_ABSOLUTE_ZERO:
            return "below absolute zero";
        case SYNC_ERR_NO_ROOT:
            return "no root in horizon";
        case SYNC_ERR_WORK_LIMIT:
            return "work limit reached";
        case SYNC_ERR_CONTROL_ABOVE_MAX:
            return "control above control_max";
        case SYNC_ERR_INVALID:
            return "invalid input";
        case SYNC_ERR_ARGUMENT:
            return "bad argument";
        case SYNC_ERR_TANGENT_ROOT:
            return "touching root: no derivative";
        case SYNC_ERR_RANGE:
            return "result out of the range of double precision";
        case SYNC_ERR_CONTROL_NEGATIVE:
            return "control negative before the target";
        case SYNC_ERR_TARGET_UNREACHABLE:
            return "target unreachable";
        case SYNC_ERR_NO_MEMORY:
            return "out of memory";
        case SYNC_ERR_STOPPED:
            return "stopped by the caller";
    }
    return "unknown status";
}
