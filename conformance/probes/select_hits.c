/* Probe: selection (GL 1.1 section 5.2), PGL's hit records against Mesa's as text.
 *
 * A picking scene of named objects, nested names (groups of parts), with a pick
 * projection set by hand as gluPickMatrix makes it (a translation and scale of the
 * window region in front of the perspective projection); the hit records of a few pick
 * regions; hits at several depths in one record; primitives clipped away, culled or
 * behind the far plane (no hit); name-stack errors, which change nothing (the open
 * hit stays open); a hit without names; names from a display list; the overflow (a
 * record cut where the buffer ends, -1), an empty buffer; GL_SELECT to GL_SELECT; the
 * framebuffer left alone.
 *
 * Under mpiexec with partitioned streams every rank makes every name call but draws
 * only its share of the primitives (select_print.h), some objects' parts on several
 * ranks: the merged hits must be the one-rank hits on every rank.
 *
 * Left out where PGL and Mesa differ (docs/differences.md, api.differences): window z
 * 1 (Mesa's hit depth wraps to 0), a size-0 buffer. */
#include <stdio.h>

#include "probe.h"
#include "select_print.h"

#define SB_SIZE 512
static GLuint sb[SB_SIZE];
static int primitive_number;

static void pass_begin(const char *what)
{
    printf("== %s\n", what);
    glSelectBuffer(SB_SIZE, sb);
    GLint r = glRenderMode(GL_SELECT);
    printf("  entering: %d, error %s\n", r, probe_error_name(glGetError()));
    primitive_number = 0;
}

static void pass_end(void)
{
    GLint hits = glRenderMode(GL_RENDER);
    printf("  hits: %d, error %s\n", hits, probe_error_name(glGetError()));
    print_hits(sb, hits, SB_SIZE);
}

/* A quad of side s at (x, y, z), drawn by the rank whose turn it is. */
static void quad(float x, float y, float z, float s)
{
    if (!select_mine(primitive_number++))
        return;
    glBegin(GL_QUADS);
    glVertex3f(x, y, z);
    glVertex3f(x + s, y, z);
    glVertex3f(x + s, y + s, z);
    glVertex3f(x, y + s, z);
    glEnd();
}

/* The projection gluPickMatrix(px, py, w, h, viewport) then gluPerspective-like
 * frustum would give. */
static void pick_projection(double px, double py, double w, double h)
{
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glTranslated((vp[2] - 2 * (px - vp[0])) / w, (vp[3] - 2 * (py - vp[1])) / h, 0);
    glScaled(vp[2] / w, vp[3] / h, 1);
    glFrustum(-1, 1, -0.75, 0.75, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Three groups of parts; part k of group g is a quad at its own place and depth.
 * Group 2's parts are several quads each (drawn by several ranks). */
static void scene(void)
{
    glInitNames();
    for (GLuint g = 0; g < 3; g++) {
        glPushName(100 + g);
        for (GLuint k = 0; k < 3; k++) {
            glPushName(k);
            const float x = -3.0f + 2.2f * (float)k, y = -2.0f + 1.6f * (float)g;
            const float z = -4.0f - 1.5f * (float)k - 0.5f * (float)g;
            quad(x, y, z, 1.5f);
            if (g == 2) {
                quad(x + 0.25f, y + 0.25f, z - 2.0f, 1.0f);
                quad(x + 0.5f, y + 0.5f, z + 1.0f, 0.5f);
            }
            glPopName();
        }
        glPopName();
    }
    /* A quad wholly in front of everything, without names of its own. */
    quad(-0.5f, -0.5f, -1.5f, 0.2f);
}

int main(void)
{
    OSMesaContext ctx = probe_context(64, 48);
    GLint v;
    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &v);
    probe_int("GL_MAX_NAME_STACK_DEPTH is 64 (Mesa's)", v == 64);

    /* The whole window, then regions of a few pixels. */
    static const double regions[][4] = {
        {32, 24, 64, 48}, {32, 24, 4, 4}, {10, 10, 6, 6}, {50, 40, 3, 3}, {20, 36, 10, 4},
        {33, 25, 1, 1},
    };
    for (size_t i = 0; i < sizeof regions / sizeof regions[0]; i++) {
        char what[96];
        snprintf(what, sizeof what, "pick at (%g, %g), %g x %g", regions[i][0], regions[i][1],
                 regions[i][2], regions[i][3]);
        pick_projection(regions[i][0], regions[i][1], regions[i][2], regions[i][3]);
        pass_begin(what);
        scene();
        pass_end();
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    pass_begin("depths in one record, misses");
    glInitNames();
    glPushName(1);
    quad(-0.5f, -0.5f, -1.0f, 0.5f);  /* window z 0 */
    quad(-0.5f, -0.5f, 0.0f, 0.5f);   /* 0.5 */
    quad(-0.5f, -0.5f, 0.3f, 0.5f);   /* 0.65 */
    glLoadName(2);
    quad(2.0f, 2.0f, 0.0f, 0.5f);     /* outside */
    quad(-0.5f, -0.5f, 1.5f, 0.5f);   /* behind the far plane */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    quad(-0.5f, -0.5f, 0.0f, 0.5f);   /* culled */
    glDisable(GL_CULL_FACE);
    glLoadName(3);
    quad(-1.5f, -1.5f, -0.6f, 2.0f);  /* clipped, z 0.2 */
    glLoadName(4);
    if (select_mine(primitive_number++)) {
        glBegin(GL_LINES); /* a line crossing the near plane: z from 0 */
        glVertex3f(0.0f, 0.0f, -2.0f);
        glVertex3f(0.5f, 0.5f, 0.5f);
        glEnd();
    }
    glLoadName(5);
    if (select_mine(primitive_number++)) {
        glBegin(GL_POINTS);
        glVertex3f(0.25f, 0.25f, -0.2f);
        glVertex3f(3.0f, 0.25f, 0.2f); /* outside */
        glEnd();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glLoadName(6);
    quad(-0.2f, -0.2f, 0.4f, 0.1f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    pass_end();

    pass_begin("polygon offset (no effect on hits), two-sided lighting, arrays");
    glInitNames();
    glPushName(1);
    glPolygonOffset(4, 8);
    glEnable(GL_POLYGON_OFFSET_FILL);
    quad(-0.5f, -0.5f, 0.0f, 0.5f);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glLoadName(2);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    quad(-0.5f, -0.5f, 0.2f, 0.5f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glDisable(GL_LIGHTING);
    glLoadName(3);
    if (select_mine(primitive_number++)) {
        static const GLfloat strip[] = {-0.5f, -0.5f, 0.1f, 0.5f, -0.5f, 0.3f,
                                        -0.5f, 0.5f, -0.1f, 0.5f, 0.5f, 0.4f};
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, strip);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glDisableClientState(GL_VERTEX_ARRAY);
    }
    pass_end();

    pass_begin("nested names, a hit without names");
    glInitNames();
    quad(-0.5f, -0.5f, 0.1f, 0.5f);
    glPushName(7);
    quad(-0.5f, -0.5f, 0.2f, 0.5f);
    glPushName(8);
    quad(-0.5f, -0.5f, 0.3f, 0.5f);
    glPushName(9);
    glPopName(); /* a record for 7 8, none for 7 8 9 */
    glPopName();
    glPopName();
    quad(-0.5f, -0.5f, 0.4f, 0.5f);
    pass_end();

    pass_begin("name-stack errors keep the open hit");
    glInitNames();
    quad(-0.5f, -0.5f, 0.0f, 0.5f);
    glPopName();
    probe_error("  glPopName on an empty stack");
    glLoadName(3);
    probe_error("  glLoadName on an empty stack");
    quad(-0.5f, -0.5f, 0.5f, 0.5f);
    for (GLuint i = 0; i < 64; i++)
        glPushName(i);
    quad(-0.5f, -0.5f, -0.5f, 0.5f);
    glPushName(64);
    probe_error("  glPushName on a full stack");
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    probe_int("  depth", v);
    quad(-0.5f, -0.5f, 0.25f, 0.5f);
    glInitNames();
    pass_end();

    pass_begin("names from a display list");
    {
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glLoadName(42);
        glPushName(43);
        glEndList();
        glInitNames();
        glPushName(41);
        quad(-0.5f, -0.5f, 0.0f, 0.5f);
        glCallList(list);
        quad(-0.5f, -0.5f, 0.2f, 0.5f);
        glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
        probe_int("  depth after the list", v);
        glDeleteLists(list, 1);
    }
    pass_end();

    printf("== GL_SELECT to GL_SELECT\n");
    glSelectBuffer(SB_SIZE, sb);
    glRenderMode(GL_SELECT);
    primitive_number = 0;
    glPushName(5);
    quad(-0.5f, -0.5f, 0.0f, 0.5f);
    GLint hits = glRenderMode(GL_SELECT);
    printf("  hits %d:\n", hits);
    print_hits(sb, hits, SB_SIZE);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    probe_int("  depth after", v);
    quad(-0.5f, -0.5f, 0.0f, 0.5f);
    hits = glRenderMode(GL_RENDER);
    printf("  then hits %d (a hit without names)\n", hits);
    print_hits(sb, hits, SB_SIZE);

    printf("== overflow\n");
    {
        GLuint small[12];
        for (int i = 0; i < 12; i++)
            small[i] = 0xdeadbeefu;
        glSelectBuffer(6, small);
        glRenderMode(GL_SELECT);
        primitive_number = 0;
        glInitNames();
        glPushName(1);
        quad(-0.5f, -0.5f, 0.0f, 0.5f);
        glPushName(2);
        quad(-0.5f, -0.5f, 0.5f, 0.5f);
        glPushName(3);
        hits = glRenderMode(GL_RENDER);
        printf("  glRenderMode: %d, error %s\n", hits, probe_error_name(glGetError()));
        printf("  buffer: %u %.5f %.5f %u | %u %.5f | %x\n", small[0], small[1] / 4294967295.0,
               small[2] / 4294967295.0, small[3], small[4], small[5] / 4294967295.0, small[6]);
        glSelectBuffer(7, small);
        glRenderMode(GL_SELECT);
        primitive_number = 0;
        glInitNames();
        glPushName(1);
        quad(-0.5f, -0.5f, 0.0f, 0.5f);
        glPushName(2);
        quad(-0.5f, -0.5f, 0.5f, 0.5f);
        printf("  exactly full: %d\n", glRenderMode(GL_RENDER));
        probe_error("  overflow");
    }

    probe_error("end");
    probe_done(ctx);
    return 0;
}
