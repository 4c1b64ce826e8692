/* svc_secrets.c - the token and TLS files read at start. */
#include "svc_server.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
    size_t n;
    srv->token = svc_read_small_file(srv->cfg.token_file, &n);
    if (srv->token == NULL) {
        return "cannot read the token file";
    }
    while (n > 0 && (srv->token[n - 1] == '\n' || srv->token[n - 1] == '\r' ||
                     srv->token[n - 1] == ' ' || srv->token[n - 1] == '\t')) {
        srv->token[--n] = '\0';
    }
    if (n < 16 || strpbrk(srv->token, " \t\r\n") != NULL) {
        return "the token must be one word of at least 16 characters";
    }
    srv->token_len = n;
    return NULL;
}
