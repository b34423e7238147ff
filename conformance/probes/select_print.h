/* Printing selection and feedback buffers as text, for the probes select_hits.c and
 * feedback_stream.c (compiled into each with that side's headers).
 *
 * Values are printed rounded (coordinates and colours to 3 decimals, hit depths as
 * fractions of 2^32 - 1 to 5 decimals): the geometry stage's float arithmetic may differ
 * from Mesa's in the last bits, and Mesa's hit depths differ from the specification's
 * rounding in the low bits (docs/differences.md); what the probes compare is the
 * records, their tokens, order and values.
 *
 * Several ranks with partitioned streams (the PGL side under mpiexec with
 * PGL_STREAMS=partitioned): select_share() says which objects this rank draws, object
 * i being rank i mod p's, so that the merged answer (docs/parallel.md's batch order) is
 * the one-rank answer. Otherwise every object is drawn. */
#ifndef SELECT_PRINT_H
#define SELECT_PRINT_H

#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Whether this rank draws object i. */
static inline int select_mine(int i)
{
    const char *streams = getenv("PGL_STREAMS");
    const char *size = getenv("OMPI_COMM_WORLD_SIZE");
    const char *rank = getenv("OMPI_COMM_WORLD_RANK");
    if (!streams || strcmp(streams, "partitioned") != 0 || !size || !rank)
        return 1;
    const int p = atoi(size), r = atoi(rank);
    return p <= 1 || i % p == r;
}

/* Values per vertex of a feedback type (RGBA colours). */
static inline int feedback_vertex_values(GLenum type)
{
    switch (type) {
    case GL_2D: return 2;
    case GL_3D: return 3;
    case GL_3D_COLOR: return 7;
    case GL_3D_COLOR_TEXTURE: return 11;
    default: return 12;
    }
}

/* Prints n values of a feedback buffer of type; lines_alike prints GL_LINE_RESET_TOKEN
 * as GL_LINE_TOKEN (see feedback_stream.c for where PGL and Mesa differ on it). */
static inline void print_feedback(const GLfloat *fb, GLint n, GLenum type, int lines_alike)
{
    const int per = feedback_vertex_values(type);
    GLint i = 0;
    while (i < n) {
        const int token = (int)fb[i++];
        int vertices = 1;
        const char *name = "?";
        switch (token) {
        case GL_PASS_THROUGH_TOKEN:
            printf("  pass-through %.3f\n", i < n ? (double)fb[i] : -1.0);
            i++;
            continue;
        case GL_POINT_TOKEN: name = "point"; break;
        case GL_LINE_TOKEN: name = "line"; vertices = 2; break;
        case GL_LINE_RESET_TOKEN: name = lines_alike ? "line" : "line-reset"; vertices = 2; break;
        case GL_POLYGON_TOKEN: name = "polygon"; vertices = i < n ? (int)fb[i++] : 0; break;
        case GL_BITMAP_TOKEN: name = "bitmap"; break;
        case GL_DRAW_PIXEL_TOKEN: name = "draw-pixel"; break;
        case GL_COPY_PIXEL_TOKEN: name = "copy-pixel"; break;
        default:
            printf("  unknown token %.3f\n", (double)fb[i - 1]);
            return;
        }
        printf("  %s", name);
        if (token == GL_POLYGON_TOKEN)
            printf(" %d", vertices);
        printf("\n");
        for (int v = 0; v < vertices && i < n; v++) {
            printf("   ");
            for (int k = 0; k < per && i < n; k++)
                printf(" %.3f", (double)fb[i++] + 0.0);
            printf("\n");
        }
    }
}

/* Prints the hits hit records of a selection buffer of size values. */
static inline void print_hits(const GLuint *sb, GLint hits, GLint size)
{
    GLint i = 0;
    for (GLint h = 0; h < hits && i + 3 <= size; h++) {
        const GLuint names = sb[i];
        printf("  hit: %u names, z %.5f .. %.5f:", names, sb[i + 1] / 4294967295.0,
               sb[i + 2] / 4294967295.0);
        i += 3;
        for (GLuint k = 0; k < names && i < size; k++)
            printf(" %u", sb[i++]);
        printf("\n");
    }
}

#endif
