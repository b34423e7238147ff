/* The geometry stage: recorded primitives to window-space points, lines and triangles
 * handed to the rasterizer (docs/architecture.md, stage 3, object parallelism).
 *
 * Pure: it reads a draw state and recorded vertices, and emits spans through a sink. Per
 * primitive it transforms vertices to clip space, decomposes the GL primitive into
 * triangles / segments / points in the order Mesa's draw module uses (so that
 * interpolation and provoking vertices agree with Mesa), lights them (geometry/lighting.h),
 * clips in homogeneous space, maps to the viewport, culls, chooses the lit colour of the
 * facing, applies the polygon mode, and rasterizes; or, in GL_SELECT and GL_FEEDBACK,
 * hands the window-space points, segments and triangles to a feedback hook instead
 * (pgl_geometry_feedback, select/select.h). */
#ifndef PGL_GEOMETRY_H
#define PGL_GEOMETRY_H

#include "geometry/clip.h"
#include "geometry/lighting.h"
#include "raster/raster.h"
#include "record/stream.h"

/* Selection and feedback (select/select.h): where the window-space points, segments
 * and triangles go instead of the rasterizer. Vertices are as the rasterizer would get
 * them (y up, z through glDepthRange, the colour of the facing), but with the vertex's
 * own texture coordinates when texturing is off, and the triangles in the order and
 * orientation Mesa's draw pipeline hands them on: a quad as (a, b, d), (b, c, d), a
 * polygon as (i+1, i+2, 0), a clipped triangle as (c[i-1], c[i], c[0]). reset: the line
 * stipple counter started again at this segment (5.3's GL_LINE_RESET_TOKEN). */
typedef struct pgl_geometry_feedback {
    void (*point)(void *user, const pgl_wvertex *v);
    void (*line)(void *user, const pgl_wvertex *a, const pgl_wvertex *b, int reset);
    void (*triangle)(void *user, const pgl_wvertex *a, const pgl_wvertex *b,
                     const pgl_wvertex *c);
    void *user;
} pgl_geometry_feedback;

/* What one draw state means for the geometry stage, derived once per state change. */
typedef struct pgl_geometry_setup {
    const pgl_draw_state *state;
    int32_t fb_height;          /* framebuffer rows (the y-down mapping needs them) */
    float mvp[16];              /* projection * modelview */
    int need_eye;               /* clip planes, lighting or fog need eye coordinates */
    float vp_scale[3], vp_offset[3]; /* viewport mapping of normalized device coordinates */
    pgl_clip_config clip;
    pgl_raster_params raster;   /* clip rectangle, sizes; key and flags set per primitive */
    int flat;                   /* GL_FLAT */
    int cull_front, cull_back;  /* which facings are discarded */
    int lighting;               /* GL_LIGHTING: colours from pgl_light_vertex */
    int two_side;               /* back-facing polygons take the back colour */
    int fog;                    /* GL_FOG: vertices carry the fog coordinate */
    pgl_light_setup light;      /* with lighting */
    /* Texturing (state->texture.sampler.levels set): vertices carry texture coordinates,
     * generated where texgen says, transformed by the texture matrix unless it is the
     * identity; sphere maps need the eye-space normal (normal_matrix, normalized under
     * GL_NORMALIZE as lighting does). */
    int textured;
    int texture_matrix;
    int texgen_normal;
    int normalize;
    float normal_matrix[9];
    /* Early depth for textured primitives (texture/stage.h): set by a frame that can
     * know, NULL otherwise. */
    int32_t (*tex_visible)(const void *user, const pgl_span *span, int32_t first, int32_t n,
                           uint8_t *pass);
    const void *tex_visible_user;
    /* Selection and feedback: set after pgl_geometry_setup_init, NULL to rasterize. */
    const pgl_geometry_feedback *feedback;
} pgl_geometry_setup;

/* Derives the setup for drawing with state into a width x height framebuffer. */
void pgl_geometry_setup_init(pgl_geometry_setup *setup, const pgl_draw_state *state,
                             int width, int height);

/* A primitive of count vertices is made of units: points, segments (a loop's closing
 * one included), triangles, quads, or one whole polygon. The number of them. */
uint32_t pgl_geometry_units(GLenum mode, uint32_t count);

/* Vertices per unit of an independent primitive type (points, lines, triangles, quads:
 * unit i is vertices [i * k, i * k + k)), 0 for connected ones (strips, fans, loops,
 * polygons), whose units share vertices. */
uint32_t pgl_geometry_unit_vertices(GLenum mode);

/* Draws units [first_unit, first_unit + unit_count) of one recorded primitive (a share
 * of a large primitive can go to each rank); every span carries (segment, order). */
void pgl_geometry_primitive(const pgl_geometry_setup *setup, GLenum mode,
                            const pgl_rvertex *vertices, uint32_t count, uint32_t first_unit,
                            uint32_t unit_count, uint32_t segment, uint32_t order,
                            pgl_span_sink sink, void *user);

#endif
