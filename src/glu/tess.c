/* The GLU tessellator's entry points (GLU 1.3 chapter 5): the object, its properties
 * and callbacks, the begin/end protocol with its errors, and the GLU 1.0 forms
 * gluBeginPolygon / gluNextContour / gluEndPolygon. gluTessEndPolygon runs the stages
 * that tess.h lists.
 *
 * Protocol errors are reported through the ERROR callback and then repaired the way
 * the SGI GLU (Mesa's libGLU) repairs them, since programs depend on it: a missing
 * begin is supplied (gluTessBeginPolygon with NULL data), a missing gluTessEndContour is
 * supplied, and a missing gluTessEndPolygon discards the unfinished polygon undrawn.
 * Each vertex's coordinates are copied when given; its data pointer is passed back as
 * given. Workload: contours of tens to tens of thousands of vertices, once per polygon
 * (what the stages cost: tess_arrange.c, tess_sweep.c). */
#include <GL/glu.h>

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "glu/tess.h"
#include "pgl_visibility.h"

void pgl_tess_report(GLUtesselator *tess, GLenum code)
{
    if (tess->cb.error_data)
        tess->cb.error_data(code, tess->polygon_data);
    else if (tess->cb.error)
        tess->cb.error(code);
}

PGL_API GLUtesselator *GLAPIENTRY gluNewTess(void)
{
    GLUtesselator *tess = calloc(1, sizeof *tess);

    if (!tess)
        return NULL;
    tess->state = TESS_DORMANT;
    tess->winding_rule = GLU_TESS_WINDING_ODD;
    tess->tolerance = 0.0;
    return tess;
}

/* Drops the polygon being defined, undrawn. */
static void make_dormant(GLUtesselator *tess)
{
    tess->input_count = 0;
    tess->contour_count = 0;
    tess->state = TESS_DORMANT;
}

static void begin_polygon(GLUtesselator *tess, void *data);
static void begin_contour(GLUtesselator *tess);
static void end_contour(GLUtesselator *tess);

/* Walks the protocol to `wanted`, one reported step at a time. */
static void require_state(GLUtesselator *tess, pgl_tess_state wanted)
{
    while (tess->state != wanted) {
        if (tess->state < wanted) {
            if (tess->state == TESS_DORMANT) {
                pgl_tess_report(tess, GLU_TESS_MISSING_BEGIN_POLYGON);
                begin_polygon(tess, NULL);
            } else {
                pgl_tess_report(tess, GLU_TESS_MISSING_BEGIN_CONTOUR);
                begin_contour(tess);
            }
        } else if (tess->state == TESS_IN_CONTOUR) {
            pgl_tess_report(tess, GLU_TESS_MISSING_END_CONTOUR);
            end_contour(tess);
        } else {
            pgl_tess_report(tess, GLU_TESS_MISSING_END_POLYGON);
            make_dormant(tess);
        }
    }
}

static void begin_polygon(GLUtesselator *tess, void *data)
{
    tess->state = TESS_IN_POLYGON;
    tess->polygon_data = data;
    tess->input_count = 0;
    tess->contour_count = 0;
    tess->fatal = false;
}

static void begin_contour(GLUtesselator *tess)
{
    tess->state = TESS_IN_CONTOUR;
    tess->contour_count++;
}

static void end_contour(GLUtesselator *tess)
{
    tess->state = TESS_IN_POLYGON;
}

PGL_API void GLAPIENTRY gluDeleteTess(GLUtesselator *tess)
{
    if (!tess)
        return;
    require_state(tess, TESS_DORMANT);
    free(tess->inputs);
    free(tess);
}

PGL_API void GLAPIENTRY gluTessProperty(GLUtesselator *tess, GLenum which, GLdouble data)
{
    if (!tess)
        return;
    switch (which) {
    case GLU_TESS_TOLERANCE:
        if (!(data >= 0.0 && data <= 1.0))
            break;
        tess->tolerance = data;
        return;
    case GLU_TESS_WINDING_RULE: {
        /* A value that is no integer is refused; an integer that names no rule is
         * ignored without an error, as the SGI GLU does (the GLU reference pages name
         * no error for it). */
        const GLenum rule = data >= 0.0 && data <= (double)UINT32_MAX ? (GLenum)data : 0;
        if ((double)rule != data)
            break;
        switch (rule) {
        case GLU_TESS_WINDING_ODD: case GLU_TESS_WINDING_NONZERO:
        case GLU_TESS_WINDING_POSITIVE: case GLU_TESS_WINDING_NEGATIVE:
        case GLU_TESS_WINDING_ABS_GEQ_TWO:
            tess->winding_rule = rule;
            return;
        default:
            return;
        }
    }
    case GLU_TESS_BOUNDARY_ONLY:
        tess->boundary_only = data != 0.0;
        return;
    default:
        pgl_tess_report(tess, GLU_INVALID_ENUM);
        return;
    }
    pgl_tess_report(tess, GLU_INVALID_VALUE);
}

PGL_API void GLAPIENTRY gluGetTessProperty(GLUtesselator *tess, GLenum which,
                                           GLdouble *data)
{
    if (!tess || !data)
        return;
    switch (which) {
    case GLU_TESS_TOLERANCE: *data = tess->tolerance; break;
    case GLU_TESS_WINDING_RULE: *data = tess->winding_rule; break;
    case GLU_TESS_BOUNDARY_ONLY: *data = tess->boundary_only ? 1.0 : 0.0; break;
    default:
        *data = 0.0;
        pgl_tess_report(tess, GLU_INVALID_ENUM);
        break;
    }
}

PGL_API void GLAPIENTRY gluTessNormal(GLUtesselator *tess, GLdouble valueX, GLdouble valueY,
                                      GLdouble valueZ)
{
    if (!tess)
        return;
    tess->normal[0] = valueX;
    tess->normal[1] = valueY;
    tess->normal[2] = valueZ;
}

PGL_API void GLAPIENTRY gluTessCallback(GLUtesselator *tess, GLenum which,
                                        _GLUfuncptr CallBackFunc)
{
    if (!tess)
        return;
    pgl_tess_callbacks *cb = &tess->cb;
    /* The program passes each callback cast to _GLUfuncptr; it is cast back to its own
     * type here and called only as that type. */
    switch (which) {
    case GLU_TESS_BEGIN: cb->begin = (void (GLAPIENTRY *)(GLenum))CallBackFunc; break;
    case GLU_TESS_BEGIN_DATA:
        cb->begin_data = (void (GLAPIENTRY *)(GLenum, void *))CallBackFunc;
        break;
    case GLU_TESS_VERTEX: cb->vertex = (void (GLAPIENTRY *)(void *))CallBackFunc; break;
    case GLU_TESS_VERTEX_DATA:
        cb->vertex_data = (void (GLAPIENTRY *)(void *, void *))CallBackFunc;
        break;
    case GLU_TESS_END: cb->end = (void (GLAPIENTRY *)(void))CallBackFunc; break;
    case GLU_TESS_END_DATA: cb->end_data = (void (GLAPIENTRY *)(void *))CallBackFunc; break;
    case GLU_TESS_ERROR: cb->error = (void (GLAPIENTRY *)(GLenum))CallBackFunc; break;
    case GLU_TESS_ERROR_DATA:
        cb->error_data = (void (GLAPIENTRY *)(GLenum, void *))CallBackFunc;
        break;
    case GLU_TESS_EDGE_FLAG:
        cb->edge_flag = (void (GLAPIENTRY *)(GLboolean))CallBackFunc;
        break;
    case GLU_TESS_EDGE_FLAG_DATA:
        cb->edge_flag_data = (void (GLAPIENTRY *)(GLboolean, void *))CallBackFunc;
        break;
    case GLU_TESS_COMBINE:
        cb->combine = (void (GLAPIENTRY *)(GLdouble[3], void *[4], GLfloat[4], void **))
            CallBackFunc;
        break;
    case GLU_TESS_COMBINE_DATA:
        cb->combine_data = (void (GLAPIENTRY *)(GLdouble[3], void *[4], GLfloat[4], void **,
                                                void *))CallBackFunc;
        break;
    default:
        pgl_tess_report(tess, GLU_INVALID_ENUM);
        break;
    }
}

PGL_API void GLAPIENTRY gluTessBeginPolygon(GLUtesselator *tess, GLvoid *data)
{
    if (!tess)
        return;
    require_state(tess, TESS_DORMANT);
    begin_polygon(tess, data);
}

PGL_API void GLAPIENTRY gluTessBeginContour(GLUtesselator *tess)
{
    if (!tess)
        return;
    require_state(tess, TESS_IN_POLYGON);
    begin_contour(tess);
}

PGL_API void GLAPIENTRY gluTessVertex(GLUtesselator *tess, GLdouble *location, GLvoid *data)
{
    if (!tess)
        return;
    require_state(tess, TESS_IN_CONTOUR);
    if (!location)
        return;     /* nothing to read; the SGI GLU would crash */
    if (tess->input_count == tess->input_capacity) {
        const size_t capacity = tess->input_capacity ? tess->input_capacity * 2 : 64;
        pgl_tess_input *grown = capacity <= SIZE_MAX / sizeof *grown
                                    ? realloc(tess->inputs, capacity * sizeof *grown) : NULL;
        if (!grown) {
            pgl_tess_report(tess, GLU_OUT_OF_MEMORY);
            return;
        }
        tess->inputs = grown;
        tess->input_capacity = capacity;
    }
    pgl_tess_input *in = &tess->inputs[tess->input_count++];
    bool too_large = false;
    for (int i = 0; i < 3; i++) {
        double x = location[i];
        /* NaN compares false both ways and is kept; the sweep tolerates it undrawn. */
        if (x < -GLU_TESS_MAX_COORD) {
            x = -GLU_TESS_MAX_COORD;
            too_large = true;
        } else if (x > GLU_TESS_MAX_COORD) {
            x = GLU_TESS_MAX_COORD;
            too_large = true;
        }
        in->coords[i] = x;
    }
    in->data = data;
    in->contour = tess->contour_count;
    if (too_large)
        pgl_tess_report(tess, GLU_TESS_COORD_TOO_LARGE);
}

PGL_API void GLAPIENTRY gluTessEndContour(GLUtesselator *tess)
{
    if (!tess)
        return;
    require_state(tess, TESS_IN_CONTOUR);
    end_contour(tess);
}

PGL_API void GLAPIENTRY gluTessEndPolygon(GLUtesselator *tess)
{
    if (!tess)
        return;
    require_state(tess, TESS_IN_POLYGON);
    pgl_tess_mesh mesh;
    memset(&mesh, 0, sizeof mesh);
    bool ok = pgl_tess_arrange(tess, &mesh);
    if (ok && !tess->fatal)
        ok = pgl_tess_sweep(tess, &mesh) && pgl_tess_emit(tess, &mesh);
    pgl_tess_mesh_free(&mesh);
    make_dormant(tess);
    if (!ok)
        pgl_tess_report(tess, GLU_OUT_OF_MEMORY);
}

/* GLU 1.0 forms: one polygon whose contours are separated by gluNextContour; the
 * contour type is a hint the winding numbers make unnecessary. */
PGL_API void GLAPIENTRY gluBeginPolygon(GLUtesselator *tess)
{
    gluTessBeginPolygon(tess, NULL);
    gluTessBeginContour(tess);
}

PGL_API void GLAPIENTRY gluNextContour(GLUtesselator *tess, GLenum type)
{
    (void)type;
    gluTessEndContour(tess);
    gluTessBeginContour(tess);
}

PGL_API void GLAPIENTRY gluEndPolygon(GLUtesselator *tess)
{
    gluTessEndContour(tess);
    gluTessEndPolygon(tess);
}
