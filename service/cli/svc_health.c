/* svc_health.c - `syncplan health`: GET /healthz on a local server, for container health checks. */
#include "svc_cli.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

/* Waits up to ms for fd to be ready for events; false on timeout or error. */
static bool wait_fd(int fd, short events, int ms) {
    struct pollfd p = {.fd = fd, .events = events};
    return poll(&p, 1, ms) == 1 && (p.revents & (events | POLLHUP)) != 0;
}

static void health_help(void) {
    printf("usage: syncplan health [--port PORT]\n\n"
           "Asks GET /healthz of the server on 127.0.0.1:PORT (the port defaults to\n"
           "SYNCPLAN_PORT, else 8080; --port PORT and --port=PORT both work) and exits 0 when it\n"
           "answers 200 within 2 s, 1 when it answers otherwise or not at all (the reason on\n"
           "standard error), 2 on bad usage. Made for container health checks: no curl needed.\n");
}

int svc_health_main(int argc, char **argv) {
    const char *port_text = getenv("SYNCPLAN_PORT");
    const char *usage = "usage: syncplan health [--port PORT]  (see syncplan health --help)";
    if (argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        health_help();
        return 0;
    }
    if (argc == 3 && strcmp(argv[1], "--port") == 0) {
        port_text = argv[2];
    } else if (argc == 2 && strncmp(argv[1], "--port=", 7) == 0) {
        port_text = argv[1] + 7;
    } else if (argc != 1) {
        fprintf(stderr, "%s\n", usage);
        return 2;
    }
    char *end = NULL;
    long port = port_text ? strtol(port_text, &end, 10) : 8080;
    if (port <= 0 || port > 65535 || (end != NULL && *end != '\0')) {
        fprintf(stderr, "syncplan health: bad port '%s' (1 to 65535)\n%s\n", port_text, usage);
        return 2;
    }
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) {
        return 1;
    }
    struct sockaddr_in a = {.sin_family = AF_INET, .sin_port = htons((uint16_t)port)};
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    int ok = connect(fd, (struct sockaddr *)&a, sizeof a) == 0;
    const char req[] = "GET /healthz HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n";
    char buf[256];
    ssize_t n = 0;
    if (ok && wait_fd(fd, POLLOUT, 2000) &&
        write(fd, req, sizeof req - 1) == (ssize_t)(sizeof req - 1) && wait_fd(fd, POLLIN, 2000)) {
        n = read(fd, buf, sizeof buf - 1);
    }
    close(fd);
    if (n <= 0) {
        fprintf(stderr, "syncplan health: no answer on 127.0.0.1:%ld\n", port);
        return 1;
    }
    buf[n] = '\0';
    if (strncmp(buf, "HTTP/1.1 200", 12) != 0) {
        fprintf(stderr, "syncplan health: %.*s\n", (int)strcspn(buf, "\r\n"), buf);
        return 1;
    }
    return 0;
}
