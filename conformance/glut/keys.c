/* A lit object turned by keys and mouse drags, in the style of the GL 1.x era's GLUT
 * demos: the arrow keys turn it 15 degrees, '+' and '-' move it nearer and farther,
 * 'l' switches lighting, 's' flat or smooth shading, a left-button drag turns it half
 * a degree a pixel, a middle-button press puts a marker where it was pressed (so the
 * press's window coordinates show); 'p' saves the frame (glut_dump.h) and ends. The picture
 * depends only on the input, never on time, so the freeglut build under Xvfb (keys sent
 * by xdotool) and PGL's (keys scripted by PGL_GLUT_EVENTS) must agree. */
#include <GL/glut.h>
#include <stdlib.h>

#include "glut_dump.h"

static float turn_x = 20.0f, turn_y = 30.0f, distance = 6.0f;
static int lit = 1, smooth = 1;
static int drag_x, drag_y, dragging;
static int marker_x = -1, marker_y = -1;

/* A box of half-sizes a, b, c with outward normals, one quad a face. */
static void box(float a, float b, float c)
{
    static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const int v[6][4][3] = {
        {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}},
        {{-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}, {-1, -1, -1}},
        {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}},
        {{-1, -1, 1}, {-1, -1, -1}, {1, -1, -1}, {1, -1, 1}},
        {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
        {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        glNormal3fv(n[f]);
        for (int k = 0; k < 4; k++)
            glVertex3f(a * v[f][k][0], b * v[f][k][1], c * v[f][k][2]);
    }
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
    if (lit)
        glEnable(GL_LIGHTING);
    else
        glDisable(GL_LIGHTING);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -distance);
    glRotatef(turn_x, 1.0f, 0.0f, 0.0f);
    glRotatef(turn_y, 0.0f, 1.0f, 0.0f);
    glColor3f(0.9f, 0.6f, 0.2f);
    box(1.0f, 0.6f, 0.4f);
    glTranslatef(0.0f, 1.0f, 0.0f);
    glColor3f(0.2f, 0.5f, 0.9f);
    box(0.3f, 0.4f, 0.3f);
    if (marker_x >= 0) {
        /* A 5 x 5 square centred on the pressed pixel, in window pixels. */
        const int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
        glDisable(GL_LIGHTING);
        glDisable(GL_DEPTH_TEST);
        glMatrixMode(GL_PROJECTION);
        glPushMatrix();
        glLoadIdentity();
        gluOrtho2D(0.0, w, 0.0, h);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glColor3f(1.0f, 1.0f, 1.0f);
        const int gl_y = h - 1 - marker_y; /* GLUT's y runs down from the top */
        glRecti(marker_x - 2, gl_y - 2, marker_x + 3, gl_y + 3);
        glMatrixMode(GL_PROJECTION);
        glPopMatrix();
        glMatrixMode(GL_MODELVIEW);
        glEnable(GL_DEPTH_TEST);
    }
    glut_dump_if_requested();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / (double)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case '+': distance -= 0.5f; break;
    case '-': distance += 0.5f; break;
    case 'l': lit = !lit; break;
    case 's': smooth = !smooth; break;
    case 'p': glut_dump_requested = 1; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case GLUT_KEY_LEFT: turn_y -= 15.0f; break;
    case GLUT_KEY_RIGHT: turn_y += 15.0f; break;
    case GLUT_KEY_UP: turn_x -= 15.0f; break;
    case GLUT_KEY_DOWN: turn_x += 15.0f; break;
    default: return;
    }
    glutPostRedisplay();
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON) {
        dragging = state == GLUT_DOWN;
        drag_x = x;
        drag_y = y;
    } else if (button == GLUT_MIDDLE_BUTTON && state == GLUT_DOWN) {
        marker_x = x;
        marker_y = y;
        glutPostRedisplay();
    }
}

static void motion(int x, int y)
{
    if (!dragging)
        return;
    turn_y += 0.5f * (float)(x - drag_x);
    turn_x += 0.5f * (float)(y - drag_y);
    drag_x = x;
    drag_y = y;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowPosition(0, 0);
    glutInitWindowSize(240, 180);
    glutCreateWindow("glut keys");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutMainLoop();
    return 0;
}
