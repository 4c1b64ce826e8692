/* sync_gearbox.h - a gear train: its speeds, what each shift synchronizes, oil viscosity, drag. */
#ifndef SYNC_GEARBOX_H
#define SYNC_GEARBOX_H

#include "sync_limits.h"

#include <stdbool.h>
#include <stddef.h>

/*
 * A manual transmission as the synchronizers see it, with the clutch open (sync_gearbox.c):
 *
 * - Shafts turn about their axes; gears are fixed to a shaft (they turn with it) or turn freely
 *   on it. A body is a shaft with its fixed gears (the input shaft also with the clutch disc), or
 *   one free gear. Meshes pair two gears: |omega_a / omega_b| = ratio (z_b / z_a from the teeth),
 *   opposite directions for an external pair, the same for an internal (ring gear) one.
 * - In neutral the meshes must make a forest: every body turns with the input (the clutch side)
 *   or with the output, the two ends apart. A mesh that joins two bodies already connected closes
 *   a loop and is refused (the ratios round it would have to agree exactly, and the train would
 *   be statically indeterminate); so is one that joins the input to the output.
 * - A synchronizer turns with its shaft (hub and sleeve); each of its one or two sides engages a
 *   gear, which makes one speed: the lock joins the gear's body to the shaft's, one of them on
 *   the input's side and the other on the output's. Its ratio is i = omega_in / omega_out,
 *   signed so that the forward speeds' ratios are positive (the input and output of a two-shaft
 *   box turn opposite ways); a side marked reverse must turn the output the other way.
 * - Shifting from speed a to speed b at output speed omega_out: before the shift the input turns
 *   at i_a omega_out. The synchronizer of b finds its two members at different speeds; the one
 *   that turns with the input (the "free" member: the gear for a synchronizer on the output
 *   shaft, the sleeve's shaft for one on the input shaft) is brought to the speed of the one that
 *   turns with the output (the "held" member; the vehicle holds the output).
 * - The inertia the synchronizer must bring to speed is everything that turns with the free
 *   member, reflected to it: J = sum_k J_k (omega_k / omega_free)^2 (kinetic energy kept).
 *
 * Units: kg*m^2, rad/s, N*m, degrees Celsius, mm^2/s. Contract as every core header: no I/O, no
 * allocation, no globals; reentrant; the caller owns every array and it must outlive the gearbox.
 */

/* ---- Oil and drag (sync_oil.c) --------------------------------------------------------------- */

/*
 * The kinematic viscosity (mm^2/s) at `celsius` of an oil with nu40 at 40 degC and nu100 at
 * 100 degC, by Ubbelohde-Walther as DIN 51563 writes it: W = lg lg(nu + 0.8) is linear in lg T,
 * T = celsius + 273.15 K, through the two points. Needs nu40 > nu100 > 0.2 (so that W exists);
 * returns NaN otherwise or where the result overflows. The 0.8 is the standard's constant for
 * viscosities above about 2 mm^2/s (ASTM D341 adds terms below that).
 */
double sync_viscosity(double nu40, double nu100, double celsius);

/* How a part's oil drag depends on the oil and on the part's speed. */
typedef enum {
    SYNC_DRAG_NONE = 0,    /* no drag */
    SYNC_DRAG_VISCOUS = 1, /* |M| = coefficient * nu * |omega| */
    SYNC_DRAG_TABLE = 2    /* |M| bilinear over (temperature, |omega|), held at the table's edges */
} sync_drag_kind;

/*
 * A drag law. The torque opposes the part's rotation. A table refers to the caller's arrays:
 * temperature[n_temperature] (degC, strictly increasing), speed[n_speed] (rad/s, >= 0, strictly
 * increasing) and torque[n_temperature * n_speed] (N*m, >= 0, torque[i * n_speed + j] at
 * temperature[i] and speed[j]).
 */
typedef struct {
    sync_drag_kind kind;
    double coefficient; /* viscous: N*m per (mm^2/s * rad/s), >= 0 */
    const double *temperature, *speed, *torque;
    size_t n_temperature, n_speed;
} sync_drag;

/* ---- The gear train -------------------------------------------------------------------------- */

/* Something that turns: its own inertia (kg*m^2, >= 0) and drag. */
typedef struct {
    double inertia;
    sync_drag drag;
} sync_part;

typedef struct {
    sync_part part;
    size_t shaft; /* the shaft it sits on */
    bool free;    /* turns freely on the shaft (until a synchronizer locks it); else fixed to it */
} sync_gb_gear;

typedef struct {
    size_t gear[2];
    double ratio;  /* |omega of gear[0] / omega of gear[1]| > 0 */
    bool internal; /* an internal (ring) gear pair: both turn the same way; else opposite */
} sync_gb_mesh;

typedef struct {
    size_t shaft;    /* its hub and sleeve turn with this shaft */
    size_t gear[2];  /* the gear each side engages */
    bool reverse[2]; /* the side makes a reverse speed */
    size_t sides;    /* 1 or 2 */
} sync_gb_synchronizer;

typedef struct {
    const sync_part *shafts;
    size_t n_shafts;
    const sync_gb_gear *gears;
    size_t n_gears;
    const sync_gb_mesh *meshes;
    size_t n_meshes;
    const sync_gb_synchronizer *synchronizers;
    size_t n_synchronizers;
    size_t input;          /* the clutch side's shaft: with the clutch open it turns freely */
    sync_part clutch_disc; /* turns with the input shaft */
    size_t output;         /* the output shaft */
    double output_inertia; /* the vehicle reflected to the output shaft, kg*m^2 >= 0 */
} sync_gearbox;

/* ---- Problems of a gear train ---------------------------------------------------------------- */

/* Which member a problem is about. */
typedef enum {
    SYNC_GB_SHAFT,
    SYNC_GB_GEAR,
    SYNC_GB_MESH,
    SYNC_GB_SYNCHRONIZER, /* side: which side, or SIZE_MAX for the synchronizer itself */
    SYNC_GB_CLUTCH,
    SYNC_GB_OUTPUT
} sync_gb_member;

/* Which field of the member (SYNC_GB_FIELD_NONE: the member as a whole). */
typedef enum {
    SYNC_GB_FIELD_NONE,
    SYNC_GB_FIELD_INERTIA,
    SYNC_GB_FIELD_DRAG_COEFFICIENT,
    SYNC_GB_FIELD_DRAG_TEMPERATURE, /* field_index: which temperature */
    SYNC_GB_FIELD_DRAG_SPEED,       /* field_index: which speed */
    SYNC_GB_FIELD_DRAG_TORQUE,      /* field_index: which torque, row-major */
    SYNC_GB_FIELD_RATIO,
    SYNC_GB_FIELD_SHAFT, /* the shaft a gear, synchronizer, clutch or output names */
    SYNC_GB_FIELD_GEAR,  /* a mesh's gear (side: 0 or 1) or a side's gear */
    SYNC_GB_FIELD_SIDES
} sync_gb_field;

typedef enum {
    SYNC_GB_NOT_FINITE = 1,  /* a number is NaN or infinite */
    SYNC_GB_NEGATIVE,        /* must be >= 0 */
    SYNC_GB_NOT_POSITIVE,    /* must be > 0 */
    SYNC_GB_NOT_INCREASING,  /* a table axis must increase strictly */
    SYNC_GB_TABLE_SIZE,      /* a table with no point, or torques not n_temperature * n_speed */
    SYNC_GB_INDEX,           /* an index out of range (a caller bug: the api resolves names) */
    SYNC_GB_TOO_MANY,        /* more members than SYNC_GEARBOX_MAX_* */
    SYNC_GB_SAME_BODY,       /* a mesh between two gears that turn as one body */
    SYNC_GB_LOOP,            /* the mesh closes a loop of the train (its gears already turn
                                together through the meshes before it) */
    SYNC_GB_ENDS_JOINED,     /* in neutral this mesh makes the input turn with the output */
    SYNC_GB_INPUT_IS_OUTPUT, /* the clutch's shaft is the output shaft */
    SYNC_GB_UNDETERMINED,    /* the body turns with neither the input nor the output */
    SYNC_GB_SIDE_SAME_BODY,  /* the side's gear already turns with the synchronizer's shaft */
    SYNC_GB_SIDE_SAME_END,   /* the side's gear and the shaft turn with the same end: engaging
                                it would lock the train (or transmit nothing) */
    SYNC_GB_SAME_RATIO,      /* two speeds have the same ratio (other, other_side: the first) */
    SYNC_GB_NO_FREE_INERTIA, /* nothing with inertia turns with the side's free member */
    SYNC_GB_NO_HELD_INERTIA, /* nothing with inertia turns with the side's held member */
    SYNC_GB_RANGE,           /* the train's ratios make a speed ratio or an inertia overflow */
    SYNC_GB_SENSE            /* a forward side turns the output the other way than the first
                                forward speed (other, other_side), or a reverse side the same
                                way */
} sync_gb_reason;

/* Two speeds whose ratios agree to this relative difference are the same speed (refused). */
#define SYNC_GEARBOX_SAME_RATIO 1e-9

typedef struct {
    sync_gb_member member;
    size_t index; /* which shaft, gear, mesh or synchronizer (0 for clutch and output) */
    size_t side;  /* a synchronizer's side, or a mesh's gear (0, 1); SIZE_MAX otherwise */
    sync_gb_field field;
    size_t field_index; /* an element of a table, or SIZE_MAX */
    sync_gb_reason reason;
    size_t other, other_side; /* SYNC_GB_SAME_RATIO: the synchronizer and side with that ratio */
} sync_gb_issue;

/* ---- What the train is, solved ----------------------------------------------------------------
 */

typedef enum { SYNC_END_NONE = 0, SYNC_END_INPUT = 1, SYNC_END_OUTPUT = 2 } sync_gb_end;

/* One speed: a synchronizer's side engaged. */
typedef struct {
    size_t synchronizer, side;
    double ratio;      /* i = omega_in / omega_out with it engaged, times sense: > 0 forward */
    bool gear_is_free; /* the gear turns with the input (it is synchronized); else the sleeve's
                          shaft does */
    size_t free_body, held_body;
    double rho_free;     /* omega_free / omega_in (signed) */
    double rho_held;     /* omega_held / omega_out (signed) */
    double inertia_free; /* what turns with the free member, reflected to it, kg*m^2 */
    double inertia_held; /* the same for the held member, the vehicle included, kg*m^2 */
} sync_gb_speed;

/* A gear train analysed: its bodies, the end each turns with in neutral, its speeds. */
typedef struct {
    size_t n_bodies; /* shafts first (body k is shaft k), then the free gears in order */
    size_t body_of_gear[SYNC_GEARBOX_MAX_GEARS];
    unsigned char end[SYNC_GEARBOX_MAX_BODIES];  /* sync_gb_end */
    double rho[SYNC_GEARBOX_MAX_BODIES];         /* omega_body / omega of its end (signed) */
    double inertia[SYNC_GEARBOX_MAX_BODIES];     /* the body's own parts, kg*m^2 */
    size_t parent_mesh[SYNC_GEARBOX_MAX_BODIES]; /* the mesh towards its end (SIZE_MAX at it) */
    size_t n_speeds;                             /* one per synchronizer side, in order */
    sync_gb_speed speeds[SYNC_GEARBOX_MAX_SPEEDS];
    double sense; /* +1 or -1: the sign of omega_in / omega_out of the forward speeds */
} sync_gb_train;

/*
 * Checks the gear train and solves its kinematics into *train: every range (inertias >= 0 and
 * finite, ratios > 0, drag coefficients >= 0, tables strictly increasing with torques >= 0,
 * indices, counts within SYNC_GEARBOX_MAX_*) and the topology above. Writes at most cap issues to
 * out (NULL when cap is 0) and returns how many there are in all: 0 means *train is usable. All
 * range issues are found; topology is checked once the ranges hold (a loop is named by the mesh
 * that closes it, in order).
 */
size_t sync_gearbox_analyze(const sync_gearbox *gb, sync_gb_train *train, sync_gb_issue *out,
                            size_t cap);

/*
 * The meshes (indices, in order from a to b) of the path in the neutral train between bodies a
 * and b, using only meshes before `before` (the spanning forest as it stood when that mesh was
 * added), written to path[0 .. return); 0 when there is none or cap is too small. For naming a
 * loop: sync_gearbox_analyze's SYNC_GB_LOOP issue with before = the mesh that closes it.
 */
size_t sync_gearbox_path(const sync_gearbox *gb, size_t a, size_t b, size_t before, size_t *path,
                         size_t cap);

/* The body a gear belongs to: its own when free, its shaft's when fixed (for sync_gearbox_path). */
size_t sync_gearbox_body_of_gear(const sync_gearbox *gb, size_t gear);

/* What the synchronizer of speed `to` finds when the train leaves speed `from`. */
typedef struct {
    double omega_input;  /* before the shift: i_from omega_out, rad/s */
    double speed_sleeve; /* the synchronizer's shaft, rad/s (signed) */
    double speed_gear;   /* the gear it engages, rad/s (signed) */
    double speed_free;   /* the free member before the shift, rad/s */
    double speed_held;   /* the held member: the speed the free one is brought to, rad/s */
} sync_gb_shift;

/* The speeds of a shift between speeds (indices into train->speeds) at output speed omega_out
 * (rad/s). */
void sync_gearbox_shift(const sync_gb_train *train, size_t from, size_t to, double omega_out,
                        sync_gb_shift *out);

/*
 * The mean drag torque (N*m) on speed `s`'s free member, all parts that turn with it reflected to
 * it (sum_k M_k omega_k / omega_free), while its speed goes linearly from `from` to `to` (rad/s,
 * different), at oil temperature `celsius` and viscosity nu (mm^2/s; used by viscous laws only):
 * (1/(to - from)) integral of the drag over the ramp, exact for viscous laws and tables alike.
 * Positive where it brakes a positive rotation. *clamped (may be NULL) is set when a table was
 * read outside its temperatures or speeds (it holds its edge values there).
 */
double sync_gearbox_drag(const sync_gearbox *gb, const sync_gb_train *train, size_t s,
                         double celsius, double nu, double from, double to, bool *clamped);

/* Whether any part of the gearbox has a viscous drag law (which needs the oil's viscosity) or any
 * drag at all. */
bool sync_gearbox_has_drag(const sync_gearbox *gb, sync_drag_kind kind);

/*
 * The forward speeds (ratio > 0) ordered from the lowest gear (largest ratio) to the highest,
 * as indices into train->speeds, written to order[] (SYNC_GEARBOX_MAX_SPEEDS entries); returns
 * how many. Equal ratios keep the order of the synchronizers.
 */
size_t sync_gearbox_forward_order(const sync_gb_train *train, size_t *order);

/* How many forward speeds lie strictly between speeds a and b by |ratio|: the speeds a skip
 * shift passes over. */
size_t sync_gearbox_skipped(const sync_gb_train *train, size_t a, size_t b);

/* The drag law's torque magnitude (N*m) at temperature and speed >= 0, nu for viscous laws. */
double sync_drag_torque(const sync_drag *d, double celsius, double nu, double speed);

#endif
