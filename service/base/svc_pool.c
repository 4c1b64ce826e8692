/* svc_pool.c - the compute pool: --threads slots that every request's work takes turns on. */
#include "svc_base.h"

#include <sched.h>
#include <signal.h>
#include <stdlib.h>

/* What waits in a queue: a task not started, a helper of a shared-out request, or a worker that
 * gave its slot away (at a checkpoint, or to wait for helpers or memory). */
enum { WAIT_TASK = 1, WAIT_HELPER, WAIT_WORKER };

/* Answers below this many bytes are not counted against the pool's answer budget. */
#define SMALL_ANSWER (1024u * 1024u)

struct svc_worker {
    pthread_t thread;
    pthread_cond_t wake;
    svc_pool *pool;
    svc_waiter self;      /* WAIT_WORKER: this worker, waiting for a slot */
    svc_waiter *assigned; /* a task or helper to run once granted */
    bool granted;         /* it holds a slot */
    bool exit;
    double slice_start; /* when it got its slot */
    svc_worker *next_idle, *next_all;
};

/* The helpers of one api_executor.run call: fn(ctx, i) for 1 <= i < tasks. */
typedef struct {
    api_task_fn fn;
    void *ctx;
    size_t tasks;
    svc_waiter *wait;     /* wait[i - 1] for helper i */
    unsigned char *state; /* per helper: HELPER_QUEUED, _RUNNING or _DONE */
    size_t running;
    svc_worker *caller;     /* a worker waiting for the running helpers, or NULL */
    pthread_cond_t *others; /* a caller that is not a worker waits here */
} helpers;

enum { HELPER_QUEUED, HELPER_RUNNING, HELPER_DONE };

static _Thread_local svc_worker *current; /* the worker this thread is, or NULL */

/* ---- Queues: circular doubly linked lists around a sentinel ------------------------------- */

static void q_init(svc_waiter *q) {
    q->prev = q->next = q;
}
static bool q_empty(const svc_waiter *q) {
    return q->next == q;
}
/* counted: the fresh and resumed queues, whose length checkpoints read without the lock */
static void q_push(svc_pool *p, svc_waiter *q, svc_waiter *w, bool counted) {
    w->prev = q->prev;
    w->next = q;
    q->prev->next = w;
    q->prev = w;
    if (counted) {
        atomic_fetch_add_explicit(&p->waiting, 1, memory_order_relaxed);
    }
}
static void q_remove(svc_pool *p, svc_waiter *w, bool counted) {
    w->prev->next = w->next;
    w->next->prev = w->prev;
    w->prev = w->next = w;
    if (counted) {
        atomic_fetch_sub_explicit(&p->waiting, 1, memory_order_relaxed);
    }
}

/* ---- Workers -------------------------------------------------------------------------------- */

/* Every signal but the synchronous ones (blocking those is undefined when they occur). */
static bool asynchronous_signals(sigset_t *set) {
    if (sigfillset(set) != 0) {
        return false;
    }
    static const int synchronous[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGSYS, SIGABRT};
    for (size_t i = 0; i < sizeof synchronous / sizeof synchronous[0]; i++) {
        sigdelset(set, synchronous[i]);
    }
    return true;
}

/* Sets the calling thread's mask to block every asynchronous signal: a worker never takes a
 * signal meant for the server, whatever the thread that started it blocked. */
static bool block_signals(void) {
    sigset_t set;
    return asynchronous_signals(&set) && pthread_sigmask(SIG_SETMASK, &set, NULL) == 0;
}

static void *worker_main(void *arg);

/* A new worker that runs w at once, holding a slot; NULL when no thread can be started (then
 * no more are tried). Called with the lock held. */
static svc_worker *spawn(svc_pool *p, svc_waiter *w) {
    svc_worker *k = calloc(1, sizeof *k);
    if (k == NULL) {
        p->max_workers = p->workers;
        return NULL;
    }
    k->pool = p;
    k->self = (svc_waiter){.kind = WAIT_WORKER, .what = k};
    q_init(&k->self);
    k->assigned = w;
    k->granted = true;
    pthread_attr_t attr;
    bool cond_ok = pthread_cond_init(&k->wake, NULL) == 0;
    bool attr_ok = cond_ok && pthread_attr_init(&attr) == 0;
    /* the new thread is born with every asynchronous signal blocked (it sets the same mask
     * itself, first thing): no signal can reach it in between */
    sigset_t quiet, saved;
    bool masked = asynchronous_signals(&quiet) && pthread_sigmask(SIG_SETMASK, &quiet, &saved) == 0;
    bool ok = attr_ok && pthread_attr_setstacksize(&attr, p->stack_size) == 0 &&
              pthread_create(&k->thread, &attr, worker_main, k) == 0;
    if (masked) {
        pthread_sigmask(SIG_SETMASK, &saved, NULL);
    }
    if (attr_ok) {
        pthread_attr_destroy(&attr);
    }
    if (!ok) {
        if (cond_ok) {
            pthread_cond_destroy(&k->wake);
        }
        free(k);
        p->max_workers = p->workers; /* the system gives no more: work with those */
        return NULL;
    }
    k->next_all = p->all;
    p->all = k;
    p->workers++;
    return k;
}

/* Whether a task or helper could be given a worker now. */
static bool worker_available(const svc_pool *p) {
    return p->idle != NULL || p->workers < p->max_workers;
}

/* Gives w (a task or helper) and a slot the caller has taken to a worker; false when none can
 * be had. Lock held. */
static bool hand_to_worker(svc_pool *p, svc_waiter *w) {
    if (w->kind == WAIT_HELPER) {
        helpers *h = w->what;
        h->state[w->index - 1] = HELPER_RUNNING;
        h->running++;
    }
    svc_worker *k = p->idle;
    if (k != NULL) {
        p->idle = k->next_idle;
        k->assigned = w;
        k->granted = true;
        pthread_cond_signal(&k->wake);
        return true;
    }
    if (p->workers < p->max_workers && spawn(p, w) != NULL) {
        return true;
    }
    if (w->kind == WAIT_HELPER) { /* undo: it stays queued */
        helpers *h = w->what;
        h->state[w->index - 1] = HELPER_QUEUED;
        h->running--;
    }
    return false;
}

/* The next waiter that can use a slot: a task not yet started first (when a worker can be had
 * for it), then whatever waits longest; NULL when none can. Lock held. */
static svc_waiter *pick(const svc_pool *p) {
    svc_waiter *w = p->fresh.next;
    if (w != &p->fresh && worker_available(p)) {
        return w;
    }
    for (w = p->resumed.next; w != &p->resumed; w = w->next) {
        if (w->kind == WAIT_WORKER || worker_available(p)) {
            return w;
        }
    }
    return NULL;
}

/* Gives the free slots to what waits. Lock held. */
static void dispatch(svc_pool *p) {
    while (p->free_slots > 0) {
        svc_waiter *w = pick(p);
        if (w == NULL) {
            return;
        }
        q_remove(p, w, true);
        p->free_slots--;
        if (w->kind == WAIT_WORKER) {
            svc_worker *k = w->what;
            k->granted = true;
            pthread_cond_signal(&k->wake);
        } else if (!hand_to_worker(p, w)) { /* no thread could be started after all */
            q_push(p, w->kind == WAIT_TASK ? &p->fresh : &p->resumed, w, true);
            p->free_slots++;
            return;
        }
    }
}

/* Waits until this worker holds a slot again. Lock held. */
static void await_slot(svc_pool *p, svc_worker *k) {
    while (!k->granted) {
        pthread_cond_wait(&k->wake, &p->lock);
    }
    k->slice_start = api_monotonic_s();
}

/* Releases what a task reserved and counts it out. Lock held. */
static void finished_task(svc_pool *p, svc_task *t) {
    p->reserved -= t->answer_bytes;
    t->answer_bytes = 0;
    while (!q_empty(&p->memory)) { /* they look again */
        svc_waiter *w = p->memory.next;
        q_remove(p, w, false);
        q_push(p, &p->resumed, w, true);
    }
    if (--p->tasks == 0) {
        pthread_cond_broadcast(&p->quiet);
    }
}

/* A helper that ran on a worker is done: its slot goes to the caller when the caller waits for
 * it alone, else back to the pool. Lock held. */
static void finished_helper(svc_pool *p, svc_waiter *w) {
    helpers *h = w->what;
    h->state[w->index - 1] = HELPER_DONE;
    if (--h->running == 0 && h->caller != NULL) {
        h->caller->granted = true;
        pthread_cond_signal(&h->caller->wake);
        return;
    }
    p->free_slots++;
    if (h->running == 0 && h->others != NULL) {
        pthread_cond_signal(h->others);
    }
}

static void *worker_main(void *arg) {
    svc_worker *k = arg;
    svc_pool *p = k->pool;
    if (!block_signals()) { /* it was born with them blocked: that mask stays */
        atomic_fetch_add_explicit(&p->mask_failures, 1, memory_order_relaxed);
    }
    current = k;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (!k->exit && !(k->granted && k->assigned != NULL)) {
            pthread_cond_wait(&k->wake, &p->lock);
        }
        if (k->exit) {
            break;
        }
        svc_waiter *w = k->assigned;
        k->assigned = NULL;
        k->slice_start = api_monotonic_s();
        pthread_mutex_unlock(&p->lock);
        if (w->kind == WAIT_TASK) {
            svc_task *t = w->what;
            t->run(t);
            pthread_mutex_lock(&p->lock);
            finished_task(p, t);
            pthread_mutex_unlock(&p->lock);
            if (t->done != NULL) {
                t->done(t); /* the task is its owner's from here on */
            }
            pthread_mutex_lock(&p->lock);
            p->free_slots++;
        } else {
            helpers *h = w->what;
            h->fn(h->ctx, w->index);
            pthread_mutex_lock(&p->lock);
            finished_helper(p, w);
        }
        k->granted = false;
        k->next_idle = p->idle;
        p->idle = k;
        dispatch(p);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

/* ---- Sharing out, checkpoints, memory: what api_executor calls ------------------------------ */

/* fn(ctx, i) for i < tasks: tasks - 1 helpers queued, task 0 here, then the helpers no worker
 * took; returns when all are done, waiting for running helpers without a slot. */
static void share_out(svc_pool *p, size_t tasks, api_task_fn fn, void *ctx) {
    helpers h = {.fn = fn, .ctx = ctx, .tasks = tasks};
    h.wait = tasks > 1 ? calloc(tasks - 1, sizeof *h.wait) : NULL;
    h.state = tasks > 1 ? calloc(tasks - 1, 1) : NULL;
    if (tasks <= 1 || h.wait == NULL || h.state == NULL) { /* all on this thread */
        free(h.wait);
        free(h.state);
        for (size_t i = 0; i < tasks; i++) {
            fn(ctx, i);
        }
        return;
    }
    pthread_mutex_lock(&p->lock);
    for (size_t i = 1; i < tasks; i++) {
        h.wait[i - 1] = (svc_waiter){.kind = WAIT_HELPER, .what = &h, .index = i};
        q_push(p, &p->resumed, &h.wait[i - 1], true);
    }
    dispatch(p);
    pthread_mutex_unlock(&p->lock);
    fn(ctx, 0);
    pthread_mutex_lock(&p->lock);
    for (size_t i = 1; i < tasks; i++) {
        if (h.state[i - 1] == HELPER_QUEUED) { /* no worker took it: run it here */
            q_remove(p, &h.wait[i - 1], true);
            h.state[i - 1] = HELPER_RUNNING;
            pthread_mutex_unlock(&p->lock);
            fn(ctx, i);
            pthread_mutex_lock(&p->lock);
            h.state[i - 1] = HELPER_DONE;
        }
    }
    svc_worker *k = current;
    if (h.running > 0 && k != NULL && k->granted) { /* wait without the slot */
        h.caller = k;
        k->granted = false;
        p->free_slots++;
        dispatch(p);
        while (h.running > 0 || !k->granted) {
            pthread_cond_wait(&k->wake, &p->lock);
        }
        k->slice_start = api_monotonic_s();
    } else if (h.running > 0) { /* a caller that is no worker */
        pthread_cond_t others;
        bool have = pthread_cond_init(&others, NULL) == 0;
        h.others = have ? &others : NULL;
        while (h.running > 0) {
            if (have) {
                pthread_cond_wait(&others, &p->lock);
            } else { /* cannot happen on Linux; poll rather than leave early */
                pthread_mutex_unlock(&p->lock);
                sched_yield();
                pthread_mutex_lock(&p->lock);
            }
        }
        if (have) {
            pthread_cond_destroy(&others);
        }
    }
    pthread_mutex_unlock(&p->lock);
    free(h.wait);
    free(h.state);
}

/* A checkpoint of the work running on this thread: gives the slot to a task that has not
 * started, or, after the quantum, to whatever waits, and returns once it holds one again. */
static void checkpoint(svc_pool *p) {
    svc_worker *k = current;
    if (k == NULL || !k->granted || atomic_load_explicit(&p->waiting, memory_order_relaxed) == 0) {
        return;
    }
    double now = api_monotonic_s();
    pthread_mutex_lock(&p->lock);
    bool fresh = !q_empty(&p->fresh) && worker_available(p);
    bool others = !q_empty(&p->resumed) && now - k->slice_start >= SVC_POOL_QUANTUM_S;
    if (k->granted && (fresh || others)) {
        k->granted = false;
        p->free_slots++;
        q_push(p, &p->resumed, &k->self, true);
        dispatch(p);
        await_slot(p, k);
    }
    pthread_mutex_unlock(&p->lock);
}

static void task_run(void *owner, size_t tasks, api_task_fn fn, void *ctx) {
    svc_task *t = owner;
    share_out(t->pool, tasks, fn, ctx);
}

static bool task_stop(void *owner) {
    svc_task *t = owner;
    checkpoint(t->pool);
    return t->stop != NULL && t->stop(t);
}

/* Waits (without a slot) until the pool builds few enough large answers to take this one's
 * bytes too; a task alone always may. */
static bool task_reserve(void *owner, size_t bytes) {
    svc_task *t = owner;
    svc_pool *p = t->pool;
    if (bytes >= SMALL_ANSWER) {
        svc_worker *k = current;
        pthread_mutex_lock(&p->lock);
        while (k != NULL && k->granted && p->reserved > 0 &&
               p->reserved + bytes > p->answer_budget) {
            k->granted = false;
            p->free_slots++;
            q_push(p, &p->memory, &k->self, false);
            dispatch(p);
            await_slot(p, k);
        }
        p->reserved += bytes;
        t->answer_bytes += bytes;
        pthread_mutex_unlock(&p->lock);
    }
    return !(t->stop != NULL && t->stop(t));
}

static void pool_run(void *owner, size_t tasks, api_task_fn fn, void *ctx) {
    share_out(owner, tasks, fn, ctx);
}

/* ---- Tasks and the pool's life -------------------------------------------------------------- */

bool svc_pool_admit(svc_pool *p) {
    pthread_mutex_lock(&p->lock);
    bool ok = !p->stopping && p->tasks < p->max_tasks;
    p->tasks += ok;
    pthread_mutex_unlock(&p->lock);
    return ok;
}

void svc_pool_submit(svc_pool *p, svc_task *t) {
    t->pool = p;
    t->answer_bytes = 0;
    t->executor = (api_executor){.run = task_run,
                                 .stop = task_stop,
                                 .reserve = task_reserve,
                                 .pool = t,
                                 .workers = p->slots};
    t->wait = (svc_waiter){.kind = WAIT_TASK, .what = t};
    pthread_mutex_lock(&p->lock);
    bool direct = p->free_slots > 0 && q_empty(&p->fresh) && q_empty(&p->resumed);
    if (direct) { /* nothing waits: straight to an idle (or new) worker */
        p->free_slots--;
        if (!hand_to_worker(p, &t->wait)) {
            p->free_slots++;
            direct = false;
        }
    }
    if (!direct) {
        q_push(p, &p->fresh, &t->wait, true);
        dispatch(p);
    }
    bool alone = p->workers == 0 && p->max_workers == 0; /* no thread could ever be started */
    if (alone) {
        q_remove(p, &t->wait, true);
    }
    pthread_mutex_unlock(&p->lock);
    if (alone) { /* the caller's own thread it is, then */
        t->run(t);
        pthread_mutex_lock(&p->lock);
        finished_task(p, t);
        pthread_mutex_unlock(&p->lock);
        if (t->done != NULL) {
            t->done(t);
        }
    }
}

bool svc_pool_start_with(svc_pool *p, unsigned threads, size_t max_tasks, size_t answer_budget) {
    size_t slots = threads > 0 ? threads : 1;
    *p = (svc_pool){.slots = slots,
                    .free_slots = slots,
                    .max_tasks = max_tasks > 0 ? max_tasks : 1,
                    .answer_budget =
                        answer_budget > 0 ? answer_budget : slots * API_DEFAULT_MAX_ANSWER_BYTES,
                    .stack_size = SVC_POOL_STACK};
    /* every admitted task may be under way (given way at a checkpoint), with its helpers */
    p->max_workers = p->max_tasks + 4 * slots;
    q_init(&p->fresh);
    q_init(&p->resumed);
    q_init(&p->memory);
    atomic_init(&p->waiting, 0);
    atomic_init(&p->mask_failures, 0);
    p->executor = (api_executor){.run = pool_run, .pool = p, .workers = slots};
    if (pthread_mutex_init(&p->lock, NULL) != 0) {
        return false;
    }
    if (pthread_cond_init(&p->quiet, NULL) != 0) {
        pthread_mutex_destroy(&p->lock);
        return false;
    }
    p->started = true;
    return true;
}

bool svc_pool_start(svc_pool *p, unsigned threads) {
    return svc_pool_start_with(p, threads, 1024, 0);
}

size_t svc_pool_workers(svc_pool *p) {
    pthread_mutex_lock(&p->lock);
    size_t n = p->workers;
    pthread_mutex_unlock(&p->lock);
    return n;
}

void svc_pool_stop(svc_pool *p) {
    if (!p->started) {
        return;
    }
    pthread_mutex_lock(&p->lock);
    p->stopping = true;
    while (p->tasks > 0) {
        pthread_cond_wait(&p->quiet, &p->lock);
    }
    for (svc_worker *k = p->all; k != NULL; k = k->next_all) {
        k->exit = true;
        pthread_cond_signal(&k->wake);
    }
    pthread_mutex_unlock(&p->lock);
    for (svc_worker *k = p->all, *next; k != NULL; k = next) {
        next = k->next_all;
        pthread_join(k->thread, NULL);
        pthread_cond_destroy(&k->wake);
        free(k);
    }
    pthread_cond_destroy(&p->quiet);
    pthread_mutex_destroy(&p->lock);
    *p = (svc_pool){0};
}
