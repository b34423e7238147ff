/* Spans: the unit of work between rasterization setup and the fragment stage.
 *
 * A span is the part of one primitive that lies on one scanline: a run of n pixels
 * starting at (x, y), with the values of the interpolated attributes at the first pixel's
 * centre and their per-pixel steps along x. It is also PGL's wire format: the exchange
 * sends spans, not pixels, to the rank that owns row y (docs/architecture.md, stage 5), so the
 * struct is plain old data with fixed-width fields and no pointers.
 *
 * Conventions: window coordinates, y up (row 0 is the bottom row), pixel (x, y) has its
 * centre at (x + 0.5, y + 0.5). Depth is window z in [0, 1] before conversion to the
 * depth buffer's fixed-point format. Colour is in [0, 1] per channel.
 *
 * Perspective: when PGL_SPAN_PERSPECTIVE is set, c[] and dc[] interpolate colour / w_clip
 * and q, dq interpolate 1 / w_clip; the colour at pixel i is
 *     (c + i * dc) / (q + i * dq).
 * Without the flag, colour at pixel i is c + i * dc and q is unused. Values at pixel i are
 * always evaluated as start + i * step (never by repeated addition) so that the result of
 * a pixel does not depend on where its span happens to begin. Under PGL_SPAN_FLAT the
 * colour is c[] for every pixel and dc[] is zero.
 *
 * Pixel spans (PGL_SPAN_PIXELS): a textured primitive's colours are computed where it is
 * rasterized (texture/stage.c), so its spans carry them instead of interpolants. A span
 * of n pixels becomes pieces with the same key, x, n, z and dz; a piece carries pixels
 * [first, first + PGL_SPAN_MAX_PIXELS) of it (fewer at its end), first being
 * PGL_SPAN_PIXELS_FIRST(flags), px[i - first] the final RGBA8 colour of pixel i (after
 * the texture environment and fog, as the fragment stage would have written it). So
 * depth is still z + i dz for the span's own i, and 80 bytes carry 12 pixels: the wire
 * format and the exchange stay those of every other span. */
#ifndef PGL_RASTER_SPAN_H
#define PGL_RASTER_SPAN_H

#include <stdint.h>

enum {
    PGL_SPAN_PERSPECTIVE = 1u << 0,
    PGL_SPAN_FLAT = 1u << 1,
    PGL_SPAN_FOG = 1u << 2,     /* f, df carry the fog coordinate (see below) */
    PGL_SPAN_PIXELS = 1u << 3,  /* px[] carries the pixels' colours (see above) */
    /* Antialiasing of a textured primitive (raster/smooth.c): the span's pixels are
     * covered PGL_SPAN_COVERAGE_OF(flags) / 255, which the texture stage multiplies into
     * their alpha after the texture environment (GL 1.1 section 3.10). Never on a span
     * that leaves the texture stage, so never on the wire. */
    PGL_SPAN_COVERAGE = 1u << 4,
    /* glDrawPixels of depth or stencil values (pixels/pixel_rect.c), pieces as pixel
     * spans (PGL_SPAN_PIXELS_FIRST gives first): with PGL_SPAN_DEPTHS, pixel i of
     * [first, first + 11) has depth zs[i - first] and the finished colour zc (the
     * raster colour's, the same for all);
     * with PGL_SPAN_STENCILS, pixel i writes stencil value sv[i - first] (GL 1.1
     * section 4.3.1: through the stencil write mask, no other fragment operation). */
    PGL_SPAN_DEPTHS = 1u << 5,
    PGL_SPAN_STENCILS = 1u << 6,
};

#define PGL_SPAN_COVERAGE_OF(flags) (((uint32_t)(flags) >> 8) & 0xFFu)
#define PGL_SPAN_COVERAGE_FLAGS(c255) (PGL_SPAN_COVERAGE | ((uint32_t)(c255) << 8))

#define PGL_SPAN_MAX_PIXELS 12
#define PGL_SPAN_MAX_DEPTHS 11 /* a depth span's pixels: 11 depths and a colour */
#define PGL_SPAN_PIXELS_FIRST(flags) ((uint32_t)(flags) >> 16)
#define PGL_SPAN_PIXELS_FLAGS(first) (PGL_SPAN_PIXELS | ((uint32_t)(first) << 16))

typedef struct pgl_span {
    int32_t y;          /* row */
    int32_t x;          /* first pixel */
    int32_t n;          /* pixel count, >= 1 */
    uint32_t segment;   /* stretch of the frame between cooperative events */
    uint32_t order;     /* the primitive's place in the frame: spans are applied in
                         * increasing (segment, order), see exchange/exchange.h */
    uint32_t flags;     /* PGL_SPAN_* */
    float z, dz;        /* window depth at the first pixel, step per pixel */
    union {
        struct {
            float q, dq;        /* 1 / w_clip (only with PGL_SPAN_PERSPECTIVE) */
            float c[4], dc[4];  /* RGBA (divided by w_clip under PGL_SPAN_PERSPECTIVE) */
            float f, df;        /* fog coordinate under PGL_SPAN_FOG, interpolated like
                                 * colour but also under PGL_SPAN_FLAT (then q, dq are set
                                 * for it) */
        };
        uint8_t px[PGL_SPAN_MAX_PIXELS][4]; /* under PGL_SPAN_PIXELS */
        struct {
            float zs[PGL_SPAN_MAX_DEPTHS];  /* under PGL_SPAN_DEPTHS */
            uint8_t zc[4];
        };
        uint8_t sv[PGL_SPAN_MAX_PIXELS];    /* under PGL_SPAN_STENCILS */
    };
} pgl_span;

_Static_assert(sizeof(pgl_span) == 80, "a span is 80 bytes on the wire (docs/architecture.md)");

/* A vertex after geometry: window coordinates and the attributes the rasterizer
 * interpolates. */
typedef struct pgl_wvertex {
    float x, y, z;      /* window coordinates; z already mapped through glDepthRange */
    float inv_w;        /* 1 / w_clip, for perspective-correct interpolation */
    float c[4];         /* RGBA, clamped to [0, 1] */
    float fog;          /* fog coordinate (used under PGL_SPAN_FOG) */
    float tex[4];       /* texture coordinates s, t, r, q (used with tex_planes) */
} pgl_wvertex;

/* Texture-coordinate planes of a textured primitive, in window space like the attribute
 * planes of raster/fill.h: a(px, py) = a0 + ax (px + 0.5 - ox) + ay (py + 0.5 - oy).
 * s, t and q are the texture coordinates divided by w_clip, so that s / q and t / q at a
 * pixel are its perspective-correct coordinates (w_clip cancels). Lines vary along their
 * major axis only, points not at all, as their other attributes do. */
typedef struct pgl_tex_planes {
    float ox, oy;
    float s0, sx, sy, t0, tx, ty, q0, qx, qy;
} pgl_tex_planes;

/* Everything the rasterizer needs besides the vertices. No GL state here: the geometry
 * stage fills this in from the primitive's recorded state. */
typedef struct pgl_raster_params {
    int32_t clip_x0, clip_y0;   /* inclusive lower-left pixel of the drawable area */
    int32_t clip_x1, clip_y1;   /* exclusive upper-right pixel (framebuffer ∩ scissor) */
    float point_size;           /* glPointSize as given (rounding is the rasterizer's) */
    float line_width;           /* glLineWidth as given */
    uint32_t segment, order;    /* copied into every span */
    uint16_t flags;             /* PGL_SPAN_PERSPECTIVE, PGL_SPAN_FLAT, PGL_SPAN_FOG */
    float flat_color[4];        /* the provoking vertex's colour, used under PGL_SPAN_FLAT */
    /* A textured primitive: where the rasterizer leaves its texture planes before the
     * first span goes to the sink, which reads them (texture/stage.c); NULL otherwise. */
    pgl_tex_planes *tex_planes;
    /* Filled triangles only (lines and points ignore both): the polygon stipple, 32 rows
     * of 32 bits (bit x mod 32 of row y mod 32 set: pixel (x, y) is drawn), NULL when
     * off; and the polygon offset added to every pixel's depth. */
    const uint32_t *stipple_rows;
    float depth_offset;
    /* Antialiasing (raster/smooth.c): PGL_RASTER_SMOOTH_* of the primitives drawn with
     * coverage in alpha (GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_POLYGON_SMOOTH). */
    uint8_t smooth;
} pgl_raster_params;

enum { PGL_RASTER_SMOOTH_POINTS = 1u << 0, PGL_RASTER_SMOOTH_LINES = 1u << 1,
       PGL_RASTER_SMOOTH_POLYGONS = 1u << 2 };

/* Where spans go. The one-rank frame applies them to the framebuffer at once; the
 * parallel frame packs them into messages for the owning rank. */
typedef void (*pgl_span_sink)(void *user, const pgl_span *span);

#endif
