/* Unit test of the exchange's message checker, pgl_exchange_check_message
 * (src/exchange/exchange.h): what an owner accepts from the wire before it trusts a
 * count.
 *
 * Hand-made malformed messages (bad magic, version, kind, a count that does not match the
 * size or exceeds the limit, truncated headers, a DONE with spans) must be refused and
 * well-formed ones accepted. Then a seeded random loop mutates valid messages (flipped
 * bits, overwritten bytes, truncation and extension, header fields set to edge values)
 * and compares the checker's verdict with an independent statement of the rule; a crash
 * (the test runs under ASan in the sanitized build) or a wrong verdict fails. Forwarded
 * messages of two-step routing go through pgl_exchange_check_relay the same way (hand-made
 * cases: limits on spans and sources, sizes, kind, the header's unused watermark). No MPI. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exchange/exchange.h"

static int failures;

#define EXPECT(cond, ...)                                   \
    do {                                                    \
        if (!(cond)) {                                      \
            failures++;                                     \
            fprintf(stderr, "%s:%d: ", __FILE__, __LINE__); \
            fprintf(stderr, __VA_ARGS__);                   \
            fputc('\n', stderr);                            \
        }                                                   \
    } while (0)

enum { MAX_SPANS = 64 };

/* A message of kind with count spans (their contents are arbitrary). */
static size_t make(unsigned char *buf, int kind, uint32_t count)
{
    pgl_exchange_header h = {PGL_EXCHANGE_MAGIC, PGL_EXCHANGE_VERSION, (uint16_t)kind, count,
                             3, 77, 0};
    memcpy(buf, &h, sizeof h);
    for (size_t i = 0; i < count * sizeof(pgl_span); i++)
        buf[sizeof h + i] = (unsigned char)(i * 31 + 7);
    return sizeof h + count * sizeof(pgl_span);
}

/* The rule, said independently of the implementation. */
static int well_formed(const unsigned char *msg, size_t bytes, int max_spans)
{
    pgl_exchange_header h;
    if (bytes < sizeof h)
        return 0;
    memcpy(&h, msg, sizeof h);
    if (h.magic != PGL_EXCHANGE_MAGIC || h.version != PGL_EXCHANGE_VERSION)
        return 0;
    if (h.kind == PGL_MSG_DONE)
        return h.count == 0 && bytes == sizeof h;
    if (h.kind != PGL_MSG_SPANS || max_spans < 0 || h.count > (uint32_t)max_spans)
        return 0;
    return bytes == sizeof h + (size_t)h.count * sizeof(pgl_span);
}

static void set_field(unsigned char *buf, size_t offset, const void *v, size_t n)
{
    memcpy(buf + offset, v, n);
}

static void malformed(void)
{
    static unsigned char buf[sizeof(pgl_exchange_header) + (MAX_SPANS + 2) * sizeof(pgl_span)];
    const size_t hs = sizeof(pgl_exchange_header);
    size_t n;

    n = make(buf, PGL_MSG_SPANS, 5);
    EXPECT(pgl_exchange_check_message(buf, n, MAX_SPANS) == 0, "5 spans refused");
    n = make(buf, PGL_MSG_SPANS, 0);
    EXPECT(pgl_exchange_check_message(buf, n, MAX_SPANS) == 0, "a bare watermark refused");
    n = make(buf, PGL_MSG_DONE, 0);
    EXPECT(pgl_exchange_check_message(buf, n, MAX_SPANS) == 0, "DONE refused");
    n = make(buf, PGL_MSG_SPANS, MAX_SPANS);
    EXPECT(pgl_exchange_check_message(buf, n, MAX_SPANS) == 0, "a full message refused");

    n = make(buf, PGL_MSG_SPANS, 5);
    uint32_t magic = PGL_EXCHANGE_MAGIC ^ 0x100u;
    set_field(buf, offsetof(pgl_exchange_header, magic), &magic, sizeof magic);
    EXPECT(pgl_exchange_check_message(buf, n, MAX_SPANS) != 0, "bad magic accepted");

    n = make(buf, PGL_MSG_SPANS, 5);
    uint16_t version = PGL_EXCHANGE_VERSION + 1;
    set_field(buf, offsetof(pgl_exchange_header, version), &version, sizeof version);
    EXPECT(pgl_exchange_check_message(buf, n, MAX_SPANS) != 0, "version 2 accepted");
    version = 0;
    set_field(buf, offsetof(pgl_exchange_header, version), &version, sizeof version);
    EXPECT(pgl_exchange_check_message(buf, n, MAX_SPANS) != 0, "version 0 accepted");

    for (unsigned kind = 0; kind < 8; kind++) {
        if (kind == PGL_MSG_SPANS || kind == PGL_MSG_DONE)
            continue;
        n = make(buf, (int)kind, 0);
        EXPECT(pgl_exchange_check_message(buf, n, MAX_SPANS) != 0, "kind %u accepted", kind);
    }
    n = make(buf, 0xFFFF, 0);
    EXPECT(pgl_exchange_check_message(buf, n, MAX_SPANS) != 0, "kind 0xFFFF accepted");

    /* The count says more or fewer spans than the bytes hold. */
    n = make(buf, PGL_MSG_SPANS, 5);
    EXPECT(pgl_exchange_check_message(buf, n - sizeof(pgl_span), MAX_SPANS) != 0,
           "count 5 with 4 spans accepted");
    EXPECT(pgl_exchange_check_message(buf, n + sizeof(pgl_span), MAX_SPANS) != 0,
           "count 5 with 6 spans accepted");
    EXPECT(pgl_exchange_check_message(buf, n - 1, MAX_SPANS) != 0, "a short span accepted");
    EXPECT(pgl_exchange_check_message(buf, n + 1, MAX_SPANS) != 0, "a trailing byte accepted");
    /* More than the owner's limit, even when the bytes match. */
    n = make(buf, PGL_MSG_SPANS, MAX_SPANS + 1);
    EXPECT(pgl_exchange_check_message(buf, n, MAX_SPANS) != 0, "over the limit accepted");
    EXPECT(pgl_exchange_check_message(buf, n, -1) != 0, "a negative limit accepts");
    /* Counts whose byte size overflows 32 bits must not wrap into a match. */
    uint32_t huge = UINT32_MAX;
    set_field(buf, offsetof(pgl_exchange_header, count), &huge, sizeof huge);
    EXPECT(pgl_exchange_check_message(buf, hs, INT32_MAX) != 0, "count 2^32-1 accepted");
    /* A DONE carrying spans. */
    n = make(buf, PGL_MSG_DONE, 2);
    EXPECT(pgl_exchange_check_message(buf, n, MAX_SPANS) != 0, "DONE with spans accepted");
    /* Truncated headers, down to nothing. */
    make(buf, PGL_MSG_DONE, 0);
    for (size_t k = 0; k < hs; k++)
        EXPECT(pgl_exchange_check_message(buf, k, MAX_SPANS) != 0,
               "a %zu-byte header accepted", k);
}

/* Mutations of valid messages; the checker must agree with well_formed. */
static void fuzz(unsigned long iterations, uint64_t seed)
{
    const size_t cap = sizeof(pgl_exchange_header) + (MAX_SPANS + 4) * sizeof(pgl_span);
    unsigned char *buf = malloc(cap);
    uint64_t s = seed;
    unsigned long accepted = 0;
    for (unsigned long it = 0; it < iterations; it++) {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        uint64_t r = s;
        int kind = (r & 1) ? PGL_MSG_SPANS : PGL_MSG_DONE;
        uint32_t count = kind == PGL_MSG_DONE ? 0 : (uint32_t)((r >> 1) % (MAX_SPANS + 1));
        size_t n = make(buf, kind, count);
        int mutations = (int)((r >> 8) % 4);
        for (int m = 0; m < mutations; m++) {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            uint64_t q = s;
            size_t at = (size_t)((q >> 8) % sizeof(pgl_exchange_header));
            switch (q % 6) {
            case 0: /* flip a bit of the header */
                buf[at] ^= (unsigned char)(1u << ((q >> 20) % 8));
                break;
            case 1: /* overwrite a header byte */
                buf[at] = (unsigned char)(q >> 24);
                break;
            case 2: /* truncate anywhere */
                n = (size_t)((q >> 16) % (n + 1));
                break;
            case 3: /* extend, up to the buffer */
                n += (size_t)((q >> 16) % (cap - n + 1));
                break;
            case 4: { /* an edge value in a header field */
                static const uint32_t edges[] = {0, 1, MAX_SPANS, MAX_SPANS + 1, 0x7FFFFFFFu,
                                                 0x80000000u, UINT32_MAX};
                uint32_t v = edges[(q >> 16) % (sizeof edges / sizeof edges[0])];
                memcpy(buf + offsetof(pgl_exchange_header, count), &v, sizeof v);
                break;
            }
            default: /* another kind */
                buf[offsetof(pgl_exchange_header, kind)] = (unsigned char)((q >> 16) % 4);
                break;
            }
        }
        int max_spans = (r >> 40) % 16 == 0 ? (int)((r >> 44) % (MAX_SPANS + 1)) : MAX_SPANS;
        int got = pgl_exchange_check_message(buf, n, max_spans) == 0;
        int want = well_formed(buf, n, max_spans);
        accepted += (unsigned long)got;
        if (got != want) {
            EXPECT(0, "iteration %lu (seed %llu): %s a message of %zu bytes (limit %d)", it,
                   (unsigned long long)seed, got ? "accepted" : "refused", n, max_spans);
            if (failures > 20)
                break;
        }
    }
    /* The loop must exercise both verdicts, or it proves nothing. */
    EXPECT(accepted > iterations / 10 && accepted < iterations - iterations / 10,
           "fuzz accepted %lu of %lu: the mutations are unbalanced", accepted, iterations);
    free(buf);
}

/* Forwarded messages (two-step routing): header, source marks, spans, one tag a span. */
static size_t make_relay(unsigned char *buf, uint32_t count, uint32_t sources)
{
    pgl_exchange_header h = {PGL_EXCHANGE_MAGIC, PGL_EXCHANGE_VERSION, PGL_MSG_RELAY, count,
                             0, 0, sources};
    memcpy(buf, &h, sizeof h);
    size_t n = pgl_exchange_relay_bytes(count, sources);
    for (size_t i = sizeof h; i < n; i++)
        buf[i] = (unsigned char)(i * 13 + 1);
    return n;
}

static void relay_messages(void)
{
    static unsigned char buf[4096];
    const size_t hs = sizeof(pgl_exchange_header);
    size_t n = make_relay(buf, 5, 3);
    EXPECT(n == hs + 3 * sizeof(pgl_exchange_relay_mark) + 5 * (sizeof(pgl_span) + 4),
           "relay size %zu", n);
    EXPECT(pgl_exchange_check_relay(buf, n, 8, 4) == 0, "5 spans of 3 sources refused");
    EXPECT(pgl_exchange_check_message(buf, n, 8) != 0, "a relay message taken as spans");
    EXPECT(pgl_exchange_check_relay(buf, n, 4, 4) != 0, "5 spans over a limit of 4");
    EXPECT(pgl_exchange_check_relay(buf, n, 8, 2) != 0, "3 sources over a limit of 2");
    EXPECT(pgl_exchange_check_relay(buf, n - 1, 8, 4) != 0, "truncated relay accepted");
    EXPECT(pgl_exchange_check_relay(buf, n + 4, 8, 4) != 0, "extended relay accepted");
    EXPECT(pgl_exchange_check_relay(buf, hs - 1, 8, 4) != 0, "short header accepted");
    n = make_relay(buf, 0, 2);
    EXPECT(pgl_exchange_check_relay(buf, n, 8, 4) == 0, "bare marks refused");
    uint32_t v = 1;
    set_field(buf, offsetof(pgl_exchange_header, wm_order), &v, sizeof v);
    EXPECT(pgl_exchange_check_relay(buf, n, 8, 4) != 0, "relay with a header watermark");
    n = make_relay(buf, 2, 1);
    uint16_t k = PGL_MSG_SPANS;
    set_field(buf, offsetof(pgl_exchange_header, kind), &k, sizeof k);
    EXPECT(pgl_exchange_check_relay(buf, n, 8, 4) != 0, "spans kind taken as relay");
    n = make_relay(buf, 2, 1);
    v = UINT32_MAX;
    set_field(buf, offsetof(pgl_exchange_header, reserved), &v, sizeof v);
    EXPECT(pgl_exchange_check_relay(buf, n, 8, INT32_MAX) != 0, "2^32 - 1 sources accepted");
}

int main(int argc, char **argv)
{
    unsigned long iterations = argc > 1 ? strtoul(argv[1], NULL, 10) : 300000;
    malformed();
    relay_messages();
    fuzz(iterations, 0x5EED5EED12345678ull);
    printf("%s: %d failure(s)\n", failures ? "FAIL" : "PASS", failures);
    return failures ? 1 : 0;
}
