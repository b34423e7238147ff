/* OSMesaPostprocess: Mesa's switch for its gallium post-process filters.
 *
 * Mesa 22 has six (pp_nored, pp_nogreen, pp_noblue, pp_celshade, pp_jimenezmlaa,
 * pp_jimenezmlaa_color), enabled on a context before it is first made current and run on
 * the colour buffer at each flush (pp_noblue: blue 0 in the buffer and in glReadPixels,
 * as measured); a name it does not know it ignores, and so it does any call once the
 * context has been current. PGL has no
 * post-process stage, so it answers every name as Mesa answers an unknown one: no effect,
 * and a message on PGL's debug channel saying so (docs/differences.md). A NULL context,
 * which crashes Mesa, or a NULL name is ignored. */
#include <GL/osmesa.h>

#include <stdio.h>

#include "context/context.h"
#include "pgl_visibility.h"

PGL_API void GLAPIENTRY OSMesaPostprocess(OSMesaContext osmesa, const char *filter,
                                          unsigned enable_value)
{
    if (!osmesa || !filter || enable_value == 0)
        return;             /* disabling a filter PGL never runs changes nothing */
    char text[160];
    snprintf(text, sizeof text,
             "OSMesaPostprocess: PGL has no post-process filters; \"%.64s\" is not applied",
             filter);
    pgl_debug_message(osmesa, GL_NO_ERROR, text);
}
