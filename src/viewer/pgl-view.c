/* pgl-view: the remote display of a PGL program (Crockett 1994, section 5).
 *
 *   pgl-view [-v] [--retry SECONDS] [--frames N] [--dump FILE.ppm] [--record FILE]
 *            [--stats] [--headless] [--key-after N:KEY] HOST:PORT
 *
 * Connects to a rendering job that listens (PGL_LISTEN, pglListen), shows each frame as
 * it arrives in a GLFW window that takes the stream's size, with the frame number and
 * the rate in the title, and sends mouse drags, the wheel and keys back to the job. The
 * stream is untrusted input: a malformed message closes the connection with a message
 * (exit status 1), never a crash. -v prints "frame N WxH hash H" on stdout for each
 * frame shown (H: 64-bit FNV-1a of its RGBA rows, bottom first, in hex, as spin --hashes
 * prints them, so that a test can check every frame, not only the last); --retry keeps trying to connect for that long (a job may still be starting).
 * For tests and benchmarks: --frames exits after N frames, --dump writes the last frame
 * shown as a PPM, --record appends every frame to FILE (per frame: "PGLR", u32 width,
 * u32 height, then RGBA rows bottom first), --stats prints frames, rate and bytes at
 * exit, --headless decodes without a window, --key-after sends a key press and release
 * (GLFW key code) once frame N is shown.
 * Exit status: 0 when the window is closed or the job ends the stream, 1 on a
 * connection or protocol error, 2 on bad arguments. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>

#include "stream/protocol.h"

/* Frames can be as large as the codecs allow, headers and a zlib/LZ4 margin included. */
#define MAX_FRAME_MESSAGE ((size_t)1 << 31)
#define OUT_MAX 65536

static struct {
    int fd;
    const char *address;
    pgl_msg_reader reader;
    pgl_view_image image;
    uint8_t out[OUT_MAX];
    size_t out_len;
    int buttons_down;
    double mx, my;
    int motion_pending;
    int verbose;
    unsigned long shown;
    unsigned long long bytes_in;
} V;

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int connect_to(const char *address, double retry)
{
    char host[256], port[16];
    const char *colon = strrchr(address, ':');
    if (!colon || colon == address || strlen(colon + 1) == 0 || strlen(colon + 1) >= sizeof port ||
        (size_t)(colon - address) >= sizeof host) {
        fprintf(stderr, "pgl-view: '%s' is not HOST:PORT\n", address);
        exit(2);
    }
    const char *h = address;
    size_t hl = (size_t)(colon - address);
    if (hl >= 2 && h[0] == '[' && h[hl - 1] == ']') {
        h++;
        hl -= 2;
    }
    memcpy(host, h, hl);
    host[hl] = 0;
    snprintf(port, sizeof port, "%s", colon + 1);
    const double give_up = now_seconds() + retry;
    for (;;) {
        struct addrinfo hints = {.ai_family = AF_UNSPEC, .ai_socktype = SOCK_STREAM}, *res;
        int rc = getaddrinfo(host, port, &hints, &res);
        if (rc != 0) {
            fprintf(stderr, "pgl-view: %s: %s\n", address, gai_strerror(rc));
            exit(1);
        }
        int fd = -1, err = 0;
        for (struct addrinfo *ai = res; ai && fd < 0; ai = ai->ai_next) {
            fd = socket(ai->ai_family, ai->ai_socktype, ai->ai_protocol);
            if (fd >= 0 && connect(fd, ai->ai_addr, ai->ai_addrlen) != 0) {
                err = errno;
                close(fd);
                fd = -1;
            }
        }
        freeaddrinfo(res);
        if (fd >= 0)
            return fd;
        if (now_seconds() >= give_up) {
            fprintf(stderr, "pgl-view: cannot connect to %s: %s\n", address, strerror(err));
            exit(1);
        }
        struct timespec ts = {0, 100 * 1000 * 1000};
        nanosleep(&ts, NULL);
    }
}

static void queue_message(uint16_t type, const uint8_t *payload, uint32_t n)
{
    /* Input beyond what the socket takes is dropped rather than queued without end. */
    if (V.out_len + PGL_PROTO_HEADER + n > OUT_MAX)
        return;
    pgl_msg_header(V.out + V.out_len, type, n);
    if (n)
        memcpy(V.out + V.out_len + PGL_PROTO_HEADER, payload, n);
    V.out_len += PGL_PROTO_HEADER + n;
}

static void flush_out(void)
{
    size_t sent = 0;
    while (sent < V.out_len) {
        ssize_t k = send(V.fd, V.out + sent, V.out_len - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
        if (k <= 0)
            break;
        sent += (size_t)k;
    }
    memmove(V.out, V.out + sent, V.out_len - sent);
    V.out_len -= sent;
}

/* Window coordinates (top-left origin) to image pixels (bottom-left, as glReadPixels). */
static void to_image(GLFWwindow *w, double x, double y, float *ix, float *iy)
{
    int ww, wh;
    glfwGetWindowSize(w, &ww, &wh);
    double sx = ww > 0 && V.image.width ? (double)V.image.width / ww : 1.0;
    double sy = wh > 0 && V.image.height ? (double)V.image.height / wh : 1.0;
    *ix = (float)(x * sx);
    *iy = (float)((wh - y) * sy);
}

static void send_event(int type, int action, int key, int mods, float x, float y)
{
    pgl_msg_event ev = {type, action, mods & 0x7, key, x, y};
    uint8_t p[PGL_PROTO_EVENT_BYTES];
    pgl_msg_put_event(p, &ev);
    queue_message(PGL_MSG_EVENT, p, sizeof p);
}

/* GLFW's own words for a failure: "no display" alone cannot tell a missing server from
 * one that refused us or a GL driver that would not load. */
static void on_glfw_error(int code, const char *description)
{
    fprintf(stderr, "pgl-view: GLFW error 0x%x: %s\n", (unsigned)code, description);
}

static void on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
{
    (void)w;
    (void)scancode;
    if (key == GLFW_KEY_UNKNOWN)
        return;
    send_event(PGL_WIRE_KEY, action == GLFW_PRESS ? 1 : action == GLFW_REPEAT ? 2 : 0, key,
               mods, 0, 0);
}

static void on_button(GLFWwindow *w, int button, int action, int mods)
{
    double x, y;
    float ix, iy;
    glfwGetCursorPos(w, &x, &y);
    to_image(w, x, y, &ix, &iy);
    if (button < 0 || button > 7)
        return;
    if (action == GLFW_PRESS)
        V.buttons_down |= 1 << button;
    else
        V.buttons_down &= ~(1 << button);
    /* GLFW numbers the middle button 2 and the right one 1, as pgl.h does. */
    send_event(PGL_WIRE_BUTTON, action == GLFW_PRESS, button, mods, ix, iy);
}

static void on_motion(GLFWwindow *w, double x, double y)
{
    (void)w;
    /* Only drags are sent, and only the latest position per loop turn: a viewer must not
     * flood the renderer with every pixel the cursor crosses. */
    if (!V.buttons_down)
        return;
    V.mx = x;
    V.my = y;
    V.motion_pending = 1;
}

static void on_scroll(GLFWwindow *w, double dx, double dy)
{
    (void)w;
    send_event(PGL_WIRE_SCROLL, 0, 0, 0, (float)dx, (float)dy);
}

/* The user resized the window: ask the job for frames of that size (a GLUT program
 * reshapes). The viewer's own resizing to the stream's size asks for nothing. */
static void on_window_size(GLFWwindow *w, int width, int height)
{
    (void)w;
    if (width < 1 || height < 1 || width > PGL_WIRE_MAX_SIZE || height > PGL_WIRE_MAX_SIZE ||
        (width == V.image.width && height == V.image.height))
        return;
    send_event(PGL_WIRE_RESIZE, 0, 0, 0, (float)width, (float)height);
}

static void draw(GLFWwindow *w)
{
    int fw, fh;
    glfwGetFramebufferSize(w, &fw, &fh);
    glViewport(0, 0, fw, fh);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    if (V.image.pixels && V.image.valid) {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, fw, 0, fh, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glRasterPos2i(0, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        /* The window has the stream's size; should a window manager impose another,
         * the picture is scaled to fit rather than cut. */
        glPixelZoom((float)fw / (float)V.image.width, (float)fh / (float)V.image.height);
        glDrawPixels(V.image.width, V.image.height, GL_RGBA, GL_UNSIGNED_BYTE, V.image.pixels);
    }
    glfwSwapBuffers(w);
}

static void on_refresh(GLFWwindow *w)
{
    draw(w);
}

/* Reads what the socket holds. 1 when a new frame was applied, 0 when none, -1 when the
 * stream ended (status in *status). */
static int read_stream(int *status)
{
    uint8_t buf[1 << 16];
    int fresh = 0;
    /* Bounded per loop turn, so the window stays responsive under a fast stream. */
    for (int turns = 0; turns < 1024; turns++) {
        ssize_t k = recv(V.fd, buf, sizeof buf, MSG_DONTWAIT);
        if (k > 0)
            V.bytes_in += (unsigned long long)k;
        if (k == 0) {
            if (V.reader.head_got > 0 &&
                !(V.reader.head_got == PGL_PROTO_HEADER && V.reader.got == V.reader.length)) {
                fprintf(stderr, "pgl-view: %s: the stream ended inside a message (truncated);"
                                " connection closed\n", V.address);
                *status = 1;
            } else {
                fprintf(stderr, "pgl-view: %s ended the stream\n", V.address);
                *status = 0;
            }
            return -1;
        }
        if (k < 0) {
            if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)
                break;
            fprintf(stderr, "pgl-view: %s: %s\n", V.address, strerror(errno));
            *status = 1;
            return -1;
        }
        size_t off = 0;
        while (off < (size_t)k) {
            size_t used;
            int rc = pgl_msg_reader_feed(&V.reader, buf + off, (size_t)k - off, &used);
            off += used;
            if (rc < 0) {
                fprintf(stderr, "pgl-view: %s: %s; connection closed\n", V.address,
                        V.reader.error);
                *status = 1;
                return -1;
            }
            if (rc == 0)
                continue;
            char err[200];
            switch (V.reader.type) {
            case PGL_MSG_HELLO:
                if (V.reader.length != 4 || pgl_get_u32(V.reader.payload) != PGL_ROLE_SERVER) {
                    fprintf(stderr, "pgl-view: %s: malformed HELLO; connection closed\n",
                            V.address);
                    *status = 1;
                    return -1;
                }
                break;
            case PGL_MSG_FRAME:
                if (pgl_view_apply_frame(&V.image, V.reader.payload, V.reader.length, err,
                                         sizeof err) != 0) {
                    fprintf(stderr, "pgl-view: %s: %s; connection closed\n", V.address, err);
                    *status = 1;
                    return -1;
                }
                fresh = 1;
                break;
            case PGL_MSG_BYE:
                fprintf(stderr, "pgl-view: %s closed the stream: %.*s\n", V.address,
                        (int)(V.reader.length < 200 ? V.reader.length : 200),
                        V.reader.length ? (const char *)V.reader.payload : "");
                /* Turned away (or the job ended) before a frame was shown: a failure. */
                *status = V.shown == 0 ? 1 : 0;
                return -1;
            }
        }
    }
    return fresh;
}

static void write_ppm(const char *path)
{
    FILE *f = fopen(path, "wb");
    if (!f || !V.image.valid) {
        fprintf(stderr, "pgl-view: cannot write %s\n", path);
        if (f)
            fclose(f);
        return;
    }
    fprintf(f, "P6\n%d %d\n255\n", V.image.width, V.image.height);
    /* PPM is top row first; the image is bottom row first. */
    for (int32_t y = V.image.height - 1; y >= 0; y--) {
        const uint8_t *row = V.image.pixels + (size_t)y * (size_t)V.image.width * 4;
        for (int32_t x = 0; x < V.image.width; x++)
            fwrite(row + (size_t)x * 4, 1, 3, f);
    }
    fclose(f);
}

static void record_frame(FILE *f)
{
    uint8_t head[12];
    memcpy(head, "PGLR", 4);
    pgl_put_u32(head + 4, (uint32_t)V.image.width);
    pgl_put_u32(head + 8, (uint32_t)V.image.height);
    fwrite(head, 1, sizeof head, f);
    fwrite(V.image.pixels, 4, (size_t)V.image.width * (size_t)V.image.height, f);
}

/* FNV-1a over the picture's bytes: cheap, and any wrong pixel changes it. */
static uint64_t image_hash(void)
{
    uint64_t h = 14695981039346656037ull;
    const size_t n = (size_t)V.image.width * (size_t)V.image.height * 4;
    for (size_t i = 0; i < n; i++)
        h = (h ^ V.image.pixels[i]) * 1099511628211ull;
    return h;
}

int main(int argc, char **argv)
{
    double retry = 0;
    long max_frames = 0, key_after = -1;
    int key_code = 0, headless = 0, stats = 0;
    const char *dump = NULL, *record = NULL;
    int i = 1;
    for (; i < argc - 1 && argv[i][0] == '-'; i++) {
        if (!strcmp(argv[i], "-v"))
            V.verbose = 1;
        else if (!strcmp(argv[i], "--headless"))
            headless = 1;
        else if (!strcmp(argv[i], "--stats"))
            stats = 1;
        else if (!strcmp(argv[i], "--retry") && i + 2 < argc)
            retry = atof(argv[++i]);
        else if (!strcmp(argv[i], "--frames") && i + 2 < argc)
            max_frames = atol(argv[++i]);
        else if (!strcmp(argv[i], "--dump") && i + 2 < argc)
            dump = argv[++i];
        else if (!strcmp(argv[i], "--record") && i + 2 < argc)
            record = argv[++i];
        else if (!strcmp(argv[i], "--key-after") && i + 2 < argc &&
                 sscanf(argv[i + 1], "%ld:%d", &key_after, &key_code) == 2)
            i++;
        else
            break;
    }
    if (i != argc - 1) {
        fprintf(stderr, "usage: pgl-view [-v] [--retry SECONDS] [--frames N] [--dump FILE.ppm]"
                        " [--record FILE] [--stats] [--headless] [--key-after N:KEY]"
                        " HOST:PORT\n");
        return 2;
    }
    FILE *rec = record ? fopen(record, "wb") : NULL;
    if (record && !rec) {
        fprintf(stderr, "pgl-view: cannot write %s\n", record);
        return 2;
    }
    V.address = argv[i];
    V.fd = connect_to(V.address, retry);
    int one = 1;
    setsockopt(V.fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    pgl_msg_reader_init(&V.reader, MAX_FRAME_MESSAGE,
                        1u << PGL_MSG_HELLO | 1u << PGL_MSG_FRAME | 1u << PGL_MSG_BYE);
    uint8_t hello[4];
    pgl_put_u32(hello, PGL_ROLE_VIEWER);
    queue_message(PGL_MSG_HELLO, hello, 4);
    flush_out();

    GLFWwindow *win = NULL;
    char title[512];
    if (!headless) {
        glfwSetErrorCallback(on_glfw_error);
        if (!glfwInit()) {
            fprintf(stderr, "pgl-view: no display (GLFW could not start)\n");
            return 1;
        }
        glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
        snprintf(title, sizeof title, "pgl-view %s (waiting)", V.address);
        win = glfwCreateWindow(320, 240, title, NULL, NULL);
        if (!win) {
            fprintf(stderr, "pgl-view: cannot open a window\n");
            glfwTerminate();
            return 1;
        }
        glfwMakeContextCurrent(win);
        glfwSwapInterval(0);
        glfwSetKeyCallback(win, on_key);
        glfwSetMouseButtonCallback(win, on_button);
        glfwSetCursorPosCallback(win, on_motion);
        glfwSetScrollCallback(win, on_scroll);
        glfwSetWindowSizeCallback(win, on_window_size);
        glfwSetWindowRefreshCallback(win, on_refresh);
        glDisable(GL_DITHER);
    }

    int status = 0, win_w = 320, win_h = 240, closed = 0;
    const double start = now_seconds();
    double rate_t0 = start, rate = 0, first_frame = 0;
    unsigned long rate_n = 0;
    while (!(win && glfwWindowShouldClose(win))) {
        if (win) {
            glfwWaitEventsTimeout(0.002);
        } else {
            /* Headless: wait on the socket itself. */
            fd_set rd;
            FD_ZERO(&rd);
            FD_SET(V.fd, &rd);
            struct timeval tv = {0, 20000};
            select(V.fd + 1, &rd, NULL, NULL, &tv);
        }
        if (V.motion_pending && win) {
            float ix, iy;
            to_image(win, V.mx, V.my, &ix, &iy);
            send_event(PGL_WIRE_MOTION, 0, 0, 0, ix, iy);
            V.motion_pending = 0;
        }
        flush_out();
        int rc = read_stream(&status);
        if (rc < 0) {
            closed = 1;
            break;
        }
        if (rc == 0)
            continue;
        if (win && (V.image.width != win_w || V.image.height != win_h)) {
            win_w = V.image.width;
            win_h = V.image.height;
            glfwSetWindowSize(win, win_w, win_h);
        }
        if (win)
            draw(win);
        if (rec)
            record_frame(rec);
        V.shown++;
        rate_n++;
        double t = now_seconds();
        if (V.shown == 1)
            first_frame = t;
        if (t - rate_t0 >= 0.5 || V.shown == 1) {
            rate = t > rate_t0 ? rate_n / (t - rate_t0) : 0;
            rate_t0 = t;
            rate_n = 0;
        }
        if (win) {
            snprintf(title, sizeof title, "pgl-view %s frame %llu %.1f fps %dx%d", V.address,
                     (unsigned long long)V.image.frame, rate, V.image.width, V.image.height);
            glfwSetWindowTitle(win, title);
        }
        if (V.verbose) {
            printf("frame %llu %dx%d hash %016llx\n", (unsigned long long)V.image.frame,
                   V.image.width, V.image.height, (unsigned long long)image_hash());
            fflush(stdout);
        }
        if (key_after >= 0 && V.shown == (unsigned long)key_after) {
            send_event(PGL_WIRE_KEY, 1, key_code, 0, 0, 0);
            send_event(PGL_WIRE_KEY, 0, key_code, 0, 0, 0);
            flush_out();
        }
        if (max_frames > 0 && V.shown >= (unsigned long)max_frames)
            break;
    }
    if (!closed) {
        /* Tell the job this viewer is leaving, rather than let it find the socket gone. */
        queue_message(PGL_MSG_BYE, NULL, 0);
        flush_out();
    }
    if (dump)
        write_ppm(dump);
    if (rec)
        fclose(rec);
    if (stats) {
        double t = now_seconds() - first_frame;
        /* The rate counts from the first frame on, so connecting costs nothing. */
        printf("frames=%lu seconds=%.3f fps=%.2f bytes=%llu bytes_per_frame=%.0f\n", V.shown,
               t, V.shown > 1 && t > 0 ? (V.shown - 1) / t : 0.0, V.bytes_in,
               V.shown ? (double)V.bytes_in / V.shown : 0.0);
    }
    close(V.fd);
    if (win) {
        glfwDestroyWindow(win);
        glfwTerminate();
    }
    pgl_msg_reader_free(&V.reader);
    pgl_view_image_free(&V.image);
    return status;
}
