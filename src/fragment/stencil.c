/* Stencil parameters for the fragment stage (see stencil.h): GL tokens to the small
 * numbers the per-pixel code switches on. */
#include "fragment/stencil.h"

int pgl_stencil_op_of(GLenum op)
{
    switch (op) {
    case GL_KEEP: return PGL_STENCIL_KEEP;
    case GL_ZERO: return PGL_STENCIL_ZERO;
    case GL_REPLACE: return PGL_STENCIL_REPLACE;
    case GL_INCR: return PGL_STENCIL_INCR;
    case GL_DECR: return PGL_STENCIL_DECR;
    case GL_INVERT: return PGL_STENCIL_INVERT;
    default: return -1;
    }
}

static uint8_t op_or_keep(GLenum op)
{
    const int k = pgl_stencil_op_of(op);
    return (uint8_t)(k < 0 ? PGL_STENCIL_KEEP : k);
}

void pgl_frag_stencil_setup(pgl_frag_state *f, int enabled, int has_buffer, GLenum func,
                            GLint ref, GLuint value_mask, GLuint write_mask, GLenum fail,
                            GLenum zfail, GLenum zpass)
{
    f->stencil_test = enabled && has_buffer;
    /* Off, the other fields stay 0, so that changing them opens no segment. */
    f->stencil_func = f->stencil_ref = f->stencil_value_mask = f->stencil_write_mask = 0;
    f->stencil_op[0] = f->stencil_op[1] = f->stencil_op[2] = 0;
    if (!f->stencil_test)
        return;
    f->stencil_func = (uint8_t)(func >= GL_NEVER && func <= GL_ALWAYS ? func - GL_NEVER
                                                                      : PGL_DEPTH_ALWAYS);
    f->stencil_ref = (uint8_t)(ref < 0 ? 0 : (ref > 255 ? 255 : ref));
    f->stencil_value_mask = (uint8_t)(value_mask & 0xFFu);
    f->stencil_write_mask = (uint8_t)(write_mask & 0xFFu);
    f->stencil_op[PGL_STENCIL_FAIL] = op_or_keep(fail);
    f->stencil_op[PGL_STENCIL_ZFAIL] = op_or_keep(zfail);
    f->stencil_op[PGL_STENCIL_ZPASS] = op_or_keep(zpass);
}
