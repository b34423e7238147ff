/* Probe: the errors of glDrawPixels and glCopyPixels (GL 1.1 sections 3.6.3, 4.3.1,
 * 4.3.3): negative sizes, formats and types that are not GL 1.1's, GL_BITMAP with a
 * colour format, depth and stencil without those buffers, between glBegin and glEnd,
 * compiled into display lists (errors at execution); an invalid raster position and a
 * NULL image (no error); what a glDrawPixels leaves in the framebuffer, read back; and
 * glReadPixels through the pixel transfer (scale, bias, GL_MAP_COLOR, depth). */
#include <stdio.h>
#include <string.h>

#include "probe.h"

int main(void)
{
    OSMesaContext ctx = probe_context(16, 8);
    static GLubyte pixels[16 * 8 * 4];
    for (size_t i = 0; i < sizeof pixels; i++)
        pixels[i] = (GLubyte)(i * 13);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 16, 0, 8, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos2i(0, 0);
    glDrawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    probe_error("glDrawPixels(-1, 2)");
    glDrawPixels(2, -1, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    probe_error("glDrawPixels(2, -1)");
    glDrawPixels(2, 2, BAD_ENUM, GL_UNSIGNED_BYTE, pixels);
    probe_error("glDrawPixels(format BAD_ENUM)");
    glDrawPixels(2, 2, GL_RGBA, BAD_ENUM, pixels);
    probe_error("glDrawPixels(type BAD_ENUM)");
    glDrawPixels(2, 2, GL_RGBA, GL_BITMAP, pixels);
    probe_error("glDrawPixels(GL_RGBA, GL_BITMAP)");
    glDrawPixels(2, 2, GL_LUMINANCE, GL_BITMAP, pixels);
    probe_error("glDrawPixels(GL_LUMINANCE, GL_BITMAP)");
    glDrawPixels(2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, pixels);
    probe_error("glDrawPixels(GL_STENCIL_INDEX) without a stencil buffer");
    glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, pixels);
    probe_error("glDrawPixels(GL_DEPTH_COMPONENT) with a depth buffer");
    glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    probe_error("glDrawPixels(0, 0, NULL)");
    /* (glDrawPixels(2, 2, ..., NULL): Mesa 22 answers GL_OUT_OF_MEMORY, PGL draws
     * nothing: docs/differences.md.) */
    glBegin(GL_POINTS);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glEnd();
    probe_error("glDrawPixels between glBegin and glEnd");
    glCopyPixels(0, 0, -1, 2, GL_COLOR);
    probe_error("glCopyPixels(-1, 2)");
    glCopyPixels(0, 0, 2, 2, BAD_ENUM);
    probe_error("glCopyPixels(type BAD_ENUM)");
    glCopyPixels(0, 0, 2, 2, GL_RGBA);
    probe_error("glCopyPixels(GL_RGBA)");
    glCopyPixels(0, 0, 2, 2, GL_STENCIL);
    probe_error("glCopyPixels(GL_STENCIL) without a stencil buffer");
    glCopyPixels(0, 0, 2, 2, GL_DEPTH);
    probe_error("glCopyPixels(GL_DEPTH) with a depth buffer");
    glBegin(GL_POINTS);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    glEnd();
    probe_error("glCopyPixels between glBegin and glEnd");

    BAD_CALL(1, "glDrawPixels(format BAD_ENUM)", glDrawPixels(2, 2, BAD_ENUM, GL_UNSIGNED_BYTE, pixels));
    BAD_CALL(2, "glDrawPixels(-1, 2)", glDrawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    BAD_CALL(3, "glDrawPixels(GL_STENCIL_INDEX)",
             glDrawPixels(2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, pixels));
    BAD_CALL(4, "glCopyPixels(type BAD_ENUM)", glCopyPixels(0, 0, 2, 2, BAD_ENUM));
    BAD_CALL(5, "glCopyPixels(GL_STENCIL)", glCopyPixels(0, 0, 2, 2, GL_STENCIL));
    BAD_CALL(6, "glBitmap(-1, 2)", glBitmap(-1, 2, 0.0f, 0.0f, 0.0f, 0.0f, pixels));

    /* What is drawn, read back: an image, a zoomed one, a copy, at an invalid
     * position nothing. */
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(1, 1);
    glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glPixelZoom(2.0f, 1.0f);
    glRasterPos2i(6, 1);
    glDrawPixels(3, 2, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    glPixelZoom(1.0f, 1.0f);
    glRasterPos2i(1, 5);
    glCopyPixels(1, 1, 3, 2, GL_COLOR);
    glRasterPos2i(40, 5);
    glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    probe_error("the draws");
    GLubyte back[16 * 8 * 4];
    memset(back, 0xEE, sizeof back);
    glReadPixels(0, 0, 16, 8, GL_RGBA, GL_UNSIGNED_BYTE, back);
    for (int y = 7; y >= 0; y--) {
        for (int x = 0; x < 16; x++)
            printf(" %02x%02x%02x%02x", back[(y * 16 + x) * 4], back[(y * 16 + x) * 4 + 1],
                   back[(y * 16 + x) * 4 + 2], back[(y * 16 + x) * 4 + 3]);
        printf("\n");
    }
    /* glReadPixels through the pixel transfer: scale and bias, GL_MAP_COLOR, depth
     * scale and bias, in several types. */
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    /* (Values above 1 read as GL_FLOAT: Mesa 22 does not clamp them, docs/differences.md;
     * below 0 both clamp.) */
    glPixelTransferf(GL_BLUE_SCALE, 1.5f);
    glPixelTransferf(GL_ALPHA_BIAS, -0.5f);
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                   GL_FLOAT};
    static const GLenum formats[] = {GL_RGBA, GL_LUMINANCE, GL_GREEN};
    for (size_t f = 0; f < 3; f++)
        for (size_t t = 0; t < 5; t++) {
            unsigned char out[64];
            memset(out, 0, sizeof out);
            glReadPixels(2, 2, 1, 1, formats[f], types[t], out);
            printf("read 0x%04x as 0x%04x with scale and bias:", (unsigned)formats[f],
                   (unsigned)types[t]);
            if (types[t] == GL_FLOAT) {
                for (int k = 0; k < (formats[f] == GL_RGBA ? 4 : 1); k++) {
                    float v;
                    memcpy(&v, out + 4 * k, 4);
                    printf(" %.4f", (double)v);
                }
            } else {
                for (int k = 0; k < (formats[f] == GL_RGBA ? 8 : 2); k++)
                    printf(" %02x", out[k]);
            }
            printf("\n");
        }
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    GLfloat map[256];
    for (int i = 0; i < 256; i++)
        map[i] = 1.0f - (float)i / 255.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, map);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    GLubyte mapped[4] = {0, 0, 0, 0};
    glReadPixels(2, 2, 1, 1, GL_RED, GL_UNSIGNED_BYTE, mapped);
    printf("read GL_RED through R_TO_R: %02x\n", mapped[0]);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.125f);
    GLfloat dz = 0.0f;
    GLushort dus = 0;
    glReadPixels(2, 2, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &dz);
    glReadPixels(2, 2, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &dus);
    printf("read depth with scale and bias: %.4f %u\n", (double)dz, (unsigned)dus);
    probe_error("the reads");
    probe_done(ctx);

    /* Stencil indices read through the index arithmetic and S_TO_S. */
    static unsigned char sbuf[8 * 8 * 4];
    OSMesaContext sctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 8, 0, NULL);
    if (!sctx || !OSMesaMakeCurrent(sctx, sbuf, GL_UNSIGNED_BYTE, 8, 8))
        return 1;
    glClearStencil(0x35);
    glClear(GL_STENCIL_BUFFER_BIT);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    GLubyte sub = 0;
    GLushort sus = 0;
    GLfloat sf = 0.0f;
    glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &sub);
    glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, &sus);
    glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_FLOAT, &sf);
    printf("stencil 0x35 read with shift 1, offset 3: %u %u %.1f\n", (unsigned)sub,
           (unsigned)sus, (double)sf);
    glPixelTransferi(GL_INDEX_SHIFT, -2);
    glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &sub);
    printf("with shift -2, offset 3: %u\n", (unsigned)sub);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    const GLfloat sts[4] = {7.0f, 20.0f, 33.0f, 46.0f};
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 4, sts);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &sub);
    printf("through S_TO_S (0x35 & 3 = 1): %u\n", (unsigned)sub);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    probe_error("the stencil reads");
    /* A colour-index texture image through the current I_TO_R ... I_TO_A maps. */
    GLfloat ir[4] = {0.0f, 0.25f, 0.5f, 1.0f}, ig[2] = {1.0f, 0.5f}, ia[1] = {0.75f};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, ir);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, ig);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, ia);
    const GLubyte indices[4] = {0, 1, 2, 7};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);
    GLubyte texels[16];
    memset(texels, 0xEE, sizeof texels);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    printf("colour-index texture through the maps:");
    for (int k = 0; k < 16; k++)
        printf(" %02x", texels[k]);
    printf("\n");
    probe_error("the colour-index texture");
    OSMesaDestroyContext(sctx);
    return 0;
}
