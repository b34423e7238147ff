/* Scene: the texture filters (GL 1.1 section 3.8.1, "Texture Minification" and
 * "Texture Magnification"), one variant per argument.
 *
 *   nearest, linear   magnification: an 8 x 8 texture of ramps and a checker
 *                     (every texel distinct) on a quad facing the viewer and on one
 *                     turned away under perspective, min and mag filter both the variant
 *   min_nearest, min_linear   minification without mipmaps: a 64 x 64 texture on a
 *                     receding floor (the far part aliases under NEAREST)
 *   nearest_mipmap_nearest, linear_mipmap_nearest, nearest_mipmap_linear,
 *   linear_mipmap_linear   the four mipmap filters on the same floor, every level of the
 *                     64 x 64 chain a checker of its own colour (texture_scene.h), so
 *                     the level chosen at each pixel shows as a band of colour and a
 *                     wrong level choice, or a wrong blend between two levels, is plain
 *
 * The floor is seen obliquely so that the level of detail changes continuously down
 * the picture, and a wall facing the viewer at a distance samples one level throughout.
 */
#include "texture_scene.h"

enum { W = 160, H = 120 };

static int filter_named(const char *v, GLenum *filter)
{
    static const struct { const char *name; GLenum filter; } names[] = {
        {"nearest_mipmap_nearest", GL_NEAREST_MIPMAP_NEAREST},
        {"linear_mipmap_nearest", GL_LINEAR_MIPMAP_NEAREST},
        {"nearest_mipmap_linear", GL_NEAREST_MIPMAP_LINEAR},
        {"linear_mipmap_linear", GL_LINEAR_MIPMAP_LINEAR},
        {"min_nearest", GL_NEAREST},
        {"min_linear", GL_LINEAR},
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (!strcmp(v, names[i].name)) {
            *filter = names[i].filter;
            return 1;
        }
    return 0;
}

static void magnified(GLenum filter)
{
    unsigned char *img = tex_image_ramps(8, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
    tex_filters(GL_TEXTURE_2D, filter, filter);
    tex_env_mode(GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glTranslatef(-1.3f, 0.1f, -4.0f);
    glRotatef(8.0f, 0.0f, 0.0f, 1.0f);
    tex_quad(-1.0f, -1.0f, 1.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
    glLoadIdentity();
    glTranslatef(1.4f, 0.0f, -4.0f);
    glRotatef(-55.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    tex_quad(-1.0f, -1.2f, 1.0f, 1.2f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
}

static void minified(GLenum filter)
{
    if (filter == GL_NEAREST || filter == GL_LINEAR) {
        static const unsigned char light[4] = {240, 230, 200, 255}, dark[4] = {30, 60, 120, 255};
        unsigned char *img = tex_image_checker(64, 64, 4, light, dark);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        free(img);
    } else {
        tex_levels_coloured(64);
    }
    tex_filters(GL_TEXTURE_2D, filter, GL_LINEAR);
    tex_env_mode(GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    tex_floor(-1.0f, 4.0f, -1.0f, -40.0f, 2.0f);
    /* A far wall facing the viewer: 64 texels over about 20 pixels, one level. */
    tex_quad(-2.5f, 0.2f, -0.5f, 2.2f, -14.0f, 0.0f, 0.0f, 1.0f, 1.0f);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png nearest|linear|min_nearest|min_linear|<mipmap filter>\n",
                argv[0]);
        return 2;
    }
    tex_scene s;
    tex_scene_open(&s, W, H);
    tex_scene_perspective(&s, 50.0);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    GLenum filter;
    if (!strcmp(argv[2], "nearest"))
        magnified(GL_NEAREST);
    else if (!strcmp(argv[2], "linear"))
        magnified(GL_LINEAR);
    else if (filter_named(argv[2], &filter))
        minified(filter);
    else {
        fprintf(stderr, "unknown variant %s\n", argv[2]);
        return 2;
    }
    return tex_scene_close(&s, argv[1]);
}
