/* Antialiased lines (GL 1.1 sections 3.4.2 and 3.10): each fragment's coverage goes
 * into its alpha, as llvmpipe computes it.
 *
 * The region is the segment's rectangle: width w (clamped to [1, 255]: llvmpipe draws
 * narrower smooth lines as 1 wide), its long edges parallel to the segment at w / 2 either side,
 * its short edges through the end points. Section 3.4.2 asks for the area of the
 * rectangle's intersection with each pixel square; llvmpipe (Mesa 22's draw module)
 * takes the separable approximation of that area in the segment's own frame, and so
 * does PGL, measured against it (scene.smooth_lines): for a pixel centre at distance d
 * from the segment's line and at t along it (0 at v0, the length L at v1),
 *     coverage = clamp(w / 2 + 0.5 - |d|) * clamp(min(t, L - t) + 0.5),
 * which is the exact area for axis-aligned segments and an approximation of it at
 * other angles. The attributes follow section 3.4.1's equation 3.1 on the segment
 * lengthened by half a pixel at each end, as llvmpipe's widened quad carries them
 * (measured: a ramp from 0 to 1 over 20 pixels reads 12/255 at the first pixel):
 * a = a0 + (t + 0.5) / (L + 1) (a1 - a0), constant across the width.
 *
 * How coverage travels: the rectangle widened by half a pixel on every side is filled
 * with the attribute planes by the exact fill (fill.c), and each span it makes is cut
 * here into the runs of its fully covered pixels, which stay ordinary spans, and one
 * span a pixel for the others, whose alpha (divided by w or not, the same
 * product) is multiplied by the coverage. Spans stay the wire format of the exchange,
 * unchanged. A textured line's spans go to the texture stage first, and coverage is
 * applied after the texture environment (section 3.10): such a span carries its
 * coverage in its flags (span.h), which the stage multiplies into the textured alpha.
 *
 * Workload: a line costs a span a row for its inside and one per edge pixel, a few per
 * row: smooth lines are drawn by the thousand, not the million. */
#include "raster/raster.h"

#include <math.h>
#include <stddef.h>

#include "raster/fill.h"

/* The coverage sink: the segment's frame and where the cut spans go. */
typedef struct line_cover {
    float ox, oy;           /* v0 */
    float ux, uy;           /* unit direction v0 -> v1 */
    float length;
    float half_band;        /* w / 2 + 0.5 */
    int textured;           /* coverage goes to the texture stage in the flags */
    pgl_span_sink sink;
    void *user;
} line_cover;

static float clamp01(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

static float line_coverage(const line_cover *l, int32_t x, int32_t y)
{
    const float px = (float)x + 0.5f - l->ox, py = (float)y + 0.5f - l->oy;
    const float t = px * l->ux + py * l->uy;
    const float d = py * l->ux - px * l->uy;
    const float along = t < l->length - t ? t : l->length - t;
    return clamp01(l->half_band - fabsf(d)) * clamp01(along + 0.5f);
}

void pgl_raster_cover(pgl_span *s, float coverage, int textured)
{
    if (!textured) {
        s->c[3] *= coverage;
        return;
    }
    const float c = coverage > 0.0f ? (coverage < 1.0f ? coverage : 1.0f) : 0.0f;
    s->flags |= PGL_SPAN_COVERAGE_FLAGS((uint32_t)(c * 255.0f + 0.5f));
}

/* Pixels [i, i + n) of span s as a span of their own: the start values moved to pixel i. */
static void sub_span(const pgl_span *s, int32_t i, int32_t n, pgl_span *out)
{
    *out = *s;
    const float k = (float)i;
    out->x = s->x + i;
    out->n = n;
    out->z = s->z + k * s->dz;
    out->q = s->q + k * s->dq;
    out->f = s->f + k * s->df;
    for (int ch = 0; ch < 4; ch++)
        out->c[ch] = s->c[ch] + k * s->dc[ch];
}

static void cover_span(void *user, const pgl_span *s)
{
    const line_cover *l = user;
    int32_t run = -1; /* first pixel of the current fully covered run, or -1 */
    for (int32_t i = 0; i <= s->n; i++) {
        const float c = i < s->n ? line_coverage(l, s->x + i, s->y) : 0.0f;
        if (c >= 1.0f) {
            if (run < 0)
                run = i;
            continue;
        }
        pgl_span out;
        if (run >= 0) {
            sub_span(s, run, i - run, &out);
            l->sink(l->user, &out);
            run = -1;
        }
        /* Every pixel centre inside the widened rectangle is a fragment, as in
         * llvmpipe, even where its coverage rounds to 0 (its colour is still written
         * without blending). */
        if (i < s->n) {
            sub_span(s, i, 1, &out);
            pgl_raster_cover(&out, c, l->textured);
            l->sink(l->user, &out);
        }
    }
}

/* The plane of an attribute going from a0 half a pixel before v0 to a1 half a pixel
 * after v1 along the unit direction (ux, uy): its value at v0 and its gradient. */
static void fit_along(float ux, float uy, float length, float a0, float a1, float *p0,
                      float *px, float *py)
{
    const float g = (a1 - a0) / (length + 1.0f);
    *p0 = a0 + 0.5f * g;
    *px = g * ux;
    *py = g * uy;
}

void pgl_raster_line_smooth(const pgl_raster_params *params, const pgl_wvertex *v0,
                            const pgl_wvertex *v1, pgl_span_sink sink, void *user)
{
    const float dx = v1->x - v0->x, dy = v1->y - v0->y;
    const float length = sqrtf(dx * dx + dy * dy);
    if (!(length > 0.0f) || !isfinite(length))
        return;
    /* Widths clamped to the range glGet(GL_LINE_WIDTH_RANGE) reports, [1, 255]. */
    const float width = params->line_width < 1.0f ? 1.0f
                        : params->line_width > 255.0f ? 255.0f : params->line_width;
    line_cover l = {
        .ox = v0->x, .oy = v0->y, .ux = dx / length, .uy = dy / length, .length = length,
        .half_band = width / 2.0f + 0.5f, .textured = params->tex_planes != NULL,
        .sink = sink, .user = user,
    };

    /* The widened rectangle, in lattice fixed point (fill.h). */
    const float nx = -l.uy * l.half_band, ny = l.ux * l.half_band;
    const float ex = l.ux * 0.5f, ey = l.uy * 0.5f;
    const float cx[4] = {v0->x - ex - nx, v1->x + ex - nx, v1->x + ex + nx, v0->x - ex + nx};
    const float cy[4] = {v0->y - ey - ny, v1->y + ey - ny, v1->y + ey + ny, v0->y - ey + ny};
    int64_t X[4], Y[4];
    for (int i = 0; i < 4; i++) {
        X[i] = pgl_raster_snap(cx[i]);
        Y[i] = pgl_raster_snap(cy[i]);
    }

    pgl_raster_planes pl;
    pl.ox = v0->x;
    pl.oy = v0->y;
    const float ux = l.ux, uy = l.uy;
    fit_along(ux, uy, length, v0->z, v1->z, &pl.z0, &pl.zx, &pl.zy);
    if (params->flags & PGL_SPAN_PERSPECTIVE) {
        fit_along(ux, uy, length, v0->inv_w, v1->inv_w, &pl.q0, &pl.qx, &pl.qy);
        for (int i = 0; i < 4; i++)
            fit_along(ux, uy, length, v0->c[i] * v0->inv_w, v1->c[i] * v1->inv_w, &pl.c0[i],
                      &pl.cx[i], &pl.cy[i]);
        fit_along(ux, uy, length, v0->fog * v0->inv_w, v1->fog * v1->inv_w, &pl.f0, &pl.fx,
                  &pl.fy);
    } else {
        pl.q0 = 1.0f;
        pl.qx = pl.qy = 0.0f;
        for (int i = 0; i < 4; i++)
            fit_along(ux, uy, length, v0->c[i], v1->c[i], &pl.c0[i], &pl.cx[i], &pl.cy[i]);
        fit_along(ux, uy, length, v0->fog, v1->fog, &pl.f0, &pl.fx, &pl.fy);
    }
    if (params->tex_planes) {
        pgl_tex_planes *tp = params->tex_planes;
        tp->ox = v0->x;
        tp->oy = v0->y;
        fit_along(ux, uy, length, v0->tex[0] * v0->inv_w, v1->tex[0] * v1->inv_w, &tp->s0,
                  &tp->sx, &tp->sy);
        fit_along(ux, uy, length, v0->tex[1] * v0->inv_w, v1->tex[1] * v1->inv_w, &tp->t0,
                  &tp->tx, &tp->ty);
        fit_along(ux, uy, length, v0->tex[3] * v0->inv_w, v1->tex[3] * v1->inv_w, &tp->q0,
                  &tp->qx, &tp->qy);
    }
    pgl_raster_fill(params, X, Y, 4, &pl, cover_span, &l);
}
