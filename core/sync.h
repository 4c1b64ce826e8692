/* sync.h - the syncplan core, what other layers include: the model, design inputs and studies. */
#ifndef SYNC_H
#define SYNC_H

/*
 * The core is one floor of pure C11 (no I/O, no allocation, no globals, no aborts; reentrant).
 * Its contract is three headers, each including only sync_model.h below it:
 * - sync_model.h: profiles, the synchronizer, validation, plans, gradients, the Pareto optimum;
 * - sync_design.h: shift force and cones to control torque, cone heat, blocking;
 * - sync_study.h: the inverse problem and tolerance sampling;
 * - sync_shift.h: the whole shift from neutral to engaged (on sync_design.h).
 */

#include "sync_model.h"
#include "sync_design.h"
#include "sync_study.h"
#include "sync_shift.h"

#endif
