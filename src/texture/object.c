/* Texture objects (see object.h).
 *
 * Workload: a handful of objects per program, looked up at every glBindTexture (a scene
 * binds a few times a frame); the table is the same open-addressing scheme as the
 * display-list names (record/list.c), sized for the live objects. */
#include "texture/object.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define PGL_TEX_TOMBSTONE ((pgl_tex_object *)(uintptr_t)1)

void pgl_tex_params_init(pgl_tex_params *p)
{
    memset(p, 0, sizeof *p);
    p->min_filter = GL_NEAREST_MIPMAP_LINEAR;
    p->mag_filter = GL_LINEAR;
    p->wrap_s = GL_REPEAT;
    p->wrap_t = GL_REPEAT;
    p->priority = 1.0f;
}

static void object_init(pgl_tex_object *obj, GLuint name, int dims)
{
    memset(obj, 0, sizeof *obj);
    obj->name = name;
    obj->dims = dims;
    pgl_tex_params_init(&obj->params);
}

void pgl_tex_table_init(pgl_tex_table *t)
{
    memset(t, 0, sizeof *t);
    object_init(&t->default_1d, 0, 1);
    object_init(&t->default_2d, 0, 2);
}

static void object_free(pgl_tex_object *obj)
{
    pgl_tex_levels_release(obj->levels);
    obj->levels = NULL;
}

void pgl_tex_table_free(pgl_tex_table *t)
{
    for (size_t i = 0; i < t->capacity; i++) {
        pgl_tex_object *obj = t->slots[i];
        if (obj && obj != PGL_TEX_TOMBSTONE) {
            object_free(obj);
            free(obj);
        }
    }
    free(t->slots);
    object_free(&t->default_1d);
    object_free(&t->default_2d);
    t->slots = NULL;
    t->capacity = t->count = t->tombstones = 0;
}

static size_t object_bytes(const pgl_tex_object *obj)
{
    size_t bytes = 0;
    for (int i = 0; obj->levels && i < PGL_MAX_TEXTURE_LEVELS; i++)
        if (obj->levels->level[i].texels)
            bytes += obj->levels->level[i].texels->bytes;
    return bytes;
}

size_t pgl_tex_table_bytes(const pgl_tex_table *t)
{
    size_t bytes = object_bytes(&t->default_1d) + object_bytes(&t->default_2d);
    for (size_t i = 0; i < t->capacity; i++)
        if (t->slots[i] && t->slots[i] != PGL_TEX_TOMBSTONE)
            bytes += object_bytes(t->slots[i]);
    return bytes;
}

static size_t hash_name(GLuint name, size_t capacity)
{
    return (size_t)(name * 2654435761u) & (capacity - 1);
}

pgl_tex_object *pgl_tex_lookup(const pgl_tex_table *t, GLuint name)
{
    if (name == 0 || t->capacity == 0)
        return NULL;
    for (size_t i = hash_name(name, t->capacity), k = 0; k < t->capacity;
         i = (i + 1) & (t->capacity - 1), k++) {
        pgl_tex_object *obj = t->slots[i];
        if (!obj)
            return NULL;
        if (obj != PGL_TEX_TOMBSTONE && obj->name == name)
            return obj;
    }
    return NULL;
}

static void place(pgl_tex_object **slots, size_t capacity, pgl_tex_object *obj)
{
    size_t i = hash_name(obj->name, capacity);
    while (slots[i])
        i = (i + 1) & (capacity - 1);
    slots[i] = obj;
}

/* Keeps the table at most half full, tombstones counted. */
static int make_room(pgl_tex_table *t)
{
    if ((t->count + t->tombstones + 1) * 2 <= t->capacity)
        return 0;
    size_t capacity = t->capacity ? t->capacity : 16;
    while ((t->count + 1) * 2 > capacity)
        capacity *= 2;
    pgl_tex_object **slots = calloc(capacity, sizeof *slots);
    if (!slots)
        return -1;
    for (size_t i = 0; i < t->capacity; i++)
        if (t->slots[i] && t->slots[i] != PGL_TEX_TOMBSTONE)
            place(slots, capacity, t->slots[i]);
    free(t->slots);
    t->slots = slots;
    t->capacity = capacity;
    t->tombstones = 0;
    return 0;
}

pgl_tex_object *pgl_tex_create(pgl_tex_table *t, GLuint name)
{
    pgl_tex_object *obj = malloc(sizeof *obj);
    if (!obj || make_room(t) != 0) {
        free(obj);
        return NULL;
    }
    object_init(obj, name, 0);
    place(t->slots, t->capacity, obj);
    t->count++;
    if (name > t->max_name)
        t->max_name = name;
    return obj;
}

void pgl_tex_delete(pgl_tex_table *t, GLuint name)
{
    if (name == 0 || t->capacity == 0)
        return;
    for (size_t i = hash_name(name, t->capacity), k = 0; k < t->capacity;
         i = (i + 1) & (t->capacity - 1), k++) {
        pgl_tex_object *obj = t->slots[i];
        if (!obj)
            return;
        if (obj != PGL_TEX_TOMBSTONE && obj->name == name) {
            object_free(obj);
            free(obj);
            t->slots[i] = PGL_TEX_TOMBSTONE;
            t->count--;
            t->tombstones++;
            return;
        }
    }
}

GLuint pgl_tex_find_names(const pgl_tex_table *t, GLuint n)
{
    if (n == 0)
        return 0;
    /* Above every name used, as Mesa hands them out, while that fits. */
    if (t->max_name <= UINT32_MAX - n)
        return t->max_name + 1;
    /* Otherwise the lowest block of n unused names. */
    GLuint run = 0;
    for (GLuint name = 1; name != 0; name++) {
        run = pgl_tex_lookup(t, name) ? 0 : run + 1;
        if (run == n)
            return name - n + 1;
    }
    return 0;
}

pgl_tex_levels *pgl_tex_writable_levels(pgl_tex_object *obj)
{
    if (!obj->levels) {
        obj->levels = pgl_tex_levels_new();
        return obj->levels;
    }
    if (obj->levels->refs == 1)
        return obj->levels;
    pgl_tex_levels *copy = pgl_tex_levels_new();
    if (!copy)
        return NULL;
    memcpy(copy->level, obj->levels->level, sizeof copy->level);
    for (int i = 0; i < PGL_MAX_TEXTURE_LEVELS; i++)
        pgl_tex_texels_ref(copy->level[i].texels);
    pgl_tex_levels_release(obj->levels);
    obj->levels = copy;
    return copy;
}

pgl_tex_texels *pgl_tex_writable_texels(pgl_tex_levels *levels, int level)
{
    pgl_tex_texels *t = levels->level[level].texels;
    if (!t || t->refs == 1)
        return t;
    pgl_tex_texels *copy = pgl_tex_texels_new(t->bytes);
    if (!copy)
        return NULL;
    memcpy(copy->data, t->data, t->bytes);
    pgl_tex_texels_release(t);
    levels->level[level].texels = copy;
    return copy;
}
