/* Two-step routing (paper section 4.7): the ranks stand in a grid of rows x cols
 * (cols = ceil(sqrt p), rows = ceil(p / cols); rank = row * cols + col, so only the last
 * row may be short). A span from source s to owner d goes first to the relay in s's row
 * and d's column, which forwards it down its column to d. Each rank then talks to the
 * ranks of its row and of its column, O(sqrt p) partners, instead of to all p.
 *
 * When that place is empty (s in a short last row, d's column past its end), the relay
 * is the rank just above the empty place: the last row's ranks then also talk to a few
 * ranks of the row above, still fewer than cols. A route whose relay is s itself (d in
 * s's column) or d itself (d in s's row) is a single hop. Pure arithmetic, no MPI. */
#ifndef PGL_EXCHANGE_ROUTE_H
#define PGL_EXCHANGE_ROUTE_H

typedef struct pgl_grid {
    int p, cols, rows;
} pgl_grid;

void pgl_grid_init(pgl_grid *g, int p);

/* The rank in the middle of the route from s to d (s != d): may be s or d. */
int pgl_grid_relay(const pgl_grid *g, int s, int d);

/* The rank s sends its spans for d to. */
int pgl_grid_first_hop(const pgl_grid *g, int s, int d);

/* The rank d receives s's spans from: s itself on a single hop, else the relay. */
int pgl_grid_last_hop(const pgl_grid *g, int s, int d);

#endif
