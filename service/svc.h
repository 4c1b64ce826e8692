/* svc.h - the syncplan program's parts: configuration, the solve command and the server. */
#ifndef SVC_H
#define SVC_H

#include "../api/api.h"

#include <stddef.h>

/* Everything `syncplan serve` can be told, with the defaults of svc_config_default. */
typedef struct {
    api_limits limits;
    size_t max_body; /* bytes of one request body */
} svc_config;

#define SVC_DEFAULT_MAX_BODY (1024u * 1024u)

svc_config svc_config_default(void);

/* `syncplan solve ENDPOINT [FILE]`; argv[0] is "solve". Returns the process exit status:
 * 0 answered, 1 the request was refused (its problem document printed), 2 bad usage or I/O. */
int svc_solve_main(int argc, char **argv);

#endif
