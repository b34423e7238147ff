/* Fixed-function lighting (GL 1.1 section 2.13): the colour of a vertex from its eye
 * position, its normal, its colour and the lighting state.
 *
 * Pure: a pgl_light_setup is derived once per draw state (pgl_light_setup_init) and
 * holds what does not change from vertex to vertex: the normal matrix, each enabled
 * light's position or direction, spot cone and attenuation, the products of light and
 * material colours, and the half vector of directional lights under an infinite viewer.
 * pgl_light_vertex then lights one vertex, for the front face and, with two-sided
 * lighting, the back face (reversed normal, back material); triangle setup picks one
 * by the window-space facing.
 *
 * Conventions: eye coordinates (the viewer at the origin looking down -z); colours are
 * RGBA floats, clamped to [0, 1] on output as section 2.13.9 requires. */
#ifndef PGL_GEOMETRY_LIGHTING_H
#define PGL_GEOMETRY_LIGHTING_H

#include "context/state.h"

/* One enabled light, derived. */
typedef struct pgl_light_eval {
    int positional;             /* w != 0: position[] is a point, else a unit direction */
    int spot;                   /* cutoff != 180 */
    int attenuated;             /* attenuation other than (1, 0, 0), positional only */
    float position[3];
    float half[3];              /* directional light, infinite viewer: the half vector */
    float spot_direction[3];    /* unit */
    float cos_cutoff, spot_exponent;
    float attenuation[3];
    float ambient[3], diffuse[3], specular[3];  /* the light's own colours */
    float prod[2][3][3];        /* [face][ambient, diffuse, specular][rgb]: light x material */
} pgl_light_eval;

typedef struct pgl_light_setup {
    int faces;                  /* 1, or 2 with two-sided lighting */
    int local_viewer, normalize;
    int need_half;              /* some face may have a specular colour: h is needed */
    float normal_matrix[9];     /* column-major 3x3 */
    unsigned tracked[2];        /* per face: PGL_LIGHT_TRACK_* taken from the vertex colour */
    pgl_material material[2];
    float model_ambient[3];
    float scene[2][3];          /* emission + model ambient x material ambient */
    int count;
    pgl_light_eval light[PGL_MAX_LIGHTS];
} pgl_light_setup;

enum {
    PGL_LIGHT_TRACK_AMBIENT = 1u << 0,
    PGL_LIGHT_TRACK_DIFFUSE = 1u << 1,
    PGL_LIGHT_TRACK_SPECULAR = 1u << 2,
    PGL_LIGHT_TRACK_EMISSION = 1u << 3,
};

/* Derives the setup from a lighting state, the modelview matrix primitives are drawn
 * with (for normals), GL_NORMALIZE and GL_RESCALE_NORMAL_EXT. */
void pgl_light_setup_init(pgl_light_setup *setup, const pgl_lighting_state *lighting,
                          const float modelview[16], int normalize, int rescale);

/* Lights one vertex. eye: eye coordinates; normal: object coordinates (transformed
 * here); color: the vertex's colour, for parameters that track it under
 * GL_COLOR_MATERIAL; material: NULL for the setup's own, or a material pair set
 * between glBegin and glEnd. front gets the front colour; back (with two faces) the back
 * colour. Either may be NULL: only the other face is lit. */
void pgl_light_vertex(const pgl_light_setup *setup, const float eye[4], const float normal[3],
                      const float color[4], const pgl_material material[2], float front[4],
                      float back[4]);

#endif
