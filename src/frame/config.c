/* Settings of the parallel frame (see config.h) and their GL/pgl.h setters.
 *
 * Environment: PGL_STREAMS=replicated|partitioned, PGL_ROWS=interleaved|strips,
 * PGL_MESSAGE_SPANS=n, PGL_EXCHANGE_BYTES=n, PGL_ROUTING=direct|two-step,
 * PGL_TRANSPORT=shared|messages, PGL_BATCH=n, PGL_STATS=1, PGL_TIMEOUT=seconds,
 * PGL_STREAM_BYTES=n. A malformed value is reported on stderr and ignored. */
#define _DEFAULT_SOURCE /* sysconf's _SC_PHYS_PAGES */
#include "frame/config.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "comm/comm.h"
#include "context/process.h"
#include "pgl_visibility.h"

static long env_long(const char *name, long fallback, long lo, long hi)
{
    const char *v = getenv(name);
    if (!v || !*v)
        return fallback;
    char *end;
    long n = strtol(v, &end, 10);
    if (*end || n < lo || n > hi) {
        fprintf(stderr, "pgl: ignoring %s=%s (expected %ld..%ld)\n", name, v, lo, hi);
        return fallback;
    }
    return n;
}

static GLenum env_choice(const char *name, GLenum fallback, const char *a, GLenum va,
                         const char *b, GLenum vb)
{
    const char *v = getenv(name);
    if (!v || !*v)
        return fallback;
    if (strcmp(v, a) == 0)
        return va;
    if (strcmp(v, b) == 0)
        return vb;
    fprintf(stderr, "pgl: ignoring %s=%s (expected %s or %s)\n", name, v, a, b);
    return fallback;
}

/* A quarter of the machine's memory (at least 256 MiB): a frame recording more is a
 * program that records without end, or one that will not render on this node anyway. */
static size_t default_stream_bytes(void)
{
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    const size_t floor_bytes = (size_t)256 << 20;
    if (pages <= 0 || page <= 0)
        return floor_bytes;
    const size_t quarter = (size_t)pages / 4 * (size_t)page;
    return quarter > floor_bytes ? quarter : floor_bytes;
}

pgl_config *pgl_config_of(pgl_process *process)
{
    pgl_config *config = &process->config;
    if (process->config_loaded)
        return config;
    process->config_loaded = 1;
    /* A program that initialised MPI itself is SPMD: partitioned streams. Any other is a
     * serial program run on every rank: replicated, also when a GL/pgl.h setter loads
     * the settings before OSMesaCreateContext has started MPI. */
    GLenum streams = pgl_comm_initialised_by_application() ? PGL_PARTITIONED : PGL_REPLICATED;
    config->streams = env_choice("PGL_STREAMS", streams, "replicated", PGL_REPLICATED,
                                 "partitioned", PGL_PARTITIONED);
    config->rows = env_choice("PGL_ROWS", PGL_INTERLEAVED, "interleaved", PGL_INTERLEAVED,
                              "strips", PGL_STRIPS);
    config->message_spans = (int)env_long("PGL_MESSAGE_SPANS", 512, 1, 1 << 24);
    config->exchange_bytes = (size_t)env_long("PGL_EXCHANGE_BYTES", 8l << 20, 4096, 1l << 40);
    config->routing = env_choice("PGL_ROUTING", PGL_DIRECT, "direct", PGL_DIRECT, "two-step",
                                 PGL_TWO_STEP);
    config->transport = env_choice("PGL_TRANSPORT", PGL_SHARED_MEMORY, "shared",
                                   PGL_SHARED_MEMORY, "messages", PGL_MESSAGES);
    config->batch_units = (int)env_long("PGL_BATCH", 256, 1, 1 << 24);
    config->stats = (int)env_long("PGL_STATS", 0, 0, 1);
    config->timeout = (int)env_long("PGL_TIMEOUT", 0, 0, 1 << 20);
    config->stream_bytes = (size_t)env_long("PGL_STREAM_BYTES", (long)default_stream_bytes(),
                                            1l << 20, LONG_MAX);
    pgl_comm_set_exit_wait(config->timeout);
    return config;
}

pgl_config *pgl_config_get(void)
{
    return pgl_config_of(pgl_process_get());
}

/* The setters: the settings are the process's (context/process.h). */

PGL_API void pglStreams(GLenum mode)
{
    if (mode == PGL_REPLICATED || mode == PGL_PARTITIONED)
        pgl_config_get()->streams = mode;
}

PGL_API void pglRowOwnership(GLenum mode)
{
    if (mode == PGL_INTERLEAVED || mode == PGL_STRIPS)
        pgl_config_get()->rows = mode;
}

PGL_API void pglMessageSpans(GLint spans)
{
    if (spans >= 1)
        pgl_config_get()->message_spans = spans;
}

PGL_API void pglExchangeBytes(size_t bytes)
{
    if (bytes >= 4096)
        pgl_config_get()->exchange_bytes = bytes;
}

PGL_API void pglRouting(GLenum routing)
{
    if (routing == PGL_DIRECT || routing == PGL_TWO_STEP)
        pgl_config_get()->routing = routing;
}

PGL_API void pglTransport(GLenum transport)
{
    if (transport == PGL_SHARED_MEMORY || transport == PGL_MESSAGES)
        pgl_config_get()->transport = transport;
}

PGL_API void pglBatchSize(GLint units)
{
    if (units >= 1)
        pgl_config_get()->batch_units = units;
}

PGL_API void pglStatistics(GLboolean print)
{
    pgl_config_get()->stats = print ? 1 : 0;
}
