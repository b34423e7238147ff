/* The texture stage (see stage.h).
 *
 * Workload: every pixel of every textured primitive, on the rank that rasterized it.
 * A span is worked in windows of a few pixel spans, whose colours stay in a small array
 * on the stack: no allocation. */
#include "texture/stage.h"

#include "fragment/fog.h"
#include "texture/shade.h"

#include <string.h>

/* Pixels textured at once: a whole number of pixel spans, on the stack. */
#define WINDOW (8 * PGL_SPAN_MAX_PIXELS)

void pgl_tex_stage_init(pgl_tex_stage *stage, const pgl_draw_state *state, int32_t fb_height,
                        pgl_span_sink next, void *next_user, pgl_tex_visible_fn visible,
                        const void *visible_user)
{
    stage->visible = visible;
    stage->visible_user = visible_user;
    stage->unit = &state->texture;
    pgl_tex_view_init(&stage->view, &state->texture.sampler);
    stage->planes = (pgl_tex_planes){0};
    stage->fog = (pgl_frag_state){0};
    const pgl_fog_state *f = &state->fog;
    pgl_frag_fog_setup(&stage->fog, f->enabled, f->mode, f->density, f->start, f->end,
                       f->color);
    stage->fb_height = fb_height;
    stage->next = next;
    stage->next_user = next_user;
}

void pgl_tex_stage_sink(void *user, const pgl_span *span)
{
    const pgl_tex_stage *stage = user;
    const int fog = stage->fog.fog != PGL_FOG_OFF && (span->flags & PGL_SPAN_FOG);
    pgl_span out;
    out.y = span->y;
    out.x = span->x;
    out.n = span->n;
    out.segment = span->segment;
    out.order = span->order;
    out.z = span->z;
    out.dz = span->dz;
    /* A piece's first pixel lives in 16 bits of its flags; spans are at most a
     * framebuffer row, far shorter. The span is textured a window at a time (the
     * texture's view and the quads' levels of detail are set up once a window), and
     * each window goes out as pixel spans. */
    const int32_t n = span->n < 0xFFFF ? span->n : 0xFFFF;
    for (int32_t first = 0; first < n; first += WINDOW) {
        const int32_t k = n - first < WINDOW ? n - first : WINDOW;
        /* With early depth: only the pieces holding a visible pixel go out, and only
         * the pixels from the first visible one to the last are textured. */
        uint8_t pass[WINDOW];
        int32_t lo = 0, hi = k;
        if (stage->visible) {
            if (stage->visible(stage->visible_user, span, first, k, pass) == 0)
                continue;
            while (!pass[lo])
                lo++;
            while (!pass[hi - 1])
                hi--;
        }
        float rgba[WINDOW][4];
        for (int32_t i = lo; i < hi; i++)
            pgl_frag_span_color(span, first + i, rgba[i]);
        pgl_tex_shade_span_view(stage->unit, &stage->view, &stage->planes, span->x + first + lo,
                                span->y, hi - lo, stage->fb_height, rgba + lo);
        if (fog)
            for (int32_t i = lo; i < hi; i++)
                pgl_frag_fog(&stage->fog, pgl_frag_fog_coord(span, first + i), rgba[i]);
        /* Antialiasing's coverage, after texturing and fog (GL 1.1 section 3.10). */
        if (span->flags & PGL_SPAN_COVERAGE) {
            const float coverage = (float)PGL_SPAN_COVERAGE_OF(span->flags) / 255.0f;
            for (int32_t i = lo; i < hi; i++)
                rgba[i][3] *= coverage;
        }
        for (int32_t piece = lo - lo % PGL_SPAN_MAX_PIXELS; piece < hi;
             piece += PGL_SPAN_MAX_PIXELS) {
            const int32_t m = k - piece < PGL_SPAN_MAX_PIXELS ? k - piece : PGL_SPAN_MAX_PIXELS;
            int any = !stage->visible;
            for (int32_t i = 0; i < m; i++) {
                const int32_t j = piece + i;
                if (j < lo || j >= hi || (stage->visible && !pass[j])) {
                    memset(out.px[i], 0, 4); /* fails the depth test: never written */
                    continue;
                }
                any = 1;
                for (int ch = 0; ch < 4; ch++)
                    out.px[i][ch] = pgl_frag_ubyte(rgba[j][ch]);
            }
            if (!any)
                continue;
            out.flags = PGL_SPAN_PIXELS_FLAGS(first + piece);
            stage->next(stage->next_user, &out);
        }
    }
}
