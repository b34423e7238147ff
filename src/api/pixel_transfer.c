/* Pixel transfer state (GL 1.1 section 3.6.3 and 4.3.1): glPixelZoom, glPixelTransfer{f,i},
 * glPixelMap{fv,uiv,usv} and glGetPixelMap{fv,uiv,usv}; the initial raster position and
 * pixel state (pgl_pixel_state_init).
 *
 * Conventions: the state lives in pgl_gl_state.pixel (state.h), GL_PIXEL_MODE_BIT. The
 * transfer parameters take any value (GL 1.1 table 3.2 gives no range); the integer ones
 * (index shift and offset) truncate a float, the booleans are true for nonzero. Maps hold
 * floats: the colour maps (I_TO_R ... A_TO_A) clamp what they are given to [0, 1] and
 * convert integer forms as colours (table 2.6: v / (2^n - 1)); the index maps (I_TO_I,
 * S_TO_S) keep integers as they are. A map's size is 1 to GL_MAX_PIXEL_MAP_TABLE, a
 * power of two for the maps indexed by colour or stencil indices (the I_ and S_ maps).
 * glGetPixelMap returns the values in the form asked: colour maps scaled back to the
 * integer range, index maps rounded and clamped to the type's range. The maps belong to
 * no attribute group (state.h).
 *
 * glPixelZoom, glPixelTransfer and glPixelMap are compiled into display lists (a map's
 * values as floats, copied into the list); glGetPixelMap is not, and runs at once. */
#include <GL/gl.h>
#include <math.h>
#include <string.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "math/convert.h"
#include "pgl_visibility.h"

void pgl_pixel_state_init(pgl_gl_state *s)
{
    pgl_raster_state *r = &s->raster;
    memset(r, 0, sizeof *r);
    r->window[3] = 1.0f;
    r->color[0] = r->color[1] = r->color[2] = r->color[3] = 1.0f;
    r->tex[3] = 1.0f;
    r->index = 1.0f;
    r->valid = GL_TRUE;
    pgl_pixel_state *p = &s->pixel;
    memset(p, 0, sizeof *p);
    p->zoom_x = p->zoom_y = 1.0f;
    for (int i = 0; i < 4; i++)
        p->scale[i] = 1.0f;
    p->depth_scale = 1.0f;
    memset(&s->pixel_maps, 0, sizeof s->pixel_maps);
    for (int k = 0; k < PGL_PIXEL_MAPS; k++)
        s->pixel_maps.size[k] = 1;
}

/* glPixelZoom: x, y. */
void pgl_apply_pixel_zoom(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.pixel.zoom_x = a[0].f;
    ctx->gl.pixel.zoom_y = a[1].f;
}

PGL_API void glPixelZoom(GLfloat xfactor, GLfloat yfactor)
{
    PGL_GET_CONTEXT(ctx);
    const pgl_list_arg a[2] = {{.f = xfactor}, {.f = yfactor}};
    pgl_state_call(ctx, PGL_LOP_PIXEL_ZOOM, a, 2);
}

/* glPixelTransfer: pname, the value as a float. */
GLenum pgl_check_pixel_transfer(const pgl_list_arg *a, const char **why)
{
    switch (a[0].u) {
    case GL_MAP_COLOR: case GL_MAP_STENCIL: case GL_INDEX_SHIFT: case GL_INDEX_OFFSET:
    case GL_RED_SCALE: case GL_RED_BIAS: case GL_GREEN_SCALE: case GL_GREEN_BIAS:
    case GL_BLUE_SCALE: case GL_BLUE_BIAS: case GL_ALPHA_SCALE: case GL_ALPHA_BIAS:
    case GL_DEPTH_SCALE: case GL_DEPTH_BIAS:
        return GL_NO_ERROR;
    default:
        return pgl_reject(why, GL_INVALID_ENUM, "pname is not a pixel transfer parameter (3.6.3)");
    }
}

void pgl_apply_pixel_transfer(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_pixel_state *p = &ctx->gl.pixel;
    const float v = a[1].f;
    switch (a[0].u) {
    case GL_MAP_COLOR: p->map_color = v != 0.0f; break;
    case GL_MAP_STENCIL: p->map_stencil = v != 0.0f; break;
    case GL_INDEX_SHIFT: p->index_shift = (GLint)v; break;
    case GL_INDEX_OFFSET: p->index_offset = (GLint)v; break;
    case GL_RED_SCALE: p->scale[0] = v; break;
    case GL_GREEN_SCALE: p->scale[1] = v; break;
    case GL_BLUE_SCALE: p->scale[2] = v; break;
    case GL_ALPHA_SCALE: p->scale[3] = v; break;
    case GL_RED_BIAS: p->bias[0] = v; break;
    case GL_GREEN_BIAS: p->bias[1] = v; break;
    case GL_BLUE_BIAS: p->bias[2] = v; break;
    case GL_ALPHA_BIAS: p->bias[3] = v; break;
    case GL_DEPTH_SCALE: p->depth_scale = v; break;
    default: p->depth_bias = v; break; /* GL_DEPTH_BIAS */
    }
}

PGL_API void glPixelTransferf(GLenum pname, GLfloat param)
{
    PGL_GET_CONTEXT(ctx);
    const pgl_list_arg a[2] = {{.u = pname}, {.f = param}};
    pgl_state_call(ctx, PGL_LOP_PIXEL_TRANSFER, a, 2);
}

PGL_API void glPixelTransferi(GLenum pname, GLint param)
{
    glPixelTransferf(pname, (GLfloat)param);
}

/* Map index k of a map token, -1 for any other token. */
static int map_index(GLenum map)
{
    return map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_A_TO_A
               ? (int)(map - GL_PIXEL_MAP_I_TO_I)
               : -1;
}

/* The maps indexed by colour or stencil indices: I_TO_I, S_TO_S, I_TO_R ... I_TO_A. */
static int index_indexed(int k)
{
    return k <= (int)(GL_PIXEL_MAP_I_TO_A - GL_PIXEL_MAP_I_TO_I);
}

/* The maps whose values are indices, not colours. */
static int index_valued(int k)
{
    return k <= (int)(GL_PIXEL_MAP_S_TO_S - GL_PIXEL_MAP_I_TO_I);
}

/* glPixelMap: map, size, then the values as floats (converted by the entry point). */
GLenum pgl_check_pixel_map(const pgl_list_arg *a, const char **why)
{
    const int k = map_index(a[0].u);
    if (k < 0)
        return pgl_reject(why, GL_INVALID_ENUM, "map is not a pixel map (3.6.3)");
    const GLint size = a[1].i;
    if (size < 1 || size > PGL_MAX_PIXEL_MAP)
        return pgl_reject(why, GL_INVALID_VALUE,
                          "mapsize is not in [1, GL_MAX_PIXEL_MAP_TABLE] (3.6.3)");
    if (index_indexed(k) && (size & (size - 1)) != 0)
        return pgl_reject(why, GL_INVALID_VALUE,
                          "the size of a map indexed by indices is not a power of two (3.6.3)");
    return GL_NO_ERROR;
}

void pgl_apply_pixel_map(pgl_context *ctx, const pgl_list_arg *a)
{
    const int k = map_index(a[0].u);
    const GLint size = a[1].i;
    const float *v = a[2].p;
    pgl_pixel_maps_state *p = &ctx->gl.pixel_maps;
    p->size[k] = size;
    for (GLint i = 0; i < size; i++)
        p->map[k][i] = index_valued(k) ? v[i] : pgl_clamp01f(v[i]);
}

/* The forms converted to floats; values NULL or a size out of range read nothing. */
enum { FROM_FLOAT, FROM_UINT, FROM_USHORT };

static void pixel_map(GLenum map, GLsizei size, const void *values, int form)
{
    PGL_GET_CONTEXT_FOR(ctx, "glPixelMap");
    float v[PGL_MAX_PIXEL_MAP];
    pgl_list_arg a[3] = {{.u = map}, {.i = size}, {.p = v}};
    const char *why;
    GLenum error = pgl_state_check(ctx, PGL_LOP_PIXEL_MAP, a, &why);
    if (error == GL_NO_ERROR && !values) {
        /* NULL holds no values: refused, where Mesa would read through it. */
        error = GL_INVALID_VALUE;
        why = "values is NULL";
    }
    if (error == GL_NO_ERROR) {
        const int k = map_index(map);
        for (GLsizei i = 0; i < size; i++) {
            if (form == FROM_FLOAT) {
                v[i] = ((const GLfloat *)values)[i];
            } else {
                const double u = form == FROM_UINT ? (double)((const GLuint *)values)[i]
                                                   : (double)((const GLushort *)values)[i];
                const double max = form == FROM_UINT ? 4294967295.0 : 65535.0;
                v[i] = (float)(index_valued(k) ? u : u / max);
            }
        }
    }
    if (ctx->lists.building) {
        int go_on;
        if (error == GL_NO_ERROR) {
            pgl_list_arg saved[3] = {a[0], a[1], {.p = NULL}};
            saved[2].p = pgl_list_keep_data(ctx, v, (size_t)size * sizeof *v);
            if (!saved[2].p)
                return;
            go_on = pgl_list_save(ctx, PGL_LOP_PIXEL_MAP, saved, 3);
        } else {
            go_on = pgl_list_save_error(ctx, error, 1, why);
        }
        if (!go_on)
            return;
    }
    pgl_state_execute(ctx, PGL_LOP_PIXEL_MAP, a, error, why);
}

PGL_API void glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat *values)
{
    pixel_map(map, mapsize, values, FROM_FLOAT);
}

PGL_API void glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint *values)
{
    pixel_map(map, mapsize, values, FROM_UINT);
}

PGL_API void glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort *values)
{
    pixel_map(map, mapsize, values, FROM_USHORT);
}

static void get_pixel_map(GLenum map, void *values, int form)
{
    PGL_GET_CONTEXT_FOR(ctx, "glGetPixelMap");
    PGL_OUTSIDE_BEGIN_END(ctx);
    const int k = map_index(map);
    if (k < 0) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "map is not a pixel map (6.1.3)");
        return;
    }
    if (!values)
        return;
    const pgl_pixel_maps_state *p = &ctx->gl.pixel_maps;
    for (GLint i = 0; i < p->size[k]; i++) {
        const float v = p->map[k][i];
        if (form == FROM_FLOAT) {
            ((GLfloat *)values)[i] = v;
        } else if (index_valued(k)) {
            const double r = floor((double)v + 0.5);
            if (form == FROM_UINT)
                ((GLuint *)values)[i] = r <= 0.0 ? 0u : r >= 4294967295.0 ? 4294967295u : (GLuint)r;
            else
                ((GLushort *)values)[i] = r <= 0.0 ? 0 : r >= 65535.0 ? 65535 : (GLushort)r;
        } else if (form == FROM_UINT) {
            /* Truncated, where the short form rounds: Mesa 22's conversions (measured,
             * probe.raster_pixels; GL 1.1 leaves the rounding to the implementation). */
            ((GLuint *)values)[i] = (GLuint)((double)v * 4294967295.0);
        } else {
            ((GLushort *)values)[i] = (GLushort)floor((double)v * 65535.0 + 0.5);
        }
    }
}

PGL_API void glGetPixelMapfv(GLenum map, GLfloat *values)
{
    get_pixel_map(map, values, FROM_FLOAT);
}

PGL_API void glGetPixelMapuiv(GLenum map, GLuint *values)
{
    get_pixel_map(map, values, FROM_UINT);
}

PGL_API void glGetPixelMapusv(GLenum map, GLushort *values)
{
    get_pixel_map(map, values, FROM_USHORT);
}
