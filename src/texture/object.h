/* Texture objects (GL 1.1 section 3.8.8) and the copy on write that keeps recorded
 * draws sampling what they were drawn with (texture/texture.h).
 *
 * A context owns a table of named objects and, for name 0, one default object per
 * target, which cannot be deleted. An object gets its dimensionality the first time it
 * is bound; glGenTextures makes names used before that (an object with dims 0, which
 * glIsTexture does not count). */
#ifndef PGL_TEXTURE_OBJECT_H
#define PGL_TEXTURE_OBJECT_H

#include "texture/texture.h"

typedef struct pgl_tex_object {
    GLuint name;
    int dims;                   /* 0: named by glGenTextures, never bound; 1 or 2 */
    pgl_tex_params params;
    pgl_tex_levels *levels;     /* NULL until a level is specified */
} pgl_tex_object;

/* Names to objects: open addressing, linear probing, power-of-two capacity. */
typedef struct pgl_tex_table {
    pgl_tex_object **slots;     /* NULL: empty; PGL_TEX_TOMBSTONE: deleted */
    size_t capacity, count, tombstones;
    GLuint max_name;            /* the largest name used so far */
    pgl_tex_object default_1d, default_2d;
    /* The proxy targets' levels (3.8.1): sizes and formats only, never texels. */
    pgl_tex_image proxy_1d[PGL_MAX_TEXTURE_LEVELS], proxy_2d[PGL_MAX_TEXTURE_LEVELS];
} pgl_tex_table;

void pgl_tex_table_init(pgl_tex_table *t);
void pgl_tex_table_free(pgl_tex_table *t);

/* Bytes of texels the table's objects hold (each level's block once): what a rank
 * keeps of its textures (PGLframestats.texture_bytes). */
size_t pgl_tex_table_bytes(const pgl_tex_table *t);

/* The initial parameters of every texture object (table 6.13). */
void pgl_tex_params_init(pgl_tex_params *p);

/* The object named name (> 0), or NULL. */
pgl_tex_object *pgl_tex_lookup(const pgl_tex_table *t, GLuint name);
/* A new object under the unused name name (> 0); NULL when out of memory. */
pgl_tex_object *pgl_tex_create(pgl_tex_table *t, GLuint name);
/* Deletes the object named name, if any; its levels live on while recorded draws hold
 * them. */
void pgl_tex_delete(pgl_tex_table *t, GLuint name);
/* The first of n consecutive unused names (glGenTextures), 0 when there are none. */
GLuint pgl_tex_find_names(const pgl_tex_table *t, GLuint n);

/* The object's levels, made writable: a new table when none exists, a copy of the
 * table when a recorded draw (or anything else) shares it. NULL when out of memory,
 * and then nothing changed. */
pgl_tex_levels *pgl_tex_writable_levels(pgl_tex_object *obj);
/* A level's texels, made writable (copied when shared); NULL when out of memory. The
 * table must be writable already. */
pgl_tex_texels *pgl_tex_writable_texels(pgl_tex_levels *levels, int level);

#endif
