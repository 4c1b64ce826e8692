/* svc_log.c - structured logs: one JSON object (or key=value text) per line, with one write(2). */
#include "svc_base.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* The end of the JSON value at p (a string, object, array or scalar) within [p, end). */
static const char *json_value_end(const char *p, const char *end) {
    int depth = 0;
    bool in_string = false;
    for (; p < end; p++) {
        if (in_string) {
            if (*p == '\\') {
                p++;
            } else if (*p == '"') {
                in_string = false;
                if (depth == 0) {
                    return p + 1;
                }
            }
        } else if (*p == '"') {
            in_string = true;
        } else if (*p == '{' || *p == '[') {
            depth++;
        } else if (*p == '}' || *p == ']') {
            depth--;
        } else if (*p == ',' && depth == 0) {
            return p;
        }
        if (depth == 0 && !in_string && (*p == '}' || *p == ']')) {
            return p + 1;
        }
    }
    return end;
}

/* ,"k":v… as ` k=v…`: a plain string unquoted, anything else as its JSON. */
static void fields_as_text(api_buf *b, const char *json) {
    const char *p = json, *end = json + strlen(json);
    while (p < end) {
        if (*p == ',') {
            p++;
            continue;
        }
        const char *key_end = json_value_end(p, end); /* the key, a JSON string */
        if (*p != '"' || key_end >= end || *key_end != ':') {
            api_buf_put(b, " ", 1); /* not a field list: as it is */
            api_buf_put(b, p, (size_t)(end - p));
            return;
        }
        api_buf_put(b, " ", 1);
        api_buf_put(b, p + 1, (size_t)(key_end - p - 2));
        api_buf_put(b, "=", 1);
        const char *v = key_end + 1, *v_end = json_value_end(v, end);
        size_t n = (size_t)(v_end - v);
        bool plain = *v == '"' && n > 2 && strcspn(v + 1, " \"=\\") >= n - 2;
        if (plain) {
            api_buf_put(b, v + 1, n - 2);
        } else {
            api_buf_put(b, v, n);
        }
        p = v_end;
    }
}

void svc_log_line(const svc_log *log, svc_log_level level, const char *msg,
                  const char *fields_json) {
    static const char *const names[] = {"debug", "info", "warn", "error"};
    if (level < log->level) {
        return;
    }
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    struct tm tm;
    gmtime_r(&ts.tv_sec, &tm);
    char stamp[40];
    strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &tm);
    api_buf b;
    api_buf_init(&b);
    if (log->text) {
        api_buf_printf(&b, "%s.%03ldZ %-5s %s", stamp, ts.tv_nsec / 1000000, names[level], msg);
        fields_as_text(&b, fields_json);
        api_buf_put(&b, "\n", 1);
    } else {
        api_buf_printf(&b, "{\"ts\":\"%s.%03ldZ\",\"level\":\"%s\",\"msg\":", stamp,
                       ts.tv_nsec / 1000000, names[level]);
        api_buf_string(&b, msg, strlen(msg));
        api_buf_puts(&b, fields_json);
        api_buf_put(&b, "}\n", 2);
    }
    if (!b.failed) {
        size_t off = 0;
        while (off < b.len) {
            ssize_t n = write(log->fd > 0 ? log->fd : STDERR_FILENO, b.data + off, b.len - off);
            if (n <= 0) {
                break;
            }
            off += (size_t)n;
        }
    }
    api_buf_free(&b);
}

bool svc_log_open(svc_log *log, const char *path) {
    int fd = open(path, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0640);
    if (fd < 0) {
        return false;
    }
    if (log->fd <= 0) { /* the first time: a descriptor of its own, above the standard three */
        int high = fcntl(fd, F_DUPFD_CLOEXEC, 3);
        close(fd);
        log->fd = high;
        return high >= 0;
    }
    /* dup2 replaces the old file in one step: a write in another thread goes to one or the
     * other, never to a closed descriptor */
    int rc = dup2(fd, log->fd);
    int saved = errno;
    close(fd);
    errno = saved;
    return rc >= 0;
}
