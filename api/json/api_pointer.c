/* api_pointer.c - JSON Pointers (RFC 6901): built token by token, and resolved in a document. */
#include "api_json.h"

#include <string.h>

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
