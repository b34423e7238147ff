/* A program built against Mesa (the system's headers, -lOSMesa -lGLU -lm), never
 * against PGL, for install.dropin: run unchanged through pglrun it must draw on PGL.
 *
 * It draws a lit, textured, fogged scene with a display list and a vertex array (enough
 * of the pipeline that a wrong library would show), writes it as a PNG, and reports on
 * stdout the renderer and what an entry point PGL does not implement yet answers:
 * gluNewNurbsRenderer, which on Mesa makes a NURBS object and on PGL records
 * GL_INVALID_OPERATION and names itself in pglLastMessage (looked up at run time: a Mesa
 * build has no such function). glDrawPixels draws a pixel on both.
 * Under mpirun every rank writes its own file: out-<rank>.png. */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 96, H = 72 };

static int write_png(const char *path, const unsigned char *rgba)
{
    png_image img = {.version = PNG_IMAGE_VERSION, .width = W, .height = H,
                     .format = PNG_FORMAT_RGBA};
    /* OSMesa's row 0 is the bottom row: a negative stride says so (libpng). */
    return png_image_write_to_file(&img, path, 0, rgba, -W * 4,
                                   NULL) ? 0 : -1;
}

int main(int argc, char **argv)
{
    const char *stem = argc > 1 ? argv[1] : "out";
    const char *rank = getenv("OMPI_COMM_WORLD_RANK");
    unsigned char *pixels = malloc((size_t)W * H * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!pixels || !ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, W, H))
        return 1;
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(45.0, (double)W / H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(0.0, 1.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    /* A checker texture on a floor, under fog. */
    static unsigned char tex[8 * 8 * 4];
    for (int i = 0; i < 64; i++) {
        int on = ((i % 8) ^ (i / 8)) & 1;
        tex[i * 4] = on ? 230 : 40;
        tex[i * 4 + 1] = on ? 200 : 90;
        tex[i * 4 + 2] = on ? 60 : 160;
        tex[i * 4 + 3] = 255;
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 3.0f);
    glFogf(GL_FOG_END, 12.0f);
    GLuint floor = glGenLists(1);
    glNewList(floor, GL_COMPILE);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glTexCoord2f(0, 0); glVertex3f(-3, -1, 2);
    glTexCoord2f(4, 0); glVertex3f(3, -1, 2);
    glTexCoord2f(4, 4); glVertex3f(3, -1, -8);
    glTexCoord2f(0, 4); glVertex3f(-3, -1, -8);
    glEnd();
    glEndList();
    glCallList(floor);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_FOG);

    /* A lit fan from a vertex array. */
    static GLfloat pos[8][3], nrm[8][3];
    for (int i = 0; i < 8; i++) {
        float a = (float)i * 0.7f;
        pos[i][0] = i ? 0.8f * (a - 2.5f) / 2.5f : 0.0f;
        pos[i][1] = i ? 0.9f * (float)((i * 37) % 7) / 7.0f : 0.2f;
        pos[i][2] = 0.0f;
        nrm[i][0] = 0.2f * (float)(i % 3);
        nrm[i][1] = 0.3f;
        nrm[i][2] = 1.0f;
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 8);
    glDisable(GL_LIGHTING);

    static const unsigned char one[4] = {255, 0, 0, 255};
    glRasterPos2f(0.0f, 0.0f);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, one);
    GLenum before = glGetError();
    /* Not implemented by PGL yet (GLU's NURBS): pick another stub here when it is. */
    GLUnurbs *nurbs = gluNewNurbsRenderer();
    GLenum stub = glGetError();
    if (nurbs)
        gluDeleteNurbsRenderer(nurbs);
    const char *(*last_message)(void) =
        (const char *(*)(void))(void (*)(void))dlsym(RTLD_DEFAULT, "pglLastMessage");
    glFinish();

    char path[256];
    snprintf(path, sizeof path, "%s-%s.png", stem, rank ? rank : "0");
    if (write_png(path, pixels) != 0)
        return 1;
    if (!rank || rank[0] == '0')
        printf("renderer=%s errors_before=0x%x gluNewNurbsRenderer=0x%x message=%s\n",
               (const char *)glGetString(GL_RENDERER), before, stub,
               last_message ? last_message() : "(none)");
    OSMesaDestroyContext(ctx);
    free(pixels);
    return 0;
}
