/* svc_log.c - structured logs: one JSON object per line on stderr, written with one write(2). */
#include "svc_base.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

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
    api_buf_printf(&b, "{\"ts\":\"%s.%03ldZ\",\"level\":\"%s\",\"msg\":", stamp,
                   ts.tv_nsec / 1000000, names[level]);
    api_buf_string(&b, msg, strlen(msg));
    api_buf_puts(&b, fields_json);
    api_buf_put(&b, "}\n", 2);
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
