/* Scene: textured points and lines, and mipmaps built by GLU; one variant per argument.
 *
 *   points_lines   points of sizes 1 and 4 (every fragment of a point takes its
 *                  vertex's texture coordinates, GL 1.1 section 3.3), lines of widths 1
 *                  and 3 and line loops (coordinates interpolated along the line, 3.4),
 *                  with a 2D and a 1D texture, under perspective
 *   build_mipmaps  gluBuild2DMipmaps from a 50 x 30 RGB image (not a power of two:
 *                  GLU scales it first) and gluBuild1DMipmaps from 12 texels, drawn
 *                  magnified and minified on a receding floor with
 *                  GL_LINEAR_MIPMAP_LINEAR
 */
#include "texture_scene.h"

enum { W = 160, H = 120 };

static void points_lines(void)
{
    unsigned char *img = tex_image_ramps(8, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    tex_env_mode(GL_MODULATE);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (int size = 1; size <= 4; size += 3) {
        glPointSize((float)size);
        glBegin(GL_POINTS);
        for (int i = 0; i < 12; i++)
            for (int j = 0; j < 4; j++) {
                glTexCoord2f((float)i / 12.0f, (float)j / 4.0f + (size == 4 ? 0.1f : 0.0f));
                glVertex3f(-2.2f + 0.4f * (float)i, (size == 4 ? 0.2f : 1.0f) + 0.2f * (float)j, -4.0f - 0.2f * (float)j);
            }
        glEnd();
    }
    glPointSize(1.0f);
    for (int width = 1; width <= 3; width += 2) {
        glLineWidth((float)width);
        float y = width == 1 ? -0.3f : -1.0f;
        glBegin(GL_LINES);
        for (int k = 0; k < 6; k++) {
            glTexCoord2f(0.0f, (float)k / 6.0f);
            glVertex3f(-2.0f, y + 0.1f * (float)k, -3.5f);
            glTexCoord2f(1.0f, (float)k / 6.0f + 0.3f);
            glVertex3f(2.0f, y + 0.3f + 0.1f * (float)k, -5.5f);
        }
        glEnd();
    }
    glLineWidth(1.0f);
    /* A 1D texture on a line loop and a line strip. */
    unsigned char strip[8 * 4];
    for (int i = 0; i < 8; i++)
        tex_put(strip + i * 4, (i & 1) ? 255 : 40, 40 + 30 * i, 255 - 30 * i, 255);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, strip);
    tex_filters(GL_TEXTURE_1D, GL_NEAREST, GL_NEAREST);
    tex_wraps(GL_TEXTURE_1D, GL_REPEAT, GL_REPEAT);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 5; k++) {
        glTexCoord1f(0.5f * (float)k);
        glVertex3f(-2.0f + 0.6f * (float)(k % 2), -1.7f + 0.5f * (float)(k / 2), -4.0f);
    }
    glEnd();
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    for (int k = 0; k < 6; k++) {
        glTexCoord1f(0.4f * (float)k);
        glVertex3f(0.5f + 0.3f * (float)k, -1.6f + 0.25f * (float)(k & 1), -4.0f);
    }
    glEnd();
}

static void build_mipmaps(void)
{
    enum { IW = 50, IH = 30 };
    unsigned char rgb[IW * IH * 3];
    for (int t = 0; t < IH; t++)
        for (int s = 0; s < IW; s++) {
            unsigned char *p = rgb + (t * IW + s) * 3;
            p[0] = (unsigned char)(40 + 4 * s);
            p[1] = (unsigned char)(((s / 5 + t / 5) & 1) ? 220 : 50);
            p[2] = (unsigned char)(250 - 7 * t);
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLint status = gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, IW, IH, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    if (status != 0)
        fprintf(stderr, "gluBuild2DMipmaps: %d\n", (int)status);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    tex_env_mode(GL_REPLACE);
    tex_floor(-1.0f, 4.0f, -1.0f, -40.0f, 2.0f);
    tex_quad(-2.4f, 0.0f, -0.4f, 1.6f, -5.0f, 0.0f, 0.0f, 1.0f, 1.0f);

    unsigned char strip[12 * 3];
    for (int i = 0; i < 12; i++) {
        strip[i * 3] = (unsigned char)(20 * i);
        strip[i * 3 + 1] = (unsigned char)((i % 3) * 120);
        strip[i * 3 + 2] = (unsigned char)(240 - 20 * i);
    }
    status = gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 12, GL_RGB, GL_UNSIGNED_BYTE, strip);
    if (status != 0)
        fprintf(stderr, "gluBuild1DMipmaps: %d\n", (int)status);
    tex_filters(GL_TEXTURE_1D, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    tex_quad(0.4f, 0.0f, 2.4f, 1.6f, -5.0f, 0.0f, 0.0f, 1.0f, 1.0f);
    /* And minified: the same strip repeated over a small far quad. */
    tex_wraps(GL_TEXTURE_1D, GL_REPEAT, GL_REPEAT);
    tex_quad(0.4f, 1.8f, 2.4f, 2.2f, -5.0f, 0.0f, 0.0f, 6.0f, 1.0f);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png points_lines|build_mipmaps\n", argv[0]);
        return 2;
    }
    tex_scene s;
    tex_scene_open(&s, W, H);
    tex_scene_perspective(&s, 50.0);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    if (!strcmp(argv[2], "points_lines"))
        points_lines();
    else if (!strcmp(argv[2], "build_mipmaps"))
        build_mipmaps();
    else {
        fprintf(stderr, "unknown variant %s\n", argv[2]);
        return 2;
    }
    return tex_scene_close(&s, argv[1]);
}
