/* svc_pool.c - a fixed pool of threads that large requests share their items over. */
#include "svc_base.h"

#include <stdlib.h>

/* One request's tasks: claimed one at a time, counted as they finish. */
struct svc_job {
    api_task_fn fn;
    void *ctx;
    size_t tasks, next, done;
    pthread_cond_t finished;
    struct svc_job *link; /* the queue of jobs with tasks left to claim */
};

/* Removes job from the queue (it has no task left to claim). Called with the lock held. */
static void unqueue(svc_pool *p, svc_job *job) {
    for (svc_job **at = &p->head; *at != NULL; at = &(*at)->link) {
        if (*at == job) {
            *at = job->link;
            return;
        }
    }
}

/* Claims the next task of job; called with the lock held and job->next < job->tasks. */
static size_t claim(svc_pool *p, svc_job *job) {
    size_t i = job->next++;
    if (job->next == job->tasks) {
        unqueue(p, job);
    }
    return i;
}

static void *pool_thread(void *arg) {
    svc_pool *p = arg;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (!p->stopping && p->head == NULL) {
            pthread_cond_wait(&p->work, &p->lock);
        }
        if (p->head == NULL) { /* stopping, and nothing left to help with */
            break;
        }
        svc_job *job = p->head;
        size_t i = claim(p, job);
        pthread_mutex_unlock(&p->lock);
        job->fn(job->ctx, i);
        pthread_mutex_lock(&p->lock);
        if (++job->done == job->tasks) {
            pthread_cond_signal(&job->finished);
        }
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

/* api_executor.run: the caller takes tasks itself too, so a busy pool only slows it down. */
static void pool_run(void *pool, size_t tasks, api_task_fn fn, void *ctx) {
    svc_pool *p = pool;
    svc_job job = {.fn = fn, .ctx = ctx, .tasks = tasks};
    if (tasks == 0) {
        return;
    }
    pthread_cond_init(&job.finished, NULL);
    pthread_mutex_lock(&p->lock);
    svc_job **tail = &p->head;
    while (*tail != NULL) {
        tail = &(*tail)->link;
    }
    *tail = &job;
    pthread_cond_broadcast(&p->work);
    while (job.next < job.tasks) {
        size_t i = claim(p, &job);
        pthread_mutex_unlock(&p->lock);
        fn(ctx, i);
        pthread_mutex_lock(&p->lock);
        job.done++;
    }
    while (job.done < job.tasks) {
        pthread_cond_wait(&job.finished, &p->lock);
    }
    pthread_mutex_unlock(&p->lock);
    pthread_cond_destroy(&job.finished);
}

bool svc_pool_start(svc_pool *p, unsigned threads) {
    *p = (svc_pool){.executor = {.run = pool_run, .pool = p, .workers = 1}};
    if (threads <= 1) {
        return true; /* a request's items run on its own thread */
    }
    p->threads = calloc(threads - 1, sizeof *p->threads);
    if (p->threads == NULL) {
        return false;
    }
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->work, NULL);
    p->started = true;
    for (unsigned i = 0; i + 1 < threads; i++) {
        if (pthread_create(&p->threads[i], NULL, pool_thread, p) != 0) {
            break;
        }
        p->n_threads++;
    }
    p->executor.workers = p->n_threads + 1;
    return p->n_threads + 1 == threads;
}

void svc_pool_stop(svc_pool *p) {
    if (!p->started) {
        return;
    }
    pthread_mutex_lock(&p->lock);
    p->stopping = true;
    pthread_cond_broadcast(&p->work);
    pthread_mutex_unlock(&p->lock);
    for (size_t i = 0; i < p->n_threads; i++) {
        pthread_join(p->threads[i], NULL);
    }
    pthread_cond_destroy(&p->work);
    pthread_mutex_destroy(&p->lock);
    free(p->threads);
    *p = (svc_pool){0};
}
