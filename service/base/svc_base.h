/* svc_base.h - what every part of the program shares: configuration, logs, version, threads. */
#ifndef SVC_BASE_H
#define SVC_BASE_H

#include "../../api/api.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* The program's version, one place for --version, /healthz and the image. */
#define SVC_VERSION "0.1.0"

/* ---- Configuration --------------------------------------------------------------------------- */

typedef enum { SVC_LOG_DEBUG, SVC_LOG_INFO, SVC_LOG_WARN, SVC_LOG_ERROR } svc_log_level;

/* Everything `syncplan serve` can be told; svc_config_default gives the documented defaults. */
typedef struct {
    api_limits limits;
    size_t max_body;          /* bytes of one request body */
    char bind[64];            /* numeric IPv4 or IPv6 address */
    unsigned port;            /* 0 picks a free port */
    unsigned threads;         /* worker threads; 0 means one per core */
    unsigned timeout;         /* idle connection timeout, s */
    unsigned max_connections; /* open connections in all */
    unsigned max_per_ip;      /* open connections from one address */
    unsigned drain_timeout;   /* s to let requests in flight finish after SIGTERM */
    char cors_origin[256];    /* empty: CORS off */
    svc_log_level log_level;
    char token_file[512]; /* empty: no authentication */
    char tls_cert[512];   /* PEM files; both or neither */
    char tls_key[512];
} svc_config;

/* SVC_DEFAULT_* and the other limits of the server: core/sync_limits.h (through api.h). */

svc_config svc_config_default(void);

/*
 * Fills *cfg from SYNCPLAN_* environment variables, then from the flags in argv[1..argc), which
 * win. Returns 0 when all is well, 1 when --help was asked (help printed to stdout), and 2 on a
 * bad value or flag (the reason printed to stderr).
 */
int svc_config_parse(svc_config *cfg, int argc, char **argv);

/* The flags and their variables, for `syncplan serve --help`. */
void svc_config_help(void);

/* ---- Logs: one JSON object per line on stderr ------------------------------------------------ */

typedef struct {
    svc_log_level level;
} svc_log;

/* Writes {"ts":…,"level":…,"msg":msg <fields>} where fields_json is "" or ,"k":v… (raw JSON). */
void svc_log_line(const svc_log *log, svc_log_level level, const char *msg,
                  const char *fields_json);

/* ---- The thread pool behind api_executor (svc_pool.c) -----------------------------------------
 */

typedef struct svc_job svc_job;

typedef struct {
    pthread_mutex_t lock;
    pthread_cond_t work; /* a job was queued, or the pool stops */
    svc_job *head;       /* jobs with tasks left to claim, oldest first */
    bool stopping, started;
    pthread_t *threads;
    size_t n_threads;
    api_executor executor; /* what api_limits.executor points to */
} svc_pool;

/*
 * Starts threads - 1 pool threads (none for threads <= 1), so that one request's items run on
 * up to `threads` threads: its own and the pool's. Returns false when fewer could be started
 * (the pool still works with those). The pool must stay at its address until svc_pool_stop.
 */
bool svc_pool_start(svc_pool *p, unsigned threads);

/* Lets the pool threads finish the tasks they hold, joins them and frees the pool. Call it after
 * every request that may use the pool has returned. */
void svc_pool_stop(svc_pool *p);

#endif
