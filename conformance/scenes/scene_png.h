/* Writing a scene's picture as a PNG file.
 *
 * The scenes are ordinary OSMesa programs: they render into a buffer they allocated
 * themselves and hand that buffer here, exactly as an application would save its frame.
 * Nothing here knows about GL, so one compiled copy serves the Mesa and the PGL builds.
 */
#ifndef SCENE_PNG_H
#define SCENE_PNG_H

#include <stddef.h>

/* Writes an 8-bit RGBA picture of width x height to path.
 * pixels: row r starts at pixels + r * row_stride and holds width * 4 bytes R,G,B,A.
 * bottom_up: nonzero when row 0 is the bottom of the picture (GL's window
 * convention); PNG rows run top to bottom, so such rows are written in reverse.
 * Under mpirun every rank runs the whole program; rank 0 writes path itself and any
 * other rank writes path.rankK, so that ranks never race on one file.
 * Returns 0 on success, -1 (with a message on stderr) on failure. */
int scene_png_write_rgba(const char *path, int width, int height,
                         const unsigned char *pixels, size_t row_stride, int bottom_up);

/* Rank of this process as reported by a common MPI launcher's environment, or 0. */
int scene_png_launcher_rank(void);

#endif
