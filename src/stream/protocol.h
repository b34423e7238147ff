/* The image stream's wire protocol, shared by the rendering side (stream/server.c) and
 * the viewer (viewer/pgl-view.c). Pure: byte buffers in, checked structures out.
 *
 * Every message is a 12-byte header and a payload, little-endian:
 *     "PGLS"  u16 version  u16 type  u32 payload length
 * Types:
 *   HELLO (both ways, first message): u32 role (1 server, 2 viewer).
 *   FRAME (to the viewer): u64 frame number, u32 width, u32 height, u8 codec
 *     (codec/codec.h), u8 flags (bit 0: key frame), u16 0, u32 segments; then one u32
 *     length per segment; then the segments, one per rendering rank, in rank order.
 *     A key frame starts from a black, transparent image; any other frame is applied to
 *     the viewer's previous one and must have its size.
 *   EVENT (to the renderer): u8 type, u8 action, u16 modifiers, i32 key or button,
 *     f32 x, f32 y (see PGLevent in GL/pgl.h).
 *   BYE (either way): an optional reason, text.
 * A reader accepts only its own version, known types and bounded lengths; everything
 * else is an error that ends the connection. */
#ifndef PGL_STREAM_PROTOCOL_H
#define PGL_STREAM_PROTOCOL_H

#include <stddef.h>
#include <stdint.h>

#include "codec/codec.h"

#define PGL_PROTO_VERSION 1
#define PGL_PROTO_HEADER 12
#define PGL_PROTO_FRAME_HEADER 24
#define PGL_PROTO_EVENT_BYTES 16
/* At most this many segments in a frame: the rank count of a rendering job. */
#define PGL_PROTO_MAX_SEGMENTS 65536

enum {
    PGL_MSG_HELLO = 1,
    PGL_MSG_FRAME = 2,
    PGL_MSG_EVENT = 3,
    PGL_MSG_BYE = 4,
};
enum { PGL_ROLE_SERVER = 1, PGL_ROLE_VIEWER = 2 };
/* Event types and actions on the wire; GL/pgl.h's PGL_EVENT_* and PGL_MOD_* have the
 * same values (the viewer does not include GL/pgl.h: it draws with the system's GL). */
enum { PGL_WIRE_KEY = 1, PGL_WIRE_BUTTON = 2, PGL_WIRE_MOTION = 3, PGL_WIRE_SCROLL = 4 };
/* The viewer's window was resized by its user: x, y are the new width and height in
 * pixels, whole numbers from 1 to PGL_WIRE_MAX_SIZE, action 0 (GLUT's reshape). */
enum { PGL_WIRE_RESIZE = 5 };
#define PGL_WIRE_MAX_SIZE 16384
#define PGL_FRAME_KEY 1u

/* Writes a message header at out (PGL_PROTO_HEADER bytes). */
void pgl_msg_header(uint8_t *out, uint16_t type, uint32_t length);

/* Little-endian helpers. */
void pgl_put_u16(uint8_t *p, uint16_t v);
void pgl_put_u32(uint8_t *p, uint32_t v);
void pgl_put_u64(uint8_t *p, uint64_t v);
uint16_t pgl_get_u16(const uint8_t *p);
uint32_t pgl_get_u32(const uint8_t *p);
uint64_t pgl_get_u64(const uint8_t *p);

/* An incremental message reader: bytes go in as they come off a socket, whole messages
 * come out. The payload buffer grows only as bytes actually arrive, so a length claimed
 * in a header costs no memory before it is sent. */
typedef struct pgl_msg_reader {
    uint8_t head[PGL_PROTO_HEADER];
    size_t head_got;
    uint16_t type;
    uint32_t length;
    uint8_t *payload;
    size_t cap, got;
    size_t max_length;      /* longest payload accepted */
    uint32_t accept_types;  /* bit t set: type t accepted */
    char error[160];
} pgl_msg_reader;

void pgl_msg_reader_init(pgl_msg_reader *r, size_t max_length, uint32_t accept_types);
void pgl_msg_reader_free(pgl_msg_reader *r);

/* Consumes bytes from in[0..n). Returns 1 when a whole message is ready (r->type,
 * r->payload, r->length; *used says how much of in was taken), 0 when all of in was
 * taken and more is needed, -1 on a malformed header or out of memory (r->error says
 * which). After a 1, call again with the rest of the input: the next call starts a new
 * message. */
int pgl_msg_reader_feed(pgl_msg_reader *r, const uint8_t *in, size_t n, size_t *used);

/* A FRAME payload, checked: segment lengths add up to the payload, sizes within the
 * codecs' limits, a known codec. */
typedef struct pgl_frame_info {
    uint64_t frame;
    int32_t width, height;
    int codec;
    int key;
    uint32_t segments;
    const uint8_t *lengths;  /* u32 per segment */
    const uint8_t *data;     /* the segments, back to back */
} pgl_frame_info;
int pgl_msg_parse_frame(const uint8_t *p, size_t n, pgl_frame_info *f, char *err, size_t errlen);

/* An EVENT payload. */
typedef struct pgl_msg_event {
    int type, action, mods, key;
    float x, y;
} pgl_msg_event;
void pgl_msg_put_event(uint8_t *out, const pgl_msg_event *ev);
int pgl_msg_parse_event(const uint8_t *p, size_t n, pgl_msg_event *ev, char *err, size_t errlen);

/* The viewer's picture: FRAME payloads applied one after the other. */
typedef struct pgl_view_image {
    uint8_t *pixels;         /* width x height RGBA8, row 0 at the bottom */
    int32_t width, height;
    int valid;               /* holds a whole frame: a delta frame may follow */
    uint64_t frame;
    pgl_codec_scratch scratch;
} pgl_view_image;
/* Applies a FRAME payload. Returns 0, or -1 with err set when the frame is malformed
 * (the picture is then invalid until the next key frame). */
int pgl_view_apply_frame(pgl_view_image *img, const uint8_t *p, size_t n, char *err,
                         size_t errlen);
void pgl_view_image_free(pgl_view_image *img);

#endif
