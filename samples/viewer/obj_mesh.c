/* OBJ reading for the geometry viewer; see obj_mesh.h for what is accepted.
 *
 * One pass over the lines, growing three arrays (positions, normals, triangle corners)
 * by doubling. A face is triangulated as it is read, a fan around its first corner, so
 * a polygon of any size needs no storage of its own. Expected workload: files of a few
 * hundred thousand triangles, read once at start-up on every rank. */
#define _POSIX_C_SOURCE 200809L /* getline */
#include "obj_mesh.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* Indices are stored in 32 bits; keep every count well inside that. */
#define OBJ_MAX_COUNT ((size_t)INT32_MAX)

typedef struct reader {
    const char *name;
    unsigned long line;
    char *err;
    size_t errlen;
    size_t pos_cap, normal_cap, corner_cap;
} reader;

static int fail(reader *r, const char *fmt, ...)
{
    int n = snprintf(r->err, r->errlen, "%s:%lu: ", r->name, r->line);
    if (n >= 0 && (size_t)n < r->errlen) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(r->err + n, r->errlen - (size_t)n, fmt, ap);
        va_end(ap);
    }
    /* The message quotes the file, which may be binary: keep it printable text. */
    for (char *p = r->err; r->errlen && *p; p++)
        if ((unsigned char)*p < 0x20 || (unsigned char)*p >= 0x7f)
            *p = '?';
    return -1;
}

/* Makes room for one more item of size elem in *arr (count used, *cap allocated). */
static int grow(reader *r, void **arr, size_t count, size_t *cap, size_t elem)
{
    if (count < *cap)
        return 0;
    if (count >= OBJ_MAX_COUNT)
        return fail(r, "more than %zu elements of one kind", OBJ_MAX_COUNT);
    size_t ncap = *cap ? 2 * *cap : 1024;
    if (ncap > OBJ_MAX_COUNT)
        ncap = OBJ_MAX_COUNT;
    if (ncap > SIZE_MAX / elem)
        return fail(r, "out of memory");
    void *p = realloc(*arr, ncap * elem);
    if (!p)
        return fail(r, "out of memory after %zu elements", count);
    *arr = p;
    *cap = ncap;
    return 0;
}

/* Blanks between tokens; the line's own end (\n, or \r\n) counts as one. */
static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

/* The next whitespace-separated token of *s (cut in place), or NULL at the end. */
static char *next_token(char **s)
{
    char *p = *s;
    while (is_space(*p))
        p++;
    if (!*p) {
        *s = p;
        return NULL;
    }
    char *start = p;
    while (*p && !is_space(*p))
        p++;
    if (*p)
        *p++ = '\0';
    *s = p;
    return start;
}

static int parse_float(const char *tok, float *out)
{
    char *end;
    errno = 0;
    double d = strtod(tok, &end);
    /* Coordinates beyond 1e30 would overflow a float cross product (vertex normals). */
    if (end == tok || *end || !isfinite(d) || fabs(d) > 1.0e30)
        return -1;
    *out = (float)d;
    return 0;
}

/* Reads "want_min..want_max" numbers after the keyword; the first 3 go into out. */
static int parse_numbers(reader *r, char **rest, const char *what, int want_min,
                         int want_max, float out[3])
{
    int n = 0;
    char *tok;
    while ((tok = next_token(rest)) != NULL) {
        float f;
        if (parse_float(tok, &f) != 0)
            return fail(r, "%s: '%.40s' is not a finite number", what, tok);
        if (n < 3)
            out[n] = f;
        if (++n > want_max)
            return fail(r, "%s: more than %d numbers", what, want_max);
    }
    if (n < want_min)
        return fail(r, "%s: %d number(s), at least %d expected", what, n, want_min);
    return 0;
}

/* One index of a corner: 1-based, or negative counting back from count. */
static int parse_index(reader *r, const char *tok, size_t len, size_t count,
                       const char *what, size_t *out)
{
    char buf[32];
    if (len == 0 || len >= sizeof buf)
        return fail(r, "face: bad %s index '%.*s'", what, (int)(len < 40 ? len : 40), tok);
    memcpy(buf, tok, len);
    buf[len] = '\0';
    char *end;
    errno = 0;
    long long i = strtoll(buf, &end, 10);
    if (*end || errno == ERANGE)
        return fail(r, "face: bad %s index '%s'", what, buf);
    if (i == 0)
        return fail(r, "face: %s index 0 (OBJ indices start at 1)", what);
    if (i > 0 && (unsigned long long)i <= count) {
        *out = (size_t)(i - 1);
        return 0;
    }
    if (i < 0 && (unsigned long long)(-(i + 1)) < count) {
        *out = count - (size_t)(-i);
        return 0;
    }
    return fail(r, "face: %s index %lld out of range (%zu defined so far)", what, i, count);
}

/* "v", "v/vt", "v//vn" or "v/vt/vn". */
static int parse_corner(reader *r, const obj_mesh *m, const char *tok, obj_corner *c)
{
    const char *s1 = strchr(tok, '/');
    const char *s2 = s1 ? strchr(s1 + 1, '/') : NULL;
    if (s2 && strchr(s2 + 1, '/'))
        return fail(r, "face: corner '%.40s' has more than three parts", tok);
    size_t v;
    if (parse_index(r, tok, s1 ? (size_t)(s1 - tok) : strlen(tok), m->npos, "vertex", &v))
        return -1;
    c->v = (uint32_t)v;
    c->vn = -1;
    if (s1) {
        const char *vt = s1 + 1;
        size_t vtlen = s2 ? (size_t)(s2 - vt) : strlen(vt);
        size_t t;
        /* v//vn leaves the texture index out; v/ alone is not a corner. */
        if ((vtlen > 0 || !s2) &&
            parse_index(r, vt, vtlen, m->ntexcoord, "texture", &t) != 0)
            return -1;
    }
    if (s2) {
        size_t n;
        if (parse_index(r, s2 + 1, strlen(s2 + 1), m->nnormal, "normal", &n) != 0)
            return -1;
        c->vn = (int32_t)n;
    }
    return 0;
}

static int add_triangle(reader *r, obj_mesh *m, const obj_corner c[3])
{
    if (m->ntris >= OBJ_MAX_COUNT / 3)
        return fail(r, "more than %zu triangles", OBJ_MAX_COUNT / 3);
    for (int k = 0; k < 3; k++)
        if (grow(r, (void **)&m->corner, 3 * m->ntris + (size_t)k, &r->corner_cap,
                 sizeof *m->corner) != 0)
            return -1;
    memcpy(m->corner + 3 * m->ntris, c, 3 * sizeof *c);
    m->ntris++;
    return 0;
}

static int parse_face(reader *r, obj_mesh *m, char **rest)
{
    obj_corner fan[3];
    int n = 0;
    char *tok;
    while ((tok = next_token(rest)) != NULL) {
        obj_corner c;
        if (parse_corner(r, m, tok, &c) != 0)
            return -1;
        if (n < 2) {
            fan[n++] = c;
            continue;
        }
        fan[2] = c;
        if (add_triangle(r, m, fan) != 0)
            return -1;
        fan[1] = c;
        n++;
    }
    if (n < 3)
        return fail(r, "face with %d corner(s); a face needs at least 3", n);
    m->polygons++;
    return 0;
}

/* Statements of the format that do not describe the polygon surface. */
static int ignored_statement(const char *kw)
{
    static const char *const names[] = {
        "o", "g", "s", "mg", "usemtl", "mtllib", "l", "p", "vp", "cstype", "deg", "bmat",
        "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con",
        "bevel", "c_interp", "d_interp", "lod", "shadow_obj", "trace_obj", "ctech", "stech",
        "maplib", "usemap"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (!strcmp(kw, names[i]))
            return 1;
    return 0;
}

static int parse_line(reader *r, obj_mesh *m, char *line)
{
    char *rest = line;
    char *kw = next_token(&rest);
    if (!kw || kw[0] == '#')
        return 0;
    float xyz[3] = {0, 0, 0};
    if (!strcmp(kw, "v")) {
        /* x y z, then an optional w or an r g b colour that some writers add. */
        if (parse_numbers(r, &rest, "vertex", 3, 7, xyz) != 0 ||
            grow(r, (void **)&m->pos, 3 * m->npos, &r->pos_cap, 3 * sizeof *m->pos) != 0)
            return -1;
        memcpy(m->pos + 3 * m->npos++, xyz, sizeof xyz);
        return 0;
    }
    if (!strcmp(kw, "vn")) {
        if (parse_numbers(r, &rest, "normal", 3, 3, xyz) != 0 ||
            grow(r, (void **)&m->normal, 3 * m->nnormal, &r->normal_cap,
                 3 * sizeof *m->normal) != 0)
            return -1;
        memcpy(m->normal + 3 * m->nnormal++, xyz, sizeof xyz);
        return 0;
    }
    if (!strcmp(kw, "vt")) {
        if (parse_numbers(r, &rest, "texture coordinate", 1, 3, xyz) != 0)
            return -1;
        if (m->ntexcoord >= OBJ_MAX_COUNT)
            return fail(r, "more than %zu texture coordinates", OBJ_MAX_COUNT);
        m->ntexcoord++;
        return 0;
    }
    if (!strcmp(kw, "f"))
        return parse_face(r, m, &rest);
    if (ignored_statement(kw))
        return 0;
    return fail(r, "unknown statement '%.40s'", kw);
}

int obj_mesh_read(FILE *in, const char *name, obj_mesh *mesh, char *err, size_t errlen)
{
    memset(mesh, 0, sizeof *mesh);
    reader r = {name, 0, err, errlen, 0, 0, 0};
    if (errlen)
        err[0] = '\0';
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    int status = 0;
    while (status == 0 && (len = getline(&line, &cap, in)) >= 0) {
        r.line++;
        if (memchr(line, '\0', (size_t)len))
            status = fail(&r, "a NUL byte: not a text file");
        else
            status = parse_line(&r, mesh, line);
    }
    if (status == 0 && ferror(in)) {
        r.line++;
        status = fail(&r, "read error");
    }
    if (status == 0 && mesh->ntris == 0) {
        r.line++;
        status = fail(&r, "no faces: nothing to draw");
    }
    free(line);
    if (status != 0)
        obj_mesh_free(mesh);
    return status;
}

int obj_mesh_load(const char *path, obj_mesh *mesh, char *err, size_t errlen)
{
    memset(mesh, 0, sizeof *mesh);
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    int status = obj_mesh_read(f, path, mesh, err, errlen);
    fclose(f);
    return status;
}

void obj_mesh_free(obj_mesh *mesh)
{
    free(mesh->pos);
    free(mesh->normal);
    free(mesh->corner);
    free(mesh->_smooth);
    memset(mesh, 0, sizeof *mesh);
}

void obj_mesh_bounds(const obj_mesh *mesh, float lo[3], float hi[3])
{
    for (int k = 0; k < 3; k++)
        lo[k] = hi[k] = mesh->npos ? mesh->pos[k] : 0.0f;
    for (size_t i = 0; i < mesh->npos; i++)
        for (int k = 0; k < 3; k++) {
            float x = mesh->pos[3 * i + (size_t)k];
            lo[k] = x < lo[k] ? x : lo[k];
            hi[k] = x > hi[k] ? x : hi[k];
        }
}

/* Scales v to unit length; returns 0 for a vector too short to have a direction. */
static int unit(const double in[3], float out[3])
{
    double l = sqrt(in[0] * in[0] + in[1] * in[1] + in[2] * in[2]);
    if (!(l > 1e-30) || !isfinite(l))
        return 0;
    for (int k = 0; k < 3; k++)
        out[k] = (float)(in[k] / l);
    return 1;
}

static int make_smooth_normals(obj_mesh *m)
{
    if (m->_smooth)
        return 0;
    double *s = calloc(m->npos ? 3 * m->npos : 1, sizeof *s);
    if (!s)
        return -1;
    for (size_t t = 0; t < m->ntris; t++) {
        const obj_corner *c = m->corner + 3 * t;
        const float *a = m->pos + 3 * (size_t)c[0].v, *b = m->pos + 3 * (size_t)c[1].v,
                    *d = m->pos + 3 * (size_t)c[2].v;
        double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double e2[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
        /* Not normalised: the cross product's length is twice the area, the weight.
         * In double: coordinates up to 1e30 keep every sum finite. */
        double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                       e1[0] * e2[1] - e1[1] * e2[0]};
        for (int k = 0; k < 3; k++)
            for (int j = 0; j < 3; j++)
                s[3 * (size_t)c[k].v + (size_t)j] += n[j];
    }
    m->_smooth = s;
    return 0;
}

int obj_mesh_expand(obj_mesh *mesh, size_t first, size_t count, float *out)
{
    if (make_smooth_normals(mesh) != 0)
        return -1;
    for (size_t t = first; t < first + count && t < mesh->ntris; t++)
        for (int k = 0; k < 3; k++) {
            const obj_corner *c = mesh->corner + 3 * t + k;
            float *o = out + 18 * (t - first) + 6 * k;
            int have = 0;
            if (c->vn >= 0) {
                const float *fn = mesh->normal + 3 * (size_t)c->vn;
                const double file_normal[3] = {fn[0], fn[1], fn[2]};
                have = unit(file_normal, o);
            }
            if (!have && !unit(mesh->_smooth + 3 * (size_t)c->v, o)) {
                o[0] = 0.0f; /* an isolated degenerate triangle: any normal will do */
                o[1] = 0.0f;
                o[2] = 1.0f;
            }
            memcpy(o + 3, mesh->pos + 3 * (size_t)c->v, 3 * sizeof(float));
        }
    return 0;
}
