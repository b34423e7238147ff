/* The geometry stage (see geometry.h).
 *
 * Decomposition follows what Mesa does (measured against its images: the split of a
 * quad decides how colour is interpolated across it):
 *   strip triangle i: (i, i+1, i+2), odd i: (i+1, i, i+2)
 *   fan triangle i:   (0, i+1, i+2)           polygon: the same fan
 *   quad (a,b,c,d):   (a, b, c), (a, c, d), or (a, b, d), (b, c, d) when clipped, lit
 *                     or outlined (see GL_QUADS below)
 *   quad strip:       quad (i, i+1, i+3, i+2), cut along i - i+3 always
 * Provoking vertices for flat shading (GL 1.1 table 2.7) are taken from the GL
 * primitive, not from the triangles: the last vertex of a triangle, segment or quad,
 * the first of a polygon.
 *
 * Clipping: against the exact view volume and the user planes, as Mesa does (measured:
 * a guard band would let primitives spill past a viewport smaller than the window, and
 * moves the pixels of the clipped edges away from Mesa's). Points are kept or dropped
 * whole by GL's rule.
 *
 * Viewport mapping, to the bit (see to_window): Mesa's draw module maps vertex shader
 * outputs with one fused multiply-add per coordinate into llvmpipe's y-down window
 * (the framebuffer is flipped for it: y scale -h/2, translation H - (y + h/2)), and the
 * vertices the clipper makes with plain C, unfused. The few ulps this changes decide the
 * end pixels of lines whose ends lie on pixel centres, so lines get those y-down values
 * themselves (pgl_raster_line_ydown) and everything else y_up = H - y_down. */
#include "geometry/geometry.h"

#include <math.h>
#include <string.h>

#include "math/convert.h"
#include "geometry/rastops.h"
#include "math/matrix.h"
#include "texture/stage.h"

/* Clipping in x and y is against |x|, |y| <= GUARD_BAND * w: exactly the view volume. */
#define GUARD_BAND 1.0f

enum { EDGE0 = 1, EDGE1 = 2, EDGE2 = 4 }; /* edges v0-v1, v1-v2, v2-v0 */

void pgl_geometry_setup_init(pgl_geometry_setup *g, const pgl_draw_state *s, int width,
                             int height)
{
    memset(g, 0, sizeof *g);
    g->state = s;
    g->fb_height = height;
    pgl_mat4_multiply(g->mvp, s->projection, s->modelview);
    const pgl_viewport_state *vp = &s->viewport;
    g->vp_scale[0] = (float)vp->width * 0.5f;
    g->vp_offset[0] = (float)vp->x + g->vp_scale[0];
    /* y is kept as llvmpipe sees it, y-down in a framebuffer of height rows: this is
     * Mesa's viewport state after its flip for a y-0-top framebuffer. */
    const float half_h = (float)vp->height * 0.5f;
    g->vp_scale[1] = -half_h;
    g->vp_offset[1] = (float)height - ((float)vp->y + half_h);
    g->vp_scale[2] = (float)((vp->far_val - vp->near_val) * 0.5);
    g->vp_offset[2] = (float)((vp->far_val + vp->near_val) * 0.5);

    g->clip.user_enabled = s->clip_enabled;
    memcpy(g->clip.user_plane, s->clip_plane, sizeof g->clip.user_plane);
    g->clip.guard_band = GUARD_BAND;
    g->lighting = s->lighting.enabled;
    g->fog = s->fog.enabled;
    if (g->lighting) {
        pgl_light_setup_init(&g->light, &s->lighting, s->modelview, s->normalize,
                             s->rescale_normal);
        g->two_side = g->light.faces == 2;
    }
    g->need_eye = s->clip_enabled != 0 || g->lighting || g->fog;
    g->textured = s->texture.sampler.levels != NULL;
    if (g->textured) {
        float identity[16];
        pgl_mat4_identity(identity);
        g->texture_matrix = memcmp(identity, s->texture_matrix, sizeof identity) != 0;
        for (int i = 0; i < 4; i++) {
            if (!(s->texgen.enabled & (1u << i)))
                continue;
            if (s->texgen.mode[i] != GL_OBJECT_LINEAR)
                g->need_eye = 1;
            if (s->texgen.mode[i] == GL_SPHERE_MAP)
                g->texgen_normal = 1;
        }
        if (g->texgen_normal) {
            pgl_mat4_normal_matrix(g->normal_matrix, s->modelview);
            g->normalize = s->normalize;
        }
    }

    pgl_raster_params *r = &g->raster;
    r->clip_x0 = 0;
    r->clip_y0 = 0;
    r->clip_x1 = width;
    r->clip_y1 = height;
    if (s->scissor.enabled) {
        int64_t x0 = s->scissor.x, y0 = s->scissor.y;
        int64_t x1 = x0 + s->scissor.width, y1 = y0 + s->scissor.height;
        if (x0 > r->clip_x0) r->clip_x0 = (int32_t)(x0 < width ? x0 : width);
        if (y0 > r->clip_y0) r->clip_y0 = (int32_t)(y0 < height ? y0 : height);
        if (x1 < r->clip_x1) r->clip_x1 = (int32_t)(x1 > 0 ? x1 : 0);
        if (y1 < r->clip_y1) r->clip_y1 = (int32_t)(y1 > 0 ? y1 : 0);
    }
    r->point_size = s->point.size;
    r->line_width = s->line.width;
    r->smooth = (uint8_t)((s->point.smooth ? PGL_RASTER_SMOOTH_POINTS : 0) |
                          (s->line.smooth ? PGL_RASTER_SMOOTH_LINES : 0) |
                          (s->polygon.smooth ? PGL_RASTER_SMOOTH_POLYGONS : 0));
    g->flat = s->shading.shade_model == GL_FLAT;

    if (s->polygon.cull_enabled) {
        g->cull_front = s->polygon.cull_face != GL_BACK;
        g->cull_back = s->polygon.cull_face != GL_FRONT;
    }
}

/* The material a recorded vertex is lit with: its own, set between glBegin and glEnd,
 * or NULL for the draw state's. */
static const pgl_material *vertex_material(const pgl_geometry_setup *g, const pgl_rvertex *in)
{
    const pgl_draw_state *s = g->state;
    return in->material && in->material <= s->material_count ? s->materials[in->material - 1]
                                                             : NULL;
}

/* The texture coordinates of a vertex: its own, or generated (GL 1.1 section 2.10.4),
 * then transformed by the texture matrix. */
static void texture_coords(const pgl_geometry_setup *g, const pgl_rvertex *in, pgl_cvertex *out)
{
    const pgl_draw_state *s = g->state;
    float tex[4] = {in->texcoord[0], in->texcoord[1], in->texcoord[2], in->texcoord[3]};
    if (s->texgen.enabled) {
        float n[3] = {0.0f, 0.0f, 1.0f};
        if (g->texgen_normal) {
            const float *m = g->normal_matrix;
            for (int r = 0; r < 3; r++)
                n[r] = m[r] * in->normal[0] + m[3 + r] * in->normal[1] + m[6 + r] * in->normal[2];
            if (g->normalize) {
                float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                if (len > 0.0f)
                    for (int r = 0; r < 3; r++)
                        n[r] /= len;
            }
        }
        pgl_texgen_vertex(&s->texgen, in->obj, out->eye, n, tex);
    }
    float *dst = &out->attr[PGL_ATTR_TEX];
    if (g->texture_matrix)
        pgl_mat4_transform(dst, s->texture_matrix, tex);
    else
        memcpy(dst, tex, sizeof tex);
}

/* Recorded vertex to clip space; lit, or its colour clamped as GL 1.1 section 2.13.9
 * says for colours reaching rasterization with lighting disabled; the fog coordinate is
 * |z_eye|, as Mesa's default fog distance (measured). A vertex whose material was set
 * between glBegin and glEnd is lit with that material. defer_faces: a polygon's vertex
 * under two-sided lighting, lit by light_faces once its triangle's facing is known, so
 * that it makes the one colour it shows instead of two. */
static void transform(const pgl_geometry_setup *g, int defer_faces, const pgl_rvertex *in,
                      pgl_cvertex *out)
{
    const float *m = g->mvp;
    const float x = in->obj[0], y = in->obj[1], z = in->obj[2], w = in->obj[3];
    for (int r = 0; r < 4; r++)
        out->clip[r] = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r] * w;
    if (g->need_eye) {
        const float *mv = g->state->modelview;
        for (int r = 0; r < 4; r++)
            out->eye[r] = mv[r] * x + mv[4 + r] * y + mv[8 + r] * z + mv[12 + r] * w;
    } else {
        out->eye[0] = out->eye[1] = out->eye[2] = 0.0f;
        out->eye[3] = 1.0f;
    }
    for (int i = 4; i < PGL_ATTR_COUNT; i++)
        out->attr[i] = 0.0f;
    out->unlit = 0;
    out->lit_from = in;
    if (g->lighting && defer_faces) {
        for (int i = 0; i < 4; i++)
            out->attr[PGL_ATTR_COLOR + i] = 0.0f;
        out->unlit = PGL_FACE_FRONT | PGL_FACE_BACK;
    } else if (g->lighting) {
        pgl_light_vertex(&g->light, out->eye, in->normal, in->color, vertex_material(g, in),
                         &out->attr[PGL_ATTR_COLOR], &out->attr[PGL_ATTR_BACK]);
    } else {
        for (int i = 0; i < 4; i++)
            out->attr[PGL_ATTR_COLOR + i] = pgl_clamp01f(in->color[i]);
    }
    if (g->fog)
        out->attr[PGL_ATTR_FOG] = fabsf(out->eye[2]);
    if (g->textured)
        texture_coords(g, in, out);
    else if (g->feedback) /* feedback reports them, as Mesa does, untransformed */
        memcpy(&out->attr[PGL_ATTR_TEX], in->texcoord, sizeof in->texcoord);
    out->edge = in->edge;
}

/* Makes the colours of faces (PGL_FACE_* bits) that v still lacks (see transform). */
static void light_faces(const pgl_geometry_setup *g, pgl_cvertex *v, unsigned faces)
{
    faces &= v->unlit;
    if (!faces)
        return;
    const pgl_rvertex *in = v->lit_from;
    pgl_light_vertex(&g->light, v->eye, in->normal, in->color, vertex_material(g, in),
                     faces & PGL_FACE_FRONT ? &v->attr[PGL_ATTR_COLOR] : NULL,
                     faces & PGL_FACE_BACK ? &v->attr[PGL_ATTR_BACK] : NULL);
    v->unlit = (uint8_t)(v->unlit & ~faces);
}

/* The framebuffer height, for the y-down mapping. */
static int32_t fb_height(const pgl_geometry_setup *g)
{
    return g->fb_height;
}

/* A window-space vertex as the rasterizer gets it, with llvmpipe's y-down coordinate. */
typedef struct wvert {
    pgl_wvertex w;
    float y_down;
} wvert;

/* Clip coordinates to window coordinates as Mesa computes them, measured with OSMesa
 * feedback (which reports H - y_down) on vertices where the variants differ: x_ndc =
 * x_clip * (1 / w), then a fused multiply-add x_ndc * scale + translate for vertices out
 * of the vertex shader (draw's generated code, llvm.fmuladd; the host has FMA: 8 of 8
 * such x in a 160-wide window, and y = 115.5 in a 120-high one, which comes out
 * 115.500008 only this way), and an unfused multiply, then add, for vertices the
 * clipper interpolated (draw_pipe_clip.c is plain C, built for baseline x86-64). */
static void to_window(const pgl_geometry_setup *g, const pgl_cvertex *in, int fused,
                      int32_t height, wvert *out)
{
    const float inv_w = 1.0f / in->clip[3];
    float win[3];
    for (int i = 0; i < 3; i++) {
        const float ndc = in->clip[i] * inv_w;
        if (fused) {
            win[i] = fmaf(ndc, g->vp_scale[i], g->vp_offset[i]);
        } else {
            const float scaled = ndc * g->vp_scale[i];
            win[i] = scaled + g->vp_offset[i];
        }
    }
    out->w.x = win[0];
    out->y_down = win[1];
    out->w.y = (float)height - win[1];
    out->w.z = win[2];
    out->w.inv_w = inv_w;
    for (int i = 0; i < 4; i++)
        out->w.c[i] = in->attr[PGL_ATTR_COLOR + i];
    out->w.fog = in->attr[PGL_ATTR_FOG];
    memcpy(out->w.tex, &in->attr[PGL_ATTR_TEX], sizeof out->w.tex);
}

/* Whether the clipper passed v through unchanged, rather than making it. */
static int same_clip(const pgl_cvertex *a, const pgl_cvertex *b)
{
    return memcmp(a->clip, b->clip, sizeof a->clip) == 0;
}

/* Per-primitive context while a recorded primitive is drawn. */
typedef struct draw {
    const pgl_geometry_setup *g;
    pgl_raster_params raster;
    pgl_span_sink sink;
    void *user;
    pgl_cvertex *provoking;            /* two-sided flat: its colour waits for the facing */
    /* Line stipple (geometry/rastops.h): the counter, and whether each triangle's
     * outline starts it again (not the second triangle of a quad, nor a polygon's). */
    uint32_t stipple_counter;
    int stipple_reset_per_triangle;
    int stipple_reset;                 /* feedback: the next segment starts the counter */
} draw;

static void begin_primitive(draw *d, pgl_cvertex *provoking)
{
    d->raster.flags = PGL_SPAN_PERSPECTIVE;
    if (d->g->fog)
        d->raster.flags |= PGL_SPAN_FOG;
    if (d->g->flat) {
        d->raster.flags |= PGL_SPAN_FLAT;
        d->provoking = provoking;
        memcpy(d->raster.flat_color, &provoking->attr[PGL_ATTR_COLOR], 4 * sizeof(float));
    }
}

static int finite4(const float v[4])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]) && isfinite(v[3]);
}

/* Points: GL 1.1 section 2.11 passes a point whose vertex is in the view volume and
 * the enabled half-spaces, and discards it otherwise. */
static void draw_point(draw *d, pgl_cvertex *v)
{
    const float *c = v->clip;
    if (!finite4(c) || !(c[3] > 0.0f))
        return;
    if (c[0] < -c[3] || c[0] > c[3] || c[1] < -c[3] || c[1] > c[3] || c[2] < -c[3] ||
        c[2] > c[3])
        return;
    if (pgl_clip_outcode(&d->g->clip, v) & ~(unsigned)(PGL_CLIP_USER0 - 1))
        return;
    begin_primitive(d, v);
    wvert w;
    to_window(d->g, v, 1, fb_height(d->g), &w);
    if (d->g->feedback)
        d->g->feedback->point(d->g->feedback->user, &w.w);
    else
        pgl_raster_point(&d->raster, &w.w, d->sink, d->user);
}

static void raster_whole_line(draw *d, const wvert *a, const wvert *b, int32_t height)
{
    pgl_raster_line_ydown(&d->raster, &a->w, &b->w, height, a->y_down, b->y_down, d->sink,
                          d->user);
}

/* The point at t along a - b, every coordinate and attribute a + t (b - a), as Mesa's
 * draw module interpolates the pieces of a stippled line. */
static void lerp_wvert(const wvert *a, const wvert *b, float t, int32_t height, wvert *out)
{
    const float *pa = &a->w.x, *pb = &b->w.x;
    float *po = &out->w.x;
    for (size_t i = 0; i < sizeof(pgl_wvertex) / sizeof(float); i++)
        po[i] = pa[i] + t * (pb[i] - pa[i]);
    out->y_down = a->y_down + t * (b->y_down - a->y_down);
    out->w.y = (float)height - out->y_down;
}

typedef struct stipple_piece {
    draw *d;
    const wvert *a, *b;
    int32_t height;
} stipple_piece;

static void draw_stipple_piece(void *user, float t0, float t1)
{
    const stipple_piece *p = user;
    wvert s, e;
    lerp_wvert(p->a, p->b, t0, p->height, &s);
    lerp_wvert(p->a, p->b, t1, p->height, &e);
    raster_whole_line(p->d, &s, &e, p->height);
}

/* A segment, stippled when GL_LINE_STIPPLE is on (the counter carries on in d). */
static void raster_line(draw *d, const wvert *a, const wvert *b, int32_t height)
{
    const pgl_line_state *line = &d->g->state->line;
    if (d->g->feedback) {
        d->g->feedback->line(d->g->feedback->user, &a->w, &b->w, d->stipple_reset);
        d->stipple_reset = 0;
        return;
    }
    if (!line->stipple_enabled) {
        raster_whole_line(d, a, b, height);
        return;
    }
    stipple_piece piece = {.d = d, .a = a, .b = b, .height = height};
    d->stipple_counter = pgl_stipple_runs(line, d->stipple_counter, a->w.x, a->y_down, b->w.x,
                                          b->y_down, draw_stipple_piece, &piece);
}

static void draw_segment(draw *d, const pgl_cvertex *v0, pgl_cvertex *v1)
{
    pgl_cvertex a = *v0, b = *v1;
    begin_primitive(d, v1); /* a segment's provoking vertex is its second */
    if (!pgl_clip_line(&d->g->clip, &a, &b))
        return;
    const int32_t height = fb_height(d->g);
    wvert wa, wb;
    to_window(d->g, &a, same_clip(&a, v0), height, &wa);
    to_window(d->g, &b, same_clip(&b, v1), height, &wb);
    raster_line(d, &wa, &wb, height);
}

static void transform_position(const pgl_geometry_setup *g, const pgl_rvertex *in,
                               pgl_cvertex *out)
{
    /* Only what clipping and the window position need: the segment's length is all
     * the counter takes from it. Same arithmetic as transform(). */
    memset(out, 0, sizeof *out);
    const float *m = g->mvp;
    const float x = in->obj[0], y = in->obj[1], z = in->obj[2], w = in->obj[3];
    for (int r = 0; r < 4; r++)
        out->clip[r] = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r] * w;
    if (g->clip.user_enabled) {
        const float *mv = g->state->modelview;
        for (int r = 0; r < 4; r++)
            out->eye[r] = mv[r] * x + mv[4 + r] * y + mv[8 + r] * z + mv[12 + r] * w;
    }
}

/* The stipple counter at segment first of a line strip or loop, as one rank drawing the
 * strip from its start would have it: the steps of every earlier segment, clipped as it
 * is drawn (a segment wholly clipped away takes none). */
static uint32_t strip_stipple_counter(const draw *d, const pgl_rvertex *rv, uint32_t first)
{
    const pgl_geometry_setup *g = d->g;
    const int32_t height = fb_height(g);
    uint32_t counter = 0;
    pgl_cvertex v0, v1;
    if (first > 0)
        transform_position(g, &rv[0], &v0);
    for (uint32_t i = 0; i < first; i++) {
        transform_position(g, &rv[i + 1], &v1);
        pgl_cvertex a = v0, b = v1;
        if (pgl_clip_line(&g->clip, &a, &b)) {
            wvert wa, wb;
            to_window(g, &a, same_clip(&a, &v0), height, &wa);
            to_window(g, &b, same_clip(&b, &v1), height, &wb);
            counter = pgl_stipple_advance(&g->state->line, counter,
                                          pgl_stipple_steps(wa.w.x, wa.y_down, wb.w.x,
                                                            wb.y_down));
        }
        v0 = v1;
    }
    return counter;
}

/* Signed doubled area in window space: positive for counter-clockwise. */
static float window_area(const pgl_wvertex *a, const pgl_wvertex *b, const pgl_wvertex *c)
{
    return (a->x - c->x) * (b->y - c->y) - (b->x - c->x) * (a->y - c->y);
}

/* The polygon offset of window triangle a, b, c (y as llvmpipe has it, y-down). */
static float window_offset(const draw *d, const wvert *a, const wvert *b, const wvert *c)
{
    const float x[3] = {a->w.x, b->w.x, c->w.x};
    const float y[3] = {a->y_down, b->y_down, c->y_down};
    const float z[3] = {a->w.z, b->w.z, c->w.z};
    return pgl_polygon_offset(&d->g->state->polygon, d->g->state->offset_r, x, y, z);
}

/* Copies of the polygon's n vertices with the offset added to their depth, clamped to
 * [0, 1] (outlines and vertices in GL_LINE, GL_POINT mode). */
static void offset_vertices(const draw *d, const wvert *w, int n, wvert *out)
{
    const float offset = window_offset(d, &w[0], &w[1], &w[2]);
    for (int i = 0; i < n; i++) {
        out[i] = w[i];
        const float z = w[i].w.z + offset;
        out[i].w.z = z < 0.0f ? 0.0f : z > 1.0f ? 1.0f : z;
    }
}

/* A window-space polygon (one clipped triangle) in its polygon mode. edge[i] says
 * whether the edge from vertex i to i + 1 is a boundary edge; poly_unclipped, whether it
 * is the triangle as it came (the clipper's polygons are outlined from vertex 0). */
static void draw_window_polygon(draw *d, const wvert *w, const uint8_t *edge, int n,
                                GLenum mode, int32_t height, int poly_unclipped)
{
    const pgl_polygon_state *polygon = &d->g->state->polygon;
    const pgl_geometry_feedback *fb = d->g->feedback;
    wvert offset_w[PGL_CLIP_MAX_VERTS];
    /* Polygon offset moves fragments' depths (3.5.5), not vertices: selection and
     * feedback report the vertices' own (Mesa 22 offsets feedback's, not selection's:
     * docs/differences.md). */
    if (!fb && ((mode == GL_LINE && polygon->offset_line) ||
                (mode == GL_POINT && polygon->offset_point))) {
        offset_vertices(d, w, n, offset_w);
        w = offset_w;
    }
    if (fb && mode != GL_FILL && d->g->flat) {
        /* Mesa flat-shades a polygon before outlining it, so that feedback shows every
         * outline and vertex in the provoking colour (a filled one keeps each vertex's:
         * probe.feedback_stream). */
        if (w != offset_w) {
            memcpy(offset_w, w, (size_t)n * sizeof *w);
            w = offset_w;
        }
        for (int i = 0; i < n; i++)
            memcpy(offset_w[i].w.c, d->raster.flat_color, sizeof offset_w[i].w.c);
    }
    if (mode == GL_FILL && fb) {
        /* As Mesa's clipper hands its polygons on (see pgl_geometry_feedback). */
        if (poly_unclipped)
            fb->triangle(fb->user, &w[0].w, &w[1].w, &w[2].w);
        else
            for (int i = 2; i < n; i++)
                fb->triangle(fb->user, &w[i - 1].w, &w[i].w, &w[0].w);
    } else if (mode == GL_FILL) {
        pgl_raster_params params = d->raster;
        if (polygon->stipple_enabled)
            params.stipple_rows = d->g->state->polygon_stipple.rows;
        for (int i = 1; i + 1 < n; i++) {
            if (polygon->offset_fill)
                params.depth_offset = window_offset(d, &w[0], &w[i], &w[i + 1]);
            pgl_raster_triangle(&params, &w[0].w, &w[i].w, &w[i + 1].w, d->sink, d->user);
        }
    } else if (mode == GL_LINE) {
        if (d->stipple_reset_per_triangle) {
            d->stipple_counter = 0;
            d->stipple_reset = 1;
        }
        /* Mesa's unfilled stage outlines each triangle it gets as v2 -> v0, v0 -> v1,
         * v1 -> v2, and where two edges cover the same pixel the later one's colour stays
         * (measured, smooth-shaded outlines of random triangles, strips and fans: 0 of
         * 100 differ by more than a unit with this order, about 30 with v0 -> v1 first).
         * A GL_POLYGON comes as triangles (i+1, i+2, 0) (see GL_POLYGON below); a
         * clipped triangle (also one clipped to three vertices) in boundary order from
         * out[0], as the clipper emits it as triangles (out[i-1], out[i], out[0]). */
        const int first = poly_unclipped ? 2 : 0;
        for (int k = 0; k < n; k++) {
            const int i = (first + k) % n;
            if (edge[i])
                raster_line(d, &w[i], &w[(i + 1) % n], height);
        }
    } else {
        for (int i = 0; i < n; i++) {
            if (!edge[i])
                continue;
            if (fb)
                fb->point(fb->user, &w[i].w);
            else
                pgl_raster_point(&d->raster, &w[i].w, d->sink, d->user);
        }
    }
}

/* One triangle of a decomposed primitive. edges marks which of its edges (v0-v1,
 * v1-v2, v2-v0) lie on the boundary of the GL primitive; with vertex_flags the vertex
 * edge flags also apply (GL 1.1 section 2.6.2: separate triangles, quads and polygons
 * only; strips and fans ignore them). */
static void draw_triangle_coded(draw *d, pgl_cvertex *v0, pgl_cvertex *v1, pgl_cvertex *v2,
                                unsigned c0, unsigned c1, unsigned c2, unsigned edges,
                                int vertex_flags);

static void draw_triangle(draw *d, pgl_cvertex *v0, pgl_cvertex *v1, pgl_cvertex *v2,
                          unsigned edges, int vertex_flags)
{
    const pgl_clip_config *clip = &d->g->clip;
    draw_triangle_coded(d, v0, v1, v2, pgl_clip_outcode(clip, v0), pgl_clip_outcode(clip, v1),
                        pgl_clip_outcode(clip, v2), edges, vertex_flags);
}

/* draw_triangle with the vertices' outcodes c0, c1, c2 already made (quads need them
 * first to choose their split). */
static void draw_triangle_coded(draw *d, pgl_cvertex *v0, pgl_cvertex *v1, pgl_cvertex *v2,
                                unsigned c0, unsigned c1, unsigned c2, unsigned edges,
                                int vertex_flags)
{
    const pgl_geometry_setup *g = d->g;
    if (c0 & c1 & c2)
        return;
    pgl_cvertex *const src[3] = {v0, v1, v2};
    if (c0 | c1 | c2) {
        /* The clipper interpolates both colours: the facing comes after it. */
        for (int i = 0; i < 3; i++)
            light_faces(g, src[i], PGL_FACE_FRONT | PGL_FACE_BACK);
    }
    pgl_cvertex in[3] = {*v0, *v1, *v2};
    for (int i = 0; i < 3; i++)
        in[i].edge = (uint8_t)((edges >> i) & 1u) & (uint8_t)(vertex_flags ? in[i].edge != 0 : 1);

    pgl_cvertex clipped[PGL_CLIP_MAX_VERTS];
    const pgl_cvertex *poly = in;
    int n = 3;
    if (c0 | c1 | c2) {
        n = pgl_clip_polygon(&g->clip, in, 3, clipped);
        if (n < 3)
            return;
        poly = clipped;
    }

    const int32_t height = fb_height(g);
    wvert w[PGL_CLIP_MAX_VERTS];
    uint8_t edge[PGL_CLIP_MAX_VERTS];
    for (int i = 0; i < n; i++) {
        int fused = poly == in || same_clip(&poly[i], &in[0]) ||
                    same_clip(&poly[i], &in[1]) || same_clip(&poly[i], &in[2]);
        to_window(g, &poly[i], fused, height, &w[i]);
        edge[i] = poly[i].edge;
    }
    /* Facing from the first non-degenerate corner of the (planar) clipped polygon. */
    float area = 0.0f;
    for (int i = 1; i + 1 < n && area == 0.0f; i++)
        area = window_area(&w[0].w, &w[i].w, &w[i + 1].w);
    if (isnan(area))
        return;
    /* A zero-area triangle fills nothing, but Mesa still outlines it (or draws its
     * vertices) when its facing's polygon mode is GL_LINE (GL_POINT). Measured with a
     * collinear triangle under each glFrontFace, glCullFace and mode pair: without
     * culling it counts as clockwise (back for GL_CCW, front for GL_CW); with culling
     * on it is back-facing, so culling back faces drops it and culling front faces
     * outlines it in the back mode. */
    int ccw = area > 0.0f;
    int front = ccw == (g->state->polygon.front_face == GL_CCW);
    if (area == 0.0f && (g->cull_front || g->cull_back))
        front = 0;
    if (front ? g->cull_front : g->cull_back)
        return;
    if (g->two_side) {
        /* Two-sided lighting: the facing chooses the colour (GL 1.1 section 2.13.1). An
         * unclipped triangle's vertices make it now, in place: strips and fans share
         * them with the next triangle. */
        const unsigned face = front ? PGL_FACE_FRONT : PGL_FACE_BACK;
        const int at = front ? PGL_ATTR_COLOR : PGL_ATTR_BACK;
        for (int i = 0; i < n; i++) {
            const pgl_cvertex *c = &poly[i];
            if (poly == in) {
                light_faces(g, src[i], face);
                c = src[i];
            }
            memcpy(w[i].w.c, &c->attr[at], 4 * sizeof(float));
        }
        if (g->flat) {
            light_faces(g, d->provoking, face);
            memcpy(d->raster.flat_color, &d->provoking->attr[at], 4 * sizeof(float));
        }
    }
    GLenum mode = front ? g->state->polygon.mode_front : g->state->polygon.mode_back;
    draw_window_polygon(d, w, edge, n, mode, height, poly == in);
}

uint32_t pgl_geometry_units(GLenum mode, uint32_t count)
{
    switch (mode) {
    case GL_POINTS: return count;
    case GL_LINES: return count / 2;
    case GL_LINE_STRIP: return count >= 2 ? count - 1 : 0;
    case GL_LINE_LOOP: return count >= 2 ? count : 0;
    case GL_TRIANGLES: return count / 3;
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN: return count >= 3 ? count - 2 : 0;
    case GL_QUADS: return count / 4;
    case GL_QUAD_STRIP: return count >= 4 ? (count - 2) / 2 : 0;
    case GL_POLYGON: return count >= 3 ? 1 : 0;
    default: return 0;
    }
}

uint32_t pgl_geometry_unit_vertices(GLenum mode)
{
    switch (mode) {
    case GL_POINTS: return 1;
    case GL_LINES: return 2;
    case GL_TRIANGLES: return 3;
    case GL_QUADS: return 4;
    default: return 0;
    }
}

void pgl_geometry_primitive(const pgl_geometry_setup *g, GLenum mode,
                            const pgl_rvertex *rv, uint32_t count, uint32_t first_unit,
                            uint32_t unit_count, uint32_t segment, uint32_t order,
                            pgl_span_sink sink, void *user)
{
    draw d = {.g = g, .raster = g->raster, .sink = sink, .user = user, .stipple_reset = 1};
    d.raster.segment = segment;
    d.raster.order = order;
    pgl_tex_stage stage;
    if (g->textured) {
        pgl_tex_stage_init(&stage, g->state, g->fb_height, sink, user, g->tex_visible,
                           g->tex_visible_user);
        d.sink = pgl_tex_stage_sink;
        d.user = &stage;
        d.raster.tex_planes = &stage.planes;
    }
    enum { ALL = EDGE0 | EDGE1 | EDGE2 };
    pgl_cvertex v[4];
    pgl_cvertex first; /* fans and polygons keep vertex 0; loops close on it */
    const uint32_t units = pgl_geometry_units(mode, count);
    const uint32_t u0 = first_unit;
    const uint32_t u1 = first_unit < units ? first_unit + (unit_count < units - first_unit
                                                               ? unit_count
                                                               : units - first_unit)
                                           : first_unit;
    if (u0 >= u1)
        return;
    /* Points and lines show the front colour; polygons light the face they show. */
    const int defer = g->two_side && mode != GL_POINTS && mode != GL_LINES &&
                      mode != GL_LINE_STRIP && mode != GL_LINE_LOOP;
    const int outlined = g->state->polygon.mode_front != GL_FILL ||
                         g->state->polygon.mode_back != GL_FILL;
    /* Outlines: separate triangles, strips and fans start the stipple at each triangle;
     * a quad at each quad; a polygon once. */
    d.stipple_reset_per_triangle = mode == GL_TRIANGLES || mode == GL_TRIANGLE_STRIP ||
                                   mode == GL_TRIANGLE_FAN;

    switch (mode) {
    case GL_POINTS:
        for (uint32_t i = u0; i < u1; i++) {
            transform(g, defer, &rv[i], &v[0]);
            draw_point(&d, &v[0]);
        }
        break;
    case GL_LINES:
        for (uint32_t i = u0; i < u1; i++) {
            transform(g, defer, &rv[2 * i], &v[0]);
            transform(g, defer, &rv[2 * i + 1], &v[1]);
            d.stipple_counter = 0; /* each segment of GL_LINES starts the pattern (3.4.2) */
            d.stipple_reset = 1;
            draw_segment(&d, &v[0], &v[1]);
        }
        break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
        /* Segment i joins vertices i and i + 1; a loop's last one closes on vertex 0. */
        if (g->state->line.stipple_enabled && u0 > 0)
            d.stipple_counter = strip_stipple_counter(&d, rv, u0);
        d.stipple_reset = u0 == 0;
        transform(g, defer, &rv[u0], &v[0]);
        for (uint32_t i = u0; i < u1; i++) {
            if (i + 1 < count) {
                transform(g, defer, &rv[i + 1], &v[1]);
            } else {
                transform(g, defer, &rv[0], &first);
                v[1] = first;
            }
            draw_segment(&d, &v[0], &v[1]);
            v[0] = v[1];
        }
        break;
    case GL_TRIANGLES:
        for (uint32_t i = u0; i < u1; i++) {
            for (int k = 0; k < 3; k++)
                transform(g, defer, &rv[3 * i + (uint32_t)k], &v[k]);
            begin_primitive(&d, &v[2]);
            draw_triangle(&d, &v[0], &v[1], &v[2], ALL, 1);
        }
        break;
    case GL_TRIANGLE_STRIP:
        transform(g, defer, &rv[u0], &v[0]);
        transform(g, defer, &rv[u0 + 1], &v[1]);
        for (uint32_t i = u0; i < u1; i++) {
            transform(g, defer, &rv[i + 2], &v[2]);
            begin_primitive(&d, &v[2]);
            if (i & 1)
                draw_triangle(&d, &v[1], &v[0], &v[2], ALL, 0);
            else
                draw_triangle(&d, &v[0], &v[1], &v[2], ALL, 0);
            v[0] = v[1];
            v[1] = v[2];
        }
        break;
    case GL_TRIANGLE_FAN:
        transform(g, defer, &rv[0], &first);
        transform(g, defer, &rv[u0 + 1], &v[1]);
        for (uint32_t i = u0; i < u1; i++) {
            transform(g, defer, &rv[i + 2], &v[2]);
            begin_primitive(&d, &v[2]);
            draw_triangle(&d, &first, &v[1], &v[2], ALL, 0);
            v[1] = v[2];
        }
        break;
    case GL_QUADS:
        for (uint32_t i = u0; i < u1; i++) {
            for (int k = 0; k < 4; k++)
                transform(g, defer, &rv[4 * i + (uint32_t)k], &v[k]);
            unsigned c[4];
            for (int k = 0; k < 4; k++)
                c[k] = pgl_clip_outcode(&g->clip, &v[k]);
            if (c[0] & c[1] & c[2] & c[3])
                continue; /* wholly outside one plane: neither triangle shows */
            begin_primitive(&d, &v[3]);
            d.stipple_counter = 0;
            d.stipple_reset = 1;
            /* Mesa 22 (llvmpipe) cuts a quad (a, b, c), (a, c, d) when it draws it as
             * it comes, and (a, b, d), (b, c, d) when its draw module's pipeline
             * decomposes it: for polygon modes other than GL_FILL, and whenever a vertex
             * of the draw is outside the view volume or an enabled user plane, lit or
             * not (measured, conformance/scenes/quad_clip.c). So a quad crossing a clip
             * boundary changes diagonal in Mesa too, and PGL follows it to keep Mesa's
             * pixels. Mesa decides for its whole draw (up to 4096 vertices, glBegin/glEnd
             * pairs of one mode merged); here a quad decides from its own vertices, since
             * a rank may hold only its batches of a primitive. That is Mesa's answer for
             * one quad per draw and for draws whose quads all need clipping or none do.
             * Lit quads keep the second cut whatever their clipping: lit meshes are the
             * draws that typically mix inside and crossing quads (light_spot's floor,
             * cut (a, b, d), (b, c, d) throughout by Mesa), at the price of a lone lit
             * quad wholly inside, which Mesa cuts the first way. The triangles are
             * clipped one by one either way, so flat shading's provoking vertex (d) and
             * the edge flags stay the quad's, and the diagonal is never an edge. */
            if ((c[0] | c[1] | c[2] | c[3]) || g->lighting || g->feedback ||
                g->state->polygon.mode_front != GL_FILL ||
                g->state->polygon.mode_back != GL_FILL) {
                /* (a, b, d) keeps edges a-b and d-a; (b, c, d) keeps b-c, c-d. */
                draw_triangle_coded(&d, &v[0], &v[1], &v[3], c[0], c[1], c[3], EDGE0 | EDGE2, 1);
                draw_triangle_coded(&d, &v[1], &v[2], &v[3], c[1], c[2], c[3], EDGE0 | EDGE1, 1);
            } else {
                /* (a, b, c) keeps edges a-b and b-c of the quad; (a, c, d) keeps c-d, d-a. */
                draw_triangle_coded(&d, &v[0], &v[1], &v[2], 0, 0, 0, EDGE0 | EDGE1, 1);
                draw_triangle_coded(&d, &v[0], &v[2], &v[3], 0, 0, 0, EDGE1 | EDGE2, 1);
            }
        }
        break;
    case GL_QUAD_STRIP:
        transform(g, defer, &rv[2 * u0], &v[0]);
        transform(g, defer, &rv[2 * u0 + 1], &v[1]);
        for (uint32_t i = u0; i < u1; i++) {
            transform(g, defer, &rv[2 * i + 2], &v[2]);
            transform(g, defer, &rv[2 * i + 3], &v[3]);
            /* Quad (2i, 2i+1, 2i+3, 2i+2) in boundary order, split like a separate quad:
             * (2i, 2i+1, 2i+3) and (2i, 2i+3, 2i+2); the diagonal is inner. */
            begin_primitive(&d, &v[3]);
            d.stipple_counter = 0;
            d.stipple_reset = 1;
            if (g->feedback || g->state->polygon.mode_front != GL_FILL ||
                g->state->polygon.mode_back != GL_FILL) {
                /* Outlined (and in feedback, which Mesa's pipeline makes), Mesa's draw module splits the quad (2i+2, 2i, 2i+3) and
                 * (2i, 2i+1, 2i+3), so its edges come as 2i+3 -> 2i+2, 2i+2 -> 2i,
                 * 2i -> 2i+1, 2i+1 -> 2i+3 (measured: random smooth-shaded strips agree
                 * to a unit with this split, 13 of 100 do not with the filled one). */
                draw_triangle(&d, &v[2], &v[0], &v[3], EDGE0 | EDGE2, 0);
                draw_triangle(&d, &v[0], &v[1], &v[3], EDGE0 | EDGE1, 0);
            } else {
                draw_triangle(&d, &v[0], &v[1], &v[3], EDGE0 | EDGE1, 0);
                draw_triangle(&d, &v[0], &v[3], &v[2], EDGE1 | EDGE2, 0);
            }
            v[0] = v[2];
            v[1] = v[3];
        }
        break;
    case GL_POLYGON: {
        transform(g, defer, &rv[0], &first);
        transform(g, defer, &rv[1], &v[1]);
        begin_primitive(&d, &first);
        for (uint32_t i = 0; i + 2 < count; i++) {
            transform(g, defer, &rv[i + 2], &v[2]);
            /* Fan triangle (0, i+1, i+2): edge i+1 -> i+2 is always the polygon's, 0 -> 1
             * only in the first triangle, the closing i+2 -> 0 only in the last. Each
             * edge's flag is that of the vertex it starts from, as GL says. */
            unsigned edges = EDGE1;
            if (i == 0)
                edges |= EDGE0;
            if (i + 3 == count)
                edges |= EDGE2;
            if (outlined || g->feedback) {
                /* Mesa's draw module has the triangle as (i+1, i+2, 0), and its clipper
                 * keeps that order: a clipped triangle's outline starts at i+1, which
                 * the stipple counter shows. The same edges, rotated. (Mesa also starts
                 * the counter again at each clipped triangle; GL 1.1 section 3.5.4 only
                 * at a polygon's first edge, which PGL keeps: docs/differences.md.) */
                const unsigned rotated = ((edges >> 1) | (edges << 2)) & (EDGE0 | EDGE1 | EDGE2);
                draw_triangle(&d, &v[1], &v[2], &first, rotated, 1);
            } else {
                draw_triangle(&d, &first, &v[1], &v[2], edges, 1);
            }
            v[1] = v[2];
        }
        break;
    }
    default:
        break;
    }
}
