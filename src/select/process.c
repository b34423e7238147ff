/* Primitives drawn in GL_SELECT or GL_FEEDBACK (see select.h): the stream's last
 * primitive through the geometry stage with a feedback hook, and what the hook makes of
 * each point, segment and triangle.
 *
 * GL_SELECT: every vertex that reaches the end of the geometry stage (after clipping,
 * culling and the polygon mode) sets the hit flag with its window z (5.2).
 * GL_FEEDBACK: one token per point, segment and triangle, then its vertices as
 * glFeedbackBuffer's type says (5.3, table 5.1): window x, y, z, the clip w, the colour,
 * the texture coordinates. A segment whose stipple counter started again is
 * GL_LINE_RESET_TOKEN.
 *
 * Partitioned streams on several ranks cut the primitive into the frame's batches and
 * key each batch's feedback with this rank's batch number, so that select/merge.c can
 * interleave the ranks' feedback in the documented order (batch k of rank r before
 * batch k of rank r + 1, before batch k + 1 of rank 0).
 *
 * Workload: once per primitive drawn in these modes. */
#include <string.h>

#include "comm/comm.h"
#include "context/context.h"
#include "context/process.h"
#include "frame/config.h"
#include "geometry/geometry.h"
#include "record/share.h"
#include "record/stream.h"
#include "record/vsource.h"
#include "select/select.h"

/* The values one vertex contributes for each feedback type. */
static void feedback_vertex(pgl_select_state *s, const float win[4], const float color[4],
                            const float tex[4])
{
    pgl_select_log *log = &s->log;
    const GLenum type = s->feedback_type;
    pgl_select_log_float(log, win[0]);
    pgl_select_log_float(log, win[1]);
    if (type == GL_2D)
        return;
    pgl_select_log_float(log, win[2]);
    if (type == GL_4D_COLOR_TEXTURE)
        pgl_select_log_float(log, win[3]);
    if (type == GL_3D)
        return;
    for (int i = 0; i < 4; i++)
        pgl_select_log_float(log, color[i]);
    if (type == GL_3D_COLOR)
        return;
    for (int i = 0; i < 4; i++)
        pgl_select_log_float(log, tex[i]);
}

static void feedback_wvertex(pgl_select_state *s, const pgl_wvertex *v)
{
    const float win[4] = {v->x, v->y, v->z, 1.0f / v->inv_w};
    feedback_vertex(s, win, v->c, v->tex);
}

static void select_point(void *user, const pgl_wvertex *v)
{
    pgl_select_hit(user, v->z);
}

static void select_line(void *user, const pgl_wvertex *a, const pgl_wvertex *b, int reset)
{
    (void)reset;
    pgl_select_hit(user, a->z);
    pgl_select_hit(user, b->z);
}

static void select_triangle(void *user, const pgl_wvertex *a, const pgl_wvertex *b,
                            const pgl_wvertex *c)
{
    pgl_select_hit(user, a->z);
    pgl_select_hit(user, b->z);
    pgl_select_hit(user, c->z);
}

static void feedback_point(void *user, const pgl_wvertex *v)
{
    pgl_select_state *s = user;
    pgl_select_log_float(&s->log, (GLfloat)GL_POINT_TOKEN);
    feedback_wvertex(s, v);
}

static void feedback_line(void *user, const pgl_wvertex *a, const pgl_wvertex *b, int reset)
{
    pgl_select_state *s = user;
    pgl_select_log_float(&s->log, (GLfloat)(reset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
    feedback_wvertex(s, a);
    feedback_wvertex(s, b);
}

static void feedback_triangle(void *user, const pgl_wvertex *a, const pgl_wvertex *b,
                              const pgl_wvertex *c)
{
    pgl_select_state *s = user;
    pgl_select_log_float(&s->log, (GLfloat)GL_POLYGON_TOKEN);
    pgl_select_log_float(&s->log, 3.0f);
    feedback_wvertex(s, a);
    feedback_wvertex(s, b);
    feedback_wvertex(s, c);
}

/* Units [first, first + n) of prim, through the hook. */
static void run_units(pgl_context *ctx, const pgl_geometry_setup *setup,
                      const pgl_cmd_primitive *prim, uint32_t first, uint32_t n)
{
    if (prim->source)
        pgl_vsource_draw(&ctx->vscratch, setup, prim, first, n, 0, 0, NULL, NULL);
    else
        pgl_geometry_primitive(setup, prim->mode, prim->vertices, prim->count, first, n, 0, 0,
                               NULL, NULL);
}

void pgl_select_mark_stream(pgl_context *ctx, pgl_select_mark *mark)
{
    const pgl_stream *stream = &ctx->stream;
    mark->tail = stream->tail;
    mark->commands = stream->commands;
    mark->last_state = stream->last_state;
    mark->next_batch = stream->next_batch;
}

/* Takes the commands recorded since mark out of the stream (their memory stays in the
 * stream's arena until the frame ends, like every command's). */
static void roll_back(pgl_context *ctx, const pgl_select_mark *mark)
{
    pgl_stream *stream = &ctx->stream;
    if (stream->commands == mark->commands)
        return;
    stream->tail = mark->tail;
    if (mark->tail)
        mark->tail->next = NULL;
    else
        stream->head = NULL;
    stream->commands = mark->commands;
    stream->last_state = mark->last_state;
    stream->next_batch = mark->next_batch;
    /* A state command taken out must be captured again by the next primitive. */
    ctx->draw_state_dirty = 1;
}

void pgl_select_take_primitive(pgl_context *ctx, const pgl_select_mark *mark)
{
    pgl_stream *stream = &ctx->stream;
    pgl_select_state *s = &ctx->select;
    if (stream->commands == mark->commands || !stream->tail ||
        stream->tail->kind != PGL_CMD_PRIMITIVE || !stream->last_state) {
        roll_back(ctx, mark);
        return;
    }
    pgl_cmd_primitive *prim = (pgl_cmd_primitive *)stream->tail;
    const pgl_draw_state *state = &stream->last_state->state;

    static const pgl_geometry_feedback selecting = {select_point, select_line,
                                                    select_triangle, NULL};
    static const pgl_geometry_feedback feeding = {feedback_point, feedback_line,
                                                  feedback_triangle, NULL};
    pgl_geometry_feedback hook = s->mode == GL_SELECT ? selecting : feeding;
    hook.user = s;
    pgl_geometry_setup setup;
    pgl_geometry_setup_init(&setup, state, ctx->width, ctx->height);
    setup.feedback = &hook;

    const pgl_config *cfg = pgl_config_of(ctx->process);
    const uint32_t units = pgl_geometry_units(prim->mode, prim->count);
    if (cfg->streams == PGL_PARTITIONED && pgl_comm_size() > 1) {
        pgl_share share;
        pgl_share_current(&share, cfg);
        for (uint32_t first = 0; first < units; first += share.batch) {
            const uint32_t n = units - first < share.batch ? units - first : share.batch;
            if (s->mode == GL_FEEDBACK)
                pgl_select_log_begin(&s->log, s->batches);
            run_units(ctx, &setup, prim, first, n);
            if (s->mode == GL_FEEDBACK)
                pgl_select_log_end(&s->log);
            s->batches++;
        }
    } else {
        if (s->mode == GL_FEEDBACK)
            pgl_select_log_begin(&s->log, 0);
        run_units(ctx, &setup, prim, 0, units);
        if (s->mode == GL_FEEDBACK)
            pgl_select_log_end(&s->log);
    }
    roll_back(ctx, mark);
}

void pgl_select_raster_pos(pgl_context *ctx, int valid, const float window[4])
{
    pgl_select_state *s = &ctx->select;
    if (s->mode == GL_SELECT && valid)
        pgl_select_hit(s, window[2]);
}

void pgl_select_pixel_token(pgl_context *ctx, GLenum token, int valid, const float window[4],
                            const float color[4], const float texcoord[4])
{
    pgl_select_state *s = &ctx->select;
    /* In GL_SELECT only glRasterPos is a hit, not the pixel commands (GL 1.1 section
     * 5.2, and Mesa 22: probe.pixels_feedback). */
    if (!valid || s->mode != GL_FEEDBACK)
        return;
    /* A pixel operation is its own batch for the merge, like a glPassThrough. */
    pgl_select_log_begin(&s->log, s->batches);
    pgl_select_log_float(&s->log, (GLfloat)token);
    feedback_vertex(s, window, color, texcoord);
    pgl_select_log_end(&s->log);
}
