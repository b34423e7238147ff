/* PGL's own API, beside GL 1.1 and OSMesa.
 *
 * Nothing here is needed to run an unchanged GL program: without a call to this API, PGL
 * initialises MPI itself when the program has not, renders with every rank of
 * MPI_COMM_WORLD, and finalises MPI at exit if it initialised it. */
#ifndef PGL_H
#define PGL_H

#include <GL/gl.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PGL_VERSION_MAJOR 0
#define PGL_VERSION_MINOR 1
#define PGL_VERSION_PATCH 0

/* This process's rank and the number of ranks rendering together. Both are valid after
 * the first OSMesaCreateContext (which initialises MPI when needed); before it they
 * report rank 0 of 1. */
GLAPI int GLAPIENTRY pglRank(void);
GLAPI int GLAPIENTRY pglSize(void);

/* No-copy vertex arrays. By GL's rule glDrawArrays and glDrawElements capture the
 * array contents at the call, so PGL copies the elements drawn into the frame's
 * command stream. pglArraysStable(GL_TRUE) is the application's promise that the arrays
 * (and glDrawElements' indices) drawn from stay unchanged and allocated until the frame
 * ends (glFinish, glFlush, glReadPixels): the stream then keeps references to them and
 * copies nothing. Default GL_FALSE; applies to the current context, to draw calls made
 * after it. Display lists are not affected (they always own their vertices). */
GLAPI void GLAPIENTRY pglArraysStable(GLboolean stable);

/* The communicator PGL renders with, when it is not MPI_COMM_WORLD. Call it before the
 * first OSMesaCreateContext, with MPI initialised; PGL duplicates the communicator.
 * Declared when <mpi.h> is included before this header. Returns 0 on success. */
#ifdef MPI_VERSION
GLAPI int GLAPIENTRY pglSetCommunicator(MPI_Comm comm);
#endif

/* Stream modes (docs/parallel.md): with replicated streams every rank issues the same GL
 * calls and each processes a share of the primitives; the image is the same on every
 * rank and equals one rank's. With partitioned streams each rank draws its own part of
 * the data; framebuffer and fragment state must be set alike on every rank. Default:
 * replicated when PGL initialised MPI (the program never called it), else partitioned.
 * Environment: PGL_STREAMS=replicated|partitioned. */
#define PGL_REPLICATED 0x9A01
#define PGL_PARTITIONED 0x9A02
GLAPI void GLAPIENTRY pglStreams(GLenum mode);

/* Which rank owns window row y: PGL_INTERLEAVED (y mod p, the default) or PGL_STRIPS
 * (contiguous bands of ceil(H / p) rows). Environment: PGL_ROWS=interleaved|strips. */
#define PGL_INTERLEAVED 0x9A03
#define PGL_STRIPS 0x9A04
GLAPI void GLAPIENTRY pglRowOwnership(GLenum mode);

/* Spans per exchange message (default 512; PGL_MESSAGE_SPANS), and the memory cap of
 * all exchange buffers of a rank, in bytes (default 8 MiB; PGL_EXCHANGE_BYTES). The cap
 * wins: with p ranks a message holds at most cap / (4 p) bytes of spans. */
GLAPI void GLAPIENTRY pglMessageSpans(GLint spans);
GLAPI void GLAPIENTRY pglExchangeBytes(size_t bytes);

/* How spans travel to the rank owning their row: PGL_DIRECT (every rank sends to every
 * other, the default) or PGL_TWO_STEP (Crockett 1994, section 4.7: ranks stand in a grid of
 * about sqrt p x sqrt p, and spans go through the rank in the source's row and the
 * owner's column, so each rank exchanges messages with O(sqrt p) ranks instead of p;
 * below 4 ranks it is direct). The image is the same either way. Takes effect at the
 * next OSMesaMakeCurrent. Environment: PGL_ROUTING=direct|two-step. */
#define PGL_DIRECT 0x9A05
#define PGL_TWO_STEP 0x9A06
GLAPI void GLAPIENTRY pglRouting(GLenum routing);

/* What carries spans with direct routing: PGL_SHARED_MEMORY (the default) when every
 * rank runs on one machine, where a rank writes spans straight into the owner's queue
 * and no message is sent during the frame; it falls back to messages when any rank is
 * elsewhere or the memory cannot be shared. PGL_MESSAGES: MPI messages always. Two-step
 * routing always uses messages. The image is the same either way. Takes effect at the
 * next OSMesaMakeCurrent. Environment: PGL_TRANSPORT=shared|messages. */
#define PGL_SHARED_MEMORY 0x9A07
#define PGL_MESSAGES 0x9A08
GLAPI void GLAPIENTRY pglTransport(GLenum transport);

/* How many primitives (triangles, segments, points, quads) make one batch (default 256;
 * PGL_BATCH). Replicated streams: batches go to the ranks in turn. Partitioned streams:
 * each rank's primitives are cut into batches numbered through its frame, and batch k of
 * rank r is applied in the order k * p + r (so ties in depth resolve in that order). */
GLAPI void GLAPIENTRY pglBatchSize(GLint primitives);

/* Per-frame statistics of this rank (times in seconds). */
typedef struct PGLframestats {
    unsigned long frame;            /* frames ended so far, this one included */
    double record;                  /* from the previous frame's end to this one's start */
    double render;                  /* geometry and rasterization (wall time) */
    double exchange_wait;           /* blocked on the exchange */
    double fragment;                /* applying spans and clears */
    double assembly;                /* gathering the image into the buffer */
    double total;                   /* the frame end, start to finish */
    /* Over shared memory a message is one publication of spans to an owner's queue, and
     * bytes are the spans' (no headers). */
    unsigned long long spans_sent, spans_local, messages_sent, bytes_sent;
    unsigned long long primitives;  /* processed by this rank */
    size_t exchange_bytes;          /* the exchange's memory, fixed */
    size_t framebuffer_bytes;       /* this rank's share of the framebuffer */
    size_t stream_bytes;            /* this frame's recorded commands */
    int message_spans;              /* message length in use */
    size_t texture_bytes;           /* texels of this rank's texture objects, one copy each */
} PGLframestats;

/* The statistics of the last frame ended on this rank. */
GLAPI void GLAPIENTRY pglGetFrameStats(PGLframestats *stats);

/* PGL_STATS=1, or pglStatistics(GL_TRUE): rank 0 prints every frame's figures, each
 * the largest over the ranks, and a summary of the run at exit, like Crockett 1994's
 * table 1. */
GLAPI void GLAPIENTRY pglStatistics(GLboolean print);

/* The debug channel. Every GL error the current context records is told in words:
 * the entry point, the error and the rule of the OpenGL 1.1 specification it breaks,
 * "glMatrixMode: GL_INVALID_ENUM: mode is not GL_MODELVIEW, GL_PROJECTION or
 * GL_TEXTURE (2.10.2)"; so is each diagnostic of PGL's own (which cooperative state
 * disagreed between which ranks, why a file was not written). pglLastMessage returns the
 * latest such text of the current context (the last error's, where glGetError returns
 * the first), or an empty string. PGL_DEBUG=1 prints each one to stderr with the rank.
 * pglDebugCallback sets a function that receives each one on the current context, in
 * the spirit of KHR_debug: error is the GL error, or GL_NO_ERROR for a diagnostic that
 * goes with none; message lives until the next report. NULL removes it. A GL error the
 * callback itself causes is recorded but not reported again. */
GLAPI const char *GLAPIENTRY pglLastMessage(void);
typedef void (GLAPIENTRY *PGLdebugproc)(GLenum error, const char *message, void *user);
GLAPI void GLAPIENTRY pglDebugCallback(PGLdebugproc callback, void *user);

/* Frames to files. pglWriteFrame ends the frame (as glFinish does) and writes it to path,
 * which ends in .png or .ppm (either case) to pick the format: PNG keeps alpha when the
 * context's format has it (OSMESA_RGBA, BGRA, ARGB), else it is RGB; PPM is binary P6,
 * RGB. Rows are written top row first, as image files have them. Collective: every rank
 * calls it, and rank 0's path names the file. Each rank writes its own rows straight to
 * the file (MPI-IO; PNG through a deflate stream made of per-rank pieces), so no rank holds
 * the whole image, however large. PGL creates no directories. Returns GL_TRUE on every
 * rank when the file was written, else GL_FALSE on every rank, with the reason in
 * pglLastMessage().
 *
 * pglOutputPattern(pattern) writes every frame that draws anything, at its end, to a
 * file named by pattern: one integer conversion %d, %Nd or %0Nd takes the frame number
 * (0, 1, 2, ... in the order frames are written), %% is a percent sign, any other
 * conversion is refused, at most 1024 bytes, ending in .png or .ppm; for example
 * "frames/f%05d.png". NULL or "" stops it. Call it on every rank. Returns GL_FALSE for a
 * pattern it refuses (pglLastMessage says why), keeping the previous one. Environment:
 * PGL_OUTPUT=pattern (a refused pattern is reported by rank 0 and writes nothing). */
GLAPI GLboolean GLAPIENTRY pglWriteFrame(const char *path);
GLAPI GLboolean GLAPIENTRY pglOutputPattern(const char *pattern);

/* Live display (Crockett 1994, section 5): the image stream to `pgl-view HOST:PORT`.
 *
 * pglListen(address) makes rank 0 listen for viewers on a TCP address, "PORT" or
 * "HOST:PORT" ("127.0.0.1" unless a host is given; port 0 picks a free one); call it on
 * every rank, as the other settings. Environment: PGL_LISTEN. NULL or "" stops listening
 * and closes every viewer. Takes effect at the next frame end. Returns 0, or -1 for an
 * address that does not parse.
 *
 * Every frame end sends the frame to the viewers that are ready for it; a viewer still
 * receiving an earlier frame misses this one (counted as dropped), and rendering never
 * waits for a viewer. Frames travel compressed, each rank coding its own rows:
 * PGL_CODEC_RLE (Crockett 1994's run-length + frame-difference codec, the default), or that
 * followed by zlib level 1 (PGL_CODEC_ZLIB) or LZ4 (PGL_CODEC_LZ4). Environment:
 * PGL_STREAM_CODEC=rle|zlib|lz4. */
#define PGL_CODEC_RLE 0x9A10
#define PGL_CODEC_ZLIB 0x9A11
#define PGL_CODEC_LZ4 0x9A12
GLAPI int GLAPIENTRY pglListen(const char *address);
GLAPI void GLAPIENTRY pglStreamCodec(GLenum codec);

/* The port rank 0 listens on (every rank knows it after the frame end that opened
 * it), or 0. */
GLAPI int GLAPIENTRY pglStreamPort(void);

/* The stream's figures: rank 0's counts; the other ranks get them with each frame end
 * broadcast, so they show the counts as of that frame end's decision. */
typedef struct PGLstreamstats {
    unsigned long frames_sent;       /* frames sent to at least one viewer */
    unsigned long frames_dropped;    /* frames a connected viewer missed: still busy */
    unsigned long key_frames;        /* of frames_sent, coded without the previous one */
    unsigned long long bytes_sent;   /* frame messages, headers included, all viewers */
    unsigned long long last_frame_bytes; /* the last frame sent, as one viewer gets it */
    unsigned long viewers;           /* connected now */
    unsigned long connections;       /* accepted since listening started */
    unsigned long rejected;          /* connections closed for malformed input or errors */
    unsigned long events;            /* input events delivered so far */
    double encode_seconds;           /* this rank: coding its rows in the last frame */
    GLenum codec;
    /* Where the last frame end's stream time went (0 when no frame was sent). */
    double gather_seconds;           /* this rank: bringing the segments to rank 0 */
    double send_seconds;             /* rank 0: socket work (accept, read, write) */
    double frame_seconds;            /* this rank: the stream's whole part of it */
} PGLstreamstats;
GLAPI void GLAPIENTRY pglGetStreamStats(PGLstreamstats *stats);

/* Input from the viewer. Mouse drags, the wheel and keys in a viewer's window reach
 * rank 0; at each frame end rank 0 hands every rank the same events, so that all ranks
 * see the same events at the same frame boundary (SPMD code stays in step).
 * pglPollEvent returns 1 and the oldest event delivered at an earlier frame end, or 0
 * when there is none. Keys are GLFW key codes (printable keys: their upper-case ASCII
 * code); buttons 0 left, 1 right, 2 middle; x and y are in image pixels, origin at the
 * bottom left, as glReadPixels counts them. */
#define PGL_EVENT_KEY 1       /* key: key code; action: 1 press, 0 release, 2 repeat */
#define PGL_EVENT_BUTTON 2    /* key: button; action: 1 press, 0 release; x, y */
#define PGL_EVENT_MOTION 3    /* the cursor moved with a button held: x, y */
#define PGL_EVENT_SCROLL 4    /* x, y: the wheel's offsets (y > 0: away from the user) */
#define PGL_EVENT_RESIZE 5    /* the viewer's window was resized: x, y the new width and
                                 height in pixels (whole numbers, 1 to 16384); GLUT turns
                                 it into glutReshapeWindow */
#define PGL_MOD_SHIFT 0x1
#define PGL_MOD_CONTROL 0x2
#define PGL_MOD_ALT 0x4
typedef struct PGLevent {
    int type, action, key, mods;
    float x, y;
    unsigned long frame;             /* the frame at whose end it was delivered */
} PGLevent;
GLAPI int GLAPIENTRY pglPollEvent(PGLevent *event);

#ifdef __cplusplus
}
#endif

#endif
