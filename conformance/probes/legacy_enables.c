/* Probe: the capabilities legacy programs pass to glEnable that GL 1.1's own list does
 * not hold, as Mesa answers them.
 *
 * The client arrays (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_INDEX_ARRAY,
 * GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY) through glEnable and glDisable: accepted
 * as glEnableClientState, seen by glIsEnabled and glGetBooleanv, left alone by
 * glPushAttrib(GL_ENABLE_BIT) and restored by glPushClientAttrib; compiled into a
 * display list (where glEnableClientState is executed at once); refused between glBegin
 * and glEnd, as the client-state calls themselves are. GL_RESCALE_NORMAL_EXT (EXT_rescale_normal): glEnable, glIsEnabled,
 * glGet, saved by GL_ENABLE_BIT and GL_TRANSFORM_BIT (not GL_LIGHTING_BIT), compiled
 * into lists, and named in GL_EXTENSIONS. */
#include <stdio.h>
#include <string.h>

#include "probe.h"


static void state(const char *what, GLenum cap)
{
    GLboolean got = 7;
    GLboolean on = glIsEnabled(cap);
    glGetBooleanv(cap, &got);
    printf("%s: glIsEnabled %d, glGetBooleanv %d", what, on, got);
    probe_error("");
}

static const struct { GLenum cap; const char *name; } arrays[] = {
    {GL_VERTEX_ARRAY, "GL_VERTEX_ARRAY"}, {GL_NORMAL_ARRAY, "GL_NORMAL_ARRAY"},
    {GL_COLOR_ARRAY, "GL_COLOR_ARRAY"}, {GL_INDEX_ARRAY, "GL_INDEX_ARRAY"},
    {GL_TEXTURE_COORD_ARRAY, "GL_TEXTURE_COORD_ARRAY"},
    {GL_EDGE_FLAG_ARRAY, "GL_EDGE_FLAG_ARRAY"}, {GL_RESCALE_NORMAL_EXT, "GL_RESCALE_NORMAL_EXT"},
};

int main(void)
{
    OSMesaContext ctx = probe_context(8, 8);
    char what[160];
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++) {
        const GLenum cap = arrays[i].cap;
        const char *name = arrays[i].name;
        snprintf(what, sizeof what, "%s at first", name);
        state(what, cap);
        glEnable(cap);
        snprintf(what, sizeof what, "glEnable(%s)", name);
        probe_error(what);
        state("  then", cap);
        glDisable(cap);
        snprintf(what, sizeof what, "glDisable(%s)", name);
        probe_error(what);
        state("  then", cap);
        if (cap != GL_RESCALE_NORMAL_EXT) {
            glEnableClientState(cap);
            snprintf(what, sizeof what, "glEnableClientState(%s)", name);
            probe_error(what);
            state("  then", cap);
            glDisable(cap);
            state("  glDisable then", cap);
        }

        /* The attribute stacks. */
        glPushAttrib(GL_ENABLE_BIT);
        glEnable(cap);
        glPopAttrib();
        state("  enabled inside glPushAttrib(GL_ENABLE_BIT)/glPopAttrib", cap);
        glPushAttrib(GL_ENABLE_BIT);
        glDisable(cap);
        glPopAttrib();
        state("  disabled inside glPushAttrib(GL_ENABLE_BIT)/glPopAttrib", cap);
        glPushAttrib(GL_TRANSFORM_BIT);
        glEnable(cap);
        glPopAttrib();
        state("  enabled inside glPushAttrib(GL_TRANSFORM_BIT)/glPopAttrib", cap);
        glPushAttrib(GL_LIGHTING_BIT);
        glDisable(cap);
        glPopAttrib();
        state("  disabled inside glPushAttrib(GL_LIGHTING_BIT)/glPopAttrib", cap);
        glPushAttrib(GL_ALL_ATTRIB_BITS);
        glEnable(cap);
        glPopAttrib();
        state("  enabled inside glPushAttrib(GL_ALL_ATTRIB_BITS)/glPopAttrib", cap);
        glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
        glDisable(cap);
        glPopClientAttrib();
        state("  disabled inside glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)/pop", cap);
        glDisable(cap);

        /* Display lists. */
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glEnable(cap);
        glEndList();
        probe_error("  compiling glEnable into a list");
        state("  after compiling", cap);
        glCallList(list);
        probe_error("  calling the list");
        state("  after calling it", cap);
        glNewList(list, GL_COMPILE);
        glDisable(cap);
        glEndList();
        state("  after compiling glDisable", cap);
        glCallList(list);
        state("  after calling it", cap);
        glNewList(list, GL_COMPILE_AND_EXECUTE);
        glEnable(cap);
        glEndList();
        state("  after GL_COMPILE_AND_EXECUTE of glEnable", cap);
        glDisable(cap);
        glCallList(list);
        state("  after calling it", cap);
        glDisable(cap);

        /* Between glBegin and glEnd: refused, directly and from the list. */
        glBegin(GL_POINTS);
        glEnable(cap);
        glEnd();
        probe_error("  glEnable between glBegin and glEnd");
        state("  then", cap);
        glBegin(GL_POINTS);
        glCallList(list);
        glEnd();
        probe_error("  the list between glBegin and glEnd");
        state("  then", cap);
        glDeleteLists(list, 1);
        glDisable(cap);
    }
    /* The client-state calls between glBegin and glEnd (section 2.6.3). */
    static GLfloat xy[8];
    glBegin(GL_POINTS);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnd();
    probe_error("glEnableClientState between glBegin and glEnd");
    state("  then", GL_COLOR_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glBegin(GL_POINTS);
    glDisableClientState(GL_COLOR_ARRAY);
    glEnd();
    probe_error("glDisableClientState between glBegin and glEnd");
    state("  then", GL_COLOR_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glBegin(GL_POINTS);
    glVertexPointer(2, GL_FLOAT, 0, xy);
    glEnd();
    probe_error("glVertexPointer between glBegin and glEnd");
    GLvoid *pointer = NULL;
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &pointer);
    printf("  the pointer set: %s\n", pointer == (GLvoid *)xy ? "yes" : "no");
    glBegin(GL_POINTS);
    glInterleavedArrays(GL_V2F, 0, xy);
    glEnd();
    probe_error("glInterleavedArrays between glBegin and glEnd");
    state("  GL_VERTEX_ARRAY then", GL_VERTEX_ARRAY);
    glBegin(GL_POINTS);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glEnd();
    probe_error("glPushClientAttrib between glBegin and glEnd");
    GLint depth = -1;
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    probe_int("  GL_CLIENT_ATTRIB_STACK_DEPTH", depth);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBegin(GL_POINTS);
    glPopClientAttrib();
    glEnd();
    probe_error("glPopClientAttrib between glBegin and glEnd");
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    probe_int("  GL_CLIENT_ATTRIB_STACK_DEPTH", depth);
    glPopClientAttrib();

    const char *extensions = (const char *)glGetString(GL_EXTENSIONS);
    printf("GL_EXTENSIONS names GL_EXT_rescale_normal: %s\n",
           extensions && strstr(extensions, "GL_EXT_rescale_normal") ? "yes" : "no");
    probe_error("end");
    probe_done(ctx);
    return 0;
}
