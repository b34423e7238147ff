/* The accumulation buffer's operations on a band (see accum.h for the arithmetic, which
 * is Mesa 22's, and why).
 *
 * Conventions: window rows are walked through the band's own rows (y0 + r * ystep), so
 * interleaved rows and strips take the same loop; the rectangle is cut to the
 * framebuffer first, so hostile rectangles write nothing out of bounds. */
#include "fragment/accum.h"

#include <GL/gl.h>
#include <string.h>

int pgl_accum_op_of(unsigned op)
{
    switch (op) {
    case GL_LOAD: return PGL_ACCUM_LOAD;
    case GL_ACCUM: return PGL_ACCUM_ACCUM;
    case GL_MULT: return PGL_ACCUM_MULT;
    case GL_ADD: return PGL_ACCUM_ADD;
    case GL_RETURN: return PGL_ACCUM_RETURN;
    default: return -1;
    }
}

/* A float to 16 bits as x86 converts float to short: truncation to 32 bits (outside
 * their range and for NaN the processor's "integer indefinite", 0x80000000, whose low
 * 16 bits are 0), then the low 16 bits. Written out, because C leaves the conversion of
 * an out-of-range float undefined. */
static int16_t to_short(float f)
{
    if (!(f > -2147483648.0f && f < 2147483648.0f))
        return 0;
    return (int16_t)(uint16_t)((uint32_t)(int32_t)f & 0xFFFFu);
}

/* The sum of two stored values, wrapped to 16 bits as a short's += does. */
static int16_t wrap_sum(int16_t a, int16_t b)
{
    return (int16_t)(uint16_t)(((uint32_t)(uint16_t)a + (uint32_t)(uint16_t)b) & 0xFFFFu);
}

int16_t pgl_accum_clear_value(float c)
{
    c = c < -1.0f ? -1.0f : (c > 1.0f ? 1.0f : c);
    return (int16_t)(((int32_t)(65535.0f * c) - 1) / 2);
}

/* The rectangle cut to the framebuffer; 0 when empty. */
static int cut_rect(const pgl_band *band, int32_t *x0, int32_t *y0, int32_t *x1, int32_t *y1)
{
    *x0 = *x0 < 0 ? 0 : *x0;
    *y0 = *y0 < 0 ? 0 : *y0;
    *x1 = *x1 > band->width ? band->width : *x1;
    *y1 = *y1 > band->height ? band->height : *y1;
    return *x0 < *x1 && *y0 < *y1;
}

void pgl_frag_clear_accum(const pgl_band *band, int32_t x0, int32_t y0, int32_t x1, int32_t y1,
                          const int16_t value[4])
{
    if (!band->accum || !cut_rect(band, &x0, &y0, &x1, &y1))
        return;
    for (int32_t row = 0; row < band->rows; row++) {
        const int32_t y = band->y0 + row * band->ystep;
        if (y < y0 || y >= y1)
            continue;
        int16_t *a = band->accum + ((size_t)row * (size_t)band->width + (size_t)x0) * 4;
        for (int32_t x = x0; x < x1; x++, a += 4)
            memcpy(a, value, 4 * sizeof *a);
    }
}

/* One row's pixels [0, n) of colour c and accumulation values a. */
static void load_or_accum(int16_t *a, const uint8_t *c, int32_t n, float scale, int add)
{
    for (int32_t i = 0; i < 4 * n; i++) {
        const int16_t v = to_short((float)c[i] * (1.0f / 255.0f) * scale);
        a[i] = add ? wrap_sum(a[i], v) : v;
    }
}

static void return_row(const int16_t *a, uint8_t *c, int32_t n, float scale,
                       const uint8_t write[4])
{
    for (int32_t i = 0; i < n; i++)
        for (int ch = 0; ch < 4; ch++)
            if (write[ch])
                c[4 * i + ch] = pgl_frag_ubyte((float)a[4 * i + ch] * scale);
}

void pgl_frag_apply_accum(const pgl_band *band, const pgl_frag_accum *op)
{
    int32_t x0 = op->x0, y0 = op->y0, x1 = op->x1, y1 = op->y1;
    if (!band->accum || !cut_rect(band, &x0, &y0, &x1, &y1))
        return;
    const int32_t n = x1 - x0;
    const int16_t incr = to_short(op->value * 32767.0f);
    const float load_scale = op->value * 32767.0f, return_scale = op->value / 32767.0f;
    for (int32_t row = 0; row < band->rows; row++) {
        const int32_t y = band->y0 + row * band->ystep;
        if (y < y0 || y >= y1)
            continue;
        const size_t first = (size_t)row * (size_t)band->width + (size_t)x0;
        int16_t *a = band->accum + first * 4;
        uint8_t *c = band->color + first * 4;
        switch (op->op) {
        case PGL_ACCUM_LOAD:
        case PGL_ACCUM_ACCUM:
            if (op->read_color)
                load_or_accum(a, c, n, load_scale, op->op == PGL_ACCUM_ACCUM);
            break;
        case PGL_ACCUM_MULT:
            for (int32_t i = 0; i < 4 * n; i++)
                a[i] = to_short((float)a[i] * op->value);
            break;
        case PGL_ACCUM_ADD:
            for (int32_t i = 0; i < 4 * n; i++)
                a[i] = wrap_sum(a[i], incr);
            break;
        default:
            return_row(a, c, n, return_scale, op->color_write);
            break;
        }
    }
}
