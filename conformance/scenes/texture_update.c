/* Scene: changing a texture's image (GL 1.1 section 3.8.2: glTexSubImage2D,
 * glCopyTexImage2D, glCopyTexSubImage2D) and changing texture state between two draws
 * of one frame, one variant per argument.
 *
 *   subimage         glTexSubImage2D over part of a 16 x 16 texture, then drawn
 *   copyimage        shapes drawn, then copied into a texture by glCopyTexImage2D and
 *                    drawn magnified beside them
 *   copysubimage     part of the frame copied into part of a checker texture
 *   deferred_subimage, deferred_teximage, deferred_copyteximage, deferred_delete,
 *   deferred_filter, deferred_env
 *                    within one frame (no glFinish or glFlush between), a quad is drawn
 *                    with a texture, the texture changes (glTexSubImage2D; glTexImage2D
 *                    of another image and size; glCopyTexImage2D from the frame;
 *                    glDeleteTextures then a new texture under the same name;
 *                    glTexParameter of the filters; glTexEnv mode and colour), and a
 *                    second quad with the same coordinates is drawn beside it. GL is
 *                    immediate in meaning (2.1): the first quad must show the old state,
 *                    the second the new one, whenever the implementation really draws.
 *                    A third change and a third quad make each case happen twice.
 */
#include "texture_scene.h"

enum { W = 160, H = 120 };

static void load(int size, unsigned char *(*make)(int, int))
{
    unsigned char *img = make(size, size);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
}

static unsigned char *ramps(int w, int h) { return tex_image_ramps(w, h); }

static unsigned char *checker(int w, int h)
{
    static const unsigned char c0[4] = {240, 240, 240, 255}, c1[4] = {200, 60, 40, 255};
    return tex_image_checker(w, h, 2, c0, c1);
}

/* A solid w x h patch of one colour. */
static void sub_patch(int x, int y, int w, int h, int r, int g, int b)
{
    unsigned char *img = malloc((size_t)w * (size_t)h * 4);
    if (!img)
        exit(1);
    for (int i = 0; i < w * h; i++)
        tex_put(img + i * 4, r, g, b, 255);
    glTexSubImage2D(GL_TEXTURE_2D, 0, x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
}

/* Untextured shapes in [x, x + 32) x [y, y + 32): what the copies copy. */
static void shapes(float x, float y)
{
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.1f);
    glVertex2f(x + 1.0f, y + 1.0f);
    glColor3f(0.1f, 1.0f, 0.2f);
    glVertex2f(x + 31.0f, y + 4.0f);
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex2f(x + 12.0f, y + 30.0f);
    glEnd();
    glColor3f(1.0f, 1.0f, 0.3f);
    glRectf(x + 20.0f, y + 18.0f, x + 30.0f, y + 30.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glEnable(GL_TEXTURE_2D);
}

static void quad_at(int slot)
{
    float x = 4.0f + 52.0f * (float)slot;
    tex_quad(x, 40.0f, x + 48.0f, 88.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
}

static int deferred(const char *v)
{
    GLuint name = 7;
    glBindTexture(GL_TEXTURE_2D, name);
    load(16, ramps);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    tex_env_mode(GL_REPLACE);
    if (!strcmp(v, "deferred_copyteximage"))
        shapes(10.0f, 90.0f);
    quad_at(0);
    for (int step = 1; step <= 2; step++) {
        if (!strcmp(v, "deferred_subimage")) {
            sub_patch(2 + 4 * step, 3, 5, 9, step == 1 ? 250 : 20, 250, step == 1 ? 20 : 250);
        } else if (!strcmp(v, "deferred_teximage")) {
            load(step == 1 ? 8 : 4, step == 1 ? checker : ramps);
        } else if (!strcmp(v, "deferred_copyteximage")) {
            /* The second copy must see what was drawn over the region since the first. */
            if (step == 2) {
                glDisable(GL_TEXTURE_2D);
                glColor3f(0.0f, 0.9f, 0.9f);
                glRectf(14.0f, 92.0f, 30.0f, 100.0f);
                glColor3f(1.0f, 1.0f, 1.0f);
                glEnable(GL_TEXTURE_2D);
            }
            /* 16 x 16 on a 48-pixel quad: 3 pixels a texel, so no pixel centre falls on
             * a texel edge, where GL_NEAREST's choice hangs on the last bit of the
             * interpolated coordinate (with 32 texels, every third pixel would: 2.1.1
             * lets two implementations round it either way). */
            glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 10, 90, 16, 16, 0);
        } else if (!strcmp(v, "deferred_delete")) {
            glDeleteTextures(1, &name);
            glBindTexture(GL_TEXTURE_2D, name);
            load(step == 1 ? 4 : 8, step == 1 ? checker : ramps);
            /* A new object has the initial parameters: mipmapped minification with no
             * mipmaps would disable texturing, so set them again. */
            tex_filters(GL_TEXTURE_2D, GL_NEAREST, step == 1 ? GL_NEAREST : GL_LINEAR);
        } else if (!strcmp(v, "deferred_filter")) {
            tex_filters(GL_TEXTURE_2D, GL_LINEAR, step == 1 ? GL_LINEAR : GL_NEAREST);
            if (step == 2)
                tex_wraps(GL_TEXTURE_2D, GL_CLAMP, GL_CLAMP);
        } else if (!strcmp(v, "deferred_env")) {
            static const GLfloat colour[2][4] = {{1.0f, 0.5f, 0.0f, 1.0f}, {0.0f, 0.3f, 1.0f, 1.0f}};
            tex_env_mode(step == 1 ? GL_MODULATE : GL_BLEND);
            glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, colour[step - 1]);
            glColor3f(0.9f, 0.6f, 0.3f);
        } else {
            return 0;
        }
        quad_at(step);
    }
    return 1;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png subimage|copyimage|copysubimage|deferred_*\n", argv[0]);
        return 2;
    }
    const char *v = argv[2];
    tex_scene s;
    tex_scene_open(&s, W, H);
    tex_scene_pixels(&s);
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    tex_env_mode(GL_REPLACE);
    if (!strcmp(v, "subimage")) {
        load(16, ramps);
        tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
        sub_patch(3, 5, 8, 4, 250, 250, 250);
        sub_patch(0, 15, 16, 1, 0, 0, 0);   /* the top row */
        sub_patch(15, 0, 1, 16, 255, 0, 0); /* the right column */
        tex_quad(10.0f, 10.0f, 110.0f, 110.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
    } else if (!strcmp(v, "copyimage")) {
        shapes(4.0f, 4.0f);
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 32, 32, 0);
        tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
        tex_quad(50.0f, 10.0f, 146.0f, 106.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
    } else if (!strcmp(v, "copysubimage")) {
        load(32, checker);
        tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
        shapes(4.0f, 4.0f);
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 8, 4, 12, 10, 16, 20);
        tex_quad(50.0f, 10.0f, 146.0f, 106.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
    } else if (!deferred(v)) {
        fprintf(stderr, "unknown variant %s\n", v);
        return 2;
    }
    return tex_scene_close(&s, argv[1]);
}
