/* Probe: error rules of glLight, glLightModel, glMaterial, glColorMaterial, glFog and
 * their queries (GL 1.1 sections 2.13 and 3.9), and that a rejected call changes
 * nothing. */
#include <stdio.h>

#include "probe.h"

int main(void)
{
    OSMesaContext ctx = probe_context(16, 16);
    GLfloat f[4] = { 0, 0, 0, 0 };
    GLint v = 0;

    glGetIntegerv(GL_MAX_LIGHTS, &v);
    printf("GL_MAX_LIGHTS >= 8: %s\n", v >= 8 ? "yes" : "no");
    glLightf(GL_LIGHT0 + v, GL_SPOT_EXPONENT, 1.0f);
    probe_error("glLightf(GL_LIGHT0 + max)");
    glLightf(GL_LIGHT0, BAD_ENUM, 1.0f);
    probe_error("glLightf(bad pname)");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 100.0f);
    probe_error("glLightf(GL_SPOT_CUTOFF, 100)");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -1.0f);
    probe_error("glLightf(GL_SPOT_CUTOFF, -1)");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.0f);
    probe_error("glLightf(GL_SPOT_CUTOFF, 90)");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
    probe_error("glLightf(GL_SPOT_CUTOFF, 180)");
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 129.0f);
    probe_error("glLightf(GL_SPOT_EXPONENT, 129)");
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, -0.5f);
    probe_error("glLightf(GL_LINEAR_ATTENUATION, -0.5)");
    glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, f);
    printf("GL_SPOT_CUTOFF still 180: %s\n", f[0] == 180.0f ? "yes" : "no");
    glGetLightfv(GL_LIGHT0 + v, GL_AMBIENT, f);
    probe_error("glGetLightfv(GL_LIGHT0 + max)");
    glGetLightfv(GL_LIGHT0, BAD_ENUM, f);
    probe_error("glGetLightfv(bad pname)");

    glMaterialf(GL_FRONT, GL_SHININESS, 200.0f);
    probe_error("glMaterialf(GL_SHININESS, 200)");
    glMaterialf(GL_FRONT, GL_SHININESS, -1.0f);
    probe_error("glMaterialf(GL_SHININESS, -1)");
    glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
    probe_error("glMaterialf(GL_SHININESS, 128)");
    glMaterialfv(BAD_ENUM, GL_DIFFUSE, f);
    probe_error("glMaterialfv(bad face)");
    glMaterialfv(GL_FRONT, BAD_ENUM, f);
    probe_error("glMaterialfv(bad pname)");
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, f);
    probe_error("glGetMaterialfv(GL_FRONT_AND_BACK)");
    glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, f);
    probe_error("glGetMaterialfv(GL_AMBIENT_AND_DIFFUSE)");
    glGetMaterialfv(GL_BACK, GL_SHININESS, f);
    printf("back shininess still 0: %s\n", f[0] == 0.0f ? "yes" : "no");
    glBegin(GL_TRIANGLES);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    glEnd();
    probe_error("glMaterialf inside glBegin/glEnd");

    glColorMaterial(GL_FRONT, GL_SHININESS);
    probe_error("glColorMaterial(GL_SHININESS)");
    glColorMaterial(BAD_ENUM, GL_DIFFUSE);
    probe_error("glColorMaterial(bad face)");
    glLightModelf(BAD_ENUM, 1.0f);
    probe_error("glLightModelf(bad pname)");
    glBegin(GL_TRIANGLES);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1.0f);
    glEnd();
    probe_error("glLightf inside glBegin/glEnd");

    glFogi(GL_FOG_MODE, GL_LINE);
    probe_error("glFogi(GL_FOG_MODE, GL_LINE)");
    glFogf(GL_FOG_DENSITY, -1.0f);
    probe_error("glFogf(GL_FOG_DENSITY, -1)");
    glFogf(BAD_ENUM, 1.0f);
    probe_error("glFogf(bad pname)");
    glFogf(GL_FOG_START, -5.0f);
    probe_error("glFogf(GL_FOG_START, -5)");
    glHint(GL_FOG_HINT, GL_NICEST);
    probe_error("glHint(GL_FOG_HINT, GL_NICEST)");
    glGetIntegerv(GL_FOG_MODE, &v);
    printf("GL_FOG_MODE still GL_EXP: %s\n", v == GL_EXP ? "yes" : "no");

    glEnable(GL_LIGHT7);
    glEnable(GL_NORMALIZE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_FOG);
    glEnable(GL_LIGHTING);
    probe_error("glEnable of the lighting and fog caps");
    printf("enabled: %d %d %d %d %d %d\n", glIsEnabled(GL_LIGHT7), glIsEnabled(GL_LIGHT0),
           glIsEnabled(GL_NORMALIZE), glIsEnabled(GL_COLOR_MATERIAL), glIsEnabled(GL_FOG),
           glIsEnabled(GL_LIGHTING));
    probe_done(ctx);
    return 0;
}
