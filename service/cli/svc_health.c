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

int svc_health_main(int argc, char **argv) {
    const char *port_text = getenv("SYNCPLAN_PORT");
    long port = port_text ? strtol(port_text, NULL, 10) : 8080;
    if (argc == 3 && strcmp(argv[1], "--port") == 0) {
        port = strtol(argv[2], NULL, 10);
    } else if (argc != 1) {
        fprintf(stderr, "usage: syncplan health [--port PORT]\n");
        return 2;
    }
    if (port <= 0 || port > 65535) {
        fprintf(stderr, "syncplan health: bad port\n");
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
