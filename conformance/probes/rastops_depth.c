/* Probe: the depth polygon offset gives (GL 1.1 section 3.5.5), read back with
 * glReadPixels(GL_DEPTH_COMPONENT): for a sloped triangle in perspective, drawn once
 * without and once with an offset, the difference at every pixel both cover, for
 * several factors and units, in each polygon mode with its enable, with every enable,
 * and with the enable of another mode only (which must not move it), at 24 and 16 depth
 * bits. A depth is float arithmetic on both sides (plane evaluation, the offset's
 * addition, conversion), which GL 1.1 section 2.1.1 does not ask to be exact, and a
 * 24-bit depth unit is a float ulp, so the two differ by a unit or two from pixel to
 * pixel. What is printed is therefore what the rule fixes: whether every pixel moved by
 * the same amount (within 4 units of the mean), and whether the mean is factor * m +
 * units * 2 to within 6 units, m the triangle's larger depth slope, fitted to the
 * unoffset depths by least squares, and 2 the depth units r is in Mesa 22 (an
 * implementation's r that differs shows as "no" on one side). Filled polygons with only
 * GL_POLYGON_OFFSET_LINE or _POINT on are left out: Mesa 22 offsets them
 * (docs/differences.md; api.differences holds PGL's answer). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "probe.h"

enum { W = 48, H = 40 };

static void triangle(GLenum mode)
{
    glPolygonMode(GL_FRONT_AND_BACK, mode);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.8f, -0.7f, -1.5f);
    glVertex3f(0.9f, -0.5f, -3.5f);
    glVertex3f(-0.2f, 0.9f, -6.0f);
    glEnd();
}

static void read_depth(GLuint *out)
{
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, out);
}

/* The larger of |dz/dx|, |dz/dy| in depth units per pixel of the plane fitted by least
 * squares to the covered pixels of depth (0 when they are too few). */
static double max_slope(const GLuint *depth, int shift)
{
    double s[3][4] = {{0}};
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const GLuint d = depth[y * W + x];
            if (d == 0xFFFFFFFFu)
                continue;
            const double v[3] = {1.0, x, y}, z = (double)(d >> shift);
            for (int r = 0; r < 3; r++) {
                for (int c = 0; c < 3; c++)
                    s[r][c] += v[r] * v[c];
                s[r][3] += v[r] * z;
            }
        }
    /* Gaussian elimination of the 3 x 3 normal equations. */
    for (int k = 0; k < 3; k++) {
        if (fabs(s[k][k]) < 1e-9)
            return 0.0;
        for (int r = 0; r < 3; r++) {
            if (r == k)
                continue;
            const double f = s[r][k] / s[k][k];
            for (int c = k; c < 4; c++)
                s[r][c] -= f * s[k][c];
        }
    }
    const double b = s[1][3] / s[1][1], c = s[2][3] / s[2][2];
    return fabs(b) > fabs(c) ? fabs(b) : fabs(c);
}

static void measure(int bits, GLenum mode, GLenum enable, int also_others, float factor,
                    float units)
{
    static GLuint plain[W * H], offset[W * H];
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glDisable(GL_POLYGON_OFFSET_POINT);
    const int shift = 32 - bits;
    /* m from the filled triangle: outlines and vertices sample its plane too sparsely. */
    glClear(GL_DEPTH_BUFFER_BIT);
    triangle(GL_FILL);
    read_depth(plain);
    const double m_fill = max_slope(plain, shift);
    glClear(GL_DEPTH_BUFFER_BIT);
    triangle(mode);
    read_depth(plain);
    glPolygonOffset(factor, units);
    glEnable(enable);
    if (also_others) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glEnable(GL_POLYGON_OFFSET_LINE);
        glEnable(GL_POLYGON_OFFSET_POINT);
    }
    glClear(GL_DEPTH_BUFFER_BIT);
    triangle(mode);
    read_depth(offset);
    long lo = 0, hi = 0;
    double sum = 0.0;
    int n = 0;
    for (int i = 0; i < W * H; i++) {
        if (plain[i] == 0xFFFFFFFFu || offset[i] == 0xFFFFFFFFu)
            continue;
        const long d = (long)(offset[i] >> shift) - (long)(plain[i] >> shift);
        if (n == 0 || d < lo) lo = d;
        if (n == 0 || d > hi) hi = d;
        sum += (double)d;
        n++;
    }
    const double mean = n ? sum / n : 0.0;
    const int close = (double)lo >= mean - 4.0 && (double)hi <= mean + 4.0;
    const double expected = (double)factor * m_fill + (double)units * 2.0;
    const int as_rule = fabs(mean - expected) <= 6.0;
    const int still = n && lo == 0 && hi == 0;
    const char *m = mode == GL_FILL ? "fill" : mode == GL_LINE ? "line" : "point";
    const char *e = enable == GL_POLYGON_OFFSET_FILL ? "FILL"
                    : enable == GL_POLYGON_OFFSET_LINE ? "LINE" : "POINT";
    printf("%2d bits, %-5s mode, OFFSET_%s%s, factor %5.2f units %5.1f: %d pixels, "
           "all within 4 of the mean: %s, mean factor m + 2 units: %s%s\n",
           bits, m, e, also_others ? " and the others" : "", (double)factor, (double)units,
           n, close ? "yes" : "no", n && as_rule ? "yes" : n ? "no" : "-",
           still ? ", not moved" : "");
}

int main(void)
{
    const int sizes[2] = {24, 16};
    for (int s = 0; s < 2; s++) {
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, sizes[s], 0, 0, NULL);
        unsigned char *buffer = malloc((size_t)W * H * 4);
        if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
            fprintf(stderr, "could not set up an OSMesa context\n");
            return 1;
        }
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.6, 0.6, -0.5, 0.5, 1.0, 8.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glPointSize(3.0f);
        static const float params[][2] = {
            {0.0f, 1.0f}, {0.0f, 10.0f}, {1.0f, 0.0f}, {2.0f, 4.0f}, {-1.0f, -1.0f},
            {0.5f, -20.0f}, {-4.0f, 0.0f},
        };
        static const GLenum modes[3] = {GL_FILL, GL_LINE, GL_POINT};
        static const GLenum enables[3] = {GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
                                          GL_POLYGON_OFFSET_POINT};
        for (int m = 0; m < 3; m++)
            for (int e = 0; e < 3; e++)
                for (int p = 0; p < 7 && !(m == 0 && e != 0); p++)
                    measure(sizes[s], modes[m], enables[e], 0, params[p][0], params[p][1]);
        for (int m = 0; m < 3; m++)
            for (int p = 0; p < 7; p++)
                measure(sizes[s], modes[m], enables[m], 1, params[p][0], params[p][1]);
        /* GL lines and points are not polygons: never offset. */
        glPolygonOffset(4.0f, 100.0f);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glEnable(GL_POLYGON_OFFSET_LINE);
        glEnable(GL_POLYGON_OFFSET_POINT);
        static GLuint a[W * H], b[W * H];
        glClear(GL_DEPTH_BUFFER_BIT);
        glBegin(GL_LINES);
        glVertex3f(-0.8f, -0.7f, -1.5f);
        glVertex3f(0.9f, -0.5f, -3.5f);
        glEnd();
        glBegin(GL_POINTS);
        glVertex3f(-0.2f, 0.9f, -6.0f);
        glEnd();
        read_depth(a);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glDisable(GL_POLYGON_OFFSET_LINE);
        glDisable(GL_POLYGON_OFFSET_POINT);
        glClear(GL_DEPTH_BUFFER_BIT);
        glBegin(GL_LINES);
        glVertex3f(-0.8f, -0.7f, -1.5f);
        glVertex3f(0.9f, -0.5f, -3.5f);
        glEnd();
        glBegin(GL_POINTS);
        glVertex3f(-0.2f, 0.9f, -6.0f);
        glEnd();
        read_depth(b);
        printf("%d bits, GL lines and points with every offset enabled: %s\n", sizes[s],
               memcmp(a, b, sizeof a) ? "moved" : "not moved");
        probe_error("the offsets");
        OSMesaDestroyContext(ctx);
        free(buffer);
    }
    return 0;
}
