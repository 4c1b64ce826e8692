/* api_problem_list.c - a request's problems, and the RFC 9457 document that lists them. */
#include "api_problems.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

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
