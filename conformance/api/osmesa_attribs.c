/* OSMesaCreateContextAttribs where PGL deliberately differs from Mesa
 * (docs/differences.md): PGL has OpenGL 1.1 and no core profile, so a request for a
 * core profile or for a version above 1.1 gives no context (Mesa's 4.5 meets both),
 * while 1.0 and 1.1 do; a NULL list is the empty list (Mesa crashes). The cases where
 * the two agree are the osmesa_attribs probe. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>

static int failures;

static void expect(const char *what, const int *attribs, int context)
{
    OSMesaContext c = OSMesaCreateContextAttribs(attribs, NULL);
    if ((c != NULL) != context) {
        printf("FAIL: %s: %s\n", what, c ? "a context" : "no context");
        failures++;
    }
    if (c)
        OSMesaDestroyContext(c);
}

int main(void)
{
    const int core33[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                          OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
    const int v12[] = {OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 2, 0};
    const int v21[] = {OSMESA_CONTEXT_MAJOR_VERSION, 2, OSMESA_CONTEXT_MINOR_VERSION, 1, 0};
    const int v10[] = {OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 0, 0};
    const int v11[] = {OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 1, 0};
    expect("core profile 3.3", core33, 0);
    expect("core profile", core, 0);
    expect("version 1.2", v12, 0);
    expect("version 2.1", v21, 0);
    expect("version 1.0", v10, 1);
    expect("version 1.1", v11, 1);
    expect("a NULL list", NULL, 1);
    if (failures)
        return 1;
    printf("OSMesaCreateContextAttribs: all checks passed\n");
    return 0;
}
