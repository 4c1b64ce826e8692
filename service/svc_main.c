/* svc_main.c - the syncplan program: dispatches to its subcommands. */
#include "base/svc_base.h"
#include "cli/svc_cli.h"
#include "server/svc_server.h"

#include <stdio.h>
#include <string.h>

static void help(FILE *out) {
    fprintf(
        out,
        "syncplan %s - synchronization plans for gearbox synchronizers\n"
        "\n"
        "usage:\n"
        "  syncplan serve [FLAGS]\n"
        "      Serves the HTTP API on 127.0.0.1:8080 until SIGTERM or SIGINT\n"
        "      (syncplan serve --help lists the flags and their SYNCPLAN_* variables;\n"
        "      --log-format text writes the log for a terminal).\n"
        "  syncplan solve [--format json|csv|svg|bundle] [--threads N] ENDPOINT [FILE]\n"
        "      Reads one request (FILE, or standard input when FILE is absent or -) and\n"
        "      prints the answer exactly as the HTTP API gives it, as JSON (the default),\n"
        "      CSV, SVG or all three from one solve (bundle). Exit status: 0 answered,\n"
        "      1 refused (the problem document is printed), 2 usage or I/O (syncplan\n"
        "      solve --help lists the endpoints and flags, which may come before or\n"
        "      after ENDPOINT and FILE).\n"
        "  syncplan health [--port PORT]\n"
        "      Exits 0 when GET /healthz on 127.0.0.1 answers 200 (for container health\n"
        "      checks; the port defaults to SYNCPLAN_PORT, else 8080; syncplan health --help).\n"
        "  syncplan --help | --version\n"
        "\n"
        "Each command takes --help. The request and response formats: GET /openapi.yaml of a\n"
        "running server, api/openapi.yaml and api/README.md of the source; man syncplan.\n",
        SVC_VERSION);
}

int main(int argc, char **argv) {
    api_init(); /* before any thread: cJSON's per-request blocks */
    if (argc >= 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
                      strcmp(argv[1], "help") == 0)) {
        help(stdout);
        return 0;
    }
    if (argc >= 2 && strcmp(argv[1], "--version") == 0) {
        printf("syncplan %s\n", SVC_VERSION);
        return 0;
    }
    if (argc >= 2 && strcmp(argv[1], "serve") == 0) {
        return svc_serve_main(argc - 1, argv + 1);
    }
    if (argc >= 2 && strcmp(argv[1], "health") == 0) {
        return svc_health_main(argc - 1, argv + 1);
    }
    if (argc >= 2 && strcmp(argv[1], "solve") == 0) {
        return svc_solve_main(argc - 1, argv + 1);
    }
    if (argc >= 2) {
        fprintf(stderr, "syncplan: unknown command '%s'\n", argv[1]);
    }
    fprintf(stderr, "usage: syncplan serve|solve|health ...  (see syncplan --help)\n");
    return 2;
}
