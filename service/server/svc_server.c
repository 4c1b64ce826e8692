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
        "\"drain_timeout\":%u,\"header_timeout\":%u,\"min_body_rate\":%zu,\"max_queue\":%u,"
        "\"max_inflight_bytes\":%zu,\"max_answer_bytes\":%zu,\"cors_origin\":",
        port, threads, c->max_body, c->limits.max_samples, c->limits.max_batch,
        c->limits.max_sweep_points, c->timeout, c->max_connections, c->max_per_ip, c->drain_timeout,
        c->header_timeout, c->min_body_rate, c->max_queue, c->max_inflight,
        c->limits.max_answer_bytes);
    if (c->cors_origin[0]) {
        api_buf_string(&f, c->cors_origin, strlen(c->cors_origin));
    } else {
        api_buf_puts(&f, "null");
    }
    static const char *const levels[] = {"debug", "info", "warn", "error"};
    api_buf_printf(&f, ",\"log_level\":\"%s\",\"log_format\":\"%s\",\"auth\":%s,\"tls\":%s",
                   levels[c->log_level], c->log_text ? "text" : "json",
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

/* Whether the listening address can be bound, tried before the daemon starts so that a port in
 * use (or one the user may not bind) is told in one line that names the flag to change, instead
 * of libmicrohttpd's warning and a second error line. True when it can (or the port is 0). */
static bool can_bind(svc_server *srv, const struct sockaddr_storage *addr, socklen_t len) {
    if (srv->cfg.port == 0) {
        return true;
    }
    int fd = socket(addr->ss_family, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) {
        return true; /* the daemon will say why */
    }
    int one = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one); /* as the daemon binds */
    bool ok = bind(fd, (const struct sockaddr *)addr, len) == 0;
    int why = errno;
    close(fd);
    if (ok || (why != EADDRINUSE && why != EACCES && why != EADDRNOTAVAIL)) {
        return true;
    }
    char msg[256], f[128];
    const char *b = srv->cfg.bind;
    const char *open = strchr(b, ':') ? "[" : "", *close_ = strchr(b, ':') ? "]" : "";
    if (why == EADDRINUSE) {
        snprintf(msg, sizeof msg,
                 "port %u on %s is in use by another program: choose another with --port PORT "
                 "(or SYNCPLAN_PORT; --port 0 picks a free one)",
                 srv->cfg.port, b);
    } else if (why == EACCES) {
        snprintf(msg, sizeof msg,
                 "port %u needs privileges to listen on: choose one from 1024 up with --port PORT",
                 srv->cfg.port);
    } else {
        snprintf(msg, sizeof msg, "%s%s%s is no address of this machine: change --bind", open, b,
                 close_);
    }
    snprintf(f, sizeof f, ",\"bind\":\"%s\",\"port\":%u,\"error\":\"%s\"", b, srv->cfg.port,
             strerror(why));
    svc_log_line(&srv->log, SVC_LOG_ERROR, msg, f);
    if (srv->log.fd > 0) { /* the log goes to --log-file: the terminal hears it too */
        fprintf(stderr, "syncplan serve: %s\n", msg);
    }
    return false;
}

/* The signals the server waits for: SIGTERM and SIGINT stop, SIGHUP and SIGUSR1 reopen. */
static void wait_set(sigset_t *set) {
    sigemptyset(set);
    sigaddset(set, SIGTERM);
    sigaddset(set, SIGINT);
    sigaddset(set, SIGHUP);
    sigaddset(set, SIGUSR1);
}

static const char *signal_name(int sig) {
    return sig == SIGTERM  ? "SIGTERM"
           : sig == SIGINT ? "SIGINT"
           : sig == SIGHUP ? "SIGHUP"
                           : "SIGUSR1";
}

/* SIGHUP (and SIGUSR1): the log file reopened (after rotation), and on SIGHUP the token file
 * read again; what fails keeps what was there, and is logged. */
static void reopen(svc_server *srv, int sig) {
    api_buf f;
    api_buf_init(&f);
    api_buf_printf(&f, ",\"signal\":\"%s\"", signal_name(sig));
    bool ok = true;
    if (srv->cfg.log_file[0] != '\0') {
        bool opened = svc_log_open(&srv->log, srv->cfg.log_file);
        api_buf_printf(&f, ",\"log_file\":%s", opened ? "\"reopened\"" : "\"kept\"");
        ok &= opened;
    }
    if (sig == SIGHUP && srv->cfg.token_file[0] != '\0') {
        const char *why = svc_load_token(srv);
        api_buf_puts(&f, ",\"token_file\":");
        if (why == NULL) {
            api_buf_puts(&f, "\"reread\"");
        } else {
            api_buf_puts(&f, "\"kept\",\"error\":");
            api_buf_string(&f, why, strlen(why));
        }
        ok &= why == NULL;
    }
    svc_log_line(&srv->log, ok ? SVC_LOG_INFO : SVC_LOG_ERROR, "reopened", f.data ? f.data : "");
    api_buf_free(&f);
}

/* Waits up to `seconds` for a signal of the set, handling SIGHUP and SIGUSR1 on the way;
 * returns SIGTERM or SIGINT when one came, else 0. */
static int next_stop(svc_server *srv, const sigset_t *set, double seconds) {
    struct timespec tick = {(time_t)seconds, (long)((seconds - (double)(time_t)seconds) * 1e9)};
    int sig = sigtimedwait(set, NULL, &tick);
    if (sig == SIGHUP || sig == SIGUSR1) {
        reopen(srv, sig);
        return 0;
    }
    return sig == SIGTERM || sig == SIGINT ? sig : 0;
}

/* A second SIGTERM or SIGINT during the drain: out at once. */
static _Noreturn void exit_now(svc_server *srv, int sig) {
    char f[64];
    snprintf(f, sizeof f, ",\"signal\":\"%s\",\"in_flight\":%lld", signal_name(sig),
             (long long)atomic_load(&srv->metrics.in_flight));
    svc_log_line(&srv->log, SVC_LOG_WARN, "second signal: exiting at once", f);
    _exit(1);
}

/* Ticks of the waits below: the reaper's period. */
static int tick(svc_server *srv, const sigset_t *set) {
    svc_conns_reap(srv);
    return next_stop(srv, set, SVC_REAP_PERIOD_S);
}

/*
 * The drain. Requests in flight finish: stop when no connection is open, or when nothing has
 * been in flight for SVC_DRAIN_QUIET s (a connection accepted while every worker was busy has
 * not started its request yet, so in_flight alone can read 0 too early), at the latest after
 * --drain-timeout. Then whatever work is left is cancelled and answered 503 with Connection:
 * close, with SVC_DRAIN_FLUSH s for those answers to leave. Returns the requests left unfinished.
 */
static long long drain(svc_server *srv, struct MHD_Daemon *d, const sigset_t *set) {
    double deadline = api_monotonic_s() + srv->cfg.drain_timeout, quiet_since = -1.0;
    for (;;) {
        double t = api_monotonic_s();
        const union MHD_DaemonInfo *ci =
            MHD_get_daemon_info(d, MHD_DAEMON_INFO_CURRENT_CONNECTIONS);
        bool busy = atomic_load(&srv->metrics.in_flight) > 0;
        if (busy) {
            quiet_since = -1.0;
        } else if (quiet_since < 0.0) {
            quiet_since = t;
        }
        if ((ci != NULL && ci->num_connections == 0) || t >= deadline ||
            (!busy && t - quiet_since >= SVC_DRAIN_QUIET)) {
            break;
        }
        int sig = tick(srv, set);
        if (sig != 0) {
            exit_now(srv, sig);
        }
    }
    long long left = (long long)atomic_load(&srv->metrics.queued);
    if (left > 0) {
        char f[64];
        snprintf(f, sizeof f, ",\"cancelled\":%lld", left);
        svc_log_line(&srv->log, SVC_LOG_WARN, "drain timeout: cancelling the work left", f);
    }
    atomic_store(&srv->cancel_all, true); /* every checkpoint says stop from now on */
    svc_pool_stop(&srv->pool);            /* the work left stops at its next checkpoint */
    double flush = api_monotonic_s() + SVC_DRAIN_FLUSH;
    /* until every request is complete (its answer sent): counting them out of the queue is not
     * enough, that happens just before their answers are queued */
    while (atomic_load(&srv->metrics.in_flight) > 0 && api_monotonic_s() < flush) {
        int sig = next_stop(srv, set, 0.01); /* the 503s leave */
        if (sig != 0) {
            exit_now(srv, sig);
        }
    }
    return left;
}

int svc_serve_main(int argc, char **argv) {
    static svc_server srv; /* lives as long as the daemon's threads */
    srv.cfg = svc_config_default();
    int rc = svc_config_parse(&srv.cfg, argc, argv);
    if (rc != 0) {
        return rc == 1 ? 0 : 2;
    }
    srv.log.level = srv.cfg.log_level;
    srv.log.text = srv.cfg.log_text;
    if (srv.cfg.log_file[0] != '\0' && !svc_log_open(&srv.log, srv.cfg.log_file)) {
        return fail_start(&srv, strerror(errno), srv.cfg.log_file);
    }
    srv.limits = srv.cfg.limits;
    /* Blocks of 256 kB and more (bodies, answers with trajectories) always come from mmap and go
     * back to the OS when freed. Left dynamic, glibc raises the threshold to the largest block
     * freed so far, and later answers of that size stay resident in the heap. */
    mallopt(M_MMAP_THRESHOLD, 256 * 1024);
    /* An answer is made on a worker and freed by the connection thread that sent it: without a
     * pad, each such free can shrink the worker's heap and the next answer fault its pages in
     * again (a page fault for every third small plan, measured). */
    mallopt(M_TOP_PAD, 1024 * 1024);
    svc_metrics_init(&srv.metrics);
    atomic_init(&srv.draining, false);
    atomic_init(&srv.cancel_all, false);
    atomic_init(&srv.bytes_in_flight, 0);
    if (pthread_rwlock_init(&srv.token_lock, NULL) != 0 || !svc_conns_init(&srv.conns)) {
        return fail_start(&srv, "cannot make a lock", "-");
    }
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
        srv.tls = true;
    }

    struct sockaddr_storage addr;
    memset(&addr, 0, sizeof addr);
    struct sockaddr_in *a4 = (struct sockaddr_in *)(void *)&addr;
    struct sockaddr_in6 *a6 = (struct sockaddr_in6 *)(void *)&addr;
    unsigned flags =
        MHD_USE_EPOLL_INTERNAL_THREAD | MHD_USE_ITC | MHD_ALLOW_SUSPEND_RESUME | MHD_USE_ERROR_LOG;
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
    if (!can_bind(&srv, &addr,
                  addr.ss_family == AF_INET ? (socklen_t)sizeof *a4 : (socklen_t)sizeof *a6)) {
        return 1;
    }
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    unsigned threads = srv.cfg.threads ? srv.cfg.threads : (unsigned)(cores > 0 ? cores : 1);
    /* The signals go to this thread's sigwait: block them before any thread starts (a thread
     * that left them unblocked would take them, and their default action ends the process
     * without the drain); the pool's workers block every signal themselves. */
    sigset_t set;
    wait_set(&set);
    if (pthread_sigmask(SIG_BLOCK, &set, NULL) != 0) {
        return fail_start(&srv, "cannot block the signals", "-");
    }
    signal(SIGPIPE, SIG_IGN);

    /* every request's work: --threads slots, at most --max-queue requests at once, and large
     * answers built at most --threads at a time (threads x --max-answer-bytes) */
    if (!svc_pool_start_with(&srv.pool, threads, srv.cfg.max_queue,
                             (size_t)threads * srv.cfg.limits.max_answer_bytes)) {
        return fail_start(&srv, "cannot make the compute pool's locks", "-");
    }

    /* connection threads: one listening thread, or a pool of --threads (libmicrohttpd warns
     * when a pool of one is asked for, so then the option is left out) */
    struct MHD_OptionItem conn_threads[] = {
        {threads > 1 ? MHD_OPTION_THREAD_POOL_SIZE : MHD_OPTION_END, (intptr_t)threads, NULL},
        {MHD_OPTION_END, 0, NULL}};
    struct MHD_Daemon *d = MHD_start_daemon(
        flags, (uint16_t)srv.cfg.port, NULL, NULL, svc_handle, &srv, MHD_OPTION_EXTERNAL_LOGGER,
        mhd_logger, &srv, MHD_OPTION_SOCK_ADDR, (struct sockaddr *)&addr, MHD_OPTION_ARRAY,
        conn_threads, MHD_OPTION_CONNECTION_TIMEOUT, srv.cfg.timeout, MHD_OPTION_CONNECTION_LIMIT,
        srv.cfg.max_connections, MHD_OPTION_PER_IP_CONNECTION_LIMIT, srv.cfg.max_per_ip,
        MHD_OPTION_NOTIFY_COMPLETED, svc_completed, &srv, MHD_OPTION_NOTIFY_CONNECTION,
        svc_conn_notify, &srv, MHD_OPTION_UNESCAPE_CALLBACK, svc_unescape, &srv,
        MHD_OPTION_STRICT_FOR_CLIENT, 1, /* HTTP/1.1 without Host: 400 */
        MHD_OPTION_CONNECTION_MEMORY_LIMIT, (size_t)SVC_CONNECTION_MEMORY,
        /* the TLS files; without TLS the list ends here instead */
        tls_cert != NULL ? MHD_OPTION_HTTPS_MEM_CERT : MHD_OPTION_END, tls_cert,
        MHD_OPTION_HTTPS_MEM_KEY, tls_key, MHD_OPTION_END);
    if (d == NULL) {
        char f[160];
        snprintf(f, sizeof f, ",\"bind\":\"%s\",\"port\":%u,\"error\":\"%s\"", srv.cfg.bind,
                 srv.cfg.port, strerror(errno));
        svc_log_line(&srv.log, SVC_LOG_ERROR, "cannot start the server", f);
        svc_pool_stop(&srv.pool);
        return 1;
    }
    const union MHD_DaemonInfo *info = MHD_get_daemon_info(d, MHD_DAEMON_INFO_BIND_PORT);
    unsigned port = info != NULL ? info->port : srv.cfg.port;
    log_config(&srv, port, threads);
    printf("syncplan listening on %s://%s%s%s:%u\n", tls_cert ? "https" : "http",
           strchr(srv.cfg.bind, ':') ? "[" : "", srv.cfg.bind, strchr(srv.cfg.bind, ':') ? "]" : "",
           port);
    fflush(stdout);

    /* Serve until SIGTERM or SIGINT: reap slow connections every tick; once a second, hand
     * memory that connections and requests freed back to the OS, so that resident memory
     * follows the load down again. */
    int sig = 0;
    double next_trim = api_monotonic_s() + 1.0;
    while ((sig = tick(&srv, &set)) == 0) {
        if (api_monotonic_s() >= next_trim) {
            malloc_trim(0);
            next_trim = api_monotonic_s() + 1.0;
        }
    }
    /* Drain: /readyz turns 503, no new connections, requests in flight finish. */
    atomic_store(&srv.draining, true);
    char f[96];
    snprintf(f, sizeof f, ",\"signal\":\"%s\",\"in_flight\":%lld", signal_name(sig),
             (long long)atomic_load(&srv.metrics.in_flight));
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
    long long left = drain(&srv, d, &set);
    MHD_stop_daemon(d); /* after the pool: no work is left that could resume a connection */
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
