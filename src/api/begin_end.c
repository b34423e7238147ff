/* glBegin/glEnd and the current vertex attributes (GL 1.1 sections 2.6 and 2.7).
 *
 * glVertex appends a vertex carrying the current colour, normal, texture coordinates and
 * edge flag to the primitive being specified; glEnd records the whole primitive in the
 * command stream. Converting the many typed variants happens here, at the API edge:
 * integer colours and normals map to floats by GL 1.1 table 2.6. */
#include <GL/gl.h>

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "api/lighting.h"
#include "api/state_ops.h"
#include "context/context.h"
#include "math/convert.h"
#include "pgl_visibility.h"
#include "record/record.h"

GLenum pgl_check_begin(const pgl_list_arg *a, const char **why)
{
    /* GL_POINTS (0) through GL_POLYGON (9) */
    if (a[0].u > GL_POLYGON)
        return pgl_reject(why, GL_INVALID_ENUM, "mode is not one of the ten primitive types (2.6.1)");
    return GL_NO_ERROR;
}

void pgl_apply_begin(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->begin_mode = a[0].u;
    if (pgl_select_active(&ctx->select))
        pgl_select_mark_stream(ctx, &ctx->select.begin_mark);
    pgl_begin_cut_start(ctx, ctx->begin_mode);
    pgl_lighting_begin(ctx);
}

PGL_API void glBegin(GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    const pgl_list_arg a[1] = {PGL_LU(mode)};
    const char *why;
    GLenum error = pgl_state_check(ctx, PGL_LOP_BEGIN, a, &why);
    /* A list compiles glBegin its own way: with its vertices, as one primitive. */
    if (ctx->lists.building && !pgl_list_save_begin(ctx, mode, error, why))
        return;
    pgl_state_execute(ctx, PGL_LOP_BEGIN, a, error, why);
}

void pgl_apply_end(pgl_context *ctx, const pgl_list_arg *a)
{
    (void)a;
    if (ctx->begin_mode == PGL_NO_PRIMITIVE) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "glEnd without a glBegin (2.6.3)");
        return;
    }
    GLenum mode = ctx->begin_mode;
    ctx->begin_mode = PGL_NO_PRIMITIVE;
    pgl_record_begin_end(ctx, mode);
    /* The buffer stays for the next glBegin; the frame's end decides whether it stays
     * longer (pgl_context_trim_begin_buffer). */
    if (ctx->begin_kept > ctx->begin_frame_peak)
        ctx->begin_frame_peak = ctx->begin_kept;
    ctx->begin_count = ctx->begin_kept = 0;
    pgl_lighting_end(ctx);
    /* Selection and feedback take the primitive once its materials are attached. */
    if (pgl_select_active(&ctx->select))
        pgl_select_take_primitive(ctx, &ctx->select.begin_mark);
}

PGL_API void glEnd(void)
{
    PGL_GET_CONTEXT(ctx);
    if (ctx->lists.building && !pgl_list_save_end(ctx))
        return;
    pgl_state_execute(ctx, PGL_LOP_END, NULL, GL_NO_ERROR, NULL);
}

/* The common path of every glVertex variant. Outside glBegin/glEnd a vertex has no
 * effect (GL 1.1 leaves it undefined; PGL ignores it). */
static void vertex4(float x, float y, float z, float w)
{
    PGL_GET_CONTEXT_FOR(ctx, "glVertex");
    if (ctx->lists.building && !pgl_list_save_vertex(ctx, (const float[4]){x, y, z, w}))
        return;
    if (ctx->begin_mode == PGL_NO_PRIMITIVE)
        return;
    pgl_rvertex *v = pgl_begin_next_vertex(ctx);
    if (!v) {
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the vertices of this glBegin/glEnd");
        return;
    }
    if (v == &ctx->begin_discard)
        return; /* another rank's to draw */
    const pgl_current_state *cur = &ctx->gl.current;
    v->obj[0] = x;
    v->obj[1] = y;
    v->obj[2] = z;
    v->obj[3] = w;
    for (int i = 0; i < 4; i++) {
        v->color[i] = cur->color[i];
        v->texcoord[i] = cur->texcoord[i];
    }
    for (int i = 0; i < 3; i++)
        v->normal[i] = cur->normal[i];
    v->edge = cur->edge_flag;
    v->material = (uint16_t)ctx->begin_material_count;
}

/* Table 2.6 (math/convert.h); unsigned bytes, the most common colours, by table: three
 * divisions per glColor3ub were most of its cost, and every rank of a replicated stream
 * pays it for every vertex. The compiler folds each entry to exactly what the division
 * (pgl_ubyte_to_float) gives. */
#define UB4(c) (float)(c) / 255.0f, (float)((c) + 1) / 255.0f, (float)((c) + 2) / 255.0f, \
               (float)((c) + 3) / 255.0f
#define UB16(c) UB4(c), UB4((c) + 4), UB4((c) + 8), UB4((c) + 12)
#define UB64(c) UB16(c), UB16((c) + 16), UB16((c) + 32), UB16((c) + 48)
static const float ub_table[256] = {UB64(0), UB64(64), UB64(128), UB64(192)};
static float ub_to_float(GLubyte c) { return ub_table[c]; }

/* The current attributes: the entry points below, and a list's SET_CURRENT. */
void pgl_current_color(pgl_context *ctx, const float c[4])
{
    memcpy(ctx->gl.current.color, c, 4 * sizeof *c);
    if (ctx->gl.lighting.color_material)
        pgl_lighting_track_color(ctx);
}

void pgl_current_normal(pgl_context *ctx, const float n[3])
{
    memcpy(ctx->gl.current.normal, n, 3 * sizeof *n);
}

void pgl_current_texcoord(pgl_context *ctx, const float t[4])
{
    memcpy(ctx->gl.current.texcoord, t, 4 * sizeof *t);
}

void pgl_current_edge(pgl_context *ctx, GLboolean flag)
{
    ctx->gl.current.edge_flag = flag ? GL_TRUE : GL_FALSE;
}

static void color4(float r, float g, float b, float a)
{
    PGL_GET_CONTEXT_FOR(ctx, "glColor");
    const float c[4] = {r, g, b, a};
    if (ctx->lists.building && !pgl_list_save_attr(ctx, PGL_VATTR_COLOR, c))
        return;
    pgl_current_color(ctx, c);
}

static void normal3(float x, float y, float z)
{
    PGL_GET_CONTEXT_FOR(ctx, "glNormal");
    const float n[3] = {x, y, z};
    if (ctx->lists.building && !pgl_list_save_attr(ctx, PGL_VATTR_NORMAL, n))
        return;
    pgl_current_normal(ctx, n);
}

static void texcoord4(float s, float t, float r, float q)
{
    PGL_GET_CONTEXT_FOR(ctx, "glTexCoord");
    const float tc[4] = {s, t, r, q};
    if (ctx->lists.building && !pgl_list_save_attr(ctx, PGL_VATTR_TEXCOORD, tc))
        return;
    pgl_current_texcoord(ctx, tc);
}

/* glVertex{234}{sifd}[v]. A NULL v (here and in the colour, normal, texture
 * coordinate, edge flag and rectangle calls) holds no values: the call does nothing,
 * where Mesa crashes (docs/differences.md). */
#define VERTEX_VARIANTS(suffix, type)                                                     \
    PGL_API void glVertex2##suffix(type x, type y) { vertex4((float)x, (float)y, 0.0f, 1.0f); } \
    PGL_API void glVertex3##suffix(type x, type y, type z)                                \
    { vertex4((float)x, (float)y, (float)z, 1.0f); }                                      \
    PGL_API void glVertex4##suffix(type x, type y, type z, type w)                        \
    { vertex4((float)x, (float)y, (float)z, (float)w); }                                  \
    PGL_API void glVertex2##suffix##v(const type *v) { if (v) vertex4((float)v[0], (float)v[1], 0.0f, 1.0f); } \
    PGL_API void glVertex3##suffix##v(const type *v)                                      \
    { if (v) vertex4((float)v[0], (float)v[1], (float)v[2], 1.0f); }                             \
    PGL_API void glVertex4##suffix##v(const type *v)                                      \
    { if (v) vertex4((float)v[0], (float)v[1], (float)v[2], (float)v[3]); }
VERTEX_VARIANTS(s, GLshort)
VERTEX_VARIANTS(i, GLint)
VERTEX_VARIANTS(f, GLfloat)
VERTEX_VARIANTS(d, GLdouble)

/* glColor{34}{b,s,i,f,d,ub,us,ui}[v]; alpha defaults to 1 for glColor3. */
#define COLOR_VARIANTS(suffix, type, conv)                                                \
    PGL_API void glColor3##suffix(type r, type g, type b) { color4(conv(r), conv(g), conv(b), 1.0f); } \
    PGL_API void glColor4##suffix(type r, type g, type b, type a)                         \
    { color4(conv(r), conv(g), conv(b), conv(a)); }                                       \
    PGL_API void glColor3##suffix##v(const type *v) { if (v) color4(conv(v[0]), conv(v[1]), conv(v[2]), 1.0f); } \
    PGL_API void glColor4##suffix##v(const type *v)                                       \
    { if (v) color4(conv(v[0]), conv(v[1]), conv(v[2]), conv(v[3])); }
#define AS_FLOAT(c) ((float)(c))
COLOR_VARIANTS(b, GLbyte, pgl_byte_to_float)
COLOR_VARIANTS(s, GLshort, pgl_short_to_float)
COLOR_VARIANTS(i, GLint, pgl_int_to_float)
COLOR_VARIANTS(f, GLfloat, AS_FLOAT)
COLOR_VARIANTS(d, GLdouble, AS_FLOAT)
COLOR_VARIANTS(ub, GLubyte, ub_to_float)
COLOR_VARIANTS(us, GLushort, pgl_ushort_to_float)
COLOR_VARIANTS(ui, GLuint, pgl_uint_to_float)

/* glNormal3{b,s,i,f,d}[v]: integer normals are signed, table 2.6. */
#define NORMAL_VARIANTS(suffix, type, conv)                                               \
    PGL_API void glNormal3##suffix(type x, type y, type z) { normal3(conv(x), conv(y), conv(z)); } \
    PGL_API void glNormal3##suffix##v(const type *v) { if (v) normal3(conv(v[0]), conv(v[1]), conv(v[2])); }
NORMAL_VARIANTS(b, GLbyte, pgl_byte_to_float)
NORMAL_VARIANTS(s, GLshort, pgl_short_to_float)
NORMAL_VARIANTS(i, GLint, pgl_int_to_float)
NORMAL_VARIANTS(f, GLfloat, AS_FLOAT)
NORMAL_VARIANTS(d, GLdouble, AS_FLOAT)

/* glTexCoord{1234}{s,i,f,d}[v]: missing t, r default to 0 and q to 1; integers are taken
 * as they are (texture coordinates are not normalised). */
#define TEXCOORD_VARIANTS(suffix, type)                                                   \
    PGL_API void glTexCoord1##suffix(type s) { texcoord4((float)s, 0.0f, 0.0f, 1.0f); }   \
    PGL_API void glTexCoord2##suffix(type s, type t) { texcoord4((float)s, (float)t, 0.0f, 1.0f); } \
    PGL_API void glTexCoord3##suffix(type s, type t, type r)                              \
    { texcoord4((float)s, (float)t, (float)r, 1.0f); }                                    \
    PGL_API void glTexCoord4##suffix(type s, type t, type r, type q)                      \
    { texcoord4((float)s, (float)t, (float)r, (float)q); }                                \
    PGL_API void glTexCoord1##suffix##v(const type *v) { if (v) texcoord4((float)v[0], 0.0f, 0.0f, 1.0f); } \
    PGL_API void glTexCoord2##suffix##v(const type *v) { if (v) texcoord4((float)v[0], (float)v[1], 0.0f, 1.0f); } \
    PGL_API void glTexCoord3##suffix##v(const type *v)                                    \
    { if (v) texcoord4((float)v[0], (float)v[1], (float)v[2], 1.0f); }                           \
    PGL_API void glTexCoord4##suffix##v(const type *v)                                    \
    { if (v) texcoord4((float)v[0], (float)v[1], (float)v[2], (float)v[3]); }
TEXCOORD_VARIANTS(s, GLshort)
TEXCOORD_VARIANTS(i, GLint)
TEXCOORD_VARIANTS(f, GLfloat)
TEXCOORD_VARIANTS(d, GLdouble)

PGL_API void glEdgeFlag(GLboolean flag)
{
    PGL_GET_CONTEXT(ctx);
    if (ctx->lists.building &&
        !pgl_list_save_attr(ctx, PGL_VATTR_EDGE, (const float[1]){flag ? 1.0f : 0.0f}))
        return;
    pgl_current_edge(ctx, flag);
}

PGL_API void glEdgeFlagv(const GLboolean *flag)
{
    if (flag)
        glEdgeFlag(*flag);
}

/* glRect (section 2.8): exactly glBegin(GL_POLYGON) with the four corners in
 * counter-clockwise order from (x1, y1), z = 0. Compiled between a glBegin and glEnd
 * of the list, it is kept as its error, which it will meet there at each execution
 * (it would otherwise become a glBegin whose vertices join the list's primitive). */
static void rect(float x1, float y1, float x2, float y2)
{
    PGL_GET_CONTEXT_FOR(ctx, "glRect");
    if (ctx->lists.building && ctx->lists.compile.open == 1 &&
        !pgl_list_save_error(ctx, GL_INVALID_OPERATION, 1, PGL_WHY_INSIDE_BEGIN_END))
        return;
    PGL_OUTSIDE_BEGIN_END(ctx);
    /* Mesa draws a rectangle as a quad, which only feedback can tell from a polygon: its
     * triangles are (a, b, d), (b, c, d) there (probe.feedback_stream). */
    glBegin(pgl_select_active(&ctx->select) ? GL_QUADS : GL_POLYGON);
    vertex4(x1, y1, 0.0f, 1.0f);
    vertex4(x2, y1, 0.0f, 1.0f);
    vertex4(x2, y2, 0.0f, 1.0f);
    vertex4(x1, y2, 0.0f, 1.0f);
    glEnd();
}

PGL_API void glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) { rect(x1, y1, x2, y2); }
PGL_API void glRecti(GLint x1, GLint y1, GLint x2, GLint y2)
{
    rect((float)x1, (float)y1, (float)x2, (float)y2);
}
PGL_API void glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) { rect(x1, y1, x2, y2); }
PGL_API void glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2)
{
    rect((float)x1, (float)y1, (float)x2, (float)y2);
}
PGL_API void glRectsv(const GLshort *a, const GLshort *b)
{
    if (a && b)
        rect(a[0], a[1], b[0], b[1]);
}
PGL_API void glRectiv(const GLint *a, const GLint *b)
{
    if (a && b)
        rect((float)a[0], (float)a[1], (float)b[0], (float)b[1]);
}
PGL_API void glRectfv(const GLfloat *a, const GLfloat *b)
{
    if (a && b)
        rect(a[0], a[1], b[0], b[1]);
}
PGL_API void glRectdv(const GLdouble *a, const GLdouble *b)
{
    if (a && b)
        rect((float)a[0], (float)a[1], (float)b[0], (float)b[1]);
}
