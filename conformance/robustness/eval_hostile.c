/* Hostile input to the evaluators, PGL alone: NULL for every pointer argument, meshes
 * and grid indices at the ends of the integer range, the largest maps compiled into a
 * list many times. The pass condition: no crash, no sanitizer report, the GL error said
 * (none for NULL vectors, which hold no values; GL_INVALID_VALUE for NULL points;
 * GL_OUT_OF_MEMORY for a mesh of more vertices than PGL evaluates in one call), and a
 * frame that still finishes. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>

static int failures;

static void expect(GLenum wanted, const char *what)
{
    GLenum e = glGetError();
    if (e != wanted) {
        printf("FAIL: %s: error 0x%04x, wanted 0x%04x\n", what, (unsigned)e, (unsigned)wanted);
        failures++;
    }
}

int main(void)
{
    enum { S = 32 };
    static unsigned char buffer[S * S * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, S, S)) {
        printf("FAIL: no context\n");
        return 1;
    }
    static GLfloat big[30 * 30 * 4];
    for (int i = 0; i < 30 * 30 * 4; i++)
        big[i] = (float)(i % 7) * 0.1f - 0.3f;
    glMap2f(GL_MAP2_VERTEX_4, 0.0f, 1.0f, 120, 30, 0.0f, 1.0f, 4, 30, big);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 120, 30, 0.0f, 1.0f, 4, 30, big);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_AUTO_NORMAL);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 30, big);
    glEnable(GL_MAP1_VERTEX_3);
    expect(GL_NO_ERROR, "the largest maps");

    glEvalCoord1fv(NULL);
    glEvalCoord1dv(NULL);
    glEvalCoord2fv(NULL);
    glEvalCoord2dv(NULL);
    glBegin(GL_POINTS);
    glEvalCoord1fv(NULL);
    glEvalCoord2dv(NULL);
    glEnd();
    glGetMapfv(GL_MAP2_VERTEX_4, GL_COEFF, NULL);
    glGetMapdv(GL_MAP2_VERTEX_4, GL_DOMAIN, NULL);
    glGetMapiv(GL_MAP2_VERTEX_4, GL_ORDER, NULL);
    expect(GL_NO_ERROR, "NULL vectors");
    glMap1d(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, NULL);
    expect(GL_INVALID_VALUE, "glMap1d of NULL");
    glMap2d(GL_MAP2_VERTEX_3, 0.0, 1.0, 6, 2, 0.0, 1.0, 3, 2, NULL);
    expect(GL_INVALID_VALUE, "glMap2d of NULL");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, INT_MIN, 2, big);
    expect(GL_INVALID_VALUE, "glMap1f of stride INT_MIN");
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, INT_MAX, 0.0f, 1.0f, 3, INT_MIN, big);
    expect(GL_INVALID_VALUE, "glMap2f of orders INT_MAX, INT_MIN");

    /* Meshes at the ends of the integer range: refused before any vertex is made. */
    glMapGrid2f(INT_MAX, 0.0f, 1.0f, INT_MAX, 0.0f, 1.0f);
    glMapGrid1f(INT_MAX, 0.0f, 1.0f);
    glEvalMesh1(GL_POINT, INT_MIN, INT_MAX);
    expect(GL_OUT_OF_MEMORY, "glEvalMesh1 over the whole integer range");
    glEvalMesh2(GL_FILL, INT_MIN, INT_MAX, INT_MIN, INT_MAX);
    expect(GL_OUT_OF_MEMORY, "glEvalMesh2(GL_FILL) over the whole range");
    glEvalMesh2(GL_LINE, 0, 100000, 0, 100000);
    expect(GL_OUT_OF_MEMORY, "glEvalMesh2(GL_LINE) of 10^10 points");
    glEvalMesh2(GL_POINT, INT_MAX, INT_MAX, INT_MIN, INT_MIN);
    expect(GL_NO_ERROR, "glEvalMesh2 of one point at the range's corners");
    glBegin(GL_POINTS);
    glEvalPoint1(INT_MIN);
    glEvalPoint2(INT_MAX, INT_MIN);
    glEvalCoord2f(1e30f, -1e30f);
    glEnd();
    expect(GL_NO_ERROR, "grid points and coordinates far outside the domain");
    /* A 30 x 30 map 2000 times in one list, then a mesh of it. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    for (int i = 0; i < 2000; i++)
        glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 120, 30, 0.0f, 1.0f, 4, 30, big);
    glMapGrid2f(40, 0.0f, 1.0f, 40, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 40, 0, 40);
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);
    expect(GL_NO_ERROR, "a list of 2000 large maps");
    glFinish();
    expect(GL_NO_ERROR, "the frame");
    OSMesaDestroyContext(ctx);
    if (failures)
        return 1;
    printf("evaluators under hostile input: all checks passed\n");
    return 0;
}
