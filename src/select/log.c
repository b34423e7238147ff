/* A rank's log of what selection or feedback produced since the mode was entered (see
 * select.h), and the hit flag whose records go into it. Pure: no context, no MPI
 * (conformance/unit/select).
 *
 * The log stores values only while they fit the application's buffer: a rank's items
 * come out in its own order in any merge, so a value past the buffer's size on this rank
 * is past it in the merged answer too, and is never written. total still counts them:
 * it is what tells an overflow. Memory is therefore bounded by the buffer the program
 * gave, however much it draws. An allocation that fails drops values, remembered as
 * out_of_memory (glRenderMode answers an overflow then). */
#include <stdlib.h>
#include <string.h>

#include "select/select.h"

void pgl_select_log_reset(pgl_select_log *log, uint64_t cap)
{
    log->item_count = 0;
    log->value_count = 0;
    log->total = 0;
    log->cap = cap;
    log->out_of_memory = 0;
    log->skipping = 0;
}

void pgl_select_log_begin(pgl_select_log *log, uint64_t key)
{
    /* Past the buffer: counted, not kept (nor its item). */
    log->skipping = log->value_count >= log->cap;
    if (log->skipping)
        return;
    if (log->item_count == log->item_capacity) {
        size_t cap = log->item_capacity ? log->item_capacity * 2 : 64;
        pgl_select_item *items =
            cap <= SIZE_MAX / sizeof *items ? realloc(log->items, cap * sizeof *items) : NULL;
        if (!items) {
            log->out_of_memory = 1;
            return;
        }
        log->items = items;
        log->item_capacity = cap;
    }
    pgl_select_item *it = &log->items[log->item_count++];
    it->key = key;
    it->rank = 0;
    it->offset = (uint32_t)log->value_count;
    it->stored = 0;
    it->full = 0;
}

/* The open item, NULL when it could not be made. */
static pgl_select_item *open_item(pgl_select_log *log)
{
    return log->item_count && !log->out_of_memory && !log->skipping ? &log->items[log->item_count - 1] : NULL;
}

void pgl_select_log_value(pgl_select_log *log, uint32_t value)
{
    log->total++;
    pgl_select_item *it = open_item(log);
    if (!it)
        return;
    it->full++;
    if (log->value_count >= log->cap || log->value_count >= UINT32_MAX)
        return;
    if (log->value_count == log->value_capacity) {
        size_t cap = log->value_capacity ? log->value_capacity * 2 : 256;
        uint32_t *values =
            cap <= SIZE_MAX / sizeof *values ? realloc(log->values, cap * sizeof *values) : NULL;
        if (!values) {
            log->out_of_memory = 1;
            return;
        }
        log->values = values;
        log->value_capacity = cap;
    }
    log->values[log->value_count++] = value;
    it->stored++;
}

void pgl_select_log_float(pgl_select_log *log, float value)
{
    uint32_t bits;
    memcpy(&bits, &value, sizeof bits);
    pgl_select_log_value(log, bits);
}

void pgl_select_log_end(pgl_select_log *log)
{
    pgl_select_item *it = open_item(log);
    if (it && it->full == 0)
        log->item_count--;
    log->skipping = 0;
}

void pgl_select_free(pgl_select_state *s)
{
    free(s->log.items);
    free(s->log.values);
    s->log.items = NULL;
    s->log.values = NULL;
    s->log.item_capacity = s->log.value_capacity = 0;
}

void pgl_select_hit(pgl_select_state *s, float z)
{
    s->hit = 1;
    if (z < s->hit_min)
        s->hit_min = z;
    if (z > s->hit_max)
        s->hit_max = z;
}

void pgl_select_close_hit(pgl_select_state *s)
{
    if (s->hit) {
        pgl_select_log *log = &s->log;
        pgl_select_log_begin(log, s->epoch);
        pgl_select_log_value(log, (uint32_t)s->name_depth);
        pgl_select_log_float(log, s->hit_min);
        pgl_select_log_float(log, s->hit_max);
        for (int i = 0; i < s->name_depth; i++)
            pgl_select_log_value(log, s->names[i]);
        pgl_select_log_end(log);
        s->hits++;
    }
    s->hit = 0;
    s->hit_min = 1.0f;
    s->hit_max = 0.0f;
    s->epoch++;
}
