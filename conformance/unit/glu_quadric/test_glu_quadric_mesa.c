/* PGL's GLU quadrics against Mesa's libGLU (the SGI sample implementation), call for
 * call. Both libraries draw into this test's own recording GL (glBegin, glEnd,
 * glNormal3f, glTexCoord2f, glVertex3f are defined here, and the static libGLU's
 * quadric code binds to them), so what is compared is exactly what each GLU hands to the
 * GL: the same primitives in the same order, the same attribute calls between them, and
 * every value within 1e-5 (absolute, or relative above 1). Also the GLU_ERROR callback's
 * calls, in their place in the sequence.
 *
 * Every draw style, normal mode, orientation and texture flag, for spheres, cylinders
 * (straight, cones, inverted cones, zero radii), disks (with and without a hole, a hole
 * as wide as the disk) and partial disks (negative and over-full sweeps), at several
 * slice and stack counts including one above the library's cap, and the argument errors.
 *
 * Mesa's GLU reads normals it never computed (uninitialized stack memory) for GLU_FLAT
 * with GLU_SILHOUETTE or GLU_POINT on spheres and cylinders, and for the -z pole of an
 * untextured smooth sphere with more stacks than slices; those normal values (not their
 * places) are left out of the comparison, and the sphere cases keep stacks <= slices.
 * Built against the system headers only; PGL's side is pgl_side_quadric.c. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

GLUquadric *pgltest_gluNewQuadric(void);
void pgltest_gluDeleteQuadric(GLUquadric *);
void pgltest_gluQuadricCallback(GLUquadric *, GLenum, _GLUfuncptr);
void pgltest_gluQuadricDrawStyle(GLUquadric *, GLenum);
void pgltest_gluQuadricNormals(GLUquadric *, GLenum);
void pgltest_gluQuadricOrientation(GLUquadric *, GLenum);
void pgltest_gluQuadricTexture(GLUquadric *, GLboolean);
void pgltest_gluSphere(GLUquadric *, GLdouble, GLint, GLint);
void pgltest_gluCylinder(GLUquadric *, GLdouble, GLdouble, GLdouble, GLint, GLint);
void pgltest_gluDisk(GLUquadric *, GLdouble, GLdouble, GLint, GLint);
void pgltest_gluPartialDisk(GLUquadric *, GLdouble, GLdouble, GLint, GLint, GLdouble,
                            GLdouble);

/* ---- the recording GL ---- */

typedef struct call {
    char op;          /* B(egin) E(nd) N(ormal) T(excoord) V(ertex) X (error callback) */
    unsigned code;    /* the primitive mode or the error */
    float v[3];
} call;

typedef struct tape {
    call *calls;
    size_t count, cap;
} tape;

static tape *recording;

static void record(char op, unsigned code, float a, float b, float c)
{
    tape *t = recording;
    if (!t)
        return;
    if (t->count == t->cap) {
        t->cap = t->cap ? t->cap * 2 : 1024;
        t->calls = realloc(t->calls, t->cap * sizeof *t->calls);
        if (!t->calls)
            abort();
    }
    t->calls[t->count++] = (call){ op, code, { a, b, c } };
}

void glBegin(GLenum mode) { record('B', mode, 0, 0, 0); }
void glEnd(void) { record('E', 0, 0, 0, 0); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { record('N', 0, x, y, z); }
void glTexCoord2f(GLfloat s, GLfloat t) { record('T', 0, s, t, 0); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { record('V', 0, x, y, z); }
static void GLAPIENTRY on_error(GLenum error) { record('X', error, 0, 0, 0); }

/* ---- one case, drawn by both libraries ---- */

typedef enum shape { SPHERE, CYLINDER, DISK, PARTIAL_DISK } shape;

typedef struct figure {
    shape kind;
    double a, b, c, d, e;   /* the shape's arguments after the quadric, in order */
    int slices, stacks;
} figure;

typedef struct settings {
    GLenum style, normals, orientation;
    GLboolean texture;
} settings;

typedef struct glu_side {
    GLUquadric *(*make)(void);
    void (*free)(GLUquadric *);
    void (*callback)(GLUquadric *, GLenum, _GLUfuncptr);
    void (*style)(GLUquadric *, GLenum);
    void (*normals)(GLUquadric *, GLenum);
    void (*orientation)(GLUquadric *, GLenum);
    void (*texture)(GLUquadric *, GLboolean);
    void (*sphere)(GLUquadric *, GLdouble, GLint, GLint);
    void (*cylinder)(GLUquadric *, GLdouble, GLdouble, GLdouble, GLint, GLint);
    void (*disk)(GLUquadric *, GLdouble, GLdouble, GLint, GLint);
    void (*partial)(GLUquadric *, GLdouble, GLdouble, GLint, GLint, GLdouble, GLdouble);
} glu_side;

static const glu_side mesa_glu = {
    gluNewQuadric, gluDeleteQuadric, gluQuadricCallback, gluQuadricDrawStyle,
    gluQuadricNormals, gluQuadricOrientation, gluQuadricTexture, gluSphere, gluCylinder,
    gluDisk, gluPartialDisk,
};
static const glu_side pgl_glu = {
    pgltest_gluNewQuadric, pgltest_gluDeleteQuadric, pgltest_gluQuadricCallback,
    pgltest_gluQuadricDrawStyle, pgltest_gluQuadricNormals, pgltest_gluQuadricOrientation,
    pgltest_gluQuadricTexture, pgltest_gluSphere, pgltest_gluCylinder, pgltest_gluDisk,
    pgltest_gluPartialDisk,
};

static void draw(const glu_side *glu, const figure *f, const settings *s, tape *out)
{
    GLUquadric *q = glu->make();

    recording = out;
    glu->callback(q, GLU_ERROR, (_GLUfuncptr)on_error);
    glu->style(q, s->style);
    glu->normals(q, s->normals);
    glu->orientation(q, s->orientation);
    glu->texture(q, s->texture);
    switch (f->kind) {
    case SPHERE: glu->sphere(q, f->a, f->slices, f->stacks); break;
    case CYLINDER: glu->cylinder(q, f->a, f->b, f->c, f->slices, f->stacks); break;
    case DISK: glu->disk(q, f->a, f->b, f->slices, f->stacks); break;
    case PARTIAL_DISK:
        glu->partial(q, f->a, f->b, f->slices, f->stacks, f->c, f->d);
        break;
    }
    recording = NULL;
    glu->free(q);
}

static bool near(float a, float b)
{
    const float scale = fabsf(a) > 1 ? fabsf(a) : 1;
    return fabsf(a - b) <= 1e-5f * scale;
}

static const char *style_name(GLenum e)
{
    switch (e) {
    case GLU_FILL: return "fill";
    case GLU_LINE: return "line";
    case GLU_SILHOUETTE: return "silhouette";
    case GLU_POINT: return "point";
    case GLU_NONE: return "none";
    case GLU_FLAT: return "flat";
    case GLU_SMOOTH: return "smooth";
    case GLU_OUTSIDE: return "outside";
    case GLU_INSIDE: return "inside";
    default: return "?";
    }
}

static int cases_run;

/* The index of the first call where the tapes differ, or (size_t)-1 when they agree;
 * normals' values are not compared when `skip_normals`. */
static size_t first_difference(const tape *mesa, const tape *pgl, bool skip_normals)
{
    const size_t n = mesa->count < pgl->count ? mesa->count : pgl->count;

    for (size_t k = 0; k < n; k++) {
        const call *m = &mesa->calls[k], *p = &pgl->calls[k];
        if (m->op != p->op || m->code != p->code)
            return k;
        if (m->op == 'N' && skip_normals)
            continue;
        for (int c = 0; c < 3; c++)
            if (!near(m->v[c], p->v[c]))
                return k;
    }
    return mesa->count == pgl->count ? (size_t)-1 : n;
}

static void compare(const figure *f, const settings *s)
{
    tape mesa = { 0 }, pgl = { 0 };
    /* Mesa's undefined normals (see the header comment). */
    const bool normals_undefined = (f->kind == SPHERE || f->kind == CYLINDER) &&
                                   s->normals == GLU_FLAT &&
                                   (s->style == GLU_SILHOUETTE || s->style == GLU_POINT);

    draw(&mesa_glu, f, s, &mesa);
    draw(&pgl_glu, f, s, &pgl);
    cases_run++;
    const size_t bad = first_difference(&mesa, &pgl, normals_undefined);
    CHECK(bad == (size_t)-1,
          "shape %d (%g %g %g %g) %dx%d %s %s %s tex %d: call %zu of %zu/%zu differs",
          (int)f->kind, f->a, f->b, f->c, f->d, f->slices, f->stacks, style_name(s->style),
          style_name(s->normals), style_name(s->orientation), s->texture, bad, mesa.count,
          pgl.count);
    if (bad != (size_t)-1 && check_failures <= 3) {
        for (size_t k = bad > 4 ? bad - 4 : 0; k < bad + 4; k++) {
            if (k < mesa.count) {
                const call *m = &mesa.calls[k];
                fprintf(stderr, "  mesa %zu: %c %u %.9g %.9g %.9g\n", k, m->op, m->code,
                        m->v[0], m->v[1], m->v[2]);
            }
            if (k < pgl.count) {
                const call *p = &pgl.calls[k];
                fprintf(stderr, "  pgl  %zu: %c %u %.9g %.9g %.9g\n", k, p->op, p->code,
                        p->v[0], p->v[1], p->v[2]);
            }
        }
    }
    free(mesa.calls);
    free(pgl.calls);
}

static void every_setting(const figure *f)
{
    static const GLenum styles[] = { GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT };
    static const GLenum normals[] = { GLU_NONE, GLU_FLAT, GLU_SMOOTH };
    static const GLenum orientations[] = { GLU_OUTSIDE, GLU_INSIDE };

    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 3; b++)
            for (int c = 0; c < 2; c++)
                for (int t = 0; t < 2; t++) {
                    const settings s = { styles[a], normals[b], orientations[c],
                                         (GLboolean)t };
                    compare(f, &s);
                }
}

static const int sizes[][2] = { { 2, 1 }, { 3, 2 }, { 4, 3 }, { 7, 5 }, { 16, 8 },
                                { 32, 16 }, { 24, 24 }, { 3, 7 }, { 5, 1 } };

/* Every size; with `beyond_cap` also one above the library's cap of 239 slices (and, for
 * spheres, stacks), which is slow to compare and so done once per kind of shape. */
static void every_size(figure f, bool beyond_cap)
{
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        f.slices = sizes[k][0];
        f.stacks = sizes[k][1];
        if (f.kind == SPHERE && f.stacks > f.slices)
            continue;
        every_setting(&f);
    }
    if (beyond_cap) {
        f.slices = 300;
        f.stacks = 250;
        every_setting(&f);
    }
}

int main(void)
{
    /* Shapes at every setting and size. */
    every_size((figure){ SPHERE, 1.0, 0, 0, 0, 0, 0, 0 }, true);
    every_size((figure){ SPHERE, 2.5, 0, 0, 0, 0, 0, 0 }, false);
    every_size((figure){ SPHERE, 0.0, 0, 0, 0, 0, 0, 0 }, false);
    every_size((figure){ CYLINDER, 1.0, 1.0, 2.0, 0, 0, 0, 0 }, true);
    every_size((figure){ CYLINDER, 1.0, 0.25, 3.0, 0, 0, 0, 0 }, false);
    every_size((figure){ CYLINDER, 0.0, 1.5, 1.0, 0, 0, 0, 0 }, false);
    every_size((figure){ CYLINDER, 0.5, 0.5, 0.0, 0, 0, 0, 0 }, false);
    every_size((figure){ CYLINDER, 0.0, 0.0, 1.0, 0, 0, 0, 0 }, false);
    every_size((figure){ DISK, 0.5, 1.0, 0, 0, 0, 0, 0 }, true);
    every_size((figure){ DISK, 0.0, 2.0, 0, 0, 0, 0, 0 }, false);
    every_size((figure){ DISK, 1.0, 1.0, 0, 0, 0, 0, 0 }, false);
    every_size((figure){ PARTIAL_DISK, 0.5, 1.0, 30, 90, 0, 0, 0 }, true);
    every_size((figure){ PARTIAL_DISK, 0.0, 1.5, 45, 270, 0, 0, 0 }, false);
    every_size((figure){ PARTIAL_DISK, 0.25, 1.0, 10, -120, 0, 0, 0 }, false);
    every_size((figure){ PARTIAL_DISK, 0.25, 1.0, 10, 400, 0, 0, 0 }, false);
    every_size((figure){ PARTIAL_DISK, 0.25, 1.0, 10, -400, 0, 0, 0 }, false);
    every_size((figure){ PARTIAL_DISK, 0.0, 1.0, 0, 360, 0, 0, 0 }, false);
    every_size((figure){ PARTIAL_DISK, 1.0, 1.0, 0, 180, 0, 0, 0 }, false);
    every_size((figure){ PARTIAL_DISK, 0.5, 1.0, 0, 0, 0, 0, 0 }, false);

    /* Argument errors: the callback's calls and nothing drawn, in both. */
    static const figure errors[] = {
        { SPHERE, -1.0, 0, 0, 0, 0, 8, 4 }, { SPHERE, 1.0, 0, 0, 0, 0, 1, 4 },
        { SPHERE, 1.0, 0, 0, 0, 0, 8, 0 }, { SPHERE, 1.0, 0, 0, 0, 0, -5, -5 },
        { CYLINDER, -1.0, 1.0, 1.0, 0, 0, 8, 2 }, { CYLINDER, 1.0, -1.0, 1.0, 0, 0, 8, 2 },
        { CYLINDER, 1.0, 1.0, -1.0, 0, 0, 8, 2 }, { CYLINDER, 1.0, 1.0, 0.0, 0, 0, 8, 2 },
        { CYLINDER, 0.0, 0.0, 0.0, 0, 0, 8, 2 }, { CYLINDER, 1.0, 1.0, 1.0, 0, 0, 1, 2 },
        { CYLINDER, 1.0, 1.0, 1.0, 0, 0, 8, 0 },
        { DISK, 0.0, 0.0, 0, 0, 0, 8, 2 }, { DISK, 2.0, 1.0, 0, 0, 0, 8, 2 },
        { DISK, -0.5, 1.0, 0, 0, 0, 8, 2 }, { DISK, 0.5, 1.0, 0, 0, 0, 1, 2 },
        { DISK, 0.5, 1.0, 0, 0, 0, 8, 0 }, { PARTIAL_DISK, 0.5, -1.0, 0, 90, 0, 8, 2 },
        { PARTIAL_DISK, 0.5, 1.0, 0, 90, 0, 0, 2 },
    };
    for (size_t k = 0; k < sizeof errors / sizeof errors[0]; k++)
        every_setting(&errors[k]);

    /* The settings' errors, through the callback; a callback for another `which` is
     * ignored; any nonzero texture flag is true. */
    const glu_side *sides[2] = { &mesa_glu, &pgl_glu };
    tape t[2] = { { 0 }, { 0 } };
    for (int k = 0; k < 2; k++) {
        const glu_side *g = sides[k];
        GLUquadric *q = g->make();
        recording = &t[k];
        g->style(q, 0);               /* no callback yet: nothing */
        g->callback(q, GLU_TESS_BEGIN, (_GLUfuncptr)on_error);
        g->style(q, GLU_SMOOTH);
        g->callback(q, GLU_ERROR, (_GLUfuncptr)on_error);
        g->style(q, GLU_SMOOTH);
        g->normals(q, GLU_FILL);
        g->orientation(q, GLU_FLAT);
        g->texture(q, 7);
        g->style(q, GLU_POINT);
        g->sphere(q, 1.0, 3, 2);
        g->callback(q, GLU_ERROR, NULL);
        g->sphere(q, -1.0, 3, 2);
        recording = NULL;
        g->free(q);
    }
    CHECK(t[0].count > 0 && first_difference(&t[0], &t[1], false) == (size_t)-1,
          "settings' errors: %zu calls from Mesa, %zu from PGL", t[0].count, t[1].count);
    free(t[0].calls);
    free(t[1].calls);

    printf("%d quadric cases compared\n", cases_run);
    return check_result("glu_quadric.test_glu_quadric_mesa");
}
