/* glut_spin: a GLUT program of the GL 1.x era's kind, unchanged on PGL under mpirun.
 *
 * A lit shape turns by itself (the idle callback, 2 degrees a frame), with a ring of
 * small cubes around it. Arrow keys and left-button drags turn the view, '+' and '-'
 * zoom, space pauses, 'w' switches solid and wire, 'f' fog, Esc ends. The right-button
 * menu picks the shape (torus, sphere, dodecahedron, icosahedron, cone, cylinder); a
 * viewer cannot open it, a PGL_GLUT_EVENTS script can ("0 menu right 2").
 *
 *   PGL_LISTEN=127.0.0.1:0 mpirun -np 2 ./glut_spin      then pgl-view 127.0.0.1:PORT
 *   PGL_GLUT_FRAMES=100 PGL_OUTPUT=f%03d.png mpirun -np 2 ./glut_spin */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

static float turn, view_x = 20.0f, view_y = 0.0f, distance = 7.0f;
static int paused, wire, fog, shape, frames;
static int drag_x, drag_y, dragging;

static void draw_shape(void)
{
    switch (shape) {
    case 0: wire ? glutWireTorus(0.4, 1.1, 24, 48) : glutSolidTorus(0.4, 1.1, 24, 48); break;
    case 1: wire ? glutWireSphere(1.3, 32, 20) : glutSolidSphere(1.3, 32, 20); break;
    case 2: glScalef(0.8f, 0.8f, 0.8f);
            wire ? glutWireDodecahedron() : glutSolidDodecahedron(); break;
    case 3: glScalef(1.4f, 1.4f, 1.4f);
            wire ? glutWireIcosahedron() : glutSolidIcosahedron(); break;
    case 4: glTranslatef(0.0f, 0.0f, -0.8f);
            wire ? glutWireCone(1.0, 1.8, 24, 6) : glutSolidCone(1.0, 1.8, 24, 6); break;
    default: glTranslatef(0.0f, 0.0f, -0.8f);
             wire ? glutWireCylinder(0.9, 1.6, 24, 4) : glutSolidCylinder(0.9, 1.6, 24, 4);
    }
}

static void display(void)
{
    char label[32];
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (fog)
        glEnable(GL_FOG);
    else
        glDisable(GL_FOG);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -distance);
    glRotatef(view_x, 1.0f, 0.0f, 0.0f);
    glRotatef(view_y, 0.0f, 1.0f, 0.0f);
    glPushMatrix();
    glRotatef(turn, 0.3f, 1.0f, 0.2f);
    glColor3f(0.9f, 0.55f, 0.2f);
    draw_shape();
    glPopMatrix();
    for (int i = 0; i < 12; i++) {
        glPushMatrix();
        glRotatef(30.0f * (float)i - turn * 0.5f, 0.0f, 1.0f, 0.0f);
        glTranslatef(2.6f, 0.0f, 0.0f);
        glRotatef(turn * 2.0f, 1.0f, 0.0f, 0.0f);
        glColor3f(0.2f + 0.06f * (float)i, 0.5f, 0.9f - 0.05f * (float)i);
        wire ? glutWireCube(0.35) : glutSolidCube(0.35);
        glPopMatrix();
    }
    /* The frame number in the title (bitmap text needs glRasterPos and glBitmap, which
     * the pixels stage is bringing). */
    snprintf(label, sizeof label, "glut_spin frame %d", frames);
    glutSetWindowTitle(label);
    glutSwapBuffers();
    frames++;
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / (double)(h > 0 ? h : 1), 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

static void idle(void)
{
    if (!paused)
        turn += 2.0f;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case '+': distance = distance > 3.0f ? distance - 0.5f : distance; break;
    case '-': distance += 0.5f; break;
    case ' ': paused = !paused; break;
    case 'w': wire = !wire; break;
    case 'f': fog = !fog; break;
    case 27: exit(0);
    }
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == GLUT_KEY_LEFT) view_y -= 10.0f;
    if (key == GLUT_KEY_RIGHT) view_y += 10.0f;
    if (key == GLUT_KEY_UP) view_x -= 10.0f;
    if (key == GLUT_KEY_DOWN) view_x += 10.0f;
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON) {
        dragging = state == GLUT_DOWN;
        drag_x = x;
        drag_y = y;
    }
}

static void motion(int x, int y)
{
    if (dragging) {
        view_y += 0.5f * (float)(x - drag_x);
        view_x += 0.5f * (float)(y - drag_y);
        drag_x = x;
        drag_y = y;
    }
}

static void choose_shape(int value)
{
    shape = value;
}

int main(int argc, char **argv)
{
    static const float fog_colour[4] = {0.12f, 0.12f, 0.18f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(640, 480);
    glutCreateWindow("glut_spin");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    glClearColor(fog_colour[0], fog_colour[1], fog_colour[2], 1.0f);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 5.0f);
    glFogf(GL_FOG_END, 11.0f);
    glutCreateMenu(choose_shape);
    glutAddMenuEntry("Torus", 0);
    glutAddMenuEntry("Sphere", 1);
    glutAddMenuEntry("Dodecahedron", 2);
    glutAddMenuEntry("Icosahedron", 3);
    glutAddMenuEntry("Cone", 4);
    glutAddMenuEntry("Cylinder", 5);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
