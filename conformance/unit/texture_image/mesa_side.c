/* test_texture_image's reference side: the cases of cases.c through Mesa's own
 * glTexImage2D and glGetTexImage (the system's libOSMesa, system headers only). */
#include "cases.h"

#include <GL/osmesa.h>
#include <stdio.h>

static void set_store(const case_store *s, int pack)
{
    glPixelStorei(pack ? GL_PACK_SWAP_BYTES : GL_UNPACK_SWAP_BYTES, s->swap_bytes);
    glPixelStorei(pack ? GL_PACK_LSB_FIRST : GL_UNPACK_LSB_FIRST, s->lsb_first);
    glPixelStorei(pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH, s->row_length);
    glPixelStorei(pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS, s->skip_rows);
    glPixelStorei(pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS, s->skip_pixels);
    glPixelStorei(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, s->alignment);
}

static GLenum upload(GLint internal, int w, int h, GLenum format, GLenum type,
                     const case_store *store, const void *pixels)
{
    set_store(store, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, pixels);
    return glGetError();
}

static void readback(GLenum format, GLenum type, const case_store *store, void *dst)
{
    set_store(store, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, format, type, dst);
}

static void sizes(int out[7])
{
    static const GLenum q[7] = {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE,
                                GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE,
                                GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_INTERNAL_FORMAT};
    for (int k = 0; k < 7; k++)
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, q[k], &out[k]);
}

int main(void)
{
    static unsigned char buffer[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }
    static const GLenum maps[4] = {GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G,
                                   GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A};
    for (int k = 0; k < 4; k++)
        glPixelMapfv(maps[k], case_map_size[k], case_map[k]);
    static const side mesa = {upload, readback, sizes};
    int rc = run_cases(&mesa);
    OSMesaDestroyContext(ctx);
    return rc;
}
