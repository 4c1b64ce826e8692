/* api_json_pool.c - cJSON's nodes of one request carved from one block instead of malloc'd. */
#include "api_json.h"

#include <cjson/cJSON.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/*
 * A parsed request is some tens of small allocations (a node and a key per member), all freed
 * together when the tree is deleted. While a pool is active on a thread, cJSON's allocations on
 * that thread are carved from it (the first block is the caller's, usually on its stack; more
 * come from malloc in large steps) and its frees are no-ops; api_json_pool_end frees the blocks.
 * Every allocation carries a 16-byte header saying where it came from, so a node allocated
 * outside a pool (another thread, no pool) is freed with free() whenever it is deleted.
 */

#define HEADER     16u
#define FROM_HEAP  UINT64_C(0x68656170) /* "heap" */
#define FROM_POOL  UINT64_C(0x706f6f6c) /* "pool" */
#define BLOCK_SIZE (64u * 1024u)

struct api_json_block {
    struct api_json_block *next;
};

static _Thread_local api_json_pool *active; /* this thread's pool, or NULL */

static void *pool_malloc(size_t n) {
    if (n > SIZE_MAX - 2 * HEADER) {
        return NULL;
    }
    size_t need = (n + 2 * HEADER - 1) / HEADER * HEADER; /* header + n, rounded to 16 */
    unsigned char *b;
    uint64_t tag = FROM_POOL;
    api_json_pool *p = active;
    if (p != NULL) {
        p->served = true;
    }
    if (p != NULL && p->cap - p->used >= need) {
        b = p->base + p->used;
        p->used += need;
    } else if (p != NULL) { /* a new block, kept until the pool ends */
        size_t size = need + HEADER > BLOCK_SIZE ? need + HEADER : BLOCK_SIZE;
        struct api_json_block *blk = malloc(size);
        if (blk == NULL) {
            return NULL;
        }
        blk->next = p->blocks;
        p->blocks = blk;
        p->base = (unsigned char *)blk + HEADER;
        p->cap = size - HEADER;
        p->used = need;
        b = p->base;
    } else {
        b = malloc(need);
        if (b == NULL) {
            return NULL;
        }
        tag = FROM_HEAP;
    }
    memcpy(b, &tag, sizeof tag);
    return b + HEADER;
}

static void pool_free(void *q) {
    if (q == NULL) {
        return;
    }
    unsigned char *b = (unsigned char *)q - HEADER;
    uint64_t tag;
    memcpy(&tag, b, sizeof tag);
    if (tag == FROM_HEAP) {
        free(b);
    }
}

void api_json_pool_install(void) {
    cJSON_Hooks hooks = {.malloc_fn = pool_malloc, .free_fn = pool_free};
    cJSON_InitHooks(&hooks);
}

void api_json_pool_begin(api_json_pool *p, void *first, size_t size) {
    uintptr_t start = ((uintptr_t)first + HEADER - 1) / HEADER * HEADER;
    size_t lost = (size_t)(start - (uintptr_t)first);
    *p = (api_json_pool){
        .base = (unsigned char *)start, .cap = size > lost ? size - lost : 0, .outer = active};
    active = p;
}

void api_json_delete(api_json_pool *p, cJSON *tree) {
    if (!p->served) { /* the hooks are not installed: the tree is malloc's, node by node */
        cJSON_Delete(tree);
    } /* else every node is in the pool's blocks, which api_json_pool_end frees at once */
}

void api_json_pool_end(api_json_pool *p) {
    while (p->blocks != NULL) {
        struct api_json_block *next = p->blocks->next;
        free(p->blocks);
        p->blocks = next;
    }
    active = p->outer;
}
