/* sync_assert.h - promises the code checks: SYNC_ASSERT, ALWAYS and NEVER, as SQLite has them. */
#ifndef SYNC_ASSERT_H
#define SYNC_ASSERT_H

/*
 * Every layer may include this header (core is the bottom floor). Three forms, after SQLite:
 * - SYNC_ASSERT(x): x holds here, always; a loop's progress, a bracket's order, a result's
 *   finiteness at SYNC_OK. Nothing handles its failure: it cannot happen.
 * - ALWAYS(x), NEVER(x): a condition believed true (false) that is still handled, because the
 *   release build must not crash or loop if the belief is wrong:
 *   `if (NEVER(n > API_MAX_NUMBER_LENGTH)) n = API_MAX_NUMBER_LENGTH;`
 *   They return x, so the handling code runs in every build.
 *
 * The checks are on in the builds that test (SYNC_CHECKS=1: the sanitizer build build/san, the
 * unit tests' build/chk, the fuzz, replay and ThreadSanitizer builds): a broken promise aborts
 * at the line that broke it, with the expression, file and line. In the release build
 * (build/syncplan) they compile to nothing, and ALWAYS(x) / NEVER(x) to (x): the core has no
 * aborts there. An expression inside SYNC_ASSERT must therefore have no side effect.
 */

#if defined(SYNC_CHECKS) && SYNC_CHECKS

/* Reports "promise broken: <what> at file:line" on stderr and aborts; test builds only. */
_Noreturn void sync_promise_broken(const char *what, const char *file, int line);

#define SYNC_ASSERT(x) ((x) ? (void)0 : sync_promise_broken(#x, __FILE__, __LINE__))
#define ALWAYS(x)      ((x) ? 1 : (sync_promise_broken("ALWAYS(" #x ")", __FILE__, __LINE__), 0))
#define NEVER(x)       ((x) ? (sync_promise_broken("NEVER(" #x ")", __FILE__, __LINE__), 1) : 0)

#else

#define SYNC_ASSERT(x) ((void)sizeof(!(x))) /* not evaluated: its names count as used */
#define ALWAYS(x)      (x)
#define NEVER(x)       (x)

#endif

#endif
