/* Bitmap text in every GLUT font: a line in each, glutBitmapString with a newline, and
 * single characters from the upper half of Latin-1, over a coloured band so that the
 * glyphs' placement shows. (No apostrophe or grave accent: see CMakeLists.txt.) 'p' saves the frame (glut_dump.h). */
#include <GL/freeglut.h>
#include <stdlib.h>

#include "glut_dump.h"

static void display(void)
{
    void *fonts[] = {GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_TIMES_ROMAN_10,
                     GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10,
                     GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18};
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.2f, 0.3f, 0.5f);
    glRecti(0, 0, 160, 40);
    int y = glutGet(GLUT_WINDOW_HEIGHT) - 4;
    for (int f = 0; f < 7; f++) {
        y -= glutBitmapHeight(fonts[f]);
        glColor3f(1.0f, 0.9f - 0.1f * (float)f, 0.3f + 0.1f * (float)f);
        glRasterPos2i(4, y);
        glutBitmapString(fonts[f], (const unsigned char *)"GLUT fonts: Ag-x{|}");
        for (int c = 0; c < 6; c++)
            glutBitmapCharacter(fonts[f], 0xC0 + 7 * c + f);
    }
    glColor3f(0.9f, 0.9f, 0.9f);
    glRasterPos2i(170, 30);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)"two\nlines");
    glut_dump_if_requested();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, w, 0.0, h);
    glMatrixMode(GL_MODELVIEW);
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
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowPosition(0, 0);
    glutInitWindowSize(320, 150);
    glutCreateWindow("glut text");
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
