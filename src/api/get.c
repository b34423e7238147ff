/* State queries (GL 1.1 section 6.1): glGetBooleanv/Integerv/Floatv/Doublev, glGetError,
 * glGetString, and glHint, whose state they report.
 *
 * One table says, for every pname PGL knows, how many values it has, where they live in
 * the context and what kind they are; the four getters share one lookup that reads them
 * as doubles and one set of conversions (section 6.1.2):
 *   - to boolean: nonzero is GL_TRUE;
 *   - floats to integer round to the nearest, halves away from zero (Mesa's rounding);
 *   - except colours, normals and depth values (the NORM entries), which glGetIntegerv
 *     maps linearly so that 1.0 is the most positive integer and -1.0 the most negative.
 *     Between the two ends the product with 2^31 - 1 is truncated, as Mesa does; out of
 *     [-1, 1] the result saturates.
 * Every int, enum and float of the state is exact in a double, so reading through one
 * loses nothing.
 *
 * Workload: a few queries per frame at most; the lookup is a linear scan of ~120 rows. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stddef.h>
#include <stdint.h>

#include "api/enable.h"
#include "api/state_ops.h"
#include "context/context.h"
#include "math/convert.h"
#include "pgl_visibility.h"
#include "record/list.h"

/* What the values of an entry are stored as. */
enum get_store {
    ST_FLOAT,   /* float fields */
    ST_DOUBLE,  /* double fields */
    ST_INT,     /* GLint / GLsizei / int fields */
    ST_ENUM,    /* GLenum fields */
    ST_BOOL,    /* GLboolean fields */
    ST_CONST,   /* the entry's own constants, integer-valued */
    ST_CONSTF,  /* the entry's own constants, floating-point */
    ST_ENABLE,  /* the enable flag of the cap equal to pname (enable.h) */
    ST_FUNC,    /* computed by the entry's function */
};

/* Which conversions apply. KIND_FLOAT values round to integers; KIND_NORM values are
 * colours, normals or depths for glGetIntegerv; the others are integers already. */
enum get_kind { KIND_INT, KIND_FLOAT, KIND_NORM };

typedef struct get_values {
    int count;
    enum get_kind kind;
    double v[16];
} get_values;

typedef struct get_entry {
    GLenum pname;
    uint8_t store, count, norm;
    size_t offset[4];           /* ST_FLOAT ... ST_BOOL: each value's place in the context */
    double constant[2];         /* ST_CONST, ST_CONSTF */
    void (*compute)(pgl_context *ctx, GLenum pname, get_values *out); /* ST_FUNC */
} get_entry;

#define OFF(field) offsetof(pgl_context, field)
#define ONE(store, field) store, 1, 0, { OFF(field) }, { 0, 0 }, NULL
#define TWO(store, f0, f1) store, 2, 0, { OFF(f0), OFF(f1) }, { 0, 0 }, NULL
#define FOUR(store, f0, f1, f2, f3) store, 4, 0, { OFF(f0), OFF(f1), OFF(f2), OFF(f3) }, { 0, 0 }, NULL
#define ARRAY3(store, norm, a) store, 3, norm, { OFF(a[0]), OFF(a[1]), OFF(a[2]) }, { 0, 0 }, NULL
#define ARRAY4(store, norm, a) store, 4, norm, { OFF(a[0]), OFF(a[1]), OFF(a[2]), OFF(a[3]) }, { 0, 0 }, NULL
#define CONST1(c) ST_CONST, 1, 0, { 0 }, { (c), 0 }, NULL
#define CONST2(c0, c1) ST_CONST, 2, 0, { 0 }, { (c0), (c1) }, NULL
/* Float constants are given as floats: glGetDoublev of 0.1 is the float's value, as the
 * state is float in Mesa and in PGL. */
#define CONSTF1(c) ST_CONSTF, 1, 0, { 0 }, { (double)(float)(c), 0 }, NULL
#define CONSTF2(c0, c1) ST_CONSTF, 2, 0, { 0 }, { (double)(float)(c0), (double)(float)(c1) }, NULL
#define ENABLE ST_ENABLE, 1, 0, { 0 }, { 0, 0 }, NULL
#define FUNC(n, fn) ST_FUNC, n, 0, { 0 }, { 0, 0 }, fn

static void get_matrix(pgl_context *ctx, GLenum pname, get_values *out)
{
    pgl_matrix_stack *stack = pname == GL_PROJECTION_MATRIX ? &ctx->projection
                              : pname == GL_TEXTURE_MATRIX  ? &ctx->texture
                                                            : &ctx->modelview;
    const float *m = pgl_stack_top(stack);
    out->kind = KIND_FLOAT;
    for (int i = 0; i < 16; i++)
        out->v[i] = m[i];
}

static void get_buffer_bits(pgl_context *ctx, GLenum pname, get_values *out)
{
    out->kind = KIND_INT;
    switch (pname) {
    case GL_ALPHA_BITS:
        /* The 3-byte formats have no alpha, as in Mesa. */
        out->v[0] = (ctx->format == OSMESA_RGB || ctx->format == OSMESA_BGR) ? 0 : 8;
        break;
    case GL_DEPTH_BITS: out->v[0] = ctx->depth_bits; break;
    default: out->v[0] = ctx->stencil_bits; break;
    }
}

/* GL_STENCIL_REF: clamped to [0, 2^s - 1] (GL 1.1 section 4.1.4), s the stencil bits. */
static void get_stencil_ref(pgl_context *ctx, GLenum pname, get_values *out)
{
    (void)pname;
    const GLint max = ctx->stencil_bits > 0 ? (1 << ctx->stencil_bits) - 1 : 0;
    const GLint ref = ctx->gl.stencil.ref;
    out->kind = KIND_INT;
    out->v[0] = ref < 0 ? 0 : (ref > max ? max : ref);
}

/* The stencil masks are GLuint: glGetIntegerv saturates one above 2^31 - 1 to it, the
 * floating-point queries give its value (Mesa 22 answers so; probe.stencil). */
static void get_stencil_mask(pgl_context *ctx, GLenum pname, get_values *out)
{
    out->kind = KIND_FLOAT;
    out->v[0] = pname == GL_STENCIL_VALUE_MASK ? ctx->gl.stencil.value_mask
                                                : ctx->gl.stencil.write_mask;
}

/* GL_LIST_INDEX, GL_LIST_MODE: the list being compiled, 0 when none. */
static void get_list(pgl_context *ctx, GLenum pname, get_values *out)
{
    const pgl_list_compile *c = &ctx->lists.compile;
    out->kind = KIND_INT;
    if (pname == GL_LIST_INDEX)
        out->v[0] = c->list ? c->list->name : 0;
    else
        out->v[0] = c->list ? c->mode : 0;
}

/* Sorted by attribute group as state.h is; the order does not matter to the lookup. */
static const get_entry get_table[] = {
    /* GL_CURRENT_BIT */
    { GL_CURRENT_COLOR, ARRAY4(ST_FLOAT, 1, gl.current.color) },
    { GL_CURRENT_NORMAL, ARRAY3(ST_FLOAT, 1, gl.current.normal) },
    { GL_CURRENT_TEXTURE_COORDS, ARRAY4(ST_FLOAT, 0, gl.current.texcoord) },
    { GL_EDGE_FLAG, ONE(ST_BOOL, gl.current.edge_flag) },
    /* GL_VIEWPORT_BIT */
    { GL_VIEWPORT, FOUR(ST_INT, gl.viewport.x, gl.viewport.y, gl.viewport.width, gl.viewport.height) },
    { GL_DEPTH_RANGE, ST_DOUBLE, 2, 1, { OFF(gl.viewport.near_val), OFF(gl.viewport.far_val) }, { 0, 0 }, NULL },
    /* GL_TRANSFORM_BIT and the matrix stacks */
    { GL_MATRIX_MODE, ONE(ST_ENUM, gl.transform.matrix_mode) },
    { GL_MODELVIEW_MATRIX, FUNC(16, get_matrix) },
    { GL_PROJECTION_MATRIX, FUNC(16, get_matrix) },
    { GL_TEXTURE_MATRIX, FUNC(16, get_matrix) },
    { GL_MODELVIEW_STACK_DEPTH, ONE(ST_INT, modelview.depth) },
    { GL_PROJECTION_STACK_DEPTH, ONE(ST_INT, projection.depth) },
    { GL_TEXTURE_STACK_DEPTH, ONE(ST_INT, texture.depth) },
    { GL_CLIP_PLANE0, ENABLE }, { GL_CLIP_PLANE1, ENABLE }, { GL_CLIP_PLANE2, ENABLE },
    { GL_CLIP_PLANE3, ENABLE }, { GL_CLIP_PLANE4, ENABLE }, { GL_CLIP_PLANE5, ENABLE },
    /* GL_POINT_BIT, GL_LINE_BIT */
    { GL_POINT_SIZE, ONE(ST_FLOAT, gl.point.size) },
    { GL_LINE_WIDTH, ONE(ST_FLOAT, gl.line.width) },
    /* GL_POLYGON_BIT */
    { GL_CULL_FACE, ENABLE },
    { GL_CULL_FACE_MODE, ONE(ST_ENUM, gl.polygon.cull_face) },
    { GL_FRONT_FACE, ONE(ST_ENUM, gl.polygon.front_face) },
    { GL_POLYGON_MODE, TWO(ST_ENUM, gl.polygon.mode_front, gl.polygon.mode_back) },
    { GL_NORMALIZE, ENABLE },
    { GL_RESCALE_NORMAL_EXT, ENABLE },
    /* GL_LIGHTING_BIT (glGetLight and glGetMaterial read lights and materials) */
    { GL_SHADE_MODEL, ONE(ST_ENUM, gl.shading.shade_model) },
    { GL_LIGHTING, ENABLE },
    { GL_LIGHT0, ENABLE }, { GL_LIGHT1, ENABLE }, { GL_LIGHT2, ENABLE }, { GL_LIGHT3, ENABLE },
    { GL_LIGHT4, ENABLE }, { GL_LIGHT5, ENABLE }, { GL_LIGHT6, ENABLE }, { GL_LIGHT7, ENABLE },
    { GL_LIGHT_MODEL_AMBIENT, ARRAY4(ST_FLOAT, 1, gl.lighting.model_ambient) },
    { GL_LIGHT_MODEL_LOCAL_VIEWER, ONE(ST_BOOL, gl.lighting.local_viewer) },
    { GL_LIGHT_MODEL_TWO_SIDE, ONE(ST_BOOL, gl.lighting.two_side) },
    { GL_COLOR_MATERIAL, ENABLE },
    { GL_COLOR_MATERIAL_FACE, ONE(ST_ENUM, gl.lighting.color_material_face) },
    { GL_COLOR_MATERIAL_PARAMETER, ONE(ST_ENUM, gl.lighting.color_material_mode) },
    /* GL_FOG_BIT */
    { GL_FOG, ENABLE },
    { GL_FOG_MODE, ONE(ST_ENUM, gl.fog.mode) },
    { GL_FOG_DENSITY, ONE(ST_FLOAT, gl.fog.density) },
    { GL_FOG_START, ONE(ST_FLOAT, gl.fog.start) },
    { GL_FOG_END, ONE(ST_FLOAT, gl.fog.end) },
    { GL_FOG_INDEX, ONE(ST_FLOAT, gl.fog.index) },
    { GL_FOG_COLOR, ARRAY4(ST_FLOAT, 1, gl.fog.color) },
    /* GL_SCISSOR_BIT */
    { GL_SCISSOR_TEST, ENABLE },
    { GL_SCISSOR_BOX, FOUR(ST_INT, gl.scissor.x, gl.scissor.y, gl.scissor.width, gl.scissor.height) },
    /* GL_DEPTH_BUFFER_BIT */
    { GL_DEPTH_TEST, ENABLE },
    { GL_DEPTH_FUNC, ONE(ST_ENUM, gl.depth.func) },
    { GL_DEPTH_WRITEMASK, ONE(ST_BOOL, gl.depth.mask) },
    { GL_DEPTH_CLEAR_VALUE, ST_DOUBLE, 1, 1, { OFF(gl.depth.clear) }, { 0, 0 }, NULL },
    /* GL_COLOR_BUFFER_BIT */
    { GL_COLOR_CLEAR_VALUE, ARRAY4(ST_FLOAT, 1, gl.color.clear) },
    { GL_COLOR_WRITEMASK, ARRAY4(ST_BOOL, 0, gl.color.mask) },
    { GL_DITHER, ENABLE },
    /* GL_COLOR_BUFFER_BIT: alpha test, blending, logic op, draw buffer, colour index */
    { GL_ALPHA_TEST, ENABLE },
    { GL_ALPHA_TEST_FUNC, ONE(ST_ENUM, gl.color.ops.alpha_func) },
    { GL_ALPHA_TEST_REF, ST_FLOAT, 1, 1, { OFF(gl.color.ops.alpha_ref) }, { 0, 0 }, NULL },
    { GL_BLEND, ENABLE },
    { GL_BLEND_SRC, ONE(ST_ENUM, gl.color.ops.blend_src) },
    { GL_BLEND_DST, ONE(ST_ENUM, gl.color.ops.blend_dst) },
    { GL_COLOR_LOGIC_OP, ENABLE },
    { GL_INDEX_LOGIC_OP, ENABLE },
    { GL_LOGIC_OP_MODE, ONE(ST_ENUM, gl.color.ops.logic_op) },
    { GL_DRAW_BUFFER, ONE(ST_ENUM, gl.color.ops.draw_buffer) },
    { GL_READ_BUFFER, ONE(ST_ENUM, gl.read_buffer) },
    { GL_INDEX_WRITEMASK, ONE(ST_INT, gl.color.index_mask) }, /* as a GLint: all ones is -1 */
    { GL_INDEX_CLEAR_VALUE, ONE(ST_FLOAT, gl.color.index_clear) },
    { GL_CURRENT_INDEX, ONE(ST_FLOAT, gl.current.index) },
    { GL_INDEX_ARRAY_TYPE, ONE(ST_ENUM, arrays.index_type) },
    { GL_INDEX_ARRAY_STRIDE, ONE(ST_INT, arrays.index_stride) },
    /* GL_STENCIL_BUFFER_BIT */
    { GL_STENCIL_TEST, ENABLE },
    { GL_STENCIL_FUNC, ONE(ST_ENUM, gl.stencil.func) },
    { GL_STENCIL_REF, FUNC(1, get_stencil_ref) },
    { GL_STENCIL_VALUE_MASK, FUNC(1, get_stencil_mask) },
    { GL_STENCIL_WRITEMASK, FUNC(1, get_stencil_mask) },
    { GL_STENCIL_FAIL, ONE(ST_ENUM, gl.stencil.fail) },
    { GL_STENCIL_PASS_DEPTH_FAIL, ONE(ST_ENUM, gl.stencil.zfail) },
    { GL_STENCIL_PASS_DEPTH_PASS, ONE(ST_ENUM, gl.stencil.zpass) },
    { GL_STENCIL_CLEAR_VALUE, ONE(ST_INT, gl.stencil.clear) },
    /* GL_HINT_BIT */
    { GL_PERSPECTIVE_CORRECTION_HINT, ONE(ST_ENUM, gl.hint.perspective_correction) },
    { GL_POINT_SMOOTH_HINT, ONE(ST_ENUM, gl.hint.point_smooth) },
    { GL_LINE_SMOOTH_HINT, ONE(ST_ENUM, gl.hint.line_smooth) },
    { GL_POLYGON_SMOOTH_HINT, ONE(ST_ENUM, gl.hint.polygon_smooth) },
    { GL_FOG_HINT, ONE(ST_ENUM, gl.hint.fog) },
    /* Pixel store (client state) */
    { GL_PACK_SWAP_BYTES, ONE(ST_BOOL, pack.swap_bytes) },
    { GL_PACK_LSB_FIRST, ONE(ST_BOOL, pack.lsb_first) },
    { GL_PACK_ROW_LENGTH, ONE(ST_INT, pack.row_length) },
    { GL_PACK_SKIP_ROWS, ONE(ST_INT, pack.skip_rows) },
    { GL_PACK_SKIP_PIXELS, ONE(ST_INT, pack.skip_pixels) },
    { GL_PACK_ALIGNMENT, ONE(ST_INT, pack.alignment) },
    { GL_UNPACK_SWAP_BYTES, ONE(ST_BOOL, unpack.swap_bytes) },
    { GL_UNPACK_LSB_FIRST, ONE(ST_BOOL, unpack.lsb_first) },
    { GL_UNPACK_ROW_LENGTH, ONE(ST_INT, unpack.row_length) },
    { GL_UNPACK_SKIP_ROWS, ONE(ST_INT, unpack.skip_rows) },
    { GL_UNPACK_SKIP_PIXELS, ONE(ST_INT, unpack.skip_pixels) },
    { GL_UNPACK_ALIGNMENT, ONE(ST_INT, unpack.alignment) },
    /* The raster position (GL_CURRENT_BIT) and pixel transfer (GL_PIXEL_MODE_BIT) */
    { GL_CURRENT_RASTER_POSITION, ARRAY4(ST_FLOAT, 0, gl.raster.window) },
    { GL_CURRENT_RASTER_COLOR, ARRAY4(ST_FLOAT, 1, gl.raster.color) },
    { GL_CURRENT_RASTER_TEXTURE_COORDS, ARRAY4(ST_FLOAT, 0, gl.raster.tex) },
    { GL_CURRENT_RASTER_DISTANCE, ONE(ST_FLOAT, gl.raster.distance) },
    { GL_CURRENT_RASTER_INDEX, ONE(ST_FLOAT, gl.raster.index) },
    { GL_CURRENT_RASTER_POSITION_VALID, ONE(ST_BOOL, gl.raster.valid) },
    { GL_ZOOM_X, ONE(ST_FLOAT, gl.pixel.zoom_x) },
    { GL_ZOOM_Y, ONE(ST_FLOAT, gl.pixel.zoom_y) },
    { GL_MAP_COLOR, ONE(ST_BOOL, gl.pixel.map_color) },
    { GL_MAP_STENCIL, ONE(ST_BOOL, gl.pixel.map_stencil) },
    { GL_INDEX_SHIFT, ONE(ST_INT, gl.pixel.index_shift) },
    { GL_INDEX_OFFSET, ONE(ST_INT, gl.pixel.index_offset) },
    { GL_RED_SCALE, ONE(ST_FLOAT, gl.pixel.scale[0]) },
    { GL_GREEN_SCALE, ONE(ST_FLOAT, gl.pixel.scale[1]) },
    { GL_BLUE_SCALE, ONE(ST_FLOAT, gl.pixel.scale[2]) },
    { GL_ALPHA_SCALE, ONE(ST_FLOAT, gl.pixel.scale[3]) },
    { GL_RED_BIAS, ONE(ST_FLOAT, gl.pixel.bias[0]) },
    { GL_GREEN_BIAS, ONE(ST_FLOAT, gl.pixel.bias[1]) },
    { GL_BLUE_BIAS, ONE(ST_FLOAT, gl.pixel.bias[2]) },
    { GL_ALPHA_BIAS, ONE(ST_FLOAT, gl.pixel.bias[3]) },
    { GL_DEPTH_SCALE, ONE(ST_FLOAT, gl.pixel.depth_scale) },
    { GL_DEPTH_BIAS, ONE(ST_FLOAT, gl.pixel.depth_bias) },
    { GL_PIXEL_MAP_I_TO_I_SIZE, ONE(ST_INT, gl.pixel_maps.size[0]) },
    { GL_PIXEL_MAP_S_TO_S_SIZE, ONE(ST_INT, gl.pixel_maps.size[1]) },
    { GL_PIXEL_MAP_I_TO_R_SIZE, ONE(ST_INT, gl.pixel_maps.size[2]) },
    { GL_PIXEL_MAP_I_TO_G_SIZE, ONE(ST_INT, gl.pixel_maps.size[3]) },
    { GL_PIXEL_MAP_I_TO_B_SIZE, ONE(ST_INT, gl.pixel_maps.size[4]) },
    { GL_PIXEL_MAP_I_TO_A_SIZE, ONE(ST_INT, gl.pixel_maps.size[5]) },
    { GL_PIXEL_MAP_R_TO_R_SIZE, ONE(ST_INT, gl.pixel_maps.size[6]) },
    { GL_PIXEL_MAP_G_TO_G_SIZE, ONE(ST_INT, gl.pixel_maps.size[7]) },
    { GL_PIXEL_MAP_B_TO_B_SIZE, ONE(ST_INT, gl.pixel_maps.size[8]) },
    { GL_PIXEL_MAP_A_TO_A_SIZE, ONE(ST_INT, gl.pixel_maps.size[9]) },
    { GL_MAX_PIXEL_MAP_TABLE, CONST1(PGL_MAX_PIXEL_MAP) },
    /* Implementation limits, Mesa 22's values where PGL's machinery allows them */
    { GL_MAX_VIEWPORT_DIMS, CONST2(PGL_MAX_VIEWPORT, PGL_MAX_VIEWPORT) },
    { GL_MAX_MODELVIEW_STACK_DEPTH, CONST1(PGL_MAX_MODELVIEW_DEPTH) },
    { GL_MAX_PROJECTION_STACK_DEPTH, CONST1(PGL_MAX_PROJECTION_DEPTH) },
    { GL_MAX_TEXTURE_STACK_DEPTH, CONST1(PGL_MAX_TEXTURE_DEPTH) },
    { GL_MAX_TEXTURE_SIZE, CONST1(PGL_MAX_TEXTURE_SIZE) },
    { GL_MAX_CLIP_PLANES, CONST1(PGL_MAX_CLIP_PLANES) },
    { GL_MAX_LIGHTS, CONST1(PGL_MAX_LIGHTS) },
    { GL_SUBPIXEL_BITS, CONST1(PGL_SUBPIXEL_BITS) },
    { GL_POINT_SIZE_RANGE, CONSTF2(1.0f, 255.0f) },
    { GL_POINT_SIZE_GRANULARITY, CONSTF1(0.1f) },
    { GL_LINE_WIDTH_RANGE, CONSTF2(1.0f, 255.0f) },
    { GL_LINE_WIDTH_GRANULARITY, CONSTF1(0.1f) },
    /* The framebuffer */
    { GL_RED_BITS, CONST1(8) },
    { GL_GREEN_BITS, CONST1(8) },
    { GL_BLUE_BITS, CONST1(8) },
    { GL_ALPHA_BITS, FUNC(1, get_buffer_bits) },
    { GL_DEPTH_BITS, FUNC(1, get_buffer_bits) },
    { GL_STENCIL_BITS, FUNC(1, get_buffer_bits) },
    { GL_INDEX_BITS, CONST1(0) },
    /* The accumulation buffer (api/accum.c): 16 bits a channel when there is one, alpha
     * too in the formats without alpha, as Mesa 22 answers. */
    { GL_ACCUM_RED_BITS, ONE(ST_INT, accum_bits) },
    { GL_ACCUM_GREEN_BITS, ONE(ST_INT, accum_bits) },
    { GL_ACCUM_BLUE_BITS, ONE(ST_INT, accum_bits) },
    { GL_ACCUM_ALPHA_BITS, ONE(ST_INT, accum_bits) },
    { GL_ACCUM_CLEAR_VALUE, ARRAY4(ST_FLOAT, 1, gl.accum_clear) },
    { GL_AUX_BUFFERS, CONST1(0) },
    { GL_RGBA_MODE, CONST1(GL_TRUE) },
    { GL_INDEX_MODE, CONST1(GL_FALSE) },
    { GL_DOUBLEBUFFER, CONST1(GL_FALSE) },
    { GL_STEREO, CONST1(GL_FALSE) },
    /* GL_LIST_BIT and the display lists */
    { GL_LIST_BASE, ONE(ST_INT, gl.list.base) },
    /* GL_TEXTURE_BIT */
    { GL_TEXTURE_1D, ENABLE }, { GL_TEXTURE_2D, ENABLE },
    { GL_TEXTURE_GEN_S, ENABLE }, { GL_TEXTURE_GEN_T, ENABLE },
    { GL_TEXTURE_GEN_R, ENABLE }, { GL_TEXTURE_GEN_Q, ENABLE },
    { GL_TEXTURE_BINDING_1D, ONE(ST_ENUM, gl.texture.binding_1d) },
    { GL_TEXTURE_BINDING_2D, ONE(ST_ENUM, gl.texture.binding_2d) },
    { GL_LIST_INDEX, FUNC(1, get_list) },
    { GL_LIST_MODE, FUNC(1, get_list) },
    { GL_MAX_LIST_NESTING, CONST1(PGL_MAX_LIST_NESTING) },
    /* The attribute stacks */
    { GL_ATTRIB_STACK_DEPTH, ONE(ST_INT, attrib_depth) },
    { GL_MAX_ATTRIB_STACK_DEPTH, CONST1(PGL_MAX_ATTRIB_DEPTH) },
    { GL_CLIENT_ATTRIB_STACK_DEPTH, ONE(ST_INT, client_depth) },
    { GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, CONST1(PGL_MAX_CLIENT_ATTRIB_DEPTH) },
    /* Vertex arrays (client state; strides as the application gave them) */
    { GL_VERTEX_ARRAY, ONE(ST_INT, arrays.arrays[PGL_VATTR_VERTEX].enabled) },
    { GL_VERTEX_ARRAY_SIZE, ONE(ST_INT, arrays.arrays[PGL_VATTR_VERTEX].size) },
    { GL_VERTEX_ARRAY_TYPE, ONE(ST_ENUM, arrays.arrays[PGL_VATTR_VERTEX].type) },
    { GL_VERTEX_ARRAY_STRIDE, ONE(ST_INT, arrays.user_stride[PGL_VATTR_VERTEX]) },
    { GL_NORMAL_ARRAY, ONE(ST_INT, arrays.arrays[PGL_VATTR_NORMAL].enabled) },
    { GL_NORMAL_ARRAY_TYPE, ONE(ST_ENUM, arrays.arrays[PGL_VATTR_NORMAL].type) },
    { GL_NORMAL_ARRAY_STRIDE, ONE(ST_INT, arrays.user_stride[PGL_VATTR_NORMAL]) },
    { GL_COLOR_ARRAY, ONE(ST_INT, arrays.arrays[PGL_VATTR_COLOR].enabled) },
    { GL_COLOR_ARRAY_SIZE, ONE(ST_INT, arrays.arrays[PGL_VATTR_COLOR].size) },
    { GL_COLOR_ARRAY_TYPE, ONE(ST_ENUM, arrays.arrays[PGL_VATTR_COLOR].type) },
    { GL_COLOR_ARRAY_STRIDE, ONE(ST_INT, arrays.user_stride[PGL_VATTR_COLOR]) },
    { GL_TEXTURE_COORD_ARRAY, ONE(ST_INT, arrays.arrays[PGL_VATTR_TEXCOORD].enabled) },
    { GL_TEXTURE_COORD_ARRAY_SIZE, ONE(ST_INT, arrays.arrays[PGL_VATTR_TEXCOORD].size) },
    { GL_TEXTURE_COORD_ARRAY_TYPE, ONE(ST_ENUM, arrays.arrays[PGL_VATTR_TEXCOORD].type) },
    { GL_TEXTURE_COORD_ARRAY_STRIDE, ONE(ST_INT, arrays.user_stride[PGL_VATTR_TEXCOORD]) },
    { GL_EDGE_FLAG_ARRAY, ONE(ST_INT, arrays.arrays[PGL_VATTR_EDGE].enabled) },
    { GL_EDGE_FLAG_ARRAY_STRIDE, ONE(ST_INT, arrays.user_stride[PGL_VATTR_EDGE]) },
    { GL_INDEX_ARRAY, ONE(ST_INT, arrays.index_enabled) },
    /* Polygon offset and the stipples (api/rastops.c) */
    { GL_POLYGON_OFFSET_FACTOR, ONE(ST_FLOAT, gl.polygon.offset_factor) },
    { GL_POLYGON_OFFSET_UNITS, ONE(ST_FLOAT, gl.polygon.offset_units) },
    { GL_POLYGON_OFFSET_FILL, ENABLE }, { GL_POLYGON_OFFSET_LINE, ENABLE },
    { GL_POLYGON_OFFSET_POINT, ENABLE }, { GL_POLYGON_STIPPLE, ENABLE },
    { GL_LINE_STIPPLE, ENABLE },
    { GL_LINE_STIPPLE_PATTERN, ONE(ST_INT, gl.line.stipple_pattern) },
    { GL_LINE_STIPPLE_REPEAT, ONE(ST_INT, gl.line.stipple_factor) },
    /* Selection and feedback (select/select.h) */
    { GL_RENDER_MODE, ONE(ST_ENUM, select.mode) },
    { GL_NAME_STACK_DEPTH, ONE(ST_INT, select.name_depth) },
    { GL_MAX_NAME_STACK_DEPTH, CONST1(PGL_MAX_NAME_STACK_DEPTH) },
    { GL_SELECTION_BUFFER_SIZE, ONE(ST_INT, select.select_size) },
    { GL_FEEDBACK_BUFFER_SIZE, ONE(ST_INT, select.feedback_size) },
    { GL_FEEDBACK_BUFFER_TYPE, ONE(ST_ENUM, select.feedback_type) },
    /* Evaluators (api/eval_*.c): GL_EVAL_BIT, and the largest order glMap takes. */
    { GL_AUTO_NORMAL, ENABLE },
    { GL_MAP1_COLOR_4, ENABLE }, { GL_MAP1_INDEX, ENABLE }, { GL_MAP1_NORMAL, ENABLE },
    { GL_MAP1_TEXTURE_COORD_1, ENABLE }, { GL_MAP1_TEXTURE_COORD_2, ENABLE },
    { GL_MAP1_TEXTURE_COORD_3, ENABLE }, { GL_MAP1_TEXTURE_COORD_4, ENABLE },
    { GL_MAP1_VERTEX_3, ENABLE }, { GL_MAP1_VERTEX_4, ENABLE },
    { GL_MAP2_COLOR_4, ENABLE }, { GL_MAP2_INDEX, ENABLE }, { GL_MAP2_NORMAL, ENABLE },
    { GL_MAP2_TEXTURE_COORD_1, ENABLE }, { GL_MAP2_TEXTURE_COORD_2, ENABLE },
    { GL_MAP2_TEXTURE_COORD_3, ENABLE }, { GL_MAP2_TEXTURE_COORD_4, ENABLE },
    { GL_MAP2_VERTEX_3, ENABLE }, { GL_MAP2_VERTEX_4, ENABLE },
    { GL_MAP1_GRID_SEGMENTS, ONE(ST_INT, gl.eval.grid1_n) },
    { GL_MAP1_GRID_DOMAIN, TWO(ST_FLOAT, gl.eval.grid1_u[0], gl.eval.grid1_u[1]) },
    { GL_MAP2_GRID_SEGMENTS, TWO(ST_INT, gl.eval.grid2_n[0], gl.eval.grid2_n[1]) },
    { GL_MAP2_GRID_DOMAIN, ARRAY4(ST_FLOAT, 0, gl.eval.grid2_domain) },
    { GL_MAX_EVAL_ORDER, CONST1(PGL_MAX_EVAL_ORDER) },
    /* Antialiasing (raster/smooth.c, raster/smooth_area.c) */
    { GL_POINT_SMOOTH, ENABLE }, { GL_LINE_SMOOTH, ENABLE }, { GL_POLYGON_SMOOTH, ENABLE },
};

/* Reads pname's values into out. Returns 0 for a pname PGL does not know. */
static int lookup(pgl_context *ctx, GLenum pname, get_values *out)
{
    const get_entry *e = NULL;
    for (size_t i = 0; i < sizeof get_table / sizeof get_table[0]; i++)
        if (get_table[i].pname == pname) {
            e = &get_table[i];
            break;
        }
    if (!e)
        return 0;
    out->count = e->count;
    out->kind = KIND_INT;
    const char *base = (const char *)ctx;
    switch (e->store) {
    case ST_FLOAT:
        out->kind = e->norm ? KIND_NORM : KIND_FLOAT;
        for (int i = 0; i < e->count; i++)
            out->v[i] = *(const float *)(base + e->offset[i]);
        break;
    case ST_DOUBLE:
        out->kind = e->norm ? KIND_NORM : KIND_FLOAT;
        for (int i = 0; i < e->count; i++)
            out->v[i] = *(const double *)(base + e->offset[i]);
        break;
    case ST_INT:
        for (int i = 0; i < e->count; i++)
            out->v[i] = *(const GLint *)(base + e->offset[i]);
        break;
    case ST_ENUM:
        for (int i = 0; i < e->count; i++)
            out->v[i] = *(const GLenum *)(base + e->offset[i]);
        break;
    case ST_BOOL:
        for (int i = 0; i < e->count; i++)
            out->v[i] = *(const GLboolean *)(base + e->offset[i]) ? GL_TRUE : GL_FALSE;
        break;
    case ST_CONSTF:
        out->kind = KIND_FLOAT;
        /* fall through */
    case ST_CONST:
        for (int i = 0; i < e->count; i++)
            out->v[i] = e->constant[i];
        break;
    case ST_ENABLE: {
        GLboolean enabled = GL_FALSE;
        pgl_enable_get(ctx, pname, &enabled);
        out->v[0] = enabled;
        break;
    }
    default:
        e->compute(ctx, pname, out);
        break;
    }
    return 1;
}

/* The common prologue of the four getters: the values, or 0 after recording the error. */
static int query(pgl_context *ctx, GLenum pname, void *params, get_values *out)
{
    PGL_OUTSIDE_BEGIN_END_OR(ctx, 0);
    if (!lookup(ctx, pname, out)) {
        pgl_error_why(ctx, GL_INVALID_ENUM,
                      "pname is not a state variable PGL implements (6.1; table in README)");
        return 0;
    }
    return params != NULL;
}

PGL_API void glGetBooleanv(GLenum pname, GLboolean *params)
{
    PGL_GET_CONTEXT(ctx);
    get_values values;
    if (!query(ctx, pname, params, &values))
        return;
    for (int i = 0; i < values.count; i++)
        params[i] = values.v[i] != 0.0 ? GL_TRUE : GL_FALSE;
}

PGL_API void glGetIntegerv(GLenum pname, GLint *params)
{
    PGL_GET_CONTEXT(ctx);
    get_values values;
    if (!query(ctx, pname, params, &values))
        return;
    for (int i = 0; i < values.count; i++) {
        double d = values.v[i];
        switch (values.kind) {
        case KIND_NORM: params[i] = pgl_norm_to_int(d); break;
        case KIND_FLOAT: params[i] = pgl_round_to_int(d); break;
        /* Enums above INT_MAX do not exist in GL 1.1; the cast keeps the bits anyway. */
        default: params[i] = d > 2147483647.0 ? (GLint)(GLuint)d : (GLint)d; break;
        }
    }
}

PGL_API void glGetFloatv(GLenum pname, GLfloat *params)
{
    PGL_GET_CONTEXT(ctx);
    get_values values;
    if (!query(ctx, pname, params, &values))
        return;
    for (int i = 0; i < values.count; i++)
        params[i] = (GLfloat)values.v[i];
}

PGL_API void glGetDoublev(GLenum pname, GLdouble *params)
{
    PGL_GET_CONTEXT(ctx);
    get_values values;
    if (!query(ctx, pname, params, &values))
        return;
    for (int i = 0; i < values.count; i++)
        params[i] = values.v[i];
}

PGL_API GLenum glGetError(void)
{
    PGL_GET_CONTEXT_OR(ctx, GL_NO_ERROR);
    /* GL 1.1 section 2.6.3: an error between glBegin and glEnd, answered with 0; the
     * error it records is read after glEnd. */
    PGL_OUTSIDE_BEGIN_END_OR(ctx, GL_NO_ERROR);
    GLenum error = ctx->error;
    ctx->error = GL_NO_ERROR;
    return error;
}

PGL_API const GLubyte *glGetString(GLenum name)
{
    PGL_GET_CONTEXT_OR(ctx, NULL);
    PGL_OUTSIDE_BEGIN_END_OR(ctx, NULL);
    switch (name) {
    case GL_VENDOR: return (const GLubyte *)"PGL";
    case GL_RENDERER: return (const GLubyte *)"PGL software span renderer";
    case GL_VERSION: return (const GLubyte *)"1.1 PGL 0.1.0";
    case GL_EXTENSIONS: return (const GLubyte *)"GL_EXT_rescale_normal";
    default:
        pgl_error_why(ctx, GL_INVALID_ENUM,
                      "name is not GL_VENDOR, GL_RENDERER, GL_VERSION or GL_EXTENSIONS (6.1.11)");
        return NULL;
    }
}

/* The hint glHint's target names, or NULL for a target it rejects. */
static GLenum *hint_of(pgl_hint_state *h, GLenum target)
{
    switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: return &h->perspective_correction;
    case GL_POINT_SMOOTH_HINT: return &h->point_smooth;
    case GL_LINE_SMOOTH_HINT: return &h->line_smooth;
    case GL_POLYGON_SMOOTH_HINT: return &h->polygon_smooth;
    case GL_FOG_HINT: return &h->fog;
    default: return NULL;
    }
}

/* glHint: target, mode. */
GLenum pgl_check_hint(const pgl_list_arg *a, const char **why)
{
    pgl_hint_state any;
    if (!hint_of(&any, a[0].u))
        return pgl_reject(why, GL_INVALID_ENUM, "target is not a hint target (5.6)");
    switch (a[1].u) {
    case GL_FASTEST: case GL_NICEST: case GL_DONT_CARE: return GL_NO_ERROR;
    default:
        return pgl_reject(why, GL_INVALID_ENUM,
                          "mode is not GL_FASTEST, GL_NICEST or GL_DONT_CARE (5.6)");
    }
}

void pgl_apply_hint(pgl_context *ctx, const pgl_list_arg *a)
{
    GLenum *hint = hint_of(&ctx->gl.hint, a[0].u);
    if (*hint == a[1].u)
        return;
    *hint = a[1].u;
    /* Primitives carry the perspective hint; the others change no pixel in PGL. */
    if (a[0].u == GL_PERSPECTIVE_CORRECTION_HINT)
        pgl_draw_state_changed(ctx);
}

PGL_API void glHint(GLenum target, GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_HINT, PGL_LU(target), PGL_LU(mode));
}
