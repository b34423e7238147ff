/* The geometry stage (see geometry.h).
 *
 * Decomposition follows what Mesa does (measured against its images: the split of a
 * quad decides how colour is interpolated across it):
 *   strip triangle i: (i, i+1, i+2), odd i: (i+1, i, i+2)
 *   fan triangle i:   (0, i+1, i+2)           polygon: the same fan
 *   quad (a,b,c,d):   (a, b, c), (a, c, d)     quad strip: quad (i, i+1, i+3, i+2)
 * Provoking vertices for flat shading (GL 1.1 table 2.7) are taken from the GL
 * primitive, not from the triangles: the last vertex of a triangle, segment or quad,
 * the first of a polygon.
 *
 * Clipping: against the exact view volume and the user planes, as Mesa does (measured:
 * a guard band would let primitives spill past a viewport smaller than the window, and
 * moves the pixels of the clipped edges away from Mesa's). Points are kept or dropped
 * whole by GL's rule. */
#include "geometry/geometry.h"

#include <math.h>
#include <string.h>

#include "math/matrix.h"

/* Clipping in x and y is against |x|, |y| <= GUARD_BAND * w: exactly the view volume. */
#define GUARD_BAND 1.0f

enum { EDGE0 = 1, EDGE1 = 2, EDGE2 = 4 }; /* edges v0-v1, v1-v2, v2-v0 */

static float clampf01(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

void pgl_geometry_setup_init(pgl_geometry_setup *g, const pgl_draw_state *s, int width,
                             int height, uint16_t state_index)
{
    memset(g, 0, sizeof *g);
    g->state = s;
    pgl_mat4_multiply(g->mvp, s->projection, s->modelview);
    const pgl_viewport_state *vp = &s->viewport;
    g->vp_scale[0] = (float)vp->width * 0.5f;
    g->vp_offset[0] = (float)vp->x + g->vp_scale[0];
    g->vp_scale[1] = (float)vp->height * 0.5f;
    g->vp_offset[1] = (float)vp->y + g->vp_scale[1];
    g->vp_scale[2] = (float)((vp->far_val - vp->near_val) * 0.5);
    g->vp_offset[2] = (float)((vp->far_val + vp->near_val) * 0.5);

    g->clip.user_enabled = s->clip_enabled;
    memcpy(g->clip.user_plane, s->clip_plane, sizeof g->clip.user_plane);
    g->clip.guard_band = GUARD_BAND;
    g->lighting = s->lighting.enabled;
    g->fog = s->fog.enabled;
    if (g->lighting) {
        pgl_light_setup_init(&g->light, &s->lighting, s->modelview, s->normalize);
        g->two_side = g->light.faces == 2;
    }
    g->need_eye = s->clip_enabled != 0 || g->lighting || g->fog;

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
    r->state = state_index;
    g->flat = s->shading.shade_model == GL_FLAT;

    if (s->polygon.cull_enabled) {
        g->cull_front = s->polygon.cull_face != GL_BACK;
        g->cull_back = s->polygon.cull_face != GL_FRONT;
    }
}

/* Recorded vertex to clip space; lit (front and back colour), or its colour clamped as
 * GL 1.1 section 2.13.9 says for colours reaching rasterization with lighting disabled;
 * the fog coordinate is |z_eye|, as Mesa's default fog distance (measured). A vertex
 * whose material was set between glBegin and glEnd is lit with that material. */
static void transform(const pgl_geometry_setup *g, const pgl_rvertex *in, pgl_cvertex *out)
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
    if (g->lighting) {
        const pgl_draw_state *s = g->state;
        const pgl_material *mat =
            in->material && in->material <= s->material_count ? s->materials[in->material - 1]
                                                              : NULL;
        pgl_light_vertex(&g->light, out->eye, in->normal, in->color, mat,
                         &out->attr[PGL_ATTR_COLOR], &out->attr[PGL_ATTR_BACK]);
    } else {
        for (int i = 0; i < 4; i++)
            out->attr[PGL_ATTR_COLOR + i] = clampf01(in->color[i]);
    }
    if (g->fog)
        out->attr[PGL_ATTR_FOG] = fabsf(out->eye[2]);
    out->edge = in->edge;
}

static void to_window(const pgl_geometry_setup *g, const pgl_cvertex *in, pgl_wvertex *out)
{
    const float inv_w = 1.0f / in->clip[3];
    out->x = in->clip[0] * inv_w * g->vp_scale[0] + g->vp_offset[0];
    out->y = in->clip[1] * inv_w * g->vp_scale[1] + g->vp_offset[1];
    out->z = in->clip[2] * inv_w * g->vp_scale[2] + g->vp_offset[2];
    out->inv_w = inv_w;
    for (int i = 0; i < 4; i++)
        out->c[i] = in->attr[PGL_ATTR_COLOR + i];
    out->fog = in->attr[PGL_ATTR_FOG];
}

/* Per-primitive context while a recorded primitive is drawn. */
typedef struct draw {
    const pgl_geometry_setup *g;
    pgl_raster_params raster;
    uint32_t *seq;
    pgl_span_sink sink;
    void *user;
    float flat_front[4], flat_back[4]; /* the provoking vertex's colours, two-sided flat */
} draw;

static void begin_primitive(draw *d, const pgl_cvertex *provoking)
{
    d->raster.seq = (*d->seq)++;
    d->raster.flags = PGL_SPAN_PERSPECTIVE;
    if (d->g->fog)
        d->raster.flags |= PGL_SPAN_FOG;
    if (d->g->flat) {
        d->raster.flags |= PGL_SPAN_FLAT;
        memcpy(d->raster.flat_color, &provoking->attr[PGL_ATTR_COLOR], 4 * sizeof(float));
        if (d->g->two_side) {
            memcpy(d->flat_front, &provoking->attr[PGL_ATTR_COLOR], 4 * sizeof(float));
            memcpy(d->flat_back, &provoking->attr[PGL_ATTR_BACK], 4 * sizeof(float));
        }
    }
}

static int finite4(const float v[4])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]) && isfinite(v[3]);
}

/* Points: GL 1.1 section 2.11 passes a point whose vertex is in the view volume and
 * the enabled half-spaces, and discards it otherwise. */
static void draw_point(draw *d, const pgl_cvertex *v)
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
    pgl_wvertex w;
    to_window(d->g, v, &w);
    pgl_raster_point(&d->raster, &w, d->sink, d->user);
}

static void draw_segment(draw *d, const pgl_cvertex *v0, const pgl_cvertex *v1)
{
    pgl_cvertex a = *v0, b = *v1;
    begin_primitive(d, v1); /* a segment's provoking vertex is its second */
    if (!pgl_clip_line(&d->g->clip, &a, &b))
        return;
    pgl_wvertex wa, wb;
    to_window(d->g, &a, &wa);
    to_window(d->g, &b, &wb);
    pgl_raster_line(&d->raster, &wa, &wb, d->sink, d->user);
}

/* Signed doubled area in window space: positive for counter-clockwise. */
static float window_area(const pgl_wvertex *a, const pgl_wvertex *b, const pgl_wvertex *c)
{
    return (a->x - c->x) * (b->y - c->y) - (b->x - c->x) * (a->y - c->y);
}

/* A window-space polygon (one clipped triangle) in its polygon mode. edge[i] says
 * whether the edge from vertex i to i + 1 is a boundary edge. */
static void draw_window_polygon(draw *d, const pgl_wvertex *w, const uint8_t *edge, int n,
                                GLenum mode)
{
    if (mode == GL_FILL) {
        for (int i = 1; i + 1 < n; i++)
            pgl_raster_triangle(&d->raster, &w[0], &w[i], &w[i + 1], d->sink, d->user);
    } else if (mode == GL_LINE) {
        for (int i = 0; i < n; i++)
            if (edge[i])
                pgl_raster_line(&d->raster, &w[i], &w[(i + 1) % n], d->sink, d->user);
    } else {
        for (int i = 0; i < n; i++)
            if (edge[i])
                pgl_raster_point(&d->raster, &w[i], d->sink, d->user);
    }
}

/* One triangle of a decomposed primitive. edges marks which of its edges (v0-v1,
 * v1-v2, v2-v0) lie on the boundary of the GL primitive; with vertex_flags the vertex
 * edge flags also apply (GL 1.1 section 2.6.2: separate triangles, quads and polygons
 * only; strips and fans ignore them). */
static void draw_triangle(draw *d, const pgl_cvertex *v0, const pgl_cvertex *v1,
                          const pgl_cvertex *v2, unsigned edges, int vertex_flags)
{
    const pgl_geometry_setup *g = d->g;
    pgl_cvertex in[3] = {*v0, *v1, *v2};
    for (int i = 0; i < 3; i++)
        in[i].edge = (uint8_t)((edges >> i) & 1u) & (uint8_t)(vertex_flags ? in[i].edge != 0 : 1);

    pgl_cvertex clipped[PGL_CLIP_MAX_VERTS];
    const pgl_cvertex *poly = in;
    int n = 3;
    unsigned c0 = pgl_clip_outcode(&g->clip, &in[0]);
    unsigned c1 = pgl_clip_outcode(&g->clip, &in[1]);
    unsigned c2 = pgl_clip_outcode(&g->clip, &in[2]);
    if (c0 & c1 & c2)
        return;
    if (c0 | c1 | c2) {
        n = pgl_clip_polygon(&g->clip, in, 3, clipped);
        if (n < 3)
            return;
        poly = clipped;
    }

    pgl_wvertex w[PGL_CLIP_MAX_VERTS];
    uint8_t edge[PGL_CLIP_MAX_VERTS];
    for (int i = 0; i < n; i++) {
        to_window(g, &poly[i], &w[i]);
        edge[i] = poly[i].edge;
    }
    /* Facing from the first non-degenerate corner of the (planar) clipped polygon. */
    float area = 0.0f;
    for (int i = 1; i + 1 < n && area == 0.0f; i++)
        area = window_area(&w[0], &w[i], &w[i + 1]);
    if (!(area != 0.0f)) /* degenerate, or NaN from non-finite input */
        return;
    int ccw = area > 0.0f;
    int front = ccw == (g->state->polygon.front_face == GL_CCW);
    if (front ? g->cull_front : g->cull_back)
        return;
    if (g->two_side) {
        /* Two-sided lighting: the facing chooses the colour (GL 1.1 section 2.13.1). */
        if (!front)
            for (int i = 0; i < n; i++)
                memcpy(w[i].c, &poly[i].attr[PGL_ATTR_BACK], 4 * sizeof(float));
        if (g->flat)
            memcpy(d->raster.flat_color, front ? d->flat_front : d->flat_back,
                   4 * sizeof(float));
    }
    GLenum mode = front ? g->state->polygon.mode_front : g->state->polygon.mode_back;
    draw_window_polygon(d, w, edge, n, mode);
}

void pgl_geometry_primitive(const pgl_geometry_setup *g, GLenum mode,
                            const pgl_rvertex *rv, uint32_t count, uint32_t *seq,
                            pgl_span_sink sink, void *user)
{
    draw d = {.g = g, .raster = g->raster, .seq = seq, .sink = sink, .user = user};
    enum { ALL = EDGE0 | EDGE1 | EDGE2 };
    pgl_cvertex v[4];
    pgl_cvertex first; /* fans and polygons keep vertex 0; loops close on it */

    switch (mode) {
    case GL_POINTS:
        for (uint32_t i = 0; i < count; i++) {
            transform(g, &rv[i], &v[0]);
            draw_point(&d, &v[0]);
        }
        break;
    case GL_LINES:
        for (uint32_t i = 0; i + 1 < count; i += 2) {
            transform(g, &rv[i], &v[0]);
            transform(g, &rv[i + 1], &v[1]);
            draw_segment(&d, &v[0], &v[1]);
        }
        break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
        if (count < 2)
            break;
        transform(g, &rv[0], &first);
        v[0] = first;
        for (uint32_t i = 1; i < count; i++) {
            transform(g, &rv[i], &v[1]);
            draw_segment(&d, &v[0], &v[1]);
            v[0] = v[1];
        }
        if (mode == GL_LINE_LOOP)
            draw_segment(&d, &v[0], &first);
        break;
    case GL_TRIANGLES:
        for (uint32_t i = 0; i + 2 < count; i += 3) {
            for (int k = 0; k < 3; k++)
                transform(g, &rv[i + k], &v[k]);
            begin_primitive(&d, &v[2]);
            draw_triangle(&d, &v[0], &v[1], &v[2], ALL, 1);
        }
        break;
    case GL_TRIANGLE_STRIP:
        if (count < 3)
            break;
        transform(g, &rv[0], &v[0]);
        transform(g, &rv[1], &v[1]);
        for (uint32_t i = 0; i + 2 < count; i++) {
            transform(g, &rv[i + 2], &v[2]);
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
        if (count < 3)
            break;
        transform(g, &rv[0], &first);
        transform(g, &rv[1], &v[1]);
        for (uint32_t i = 0; i + 2 < count; i++) {
            transform(g, &rv[i + 2], &v[2]);
            begin_primitive(&d, &v[2]);
            draw_triangle(&d, &first, &v[1], &v[2], ALL, 0);
            v[1] = v[2];
        }
        break;
    case GL_QUADS:
        for (uint32_t i = 0; i + 3 < count; i += 4) {
            for (int k = 0; k < 4; k++)
                transform(g, &rv[i + k], &v[k]);
            begin_primitive(&d, &v[3]);
            if (g->lighting) {
                /* Lit quads are cut along the other diagonal, (a, b, d) and (b, c, d):
                 * measured, Mesa decomposes them so once lighting is on (its draw module
                 * takes over the split), which shows wherever lit colour varies
                 * non-linearly, e.g. across a spot light's cone. */
                draw_triangle(&d, &v[0], &v[1], &v[3], EDGE0 | EDGE2, 1);
                draw_triangle(&d, &v[1], &v[2], &v[3], EDGE0 | EDGE1, 1);
            } else {
                /* (a, b, c) keeps edges a-b and b-c of the quad; (a, c, d) keeps c-d, d-a. */
                draw_triangle(&d, &v[0], &v[1], &v[2], EDGE0 | EDGE1, 1);
                draw_triangle(&d, &v[0], &v[2], &v[3], EDGE1 | EDGE2, 1);
            }
        }
        break;
    case GL_QUAD_STRIP:
        if (count < 4)
            break;
        transform(g, &rv[0], &v[0]);
        transform(g, &rv[1], &v[1]);
        for (uint32_t i = 0; i + 3 < count; i += 2) {
            transform(g, &rv[i + 2], &v[2]);
            transform(g, &rv[i + 3], &v[3]);
            /* Quad (i, i+1, i+3, i+2) in boundary order, split like a separate quad:
             * (i, i+1, i+3) and (i, i+3, i+2); the diagonal i -> i+3 is inner. */
            begin_primitive(&d, &v[3]);
            draw_triangle(&d, &v[0], &v[1], &v[3], EDGE0 | EDGE1, 0);
            draw_triangle(&d, &v[0], &v[3], &v[2], EDGE1 | EDGE2, 0);
            v[0] = v[2];
            v[1] = v[3];
        }
        break;
    case GL_POLYGON:
        if (count < 3)
            break;
        transform(g, &rv[0], &first);
        transform(g, &rv[1], &v[1]);
        begin_primitive(&d, &first);
        for (uint32_t i = 0; i + 2 < count; i++) {
            transform(g, &rv[i + 2], &v[2]);
            /* Fan triangle (0, i+1, i+2): edge i+1 -> i+2 is always the polygon's, 0 -> 1
             * only in the first triangle, the closing i+2 -> 0 only in the last. Each
             * edge's flag is that of the vertex it starts from, as GL says. */
            unsigned edges = EDGE1;
            if (i == 0)
                edges |= EDGE0;
            if (i + 3 == count)
                edges |= EDGE2;
            draw_triangle(&d, &first, &v[1], &v[2], edges, 1);
            v[1] = v[2];
        }
        break;
    default:
        break;
    }
}
