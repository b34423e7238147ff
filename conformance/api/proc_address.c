/* OSMesaGetProcAddress and the stubs, from a program built against PGL.
 *
 * Every GL and OSMesa row of the entry table is found by name and is the function the
 * library exports under that name; GLU names and unknown names are not found. A stub
 * called with a context records GL_INVALID_OPERATION once, names itself in
 * pglLastMessage(), returns zero, and leaves the context working: a clear and a read
 * afterwards give the colour asked for. */
#define _GNU_SOURCE /* RTLD_DEFAULT */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/pgl.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

typedef struct row {
    const char *api, *status, *name;
} row;

static const row rows[] = {
#define PGL_LIST_OP(name, check, apply, where)
#define PGL_ENTRY(api, status, ret, name, params) {#api, #status, #name},
#include "api/entries.def"
};

static void lookups(void)
{
    char what[160];
    void *self = dlopen(NULL, RTLD_NOW);
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        OSMESAproc found = OSMesaGetProcAddress(rows[i].name);
        void *exported = dlsym(self, rows[i].name);
        snprintf(what, sizeof what, "%s is exported", rows[i].name);
        check(exported != NULL, what);
        if (strcmp(rows[i].api, "GLU") == 0) {
            snprintf(what, sizeof what, "%s (GLU) is not found by OSMesaGetProcAddress",
                     rows[i].name);
            check(found == NULL, what);
        } else {
            snprintf(what, sizeof what, "OSMesaGetProcAddress(\"%s\") is the exported %s",
                     rows[i].name, rows[i].name);
            check(found != NULL && (void *)found == exported, what);
        }
    }
    check((void *)OSMesaGetProcAddress("glVertex3f") == (void *)glVertex3f,
          "glVertex3f found is the one the program links");
    check(OSMesaGetProcAddress("glNotAnEntryPoint") == NULL, "an unknown name is NULL");
    check(OSMesaGetProcAddress("") == NULL, "the empty name is NULL");
    check(OSMesaGetProcAddress(NULL) == NULL, "a NULL name is NULL");
    check(OSMesaGetProcAddress("glvertex3f") == NULL, "names are case-sensitive");
    dlclose(self);
}

static void stubs(void)
{
    enum { W = 8, H = 4 };
    unsigned char buffer[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H), "a context");
    if (!ctx)
        return;
    typedef void (*begin_curve_fn)(void *);
    typedef void *(*new_nurbs_fn)(void);
    /* GLU's are exported, not OSMesaGetProcAddress's (it answers GL's names). */
    void *self = dlopen(NULL, RTLD_NOW);
    begin_curve_fn begin_curve = self ? (begin_curve_fn)dlsym(self, "gluBeginCurve") : NULL;
    new_nurbs_fn new_nurbs = self ? (new_nurbs_fn)dlsym(self, "gluNewNurbsRenderer") : NULL;
    check(begin_curve && new_nurbs, "the stubs of gluBeginCurve and gluNewNurbsRenderer are found");
    if (begin_curve && new_nurbs) {
        /* GLU's NURBS stay stubs until they are written: if they became real, pick
         * another stub here. */
        begin_curve(NULL);
        check(glGetError() == GL_INVALID_OPERATION, "a stub records GL_INVALID_OPERATION");
        check(glGetError() == GL_NO_ERROR, "once");
        check(strstr(pglLastMessage(), "gluBeginCurve") != NULL, "pglLastMessage names the stub");
        check(new_nurbs() == NULL, "a stub returning a pointer returns NULL");
        check(glGetError() == GL_INVALID_OPERATION, "that stub records its error too");
        check(strstr(pglLastMessage(), "gluNewNurbsRenderer") != NULL, "and names itself");
    }
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char px[4] = {0};
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check(px[0] == 0 && px[1] == 255 && px[2] == 0 && px[3] == 255,
          "the context works after the stubs");
    check(glGetError() == GL_NO_ERROR, "without errors");
    OSMesaDestroyContext(ctx);

    /* Without a current context a stub does nothing, as every GL call. */
    if (begin_curve)
        begin_curve(NULL);
    if (self)
        dlclose(self);
}

int main(void)
{
    lookups();
    stubs();
    if (failures) {
        printf("%d failure(s)\n", failures);
        return 1;
    }
    printf("entry lookup and stubs: all checks passed (%zu rows)\n", sizeof rows / sizeof rows[0]);
    return 0;
}
