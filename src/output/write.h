/* Writing the framebuffer to a file, every rank its own rows (docs/architecture.md, stage 7). */
#ifndef PGL_OUTPUT_WRITE_H
#define PGL_OUTPUT_WRITE_H

#include <stddef.h>

#include "fragment/fragment.h"
#include "output/pattern.h"

/* Writes the framebuffer whose rows the ranks' bands hold to path (the same on every
 * rank) as PNG (RGBA when has_alpha, else RGB) or binary PPM, top row first. Collective.
 * No rank holds more than its band and bounded buffers (write.c). Returns 0, or -1 on
 * every rank with the reason in message. */
int pgl_write_image(const pgl_band *band, int has_alpha, const char *path,
                    enum pgl_image_format format, char *message, size_t message_bytes);

#endif
