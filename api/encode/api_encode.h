/* api_encode.h - answers out: a solved plan and its design figures as JSON, every number exact. */
#ifndef API_ENCODE_H
#define API_ENCODE_H

#include "../request/api_request.h"

/* ---- Design figures (api_design.c) ----------------------------------------------------------- */

/* ,"actuation":{control, thermal, blocking} of a plan's design. */
void api_encode_design(api_buf *b, const sync_actuation *a, const sync_design *d);
/* The design's warnings (over_limit, blocker_indexes_early, chamfer_self_locking, approximate). */
void api_design_warnings(api_buf *b, bool *first, const sync_actuation *a, const sync_design *d);

/* A plan's answer object (api_encode_plan.c): what /v1/plan returns for a solved plan, with its
 * design figures when design is not NULL. */
void api_encode_plan(api_buf *b, const api_request *req, const sync_plan *p,
                     const sync_design *design);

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
