/* Probe: the raster position and pixel rectangles in selection and feedback (GL 1.1
 * sections 5.2, 5.3), PGL's text against Mesa's. In GL_FEEDBACK glBitmap writes a
 * GL_BITMAP_TOKEN with the raster position before its move (and still moves it),
 * glDrawPixels a GL_DRAW_PIXEL_TOKEN, glCopyPixels a GL_COPY_PIXEL_TOKEN, each with the
 * raster position's vertex in the feedback type's layout, and nothing is drawn; with an
 * invalid raster position nothing is written. In GL_SELECT a valid glRasterPos is a
 * hit at its depth, an invalid one none, and the pixel commands add none. Afterwards
 * the framebuffer holds only the clear colour: nothing was drawn or copied. */
#include <stdio.h>

#include "probe.h"
#include "select_print.h"

#define FB_SIZE 256
static GLfloat fb[FB_SIZE];
static GLuint sb[64];
static const GLubyte glyph[8] = {0xFF, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xFF};
static const GLubyte rgba[4 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 9, 9, 9, 9};

static void print_values(GLint n)
{
    printf("  %d values:", n);
    for (GLint i = 0; i < n && i < FB_SIZE; i++)
        printf(" %.3f", (double)fb[i]);
    printf("\n");
}

static void feedback(GLenum type, const char *name)
{
    printf("== feedback %s\n", name);
    glFeedbackBuffer(FB_SIZE, type, fb);
    glRenderMode(GL_FEEDBACK);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 1.0f);
    glRasterPos3f(-0.5f, -0.25f, 0.5f);
    glBitmap(8, 8, 1.0f, 2.0f, 5.0f, 3.0f, glyph);
    glBitmap(0, 0, 0.0f, 0.0f, 2.0f, -1.0f, NULL);
    glPassThrough(7.0f);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    GLfloat pos[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
    printf("  raster position after the moves: %.3f %.3f\n", (double)pos[0], (double)pos[1]);
    glRasterPos3f(5.0f, 0.0f, 0.0f); /* outside: invalid */
    glBitmap(8, 8, 0.0f, 0.0f, 1.0f, 1.0f, glyph);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    GLint n = glRenderMode(GL_RENDER);
    print_values(n);
    printf("  error %s\n", probe_error_name(glGetError()));
}

static void selection(void)
{
    printf("== selection\n");
    glSelectBuffer(64, sb);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    glRasterPos3f(0.0f, 0.0f, 0.5f);   /* a hit at depth 0.75 */
    glLoadName(2);
    glRasterPos3f(3.0f, 0.0f, 0.0f);   /* invalid: no hit */
    glLoadName(3);
    glRasterPos3f(0.0f, 0.0f, -0.5f);  /* valid again: a hit at 0.25, then pixels: none */
    glBitmap(8, 8, 0.0f, 0.0f, 1.0f, 1.0f, glyph);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    glLoadName(4);
    glBitmap(8, 8, 0.0f, 0.0f, 1.0f, 1.0f, glyph);
    GLint hits = glRenderMode(GL_RENDER);
    printf("  %d hits:", hits);
    for (GLint i = 0, k = 0; i < hits && k < 64; i++) {
        GLuint names = sb[k];
        printf(" [%u names, %.5f %.5f:", names, sb[k + 1] / 4294967295.0, sb[k + 2] / 4294967295.0);
        for (GLuint j = 0; j < names; j++)
            printf(" %u", sb[k + 3 + j]);
        printf("]");
        k += 3 + (int)names;
    }
    printf("\n  error %s\n", probe_error_name(glGetError()));
}

int main(void)
{
    OSMesaContext ctx = probe_context(16, 16);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    feedback(GL_2D, "GL_2D");
    feedback(GL_3D_COLOR, "GL_3D_COLOR");
    feedback(GL_4D_COLOR_TEXTURE, "GL_4D_COLOR_TEXTURE");
    selection();
    GLubyte px[16 * 16 * 4];
    glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int drawn = 0;
    for (int i = 0; i < 16 * 16 * 4; i++)
        drawn |= px[i] != 0;
    printf("framebuffer untouched: %s\n", drawn ? "no" : "yes");
    probe_done(ctx);
    return 0;
}
