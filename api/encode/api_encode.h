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

#endif
