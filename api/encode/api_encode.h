/* api_encode.h - answers out: a solved plan and its design figures as JSON, every number exact. */
#ifndef API_ENCODE_H
#define API_ENCODE_H

#include "../request/api_request.h"

/* ---- Design figures (api_design.c) ----------------------------------------------------------- */

/* ,"actuation":{control, thermal, blocking} of a plan's design; with a coupled plan (and a
 * thermal model) the thermal member adds the ring's share, heat and temperatures. */
void api_encode_design(api_buf *b, const sync_actuation *a, const sync_design *d,
                       const sync_coupled_plan *coupled, bool thermal);
/* The design's warnings (over_limit, blocker_indexes_early, chamfer_self_locking,
 * slip_reverses, approximate); surface_peak: the coupled plan's hottest T_s, for over_limit. */
void api_design_warnings(api_buf *b, bool *first, const sync_actuation *a, const sync_design *d,
                         double surface_peak);

/* dt_s/dJ of one body's inertia (0 sleeve, 1 ring, 2 gear) as gradient members: its own key, or
 * one per component given (J_k and ratio_k); comma: whether a member comes before. */
void api_encode_inertia_gradient(api_buf *b, const api_request *req, int body, double dj,
                                 bool comma);

/* A coupled plan's answer (api_encode_coupled.c): rows, its first shift's trajectory
 * (req->samples rows of SYNC_COLUMNS, or NULL); shifts, req->cp.repeat of them. */
void api_encode_coupled(api_buf *b, api_request *req, const sync_coupled_plan *p,
                        const double *rows, const sync_coupled_shift *shifts,
                        const sync_design *design);

/* An inverse answer up to its plan (api_encode_inverse.c): target, scale, the constant control or
 * shift force it makes (NAN: not constant, left out), t_s, reached_early, the window; then
 * `"plan":`, for the plan's object to follow. */
void api_inverse_head(api_buf *out, double target, const sync_inverse *inv, double control,
                      double shift_force, double t_s);

/* A plan's answer object (api_encode_plan.c): what /v1/plan returns for a solved plan, with its
 * design figures when design is not NULL. */
void api_encode_plan(api_buf *b, const api_request *req, const sync_plan *p,
                     const sync_design *design);
/* The same plan's warnings as lines "code: message\n" (for a figure to write them out). */
void api_plan_warning_lines(api_buf *b, const api_request *req, const sync_plan *p,
                            const sync_design *design);

#define API_SUMMARY_BINS 20 /* the bins of a summary's histogram */

/* ,"name":{samples, min, max, mean, sd, percentiles p1..p99, a histogram of API_SUMMARY_BINS
 * bins} of x[0 .. n) (sorted in place), or ,"name":null without samples (api_encode_summary.c). */
void api_encode_summary(api_buf *out, const char *name, double *x, size_t n);

/* ---- The whole shift (api_encode_shift.c) -------------------------------------------------- */

/* The second bump over the dog teeth's relative position: one shift per position. */
typedef struct {
    size_t n;                          /* positions, (k + 1/2) pitch / n */
    double *position, *peak, *impulse; /* rad, N, N*s (arena, n each) */
    unsigned char *state;              /* per position: API_BUMP_* */
    size_t worst;                      /* the position whose shift the answer shows */
} api_bump_distribution;

enum {
    API_BUMP_NONE = 0,        /* no contact: the sleeve's teeth entered the gap */
    API_BUMP_CONTACT = 1,     /* a dog chamfer was touched */
    API_BUMP_STALL = 2,       /* and the sleeve came to rest on it */
    API_BUMP_NOT_REACHED = 3, /* the shift ended before the dogs (clash, horizon) */
    API_BUMP_FAILED = 4,      /* no answer for it (a work limit) */
    API_BUMP_TIME_BUDGET = 5  /* not solved: the request's time ran out first */
};

/* The /v1/shift answer of a solved shift: phases, peaks, impacts, phase 3's plan as /v1/plan
 * gives it, the trajectory (tr may be NULL), the distribution (may be NULL), warnings. */
void api_encode_shift(api_buf *b, const api_request *req, const sync_shift_result *r,
                      const sync_shift_trace *tr, const api_bump_distribution *dist);
/* A shift's warnings, each as api_buf_warning writes it (b->plain: "code: message" lines, for
 * a figure), in the answer's order; *first as api_buf_warning keeps it. */
void api_shift_warnings(api_buf *b, bool *first, const api_request *req,
                        const sync_shift_result *r);
/* ---- A plan's trajectory, by rows: the same doubles for JSON, CSV and SVG ------------------- */

#define API_TRAJECTORY_COLUMNS 9  /* t, three angles, three speeds, the two internal torques */
#define API_TRAJECTORY_BLOCK   64 /* rows whose loads are evaluated together */

/* Rows begin .. begin + m - 1 (m <= API_TRAJECTORY_BLOCK) of the trajectory at n instants
 * evenly spaced over [0, t_s], both ends included: API_TRAJECTORY_COLUMNS doubles a row into
 * rows, in the JSON's order (t; angle sleeve, ring, gear; speed ...; torque sleeve_ring,
 * ring_gear). */
void api_trajectory_rows(const sync_plan *plan, size_t n, size_t begin, size_t m, double *rows);
/* Whether every value of the n-instant trajectory is finite, scanned a block at a time (nothing
 * kept): what a JSON trajectory would show as null. */
bool api_trajectory_finite(const sync_plan *plan, size_t n);

#endif
