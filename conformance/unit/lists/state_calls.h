/* A fixed mix of valid state calls, shared by the list replay test and its benchmark:
 * call k of the mix (k = 0, 1, ...) touches every kind of state a list compiles as one
 * operation, cycling through them, with values that change from call to call. */
#ifndef PGL_TEST_STATE_CALLS_H
#define PGL_TEST_STATE_CALLS_H

#include <GL/gl.h>

#define STATE_CALL_KINDS 24

/* Makes call k of the mix; every call is valid outside glBegin/glEnd. */
static void state_call(int k)
{
    const float f = (float)(k % 7) * 0.125f;
    const GLfloat v[4] = {f, 0.5f, 1.0f - f, 1.0f};
    switch (k % STATE_CALL_KINDS) {
    case 0: glEnable(GL_DEPTH_TEST); break;
    case 1: glDepthFunc(k & 32 ? GL_LEQUAL : GL_LESS); break;
    case 2: glDisable(GL_DEPTH_TEST); break;
    case 3: glCullFace(k & 32 ? GL_FRONT : GL_BACK); break;
    case 4: glShadeModel(k & 32 ? GL_FLAT : GL_SMOOTH); break;
    case 5: glPushMatrix(); break;
    case 6: glTranslatef(f, -f, 0.25f); break;
    case 7: glRotatef(10.0f * f, 0.0f, 0.0f, 1.0f); break;
    case 8: glPopMatrix(); break;
    case 9: glLightfv(GL_LIGHT0 + (GLenum)(k % 8), GL_DIFFUSE, v); break;
    case 10: glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, v); break;
    case 11: glFogf(GL_FOG_DENSITY, f); break;
    case 12: glHint(GL_FOG_HINT, k & 32 ? GL_NICEST : GL_FASTEST); break;
    case 13: glPointSize(1.0f + f); break;
    case 14: glLineWidth(1.0f + f); break;
    case 15: glScissor(k % 5, 0, 8, 8); break;
    case 16: glPolygonMode(GL_FRONT, k & 32 ? GL_LINE : GL_FILL); break;
    case 17: glFrontFace(k & 32 ? GL_CW : GL_CCW); break;
    case 18: glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, (float)(k & 1)); break;
    case 19: glColorMaterial(GL_FRONT, k & 32 ? GL_DIFFUSE : GL_AMBIENT_AND_DIFFUSE); break;
    case 20: glClearColor(f, f, f, 1.0f); break;
    case 21: glDepthRange(0.0, 1.0 - f); break;
    case 22: glMatrixMode(GL_MODELVIEW); break;
    default: glColorMask(GL_TRUE, (GLboolean)(k & 1), GL_TRUE, GL_TRUE); break;
    }
}

#endif
