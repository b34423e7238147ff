/* Non-antialiased points: GL 1.1 section 3.3 squares, with llvmpipe's rounding.
 *
 * The size is rounded to an integer with halves going down (llvmpipe adds 127/256 to
 * the 1/256-snapped size and truncates: 2.5 gives 2, 2.51 gives 3), at least 1. The
 * centre is snapped to 1/256 pixel first; an odd size w covers the w x w square centred
 * on pixel floor(x), floor(y); an even size the square whose lower-left pixel is
 * floor(x + 0.5) - w / 2 (GL 1.1 section 3.3). The snap rounds exact halves the way
 * llvmpipe does in its y-down space, which shows at 1/512 offsets. Colour, depth and
 * the fog coordinate are the vertex's, constant over the point. */
#include "raster/raster.h"

#include <math.h>

#include "raster/fill.h"

static inline int64_t floor_shift(int64_t v)
{
    /* Arithmetic shift of a signed value: floor division by 256. */
    return v >= 0 ? v >> PGL_FIX_ORDER : -((-v + PGL_FIX_ONE - 1) >> PGL_FIX_ORDER);
}

void pgl_raster_point(const pgl_raster_params *params, const pgl_wvertex *v,
                      pgl_span_sink sink, void *user)
{
    if (params->smooth & PGL_RASTER_SMOOTH_POINTS) {
        pgl_raster_point_smooth(params, v, sink, user);
        return;
    }
    float size = params->point_size;
    int64_t fsize = pgl_raster_iround(size * (float)PGL_FIX_ONE);
    int64_t w = (fsize + PGL_FIX_ONE / 2 - 1) >> PGL_FIX_ORDER;
    if (fsize + PGL_FIX_ONE / 2 - 1 < 0 || w < 1)
        w = 1;

    /* x: llvmpipe's util_iround, half away from zero. y: llvmpipe works on H - y, where
     * on screen that rounding is half up, and subtracts 1/256 for its bottom-left fill
     * convention before taking the row; we do the same on -y (H is an integer and drops
     * out) and map the rows back: flipped row r is y-up row -r - 1. */
    int64_t X = pgl_raster_iround(v->x * (float)PGL_FIX_ONE);
    int64_t Yf = (int64_t)floorf(-v->y * (float)PGL_FIX_ONE + 0.5f) - 1;
    int64_t x0, r0;
    if (w & 1) {
        x0 = floor_shift(X) - (w - 1) / 2;
        r0 = floor_shift(Yf) - (w - 1) / 2;
    } else {
        x0 = floor_shift(X + PGL_FIX_ONE / 2) - w / 2;
        r0 = floor_shift(Yf + PGL_FIX_ONE / 2) - w / 2;
    }
    int64_t y0 = -r0 - w;
    int64_t x1 = x0 + w, y1 = -r0;   /* exclusive */
    if (x0 < params->clip_x0) x0 = params->clip_x0;
    if (y0 < params->clip_y0) y0 = params->clip_y0;
    if (x1 > params->clip_x1) x1 = params->clip_x1;
    if (y1 > params->clip_y1) y1 = params->clip_y1;
    if (x0 >= x1 || y0 >= y1)
        return;

    if (params->tex_planes) {
        /* Constant over the point: its derivatives are zero (magnification). */
        *params->tex_planes = (pgl_tex_planes){
            .ox = v->x, .oy = v->y, .s0 = v->tex[0], .t0 = v->tex[1], .q0 = v->tex[3],
        };
    }

    pgl_span s;
    s.x = (int32_t)x0;
    s.n = (int32_t)(x1 - x0);
    s.segment = params->segment;
    s.order = params->order;
    /* Constant colour: the span needs no perspective division. */
    s.flags = (uint16_t)(params->flags & ~PGL_SPAN_PERSPECTIVE);
    s.z = v->z;
    s.dz = 0.0f;
    s.q = 1.0f;
    s.dq = 0.0f;
    s.f = v->fog;
    s.df = 0.0f;
    for (int i = 0; i < 4; i++) {
        s.c[i] = (params->flags & PGL_SPAN_FLAT) ? params->flat_color[i] : v->c[i];
        s.dc[i] = 0.0f;
    }
    for (int64_t y = y0; y < y1; y++) {
        s.y = (int32_t)y;
        sink(user, &s);
    }
}
