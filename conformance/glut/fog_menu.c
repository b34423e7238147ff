/* A menu-driven fog mode, in the style of the GL 1.x era's demos: a row of boxes going
 * into the distance, and a menu on the right button choosing linear, exponential or
 * squared-exponential fog or none, with a submenu of densities. The menu-status
 * callback counts the times the menu was used, and the count colours a marker, so the
 * picture shows that it ran. 'p' saves the frame (glut_dump.h). */
#include <GL/glut.h>
#include <stdlib.h>

#include "glut_dump.h"

static GLint fog_mode = GL_LINEAR;
static int fog_on = 1;
static float density = 0.25f;
static int menu_uses;

static void box(void)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex3f(-0.5f, -0.5f, 0.5f); glVertex3f(0.5f, -0.5f, 0.5f);
    glVertex3f(0.5f, 0.5f, 0.5f); glVertex3f(-0.5f, 0.5f, 0.5f);
    glNormal3f(1, 0, 0);
    glVertex3f(0.5f, -0.5f, 0.5f); glVertex3f(0.5f, -0.5f, -0.5f);
    glVertex3f(0.5f, 0.5f, -0.5f); glVertex3f(0.5f, 0.5f, 0.5f);
    glNormal3f(0, 1, 0);
    glVertex3f(-0.5f, 0.5f, 0.5f); glVertex3f(0.5f, 0.5f, 0.5f);
    glVertex3f(0.5f, 0.5f, -0.5f); glVertex3f(-0.5f, 0.5f, -0.5f);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (fog_on)
        glEnable(GL_FOG);
    else
        glDisable(GL_FOG);
    glFogi(GL_FOG_MODE, fog_mode);
    glFogf(GL_FOG_DENSITY, density);
    glLoadIdentity();
    glColor3f(0.8f, 0.3f, 0.2f);
    for (int i = 0; i < 6; i++) {
        glPushMatrix();
        glTranslatef(-1.2f + 0.6f * (float)i, -0.3f, -3.0f - 2.0f * (float)i);
        glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
        glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
        box();
        glPopMatrix();
    }
    /* The marker: one step of green per use of the menu. */
    glDisable(GL_FOG);
    glDisable(GL_LIGHTING);
    glColor3f(0.0f, 0.2f * (float)menu_uses, 0.0f);
    glBegin(GL_QUADS);
    glVertex3f(1.2f, 0.9f, -3.0f); glVertex3f(1.5f, 0.9f, -3.0f);
    glVertex3f(1.5f, 1.2f, -3.0f); glVertex3f(1.2f, 1.2f, -3.0f);
    glEnd();
    glEnable(GL_LIGHTING);
    glut_dump_if_requested();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void fog_menu(int value)
{
    fog_on = value != 0;
    if (value)
        fog_mode = value;
    glutPostRedisplay();
}

static void density_menu(int value)
{
    density = (float)value / 100.0f;
    glutPostRedisplay();
}

static void menu_status(int status, int x, int y)
{
    (void)x;
    (void)y;
    if (status == GLUT_MENU_NOT_IN_USE)
        menu_uses++;
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 'p') {
        glut_dump_requested = 1;
        glutPostRedisplay();
    } else if (key == 27) {
        exit(0);
    }
}

int main(int argc, char **argv)
{
    static const float fog_colour[4] = {0.6f, 0.6f, 0.7f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowPosition(0, 0);
    glutInitWindowSize(320, 200);
    glutCreateWindow("glut fog menu");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.8f, 0.3f, 0.2f);
    glClearColor(0.6f, 0.6f, 0.7f, 1.0f);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 14.0f);
    int densities = glutCreateMenu(density_menu);
    glutAddMenuEntry("Thin", 10);
    glutAddMenuEntry("Thick", 35);
    glutCreateMenu(fog_menu);
    glutAddMenuEntry("Linear", GL_LINEAR);
    glutAddMenuEntry("Exponential", GL_EXP);
    glutAddMenuEntry("Exponential squared", GL_EXP2);
    glutAddMenuEntry("Off", 0);
    glutAddSubMenu("Density", densities);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutMenuStatusFunc(menu_status);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
