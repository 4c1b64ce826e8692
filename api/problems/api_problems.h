/* api_problems.h - problem documents (RFC 9457): a request's problems, every document, pages. */
#ifndef API_PROBLEMS_H
#define API_PROBLEMS_H

#include "../base/api_base.h"

/* ---- Problems -------------------------------------------------------------------------------- */

typedef struct {
    const char *pointer;
    const char *detail;
} api_problem_item;

typedef struct {
    api_problem_item *items; /* the first `cap` problems */
    size_t count, cap;       /* count: all found, listed or not */
    api_arena *arena;
} api_problems;

void api_problems_init(api_problems *p, api_arena *arena, size_t cap);
/* Adds a problem (copied into the arena). A NULL pointer (a path whose buffer ran out of memory)
 * marks the arena failed, so that the request is answered 503. */
void api_problem_add(api_problems *p, const char *pointer, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Whether one of the first `first` problems names pointer or a member above it. */
bool api_problems_has(const api_problems *p, const char *pointer, size_t first);

/* Writes an RFC 9457 document; `errors` may be NULL; `extra` (may be NULL) is raw JSON members
 * ("\"horizon\":60") added at the end. */
void api_write_problem(api_buf *out, int status, const char *type, const char *title,
                       const char *detail, const api_problems *errors, const char *extra);

/* ---- Problem documents of solving (api_problems.c) ------------------------------------------- */

/* 422 invalid-request listing every problem. */
void api_problem_invalid(api_buf *out, const api_problems *probs);
/* 422 no-synchronization with the horizon (s) and the mean net torque (N*m) over it. */
void api_problem_no_root(api_buf *out, double horizon, double mean_net);
/* 422 work-limit: the t_s search ran out of steps. */
void api_problem_work_limit(api_buf *out);
/* 422 control-above-max: the control reaches peak (N*m) at `at` (s), above max; the problem
 * names `pointer`, the control's profile as the request gave it (/loads/control, or
 * /actuation/shift_force where an actuation produces the control). */
void api_problem_control_above(api_buf *out, api_arena *arena, const char *pointer, double peak,
                               double at, double max);
/* 422 work-limit: the request's time budget ran out after `done` of `total` `what`. */
void api_problem_budget(api_buf *out, const api_limits *lim, size_t done, size_t total,
                        const char *what);
/* 422 work-limit: the request's time budget ran out while doing `what` (its t_s searches,
 * writing its answer). */
void api_problem_deadline(api_buf *out, const api_limits *lim, const char *what);
/* 422 answer-too-large: the answer could take `bytes`, more than max-answer-bytes; `why` says
 * what makes it that large. */
void api_problem_answer_size(api_buf *out, const api_limits *lim, size_t bytes, const char *why);
/* 422 out-of-range: a result over- or underflows double precision; names the members under
 * prefix that set the scales (inertia, speed, loads). */
void api_problem_range(api_buf *out, api_arena *arena, const char *prefix, const char *what);

/* Where an answer begins in its buffer, so that it can be taken back (api_answer_end). */
typedef struct {
    size_t len, nonfinite;
} api_answer_start;

api_answer_start api_answer_begin(const api_buf *out);
/*
 * The end of a 200 answer written to out since start: 200, or, when a number of it was not
 * finite (api_buf_number wrote null), the answer taken back and replaced by the 422 out-of-range
 * document about `what` (pointers under prefix), and 422. The promise of every endpoint: no
 * null where the contract says number.
 */
int api_answer_end(api_buf *out, api_answer_start start, api_arena *arena, const char *prefix,
                   const char *what);

/*
 * A problem document with no `errors` member: status, a stable type ("/problems/not-found"),
 * its title and a detail (may be NULL). For the service's own refusals (401, 404, 405, 413, 415).
 */
void api_problem_response(api_response *resp, int status, const char *type, const char *title,
                          const char *detail);

/*
 * The HTML page of a problem type ("invalid-request" for /problems/invalid-request): what it
 * means and how to fix the request, appended to out. Returns false (nothing written) for a name
 * that is not a problem type syncplan answers with.
 */
bool api_problem_page(const char *name, api_buf *out);
/* The problem types with a page: count, and name i (NULL past the end); static storage. */
size_t api_problem_type_count(void);
const char *api_problem_type_name(size_t i);

#endif
