/* Scene: texturing combined with the rest of the pipeline, as visualization codes use
 * it; one variant per argument.
 *
 *   lit       a lit, smooth-shaded sphere and floor under GL_MODULATE with a white
 *             material: the lit colour (2.13) is the fragment colour the texture
 *             multiplies (3.8.5), specular included
 *   colormap  a 1D colour map on a smooth-shaded mesh, the texture coordinate being
 *             the data value at each vertex (a 1D GL_LINEAR texture of eight colours,
 *             GL_CLAMP, GL_REPLACE): colours follow the data between vertices instead
 *             of blending the vertices' colours
 *   matrix    the texture matrix (2.10.2): glMatrixMode(GL_TEXTURE) with rotate, scale
 *             and translate, nested glPushMatrix/glPopMatrix on the texture stack, and
 *             glLoadIdentity; each quad is drawn with the same coordinates
 *   matrix_mesa  the Mesa side of "matrix": Mesa 22 (llvmpipe and softpipe alike) draws
 *             the first primitive after a glPopMatrix of the texture stack, when a
 *             primitive was drawn since the push, with an identity texture matrix
 *             although glGetFloatv(GL_TEXTURE_MATRIX) answers the restored one. A
 *             glTranslatef(0, 0, 0) after each pop (no change to the matrix) makes it
 *             use the restored matrix, so the reference shows what section 2.10.2 says
 *   fog       a textured floor and wall under linear fog: fog applies to the textured
 *             colour (3.9 follows 3.8 in the order of fragment operations), so far
 *             texels fade to the fog colour
 */
#include <math.h>

#include "texture_scene.h"

enum { W = 160, H = 120 };

static void sphere(void)
{
    const float pi = 3.14159265f;
    for (int i = 0; i < 16; i++) {
        float a0 = pi * (float)i / 16 - pi / 2, a1 = pi * (float)(i + 1) / 16 - pi / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= 24; j++) {
            float b = 2 * pi * (float)j / 24;
            glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
            glTexCoord2f((float)j / 24 * 2.0f, (float)(i + 1) / 16);
            glVertex3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
            glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
            glTexCoord2f((float)j / 24 * 2.0f, (float)i / 16);
            glVertex3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
        }
        glEnd();
    }
}

static void checker_texture(void)
{
    static const unsigned char c0[4] = {255, 250, 240, 255}, c1[4] = {60, 110, 200, 255};
    unsigned char *img = tex_image_checker(32, 32, 4, c0, c1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
}

static void lit(void)
{
    static const GLfloat pos[4] = {-0.5f, 1.0f, 0.8f, 0.0f}, white[4] = {1, 1, 1, 1};
    static const GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    checker_texture();
    tex_env_mode(GL_MODULATE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glTranslatef(0.0f, 0.2f, -4.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    sphere();
    glLoadIdentity();
    glNormal3f(0.0f, 1.0f, 0.0f);
    tex_floor(-1.2f, 3.0f, -1.5f, -12.0f, 3.0f);
}

static float data_value(float x, float y)
{
    return 0.5f + 0.5f * sinf(2.2f * x) * cosf(1.7f * y + 0.3f * x);
}

static void colormap(void)
{
    static const unsigned char map[8][4] = {
        {20, 20, 140, 255}, {30, 90, 220, 255}, {40, 190, 230, 255}, {60, 210, 120, 255},
        {200, 230, 50, 255}, {250, 170, 30, 255}, {230, 70, 20, 255}, {140, 10, 10, 255},
    };
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, map);
    tex_filters(GL_TEXTURE_1D, GL_LINEAR, GL_LINEAR);
    tex_wraps(GL_TEXTURE_1D, GL_CLAMP, GL_CLAMP);
    glEnable(GL_TEXTURE_1D);
    tex_env_mode(GL_REPLACE);
    glTranslatef(0.0f, -0.1f, -4.0f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    enum { N = 14 };
    for (int j = 0; j < N; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= N; i++)
            for (int k = 1; k >= 0; k--) {
                float x = -2.2f + 4.4f * (float)i / N, y = -1.6f + 3.2f * (float)(j + k) / N;
                float v = data_value(x, y);
                glColor3f(v, 0.5f, 1.0f - v); /* unseen under REPLACE */
                glTexCoord1f(v);
                glVertex3f(x, y, 0.4f * v);
            }
        glEnd();
    }
}

/* The pop of the texture stack, and the no-op that Mesa needs after it (matrix_mesa). */
static void pop_texture(int nudge)
{
    glPopMatrix();
    if (nudge)
        glTranslatef(0.0f, 0.0f, 0.0f);
}

static void matrix(int nudge)
{
    unsigned char *img = tex_image_ramps(8, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    tex_wraps(GL_TEXTURE_2D, GL_REPEAT, GL_REPEAT);
    glEnable(GL_TEXTURE_2D);
    tex_env_mode(GL_REPLACE);
    tex_scene pixels = {0, 0, W, H};
    tex_scene_pixels(&pixels);
    glMatrixMode(GL_TEXTURE);
    tex_quad(4, 64, 52, 112, 0, 0, 0, 1, 1);          /* identity */
    glPushMatrix();
    glTranslatef(0.5f, 0.5f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glTranslatef(-0.5f, -0.5f, 0.0f);
    tex_quad(56, 64, 104, 112, 0, 0, 0, 1, 1);        /* rotated about the centre */
    glPushMatrix();
    glScalef(2.0f, 0.5f, 1.0f);
    tex_quad(108, 64, 156, 112, 0, 0, 0, 1, 1);       /* and scaled */
    pop_texture(nudge);
    tex_quad(4, 8, 52, 56, 0, 0, 0, 1, 1);            /* rotated only again */
    pop_texture(nudge);
    tex_quad(56, 8, 104, 56, 0, 0, 0, 1, 1);          /* identity again */
    glScalef(-1.5f, 1.5f, 1.0f);
    glTranslatef(0.25f, 0.0f, 0.0f);
    tex_quad(108, 8, 156, 56, 0, 0, 0, 1, 1);         /* mirrored, scaled, moved */
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

static void fog(void)
{
    static const GLfloat fog_colour[4] = {0.7f, 0.7f, 0.75f, 1.0f};
    checker_texture();
    tex_env_mode(GL_MODULATE);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 14.0f);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glHint(GL_FOG_HINT, GL_NICEST);
    glColor3f(1.0f, 0.9f, 0.8f);
    tex_floor(-1.0f, 3.0f, -1.0f, -24.0f, 3.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS); /* a wall running away on the right */
    for (int k = 0; k < 6; k++) {
        float z0 = -2.0f - 3.0f * (float)k, z1 = z0 - 3.0f;
        glTexCoord2f((float)k, 0.0f);
        glVertex3f(2.0f, -1.0f, z0);
        glTexCoord2f((float)k + 1.0f, 0.0f);
        glVertex3f(2.0f, -1.0f, z1);
        glTexCoord2f((float)k + 1.0f, 1.0f);
        glVertex3f(2.0f, 1.5f, z1);
        glTexCoord2f((float)k, 1.0f);
        glVertex3f(2.0f, 1.5f, z0);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png lit|colormap|matrix|matrix_mesa|fog\n", argv[0]);
        return 2;
    }
    tex_scene s;
    tex_scene_open(&s, W, H);
    tex_scene_perspective(&s, 50.0);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    if (!strcmp(argv[2], "fog"))
        glClearColor(0.7f, 0.7f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    if (!strcmp(argv[2], "lit"))
        lit();
    else if (!strcmp(argv[2], "colormap"))
        colormap();
    else if (!strcmp(argv[2], "matrix") || !strcmp(argv[2], "matrix_mesa"))
        matrix(!strcmp(argv[2], "matrix_mesa"));
    else if (!strcmp(argv[2], "fog"))
        fog();
    else {
        fprintf(stderr, "unknown variant %s\n", argv[2]);
        return 2;
    }
    return tex_scene_close(&s, argv[1]);
}
