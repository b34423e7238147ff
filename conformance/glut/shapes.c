/* Every GLUT shape in one window, each in a cell of its own, lit, turned so that
 * several faces show: 'w' switches between solid and wire shapes, 'l' switches
 * lighting, 'p' saves the frame (glut_dump.h). Built against freeglut it shows
 * freeglut's shapes, against PGL PGL's: the same vertices and normals should give the
 * same picture. */
#include <GL/freeglut.h> /* the cylinder, the sponge, the rhombic dodecahedron */
#include <stdlib.h>

#include "glut_dump.h"

#define COLUMNS 4
#define ROWS 3
static int wire, lit = 1;

static void shape(int which)
{
    static double sponge_offset[3] = {0.0, 0.0, 0.0};
    switch (which) {
    case 0: wire ? glutWireCube(1.2) : glutSolidCube(1.2); break;
    case 1: wire ? glutWireSphere(0.9, 14, 9) : glutSolidSphere(0.9, 14, 9); break;
    case 2: wire ? glutWireCone(0.7, 1.4, 12, 4) : glutSolidCone(0.7, 1.4, 12, 4); break;
    case 3: wire ? glutWireTorus(0.25, 0.6, 10, 16) : glutSolidTorus(0.25, 0.6, 10, 16); break;
    case 4: glScalef(0.55f, 0.55f, 0.55f);
            wire ? glutWireDodecahedron() : glutSolidDodecahedron(); break;
    case 5: wire ? glutWireOctahedron() : glutSolidOctahedron(); break;
    case 6: wire ? glutWireTetrahedron() : glutSolidTetrahedron(); break;
    case 7: wire ? glutWireIcosahedron() : glutSolidIcosahedron(); break;
    case 8: wire ? glutWireRhombicDodecahedron() : glutSolidRhombicDodecahedron(); break;
    case 9: glTranslatef(0.0f, 0.0f, -0.6f);
            wire ? glutWireCylinder(0.6, 1.2, 11, 3) : glutSolidCylinder(0.6, 1.2, 11, 3); break;
    case 10: wire ? glutWireSierpinskiSponge(2, sponge_offset, 1.0)
                  : glutSolidSierpinskiSponge(2, sponge_offset, 1.0); break;
    case 11: wire ? glutWireSphere(0.9, 30, 20) : glutSolidSphere(0.9, 30, 20); break;
    }
}

static void display(void)
{
    const int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    const int cw = w / COLUMNS, ch = h / ROWS;
    glViewport(0, 0, w, h);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (lit)
        glEnable(GL_LIGHTING);
    else
        glDisable(GL_LIGHTING);
    for (int i = 0; i < COLUMNS * ROWS; i++) {
        glViewport((i % COLUMNS) * cw, (ROWS - 1 - i / COLUMNS) * ch, cw, ch);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1.2 * cw / ch, 1.2 * cw / ch, -1.2, 1.2, -5.0, 5.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(-35.0f + 7.0f * (float)i, 0.0f, 1.0f, 0.0f);
        glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
        glColor3f(0.3f + 0.05f * (float)i, 0.7f, 1.0f - 0.06f * (float)i);
        shape(i);
    }
    glut_dump_if_requested();
    glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'w': wire = !wire; break;
    case 'l': lit = !lit; break;
    case 'p': glut_dump_requested = 1; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    static const float light_position[4] = {1.0f, 2.0f, 3.0f, 0.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowPosition(0, 0);
    glutInitWindowSize(400, 300);
    glutCreateWindow("glut shapes");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
