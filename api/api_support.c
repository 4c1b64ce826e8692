/* api_support.c - arenas, problem lists and problem documents, JSON Pointers. */
#include "api_internal.h"

#include <stdarg.h>
#include <stdalign.h>
#include <stdio.h>
#include <stdlib.h>
#include <stdint.h>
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

void api_problems_init(api_problems *p, api_arena *arena, size_t cap) {
    p->arena = arena;
    p->count = 0;
    p->cap = cap;
    p->items = cap ? api_arena_alloc(arena, cap * sizeof *p->items) : NULL;
    if (p->items == NULL) {
        p->cap = 0;
    }
}

void api_problem_add(api_problems *p, const char *pointer, const char *fmt, ...) {
    if (pointer == NULL) { /* a path buffer whose growth failed: out of memory */
        p->arena->failed = true;
        pointer = "";
    }
    size_t i = p->count++;
    if (i >= p->cap) {
        return;
    }
    char detail[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(detail, sizeof detail, fmt, ap);
    va_end(ap);
    if (n < 0) {
        n = 0;
    }
    size_t len = (size_t)n < sizeof detail ? (size_t)n : sizeof detail - 1;
    p->items[i].pointer = api_arena_strdup(p->arena, pointer, strlen(pointer));
    p->items[i].detail = api_arena_strdup(p->arena, detail, len);
    if (p->items[i].pointer == NULL || p->items[i].detail == NULL) {
        p->items[i].pointer = "";
        p->items[i].detail = "out of memory";
    }
}

bool api_problems_has(const api_problems *p, const char *pointer, size_t first) {
    size_t n = first < p->cap ? first : p->cap;
    for (size_t i = 0; i < n; i++) {
        const char *q = p->items[i].pointer;
        size_t len = strlen(q);
        /* the same pointer, or one above it ("/speed" is required covers "/speed/omega") */
        if (strncmp(q, pointer, len) == 0 && (pointer[len] == '\0' || pointer[len] == '/')) {
            return true;
        }
    }
    return false;
}

void api_write_problem(api_buf *out, int status, const char *type, const char *title,
                       const char *detail, const api_problems *errors, const char *extra) {
    api_buf_puts(out, "{\"type\":");
    api_buf_string(out, type, strlen(type));
    api_buf_puts(out, ",\"title\":");
    api_buf_string(out, title, strlen(title));
    api_buf_printf(out, ",\"status\":%d", status);
    if (detail != NULL) {
        api_buf_puts(out, ",\"detail\":");
        api_buf_string(out, detail, strlen(detail));
    }
    if (errors != NULL) {
        api_buf_puts(out, ",\"errors\":[");
        size_t n = errors->count < errors->cap ? errors->count : errors->cap;
        for (size_t i = 0; i < n; i++) {
            api_buf_puts(out, i ? ",{\"pointer\":" : "{\"pointer\":");
            api_buf_string(out, errors->items[i].pointer, strlen(errors->items[i].pointer));
            api_buf_puts(out, ",\"detail\":");
            api_buf_string(out, errors->items[i].detail, strlen(errors->items[i].detail));
            api_buf_putc(out, '}');
        }
        api_buf_putc(out, ']');
        if (errors->count > n) {
            api_buf_printf(out, ",\"errors_omitted\":%zu", errors->count - n);
        }
    }
    if (extra != NULL) {
        api_buf_putc(out, ',');
        api_buf_puts(out, extra);
    }
    api_buf_putc(out, '}');
}

void api_path_push_key(api_buf *path, const char *key) {
    api_buf_putc(path, '/');
    for (const char *p = key; *p; p++) {
        if (*p == '~') {
            api_buf_put(path, "~0", 2);
        } else if (*p == '/') {
            api_buf_put(path, "~1", 2);
        } else {
            api_buf_putc(path, *p);
        }
    }
    if (path->data == NULL) {
        api_buf_reserve(path, 1);
    }
}

void api_path_push_index(api_buf *path, size_t index) {
    api_buf_printf(path, "/%zu", index);
}

void api_path_pop(api_buf *path, size_t len) {
    if (path->data != NULL && len <= path->len) {
        path->len = len;
        path->data[len] = '\0';
    }
}

/* Unescapes one reference token (RFC 6901) into out; false for a bad '~' escape. */
static bool pointer_token(const char *s, size_t n, api_buf *out) {
    out->len = 0;
    api_buf_reserve(out, n + 1);
    for (size_t i = 0; i < n; i++) {
        if (s[i] == '~') {
            if (i + 1 >= n || (s[i + 1] != '0' && s[i + 1] != '1')) {
                return false;
            }
            api_buf_putc(out, s[i + 1] == '0' ? '~' : '/');
            i++;
        } else {
            api_buf_putc(out, s[i]);
        }
    }
    if (out->data != NULL) {
        out->data[out->len] = '\0';
    }
    return !out->failed;
}

const cJSON *api_pointer_resolve(const cJSON *root, const char *pointer, const char **why) {
    if (pointer[0] != '/') {
        *why = "must be a JSON Pointer starting with '/'";
        return NULL;
    }
    const cJSON *node = root;
    api_buf tok;
    api_buf_init(&tok);
    const char *p = pointer;
    while (*p == '/') {
        const char *start = p + 1, *end = strchr(start, '/');
        size_t n = end ? (size_t)(end - start) : strlen(start);
        if (!pointer_token(start, n, &tok)) {
            *why = "has a '~' not followed by 0 or 1";
            node = NULL;
            break;
        }
        const char *name = tok.data ? tok.data : "";
        if (cJSON_IsObject(node)) {
            node = cJSON_GetObjectItemCaseSensitive(node, name);
        } else if (cJSON_IsArray(node)) {
            size_t idx = 0;
            bool ok = n > 0 && n <= 9 && !(n > 1 && name[0] == '0');
            for (size_t i = 0; ok && i < n; i++) {
                ok = name[i] >= '0' && name[i] <= '9';
                idx = idx * 10 + (size_t)(name[i] - '0');
            }
            node = ok && idx < (size_t)cJSON_GetArraySize(node) ? cJSON_GetArrayItem(node, (int)idx)
                                                                : NULL;
        } else {
            node = NULL;
        }
        if (node == NULL) {
            *why = "does not point to a member of this request";
            break;
        }
        p = start + n;
    }
    api_buf_free(&tok);
    return node;
}

const char *api_load_name(sync_load load) {
    switch (load) {
        case SYNC_LOAD_VEHICLE:
            return "vehicle";
        case SYNC_LOAD_DRAG:
            return "drag";
        case SYNC_LOAD_CONTROL:
            return "control";
    }
    return "";
}

void api_profile_pointer(api_buf *out, const api_request *req, sync_load load) {
    if (load == SYNC_LOAD_CONTROL && req->act.present) {
        api_buf_puts(out, "/actuation/shift_force");
    } else {
        api_buf_printf(out, "/loads/%s", api_load_name(load));
    }
}

void api_term_param_pointer(api_buf *out, const api_request *req, sync_load load, size_t term,
                            size_t param) {
    api_profile_pointer(out, req, load);
    if (req->profile_was_number[load]) {
        return;
    }
    const sync_profile *p = load == SYNC_LOAD_VEHICLE ? &req->sys.vehicle
                            : load == SYNC_LOAD_DRAG  ? &req->sys.drag
                                                      : &req->sys.control;
    const sync_term *t = &p->terms[term];
    api_buf_printf(out, "/%zu", term);
    if (req->term_was_number[load] != NULL && req->term_was_number[load][term]) {
        return;
    }
    switch (t->kind) {
        case SYNC_TERM_CONSTANT:
            api_buf_puts(out, "/value");
            break;
        case SYNC_TERM_HARMONIC:
            api_buf_puts(out, param == 0   ? "/amplitude"
                              : param == 1 ? "/angular_frequency"
                                           : "/phase");
            break;
        case SYNC_TERM_POLYNOMIAL:
            api_buf_printf(out, "/coefficients/%zu", param);
            break;
        case SYNC_TERM_TABLE:
            api_buf_printf(out, "/value/%zu", param);
            break;
    }
}
