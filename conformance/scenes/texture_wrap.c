/* Scene: texture wrap modes and borders (GL 1.1 section 3.8, "Texture Wrap Modes" and
 * the border of 3.8.1), one variant per argument.
 *
 *   repeat        GL_REPEAT in s and t: a 4 x 4 texture, coordinates -1.5 ... 2.5
 *   clamp         GL_CLAMP in s and t, NEAREST on the left quad and LINEAR on the
 *                 right: outside [0, 1] the edge texels stretch, and under LINEAR the
 *                 last half texel blends with the border colour (here the default,
 *                 transparent black: its alpha reaches the framebuffer's alpha)
 *   repeat_clamp  GL_REPEAT in s, GL_CLAMP in t
 *   border_colour GL_CLAMP with GL_TEXTURE_BORDER_COLOR set: LINEAR blends the edge
 *                 texels half and half with it beyond [0, 1]
 *   border        an 8 x 8 texture with a 1-texel border of its own colours (a 10 x 10
 *                 image, border 1), GL_CLAMP and LINEAR, coordinates within [0, 1]: the
 *                 outermost half texel of each edge blends with the border texels
 *   border_emulated   the Mesa side of "border": Mesa 22 drops the border of a texture
 *                 image (gallium has no border texels: GL_TEXTURE_BORDER answers 0 and
 *                 the border colour is sampled instead), so the reference draws the
 *                 same picture from the 10 x 10 image as a non-power-of-two texture
 *                 (GL 2.0) with GL_CLAMP_TO_EDGE (GL 1.2), the coordinates mapped onto
 *                 its inner 8 x 8 texels by the texture matrix. For coordinates in [0, 1]
 *                 the footprint of every sample is the same texels with the same
 *                 weights, so the pictures must agree.
 */
#include "texture_scene.h"

/* GL 1.2; the PGL side never takes the emulated path, it only needs the name. */
#ifndef GL_CLAMP_TO_EDGE
#define GL_CLAMP_TO_EDGE 0x812F
#endif

enum { W = 160, H = 120 };

static void load_small(void)
{
    unsigned char *img = tex_image_ramps(4, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
}

/* Two quads side by side with coordinates from lo to hi: NEAREST, then LINEAR. */
static void two_quads(float lo, float hi)
{
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    tex_quad(6.0f, 20.0f, 76.0f, 100.0f, 0.0f, lo, lo, hi, hi);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
    tex_quad(84.0f, 22.0f, 154.0f, 98.0f, 0.0f, lo, lo, hi, hi);
}

/* The 10 x 10 image of the border variant: inner texels of ramps, border texels of
 * bright, distinct colours along each edge (and half transparent on the left). */
static unsigned char *bordered_image(void)
{
    unsigned char *inner = tex_image_ramps(8, 8);
    unsigned char *img = malloc(10 * 10 * 4);
    if (!img)
        exit(1);
    for (int t = 0; t < 10; t++)
        for (int s = 0; s < 10; s++) {
            unsigned char *p = img + (t * 10 + s) * 4;
            if (s == 0)
                tex_put(p, 255, 255, 0, 128);
            else if (s == 9)
                tex_put(p, 0, 255, 255, 255);
            else if (t == 0)
                tex_put(p, 255, 0, 255, 255);
            else if (t == 9)
                tex_put(p, 255, 255, 255, 255);
            else
                memcpy(p, inner + ((t - 1) * 8 + (s - 1)) * 4, 4);
        }
    free(inner);
    return img;
}

static void border(int emulated)
{
    unsigned char *img = bordered_image();
    if (emulated) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 10, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        tex_wraps(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
        glMatrixMode(GL_TEXTURE);
        glTranslatef(0.1f, 0.1f, 0.0f);
        glScalef(0.8f, 0.8f, 1.0f);
        glMatrixMode(GL_MODELVIEW);
    } else {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
        tex_wraps(GL_TEXTURE_2D, GL_CLAMP, GL_CLAMP);
    }
    free(img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
    /* Magnified about 12 times, and smaller, turned, so that the blend is seen at
     * several scales and directions. */
    tex_quad(4.0f, 8.0f, 100.0f, 104.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
    glTranslatef(130.0f, 60.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    tex_quad(-22.0f, -22.0f, 22.0f, 22.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png repeat|clamp|repeat_clamp|border_colour|border|border_emulated\n",
                argv[0]);
        return 2;
    }
    const char *v = argv[2];
    tex_scene s;
    tex_scene_open(&s, W, H);
    tex_scene_pixels(&s);
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    tex_env_mode(GL_REPLACE);
    if (!strcmp(v, "repeat")) {
        load_small();
        tex_wraps(GL_TEXTURE_2D, GL_REPEAT, GL_REPEAT);
        two_quads(-1.5f, 2.5f);
    } else if (!strcmp(v, "clamp")) {
        load_small();
        tex_wraps(GL_TEXTURE_2D, GL_CLAMP, GL_CLAMP);
        two_quads(-0.75f, 1.75f);
    } else if (!strcmp(v, "repeat_clamp")) {
        load_small();
        tex_wraps(GL_TEXTURE_2D, GL_REPEAT, GL_CLAMP);
        two_quads(-1.25f, 1.75f);
    } else if (!strcmp(v, "border_colour")) {
        static const GLfloat colour[4] = {0.1f, 0.9f, 0.3f, 0.8f};
        load_small();
        tex_wraps(GL_TEXTURE_2D, GL_CLAMP, GL_CLAMP);
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, colour);
        two_quads(-0.75f, 1.75f);
    } else if (!strcmp(v, "border") || !strcmp(v, "border_emulated")) {
        border(!strcmp(v, "border_emulated"));
    } else {
        fprintf(stderr, "unknown variant %s\n", v);
        return 2;
    }
    return tex_scene_close(&s, argv[1]);
}
