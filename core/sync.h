/* sync.h - the syncplan core, what other layers include: the model, design inputs and studies. */
#ifndef SYNC_H
#define SYNC_H

/*
 * The core is one floor of pure C11 (no I/O, no globals, no aborts; reentrant; no allocation
 * except inside the coupled model's solves, which free all of it before they return).
 * Its contract is five headers:
 * - sync_model.h: profiles, the synchronizer, validation, plans, gradients, the Pareto optimum;
 * - sync_design.h: shift force and cones to control torque, cone heat, blocking;
 * - sync_study.h: the inverse problem and tolerance sampling;
 * - sync_coupled.h: the coupled model (friction laws, cone temperatures, CVODE), built on the
 *   other three;
 * - sync_gearbox.h: a gear train's kinematics per shift, reflected inertia, oil and drag.
 * - sync_shift.h: the whole shift from neutral to engaged (on sync_design.h).
 */

#include "sync_model.h"
#include "sync_design.h"
#include "sync_study.h"
#include "sync_gearbox.h"
#include "sync_coupled.h"
#include "sync_shift.h"
#include "sync_optimize.h"
#include "sync_optimize_front.h"

#endif
