/* GL state, grouped as the GL 1.1 attribute groups group it (specification, table 6.x),
 * so that a snapshot or a future glPushAttrib is a plain struct copy.
 *
 * Conventions: matrices are column-major float[16] as GL stores them; colours are floats
 * in [0, 1] (clamped where GL clamps); enums keep the GL token the application gave. */
#ifndef PGL_CONTEXT_STATE_H
#define PGL_CONTEXT_STATE_H

#include <GL/gl.h>
#include <stdint.h>

#include "geometry/texgen.h"

#define PGL_MAX_MODELVIEW_DEPTH 32
#define PGL_MAX_PROJECTION_DEPTH 32
#define PGL_MAX_TEXTURE_DEPTH 10
#define PGL_MAX_CLIP_PLANES 6
#define PGL_MAX_VIEWPORT 16384
#define PGL_SUBPIXEL_BITS 8
#define PGL_MAX_LIGHTS 8

/* GL_CURRENT_BIT: the attributes the next vertex takes. */
typedef struct pgl_current_state {
    float color[4];
    float normal[3];
    float texcoord[4];
    GLboolean edge_flag;
    /* Colour index (glIndex): kept and queried in an RGBA context, read by nothing. */
    float index;
} pgl_current_state;

/* GL_VIEWPORT_BIT. */
typedef struct pgl_viewport_state {
    GLint x, y;
    GLsizei width, height;
    double near_val, far_val;   /* glDepthRange, clamped to [0, 1] */
} pgl_viewport_state;

/* GL_TRANSFORM_BIT. */
typedef struct pgl_transform_state {
    GLenum matrix_mode;
    double clip_plane[PGL_MAX_CLIP_PLANES][4];  /* eye space, as glGetClipPlane returns */
    unsigned clip_enabled;                      /* bit i: GL_CLIP_PLANEi */
    GLboolean normalize;                        /* GL_NORMALIZE */
    GLboolean rescale_normal;   /* GL_RESCALE_NORMAL_EXT: EXT_rescale_normal puts it in
                                 * GL_TRANSFORM_BIT and GL_ENABLE_BIT, as GL_NORMALIZE */
} pgl_transform_state;

/* GL_POINT_BIT, GL_LINE_BIT. */
typedef struct pgl_point_state {
    float size;
    GLboolean smooth;          /* GL_POINT_SMOOTH (raster/smooth_area.c) */
} pgl_point_state;
typedef struct pgl_line_state {
    float width;
    /* Line stipple (GL 1.1 section 3.4.2): GL_LINE_STIPPLE, the pattern and the repeat
     * factor, clamped to [1, 256] when given. */
    GLboolean stipple_enabled;
    GLint stipple_pattern;     /* 16 bits, kept as a GLint for glGet */
    GLint stipple_factor;
    GLboolean smooth;          /* GL_LINE_SMOOTH (raster/smooth.c) */
} pgl_line_state;

/* GL_POLYGON_BIT. */
typedef struct pgl_polygon_state {
    GLboolean cull_enabled;
    GLenum cull_face;           /* GL_FRONT, GL_BACK, GL_FRONT_AND_BACK */
    GLenum front_face;          /* GL_CCW, GL_CW */
    GLenum mode_front, mode_back; /* GL_POINT, GL_LINE, GL_FILL */
    /* Polygon offset (3.5.5) and the polygon stipple's enable (3.5.2). */
    float offset_factor, offset_units;
    GLboolean offset_fill, offset_line, offset_point;
    GLboolean stipple_enabled;
    GLboolean smooth;           /* GL_POLYGON_SMOOTH (raster/smooth_area.c) */
} pgl_polygon_state;

/* GL_POLYGON_STIPPLE_BIT: the 32 x 32 pattern, row r (window y mod 32) in rows[r], bit
 * b of it for window x mod 32 = b (bit 0 the leftmost pixel). */
typedef struct pgl_polygon_stipple_state { uint32_t rows[32]; } pgl_polygon_stipple_state;

/* GL_LIGHTING_BIT: the shade model, kept apart because unlit primitives need it too. */
typedef struct pgl_shading_state { GLenum shade_model; } pgl_shading_state;

/* One light source (GL 1.1 table 6.10). position and spot_direction are in eye
 * coordinates: glLight transforms them by the modelview matrix current at the call. */
typedef struct pgl_light {
    float ambient[4], diffuse[4], specular[4];
    float position[4];
    float spot_direction[3];
    float spot_exponent;        /* [0, 128] */
    float spot_cutoff;          /* [0, 90] or 180 */
    float attenuation[3];       /* constant, linear, quadratic; each >= 0 */
    GLboolean enabled;          /* GL_LIGHTi */
} pgl_light;

/* One face's material (GL 1.1 table 6.9). Index 0 is the front face, 1 the back. */
typedef struct pgl_material {
    float ambient[4], diffuse[4], specular[4], emission[4];
    float shininess;            /* [0, 128] */
    float color_indexes[3];     /* accepted and queryable; PGL has no colour-index mode */
} pgl_material;

/* The rest of GL_LIGHTING_BIT. */
typedef struct pgl_lighting_state {
    GLboolean enabled;          /* GL_LIGHTING */
    pgl_light light[PGL_MAX_LIGHTS];
    float model_ambient[4];
    GLboolean local_viewer, two_side;
    pgl_material material[2];
    GLboolean color_material;   /* GL_COLOR_MATERIAL */
    GLenum color_material_face; /* GL_FRONT, GL_BACK, GL_FRONT_AND_BACK */
    GLenum color_material_mode; /* GL_EMISSION, GL_AMBIENT, ... GL_AMBIENT_AND_DIFFUSE */
} pgl_lighting_state;

/* GL_FOG_BIT. color is clamped to [0, 1] as given. */
typedef struct pgl_fog_state {
    GLboolean enabled;          /* GL_FOG */
    GLenum mode;                /* GL_LINEAR, GL_EXP, GL_EXP2 */
    float density, start, end, index;
    float color[4];
} pgl_fog_state;

/* GL_SCISSOR_BIT. */
typedef struct pgl_scissor_state {
    GLboolean enabled;
    GLint x, y;
    GLsizei width, height;
} pgl_scissor_state;

/* GL_DEPTH_BUFFER_BIT. */
typedef struct pgl_depth_state {
    GLboolean test;
    GLenum func;
    GLboolean mask;
    double clear;               /* clamped to [0, 1] */
} pgl_depth_state;

/* The colour operations of GL 1.1 sections 4.1.3, 4.1.6, 4.1.7 and 4.2.1 (alpha test,
 * blending, logic op, draw buffer): part of GL_COLOR_BUFFER_BIT, and what a draw state
 * carries to the fragment stage. Six 32-bit fields, then four GLboolean enables: no
 * padding, so the struct compares as bytes. */
typedef struct pgl_color_ops_state {
    GLenum alpha_func;          /* GL_NEVER ... GL_ALWAYS */
    float alpha_ref;            /* clamped to [0, 1] */
    GLenum blend_src, blend_dst;
    GLenum logic_op;            /* GL_CLEAR ... GL_SET */
    GLenum draw_buffer;         /* GL_FRONT ... GL_NONE, as given */
    GLboolean alpha_test;       /* GL_ALPHA_TEST */
    GLboolean blend;            /* GL_BLEND */
    GLboolean color_logic_op;   /* GL_COLOR_LOGIC_OP */
    GLboolean index_logic_op;   /* GL_LOGIC_OP = GL_INDEX_LOGIC_OP: kept, no effect in RGBA */
} pgl_color_ops_state;

/* GL_COLOR_BUFFER_BIT. */
typedef struct pgl_color_state {
    float clear[4];             /* clamped to [0, 1] */
    GLboolean mask[4];
    GLboolean dither;           /* accepted and queryable; 8-bit output needs no dither */
    /* Blending, alpha test, logic op, draw buffer (api/blend.c, api/draw_buffer.c) and
     * the colour-index values an RGBA context keeps (api/color_index.c). */
    pgl_color_ops_state ops;
    GLuint index_mask;          /* glIndexMask */
    float index_clear;          /* glClearIndex, stored as Mesa does: an integer */
} pgl_color_state;

/* GL_HINT_BIT. */
typedef struct pgl_hint_state {
    GLenum perspective_correction, point_smooth, line_smooth, polygon_smooth, fog;
} pgl_hint_state;

/* GL_TEXTURE_BIT, and the texture enables of GL_ENABLE_BIT. The bound objects live in
 * the context's texture table (texture/object.h); their parameters are per object. */
typedef struct pgl_texture_state {
    GLboolean enabled_1d, enabled_2d;   /* GL_TEXTURE_1D, GL_TEXTURE_2D */
    GLuint binding_1d, binding_2d;      /* 0: the default object of the target */
    GLenum env_mode;                    /* GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE */
    float env_color[4];                 /* clamped to [0, 1] */
    pgl_texgen gen;                     /* glTexGen, GL_TEXTURE_GEN_S ... Q */
} pgl_texture_state;

/* GL_LIST_BIT. */
typedef struct pgl_list_state { GLuint base; } pgl_list_state;

/* glPixelStore, one set for packing (glReadPixels) and one for unpacking. */
typedef struct pgl_pixel_store {
    GLboolean swap_bytes, lsb_first;
    GLint row_length, skip_rows, skip_pixels, alignment;
} pgl_pixel_store;

/* GL_STENCIL_BUFFER_BIT (GL 1.1 table 6.15). func_ref is clamped to [0, 255] when given
 * where it is used (section 4.1.4); the masks keep all 32 bits the application gave, as
 * glGet answers them. */
typedef struct pgl_stencil_state {
    GLboolean test;             /* GL_STENCIL_TEST */
    GLenum func;                /* GL_NEVER ... GL_ALWAYS */
    GLint ref;
    GLuint value_mask, write_mask;
    GLenum fail, zfail, zpass;  /* GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT */
    GLint clear;                /* glClearStencil, as given (masked when used) */
} pgl_stencil_state;

/* GL_EVAL_BIT (GL 1.1 table 6.22), evaluators (api/eval_*.c): the map enables, bit t
 * of map1 / map2 for target GL_MAP1_COLOR_4 + t / GL_MAP2_COLOR_4 + t (they are in
 * GL_ENABLE_BIT too), GL_AUTO_NORMAL, and the grids of glMapGrid. The control points
 * are in no attribute group: they live in the context (context/eval_maps.h). */
typedef struct pgl_eval_state {
    unsigned map1, map2;
    GLboolean auto_normal;
    GLint grid1_n;              /* glMapGrid1: segments, and the domain u1, u2 */
    float grid1_u[2];
    GLint grid2_n[2];           /* glMapGrid2: un, vn; then u1, u2, v1, v2 */
    float grid2_domain[4];
} pgl_eval_state;
/* The current raster position (GL 1.1 section 2.12), part of GL_CURRENT_BIT:
 * computed when glRasterPos is called (geometry/raster_pos.h), so that glGet answers
 * at once. window: x, y, z in window coordinates (z through glDepthRange) and the
 * fourth value as glGet reports it (see raster_pos.h); color, tex: the associated data
 * of the raster position; distance: from the eye to the position. */
typedef struct pgl_raster_state {
    float window[4];
    float color[4];
    float tex[4];
    float distance;
    float index;
    GLboolean valid;
} pgl_raster_state;

/* GL_PIXEL_MODE_BIT's pixel rectangle state (api/pixel_transfer.c): glPixelZoom and
 * glPixelTransfer (GL 1.1 table 6.17); then the ten glPixelMap tables. Map k is
 * GL_PIXEL_MAP_I_TO_I + k; its values are kept as the floats glPixelMapfv would give
 * (integer forms converted as section 3.6.3 says), size[k] of them. */
#define PGL_MAX_PIXEL_MAP 256
#define PGL_PIXEL_MAPS 10
typedef struct pgl_pixel_state {
    float zoom_x, zoom_y;
    GLboolean map_color, map_stencil;
    GLint index_shift, index_offset;
    float scale[4], bias[4];    /* red, green, blue, alpha */
    float depth_scale, depth_bias;
} pgl_pixel_state;

/* The pixel maps belong to no attribute group (GL 1.1 table 6.18; Mesa's glPopAttrib
 * leaves them too, probe.raster_pixels). */
typedef struct pgl_pixel_maps_state {
    GLint size[PGL_PIXEL_MAPS];
    float map[PGL_PIXEL_MAPS][PGL_MAX_PIXEL_MAP];
} pgl_pixel_maps_state;

/* All user-visible server state that a snapshot captures. */
typedef struct pgl_gl_state {
    pgl_current_state current;
    pgl_viewport_state viewport;
    pgl_transform_state transform;
    pgl_point_state point;
    pgl_line_state line;
    pgl_polygon_state polygon;
    pgl_shading_state shading;
    pgl_lighting_state lighting;
    pgl_fog_state fog;
    pgl_scissor_state scissor;
    pgl_depth_state depth;
    pgl_color_state color;
    pgl_hint_state hint;
    pgl_list_state list;
    pgl_texture_state texture;
    /* GL_PIXEL_MODE_BIT's read buffer (api/draw_buffer.c). */
    GLenum read_buffer;
    pgl_stencil_state stencil;
    pgl_polygon_stipple_state polygon_stipple;
    /* Evaluators (api/eval_*.c). */
    pgl_eval_state eval;
    /* GL_ACCUM_BUFFER_BIT: glClearAccum's value, clamped to [-1, 1] (api/accum.c). */
    float accum_clear[4];
    /* Raster position and pixel rectangles (api/raster_pos.c, api/pixel_transfer.c). */
    pgl_raster_state raster;
    pgl_pixel_state pixel;
    pgl_pixel_maps_state pixel_maps;
} pgl_gl_state;

void pgl_state_init(pgl_gl_state *state, int width, int height);
/* Initial lighting and fog state (context/lighting_state.c), called by pgl_state_init. */
void pgl_lighting_state_init(pgl_lighting_state *lighting);
void pgl_fog_state_init(pgl_fog_state *fog);
/* Initial raster position and pixel rectangle state (api/pixel_transfer.c). */
void pgl_pixel_state_init(pgl_gl_state *state);

#endif
