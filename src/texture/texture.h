/* Texture images, texture objects and what a draw call captures of them (GL 1.1
 * section 3.8).
 *
 * Texturing happens at the rank that rasterizes a primitive, before the span exchange
 * (docs/architecture.md, "Texturing"): a rank samples only the textures it bound
 * itself, so no texture image ever travels between ranks, and with partitioned streams
 * each rank may texture its primitives with textures of its own.
 *
 * Deferred rendering: a frame is drawn at its end, long after the calls that specified
 * its textures, so what a draw call samples must be the texels as they were at the
 * call. Texel storage is therefore shared and immutable once shared: a level's texels
 * live in a reference-counted pgl_tex_texels block, a mipmap chain in a
 * reference-counted pgl_tex_levels table, and a draw state holds a reference to the
 * table it was drawn with. A change to a texture that a recorded draw still references
 * copies what it changes first (copy on write, texture/object.c), so an image costs one
 * copy per frame in which it is both drawn and changed, and nothing otherwise.
 *
 * Texels are stored as 4 bytes R, G, B, A whatever the internal format, after
 * conversion to the component sizes the internal format gets (pgl_tex_format): a
 * luminance texel L is stored (L, L, L, 255), luminance-alpha (L, L, L, A), intensity
 * (I, I, I, I), alpha (0, 0, 0, A), RGB (R, G, B, 255). The base format, kept beside
 * the texels, decides what the texture environment takes of them (table 3.18). Row 0
 * is the lowest t, texel 0 of a row the lowest s, and the border, when there is one, is
 * part of the stored image: a level of width 2^n + 2b stores 2^n + 2b texels a row. */
#ifndef PGL_TEXTURE_H
#define PGL_TEXTURE_H

#include <GL/gl.h>
#include <stddef.h>
#include <stdint.h>

/* Largest width or height without the border (GL_MAX_TEXTURE_SIZE). Mesa 22's
 * llvmpipe says 16384, whose one RGBA level is 1 GiB on every rank; 4096 (64 MiB) keeps
 * a rank's memory bounded and is far above GL 1.1's minimum of 64 (docs/differences.md).
 * Levels 0 ... PGL_MAX_TEXTURE_LEVELS - 1. */
#define PGL_MAX_TEXTURE_SIZE 4096
#define PGL_MAX_TEXTURE_LEVELS 13

/* Base internal formats (table 3.15). */
typedef enum pgl_tex_base {
    PGL_TEX_ALPHA,
    PGL_TEX_LUMINANCE,
    PGL_TEX_LUMINANCE_ALPHA,
    PGL_TEX_INTENSITY,
    PGL_TEX_RGB,
    PGL_TEX_RGBA,
} pgl_tex_base;

/* What an internal format (1 ... 4 or a GL token of table 3.16) becomes: its base
 * format and the bits each component is kept in (what glGetTexLevelParameter reports
 * as GL_TEXTURE_RED_SIZE ... GL_TEXTURE_INTENSITY_SIZE; 0 for components the base
 * format does not have). Bits above 8 are kept in 8: see texture/format.c. */
typedef struct pgl_tex_format {
    GLenum internal;            /* as the application gave it */
    pgl_tex_base base;
    uint8_t red, green, blue, alpha, luminance, intensity;
} pgl_tex_format;

/* One level's texels, shared by every table and list that holds them. */
typedef struct pgl_tex_texels {
    uint32_t refs;
    size_t bytes;               /* width * height * 4 */
    uint8_t data[];
} pgl_tex_texels;

/* One mipmap level (or an unspecified one: texels NULL, width = height = 0). width and
 * height include the border: 2^n + 2 * border (height 1 for 1D textures). */
typedef struct pgl_tex_image {
    int32_t width, height, border;
    pgl_tex_format format;
    pgl_tex_texels *texels;
} pgl_tex_image;

/* A mipmap chain, shared by the texture object and every draw state that captured it. */
typedef struct pgl_tex_levels {
    uint32_t refs;
    pgl_tex_image level[PGL_MAX_TEXTURE_LEVELS];
} pgl_tex_levels;

/* Texture parameters (table 6.13's per-object part). */
typedef struct pgl_tex_params {
    GLenum min_filter, mag_filter;      /* GL_NEAREST ... GL_LINEAR_MIPMAP_LINEAR */
    GLenum wrap_s, wrap_t;              /* GL_REPEAT, GL_CLAMP */
    float border_color[4];              /* clamped to [0, 1] */
    float priority;                     /* clamped to [0, 1] */
} pgl_tex_params;

/* What sampling needs of one texture: its complete chain, parameters and dimensions,
 * captured by a draw call. levels is referenced (released at the frame's end).
 * level_count: levels 0 ... level_count - 1 form the mipmap array used (1 when the
 * minification filter takes no mipmaps). dims: 1 or 2. */
typedef struct pgl_tex_sampler {
    const pgl_tex_levels *levels;
    int dims;
    int level_count;
    pgl_tex_params params;
} pgl_tex_sampler;

/* A texture unit as a draw call captured it: the texture and the environment
 * (section 3.8.5). env_color is clamped to [0, 1]. */
typedef struct pgl_tex_unit {
    pgl_tex_sampler sampler;
    GLenum env_mode;                    /* GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE */
    float env_color[4];
} pgl_tex_unit;

/* Texel storage. pgl_tex_texels_new returns a block with one reference, or NULL when
 * out of memory; release frees it with its last reference. */
pgl_tex_texels *pgl_tex_texels_new(size_t bytes);
void pgl_tex_texels_ref(pgl_tex_texels *t);
void pgl_tex_texels_release(pgl_tex_texels *t);

/* Mipmap chains: a new empty one with one reference (NULL when out of memory);
 * release drops a reference, and with the last one the texels' references. */
pgl_tex_levels *pgl_tex_levels_new(void);
void pgl_tex_levels_ref(pgl_tex_levels *l);
void pgl_tex_levels_release(pgl_tex_levels *l);

#endif
