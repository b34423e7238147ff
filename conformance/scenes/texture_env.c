/* Scene: the texture environment (GL 1.1 section 3.8.5, table 3.18) for each base
 * internal format, and internal formats of fewer bits (3.8.1, table 3.16).
 *
 *   texture_env OUT MODE FORMAT
 *     MODE    modulate | decal | blend | replace
 *     FORMAT  a base format: alpha, luminance, luminance_alpha, intensity, rgb, rgba;
 *             a component count 1 ... 4; or a sized format: rgb5, rgba4, r3_g3_b2,
 *             luminance4, rgb5_a1, alpha4, luminance4_alpha4, intensity4, rgba2, rgb4
 *
 * An 8 x 8 texture whose every texel differs in every channel (texture_scene.h, given as
 * RGBA bytes: the internal format keeps what table 3.15 says of them) textures three
 * quads with smooth, partly transparent vertex colours, drawn over coloured stripes;
 * the alpha the environment produces goes to the framebuffer's alpha, which the
 * comparison checks (blending, issue 15, is not used). GL_NEAREST
 * magnification keeps the texels themselves on the screen, so that the environment's
 * arithmetic, not the filter, is what is compared; BLEND uses a texture environment
 * colour of its own. With a sized format the texels are kept in the bits the
 * implementation gives it (GL may choose another resolution; Mesa 22 gives RGB5 5/5/5,
 * RGBA4 4/4/4/4, R3_G3_B2 3/3/2 and LUMINANCE4 8 bits): the banding shows which. */
#include "texture_scene.h"

enum { W = 160, H = 120 };

static int lookup(const char *mode_name, const char *format_name, GLenum *mode, GLint *format)
{
    static const struct { const char *name; GLint value; } formats[] = {
        {"alpha", GL_ALPHA}, {"luminance", GL_LUMINANCE}, {"luminance_alpha", GL_LUMINANCE_ALPHA},
        {"intensity", GL_INTENSITY}, {"rgb", GL_RGB}, {"rgba", GL_RGBA},
        {"1", 1}, {"2", 2}, {"3", 3}, {"4", 4},
        {"rgb5", GL_RGB5}, {"rgba4", GL_RGBA4}, {"r3_g3_b2", GL_R3_G3_B2},
        {"luminance4", GL_LUMINANCE4}, {"rgb5_a1", GL_RGB5_A1}, {"alpha4", GL_ALPHA4},
        {"luminance4_alpha4", GL_LUMINANCE4_ALPHA4}, {"intensity4", GL_INTENSITY4},
        {"rgba2", GL_RGBA2}, {"rgb4", GL_RGB4},
    };
    static const struct { const char *name; GLenum value; } modes[] = {
        {"modulate", GL_MODULATE}, {"decal", GL_DECAL}, {"blend", GL_BLEND}, {"replace", GL_REPLACE},
    };
    *mode = 0;
    for (size_t i = 0; i < sizeof modes / sizeof modes[0]; i++)
        if (!strcmp(mode_name, modes[i].name))
            *mode = modes[i].value;
    if (!*mode)
        return 0;
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++)
        if (!strcmp(format_name, formats[i].name)) {
            *format = formats[i].value;
            return 1;
        }
    return 0;
}

static void stripes(void)
{
    static const float colours[4][3] = {
        {0.9f, 0.2f, 0.2f}, {0.2f, 0.7f, 0.3f}, {0.2f, 0.3f, 0.9f}, {0.95f, 0.9f, 0.85f},
    };
    glBegin(GL_QUADS);
    for (int i = 0; i < 8; i++) {
        glColor3fv(colours[i & 3]);
        float x = 20.0f * (float)i;
        glVertex2f(x, 0.0f);
        glVertex2f(x + 20.0f, 0.0f);
        glVertex2f(x + 20.0f, (float)H);
        glVertex2f(x, (float)H);
    }
    glEnd();
}

/* A quad with a colour (and alpha) per corner. */
static void coloured_quad(float x0, float y0, float x1, float y1, const float c[4][4])
{
    glBegin(GL_QUADS);
    glColor4fv(c[0]);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2f(x0, y0);
    glColor4fv(c[1]);
    glTexCoord2f(1.0f, 0.0f);
    glVertex2f(x1, y0);
    glColor4fv(c[2]);
    glTexCoord2f(1.0f, 1.0f);
    glVertex2f(x1, y1);
    glColor4fv(c[3]);
    glTexCoord2f(0.0f, 1.0f);
    glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    GLenum mode;
    GLint format;
    if (argc < 4 || !lookup(argv[2], argv[3], &mode, &format)) {
        fprintf(stderr, "usage: %s out.png modulate|decal|blend|replace FORMAT\n", argv[0]);
        return 2;
    }
    tex_scene s;
    tex_scene_open(&s, W, H);
    tex_scene_pixels(&s);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    stripes();

    unsigned char *img = tex_image_ramps(8, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, format, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    tex_env_mode(mode);
    static const GLfloat env_colour[4] = {0.2f, 0.6f, 1.0f, 0.3f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
    glEnable(GL_TEXTURE_2D);

    static const float opaque_white[4][4] = {
        {1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1},
    };
    static const float varied[4][4] = {
        {1.0f, 0.2f, 0.2f, 1.0f}, {0.2f, 1.0f, 0.3f, 0.8f},
        {0.3f, 0.3f, 1.0f, 0.4f}, {1.0f, 1.0f, 0.2f, 0.9f},
    };
    static const float dim[4][4] = {
        {0.5f, 0.5f, 0.5f, 0.6f}, {0.8f, 0.4f, 0.1f, 0.6f},
        {0.1f, 0.4f, 0.8f, 0.6f}, {0.6f, 0.6f, 0.6f, 0.6f},
    };
    coloured_quad(4.0f, 64.0f, 52.0f, 112.0f, opaque_white);
    coloured_quad(56.0f, 60.0f, 116.0f, 116.0f, varied);
    coloured_quad(92.0f, 6.0f, 156.0f, 54.0f, dim);
    /* Turned and smaller: texels cut by the edges at other positions. */
    glTranslatef(40.0f, 30.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    coloured_quad(-28.0f, -24.0f, 28.0f, 24.0f, varied);
    return tex_scene_close(&s, argv[1]);
}
