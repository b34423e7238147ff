/* Probe: the raster position and the pixel transfer state (GL 1.1 sections 2.12, 3.6.3,
 * 6.1): GL_CURRENT_RASTER_* after glRasterPos under an orthographic and a perspective
 * projection, a viewport and a depth range, outside the view volume and outside a user
 * clip plane (validity), with lighting, with texgen and a texture matrix; the forms of
 * glRasterPos; glRasterPos in display lists and under glPushAttrib(GL_CURRENT_BIT);
 * glBitmap moving the raster position (the zero-size idiom, NULL bitmap) and not moving
 * an invalid one; the errors between glBegin and glEnd; glPixelZoom, glPixelTransfer,
 * glPixelMap and glGetPixelMap in every form, their sizes and errors, GL_PIXEL_MODE_BIT.
 * Values are printed to 4 decimals, so Mesa's values are the reference for PGL's. */
#include <stdio.h>
#include <string.h>

#include "probe.h"

static void raster(const char *when)
{
    GLfloat p[4], c[4], t[4], d = 0.0f;
    GLboolean valid = GL_FALSE;
    GLint ip[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION, ip);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, t);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    printf("%s: valid %d", when, (int)valid);
    if (valid) {
        printf(" pos %.4f %.4f %.4f %.4f (int %d %d %d %d) color %.4f %.4f %.4f %.4f"
               " tex %.4f %.4f %.4f %.4f dist %.4f",
               (double)p[0], (double)p[1], (double)p[2], (double)p[3], ip[0], ip[1], ip[2],
               ip[3], (double)c[0], (double)c[1], (double)c[2], (double)c[3], (double)t[0],
               (double)t[1], (double)t[2], (double)t[3], (double)d);
    }
    printf("\n");
    probe_error(when);
}

static void transfer_state(const char *when)
{
    static const struct { const char *name; GLenum pname; } q[] = {
        {"GL_ZOOM_X", GL_ZOOM_X}, {"GL_ZOOM_Y", GL_ZOOM_Y},
        {"GL_MAP_COLOR", GL_MAP_COLOR}, {"GL_MAP_STENCIL", GL_MAP_STENCIL},
        {"GL_INDEX_SHIFT", GL_INDEX_SHIFT}, {"GL_INDEX_OFFSET", GL_INDEX_OFFSET},
        {"GL_RED_SCALE", GL_RED_SCALE}, {"GL_GREEN_SCALE", GL_GREEN_SCALE},
        {"GL_BLUE_SCALE", GL_BLUE_SCALE}, {"GL_ALPHA_SCALE", GL_ALPHA_SCALE},
        {"GL_RED_BIAS", GL_RED_BIAS}, {"GL_GREEN_BIAS", GL_GREEN_BIAS},
        {"GL_BLUE_BIAS", GL_BLUE_BIAS}, {"GL_ALPHA_BIAS", GL_ALPHA_BIAS},
        {"GL_DEPTH_SCALE", GL_DEPTH_SCALE}, {"GL_DEPTH_BIAS", GL_DEPTH_BIAS},
    };
    printf("-- transfer state %s\n", when);
    for (size_t i = 0; i < sizeof q / sizeof q[0]; i++) {
        GLfloat f = -99.0f;
        GLint n = -99;
        glGetFloatv(q[i].pname, &f);
        glGetIntegerv(q[i].pname, &n);
        printf("%s = %.4f (int %d)\n", q[i].name, (double)f, n);
    }
    for (GLenum m = GL_PIXEL_MAP_I_TO_I_SIZE; m <= GL_PIXEL_MAP_A_TO_A_SIZE; m++) {
        GLint n = -1;
        glGetIntegerv(m, &n);
        printf("map size 0x%04x = %d\n", (unsigned)m, n);
    }
    probe_error("the queries");
}

static void show_map(GLenum map)
{
    GLfloat f[256];
    GLuint ui[256];
    GLushort us[256];
    GLint n = 0;
    glGetIntegerv(map - GL_PIXEL_MAP_I_TO_I + GL_PIXEL_MAP_I_TO_I_SIZE, &n);
    glGetPixelMapfv(map, f);
    glGetPixelMapuiv(map, ui);
    glGetPixelMapusv(map, us);
    printf("map 0x%04x size %d:", (unsigned)map, n);
    /* The integer forms of the index maps are left out: Mesa 22 answers uiv of S_TO_S
     * with the floats' bits and converts I_TO_I as a colour. */
    const int index_map = map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
    for (GLint i = 0; i < n && i < 8; i++) {
        if (index_map)
            printf(" %.4f", (double)f[i]);
        else
            printf(" %.4f/%u/%u", (double)f[i], ui[i], (unsigned)us[i]);
    }
    printf("\n");
    probe_error("glGetPixelMap");
}

int main(void)
{
    OSMesaContext ctx = probe_context(64, 48);
    raster("initial");
    GLint max = 0;
    glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &max);
    printf("GL_MAX_PIXEL_MAP_TABLE at least 32: %d\n", max >= 32);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 48, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 0.5f);
    glRasterPos2i(10, 20);
    raster("glRasterPos2i(10, 20)");
    glRasterPos3f(10.5f, 20.25f, 0.5f);
    raster("glRasterPos3f(10.5, 20.25, 0.5)");
    const GLdouble dv[4] = {3.0, 4.0, -0.5, 1.0};
    glRasterPos4dv(dv);
    raster("glRasterPos4dv(3, 4, -0.5, 1)");
    const GLshort sv[2] = {7, 9};
    glRasterPos2sv(sv);
    raster("glRasterPos2sv(7, 9)");
    glRasterPos4f(20.0f, 10.0f, 0.0f, 2.0f);
    raster("glRasterPos4f(20, 10, 0, 2)");
    glColor3f(1.0f, 0.0f, 0.0f);
    raster("after glColor (unchanged)");
    glRasterPos2i(100, 20);
    raster("glRasterPos2i(100, 20) outside");
    glRasterPos2i(5, 5);
    raster("back inside");
    glRasterPos3f(5.0f, 5.0f, 2.0f);
    raster("z outside");

    /* Viewport and depth range. */
    glViewport(8, 4, 32, 24);
    glDepthRange(0.25, 0.75);
    glRasterPos3f(32.0f, 24.0f, 0.5f);
    raster("viewport and depth range");
    glViewport(0, 0, 64, 48);
    glDepthRange(0.0, 1.0);

    /* A user clip plane: x >= 30. */
    const GLdouble plane[4] = {1.0, 0.0, 0.0, -30.0};
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glRasterPos2i(20, 20);
    raster("clip plane, outside");
    glRasterPos2i(40, 20);
    raster("clip plane, inside");
    glDisable(GL_CLIP_PLANE0);

    /* Perspective and the distance. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRasterPos3f(0.5f, -0.25f, -4.0f);
    raster("perspective");
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glRasterPos3f(0.2f, 0.3f, 0.4f);
    raster("perspective, transformed");

    /* Lighting. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRasterPos3f(0.0f, 0.0f, 0.0f);
    raster("lit");
    const GLfloat diffuse[4] = {0.2f, 0.9f, 0.4f, 0.6f};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glRasterPos3f(0.0f, 0.0f, 0.0f);
    raster("lit, material");
    glDisable(GL_LIGHTING);

    /* Texgen and the texture matrix. */
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glEnable(GL_TEXTURE_GEN_S);
    glMatrixMode(GL_TEXTURE);
    glScalef(2.0f, 3.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos3f(0.25f, 0.0f, 0.0f);
    raster("texgen and texture matrix");
    glDisable(GL_TEXTURE_GEN_S);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* Attributes and lists. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 48, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(0.0f, 1.0f, 0.0f);
    glRasterPos2i(11, 12);
    glPushAttrib(GL_CURRENT_BIT);
    glRasterPos2i(30, 31);
    raster("inside push");
    glPopAttrib();
    raster("after pop");
    glPushAttrib(GL_CURRENT_BIT);
    glRasterPos2i(300, 31);
    glPopAttrib();
    raster("invalid inside push, after pop");

    glNewList(1, GL_COMPILE);
    glRasterPos2i(15, 16);
    glEndList();
    raster("compiled, not run");
    glTranslatef(2.0f, 3.0f, 0.0f);
    glCallList(1);
    raster("list run under a translation");
    glLoadIdentity();

    /* The zero-size bitmap moves the raster position. */
    glRasterPos2i(10, 10);
    glBitmap(0, 0, 0.0f, 0.0f, 5.5f, -2.25f, NULL);
    raster("glBitmap(0, 0, ..., 5.5, -2.25, NULL)");
    /* (A compiled glBitmap of size 0 is GL_OUT_OF_MEMORY in Mesa 22 and does not move:
     * docs/differences.md; a 1 x 1 one moves in both.) */
    glNewList(2, GL_COMPILE);
    {
        const GLubyte none[4] = {0, 0, 0, 0};
        glBitmap(1, 1, 0.0f, 0.0f, 1.0f, 2.0f, none);
    }
    glEndList();
    glCallList(2);
    glCallList(2);
    raster("a list of glBitmap moves, twice");
    glRasterPos2i(100, 10);
    glBitmap(0, 0, 0.0f, 0.0f, -80.0f, 0.0f, NULL);
    raster("glBitmap on an invalid position");
    glBitmap(-1, 2, 0.0f, 0.0f, 0.0f, 0.0f, NULL);
    probe_error("glBitmap(-1, 2, ...)");
    glBitmap(2, -1, 0.0f, 0.0f, 0.0f, 0.0f, NULL);
    probe_error("glBitmap(2, -1, ...)");

    /* Between glBegin and glEnd. */
    glBegin(GL_POINTS);
    glRasterPos2i(1, 1);
    glEnd();
    probe_error("glRasterPos2i between glBegin and glEnd");
    glBegin(GL_POINTS);
    glBitmap(0, 0, 0.0f, 0.0f, 1.0f, 1.0f, NULL);
    glEnd();
    probe_error("glBitmap between glBegin and glEnd");
    glBegin(GL_POINTS);
    glPixelZoom(2.0f, 2.0f);
    glEnd();
    probe_error("glPixelZoom between glBegin and glEnd");
    glBegin(GL_POINTS);
    glPixelTransferf(GL_RED_SCALE, 2.0f);
    glEnd();
    probe_error("glPixelTransferf between glBegin and glEnd");
    glBegin(GL_POINTS);
    {
        const GLfloat one = 0.5f;
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, &one);
    }
    glEnd();
    probe_error("glPixelMapfv between glBegin and glEnd");
    raster("after the calls between glBegin and glEnd");

    /* Transfer state. */
    transfer_state("initial");
    glPixelZoom(2.0f, -1.5f);
    glPixelTransferi(GL_MAP_COLOR, 5);
    glPixelTransferf(GL_MAP_STENCIL, 0.25f);
    glPixelTransferf(GL_INDEX_SHIFT, 2.7f);
    glPixelTransferf(GL_INDEX_OFFSET, -3.7f);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, -0.25f);
    glPixelTransferf(GL_BLUE_SCALE, 3.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 2.0f);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferi(GL_DEPTH_BIAS, 1);
    probe_error("setting the transfer state");
    transfer_state("changed");
    glPixelTransferf(BAD_ENUM, 1.0f);
    probe_error("glPixelTransferf(BAD_ENUM)");
    glPixelTransferi(GL_ZOOM_X, 1);
    probe_error("glPixelTransferi(GL_ZOOM_X)");
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelZoom(1.0f, 1.0f);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPopAttrib();
    transfer_state("after a push and pop of GL_PIXEL_MODE_BIT");
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glNewList(3, GL_COMPILE);
    glPixelZoom(4.0f, 5.0f);
    glPixelTransferf(GL_GREEN_SCALE, 0.75f);
    glPixelTransferf(BAD_ENUM, 0.75f);
    glEndList();
    probe_error("compiling zoom and transfer");
    glCallList(3);
    probe_error("calling them");
    transfer_state("from a list");
    glPopAttrib();

    /* Maps. */
    for (GLenum m = GL_PIXEL_MAP_I_TO_I; m <= GL_PIXEL_MAP_A_TO_A; m++)
        show_map(m);
    const GLfloat fv[4] = {0.25f, -1.0f, 2.0f, 0.75f};
    const GLuint uiv[4] = {0u, 4294967295u, 2147483648u, 7u};
    const GLushort usv[4] = {0, 65535, 32768, 7};
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, fv);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 4, fv);
    glPixelMapuiv(GL_PIXEL_MAP_G_TO_G, 4, uiv);
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, uiv);
    glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 4, usv);
    glPixelMapusv(GL_PIXEL_MAP_I_TO_A, 4, usv);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 3, fv);
    probe_error("setting maps");
    for (GLenum m = GL_PIXEL_MAP_I_TO_I; m <= GL_PIXEL_MAP_A_TO_A; m++)
        show_map(m);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, fv);
    probe_error("glPixelMapfv(I_TO_R, 3): not a power of two");
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, fv);
    probe_error("glPixelMapfv(S_TO_S, 3): not a power of two");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, fv);
    probe_error("glPixelMapfv(R_TO_R, 0)");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, -4, fv);
    probe_error("glPixelMapfv(R_TO_R, -4)");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, max + 1, fv);
    probe_error("glPixelMapfv(R_TO_R, max + 1)");
    glPixelMapfv(BAD_ENUM, 1, fv);
    probe_error("glPixelMapfv(BAD_ENUM)");
    glGetPixelMapfv(BAD_ENUM, (GLfloat *)fv + 0);
    probe_error("glGetPixelMapfv(BAD_ENUM)");
    show_map(GL_PIXEL_MAP_R_TO_R);
    glNewList(4, GL_COMPILE);
    {
        GLfloat v[2] = {0.5f, 0.125f};
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, v);
        v[0] = 0.0f; /* the list holds the values of the call */
    }
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 3, fv);
    glEndList();
    probe_error("compiling glPixelMapfv");
    show_map(GL_PIXEL_MAP_R_TO_R);
    glCallList(4);
    probe_error("calling the list");
    show_map(GL_PIXEL_MAP_R_TO_R);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, fv);
    glPopAttrib();
    show_map(GL_PIXEL_MAP_R_TO_R);

    probe_done(ctx);
    return 0;
}
