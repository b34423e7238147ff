/* The types the entry table (api/entries.def) needs: the public headers, and one-token
 * names for the return types that are pointers, so that a row's return type can be
 * pasted into a macro name (api/stubs.c picks each stub's return value that way). */
#ifndef PGL_API_ENTRY_TYPES_H
#define PGL_API_ENTRY_TYPES_H

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

typedef const GLubyte *pgl_cstring;
typedef GLUnurbs *pgl_nurbs_ptr;
typedef GLUquadric *pgl_quadric_ptr;
typedef GLUtesselator *pgl_tess_ptr;

#endif
