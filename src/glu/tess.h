/* The GLU tessellator's shared definitions (GLU 1.3 chapter 5): the tessellator object,
 * and the three stages gluTessEndPolygon runs in turn:
 *   1. tess_arrange.c: the contours projected onto a plane, coincident vertices merged,
 *      edges split where they cross or touch (tess_cross.c; COMBINE called for each new
 *      vertex), and the edges summed into weighted segments that cross nowhere;
 *   2. tess_sweep.c: a sweep over those segments that gives every region its winding
 *      number, marks the segments that bound the interior, and splits the interior into
 *      monotone pieces triangulated as the sweep goes;
 *   3. tess_emit.c: the triangles (or, for GLU_TESS_BOUNDARY_ONLY, the boundary loops)
 *      handed to the program's callbacks.
 * The tessellator calls no GL at all: what is drawn is what the callbacks draw.
 *
 * Conventions: a plane point is (s, t); "sweep order" is by s, then by t, which is
 * the order of a sweep line tilted by an infinitesimal angle, so that vertical segments
 * need no special case. A segment is stored from its earlier to its later vertex in
 * sweep order; its weight is the number of contour edges running that way minus those
 * running back, and the winding number just above (left of) a segment is the one just
 * below it plus its weight. Vertices are indices into one array in sweep order. */
#ifndef PGL_GLU_TESS_H
#define PGL_GLU_TESS_H

#include <GL/glu.h>
#include <stdbool.h>
#include <stddef.h>

/* Where the program is in the begin/end protocol (GLU 1.3 section 5.1). */
typedef enum pgl_tess_state { TESS_DORMANT, TESS_IN_POLYGON, TESS_IN_CONTOUR } pgl_tess_state;

/* One vertex as the program gave it (or as COMBINE made it). */
typedef struct pgl_tess_input {
    double coords[3];
    void *data;
    int contour;
} pgl_tess_input;

/* The program's callbacks, each in its plain and its _DATA form; the _DATA form wins
 * when both are set, as in the SGI GLU. NULL is "not set". */
typedef struct pgl_tess_callbacks {
    void (GLAPIENTRY *begin)(GLenum);
    void (GLAPIENTRY *begin_data)(GLenum, void *);
    void (GLAPIENTRY *vertex)(void *);
    void (GLAPIENTRY *vertex_data)(void *, void *);
    void (GLAPIENTRY *end)(void);
    void (GLAPIENTRY *end_data)(void *);
    void (GLAPIENTRY *error)(GLenum);
    void (GLAPIENTRY *error_data)(GLenum, void *);
    void (GLAPIENTRY *edge_flag)(GLboolean);
    void (GLAPIENTRY *edge_flag_data)(GLboolean, void *);
    void (GLAPIENTRY *combine)(GLdouble[3], void *[4], GLfloat[4], void **);
    void (GLAPIENTRY *combine_data)(GLdouble[3], void *[4], GLfloat[4], void **, void *);
} pgl_tess_callbacks;

struct GLUtesselator {
    pgl_tess_state state;
    GLenum winding_rule;
    bool boundary_only;
    double tolerance;           /* stored and returned; exact arithmetic needs none */
    double normal[3];           /* gluTessNormal; all zero means "compute it" */
    pgl_tess_callbacks cb;
    void *polygon_data;
    pgl_tess_input *inputs;     /* the polygon's vertices, contour after contour */
    size_t input_count, input_capacity;
    int contour_count;
    bool fatal;                 /* NEED_COMBINE_CALLBACK raised: nothing is drawn */
};

/* A plane vertex: its position, the 3D coordinates COMBINE weighs, the program's data. */
typedef struct pgl_tess_vertex {
    double s, t;
    double coords[3];
    void *data;
} pgl_tess_vertex;

/* A segment from vertex a to vertex b (a before b in sweep order). boundary is set by
 * the sweep: the interior is on exactly one side. */
typedef struct pgl_tess_segment {
    int a, b;
    int weight;
    bool boundary;
    bool inside_above;
} pgl_tess_segment;

/* The arrangement gluTessEndPolygon works on: vertices in sweep order, segments sorted
 * by (a, b), and the triangles the sweep found (three vertex indices each). */
typedef struct pgl_tess_mesh {
    pgl_tess_vertex *vertices;
    int vertex_count;
    pgl_tess_segment *segments;
    int segment_count;
    int *triangles;
    int triangle_count, triangle_capacity;
} pgl_tess_mesh;

/* Reports a GLU error through the ERROR callback (GLU 1.3 section 5.7). */
void pgl_tess_report(GLUtesselator *tess, GLenum code);

/* Builds the arrangement of the polygon's contours. Returns false when out of memory
 * (mesh freed). When an intersection needs COMBINE and none gives data, reports
 * GLU_TESS_NEED_COMBINE_CALLBACK once and sets tess->fatal. */
bool pgl_tess_arrange(GLUtesselator *tess, pgl_tess_mesh *mesh);

/* Whether a winding number is inside under the tessellator's winding rule. */
bool pgl_tess_inside(GLenum winding_rule, int winding);

/* Sweeps the arrangement: marks boundary segments and, unless only the boundary is
 * wanted, fills mesh->triangles. Returns false when out of memory. */
bool pgl_tess_sweep(const GLUtesselator *tess, pgl_tess_mesh *mesh);

/* The index of segment (a, b) in mesh->segments (either order), or -1. */
int pgl_tess_find_segment(const pgl_tess_mesh *mesh, int a, int b);

/* Hands the result to the callbacks. Returns false when out of memory. */
bool pgl_tess_emit(GLUtesselator *tess, const pgl_tess_mesh *mesh);

void pgl_tess_mesh_free(pgl_tess_mesh *mesh);

#endif
