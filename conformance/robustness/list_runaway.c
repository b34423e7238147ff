/* A frame that records without end (issue 20): display list 1 calls itself twice, then
 * draws a point, so calling it nests 64 deep (GL_MAX_LIST_NESTING) both ways, 2^64
 * points. GL allows the program; Mesa runs it for ever, and PGL used to record every
 * point until the node's memory was gone. With the frame's recording capped
 * (PGL_STREAM_BYTES, set small by the test), the call gives GL_OUT_OF_MEMORY, the lists
 * stop executing, the frame ends, and the next frame draws as if nothing had happened.
 * The test's time limit is the check against the hang. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 8, H = 8 };

int main(void)
{
    unsigned char *buffer = calloc(W * H, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!buffer || !ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H))
        return 2;
    glNewList(1, GL_COMPILE);
    glCallList(1);
    glCallList(1);
    glBegin(GL_POINTS);
    glVertex2f(0.0f, 0.0f);
    glEnd();
    glEndList();
    glCallList(1);
    const GLenum error = glGetError();
    glFinish();
    printf("the runaway list: %s\n", error == GL_OUT_OF_MEMORY ? "GL_OUT_OF_MEMORY" : "no error");
    /* The next frame: a green clear, one red point in the middle. */
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.0f, 0.0f);
    glBegin(GL_POINTS);
    glVertex2f(0.0f, 0.0f);
    glEnd();
    glFinish();
    const unsigned char *mid = buffer + (H / 2 * W + W / 2) * 4, *corner = buffer;
    const int ok = error == GL_OUT_OF_MEMORY && glGetError() == GL_NO_ERROR && mid[0] == 255 &&
                   mid[1] == 0 && corner[0] == 0 && corner[1] == 255;
    printf("the next frame: %s\n", ok ? "drawn" : "wrong");
    OSMesaDestroyContext(ctx);
    free(buffer);
    return ok ? 0 : 1;
}
