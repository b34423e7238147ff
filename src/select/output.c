/* A pass's log into the application's buffer, when glRenderMode leaves GL_SELECT or
 * GL_FEEDBACK (see select.h). Pure: no context, no MPI (conformance/unit/select).
 *
 * The buffer receives as many values as it holds, a record cut where it ends (as Mesa
 * does); the answer is the number of hit records or of values, or -1 when they did not
 * all fit. A NULL selection buffer (glSelectBuffer takes one, as Mesa) is never written.
 *
 * Hit depths: the window z of the record's nearest and farthest vertices, times
 * 2^32 - 1, rounded to the nearest integer (5.2). Mesa multiplies in single precision
 * and truncates, so its low bits differ, and z = 1 wraps to 0 there
 * (docs/differences.md). */
#include <math.h>
#include <string.h>

#include "select/select.h"

GLuint pgl_select_depth_value(float z)
{
    if (!(z > 0.0f))
        return 0;
    if (z >= 1.0f)
        return 0xFFFFFFFFu;
    return (GLuint)floor((double)z * 4294967295.0 + 0.5);
}

GLint pgl_select_write(pgl_select_state *s, GLenum mode_left, int short_of_memory)
{
    const pgl_select_log *log = &s->log;
    const int selecting = mode_left == GL_SELECT;
    const uint64_t size = (uint64_t)(selecting ? s->select_size : s->feedback_size);
    GLuint *sel = s->select_buffer;
    GLfloat *feed = s->feedback_buffer;
    uint64_t at = 0;
    for (size_t i = 0; i < log->item_count && at < size; i++) {
        const pgl_select_item *it = &log->items[i];
        for (uint32_t k = 0; k < it->stored && at < size; k++, at++) {
            uint32_t v = log->values[it->offset + k];
            if (selecting) {
                if (k == 1 || k == 2) {
                    float z;
                    memcpy(&z, &v, sizeof z);
                    v = pgl_select_depth_value(z);
                }
                if (sel)
                    sel[at] = v;
            } else if (feed) {
                memcpy(&feed[at], &v, sizeof v);
            }
        }
    }
    if (short_of_memory || log->out_of_memory || log->total > size)
        return -1;
    return selecting ? (GLint)s->hits : (GLint)log->total;
}

