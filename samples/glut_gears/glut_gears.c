/* glut_gears: three meshing gears turned by the idle callback, through GLUT; the
 * benchmark of PGL's GLUT against freeglut on Mesa (bench.sh).
 *
 *   glut_gears [FRAMES [WIDTH HEIGHT]]     defaults: run until Esc, 640x480
 *
 * With FRAMES it ends after that many frames and prints the frames per second of the
 * frames after the first, timed by the program's own monotonic clock (rank 0 prints
 * under mpirun). Each gear is a display list built once: the toothed rim's front and
 * back as quad strips, the teeth's outer walls with one normal each, the bore smooth. */
#define _POSIX_C_SOURCE 200809L
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define PI_F 3.14159265f

static GLuint gear_list[3];
static float angle;
static long frames_wanted, frames_done;
static double first_frame_time;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A gear of `teeth` teeth between radii r_in (the bore) and r_out +- depth / 2, width w. */
static void gear(float r_in, float r_out, float w, int teeth, float depth)
{
    const float r0 = r_in, r1 = r_out - depth / 2.0f, r2 = r_out + depth / 2.0f;
    const float da = 2.0f * PI_F / (float)teeth / 4.0f;
    glShadeModel(GL_FLAT);
    for (int side = 0; side < 2; side++) {
        const float z = side ? -w * 0.5f : w * 0.5f;
        glNormal3f(0.0f, 0.0f, side ? -1.0f : 1.0f);
        glBegin(GL_QUAD_STRIP); /* the rim's face */
        for (int i = 0; i <= teeth; i++) {
            const float a = (float)i * 2.0f * PI_F / (float)teeth;
            const float b = side ? a + 3.0f * da : a;
            glVertex3f(r0 * cosf(a), r0 * sinf(a), z);
            glVertex3f(r1 * cosf(b), r1 * sinf(b), z);
        }
        glEnd();
        glBegin(GL_QUADS); /* the teeth's faces */
        for (int i = 0; i < teeth; i++) {
            const float a = (float)i * 2.0f * PI_F / (float)teeth;
            const float p[4][2] = {{r1, a}, {r2, a + da}, {r2, a + 2 * da}, {r1, a + 3 * da}};
            for (int k = 0; k < 4; k++) {
                const int kk = side ? 3 - k : k;
                glVertex3f(p[kk][0] * cosf(p[kk][1]), p[kk][0] * sinf(p[kk][1]), z);
            }
        }
        glEnd();
    }
    glBegin(GL_QUAD_STRIP); /* the outline's walls, one normal each */
    for (int i = 0; i < teeth; i++) {
        const float a = (float)i * 2.0f * PI_F / (float)teeth;
        const float pts[5][2] = {{r1, a}, {r2, a + da}, {r2, a + 2 * da}, {r1, a + 3 * da},
                                 {r1, a + 4 * da}};
        for (int k = 0; k < 4; k++) {
            const float x0 = pts[k][0] * cosf(pts[k][1]), y0 = pts[k][0] * sinf(pts[k][1]);
            const float x1 = pts[k + 1][0] * cosf(pts[k + 1][1]);
            const float y1 = pts[k + 1][0] * sinf(pts[k + 1][1]);
            const float len = sqrtf((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0));
            glNormal3f((y1 - y0) / len, -(x1 - x0) / len, 0.0f);
            glVertex3f(x0, y0, w * 0.5f);
            glVertex3f(x0, y0, -w * 0.5f);
        }
    }
    glVertex3f(r1, 0.0f, w * 0.5f);
    glVertex3f(r1, 0.0f, -w * 0.5f);
    glEnd();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP); /* the bore */
    for (int i = 0; i <= teeth; i++) {
        const float a = (float)i * 2.0f * PI_F / (float)teeth;
        glNormal3f(-cosf(a), -sinf(a), 0.0f);
        glVertex3f(r0 * cosf(a), r0 * sinf(a), -w * 0.5f);
        glVertex3f(r0 * cosf(a), r0 * sinf(a), w * 0.5f);
    }
    glEnd();
}

static void display(void)
{
    static const float place[3][3] = {{-3.0f, -2.0f, 1.0f}, {3.1f, -2.0f, -2.0f},
                                      {-3.1f, 4.2f, -2.0f}};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    for (int g = 0; g < 3; g++) {
        glPushMatrix();
        glTranslatef(place[g][0], place[g][1], 0.0f);
        glRotatef(place[g][2] * angle + (g ? -9.0f - 16.0f * (float)(g - 1) : 0.0f),
                  0.0f, 0.0f, 1.0f);
        glCallList(gear_list[g]);
        glPopMatrix();
    }
    glPopMatrix();
    glutSwapBuffers();
    if (++frames_done == 1)
        first_frame_time = now();
    if (frames_wanted && frames_done >= frames_wanted) {
        const double seconds = now() - first_frame_time;
        const char *rank = getenv("OMPI_COMM_WORLD_RANK");
        if (!rank || atoi(rank) == 0)
            printf("glut_gears %dx%d: %ld frames, %.1f frames/s\n",
                   glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT), frames_done,
                   seconds > 0.0 ? (double)(frames_done - 1) / seconds : 0.0);
        exit(0);
    }
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double aspect = (double)h / (double)(w > 0 ? w : 1);
    glFrustum(-1.0, 1.0, -aspect, aspect, 5.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -40.0f);
}

static void idle(void)
{
    angle += 2.0f;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 27)
        exit(0);
}

int main(int argc, char **argv)
{
    static const float light[4] = {5.0f, 5.0f, 10.0f, 0.0f};
    static const float colour[3][4] = {{0.8f, 0.1f, 0.0f, 1.0f}, {0.0f, 0.8f, 0.2f, 1.0f},
                                       {0.2f, 0.2f, 1.0f, 1.0f}};
    glutInit(&argc, argv);
    frames_wanted = argc > 1 ? atol(argv[1]) : 0;
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowPosition(0, 0);
    glutInitWindowSize(argc > 3 ? atoi(argv[2]) : 640, argc > 3 ? atoi(argv[3]) : 480);
    glutCreateWindow("glut_gears");
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    static const struct { float r_in, r_out, w; int teeth; } spec[3] = {
        {1.0f, 4.0f, 1.0f, 20}, {0.5f, 2.0f, 2.0f, 10}, {1.3f, 2.0f, 0.5f, 10}};
    for (int g = 0; g < 3; g++) {
        gear_list[g] = glGenLists(1);
        glNewList(gear_list[g], GL_COMPILE);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour[g]);
        gear(spec[g].r_in, spec[g].r_out, spec[g].w, spec[g].teeth, 0.7f);
        glEndList();
    }
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
