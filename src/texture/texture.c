/* Reference counting of texel blocks and mipmap chains (texture/texture.h).
 *
 * One thread renders a context and records its calls, so the counts are plain
 * integers. A block or chain is freed with its last reference: the texture object's,
 * a display list's, or a recorded draw state's (dropped when its frame ends). */
#include "texture/texture.h"

#include <stdlib.h>

pgl_tex_texels *pgl_tex_texels_new(size_t bytes)
{
    pgl_tex_texels *t = malloc(sizeof *t + bytes);
    if (!t)
        return NULL;
    t->refs = 1;
    t->bytes = bytes;
    return t;
}

void pgl_tex_texels_ref(pgl_tex_texels *t)
{
    if (t)
        t->refs++;
}

void pgl_tex_texels_release(pgl_tex_texels *t)
{
    if (t && --t->refs == 0)
        free(t);
}

pgl_tex_levels *pgl_tex_levels_new(void)
{
    pgl_tex_levels *l = calloc(1, sizeof *l);
    if (l)
        l->refs = 1;
    return l;
}

void pgl_tex_levels_ref(pgl_tex_levels *l)
{
    if (l)
        l->refs++;
}

void pgl_tex_levels_release(pgl_tex_levels *l)
{
    if (!l || --l->refs != 0)
        return;
    for (int i = 0; i < PGL_MAX_TEXTURE_LEVELS; i++)
        pgl_tex_texels_release(l->level[i].texels);
    free(l);
}
