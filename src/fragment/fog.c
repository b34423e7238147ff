/* Fog parameters for the fragment stage (see fog.h). */
#include "fragment/fog.h"

void pgl_frag_fog_setup(pgl_frag_state *f, int enabled, GLenum mode, float density,
                        float start, float end, const float color[4])
{
    f->fog = PGL_FOG_OFF;
    f->fog_param[0] = f->fog_param[1] = 0.0f;
    for (int k = 0; k < 3; k++)
        f->fog_color[k] = color[k];
    if (!enabled)
        return;
    switch (mode) {
    case GL_LINEAR: {
        float p0 = end == start ? 1.0f : -1.0f / (end - start);
        f->fog = PGL_FOG_LINEAR;
        f->fog_param[0] = p0;
        f->fog_param[1] = end * -p0;
        break;
    }
    case GL_EXP:
        f->fog = PGL_FOG_EXP;
        f->fog_param[0] = (float)((double)density * 1.4426950408889634); /* 1 / ln 2 */
        break;
    default:
        f->fog = PGL_FOG_EXP2;
        f->fog_param[0] = (float)((double)density * 1.2011224087864498); /* 1 / sqrt(ln 2) */
        break;
    }
}
