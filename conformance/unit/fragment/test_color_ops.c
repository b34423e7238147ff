/* test_color_ops: the fragment stage's alpha test, blending and logic op (GL 1.1
 * sections 4.1.3, 4.1.6, 4.1.7; fragment/color_ops.h) on one-pixel spans.
 *
 * Checked: the logic ops against table 4.3 on the bit pairs (s, d) = (1100, 1010); the
 * blend factors' identities (ONE/ZERO gives the source, ZERO/ONE the destination, an
 * opaque SRC_ALPHA/ONE_MINUS_SRC_ALPHA the source, sums saturate at 255); destination
 * alpha read as 1 in a band without alpha; a few products pinned to llvmpipe's unorm8
 * rounding where it is one below a b / 255 rounded (values Mesa 22 gave: the scenes
 * compare whole pictures with Mesa at test time); the alpha test in 8 bits and before
 * the depth test (a fragment it discards writes no depth); the logic op replacing
 * blending; the colour mask after both; and pixel spans (textured primitives' finished
 * colours) giving the bytes a flat span of the same colour gives. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "fragment/color_ops.h"
#include "fragment/fragment.h"

static int failures;

static void expect(const char *what, int got, int want)
{
    if (got != want) {
        fprintf(stderr, "FAIL %s: got %d, want %d\n", what, got, want);
        failures++;
    }
}

static uint8_t color[4];
static uint32_t depth[1];

static pgl_band band_of(int no_alpha)
{
    pgl_band b;
    memset(&b, 0, sizeof b);
    b.width = b.height = 1;
    b.ystep = 1;
    b.rows = 1;
    b.color = color;
    b.depth = depth;
    b.depth_max = (1u << 24) - 1;
    b.no_alpha = (uint8_t)no_alpha;
    return b;
}

static pgl_frag_state state_all(void)
{
    pgl_frag_state st;
    memset(&st, 0, sizeof st);
    for (int ch = 0; ch < 4; ch++)
        st.color_write[ch] = 1;
    return st;
}

/* A flat one-pixel span of 8-bit colour c at depth z; pixels: as a pixel span. */
static pgl_span span_of(const uint8_t c[4], float z, int pixels)
{
    pgl_span s;
    memset(&s, 0, sizeof s);
    s.n = 1;
    s.z = z;
    if (pixels) {
        s.flags = PGL_SPAN_PIXELS_FLAGS(0);
        memcpy(s.px[0], c, 4);
    } else {
        s.flags = PGL_SPAN_FLAT;
        for (int ch = 0; ch < 4; ch++)
            s.c[ch] = (float)c[ch] / 255.0f;
    }
    return s;
}

/* Draws c over destination d with state st; returns channel ch of the result. */
static void draw(const pgl_frag_state *st, int no_alpha, const uint8_t d[4], const uint8_t c[4],
                 int pixels, uint8_t out[4])
{
    pgl_band b = band_of(no_alpha);
    memcpy(color, d, 4);
    depth[0] = b.depth_max;
    pgl_span s = span_of(c, 0.5f, pixels);
    pgl_frag_apply_span(&b, st, &s, 0);
    memcpy(out, color, 4);
}

static void check_logic_ops(void)
{
    /* Table 4.3 on the bits of s = 1100 and d = 1010: the result's four bits, high first. */
    static const uint8_t table[16] = {0x0, 0x8, 0x4, 0xc, 0x2, 0xa, 0x6, 0xe,
                                      0x1, 0x9, 0x5, 0xd, 0x3, 0xb, 0x7, 0xf};
    const uint8_t d[4] = {0xaa, 0xaa, 0xaa, 0xaa}, c[4] = {0xcc, 0xcc, 0xcc, 0xcc};
    for (int op = 0; op < 16; op++) {
        pgl_frag_state st = state_all();
        st.logic_op = (uint8_t)(1 + op);
        st.blend = 1; /* the logic op replaces it */
        st.blend_src = st.blend_dst = PGL_BLEND_ONE;
        for (int pixels = 0; pixels < 2; pixels++) {
            uint8_t out[4];
            draw(&st, 0, d, c, pixels, out);
            char what[64];
            snprintf(what, sizeof what, "logic op %d (%s span)", op, pixels ? "pixel" : "flat");
            expect(what, out[0] & 0xf, table[op]);
            expect(what, out[3] >> 4, table[op]);
        }
    }
}

static void check_blend(void)
{
    const uint8_t d[4] = {10, 200, 77, 90}, c[4] = {250, 3, 128, 60};
    pgl_frag_state st = state_all();
    st.blend = 1;
    uint8_t out[4];
    st.blend_src = PGL_BLEND_ONE;
    st.blend_dst = PGL_BLEND_ZERO;
    draw(&st, 0, d, c, 0, out);
    expect("ONE, ZERO gives the source", memcmp(out, c, 4), 0);
    st.blend_src = PGL_BLEND_ZERO;
    st.blend_dst = PGL_BLEND_ONE;
    draw(&st, 0, d, c, 1, out);
    expect("ZERO, ONE gives the destination", memcmp(out, d, 4), 0);
    st.blend_src = PGL_BLEND_SRC_ALPHA;
    st.blend_dst = PGL_BLEND_ONE_MINUS_SRC_ALPHA;
    const uint8_t opaque[4] = {1, 2, 254, 255};
    draw(&st, 0, d, opaque, 0, out);
    expect("opaque SRC_ALPHA over anything is the source", memcmp(out, opaque, 4), 0);
    st.blend_src = st.blend_dst = PGL_BLEND_ONE;
    draw(&st, 0, d, c, 0, out);
    expect("ONE, ONE saturates", out[0], 255);
    expect("ONE, ONE adds", out[2], 77 + 128);
    /* No alpha in the framebuffer: DST_ALPHA is 1, ONE_MINUS_DST_ALPHA 0. */
    st.blend_src = PGL_BLEND_DST_ALPHA;
    st.blend_dst = PGL_BLEND_ONE_MINUS_DST_ALPHA;
    draw(&st, 1, d, c, 0, out);
    expect("DST_ALPHA without alpha bits is 1", memcmp(out, c, 3), 0);
    draw(&st, 0, d, c, 0, out);
    expect("DST_ALPHA with alpha bits, each product rounded", out[0],
           (250 * 90 + 127) / 255 + (10 * 165 + 127) / 255);
    /* SATURATE: min(As, 1 - Ad) for colour, 1 for alpha. */
    st.blend_src = PGL_BLEND_SRC_ALPHA_SATURATE;
    st.blend_dst = PGL_BLEND_ZERO;
    draw(&st, 0, d, c, 0, out);
    expect("SATURATE alpha factor is 1", out[3], 60);
    expect("SATURATE red, As < 1 - Ad", out[0], (250 * 60 + 127) / 255);
    draw(&st, 1, d, c, 0, out);
    expect("SATURATE without alpha bits is 0", out[0], 0);
    /* llvmpipe's products, one below the rounded quotient (Mesa 22's bytes). */
    const uint8_t d1[4] = {19, 0, 0, 0}, c1[4] = {208, 0, 0, 0};
    st.blend_src = PGL_BLEND_ONE_MINUS_DST_COLOR;
    st.blend_dst = PGL_BLEND_ONE;
    draw(&st, 0, d1, c1, 0, out);
    expect("208 (1 - 19/255) + 19 as llvmpipe", out[0], 211);
    const uint8_t d2[4] = {194, 0, 0, 232}, c2[4] = {131, 0, 0, 0};
    st.blend_src = PGL_BLEND_ZERO;
    st.blend_dst = PGL_BLEND_DST_ALPHA;
    draw(&st, 0, d2, c2, 0, out);
    expect("194 * 232/255 as llvmpipe", out[0], 176);
    /* The colour mask applies to the blended colour. */
    st = state_all();
    st.blend = 1;
    st.blend_src = st.blend_dst = PGL_BLEND_ONE;
    st.color_write[1] = 0;
    draw(&st, 0, d, c, 1, out);
    expect("masked green kept", out[1], 200);
    expect("unmasked blue blended", out[2], 205);
}

static void check_alpha_test(void)
{
    for (int pixels = 0; pixels < 2; pixels++)
        for (int func = 0; func < 8; func++) {
            static const int want[8][3] = {
                /* alpha 127, 128, 129 against 128 */
                {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1},
            };
            for (int k = 0; k < 3; k++) {
                pgl_frag_state st = state_all();
                st.alpha_test = 1;
                st.alpha_func = (uint8_t)func;
                st.alpha_ref = 128;
                st.depth_test = 1;
                st.depth_func = PGL_DEPTH_ALWAYS;
                st.depth_write = 1;
                const uint8_t d[4] = {0, 0, 0, 0}, c[4] = {255, 255, 255, (uint8_t)(127 + k)};
                uint8_t out[4];
                draw(&st, 0, d, c, pixels, out);
                char what[80];
                snprintf(what, sizeof what, "alpha test func %d, alpha %d (%s span)", func,
                         127 + k, pixels ? "pixel" : "flat");
                expect(what, out[0] == 255, want[func][k]);
                /* Before the depth test: a discarded fragment writes no depth. */
                expect(what, depth[0] != band_of(0).depth_max, want[func][k]);
            }
        }
    /* A float alpha rounds before the comparison (0.501 is 128). */
    pgl_frag_state st = state_all();
    st.alpha_test = 1;
    st.alpha_func = PGL_DEPTH_EQUAL;
    st.alpha_ref = 128;
    pgl_band b = band_of(0);
    memset(color, 0, 4);
    pgl_span s = span_of((const uint8_t[4]){255, 255, 255, 128}, 0.5f, 0);
    s.c[3] = 0.501f;
    pgl_frag_apply_span(&b, &st, &s, 0);
    expect("alpha 0.501 EQUAL 128", color[0], 255);
}

int main(void)
{
    check_logic_ops();
    check_blend();
    check_alpha_test();
    printf("colour operations: %d failures\n", failures);
    return failures ? 1 : 0;
}
