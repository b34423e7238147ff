/* Fog (GL 1.1 section 3.9), per fragment: the fragment's colour is blended towards the
 * fog colour by a factor f computed from its fog coordinate c, the eye-space distance
 * |z_eye| interpolated across the primitive (perspective-correct, like colour):
 *
 *   GL_LINEAR  f = (end - c) / (end - start)
 *   GL_EXP     f = e^(-density c)
 *   GL_EXP2    f = e^(-(density c)^2)
 *
 * clamped to [0, 1]; C = f C_fragment + (1 - f) C_fog for red, green and blue, alpha
 * unchanged. PGL evaluates these as Mesa's fragment code does (measured against its
 * images: Mesa computes f per fragment, not per vertex), with its folded constants:
 * linear f = c * p0 + p1 with p0 = -1 / (end - start) (1 when end = start) and
 * p1 = -end p0, exp f = 2^(-c p), exp2 f = 2^(-(c p)^2) with p = density / ln 2 and
 * density / sqrt(ln 2). Pure, like the rest of the fragment stage. */
#ifndef PGL_FRAGMENT_FOG_H
#define PGL_FRAGMENT_FOG_H

#include <GL/gl.h>
#include <math.h>

#include "fragment/fragment.h"

enum { PGL_FOG_OFF, PGL_FOG_LINEAR, PGL_FOG_EXP, PGL_FOG_EXP2 };

/* Fills f's fog fields: enabled (GL_FOG), mode (GL_LINEAR, GL_EXP, GL_EXP2) and the
 * parameters of glFog; color is the clamped fog colour. */
void pgl_frag_fog_setup(pgl_frag_state *f, int enabled, GLenum mode, float density,
                        float start, float end, const float color[4]);

/* The fog coordinate at pixel i of a span with PGL_SPAN_FOG. */
static inline float pgl_frag_fog_coord(const pgl_span *s, int32_t i)
{
    float c = s->f + (float)i * s->df;
    if (s->flags & PGL_SPAN_PERSPECTIVE)
        c *= 1.0f / (s->q + (float)i * s->dq);
    return c;
}

/* Blends rgba (red, green, blue) towards the fog colour for fog coordinate c. */
static inline void pgl_frag_fog(const pgl_frag_state *st, float c, float rgba[4])
{
    float f;
    switch (st->fog) {
    case PGL_FOG_LINEAR: f = fmaf(c, st->fog_param[0], st->fog_param[1]); break;
    case PGL_FOG_EXP: f = exp2f(-(c * st->fog_param[0])); break;
    default: {
        float t = c * st->fog_param[0];
        f = exp2f(-(t * t));
        break;
    }
    }
    f = f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f; /* also NaN to 0 */
    for (int k = 0; k < 3; k++)
        rgba[k] = fmaf(f, rgba[k] - st->fog_color[k], st->fog_color[k]);
}

#endif
