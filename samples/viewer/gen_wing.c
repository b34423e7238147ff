/* gen_wing: writes the viewer's example mesh, a wing-and-body aircraft surface, as OBJ.
 *
 *   gen_wing OUT.obj [SCALE]     SCALE multiplies every resolution (default 1: about
 *                                 290,000 triangles; 0.2 gives a few thousand)
 *
 * The parts, all closed surfaces lofted through rings of points (a ring per station,
 * quads between neighbouring rings, each end closed by one polygon of the ring):
 *   fuselage    a body of revolution along x: elliptic nose, cylinder, tapered tail
 *   wings       swept, tapered, with dihedral, NACA 0012 section (symmetric, so the
 *               section and its end cap are convex)
 *   tailplane   the same at a quarter of the size, further aft
 *   fin         the same section standing vertically
 * The parts are written in different OBJ styles so that one file exercises every face
 * form the viewer reads: the fuselage as v//vn with normals, the wings as plain v with
 * negative (relative) indices, the tail surfaces as v/vt/vn. The caps are polygons with
 * as many corners as the ring. Units are metres, y up, the nose at the origin. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

enum style { PLAIN_RELATIVE, WITH_NORMALS, WITH_TEXCOORDS_NORMALS };

typedef struct out {
    FILE *f;
    long nv, nvn, nvt; /* written so far, for absolute indices */
    long triangles;
} out;

/* One lofted part: rings[i * nj + j], ni rings of nj points, j running round the ring
 * so that (ring direction j) x (station direction i) points out of the surface; flip
 * says it points in. */
static void loft(out *o, const char *name, const double *rings, int ni, int nj, int flip,
                 enum style style)
{
    fprintf(o->f, "o %s\n", name);
    long v0 = o->nv, vn0 = o->nvn, vt0 = o->nvt;
    for (int i = 0; i < ni; i++)
        for (int j = 0; j < nj; j++) {
            const double *p = rings + 3 * ((size_t)i * nj + j);
            fprintf(o->f, "v %.5f %.5f %.5f\n", p[0], p[1], p[2]);
        }
    o->nv += (long)ni * nj;
    if (style != PLAIN_RELATIVE) {
        /* Normals from central differences of the grid (one-sided at the end rings). */
        for (int i = 0; i < ni; i++)
            for (int j = 0; j < nj; j++) {
                int ia = i > 0 ? i - 1 : i, ib = i < ni - 1 ? i + 1 : i;
                const double *pa = rings + 3 * ((size_t)ia * nj + j);
                const double *pb = rings + 3 * ((size_t)ib * nj + j);
                const double *qa = rings + 3 * ((size_t)i * nj + (j + nj - 1) % nj);
                const double *qb = rings + 3 * ((size_t)i * nj + (j + 1) % nj);
                double di[3], dj[3], n[3];
                for (int k = 0; k < 3; k++) {
                    di[k] = pb[k] - pa[k];
                    dj[k] = qb[k] - qa[k];
                }
                n[0] = dj[1] * di[2] - dj[2] * di[1];
                n[1] = dj[2] * di[0] - dj[0] * di[2];
                n[2] = dj[0] * di[1] - dj[1] * di[0];
                double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                double s = (flip ? -1.0 : 1.0) / (l > 0 ? l : 1.0);
                fprintf(o->f, "vn %.4f %.4f %.4f\n", n[0] * s, n[1] * s, n[2] * s);
            }
        o->nvn += (long)ni * nj;
    }
    if (style == WITH_TEXCOORDS_NORMALS) {
        for (int i = 0; i < ni; i++)
            for (int j = 0; j < nj; j++)
                fprintf(o->f, "vt %.4f %.4f\n", (double)i / (ni - 1), (double)j / nj);
        o->nvt += (long)ni * nj;
    }

    /* A corner by grid position, in this part's style. */
#define CORNER(i, j)                                                                      \
    do {                                                                                  \
        long k_ = (long)(i) * nj + (j);                                                   \
        if (style == PLAIN_RELATIVE)                                                      \
            fprintf(o->f, " %ld", k_ - (o->nv - v0));                                     \
        else if (style == WITH_NORMALS)                                                   \
            fprintf(o->f, " %ld//%ld", v0 + k_ + 1, vn0 + k_ + 1);                        \
        else                                                                              \
            fprintf(o->f, " %ld/%ld/%ld", v0 + k_ + 1, vt0 + k_ + 1, vn0 + k_ + 1);       \
    } while (0)

    /* Outward winding: (i, j), (i, j+1), (i+1, j+1), (i+1, j) has normal dj x di. */
    for (int i = 0; i + 1 < ni; i++)
        for (int j = 0; j < nj; j++) {
            int jn = (j + 1) % nj;
            fputc('f', o->f);
            if (!flip) {
                CORNER(i, j); CORNER(i, jn); CORNER(i + 1, jn); CORNER(i + 1, j);
            } else {
                CORNER(i, j); CORNER(i + 1, j); CORNER(i + 1, jn); CORNER(i, jn);
            }
            fputc('\n', o->f);
            o->triangles += 2;
        }
    /* The end caps: ring order faces +di at the last ring, so the first is reversed. */
    for (int end = 0; end < 2; end++) {
        int i = end ? ni - 1 : 0, forward = end ? !flip : flip;
        fputc('f', o->f);
        for (int j = 0; j < nj; j++)
            CORNER(i, forward ? j : nj - 1 - j);
        fputc('\n', o->f);
        o->triangles += nj - 2;
    }
#undef CORNER
}

/* Fuselage radius at x along a body of length len and largest radius r. */
static double body_radius(double x, double len, double r)
{
    double nose = 0.2 * len, tail = 0.65 * len;
    if (x < nose) {
        double u = 1.0 - x / nose;
        return r * sqrt(1.0 - u * u);
    }
    if (x < tail)
        return r;
    double u = (x - tail) / (len - tail);
    return r * (1.0 - 0.8 * u * u);
}

static double *fuselage(int ni, int nj, double len, double r)
{
    double *p = malloc(sizeof(double) * 3 * (size_t)ni * nj);
    if (!p)
        return NULL;
    for (int i = 0; i < ni; i++) {
        /* Stations crowd towards the nose, where the radius changes fastest. */
        double u = (double)i / (ni - 1);
        double x = len * (0.002 + 0.998 * (1.0 - cos(0.5 * PI * (u * 0.6 + 0.4 * u * u))) /
                                     (1.0 - cos(0.5 * PI)));
        double rad = body_radius(x, len, r);
        for (int j = 0; j < nj; j++) {
            double t = 2.0 * PI * j / nj;
            double *q = p + 3 * ((size_t)i * nj + j);
            q[0] = x;
            q[1] = rad * cos(t);
            q[2] = rad * sin(t);
        }
    }
    return p;
}

/* NACA 0012 half-thickness at chord fraction x (closed trailing edge). */
static double naca0012(double x)
{
    return 0.6 * (0.2969 * sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                  0.1036 * x * x * x * x);
}

/* One lifting surface. Its section ring has 2 * nc points: from the trailing edge over
 * the upper side to the leading edge and back under the lower side (cosine spacing,
 * fine at both edges). Stations run from span position s0 to s1 along the span axis;
 * chord and leading edge vary linearly (taper, sweep), and the surface rises by
 * dihedral along the span. vertical puts the span along +y (a fin) with the section's
 * upper side towards -z. */
typedef struct surface {
    double x_root, y_root, s0, s1; /* root leading edge, span from s0 to s1 */
    double root_chord, tip_chord, sweep_deg, dihedral_deg;
    int vertical;
} surface;

static double *lifting_surface(const surface *w, int ni, int nc)
{
    int nj = 2 * nc;
    double *p = malloc(sizeof(double) * 3 * (size_t)ni * nj);
    if (!p)
        return NULL;
    double span = fabs(w->s1 - w->s0), sweep = tan(w->sweep_deg * PI / 180.0),
           dihedral = tan(w->dihedral_deg * PI / 180.0);
    double outer = fabs(w->s1) > fabs(w->s0) ? w->s1 : w->s0;
    for (int i = 0; i < ni; i++) {
        double s = w->s0 + (w->s1 - w->s0) * i / (ni - 1);
        double u = fabs(s - (outer == w->s1 ? w->s0 : w->s1)) / span; /* 0 root, 1 tip */
        double chord = w->root_chord + (w->tip_chord - w->root_chord) * u;
        double xle = w->x_root + u * span * sweep, rise = u * span * dihedral;
        for (int j = 0; j < nj; j++) {
            /* j in [0, nc): upper side, trailing to leading edge; then lower side back. */
            int upper = j < nc;
            int k = upper ? j : nj - j;
            double xc = 0.5 * (1.0 + cos(PI * k / nc));
            double yc = (upper ? 1.0 : -1.0) * naca0012(xc);
            double *q = p + 3 * ((size_t)i * nj + j);
            q[0] = xle + chord * xc;
            if (w->vertical) {
                q[1] = w->y_root + s;
                q[2] = -chord * yc;
            } else {
                q[1] = w->y_root + rise + chord * yc;
                q[2] = s;
            }
        }
    }
    return p;
}

int main(int argc, char **argv)
{
    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: %s OUT.obj [SCALE]\n", argv[0]);
        return 2;
    }
    double scale = argc == 3 ? atof(argv[2]) : 1.0;
    if (!(scale >= 0.05 && scale <= 8.0)) {
        fprintf(stderr, "gen_wing: SCALE must be between 0.05 and 8\n");
        return 2;
    }
#define RES(n) ((int)((n) * scale) < 4 ? 4 : (int)((n) * scale))
    FILE *f = fopen(argv[1], "w");
    if (!f) {
        perror(argv[1]);
        return 1;
    }
    out o = {f, 0, 0, 0, 0};
    fprintf(f, "# wing-and-body surface written by gen_wing (PGL samples/viewer), scale %g\n",
            scale);
    const double len = 30.0, radius = 1.8;

    int status = 0;
    int fi = RES(300), fj = RES(192);
    double *body = fuselage(fi, fj, len, radius);
    if (body)
        loft(&o, "fuselage", body, fi, fj, 0, WITH_NORMALS);
    free(body);
    status |= !body;

    /* Wings: root inside the fuselage, 30 degrees of leading-edge sweep, taper 0.3.
     * Stations run towards +z on both sides (tip to root on the left), so the same
     * ring order faces out on both. */
    int wi = RES(120), wc = RES(100);
    surface right = {10.0, -0.6, 1.0, 15.0, 7.0, 2.1, 30.0, 5.0, 0};
    surface left = right;
    left.s0 = -15.0;
    left.s1 = -1.0;
    const surface *wings[2] = {&left, &right};
    const char *wing_names[2] = {"wing_left", "wing_right"};
    for (int k = 0; k < 2; k++) {
        double *w = lifting_surface(wings[k], wi, wc);
        if (w)
            loft(&o, wing_names[k], w, wi, 2 * wc, 0, PLAIN_RELATIVE);
        free(w);
        status |= !w;
    }

    /* Tailplane and fin, aft on the tapered tail. */
    int ti = RES(60), tc = RES(60);
    surface htail_r = {24.5, 0.3, 0.3, 6.0, 3.2, 1.3, 35.0, 3.0, 0};
    surface htail_l = htail_r;
    htail_l.s0 = -6.0;
    htail_l.s1 = -0.3;
    surface fin = {23.5, 0.0, 0.8, 6.0, 4.5, 1.6, 40.0, 0.0, 1};
    const surface *tails[3] = {&htail_l, &htail_r, &fin};
    const char *tail_names[3] = {"tailplane_left", "tailplane_right", "fin"};
    for (int k = 0; k < 3; k++) {
        double *t = lifting_surface(tails[k], ti, tc);
        /* The fin's span runs along +y with its upper side towards -z: that keeps
         * (ring direction) x (span direction) pointing out, as on the wings. */
        if (t)
            loft(&o, tail_names[k], t, ti, 2 * tc, 0, WITH_TEXCOORDS_NORMALS);
        free(t);
        status |= !t;
    }
#undef RES
    if (status)
        fprintf(stderr, "gen_wing: out of memory\n");
    if (ferror(f) | (fclose(f) != 0)) {
        perror(argv[1]);
        status = 1;
    }
    if (!status)
        printf("gen_wing: %s: %ld vertices, %ld triangles\n", argv[1], o.nv, o.triangles);
    return status ? 1 : 0;
}
