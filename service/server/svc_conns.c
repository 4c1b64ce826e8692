/* svc_conns.c - every open connection, and the reaper of slow ones: header deadline, body rate. */
#include "svc_server.h"

#include <linux/tcp.h> /* struct tcp_info with tcpi_bytes_received */
#include <arpa/inet.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>

/* The registry entry's extra state, kept beside the public fields. */
typedef struct {
    svc_conn c;
    bool baseline_due;   /* an answer was sent: read the bytes received so far next pass */
    uint64_t baseline;   /* bytes the client had sent when its last answer went out */
    double header_start; /* when bytes of a new request were first seen (0: none yet) */
} conn_entry;

bool svc_conns_init(svc_conns *cs) {
    cs->head.prev = cs->head.next = &cs->head;
    return pthread_mutex_init(&cs->lock, NULL) == 0;
}

void svc_conn_notify(void *cls, struct MHD_Connection *conn, void **socket_context,
                     enum MHD_ConnectionNotificationCode code) {
    svc_server *srv = cls;
    svc_conns *cs = &srv->conns;
    if (code == MHD_CONNECTION_NOTIFY_STARTED) {
        conn_entry *e = calloc(1, sizeof *e);
        const union MHD_ConnectionInfo *fd =
            MHD_get_connection_info(conn, MHD_CONNECTION_INFO_CONNECTION_FD);
        if (e == NULL || fd == NULL) {
            free(e);
            return; /* not watched: libmicrohttpd's idle timeout still applies */
        }
        e->c.fd = fd->connect_fd;
        e->c.ready_since = api_monotonic_s();
        e->c.closed_why = -1;
        pthread_mutex_lock(&cs->lock);
        e->c.next = cs->head.next;
        e->c.prev = &cs->head;
        cs->head.next->prev = &e->c;
        cs->head.next = &e->c;
        pthread_mutex_unlock(&cs->lock);
        *socket_context = e;
    } else if (code == MHD_CONNECTION_NOTIFY_CLOSED && *socket_context != NULL) {
        conn_entry *e = *socket_context;
        pthread_mutex_lock(&cs->lock); /* the reaper may be looking at it */
        e->c.prev->next = e->c.next;
        e->c.next->prev = e->c.prev;
        pthread_mutex_unlock(&cs->lock);
        free(e);
        *socket_context = NULL;
    }
}

svc_conn *svc_conn_of(struct MHD_Connection *conn) {
    const union MHD_ConnectionInfo *ci =
        MHD_get_connection_info(conn, MHD_CONNECTION_INFO_SOCKET_CONTEXT);
    return ci != NULL ? ci->socket_context : NULL;
}

bool svc_conn_request_begins(svc_server *srv, svc_conn *cc, bool has_body) {
    if (cc == NULL) {
        return true;
    }
    pthread_mutex_lock(&srv->conns.lock);
    bool open = cc->closed_why < 0;
    cc->in_request = true;
    atomic_store_explicit(&cc->receiving, has_body, memory_order_relaxed);
    atomic_store_explicit(&cc->received, 0, memory_order_relaxed);
    cc->body_since = api_monotonic_s();
    pthread_mutex_unlock(&srv->conns.lock);
    return open;
}

void svc_conn_body(svc_server *srv, svc_conn *cc, size_t received) {
    if (cc == NULL) {
        return;
    }
    (void)srv; /* the reaper reads both without the lock: it needs them only roughly */
    if (received == SIZE_MAX) {
        atomic_store_explicit(&cc->receiving, false, memory_order_relaxed);
    } else {
        atomic_store_explicit(&cc->received, received, memory_order_relaxed);
    }
}

int svc_conn_request_ends(svc_server *srv, svc_conn *cc, bool completed) {
    if (cc == NULL) {
        return -1;
    }
    conn_entry *e = (conn_entry *)cc;
    pthread_mutex_lock(&srv->conns.lock);
    cc->in_request = false;
    atomic_store_explicit(&cc->receiving, false, memory_order_relaxed);
    cc->ready_since = api_monotonic_s();
    e->header_start = 0.0;
    e->baseline_due = completed;
    int why = cc->closed_why;
    pthread_mutex_unlock(&srv->conns.lock);
    return why;
}

/* Bytes the client has sent on the connection since it opened (the kernel's count). */
static bool bytes_received(int fd, uint64_t *n) {
    struct tcp_info ti;
    socklen_t len = sizeof ti;
    memset(&ti, 0, sizeof ti);
    if (getsockopt(fd, IPPROTO_TCP, TCP_INFO, &ti, &len) != 0) {
        return false;
    }
    *n = ti.tcpi_bytes_received;
    return true;
}

/* Closes a slow connection: a 408 problem document first where the client sent part of a
 * request and the connection is plain HTTP, then shutdown (libmicrohttpd sees the end and
 * cleans up). Registry lock held, so the descriptor is still the connection's. */
static void close_slow(svc_server *srv, conn_entry *e, svc_close why, bool answer, double took) {
    static const char *const reasons[SVC_CLOSE_REASONS] = {"header_timeout", "body_rate"};
    e->c.closed_why = (int)why;
    atomic_fetch_add_explicit(&srv->metrics.closed[why], 1, memory_order_relaxed);
    if (answer && !srv->tls) {
        char body[256], msg[512];
        int n = snprintf(body, sizeof body,
                         "{\"type\":\"/problems/request-timeout\",\"title\":\"Request timeout\","
                         "\"status\":408,\"detail\":\"%s\"}\n",
                         why == SVC_CLOSE_HEADER_TIMEOUT
                             ? "the request's headers did not arrive within header-timeout"
                             : "the request's body arrived slower than min-body-rate");
        int m = snprintf(msg, sizeof msg,
                         "HTTP/1.1 408 Request Timeout\r\nContent-Type: application/problem+json"
                         "\r\nContent-Length: %d\r\nConnection: close\r\nCache-Control: no-store"
                         "\r\nX-Content-Type-Options: nosniff\r\n\r\n%s",
                         n, body);
        if (m > 0 && (size_t)m < sizeof msg) {
            ssize_t sent = send(e->c.fd, msg, (size_t)m, MSG_DONTWAIT | MSG_NOSIGNAL);
            (void)sent; /* best effort: the connection closes either way */
        }
    }
    shutdown(e->c.fd, SHUT_RDWR);
    char f[128];
    snprintf(f, sizeof f, ",\"reason\":\"%s\",\"status\":408,\"seconds\":%.1f", reasons[why], took);
    svc_log_line(&srv->log, SVC_LOG_INFO, "slow client closed", f);
}

void svc_conns_reap(svc_server *srv) {
    svc_conns *cs = &srv->conns;
    double now = api_monotonic_s(), limit = (double)srv->cfg.header_timeout;
    double rate = (double)srv->cfg.min_body_rate;
    pthread_mutex_lock(&cs->lock);
    for (svc_conn *c = cs->head.next; c != &cs->head; c = c->next) {
        conn_entry *e = (conn_entry *)c;
        if (c->closed_why >= 0) {
            continue;
        }
        if (c->in_request) {
            double allowed =
                limit + (double)atomic_load_explicit(&c->received, memory_order_relaxed) / rate;
            if (atomic_load_explicit(&c->receiving, memory_order_relaxed) &&
                now - c->body_since > allowed) {
                close_slow(srv, e, SVC_CLOSE_BODY_RATE, true, now - c->body_since);
            }
            continue;
        }
        /* Between requests: idle until the client sends a byte of the next one (the idle
         * --timeout is libmicrohttpd's); from then on its headers are due within the limit. */
        uint64_t got;
        if (!bytes_received(c->fd, &got)) {
            continue;
        }
        if (e->baseline_due) {
            e->baseline = got;
            e->baseline_due = false;
        } else if (e->header_start == 0.0 && got > e->baseline) {
            e->header_start = now;
        } else if (e->header_start > 0.0 && now - e->header_start > limit) {
            close_slow(srv, e, SVC_CLOSE_HEADER_TIMEOUT, true, now - e->header_start);
        }
    }
    pthread_mutex_unlock(&cs->lock);
}

/* Whether addr (numeric) is one of the comma-separated addresses of list. */
static bool listed(const char *list, const char *addr) {
    size_t n = strlen(addr);
    for (const char *p = list; *p != '\0';) {
        const char *end = strchr(p, ',');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        if (len == n && strncmp(p, addr, n) == 0) {
            return true;
        }
        p += len + (end != NULL);
    }
    return false;
}

void svc_client_address(const svc_server *srv, struct MHD_Connection *conn, char *out,
                        size_t size) {
    out[0] = '\0';
    const union MHD_ConnectionInfo *ci =
        MHD_get_connection_info(conn, MHD_CONNECTION_INFO_CLIENT_ADDRESS);
    if (ci == NULL || ci->client_addr == NULL) {
        return;
    }
    const struct sockaddr *sa = ci->client_addr;
    if (sa->sa_family == AF_INET) {
        inet_ntop(AF_INET, &((const struct sockaddr_in *)(const void *)sa)->sin_addr, out,
                  (socklen_t)size);
    } else if (sa->sa_family == AF_INET6) {
        inet_ntop(AF_INET6, &((const struct sockaddr_in6 *)(const void *)sa)->sin6_addr, out,
                  (socklen_t)size);
    }
    if (srv->cfg.trusted_proxy[0] == '\0' || !listed(srv->cfg.trusted_proxy, out)) {
        return;
    }
    /* the proxy's own view of its client: the last entry of X-Forwarded-For */
    const char *xff = MHD_lookup_connection_value(conn, MHD_HEADER_KIND, "X-Forwarded-For");
    if (xff == NULL) {
        return;
    }
    const char *last = strrchr(xff, ',');
    last = last ? last + 1 : xff;
    while (*last == ' ' || *last == '\t') {
        last++;
    }
    char addr[INET6_ADDRSTRLEN];
    size_t n = strcspn(last, " \t");
    unsigned char bin[16];
    if (n < sizeof addr) {
        memcpy(addr, last, n);
        addr[n] = '\0';
        if (inet_pton(AF_INET, addr, bin) == 1 || inet_pton(AF_INET6, addr, bin) == 1) {
            snprintf(out, size, "%s", addr);
        }
    }
}
