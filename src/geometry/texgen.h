/* Texture coordinate generation (GL 1.1 section 2.10.4): the s, t, r, q a vertex gets
 * from its position and normal when GL_TEXTURE_GEN_S/T/R/Q are enabled.
 *
 * Pure: the state is the pgl_texgen record glTexGen fills in; pgl_texgen_vertex
 * generates the enabled coordinates of one vertex before the texture matrix is applied
 * (the caller applies it, and keeps the current texture coordinate for the others).
 *
 * Conventions: matrices column-major (element (row r, column c) at [c * 4 + r]); planes
 * are (p1, p2, p3, p4) as glTexGen takes them; the arithmetic is float in the order of
 * Mesa's fixed-function vertex program (main/ffvertex_prog.c), which the reference
 * images come from. */
#ifndef PGL_GEOMETRY_TEXGEN_H
#define PGL_GEOMETRY_TEXGEN_H

#include <GL/gl.h>

typedef struct pgl_texgen {
    unsigned enabled;           /* bit i: GL_TEXTURE_GEN_S + i (S, T, R, Q) */
    GLenum mode[4];             /* GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP (R and Q:
                                   not SPHERE_MAP) */
    float object_plane[4][4];
    float eye_plane[4][4];      /* as stored: already multiplied by the inverse modelview
                                   current at glTexGen */
} pgl_texgen;

/* Initial state (2.10.4): S object plane (1,0,0,0), T (0,1,0,0), R and Q zero; eye planes
 * the same; modes EYE_LINEAR; nothing enabled. */
void pgl_texgen_init(pgl_texgen *g);

/* The eye plane a glTexGen(GL_EYE_PLANE, p) call stores, given the modelview matrix
 * current then: p times its inverse (the identity's when it is singular, as Mesa does). */
void pgl_texgen_eye_plane(const float modelview[16], const float p[4], float out[4]);

/* Generates the enabled coordinates of one vertex into tex[] (the others keep the values
 * tex[] holds, the current texture coordinate's): obj = object coordinates, eye = eye
 * coordinates, eye_normal = the normal in eye coordinates as lighting uses it
 * (normalized or rescaled as GL_NORMALIZE and GL_RESCALE_NORMAL_EXT say). Sphere mapping
 * reflects the unit vector from the eye to the vertex (eye x, y, z normalized) about that
 * normal. Where GL leaves the result undefined (a vertex at the eye, a reflection
 * straight back at the viewer), the unit vector is zero and s, t are 1/2. */
void pgl_texgen_vertex(const pgl_texgen *g, const float obj[4], const float eye[4],
                       const float eye_normal[3], float tex[4]);

#endif
