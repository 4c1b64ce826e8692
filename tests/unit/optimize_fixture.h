/* optimize_fixture.h - the small synchronizer the optimisation tests derive their closed forms on.
 */
#ifndef TEST_OPTIMIZE_FIXTURE_H
#define TEST_OPTIMIZE_FIXTURE_H

/*
 * The contract's example inertias and speeds with constant loads M_v = 5, M_d = 1 N*m: t_s for a
 * constant control M_F is IMPULSE / (M_F - LOAD) (eq. 17 with constant terms), so the least M_F
 * for a target T is LOAD + IMPULSE / T; LINKAGE is the linkage the tests' actuations give (ratio
 * 1.5, efficiency 0.92: M_F = LINKAGE x the cones' torque per newton x F). SYS_JSON is the
 * request's members as JSON.
 */
#define SYS_JSON                                                                                   \
    "\"inertia\":{\"sleeve\":0.05,\"ring\":0.001,\"gear\":0.01},"                                  \
    "\"speed\":{\"omega\":100,\"ring_ratio\":1.2,\"gear_step\":1.5},"                              \
    "\"loads\":{\"vehicle\":5,\"drag\":1},\"samples\":0"
#define IMPULSE (100.0 * (0.05 * (1.5 - 1.0) + 0.001 * (1.5 - 1.2)))
#define LOAD    6.0
#define LINKAGE (1.5 * 0.92)

#endif
