/* svc_cli.h - the program's commands that are not the server: solve and health. */
#ifndef SVC_CLI_H
#define SVC_CLI_H

#include "../base/svc_base.h"

/* `syncplan solve ENDPOINT [FILE]`; argv[0] is "solve". Returns the process exit status:
 * 0 answered, 1 the request was refused (its problem document printed), 2 bad usage or I/O. */
int svc_solve_main(int argc, char **argv);

/* `syncplan health [--port PORT]`: 0 when GET /healthz on 127.0.0.1 (port from SYNCPLAN_PORT,
 * default 8080) answers 200 within 2 s, 1 otherwise, 2 for bad usage. For HEALTHCHECK. */
int svc_health_main(int argc, char **argv);

#endif
