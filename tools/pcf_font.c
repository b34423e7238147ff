/* pcf_font: converts X bitmap fonts (PCF, gzip-compressed as Debian ships them) into
 * the C tables of GLUT's bitmap fonts (src/glut/fonts.h). Run at build time, so the
 * glyphs come from the packaged font files, never typed in.
 *
 *   pcf_font OUT.c  SYMBOL=FILE.pcf.gz [SYMBOL=FILE.pcf.gz ...]
 *   pcf_font OUT.c --empty SYMBOL...      (no font files: fonts without glyphs)
 *
 * Reads the metrics, bitmaps, encodings and accelerators tables of each file (either
 * byte order, any glyph padding and bit order), keeps codes 0..255, and writes each
 * glyph's ink box in glBitmap's layout. The line height GLUT reports is the highest
 * ascent plus the deepest descent of the glyphs kept, plus one, which is what freeglut
 * reports for these fonts (the glut.font_metrics test holds it to freeglut's). The input is a build dependency, but
 * it is still parsed with every size and offset checked. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#define PCF_ACCELERATORS (1u << 1)
#define PCF_METRICS (1u << 2)
#define PCF_BITMAPS (1u << 3)
#define PCF_BDF_ENCODINGS (1u << 5)
#define PCF_BDF_ACCELERATORS (1u << 8)
#define PCF_COMPRESSED_METRICS 0x100u

typedef struct blob { unsigned char *p; size_t n; } blob;

static void die(const char *what, const char *file)
{
    fprintf(stderr, "pcf_font: %s: %s\n", file, what);
    exit(1);
}

static blob read_gz(const char *file)
{
    gzFile f = gzopen(file, "rb");
    if (!f)
        die("cannot open", file);
    blob b = {NULL, 0};
    size_t cap = 0;
    for (;;) {
        if (b.n + 65536 > cap) {
            cap = cap ? cap * 2 : 1 << 20;
            if (cap > (64u << 20))
                die("larger than 64 MiB", file);
            b.p = realloc(b.p, cap);
            if (!b.p)
                die("out of memory", file);
        }
        int got = gzread(f, b.p + b.n, 65536);
        if (got < 0)
            die("not readable as gzip", file);
        if (got == 0)
            break;
        b.n += (size_t)got;
    }
    gzclose(f);
    return b;
}

typedef struct reader { const blob *b; size_t at, end; int msb; const char *file; } reader;

static uint32_t u32(reader *r)
{
    if (r->at + 4 > r->end)
        die("truncated table", r->file);
    const unsigned char *p = r->b->p + r->at;
    r->at += 4;
    return r->msb ? (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]
                  : (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
}

static int16_t s16(reader *r)
{
    if (r->at + 2 > r->end)
        die("truncated table", r->file);
    const unsigned char *p = r->b->p + r->at;
    r->at += 2;
    return (int16_t)(r->msb ? (p[0] << 8 | p[1]) : (p[1] << 8 | p[0]));
}

static unsigned u8(reader *r)
{
    if (r->at + 1 > r->end)
        die("truncated table", r->file);
    return r->b->p[r->at++];
}

/* Positions r at the start of the table of type, past its format word. */
static int table(const blob *b, const char *file, uint32_t type, reader *r, uint32_t *format)
{
    reader head = {b, 0, b->n, 0, file};
    if (b->n < 8 || memcmp(b->p, "\1fcp", 4) != 0)
        die("not a PCF font", file);
    head.at = 4;
    uint32_t count = u32(&head);
    if (count > 64)
        die("too many tables", file);
    for (uint32_t i = 0; i < count; i++) {
        uint32_t t = u32(&head), fmt = u32(&head), size = u32(&head), offset = u32(&head);
        (void)fmt;
        if (t != type)
            continue;
        /* The fonts' last table may claim a few bytes past the file's end: read what
         * is there, every read checked. */
        if (offset > b->n || b->n - offset < 4)
            die("table outside the file", file);
        if (size > b->n - offset)
            size = (uint32_t)(b->n - offset);
        reader at = {b, offset, offset + size, 0, file};
        *format = u32(&at); /* always little-endian */
        at.msb = (*format & 4) != 0;
        *r = at;
        return 0;
    }
    return -1;
}

typedef struct metric { int lsb, rsb, width, ascent, descent; } metric;

static void convert(FILE *out, const char *symbol, const char *file)
{
    blob b = read_gz(file);
    reader r;
    uint32_t fmt;
    /* Metrics. */
    if (table(&b, file, PCF_METRICS, &r, &fmt) != 0)
        die("no metrics table", file);
    uint32_t nglyphs;
    metric *m;
    if (fmt & PCF_COMPRESSED_METRICS) {
        nglyphs = (uint16_t)s16(&r);
        m = calloc(nglyphs + 1, sizeof *m);
        for (uint32_t i = 0; i < nglyphs; i++) {
            m[i].lsb = (int)u8(&r) - 0x80;
            m[i].rsb = (int)u8(&r) - 0x80;
            m[i].width = (int)u8(&r) - 0x80;
            m[i].ascent = (int)u8(&r) - 0x80;
            m[i].descent = (int)u8(&r) - 0x80;
        }
    } else {
        nglyphs = u32(&r);
        if (nglyphs > 65536)
            die("too many glyphs", file);
        m = calloc(nglyphs + 1, sizeof *m);
        for (uint32_t i = 0; i < nglyphs; i++) {
            m[i].lsb = s16(&r);
            m[i].rsb = s16(&r);
            m[i].width = s16(&r);
            m[i].ascent = s16(&r);
            m[i].descent = s16(&r);
            (void)s16(&r);
        }
    }
    /* Bitmaps. */
    if (table(&b, file, PCF_BITMAPS, &r, &fmt) != 0)
        die("no bitmaps table", file);
    const int pad = 1 << (fmt & 3), msb_bit = (fmt & 8) != 0;
    const int unit = 1 << ((fmt >> 4) & 3), msb_byte = (fmt & 4) != 0;
    if (u32(&r) != nglyphs)
        die("bitmap and metric counts differ", file);
    uint32_t *offsets = calloc(nglyphs + 1, sizeof *offsets);
    for (uint32_t i = 0; i < nglyphs; i++)
        offsets[i] = u32(&r);
    uint32_t sizes[4];
    for (int i = 0; i < 4; i++)
        sizes[i] = u32(&r);
    const uint32_t data_size = sizes[fmt & 3];
    if (data_size > r.end - r.at)
        die("bitmap data truncated", file);
    const unsigned char *data = b.p + r.at;
    /* Encodings: code -> glyph. */
    if (table(&b, file, PCF_BDF_ENCODINGS, &r, &fmt) != 0)
        die("no encodings table", file);
    const int min2 = s16(&r), max2 = s16(&r), min1 = s16(&r), max1 = s16(&r);
    const int default_char = (uint16_t)s16(&r);
    if (min2 < 0 || max2 > 255 || min1 < 0 || max1 > 255 || max2 < min2 || max1 < min1)
        die("bad encoding ranges", file);
    const int per_row = max2 - min2 + 1, ncodes = per_row * (max1 - min1 + 1);
    uint16_t *encoding = malloc(sizeof *encoding * (size_t)ncodes);
    for (int i = 0; i < ncodes; i++)
        encoding[i] = (uint16_t)s16(&r);
#define GLYPH_OF(code) \
    (((code) >> 8) < min1 || ((code) >> 8) > max1 || ((code) & 255) < min2 || \
             ((code) & 255) > max2 || \
             encoding[(((code) >> 8) - min1) * per_row + ((code) & 255) - min2] >= nglyphs \
         ? -1 : (int)encoding[(((code) >> 8) - min1) * per_row + ((code) & 255) - min2])
    /* GLUT's codes are Latin-1, which Unicode fonts hold at the same codes, except
     * three that freeglut's proportional fonts took from the X fonts of their day: the
     * apostrophe and the grave accent as the right and left quotation marks, and the
     * hyphen as the minus sign (the glut.font_metrics test shows freeglut's widths for
     * them; its fixed fonts keep the plain characters). A code the font lacks is drawn
     * as a space, as freeglut's fonts have it. */
    int glyph_of[256];
    (void)default_char;
    const int fallback = GLYPH_OF(' ');
    int fixed = 1;
    for (int c = 33; c < 127 && fixed; c++) {
        const int g = GLYPH_OF(c), first = GLYPH_OF('!');
        fixed = g < 0 || first < 0 || m[g].width == m[first].width;
    }
    for (int c = 0; c < 256; c++) {
        int code = fixed ? c : c == 0x27 ? 0x2019 : c == 0x60 ? 0x2018 : c == 0x2D ? 0x2212 : c;
        int g = GLYPH_OF(code);
        if (g < 0 && code != c)
            g = GLYPH_OF(c);
        glyph_of[c] = g >= 0 ? g : fallback;
    }
    glyph_of[0] = -1;
#undef GLYPH_OF
    free(encoding);
    /* Accelerators: checked for, the flags skipped. */
    if (table(&b, file, PCF_BDF_ACCELERATORS, &r, &fmt) != 0 &&
        table(&b, file, PCF_ACCELERATORS, &r, &fmt) != 0)
        die("no accelerators table", file);
    r.at += 8; /* the flag bytes */
    (void)u32(&r); /* the font's ascent and descent: GLUT's line height is the ink's */
    (void)u32(&r);
    int max_ascent = 0, max_descent = 0;
    for (int c = 0; c < 256; c++)
        if (glyph_of[c] >= 0) {
            if (m[glyph_of[c]].ascent > max_ascent)
                max_ascent = m[glyph_of[c]].ascent;
            if (m[glyph_of[c]].descent > max_descent)
                max_descent = m[glyph_of[c]].descent;
        }

    /* The bits, glyph by glyph, rows flipped to bottom first. */
    fprintf(out, "static const unsigned char %s_bits[] = {", symbol);
    uint32_t offset = 0;
    char glyph_rows[256][96];
    for (int c = 0; c < 256; c++) {
        const int g = glyph_of[c];
        if (g < 0) {
            snprintf(glyph_rows[c], sizeof glyph_rows[c], "{0, 0, 0, 0, 0, 0}");
            continue;
        }
        const metric *gm = &m[g];
        const int w = gm->rsb - gm->lsb, h = gm->ascent + gm->descent;
        if (w < 0 || h < 0 || w > 256 || h > 256)
            die("glyph too large", file);
        const int in_row = (w + 7) / 8;
        const int stride = ((in_row + pad - 1) / pad) * pad;
        if (offsets[g] > data_size || (uint64_t)stride * (uint64_t)h > data_size - offsets[g])
            die("glyph outside the bitmap data", file);
        for (int y = h - 1; y >= 0; y--) {
            for (int k = 0; k < in_row; k++) {
                /* Byte k of the row as stored: undo the scan-unit byte order. */
                int idx = k;
                if (msb_byte != msb_bit && unit > 1)
                    idx = (k / unit) * unit + (unit - 1 - k % unit);
                unsigned v = idx < stride ? data[offsets[g] + (uint32_t)(y * stride + idx)] : 0;
                if (!msb_bit) { /* reverse the bits: leftmost pixel to the top bit */
                    unsigned rev = 0;
                    for (int bit = 0; bit < 8; bit++)
                        if (v & (1u << bit))
                            rev |= 0x80u >> bit;
                    v = rev;
                }
                if ((k + 1) * 8 > w) /* clear bits past the glyph's width */
                    v &= 0xFFu << ((k + 1) * 8 - w) & 0xFFu;
                fprintf(out, "%s0x%02x,", (offset % 16) ? "" : "\n    ", v);
                offset++;
            }
        }
        snprintf(glyph_rows[c], sizeof glyph_rows[c], "{%d, %d, %d, %d, %d, %u}", w, h,
                 -gm->lsb, gm->descent, gm->width, offset - (uint32_t)(in_row * h));
    }
    fprintf(out, "%s0};\n", offset % 16 ? "\n    " : "    ");
    fprintf(out, "static const pgl_glut_glyph %s_glyphs[256] = {\n", symbol);
    for (int c = 0; c < 256; c++)
        fprintf(out, "    %s,\n", glyph_rows[c]);
    fprintf(out, "};\n");
    const char *base = strrchr(file, '/');
    fprintf(out, "const pgl_glut_bitmap_font %s = {\"%s\", %d, %s_glyphs, %s_bits};\n\n",
            symbol, base ? base + 1 : file, max_ascent + max_descent + 1, symbol, symbol);
    free(offsets);
    free(m);
    free(b.p);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: pcf_font OUT.c SYMBOL=FILE.pcf.gz ... | --empty SYMBOL ...\n");
        return 2;
    }
    FILE *out = fopen(argv[1], "w");
    if (!out)
        die("cannot write", argv[1]);
    fprintf(out, "/* Made by tools/pcf_font.c from the X bitmap fonts; do not edit. */\n"
                 "#include \"glut/fonts.h\"\n\n");
    const int empty = strcmp(argv[2], "--empty") == 0;
    for (int i = empty ? 3 : 2; i < argc; i++) {
        if (empty) {
            fprintf(out, "static const pgl_glut_glyph %s_glyphs[256];\n"
                         "const pgl_glut_bitmap_font %s = {\"(none)\", 0, %s_glyphs, NULL};\n",
                    argv[i], argv[i], argv[i]);
            continue;
        }
        char *eq = strchr(argv[i], '=');
        if (!eq)
            die("expected SYMBOL=FILE", argv[i]);
        *eq = 0;
        convert(out, argv[i], eq + 1);
    }
    if (fclose(out) != 0)
        die("cannot write", argv[1]);
    return 0;
}
