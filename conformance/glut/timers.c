/* Idle animation and timers, with no input at all: the idle callback turns a wheel
 * 6 degrees a call for 12 calls, then hands over to a chain of timers that turn a
 * second wheel 20 degrees every 30 ms, five times; the last one saves the frame
 * (glut_dump.h). Two timers set for the same moment must fire in the order they were
 * set, and GLUT_ELAPSED_TIME must have advanced by the chain's delays: each outcome
 * colours a marker. The picture counts calls, never reads the clock's value, so it is
 * the same whatever the machine's speed. */
#include <GL/glut.h>
#include <stdlib.h>

#include "glut_dump.h"

static int idle_calls, timer_ticks, order_ok = -1, clock_ok = -1;
static int first_fired;
static int chain_start_ms;

static void wheel(float turn, float x, float r, float g, float b)
{
    glPushMatrix();
    glTranslatef(x, 0.0f, 0.0f);
    glRotatef(turn, 0.0f, 0.0f, 1.0f);
    glColor3f(r, g, b);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(0.8f, -0.15f);
    glVertex2f(0.8f, 0.15f);
    glEnd();
    glBegin(GL_QUADS);
    glVertex2f(-0.1f, -0.1f); glVertex2f(0.1f, -0.1f);
    glVertex2f(0.1f, 0.9f); glVertex2f(-0.1f, 0.9f);
    glEnd();
    glPopMatrix();
}

static void marker(int state, float x)
{
    glColor3f(state < 0 ? 0.3f : state ? 0.0f : 1.0f, state > 0 ? 1.0f : 0.0f, 0.0f);
    glRectf(x, -0.9f, x + 0.2f, -0.7f);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    wheel(6.0f * (float)idle_calls, -1.0f, 0.9f, 0.8f, 0.2f);
    wheel(20.0f * (float)timer_ticks, 1.0f, 0.2f, 0.7f, 0.9f);
    marker(order_ok, -1.5f);
    marker(clock_ok, -1.2f);
    glut_dump_if_requested();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0 * w / h, 2.0 * w / h, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}

static void tick(int value)
{
    timer_ticks++;
    if (value < 5) {
        glutTimerFunc(30, tick, value + 1);
    } else {
        clock_ok = glutGet(GLUT_ELAPSED_TIME) - chain_start_ms >= 5 * 30;
        glut_dump_requested = 1;
    }
    glutPostRedisplay();
}

static void same_moment(int value)
{
    if (value == 1)
        first_fired = 1;
    else
        order_ok = first_fired;
}

static void idle(void)
{
    idle_calls++;
    glutPostRedisplay();
    if (idle_calls == 12) {
        glutIdleFunc(NULL);
        chain_start_ms = glutGet(GLUT_ELAPSED_TIME);
        glutTimerFunc(5, same_moment, 1);
        glutTimerFunc(5, same_moment, 2);
        glutTimerFunc(30, tick, 1);
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowPosition(0, 0);
    glutInitWindowSize(200, 100);
    glutCreateWindow("glut timers");
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
