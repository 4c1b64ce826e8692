/* api_arena.c - arenas: many small allocations of one request, freed together. */
#include "api_base.h"

#include <stdalign.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

struct api_arena_chunk {
    api_arena_chunk *next;
    size_t used, cap;
    bool borrowed; /* the caller's memory (api_arena_init_buffer): not freed */
    alignas(max_align_t) unsigned char data[];
};

#define ARENA_CHUNK 16384

void api_arena_init(api_arena *a) {
    a->head = NULL;
    a->failed = false;
}

void api_arena_init_buffer(api_arena *a, void *buf, size_t size) {
    api_arena_init(a);
    uintptr_t start = ((uintptr_t)buf + alignof(api_arena_chunk) - 1) / alignof(api_arena_chunk) *
                      alignof(api_arena_chunk);
    size_t lost = (size_t)(start - (uintptr_t)buf);
    if (size < lost + sizeof(api_arena_chunk) + 64) {
        return; /* too small to be worth it: the arena mallocs as usual */
    }
    api_arena_chunk *c = (api_arena_chunk *)start;
    *c = (api_arena_chunk){.cap = size - lost - sizeof *c, .borrowed = true};
    a->head = c;
}

void *api_arena_alloc(api_arena *a, size_t bytes) {
    size_t need = (bytes + alignof(max_align_t) - 1) / alignof(max_align_t) * alignof(max_align_t);
    if (need < bytes) {
        a->failed = true;
        return NULL;
    }
    api_arena_chunk *c = a->head;
    if (c == NULL || c->cap - c->used < need) {
        size_t cap = need > ARENA_CHUNK ? need : ARENA_CHUNK;
        if (cap > ((size_t)-1) - sizeof *c) {
            a->failed = true;
            return NULL;
        }
        c = malloc(sizeof *c + cap);
        if (c == NULL) {
            a->failed = true;
            return NULL;
        }
        c->next = a->head;
        c->used = 0;
        c->cap = cap;
        c->borrowed = false;
        a->head = c;
    }
    void *p = c->data + c->used;
    c->used += need;
    memset(p, 0, bytes);
    return p;
}

char *api_arena_strdup(api_arena *a, const char *s, size_t n) {
    char *p = api_arena_alloc(a, n + 1);
    if (p != NULL) {
        memcpy(p, s, n);
        p[n] = '\0';
    }
    return p;
}

void api_arena_reset(api_arena *a) {
    api_arena_chunk *c = a->head, *keep = NULL;
    while (c != NULL) {
        api_arena_chunk *next = c->next;
        if (c->borrowed) {
            keep = c;
        } else {
            free(c);
        }
        c = next;
    }
    if (keep != NULL) {
        keep->used = 0;
        keep->next = NULL;
    }
    a->head = keep;
}

void api_arena_free(api_arena *a) {
    api_arena_chunk *c = a->head;
    while (c != NULL) {
        api_arena_chunk *next = c->next;
        if (!c->borrowed) {
            free(c);
        }
        c = next;
    }
    a->head = NULL;
}
