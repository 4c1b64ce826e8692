/* svc_framing.c - the message framing a proxy in front could read otherwise: refused (RFC 9112). */
#include "svc_server.h"

#include <string.h>
#include <strings.h>

size_t svc_unescape(void *cls, struct MHD_Connection *conn, char *s) {
    (void)cls;
    svc_conn *cc = strstr(s, "%00") != NULL ? svc_conn_of(conn) : NULL;
    if (cc != NULL) { /* the request would be read as a shorter one: it is refused */
        cc->nul_in_target = true;
    }
    return MHD_http_unescape(s);
}

typedef struct {
    int content_lengths, transfer_encodings;
    const char *length; /* the first Content-Length */
    bool differ, folded, unknown_coding;
} headers_seen;

/*
 * libmicrohttpd 0.9.75 keeps each header as two pointers into the request's own buffer: the
 * name, then its value after the colon and blanks. A line folded onto the next (obs-fold) is
 * joined onto a copy of the name, so its value no longer follows its name: that is the sign.
 */
static bool follows_its_name(const char *key, size_t key_size, const char *value) {
    const char *p = key + key_size + 1; /* past the NUL written over the colon */
    while (p < value && (*p == ' ' || *p == '\t')) {
        p++;
    }
    return p == value;
}

static enum MHD_Result look(void *cls, enum MHD_ValueKind kind, const char *key,
                            const char *value) {
    (void)kind;
    headers_seen *h = cls;
    if (key == NULL || value == NULL) {
        return MHD_YES;
    }
    if (!follows_its_name(key, strlen(key), value)) {
        h->folded = true;
    }
    if (strcasecmp(key, MHD_HTTP_HEADER_CONTENT_LENGTH) == 0) {
        if (h->content_lengths++ == 0) {
            h->length = value;
        } else if (strcmp(h->length, value) != 0) {
            h->differ = true;
        }
    } else if (strcasecmp(key, MHD_HTTP_HEADER_TRANSFER_ENCODING) == 0) {
        h->transfer_encodings++;
        h->unknown_coding |= strcasecmp(value, "chunked") != 0;
    }
    return MHD_YES;
}

int svc_framing_problem(struct MHD_Connection *conn, const svc_conn *cc, const char *version,
                        const char **detail) {
    if (cc != NULL && cc->nul_in_target) {
        *detail = "the request target holds %00, a NUL byte: no path or value may";
        return 400;
    }
    headers_seen h = {0};
    MHD_get_connection_values(conn, MHD_HEADER_KIND, look, &h);
    if (h.folded) {
        *detail = "a header line is folded onto the next (obs-fold, RFC 9112 section 5.2)";
        return 400;
    }
    if (h.transfer_encodings > 0 && h.content_lengths > 0) {
        *detail = "Transfer-Encoding together with Content-Length (RFC 9112 section 6.3)";
        return 400;
    }
    if (h.differ) {
        *detail = "two different Content-Length values";
        return 400;
    }
    if (h.transfer_encodings > 1) {
        *detail = "more than one Transfer-Encoding header";
        return 400;
    }
    if (h.transfer_encodings > 0 && strcmp(version, MHD_HTTP_VERSION_1_0) == 0) {
        *detail = "Transfer-Encoding in an HTTP/1.0 request (RFC 9112 section 6.1)";
        return 400;
    }
    if (h.unknown_coding) {
        *detail = "syncplan reads only Transfer-Encoding: chunked";
        return 501;
    }
    return 0;
}
