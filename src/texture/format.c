/* The internal-format table (see format.h).
 *
 * Measured from Mesa 22's llvmpipe (glGetTexLevelParameteriv GL_TEXTURE_*_SIZE after
 * glTexImage2D of each format, and glGetTexImage of ramps through every format):
 *   - the unsized formats, 1 ... 4 and every 8-bit sized one are stored with 8 bits a
 *     component, and so are GL_ALPHA4, GL_LUMINANCE4, GL_INTENSITY4 and
 *     GL_LUMINANCE6_ALPHA2, which Mesa widens to 8 bits (it reports 8);
 *   - GL_LUMINANCE4_ALPHA4, GL_R3_G3_B2, GL_RGB4, GL_RGBA2, GL_RGBA4 (GL_RGBA2 gets
 *     4444), GL_RGB5, GL_RGB5_A1, GL_RGB10 and GL_RGB10_A2 get packed formats of those
 *     sizes;
 *   - every 12- and 16-bit format is stored in 16 bits.
 * PGL keeps 8 bits of every component, so where Mesa stores more (10, 12 and 16 bits)
 * the sizes are reported as 8 (docs/differences.md); the texels still go through
 * Mesa's 10- or 16-bit quantization, so that they read back as 8-bit values equal to
 * Mesa's.
 *
 * Workload: one lookup per glTexImage; a linear search of 42 entries. */
#include "texture/format.h"

/* layout: 0 array, 1 packed small, 2 packed 10-10-10-2 (pgl_tex_layout). */
typedef struct format_entry {
    GLenum internal;
    pgl_tex_base base;
    uint8_t color_bits, blue_bits, alpha_bits; /* Mesa's storage */
    uint8_t layout;                             /* pgl_tex_layout */
} format_entry;

static const format_entry formats[] = {
    {1, PGL_TEX_LUMINANCE, 8, 8, 0, 0},
    {2, PGL_TEX_LUMINANCE_ALPHA, 8, 8, 8, 0},
    {3, PGL_TEX_RGB, 8, 8, 0, 0},
    {4, PGL_TEX_RGBA, 8, 8, 8, 0},
    {GL_ALPHA, PGL_TEX_ALPHA, 0, 0, 8, 0},
    {GL_ALPHA4, PGL_TEX_ALPHA, 0, 0, 8, 0},
    {GL_ALPHA8, PGL_TEX_ALPHA, 0, 0, 8, 0},
    {GL_ALPHA12, PGL_TEX_ALPHA, 0, 0, 16, 0},
    {GL_ALPHA16, PGL_TEX_ALPHA, 0, 0, 16, 0},
    {GL_LUMINANCE, PGL_TEX_LUMINANCE, 8, 8, 0, 0},
    {GL_LUMINANCE4, PGL_TEX_LUMINANCE, 8, 8, 0, 0},
    {GL_LUMINANCE8, PGL_TEX_LUMINANCE, 8, 8, 0, 0},
    {GL_LUMINANCE12, PGL_TEX_LUMINANCE, 16, 16, 0, 0},
    {GL_LUMINANCE16, PGL_TEX_LUMINANCE, 16, 16, 0, 0},
    {GL_LUMINANCE_ALPHA, PGL_TEX_LUMINANCE_ALPHA, 8, 8, 8, 0},
    {GL_LUMINANCE4_ALPHA4, PGL_TEX_LUMINANCE_ALPHA, 4, 4, 4, 1},
    {GL_LUMINANCE6_ALPHA2, PGL_TEX_LUMINANCE_ALPHA, 8, 8, 8, 0},
    {GL_LUMINANCE8_ALPHA8, PGL_TEX_LUMINANCE_ALPHA, 8, 8, 8, 0},
    {GL_LUMINANCE12_ALPHA4, PGL_TEX_LUMINANCE_ALPHA, 16, 16, 16, 0},
    {GL_LUMINANCE12_ALPHA12, PGL_TEX_LUMINANCE_ALPHA, 16, 16, 16, 0},
    {GL_LUMINANCE16_ALPHA16, PGL_TEX_LUMINANCE_ALPHA, 16, 16, 16, 0},
    {GL_INTENSITY, PGL_TEX_INTENSITY, 8, 8, 0, 0},
    {GL_INTENSITY4, PGL_TEX_INTENSITY, 8, 8, 0, 0},
    {GL_INTENSITY8, PGL_TEX_INTENSITY, 8, 8, 0, 0},
    {GL_INTENSITY12, PGL_TEX_INTENSITY, 16, 16, 0, 0},
    {GL_INTENSITY16, PGL_TEX_INTENSITY, 16, 16, 0, 0},
    {GL_RGB, PGL_TEX_RGB, 8, 8, 0, 0},
    {GL_R3_G3_B2, PGL_TEX_RGB, 3, 2, 0, 1},
    {GL_RGB4, PGL_TEX_RGB, 4, 4, 0, 1},
    {GL_RGB5, PGL_TEX_RGB, 5, 5, 0, 1},
    {GL_RGB8, PGL_TEX_RGB, 8, 8, 0, 0},
    {GL_RGB10, PGL_TEX_RGB, 10, 10, 0, 2},
    {GL_RGB12, PGL_TEX_RGB, 16, 16, 0, 0},
    {GL_RGB16, PGL_TEX_RGB, 16, 16, 0, 0},
    {GL_RGBA, PGL_TEX_RGBA, 8, 8, 8, 0},
    {GL_RGBA2, PGL_TEX_RGBA, 4, 4, 4, 1},
    {GL_RGBA4, PGL_TEX_RGBA, 4, 4, 4, 1},
    {GL_RGB5_A1, PGL_TEX_RGBA, 5, 5, 1, 1},
    {GL_RGBA8, PGL_TEX_RGBA, 8, 8, 8, 0},
    {GL_RGB10_A2, PGL_TEX_RGBA, 10, 10, 2, 2},
    {GL_RGBA12, PGL_TEX_RGBA, 16, 16, 16, 0},
    {GL_RGBA16, PGL_TEX_RGBA, 16, 16, 16, 0},
};

static const format_entry *find(GLint internal)
{
    for (size_t k = 0; k < sizeof formats / sizeof formats[0]; k++)
        if ((GLint)formats[k].internal == internal)
            return &formats[k];
    return NULL;
}

static uint8_t reported(uint8_t bits)
{
    return bits > 8 ? 8 : bits;
}

int pgl_tex_format_lookup(GLint internalformat, pgl_tex_format *out)
{
    const format_entry *e = find(internalformat);
    if (!e)
        return 0;
    pgl_tex_format f = {0};
    f.internal = e->internal;
    f.base = e->base;
    uint8_t c = reported(e->color_bits), b = reported(e->blue_bits), a = reported(e->alpha_bits);
    switch (e->base) {
    case PGL_TEX_ALPHA: f.alpha = a; break;
    case PGL_TEX_LUMINANCE: f.luminance = c; break;
    case PGL_TEX_LUMINANCE_ALPHA: f.luminance = c; f.alpha = a; break;
    case PGL_TEX_INTENSITY: f.intensity = c; break;
    case PGL_TEX_RGB: f.red = c; f.green = c; f.blue = b; break;
    case PGL_TEX_RGBA: f.red = c; f.green = c; f.blue = b; f.alpha = a; break;
    }
    *out = f;
    return 1;
}

pgl_tex_storage pgl_tex_format_storage(const pgl_tex_format *fmt)
{
    pgl_tex_storage s = {8, 8, 8, 8, PGL_TEX_LAYOUT_ARRAY};
    const format_entry *e = find((GLint)fmt->internal);
    if (e) {
        s.red = s.green = e->color_bits;
        s.blue = e->blue_bits;
        s.alpha = e->alpha_bits;
        s.layout = (pgl_tex_layout)e->layout;
    }
    return s;
}
