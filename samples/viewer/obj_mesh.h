/* obj_mesh.h: a Wavefront OBJ reader for the geometry viewer, pure C, no GL.
 *
 * Reads the statements that describe a polygon surface: v (x y z, optional extra
 * numbers ignored), vn, vt (counted, so that v/vt/vn indices can be checked), and f
 * with corners written v, v/vt, v//vn or v/vt/vn; indices are 1-based, or negative to
 * count back from the last one defined so far. Polygons of any size are split into a
 * fan of triangles around their first corner (OBJ faces are planar and convex by the
 * format's definition). Grouping, smoothing, material and free-form statements are
 * accepted and ignored; anything else is an error.
 *
 * The file is user input: every malformed line (a bad number, an index of 0 or out of
 * range, a face of fewer than three corners, an unknown statement, a count too large
 * for memory) stops the load with "path:line: reason" in the caller's buffer, and
 * nothing is left allocated. */
#ifndef SAMPLES_VIEWER_OBJ_MESH_H
#define SAMPLES_VIEWER_OBJ_MESH_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef struct obj_corner {
    uint32_t v;  /* index into pos, 0-based */
    int32_t vn;  /* index into normal, 0-based, or -1 when the face gave none */
} obj_corner;

typedef struct obj_mesh {
    float *pos;          /* npos x 3 */
    float *normal;       /* nnormal x 3, as the file gave them */
    obj_corner *corner;  /* ntris x 3 */
    size_t npos, nnormal, ntexcoord, ntris;
    size_t polygons;     /* f statements read */
    double *_smooth;     /* derived: npos x 3 smooth vertex normals, made on demand */
} obj_mesh;

/* Reads an OBJ stream (name is for messages only). Returns 0, or -1 with err filled
 * and *mesh empty. */
int obj_mesh_read(FILE *in, const char *name, obj_mesh *mesh, char *err, size_t errlen);

/* obj_mesh_read on the file at path. */
int obj_mesh_load(const char *path, obj_mesh *mesh, char *err, size_t errlen);

void obj_mesh_free(obj_mesh *mesh);

/* The box around every position: lo and hi, 3 floats each. An empty mesh gives 0s. */
void obj_mesh_bounds(const obj_mesh *mesh, float lo[3], float hi[3]);

/* Triangles [first, first + count) as GL_N3F_V3F vertices: 3 per triangle, 6 floats
 * each (unit normal, then position), into out (18 x count floats). A corner without a
 * file normal, or with a zero-length one, takes the smooth vertex normal of its
 * position (the area-weighted sum of the normals of every triangle of the whole mesh
 * that uses it), so the result does not depend on how the triangles are shared out.
 * Returns 0, or -1 when memory for the vertex normals is short. */
int obj_mesh_expand(obj_mesh *mesh, size_t first, size_t count, float *out);

#endif
