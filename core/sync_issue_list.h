/* sync_issue_list.h - private: the list of problems the coupled model's validators fill. */
#ifndef SYNC_ISSUE_LIST_H
#define SYNC_ISSUE_LIST_H

#include "sync_model.h"

#include <math.h>
#include <stdint.h>

/* Problems go to out[0 .. cap); count counts them all, so that the caller learns how many. */
typedef struct {
    sync_issue *out;
    size_t cap, count;
} sync_issue_list;

static inline void sync_issue_add(sync_issue_list *l, sync_field field, sync_status reason,
                                  size_t index, double bound) {
    if (l->count < l->cap) {
        l->out[l->count] =
            (sync_issue){.field = field, .reason = reason, .index = index, .bound = bound};
    }
    l->count++;
}

static inline void sync_issue_finite(sync_issue_list *l, sync_field field, double x) {
    if (!isfinite(x)) {
        sync_issue_add(l, field, SYNC_ERR_NOT_FINITE, SIZE_MAX, 0.0);
    }
}

static inline void sync_issue_positive(sync_issue_list *l, sync_field field, double x) {
    if (!isfinite(x)) {
        sync_issue_add(l, field, SYNC_ERR_NOT_FINITE, SIZE_MAX, 0.0);
    } else if (!(x > 0.0)) {
        sync_issue_add(l, field, SYNC_ERR_NOT_POSITIVE, SIZE_MAX, 0.0);
    }
}

static inline void sync_issue_non_negative(sync_issue_list *l, sync_field field, double x) {
    if (!isfinite(x)) {
        sync_issue_add(l, field, SYNC_ERR_NOT_FINITE, SIZE_MAX, 0.0);
    } else if (!(x >= 0.0)) {
        sync_issue_add(l, field, SYNC_ERR_NEGATIVE, SIZE_MAX, 0.0);
    }
}

#endif
