/* glGetTexImage (see readback.h).
 *
 * Table 6.1 turns the stored components into RGBA: luminance L gives (L, 0, 0, 1),
 * luminance-alpha (L, 0, 0, A), intensity I gives (I, 0, 0, 1) (Mesa 22's answer:
 * table 6.1 leaves alpha of an intensity texture at 1), alpha gives (0, 0, 0, A), RGB
 * (R, G, B, 1). The RGBA image is then packed by pgl_pack_pixels, glReadPixels'
 * packing, so every type and pack parameter is converted once, in one place. Format
 * GL_LUMINANCE is R + G + B clamped, as section 4.3.2 says; Mesa instead returns L = R
 * for RGB and RGBA textures (docs/differences.md); for the luminance, intensity and
 * alpha textures both give the same, since G = B = 0.
 *
 * Workload: one call per glGetTexImage; builds one RGBA copy of the level (up to 64 MiB
 * at 4096^2), which is released before returning; nothing is written when it cannot be
 * allocated (glGetTexImage has no error for that). */
#include "texture/readback.h"

#include "api/pixel_pack.h"

#include <stdlib.h>

void pgl_tex_readback(const pgl_tex_image *image, GLenum format, GLenum type,
                      const pgl_pixel_store *pack, void *dst)
{
    if (!image->texels || image->width <= 0 || image->height <= 0)
        return;
    size_t count = (size_t)image->width * (size_t)image->height;
    uint8_t *rgba = malloc(count * 4);
    if (!rgba)
        return;
    const uint8_t *t = image->texels->data;
    for (size_t k = 0; k < count; k++, t += 4) {
        uint8_t *o = rgba + k * 4;
        switch (image->format.base) {
        case PGL_TEX_ALPHA: o[0] = o[1] = o[2] = 0; o[3] = t[3]; break;
        case PGL_TEX_LUMINANCE: case PGL_TEX_INTENSITY:
            o[0] = t[0]; o[1] = o[2] = 0; o[3] = 255; break;
        case PGL_TEX_LUMINANCE_ALPHA: o[0] = t[0]; o[1] = o[2] = 0; o[3] = t[3]; break;
        case PGL_TEX_RGB: o[0] = t[0]; o[1] = t[1]; o[2] = t[2]; o[3] = 255; break;
        default: o[0] = t[0]; o[1] = t[1]; o[2] = t[2]; o[3] = t[3]; break;
        }
    }
    pgl_pack_source src = {0};
    src.width = image->width;
    src.height = image->height;
    src.color = rgba;
    src.color_has_alpha = 1;
    pgl_pack_pixels(&src, 0, 0, image->width, image->height, format, type, pack, dst);
    free(rgba);
}
