/* sync.h - the syncplan core, what other layers include: the model, design inputs and studies. */
#ifndef SYNC_H
#define SYNC_H

/*
 * The core is one floor of pure C11 (no I/O, no allocation, no globals, no aborts; reentrant).
 * Its contract is four headers, each including only sync_model.h (or sync_limits.h) below it:
 * - sync_model.h: profiles, the synchronizer, validation, plans, gradients, the Pareto optimum;
 * - sync_design.h: shift force and cones to control torque, cone heat, blocking;
 * - sync_study.h: the inverse problem and tolerance sampling;
 * - sync_gearbox.h: a gear train's kinematics per shift, reflected inertia, oil and drag.
 */

#include "sync_model.h"
#include "sync_design.h"
#include "sync_study.h"
#include "sync_gearbox.h"

#endif
