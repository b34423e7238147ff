/* GL 1.1's conversions between integer and floating-point values.
 *
 * Table 2.6 turns an integer colour or normal component into a float: a signed b-bit c
 * becomes (2c + 1) / (2^b - 1), an unsigned one c / (2^b - 1). Section 6.1.2 turns float
 * state back into the integers glGet*iv return: colours, normals and depths linearly
 * (1.0 to the most positive integer, truncating in between, saturating outside
 * [-1, 1]), everything else rounded to the nearest, halves away from zero (Mesa's
 * rounding), saturating. glPixelStoref rounds its parameter the same way (section 3.6.1).
 * And the clamp of colours to [0, 1].
 *
 * One copy for the immediate-mode entry points, the vertex arrays, glFog/glLight/
 * glMaterial and the state queries, so that the same integer means the same float on
 * every path. The float sides are computed exactly as the entry points always did
 * (in float for 8 and 16 bits, in double for 32), so the values are unchanged; every
 * float is exact in a double, so the float-to-integer ones take doubles for both.
 *
 * Workload: per vertex component on the array and glColor/glNormal paths, hence
 * static inline. Pure functions. */
#ifndef PGL_MATH_CONVERT_H
#define PGL_MATH_CONVERT_H

#include <GL/gl.h>
#include <math.h>
#include <stdint.h>

/* The clamp to [0, 1] GL applies to colours wherever they are given (glClearColor,
 * GL_FOG_COLOR) or computed (lit and current colours); NaN gives 0. */
static inline float pgl_clamp01f(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

/* Table 2.6, signed components. */
static inline float pgl_byte_to_float(GLbyte c) { return (2.0f * (float)c + 1.0f) / 255.0f; }
static inline float pgl_short_to_float(GLshort c) { return (2.0f * (float)c + 1.0f) / 65535.0f; }
static inline float pgl_int_to_float(GLint c)
{
    return (float)((2.0 * (double)c + 1.0) / 4294967295.0);
}

/* Table 2.6, unsigned components. */
static inline float pgl_ubyte_to_float(GLubyte c) { return (float)c / 255.0f; }
static inline float pgl_ushort_to_float(GLushort c) { return (float)c / 65535.0f; }
static inline float pgl_uint_to_float(GLuint c) { return (float)((double)c / 4294967295.0); }

/* Section 6.1.2: a colour, normal or depth value as glGet*iv returns it; NaN gives 0. */
static inline GLint pgl_norm_to_int(double d)
{
    if (!(d == d))
        return 0;
    if (d >= 1.0)
        return 2147483647;
    if (d <= -1.0)
        return INT32_MIN;
    return (GLint)(d * 2147483647.0);
}

/* Section 6.1.2: any other value as glGet*iv returns it: round to nearest, halves away
 * from zero, saturating; NaN gives 0. */
static inline GLint pgl_round_to_int(double d)
{
    if (!(d == d))
        return 0;
    if (d >= 2147483647.0)
        return 2147483647;
    if (d <= -2147483648.0)
        return INT32_MIN;
    return (GLint)lround(d);
}

#endif
