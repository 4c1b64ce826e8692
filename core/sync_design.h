/* sync_design.h - design inputs: shift force and cones to control torque, cone heat, blocking. */
#ifndef SYNC_DESIGN_H
#define SYNC_DESIGN_H

#include "sync_model.h"

/* ---- Design inputs: shift force, cones, blocker ring (sync_design.c) ---------------------------
 */

/*
 * How a shift force becomes the control torque, and what the blocker ring and the cones must
 * bear. The axial force on the sleeve is F(t) = shift_force(t) * ratio * efficiency; n identical
 * cones in series of mean radius R_m, half-angle alpha and friction mu give the control torque
 * M_F(t) = n mu F(t) R_m / sin(alpha). The blocker's chamfer (angle beta from the axial direction,
 * pitch radius R_b, friction mu_b) turns F into the index torque
 * T_i(t) = F(t) R_b (1 - mu_b tan beta) / (mu_b + tan beta).
 */
typedef struct {
    double ratio, efficiency; /* linkage: ratio > 0, efficiency in (0, 1] */
    double cone_count;        /* n: an integer from 1 to SYNC_MAX_CONES (a double, so that it can
                                 be swept and checked like any member) */
    double mean_radius;       /* R_m, m, > 0 */
    double half_angle;        /* alpha, rad, in (0, pi/2) */
    double friction;          /* mu, dynamic, > 0 */
    bool has_width;
    double width; /* b, m, > 0: face width along the cone, for the per-area figures */
    bool has_blocker;
    double chamfer_angle;    /* beta, rad, in (0, pi/2), from the axial direction */
    double pitch_radius;     /* R_b, m, > 0 */
    double blocker_friction; /* mu_b >= 0 */
    bool has_energy_limit, has_power_limit, has_pressure_limit;
    double energy_limit;   /* J/m^2, > 0: allowed cone energy per area */
    double power_limit;    /* W/m^2, > 0: allowed peak friction power per area */
    double pressure_limit; /* Pa, > 0: allowed contact pressure */
} sync_actuation;

/* Checks the members of an actuation (ranges above); issues as sync_validate, fields
 * SYNC_FIELD_LINKAGE_RATIO .. SYNC_FIELD_LIMIT_PRESSURE. Returns how many there are in all. */
size_t sync_validate_actuation(const sync_actuation *a, sync_issue *out, size_t cap);

/* n mu R_m / sin(alpha): N*m of cone torque per N of axial force. */
double sync_cone_torque_per_newton(const sync_actuation *a);
/* The same per N of shift force (times ratio * efficiency): the control profile's scale. */
double sync_control_per_shift_newton(const sync_actuation *a);
/* sin(alpha) 2 pi R_m b (m^2), for an actuation with a width: the contact pressure of each cone
 * is the axial force over it, so a pressure limit p caps the force at p times it. */
double sync_cone_pressure_area(const sync_actuation *a);
/* R_b (1 - mu_b tan beta) / (mu_b + tan beta): N*m of index torque per N of axial force; <= 0
 * when the chamfer is self-locking (the sleeve could not pass even after synchronization). */
double sync_index_torque_per_newton(const sync_actuation *a);

/* Sum of J_k ratio_k^2 (kg*m^2): components reflected to the synchronizer's axis. */
double sync_reflected_inertia(const double *inertia, const double *ratio, size_t n);

/* Warnings of a design, as bits of sync_design.warnings. */
typedef enum {
    SYNC_DESIGN_OVER_ENERGY = 1u << 0,   /* energy per area above its limit */
    SYNC_DESIGN_OVER_POWER = 1u << 1,    /* peak power per area above its limit */
    SYNC_DESIGN_OVER_PRESSURE = 1u << 2, /* peak pressure above its limit */
    SYNC_DESIGN_INDEXES_EARLY = 1u << 3, /* S < 1: the sleeve passes before sync: a clash */
    SYNC_DESIGN_SELF_LOCKING = 1u << 4,  /* 1 - mu_b tan beta <= 0 */
    SYNC_DESIGN_APPROXIMATE = 1u << 5    /* an integral or extremum hit its work limit */
} sync_design_warning;

/* What the cones and the blocker ring see over [0, t_s] of a solved plan. */
typedef struct {
    double torque_per_newton;                      /* n mu R_m / sin(alpha), N*m/N */
    double control_mean, control_max, control_min; /* M_F over [0, t_s], N*m */
    double force_mean, force_max;                  /* axial force F, N */
    double friction_work;               /* W_c = integral of M_F (w_g - w_s) over [0, t_s], J */
    double power_peak, power_peak_time; /* max of M_F (w_g - w_s), W, and where, s */
    bool has_area;                      /* with a width: */
    double area;                        /* n 2 pi R_m b, m^2 */
    double energy_per_area;             /* W_c / A, J/m^2 */
    double power_per_area_mean;         /* W_c / (A t_s), W/m^2 */
    double power_per_area_peak;         /* power_peak / A, W/m^2 */
    double pressure_mean, pressure_max; /* F / (sin(alpha) 2 pi R_m b), Pa */
    bool within_energy, within_power, within_pressure; /* true where no limit was given */
    bool has_blocker;                                  /* with a blocker: */
    double index_per_newton;      /* R_b (1 - mu_b tan beta)/(mu_b + tan beta) */
    double index_mean, index_max; /* T_i over [0, t_s], N*m */
    bool has_safety;              /* false when self-locking (no index torque to hold) */
    double safety_min;            /* min of S = M_F / T_i over [0, t_s] where F != 0 */
    bool blocks;                  /* S >= 1 throughout: the ring holds until t_s */
    unsigned warnings;            /* sync_design_warning bits */
} sync_design;

/*
 * The design figures of a plan solved with the control profile an actuation produces (the caller
 * scaled the shift force by sync_control_per_shift_newton). S(t) = M_F/T_i is the same wherever
 * F(t) != 0, since both torques are proportional to F: safety_min is
 * (n mu R_m / sin alpha) / (R_b (1 - mu_b tan beta) / (mu_b + tan beta)), the classic blocking
 * condition. Returns SYNC_ERR_ARGUMENT for NULL, SYNC_ERR_INVALID for an actuation that does not
 * pass sync_validate_actuation, SYNC_ERR_RANGE when a figure is not finite.
 */
sync_status sync_design_solve(const sync_plan *plan, const sync_actuation *a, sync_design *out);

/* dt_s/dp for the actuation members that scale the control (s per unit of p). */
typedef struct {
    double friction, half_angle, mean_radius, ratio, efficiency;
} sync_gradient_actuation;

/*
 * The gradient of t_s with respect to the members that scale M_F = k F: dt_s/dp =
 * -(dk/dp / k) * (integral of M_F over [0, t_s]) / Q_c(t_s). Errors as sync_plan_gradient_base.
 * (The shift force's own terms: dt_s/dp of the control term times dk, see api.)
 */
sync_status sync_plan_gradient_actuation(const sync_plan *plan, const sync_actuation *a,
                                         sync_gradient_actuation *out);

#endif
