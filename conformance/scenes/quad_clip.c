/* Scene: the split of a quad, quad strip and polygon when clipping cuts them.
 *
 * quad_split.c checks the diagonal along which unclipped shapes are cut into triangles;
 * this scene draws one Gouraud-shaded shape with strongly different vertex colours in
 * four panels: (a) unclipped, (b) crossing the view volume's right side, (c) crossing a
 * user clip plane, (d) crossing the near plane under a perspective projection. The
 * diagonal shows in the interior colours (about 80 levels apart), so a shape cut along
 * another diagonal than Mesa's once clipped fails by far more than rounding.
 *
 * Measured with Mesa 22 (llvmpipe), a GL_QUADS quad is not cut the same way in all four:
 * (a, b, c), (a, c, d) unclipped, but (a, b, d), (b, c, d) once anything of its draw
 * needs clipping (its draw module decomposes it itself then).
 * Quad strips and polygons keep one cut: quad (2i, 2i+1, 2i+3, 2i+2) along 2i - 2i+3,
 * and a fan from vertex 0. Each panel is a draw of its own: the viewport and matrix
 * changes between them end Mesa's draw, so one panel's clipping cannot reach another.
 *
 * Arguments: out.png quads|strip|polygon fill|line. line: polygon mode GL_LINE on both
 * faces, where no internal diagonal may be drawn.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { PANEL_W = 64, W = 4 * PANEL_W, H = 96, MAX_VERTS = 8 };

typedef struct shape {
    GLenum mode;
    int n;
    float uv[MAX_VERTS][2];     /* in the shape's plane, u and v in [-1, 1] */
    float color[MAX_VERTS][3];
} shape;

static void make_shape(const char *name, shape *s)
{
    static const float quad_uv[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
    /* Opposite corners alike, neighbours unlike: the two diagonals differ most. */
    static const float quad_color[4][3] = {
        { 1.0f, 0.0f, 0.2f }, { 0.0f, 1.0f, 0.9f }, { 1.0f, 0.1f, 0.1f }, { 0.0f, 0.9f, 1.0f },
    };
    memset(s, 0, sizeof *s);
    if (!strcmp(name, "strip")) {
        /* Two quads: (0, 1, 3, 2) and (2, 3, 5, 4), counter-clockwise. */
        s->mode = GL_QUAD_STRIP;
        s->n = 6;
        for (int i = 0; i < 6; i++) {
            s->uv[i][0] = -1.0f + (float)(i / 2);
            s->uv[i][1] = i & 1 ? -1.0f : 1.0f;
            const int k = (i / 2 + (i & 1)) & 1; /* 0 and 3 alike, 1 and 2 alike... */
            memcpy(s->color[i], quad_color[k ? 1 + 2 * (i & 1) : 2 * (i & 1)], sizeof s->color[i]);
        }
    } else if (!strcmp(name, "polygon")) {
        static const float hex_color[6][3] = {
            { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 0 }, { 0, 1, 1 }, { 1, 0, 1 },
        };
        s->mode = GL_POLYGON;
        s->n = 6;
        for (int i = 0; i < 6; i++) {
            const double a = 6.283185307179586 * i / 6.0 + 0.3;
            s->uv[i][0] = (float)cos(a);
            s->uv[i][1] = (float)sin(a);
            memcpy(s->color[i], hex_color[i], sizeof s->color[i]);
        }
    } else {
        s->mode = GL_QUADS;
        s->n = 4;
        memcpy(s->uv, quad_uv, sizeof quad_uv);
        memcpy(s->color, quad_color, sizeof quad_color);
    }
}

/* One panel: the shape placed in its plane by (scale, offset) per coordinate, z from v. */
static void draw_shape(const shape *s, const float scale[3], const float offset[3], float z_per_v)
{
    glBegin(s->mode);
    for (int i = 0; i < s->n; i++) {
        glColor3fv(s->color[i]);
        glVertex3f(offset[0] + scale[0] * s->uv[i][0], offset[1] + scale[1] * s->uv[i][1],
                   offset[2] + z_per_v * s->uv[i][1]);
    }
    glEnd();
}

static void panel_ortho(int panel)
{
    glViewport(panel * PANEL_W, 0, PANEL_W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, PANEL_W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: %s out.png quads|strip|polygon fill|line\n", argv[0]);
        return 2;
    }
    shape s;
    make_shape(argv[2], &s);
    const int line = !strcmp(argv[3], "line");

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (line)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);

    /* (a) Unclipped, in the middle of its panel. */
    const float scale[3] = { 24.0f, 28.0f, 0.0f };
    panel_ortho(0);
    draw_shape(&s, scale, (const float[3]){ 32.25f, 48.25f, 0.0f }, 0.0f);

    /* (b) Crossing the right side of the view volume (the panel's edge, x = 64). */
    panel_ortho(1);
    draw_shape(&s, scale, (const float[3]){ 52.25f, 48.25f, 0.0f }, 0.0f);

    /* (c) Crossing a user clip plane, x <= 42 in eye space, inside the view volume. */
    panel_ortho(2);
    const GLdouble plane[4] = { -1.0, 0.0, 0.0, 42.0 };
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    draw_shape(&s, scale, (const float[3]){ 32.25f, 48.25f, 0.0f }, 0.0f);
    glDisable(GL_CLIP_PLANE0);

    /* (d) Crossing the near plane: the shape leans towards the eye, v = 1 at z = -0.5,
     * behind the near plane at z = -1, v = -1 far away at z = -4.5. */
    glViewport(3 * PANEL_W, 0, PANEL_W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(90.0, (double)PANEL_W / H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    draw_shape(&s, (const float[3]){ 0.5f, 0.4f, 0.0f }, (const float[3]){ 0.0f, 0.0f, -2.5f },
               2.0f);
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
