/* A hostile viewer: connects to a rendering job and sends one kind of malformed input;
 * the job must close the connection (and keep rendering: the test script checks that).
 *
 *   garbage_client PORT KIND      KIND: random magic version length type early event
 *                                       truncated flood stall
 * Exits 0 when the job closed the connection within 20 s (for "truncated", which the
 * job cannot tell from a slow viewer, when the job is still serving frames), 1 when it
 * did not. "stall" is a well-behaved viewer that stops reading: it greets the job with a
 * small receive buffer, reads nothing for 4 s (the job must keep rendering and count the
 * frames this viewer misses), then reads again and must find whole messages. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE
#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include "stream/protocol.h"

static void send_all(int fd, const void *p, size_t n)
{
    const uint8_t *b = p;
    while (n) {
        ssize_t k = send(fd, b, n, MSG_NOSIGNAL);
        if (k <= 0)
            return; /* the job may close first: that is the point */
        b += k;
        n -= (size_t)k;
    }
}

static void hello(int fd)
{
    uint8_t m[PGL_PROTO_HEADER + 4];
    pgl_msg_header(m, PGL_MSG_HELLO, 4);
    pgl_put_u32(m + PGL_PROTO_HEADER, PGL_ROLE_VIEWER);
    send_all(fd, m, sizeof m);
}

/* Reads until the job closes; 1 when it did within the time, 0 otherwise. Frames may
 * come first. */
static int closed_by_peer(int fd, int seconds, unsigned long long *got)
{
    uint8_t buf[65536];
    struct timespec t0, t;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (;;) {
        struct pollfd p = {fd, POLLIN, 0};
        clock_gettime(CLOCK_MONOTONIC, &t);
        if (t.tv_sec - t0.tv_sec >= seconds)
            return 0;
        if (poll(&p, 1, 200) <= 0)
            continue;
        ssize_t k = recv(fd, buf, sizeof buf, 0);
        if (k <= 0)
            return 1;
        *got += (unsigned long long)k;
    }
}

int main(int argc, char **argv)
{
    if (argc != 3)
        return 2;
    const char *kind = argv[2];
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    if (!strcmp(kind, "stall")) {
        int small = 4096; /* set before connecting, so the window stays small */
        setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
    }
    struct sockaddr_in a = {.sin_family = AF_INET, .sin_port = htons((uint16_t)atoi(argv[1]))};
    inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    if (connect(fd, (struct sockaddr *)&a, sizeof a) != 0) {
        perror("connect");
        return 1;
    }
    uint8_t m[64];
    unsigned long long got = 0;
    if (!strcmp(kind, "random")) {
        uint32_t s = 99;
        for (int i = 0; i < 4096; i++) {
            s = s * 1103515245u + 12345u;
            m[0] = (uint8_t)(s >> 16);
            send_all(fd, m, 1);
        }
    } else if (!strcmp(kind, "magic")) {
        send_all(fd, "GET / HTTP/1.0\r\n\r\n", 18);
    } else if (!strcmp(kind, "version")) {
        pgl_msg_header(m, PGL_MSG_HELLO, 4);
        pgl_put_u16(m + 4, 99);
        pgl_put_u32(m + PGL_PROTO_HEADER, PGL_ROLE_VIEWER);
        send_all(fd, m, PGL_PROTO_HEADER + 4);
    } else if (!strcmp(kind, "length")) {
        hello(fd);
        pgl_msg_header(m, PGL_MSG_EVENT, 0xFFFFFFF0u);
        send_all(fd, m, PGL_PROTO_HEADER);
    } else if (!strcmp(kind, "type")) {
        hello(fd);
        pgl_msg_header(m, PGL_MSG_FRAME, 24); /* a viewer does not send frames */
        memset(m + PGL_PROTO_HEADER, 0, 24);
        send_all(fd, m, PGL_PROTO_HEADER + 24);
    } else if (!strcmp(kind, "early")) {
        pgl_msg_event ev = {1, 1, 0, 65, 0, 0};
        pgl_msg_header(m, PGL_MSG_EVENT, PGL_PROTO_EVENT_BYTES);
        pgl_msg_put_event(m + PGL_PROTO_HEADER, &ev);
        send_all(fd, m, PGL_PROTO_HEADER + PGL_PROTO_EVENT_BYTES);
    } else if (!strcmp(kind, "event")) {
        hello(fd);
        pgl_msg_header(m, PGL_MSG_EVENT, PGL_PROTO_EVENT_BYTES);
        memset(m + PGL_PROTO_HEADER, 0x7F, PGL_PROTO_EVENT_BYTES); /* type 127, NaN x */
        send_all(fd, m, PGL_PROTO_HEADER + PGL_PROTO_EVENT_BYTES);
    } else if (!strcmp(kind, "truncated")) {
        hello(fd);
        pgl_msg_header(m, PGL_MSG_EVENT, PGL_PROTO_EVENT_BYTES);
        send_all(fd, m, PGL_PROTO_HEADER + 3);
        /* Half a message and silence: the job must go on serving frames meanwhile. */
        int c = closed_by_peer(fd, 3, &got);
        close(fd);
        printf("truncated: %llu bytes of frames received while holding half a message\n", got);
        return !c && got > 0 ? 0 : 1;
    } else if (!strcmp(kind, "flood")) {
        /* Valid but endless: well-formed events far faster than frames end. The job
         * reads a bounded amount per frame end and keeps rendering. */
        hello(fd);
        pgl_msg_event ev = {4, 0, 0, 0, 0, 1};
        pgl_msg_header(m, PGL_MSG_EVENT, PGL_PROTO_EVENT_BYTES);
        pgl_msg_put_event(m + PGL_PROTO_HEADER, &ev);
        for (int i = 0; i < 20000; i++)
            send_all(fd, m, PGL_PROTO_HEADER + PGL_PROTO_EVENT_BYTES);
        close(fd);
        return 0;
    } else if (!strcmp(kind, "stall")) {
        hello(fd);
        struct timespec pause = {4, 0};
        nanosleep(&pause, NULL);
        /* Reading again: the bytes held back are whole messages, a HELLO then frames. */
        pgl_msg_reader r;
        pgl_msg_reader_init(&r, (size_t)1 << 28, 1u << PGL_MSG_HELLO | 1u << PGL_MSG_FRAME);
        int frames = 0, bad = 0;
        struct timespec t0, t;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        uint8_t buf[65536];
        while (frames < 3 && !bad) {
            clock_gettime(CLOCK_MONOTONIC, &t);
            if (t.tv_sec - t0.tv_sec >= 20)
                break;
            struct pollfd p = {fd, POLLIN, 0};
            if (poll(&p, 1, 200) <= 0)
                continue;
            ssize_t k = recv(fd, buf, sizeof buf, 0);
            if (k <= 0)
                break;
            for (size_t off = 0; off < (size_t)k && !bad;) {
                size_t used = 0;
                int rc = pgl_msg_reader_feed(&r, buf + off, (size_t)k - off, &used);
                off += used;
                if (rc < 0) {
                    fprintf(stderr, "stall: %s\n", r.error);
                    bad = 1;
                }
                frames += rc == 1 && r.type == PGL_MSG_FRAME;
            }
        }
        pgl_msg_reader_free(&r);
        close(fd);
        printf("stall: %d whole frames after reading nothing for 4 s\n", frames);
        return !bad && frames >= 3 ? 0 : 1;
    } else {
        return 2;
    }
    int c = closed_by_peer(fd, 20, &got);
    close(fd);
    printf("%s: %s\n", kind, c ? "closed by the job" : "NOT closed by the job");
    return c ? 0 : 1;
}
