/* The accumulation buffer (GL 1.1 section 4.2.4): glAccum's five operations and the
 * accumulation part of glClear, on this rank's rows.
 *
 * The buffer is a plane of the band like depth and stencil (pgl_band.accum): four signed
 * 16-bit values a pixel, red first, for the band's rows only; a value v stands for
 * v / 32767. That is Mesa 22's accumulation buffer (RGBA16_SNORM), and its arithmetic is
 * followed step by step, so that a sequence of operations gives Mesa's bytes (measured:
 * probe.accum):
 *   - a colour component is read as c * (1 / 255) and an operation's product is cut to
 *     16 bits by truncation towards zero, then wrapped modulo 2^16 (a C conversion from
 *     float to short on x86: to 32 bits, keep the low 16), so a sum above 1 wraps to a
 *     negative value rather than saturating: GL 1.1 leaves the result undefined there;
 *   - LOAD stores c * (value * 32767), ACCUM adds it, ADD adds value * 32767 cut to
 *     16 bits, MULT stores the stored value times value, each cut and wrapped;
 *   - RETURN writes v * (value / 32767), clamped to [0, 1] and rounded to 8 bits as a
 *     fragment's colour is, through the colour mask, to the draw buffer;
 *   - a clear stores ((int)(65535 c) - 1) / 2 for a clear value c in [-1, 1].
 * Every operation covers the scissor box when the scissor test is on (Mesa's reading;
 * GL 1.1 says so for RETURN and the clear), and reads the colour written so far, so it
 * is a frame-level event applied at its place in the order of the stream
 * (frame/segments.h), like a clear.
 *
 * Pure: a band, a rectangle and the operation; no context, no MPI. Workload: a few
 * operations a frame, each a pass over the rectangle's rows in this band. */
#ifndef PGL_FRAGMENT_ACCUM_H
#define PGL_FRAGMENT_ACCUM_H

#include <stdint.h>

#include "fragment/fragment.h"

enum { PGL_ACCUM_LOAD, PGL_ACCUM_ACCUM, PGL_ACCUM_MULT, PGL_ACCUM_ADD, PGL_ACCUM_RETURN };

/* One glAccum, as every owner applies it. Zeroed before it is filled (segments compare
 * as bytes). */
typedef struct pgl_frag_accum {
    int32_t x0, y0, x1, y1;     /* half-open window rectangle: scissor ∩ framebuffer */
    uint8_t op;                 /* PGL_ACCUM_* */
    uint8_t read_color;         /* LOAD, ACCUM: a read buffer exists (not GL_NONE) */
    uint8_t color_write[4];     /* RETURN: glColorMask, all 0 for draw buffer GL_NONE */
    float value;
} pgl_frag_accum;

/* PGL_ACCUM_* of a GL operation token, -1 for any other. */
int pgl_accum_op_of(unsigned op);

/* A clear value in [-1, 1] in buffer units, as Mesa converts it. */
int16_t pgl_accum_clear_value(float c);

/* Applies op to the part of its rectangle this band owns; nothing without a buffer. */
void pgl_frag_apply_accum(const pgl_band *band, const pgl_frag_accum *op);

/* Stores value[4] in every pixel of the part of [x0, x1) x [y0, y1) this band owns. */
void pgl_frag_clear_accum(const pgl_band *band, int32_t x0, int32_t y0, int32_t x1, int32_t y1,
                          const int16_t value[4]);

#endif
