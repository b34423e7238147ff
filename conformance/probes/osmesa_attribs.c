/* Probe: OSMesaCreateContextAttribs, where PGL and Mesa must agree: the defaults (RGBA,
 * no depth buffer), the format and depth attributes, and every request that gives no
 * context (an unknown attribute, a bad profile, a negative size, a bad format, a major
 * version below 1, a negative minor version, a version above any the library has).
 * Requests Mesa can meet and PGL cannot (a core profile, a version above 1.1) are
 * PGL's own test, api.osmesa_attribs, and docs/differences.md. The accumulation bits
 * are printed too (0 unless asked, 16 for any request); the stencil sizes are
 * probe.osmesa_sizes'. */
#include <stdio.h>

#include "probe.h"

static void attempt(const char *what, const int *attribs)
{
    static unsigned char buf[8 * 8 * 4];
    OSMesaContext c = OSMesaCreateContextAttribs(attribs, NULL);
    if (!c) {
        printf("%s: no context\n", what);
        return;
    }
    GLint depth = -1, format = -1, accum = -1;
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 8, 8);
    glGetIntegerv(GL_DEPTH_BITS, &depth);
    glGetIntegerv(GL_ACCUM_RED_BITS, &accum);
    OSMesaGetIntegerv(OSMESA_FORMAT, &format);
    printf("%s: a context, depth bits %d, accumulation bits %d, format 0x%x\n", what,
           (int)depth, (int)accum, (unsigned)format);
    probe_error("  after making it current");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

int main(void)
{
    const int empty[] = {0};
    const int bgra16[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 16, 0};
    const int rgb24[] = {OSMESA_FORMAT, OSMESA_RGB, OSMESA_DEPTH_BITS, 24, 0};
    const int compat11[] = {OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 1,
                            OSMESA_CONTEXT_MINOR_VERSION, 1, 0};
    const int accum8[] = {OSMESA_ACCUM_BITS, 8, 0};
    const int accum0[] = {OSMESA_ACCUM_BITS, 0, OSMESA_DEPTH_BITS, 16, 0};
    const int unknown[] = {0x99, 1, 0};
    const int bad_profile[] = {OSMESA_PROFILE, 0x77, 0};
    const int negative_depth[] = {OSMESA_DEPTH_BITS, -1, 0};
    const int bad_format[] = {OSMESA_FORMAT, 0x1234, 0};
    const int major0[] = {OSMESA_CONTEXT_MAJOR_VERSION, 0, 0};
    const int minor_negative[] = {OSMESA_CONTEXT_MINOR_VERSION, -1, 0};
    const int version50[] = {OSMESA_CONTEXT_MAJOR_VERSION, 5, 0};
    setvbuf(stdout, NULL, _IONBF, 0);
    attempt("empty list", empty);
    attempt("BGRA, 16 depth bits", bgra16);
    attempt("RGB, 24 depth bits", rgb24);
    attempt("compatibility profile 1.1", compat11);
    attempt("8 accumulation bits", accum8);
    attempt("0 accumulation bits", accum0);
    attempt("unknown attribute", unknown);
    attempt("bad profile", bad_profile);
    attempt("negative depth bits", negative_depth);
    attempt("bad format", bad_format);
    attempt("major version 0", major0);
    attempt("minor version -1", minor_negative);
    attempt("version 5.0", version50);
    return 0;
}
