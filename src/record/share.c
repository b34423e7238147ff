/* The share in force (see share.h): read once per primitive at record time, and kept in
 * the primitive, so that a setting changed in the middle of a frame cannot make the
 * replay cut a primitive differently from how its vertices were kept. */
#include "record/share.h"

#include "comm/comm.h"
#include "frame/config.h"

void pgl_share_current(pgl_share *s, const pgl_config *cfg)
{
    const int p = pgl_comm_size();
    s->rank = (uint32_t)pgl_comm_rank();
    s->size = cfg->streams == PGL_REPLICATED && p > 1 ? (uint32_t)p : 1;
    if (s->size == 1)
        s->rank = 0;
    s->batch = cfg->batch_units >= 1 ? (uint32_t)cfg->batch_units : 1;
}
