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
    unsigned header_timeout; /* s for a request's headers, from accept or the previous answer */
    size_t min_body_rate;    /* bytes/s a body must keep up after header_timeout s of grace */
    unsigned max_queue;      /* requests handed to the pool and not yet answered */
    size_t max_inflight;     /* bytes of request bodies held and answers being sent, in all */
    char log_file[512];      /* empty: standard error */
    char trusted_proxy[256]; /* comma-separated addresses whose X-Forwarded-For is believed */
    bool log_text;           /* --log-format text: key=value lines instead of JSON objects */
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

/* ---- Logs: one JSON object per line on stderr (or key=value text) --------------------------- */

typedef struct {
    svc_log_level level;
    int fd;    /* standard error, or --log-file (reopened on SIGHUP onto the same descriptor) */
    bool text; /* --log-format text */
} svc_log;

/* Writes {"ts":…,"level":…,"msg":msg <fields>} where fields_json is "" or ,"k":v… (raw JSON),
 * with one write(2), to log->fd (standard error when log is zeroed). With log->text the same
 * line reads `TS LEVEL msg k=v …` (strings unquoted unless they hold a space, quote, = or
 * nothing; objects and arrays as their JSON). */
void svc_log_line(const svc_log *log, svc_log_level level, const char *msg,
                  const char *fields_json);
/* Opens path for appending (created 0640) onto log->fd, which then stays the same descriptor:
 * threads writing meanwhile write to the old file or the new one, never to a closed one.
 * False (errno set, the old file kept) when it cannot be opened. */
bool svc_log_open(svc_log *log, const char *path);

/* ---- The compute pool behind api_executor (svc_pool.c) ------------------------------------- */

/*
 * --threads CPU slots shared by every request's work. A request is a task: it runs on a worker
 * thread holding a slot, its sweep points, plans and samples shared out over helpers that also
 * need a slot; at every checkpoint of its work (between items, t_s searches and rendered rows,
 * through api_executor.stop) a worker hands its slot to a request that has not started yet, or,
 * after SVC_POOL_QUANTUM_S of running, to any work that waits: a small plan waits at most for
 * one chunk, and large requests take turns. A worker that waits (for helpers, for a slot) holds
 * no slot. Workers are threads of SVC_POOL_STACK bytes of stack that block every asynchronous
 * signal; they are started as needed, at most max_workers.
 */
#define SVC_POOL_STACK     (1024u * 1024u) /* the core's frames are near 40 kB, api's 20 kB */
#define SVC_POOL_QUANTUM_S 0.002           /* s of running before a worker gives way to others */

typedef struct svc_pool svc_pool;
typedef struct svc_task svc_task;
typedef struct svc_worker svc_worker;

/* Something waiting for a slot; the pool's business. */
typedef struct svc_waiter {
    struct svc_waiter *prev, *next;
    int kind;
    void *what;
    size_t index;
} svc_waiter;

/* One request's work, owned by the caller of svc_pool_submit until its run returns. */
struct svc_task {
    void (*run)(svc_task *t); /* the work: on a worker holding a slot */
    bool (*stop)(
        svc_task *t); /* asked at each checkpoint: true ends the work early (NULL: never) */
    void (*done)(svc_task *t); /* after run, once the pool no longer uses t (NULL: nothing) */
    size_t answer_bytes;       /* of a large answer being built, reserved by api_executor.reserve */
    api_executor executor;     /* this task's: run shares items, stop checkpoints, reserve waits */
    svc_pool *pool;
    svc_waiter wait; /* the pool's */
};

struct svc_pool {
    pthread_mutex_t lock;
    size_t slots, free_slots;  /* --threads, and how many no worker holds */
    svc_waiter fresh, resumed; /* waiting for a slot: tasks not started yet first, then the rest */
    atomic_size_t waiting;     /* entries of both queues, read without the lock at checkpoints */
    svc_worker *idle;          /* workers with nothing to do */
    svc_worker *all;           /* every worker started */
    size_t workers, max_workers;
    size_t tasks, max_tasks;        /* admitted and not finished; svc_pool_admit refuses beyond */
    size_t reserved, answer_budget; /* bytes of large answers being built, and their ceiling */
    svc_waiter memory;              /* tasks waiting for answer_budget */
    bool stopping, started;
    pthread_cond_t quiet;        /* no task left (svc_pool_stop waits on it) */
    api_executor executor;       /* for a caller that is not a task (tests, benchmarks) */
    size_t stack_size;           /* SVC_POOL_STACK unless a test sets it before svc_pool_start */
    atomic_size_t mask_failures; /* workers whose pthread_sigmask failed (none expected) */
};

/*
 * Sets up a pool of `threads` slots (at least 1) that admits at most max_tasks tasks at once,
 * and builds at most answer_budget bytes of large answers at once (0: threads x 64 MiB). No
 * thread starts until work comes. False (the pool unusable, nothing to stop) when a lock or
 * condition cannot be made. The pool must stay at its address until svc_pool_stop.
 */
bool svc_pool_start(svc_pool *p, unsigned threads);
bool svc_pool_start_with(svc_pool *p, unsigned threads, size_t max_tasks, size_t answer_budget);

/* Takes a place for one task: false when max_tasks are admitted (answer 503). Every admitted
 * task must be submitted. */
bool svc_pool_admit(svc_pool *p);
/* Queues an admitted task: t->run and t->stop set; the pool fills the rest. t->run is called
 * once on a worker, at once when a slot and an idle worker are free and nothing waits. When no
 * worker thread can be started at all, it runs on the calling thread. */
void svc_pool_submit(svc_pool *p, svc_task *t);

/* Lets every task finish, stops and joins the workers, frees the pool. */
void svc_pool_stop(svc_pool *p);

/* Worker threads started so far (for tests). */
size_t svc_pool_workers(svc_pool *p);

#endif
