/* The rendering side of the image stream: a listening socket on rank 0, the viewers
 * connected to it, and the per-frame protocol among the ranks (stream/stream.h).
 *
 * Rank 0 does all socket work, non-blocking and bounded per frame end: it accepts, reads
 * what viewers sent, and writes what the socket takes. It then decides for the frame:
 * nothing (no viewer is ready: each connected one is still taking an earlier frame, so
 * this frame is dropped), a difference frame, or a key frame (a viewer is new or missed
 * a frame). The decision and the input events go to every rank in one broadcast. When a
 * frame is sent, each rank codes its rows against its copy of them from the last frame
 * sent (so a dropped frame never breaks the difference chain), and rank 0 gathers the
 * segments into one FRAME message. Nothing here ever waits for a viewer.
 *
 * The state is the process's (stream/server.h): the frame stage hands it in at each
 * frame end, and the GL/pgl.h entry points at the end of this file fetch it. */
#define _POSIX_C_SOURCE 200809L /* getaddrinfo, clock_gettime */
#define _DEFAULT_SOURCE         /* MSG_NOSIGNAL, MSG_DONTWAIT */
#include "stream/stream.h"

#include <errno.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include <GL/pgl.h>

#include "codec/codec.h"
#include "comm/comm.h"
#include "context/process.h"
#include "pgl_visibility.h"
#include "stream/protocol.h"
#include "stream/server.h"

#define EVENTS_PER_FRAME 64      /* events broadcast at one frame end; more wait */
#define READ_PER_FRAME 65536     /* bytes read from one viewer per frame end */
#define VIEWER_MESSAGE_MAX 1024  /* viewers send only small messages */
#define STALL_SECONDS 30.0       /* a viewer that takes nothing for this long is closed */
/* A connection is only a viewer once its HELLO has come: until then its slot is lent.
 * One that has not greeted within this long is closed, and a new connection that finds
 * every slot taken takes the oldest slot still waiting for a greeting, so connections
 * that never greet cannot keep a real viewer out (docs/display.md). */
#define GREETING_SECONDS 2.0
/* The kernel's send buffer of a viewer's socket. Left to itself it grows to a few MiB on
 * a fast link, seconds of frames for a viewer that reads slowly, all of them shown late;
 * capped, the frames that viewer cannot take are dropped instead (counted), and what it
 * shows stays recent. 1 MiB holds two frames of 1280 x 1024 in RLE of most scenes. */
#define SEND_BUFFER_BYTES (1 << 20)

_Static_assert(PGL_EVENT_KEY == PGL_WIRE_KEY && PGL_EVENT_BUTTON == PGL_WIRE_BUTTON &&
               PGL_EVENT_MOTION == PGL_WIRE_MOTION && PGL_EVENT_SCROLL == PGL_WIRE_SCROLL,
               "pgl.h's event types are the protocol's");
_Static_assert(PGL_EVENT_RESIZE == PGL_WIRE_RESIZE, "GL/pgl.h and the wire agree on resize");

/* What rank 0 broadcasts at each frame end. */
enum { ACTION_NONE = 0, ACTION_DELTA = 1, ACTION_KEY = 2 };
typedef struct control {
    int32_t listening, action, codec, port, nevents, pad;
    uint64_t frames_sent, frames_dropped, key_frames, bytes_sent, last_frame_bytes;
    uint64_t viewers, connections, rejected;
    pgl_msg_event events[EVENTS_PER_FRAME];
} control;

static int codec_from_name(const char *s)
{
    if (!s || !*s || !strcmp(s, "rle"))
        return PGL_CODEC_ID_RLE;
    if (!strcmp(s, "zlib"))
        return PGL_CODEC_ID_ZLIB;
    if (!strcmp(s, "lz4"))
        return PGL_CODEC_ID_LZ4;
    return 0;
}

static GLenum codec_enum(int id)
{
    return id == PGL_CODEC_ID_ZLIB ? PGL_CODEC_ZLIB
         : id == PGL_CODEC_ID_LZ4  ? PGL_CODEC_LZ4 : PGL_CODEC_RLE;
}

/* "PORT", "HOST:PORT" or "[V6]:PORT" into host and port; 0 or -1. */
static int parse_address(const char *a, char *host, size_t hostlen, char *port, size_t portlen)
{
    const char *colon = strrchr(a, ':');
    const char *p = colon ? colon + 1 : a;
    size_t plen = strlen(p);
    if (plen == 0 || plen >= portlen || plen > 5 || strspn(p, "0123456789") != plen ||
        atoi(p) > 65535)
        return -1;
    memcpy(port, p, plen + 1);
    if (!colon) {
        snprintf(host, hostlen, "127.0.0.1");
        return 0;
    }
    const char *h = a;
    size_t hlen = (size_t)(colon - a);
    if (hlen >= 2 && h[0] == '[' && h[hlen - 1] == ']') {
        h++;
        hlen -= 2;
    }
    if (hlen == 0 || hlen >= hostlen)
        return -1;
    memcpy(host, h, hlen);
    host[hlen] = 0;
    return 0;
}

static void set_nonblocking(int fd)
{
    int fl = fcntl(fd, F_GETFL, 0);
    if (fl >= 0)
        fcntl(fd, F_SETFL, fl | O_NONBLOCK);
}

static int open_listener(pgl_stream_server *S, const char *address)
{
    char host[256], port[8];
    if (parse_address(address, host, sizeof host, port, sizeof port) != 0) {
        fprintf(stderr, "pgl: PGL_LISTEN '%s' is not PORT or HOST:PORT\n", address);
        return -1;
    }
    struct addrinfo hints = {.ai_family = AF_UNSPEC, .ai_socktype = SOCK_STREAM,
                             .ai_flags = AI_PASSIVE}, *res = NULL;
    int rc = getaddrinfo(host, port, &hints, &res);
    if (rc != 0) {
        fprintf(stderr, "pgl: cannot listen on '%s': %s\n", address, gai_strerror(rc));
        return -1;
    }
    int fd = -1;
    for (struct addrinfo *ai = res; ai; ai = ai->ai_next) {
        fd = socket(ai->ai_family, ai->ai_socktype, ai->ai_protocol);
        if (fd < 0)
            continue;
        int one = 1;
        setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        if (bind(fd, ai->ai_addr, ai->ai_addrlen) == 0 && listen(fd, 8) == 0)
            break;
        close(fd);
        fd = -1;
    }
    freeaddrinfo(res);
    if (fd < 0) {
        fprintf(stderr, "pgl: cannot listen on '%s': %s\n", address, strerror(errno));
        return -1;
    }
    set_nonblocking(fd);
    struct sockaddr_storage ss;
    socklen_t len = sizeof ss;
    getsockname(fd, (struct sockaddr *)&ss, &len);
    S->port = ss.ss_family == AF_INET6 ? ntohs(((struct sockaddr_in6 *)&ss)->sin6_port)
                                      : ntohs(((struct sockaddr_in *)&ss)->sin_port);
    /* Said on stderr so that a user (and the tests) learn a port picked by the system. */
    fprintf(stderr, "pgl: listening for viewers on %s:%d\n", host, S->port);
    return fd;
}

static void close_viewer(pgl_stream_server *S, int i, const char *why)
{
    pgl_stream_viewer *v = &S->viewers[i];
    if (why)
        fprintf(stderr, "pgl: viewer %s: %s; connection closed\n", v->name, why);
    if (v->greeted)
        fprintf(stderr, "pgl: viewer %s took %llu frames and missed %llu\n", v->name,
                (unsigned long long)v->frames_sent, (unsigned long long)v->frames_missed);
    close(v->fd);
    pgl_msg_reader_free(&v->reader);
    free(v->out);
    S->viewers[i] = S->viewers[--S->nviewers];
    memset(&S->viewers[S->nviewers], 0, sizeof S->viewers[S->nviewers]);
}

static void reject_viewer(pgl_stream_server *S, int i, const char *why)
{
    S->stats.rejected++;
    close_viewer(S, i, why);
}

/* Appends bytes to a viewer's output. */
static int queue_out(pgl_stream_viewer *v, const uint8_t *p, size_t n)
{
    if (v->out_sent == v->out_len)
        v->out_sent = v->out_len = 0;
    if (v->out_len + n > v->out_cap) {
        size_t cap = v->out_cap ? v->out_cap : 4096;
        while (cap < v->out_len + n)
            cap *= 2;
        uint8_t *o = realloc(v->out, cap);
        if (!o)
            return -1;
        v->out = o;
        v->out_cap = cap;
    }
    memcpy(v->out + v->out_len, p, n);
    v->out_len += n;
    return 0;
}

/* Writes what the socket takes now. 0, or -1 when the viewer is gone. */
static int flush_viewer(pgl_stream_viewer *v, double now)
{
    while (v->out_sent < v->out_len) {
        ssize_t k = send(v->fd, v->out + v->out_sent, v->out_len - v->out_sent,
                         MSG_NOSIGNAL | MSG_DONTWAIT);
        if (k > 0) {
            v->out_sent += (size_t)k;
            v->last_progress = now;
            continue;
        }
        if (k < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR))
            break;
        return -1;
    }
    return 0;
}

static void accept_viewers(pgl_stream_server *S, double now)
{
    for (int tries = 0; tries < 8; tries++) {
        struct sockaddr_storage ss;
        socklen_t len = sizeof ss;
        int fd = accept(S->listen_fd, (struct sockaddr *)&ss, &len);
        if (fd < 0)
            return;
        set_nonblocking(fd);
        int one = 1, sndbuf = SEND_BUFFER_BYTES;
        setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof sndbuf);
        char host[48] = "?", serv[8] = "?";
        getnameinfo((struct sockaddr *)&ss, len, host, sizeof host, serv, sizeof serv,
                    NI_NUMERICHOST | NI_NUMERICSERV);
        uint8_t hello[PGL_PROTO_HEADER + 4];
        pgl_msg_header(hello, PGL_MSG_HELLO, 4);
        pgl_put_u32(hello + PGL_PROTO_HEADER, PGL_ROLE_SERVER);
        if (S->nviewers == PGL_STREAM_MAX_VIEWERS) {
            /* Not one accepted in this same call: its greeting cannot have been read. */
            int oldest = -1;
            for (int i = 0; i < S->nviewers; i++)
                if (!S->viewers[i].greeted && S->viewers[i].connected_at < now &&
                    (oldest < 0 || S->viewers[i].connected_at < S->viewers[oldest].connected_at))
                    oldest = i;
            if (oldest >= 0)
                reject_viewer(S, oldest, "no greeting yet, and its slot is wanted");
        }
        if (S->nviewers == PGL_STREAM_MAX_VIEWERS) {
            uint8_t bye[PGL_PROTO_HEADER + 16];
            pgl_msg_header(bye, PGL_MSG_BYE, 16);
            memcpy(bye + PGL_PROTO_HEADER, "too many viewers", 16);
            ssize_t ignored = send(fd, bye, sizeof bye, MSG_NOSIGNAL | MSG_DONTWAIT);
            (void)ignored;
            close(fd);
            S->stats.rejected++;
            fprintf(stderr, "pgl: viewer %s:%s refused: %d already connected\n", host, serv,
                    PGL_STREAM_MAX_VIEWERS);
            continue;
        }
        pgl_stream_viewer *v = &S->viewers[S->nviewers++];
        memset(v, 0, sizeof *v);
        v->fd = fd;
        snprintf(v->name, sizeof v->name, "%s:%s", host, serv);
        pgl_msg_reader_init(&v->reader, VIEWER_MESSAGE_MAX,
                            1u << PGL_MSG_HELLO | 1u << PGL_MSG_EVENT | 1u << PGL_MSG_BYE);
        v->need_key = 1;
        v->last_progress = now;
        v->connected_at = now;
        S->stats.connections++;
        if (queue_out(v, hello, sizeof hello) != 0 || flush_viewer(v, now) != 0)
            reject_viewer(S, S->nviewers - 1, "cannot greet it");
    }
}

/* One whole message from viewer i. 0, or -1 when it was closed. */
static int handle_message(pgl_stream_server *S, int i)
{
    pgl_stream_viewer *v = &S->viewers[i];
    pgl_msg_reader *r = &v->reader;
    char err[160];
    if (!v->greeted && r->type != PGL_MSG_HELLO) {
        reject_viewer(S, i, "first message is not HELLO");
        return -1;
    }
    switch (r->type) {
    case PGL_MSG_HELLO:
        if (v->greeted || r->length != 4 || pgl_get_u32(r->payload) != PGL_ROLE_VIEWER) {
            reject_viewer(S, i, "malformed HELLO");
            return -1;
        }
        v->greeted = 1;
        fprintf(stderr, "pgl: viewer %s attached\n", v->name);
        return 0;
    case PGL_MSG_EVENT: {
        pgl_msg_event ev;
        if (pgl_msg_parse_event(r->payload, r->length, &ev, err, sizeof err) != 0) {
            reject_viewer(S, i, err);
            return -1;
        }
        if (S->q_count < PGL_STREAM_ROOT_QUEUE) {
            S->queue[(S->q_head + S->q_count) % PGL_STREAM_ROOT_QUEUE] = ev;
            S->q_count++;
        }
        return 0;
    }
    case PGL_MSG_BYE:
        close_viewer(S, i, NULL);
        fprintf(stderr, "pgl: a viewer detached\n");
        return -1;
    default:
        reject_viewer(S, i, "unexpected message");
        return -1;
    }
}

/* Reads what viewer i sent, at most READ_PER_FRAME bytes. 0, or -1 when it was closed. */
static int read_viewer(pgl_stream_server *S, int i)
{
    uint8_t buf[8192];
    size_t total = 0;
    while (total < READ_PER_FRAME) {
        pgl_stream_viewer *v = &S->viewers[i];
        ssize_t k = recv(v->fd, buf, sizeof buf, MSG_DONTWAIT);
        if (k == 0) {
            close_viewer(S, i, NULL);
            fprintf(stderr, "pgl: a viewer detached\n");
            return -1;
        }
        if (k < 0) {
            if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)
                return 0;
            close_viewer(S, i, strerror(errno));
            return -1;
        }
        total += (size_t)k;
        size_t off = 0;
        while (off < (size_t)k) {
            size_t used = 0;
            int rc = pgl_msg_reader_feed(&S->viewers[i].reader, buf + off, (size_t)k - off, &used);
            off += used;
            if (rc < 0) {
                char why[200];
                snprintf(why, sizeof why, "%s", S->viewers[i].reader.error);
                reject_viewer(S, i, why);
                return -1;
            }
            if (rc == 1 && handle_message(S, i) != 0)
                return -1;
        }
    }
    return 0;
}

/* Rank 0's socket work for one frame end: bounded, never blocking. */
static void service(pgl_stream_server *S, double now)
{
    /* Reading comes first, so that a viewer whose greeting has arrived holds its slot
     * before new connections may take the slots of those that have not greeted. */
    for (int i = S->nviewers - 1; i >= 0; i--) {
        if (read_viewer(S, i) != 0)
            continue;
        pgl_stream_viewer *v = &S->viewers[i];
        if (flush_viewer(v, now) != 0)
            close_viewer(S, i, "gone");
        else if (!v->greeted && now - v->connected_at > GREETING_SECONDS)
            reject_viewer(S, i, "sent no greeting in time");
        else if (v->out_sent < v->out_len && now - v->last_progress > STALL_SECONDS)
            reject_viewer(S, i, "takes no data");
    }
    if (S->listen_fd >= 0)
        accept_viewers(S, now);
}

static void close_all(pgl_stream_server *S)
{
    while (S->nviewers)
        close_viewer(S, S->nviewers - 1, NULL);
    if (S->listen_fd >= 0)
        close(S->listen_fd);
    S->listen_fd = -1;
    S->port = 0;
}

/* Whether this rank's reference rows are those of this band's layout. */
static int prev_matches(const pgl_stream_server *S, const pgl_band *b)
{
    return S->prev_valid && S->prev_w == b->width && S->prev_h == b->height &&
           S->prev_y0 == b->y0 && S->prev_ystep == b->ystep && S->prev_rows == b->rows;
}

static int ensure(uint8_t **p, size_t *cap, size_t need)
{
    if (*cap >= need && *p)
        return 0;
    uint8_t *n = realloc(*p, need ? need : 1);
    if (!n)
        return -1;
    *p = n;
    *cap = need;
    return 0;
}

/* Brings this rank's reference rows up to the frame just coded. A difference segment
 * carries exactly the rows that changed (codec/codec.h), so only those are copied: the
 * others already equal the frame. raw is the segment's row records (after the zlib or
 * LZ4 prefix is taken off); a record that does not parse (it cannot: this rank wrote
 * it) falls back to a whole copy. */
static void update_reference(pgl_stream_server *S, const pgl_band *b, const uint8_t *raw,
                             size_t n, int key)
{
    const size_t row_bytes = (size_t)b->width * 4;
    if (!key) {
        size_t i = 0;
        while (i < n) {
            uint32_t y, len;
            size_t k = pgl_varint_get(raw + i, n - i, &y);
            size_t k2 = k ? pgl_varint_get(raw + i + k, n - i - k, &len) : 0;
            if (!k || !k2 || (int64_t)y < b->y0 || ((int64_t)y - b->y0) % b->ystep != 0 ||
                ((int64_t)y - b->y0) / b->ystep >= b->rows || len > n - i - k - k2)
                break;
            const size_t r = (size_t)(((int64_t)y - b->y0) / b->ystep);
            memcpy(S->prev + r * row_bytes, b->color + r * row_bytes, row_bytes);
            i += k + k2 + len;
        }
        if (i == n)
            return;
    }
    memcpy(S->prev, b->color, row_bytes * (size_t)b->rows);
}

/* Rank 0: the first frame end reads the environment and tells every rank. */
static void decide(pgl_stream_server *S)
{
    struct {
        char address[256];
        int32_t codec;
    } d;
    memset(&d, 0, sizeof d);
    if (pgl_comm_rank() == 0) {
        const char *a = getenv("PGL_LISTEN");
        if (a)
            snprintf(d.address, sizeof d.address, "%s", a);
        const char *c = getenv("PGL_STREAM_CODEC");
        d.codec = codec_from_name(c);
        if (!d.codec) {
            fprintf(stderr, "pgl: PGL_STREAM_CODEC '%s' is not rle, zlib or lz4; using rle\n", c);
            d.codec = PGL_CODEC_ID_RLE;
        }
    }
    pgl_comm_bcast(&d, sizeof d, 0);
    memcpy(S->address, d.address, sizeof S->address);
    S->address[sizeof S->address - 1] = 0;
    S->active = S->address[0] != 0;
    S->codec = d.codec;
    S->decided = 1;
}

/* Every rank: codes its rows, and rank 0 gathers the frame into S->msg. Returns the
 * message length on rank 0 (0 elsewhere), or -1 when the frame could not be made (the
 * same on every rank). */
static long make_frame(pgl_stream_server *S, const pgl_band *band, unsigned long frame,
                       int key, int codec)
{
    const int p = pgl_comm_size(), rank = pgl_comm_rank();
    const size_t row_bytes = (size_t)band->width * 4, band_bytes = row_bytes * (size_t)band->rows;
    pgl_codec_rows rows = {band->width, band->height, band->y0, band->ystep, band->rows,
                           band->color};
    const size_t bound = pgl_segment_bound(&rows);
    const double t0 = pgl_comm_time();
    int local_key = key || !prev_matches(S, band);
    long n = -1;
    if (ensure(&S->seg, &S->seg_cap, bound) == 0 &&
        (codec == PGL_CODEC_ID_RLE || ensure(&S->scratch, &S->scratch_cap, bound) == 0))
        n = pgl_segment_encode(&rows, local_key ? NULL : S->prev, codec, S->seg, S->seg_cap,
                               S->scratch);
    /* The reference is the frame being sent, whether or not a rank failed: a failure
     * anywhere forces the next frame to be a key frame (below). */
    const int whole = local_key || n < 0 || (codec != PGL_CODEC_ID_RLE && n < 4);
    if (!whole) {
        /* The reference exists and has this layout (prev_matches). */
        const uint8_t *raw = codec == PGL_CODEC_ID_RLE ? S->seg : S->scratch;
        size_t raw_n = codec == PGL_CODEC_ID_RLE ? (size_t)n : pgl_get_u32(S->seg);
        update_reference(S, band, raw, raw_n, raw_n > bound);
        S->prev_valid = 1;
    } else if (ensure(&S->prev, &S->prev_cap, band_bytes) == 0) {
        update_reference(S, band, NULL, 0, 1);
        S->prev_valid = 1;
        S->prev_w = band->width;
        S->prev_h = band->height;
        S->prev_y0 = band->y0;
        S->prev_ystep = band->ystep;
        S->prev_rows = band->rows;
    } else {
        S->prev_valid = 0;
    }
    const double t1 = pgl_comm_time();
    S->stats.encode_seconds = t1 - t0;

    if (rank == 0 && S->sizes_cap < p) {
        int32_t *s = realloc(S->sizes, (size_t)p * 2 * sizeof *s);
        if (s) {
            S->sizes = s;
            S->sizes_cap = p;
        }
    }
    /* Every rank learns every size (small), so all agree on whether the frame fits. */
    int32_t mine = n < 0 || n > INT32_MAX ? -1 : (int32_t)n;
    if (S->all_cap < p) {
        int32_t *a = realloc(S->all, (size_t)p * sizeof *a);
        if (a) {
            S->all = a;
            S->all_cap = p;
        }
    }
    int32_t *all = S->all;
    int32_t fail = S->all_cap < p;
    if (pgl_comm_any(fail))
        goto fail;
    pgl_comm_allgather(&mine, sizeof mine, all);
    size_t total = 0;
    for (int r = 0; r < p; r++) {
        if (all[r] < 0)
            goto fail;
        total += (size_t)all[r];
    }
    const size_t head = PGL_PROTO_HEADER + PGL_PROTO_FRAME_HEADER + (size_t)p * 4;
    fail = total > (size_t)INT32_MAX - head - 1 ||
           (rank == 0 && (S->sizes_cap < p || ensure(&S->msg, &S->msg_cap, head + total) != 0));
    if (pgl_comm_any(fail))
        goto fail;
    int *counts = rank == 0 ? S->sizes : NULL, *displs = rank == 0 ? S->sizes + p : NULL;
    int dummy[2] = {0, 0};
    if (rank == 0) {
        size_t off = 0;
        for (int r = 0; r < p; r++) {
            counts[r] = all[r];
            displs[r] = (int)off;
            off += (size_t)all[r];
        }
    }
    pgl_comm_gatherv(S->seg, (size_t)mine, rank == 0 ? S->msg + head : NULL,
                     counts ? counts : dummy, displs ? displs : dummy, 0);
    if (rank == 0) {
        uint8_t *m = S->msg;
        pgl_msg_header(m, PGL_MSG_FRAME, (uint32_t)(head - PGL_PROTO_HEADER + total));
        uint8_t *f = m + PGL_PROTO_HEADER;
        pgl_put_u64(f, frame);
        pgl_put_u32(f + 8, (uint32_t)band->width);
        pgl_put_u32(f + 12, (uint32_t)band->height);
        f[16] = (uint8_t)codec;
        f[17] = key ? PGL_FRAME_KEY : 0;
        pgl_put_u16(f + 18, 0);
        pgl_put_u32(f + 20, (uint32_t)p);
        for (int r = 0; r < p; r++)
            pgl_put_u32(f + PGL_PROTO_FRAME_HEADER + (size_t)r * 4, (uint32_t)all[r]);
    }
    S->stats.gather_seconds = pgl_comm_time() - t1;
    return rank == 0 ? (long)(head + total) : 0;
fail:
    S->stats.gather_seconds = pgl_comm_time() - t1;
    S->prev_valid = 0;
    return -1;
}

/* Rank 0: hands the frame message to the ready viewers. */
static void deliver(pgl_stream_server *S, size_t len, int key, double now)
{
    int missed = 0;
    for (int i = S->nviewers - 1; i >= 0; i--) {
        pgl_stream_viewer *v = &S->viewers[i];
        if (v->out_sent < v->out_len || (v->need_key && !key)) {
            v->need_key = 1;
            missed = 1;
            v->frames_missed++;
            continue;
        }
        /* Straight from the frame message: only what the socket does not take now is
         * copied, to be written at the next frame ends. */
        ssize_t k = send(v->fd, S->msg, len, MSG_NOSIGNAL | MSG_DONTWAIT);
        if (k < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
            close_viewer(S, i, "gone");
            continue;
        }
        size_t taken = k > 0 ? (size_t)k : 0;
        if (taken > 0)
            v->last_progress = now;
        if (taken < len && queue_out(v, S->msg + taken, len - taken) != 0) {
            reject_viewer(S, i, "out of memory");
            continue;
        }
        v->need_key = 0;
        v->frames_sent++;
        S->stats.bytes_sent += len;
    }
    S->stats.frames_sent++;
    S->stats.key_frames += key != 0;
    S->stats.frames_dropped += missed;
    S->stats.last_frame_bytes = len;
}

void pgl_stream_frame_end(pgl_stream_server *S, const pgl_band *band, unsigned long frame)
{
    if (!S->decided)
        decide(S);
    const int root = pgl_comm_rank() == 0;
    S->stats.encode_seconds = S->stats.gather_seconds = 0;
    S->stats.send_seconds = S->stats.frame_seconds = 0;
    if (!S->active) {
        if (root && S->listen_fd >= 0)
            close_all(S);
        return;
    }
    const double now = pgl_comm_time();
    control c;
    memset(&c, 0, sizeof c);
    if (root) {
        if (S->listen_fd < 0 && !S->listen_failed) {
            S->listen_fd = open_listener(S, S->address);
            S->listen_failed = S->listen_fd < 0;
        }
        c.listening = S->listen_fd >= 0;
        service(S, now);
        S->stats.send_seconds = pgl_comm_time() - now;
        int connected = 0, ready = 0, want_key = !prev_matches(S, band);
        for (int i = 0; i < S->nviewers; i++) {
            const pgl_stream_viewer *v = &S->viewers[i];
            connected++;
            if (v->out_sent == v->out_len) {
                ready++;
                want_key |= v->need_key;
            }
        }
        c.action = !ready ? ACTION_NONE : want_key ? ACTION_KEY : ACTION_DELTA;
        if (connected && !ready) {
            S->stats.frames_dropped++;
            for (int i = 0; i < S->nviewers; i++)
                S->viewers[i].frames_missed++;
        }
        c.codec = S->codec;
        c.port = S->port;
        /* The counts as of this frame end's decision; the other ranks show them. */
        c.frames_sent = S->stats.frames_sent;
        c.frames_dropped = S->stats.frames_dropped;
        c.key_frames = S->stats.key_frames;
        c.bytes_sent = S->stats.bytes_sent;
        c.last_frame_bytes = S->stats.last_frame_bytes;
        c.viewers = (uint64_t)S->nviewers;
        c.connections = S->stats.connections;
        c.rejected = S->stats.rejected;
        while (c.nevents < EVENTS_PER_FRAME && S->q_count) {
            c.events[c.nevents++] = S->queue[S->q_head];
            S->q_head = (S->q_head + 1) % PGL_STREAM_ROOT_QUEUE;
            S->q_count--;
        }
    }
    pgl_comm_bcast(&c, sizeof c, 0);
    if (!c.listening) {
        /* Rank 0 could not listen on the address: every rank stops, alike. */
        S->active = 0;
        return;
    }
    S->port = c.port;
    for (int i = 0; i < c.nevents && i < EVENTS_PER_FRAME; i++) {
        const pgl_msg_event *e = &c.events[i];
        if (S->ev_count == PGL_STREAM_RANK_QUEUE)
            break;
        PGLevent *ev = &S->events[(S->ev_head + S->ev_count) % PGL_STREAM_RANK_QUEUE];
        ev->type = e->type;
        ev->action = e->action;
        ev->key = e->key;
        ev->mods = e->mods;
        ev->x = e->x;
        ev->y = e->y;
        ev->frame = frame;
        S->ev_count++;
        S->stats.events++;
    }
    if (c.action != ACTION_NONE) {
        long len = make_frame(S, band, frame, c.action == ACTION_KEY, c.codec);
        if (root && len > 0) {
            const double td = pgl_comm_time();
            deliver(S, (size_t)len, c.action == ACTION_KEY, td);
            S->stats.send_seconds += pgl_comm_time() - td;
        }
    }
    if (root) {
        S->stats.viewers = (unsigned long)S->nviewers;
    } else {
        S->stats.frames_sent = (unsigned long)c.frames_sent;
        S->stats.frames_dropped = (unsigned long)c.frames_dropped;
        S->stats.key_frames = (unsigned long)c.key_frames;
        S->stats.bytes_sent = c.bytes_sent;
        S->stats.last_frame_bytes = c.last_frame_bytes;
        S->stats.viewers = (unsigned long)c.viewers;
        S->stats.connections = (unsigned long)c.connections;
        S->stats.rejected = (unsigned long)c.rejected;
    }
    S->stats.frame_seconds = pgl_comm_time() - now;
}

int pgl_stream_port(const pgl_stream_server *S)
{
    return S->active ? S->port : 0;
}

void pgl_stream_stats(const pgl_stream_server *S, PGLstreamstats *stats)
{
    *stats = S->stats;
    stats->codec = codec_enum(S->codec);
}

/* The entry points: the stream is the process's (context/process.h). */

PGL_API int pglListen(const char *address)
{
    pgl_stream_server *S = &pgl_process_get()->stream;
    char host[256], port[8];
    if (address && *address &&
        parse_address(address, host, sizeof host, port, sizeof port) != 0)
        return -1;
    snprintf(S->address, sizeof S->address, "%s", address ? address : "");
    S->active = S->address[0] != 0;
    S->decided = 1;
    if (pgl_comm_rank() == 0 && S->listen_fd >= 0)
        close_all(S);
    S->listen_failed = 0;
    S->prev_valid = 0;
    return 0;
}

PGL_API void pglStreamCodec(GLenum codec)
{
    int id = codec == PGL_CODEC_ZLIB ? PGL_CODEC_ID_ZLIB
           : codec == PGL_CODEC_LZ4  ? PGL_CODEC_ID_LZ4
           : codec == PGL_CODEC_RLE  ? PGL_CODEC_ID_RLE : 0;
    if (id)
        pgl_process_get()->stream.codec = id;
}

PGL_API int pglStreamPort(void)
{
    return pgl_stream_port(&pgl_process_get()->stream);
}

PGL_API void pglGetStreamStats(PGLstreamstats *stats)
{
    if (stats)
        pgl_stream_stats(&pgl_process_get()->stream, stats);
}

PGL_API int pglPollEvent(PGLevent *event)
{
    pgl_stream_server *S = &pgl_process_get()->stream;
    if (!event || S->ev_count == 0)
        return 0;
    *event = S->events[S->ev_head];
    S->ev_head = (S->ev_head + 1) % PGL_STREAM_RANK_QUEUE;
    S->ev_count--;
    return 1;
}
