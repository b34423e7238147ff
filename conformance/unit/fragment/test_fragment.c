/* test_fragment: the fragment stage's fast loops write exactly what its general loop
 * writes, and both round as documented.
 *
 * pgl_frag_apply_span takes loops of its own for the common shape of span (all colour
 * channels written, no fog, depth test off or LESS/LEQUAL/ALWAYS); every other span goes
 * through the general loop, which pgl_frag_apply_span_general runs for any span. Random
 * spans (flat, linear and perspective shading, spans hanging off either side, spans on
 * rows the band does not own, depth values outside [0, 1] and NaN) under random states
 * are applied to two copies of the same random band, one each way; the bytes of colour
 * and depth must be equal after every span. The fast loops run twice: eight pixels at a
 * time with AVX2 (where this processor has it) and four at a time with SSE2. A few fixed
 * conversions pin the rounding. The random states include the alpha test, blending and
 * the logic op, which must leave the fast loops (test_color_ops holds their values).
 *
 * The stencil test (fragment/stencil.h) is part of the random state; a span under it
 * always takes the general loop, so besides the two copies a third band, holding depth
 * and stencil only, is updated by the stencil and depth rules written out again here
 * (GL 1.1 sections 4.1.4 and 4.1.5), and must hold what the fragment stage wrote. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fragment/fog.h"
#include "fragment/fragment.h"
#include "fragment/stencil.h"

static uint64_t rng = 0x2545F4914F6CDD1Dull;

static uint32_t next_u32(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (uint32_t)(rng >> 16);
}

static float unit(void) { return (float)(next_u32() & 0xFFFFFF) / (float)0x1000000; }

static float range(float lo, float hi) { return lo + (hi - lo) * unit(); }

static int failures;

static void expect_u32(const char *what, uint32_t got, uint32_t want)
{
    if (got != want) {
        fprintf(stderr, "FAIL %s: got %u, want %u\n", what, got, want);
        failures++;
    }
}

static void check_conversions(void)
{
    const uint32_t max24 = (1u << 24) - 1;
    expect_u32("depth 0.3 (a tie at 24 bits, to even)", pgl_frag_depth_to_fixed(0.3, max24),
               5033164);
    expect_u32("depth -0.1", pgl_frag_depth_to_fixed(-0.1, max24), 0);
    expect_u32("depth NaN", pgl_frag_depth_to_fixed(NAN, max24), 0);
    expect_u32("depth 1", pgl_frag_depth_to_fixed(1.0, max24), max24);
    expect_u32("depth 2", pgl_frag_depth_to_fixed(2.0, max24), max24);
    expect_u32("depth 0.5 at 16 bits", pgl_frag_depth_to_fixed(0.5, 65535), 32768);
    expect_u32("colour 0.5/255", pgl_frag_color_to_ubyte(0.5f / 255.0f), 0);
    expect_u32("colour 1.5/255", pgl_frag_color_to_ubyte(1.5f / 255.0f), 2);
    expect_u32("colour 0.5", pgl_frag_color_to_ubyte(0.5f), 128);
    expect_u32("colour -1", pgl_frag_color_to_ubyte(-1.0f), 0);
    expect_u32("colour NaN", pgl_frag_color_to_ubyte(NAN), 0);
    expect_u32("colour 1", pgl_frag_color_to_ubyte(1.0f), 255);
    expect_u32("colour 7", pgl_frag_color_to_ubyte(7.0f), 255);
}

static void random_state(pgl_frag_state *st)
{
    memset(st, 0, sizeof *st);
    st->depth_test = next_u32() % 4 != 0;
    /* Mostly the functions of the fast loops, sometimes any. */
    static const uint8_t common[] = {PGL_DEPTH_LESS, PGL_DEPTH_LEQUAL, PGL_DEPTH_ALWAYS};
    st->depth_func = next_u32() % 4 ? common[next_u32() % 3] : (uint8_t)(next_u32() % 8);
    st->depth_write = next_u32() % 5 != 0;
    int all = next_u32() % 4 != 0;
    for (int ch = 0; ch < 4; ch++)
        st->color_write[ch] = all ? 1 : (uint8_t)(next_u32() % 2);
    if (next_u32() % 4 == 0) {
        st->stencil_test = 1;
        st->stencil_func = (uint8_t)(next_u32() % 8);
        st->stencil_ref = (uint8_t)next_u32();
        st->stencil_value_mask = next_u32() % 2 ? 0xFF : (uint8_t)next_u32();
        st->stencil_write_mask = next_u32() % 2 ? 0xFF : (uint8_t)next_u32();
        for (int k = 0; k < 3; k++)
            st->stencil_op[k] = (uint8_t)(next_u32() % 6);
    }
    if (next_u32() % 6 == 0) {
        st->fog = PGL_FOG_LINEAR;
        st->fog_param[0] = 0.5f;
        st->fog_param[1] = 2.0f;
        st->fog_color[0] = 0.2f;
        st->fog_color[1] = 0.4f;
        st->fog_color[2] = 0.6f;
    }
    /* The colour operations (fragment/color_ops.h), each now and then: none of them is
     * the common shape, so a fast loop taken under one would show here. */
    if (next_u32() % 5 == 0) {
        st->alpha_test = 1;
        st->alpha_func = (uint8_t)(next_u32() % 8);
        st->alpha_ref = (uint8_t)next_u32();
    }
    const uint32_t op = next_u32() % 8;
    if (op == 0) {
        st->logic_op = (uint8_t)(1 + next_u32() % 16);
    } else if (op <= 2) {
        st->blend = 1;
        st->blend_src = (uint8_t)(next_u32() % 11);
        st->blend_dst = (uint8_t)(next_u32() % 11);
    }
}

static void random_span(pgl_span *s, int32_t width, int32_t height)
{
    memset(s, 0, sizeof *s);
    s->y = (int32_t)(next_u32() % (uint32_t)(height + 2)) - 1;
    s->x = (int32_t)(next_u32() % (uint32_t)(width + 20)) - 10;
    s->n = 1 + (int32_t)(next_u32() % (uint32_t)(width + 10));
    uint32_t shade = next_u32() % 3;
    s->flags = shade == 0 ? PGL_SPAN_FLAT : shade == 1 ? 0 : PGL_SPAN_PERSPECTIVE;
    if (next_u32() % 3 == 0)
        s->flags |= PGL_SPAN_FOG;
    s->z = range(-0.2f, 1.2f);
    s->dz = range(-0.01f, 0.01f);
    if (next_u32() % 50 == 0)
        s->z = NAN;
    s->q = range(0.2f, 2.0f);
    s->dq = range(-0.001f, 0.001f);
    for (int ch = 0; ch < 4; ch++) {
        s->c[ch] = range(-0.1f, 1.1f);
        s->dc[ch] = s->flags & PGL_SPAN_FLAT ? 0.0f : range(-0.01f, 0.01f);
    }
    s->f = range(0.0f, 3.0f);
    s->df = range(-0.01f, 0.01f);
}

/* The depth test as fragment.h defines it, written out again. */
static int depth_ok(int func, uint32_t in, uint32_t stored)
{
    switch (func) {
    case PGL_DEPTH_NEVER: return 0;
    case PGL_DEPTH_LESS: return in < stored;
    case PGL_DEPTH_EQUAL: return in == stored;
    case PGL_DEPTH_LEQUAL: return in <= stored;
    case PGL_DEPTH_GREATER: return in > stored;
    case PGL_DEPTH_NOTEQUAL: return in != stored;
    case PGL_DEPTH_GEQUAL: return in >= stored;
    default: return 1;
    }
}

/* A stencil operation as section 4.1.4 defines it, through the write mask. */
static uint8_t stencil_op_ref(int op, uint8_t v, uint8_t ref, uint8_t mask)
{
    int r;
    switch (op) {
    case PGL_STENCIL_KEEP: r = v; break;
    case PGL_STENCIL_ZERO: r = 0; break;
    case PGL_STENCIL_REPLACE: r = ref; break;
    case PGL_STENCIL_INCR: r = v == 255 ? 255 : v + 1; break;
    case PGL_STENCIL_DECR: r = v == 0 ? 0 : v - 1; break;
    default: r = 255 - v; break;
    }
    return (uint8_t)((v & ~mask) | (r & mask));
}

/* The stencil and depth tests and writes of a span, pixel by pixel, on band c's depth and
 * stencil (the span's colour is not modelled). */
static void reference_span(const pgl_band *c, const pgl_frag_state *st, const pgl_span *s)
{
    int32_t row = pgl_band_row(c, s->y);
    if (row < 0)
        return;
    for (int64_t k = 0; k < s->n; k++) {
        int64_t x = (int64_t)s->x + k;
        if (x < 0 || x >= c->width)
            continue;
        size_t at = (size_t)row * (size_t)c->width + (size_t)x;
        uint8_t *sv = &c->stencil[at];
        if (st->stencil_test) {
            unsigned m = st->stencil_value_mask;
            if (!depth_ok(st->stencil_func, st->stencil_ref & m, *sv & m)) {
                *sv = stencil_op_ref(st->stencil_op[0], *sv, st->stencil_ref,
                                     st->stencil_write_mask);
                continue;
            }
        }
        int outcome = 2;
        if (st->depth_test) {
            uint32_t zf = pgl_frag_depth_to_fixed(s->z + (float)k * s->dz, c->depth_max);
            if (!depth_ok(st->depth_func, zf, c->depth[at]))
                outcome = 1;
            else if (st->depth_write)
                c->depth[at] = zf;
        }
        if (st->stencil_test)
            *sv = stencil_op_ref(st->stencil_op[outcome], *sv, st->stencil_ref,
                                 st->stencil_write_mask);
    }
}

/* pgl_frag_depth_pass (the texture stage's early depth) on a window of the span
 * against the definition: the pixel is in the band and passes the test now. */
static void check_depth_pass(const pgl_band *band, const pgl_frag_state *st, const pgl_span *s)
{
    uint8_t pass[256];
    int32_t first = (int32_t)(next_u32() % (uint32_t)(s->n + 4)) - 2;
    int32_t n = 1 + (int32_t)(next_u32() % 200);
    int32_t count = pgl_frag_depth_pass(band, st, s, first, n, pass);
    int32_t want_count = 0;
    int32_t row = pgl_band_row(band, s->y);
    for (int32_t i = 0; i < n; i++) {
        int64_t k = (int64_t)first + i, x = (int64_t)s->x + k;
        int want = row >= 0 && k >= 0 && k < s->n && x >= 0 && x < band->width;
        /* With the stencil test on, every pixel goes on: a depth failure writes too. */
        if (want && st->depth_test && !st->stencil_test) {
            uint32_t zf = pgl_frag_depth_to_fixed(s->z + (float)k * s->dz, band->depth_max);
            want = depth_ok(st->depth_func, zf,
                            band->depth[(size_t)row * (size_t)band->width + (size_t)x]);
        }
        want_count += want;
        if (pass[i] != want) {
            fprintf(stderr, "FAIL early depth: span y %d x %d n %d, pixel %lld: %d, want %d\n",
                    s->y, s->x, s->n, (long long)k, pass[i], want);
            failures++;
            return;
        }
    }
    if (count != want_count) {
        fprintf(stderr, "FAIL early depth: %d pass, want %d\n", count, want_count);
        failures++;
    }
}

int main(void)
{
    check_conversions();

    const int32_t width = 97, height = 13;
    /* Interleaved rows of three ranks, this one rank 1: rows 1, 4, 7, 10. */
    pgl_band a = {.width = width, .height = height, .y0 = 1, .ystep = 3, .rows = 4,
                  .depth_max = (1u << 24) - 1};
    size_t pixels = (size_t)width * (size_t)a.rows;
    a.color = malloc(pixels * 4);
    a.depth = malloc(pixels * sizeof *a.depth);
    a.stencil = malloc(pixels);
    pgl_band b = a;
    b.color = malloc(pixels * 4);
    b.depth = malloc(pixels * sizeof *b.depth);
    b.stencil = malloc(pixels);
    pgl_band c = a;
    c.color = NULL;
    c.depth = malloc(pixels * sizeof *c.depth);
    c.stencil = malloc(pixels);
    if (!a.color || !a.depth || !b.color || !b.depth || !a.stencil || !b.stencil ||
        !c.depth || !c.stencil)
        return 2;
    for (size_t i = 0; i < pixels; i++)
        a.stencil[i] = (uint8_t)next_u32();
    memcpy(b.stencil, a.stencil, pixels);
    memcpy(c.stencil, a.stencil, pixels);
    uint8_t *initial_stencil = malloc(pixels);
    if (!initial_stencil)
        return 2;
    memcpy(initial_stencil, a.stencil, pixels);
    for (size_t i = 0; i < pixels * 4; i++)
        a.color[i] = (uint8_t)next_u32();
    for (size_t i = 0; i < pixels; i++)
        a.depth[i] = next_u32() & a.depth_max;
    memcpy(b.color, a.color, pixels * 4);
    memcpy(b.depth, a.depth, pixels * sizeof *a.depth);
    memcpy(c.depth, a.depth, pixels * sizeof *a.depth);
    uint8_t *initial = malloc(pixels * 4);
    if (!initial)
        return 2;
    memcpy(initial, a.color, pixels * 4);

    long spans = 0, stencil_spans = 0;
    const int wide = pgl_frag_wide_supported();
    printf("eight-wide loops: %s\n", wide ? "yes" : "not on this processor");
    for (int round = 0; round < 40000 && failures < 10; round++) {
        /* The second half: the four-wide loops. */
        const int wide_now = round < 20000 && wide;
        pgl_frag_state st;
        pgl_span s;
        random_state(&st);
        random_span(&s, width, height);
        check_depth_pass(&a, &st, &s);
        pgl_frag_apply_span(&a, &st, &s, wide_now);
        pgl_frag_apply_span_general(&b, &st, &s);
        /* The rules written out here know no alpha test (test_color_ops and the scenes
         * hold it): under it the third band takes the stage's result, and the rules
         * check the spans without one. */
        if (st.alpha_test) {
            memcpy(c.stencil, a.stencil, pixels);
            memcpy(c.depth, a.depth, pixels * sizeof *a.depth);
        } else {
            reference_span(&c, &st, &s);
        }
        spans++;
        stencil_spans += st.stencil_test;
        if (memcmp(a.stencil, c.stencil, pixels) != 0 ||
            memcmp(a.depth, c.depth, pixels * sizeof *a.depth) != 0) {
            fprintf(stderr,
                    "FAIL span %ld (y %d x %d n %d; stencil test %d func %d ref %d masks %02x "
                    "%02x ops %d %d %d; depth test %d func %d): stencil or depth differ from "
                    "the rules\n",
                    spans, s.y, s.x, s.n, st.stencil_test, st.stencil_func, st.stencil_ref,
                    st.stencil_value_mask, st.stencil_write_mask, st.stencil_op[0],
                    st.stencil_op[1], st.stencil_op[2], st.depth_test, st.depth_func);
            failures++;
            memcpy(c.stencil, a.stencil, pixels);
            memcpy(c.depth, a.depth, pixels * sizeof *a.depth);
        }
        if (memcmp(a.stencil, b.stencil, pixels) != 0) {
            fprintf(stderr, "FAIL span %ld: the stencil planes of the two loops differ\n", spans);
            failures++;
            memcpy(b.stencil, a.stencil, pixels);
        }
        if (memcmp(a.color, b.color, pixels * 4) != 0 ||
            memcmp(a.depth, b.depth, pixels * sizeof *a.depth) != 0) {
            fprintf(stderr,
                    "FAIL span %ld (y %d x %d n %d flags %u; depth test %d func %d write %d, "
                    "mask %d%d%d%d, fog %d, alpha test %d, blend %d, logic op %d): fast and "
                    "general loops differ\n",
                    spans, s.y, s.x, s.n, s.flags, st.depth_test, st.depth_func,
                    st.depth_write, st.color_write[0], st.color_write[1], st.color_write[2],
                    st.color_write[3], st.fog, st.alpha_test, st.blend, st.logic_op);
            failures++;
            memcpy(b.color, a.color, pixels * 4);
            memcpy(b.depth, a.depth, pixels * sizeof *a.depth);
        }
    }
    /* The test can only pass if the spans really wrote something. */
    size_t changed = 0;
    for (size_t i = 0; i < pixels * 4; i++)
        changed += a.color[i] != initial[i];
    if (changed < pixels) {
        fprintf(stderr, "FAIL: no span reached the band\n");
        failures++;
    }
    /* ... and the stencil test really ran and changed the buffer. */
    size_t stencil_changed = 0;
    for (size_t i = 0; i < pixels; i++)
        stencil_changed += a.stencil[i] != initial_stencil[i];
    if (stencil_spans < 1000 || stencil_changed < pixels / 4) {
        fprintf(stderr, "FAIL: %ld spans under the stencil test changed %zu values\n",
                stencil_spans, stencil_changed);
        failures++;
    }
    free(initial_stencil);
    free(initial);
    free(a.stencil);
    free(b.stencil);
    free(c.stencil);
    free(c.depth);
    free(a.color);
    free(a.depth);
    free(b.color);
    free(b.depth);
    printf("%ld spans, %d failures\n", spans, failures);
    return failures ? 1 : 0;
}
