/* Probe: lighting and fog calls in display lists, and the lighting and fog groups of
 * the attribute stack (GL 1.1 sections 5.4, 6.1.12, tables 6.x).
 *
 * Lists: glLight, glLightModel, glMaterial, glColorMaterial and glFog are compiled, not
 * executed: a bad call gives no error while compiling and its error when the list runs
 * (once per call of the list; under GL_COMPILE_AND_EXECUTE also while compiling); a
 * good one changes nothing until then, and a light position is transformed by the
 * modelview matrix current at execution. glLight inside a compiled glBegin/glEnd errs
 * when the list runs; glMaterial there does not, and leaves the last material current.
 * Stacks: what glPopAttrib restores of GL_LIGHTING_BIT, GL_FOG_BIT, GL_TRANSFORM_BIT
 * (GL_NORMALIZE) and GL_ENABLE_BIT, read back with glGet*, and what it must leave. */
#include <stdio.h>

#include "probe.h"

static void print4(const char *what, const GLfloat *v)
{
    printf("%s = %g %g %g %g\n", what, (double)v[0], (double)v[1], (double)v[2], (double)v[3]);
}

static void light4(GLenum light, GLenum pname, float x, float y, float z, float w)
{
    const GLfloat v[4] = {x, y, z, w};
    glLightfv(light, pname, v);
}

static void material4(GLenum face, GLenum pname, float r, float g, float b, float a)
{
    const GLfloat v[4] = {r, g, b, a};
    glMaterialfv(face, pname, v);
}

static void compiled_errors(GLuint list)
{
    GLint max = 0;
    GLfloat f[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_MAX_LIGHTS, &max);
    BAD_CALL(list, "glLightf(GL_LIGHT0 + max)", glLightf(GL_LIGHT0 + max, GL_SPOT_EXPONENT, 1.0f));
    BAD_CALL(list, "glLightf(bad pname)", glLightf(GL_LIGHT0, BAD_ENUM, 1.0f));
    BAD_CALL(list, "glLightf(GL_SPOT_CUTOFF, 100)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 100.0f));
    BAD_CALL(list, "glLighti(GL_SPOT_EXPONENT, 129)", glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 129));
    BAD_CALL(list, "glLightfv(GL_LINEAR_ATTENUATION, -0.5)",
             light4(GL_LIGHT1, GL_LINEAR_ATTENUATION, -0.5f, 0.0f, 0.0f, 0.0f));
    BAD_CALL(list, "glLightModelf(bad pname)", glLightModelf(BAD_ENUM, 1.0f));
    BAD_CALL(list, "glLightModeliv(bad pname)", glLightModeliv(BAD_ENUM, (const GLint[4]){0}));
    BAD_CALL(list, "glMaterialf(GL_SHININESS, 200)", glMaterialf(GL_FRONT, GL_SHININESS, 200.0f));
    BAD_CALL(list, "glMateriali(GL_SHININESS, -1)", glMateriali(GL_BACK, GL_SHININESS, -1));
    BAD_CALL(list, "glMaterialfv(bad face)", glMaterialfv(BAD_ENUM, GL_DIFFUSE, f));
    BAD_CALL(list, "glMaterialfv(bad pname)", glMaterialfv(GL_FRONT, BAD_ENUM, f));
    BAD_CALL(list, "glColorMaterial(bad face)", glColorMaterial(BAD_ENUM, GL_DIFFUSE));
    BAD_CALL(list, "glColorMaterial(GL_SHININESS)", glColorMaterial(GL_FRONT, GL_SHININESS));
    BAD_CALL(list, "glFogi(GL_FOG_MODE, bad)", glFogi(GL_FOG_MODE, BAD_ENUM));
    BAD_CALL(list, "glFogf(GL_FOG_DENSITY, -1)", glFogf(GL_FOG_DENSITY, -1.0f));
    BAD_CALL(list, "glFogfv(bad pname)", glFogfv(BAD_ENUM, f));
    BAD_CALL(list, "glLightf inside glBegin/glEnd",
             (glBegin(GL_POINTS), glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f), glEnd()));
    BAD_CALL(list, "glFogf inside glBegin/glEnd",
             (glBegin(GL_POINTS), glFogf(GL_FOG_START, 2.0f), glEnd()));
    BAD_CALL(list, "glColorMaterial inside glBegin/glEnd",
             (glBegin(GL_POINTS), glColorMaterial(GL_FRONT, GL_DIFFUSE), glEnd()));
    glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, f);
    printf("GL_SPOT_CUTOFF still 180 after the bad lists: %s\n", f[0] == 180.0f ? "yes" : "no");
    glGetFloatv(GL_FOG_DENSITY, f);
    printf("GL_FOG_DENSITY still 1: %s\n", f[0] == 1.0f ? "yes" : "no");

    /* Under GL_COMPILE_AND_EXECUTE the error also comes while compiling. */
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glMaterialf(GL_FRONT, GL_SHININESS, 300.0f);
    glEndList();
    probe_error("GL_COMPILE_AND_EXECUTE glMaterialf(GL_SHININESS, 300)");
    glCallList(list);
    probe_error("calling that list");
    probe_error("compiled errors done");
}

static void compiled_values(GLuint list)
{
    GLfloat f[4];
    GLint v;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glNewList(list, GL_COMPILE);
    light4(GL_LIGHT2, GL_POSITION, 1.0f, 2.0f, 3.0f, 1.0f);
    light4(GL_LIGHT2, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.25f, 0.5f, 0.75f, 1.0f);
    glLighti(GL_LIGHT2, GL_SPOT_CUTOFF, 45);
    {
        const GLint amb[4] = {0, 0x7fffffff, 0, 0x7fffffff};
        glLightModeliv(GL_LIGHT_MODEL_AMBIENT, amb);
    }
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
    material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMateriali(GL_BACK, GL_SHININESS, 64);
    glColorMaterial(GL_BACK, GL_EMISSION);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 8.0f);
    {
        const GLfloat c[4] = {0.5f, 0.25f, 1.5f, -1.0f}; /* clamped when executed */
        glFogfv(GL_FOG_COLOR, c);
    }
    glEndList();
    probe_error("compiling lighting and fog state");

    glGetLightfv(GL_LIGHT2, GL_POSITION, f);
    print4("light 2 position before the call", f);
    glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF, f);
    printf("light 2 cutoff before the call = %g\n", (double)f[0]);
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, &v);
    probe_int("two-sided before the call", v);
    glGetIntegerv(GL_FOG_MODE, &v);
    printf("fog mode GL_EXP before the call: %s\n", v == GL_EXP ? "yes" : "no");
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &v);
    printf("colour material face GL_FRONT_AND_BACK before the call: %s\n",
           v == GL_FRONT_AND_BACK ? "yes" : "no");

    /* Executed under a translation and a rotation: the position and the direction are
     * transformed by that modelview matrix, not the one at compilation. */
    glTranslatef(10.0f, 0.0f, 0.0f);
    glRotatef(90.0f, 0.0f, 1.0f, 0.0f);
    glCallList(list);
    probe_error("calling it");
    glLoadIdentity();
    glGetLightfv(GL_LIGHT2, GL_POSITION, f);
    print4("light 2 position after the call", f);
    glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, f);
    printf("light 2 spot direction = %.3f %.3f %.3f\n", (double)f[0], (double)f[1], (double)f[2]);
    glGetLightfv(GL_LIGHT2, GL_DIFFUSE, f);
    print4("light 2 diffuse", f);
    glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF, f);
    printf("light 2 cutoff = %g\n", (double)f[0]);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
    print4("light model ambient (from integers)", f);
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, &v);
    probe_int("two-sided", v);
    glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, &v);
    probe_int("local viewer", v);
    glGetMaterialfv(GL_FRONT, GL_SPECULAR, f);
    print4("front specular", f);
    glGetMaterialfv(GL_BACK, GL_SHININESS, f);
    printf("back shininess = %g\n", (double)f[0]);
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &v);
    printf("colour material face GL_BACK: %s\n", v == GL_BACK ? "yes" : "no");
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &v);
    printf("colour material parameter GL_EMISSION: %s\n", v == GL_EMISSION ? "yes" : "no");
    glGetIntegerv(GL_FOG_MODE, &v);
    printf("fog mode GL_LINEAR: %s\n", v == GL_LINEAR ? "yes" : "no");
    glGetFloatv(GL_FOG_START, f);
    glGetFloatv(GL_FOG_END, f + 1);
    printf("fog start, end = %g %g\n", (double)f[0], (double)f[1]);
    glGetFloatv(GL_FOG_COLOR, f);
    print4("fog colour", f);

    /* A second call under another matrix moves the light again. */
    glTranslatef(0.0f, -5.0f, 0.0f);
    glCallList(list);
    glLoadIdentity();
    glGetLightfv(GL_LIGHT2, GL_POSITION, f);
    print4("light 2 position after a call under another matrix", f);

    /* glMaterial between a compiled glBegin and glEnd: no error, and the last material
     * the list set stays current. */
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    material4(GL_FRONT, GL_DIFFUSE, 1.0f, 0.0f, 0.0f, 1.0f);
    glVertex2f(0.0f, 0.0f);
    material4(GL_FRONT, GL_DIFFUSE, 0.0f, 1.0f, 0.0f, 1.0f);
    glVertex2f(1.0f, 0.0f);
    material4(GL_FRONT, GL_DIFFUSE, 0.0f, 0.0f, 1.0f, 0.5f);
    glVertex2f(0.0f, 1.0f);
    glEnd();
    glEndList();
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);
    print4("front diffuse before the call", f);
    glCallList(list);
    probe_error("a list with glMaterial inside glBegin/glEnd");
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);
    print4("front diffuse after it", f);
    glFinish();
    probe_error("compiled values done");
}

/* Puts lighting, fog and transform state in a known non-default form. */
static void state_a(void)
{
    /* Colour material off first, so that nothing below tracks the current colour. */
    glDisable(GL_COLOR_MATERIAL);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT3);
    light4(GL_LIGHT3, GL_POSITION, 1.0f, 1.0f, 1.0f, 0.0f);
    light4(GL_LIGHT3, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    glLightf(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, 0.25f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    material4(GL_FRONT, GL_DIFFUSE, 0.1f, 0.2f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.5f);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 3.0f);
    glDisable(GL_NORMALIZE);
    glHint(GL_FOG_HINT, GL_DONT_CARE);
}

/* Changes all of it; the light enables only when lights is set. */
static void change_all(int lights)
{
    glTranslatef(0.0f, 0.0f, -4.0f);
    glDisable(GL_LIGHTING);
    if (lights) {
        glDisable(GL_LIGHT3);
        glEnable(GL_LIGHT5);
    }
    light4(GL_LIGHT3, GL_POSITION, 2.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT3, GL_DIFFUSE, 1.0f, 0.0f, 0.0f, 1.0f);
    glLightf(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, 1.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColor4f(0.9f, 0.8f, 0.7f, 0.6f);
    /* Tracks a parameter that no glMaterial call sets: Mesa 22 can bring back a
     * material value set by glMaterial before colour material tracked it (a vertex
     * buffer's stale copy), which GL 1.1 section 2.13.3 does not allow. */
    glColorMaterial(GL_BACK, GL_AMBIENT);
    glEnable(GL_COLOR_MATERIAL);
    glMaterialf(GL_FRONT, GL_SHININESS, 99.0f);
    glShadeModel(GL_FLAT);
    glDisable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_DENSITY, 2.0f);
    glFogf(GL_FOG_START, 5.0f);
    glFogf(GL_FOG_END, 6.0f);
    {
        const GLfloat c[4] = {1.0f, 0.5f, 0.25f, 1.0f};
        glFogfv(GL_FOG_COLOR, c);
    }
    glEnable(GL_NORMALIZE);
    glHint(GL_FOG_HINT, GL_NICEST);
    glLoadIdentity();
}

static void report(const char *after)
{
    GLfloat f[4];
    GLint v;
    printf("-- after %s\n", after);
    printf("GL_LIGHTING %d, GL_LIGHT3 %d, GL_LIGHT5 %d, GL_COLOR_MATERIAL %d, GL_FOG %d, "
           "GL_NORMALIZE %d\n",
           glIsEnabled(GL_LIGHTING), glIsEnabled(GL_LIGHT3), glIsEnabled(GL_LIGHT5),
           glIsEnabled(GL_COLOR_MATERIAL), glIsEnabled(GL_FOG), glIsEnabled(GL_NORMALIZE));
    glGetLightfv(GL_LIGHT3, GL_POSITION, f);
    print4("light 3 position", f);
    glGetLightfv(GL_LIGHT3, GL_DIFFUSE, f);
    print4("light 3 diffuse", f);
    glGetLightfv(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, f);
    printf("light 3 quadratic attenuation = %g\n", (double)f[0]);
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, &v);
    probe_int("two-sided", v);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);
    print4("front diffuse", f);
    glGetMaterialfv(GL_BACK, GL_AMBIENT, f);
    print4("back ambient", f);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, f);
    printf("front shininess = %g\n", (double)f[0]);
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &v);
    printf("colour material face is GL_FRONT: %s\n", v == GL_FRONT ? "yes" : "no");
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &v);
    printf("colour material parameter is GL_DIFFUSE: %s\n", v == GL_DIFFUSE ? "yes" : "no");
    glGetIntegerv(GL_SHADE_MODEL, &v);
    printf("shade model is GL_SMOOTH: %s\n", v == GL_SMOOTH ? "yes" : "no");
    glGetIntegerv(GL_FOG_MODE, &v);
    printf("fog mode is GL_EXP2: %s\n", v == GL_EXP2 ? "yes" : "no");
    glGetFloatv(GL_FOG_DENSITY, f);
    glGetFloatv(GL_FOG_START, f + 1);
    glGetFloatv(GL_FOG_END, f + 2);
    printf("fog density, start, end = %g %g %g\n", (double)f[0], (double)f[1], (double)f[2]);
    glGetFloatv(GL_FOG_COLOR, f);
    print4("fog colour", f);
    glGetIntegerv(GL_FOG_HINT, &v);
    printf("fog hint is GL_DONT_CARE: %s\n", v == GL_DONT_CARE ? "yes" : "no");
    glGetFloatv(GL_CURRENT_COLOR, f);
    print4("current colour", f);
}

static void pop_group(const char *name, GLbitfield mask, int lights)
{
    state_a();
    glColor4f(0.0f, 0.0f, 1.0f, 1.0f);
    glPushAttrib(mask);
    change_all(lights);
    glPopAttrib();
    report(name);
    probe_error(name);
}

static void attrib_groups(GLuint list)
{
    pop_group("GL_LIGHTING_BIT", GL_LIGHTING_BIT, 1);
    pop_group("GL_FOG_BIT", GL_FOG_BIT, 1);
    pop_group("GL_TRANSFORM_BIT", GL_TRANSFORM_BIT, 1);
    /* GL 1.1 table 6.10 puts GL_LIGHTi in the enable group too, and PGL restores them
     * on a GL_ENABLE_BIT pop; Mesa 22 does not, so this line cannot be held to Mesa and
     * the GL_ENABLE_BIT case leaves the light enables alone. */
    pop_group("GL_ENABLE_BIT", GL_ENABLE_BIT, 0);
    pop_group("GL_LIGHTING_BIT | GL_ENABLE_BIT", GL_LIGHTING_BIT | GL_ENABLE_BIT, 1);
    pop_group("GL_HINT_BIT | GL_CURRENT_BIT", GL_HINT_BIT | GL_CURRENT_BIT, 1);
    pop_group("GL_ALL_ATTRIB_BITS", GL_ALL_ATTRIB_BITS, 1);

    /* Colour material turned back on by a GL_ENABLE_BIT pop, as glEnable would. */
    state_a();
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(1.0f, 1.0f, 0.0f, 1.0f);
    glPopAttrib();
    {
        GLfloat f[4];
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);
        print4("front diffuse after colour material comes back on", f);
    }

    /* The push, the changes and the pop compiled into a list. */
    state_a();
    glNewList(list, GL_COMPILE);
    glPushAttrib(GL_LIGHTING_BIT | GL_FOG_BIT);
    change_all(1);
    glEndList();
    glNewList(list + 1, GL_COMPILE);
    glPopAttrib();
    glEndList();
    glCallList(list);
    {
        GLint depth;
        glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
        probe_int("attribute stack depth inside the lists", depth);
        GLfloat f[4];
        glGetLightfv(GL_LIGHT3, GL_DIFFUSE, f);
        print4("light 3 diffuse inside the lists", f);
    }
    glCallList(list + 1);
    report("a push and a pop compiled into lists");
    probe_error("attribute groups done");
}

int main(void)
{
    OSMesaContext ctx = probe_context(16, 16);
    GLuint list = glGenLists(2);
    compiled_errors(list);
    compiled_values(list);
    attrib_groups(list);
    glDeleteLists(list, 2);
    probe_done(ctx);
    return 0;
}
