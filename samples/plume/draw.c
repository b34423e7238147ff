/* draw.c: particles as GL_POINTS coloured by speed, plus the box (see draw.h).
 *
 * The particles go through one glDrawArrays over a float position array and an
 * RGBA unsigned-byte colour array: a few calls a frame however many particles there are,
 * which is what a simulation handing its data to a GL would do. The colour ramp runs
 * from deep blue (0.3 times the jet speed and below: gas slowed by collisions and walls)
 * through cyan, green and yellow to red (1.6 times the jet speed), so the core, the
 * expanding fringe and the gas reflected from the walls tell apart. */
#include "draw.h"

#include <math.h>
#include <stdlib.h>

#include <GL/gl.h>
#include <GL/glu.h>

void plume_view_reset(plume_view *v)
{
    v->yaw = -32.0;
    v->pitch = 18.0;
    v->distance = 1.95;
    v->dragging = 0;
    v->last_x = v->last_y = 0.0f;
}

static const float RAMP[5][3] = {
    {0.10f, 0.15f, 0.85f}, {0.05f, 0.80f, 0.95f}, {0.20f, 0.90f, 0.25f},
    {1.00f, 0.90f, 0.10f}, {1.00f, 0.20f, 0.10f},
};

static void speed_colour(const double *v, unsigned char *out)
{
    double speed = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    double t = (speed - 0.3 * PLUME_JET_SPEED) / (1.3 * PLUME_JET_SPEED) * 4.0;
    if (t < 0.0)
        t = 0.0;
    if (t > 4.0)
        t = 4.0;
    int i = t >= 4.0 ? 3 : (int)t;
    double f = t - i;
    for (int k = 0; k < 3; k++) {
        double c = RAMP[i][k] + (RAMP[i + 1][k] - RAMP[i][k]) * f;
        out[k] = (unsigned char)lround(255.0 * c);
    }
}

static int fill_arrays(const plume_sim *s, plume_arrays *a)
{
    if (s->n > a->cap) {
        size_t cap = s->n + s->n / 4;
        float *xyz = realloc(a->xyz, cap * 3 * sizeof *xyz);
        if (!xyz)
            return -1;
        a->xyz = xyz;
        unsigned char *rgba = realloc(a->rgba, cap * 4);
        if (!rgba)
            return -1;
        a->rgba = rgba;
        a->cap = cap;
    }
    for (size_t i = 0; i < s->n; i++) {
        for (int k = 0; k < 3; k++)
            a->xyz[3 * i + k] = (float)s->p[i].x[k];
        speed_colour(s->p[i].v, a->rgba + 4 * i);
        a->rgba[4 * i + 3] = 255;
    }
    return 0;
}

/* The box's twelve edges and the nozzle's rim, in the simulation's coordinates. */
static void box_outline(void)
{
    const double x[2] = {0.0, PLUME_LX}, h = PLUME_HALF;
    glColor3f(0.55f, 0.6f, 0.7f);
    glBegin(GL_LINES);
    for (int i = 0; i < 2; i++) {
        /* the two end squares */
        glVertex3d(x[i], -h, -h); glVertex3d(x[i], h, -h);
        glVertex3d(x[i], h, -h); glVertex3d(x[i], h, h);
        glVertex3d(x[i], h, h); glVertex3d(x[i], -h, h);
        glVertex3d(x[i], -h, h); glVertex3d(x[i], -h, -h);
    }
    for (int j = 0; j < 4; j++) { /* the four long edges */
        double y = (j & 1) ? h : -h, z = (j & 2) ? h : -h;
        glVertex3d(0.0, y, z);
        glVertex3d(PLUME_LX, y, z);
    }
    glEnd();
    glColor3f(0.95f, 0.95f, 0.95f);
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 32; i++) {
        double a = 2.0 * 3.14159265358979323846 * i / 32;
        glVertex3d(0.0, 0.12 * cos(a), 0.12 * sin(a));
    }
    glEnd();
}

int plume_draw(const plume_sim *s, plume_arrays *a, const plume_view *v, int rank, int width,
               int height)
{
    int ok = fill_arrays(s, a) == 0;
    glViewport(0, 0, width, height);
    glClearColor(0.02f, 0.02f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)width / height, 0.1, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(0.0, 0.0, -v->distance * PLUME_LX);
    glRotated(v->pitch, 1.0, 0.0, 0.0);
    glRotated(v->yaw, 0.0, 1.0, 0.0);
    glTranslated(-0.5 * PLUME_LX, 0.0, 0.0);
    if (rank == 0)
        box_outline();
    if (ok && s->n > 0) {
        glPointSize(1.0f);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, a->xyz);
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, a->rgba);
        glDrawArrays(GL_POINTS, 0, (GLsizei)s->n);
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
    }
    return ok ? 0 : -1;
}

void plume_arrays_free(plume_arrays *a)
{
    free(a->xyz);
    free(a->rgba);
    a->xyz = NULL;
    a->rgba = NULL;
    a->cap = 0;
}
