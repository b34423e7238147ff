/* Converting vertex sources into pgl_rvertex blocks, and drawing them (see vsource.h).
 *
 * Conversions follow GL 1.1: colours of integer types are normalised by table 2.6
 * (unsigned c / (2^b - 1), signed (2c + 1) / (2^b - 1); math/convert.h, which the
 * immediate-mode entry points share), as are normals; vertex and texture coordinates
 * are taken as they are. Missing components default to z = 0, w = 1, alpha = 1,
 * t = r = 0, q = 1 (section 2.8). Edge flags are nonzero or zero.
 *
 * Workload: every vertex of every array-drawn primitive passes through here once per
 * frame, so each attribute is converted in a loop specialised by type (the switch is
 * outside the loop). */
#include "record/vsource.h"

#include <stdlib.h>
#include <string.h>

#include "math/convert.h"

/* Vertices per block for the independent primitives: a multiple of 1, 2, 3 and 4, and
 * some 90 KB of pgl_rvertex, which stays in L2. */
#define BLOCK 1200

size_t pgl_varray_element_bytes(GLenum type, int size)
{
    size_t s;
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: s = 1; break;
    case GL_SHORT: case GL_UNSIGNED_SHORT: s = 2; break;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: s = 4; break;
    case GL_DOUBLE: s = 8; break;
    default: return 0;
    }
    return s * (size_t)size;
}

void pgl_vscratch_free(pgl_vscratch *scratch)
{
    free(scratch->v);
    scratch->v = NULL;
    scratch->capacity = 0;
}

/* Element numbers of vertices [start, start + n). */
static void elements(const pgl_vsource *src, uint32_t start, uint32_t n, uint32_t *e)
{
    if (!src->indices) {
        for (uint32_t k = 0; k < n; k++)
            e[k] = src->first + start + k;
        return;
    }
    switch (src->index_type) {
    case GL_UNSIGNED_BYTE: {
        const GLubyte *ix = (const GLubyte *)src->indices + start;
        for (uint32_t k = 0; k < n; k++)
            e[k] = ix[k];
        break;
    }
    case GL_UNSIGNED_SHORT: {
        const GLushort *ix = (const GLushort *)src->indices + start;
        for (uint32_t k = 0; k < n; k++)
            e[k] = ix[k];
        break;
    }
    default: {
        const GLuint *ix = (const GLuint *)src->indices + start;
        for (uint32_t k = 0; k < n; k++)
            e[k] = ix[k];
        break;
    }
    }
}

/* Writes comps floats per vertex at out (advancing by one pgl_rvertex) from array a,
 * for the elements e[0..n): components beyond a->size take defaults. norm: integer
 * types are normalised (table 2.6, math/convert.h). */
#define CONVERT(ctype, expr)                                                          \
    for (uint32_t k = 0; k < n; k++) {                                                \
        const unsigned char *p = a->ptr + (size_t)e[k] * a->stride;                   \
        float *o = (float *)(void *)((unsigned char *)out + k * sizeof(pgl_rvertex)); \
        for (int c = 0; c < size; c++) {                                              \
            /* memcpy: GL lets an application's stride misalign its elements */       \
            ctype v;                                                                  \
            memcpy(&v, p + (size_t)c * sizeof v, sizeof v);                           \
            o[c] = (expr);                                                            \
        }                                                                             \
        for (int c = size; c < comps; c++)                                            \
            o[c] = defaults[c];                                                       \
    }

static void convert(const pgl_varray *a, const uint32_t *e, uint32_t n, float *out,
                    int comps, const float *defaults, int norm)
{
    const int size = a->size < comps ? a->size : comps;
    switch (a->type) {
    case GL_BYTE:
        if (norm) { CONVERT(GLbyte, pgl_byte_to_float(v)) }
        else { CONVERT(GLbyte, (float)v) }
        break;
    case GL_UNSIGNED_BYTE:
        if (norm) { CONVERT(GLubyte, pgl_ubyte_to_float(v)) }
        else { CONVERT(GLubyte, (float)v) }
        break;
    case GL_SHORT:
        if (norm) { CONVERT(GLshort, pgl_short_to_float(v)) }
        else { CONVERT(GLshort, (float)v) }
        break;
    case GL_UNSIGNED_SHORT:
        if (norm) { CONVERT(GLushort, pgl_ushort_to_float(v)) }
        else { CONVERT(GLushort, (float)v) }
        break;
    case GL_INT:
        if (norm) { CONVERT(GLint, pgl_int_to_float(v)) }
        else { CONVERT(GLint, (float)v) }
        break;
    case GL_UNSIGNED_INT:
        if (norm) { CONVERT(GLuint, pgl_uint_to_float(v)) }
        else { CONVERT(GLuint, (float)v) }
        break;
    case GL_DOUBLE:
        CONVERT(GLdouble, (float)v)
        break;
    default:
        CONVERT(GLfloat, v)
        break;
    }
}
#undef CONVERT

/* Fills comps floats per vertex with the constant value c. */
static void fill(float *out, uint32_t n, int comps, const float *c)
{
    for (uint32_t k = 0; k < n; k++) {
        float *o = (float *)(void *)((unsigned char *)out + k * sizeof(pgl_rvertex));
        for (int i = 0; i < comps; i++)
            o[i] = c[i];
    }
}

static void gather_patch(const pgl_vsource *src, uint32_t start, uint32_t n, pgl_rvertex *out)
{
    memcpy(out, src->vertices + start, n * sizeof *out);
    const pgl_current_state *cur = &src->current;
    for (int a = PGL_VATTR_COLOR; a < PGL_VATTR_COUNT; a++) {
        uint32_t until = src->inherit[a - 1];
        if (until <= start)
            continue;
        uint32_t m = until - start < n ? until - start : n;
        switch (a) {
        case PGL_VATTR_COLOR: fill(out->color, m, 4, cur->color); break;
        case PGL_VATTR_NORMAL: fill(out->normal, m, 3, cur->normal); break;
        case PGL_VATTR_TEXCOORD: fill(out->texcoord, m, 4, cur->texcoord); break;
        default:
            for (uint32_t k = 0; k < m; k++)
                out[k].edge = cur->edge_flag;
            break;
        }
    }
}

static void gather_arrays(const pgl_vsource *src, uint32_t start, uint32_t n, pgl_rvertex *out)
{
    static const float obj_default[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const pgl_current_state *cur = &src->current;
    uint32_t e[BLOCK];
    /* In runs of BLOCK so that the element numbers fit on the stack. */
    for (uint32_t done = 0; done < n; done += BLOCK) {
        uint32_t m = n - done < BLOCK ? n - done : BLOCK;
        pgl_rvertex *o = out + done;
        elements(src, start + done, m, e);
        const pgl_varray *a = src->arrays;
        /* glArrayElement sends the other attributes also when the vertex array is
         * disabled (GL 1.1 section 2.8); its pointer may then be anything, NULL too. */
        if (a[PGL_VATTR_VERTEX].enabled)
            convert(&a[PGL_VATTR_VERTEX], e, m, o->obj, 4, obj_default, 0);
        else
            fill(o->obj, m, 4, obj_default);
        if (a[PGL_VATTR_COLOR].enabled)
            convert(&a[PGL_VATTR_COLOR], e, m, o->color, 4, obj_default, 1);
        else
            fill(o->color, m, 4, cur->color);
        if (a[PGL_VATTR_NORMAL].enabled)
            convert(&a[PGL_VATTR_NORMAL], e, m, o->normal, 3, obj_default, 1);
        else
            fill(o->normal, m, 3, cur->normal);
        if (a[PGL_VATTR_TEXCOORD].enabled)
            convert(&a[PGL_VATTR_TEXCOORD], e, m, o->texcoord, 4, obj_default, 0);
        else
            fill(o->texcoord, m, 4, cur->texcoord);
        if (a[PGL_VATTR_EDGE].enabled) {
            const pgl_varray *ea = &a[PGL_VATTR_EDGE];
            for (uint32_t k = 0; k < m; k++)
                o[k].edge = ea->ptr[(size_t)e[k] * ea->stride] != 0;
        } else {
            for (uint32_t k = 0; k < m; k++)
                o[k].edge = cur->edge_flag;
        }
    }
}

void pgl_vsource_gather(const pgl_vsource *src, uint32_t start, uint32_t n, pgl_rvertex *out)
{
    if (src->kind == PGL_VSRC_PATCH)
        gather_patch(src, start, n, out);
    else
        gather_arrays(src, start, n, out);
}

static pgl_rvertex *scratch_for(pgl_vscratch *s, size_t n)
{
    if (s->capacity >= n)
        return s->v;
    size_t cap = s->capacity ? s->capacity : BLOCK;
    while (cap < n)
        cap *= 2;
    pgl_rvertex *v = realloc(s->v, cap * sizeof *v);
    if (!v)
        return NULL;
    /* Fields the conversion does not write (added by other stages) stay zero. */
    memset(v + s->capacity, 0, (cap - s->capacity) * sizeof *v);
    s->v = v;
    s->capacity = cap;
    return v;
}

void pgl_vsource_draw(pgl_vscratch *scratch, const pgl_geometry_setup *setup,
                      const pgl_cmd_primitive *prim, uint32_t first_unit, uint32_t unit_count,
                      uint32_t segment, uint32_t order, pgl_span_sink sink, void *user)
{
    const pgl_vsource *src = prim->source;
    if (!src) {
        pgl_geometry_primitive(setup, prim->mode, prim->vertices, prim->count, first_unit,
                               unit_count, segment, order, sink, user);
        return;
    }
    const uint32_t units = pgl_geometry_units(prim->mode, prim->count);
    const uint32_t end = first_unit < units && unit_count < units - first_unit
                             ? first_unit + unit_count
                             : units;
    const uint32_t k = pgl_geometry_unit_vertices(prim->mode);
    if (k == 0) {
        /* Connected: the units need their neighbours; convert the whole primitive. */
        pgl_rvertex *v = scratch_for(scratch, prim->count);
        if (!v)
            return; /* out of memory at replay: the primitive is lost, nothing else is */
        pgl_vsource_gather(src, 0, prim->count, v);
        pgl_geometry_primitive(setup, prim->mode, v, prim->count, first_unit, unit_count,
                               segment, order, sink, user);
        return;
    }
    const uint32_t block = BLOCK / k > 0 ? BLOCK / k : 1; /* units per conversion */
    pgl_rvertex *v = scratch_for(scratch, block * k);
    if (!v)
        return;
    for (uint32_t u = first_unit; u < end; u += block) {
        uint32_t n = end - u < block ? end - u : block;
        pgl_vsource_gather(src, u * k, n * k, v);
        pgl_geometry_primitive(setup, prim->mode, v, n * k, 0, n, segment, order, sink, user);
    }
}
