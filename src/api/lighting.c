/* Lighting entry points (GL 1.1 section 2.13): glLight, glLightModel, glMaterial,
 * glColorMaterial and their queries.
 *
 * Positions and spot directions are stored in eye coordinates, transformed at the call
 * by the modelview matrix then current (GL 1.1 section 2.13.2), in float and in Mesa's
 * order of operations so that the stored values are the ones Mesa stores.
 *
 * glMaterial is the one state call GL allows between glBegin and glEnd. There it
 * records a snapshot of both faces' materials; each vertex specified afterwards carries
 * the number of snapshots made before it (pgl_rvertex.material), and glEnd hands the
 * snapshots to the draw state the primitive was captured with at the first such call,
 * so that the vertices before it keep the material current at glBegin. Outside
 * glBegin/glEnd a material change is ordinary draw state.
 *
 * While GL_COLOR_MATERIAL is enabled the tracked parameters follow the current colour;
 * glMaterial leaves them alone then, as Mesa does (its vbo_Materialfv masks them out).
 *
 * Display lists: glLight, glLightModel, glMaterial and glColorMaterial are compiled
 * (GL 1.1 section 5.4), as one op each with the values converted to float, checked
 * once when compiled (api/state_ops.h; an error found then is generated when the list
 * runs); a light position or spot direction is transformed by the modelview matrix
 * current at execution. A
 * glMaterial between a compiled glBegin and glEnd splits the list's primitive there
 * (record/list_ops.c gives the vertices after it the new material).
 *
 * Integer forms: colours map by GL 1.1 table 2.6 (signed, (2c + 1) / (2^32 - 1));
 * everything else converts directly. Integer queries of colours map back linearly
 * (1.0 to the largest integer, truncating), other values round to nearest. */
#include <GL/gl.h>

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "api/lighting.h"
#include "api/state_ops.h"
#include "context/context.h"
#include "math/convert.h"
#include "pgl_visibility.h"
#include "record/record.h"

/* Material parameters as bits, front face in the low byte, back face in the next. */
enum {
    MAT_AMBIENT = 1u << 0,
    MAT_DIFFUSE = 1u << 1,
    MAT_SPECULAR = 1u << 2,
    MAT_EMISSION = 1u << 3,
    MAT_SHININESS = 1u << 4,
    MAT_INDEXES = 1u << 5,
    MAT_BACK_SHIFT = 8,
};

/* Bits for face (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK), or 0 for a bad face. */
static unsigned face_bits(GLenum face, unsigned param_bits)
{
    switch (face) {
    case GL_FRONT: return param_bits;
    case GL_BACK: return param_bits << MAT_BACK_SHIFT;
    case GL_FRONT_AND_BACK: return param_bits | (param_bits << MAT_BACK_SHIFT);
    default: return 0;
    }
}

/* The bits glColorMaterial's mode selects, 0 for a mode it does not accept. */
static unsigned color_mode_bits(GLenum mode)
{
    switch (mode) {
    case GL_EMISSION: return MAT_EMISSION;
    case GL_AMBIENT: return MAT_AMBIENT;
    case GL_DIFFUSE: return MAT_DIFFUSE;
    case GL_SPECULAR: return MAT_SPECULAR;
    case GL_AMBIENT_AND_DIFFUSE: return MAT_AMBIENT | MAT_DIFFUSE;
    default: return 0;
    }
}

static unsigned tracked_bits(const pgl_lighting_state *l)
{
    if (!l->color_material)
        return 0;
    return face_bits(l->color_material_face, color_mode_bits(l->color_material_mode));
}

/* Sets the parameters in bits (both faces' bits) of the materials m[0], m[1]. Returns
 * whether anything changed. */
static int set_material(pgl_material m[2], unsigned bits, const float *v)
{
    int changed = 0;
    for (int f = 0; f < 2; f++) {
        unsigned b = (bits >> (f * MAT_BACK_SHIFT)) & 0xFFu;
        float *dst[4] = {
            (b & MAT_AMBIENT) ? m[f].ambient : NULL, (b & MAT_DIFFUSE) ? m[f].diffuse : NULL,
            (b & MAT_SPECULAR) ? m[f].specular : NULL, (b & MAT_EMISSION) ? m[f].emission : NULL,
        };
        for (int k = 0; k < 4; k++)
            if (dst[k] && memcmp(dst[k], v, 4 * sizeof *v) != 0) {
                memcpy(dst[k], v, 4 * sizeof *v);
                changed = 1;
            }
        if ((b & MAT_SHININESS) && m[f].shininess != v[0]) {
            m[f].shininess = v[0];
            changed = 1;
        }
        if ((b & MAT_INDEXES) && memcmp(m[f].color_indexes, v, 3 * sizeof *v) != 0) {
            memcpy(m[f].color_indexes, v, 3 * sizeof *v);
            changed = 1;
        }
    }
    return changed;
}

void pgl_lighting_track_color(pgl_context *ctx)
{
    unsigned bits = tracked_bits(&ctx->gl.lighting);
    if (bits)
        set_material(ctx->gl.lighting.material, bits, ctx->gl.current.color);
    /* No draw state change: while tracking, primitives take these parameters from each
     * vertex's own colour, and disabling GL_COLOR_MATERIAL captures the last one. */
}

void pgl_lighting_begin(pgl_context *ctx)
{
    ctx->begin_material_count = 0;
    ctx->begin_state = NULL;
}

void pgl_lighting_end(pgl_context *ctx)
{
    if (ctx->begin_material_count == 0)
        return;
    pgl_cmd_state *state = ctx->begin_state;
    size_t bytes = ctx->begin_material_count * sizeof ctx->begin_materials[0];
    pgl_material (*copy)[2] = state ? pgl_stream_alloc(&ctx->stream, bytes) : NULL;
    if (copy) {
        memcpy(copy, ctx->begin_materials, bytes);
        state->state.materials = (const pgl_material(*)[2])copy;
        state->state.material_count = (uint32_t)ctx->begin_material_count;
    } else if (state) {
        ctx->stream.out_of_memory = 1;
        pgl_error_why(ctx, GL_OUT_OF_MEMORY,
                      "no memory for the materials set between glBegin and glEnd");
    }
    ctx->begin_material_count = 0;
    ctx->begin_state = NULL;
    pgl_draw_state_changed(ctx);
}

/* glMaterial between glBegin and glEnd: the primitive's draw state is captured as it
 * was at glBegin at the first call, before updated becomes the material (the vertices
 * before that call keep the material current at glBegin), then each call adds a
 * snapshot. */
static void material_in_begin(pgl_context *ctx, const pgl_material updated[2])
{
    if (ctx->begin_material_count == 0) {
        ctx->draw_state_dirty = 1;
        if (pgl_record_draw_state(ctx) == 0)
            ctx->begin_state = (pgl_cmd_state *)ctx->stream.tail;
    }
    memcpy(ctx->gl.lighting.material, updated, sizeof ctx->gl.lighting.material);
    if (!ctx->begin_state || ctx->begin_material_count >= UINT16_MAX)
        return;
    if (ctx->begin_material_count == ctx->begin_material_capacity) {
        size_t cap = ctx->begin_material_capacity ? ctx->begin_material_capacity * 2 : 16;
        pgl_material(*m)[2] = realloc(ctx->begin_materials, cap * sizeof *m);
        if (!m) {
            pgl_error_why(ctx, GL_OUT_OF_MEMORY,
                          "no memory for the materials set between glBegin and glEnd");
            return;
        }
        ctx->begin_materials = m;
        ctx->begin_material_capacity = cap;
    }
    memcpy(ctx->begin_materials[ctx->begin_material_count++], ctx->gl.lighting.material,
           sizeof ctx->begin_materials[0]);
}

/* How many values glMaterial, glLight and glLightModel read for pname; 0 for a pname
 * they reject (nothing is read, the call errs). */
static int material_count(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
        return 4;
    case GL_COLOR_INDEXES: return 3;
    case GL_SHININESS: return 1;
    default: return 0;
    }
}

static int light_count(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
        return 1;
    default: return 0;
    }
}

static int light_model_count(GLenum pname)
{
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: case GL_LIGHT_MODEL_TWO_SIDE: return 1;
    default: return 0;
    }
}

/* The parameter bits of glMaterial's pname, 0 for a pname it rejects. */
static unsigned material_bits(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: return MAT_AMBIENT;
    case GL_DIFFUSE: return MAT_DIFFUSE;
    case GL_SPECULAR: return MAT_SPECULAR;
    case GL_EMISSION: return MAT_EMISSION;
    case GL_SHININESS: return MAT_SHININESS;
    case GL_AMBIENT_AND_DIFFUSE: return MAT_AMBIENT | MAT_DIFFUSE;
    case GL_COLOR_INDEXES: return MAT_INDEXES;
    default: return 0;
    }
}

/* glMaterial: face, pname, then four floats. */
GLenum pgl_check_material(const pgl_list_arg *a, const char **why)
{
    if (!face_bits(a[0].u, material_bits(a[1].u)))
        return pgl_reject(why, GL_INVALID_ENUM,
                          "face is not GL_FRONT, GL_BACK or GL_FRONT_AND_BACK, or pname is not "
                          "a material parameter (2.13.2)");
    if (a[1].u == GL_SHININESS && !(a[2].f >= 0.0f && a[2].f <= 128.0f))
        return pgl_reject(why, GL_INVALID_VALUE, "GL_SHININESS is outside [0, 128] (2.13.2)");
    return GL_NO_ERROR;
}

void pgl_apply_material(pgl_context *ctx, const pgl_list_arg *a)
{
    const float params[4] = {a[2].f, a[3].f, a[4].f, a[5].f};
    unsigned bits = face_bits(a[0].u, material_bits(a[1].u));
    bits &= ~tracked_bits(&ctx->gl.lighting);
    pgl_material updated[2];
    memcpy(updated, ctx->gl.lighting.material, sizeof updated);
    if (!set_material(updated, bits, params))
        return;
    if (ctx->begin_mode != PGL_NO_PRIMITIVE) {
        material_in_begin(ctx, updated);
        return;
    }
    memcpy(ctx->gl.lighting.material, updated, sizeof updated);
    pgl_draw_state_changed(ctx);
}

static void material(GLenum face, GLenum pname, const GLfloat *params)
{
    PGL_GET_CONTEXT_FOR(ctx, "glMaterial");
    if (!params) /* NULL holds no values: nothing to do, where Mesa crashes */
        return;
    pgl_state_call_fv(ctx, PGL_LOP_MATERIAL, 2, face, pname, params, material_count(pname));
}

PGL_API void glMaterialfv(GLenum face, GLenum pname, const GLfloat *params)
{
    material(face, pname, params);
}

PGL_API void glMaterialf(GLenum face, GLenum pname, GLfloat param)
{
    const GLfloat v[4] = {param, 0.0f, 0.0f, 0.0f};
    material(face, pname, v);
}

PGL_API void glMateriali(GLenum face, GLenum pname, GLint param)
{
    glMaterialf(face, pname, (GLfloat)param);
}

PGL_API void glMaterialiv(GLenum face, GLenum pname, const GLint *params)
{
    if (!params) {
        material(face, pname, NULL);
        return;
    }
    GLfloat v[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
        for (int i = 0; i < 4; i++)
            v[i] = pgl_int_to_float(params[i]);
        break;
    case GL_COLOR_INDEXES:
        for (int i = 0; i < 3; i++)
            v[i] = (GLfloat)params[i];
        break;
    default:
        v[0] = (GLfloat)params[0];
        break;
    }
    material(face, pname, v);
}

/* The material glGetMaterial reads, or NULL (GL_INVALID_ENUM) for a bad face. */
static const pgl_material *query_material(pgl_context *ctx, GLenum face)
{
    if (face != GL_FRONT && face != GL_BACK) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "face is not GL_FRONT or GL_BACK (6.1.3)");
        return NULL;
    }
    return &ctx->gl.lighting.material[face == GL_BACK];
}

/* Points *v at pname's values in m and returns how many there are; 0 for a bad pname. */
static int material_values(const pgl_material *m, GLenum pname, const float **v)
{
    switch (pname) {
    case GL_AMBIENT: *v = m->ambient; return 4;
    case GL_DIFFUSE: *v = m->diffuse; return 4;
    case GL_SPECULAR: *v = m->specular; return 4;
    case GL_EMISSION: *v = m->emission; return 4;
    case GL_SHININESS: *v = &m->shininess; return 1;
    case GL_COLOR_INDEXES: *v = m->color_indexes; return 3;
    default: return 0;
    }
}

PGL_API void glGetMaterialfv(GLenum face, GLenum pname, GLfloat *params)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    const pgl_material *m = query_material(ctx, face);
    const float *v;
    int n = m ? material_values(m, pname, &v) : -1;
    if (n == 0)
        pgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a material parameter (6.1.3)");
    for (int i = 0; params && i < n; i++) /* NULL: the errors only */
        params[i] = v[i];
}

PGL_API void glGetMaterialiv(GLenum face, GLenum pname, GLint *params)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    const pgl_material *m = query_material(ctx, face);
    const float *v;
    int n = m ? material_values(m, pname, &v) : -1;
    if (n == 0)
        pgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a material parameter (6.1.3)");
    for (int i = 0; params && i < n; i++) /* NULL: the errors only */
        params[i] = n == 4 ? pgl_norm_to_int(v[i]) : pgl_round_to_int(v[i]);
}

/* glColorMaterial: face, mode. */
GLenum pgl_check_color_material(const pgl_list_arg *a, const char **why)
{
    if (!face_bits(a[0].u, color_mode_bits(a[1].u)))
        return pgl_reject(why, GL_INVALID_ENUM,
                          "face is not GL_FRONT, GL_BACK or GL_FRONT_AND_BACK, or mode is not "
                          "GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR or "
                          "GL_AMBIENT_AND_DIFFUSE (2.13.3)");
    return GL_NO_ERROR;
}

void pgl_apply_color_material(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_lighting_state *l = &ctx->gl.lighting;
    if (l->color_material_face == a[0].u && l->color_material_mode == a[1].u)
        return;
    l->color_material_face = a[0].u;
    l->color_material_mode = a[1].u;
    pgl_lighting_track_color(ctx);
    pgl_draw_state_changed(ctx);
}

PGL_API void glColorMaterial(GLenum face, GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_COLOR_MATERIAL, PGL_LU(face), PGL_LU(mode));
}

/* Lights */

static int light_valid(GLenum light)
{
    return light >= GL_LIGHT0 && light < GL_LIGHT0 + PGL_MAX_LIGHTS;
}

/* The light glGetLight names, or NULL (GL_INVALID_ENUM). */
static pgl_light *light_of(pgl_context *ctx, GLenum light)
{
    if (!light_valid(light)) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "light is not GL_LIGHT0 ... GL_LIGHT7 (6.1.3)");
        return NULL;
    }
    return &ctx->gl.lighting.light[light - GL_LIGHT0];
}

/* glLight: light, pname, then four floats. */
GLenum pgl_check_light(const pgl_list_arg *a, const char **why)
{
    if (!light_valid(a[0].u))
        return pgl_reject(why, GL_INVALID_ENUM, "light is not GL_LIGHT0 ... GL_LIGHT7 (2.13.2)");
    float v = a[2].f;
    switch (a[1].u) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION:
    case GL_SPOT_DIRECTION:
        return GL_NO_ERROR;
    case GL_SPOT_EXPONENT:
        if (!(v >= 0.0f && v <= 128.0f))
            return pgl_reject(why, GL_INVALID_VALUE, "GL_SPOT_EXPONENT is outside [0, 128] (2.13.2)");
        return GL_NO_ERROR;
    case GL_SPOT_CUTOFF:
        if (!((v >= 0.0f && v <= 90.0f) || v == 180.0f))
            return pgl_reject(why, GL_INVALID_VALUE,
                              "GL_SPOT_CUTOFF is neither in [0, 90] nor 180 (2.13.2)");
        return GL_NO_ERROR;
    case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
        if (!(v >= 0.0f))
            return pgl_reject(why, GL_INVALID_VALUE, "an attenuation factor is negative (2.13.2)");
        return GL_NO_ERROR;
    default:
        return pgl_reject(why, GL_INVALID_ENUM, "pname is not a light parameter (2.13.2)");
    }
}

void pgl_apply_light(pgl_context *ctx, const pgl_list_arg *a)
{
    GLenum pname = a[1].u;
    pgl_light *l = &ctx->gl.lighting.light[a[0].u - GL_LIGHT0];
    const float params[4] = {a[2].f, a[3].f, a[4].f, a[5].f};
    const float *m = pgl_stack_top(&ctx->modelview);
    float v[4] = {params[0], 0.0f, 0.0f, 0.0f};
    float *dst;
    int n = 1;
    switch (pname) {
    case GL_AMBIENT: dst = l->ambient; n = 4; memcpy(v, params, sizeof v); break;
    case GL_DIFFUSE: dst = l->diffuse; n = 4; memcpy(v, params, sizeof v); break;
    case GL_SPECULAR: dst = l->specular; n = 4; memcpy(v, params, sizeof v); break;
    case GL_POSITION:
        /* Sums left to right, as Mesa's TRANSFORM_POINT adds them. */
        for (int r = 0; r < 4; r++)
            v[r] = m[r] * params[0] + m[4 + r] * params[1] + m[8 + r] * params[2] +
                   m[12 + r] * params[3];
        dst = l->position;
        n = 4;
        break;
    case GL_SPOT_DIRECTION:
        /* The upper-left 3x3 of the modelview matrix (GL 1.1 section 2.13.2). */
        for (int r = 0; r < 3; r++)
            v[r] = params[0] * m[r] + params[1] * m[4 + r] + params[2] * m[8 + r];
        dst = l->spot_direction;
        n = 3;
        break;
    case GL_SPOT_EXPONENT: dst = &l->spot_exponent; break;
    case GL_SPOT_CUTOFF: dst = &l->spot_cutoff; break;
    default: /* the attenuations */
        dst = &l->attenuation[pname - GL_CONSTANT_ATTENUATION];
        break;
    }
    if (memcmp(dst, v, (size_t)n * sizeof *v) == 0)
        return;
    memcpy(dst, v, (size_t)n * sizeof *v);
    pgl_draw_state_changed(ctx);
}

static void light(GLenum which, GLenum pname, const GLfloat *params)
{
    PGL_GET_CONTEXT_FOR(ctx, "glLight");
    if (!params) /* as in material() */
        return;
    pgl_state_call_fv(ctx, PGL_LOP_LIGHT, 2, which, pname, params, light_count(pname));
}

PGL_API void glLightfv(GLenum which, GLenum pname, const GLfloat *params)
{
    light(which, pname, params);
}

PGL_API void glLightf(GLenum which, GLenum pname, GLfloat param)
{
    const GLfloat v[4] = {param, 0.0f, 0.0f, 0.0f};
    light(which, pname, v);
}

PGL_API void glLighti(GLenum which, GLenum pname, GLint param)
{
    glLightf(which, pname, (GLfloat)param);
}

PGL_API void glLightiv(GLenum which, GLenum pname, const GLint *params)
{
    if (!params) {
        light(which, pname, NULL);
        return;
    }
    GLfloat v[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR:
        for (int i = 0; i < 4; i++)
            v[i] = pgl_int_to_float(params[i]);
        break;
    case GL_POSITION:
        for (int i = 0; i < 4; i++)
            v[i] = (GLfloat)params[i];
        break;
    case GL_SPOT_DIRECTION:
        for (int i = 0; i < 3; i++)
            v[i] = (GLfloat)params[i];
        break;
    default:
        v[0] = (GLfloat)params[0];
        break;
    }
    light(which, pname, v);
}

/* Points *v at pname's values in l and returns their count (0: bad pname); *color says
 * whether they are colours. */
static int light_values(const pgl_light *l, GLenum pname, const float **v, int *color)
{
    *color = 0;
    switch (pname) {
    case GL_AMBIENT: *v = l->ambient; *color = 1; return 4;
    case GL_DIFFUSE: *v = l->diffuse; *color = 1; return 4;
    case GL_SPECULAR: *v = l->specular; *color = 1; return 4;
    case GL_POSITION: *v = l->position; return 4;
    case GL_SPOT_DIRECTION: *v = l->spot_direction; return 3;
    case GL_SPOT_EXPONENT: *v = &l->spot_exponent; return 1;
    case GL_SPOT_CUTOFF: *v = &l->spot_cutoff; return 1;
    case GL_CONSTANT_ATTENUATION: *v = &l->attenuation[0]; return 1;
    case GL_LINEAR_ATTENUATION: *v = &l->attenuation[1]; return 1;
    case GL_QUADRATIC_ATTENUATION: *v = &l->attenuation[2]; return 1;
    default: return 0;
    }
}

PGL_API void glGetLightfv(GLenum which, GLenum pname, GLfloat *params)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    const pgl_light *l = light_of(ctx, which);
    if (!l)
        return;
    const float *v;
    int color;
    int n = light_values(l, pname, &v, &color);
    if (n == 0)
        pgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a light parameter (6.1.3)");
    for (int i = 0; params && i < n; i++) /* NULL: the errors only */
        params[i] = v[i];
}

PGL_API void glGetLightiv(GLenum which, GLenum pname, GLint *params)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    const pgl_light *l = light_of(ctx, which);
    if (!l)
        return;
    const float *v;
    int color;
    int n = light_values(l, pname, &v, &color);
    if (n == 0)
        pgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a light parameter (6.1.3)");
    for (int i = 0; params && i < n; i++) /* NULL: the errors only */
        params[i] = color ? pgl_norm_to_int(v[i]) : pgl_round_to_int(v[i]);
}

/* The light model */

/* glLightModel: pname, then four floats. */
GLenum pgl_check_light_model(const pgl_list_arg *a, const char **why)
{
    if (!light_model_count(a[0].u))
        return pgl_reject(why, GL_INVALID_ENUM, "pname is not a light model parameter (2.13.2)");
    return GL_NO_ERROR;
}

void pgl_apply_light_model(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_lighting_state *l = &ctx->gl.lighting;
    if (a[0].u == GL_LIGHT_MODEL_AMBIENT) {
        const float v[4] = {a[1].f, a[2].f, a[3].f, a[4].f};
        if (memcmp(l->model_ambient, v, sizeof l->model_ambient) == 0)
            return;
        memcpy(l->model_ambient, v, sizeof l->model_ambient);
    } else {
        GLboolean *flag = a[0].u == GL_LIGHT_MODEL_TWO_SIDE ? &l->two_side : &l->local_viewer;
        GLboolean value = a[1].f != 0.0f ? GL_TRUE : GL_FALSE;
        if (*flag == value)
            return;
        *flag = value;
    }
    pgl_draw_state_changed(ctx);
}

static void light_model(GLenum pname, const GLfloat *params)
{
    PGL_GET_CONTEXT_FOR(ctx, "glLightModel");
    if (!params) /* as in material() */
        return;
    pgl_state_call_fv(ctx, PGL_LOP_LIGHT_MODEL, 1, pname, 0, params, light_model_count(pname));
}

PGL_API void glLightModelfv(GLenum pname, const GLfloat *params)
{
    light_model(pname, params);
}

PGL_API void glLightModelf(GLenum pname, GLfloat param)
{
    const GLfloat v[4] = {param, 0.0f, 0.0f, 0.0f};
    light_model(pname, v);
}

PGL_API void glLightModeli(GLenum pname, GLint param)
{
    glLightModelf(pname, (GLfloat)param);
}

PGL_API void glLightModeliv(GLenum pname, const GLint *params)
{
    if (!params) {
        light_model(pname, NULL);
        return;
    }
    GLfloat v[4] = {(GLfloat)params[0], 0.0f, 0.0f, 0.0f};
    if (pname == GL_LIGHT_MODEL_AMBIENT)
        for (int i = 0; i < 4; i++)
            v[i] = pgl_int_to_float(params[i]);
    light_model(pname, v);
}
