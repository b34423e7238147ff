/* Executing display lists: one replay function per opcode (see list.h).
 *
 * State calls go back through the GL entry points, which validate and apply them as
 * for an immediate call; only geometry has its own path: a PRIMITIVE op puts a stream
 * command pointing at the list's vertices (no copy), with a small PATCH source when
 * some vertices inherit current attributes from the call. */
#include "record/list.h"

#include <stdlib.h>
#include <string.h>

#include "context/context.h"
#include "record/record.h"
#include "record/vsource.h"

typedef void (*replay_fn)(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n);

static int inherits(const pgl_list_arg *inherit)
{
    return inherit[0].u | inherit[1].u | inherit[2].u | inherit[3].u;
}

static void patch_source(const pgl_context *ctx, const pgl_rvertex *v,
                         const pgl_list_arg *inherit, pgl_vsource *src)
{
    memset(src, 0, sizeof *src);
    src->kind = PGL_VSRC_PATCH;
    src->current = ctx->gl.current;
    src->vertices = v;
    for (int i = 0; i < 4; i++)
        src->inherit[i] = inherit[i].u;
}

/* Appends vertices to the primitive glBegin opened, as the glVertex calls would. */
static void append_open(pgl_context *ctx, const pgl_rvertex *v, uint32_t count,
                        const pgl_list_arg *inherit)
{
    if (ctx->begin_mode == PGL_NO_PRIMITIVE || count == 0)
        return;
    size_t need = ctx->begin_count + count;
    if (need > ctx->begin_capacity) {
        size_t cap = ctx->begin_capacity ? ctx->begin_capacity : 256;
        while (cap < need)
            cap *= 2;
        pgl_rvertex *nv = realloc(ctx->begin_vertices, cap * sizeof *nv);
        if (!nv) {
            pgl_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        ctx->begin_vertices = nv;
        ctx->begin_capacity = cap;
    }
    pgl_vsource src;
    patch_source(ctx, v, inherit, &src);
    pgl_rvertex *out = ctx->begin_vertices + ctx->begin_count;
    pgl_vsource_gather(&src, 0, count, out);
    /* Like a glVertex, each takes the materials set so far inside this glBegin/glEnd:
     * a compiled glMaterial between the list's glBegin and glEnd splits the primitive
     * into runs, and this is how the runs after it see the material it set. */
    const uint16_t material = (uint16_t)ctx->begin_material_count;
    for (uint32_t i = 0; i < count; i++)
        out[i].material = material;
    ctx->begin_count = need;
}

static void r_error(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)l; (void)n;
    pgl_error(ctx, a[0].u);
}

static void r_set_current(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)ctx; (void)l; (void)n;
    unsigned mask = a[0].u;
    if (mask & (1u << PGL_VATTR_COLOR))
        glColor4f(a[1].f, a[2].f, a[3].f, a[4].f);
    if (mask & (1u << PGL_VATTR_NORMAL))
        glNormal3f(a[5].f, a[6].f, a[7].f);
    if (mask & (1u << PGL_VATTR_TEXCOORD))
        glTexCoord4f(a[8].f, a[9].f, a[10].f, a[11].f);
    if (mask & (1u << PGL_VATTR_EDGE))
        glEdgeFlag((GLboolean)a[12].u);
}

static void r_primitive(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)n;
    GLenum mode = a[0].u;
    const pgl_rvertex *v = l->vertices + a[1].u;
    uint32_t count = a[2].u;
    if (ctx->begin_mode != PGL_NO_PRIMITIVE) {
        /* As the calls would: glBegin fails, the vertices join the open primitive and
         * glEnd closes it. */
        pgl_error(ctx, GL_INVALID_OPERATION);
        append_open(ctx, v, count, a + 3);
        glEnd();
        return;
    }
    if (count == 0)
        return;
    if (inherits(a + 3)) {
        pgl_vsource src;
        patch_source(ctx, v, a + 3, &src);
        pgl_record_primitive_ref(ctx, mode, NULL, count, &src);
    } else {
        pgl_record_primitive_ref(ctx, mode, v, count, NULL);
    }
    l->drawn_in = ctx->stream.frame + 1;
}

static void r_begin(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)ctx; (void)l; (void)n;
    glBegin(a[0].u);
}

static void r_vertices(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)n;
    append_open(ctx, l->vertices + a[0].u, a[1].u, a + 2);
}

static void r_end(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)ctx; (void)l; (void)a; (void)n;
    glEnd();
}

static void r_call_list(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)l; (void)n;
    pgl_list_execute(ctx, a[0].u);
}

static void r_call_lists(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)l;
    /* The base is the one current when the list runs (GL 1.1 section 5.4). */
    for (uint32_t i = 0; i < n; i++)
        pgl_list_execute(ctx, ctx->gl.list.base + a[i].u);
}

/* The plain state calls. */
#define NOARGS (void)ctx; (void)l; (void)a; (void)n
#define ARGS (void)ctx; (void)l; (void)n
static void r_list_base(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glListBase(a[0].u); }
static void r_matrix_mode(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glMatrixMode(a[0].u); }
static void r_load_identity(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { NOARGS; glLoadIdentity(); }
static void r_load_matrix(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    ARGS;
    GLfloat m[16];
    for (int i = 0; i < 16; i++)
        m[i] = a[i].f;
    glLoadMatrixf(m);
}
static void r_mult_matrix(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    ARGS;
    GLfloat m[16];
    for (int i = 0; i < 16; i++)
        m[i] = a[i].f;
    glMultMatrixf(m);
}
static void r_push_matrix(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { NOARGS; glPushMatrix(); }
static void r_pop_matrix(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { NOARGS; glPopMatrix(); }
static void r_rotate(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glRotatef(a[0].f, a[1].f, a[2].f, a[3].f); }
static void r_scale(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glScalef(a[0].f, a[1].f, a[2].f); }
static void r_translate(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glTranslatef(a[0].f, a[1].f, a[2].f); }
static void r_frustum(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glFrustum(a[0].d, a[1].d, a[2].d, a[3].d, a[4].d, a[5].d); }
static void r_ortho(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glOrtho(a[0].d, a[1].d, a[2].d, a[3].d, a[4].d, a[5].d); }
static void r_viewport(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glViewport(a[0].i, a[1].i, a[2].i, a[3].i); }
static void r_depth_range(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glDepthRange(a[0].d, a[1].d); }
static void r_clip_plane(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    ARGS;
    const GLdouble eq[4] = {a[1].d, a[2].d, a[3].d, a[4].d};
    glClipPlane(a[0].u, eq);
}
static void r_shade_model(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glShadeModel(a[0].u); }
static void r_point_size(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glPointSize(a[0].f); }
static void r_line_width(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glLineWidth(a[0].f); }
static void r_cull_face(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glCullFace(a[0].u); }
static void r_front_face(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glFrontFace(a[0].u); }
static void r_polygon_mode(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glPolygonMode(a[0].u, a[1].u); }
static void r_scissor(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glScissor(a[0].i, a[1].i, a[2].i, a[3].i); }
static void r_depth_func(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glDepthFunc(a[0].u); }
static void r_depth_mask(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glDepthMask((GLboolean)a[0].u); }
static void r_color_mask(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    ARGS;
    glColorMask((GLboolean)a[0].u, (GLboolean)a[1].u, (GLboolean)a[2].u, (GLboolean)a[3].u);
}
static void r_clear(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glClear(a[0].u); }
static void r_clear_color(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glClearColor(a[0].f, a[1].f, a[2].f, a[3].f); }
static void r_clear_depth(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glClearDepth(a[0].d); }
static void r_hint(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glHint(a[0].u, a[1].u); }
static void r_enable(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glEnable(a[0].u); }
static void r_disable(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glDisable(a[0].u); }
static void r_push_attrib(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glPushAttrib(a[0].u); }
static void r_pop_attrib(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { NOARGS; glPopAttrib(); }
/* Lighting and fog: the enums, then four floats (pgl_list_save_fv). The vector entry
 * points take every parameter, scalar ones included, with the same checks. */
static void r_light(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    ARGS;
    const GLfloat v[4] = {a[2].f, a[3].f, a[4].f, a[5].f};
    glLightfv(a[0].u, a[1].u, v);
}
static void r_light_model(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    ARGS;
    const GLfloat v[4] = {a[1].f, a[2].f, a[3].f, a[4].f};
    glLightModelfv(a[0].u, v);
}
static void r_material(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    ARGS;
    const GLfloat v[4] = {a[2].f, a[3].f, a[4].f, a[5].f};
    glMaterialfv(a[0].u, a[1].u, v);
}
static void r_color_material(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n) { ARGS; glColorMaterial(a[0].u, a[1].u); }
static void r_fog(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    ARGS;
    const GLfloat v[4] = {a[1].f, a[2].f, a[3].f, a[4].f};
    glFogfv(a[0].u, v);
}
#undef ARGS
#undef NOARGS

static const replay_fn replay[PGL_LOP_COUNT] = {
    [PGL_LOP_ERROR] = r_error,
    [PGL_LOP_SET_CURRENT] = r_set_current,
    [PGL_LOP_PRIMITIVE] = r_primitive,
    [PGL_LOP_BEGIN] = r_begin,
    [PGL_LOP_VERTICES] = r_vertices,
    [PGL_LOP_END] = r_end,
    [PGL_LOP_CALL_LIST] = r_call_list,
    [PGL_LOP_CALL_LISTS] = r_call_lists,
    [PGL_LOP_LIST_BASE] = r_list_base,
    [PGL_LOP_MATRIX_MODE] = r_matrix_mode,
    [PGL_LOP_LOAD_IDENTITY] = r_load_identity,
    [PGL_LOP_LOAD_MATRIX] = r_load_matrix,
    [PGL_LOP_MULT_MATRIX] = r_mult_matrix,
    [PGL_LOP_PUSH_MATRIX] = r_push_matrix,
    [PGL_LOP_POP_MATRIX] = r_pop_matrix,
    [PGL_LOP_ROTATE] = r_rotate,
    [PGL_LOP_SCALE] = r_scale,
    [PGL_LOP_TRANSLATE] = r_translate,
    [PGL_LOP_FRUSTUM] = r_frustum,
    [PGL_LOP_ORTHO] = r_ortho,
    [PGL_LOP_VIEWPORT] = r_viewport,
    [PGL_LOP_DEPTH_RANGE] = r_depth_range,
    [PGL_LOP_CLIP_PLANE] = r_clip_plane,
    [PGL_LOP_SHADE_MODEL] = r_shade_model,
    [PGL_LOP_POINT_SIZE] = r_point_size,
    [PGL_LOP_LINE_WIDTH] = r_line_width,
    [PGL_LOP_CULL_FACE] = r_cull_face,
    [PGL_LOP_FRONT_FACE] = r_front_face,
    [PGL_LOP_POLYGON_MODE] = r_polygon_mode,
    [PGL_LOP_SCISSOR] = r_scissor,
    [PGL_LOP_DEPTH_FUNC] = r_depth_func,
    [PGL_LOP_DEPTH_MASK] = r_depth_mask,
    [PGL_LOP_COLOR_MASK] = r_color_mask,
    [PGL_LOP_CLEAR] = r_clear,
    [PGL_LOP_CLEAR_COLOR] = r_clear_color,
    [PGL_LOP_CLEAR_DEPTH] = r_clear_depth,
    [PGL_LOP_HINT] = r_hint,
    [PGL_LOP_ENABLE] = r_enable,
    [PGL_LOP_DISABLE] = r_disable,
    [PGL_LOP_PUSH_ATTRIB] = r_push_attrib,
    [PGL_LOP_POP_ATTRIB] = r_pop_attrib,
    [PGL_LOP_LIGHT] = r_light,
    [PGL_LOP_LIGHT_MODEL] = r_light_model,
    [PGL_LOP_MATERIAL] = r_material,
    [PGL_LOP_COLOR_MATERIAL] = r_color_material,
    [PGL_LOP_FOG] = r_fog,
};

void pgl_list_execute(pgl_context *ctx, GLuint name)
{
    if (ctx->lists.depth >= PGL_MAX_LIST_NESTING)
        return;
    pgl_list *l = pgl_list_lookup(&ctx->lists.table, name);
    if (!l)
        return;
    pgl_list *building = ctx->lists.building;
    ctx->lists.building = NULL;
    ctx->lists.depth++;
    for (size_t at = 0; at < l->used;) {
        const pgl_list_op *op = (const pgl_list_op *)(const void *)&l->ops[at];
        replay[op->code](ctx, l, &l->ops[at + 1], op->n);
        at += 1 + op->n;
    }
    ctx->lists.depth--;
    ctx->lists.building = building;
}
