/* display.h: the frame end and the display side: frame files, the final PNG, the image
 * stream to pgl-view and its input. The one file of the plume that differs between the
 * PGL build and the Mesa build (which has no stream, no frame pattern and one rank). */
#ifndef PLUME_DISPLAY_H
#define PLUME_DISPLAY_H

#include "draw.h"

typedef struct plume_display_options {
    const char *frames;  /* file-name pattern for every frame (PGL's pglOutputPattern) */
    const char *listen;  /* address for pgl-view (pglListen) */
    const char *codec;   /* rle, zlib or lz4 */
} plume_display_options;

/* Sets up what the options ask for, collectively (every rank calls it, after the
 * context is current). Returns 0, or -1 with the reason printed by rank 0. */
int plume_display_setup(const plume_display_options *o, int rank);

/* Ends this step's frame: glFinish, or, with png set, the frame written to that PNG.
 * buf is the context's colour buffer (RGBA, bottom row first). *render gets the seconds
 * the frame end spent drawing the image into the buffer, *display the rest of it: frame
 * files, the final PNG and the stream. Returns 0, or -1 when the PNG was not written. */
int plume_frame_end(const char *png, const unsigned char *buf, int width, int height,
                    double *render, double *display);

/* Applies the viewer's events that arrived at earlier frame ends (the same on every
 * rank): drags turn the view, the wheel and + / - zoom, R resets, Q or Escape set *quit. */
void plume_poll_events(plume_view *v, int *quit);

/* Which GL this build draws with, for the report. */
const char *plume_gl_name(void);

#endif
