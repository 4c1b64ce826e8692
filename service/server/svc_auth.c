/* svc_auth.c - bearer token authentication of every route that is not open, in constant time. */
#include "svc_server.h"

#include <string.h>
#include <strings.h>

/* Whether a and b hold the same n and m bytes, in time that depends only on m (the given one). */
static bool same_secret(const char *secret, size_t n, const char *given, size_t m) {
    volatile unsigned char diff = (unsigned char)(n != m);
    for (size_t i = 0; i < m; i++) {
        diff |= (unsigned char)(given[i] ^ secret[n ? i % n : 0]);
    }
    return diff == 0 && n > 0;
}

/* Whether the request carries "Authorization: Bearer <token>" with the right token. */
bool svc_authorized(svc_server *srv, struct MHD_Connection *conn, bool *had_token) {
    const char *h =
        MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_AUTHORIZATION);
    *had_token = false;
    if (h == NULL || strncasecmp(h, "Bearer ", 7) != 0) {
        return false;
    }
    const char *tok = h + 7;
    while (*tok == ' ') {
        tok++;
    }
    size_t m = strlen(tok);
    while (m > 0 && (tok[m - 1] == ' ' || tok[m - 1] == '\t')) {
        m--;
    }
    *had_token = m > 0;
    pthread_rwlock_rdlock(&srv->token_lock); /* SIGHUP may be replacing it */
    bool ok = srv->token != NULL && same_secret(srv->token, srv->token_len, tok, m);
    pthread_rwlock_unlock(&srv->token_lock);
    return ok;
}
