/* The image stream's rendering side (docs/architecture.md, stage 7, Crockett 1994, section 5): at each
 * frame end every rank codes its own rows (codec/codec.h) and rank 0 gathers the
 * segments and writes them to the connected viewers (stream/protocol.h), and hands every
 * rank the input events the viewers sent. */
#ifndef PGL_STREAM_H
#define PGL_STREAM_H

#include <GL/pgl.h>

#include "fragment/fragment.h"

/* The stream's state, the process's (stream/server.h). */
typedef struct pgl_stream_server pgl_stream_server;

/* Called by the frame stage on every rank once the frame's image is complete in the
 * bands. Collective while a stream is active (PGL_LISTEN or pglListen); otherwise it
 * returns at once, touching nothing. */
void pgl_stream_frame_end(pgl_stream_server *server, const pgl_band *band,
                          unsigned long frame);

/* What pglStreamPort and pglGetStreamStats report: the port while the stream is open
 * (else 0), and the counts. */
int pgl_stream_port(const pgl_stream_server *server);
void pgl_stream_stats(const pgl_stream_server *server, PGLstreamstats *stats);

#endif
