/* The OSMesa entry points: contexts and the application's buffer.
 *
 * Behaviour follows Mesa's OSMesa where its documentation or its observed behaviour
 * defines it: a bad format or size makes creation or binding fail and return
 * NULL/GL_FALSE; only GL_UNSIGNED_BYTE buffers exist; OSMESA_Y_UP defaults to true (row 0
 * of the buffer is the bottom of the image). The frame rendered between two frame ends
 * is written into the buffer at glFinish/glFlush/glReadPixels. */
#include <GL/osmesa.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "context/context.h"
#include "context/process.h"
#include "frame/config.h"
#include "frame/frame.h"
#include "pgl_visibility.h"

static int format_supported(GLenum format)
{
    switch (format) {
    case OSMESA_RGBA: case OSMESA_BGRA: case OSMESA_ARGB: case OSMESA_RGB: case OSMESA_BGR:
        return 1;
    default:
        return 0;
    }
}

/* The depth bits Mesa 22 gives a request, found by asking it for each size (the
 * probe.osmesa_sizes test holds it): a request it cannot satisfy is not refused but met
 * with the nearest buffer it has not above it, so 16 for 16 ... 23, 24 for 24 and more,
 * and none below 16; and a request with stencil bits gets its one depth-stencil buffer,
 * 24 depth bits (with 8 of stencil), whatever depth was asked unless none was. */
static GLint pgl_osmesa_depth_bits(GLint depth, GLint stencil)
{
    if (depth == 0)
        return 0;
    if (stencil > 0 || depth >= 24)
        return 24;
    return depth >= 16 ? 16 : 0;
}

PGL_API OSMesaContext OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                             GLint accumBits, OSMesaContext sharelist)
{
    (void)sharelist; /* nothing is shared between contexts: PGL has no objects yet */
    if (!format_supported(format) || depthBits < 0 || stencilBits < 0 || accumBits < 0)
        return NULL;
    if (pgl_comm_init() != 0)
        return NULL;
    pgl_context *ctx = calloc(1, sizeof *ctx);
    if (!ctx)
        return NULL;
    pgl_context_init(ctx);
    ctx->process = pgl_process_get(); /* the frame layer hands its parts down from here */
    ctx->stream.limit = pgl_config_of(ctx->process)->stream_bytes;
    ctx->format = format;
    ctx->depth_bits = pgl_osmesa_depth_bits(depthBits, stencilBits);
    /* Stencil: Mesa's one depth-stencil buffer has 8 stencil bits, whatever was asked
     * (the probe.osmesa_sizes test holds it). Accumulation: Mesa's buffer has 16 bits
     * a channel, whatever was asked above 0 (fragment/accum.h). */
    ctx->stencil_bits = stencilBits > 0 ? 8 : 0;
    ctx->accum_bits = accumBits > 0 ? 16 : 0;
    return ctx;
}

/* Mesa's reading of the list: pairs ended by 0; format RGBA, no depth, stencil or
 * accumulation bits and a compatibility profile unless asked; an unknown attribute, a
 * negative size, a bad profile or version, or a version above the one the library has
 * gives NULL. PGL has GL 1.1 and no core profile (core begins at 3.1), so it makes a
 * context for a compatibility request of version 1.0 or 1.1 only: a program asking for
 * more learns at once that it cannot have it, as it would from Mesa for 5.0. */
PGL_API OSMesaContext OSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist)
{
    GLenum format = OSMESA_RGBA;
    GLint depth = 0, stencil = 0, accum = 0;
    int profile = OSMESA_COMPAT_PROFILE, major = 1, minor = 0;
    for (int i = 0; attribList && attribList[i] != 0; i += 2) {
        int value = attribList[i + 1];
        switch (attribList[i]) {
        case OSMESA_FORMAT: format = (GLenum)value; break;
        case OSMESA_DEPTH_BITS: depth = value; break;
        case OSMESA_STENCIL_BITS: stencil = value; break;
        case OSMESA_ACCUM_BITS: accum = value; break;
        case OSMESA_PROFILE:
            if (value != OSMESA_COMPAT_PROFILE && value != OSMESA_CORE_PROFILE)
                return NULL;
            profile = value;
            break;
        case OSMESA_CONTEXT_MAJOR_VERSION: major = value; break;
        case OSMESA_CONTEXT_MINOR_VERSION: minor = value; break;
        default:
            fprintf(stderr, "PGL: OSMesaCreateContextAttribs: unknown attribute 0x%x\n",
                    (unsigned)attribList[i]);
            return NULL;
        }
    }
    if (major < 1 || minor < 0 || profile != OSMESA_COMPAT_PROFILE || major > 1 || minor > 1)
        return NULL;
    return OSMesaCreateContextExt(format, depth, stencil, accum, sharelist);
}

PGL_API OSMesaContext OSMesaCreateContext(GLenum format, OSMesaContext sharelist)
{
    /* Mesa's request for the short form, 24 depth bits and 8 stencil bits. */
    return OSMesaCreateContextExt(format, 24, 8, 0, sharelist);
}

PGL_API void OSMesaDestroyContext(OSMesaContext ctx)
{
    if (!ctx)
        return;
    if (pgl_current_context() == ctx)
        pgl_set_current_context(NULL);
    /* Not a frame end: destroying is this rank's own business (a frame end here would be
     * collective, and a rank that destroys alone would wait for ever). So a frame drawn
     * and not ended is dropped, and said so on stderr: GL 1.1 leaves the results of
     * commands not finished undefined, but the program is told. */
    if (ctx->buffer && ctx->stream.commands > 0)
        fprintf(stderr,
                "pgl: rank %d: OSMesaDestroyContext dropped the frame drawn since the last "
                "frame end (%zu commands); glFinish before destroying the context keeps it\n",
                pglRank(), ctx->stream.commands);
    pgl_frame_release(ctx);
    pgl_lists_free(ctx);
    pgl_tex_table_free(&ctx->textures);
    pgl_stream_free(&ctx->stream);
    pgl_vscratch_free(&ctx->vscratch);
    free(ctx->begin_vertices);
    free(ctx->begin_materials);
    free(ctx->depth_export);
    pgl_select_free(&ctx->select);
    pgl_eval_maps_free(&ctx->eval_maps);
    free(ctx);
}

PGL_API GLboolean OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type,
                                    GLsizei width, GLsizei height)
{
    /* OSMesa: a NULL context releases the current one. */
    if (!ctx && !buffer) {
        pgl_context *old = pgl_current_context();
        if (old) {
            old->entry = "OSMesaMakeCurrent"; /* what the frame's end reports under */
            pgl_frame_finish_before_rebind(old);
        }
        pgl_set_current_context(NULL);
        return GL_TRUE;
    }
    if (!ctx || !buffer || type != GL_UNSIGNED_BYTE || width < 1 || height < 1 ||
        width > PGL_MAX_VIEWPORT || height > PGL_MAX_VIEWPORT)
        return GL_FALSE;
    ctx->entry = "OSMesaMakeCurrent";
    pgl_frame_finish_before_rebind(ctx);
    if (pgl_frame_bind(ctx, width, height) != 0)
        return GL_FALSE;
    ctx->buffer = buffer;
    ctx->width = width;
    ctx->height = height;
    if (!ctx->bound_once) {
        /* GL: the viewport and scissor box start as the window's size when the context
         * is first bound to one. */
        ctx->gl.viewport.width = ctx->gl.scissor.width = width;
        ctx->gl.viewport.height = ctx->gl.scissor.height = height;
        ctx->bound_once = 1;
        pgl_draw_state_changed(ctx);
    }
    pgl_set_current_context(ctx);
    return GL_TRUE;
}

PGL_API OSMesaContext OSMesaGetCurrentContext(void)
{
    return pgl_current_context();
}

PGL_API void OSMesaPixelStore(GLint pname, GLint value)
{
    pgl_context *ctx = pgl_current_context();
    if (!ctx)
        return;
    switch (pname) {
    case OSMESA_ROW_LENGTH:
        if (value >= 0)
            ctx->user_row_length = value;
        break;
    case OSMESA_Y_UP:
        ctx->y_up = value ? GL_TRUE : GL_FALSE;
        break;
    default:
        break;
    }
}

/* Clamping of fragment colours matters for floating-point buffers only; PGL binds
 * GL_UNSIGNED_BYTE buffers alone, which hold clamped colours whatever is asked, so
 * either choice gives the same pixels, as Mesa's does for such a buffer. */
PGL_API void OSMesaColorClamp(GLboolean enable)
{
    (void)enable;
}

PGL_API void OSMesaGetIntegerv(GLint pname, GLint *value)
{
    pgl_context *ctx = pgl_current_context();
    if (!ctx || !value)
        return;
    switch (pname) {
    case OSMESA_WIDTH: *value = ctx->width; break;
    case OSMESA_HEIGHT: *value = ctx->height; break;
    case OSMESA_FORMAT: *value = (GLint)ctx->format; break;
    case OSMESA_TYPE: *value = GL_UNSIGNED_BYTE; break;
    case OSMESA_ROW_LENGTH: *value = ctx->user_row_length; break;
    case OSMESA_Y_UP: *value = ctx->y_up; break;
    case OSMESA_MAX_WIDTH: *value = PGL_MAX_VIEWPORT; break;
    case OSMESA_MAX_HEIGHT: *value = PGL_MAX_VIEWPORT; break;
    default: break;
    }
}

PGL_API GLboolean OSMesaGetDepthBuffer(OSMesaContext ctx, GLint *width, GLint *height,
                                       GLint *bytesPerValue, void **buffer)
{
    if (!ctx || !ctx->buffer || ctx->depth_bits == 0) {
        if (width) *width = 0;
        if (height) *height = 0;
        if (bytesPerValue) *bytesPerValue = 0;
        if (buffer) *buffer = NULL;
        return GL_FALSE;
    }
    void *depth = pgl_frame_export_depth(ctx);
    if (!depth)
        return GL_FALSE;
    if (width) *width = ctx->width;
    if (height) *height = ctx->height;
    if (bytesPerValue) *bytesPerValue = ctx->depth_bits <= 16 ? 2 : 4;
    if (buffer) *buffer = depth;
    return GL_TRUE;
}

PGL_API GLboolean OSMesaGetColorBuffer(OSMesaContext ctx, GLint *width, GLint *height,
                                       GLint *format, void **buffer)
{
    if (!ctx || !ctx->buffer) {
        if (width) *width = 0;
        if (height) *height = 0;
        if (format) *format = 0;
        if (buffer) *buffer = NULL;
        return GL_FALSE;
    }
    if (width) *width = ctx->width;
    if (height) *height = ctx->height;
    if (format) *format = (GLint)ctx->format;
    if (buffer) *buffer = ctx->buffer;
    return GL_TRUE;
}
