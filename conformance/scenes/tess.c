/* Scene: polygons through the GLU tessellator (GLU 1.3 chapter 5), the callbacks being
 * glBegin, glVertex3dv, glEnd (and glEdgeFlag), as programs set them.
 *
 * Six panels: a concave polygon (ODD), a pentagram under ODD (hollow centre) and under
 * NONZERO (filled), a square with two square holes (ODD), two overlapping squares under
 * ABS_GEQ_TWO (only the overlap), and a self-crossing spiral-like contour given in the
 * GLU 1.0 form (gluBeginPolygon / gluNextContour / gluEndPolygon) with a second
 * contour. Each panel has one flat colour, so the picture depends on the covered region
 * only, not on which triangles cover it. COMBINE makes the crossing vertices from a pool.
 *
 * argv[2]: "fill" (filled), "boundary" (GLU_TESS_BOUNDARY_ONLY: GL_LINE_LOOPs), "edges"
 * (glPolygonMode GL_LINE with the EDGE_FLAG callback: only the boundary is drawn), or
 * "list" (fill, compiled into a display list, called after the tessellator is gone).
 * Coordinates are off the pixel grid so that no edge passes through a pixel centre. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 192, H = 128, POOL = 256 };

static GLdouble pool[POOL][3];
static int pooled;

static void GLAPIENTRY combine(GLdouble coords[3], void *data[4], GLfloat weight[4],
                               void **out)
{
    (void)data;
    (void)weight;
    if (pooled == POOL) {
        *out = NULL;
        return;
    }
    memcpy(pool[pooled], coords, sizeof pool[pooled]);
    *out = pool[pooled++];
}

static GLUtesselator *make_tess(const char *mode)
{
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)glBegin);
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)glVertex3dv);
    gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)glEnd);
    gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)combine);
    if (strcmp(mode, "edges") == 0)
        gluTessCallback(t, GLU_TESS_EDGE_FLAG, (_GLUfuncptr)glEdgeFlag);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, strcmp(mode, "boundary") == 0);
    return t;
}

/* Contours at panel (px, py), scaled: vertices are kept until gluTessEndPolygon. */
static GLdouble verts[512][3];
static int nverts;

static void polygon(GLUtesselator *t, GLenum rule, int ncontours, const int *lengths,
                    const double (*pts)[2], double px, double py, double scale)
{
    int k = 0;
    gluTessProperty(t, GLU_TESS_WINDING_RULE, rule);
    gluTessBeginPolygon(t, NULL);
    for (int c = 0; c < ncontours; c++) {
        gluTessBeginContour(t);
        for (int i = 0; i < lengths[c]; i++, k++) {
            GLdouble *v = verts[nverts++];
            v[0] = px + pts[k][0] * scale + 0.137;
            v[1] = py + pts[k][1] * scale + 0.291;
            v[2] = 0;
            gluTessVertex(t, v, v);
        }
        gluTessEndContour(t);
    }
    gluTessEndPolygon(t);
}

static const double concave[][2] = { { 0, 0 }, { 6, 0 }, { 6, 5 }, { 3, 2 },
                                     { 0, 5 }, { 1, 3 }, { -0.5, 2 } };
static const double star[][2] = { { 3, 6 }, { 4.76, 0.57 }, { 0.15, 3.93 },
                                  { 5.85, 3.93 }, { 1.24, 0.57 } };
static const double holes[][2] = { { 0, 0 }, { 6, 0 }, { 6, 6 }, { 0, 6 },
                                   { 1, 1 }, { 1, 3 }, { 3, 3 }, { 3, 1 },
                                   { 3.5, 3.5 }, { 3.5, 5 }, { 5, 5 }, { 5, 3.5 } };
static const double overlap[][2] = { { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 },
                                     { 2, 1.5 }, { 6, 1.5 }, { 6, 5.5 }, { 2, 5.5 } };
static const double crossing[][2] = { { 0, 0 }, { 6, 0 }, { 6, 6 }, { 1, 6 }, { 1, 2 },
                                      { 4, 2 }, { 4, 4.5 }, { 2.5, 4.5 }, { 2.5, 1 },
                                      { 0, 1 },
                                      { 4.5, 3 }, { 5.5, 3 }, { 5.5, 5 } };

static void draw(const char *mode)
{
    static const int len7[] = { 7 }, len5[] = { 5 }, len444[] = { 4, 4, 4 },
                     len44[] = { 4, 4 };
    const double s = 9.0;
    GLUtesselator *t = make_tess(mode);

    glColor3f(0.9f, 0.6f, 0.2f);
    polygon(t, GLU_TESS_WINDING_ODD, 1, len7, concave, 8, 72, s);
    glColor3f(0.3f, 0.9f, 0.4f);
    polygon(t, GLU_TESS_WINDING_ODD, 1, len5, star, 72, 70, s);
    glColor3f(0.4f, 0.6f, 1.0f);
    polygon(t, GLU_TESS_WINDING_NONZERO, 1, len5, star, 132, 70, s);
    glColor3f(1.0f, 0.9f, 0.3f);
    polygon(t, GLU_TESS_WINDING_ODD, 3, len444, holes, 8, 8, s);
    glColor3f(0.9f, 0.3f, 0.8f);
    polygon(t, GLU_TESS_WINDING_ABS_GEQ_TWO, 2, len44, overlap, 70, 8, s);

    /* GLU 1.0 form, ODD (its default), a second contour by gluNextContour. */
    glColor3f(0.5f, 0.9f, 0.9f);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluBeginPolygon(t);
    for (int i = 0; i < 13; i++) {
        if (i == 10)
            gluNextContour(t, GLU_INTERIOR);
        GLdouble *v = verts[nverts++];
        v[0] = 130 + crossing[i][0] * s + 0.137;
        v[1] = 6 + crossing[i][1] * s + 0.291;
        v[2] = 0;
        gluTessVertex(t, v, v);
    }
    gluEndPolygon(t);
    gluDeleteTess(t);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png fill|boundary|edges|list\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    const char *mode = argv[2];
    if (strcmp(mode, "edges") == 0)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    if (strcmp(mode, "list") == 0) {
        const GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        draw("fill");
        glEndList();
        /* The vertex data may go now: the list holds copies. */
        memset(verts, 0, sizeof verts);
        memset(pool, 0, sizeof pool);
        glCallList(list);
    } else {
        draw(mode);
    }
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
