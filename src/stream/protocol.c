/* The stream's wire protocol (stream/protocol.h): headers, the incremental reader, and
 * the checked parsing of frames and events. Everything here assumes hostile input. */
#include "stream/protocol.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void pgl_put_u16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
}

void pgl_put_u32(uint8_t *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (uint8_t)(v >> (8 * i));
}

void pgl_put_u64(uint8_t *p, uint64_t v)
{
    for (int i = 0; i < 8; i++)
        p[i] = (uint8_t)(v >> (8 * i));
}

uint16_t pgl_get_u16(const uint8_t *p)
{
    return (uint16_t)(p[0] | p[1] << 8);
}

uint32_t pgl_get_u32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

uint64_t pgl_get_u64(const uint8_t *p)
{
    return (uint64_t)pgl_get_u32(p) | (uint64_t)pgl_get_u32(p + 4) << 32;
}

void pgl_msg_header(uint8_t *out, uint16_t type, uint32_t length)
{
    memcpy(out, "PGLS", 4);
    pgl_put_u16(out + 4, PGL_PROTO_VERSION);
    pgl_put_u16(out + 6, type);
    pgl_put_u32(out + 8, length);
}

static void say(char *err, size_t errlen, const char *fmt, ...)
{
    if (!err || !errlen)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

void pgl_msg_reader_init(pgl_msg_reader *r, size_t max_length, uint32_t accept_types)
{
    memset(r, 0, sizeof *r);
    r->max_length = max_length;
    r->accept_types = accept_types;
}

void pgl_msg_reader_free(pgl_msg_reader *r)
{
    free(r->payload);
    r->payload = NULL;
    r->cap = r->got = 0;
}

static int check_header(pgl_msg_reader *r)
{
    const uint8_t *h = r->head;
    if (memcmp(h, "PGLS", 4) != 0) {
        say(r->error, sizeof r->error, "not a PGL stream (bad magic %02x %02x %02x %02x)",
            h[0], h[1], h[2], h[3]);
        return -1;
    }
    uint16_t version = pgl_get_u16(h + 4);
    if (version != PGL_PROTO_VERSION) {
        say(r->error, sizeof r->error, "protocol version %u, expected %u", version,
            PGL_PROTO_VERSION);
        return -1;
    }
    r->type = pgl_get_u16(h + 6);
    r->length = pgl_get_u32(h + 8);
    if (r->type >= 32 || !(r->accept_types & (1u << r->type))) {
        say(r->error, sizeof r->error, "unexpected message type %u", r->type);
        return -1;
    }
    if (r->length > r->max_length) {
        say(r->error, sizeof r->error, "message of %u bytes, more than the %zu accepted",
            r->length, r->max_length);
        return -1;
    }
    return 0;
}

int pgl_msg_reader_feed(pgl_msg_reader *r, const uint8_t *in, size_t n, size_t *used)
{
    size_t i = 0;
    /* A message was handed out by the last call: this one starts the next. */
    if (r->head_got == PGL_PROTO_HEADER && r->got == r->length) {
        r->head_got = 0;
        r->got = 0;
    }
    while (r->head_got < PGL_PROTO_HEADER && i < n)
        r->head[r->head_got++] = in[i++];
    if (r->head_got < PGL_PROTO_HEADER) {
        *used = i;
        return 0;
    }
    if (r->got == 0 && check_header(r) != 0) {
        *used = i;
        return -1;
    }
    size_t want = r->length - r->got, take = n - i < want ? n - i : want;
    if (r->got + take > r->cap) {
        /* Grow by doubling, but never past the message's length. */
        size_t cap = r->cap ? r->cap : 256;
        while (cap < r->got + take)
            cap *= 2;
        if (cap > r->length)
            cap = r->length;
        uint8_t *p = realloc(r->payload, cap);
        if (!p) {
            say(r->error, sizeof r->error, "out of memory for a %u-byte message", r->length);
            *used = i;
            return -1;
        }
        r->payload = p;
        r->cap = cap;
    }
    if (take)
        memcpy(r->payload + r->got, in + i, take);
    r->got += take;
    i += take;
    *used = i;
    return r->got == r->length ? 1 : 0;
}

int pgl_msg_parse_frame(const uint8_t *p, size_t n, pgl_frame_info *f, char *err, size_t errlen)
{
    if (n < PGL_PROTO_FRAME_HEADER) {
        say(err, errlen, "frame message of %zu bytes, shorter than its header", n);
        return -1;
    }
    memset(f, 0, sizeof *f);
    f->frame = pgl_get_u64(p);
    uint32_t w = pgl_get_u32(p + 8), h = pgl_get_u32(p + 12);
    f->codec = p[16];
    f->key = (p[17] & PGL_FRAME_KEY) != 0;
    f->segments = pgl_get_u32(p + 20);
    if (w == 0 || h == 0 || w > PGL_CODEC_MAX_SIDE || h > PGL_CODEC_MAX_SIDE) {
        say(err, errlen, "frame of %ux%u pixels, outside 1..%d", w, h, PGL_CODEC_MAX_SIDE);
        return -1;
    }
    if ((p[17] & ~PGL_FRAME_KEY) || pgl_get_u16(p + 18)) {
        say(err, errlen, "frame header with unknown flags");
        return -1;
    }
    if (!pgl_codec_supported(f->codec)) {
        say(err, errlen, "frame in unknown codec %d", f->codec);
        return -1;
    }
    if (f->segments == 0 || f->segments > PGL_PROTO_MAX_SEGMENTS ||
        (n - PGL_PROTO_FRAME_HEADER) / 4 < f->segments) {
        say(err, errlen, "frame with %u segments in %zu bytes", f->segments, n);
        return -1;
    }
    f->width = (int32_t)w;
    f->height = (int32_t)h;
    f->lengths = p + PGL_PROTO_FRAME_HEADER;
    f->data = f->lengths + (size_t)f->segments * 4;
    size_t total = 0, room = n - PGL_PROTO_FRAME_HEADER - (size_t)f->segments * 4;
    for (uint32_t s = 0; s < f->segments; s++) {
        size_t len = pgl_get_u32(f->lengths + (size_t)s * 4);
        if (len > room - total) {
            say(err, errlen, "segment %u of %zu bytes runs past the frame message", s, len);
            return -1;
        }
        total += len;
    }
    if (total != room) {
        say(err, errlen, "frame message has %zu bytes after its segments", room - total);
        return -1;
    }
    return 0;
}

void pgl_msg_put_event(uint8_t *out, const pgl_msg_event *ev)
{
    out[0] = (uint8_t)ev->type;
    out[1] = (uint8_t)ev->action;
    pgl_put_u16(out + 2, (uint16_t)ev->mods);
    pgl_put_u32(out + 4, (uint32_t)ev->key);
    uint32_t x, y;
    memcpy(&x, &ev->x, 4);
    memcpy(&y, &ev->y, 4);
    pgl_put_u32(out + 8, x);
    pgl_put_u32(out + 12, y);
}

int pgl_msg_parse_event(const uint8_t *p, size_t n, pgl_msg_event *ev, char *err, size_t errlen)
{
    if (n != PGL_PROTO_EVENT_BYTES) {
        say(err, errlen, "event message of %zu bytes, expected %d", n, PGL_PROTO_EVENT_BYTES);
        return -1;
    }
    /* Types 1..5 are PGL_EVENT_KEY .. PGL_EVENT_RESIZE; actions 0..2 release, press,
     * repeat (GL/pgl.h). */
    if (p[0] < 1 || p[0] > PGL_WIRE_RESIZE || p[1] > 2) {
        say(err, errlen, "event of unknown type %u or action %u", p[0], p[1]);
        return -1;
    }
    ev->type = p[0];
    ev->action = p[1];
    ev->mods = pgl_get_u16(p + 2);
    ev->key = (int32_t)pgl_get_u32(p + 4);
    uint32_t x = pgl_get_u32(p + 8), y = pgl_get_u32(p + 12);
    memcpy(&ev->x, &x, 4);
    memcpy(&ev->y, &y, 4);
    /* NaN and infinities would reach application code as coordinates. */
    if (!(ev->x == ev->x && ev->y == ev->y) || ev->x > 1e9f || ev->x < -1e9f ||
        ev->y > 1e9f || ev->y < -1e9f) {
        say(err, errlen, "event with coordinates out of range");
        return -1;
    }
    /* A resize names a size a window can have. */
    if (ev->type == PGL_WIRE_RESIZE &&
        (ev->action != 0 || ev->x < 1.0f || ev->y < 1.0f || ev->x > PGL_WIRE_MAX_SIZE ||
         ev->y > PGL_WIRE_MAX_SIZE || ev->x != (float)(int)ev->x || ev->y != (float)(int)ev->y)) {
        say(err, errlen, "resize event of %g x %g (whole pixels, 1 to %d, action 0)",
            (double)ev->x, (double)ev->y, PGL_WIRE_MAX_SIZE);
        return -1;
    }
    return 0;
}

int pgl_view_apply_frame(pgl_view_image *img, const uint8_t *p, size_t n, char *err,
                         size_t errlen)
{
    pgl_frame_info f;
    if (pgl_msg_parse_frame(p, n, &f, err, errlen) != 0)
        return -1;
    if (f.key) {
        size_t bytes = (size_t)f.width * (size_t)f.height * 4;
        if (img->width != f.width || img->height != f.height || !img->pixels) {
            uint8_t *px = realloc(img->pixels, bytes);
            if (!px) {
                say(err, errlen, "out of memory for a %dx%d frame", f.width, f.height);
                img->valid = 0;
                return -1;
            }
            img->pixels = px;
            img->width = f.width;
            img->height = f.height;
        }
        memset(img->pixels, 0, bytes);
    } else if (!img->valid || img->width != f.width || img->height != f.height) {
        say(err, errlen, "difference frame %llu of %dx%d without its previous frame",
            (unsigned long long)f.frame, f.width, f.height);
        img->valid = 0;
        return -1;
    }
    const uint8_t *d = f.data;
    for (uint32_t s = 0; s < f.segments; s++) {
        size_t len = pgl_get_u32(f.lengths + (size_t)s * 4);
        if (pgl_segment_decode(d, len, f.codec, img->pixels, f.width, f.height, f.key,
                               &img->scratch) < 0) {
            say(err, errlen, "frame %llu: segment %u is malformed",
                (unsigned long long)f.frame, s);
            img->valid = 0;
            return -1;
        }
        d += len;
    }
    img->valid = 1;
    img->frame = f.frame;
    return 0;
}

void pgl_view_image_free(pgl_view_image *img)
{
    free(img->pixels);
    pgl_codec_scratch_free(&img->scratch);
    memset(img, 0, sizeof *img);
}
