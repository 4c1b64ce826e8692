/* svc_server.c - `syncplan serve`: start, the pool, signals, the drain and the stop. */
#include "svc_server.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <malloc.h>
#include <netinet/in.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
static void mhd_logger(void *cls, const char *fmt, va_list ap) {
    svc_server *srv = cls;
    char text[512];
    vsnprintf(text, sizeof text, fmt, ap);
    size_t n = strlen(text);
    while (n > 0 && (text[n - 1] == '\n' || text[n - 1] == '\r')) {
        text[--n] = '\0';
    }
    api_buf f;
    api_buf_init(&f);
    api_buf_puts(&f, ",\"detail\":");
    api_buf_string(&f, text, n);
    if (!f.failed) {
        svc_log_line(&srv->log, SVC_LOG_WARN, "libmicrohttpd", f.data);
    }
    api_buf_free(&f);
}
#pragma GCC diagnostic pop

/* Accepts every connection waiting on the (quiesced) listening socket and hands it to the
 * daemon; returns how many. */
static size_t adopt_backlog(struct MHD_Daemon *d, MHD_socket listen_fd) {
    int fl = fcntl(listen_fd, F_GETFL);
    if (fl < 0 || fcntl(listen_fd, F_SETFL, fl | O_NONBLOCK) < 0) {
        return 0;
    }
    size_t n = 0;
    for (;;) {
        struct sockaddr_storage ss;
        socklen_t len = sizeof ss;
        int fd = accept(listen_fd, (struct sockaddr *)&ss, &len);
        if (fd < 0) {
            if (errno == EINTR) {
                continue;
            }
            return n; /* EAGAIN: the backlog is empty */
        }
        if (MHD_add_connection(d, fd, (struct sockaddr *)&ss, len) == MHD_YES) {
            n++;
        } else {
            close(fd);
        }
    }
}

static void log_config(svc_server *srv, unsigned port, unsigned threads) {
    const svc_config *c = &srv->cfg;
    api_buf f;
    api_buf_init(&f);
    api_buf_puts(&f, ",\"version\":\"" SVC_VERSION "\",\"bind\":");
    api_buf_string(&f, c->bind, strlen(c->bind));
    api_buf_printf(
        &f,
        ",\"port\":%u,\"threads\":%u,\"max_body\":%zu,\"max_samples\":%zu,\"max_batch\":%zu,"
        "\"max_sweep_points\":%zu,\"timeout\":%u,\"max_connections\":%u,\"max_per_ip\":%u,"
        "\"drain_timeout\":%u,\"cors_origin\":",
        port, threads, c->max_body, c->limits.max_samples, c->limits.max_batch,
        c->limits.max_sweep_points, c->timeout, c->max_connections, c->max_per_ip,
        c->drain_timeout);
    if (c->cors_origin[0]) {
        api_buf_string(&f, c->cors_origin, strlen(c->cors_origin));
    } else {
        api_buf_puts(&f, "null");
    }
    static const char *const levels[] = {"debug", "info", "warn", "error"};
    api_buf_printf(&f, ",\"log_level\":\"%s\",\"auth\":%s,\"tls\":%s", levels[c->log_level],
                   c->token_file[0] ? "\"bearer\"" : "null", c->tls_cert[0] ? "true" : "false");
    svc_log_line(&srv->log, SVC_LOG_INFO, "start", f.data ? f.data : "");
    api_buf_free(&f);
}

static int fail_start(svc_server *srv, const char *what, const char *path) {
    api_buf f;
    api_buf_init(&f);
    api_buf_puts(&f, ",\"file\":");
    api_buf_string(&f, path, strlen(path));
    api_buf_puts(&f, ",\"error\":");
    api_buf_string(&f, what, strlen(what));
    svc_log_line(&srv->log, SVC_LOG_ERROR, "cannot start the server", f.data ? f.data : "");
    api_buf_free(&f);
    fprintf(stderr, "syncplan serve: %s: %s\n", path, what);
    return 1;
}

int svc_serve_main(int argc, char **argv) {
    static svc_server srv; /* lives as long as the daemon's threads */
    srv.cfg = svc_config_default();
    int rc = svc_config_parse(&srv.cfg, argc, argv);
    if (rc != 0) {
        return rc == 1 ? 0 : 2;
    }
    srv.log.level = srv.cfg.log_level;
    srv.limits = srv.cfg.limits;
    /* Blocks of 256 kB and more (bodies, answers with trajectories) always come from mmap and go
     * back to the OS when freed. Left dynamic, glibc raises the threshold to the largest block
     * freed so far, and later answers of that size stay resident in the heap. */
    mallopt(M_MMAP_THRESHOLD, 256 * 1024);
    svc_metrics_init(&srv.metrics);
    atomic_init(&srv.draining, false);
    if (srv.cfg.token_file[0] != '\0') {
        const char *why = svc_load_token(&srv);
        if (why != NULL) {
            return fail_start(&srv, why, srv.cfg.token_file);
        }
    }
    char *tls_cert = NULL, *tls_key = NULL;
    if (srv.cfg.tls_cert[0] != '\0') {
        size_t n;
        if (MHD_is_feature_supported(MHD_FEATURE_TLS) != MHD_YES) {
            return fail_start(&srv, "this libmicrohttpd has no TLS support", srv.cfg.tls_cert);
        }
        tls_cert = svc_read_small_file(srv.cfg.tls_cert, &n);
        if (tls_cert == NULL) {
            return fail_start(&srv, "cannot read the certificate", srv.cfg.tls_cert);
        }
        tls_key = svc_read_small_file(srv.cfg.tls_key, &n);
        if (tls_key == NULL) {
            return fail_start(&srv, "cannot read the private key", srv.cfg.tls_key);
        }
    }

    struct sockaddr_storage addr;
    memset(&addr, 0, sizeof addr);
    struct sockaddr_in *a4 = (struct sockaddr_in *)(void *)&addr;
    struct sockaddr_in6 *a6 = (struct sockaddr_in6 *)(void *)&addr;
    unsigned flags = MHD_USE_EPOLL_INTERNAL_THREAD | MHD_USE_ITC | MHD_USE_ERROR_LOG;
    if (tls_cert != NULL) {
        flags |= MHD_USE_TLS;
    }
    if (inet_pton(AF_INET, srv.cfg.bind, &a4->sin_addr) == 1) {
        a4->sin_family = AF_INET;
        a4->sin_port = htons((uint16_t)srv.cfg.port);
    } else {
        inet_pton(AF_INET6, srv.cfg.bind, &a6->sin6_addr);
        a6->sin6_family = AF_INET6;
        a6->sin6_port = htons((uint16_t)srv.cfg.port);
        flags |= MHD_USE_IPv6;
    }
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    unsigned threads = srv.cfg.threads ? srv.cfg.threads : (unsigned)(cores > 0 ? cores : 1);
    /* SIGTERM and SIGINT go to this thread's sigwait: block them before any thread starts (a
     * thread that left them unblocked would take them, and their default action ends the process
     * without the drain). */
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGTERM);
    sigaddset(&stop, SIGINT);
    pthread_sigmask(SIG_BLOCK, &stop, NULL);
    signal(SIGPIPE, SIG_IGN);

    /* a sweep, batch or study shares its items over `threads` threads: its own and the pool's */
    if (!svc_pool_start(&srv.pool, threads)) {
        svc_log_line(&srv.log, SVC_LOG_WARN, "fewer pool threads than asked", "");
    }
    srv.limits.executor = &srv.pool.executor;

    struct MHD_Daemon *d = MHD_start_daemon(
        flags, (uint16_t)srv.cfg.port, NULL, NULL, svc_handle, &srv, MHD_OPTION_EXTERNAL_LOGGER,
        mhd_logger, &srv, MHD_OPTION_SOCK_ADDR, (struct sockaddr *)&addr,
        MHD_OPTION_THREAD_POOL_SIZE, threads, MHD_OPTION_CONNECTION_TIMEOUT, srv.cfg.timeout,
        MHD_OPTION_CONNECTION_LIMIT, srv.cfg.max_connections, MHD_OPTION_PER_IP_CONNECTION_LIMIT,
        srv.cfg.max_per_ip, MHD_OPTION_NOTIFY_COMPLETED, svc_completed, &srv,
        MHD_OPTION_STRICT_FOR_CLIENT, 1, /* e.g. HTTP/1.1 without Host is a 400 */
        MHD_OPTION_CONNECTION_MEMORY_LIMIT, (size_t)SVC_CONNECTION_MEMORY,
        /* the TLS files; without TLS the list ends here instead */
        tls_cert != NULL ? MHD_OPTION_HTTPS_MEM_CERT : MHD_OPTION_END, tls_cert,
        MHD_OPTION_HTTPS_MEM_KEY, tls_key, MHD_OPTION_END);
    if (d == NULL) {
        char f[160];
        snprintf(f, sizeof f, ",\"bind\":\"%s\",\"port\":%u,\"error\":\"%s\"", srv.cfg.bind,
                 srv.cfg.port, strerror(errno));
        svc_log_line(&srv.log, SVC_LOG_ERROR, "cannot start the server", f);
        return 1;
    }
    const union MHD_DaemonInfo *info = MHD_get_daemon_info(d, MHD_DAEMON_INFO_BIND_PORT);
    unsigned port = info != NULL ? info->port : srv.cfg.port;
    log_config(&srv, port, threads);
    printf("syncplan listening on %s://%s%s%s:%u\n", tls_cert ? "https" : "http",
           strchr(srv.cfg.bind, ':') ? "[" : "", srv.cfg.bind, strchr(srv.cfg.bind, ':') ? "]" : "",
           port);
    fflush(stdout);

    /* Wait for SIGTERM or SIGINT; once a second, hand memory that connections and requests
     * freed back to the OS, so that resident memory follows the load down again. */
    int sig = 0;
    for (;;) {
        struct timespec tick = {1, 0};
        sig = sigtimedwait(&stop, NULL, &tick);
        if (sig == SIGTERM || sig == SIGINT) {
            break;
        }
        malloc_trim(0);
    }
    /* Drain: /readyz turns 503, no new connections, requests in flight finish. */
    atomic_store(&srv.draining, true);
    char f[96];
    snprintf(f, sizeof f, ",\"signal\":\"%s\",\"in_flight\":%lld",
             sig == SIGTERM ? "SIGTERM" : "SIGINT", (long long)atomic_load(&srv.metrics.in_flight));
    svc_log_line(&srv.log, SVC_LOG_INFO, "draining", f);
    MHD_socket listen_fd = MHD_quiesce_daemon(d);
    if (listen_fd != MHD_INVALID_SOCKET) {
        /* Connections that came before the signal but wait in the backlog (every worker was
         * busy) are clients already talking to us: serve them. Then stop the listening: the
         * descriptor must stay open until MHD_stop_daemon, but on Linux shutdown() ends it. */
        size_t adopted = adopt_backlog(d, listen_fd);
        shutdown(listen_fd, SHUT_RDWR);
        if (adopted > 0) {
            snprintf(f, sizeof f, ",\"adopted\":%zu", adopted);
            svc_log_line(&srv.log, SVC_LOG_DEBUG, "backlog served", f);
        }
    }
    /*
     * Requests in flight finish. A connection accepted while every worker was busy has not
     * started its request yet, so in_flight alone can read 0 too early: stop when no connection
     * is open, or when nothing has been in flight for SVC_DRAIN_QUIET s (idle workers would have
     * started any waiting request by then), and at the latest after --drain-timeout.
     */
    double deadline = api_monotonic_s() + srv.cfg.drain_timeout, quiet_since = -1.0;
    for (;;) {
        double t = api_monotonic_s();
        const union MHD_DaemonInfo *ci =
            MHD_get_daemon_info(d, MHD_DAEMON_INFO_CURRENT_CONNECTIONS);
        bool busy = atomic_load(&srv.metrics.in_flight) > 0;
        if (busy) {
            quiet_since = -1.0;
        } else if (quiet_since < 0.0) {
            quiet_since = t;
        }
        if ((ci != NULL && ci->num_connections == 0) || t >= deadline ||
            (!busy && t - quiet_since >= SVC_DRAIN_QUIET)) {
            break;
        }
        struct timespec ts = {0, 10 * 1000 * 1000};
        nanosleep(&ts, NULL);
    }
    long long left = (long long)atomic_load(&srv.metrics.in_flight);
    MHD_stop_daemon(d);
    svc_pool_stop(&srv.pool); /* no request is left that could use it */
    if (listen_fd != MHD_INVALID_SOCKET) {
        close(listen_fd);
    }
    snprintf(f, sizeof f, ",\"unfinished\":%lld", left);
    svc_log_line(&srv.log, SVC_LOG_INFO, "stopped", f);
    free(tls_cert);
    free(tls_key);
    free(srv.token);
    return 0;
}
