/* Partitioned streams on several ranks: the merge of every rank's selection or feedback
 * log at glRenderMode (see select.h). Collective.
 *
 * Every rank's log (its items and stored values) goes to every rank (one allgather of
 * the sizes, one allgatherv of the bytes), and every rank merges the same bytes the same
 * way, so every rank answers alike:
 *   - items are ordered by key, then rank, then their order in the rank's log: feedback
 *     keys are batches, so batch k of rank r comes after batch k of rank r - 1 and before
 *     batch k + 1 of rank 0, the order in which the frame applies their pixels
 *     (docs/parallel.md); hit keys are name-stack epochs;
 *   - hits of one epoch with the same name stack are one hit: the least of their
 *     minimum depths and the greatest of their maximum ones. Hits of one epoch with
 *     different name stacks (the ranks' name calls differed) stay apart, in rank order.
 * A rank whose own log passed its buffer makes the merged one pass it too (each rank's
 * items keep their order and size in the merge), which every rank learns from the
 * gathered totals.
 *
 * Workload: once per glRenderMode, bytes bounded by the buffers' sizes. */
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "select/select.h"

typedef struct log_header {
    uint64_t items, values, total, cap;
    uint64_t out_of_memory;
} log_header;

typedef struct wire_item {
    uint64_t key;
    uint32_t offset, stored, full, pad;
} wire_item;

typedef struct sort_item {
    pgl_select_item item;
    uint64_t sequence;          /* place in its rank's log */
    const uint32_t *values;
} sort_item;

static int by_key_rank_sequence(const void *pa, const void *pb)
{
    const sort_item *a = pa, *b = pb;
    if (a->item.key != b->item.key)
        return a->item.key < b->item.key ? -1 : 1;
    if (a->item.rank != b->item.rank)
        return a->item.rank < b->item.rank ? -1 : 1;
    return a->sequence < b->sequence ? -1 : a->sequence > b->sequence;
}

/* Whether two hit records name the same stack, as far as both were stored: a record cut
 * by the buffer's end still merges, so that the part of it that is written carries
 * every rank's depths. */
static int same_names(const sort_item *a, const sort_item *b)
{
    if (a->item.full != b->item.full || a->item.stored == 0 || b->item.stored == 0 ||
        a->values[0] != b->values[0])
        return 0;
    const uint32_t common = a->item.stored < b->item.stored ? a->item.stored : b->item.stored;
    return common <= 3 ||
           memcmp(a->values + 3, b->values + 3, (common - 3) * sizeof(uint32_t)) == 0;
}

static float float_of(uint32_t bits)
{
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}

/* This rank's log as bytes; NULL when out of memory. */
static unsigned char *pack(const pgl_select_log *log, size_t *bytes)
{
    const log_header h = {log->item_count, log->value_count, log->total, log->cap,
                          (uint64_t)log->out_of_memory};
    /* A multiple of 8 bytes, so that every rank's part of the gathered bytes is aligned
     * for its header and items. */
    *bytes = sizeof h + log->item_count * sizeof(wire_item) + log->value_count * sizeof(uint32_t);
    *bytes = (*bytes + 7) & ~(size_t)7;
    unsigned char *p = calloc(1, *bytes);
    if (!p)
        return NULL;
    memcpy(p, &h, sizeof h);
    wire_item *w = (wire_item *)(void *)(p + sizeof h);
    for (size_t i = 0; i < log->item_count; i++) {
        const pgl_select_item *it = &log->items[i];
        w[i] = (wire_item){it->key, it->offset, it->stored, it->full, 0};
    }
    if (log->value_count)
        memcpy(p + sizeof h + log->item_count * sizeof(wire_item), log->values,
               log->value_count * sizeof(uint32_t));
    return p;
}

/* Replaces log by the sorted (and for hits, joined) items. Returns -1 when out of
 * memory. */
static int rebuild(pgl_select_state *s, int is_select, sort_item *all, size_t n,
                   int overflowed, uint64_t feedback_total)
{
    pgl_select_log *log = &s->log;
    qsort(all, n, sizeof *all, by_key_rank_sequence);
    size_t values = 0;
    for (size_t i = 0; i < n; i++)
        values += all[i].item.stored;
    pgl_select_item *items = malloc((n ? n : 1) * sizeof *items);
    uint32_t *vals = malloc((values ? values : 1) * sizeof *vals);
    if (!items || !vals) {
        free(items);
        free(vals);
        return -1;
    }
    size_t out = 0, at = 0;
    uint64_t total = 0;
    for (size_t i = 0; i < n; i++) {
        const sort_item *x = &all[i];
        if (is_select) {
            /* Join it to an earlier record of its epoch with the same names. */
            size_t j = out;
            while (j > 0 && items[j - 1].key == x->item.key) {
                const sort_item y = {items[j - 1], 0, vals + items[j - 1].offset};
                if (same_names(&y, x))
                    break;
                j--;
            }
            if (j > 0 && items[j - 1].key == x->item.key) {
                uint32_t *v = vals + items[j - 1].offset;
                const uint32_t both = items[j - 1].stored < x->item.stored ? items[j - 1].stored
                                                                          : x->item.stored;
                if (both > 1 && float_of(x->values[1]) < float_of(v[1]))
                    v[1] = x->values[1];
                if (both > 2 && float_of(x->values[2]) > float_of(v[2]))
                    v[2] = x->values[2];
                continue;
            }
        }
        items[out] = x->item;
        items[out].offset = (uint32_t)at;
        memcpy(vals + at, x->values, x->item.stored * sizeof *vals);
        at += x->item.stored;
        total += x->item.full;
        out++;
    }
    free(log->items);
    free(log->values);
    log->items = items;
    log->item_capacity = n ? n : 1;
    log->item_count = out;
    log->values = vals;
    log->value_capacity = values ? values : 1;
    log->value_count = at;
    log->total = is_select ? total : feedback_total;
    if (overflowed && log->total <= log->cap)
        log->total = log->cap + 1;
    if (is_select)
        s->hits = out;
    return 0;
}

int pgl_select_merge(pgl_select_state *s, int is_select)
{
    const int p = pgl_comm_size();
    size_t mine = 0;
    unsigned char *packed = pack(&s->log, &mine);
    uint64_t my_bytes = packed ? (uint64_t)mine : UINT64_MAX;
    uint64_t *sizes = malloc((size_t)p * sizeof *sizes);
    int *counts = malloc((size_t)p * sizeof *counts);
    int *displs = malloc((size_t)p * sizeof *displs);
    /* Every rank takes part in the size exchange whatever it lacks, and all decide
     * together from its answer. */
    int short_here = !packed || !sizes || !counts || !displs;
    uint64_t mine_or_short[2] = {my_bytes, (uint64_t)short_here};
    uint64_t *gathered = malloc((size_t)p * sizeof mine_or_short);
    if (!gathered)
        short_here = 1;
    if (pgl_comm_any(short_here)) {
        free(packed);
        free(sizes);
        free(counts);
        free(displs);
        free(gathered);
        return -1;
    }
    pgl_comm_allgather(mine_or_short, sizeof mine_or_short, gathered);
    uint64_t sum = 0;
    for (int r = 0; r < p; r++) {
        sizes[r] = gathered[2 * r];
        sum += sizes[r];
    }
    free(gathered);
    int result = -1;
    unsigned char *all_bytes = sum <= (uint64_t)INT_MAX ? malloc(sum ? (size_t)sum : 1) : NULL;
    if (pgl_comm_any(all_bytes == NULL)) {
        free(all_bytes);
        goto done;
    }
    for (int r = 0, off = 0; r < p; r++) {
        counts[r] = (int)sizes[r];
        displs[r] = off;
        off += counts[r];
    }
    pgl_comm_gatherv(packed, mine, all_bytes, counts, displs, -1);

    size_t n = 0;
    int overflowed = 0, short_somewhere = 0;
    uint64_t feedback_total = 0;
    for (int r = 0; r < p; r++) {
        log_header h;
        memcpy(&h, all_bytes + displs[r], sizeof h);
        n += (size_t)h.items;
        feedback_total += h.total;
        overflowed |= h.total > h.cap;
        short_somewhere |= h.out_of_memory != 0;
    }
    sort_item *items = malloc((n ? n : 1) * sizeof *items);
    if (items) {
        size_t k = 0;
        for (int r = 0; r < p; r++) {
            const unsigned char *base = all_bytes + displs[r];
            log_header h;
            memcpy(&h, base, sizeof h);
            const wire_item *w = (const wire_item *)(const void *)(base + sizeof h);
            const uint32_t *values =
                (const uint32_t *)(const void *)(base + sizeof h + h.items * sizeof(wire_item));
            for (uint64_t i = 0; i < h.items; i++, k++) {
                items[k].item = (pgl_select_item){w[i].key, (uint32_t)r, w[i].offset,
                                                  w[i].stored, w[i].full};
                items[k].sequence = i;
                items[k].values = values + w[i].offset;
            }
        }
        if (rebuild(s, is_select, items, n, overflowed, feedback_total) == 0)
            result = short_somewhere ? -1 : 0;
        free(items);
    }
    free(all_bytes);
    /* A rank short of memory here answers -1 alone; the others still agree with one
     * another, and the error is GL_OUT_OF_MEMORY's kind of answer (2.5). */
done:
    free(packed);
    free(sizes);
    free(counts);
    free(displs);
    return result;
}
