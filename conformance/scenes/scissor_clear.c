/* Scene: the scissor test, glClear under scissor and masks, clear values.
 *
 * 1. Clear all to glClearColor dark blue, depth to glClearDepth 0.5.
 * 2. Scissored clears (GL 1.1 section 4.2.3: glClear obeys scissor, colour mask and
 *    depth mask): an orange box; a box cleared with the green channel masked off; a
 *    box cleared with depth only to 1.0, and one where depth is cleared with
 *    glDepthMask(GL_FALSE), which must leave depth alone.
 * 3. A quad over the right half of the top, depth 0.25 ... 0.75 across x, under
 *    GL_LESS, which shows the depth left in each region: it passes where the stored
 *    depth is greater.
 * 4. Triangles under scissor boxes that cut them, including a box partly outside the
 *    window and one of zero width (nothing drawn).
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene_png.h"

enum { W = 128, H = 96 };

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s out.png\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, 0.0, -1.0); /* z = depth: eye z 0 maps to depth 0 */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);

    glClearColor(0.0f, 0.0f, 0.4f, 1.0f);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glEnable(GL_SCISSOR_TEST);
    glScissor(4, 60, 28, 30);
    glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glScissor(36, 60, 28, 30);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glScissor(68, 50, 26, 44);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);

    glScissor(98, 50, 26, 44);
    glDepthMask(GL_FALSE);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT); /* masked: depth stays 0.5 here */
    glDepthMask(GL_TRUE);
    glDisable(GL_SCISSOR_TEST);

    /* A ramp in depth over the depth-cleared boxes, 0.25 at its left to 0.75 at its
     * right: where the stored depth is 0.5 only its left half passes GL_LESS. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.9f, 0.9f);
    glVertex3f(66.0f, 48.0f, 0.25f);
    glVertex3f((float)W, 48.0f, 0.75f);
    glVertex3f((float)W, 94.0f, 0.75f);
    glVertex3f(66.0f, 94.0f, 0.25f);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* Scissored triangles. */
    static const int boxes[4][4] = {
        { 6, 6, 20, 30 }, { 40, 20, 50, 10 }, { 110, 2, 40, 40 }, { 60, 4, 0, 40 } };
    static const float tint[4][3] = {
        { 1.0f, 0.2f, 0.2f }, { 0.2f, 1.0f, 0.2f }, { 1.0f, 1.0f, 0.2f }, { 1.0f, 0.0f, 1.0f } };
    glEnable(GL_SCISSOR_TEST);
    for (int i = 0; i < 4; i++) {
        glScissor(boxes[i][0], boxes[i][1], boxes[i][2], boxes[i][3]);
        glColor3fv(tint[i]);
        glBegin(GL_TRIANGLES);
        glVertex2f(2.25f + 32 * i, 2.25f);
        glVertex2f(34.25f + 32 * i, 10.25f);
        glVertex2f(10.25f + 32 * i, 44.25f);
        glEnd();
    }
    glDisable(GL_SCISSOR_TEST);
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
