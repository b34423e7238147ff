/* A hostile rendering job: listens on a loopback port (printed on stdout), and sends
 * each viewer that connects one kind of malformed stream. The viewer must say so and
 * exit with status 1, not crash (the test script checks its status).
 *
 *   garbage_server KIND      KIND: magic version length type segment delta codec size
 *                                  truncated random */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE
#include <arpa/inet.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "stream/protocol.h"

static uint8_t msg[1 << 16];

static void send_all(int fd, const void *p, size_t n)
{
    const uint8_t *b = p;
    while (n) {
        ssize_t k = send(fd, b, n, MSG_NOSIGNAL);
        if (k <= 0)
            return;
        b += k;
        n -= (size_t)k;
    }
}

/* A frame message of one segment: w x h, codec, key flag, segment bytes. */
static size_t frame(uint32_t w, uint32_t h, int codec, int key, const uint8_t *seg, size_t n)
{
    uint8_t *f = msg + PGL_PROTO_HEADER;
    pgl_put_u64(f, 1);
    pgl_put_u32(f + 8, w);
    pgl_put_u32(f + 12, h);
    f[16] = (uint8_t)codec;
    f[17] = key ? PGL_FRAME_KEY : 0;
    pgl_put_u16(f + 18, 0);
    pgl_put_u32(f + 20, 1);
    pgl_put_u32(f + 24, (uint32_t)n);
    memcpy(f + 28, seg, n);
    pgl_msg_header(msg, PGL_MSG_FRAME, (uint32_t)(28 + n));
    return PGL_PROTO_HEADER + 28 + n;
}

int main(int argc, char **argv)
{
    if (argc != 2)
        return 2;
    const char *kind = argv[1];
    int ls = socket(AF_INET, SOCK_STREAM, 0);
    struct sockaddr_in a = {.sin_family = AF_INET, .sin_port = 0};
    inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    socklen_t len = sizeof a;
    if (bind(ls, (struct sockaddr *)&a, sizeof a) != 0 || listen(ls, 4) != 0 ||
        getsockname(ls, (struct sockaddr *)&a, &len) != 0)
        return 1;
    printf("%d\n", ntohs(a.sin_port));
    fflush(stdout);
    int fd = accept(ls, NULL, NULL);
    if (fd < 0)
        return 1;
    uint8_t hello[PGL_PROTO_HEADER + 4];
    pgl_msg_header(hello, PGL_MSG_HELLO, 4);
    pgl_put_u32(hello + PGL_PROTO_HEADER, PGL_ROLE_SERVER);
    /* A good key frame first, where the kind allows, so that the viewer has a picture. */
    const uint8_t good[] = {0, 5, 0x40 | 3, 9, 9, 9, 255}; /* row 0: RUN 4 of one pixel */
    size_t n = 0;
    if (strcmp(kind, "magic") && strcmp(kind, "version")) {
        send_all(fd, hello, sizeof hello);
        n = frame(4, 1, PGL_CODEC_ID_RLE, 1, good, sizeof good);
        send_all(fd, msg, n);
    }
    if (!strcmp(kind, "magic")) {
        send_all(fd, "HTTP/1.1 200 OK\r\n\r\n", 19);
    } else if (!strcmp(kind, "version")) {
        pgl_put_u16(hello + 4, 7);
        send_all(fd, hello, sizeof hello);
    } else if (!strcmp(kind, "length")) {
        pgl_msg_header(msg, PGL_MSG_FRAME, 0xFFFFFFFFu);
        send_all(fd, msg, PGL_PROTO_HEADER);
    } else if (!strcmp(kind, "type")) {
        pgl_msg_header(msg, PGL_MSG_EVENT, 16); /* the job never sends events */
        send_all(fd, msg, PGL_PROTO_HEADER + 16);
    } else if (!strcmp(kind, "segment")) {
        const uint8_t bad[] = {0, 2, 0x80 | 9, 1}; /* a literal of 10 pixels in 1 byte */
        n = frame(4, 1, PGL_CODEC_ID_RLE, 0, bad, sizeof bad);
        send_all(fd, msg, n);
    } else if (!strcmp(kind, "delta")) {
        n = frame(8, 8, PGL_CODEC_ID_RLE, 0, good, sizeof good); /* no key frame of 8x8 */
        send_all(fd, msg, n);
    } else if (!strcmp(kind, "codec")) {
        n = frame(4, 1, 77, 1, good, sizeof good);
        send_all(fd, msg, n);
    } else if (!strcmp(kind, "size")) {
        n = frame(1u << 20, 1u << 20, PGL_CODEC_ID_RLE, 1, good, sizeof good);
        send_all(fd, msg, n);
    } else if (!strcmp(kind, "zlib")) {
        uint8_t z[16] = {0xFF, 0xFF, 0xFF, 0x7F, 1, 2, 3, 4}; /* raw length 2 GiB */
        n = frame(4, 1, PGL_CODEC_ID_ZLIB, 1, z, sizeof z);
        send_all(fd, msg, n);
    } else if (!strcmp(kind, "truncated")) {
        n = frame(4, 1, PGL_CODEC_ID_RLE, 1, good, sizeof good);
        send_all(fd, msg, n - 3);
    } else if (!strcmp(kind, "random")) {
        uint32_t s = 7;
        for (int i = 0; i < 60000; i++) {
            s = s * 1103515245u + 12345u;
            msg[i] = (uint8_t)(s >> 16);
        }
        send_all(fd, msg, 60000);
    } else {
        return 2;
    }
    /* Linger until the viewer has had its say, then close. */
    shutdown(fd, SHUT_WR);
    char sink[256];
    while (recv(fd, sink, sizeof sink, 0) > 0) {
    }
    close(fd);
    close(ls);
    return 0;
}
