/* api_json.h - JSON in: the strict syntax check, the parser, its node pool, JSON Pointers. */
#ifndef API_JSON_H
#define API_JSON_H

#include "../base/api_base.h"

#include <cjson/cJSON.h>

/* ---- Strict JSON syntax ---------------------------------------------------------------------- */

/* API_MAX_DEPTH (nesting) and API_MAX_NUMBER_LENGTH (characters of a number): sync_limits.h */

typedef struct {
    size_t offset;       /* byte where the problem is */
    const char *message; /* static English text */
    bool too_deep;       /* nesting beyond API_MAX_DEPTH (valid JSON, refused as 422) */
} api_syntax_error;

/*
 * Checks that s[0..len) is exactly one JSON value (RFC 8259) with optional white space around
 * it: valid UTF-8, no byte order mark, no control characters or \u0000 in strings, no lone
 * surrogates, numbers in the JSON grammar and at most API_MAX_NUMBER_LENGTH long, nesting at
 * most API_MAX_DEPTH. Returns true if so; otherwise fills *err.
 */
bool api_json_check(const char *s, size_t len, api_syntax_error *err);

/* ---- Parsing (api_json_parse.c) ------------------------------------------------------------ */

/*
 * The tree of a text that api_json_check accepted (anything else is undefined): the same nodes,
 * strings and numbers as cJSON_ParseWithLength gives, in one pass and mostly without strtod.
 * NULL when memory runs out. Free it with cJSON_Delete (or with its pool).
 */
cJSON *api_json_parse(const char *s, size_t len);

/*
 * What the parser knows of a number's literal that its double cannot say, kept in bits of the
 * node's type above cJSON's own (cJSON masks them off): the literal has a fraction
 * (10000.0000000000001, whose double is 10000; 10000.0 and 1e4 have none), or is an integer
 * above 2^53 (9007199254740993, whose double is 2^53).
 */
#define API_JSON_FRACTION   (1 << 12)
#define API_JSON_ABOVE_2_53 (1 << 13)

/* Whether a number node was written as an integer of at most 2^53 (trees from api_json_parse;
 * for other trees, whether its double is an integer). */
bool api_json_integral(const cJSON *n);

/* ---- cJSON's allocations of one request (api_json_pool.c) ---------------------------------- */

/*
 * Between begin and end, cJSON's allocations on this thread come from `first` (size bytes,
 * owned by the caller, usually on its stack) and then from 64 kB blocks, and its frees cost
 * nothing; end frees the blocks. Trees parsed inside must be deleted (or no longer used) by end.
 * Pools nest. Without api_init (which installs the hooks) cJSON uses malloc as before.
 */
typedef struct api_json_pool {
    unsigned char *base;
    size_t used, cap;
    struct api_json_block *blocks;
    struct api_json_pool *outer;
    bool served; /* it gave cJSON memory: the hooks are installed */
} api_json_pool;

void api_json_pool_begin(api_json_pool *p, void *first, size_t size);
/* Deletes a tree parsed while p was active on this thread: nothing to walk when the pool holds
 * it (api_json_pool_end frees it with the pool), cJSON_Delete otherwise. */
void api_json_delete(api_json_pool *p, cJSON *tree);
void api_json_pool_end(api_json_pool *p);

/* Once per process, before any thread handles a request: cJSON's hooks that take a request's
 * nodes from its pool (api_init calls it). Not thread-safe. */
void api_json_pool_install(void);

/* ---- Writing a tree (api_json_write.c) ---------------------------------------------------- */

/* A tree as compact JSON text appended to b: numbers that read back exactly (api_buf_number),
 * strings escaped, members in their order. References are written as what they refer to. */
void api_json_write(api_buf *b, const cJSON *node);

/* Pointer tokens (RFC 6901: '~' and '/' escaped) appended to, and removed from, a path. */
void api_path_push_key(api_buf *path, const char *key);
void api_path_push_index(api_buf *path, size_t index);
void api_path_pop(api_buf *path, size_t len);

/* Resolves a JSON Pointer in a document; NULL with *why set when it does not resolve. */
const cJSON *api_pointer_resolve(const cJSON *root, const char *pointer, const char **why);

#endif
