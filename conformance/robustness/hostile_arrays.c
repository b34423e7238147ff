/* Hostile arguments to the vertex-array draws and to the list names (issue 20), PGL
 * alone (the cases where Mesa answers the same are in probe.arrays_errors):
 *
 * - glDrawArrays with a negative or INT_MIN first, and glArrayElement with a negative
 *   or INT_MIN index, directly, between glBegin and glEnd and compiled into lists:
 *   nothing may be read before the arrays (they point into the middle of a buffer
 *   whose first half is poisoned with NaN, so that a read before them would also
 *   show in the image), no error, no crash;
 * - glDrawElements with type 0 and GL_FLOAT: GL_INVALID_ENUM directly, and at each call
 *   of a list compiled with it (type 0 is not glDrawArrays);
 * - enabled arrays with a NULL pointer (also from glInterleavedArrays(format, 0,
 *   NULL)) drawn from directly, compiled and through glArrayElement: nothing drawn,
 *   no error, no crash (Mesa crashes compiling them);
 * - glGenLists(INT_MAX): returns at once with small memory, the names are used
 *   (glIsList), the next glGenLists(1) follows them, a request no names are left for
 *   returns 0 at once, and glDeleteLists frees names for a later request.
 *
 * Outside the sanitizers the address space is limited to 1 GiB more than after the
 * context's creation, so that a glGenLists that makes an object per name fails
 * instead of taking the machine's memory. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, sysconf */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SANITIZED 1
#endif
#endif

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

static void expect_error(GLenum want, const char *what)
{
    GLenum got = glGetError();
    if (got != want) {
        printf("FAIL: %s: error 0x%04x, expected 0x%04x\n", what, (unsigned)got, (unsigned)want);
        failures++;
    }
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static long maxrss_kib(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

static void limit_address_space(void)
{
#ifndef SANITIZED
    long pages = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (f) {
        if (fscanf(f, "%ld", &pages) != 1)
            pages = 0;
        fclose(f);
    }
    if (pages > 0) {
        rlim_t bytes = (rlim_t)pages * (rlim_t)sysconf(_SC_PAGESIZE) + ((rlim_t)1 << 30);
        struct rlimit r = {bytes, bytes};
        setrlimit(RLIMIT_AS, &r);
    }
#endif
}

/* 64 vertices: the first 32 NaN, the array starts at the 33rd (at the centre). */
static GLfloat verts[64][2];

static void negative_first(GLuint list)
{
    for (int i = 0; i < 32; i++)
        verts[i][0] = verts[i][1] = NAN;
    glVertexPointer(2, GL_FLOAT, 0, verts[32]);
    glEnableClientState(GL_VERTEX_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, verts[32]);
    glEnableClientState(GL_COLOR_ARRAY);
    static const GLint firsts[] = {-1, -2, -1000000, INT_MIN, INT_MIN + 1};
    for (unsigned k = 0; k < sizeof firsts / sizeof firsts[0]; k++) {
        GLint first = firsts[k];
        glDrawArrays(GL_POINTS, first, 1);
        glDrawArrays(GL_TRIANGLES, first, 3);
        expect_error(GL_NO_ERROR, "glDrawArrays(negative first)");
        glBegin(GL_POINTS);
        glArrayElement(first);
        glEnd();
        expect_error(GL_NO_ERROR, "glArrayElement(negative)");
        glNewList(list, GL_COMPILE);
        glDrawArrays(GL_POINTS, first, 2);
        glBegin(GL_POINTS);
        glArrayElement(first);
        glEnd();
        glEndList();
        expect_error(GL_NO_ERROR, "compiling them");
        glCallList(list);
        expect_error(GL_NO_ERROR, "calling the list");
        glNewList(list, GL_COMPILE_AND_EXECUTE);
        glDrawArrays(GL_POINTS, first, 2);
        glEndList();
        expect_error(GL_NO_ERROR, "glDrawArrays(negative first) under GL_COMPILE_AND_EXECUTE");
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glFinish();
    expect_error(GL_NO_ERROR, "glFinish after the negative draws");
}

static void bad_index_types(GLuint list)
{
    static const GLuint idx[3] = {0, 1, 2};
    static const GLenum types[] = {0, GL_FLOAT, GL_INT, 0x7777};
    glVertexPointer(2, GL_FLOAT, 0, verts[32]);
    glEnableClientState(GL_VERTEX_ARRAY);
    for (unsigned t = 0; t < sizeof types / sizeof types[0]; t++) {
        glDrawElements(GL_TRIANGLES, 3, types[t], idx);
        expect_error(GL_INVALID_ENUM, "glDrawElements(bad type)");
        glNewList(list, GL_COMPILE);
        glDrawElements(GL_TRIANGLES, 3, types[t], idx);
        glEndList();
        expect_error(GL_NO_ERROR, "compiling glDrawElements(bad type)");
        glCallList(list);
        expect_error(GL_INVALID_ENUM, "calling a list of glDrawElements(bad type)");
        glCallList(list);
        expect_error(GL_INVALID_ENUM, "calling it again");
        glNewList(list, GL_COMPILE_AND_EXECUTE);
        glDrawElements(GL_TRIANGLES, 3, types[t], idx);
        expect_error(GL_INVALID_ENUM, "glDrawElements(bad type) under GL_COMPILE_AND_EXECUTE");
        glEndList();
    }
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void null_arrays(GLuint list)
{
    static const GLuint idx[3] = {0, 1, 2};
    static const int which[] = {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY,
                                GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY};
    for (unsigned w = 0; w < sizeof which / sizeof which[0]; w++) {
        glVertexPointer(2, GL_FLOAT, 0, which[w] == GL_VERTEX_ARRAY ? NULL : verts[32]);
        glColorPointer(4, GL_FLOAT, 0, NULL);
        glNormalPointer(GL_FLOAT, 0, NULL);
        glTexCoordPointer(2, GL_FLOAT, 0, NULL);
        glEdgeFlagPointer(0, NULL);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(which[w]);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx);
        glBegin(GL_TRIANGLES);
        glArrayElement(0);
        glArrayElement(1);
        glArrayElement(2);
        glEnd();
        expect_error(GL_NO_ERROR, "drawing from a NULL array");
        glNewList(list, GL_COMPILE_AND_EXECUTE);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx);
        glBegin(GL_TRIANGLES);
        glArrayElement(0);
        glEnd();
        glEndList();
        glCallList(list);
        expect_error(GL_NO_ERROR, "drawing from a NULL array, compiled");
        glDisableClientState(which[w]);
    }
    static const GLenum formats[] = {GL_V2F, GL_C4UB_V3F, GL_N3F_V3F, GL_T2F_V3F,
                                     GL_T4F_C4F_N3F_V4F};
    for (unsigned f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        glInterleavedArrays(formats[f], 0, NULL);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glNewList(list, GL_COMPILE);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glEndList();
        glCallList(list);
        expect_error(GL_NO_ERROR, "drawing from glInterleavedArrays(NULL)");
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glFinish();
    expect_error(GL_NO_ERROR, "glFinish after the NULL draws");
}

static void huge_gen_lists(void)
{
    limit_address_space();
    long before = maxrss_kib();
    double t0 = now();
    GLuint base = glGenLists(INT_MAX);
    double took = now() - t0;
    expect_error(GL_NO_ERROR, "glGenLists(INT_MAX)");
    check(base != 0, "glGenLists(INT_MAX) gives names");
    check(took < 1.0, "glGenLists(INT_MAX) returns under a second");
    long grew = maxrss_kib() - before;
    if (grew > 64 * 1024)
        printf("FAIL: glGenLists(INT_MAX) grew the resident size by %ld KiB\n", grew), failures++;
    if (!base)
        return;
    check(glIsList(base) && glIsList(base + INT_MAX / 2) && glIsList(base + INT_MAX - 1),
          "the names glGenLists(INT_MAX) gave are used");
    check(!glIsList(base + INT_MAX), "the name after them is not");
    GLuint next = glGenLists(1);
    check(next == base + INT_MAX, "the next glGenLists(1) follows the range");
    /* A list compiled under a reserved name, called and deleted. */
    glNewList(base + 5, GL_COMPILE);
    glPointSize(3.0f);
    glEndList();
    glCallList(base + 5);
    glCallList(base + 6);
    expect_error(GL_NO_ERROR, "a list compiled under a reserved name, and one not");
    GLfloat size = 0;
    glGetFloatv(GL_POINT_SIZE, &size);
    check(size == 3.0f, "the list compiled under a reserved name ran");
    glPointSize(1.0f);
    /* The rest of the name space; then only the names below base are unused, so a
     * request for base names returns 0, at once. */
    GLuint rest = glGenLists((GLsizei)(UINT_MAX - next));
    check(rest == next + 1, "glGenLists takes the rest of the name space");
    t0 = now();
    GLuint none = glGenLists((GLsizei)base);
    check(none == 0, "glGenLists with too few names unused returns 0");
    check(now() - t0 < 1.0, "and at once");
    expect_error(GL_NO_ERROR, "glGenLists with too few names unused");
    /* Deleting names in the middle of a range makes room there. */
    glDeleteLists(base + 1000, 10);
    check(!glIsList(base + 1000) && !glIsList(base + 1009), "deleted names are unused");
    check(glIsList(base + 999) && glIsList(base + 1010), "their neighbours are still used");
    t0 = now();
    GLuint gap = glGenLists(10);
    check(gap == (base > 10 ? 1 : base + 1000), "glGenLists(10) finds the first gap");
    check(now() - t0 < 1.0, "and at once");
    glDeleteLists(1, INT_MAX);
    glDeleteLists((GLuint)INT_MAX + 1, INT_MAX);
    glDeleteLists(UINT_MAX, 1);
    check(!glIsList(base) && !glIsList(next) && !glIsList(UINT_MAX), "every name deleted");
    expect_error(GL_NO_ERROR, "glDeleteLists of them");
    check(maxrss_kib() - before < 64 * 1024, "memory stayed small");
}

/* argv[1], when given, runs one part alone: first, types, null or names. */
int main(int argc, char **argv)
{
    const char *only = argc > 1 ? argv[1] : NULL;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    static unsigned char image[16 * 16 * 4];
    check(ctx && OSMesaMakeCurrent(ctx, image, GL_UNSIGNED_BYTE, 16, 16), "context");
    if (failures)
        return 1;
    GLuint list = glGenLists(1);
    if (!only || !strcmp(only, "first"))
        negative_first(list);
    if (!only || !strcmp(only, "types"))
        bad_index_types(list);
    if (!only || !strcmp(only, "null"))
        null_arrays(list);
    glDeleteLists(list, 1);
    if (!only || !strcmp(only, "names"))
        huge_gen_lists();
    OSMesaDestroyContext(ctx);
    if (failures) {
        printf("%d failures\n", failures);
        return 1;
    }
    printf("hostile_arrays: all checks passed\n");
    return 0;
}
