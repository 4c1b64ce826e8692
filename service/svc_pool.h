/* svc_pool.h - the thread pool behind api_executor: sweeps, batches and studies on every core. */
#ifndef SVC_POOL_H
#define SVC_POOL_H

#include "../api/api.h"

#include <pthread.h>
#include <stdbool.h>
#include <stddef.h>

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
