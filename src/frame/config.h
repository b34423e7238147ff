/* How frames are rendered across ranks: stream mode, row ownership, exchange sizes and
 * statistics. One setting per process (held in pgl_process), read from the environment
 * on first use and changed through GL/pgl.h; every rank must use the same values (they
 * shape collective behaviour), which every frame end checks (pgl_config_agree). */
#ifndef PGL_FRAME_CONFIG_H
#define PGL_FRAME_CONFIG_H

#include <stddef.h>

#include <GL/pgl.h>

typedef struct pgl_config {
    GLenum streams;             /* PGL_REPLICATED or PGL_PARTITIONED */
    GLenum rows;                /* PGL_INTERLEAVED or PGL_STRIPS */
    int message_spans;          /* requested message length */
    size_t exchange_bytes;      /* the exchange memory cap */
    GLenum routing;             /* PGL_DIRECT or PGL_TWO_STEP */
    GLenum transport;           /* PGL_SHARED_MEMORY or PGL_MESSAGES */
    int batch_units;            /* primitives per batch (record/share.h, frame/frame.c) */
    int stats;                  /* PGL_STATS: print per frame and at exit */
    int timeout;                /* PGL_TIMEOUT: seconds a rank waits for the others (0: default) */
    size_t stream_bytes;        /* PGL_STREAM_BYTES: a frame's recording at most */
} pgl_config;

/* The settings in force in the process (context/process.h): the environment is read
 * the first time they are asked for. */
struct pgl_process;
pgl_config *pgl_config_of(struct pgl_process *process);
/* The same, for the entry points and the code that is not yet handed the process
 * (frame/config_agree.c, record/share.c). */
pgl_config *pgl_config_get(void);

/* Collective: 0 when every rank of the communicator has the same settings (statistics
 * aside); else -1 on every rank, with msg naming each differing rank's first setting and
 * both values. scratch holds pgl_config_agree_bytes(p) bytes (malloc's alignment): the
 * caller allocates it, so that every rank knows beforehand that every other can take
 * part (frame/frame.c). */
size_t pgl_config_agree_bytes(int p);
int pgl_config_agree(const pgl_config *cfg, void *scratch, char *msg, size_t msg_size);

#endif
