/* Two-step routing's grid (see route.h). */
#include "exchange/route.h"

void pgl_grid_init(pgl_grid *g, int p)
{
    g->p = p > 0 ? p : 1;
    int c = 1;
    while (c * c < g->p)
        c++;
    g->cols = c;
    g->rows = (g->p + c - 1) / c;
}

int pgl_grid_relay(const pgl_grid *g, int s, int d)
{
    int m = (s / g->cols) * g->cols + d % g->cols;
    /* An empty place in the short last row: the rank above it (rows >= 2 whenever the
     * last row is short, since cols * cols >= p). */
    return m < g->p ? m : m - g->cols;
}

int pgl_grid_first_hop(const pgl_grid *g, int s, int d)
{
    int m = pgl_grid_relay(g, s, d);
    return m == s ? d : m;
}

int pgl_grid_last_hop(const pgl_grid *g, int s, int d)
{
    int m = pgl_grid_relay(g, s, d);
    return m == s || m == d ? s : m;
}
