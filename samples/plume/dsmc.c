/* dsmc.c: injection, flight, walls and collisions of one rank's slab (see dsmc.h).
 *
 * Collisions follow Bird's no-time-counter scheme in small: a cell holding n particles
 * tries 0.5 n (n - 1) C vr_max dt candidate pairs (the fraction carried over to the next
 * step), picks each pair at random within the cell and accepts it with probability
 * vr / vr_max (hard spheres). An accepted pair keeps its centre-of-mass velocity and the
 * magnitude of its relative velocity, which turns to a random direction: equal masses, so
 * momentum and kinetic energy are conserved. Cost is linear in the particles plus the
 * candidates, which the 1 / target scaling of C keeps at a few per particle. */
#include "dsmc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "splitmix.h"

static const double PI = 3.14159265358979323846;

#define NOZZLE_RADIUS 0.12
#define THERMAL_SPREAD 0.3 /* standard deviation of each velocity component */
/* Collisions per particle per step in the densest cells near the nozzle, roughly: the
 * 0.01 N particles there times C = COLLIDE_K / N times a mean vr of 0.6 times dt. */
#define COLLIDE_K 2000.0

/* Uniform in [0, 1), from the rank's own splitmix64 sequence. */
static double unit(plume_sim *s)
{
    return sample_unit(&s->rng);
}

/* Uniform integer in [0, n), n > 0 (the modulo bias is far below anything visible). */
static size_t below(plume_sim *s, size_t n)
{
    return (size_t)(sample_splitmix64(&s->rng) % n);
}

/* Standard normal (Box-Muller; one of the pair is dropped to keep the state simple). */
static double gauss(plume_sim *s)
{
    double u = 1.0 - unit(s); /* in (0, 1]: log stays finite */
    return sqrt(-2.0 * log(u)) * cos(2.0 * PI * unit(s));
}

int plume_sim_init(plume_sim *s, int rank, int size, long target, uint64_t seed)
{
    memset(s, 0, sizeof *s);
    s->ncx = (int)lround(PLUME_LX / PLUME_CELL);
    s->ncy = s->ncz = (int)lround(2.0 * PLUME_HALF / PLUME_CELL);
    /* Whole columns per rank; with more ranks than columns some slabs are empty and
     * migration passes particles through them. */
    s->c0 = (int)((long)s->ncx * rank / size);
    s->c1 = (int)((long)s->ncx * (rank + 1) / size);
    s->x0 = s->c0 * PLUME_CELL;
    s->x1 = s->c1 * PLUME_CELL;
    s->first = rank == 0;
    s->last = rank == size - 1;
    s->collide_rate = COLLIDE_K / (double)(target > 0 ? target : 1);
    /* Distinct, well-mixed streams per rank from one seed. */
    s->rng = seed * 0xD1B54A32D192ED03ull + (uint64_t)rank * 0x9E3779B97F4A7C15ull + 1;
    size_t cells = (size_t)(s->c1 - s->c0) * (size_t)s->ncy * (size_t)s->ncz;
    s->vr_max = malloc((cells ? cells : 1) * sizeof *s->vr_max);
    s->carry = calloc(cells ? cells : 1, sizeof *s->carry);
    s->cell_first = calloc(cells + 1, sizeof *s->cell_first);
    if (!s->vr_max || !s->carry || !s->cell_first) {
        plume_sim_free(s);
        return -1;
    }
    for (size_t c = 0; c < cells; c++)
        s->vr_max[c] = 4.0 * THERMAL_SPREAD;
    return 0;
}

void plume_sim_free(plume_sim *s)
{
    free(s->p);
    free(s->vr_max);
    free(s->carry);
    free(s->cell_first);
    free(s->order);
    free(s->cell_of);
    memset(s, 0, sizeof *s);
}

int plume_sim_reserve(plume_sim *s, size_t n)
{
    if (n <= s->cap)
        return 0;
    size_t cap = s->cap ? s->cap : 1024;
    while (cap < n)
        cap *= 2;
    plume_particle *p = realloc(s->p, cap * sizeof *p);
    if (!p)
        return -1;
    s->p = p;
    s->cap = cap;
    return 0;
}

int plume_inject(plume_sim *s, long count)
{
    if (count <= 0)
        return 0;
    if (plume_sim_reserve(s, s->n + (size_t)count) != 0)
        return -1;
    for (long i = 0; i < count; i++) {
        plume_particle *q = &s->p[s->n++];
        /* Uniform over the nozzle's disc. */
        double r = NOZZLE_RADIUS * sqrt(unit(s)), a = 2.0 * PI * unit(s);
        q->v[0] = fabs(PLUME_JET_SPEED + THERMAL_SPREAD * gauss(s));
        q->v[1] = THERMAL_SPREAD * gauss(s);
        q->v[2] = THERMAL_SPREAD * gauss(s);
        /* Spread along the first step's flight, so the jet is not injected in sheets. */
        double t = PLUME_DT * unit(s);
        q->x[0] = q->v[0] * t;
        q->x[1] = r * cos(a) + q->v[1] * t;
        q->x[2] = r * sin(a) + q->v[2] * t;
    }
    return 0;
}

/* Specular reflection into [-PLUME_HALF, PLUME_HALF]; a particle fast enough to cross
 * the box twice in one step is folded again. */
static void reflect(double *x, double *v)
{
    while (*x > PLUME_HALF || *x < -PLUME_HALF) {
        *x = *x > PLUME_HALF ? 2.0 * PLUME_HALF - *x : -2.0 * PLUME_HALF - *x;
        *v = -*v;
    }
}

void plume_move(plume_sim *s)
{
    size_t kept = 0;
    for (size_t i = 0; i < s->n; i++) {
        plume_particle q = s->p[i];
        for (int k = 0; k < 3; k++)
            q.x[k] += q.v[k] * PLUME_DT;
        if (q.x[0] < 0.0) {
            q.x[0] = -q.x[0];
            q.v[0] = -q.v[0];
        }
        if (q.x[0] >= PLUME_LX) {
            s->left_box++;
            continue;
        }
        reflect(&q.x[1], &q.v[1]);
        reflect(&q.x[2], &q.v[2]);
        s->p[kept++] = q;
    }
    s->n = kept;
}

static int clampi(int v, int lo, int hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* Sorts this rank's particles into its cells (counting sort: order lists the particles
 * cell by cell, in their storage order within a cell). */
static int sort_into_cells(plume_sim *s, size_t cells)
{
    if (s->n > s->order_cap) {
        size_t cap = s->cap;
        size_t *o = realloc(s->order, cap * sizeof *o);
        if (!o)
            return -1;
        s->order = o;
        size_t *c = realloc(s->cell_of, cap * sizeof *c);
        if (!c)
            return -1;
        s->cell_of = c;
        s->order_cap = cap;
    }
    memset(s->cell_first, 0, (cells + 1) * sizeof *s->cell_first);
    for (size_t i = 0; i < s->n; i++) {
        const double *x = s->p[i].x;
        int cx = clampi((int)floor(x[0] / PLUME_CELL), s->c0, s->c1 - 1) - s->c0;
        int cy = clampi((int)floor((x[1] + PLUME_HALF) / PLUME_CELL), 0, s->ncy - 1);
        int cz = clampi((int)floor((x[2] + PLUME_HALF) / PLUME_CELL), 0, s->ncz - 1);
        size_t c = ((size_t)cx * (size_t)s->ncy + (size_t)cy) * (size_t)s->ncz + (size_t)cz;
        s->cell_of[i] = c;
        s->cell_first[c + 1]++;
    }
    for (size_t c = 0; c < cells; c++)
        s->cell_first[c + 1] += s->cell_first[c];
    /* cell_first[c] is used as a fill cursor here and restored after. */
    for (size_t i = 0; i < s->n; i++)
        s->order[s->cell_first[s->cell_of[i]]++] = i;
    for (size_t c = cells; c > 0; c--)
        s->cell_first[c] = s->cell_first[c - 1];
    s->cell_first[0] = 0;
    return 0;
}

static void collide_pair(plume_sim *s, plume_particle *a, plume_particle *b, double vr)
{
    double cm[3], g[3];
    double cos_t = 2.0 * unit(s) - 1.0, sin_t = sqrt(1.0 - cos_t * cos_t);
    double phi = 2.0 * PI * unit(s);
    g[0] = vr * sin_t * cos(phi);
    g[1] = vr * sin_t * sin(phi);
    g[2] = vr * cos_t;
    for (int k = 0; k < 3; k++) {
        cm[k] = 0.5 * (a->v[k] + b->v[k]);
        a->v[k] = cm[k] + 0.5 * g[k];
        b->v[k] = cm[k] - 0.5 * g[k];
    }
    s->collisions++;
}

int plume_collide(plume_sim *s)
{
    if (s->c1 <= s->c0)
        return 0;
    size_t cells = (size_t)(s->c1 - s->c0) * (size_t)s->ncy * (size_t)s->ncz;
    if (sort_into_cells(s, cells) != 0)
        return -1;
    for (size_t c = 0; c < cells; c++) {
        size_t first = s->cell_first[c], n = s->cell_first[c + 1] - first;
        if (n < 2)
            continue;
        double want = 0.5 * (double)n * (double)(n - 1) * s->collide_rate * s->vr_max[c] *
                      PLUME_DT + s->carry[c];
        double tries = floor(want);
        s->carry[c] = want - tries;
        for (double t = 0; t < tries; t++) {
            size_t i = below(s, n), j = below(s, n - 1);
            if (j >= i)
                j++;
            plume_particle *a = &s->p[s->order[first + i]], *b = &s->p[s->order[first + j]];
            double d0 = a->v[0] - b->v[0], d1 = a->v[1] - b->v[1], d2 = a->v[2] - b->v[2];
            double vr = sqrt(d0 * d0 + d1 * d1 + d2 * d2);
            if (vr > s->vr_max[c])
                s->vr_max[c] = vr;
            if (vr > unit(s) * s->vr_max[c])
                collide_pair(s, a, b, vr);
        }
    }
    return 0;
}

void plume_sums(const plume_sim *s, double sums[4])
{
    sums[0] = sums[1] = sums[2] = sums[3] = 0.0;
    for (size_t i = 0; i < s->n; i++) {
        const double *v = s->p[i].v;
        sums[0] += v[0];
        sums[1] += v[1];
        sums[2] += v[2];
        sums[3] += 0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    }
}
