/* Whether every rank runs with the same settings (config.h). They shape the collective
 * steps of a frame: a rank on another transport skips the shared-memory set-up that the
 * others enter, a rank with other rows or batches owns or draws what another also does.
 * Settings are set locally (GL/pgl.h, the environment), so one rank can differ; this is
 * compared at every frame end before anything collective depends on it. */
#include "frame/config.h"

#include <inttypes.h>
#include <stdio.h>

#include "comm/comm.h"

enum { SETTINGS = 7 };

/* A setting's name and how its value reads in a message. */
typedef struct setting {
    const char *name;
    GLenum a, b;             /* an enum's two values, named below; 0: a number */
    const char *a_name, *b_name;
} setting;

static const setting settings[SETTINGS] = {
    {"stream mode (pglStreams, PGL_STREAMS)", PGL_REPLICATED, PGL_PARTITIONED, "replicated",
     "partitioned"},
    {"row ownership (pglRowOwnership, PGL_ROWS)", PGL_INTERLEAVED, PGL_STRIPS, "interleaved",
     "strips"},
    {"message length (pglMessageSpans, PGL_MESSAGE_SPANS)", 0, 0, NULL, NULL},
    {"exchange memory (pglExchangeBytes, PGL_EXCHANGE_BYTES)", 0, 0, NULL, NULL},
    {"routing (pglRouting, PGL_ROUTING)", PGL_DIRECT, PGL_TWO_STEP, "direct", "two-step"},
    {"transport (pglTransport, PGL_TRANSPORT)", PGL_SHARED_MEMORY, PGL_MESSAGES, "shared",
     "messages"},
    {"batch size (pglBatchSize, PGL_BATCH)", 0, 0, NULL, NULL},
};

static void values_of(const pgl_config *c, int64_t v[SETTINGS])
{
    v[0] = c->streams;
    v[1] = c->rows;
    v[2] = c->message_spans;
    v[3] = (int64_t)c->exchange_bytes;
    v[4] = c->routing;
    v[5] = c->transport;
    v[6] = c->batch_units;
}

static const char *value_text(const setting *s, int64_t v, char *buf, size_t size)
{
    if (s->a_name && v == (int64_t)s->a)
        return s->a_name;
    if (s->b_name && v == (int64_t)s->b)
        return s->b_name;
    snprintf(buf, size, "%" PRId64, v);
    return buf;
}

size_t pgl_config_agree_bytes(int p)
{
    return (size_t)p * SETTINGS * sizeof(int64_t);
}

int pgl_config_agree(const pgl_config *cfg, void *scratch, char *msg, size_t msg_size)
{
    const int p = pgl_comm_size();
    if (p == 1)
        return 0;
    int64_t mine[SETTINGS];
    values_of(cfg, mine);
    int64_t *all = scratch;
    pgl_comm_allgather(mine, sizeof mine, all);
    int len = 0, differ = 0;
    for (int r = 1; r < p; r++) {
        const int64_t *theirs = all + (size_t)r * SETTINGS;
        for (int k = 0; k < SETTINGS; k++) {
            if (theirs[k] == all[k])
                continue;
            if (!differ)
                len = snprintf(msg, msg_size, "pgl: every rank needs the same settings, but");
            differ = 1;
            char b1[24], b2[24];
            if (len >= 0 && (size_t)len < msg_size)
                len += snprintf(msg + len, msg_size - (size_t)len,
                                " rank %d has %s %s where rank 0 has %s;", r, settings[k].name,
                                value_text(&settings[k], theirs[k], b1, sizeof b1),
                                value_text(&settings[k], all[k], b2, sizeof b2));
            break; /* a rank's first difference is enough to name it */
        }
    }
    return differ ? -1 : 0;
}
