/* test_obj: the viewer's OBJ reader on good files, on malformed ones, and on damaged
 * copies of the generated wing mesh.
 *
 *   viewer_test_obj WING_SMALL.obj
 *
 * Good files: every corner form, negative indices, polygons of any size triangulated,
 * comments, CRLF line ends, ignored statements, and the normals the expansion gives.
 * Malformed files: each must be refused with a message naming the file and the line,
 * and leave nothing allocated (the sanitized build checks leaks). Damaged copies: the
 * real mesh with bytes overwritten, lines cut or truncated at random (a fixed seed, a
 * bounded count) must load or be refused, never crash. Prints "N passed, N failed". */
#define _POSIX_C_SOURCE 200809L /* fmemopen */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "obj_mesh.h"

static int passed, failed;

static void check(int ok, const char *what)
{
    if (ok) {
        passed++;
    } else {
        failed++;
        printf("FAIL: %s\n", what);
    }
}

static int read_text(const char *text, size_t len, obj_mesh *m, char *err, size_t errlen)
{
    FILE *f = fmemopen((void *)text, len, "r");
    if (!f) {
        snprintf(err, errlen, "fmemopen failed");
        return -1;
    }
    int rc = obj_mesh_read(f, "t.obj", m, err, errlen);
    fclose(f);
    return rc;
}

static void good(const char *name, const char *text, size_t ntris, size_t npos)
{
    obj_mesh m;
    char err[256], what[512];
    int rc = read_text(text, strlen(text), &m, err, sizeof err);
    snprintf(what, sizeof what, "%s: loads (%s)", name, rc ? err : "ok");
    check(rc == 0, what);
    if (rc == 0) {
        snprintf(what, sizeof what, "%s: %zu triangles, %zu positions (got %zu, %zu)", name,
                 ntris, npos, m.ntris, m.npos);
        check(m.ntris == ntris && m.npos == npos, what);
    }
    obj_mesh_free(&m);
}

/* A malformed file: refused, the message names line `line` and contains `needle`. */
static void bad(const char *name, const char *text, size_t len, int line, const char *needle)
{
    obj_mesh m;
    char err[256], want[32], what[512];
    int rc = read_text(text, len, &m, err, sizeof err);
    snprintf(want, sizeof want, "t.obj:%d: ", line);
    snprintf(what, sizeof what, "%s: refused at line %d with '%s' (rc %d, said '%s')", name,
             line, needle, rc, rc ? err : "");
    check(rc != 0 && strncmp(err, want, strlen(want)) == 0 && strstr(err, needle) != NULL,
          what);
    check(m.pos == NULL && m.corner == NULL && m.ntris == 0, "nothing left after a refusal");
}

static void good_files(void)
{
    const char *quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    good("quad", quad, 2, 4);
    good("negative indices", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf -3 -2 -1\n", 1, 3);
    good("corner forms",
         "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
         "f 1/1 2/2 3/3\nf 1//1 2//1 3//1\nf 1/1/1 2/2/1 3/3/1\nf 1 2 3\n",
         4, 3);
    good("comments, blank lines, CRLF, tabs, ignored statements",
         "# a comment\r\n\r\nmtllib x.mtl\r\no thing\r\ng part\r\ns 1\r\nusemtl red\r\n"
         "v\t0 0 0\r\nv 1 0 0 1.0\r\nv 1 1 0 0.5 0.5 0.5\r\nl 1 2\r\nf 1 2 3\r\n",
         1, 3);
    /* A 12-gon: a fan of 10 triangles. */
    char poly[1024];
    size_t n = 0;
    for (int i = 0; i < 12; i++)
        n += (size_t)snprintf(poly + n, sizeof poly - n, "v %f %f 0\n", cos(i * 0.5236),
                              sin(i * 0.5236));
    n += (size_t)snprintf(poly + n, sizeof poly - n, "f");
    for (int i = 1; i <= 12; i++)
        n += (size_t)snprintf(poly + n, sizeof poly - n, " %d", i);
    snprintf(poly + n, sizeof poly - n, "\n");
    good("12-gon", poly, 10, 12);
    good("no final newline", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3", 1, 3);

    /* Expansion: the file's normal where given (normalised), else the smooth normal. */
    obj_mesh m;
    char err[256];
    const char *t = "v 0 0 0\nv 2 0 0\nv 0 2 0\nvn 0 0 5\nf 1//1 2 3\n";
    if (read_text(t, strlen(t), &m, err, sizeof err) == 0) {
        float out[18];
        int rc = obj_mesh_expand(&m, 0, 1, out);
        int ok = rc == 0;
        for (int k = 0; k < 3; k++)
            ok = ok && fabsf(out[6 * k + 0]) < 1e-6f && fabsf(out[6 * k + 1]) < 1e-6f &&
                 fabsf(out[6 * k + 2] - 1.0f) < 1e-6f;
        ok = ok && out[9] == 2.0f && out[10] == 0.0f && out[16] == 2.0f;
        check(ok, "expand: unit normals and the positions in order");
    } else {
        check(0, "expand: the file loads");
    }
    obj_mesh_free(&m);

    /* Expansion by shares gives the same vertices as the whole. */
    float lo[3], hi[3];
    if (read_text(quad, strlen(quad), &m, err, sizeof err) == 0) {
        float whole[36], parts[36];
        int rc = obj_mesh_expand(&m, 0, 2, whole) | obj_mesh_expand(&m, 0, 1, parts) |
                 obj_mesh_expand(&m, 1, 1, parts + 18);
        check(rc == 0 && memcmp(whole, parts, sizeof whole) == 0, "expand: shares = whole");
        obj_mesh_bounds(&m, lo, hi);
        check(lo[0] == 0 && lo[1] == 0 && hi[0] == 1 && hi[1] == 1 && hi[2] == 0, "bounds");
    }
    obj_mesh_free(&m);
}

static void bad_files(void)
{
#define BAD(name, text, line, needle) bad(name, text, sizeof text - 1, line, needle)
    BAD("index 0", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 0 1 2\n", 4, "index 0");
    BAD("index past the end", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n", 4, "out of range");
    BAD("negative past the start", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf -1 -2 -4\n", 4,
        "out of range");
    BAD("face before its vertices", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 1 1 0\n", 1,
        "out of range");
    BAD("huge index", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 99999999999999999999999\n", 4,
        "bad vertex index");
    BAD("normal missing", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1//1 2//1 3//1\n", 4,
        "normal index");
    BAD("texcoord missing", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1/1 2/1 3/1\n", 4,
        "texture index");
    BAD("two corners", "v 0 0 0\nv 1 0 0\nf 1 2\n", 3, "at least 3");
    BAD("empty face", "v 0 0 0\nf\n", 2, "at least 3");
    BAD("four-part corner", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1/1/1/1 2 3\n", 4,
        "more than three parts");
    BAD("trailing slash", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1/ 2 3\n", 4, "texture index");
    BAD("letters in an index", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3x\n", 4, "bad vertex");
    BAD("short vertex", "v 0 0\n", 1, "at least 3");
    BAD("long normal", "vn 0 0 1 1\n", 1, "more than 3");
    BAD("nan", "v nan 0 0\n", 1, "not a finite number");
    BAD("infinity", "v 0 inf 0\n", 1, "not a finite number");
    BAD("overflow", "v 0 0 1e400\n", 1, "not a finite number");
    BAD("too large", "v 0 0 1e35\n", 1, "not a finite number");
    BAD("word for a number", "v 0 zero 0\n", 1, "not a finite number");
    BAD("unknown statement", "v 0 0 0\nbogus 1 2 3\n", 2, "unknown statement");
    BAD("binary, quoted printable", "\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", 1,
        "unknown statement '?PNG'");
    BAD("NUL inside a line", "v 0 0 0\nv 1 0\0 0\n", 2, "NUL");
    BAD("no faces", "v 0 0 0\nv 1 0 0\n", 3, "no faces");
    BAD("empty file", "", 1, "no faces");
#undef BAD
    obj_mesh m;
    char err[256];
    check(obj_mesh_load("/nonexistent/dir/x.obj", &m, err, sizeof err) != 0 &&
              strstr(err, "/nonexistent/dir/x.obj") != NULL,
          "a missing file is refused by name");
    /* A message longer than the caller's buffer is cut, not overrun. */
    char tiny[8];
    check(read_text("f 1 2 3\n", 8, &m, tiny, sizeof tiny) != 0 && strlen(tiny) < sizeof tiny,
          "short error buffer");
}

/* splitmix64, for a reproducible sequence of damage. */
static uint64_t rng = 12345;
static uint64_t next_random(void)
{
    uint64_t z = (rng += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static void damaged_copies(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        check(0, "the wing mesh can be opened");
        return;
    }
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *orig = size > 0 ? malloc((size_t)size) : NULL;
    if (!orig || fread(orig, 1, (size_t)size, f) != (size_t)size) {
        check(0, "the wing mesh can be read");
        fclose(f);
        free(orig);
        return;
    }
    fclose(f);

    obj_mesh m;
    char err[512];
    int rc = read_text(orig, (size_t)size, &m, err, sizeof err);
    check(rc == 0 && m.ntris > 1000 && m.nnormal > 0, "the wing mesh loads");
    size_t full_tris = m.ntris;
    obj_mesh_free(&m);

    char *copy = malloc((size_t)size);
    static const char junk[] = "/-0123456789 \n#fvnte.+x\xff\x00";
    int loaded = 0, refused = 0, rounds = 60;
    for (int i = 0; i < rounds && copy; i++) {
        memcpy(copy, orig, (size_t)size);
        size_t len = (size_t)size;
        int kind = i % 3;
        if (kind == 0) { /* a few bytes overwritten */
            for (int k = 0; k < 8; k++)
                copy[next_random() % len] = junk[next_random() % (sizeof junk - 1)];
        } else if (kind == 1) { /* truncated anywhere */
            len = (size_t)(next_random() % len);
        } else { /* a chunk removed from the middle */
            size_t a = (size_t)(next_random() % len), b = a + (size_t)(next_random() % 4096);
            if (b > len)
                b = len;
            memmove(copy + a, copy + b, len - b);
            len -= b - a;
        }
        if (read_text(copy, len, &m, err, sizeof err) == 0) {
            loaded++;
            float lo[3], hi[3];
            obj_mesh_bounds(&m, lo, hi);
            float *v = malloc(m.ntris * 18 * sizeof *v);
            check(v && obj_mesh_expand(&m, 0, m.ntris, v) == 0 && m.ntris <= 2 * full_tris,
                  "a damaged copy that loads expands");
            free(v);
        } else {
            refused++;
            check(strncmp(err, "t.obj:", 6) == 0, "a refusal names the file");
        }
        obj_mesh_free(&m);
    }
    printf("damaged copies: %d loaded, %d refused\n", loaded, refused);
    free(copy);
    free(orig);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s WING_SMALL.obj\n", argv[0]);
        return 2;
    }
    good_files();
    bad_files();
    damaged_copies(argv[1]);
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
