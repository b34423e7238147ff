/* Lighting state that other entry points touch (see api/lighting.c): colour-material
 * tracking of the current colour, and glMaterial between glBegin and glEnd. */
#ifndef PGL_API_LIGHTING_H
#define PGL_API_LIGHTING_H

#include "context/context.h"

/* The current colour changed, or GL_COLOR_MATERIAL was just enabled: the tracked
 * material parameters take the current colour (GL 1.1 section 2.13.3). */
void pgl_lighting_track_color(pgl_context *ctx);

/* glBegin: no material has been set inside this primitive yet. */
void pgl_lighting_begin(pgl_context *ctx);

/* glEnd, after the primitive is recorded: hands the materials set inside it to the
 * state it is drawn with, and makes the next primitive capture the new material. */
void pgl_lighting_end(pgl_context *ctx);

#endif
