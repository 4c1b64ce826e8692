/* svc_solve.c - `syncplan solve`: the HTTP API's JSON, from a file or standard input. */
#include "svc_cli.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Reads all of f into a malloc'd buffer of at most max bytes; NULL with *too_big or errno set. */
static char *read_all(FILE *f, size_t max, size_t *len, bool *too_big) {
    size_t cap = 65536, n = 0;
    char *buf = malloc(cap);
    *too_big = false;
    if (buf == NULL) {
        return NULL;
    }
    for (;;) {
        if (n == cap) {
            if (cap >= max + 1) {
                *too_big = true;
                free(buf);
                return NULL;
            }
            size_t next = cap * 2 > max + 1 ? max + 1 : cap * 2;
            char *p = realloc(buf, next);
            if (p == NULL) {
                free(buf);
                return NULL;
            }
            buf = p;
            cap = next;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) {
            break;
        }
    }
    if (ferror(f) || n > max) {
        *too_big = n > max;
        free(buf);
        return NULL;
    }
    *len = n;
    return buf;
}

/* The peak resident memory of this process image, kB (VmHWM: since its exec, unlike getrusage's
 * ru_maxrss, which keeps the peak of the process that exec'd it); -1 when unknown. */
static long peak_kb(void) {
    FILE *f = fopen("/proc/self/status", "r");
    char line[128];
    long kb = -1;
    while (f != NULL && fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, "VmHWM:", 6) == 0) {
            kb = strtol(line + 6, NULL, 10);
        }
    }
    if (f != NULL) {
        fclose(f);
    }
    return kb;
}

static void solve_help(void) {
    printf("usage: syncplan solve [--format json|csv|svg] ENDPOINT [FILE]\n\n"
           "Answers one request (FILE, or standard input when FILE is absent or -) exactly as\n"
           "POST /v1/ENDPOINT would, with the server's limits from the same SYNCPLAN_*\n"
           "variables (syncplan serve --help) and SYNCPLAN_THREADS threads:\n"
           "  plan       the synchronization plan: t_s, torques, comfort, trajectory, gradient\n"
           "  pareto     the time-comfort front, the paper's optimum (eq. 36), the weighted one\n"
           "  sweep      t_s over one or two swept members, every point with its reason\n"
           "  batch      many plans, each answered in order\n"
           "  inverse    the least control (or shift force) for a target t_s\n"
           "  tolerance  t_s and the design checks under parameter scatter\n"
           "  gearbox    every shift of a gear train at every oil temperature: the matrix\n"
           "  optimize   the best design within bounds and limits (NLopt, multi-start)\n"
           "--format csv or svg prints the answer as RFC 4180 CSV or an SVG figure (problem\n"
           "documents stay JSON). --peak-memory (before ENDPOINT) prints the peak resident\n"
           "memory to standard error afterwards. Exit status: 0 answered, 1 refused (the\n"
           "problem document is printed), 2 bad usage, I/O or a bad SYNCPLAN_* value.\n");
}

int svc_solve_main(int argc, char **argv) {
    const char *usage =
        "usage: syncplan solve [--format json|csv|svg] plan|pareto|sweep|batch|inverse|tolerance|"
        "gearbox|optimize [FILE]";
    if (argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        solve_help();
        return 0;
    }
    api_format fmt = API_FORMAT_JSON;
    bool report_peak = false;
    if (argc >= 2 && strcmp(argv[1], "--peak-memory") == 0) {
        report_peak = true;
        argv[1] = argv[0];
        argv++;
        argc--;
    }
    if (argc >= 3 && strcmp(argv[1], "--format") == 0) { /* solve --format F ENDPOINT [FILE] */
        if (!api_format_parse(argv[2], &fmt)) {
            fprintf(stderr, "syncplan solve: unknown format '%s' (json, csv or svg)\n%s\n", argv[2],
                    usage);
            return 2;
        }
        argv[2] = argv[0];
        argv += 2;
        argc -= 2;
    }
    if (argc < 2 || argc > 3) {
        fprintf(stderr, "%s\n", usage);
        return 2;
    }
    api_endpoint ep;
    if (!api_endpoint_parse(argv[1], &ep)) {
        fprintf(stderr, "syncplan solve: unknown endpoint '%s'\n%s\n", argv[1], usage);
        return 2;
    }
    FILE *f = stdin;
    const char *name = "standard input";
    if (argc == 3 && strcmp(argv[2], "-") != 0) {
        name = argv[2];
        f = fopen(name, "rb");
        if (f == NULL) {
            fprintf(stderr, "syncplan solve: cannot open %s: %s\n", name, strerror(errno));
            return 2;
        }
    }
    size_t len = 0;
    bool too_big = false;
    /* the server's limits, from the same SYNCPLAN_* variables: the same bytes as `serve` */
    svc_config cfg = svc_config_default();
    char *no_flags[] = {argv[0], NULL};
    if (svc_config_parse(&cfg, 1, no_flags) != 0) {
        if (f != stdin) {
            fclose(f);
        }
        return 2;
    }
    char *body = read_all(f, cfg.max_body, &len, &too_big);
    if (f != stdin) {
        fclose(f);
    }
    api_response resp;
    if (body == NULL) {
        if (!too_big) {
            fprintf(stderr, "syncplan solve: cannot read %s\n", name);
            return 2;
        }
        char detail[96];
        snprintf(detail, sizeof detail, "the request is larger than %zu bytes", cfg.max_body);
        api_problem_response(&resp, 413, "/problems/payload-too-large", "Payload too large",
                             detail);
    } else {
        /* SYNCPLAN_THREADS as for serve (0: one per core): sweeps, batches and studies use them */
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        svc_pool pool;
        svc_pool_start(&pool, cfg.threads ? cfg.threads : (unsigned)(cores > 0 ? cores : 1));
        cfg.limits.executor = &pool.executor;
        api_handle_format(ep, fmt, body, len, &cfg.limits, &resp);
        svc_pool_stop(&pool);
        free(body);
    }
    fwrite(resp.body.data, 1, resp.body.len, stdout);
    int rc = resp.status == 200 ? 0 : 1;
    api_response_free(&resp);
    if (fflush(stdout) != 0) {
        return 2;
    }
    if (report_peak) {
        fprintf(stderr, "peak resident memory: %ld kB\n", peak_kb());
    }
    return rc;
}
