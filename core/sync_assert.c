/* sync_assert.c - what a broken promise does in a build that checks them: say where, and abort. */
#include "sync_assert.h"

#if defined(SYNC_CHECKS) && SYNC_CHECKS

#include <stdio.h>
#include <stdlib.h>

void sync_promise_broken(const char *what, const char *file, int line) {
    fprintf(stderr, "promise broken: %s at %s:%d\n", what, file, line);
    fflush(stderr);
    abort();
}

#else

typedef int sync_assert_off; /* the release build checks nothing (ISO C wants a declaration) */

#endif
