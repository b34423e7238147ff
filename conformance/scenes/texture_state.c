/* Scene: texture objects, texture state in display lists and on the attribute stack
 * (GL 1.1 sections 3.8.8, 5.4 and 6.1.12), one variant per argument.
 *
 *   objects  three 2D objects and a 1D one, each with its own image, filters and wrap,
 *            drawn bound in turn and bound again out of order; the default texture
 *            (name 0) between them; one object deleted and re-created under the same
 *            name with another image: it starts from the initial parameters
 *   lists    glBindTexture, glTexParameter and glTexImage2D compiled into lists and
 *            called; the image is copied into the list at compile time (changing the
 *            program's array afterwards changes nothing), and a list that only binds
 *            picks up the object's state as it is when called
 *   attrib   glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT), then the binding, filters,
 *            environment, texture generation and the enables changed and drawn with,
 *            then glPopAttrib: the third row must equal the first
 */
#include "texture_scene.h"

enum { W = 160, H = 120 };

static void load_ramps(int size)
{
    unsigned char *img = tex_image_ramps(size, size);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
}

static void load_checker(int size, int cell, const unsigned char c0[4], const unsigned char c1[4])
{
    unsigned char *img = tex_image_checker(size, size, cell, c0, c1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
}

/* Quad number i of a 5 x 3 grid of 28-pixel cells, coordinates -0.25 ... 1.25 so that
 * the wrap mode shows. */
static void cell(int i)
{
    float x = 4.0f + 31.0f * (float)(i % 5), y = 84.0f - 38.0f * (float)(i / 5);
    tex_quad(x, y, x + 28.0f, y + 32.0f, 0.0f, -0.25f, -0.25f, 1.25f, 1.25f);
}

static const unsigned char red[4] = {220, 40, 30, 255}, white[4] = {240, 240, 230, 255};
static const unsigned char blue[4] = {30, 60, 200, 255}, yellow[4] = {240, 220, 40, 255};

static void objects(void)
{
    GLuint names[3];
    glGenTextures(3, names);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    load_ramps(8);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    load_checker(16, 4, red, white);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
    tex_wraps(GL_TEXTURE_2D, GL_CLAMP, GL_CLAMP);
    glBindTexture(GL_TEXTURE_2D, names[2]);
    load_checker(4, 1, blue, yellow);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    tex_wraps(GL_TEXTURE_2D, GL_REPEAT, GL_CLAMP);
    /* The default texture: a 2 x 2 of its own. */
    glBindTexture(GL_TEXTURE_2D, 0);
    load_checker(2, 1, yellow, red);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    GLuint one_d;
    glGenTextures(1, &one_d);
    glBindTexture(GL_TEXTURE_1D, one_d);
    unsigned char strip[8 * 4];
    for (int i = 0; i < 8; i++)
        tex_put(strip + i * 4, 30 * i, 255 - 30 * i, (i & 1) * 200, 255);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, strip);
    tex_filters(GL_TEXTURE_1D, GL_NEAREST, GL_NEAREST);

    static const int order[] = {0, 1, 2, -1, 1, 0, 2};
    for (int i = 0; i < 7; i++) {
        glBindTexture(GL_TEXTURE_2D, order[i] < 0 ? 0 : names[order[i]]);
        cell(i);
    }
    /* 1D over 2D: GL_TEXTURE_2D enabled wins (3.8.9), so disable it for the 1D. */
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    cell(7);
    glEnable(GL_TEXTURE_2D);
    cell(8); /* 2D again, the last bound: names[2] */
    glDisable(GL_TEXTURE_1D);
    /* Delete and re-create under the same name: new image, initial parameters
     * (NEAREST_MIPMAP_LINEAR minification, so give it a level chain's worth: one
     * level and a non-mipmap filter). */
    glDeleteTextures(1, &names[1]);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    load_checker(8, 2, blue, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    cell(9);
    /* Deleting the bound texture binds 0: the default texture again. */
    glBindTexture(GL_TEXTURE_2D, names[2]);
    glDeleteTextures(1, &names[2]);
    cell(10);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    cell(11);
    glDeleteTextures(1, &names[0]);
    glDeleteTextures(1, &one_d);
}

static void lists(void)
{
    GLuint tex[2], base = glGenLists(3);
    glGenTextures(2, tex);
    unsigned char *img = tex_image_checker(8, 8, 2, red, white);
    glNewList(base, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEndList();
    /* The list holds the image as it was: scribbling over the array now changes nothing. */
    memset(img, 0, 8 * 8 * 4);
    free(img);
    glNewList(base + 1, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glEndList();
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    load_ramps(4);
    glEndList();
    cell(0);                 /* drawn with what the compile-and-execute did */
    glCallList(base);
    cell(1);
    glCallList(base + 1);    /* binds tex[1] as it is now */
    cell(2);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
    cell(3);
    glCallList(base);        /* re-specifies tex[0]'s image and filters */
    cell(4);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    load_checker(4, 1, blue, yellow);
    cell(5);
    glCallList(base + 2);    /* tex[1] gets the ramps back */
    cell(6);
    glCallList(base + 1);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    cell(7);
    /* Texture-environment and enable changes in a list too. */
    GLuint env = glGenLists(1);
    glNewList(env, GL_COMPILE);
    tex_env_mode(GL_MODULATE);
    glDisable(GL_TEXTURE_2D);
    glEndList();
    glColor3f(0.4f, 0.8f, 1.0f);
    glCallList(env);
    cell(8);
    glEnable(GL_TEXTURE_2D);
    cell(9);
    glDeleteLists(base, 3);
    glDeleteLists(env, 1);
    glDeleteTextures(2, tex);
}

static void attrib_row(int row)
{
    for (int i = 0; i < 5; i++) {
        if (i == 3) {
            glDisable(GL_TEXTURE_2D);
            glEnable(GL_TEXTURE_1D);
        }
        cell(row * 5 + i);
        if (i == 3) {
            glDisable(GL_TEXTURE_1D);
            glEnable(GL_TEXTURE_2D);
        }
    }
}

static void attrib(void)
{
    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    load_ramps(8);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    load_checker(8, 2, blue, yellow);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    unsigned char strip[4 * 4];
    for (int i = 0; i < 4; i++)
        tex_put(strip + i * 4, 60 * i, 200, 255 - 60 * i, 255);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, strip);
    tex_filters(GL_TEXTURE_1D, GL_NEAREST, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glColor3f(1.0f, 0.7f, 0.5f);
    tex_env_mode(GL_MODULATE);
    attrib_row(0);
    glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR); /* on tex[1]: not restored */
    tex_env_mode(GL_REPLACE);
    static const GLfloat plane[4] = {0.05f, 0.0f, 0.0f, 0.0f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    glEnable(GL_TEXTURE_GEN_S);
    attrib_row(1);
    glPopAttrib();
    attrib_row(2);
    glDeleteTextures(2, tex);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png objects|lists|attrib\n", argv[0]);
        return 2;
    }
    tex_scene s;
    tex_scene_open(&s, W, H);
    tex_scene_pixels(&s);
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    tex_env_mode(GL_REPLACE);
    if (!strcmp(argv[2], "objects"))
        objects();
    else if (!strcmp(argv[2], "lists"))
        lists();
    else if (!strcmp(argv[2], "attrib"))
        attrib();
    else {
        fprintf(stderr, "unknown variant %s\n", argv[2]);
        return 2;
    }
    return tex_scene_close(&s, argv[1]);
}
