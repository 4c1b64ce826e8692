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
    printf("usage: syncplan solve [FLAGS] ENDPOINT [FILE]\n\n"
           "Answers one request (FILE, or standard input when FILE is absent or -) exactly as\n"
           "POST /v1/ENDPOINT would, with the server's limits from the same SYNCPLAN_*\n"
           "variables (syncplan serve --help):\n"
           "  plan       the synchronization plan: t_s, torques, comfort, trajectory, gradient\n"
           "  pareto     the time-comfort front, the paper's optimum (eq. 36), the weighted one\n"
           "  sweep      t_s over one or two swept members, every point with its reason\n"
           "  batch      many plans, each answered in order\n"
           "  inverse    the least control (or shift force) for a target t_s\n"
           "  tolerance  t_s and the design checks under parameter scatter\n"
           "  gearbox    every shift of a gear train at every oil temperature: the matrix\n"
           "  shift      the whole shift from neutral to engaged, phase by phase\n"
           "  optimize   the best design within bounds and limits (NLopt, multi-start)\n"
           "Flags, before or after ENDPOINT and FILE (FLAG VALUE and FLAG=VALUE both work; --\n"
           "ends them):\n"
           "  --format json|csv|svg|bundle\n"
           "                         the answer as JSON (default), RFC 4180 CSV, an SVG figure,\n"
           "                         or all three from one solve as ?format=bundle answers:\n"
           "                         {\"answer\": JSON, \"svg\": string, \"csv\": string}\n"
           "                         (problem documents stay JSON)\n"
           "  --threads N            threads that share out sweeps, batches and studies\n"
           "                         (default SYNCPLAN_THREADS, else 0 = one per core)\n"
           "  --peak-memory          print the peak resident memory to standard error after\n"
           "  --help                 this text\n"
           "Exit status: 0 answered, 1 refused (the problem document is printed), 2 bad usage,\n"
           "I/O or a bad SYNCPLAN_* value.\n");
}

/* The value of flag `name` at argv[*a] (--name VALUE or --name=VALUE), advancing *a past it;
 * NULL when argv[*a] is not that flag; missing_value (with a message) when its value is. */
static const char missing_value[] = "";
static const char *flag_value(const char *name, int argc, char **argv, int *a) {
    size_t n = strlen(name);
    const char *arg = argv[*a];
    if (strncmp(arg, name, n) != 0 || (arg[n] != '\0' && arg[n] != '=')) {
        return NULL;
    }
    if (arg[n] == '=') {
        return arg + n + 1;
    }
    if (*a + 1 >= argc) {
        fprintf(stderr, "syncplan solve: %s needs a value\n", name);
        return missing_value;
    }
    return argv[++*a];
}

int svc_solve_main(int argc, char **argv) {
    const char *usage =
        "usage: syncplan solve [--format json|csv|svg|bundle] [--threads N] "
        "plan|pareto|sweep|batch|inverse|tolerance|gearbox|shift|optimize [FILE]  (see --help)";
    api_format fmt = API_FORMAT_JSON;
    bool report_peak = false, flags_done = false;
    const char *threads_text = NULL, *positional[3] = {NULL, NULL, NULL};
    int npos = 0;
    for (int a = 1; a < argc; a++) {
        const char *arg = argv[a], *v;
        if (flags_done || arg[0] != '-' || strcmp(arg, "-") == 0) {
            if (npos == 2) {
                fprintf(stderr, "syncplan solve: unexpected argument '%s'\n%s\n", arg, usage);
                return 2;
            }
            positional[npos++] = arg;
        } else if (strcmp(arg, "--") == 0) {
            flags_done = true;
        } else if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            solve_help();
            return 0;
        } else if (strcmp(arg, "--peak-memory") == 0) {
            report_peak = true;
        } else if ((v = flag_value("--format", argc, argv, &a)) != NULL) {
            if (v == missing_value) {
                return 2;
            }
            if (!api_format_parse(v, &fmt)) {
                fprintf(stderr,
                        "syncplan solve: unknown format '%s' (json, csv, svg or bundle)\n%s\n", v,
                        usage);
                return 2;
            }
        } else if ((v = flag_value("--threads", argc, argv, &a)) != NULL) {
            if (v == missing_value) {
                return 2;
            }
            threads_text = v;
        } else {
            fprintf(stderr, "syncplan solve: unknown flag '%s'\n%s\n", arg, usage);
            return 2;
        }
    }
    if (npos == 0) {
        fprintf(stderr, "%s\n", usage);
        return 2;
    }
    api_endpoint ep;
    if (!api_endpoint_parse(positional[0], &ep)) {
        fprintf(stderr, "syncplan solve: unknown endpoint '%s'\n%s\n", positional[0], usage);
        return 2;
    }
    /* the server's limits, from the same SYNCPLAN_* variables: the same bytes as `serve`;
     * --threads is serve's flag, parsed by the same rules */
    svc_config cfg = svc_config_default();
    char threads_flag[] = "--threads";
    char *flags[] = {argv[0], threads_flag, (char *)threads_text, NULL};
    if (svc_config_parse(&cfg, threads_text ? 3 : 1, flags) != 0) {
        return 2;
    }
    FILE *f = stdin;
    const char *name = "standard input";
    if (positional[1] != NULL && strcmp(positional[1], "-") != 0) {
        name = positional[1];
        f = fopen(name, "rb");
        if (f == NULL) {
            fprintf(stderr, "syncplan solve: cannot open %s: %s\n", name, strerror(errno));
            return 2;
        }
    }
    size_t len = 0;
    bool too_big = false;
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
        /* --threads or SYNCPLAN_THREADS as for serve (0: one per core): sweeps, batches and
         * studies use them */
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
