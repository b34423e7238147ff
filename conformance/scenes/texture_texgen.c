/* Scene: texture coordinate generation (GL 1.1 section 2.10.4), one variant per mode.
 *
 *   object_linear  a checker fixed to a wavy surface by object-space planes in s and t,
 *                  drawn twice under different modelviews: it moves with the surface
 *   eye_linear     contour stripes: a 1D texture of one dark texel in sixteen, REPEAT,
 *                  s generated from an eye-space plane given under a rotated modelview
 *                  (so the plane is transformed by its inverse), on a smooth-shaded
 *                  terrain; then the terrain moved: the stripes stay put in eye space
 *   sphere_map     a sphere and a torus-like ring reflecting a 2D image by GL_SPHERE_MAP
 *                  in s and t, with r and q left to the current texture coordinates
 *
 * Generated coordinates go through the texture matrix and are interpolated with
 * perspective as any other (3.8), so the meshes are drawn under a perspective
 * projection. */
#include <math.h>

#include "texture_scene.h"

enum { W = 160, H = 120, GRID = 24 };

static float height(float x, float z)
{
    return 0.5f * sinf(1.3f * x) * cosf(0.9f * z) + 0.25f * sinf(2.1f * z + 0.5f);
}

/* A terrain over [-2, 2] x [-2, 2], normals from the height's slope. */
static void terrain(void)
{
    for (int j = 0; j < GRID; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= GRID; i++)
            for (int k = 1; k >= 0; k--) {
                float x = -2.0f + 4.0f * (float)i / GRID, z = -2.0f + 4.0f * (float)(j + k) / GRID;
                float y = height(x, z);
                float dx = (height(x + 0.01f, z) - y) / 0.01f, dz = (height(x, z + 0.01f) - y) / 0.01f;
                glColor3f(0.6f + 0.4f * y, 0.7f, 0.9f - 0.4f * y);
                glNormal3f(-dx, 1.0f, -dz);
                glVertex3f(x, y, z);
            }
        glEnd();
    }
}

static void sphere(float radius)
{
    const float pi = 3.14159265f;
    for (int i = 0; i < 16; i++) {
        float a0 = pi * (float)i / 16 - pi / 2, a1 = pi * (float)(i + 1) / 16 - pi / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= 24; j++) {
            float b = 2 * pi * (float)j / 24;
            glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
            glVertex3f(radius * cosf(a1) * cosf(b), radius * sinf(a1), radius * cosf(a1) * sinf(b));
            glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
            glVertex3f(radius * cosf(a0) * cosf(b), radius * sinf(a0), radius * cosf(a0) * sinf(b));
        }
        glEnd();
    }
}

static void ring(void)
{
    const float pi = 3.14159265f;
    for (int i = 0; i < 24; i++) {
        float a0 = 2 * pi * (float)i / 24, a1 = 2 * pi * (float)(i + 1) / 24;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= 12; j++) {
            float b = 2 * pi * (float)j / 12;
            for (int k = 0; k < 2; k++) {
                float a = k ? a1 : a0;
                glNormal3f(cosf(b) * cosf(a), sinf(b), cosf(b) * sinf(a));
                glVertex3f((1.0f + 0.3f * cosf(b)) * cosf(a), 0.3f * sinf(b),
                           (1.0f + 0.3f * cosf(b)) * sinf(a));
            }
        }
        glEnd();
    }
}

static void gen_plane(GLenum coord, GLenum mode, GLenum which, float a, float b, float c, float d)
{
    const GLfloat plane[4] = {a, b, c, d};
    glTexGeni(coord, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glTexGenfv(coord, which, plane);
}

static void object_linear(void)
{
    static const unsigned char c0[4] = {250, 240, 200, 255}, c1[4] = {160, 40, 40, 255};
    unsigned char *img = tex_image_checker(16, 16, 4, c0, c1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    tex_env_mode(GL_MODULATE);
    gen_plane(GL_S, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.3f, 0.0f, 0.1f, 0.0f);
    gen_plane(GL_T, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.0f, 0.2f, 0.3f, 0.5f);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glTranslatef(-1.4f, -0.3f, -5.0f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glScalef(0.6f, 0.6f, 0.6f);
    terrain();
    glLoadIdentity();
    glTranslatef(1.5f, 0.2f, -5.5f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glScalef(0.6f, 0.6f, 0.6f);
    terrain();
}

static void eye_linear(void)
{
    unsigned char stripe[16 * 4];
    for (int i = 0; i < 16; i++)
        tex_put(stripe + i * 4, i == 0 ? 20 : 255, i == 0 ? 20 : 255, i == 0 ? 60 : 255, 255);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripe);
    tex_filters(GL_TEXTURE_1D, GL_NEAREST, GL_NEAREST);
    tex_wraps(GL_TEXTURE_1D, GL_REPEAT, GL_REPEAT);
    glEnable(GL_TEXTURE_1D);
    tex_env_mode(GL_MODULATE);
    /* The plane is given under this modelview: eye space sees it tilted. */
    glRotatef(-20.0f, 0.0f, 0.0f, 1.0f);
    gen_plane(GL_S, GL_EYE_LINEAR, GL_EYE_PLANE, 0.0f, 2.5f, 0.0f, 0.1f);
    glEnable(GL_TEXTURE_GEN_S);
    glLoadIdentity();
    glTranslatef(-1.3f, -0.2f, -5.0f);
    glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
    glScalef(0.6f, 0.6f, 0.6f);
    terrain();
    glLoadIdentity();
    glTranslatef(1.4f, 0.4f, -5.5f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glScalef(0.6f, 0.6f, 0.6f);
    terrain();
}

static void sphere_map(void)
{
    unsigned char *img = tex_image_ramps(16, 16);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    tex_env_mode(GL_REPLACE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glTranslatef(-1.2f, 0.0f, -4.5f);
    sphere(1.0f);
    glLoadIdentity();
    glTranslatef(1.4f, 0.0f, -5.0f);
    glRotatef(55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    ring();
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png object_linear|eye_linear|sphere_map\n", argv[0]);
        return 2;
    }
    tex_scene s;
    tex_scene_open(&s, W, H);
    tex_scene_perspective(&s, 50.0);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    if (!strcmp(argv[2], "object_linear"))
        object_linear();
    else if (!strcmp(argv[2], "eye_linear"))
        eye_linear();
    else if (!strcmp(argv[2], "sphere_map"))
        sphere_map();
    else {
        fprintf(stderr, "unknown variant %s\n", argv[2]);
        return 2;
    }
    return tex_scene_close(&s, argv[1]);
}
