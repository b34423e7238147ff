/* The image stream's rendering side (DESIGN.md stage 7, the paper's section 5): at each
 * frame end every rank codes its own rows (codec/codec.h) and rank 0 gathers the
 * segments and writes them to the connected viewers (stream/protocol.h), and hands every
 * rank the input events the viewers sent. */
#ifndef PGL_STREAM_H
#define PGL_STREAM_H

#include "fragment/fragment.h"

/* Called by the frame stage on every rank once the frame's image is complete in the
 * bands. Collective while a stream is active (PGL_LISTEN or pglListen); otherwise it
 * returns at once, touching nothing. */
void pgl_stream_frame_end(const pgl_band *band, unsigned long frame);

#endif
