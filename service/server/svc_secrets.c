/* svc_secrets.c - the token and TLS files: read at start, the token again on SIGHUP. */
#include "svc_server.h"

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Reads a whole small file (at most 1 MiB) into a NUL-terminated malloc'd buffer; NULL on error. */
char *svc_read_small_file(const char *path, size_t *len) {
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        return NULL;
    }
    char *buf = malloc(1024 * 1024 + 1);
    size_t n = buf ? fread(buf, 1, 1024 * 1024 + 1, f) : 0;
    fclose(f);
    if (buf == NULL || n > 1024 * 1024) {
        free(buf);
        return NULL;
    }
    buf[n] = '\0';
    *len = n;
    return buf;
}

const char *svc_load_token(svc_server *srv) {
    /* opened once, then judged by what was opened: no window between the check and the read */
    int fd = open(srv->cfg.token_file, O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        return "cannot read the token file";
    }
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        return "the token file is not a regular file";
    }
    if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
        close(fd);
        return "the token file is open to group or others (chmod 600 it, as ssh asks of keys)";
    }
    char *token = malloc(4097);
    ssize_t got = token != NULL ? read(fd, token, 4097) : -1;
    close(fd);
    if (got < 0 || got > 4096) {
        free(token);
        return got < 0 ? "cannot read the token file" : "the token file is over 4 kB";
    }
    size_t n = (size_t)got;
    token[n] = '\0';
    while (n > 0 && (token[n - 1] == '\n' || token[n - 1] == '\r' || token[n - 1] == ' ' ||
                     token[n - 1] == '\t')) {
        token[--n] = '\0';
    }
    if (n < 16 || strpbrk(token, " \t\r\n") != NULL) {
        free(token);
        return "the token must be one word of at least 16 characters";
    }
    pthread_rwlock_wrlock(&srv->token_lock);
    char *old = srv->token;
    srv->token = token;
    srv->token_len = n;
    pthread_rwlock_unlock(&srv->token_lock);
    free(old);
    return NULL;
}
