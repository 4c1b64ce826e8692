/* api_buf.c - growable output buffers and the JSON string and number writers. */
#include "api_base.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void api_buf_init(api_buf *b) {
    b->data = NULL;
    b->len = b->cap = 0;
    b->failed = false;
    b->nonfinite = 0;
    b->plain = false;
}

void api_buf_free(api_buf *b) {
    if (b == NULL) {
        return;
    }
    free(b->data);
    api_buf_init(b);
}

bool api_buf_grow(api_buf *b, size_t extra) {
    if (b->failed) {
        return false;
    }
    if (b->cap - b->len > extra) {
        return true;
    }
    size_t cap = b->cap ? b->cap : 256;
    while (cap - b->len <= extra) {
        if (cap > ((size_t)-1) / 2) {
            b->failed = true;
            return false;
        }
        cap *= 2;
    }
    char *p = realloc(b->data, cap);
    if (p == NULL) {
        b->failed = true;
        return false;
    }
    b->data = p;
    b->cap = cap;
    return true;
}

void api_buf_put(api_buf *b, const char *s, size_t n) {
    if (n == 0 || !api_buf_reserve(b, n)) {
        return;
    }
    memcpy(b->data + b->len, s, n);
    b->len += n;
    b->data[b->len] = '\0';
}

void api_buf_puts(api_buf *b, const char *s) {
    api_buf_put(b, s, strlen(s));
}

void api_buf_string(api_buf *b, const char *s, size_t n) {
    static const char hex[] = "0123456789abcdef";
    if (!api_buf_reserve(b, n + 2)) {
        return;
    }
    api_buf_putc(b, '"');
    size_t start = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c >= 0x20 && c != '"' && c != '\\') {
            continue;
        }
        api_buf_put(b, s + start, i - start);
        start = i + 1;
        switch (c) {
            case '"':
                api_buf_put(b, "\\\"", 2);
                break;
            case '\\':
                api_buf_put(b, "\\\\", 2);
                break;
            case '\n':
                api_buf_put(b, "\\n", 2);
                break;
            case '\t':
                api_buf_put(b, "\\t", 2);
                break;
            case '\r':
                api_buf_put(b, "\\r", 2);
                break;
            default: {
                char esc[6] = {'\\', 'u', '0', '0', hex[c >> 4], hex[c & 15]};
                api_buf_put(b, esc, 6);
            }
        }
    }
    api_buf_put(b, s + start, n - start);
    api_buf_putc(b, '"');
}

void api_buf_number(api_buf *b, double v) {
    if (!isfinite(v)) {
        b->nonfinite++;
    }
    if (!api_buf_reserve(b, API_DOUBLE_MAX)) {
        return;
    }
    b->len += api_format_double(v, b->data + b->len);
    b->data[b->len] = '\0';
}

void api_buf_number_array(api_buf *b, const double *values, size_t stride, size_t n) {
    if (n > ((size_t)-1) / (API_DOUBLE_MAX + 1) - 4 ||
        !api_buf_reserve(b, n * (API_DOUBLE_MAX + 1) + 2)) {
        b->failed = true;
        return;
    }
    char *o = b->data + b->len;
    *o++ = '[';
    for (size_t i = 0; i < n; i++) {
        double v = values[i * stride];
        b->nonfinite += isfinite(v) ? 0u : 1u;
        if (i) {
            *o++ = ',';
        }
        o += api_format_double(v, o);
    }
    *o++ = ']';
    *o = '\0';
    b->len = (size_t)(o - b->data);
}

void api_buf_printf(api_buf *b, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    char small[256];
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0) {
        return;
    }
    if ((size_t)n < sizeof small) {
        api_buf_put(b, small, (size_t)n);
        return;
    }
    if (!api_buf_reserve(b, (size_t)n + 1)) {
        return;
    }
    va_start(ap, fmt);
    vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

void api_buf_key(api_buf *b, const char *k) {
    api_buf_putc(b, '"');
    api_buf_puts(b, k);
    api_buf_put(b, "\":", 2);
}

void api_buf_member_number(api_buf *b, const char *k, double v, bool comma) {
    if (comma) {
        api_buf_putc(b, ',');
    }
    api_buf_key(b, k);
    api_buf_number(b, v);
}

void api_buf_warning(api_buf *b, bool *first, const char *code, const char *message) {
    if (b->plain) { /* one line a warning, for a figure to write out */
        api_buf_printf(b, "%s: %s\n", code, message);
        *first = false;
        return;
    }
    api_buf_puts(b, *first ? "{\"code\":" : ",{\"code\":");
    *first = false;
    api_buf_string(b, code, strlen(code));
    api_buf_puts(b, ",\"message\":");
    api_buf_string(b, message, strlen(message));
    api_buf_putc(b, '}');
}

void api_buf_message_number(api_buf *m, double v) {
    char t[API_DOUBLE_MAX];
    api_buf_put(m, t, api_format_double(v, t));
}

void api_response_free(api_response *resp) {
    if (resp != NULL) {
        api_buf_free(&resp->body);
    }
}
