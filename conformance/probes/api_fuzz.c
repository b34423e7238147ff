/* Probe: a seeded random API fuzzer whose error sequence must be Mesa's (issue 20).
 *
 * Thousands of GL calls a seed, drawn at random from the implemented entry points with
 * arguments that are mostly plausible and often hostile: valid and invalid enums, zero,
 * negative and huge sizes, masks with stray bits, calls between glBegin and glEnd and
 * inside display lists being compiled, frame ends in the middle. After each call the
 * probe prints the call's number, name and the error glGetError answers; built against
 * Mesa and against PGL (probe.c), the two texts must be the same, so a new difference in
 * any error rule fails the test at the first call that differs. Values read back are not
 * printed (implementation limits differ), but every glGet* is called, so a crash or a
 * sanitizer report there fails too.
 *
 * Replayable: `probe_api_fuzz_cand SEED CALLS` runs one seed (the test runs SEEDS seeds
 * of CALLS calls each). Arguments stay inside what a program can own: pointers are to
 * buffers big enough for every size the generator draws, because an out-of-bounds read
 * is a crash on Mesa too and tells nothing about the error rules.
 *
 * Left out on purpose, each a documented difference (docs/differences.md) that would
 * otherwise end every run at its first occurrence: NaN arguments (see that file),
 * negative glDrawArrays first, NULL pointers, and the commands GL 1.1 forbids between
 * glBegin and glEnd compiled into a list between the list's own glBegin and glEnd. */
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "probe.h"

enum { SEEDS = 4, CALLS = 4000, SIDE = 16 };

/* splitmix64: one seed, one sequence, the same on both sides. */
static uint64_t rng_state;
static uint64_t next_u64(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static unsigned pick(unsigned n)
{
    return (unsigned)(next_u64() % n);
}
#define PICK(array) (array)[pick(sizeof(array) / sizeof((array)[0]))]

/* Every token the generator passes, valid for some call and not for most. */
static const GLenum any_enum[] = {
    0, BAD_ENUM, GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
    GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_NEVER,
    GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS, GL_ZERO,
    GL_ONE, GL_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_COLOR,
    GL_SRC_ALPHA_SATURATE, GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT, GL_NONE,
    GL_CW, GL_CCW, GL_POINT, GL_LINE, GL_FILL, GL_FLAT, GL_SMOOTH, GL_MODELVIEW,
    GL_PROJECTION, GL_TEXTURE, GL_LIGHT0, GL_LIGHT7, GL_LIGHT0 + 8, GL_AMBIENT, GL_DIFFUSE,
    GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF,
    GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_EMISSION, GL_SHININESS,
    GL_AMBIENT_AND_DIFFUSE, GL_COLOR_INDEXES, GL_LIGHT_MODEL_AMBIENT,
    GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE, GL_FOG_MODE, GL_FOG_DENSITY,
    GL_FOG_START, GL_FOG_END, GL_FOG_COLOR, GL_FOG_INDEX, GL_EXP, GL_EXP2, GL_LINEAR,
    GL_DEPTH_TEST, GL_CULL_FACE, GL_LIGHTING, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_FOG,
    GL_BLEND, GL_ALPHA_TEST, GL_STENCIL_TEST, GL_SCISSOR_TEST, GL_TEXTURE_1D, GL_TEXTURE_2D,
    GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_Q, GL_CLIP_PLANE0, GL_CLIP_PLANE5, GL_CLIP_PLANE0 + 8,
    GL_LINE_STIPPLE, GL_POLYGON_STIPPLE, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
    GL_COLOR_LOGIC_OP, GL_DITHER, GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY,
    GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY, GL_BYTE, GL_UNSIGNED_BYTE,
    GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE, GL_2_BYTES,
    GL_BITMAP, GL_RGBA, GL_RGB, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RED,
    GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_DEPTH_COMPONENT, GL_INTENSITY, GL_RGB5_A1,
    GL_LUMINANCE8, GL_KEEP, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_CLEAR, GL_AND,
    GL_XOR, GL_COPY, GL_SET, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER,
    GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_PRIORITY,
    GL_NEAREST, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_REPEAT, GL_CLAMP,
    GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_TEXTURE_ENV_COLOR, GL_MODULATE, GL_DECAL,
    GL_S, GL_T, GL_R, GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE,
    GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_PROXY_TEXTURE_2D, GL_COMPILE,
    GL_COMPILE_AND_EXECUTE, GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT, GL_PACK_ROW_LENGTH,
    GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_UNPACK_LSB_FIRST,
    GL_PACK_SWAP_BYTES, GL_V2F, GL_C4UB_V3F, GL_T2F_C4F_N3F_V3F, GL_N3F_V3F,
    GL_PERSPECTIVE_CORRECTION_HINT, GL_FOG_HINT, GL_FASTEST, GL_NICEST, GL_DONT_CARE,
    GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS, GL_MAX_LIGHTS, GL_VIEWPORT,
    GL_MODELVIEW_MATRIX, GL_CURRENT_COLOR, GL_DEPTH_RANGE, GL_MATRIX_MODE,
    GL_MODELVIEW_STACK_DEPTH, GL_LIST_INDEX, GL_LIST_MODE, GL_STENCIL_BITS,
    GL_COLOR_CLEAR_VALUE, GL_TEXTURE_BINDING_2D, GL_POLYGON_MODE, GL_LINE_STIPPLE_PATTERN,
    GL_VERTEX_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER, GL_FEEDBACK_BUFFER_POINTER,
    GL_TEXTURE_WIDTH, GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_BORDER, GL_TEXTURE_RED_SIZE,
    GL_COEFF, GL_ORDER, GL_DRAW_BUFFER, GL_READ_BUFFER, GL_AUX0,
};
static const GLint any_int[] = {-1, 0, 1, 2, 3, 4, 5, 8, 16, 64, 255, 256, 1000,
                                INT_MAX, INT_MIN};
static const GLint small_int[] = {-1, 0, 1, 2, 3, 4, 8, 16};
static const GLsizei size_2n[] = {-1, 0, 1, 2, 3, 4, 8};
/* Texture image sizes: 2^n + 2 border or hostile, since Mesa 22 takes any size where
 * GL 1.1 wants 2^n + 2 border, and so differs from PGL in which error comes first when
 * there are two (docs/differences.md). */
static GLsizei tex_size(GLint border)
{
    static const GLsizei s[] = {-1, 0, 1, 2, 4, 8};
    const GLsizei n = s[next_u64() % 6];
    return n > 0 ? n + 2 * border : n;
}
static const GLfloat any_float[] = {0.0f, 1.0f, -1.0f, 0.5f, 2.0f, 45.0f, 90.0f, 128.0f,
                                    129.0f, 180.0f, -100.0f, 1e30f, -1e30f, 1e-30f};
static const GLbitfield any_mask[] = {
    0, GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT,
    GL_ACCUM_BUFFER_BIT, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, 0x1, 0x80000000u,
    GL_ALL_ATTRIB_BITS, GL_CURRENT_BIT | GL_ENABLE_BIT, GL_LIGHTING_BIT | GL_TEXTURE_BIT,
    GL_POLYGON_BIT | GL_LINE_BIT | GL_POINT_BIT, GL_CLIENT_PIXEL_STORE_BIT,
    GL_CLIENT_VERTEX_ARRAY_BIT, GL_CLIENT_ALL_ATTRIB_BITS,
};

static GLenum e(void)
{
    return PICK(any_enum);
}
static GLint i(void)
{
    return PICK(any_int);
}
static GLint si(void)
{
    return PICK(small_int);
}
static GLfloat f(void)
{
    return PICK(any_float);
}
static GLbitfield mask(void)
{
    return PICK(any_mask);
}
/* Small non-negative array indices and counts, inside the buffers below. */
static GLint idx(void)
{
    return (GLint)pick(6);
}
static GLsizei count(void)
{
    static const GLsizei c[] = {-1, 0, 1, 2, 3, 4, 6, 8};
    return PICK(c);
}

/* Buffers every pointer argument points into; big enough for every size drawn above:
 * at most 16 elements of 4 doubles with a stride of 255 bytes, or a 18 x 18 image of
 * 4 floats with row lengths and skips of 16. */
static double client[16384];
/* Indices small whatever type reads them: each a small GLuint, so that its bytes and
 * shorts are small too (an index past the arrays is a crash on Mesa as on PGL). */
static GLuint indices[64];

/* Pointers the client arrays keep: the same buffers, so a draw reads only them. */
static const GLvoid *array_at(void)
{
    return (const GLubyte *)client + 64 * pick(4);
}

static GLsizei stride(void)
{
    static const GLsizei s[] = {0, 0, 4, 12, 32, 255, -1};
    return PICK(s);
}

/* The calls, each a name and what it does with drawn arguments. */
typedef struct call {
    const char *name;
    void (*run)(void);
    unsigned weight;
} call;

/* The commands GL 1.1 allows between glBegin and glEnd (section 2.6.3). */
static int allowed_inside(void (*run)(void));

static int in_list_begin; /* compiling, between the list's own glBegin and glEnd */
static int compiling;     /* the name of the list being compiled, or 0 */
static int calls_compiled; /* glCallList calls compiled into it */
static GLenum list_mode;   /* its mode */


#define RUN(fn) static void run_##fn(void)
RUN(enable) { glEnable(e()); }
RUN(disable) { glDisable(e()); }
RUN(is_enabled) { (void)glIsEnabled(e()); }
RUN(matrix_mode) { glMatrixMode(e()); }
RUN(push_matrix) { glPushMatrix(); }
RUN(pop_matrix) { glPopMatrix(); }
RUN(load_identity) { glLoadIdentity(); }
RUN(translate) { glTranslatef(f(), f(), f()); }
RUN(rotate) { glRotatef(f(), f(), f(), f()); }
RUN(scale) { glScalef(f(), f(), f()); }
RUN(frustum) { glFrustum(f(), f(), f(), f(), f(), f()); }
RUN(ortho) { glOrtho(f(), f(), f(), f(), f(), f()); }
RUN(load_matrix) { glLoadMatrixd(client); }
RUN(mult_matrix) { glMultMatrixf((const GLfloat *)client); }
RUN(viewport) { glViewport(si(), si(), i(), i()); }
RUN(scissor) { glScissor(si(), si(), i(), i()); }
RUN(depth_range) { glDepthRange(f(), f()); }
RUN(depth_func) { glDepthFunc(e()); }
RUN(depth_mask) { glDepthMask((GLboolean)pick(2)); }
RUN(clear_color) { glClearColor(f(), f(), f(), f()); }
RUN(clear_depth) { glClearDepth(f()); }
RUN(clear_stencil) { glClearStencil(i()); }
RUN(clear) { glClear(mask()); }
RUN(color) { glColor4f(f(), f(), f(), f()); }
RUN(color_ub) { glColor3ub((GLubyte)i(), (GLubyte)i(), (GLubyte)i()); }
RUN(normal) { glNormal3f(f(), f(), f()); }
RUN(tex_coord) { glTexCoord2f(f(), f()); }
RUN(edge_flag) { glEdgeFlag((GLboolean)pick(2)); }
RUN(vertex) { glVertex3f((GLfloat)si(), (GLfloat)si(), 0.5f); }
RUN(vertex2) { glVertex2i(si(), si()); }
RUN(rect) { glRectf(f(), f(), f(), f()); }
RUN(begin)
{
    static const GLenum modes[] = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_TRIANGLES,
                                   GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON,
                                   BAD_ENUM};
    GLenum mode = pick(4) ? PICK(modes) : e();
    /* No glBegin in a list compiled with GL_COMPILE_AND_EXECUTE: between it and glEnd
     * Mesa 22 answers glGetError at once and keeps its own idea of what is inside,
     * where GL 1.1 (section 2.6.3), Mesa's own immediate mode and PGL answer 0 and
     * keep the error for after glEnd (docs/differences.md). */
    if (compiling && list_mode == GL_COMPILE_AND_EXECUTE)
        return;
    glBegin(mode);
    if (compiling && list_mode == GL_COMPILE)
        in_list_begin = 1;
}
RUN(end)
{
    glEnd();
    in_list_begin = 0;
}
RUN(shade_model) { glShadeModel(e()); }
RUN(front_face) { glFrontFace(e()); }
RUN(cull_face) { glCullFace(e()); }
RUN(polygon_mode) { glPolygonMode(e(), e()); }
RUN(point_size) { glPointSize(f()); }
RUN(line_width) { glLineWidth(f()); }
RUN(line_stipple) { glLineStipple(i(), (GLushort)i()); }
RUN(polygon_stipple) { glPolygonStipple((const GLubyte *)client); }
RUN(polygon_offset) { glPolygonOffset(f(), f()); }
RUN(light) { glLightf(e(), e(), f()); }
RUN(lightv) { glLightfv(e(), e(), (const GLfloat *)client); }
RUN(light_i) { glLighti(e(), e(), i()); }
RUN(material) { glMaterialf(e(), e(), f()); }
RUN(materialv) { glMaterialfv(e(), e(), (const GLfloat *)client); }
RUN(light_model) { glLightModelf(e(), f()); }
/* Mesa 22 crashes compiling an invalid name into a list. */
RUN(light_modelv)
{
    static const GLenum names[] = {GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER,
                                   GL_LIGHT_MODEL_TWO_SIDE};
    glLightModeliv(compiling ? PICK(names) : e(), (const GLint *)client);
}
RUN(color_material) { glColorMaterial(e(), e()); }
RUN(fog) { glFogf(e(), f()); }
RUN(fog_i) { glFogi(e(), (GLint)e()); }
RUN(fogv) { glFogfv(e(), (const GLfloat *)client); }
RUN(hint) { glHint(e(), e()); }
RUN(blend_func) { glBlendFunc(e(), e()); }
RUN(alpha_func) { glAlphaFunc(e(), f()); }
RUN(logic_op) { glLogicOp(e()); }
RUN(stencil_func) { glStencilFunc(e(), i(), (GLuint)i()); }
RUN(stencil_op) { glStencilOp(e(), e(), e()); }
RUN(stencil_mask) { glStencilMask((GLuint)i()); }
RUN(color_mask) { glColorMask((GLboolean)pick(2), (GLboolean)pick(2), 1, (GLboolean)pick(2)); }
RUN(index_mask) { glIndexMask((GLuint)i()); }
RUN(clear_index) { glClearIndex(f()); }
RUN(indexf) { glIndexf(f()); }
RUN(draw_buffer) { glDrawBuffer(e()); }
RUN(read_buffer) { glReadBuffer(e()); }
RUN(clip_plane) { glClipPlane(e(), client); }
RUN(push_attrib) { glPushAttrib(mask()); }
RUN(pop_attrib) { glPopAttrib(); }
RUN(push_client_attrib) { glPushClientAttrib(mask()); }
RUN(pop_client_attrib) { glPopClientAttrib(); }
RUN(enable_client) { glEnableClientState(e()); }
RUN(disable_client) { glDisableClientState(e()); }
RUN(vertex_pointer) { glVertexPointer((GLint)pick(6), e(), stride(), array_at()); }
RUN(color_pointer) { glColorPointer((GLint)pick(6), e(), stride(), array_at()); }
RUN(normal_pointer) { glNormalPointer(e(), stride(), array_at()); }
RUN(tex_coord_pointer) { glTexCoordPointer((GLint)pick(6), e(), stride(), array_at()); }
RUN(edge_flag_pointer) { glEdgeFlagPointer(stride(), array_at()); }
RUN(interleaved) { glInterleavedArrays(e(), stride(), array_at()); }
RUN(draw_arrays)
{
    if (!in_list_begin)
        glDrawArrays(pick(4) ? (GLenum)pick(10) : e(), idx(), count());
}
RUN(draw_elements)
{
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT};
    if (!in_list_begin) /* and no other type: a documented difference in lists */
        glDrawElements(pick(4) ? (GLenum)pick(10) : e(), count(), PICK(types), indices);
}
RUN(array_element) { glArrayElement(idx()); }
RUN(gen_lists) { (void)glGenLists(si()); }
/* Which list is being compiled is learnt from the calls' errors (run_seed): a glGet
 * would itself be an error between glBegin and glEnd. */
static GLuint list_named;
static GLenum list_mode_named;
RUN(new_list)
{
    list_named = (GLuint)pick(5);
    /* GL_COMPILE_AND_EXECUTE is drawn, but stands for GL_COMPILE: Mesa 22's
     * compile-and-execute keeps its own idea of what is between glBegin and glEnd and
     * when glGetError answers (docs/differences.md; probe.lists_* hold PGL's answers
     * there against Mesa's for the sequences that do not meet it). */
    list_mode_named = pick(5) ? (pick(2) ? GL_COMPILE : GL_COMPILE) : e();
    glNewList(list_named, list_mode_named);
}
RUN(end_list) { glEndList(); }
/* A list compiled to call only lists of higher names, twice at most: a list that calls
 * itself, or two lists that call each other, twice each, nests 64 deep both ways and
 * makes 2^64 calls, which hangs Mesa (PGL ends it with GL_OUT_OF_MEMORY at
 * PGL_STREAM_BYTES: robust.list_runaway). */
/* Never list 0: GL 1.1 says calling a list that is not defined has no effect, as PGL
 * does, where Mesa 22 gives GL_INVALID_VALUE for 0 (docs/differences.md). */
RUN(call_list)
{
    GLuint n = 1 + (GLuint)pick(4);
    if (!compiling)
        glCallList(n);
    else if (n > (GLuint)compiling && calls_compiled++ < 2)
        glCallList(n);
}
RUN(call_lists)
{
    if (compiling)
        return;
    static const GLenum types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT,
                                   GL_2_BYTES, GL_3_BYTES, GL_4_BYTES, BAD_ENUM};
    glCallLists(count(), PICK(types), indices);
}
RUN(delete_lists) { glDeleteLists((GLuint)pick(5), si()); }
RUN(is_list) { (void)glIsList((GLuint)pick(5)); }
RUN(list_base) { glListBase((GLuint)pick(2)); }
RUN(tex_parameter) { glTexParameteri(e(), e(), (GLint)e()); }
RUN(tex_parameterf) { glTexParameterf(e(), e(), f()); }
RUN(tex_parameterv) { glTexParameterfv(e(), e(), (const GLfloat *)client); }
RUN(tex_env) { glTexEnvi(e(), e(), (GLint)e()); }
RUN(tex_envv) { glTexEnvfv(e(), e(), (const GLfloat *)client); }
RUN(tex_gen) { glTexGeni(e(), e(), (GLint)e()); }
RUN(tex_genv) { glTexGendv(e(), e(), client); }
RUN(tex_image2d)
{
    GLenum target = pick(4) ? GL_TEXTURE_2D : e();
    GLint level = si(), internal = pick(3) ? (GLint)pick(5) : (GLint)e();
    GLint border = (GLint)pick(2);
    GLsizei w = tex_size(border), h = tex_size(border);
    glTexImage2D(target, level, internal, w, h, border, e(), e(), client);
}
RUN(tex_image1d)
{
    GLenum target = pick(4) ? GL_TEXTURE_1D : e();
    GLint level = si(), internal = (GLint)e(), border = (GLint)pick(2);
    glTexImage1D(target, level, internal, tex_size(border), border, e(), e(), client);
}
RUN(tex_sub_image2d)
{
    glTexSubImage2D(GL_TEXTURE_2D, si(), si(), si(), PICK(size_2n), PICK(size_2n), e(), e(),
                    client);
}
RUN(bind_texture) { glBindTexture(pick(3) ? GL_TEXTURE_2D : e(), (GLuint)pick(4)); }
RUN(gen_textures)
{
    GLuint names[8];
    GLsizei n = count();
    glGenTextures(n, names);
}
RUN(delete_textures)
{
    static const GLuint names[8] = {1, 2, 3, 0, 7, 1, 2, 3};
    glDeleteTextures(count(), names);
}
/* n >= 0: with a negative n Mesa 22 gives no error, PGL GL_INVALID_VALUE as section
 * 3.8.8 says (docs/differences.md). */
RUN(prioritize)
{
    static const GLuint names[8] = {1, 2, 3, 0, 7, 1, 2, 3};
    glPrioritizeTextures((GLsizei)pick(8), names, (const GLclampf *)client);
}
RUN(is_texture) { (void)glIsTexture((GLuint)pick(4)); }
RUN(pixel_store) { glPixelStorei(e(), si()); }
RUN(read_pixels)
{
    if (!compiling && !in_list_begin)
        glReadPixels(si(), si(), PICK(size_2n), PICK(size_2n), e(), e(), client);
}
RUN(get_integer) { glGetIntegerv(e(), (GLint *)client); }
RUN(get_float) { glGetFloatv(e(), (GLfloat *)client); }
RUN(get_double) { glGetDoublev(e(), client); }
RUN(get_boolean) { glGetBooleanv(e(), (GLboolean *)client); }
RUN(get_light) { glGetLightfv(e(), e(), (GLfloat *)client); }
/* Mesa 22 crashes on a face that is not GL_FRONT or GL_BACK. */
RUN(get_material) { glGetMaterialiv(pick(2) ? GL_FRONT : GL_BACK, e(), (GLint *)client); }
RUN(get_tex_parameter) { glGetTexParameteriv(e(), e(), (GLint *)client); }
RUN(get_tex_level) { glGetTexLevelParameteriv(e(), si(), e(), (GLint *)client); }
RUN(get_tex_env) { glGetTexEnvfv(e(), e(), (GLfloat *)client); }
RUN(get_tex_gen) { glGetTexGendv(e(), e(), client); }
RUN(get_clip_plane) { glGetClipPlane(e(), client); }
RUN(get_pointer)
{
    GLvoid *p;
    glGetPointerv(e(), &p);
}
RUN(get_string) { (void)glGetString(e()); }
RUN(get_polygon_stipple) { glGetPolygonStipple((GLubyte *)client); }
RUN(finish)
{
    if (!compiling)
        glFinish();
}
RUN(flush)
{
    if (!compiling)
        glFlush();
}

#define CALL(fn, weight) {#fn, run_##fn, weight}
static const call calls[] = {
    CALL(enable, 6), CALL(disable, 4), CALL(is_enabled, 2), CALL(matrix_mode, 3),
    CALL(push_matrix, 2), CALL(pop_matrix, 2), CALL(load_identity, 2), CALL(translate, 1),
    CALL(rotate, 1), CALL(scale, 1), CALL(frustum, 1), CALL(ortho, 1), CALL(load_matrix, 1),
    CALL(mult_matrix, 1), CALL(viewport, 1), CALL(scissor, 1), CALL(depth_range, 1),
    CALL(depth_func, 1), CALL(depth_mask, 1), CALL(clear_color, 1), CALL(clear_depth, 1),
    CALL(clear_stencil, 1), CALL(clear, 2), CALL(color, 4), CALL(color_ub, 1),
    CALL(normal, 2), CALL(tex_coord, 2), CALL(edge_flag, 1), CALL(vertex, 8),
    CALL(vertex2, 2), CALL(rect, 1), CALL(begin, 8), CALL(end, 8), CALL(shade_model, 1),
    CALL(front_face, 1), CALL(cull_face, 1), CALL(polygon_mode, 1), CALL(point_size, 1),
    CALL(line_width, 1), CALL(line_stipple, 1), CALL(polygon_stipple, 1),
    CALL(polygon_offset, 1), CALL(light, 2), CALL(lightv, 2), CALL(light_i, 1),
    CALL(material, 2), CALL(materialv, 2), CALL(light_model, 1), CALL(light_modelv, 1),
    CALL(color_material, 1), CALL(fog, 1), CALL(fog_i, 1), CALL(fogv, 1), CALL(hint, 1),
    CALL(blend_func, 1), CALL(alpha_func, 1), CALL(logic_op, 1), CALL(stencil_func, 1),
    CALL(stencil_op, 1), CALL(stencil_mask, 1), CALL(color_mask, 1), CALL(index_mask, 1),
    CALL(clear_index, 1), CALL(indexf, 1), CALL(draw_buffer, 1), CALL(read_buffer, 1),
    CALL(clip_plane, 1), CALL(push_attrib, 2), CALL(pop_attrib, 2),
    CALL(push_client_attrib, 1), CALL(pop_client_attrib, 1), CALL(enable_client, 2),
    CALL(disable_client, 1), CALL(vertex_pointer, 2), CALL(color_pointer, 1),
    CALL(normal_pointer, 1), CALL(tex_coord_pointer, 1), CALL(edge_flag_pointer, 1),
    CALL(interleaved, 1), CALL(draw_arrays, 3), CALL(draw_elements, 2),
    CALL(array_element, 2), CALL(gen_lists, 1), CALL(new_list, 2), CALL(end_list, 2),
    CALL(call_list, 2), CALL(call_lists, 1), CALL(delete_lists, 1), CALL(is_list, 1),
    CALL(list_base, 1), CALL(tex_parameter, 2), CALL(tex_parameterf, 1),
    CALL(tex_parameterv, 1), CALL(tex_env, 1), CALL(tex_envv, 1), CALL(tex_gen, 1),
    CALL(tex_genv, 1), CALL(tex_image2d, 2), CALL(tex_image1d, 1),
    CALL(tex_sub_image2d, 1), CALL(bind_texture, 2), CALL(gen_textures, 1),
    CALL(delete_textures, 1), CALL(prioritize, 1), CALL(is_texture, 1),
    CALL(pixel_store, 2), CALL(read_pixels, 1), CALL(get_integer, 2), CALL(get_float, 1),
    CALL(get_double, 1), CALL(get_boolean, 1), CALL(get_light, 1), CALL(get_material, 1),
    CALL(get_tex_parameter, 1), CALL(get_tex_level, 1), CALL(get_tex_env, 1),
    CALL(get_tex_gen, 1), CALL(get_clip_plane, 1), CALL(get_pointer, 1),
    CALL(get_string, 1), CALL(get_polygon_stipple, 1), CALL(finish, 1), CALL(flush, 1),
};
enum { NCALLS = sizeof calls / sizeof calls[0] };

static int allowed_inside(void (*run)(void))
{
    static void (*const inside[])(void) = {
        run_color, run_color_ub, run_normal, run_tex_coord, run_edge_flag, run_vertex,
        run_vertex2, run_end, run_material, run_materialv, run_indexf, run_array_element,
        run_call_list, run_call_lists,
    };
    for (size_t k = 0; k < sizeof inside / sizeof inside[0]; k++)
        if (inside[k] == run)
            return 1;
    return 0;
}

/* Between the glBegin and glEnd of a list being compiled with GL_COMPILE, only what GL
 * allows there: Mesa 22 refuses the other commands at once with GL_INVALID_OPERATION,
 * where GL 1.1 compiles them and the error comes when the list runs, as PGL does
 * (docs/differences.md). */
static const call *draw_call(unsigned total)
{
    for (;;) {
        unsigned w = pick(total);
        const call *c = &calls[0];
        for (unsigned k = 0; k < NCALLS; k++) {
            if (w < calls[k].weight) {
                c = &calls[k];
                break;
            }
            w -= calls[k].weight;
        }
        if (!in_list_begin || allowed_inside(c->run))
            return c;
    }
}

static void run_seed(uint64_t seed, long n, int announce)
{
    rng_state = seed;
    compiling = in_list_begin = 0;
    unsigned total = 0;
    for (unsigned k = 0; k < NCALLS; k++)
        total += calls[k].weight;
    for (size_t k = 0; k < sizeof client / sizeof client[0]; k++)
        client[k] = (double)(k % 7) * 0.25;
    for (size_t k = 0; k < sizeof indices / sizeof indices[0]; k++)
        indices[k] = (GLuint)(1 + k % 3);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 8, 0, NULL);
    static GLubyte buffer[SIDE * SIDE * 4];
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, SIDE, SIDE)) {
        printf("no context\n");
        exit(1);
    }
    /* Every array points into the client buffer from the start: Mesa 22 crashes drawing
     * from an enabled array whose pointer is NULL (docs/differences.md). */
    glVertexPointer(4, GL_FLOAT, 0, client);
    glNormalPointer(GL_FLOAT, 0, client);
    glColorPointer(4, GL_FLOAT, 0, client);
    glIndexPointer(GL_FLOAT, 0, client);
    glTexCoordPointer(4, GL_FLOAT, 0, client);
    glEdgeFlagPointer(0, client);
    for (long k = 0; k < n; k++) {
        const call *c = draw_call(total);
        if (announce) /* the call that crashes or hangs is named before it runs */
            fprintf(stderr, "%llu.%ld %s...\n", (unsigned long long)seed, k, c->name);
        c->run();
        const GLenum error = glGetError();
        if (c->run == run_new_list && error == GL_NO_ERROR) {
            compiling = (int)list_named;
            list_mode = list_mode_named;
            in_list_begin = 0;
            calls_compiled = 0;
        } else if (c->run == run_end_list && error == GL_NO_ERROR) {
            compiling = in_list_begin = 0;
        }
        printf("%llu.%ld %s %s\n", (unsigned long long)seed, k, c->name,
               probe_error_name(error));
    }
    if (compiling)
        glEndList();
    glEnd();
    glGetError();
    glFinish();
    OSMesaDestroyContext(ctx);
}

int main(int argc, char **argv)
{
    /* Line by line: when Mesa crashes (it does, on calls GL lets a program make), the
     * lines before the crash are compared (run_fuzz.cmake). */
    setvbuf(stdout, NULL, _IOLBF, 0);
    if (argc > 2) {
        run_seed(strtoull(argv[1], NULL, 10), strtol(argv[2], NULL, 10), 1);
        return 0;
    }
    for (uint64_t seed = 1; seed <= SEEDS; seed++)
        run_seed(seed, CALLS, 0);
    return 0;
}
