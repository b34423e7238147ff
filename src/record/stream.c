/* Chunked arena for the command stream (see stream.h).
 *
 * Chunks are at least 1 MiB; a request larger than that gets a chunk of its own size.
 * Reset rewinds to the first chunk and keeps every chunk, so a program drawing similar
 * frames stops allocating after the first. */
#include "record/stream.h"

#include <stdalign.h>
#include <stdlib.h>

#define CHUNK_BYTES ((size_t)1 << 20)

struct pgl_stream_chunk {
    pgl_stream_chunk *next;
    size_t size, used;
    alignas(max_align_t) unsigned char data[];
};

void pgl_stream_init(pgl_stream *stream)
{
    *stream = (pgl_stream){0};
}

/* The deferred releases live in the arena, so they run before it is rewound or freed. */
static void run_deferred(pgl_stream *stream)
{
    for (pgl_stream_deferred *d = stream->deferred; d; d = d->next)
        d->release(d->object);
    stream->deferred = NULL;
}

int pgl_stream_defer(pgl_stream *stream, void (*release)(void *object), void *object)
{
    pgl_stream_deferred *d = pgl_stream_alloc(stream, sizeof *d);
    if (!d)
        return -1;
    d->release = release;
    d->object = object;
    d->next = stream->deferred;
    stream->deferred = d;
    return 0;
}

void pgl_stream_free(pgl_stream *stream)
{
    run_deferred(stream);
    pgl_stream_chunk *c = stream->chunks;
    while (c) {
        pgl_stream_chunk *next = c->next;
        free(c);
        c = next;
    }
    *stream = (pgl_stream){0};
}

void pgl_stream_reset(pgl_stream *stream)
{
    run_deferred(stream);
    stream->frame++;
    if (stream->last_state) {
        stream->start = stream->last_state->state;
        stream->start.materials = NULL;
        stream->start.material_count = 0;
        stream->start.texture.sampler.levels = NULL; /* released with the frame */
        stream->has_start = 1;
    }
    stream->last_state = NULL;
    for (pgl_stream_chunk *c = stream->chunks; c; c = c->next)
        c->used = 0;
    stream->current = stream->chunks;
    stream->head = stream->tail = NULL;
    stream->commands = 0;
    stream->bytes = 0;
    stream->out_of_memory = 0;
    stream->next_batch = 0;
}

void *pgl_stream_alloc(pgl_stream *stream, size_t bytes)
{
    const size_t align = alignof(max_align_t);
    if (bytes > SIZE_MAX / 2)
        return NULL;
    bytes = (bytes + align - 1) & ~(align - 1);
    /* A frame that records without end (display lists that call each other twice each
     * make 2^64 calls, all of them recorded) fails here, as when malloc fails, instead
     * of taking the node's memory. */
    if (stream->limit && (stream->bytes > stream->limit || bytes > stream->limit - stream->bytes))
        return NULL;
    /* Use the current chunk, or the next kept one that is big enough. */
    for (pgl_stream_chunk *c = stream->current; c; c = c->next) {
        if (c->size - c->used >= bytes) {
            void *p = c->data + c->used;
            c->used += bytes;
            stream->current = c;
            stream->bytes += bytes;
            return p;
        }
    }
    size_t size = bytes > CHUNK_BYTES ? bytes : CHUNK_BYTES;
    pgl_stream_chunk *c = malloc(sizeof *c + size);
    if (!c)
        return NULL;
    c->size = size;
    c->used = bytes;
    /* Insert after the current chunk so that kept chunks stay reachable. */
    if (stream->current) {
        c->next = stream->current->next;
        stream->current->next = c;
    } else {
        c->next = stream->chunks;
        stream->chunks = c;
    }
    stream->current = c;
    stream->bytes += bytes;
    return c->data;
}

void pgl_stream_append(pgl_stream *stream, pgl_cmd *cmd, pgl_cmd_kind kind)
{
    cmd->kind = kind;
    cmd->next = NULL;
    if (stream->tail)
        stream->tail->next = cmd;
    else
        stream->head = cmd;
    stream->tail = cmd;
    stream->commands++;
    if (kind == PGL_CMD_STATE)
        stream->last_state = (const pgl_cmd_state *)(const void *)cmd;
}
