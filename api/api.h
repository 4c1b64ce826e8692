/* api.h - syncplan's JSON face, what the service calls: requests in, answers and problems out. */
#ifndef API_H
#define API_H

/*
 * The api's floors, each a folder with one header, each including only the floors below it:
 * base (buffers, numbers, arenas, names, limits), json (syntax, parser, pointers), problems,
 * request (decoding and validation), encode, endpoints, render, and this face on top. The
 * service sees base and problems through this header; the rest stays inside the api.
 */

#include "base/api_base.h"
#include "problems/api_problems.h"

/*
 * Once per process, before any thread handles a request: lets cJSON take a request's nodes from
 * a block per request instead of one malloc each (about 30 for a small plan). Optional: without
 * it everything works the same, a little slower. Not thread-safe (it sets cJSON's hooks).
 */
void api_init(void);

/*
 * Decodes the body as a request to `ep`, solves it and encodes the answer into *resp: 200 with
 * the result, 400 for a body that is not one JSON value, 422 for JSON that breaks the contract
 * (every problem, each with its JSON Pointer) or a plan without synchronization, 503 when
 * memory ran out. The body need not be NUL-terminated. Bodies end with a newline.
 */
void api_handle(api_endpoint ep, const char *body, size_t len, const api_limits *lim,
                api_response *resp);

/*
 * api_handle, answering a 200 in the given form: RFC 4180 CSV with a header row and units in
 * the column names, or an SVG figure of about 800 x 500 with axes, ticks and a legend, every
 * number exactly the JSON's. Problem documents stay JSON whatever the format.
 */
void api_handle_format(api_endpoint ep, api_format fmt, const char *body, size_t len,
                       const api_limits *lim, api_response *resp);

/*
 * api_handle_format for a request that costs about what handing it to another thread would: a
 * body of at most API_SMALL_BODY bytes that is malformed, refused by its decoding, or a
 * /v1/plan in JSON or CSV whose work is a closed form of bounded size (constant loads, no
 * actuation, at most 1000 samples). Returns false, with *resp untouched, for anything else.
 */
#define API_SMALL_BODY 4096
bool api_handle_small(api_endpoint ep, api_format fmt, const char *body, size_t len,
                      const api_limits *lim, api_response *resp);

#endif
