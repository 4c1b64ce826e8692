/* test_pool.c - the compute pool: its workers' stack and signals, a small task between two chunks
 * of a large one, the answer budget, admission, and answers that stay right without threads. */
#define _GNU_SOURCE /* pthread_getattr_np */
#include "helpers.h"

#include "../../service/base/svc_base.h"

#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* What task 1 of a shared-out call saw of its thread (task 0 waits for it, so that it runs on
 * a worker). */
typedef struct {
    atomic_int done;
    bool on_caller;
    pthread_t caller;
    size_t stack;
    bool term_blocked, int_blocked, hup_blocked, segv_open;
} seen;

static void look(void *ctx, size_t i) {
    seen *s = ctx;
    if (i == 0) { /* wait (bounded) for task 1 on a worker */
        for (int k = 0; k < 20000 && !atomic_load(&s->done); k++) {
            struct timespec ts = {0, 500 * 1000};
            nanosleep(&ts, NULL);
        }
        return;
    }
    s->on_caller = pthread_equal(pthread_self(), s->caller) != 0;
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) == 0) {
        pthread_attr_getstacksize(&attr, &s->stack);
        pthread_attr_destroy(&attr);
    }
    sigset_t mask;
    pthread_sigmask(SIG_BLOCK, NULL, &mask);
    s->term_blocked = sigismember(&mask, SIGTERM) == 1;
    s->int_blocked = sigismember(&mask, SIGINT) == 1;
    s->hup_blocked = sigismember(&mask, SIGHUP) == 1;
    s->segv_open = sigismember(&mask, SIGSEGV) == 0; /* a fault still reaches its handler */
    atomic_store(&s->done, 1);
}

/* A worker blocks the server's signals itself, whatever the thread that started the pool (or
 * made it start a worker) leaves open, and runs on the pool's own stack size. */
static void workers_block_signals_and_have_their_stack(void **state) {
    (void)state;
    sigset_t open_all, saved;
    sigemptyset(&open_all);
    pthread_sigmask(SIG_SETMASK, &open_all, &saved); /* the starter takes every signal */
    svc_pool pool;
    assert_true(svc_pool_start(&pool, 2));
    seen s = {.caller = pthread_self()};
    pool.executor.run(pool.executor.pool, 2, look, &s);
    svc_pool_stop(&pool);
    pthread_sigmask(SIG_SETMASK, &saved, NULL);
    assert_true(atomic_load(&s.done));
    assert_false(s.on_caller);
    assert_true(s.term_blocked && s.int_blocked && s.hup_blocked && s.segv_open);
    assert_int_equal(s.stack, SVC_POOL_STACK);
}

/* ---- A small task between two chunks of a large one, on one slot ---------------------------- */

typedef struct {
    svc_task task;
    atomic_int *clock; /* events in order */
    int ran_at;
} small_task;

typedef struct {
    svc_task task;
    svc_pool *pool;
    atomic_int *clock;
    small_task *small;
    int chunk_at[40];
    bool admitted;
    atomic_int done;
} large_task;

/* Waits (bounded, 10 s) until *flag is at least n. */
static void wait_for(atomic_int *flag, int n) {
    for (int k = 0; k < 20000 && atomic_load(flag) < n; k++) {
        struct timespec ts = {0, 500 * 1000};
        nanosleep(&ts, NULL);
    }
}

static void small_run(svc_task *t) {
    small_task *s = (small_task *)(void *)t;
    s->ran_at = atomic_fetch_add(s->clock, 1);
}

/* 40 chunks with a checkpoint before each; at chunk 10 a small task arrives. */
static void large_run(svc_task *t) {
    large_task *l = (large_task *)(void *)t;
    for (int c = 0; c < 40; c++) {
        if (c > 0) {
            t->executor.stop(t->executor.pool); /* the checkpoint between chunks */
        }
        l->chunk_at[c] = atomic_fetch_add(l->clock, 1);
        if (c == 10 && (l->admitted = svc_pool_admit(l->pool))) {
            svc_pool_submit(l->pool, &l->small->task);
        }
    }
    atomic_store(&l->done, 1); /* (no assertion off the test's thread) */
}

static void a_small_task_waits_at_most_one_chunk(void **state) {
    (void)state;
    svc_pool pool;
    assert_true(svc_pool_start(&pool, 1));
    atomic_int clock;
    atomic_init(&clock, 0);
    small_task s = {.task = {.run = small_run}, .clock = &clock, .ran_at = -1};
    large_task l = {.task = {.run = large_run}, .pool = &pool, .clock = &clock, .small = &s};
    atomic_init(&l.done, 0);
    assert_true(svc_pool_admit(&pool));
    svc_pool_submit(&pool, &l.task);
    wait_for(&l.done, 1);
    svc_pool_stop(&pool); /* and for the small one */
    assert_true(l.admitted);
    /* with one slot, the small task ran at the checkpoint right after it came */
    assert_true(s.ran_at > l.chunk_at[10]);
    assert_true(s.ran_at < l.chunk_at[11]);
}

/* ---- The answer budget: a large answer waits until another one is built --------------------- */

typedef struct {
    svc_task task;
    atomic_int *clock;
    size_t bytes;
    int reserved_at, finished_at;
    atomic_int *other_trying;
    bool first;
} budget_task;

static void budget_run(svc_task *t) {
    budget_task *b = (budget_task *)(void *)t;
    if (!b->first) {
        atomic_store(b->other_trying, 1);
    }
    t->executor.reserve(t->executor.pool, b->bytes);
    b->reserved_at = atomic_fetch_add(b->clock, 1);
    if (b->first) { /* hold the budget until the other task asks for its share */
        for (int k = 0; k < 20000 && !atomic_load(b->other_trying); k++) {
            struct timespec ts = {0, 500 * 1000};
            nanosleep(&ts, NULL);
        }
    }
    b->finished_at = atomic_fetch_add(b->clock, 1);
}

static void large_answers_wait_for_the_budget(void **state) {
    (void)state;
    svc_pool pool;
    size_t mib = 1024 * 1024;
    assert_true(svc_pool_start_with(&pool, 2, 8, 16 * mib));
    atomic_int clock, trying;
    atomic_init(&clock, 0);
    atomic_init(&trying, 0);
    budget_task a = {.task = {.run = budget_run},
                     .clock = &clock,
                     .bytes = 10 * mib,
                     .other_trying = &trying,
                     .first = true};
    budget_task b = {
        .task = {.run = budget_run}, .clock = &clock, .bytes = 10 * mib, .other_trying = &trying};
    assert_true(svc_pool_admit(&pool));
    svc_pool_submit(&pool, &a.task);
    wait_for(&clock, 1); /* a holds its 10 MiB */
    assert_true(svc_pool_admit(&pool));
    svc_pool_submit(&pool, &b.task);
    wait_for(&clock, 4);
    svc_pool_stop(&pool);
    assert_true(b.reserved_at > a.finished_at); /* 10 + 10 MiB is over the 16 MiB budget */
}

static void admission_stops_at_max_tasks(void **state) {
    (void)state;
    svc_pool pool;
    assert_true(svc_pool_start_with(&pool, 1, 2, 0));
    assert_true(svc_pool_admit(&pool));
    assert_true(svc_pool_admit(&pool));
    assert_false(svc_pool_admit(&pool));
    /* the two admitted ones, submitted and done, make room again */
    small_task s[2];
    atomic_int clock;
    atomic_init(&clock, 0);
    for (int i = 0; i < 2; i++) {
        s[i] = (small_task){.task = {.run = small_run}, .clock = &clock};
        svc_pool_submit(&pool, &s[i].task);
    }
    wait_for(&clock, 2);
    svc_pool_stop(&pool);
}

/* ---- No thread at all: the work runs on the caller, the answers are the same ---------------- */

static void a_pool_without_threads_still_answers(void **state) {
    (void)state;
    const char *sweep =
        "{\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},\"speed\":{\"omega\":100,"
        "\"ring_ratio\":1.2,\"gear_step\":1.5},\"loads\":{\"vehicle\":[5,{\"type\":\"harmonic\","
        "\"amplitude\":8,\"angular_frequency\":150}],\"drag\":1,\"control\":60},"
        "\"sweep\":{\"parameter\":\"/loads/control\",\"from\":30,\"to\":90,\"count\":500}}";
    api_limits serial = api_limits_default();
    api_response ref, r;
    api_handle(API_SWEEP, sweep, strlen(sweep), &serial, &ref);
    assert_int_equal(ref.status, 200);
    svc_pool pool;
    assert_true(svc_pool_start(&pool, 4));
    pool.stack_size = 1; /* below PTHREAD_STACK_MIN: pthread_attr_setstacksize refuses it */
    api_limits lim = serial;
    lim.executor = &pool.executor;
    api_handle(API_SWEEP, sweep, strlen(sweep), &lim, &r);
    assert_int_equal(r.status, 200);
    assert_true(r.body.len == ref.body.len && memcmp(r.body.data, ref.body.data, r.body.len) == 0);
    assert_int_equal(svc_pool_workers(&pool), 0);
    small_task s = {.task = {.run = small_run}};
    atomic_int clock;
    atomic_init(&clock, 0);
    s.clock = &clock;
    assert_true(svc_pool_admit(&pool));
    svc_pool_submit(&pool, &s.task); /* runs here, at once */
    assert_int_equal(s.ran_at, 0);
    svc_pool_stop(&pool);
    api_response_free(&r);
    api_response_free(&ref);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(workers_block_signals_and_have_their_stack),
        cmocka_unit_test(a_small_task_waits_at_most_one_chunk),
        cmocka_unit_test(large_answers_wait_for_the_budget),
        cmocka_unit_test(admission_stops_at_max_tasks),
        cmocka_unit_test(a_pool_without_threads_still_answers),
    };
    return cmocka_run_group_tests_name("pool", tests, NULL, NULL);
}
