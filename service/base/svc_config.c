/* svc_config.c - `syncplan serve` configuration: defaults, SYNCPLAN_* variables, then flags. */
#include "svc_base.h"

#include <arpa/inet.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

svc_config svc_config_default(void) {
    svc_config c = {.limits = api_limits_default(),
                    .max_body = SVC_DEFAULT_MAX_BODY,
                    .port = 8080,
                    .threads = 0,
                    .timeout = SVC_DEFAULT_TIMEOUT,
                    .max_connections = SVC_DEFAULT_MAX_CONNECTIONS,
                    .max_per_ip = SVC_DEFAULT_MAX_PER_IP,
                    .drain_timeout = SVC_DEFAULT_DRAIN_TIMEOUT,
                    .log_level = SVC_LOG_INFO,
                    .header_timeout = SVC_DEFAULT_HEADER_TIMEOUT,
                    .min_body_rate = SVC_DEFAULT_MIN_BODY_RATE,
                    .max_queue = SVC_DEFAULT_MAX_QUEUE,
                    .max_inflight = SVC_DEFAULT_MAX_INFLIGHT};
    snprintf(c.bind, sizeof c.bind, "127.0.0.1");
    return c;
}

typedef enum { OPT_SIZE, OPT_UINT, OPT_STRING, OPT_LEVEL } opt_kind;

typedef struct {
    const char *flag, *env, *help;
    opt_kind kind;
    unsigned long long min, max;
} opt_spec;

static const opt_spec specs[] = {
    {"bind", "SYNCPLAN_BIND", "address to listen on (numeric IPv4 or IPv6)", OPT_STRING, 0, 0},
    {"port", "SYNCPLAN_PORT", "TCP port; 0 picks a free one and prints it", OPT_UINT, 0, 65535},
    {"threads", "SYNCPLAN_THREADS",
     "workers that compute every request (and connection threads); 0 = one per core", OPT_UINT, 0,
     256},
    {"max-body", "SYNCPLAN_MAX_BODY", "bytes of one request body", OPT_SIZE, 64,
     SVC_CEILING_MAX_BODY},
    {"max-samples", "SYNCPLAN_MAX_SAMPLES", "trajectory samples of one plan", OPT_SIZE, 2,
     API_CEILING_MAX_SAMPLES},
    {"max-batch", "SYNCPLAN_MAX_BATCH", "plans in one batch", OPT_SIZE, 1, API_CEILING_MAX_BATCH},
    {"max-sweep-points", "SYNCPLAN_MAX_SWEEP_POINTS", "points of one sweep", OPT_SIZE, 1,
     API_CEILING_MAX_SWEEP_POINTS},
    {"timeout", "SYNCPLAN_TIMEOUT", "idle connection timeout (no byte either way), s", OPT_UINT, 1,
     86400},
    {"max-connections", "SYNCPLAN_MAX_CONNECTIONS", "open connections in all", OPT_UINT, 1,
     1000000},
    {"max-per-ip", "SYNCPLAN_MAX_PER_IP",
     "open connections from one address (behind a gateway: its pool or more)", OPT_UINT, 1,
     1000000},
    {"drain-timeout", "SYNCPLAN_DRAIN_TIMEOUT",
     "s for requests in flight after SIGTERM; then 503 and close", OPT_UINT, 0, 3600},
    {"cors-origin", "SYNCPLAN_CORS_ORIGIN", "allowed browser origin (off when empty)", OPT_STRING,
     0, 0},
    {"log-level", "SYNCPLAN_LOG_LEVEL", "debug, info, warn or error", OPT_LEVEL, 0, 0},
    {"token-file", "SYNCPLAN_TOKEN_FILE",
     "file (mode 0600 or 0400) with the bearer token every non-open route requires", OPT_STRING, 0,
     0},
    {"tls-cert", "SYNCPLAN_TLS_CERT", "PEM certificate (chain): serve HTTPS", OPT_STRING, 0, 0},
    {"tls-key", "SYNCPLAN_TLS_KEY", "PEM private key of --tls-cert", OPT_STRING, 0, 0},
    {"max-request-seconds", "SYNCPLAN_MAX_REQUEST_SECONDS",
     "s one request may take from its body's arrival, rendering included", OPT_UINT, 1,
     API_CEILING_MAX_REQUEST_SECONDS},
    {"max-tolerance-samples", "SYNCPLAN_MAX_TOLERANCE_SAMPLES", "samples of one tolerance study",
     OPT_SIZE, 1, API_CEILING_MAX_TOLERANCE_SAMPLES},
    {"header-timeout", "SYNCPLAN_HEADER_TIMEOUT",
     "s for a request's headers from its first byte (408 and close)", OPT_UINT, 1, 3600},
    {"min-body-rate", "SYNCPLAN_MIN_BODY_RATE",
     "bytes/s a body must average after header-timeout s of grace (408)", OPT_SIZE, 1, 1ull << 30},
    {"max-queue", "SYNCPLAN_MAX_QUEUE", "requests computing or waiting to; beyond: 503", OPT_UINT,
     1, 100000},
    {"max-inflight-bytes", "SYNCPLAN_MAX_INFLIGHT_BYTES",
     "bytes of request bodies and unsent answers in all; beyond: 503", OPT_SIZE, 1u << 20,
     1ull << 40},
    {"max-answer-bytes", "SYNCPLAN_MAX_ANSWER_BYTES",
     "bytes one answer may take, bounded before the work (422)", OPT_SIZE, 1u << 16,
     API_CEILING_MAX_ANSWER_BYTES},
    {"log-file", "SYNCPLAN_LOG_FILE", "file the JSON log lines go to (SIGHUP reopens it)",
     OPT_STRING, 0, 0},
    {"trusted-proxy", "SYNCPLAN_TRUSTED_PROXY",
     "comma-separated addresses whose X-Forwarded-For names the client in the log", OPT_STRING, 0,
     0},
    {"log-format", "SYNCPLAN_LOG_FORMAT",
     "json (one object a line, for collectors) or text (key=value lines for a terminal)",
     OPT_STRING, 0, 0},
};

#define N_SPECS (sizeof specs / sizeof specs[0])

static const char *default_text(const svc_config *d, size_t i, char *buf, size_t n) {
    switch (i) {
        case 0:
            return d->bind;
        case 1:
            snprintf(buf, n, "%u", d->port);
            return buf;
        case 2:
            return "0";
        case 3:
            snprintf(buf, n, "%zu", d->max_body);
            return buf;
        case 4:
            snprintf(buf, n, "%zu", d->limits.max_samples);
            return buf;
        case 5:
            snprintf(buf, n, "%zu", d->limits.max_batch);
            return buf;
        case 6:
            snprintf(buf, n, "%zu", d->limits.max_sweep_points);
            return buf;
        case 7:
            snprintf(buf, n, "%u", d->timeout);
            return buf;
        case 8:
            snprintf(buf, n, "%u", d->max_connections);
            return buf;
        case 9:
            snprintf(buf, n, "%u", d->max_per_ip);
            return buf;
        case 10:
            snprintf(buf, n, "%u", d->drain_timeout);
            return buf;
        case 11:
            return "off";
        case 12:
            return "info";
        case 16:
            snprintf(buf, n, "%g", d->limits.max_request_seconds);
            return buf;
        case 17:
            snprintf(buf, n, "%zu", d->limits.max_tolerance_samples);
            return buf;
        case 18:
            snprintf(buf, n, "%u", d->header_timeout);
            return buf;
        case 19:
            snprintf(buf, n, "%zu", d->min_body_rate);
            return buf;
        case 20:
            snprintf(buf, n, "%u", d->max_queue);
            return buf;
        case 21:
            snprintf(buf, n, "%zu", d->max_inflight);
            return buf;
        case 22:
            snprintf(buf, n, "%zu", d->limits.max_answer_bytes);
            return buf;
        case 23:
            return "stderr";
        case 25:
            return "json";
        default:
            return "none";
    }
}

void svc_config_help(void) {
    svc_config d = svc_config_default();
    printf("usage: syncplan serve [FLAGS]\n\n"
           "Serves the syncplan HTTP API until SIGTERM or SIGINT:\n"
           "  POST /v1/plan, /v1/pareto, /v1/sweep, /v1/batch, /v1/inverse, /v1/tolerance,\n"
           "  /v1/gearbox, /v1/optimize\n"
           "       (JSON, or CSV and SVG by Accept or ?format=json|csv|svg)\n"
           "  GET  /healthz, /readyz, /metrics, /openapi.yaml, / (the playground),\n"
           "       /examples.json, /problems/<type>: open without the token\n"
           "Signals: SIGTERM or SIGINT drains (/readyz answers 503, no new connections,\n"
           "requests in flight finish within --drain-timeout, then the rest are answered 503\n"
           "and closed) and exits 0; a second one exits at once with 1. SIGHUP (and SIGUSR1)\n"
           "reopen --log-file; SIGHUP also rereads --token-file.\n"
           "Each flag may also be set by its environment variable; a flag wins over its\n"
           "variable. FLAG VALUE and FLAG=VALUE both work.\n\n");
    for (size_t i = 0; i < N_SPECS; i++) {
        char buf[32], flag[40];
        snprintf(flag, sizeof flag, "--%s", specs[i].flag);
        printf("  %-24s %-31s %s (default %s)\n", flag, specs[i].env, specs[i].help,
               default_text(&d, i, buf, sizeof buf));
    }
}

static bool parse_number(const char *s, unsigned long long min, unsigned long long max,
                         unsigned long long *out) {
    if (*s == '\0' || *s == '-' || *s == '+') {
        return false;
    }
    errno = 0;
    char *end;
    unsigned long long v = strtoull(s, &end, 10);
    if (errno != 0 || *end != '\0' || v < min || v > max) {
        return false;
    }
    *out = v;
    return true;
}

/* --trusted-proxy: numeric addresses separated by commas. */
static bool apply_proxies(svc_config *c, const char *value, const char *source) {
    if (strlen(value) >= sizeof c->trusted_proxy) {
        fprintf(stderr, "syncplan serve: %s: too long\n", source);
        return false;
    }
    char list[sizeof c->trusted_proxy];
    snprintf(list, sizeof list, "%s", value);
    for (char *save = NULL, *a = strtok_r(list, ",", &save); a != NULL;
         a = strtok_r(NULL, ",", &save)) {
        unsigned char addr[16];
        if (inet_pton(AF_INET, a, addr) != 1 && inet_pton(AF_INET6, a, addr) != 1) {
            fprintf(stderr, "syncplan serve: %s: '%s' is not a numeric IPv4 or IPv6 address\n",
                    source, a);
            return false;
        }
    }
    snprintf(c->trusted_proxy, sizeof c->trusted_proxy, "%s", value);
    return true;
}

/* Applies one value to option i; false with the reason on stderr when it is bad. */
static bool apply(svc_config *c, size_t i, const char *value, const char *source) {
    const opt_spec *s = &specs[i];
    unsigned long long v = 0;
    if (s->kind == OPT_SIZE || s->kind == OPT_UINT) {
        if (!parse_number(value, s->min, s->max, &v)) {
            fprintf(stderr, "syncplan serve: %s: '%s' is not a whole number from %llu to %llu\n",
                    source, value, s->min, s->max);
            return false;
        }
    }
    switch (i) {
        case 0: {
            unsigned char addr[16];
            if (strlen(value) >= sizeof c->bind ||
                (inet_pton(AF_INET, value, addr) != 1 && inet_pton(AF_INET6, value, addr) != 1)) {
                fprintf(stderr, "syncplan serve: %s: '%s' is not a numeric IPv4 or IPv6 address\n",
                        source, value);
                return false;
            }
            snprintf(c->bind, sizeof c->bind, "%s", value);
            return true;
        }
        case 1:
            c->port = (unsigned)v;
            return true;
        case 2:
            c->threads = (unsigned)v;
            return true;
        case 3:
            c->max_body = (size_t)v;
            return true;
        case 4:
            c->limits.max_samples = (size_t)v;
            return true;
        case 5:
            c->limits.max_batch = (size_t)v;
            return true;
        case 6:
            c->limits.max_sweep_points = (size_t)v;
            return true;
        case 7:
            c->timeout = (unsigned)v;
            return true;
        case 8:
            c->max_connections = (unsigned)v;
            return true;
        case 9:
            c->max_per_ip = (unsigned)v;
            return true;
        case 10:
            c->drain_timeout = (unsigned)v;
            return true;
        case 11:
            if (strlen(value) >= sizeof c->cors_origin || strpbrk(value, "\r\n") != NULL) {
                fprintf(stderr, "syncplan serve: %s: not a usable origin\n", source);
                return false;
            }
            snprintf(c->cors_origin, sizeof c->cors_origin, "%s", value);
            return true;
        case 13:
        case 14:
        case 15: {
            char *dst = i == 13 ? c->token_file : i == 14 ? c->tls_cert : c->tls_key;
            if (strlen(value) >= sizeof c->token_file) {
                fprintf(stderr, "syncplan serve: %s: the path is too long\n", source);
                return false;
            }
            snprintf(dst, sizeof c->token_file, "%s", value);
            return true;
        }
        case 16:
            c->limits.max_request_seconds = (double)v;
            return true;
        case 17:
            c->limits.max_tolerance_samples = (size_t)v;
            return true;
        case 18:
            c->header_timeout = (unsigned)v;
            return true;
        case 19:
            c->min_body_rate = (size_t)v;
            return true;
        case 20:
            c->max_queue = (unsigned)v;
            return true;
        case 21:
            c->max_inflight = (size_t)v;
            return true;
        case 22:
            c->limits.max_answer_bytes = (size_t)v;
            return true;
        case 23:
            if (strlen(value) >= sizeof c->log_file) {
                fprintf(stderr, "syncplan serve: %s: the path is too long\n", source);
                return false;
            }
            snprintf(c->log_file, sizeof c->log_file, "%s", value);
            return true;
        case 24:
            return apply_proxies(c, value, source);
        case 25:
            if (strcmp(value, "json") != 0 && strcmp(value, "text") != 0) {
                fprintf(stderr, "syncplan serve: %s: '%s' is not json or text\n", source, value);
                return false;
            }
            c->log_text = strcmp(value, "text") == 0;
            return true;
        default: {
            static const char *const names[] = {"debug", "info", "warn", "error"};
            for (int k = 0; k < 4; k++) {
                if (strcmp(value, names[k]) == 0) {
                    c->log_level = (svc_log_level)k;
                    return true;
                }
            }
            fprintf(stderr, "syncplan serve: %s: '%s' is not debug, info, warn or error\n", source,
                    value);
            return false;
        }
    }
}

int svc_config_parse(svc_config *cfg, int argc, char **argv) {
    for (size_t i = 0; i < N_SPECS; i++) {
        const char *v = getenv(specs[i].env);
        if (v != NULL && !apply(cfg, i, v, specs[i].env)) {
            return 2;
        }
    }
    for (int a = 1; a < argc; a++) {
        const char *arg = argv[a];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            svc_config_help();
            return 1;
        }
        if (strncmp(arg, "--", 2) != 0) {
            fprintf(stderr, "syncplan serve: unexpected argument '%s' (see --help)\n", arg);
            return 2;
        }
        const char *name = arg + 2, *eq = strchr(name, '=');
        size_t len = eq ? (size_t)(eq - name) : strlen(name);
        size_t i = 0;
        while (i < N_SPECS &&
               !(strlen(specs[i].flag) == len && strncmp(specs[i].flag, name, len) == 0)) {
            i++;
        }
        if (i == N_SPECS) {
            fprintf(stderr, "syncplan serve: unknown flag '%s' (see --help)\n", arg);
            return 2;
        }
        const char *value = eq ? eq + 1 : NULL;
        if (value == NULL) {
            if (a + 1 >= argc) {
                fprintf(stderr, "syncplan serve: --%s needs a value\n", specs[i].flag);
                return 2;
            }
            value = argv[++a];
        }
        char source[48];
        snprintf(source, sizeof source, "--%s", specs[i].flag);
        if (!apply(cfg, i, value, source)) {
            return 2;
        }
    }
    if ((cfg->tls_cert[0] != '\0') != (cfg->tls_key[0] != '\0')) {
        fprintf(stderr, "syncplan serve: --tls-cert and --tls-key go together\n");
        return 2;
    }
    return 0;
}
