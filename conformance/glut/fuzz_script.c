/* libFuzzer harness for the PGL_GLUT_EVENTS parser (src/glut/script.c): any bytes must
 * parse or be refused with a reason, never crash or read out of bounds, and a parsed
 * script must be sorted by frame with every field in its documented range. */
#include <GL/glut.h>
#include <stdint.h>
#include <stdlib.h>

#include "glut/script.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pgl_glut_script s;
    char why[160];
    if (pgl_glut_script_parse((const char *)data, size, &s, why, sizeof why) != 0) {
        if (s.events || s.count || !why[0])
            abort();
        return 0;
    }
    for (size_t i = 0; i < s.count; i++) {
        const pgl_glut_event *e = &s.events[i];
        if (i && s.events[i - 1].frame > e->frame)
            abort();
        if (e->kind < PGL_GLUT_EV_KEY || e->kind > PGL_GLUT_EV_CLOSE)
            abort();
        if (e->kind == PGL_GLUT_EV_RESHAPE && (e->x < 1 || e->y < 1))
            abort();
        if (e->depth < 0 || e->depth > PGL_GLUT_MENU_DEPTH)
            abort();
        if ((e->kind == PGL_GLUT_EV_KEY || e->kind == PGL_GLUT_EV_KEY_UP) &&
            (e->code < 0 || e->code > 255))
            abort();
    }
    pgl_glut_script_free(&s);
    return 0;
}
