/* The stencil test and its operations (GL 1.1 section 4.1.4), per fragment, on an 8-bit
 * stencil buffer.
 *
 * The test compares the reference value with the stored value, both ANDed with the
 * value mask: GL_LESS passes when (ref & mask) < (stored & mask), and so on for the
 * eight functions (numbered as the depth functions, fragment.h). A fragment that fails
 * it takes the fail operation and is discarded; one that passes goes on to the depth
 * test, which picks zfail or zpass (zpass too when there is no depth test). An
 * operation's result is written through the write mask. INCR and DECR saturate at 255
 * and 0, INVERT flips every bit. The reference value is clamped to [0, 255] before it is
 * stored here, and only the low 8 bits of the masks count: the buffer has 8 bits.
 *
 * Pure and inline: the general fragment loops call these per pixel while the stencil
 * test is on; the fast loops are never taken then (fragment.c). */
#ifndef PGL_FRAGMENT_STENCIL_H
#define PGL_FRAGMENT_STENCIL_H

#include <GL/gl.h>
#include <stdint.h>

#include "fragment/fragment.h"

/* Operations, in the order of PGL_STENCIL_OUTCOME_* slots of pgl_frag_state. */
enum { PGL_STENCIL_KEEP, PGL_STENCIL_ZERO, PGL_STENCIL_REPLACE, PGL_STENCIL_INCR,
       PGL_STENCIL_DECR, PGL_STENCIL_INVERT };

/* Which operation an outcome takes: stencil_op[PGL_STENCIL_FAIL] ... */
enum { PGL_STENCIL_FAIL, PGL_STENCIL_ZFAIL, PGL_STENCIL_ZPASS };

/* Fills f's stencil fields from the GL state; has_buffer: the band has a stencil plane
 * (the test is off without one, GL 1.1 section 4.1.4). */
void pgl_frag_stencil_setup(pgl_frag_state *f, int enabled, int has_buffer, GLenum func,
                            GLint ref, GLuint value_mask, GLuint write_mask, GLenum fail,
                            GLenum zfail, GLenum zpass);

/* PGL_STENCIL_* of a GL operation token, -1 for any other. */
int pgl_stencil_op_of(GLenum op);

static inline int pgl_stencil_passes(const pgl_frag_state *st, uint8_t stored)
{
    const unsigned ref = st->stencil_ref & st->stencil_value_mask;
    const unsigned have = stored & st->stencil_value_mask;
    switch (st->stencil_func) {
    case PGL_DEPTH_NEVER: return 0;
    case PGL_DEPTH_LESS: return ref < have;
    case PGL_DEPTH_EQUAL: return ref == have;
    case PGL_DEPTH_LEQUAL: return ref <= have;
    case PGL_DEPTH_GREATER: return ref > have;
    case PGL_DEPTH_NOTEQUAL: return ref != have;
    case PGL_DEPTH_GEQUAL: return ref >= have;
    default: return 1;
    }
}

/* The stored value after outcome's operation, through the write mask. */
static inline uint8_t pgl_stencil_update(const pgl_frag_state *st, int outcome, uint8_t stored)
{
    unsigned v;
    switch (st->stencil_op[outcome]) {
    case PGL_STENCIL_KEEP: return stored;
    case PGL_STENCIL_ZERO: v = 0; break;
    case PGL_STENCIL_REPLACE: v = st->stencil_ref; break;
    case PGL_STENCIL_INCR: v = stored < 255 ? stored + 1u : 255u; break;
    case PGL_STENCIL_DECR: v = stored > 0 ? stored - 1u : 0u; break;
    default: v = (unsigned)~stored & 0xFFu; break;
    }
    const unsigned mask = st->stencil_write_mask;
    return (uint8_t)((stored & ~mask) | (v & mask));
}

#endif
