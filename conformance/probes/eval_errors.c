/* Probe: evaluators (GL 1.1 sections 5.1, 6.1.8): the initial maps, enables and grids;
 * glGetMap{d,f,i}v of GL_COEFF, GL_ORDER and GL_DOMAIN (the integer form rounding);
 * every error rule of glMap1, glMap2, glMapGrid, glEvalMesh and glGetMap, also inside
 * glBegin/glEnd and compiled into display lists; a glMap compiled into a list keeping
 * the points it was given; glPushAttrib with GL_EVAL_BIT and GL_ENABLE_BIT (the control
 * points are in neither); glGet of the grids, GL_MAX_EVAL_ORDER and the enables; and
 * the current colour, normal and texture coordinates left as they were by evaluation.
 * (Mesa 22 loses the current alpha to evaluation after glColor3f, and takes glMap2 of
 * NULL points: docs/differences.md; the colour here is set with glColor4f.) */
#include <stdio.h>
#include <string.h>

#include "probe.h"

static const GLenum targets[] = {
    GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4,
};
enum { TARGETS = sizeof targets / sizeof targets[0] };

static void print_map(GLenum target)
{
    GLint order[2] = {-1, -1};
    GLfloat domain[4] = {-9, -9, -9, -9};
    GLfloat coeff[64];
    glGetMapiv(target, GL_ORDER, order);
    glGetMapfv(target, GL_DOMAIN, domain);
    const int two = target >= GL_MAP2_COLOR_4;
    const int n = order[0] * (two ? order[1] : 1);
    printf("  map 0x%04x: order %d", target, order[0]);
    if (two)
        printf(" x %d", order[1]);
    printf(", domain %g %g", (double)domain[0], (double)domain[1]);
    if (two)
        printf(" %g %g", (double)domain[2], (double)domain[3]);
    if (n > 0 && n <= 16) {
        memset(coeff, 0, sizeof coeff);
        glGetMapfv(target, GL_COEFF, coeff);
        printf(", coeff");
        for (int i = 0; i < n * 4 && i < 64; i++)
            printf(" %g", (double)coeff[i]);
    }
    printf("\n");
}

static void print_state(const char *when)
{
    printf("%s:\n  enabled:", when);
    for (int t = 0; t < TARGETS; t++)
        printf(" %d", glIsEnabled(targets[t]));
    printf(", auto normal %d\n", glIsEnabled(GL_AUTO_NORMAL));
    GLint seg1, seg2[2];
    GLfloat dom1[2], dom2[4];
    GLint idom2[4];
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &seg1);
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, seg2);
    glGetFloatv(GL_MAP1_GRID_DOMAIN, dom1);
    glGetFloatv(GL_MAP2_GRID_DOMAIN, dom2);
    glGetIntegerv(GL_MAP2_GRID_DOMAIN, idom2);
    printf("  grid1 %d over %g %g; grid2 %d x %d over %g %g %g %g (as integers %d %d %d %d)\n",
           seg1, (double)dom1[0], (double)dom1[1], seg2[0], seg2[1], (double)dom2[0],
           (double)dom2[1], (double)dom2[2], (double)dom2[3], idom2[0], idom2[1], idom2[2],
           idom2[3]);
    GLboolean b = GL_FALSE;
    glGetBooleanv(GL_MAP2_VERTEX_3, &b);
    printf("  glGetBooleanv(GL_MAP2_VERTEX_3) = %d\n", b);
    probe_error("  queries");
}

/* A map's points with the stride and count that each map call below expects. */
static const GLfloat points[64] = {1.5f, -1.5f, 2.4f, -2.6f, 0.5f, 7.0f, 8.0f, 9.0f,
                                   10.0f, 11.0f, 12.0f, 13.0f, 14.0f, 15.0f, 16.0f, 17.0f,
                                   18.0f, 19.0f, 20.0f, 21.0f, 22.0f, 23.0f, 24.0f, 25.0f};

int main(void)
{
    OSMesaContext ctx = probe_context(16, 16);
    GLint max_order = 0;
    glGetIntegerv(GL_MAX_EVAL_ORDER, &max_order);
    printf("GL_MAX_EVAL_ORDER >= 8: %d\n", max_order >= 8);
    printf("initial maps:\n");
    for (int t = 0; t < TARGETS; t++)
        print_map(targets[t]);
    print_state("initial");
    probe_error("initial");

    /* glMap1: each rule broken alone. */
    glMap1f(BAD_ENUM, 0.0f, 1.0f, 3, 2, points);
    probe_error("glMap1f of a bad target");
    glMap1f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 2, points);
    probe_error("glMap1f of a GL_MAP2 target");
    glMap1f(GL_MAP1_VERTEX_3, 0.5f, 0.5f, 3, 2, points);
    probe_error("glMap1f with u1 == u2");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 0, points);
    probe_error("glMap1f of order 0");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, max_order + 1, points);
    probe_error("glMap1f of order GL_MAX_EVAL_ORDER + 1");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 2, 2, points);
    probe_error("glMap1f of stride 2 for 3 components");
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 3, 2, points);
    probe_error("glMap1f of stride 3 for 4 components");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, -3, 2, points);
    probe_error("glMap1f of stride -3");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, NULL);
    probe_error("glMap1f of NULL points");
    glBegin(GL_POINTS);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, points);
    glEnd();
    probe_error("glMap1f inside glBegin/glEnd");
    print_map(GL_MAP1_VERTEX_3);

    /* glMap2. */
    glMap2f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, points);
    probe_error("glMap2f of a GL_MAP1 target");
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 2.0f, 2.0f, 3, 2, points);
    probe_error("glMap2f with v1 == v2");
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 0, points);
    probe_error("glMap2f of vorder 0");
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, max_order + 1, 0.0f, 1.0f, 3, 2, points);
    probe_error("glMap2f of uorder GL_MAX_EVAL_ORDER + 1");
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 2, 2, points);
    probe_error("glMap2f of vstride 2 for 3 components");
    glMap2f(GL_MAP2_NORMAL, 0.0f, 1.0f, 1, 2, 0.0f, 1.0f, 3, 2, points);
    probe_error("glMap2f of ustride 1 for 3 components");
    glBegin(GL_TRIANGLES);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, points);
    glEnd();
    probe_error("glMap2f inside glBegin/glEnd");
    print_map(GL_MAP2_VERTEX_3);

    /* Valid maps: strides with gaps, u-major packing, the double forms. */
    glMap1f(GL_MAP1_TEXTURE_COORD_2, -1.0f, 3.0f, 5, 3, points);
    probe_error("glMap1f of 3 points 5 floats apart");
    print_map(GL_MAP1_TEXTURE_COORD_2);
    glMap2f(GL_MAP2_COLOR_4, 1.0f, 0.0f, 4, 2, 0.0f, 2.0f, 8, 3, points);
    probe_error("glMap2f of 2 x 3 points, ustride 4, vstride 8");
    print_map(GL_MAP2_COLOR_4);
    const GLdouble dpoints[6] = {0.25, 1.75, -0.5, 2.5, 3.5, -4.5};
    glMap1d(GL_MAP1_INDEX, 2.0, -2.0, 2, 3, dpoints);
    probe_error("glMap1d of 3 points 2 apart");
    print_map(GL_MAP1_INDEX);
    glMap2d(GL_MAP2_TEXTURE_COORD_1, 0.0, 0.5, 1, 2, 0.0, 0.25, 2, 3, dpoints);
    probe_error("glMap2d of 2 x 3 points, ustride 1, vstride 2");
    print_map(GL_MAP2_TEXTURE_COORD_1);
    GLint iv[8];
    GLdouble dv[8];
    memset(iv, 0, sizeof iv);
    glGetMapiv(GL_MAP1_TEXTURE_COORD_2, GL_COEFF, iv);
    printf("glGetMapiv GL_COEFF: %d %d %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3], iv[4], iv[5]);
    glGetMapiv(GL_MAP2_COLOR_4, GL_DOMAIN, iv);
    printf("glGetMapiv GL_DOMAIN: %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    glGetMapiv(GL_MAP2_COLOR_4, GL_ORDER, iv);
    printf("glGetMapiv GL_ORDER: %d %d\n", iv[0], iv[1]);
    glGetMapdv(GL_MAP1_INDEX, GL_COEFF, dv);
    printf("glGetMapdv GL_COEFF: %g %g %g\n", dv[0], dv[1], dv[2]);
    glGetMapdv(GL_MAP1_INDEX, GL_DOMAIN, dv);
    printf("glGetMapdv GL_DOMAIN: %g %g\n", dv[0], dv[1]);
    probe_error("glGetMap of valid maps");

    /* glGetMap's errors. */
    GLfloat fv[4];
    glGetMapfv(BAD_ENUM, GL_ORDER, fv);
    probe_error("glGetMapfv of a bad target");
    glGetMapfv(GL_MAP1_VERTEX_3, BAD_ENUM, fv);
    probe_error("glGetMapfv of a bad query");
    glGetMapiv(GL_MAP2_VERTEX_4, GL_MAP2_VERTEX_4, iv);
    probe_error("glGetMapiv of a target as the query");
    glBegin(GL_POINTS);
    glGetMapfv(GL_MAP1_VERTEX_3, GL_ORDER, fv);
    glEnd();
    probe_error("glGetMapfv inside glBegin/glEnd");

    /* glMapGrid and glEvalMesh. */
    glMapGrid1f(0, 0.0f, 1.0f);
    probe_error("glMapGrid1f of 0 segments");
    glMapGrid1d(-4, 0.0, 1.0);
    probe_error("glMapGrid1d of -4 segments");
    glMapGrid2f(3, 0.0f, 1.0f, 0, 0.0f, 1.0f);
    probe_error("glMapGrid2f of vn 0");
    glMapGrid2d(-1, 0.0, 1.0, 3, 0.0, 1.0);
    probe_error("glMapGrid2d of un -1");
    glBegin(GL_LINES);
    glMapGrid1f(5, 0.0f, 1.0f);
    glEnd();
    probe_error("glMapGrid1f inside glBegin/glEnd");
    glMapGrid1f(7, 2.5f, -1.5f);
    glMapGrid2d(4, -1.5, 0.5, 9, 3.0, 2.5);
    probe_error("glMapGrid of valid grids");
    glEvalMesh1(GL_FILL, 0, 1);
    probe_error("glEvalMesh1 of GL_FILL");
    glEvalMesh1(BAD_ENUM, 0, 1);
    probe_error("glEvalMesh1 of a bad mode");
    glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1);
    probe_error("glEvalMesh2 of GL_TRIANGLES");
    glEvalMesh2(GL_FILL, 1, 0, 5, -5);
    probe_error("glEvalMesh2 of empty ranges");
    glBegin(GL_POINTS);
    glEvalMesh2(GL_POINT, 0, 1, 0, 1);
    glEnd();
    probe_error("glEvalMesh2 inside glBegin/glEnd");
    glEvalCoord1f(0.5f);
    glEvalCoord2d(0.5, 0.5);
    glEvalPoint1(3);
    glEvalPoint2(1, 2);
    probe_error("glEvalCoord and glEvalPoint outside glBegin/glEnd");
    glEnable(GL_AUTO_NORMAL);
    for (int t = 0; t < TARGETS; t += 2)
        glEnable(targets[t]);
    glEnable(BAD_ENUM);
    probe_error("glEnable of a bad cap");
    print_state("after the grids and enables");

    /* Evaluation leaves the current values. */
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glTexCoord4f(0.5f, 0.25f, 0.125f, 2.0f);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_NORMAL);
    glEnable(GL_MAP2_TEXTURE_COORD_4);
    glBegin(GL_POINTS);
    glEvalCoord2f(0.3f, 0.6f);
    glEvalPoint2(1, 1);
    glEnd();
    glEvalMesh2(GL_FILL, 0, 2, 0, 2);
    GLfloat c[4], n[3], tc[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    glGetFloatv(GL_CURRENT_NORMAL, n);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc);
    printf("current after evaluation: colour %g %g %g %g, normal %g %g %g, texcoord %g %g %g %g\n",
           (double)c[0], (double)c[1], (double)c[2], (double)c[3], (double)n[0], (double)n[1],
           (double)n[2], (double)tc[0], (double)tc[1], (double)tc[2], (double)tc[3]);
    probe_error("evaluation");

    /* Attribute groups: GL_EVAL_BIT holds the enables and grids, GL_ENABLE_BIT the
     * enables; neither the control points. */
    glPushAttrib(GL_EVAL_BIT);
    for (int t = 0; t < TARGETS; t++)
        glDisable(targets[t]);
    glDisable(GL_AUTO_NORMAL);
    glMapGrid1f(2, 0.0f, 4.0f);
    glMapGrid2f(5, 1.0f, 2.0f, 6, 3.0f, 4.0f);
    glMap1f(GL_MAP1_VERTEX_4, 5.0f, 6.0f, 4, 2, points);
    print_state("inside a GL_EVAL_BIT push");
    glPopAttrib();
    print_state("after its pop");
    print_map(GL_MAP1_VERTEX_4);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_MAP1_COLOR_4);
    glEnable(GL_MAP1_INDEX);
    glDisable(GL_AUTO_NORMAL);
    glMapGrid1f(3, 1.0f, 2.0f);
    glPopAttrib();
    print_state("after a GL_ENABLE_BIT push and pop");

    /* Display lists: errors at execution; a compiled glMap keeps its points. */
    GLuint list = glGenLists(8);
    BAD_CALL(list, "glMap1f of order 0", glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 0, points));
    BAD_CALL(list + 1, "glMap2f of a bad target",
             glMap2f(BAD_ENUM, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, points));
    BAD_CALL(list + 2, "glMapGrid2f of un 0", glMapGrid2f(0, 0.0f, 1.0f, 2, 0.0f, 1.0f));
    BAD_CALL(list + 3, "glEvalMesh2 of a bad mode", glEvalMesh2(BAD_ENUM, 0, 1, 0, 1));
    GLfloat mutable_points[6] = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f};
    glNewList(list + 4, GL_COMPILE);
    glMap1f(GL_MAP1_NORMAL, 0.0f, 2.0f, 3, 2, mutable_points);
    glMapGrid1f(11, 0.0f, 2.0f);
    glEvalMesh1(GL_LINE, 0, 11);
    glEndList();
    probe_error("compiling glMap1f, glMapGrid1f, glEvalMesh1");
    print_map(GL_MAP1_NORMAL);
    print_state("after compiling (not executed)");
    mutable_points[0] = -100.0f;
    glMap1f(GL_MAP1_NORMAL, 0.0f, 1.0f, 3, 1, mutable_points);
    glCallList(list + 4);
    probe_error("calling it");
    print_map(GL_MAP1_NORMAL);
    print_state("after calling it");
    glBegin(GL_POINTS);
    glCallList(list + 4);
    glEnd();
    probe_error("calling it inside glBegin/glEnd");
    glNewList(list + 5, GL_COMPILE_AND_EXECUTE);
    glPushAttrib(GL_EVAL_BIT);
    glMapGrid1f(13, -1.0f, 1.0f);
    glEndList();
    print_state("after GL_COMPILE_AND_EXECUTE of a push and a glMapGrid1f");
    glPopAttrib();
    glCallList(list + 5);
    glPopAttrib();
    print_state("after calling it and popping");
    glDeleteLists(list, 8);
    probe_error("end");
    probe_done(ctx);
    return 0;
}
