/* Symbol visibility for PGL.
 *
 * The library is built with -fvisibility=hidden: only functions marked PGL_API (the GL,
 * GLU, OSMesa and pgl.h entry points) are exported from libpgl.so. Internal functions
 * shared across files carry a stage prefix (pgl_raster_, pgl_frag_, ...) and no mark. */
#ifndef PGL_VISIBILITY_H
#define PGL_VISIBILITY_H

#define PGL_API __attribute__((visibility("default")))

#endif
