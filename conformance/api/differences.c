/* The rows of docs/differences.md that no other test holds: what PGL answers where it
 * differs from Mesa on purpose, until the feature behind each exists (then the row and
 * its check here go, and the case joins the probes against Mesa). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

int main(void)
{
    static unsigned char buffer[4 * 4 * 4];
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL); /* Mesa: 8 stencil bits */
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 4, 4), "a context");
    if (!ctx)
        return 1;
    GLint stencil = -1;
    glGetIntegerv(GL_STENCIL_BITS, &stencil);
    check(stencil == 0, "GL_STENCIL_BITS is 0: there is no stencil buffer yet");
    GLubyte s = 0;
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    check(glGetError() == GL_INVALID_OPERATION, "GL_STENCIL_INDEX without stencil bits");
    OSMesaDestroyContext(ctx);

    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 8, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 4, 4), "a context asking for stencil");
    if (!ctx)
        return 1;
    glGetIntegerv(GL_STENCIL_BITS, &stencil);
    check(stencil == 0, "asking for stencil bits still gives 0");
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check(ext && strcmp(ext, "") == 0, "GL_EXTENSIONS is empty");
    OSMesaDestroyContext(ctx);
    if (failures)
        return 1;
    printf("differences from Mesa: all checks passed\n");
    return 0;
}
