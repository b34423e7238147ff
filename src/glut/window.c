/* GLUT windows as offscreen contexts: creation, the current window, size, position,
 * title, full screen, destruction.
 *
 * Each window owns an OSMesa context (RGBA, with the depth, stencil and accumulation
 * buffers its display mode asks for) and a colour buffer of its size, bound with
 * OSMesaMakeCurrent. Binding a context that has drawn is a PGL frame end, so a window
 * is bound only when it becomes current and is not already. Every rank makes the same
 * calls in the same order (the main loop's inputs are agreed), so these frame ends
 * match. Positions and titles have nothing to show and are kept for glutGet. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "glut/glut_internal.h"
#include "pgl_visibility.h"

static pgl_glut_state glut_state = {
    .init_mode = GLUT_RGBA | GLUT_SINGLE,
    .init_x = -1, .init_y = -1, .init_w = 300, .init_h = 300,
    .action_on_close = GLUT_ACTION_EXIT,
};

pgl_glut_state *pgl_glut(void)
{
    return &glut_state;
}

/* glutInitWarningFunc / glutInitErrorFunc (and their Ucall forms): the program's own
 * reporters. */
static struct {
    PGL_GLUT_SLOT(hook, const char *, va_list);
} warning_slot, error_slot;

PGL_API void glutInitWarningFunc(void (*callback)(const char *fmt, va_list ap))
{
    warning_slot.hook = callback;
    warning_slot.hook_u = NULL;
}

PGL_API void glutInitErrorFunc(void (*callback)(const char *fmt, va_list ap))
{
    error_slot.hook = callback;
    error_slot.hook_u = NULL;
}

PGL_API void glutInitWarningFuncUcall(void (*callback)(const char *fmt, va_list ap, void *user_data),
                                      void *user_data)
{
    warning_slot.hook = NULL;
    warning_slot.hook_u = callback;
    warning_slot.hook_data = user_data;
}

PGL_API void glutInitErrorFuncUcall(void (*callback)(const char *fmt, va_list ap, void *user_data),
                                    void *user_data)
{
    error_slot.hook = NULL;
    error_slot.hook_u = callback;
    error_slot.hook_data = user_data;
}

/* Messages are said once, by rank 0, as every rank meets them alike. */
void pgl_glut_warn(const char *fmt, ...)
{
    if (pgl_comm_rank() != 0)
        return;
    va_list ap;
    va_start(ap, fmt);
    if (PGL_GLUT_HAS(&warning_slot, hook)) {
        PGL_GLUT_CALL(&warning_slot, hook, fmt, ap);
    } else {
        fputs("freeglut (pgl): ", stderr);
        vfprintf(stderr, fmt, ap);
        fputc('\n', stderr);
    }
    va_end(ap);
}

/* The error hook may not return either: GLUT ends the program after it. */
void pgl_glut_fatal(const char *fmt, ...)
{
    if (pgl_comm_rank() == 0) {
        va_list ap;
        va_start(ap, fmt);
        if (PGL_GLUT_HAS(&error_slot, hook)) {
            PGL_GLUT_CALL(&error_slot, hook, fmt, ap);
        } else {
            fputs("freeglut (pgl): ", stderr);
            vfprintf(stderr, fmt, ap);
            fputc('\n', stderr);
        }
        va_end(ap);
    }
    exit(1);
}

pgl_glut_window *pgl_glut_window_get(int id)
{
    pgl_glut_state *G = &glut_state;
    if (id < 1 || id > G->nwindows || G->windows[id - 1].id == 0)
        return NULL;
    return &G->windows[id - 1];
}

pgl_glut_window *pgl_glut_current(const char *caller)
{
    pgl_glut_window *w = pgl_glut_window_get(glut_state.current);
    if (!w)
        pgl_glut_warn("%s called with no current window", caller);
    return w;
}

static int clamp_side(int side)
{
    return side < 1 ? 1 : side > PGL_GLUT_MAX_SIZE ? PGL_GLUT_MAX_SIZE : side;
}

void pgl_glut_bind(pgl_glut_window *w)
{
    pgl_glut_state *G = &glut_state;
    G->current = w->id;
    if (G->bound == w->id && OSMesaGetCurrentContext() == w->context)
        return;
    if (!OSMesaMakeCurrent(w->context, w->buffer, GL_UNSIGNED_BYTE, w->width, w->height))
        pgl_glut_fatal("window %d: OSMesaMakeCurrent failed", w->id);
    G->bound = w->id;
}

void pgl_glut_resize(pgl_glut_window *w, int width, int height)
{
    width = clamp_side(width);
    height = clamp_side(height);
    if (width == w->width && height == w->height)
        return;
    unsigned char *buffer = calloc((size_t)width * (size_t)height, 4);
    if (!buffer)
        pgl_glut_fatal("no memory for a %d x %d window", width, height);
    const int was = glut_state.current;
    free(w->buffer);
    w->buffer = buffer;
    w->width = width;
    w->height = height;
    glut_state.bound = 0; /* the context must be bound to the new buffer */
    pgl_glut_bind(w);
    if (was != w->id) {
        pgl_glut_window *back = pgl_glut_window_get(was);
        if (back)
            pgl_glut_bind(back);
    }
    w->need_reshape = 1; /* the reshape callback at the next turn, then a redisplay */
}

static int create(int parent, int x, int y, int width, int height, const char *title)
{
    pgl_glut_state *G = &glut_state;
    if (!G->initialised)
        pgl_glut_fatal("%s called before glutInit", parent ? "glutCreateSubWindow"
                                                          : "glutCreateWindow");
    if (G->nwindows == G->cap_windows) {
        int ncap = G->cap_windows ? G->cap_windows * 2 : 8;
        pgl_glut_window *grown = realloc(G->windows, (size_t)ncap * sizeof *grown);
        if (!grown)
            pgl_glut_fatal("no memory for a window");
        G->windows = grown;
        G->cap_windows = ncap;
    }
    pgl_glut_window *w = &G->windows[G->nwindows];
    memset(w, 0, sizeof *w);
    w->parent = parent;
    w->x = x;
    w->y = y;
    w->width = clamp_side(width);
    w->height = clamp_side(height);
    w->mode = G->init_mode;
    snprintf(w->title, sizeof w->title, "%s", title ? title : "");
    w->buffer = calloc((size_t)w->width * (size_t)w->height, 4);
    w->context = OSMesaCreateContextExt(OSMESA_RGBA, (w->mode & GLUT_DEPTH) ? 24 : 0,
                                        (w->mode & GLUT_STENCIL) ? 8 : 0,
                                        (w->mode & GLUT_ACCUM) ? 16 : 0, NULL);
    if (!w->buffer || !w->context)
        pgl_glut_fatal("could not make a %d x %d context", w->width, w->height);
    w->id = ++G->nwindows;
    w->redisplay = 1;
    pgl_glut_bind(w);
    if (!G->input_window)
        G->input_window = w->id;
    return w->id;
}

PGL_API int glutCreateWindow(const char *title)
{
    pgl_glut_state *G = &glut_state;
    return create(0, G->init_x < 0 ? 0 : G->init_x, G->init_y < 0 ? 0 : G->init_y,
                  G->init_w, G->init_h, title);
}

PGL_API int glutCreateSubWindow(int window, int x, int y, int width, int height)
{
    pgl_glut_window *parent = pgl_glut_window_get(window);
    if (!parent)
        pgl_glut_fatal("glutCreateSubWindow: no window %d", window);
    return create(window, x, y, width, height, "");
}

void pgl_glut_destroy(pgl_glut_window *w)
{
    pgl_glut_state *G = &glut_state;
    /* By number, not pointer: a callback may create windows and move the array. */
    const int id = w->id;
    for (int i = 0; i < G->nwindows; i++)
        if (G->windows[i].id && G->windows[i].parent == id)
            pgl_glut_destroy(&G->windows[i]);
    w = pgl_glut_window_get(id);
    if (w && PGL_GLUT_HAS(&w->cb, close)) {
        pgl_glut_bind(w);
        PGL_GLUT_CALL0(&w->cb, close);
        w = pgl_glut_window_get(id);
    }
    if (!w) /* the close callback destroyed it */
        return;
    w->id = 0;
    if (G->bound == id) {
        /* Unbind first: destroying the current context leaves nothing current. */
        G->bound = 0;
    }
    OSMesaDestroyContext(w->context);
    free(w->buffer);
    w->context = NULL;
    w->buffer = NULL;
    if (G->current == id)
        G->current = 0;
    if (G->input_window == id) {
        G->input_window = 0;
        for (int i = 0; i < G->nwindows; i++)
            if (G->windows[i].id && !G->windows[i].parent) {
                G->input_window = G->windows[i].id;
                break;
            }
    }
}

PGL_API void glutDestroyWindow(int window)
{
    pgl_glut_window *w = pgl_glut_window_get(window);
    if (!w) {
        pgl_glut_warn("glutDestroyWindow: no window %d", window);
        return;
    }
    const int was = glut_state.current;
    pgl_glut_destroy(w);
    pgl_glut_window *back = pgl_glut_window_get(was);
    if (back)
        pgl_glut_bind(back);
}

PGL_API void glutSetWindow(int window)
{
    pgl_glut_window *w = pgl_glut_window_get(window);
    if (!w) {
        pgl_glut_warn("glutSetWindow: no window %d", window);
        return;
    }
    pgl_glut_bind(w);
}

PGL_API int glutGetWindow(void)
{
    return pgl_glut_window_get(glut_state.current) ? glut_state.current : 0;
}

PGL_API void glutSetWindowTitle(const char *title)
{
    pgl_glut_window *w = pgl_glut_current("glutSetWindowTitle");
    if (w && !w->parent)
        snprintf(w->title, sizeof w->title, "%s", title ? title : "");
}

PGL_API void glutSetIconTitle(const char *title)
{
    (void)title; /* no icon to name */
    pgl_glut_current("glutSetIconTitle");
}

PGL_API void glutReshapeWindow(int width, int height)
{
    pgl_glut_window *w = pgl_glut_current("glutReshapeWindow");
    if (!w)
        return;
    if (width <= 0 || height <= 0) {
        pgl_glut_warn("glutReshapeWindow: %d x %d is not a size", width, height);
        return;
    }
    w->fullscreen = 0;
    pgl_glut_resize(w, width, height);
}

PGL_API void glutPositionWindow(int x, int y)
{
    pgl_glut_window *w = pgl_glut_current("glutPositionWindow");
    if (!w)
        return;
    w->fullscreen = 0;
    w->x = x;
    w->y = y;
    if (PGL_GLUT_HAS(&w->cb, position))
        PGL_GLUT_CALL(&w->cb, position, x, y);
}

PGL_API void glutShowWindow(void)
{
    pgl_glut_window *w = pgl_glut_current("glutShowWindow");
    if (w && w->hidden) {
        w->hidden = 0;
        w->shown = 0; /* shown again: reshape and visibility */
    }
}

PGL_API void glutHideWindow(void)
{
    pgl_glut_window *w = pgl_glut_current("glutHideWindow");
    if (w && !w->hidden) {
        w->hidden = 1;
        if (PGL_GLUT_HAS(&w->cb, window_status))
            PGL_GLUT_CALL(&w->cb, window_status, GLUT_HIDDEN);
        else if (PGL_GLUT_HAS(&w->cb, visibility))
            PGL_GLUT_CALL(&w->cb, visibility, GLUT_NOT_VISIBLE);
    }
}

PGL_API void glutIconifyWindow(void)
{
    glutHideWindow();
}

/* Stacking order means nothing offscreen. */
PGL_API void glutPushWindow(void)
{
    pgl_glut_current("glutPushWindow");
}

PGL_API void glutPopWindow(void)
{
    pgl_glut_current("glutPopWindow");
}

PGL_API void glutFullScreen(void)
{
    pgl_glut_window *w = pgl_glut_current("glutFullScreen");
    if (!w || w->parent || w->fullscreen)
        return;
    w->saved_x = w->x;
    w->saved_y = w->y;
    w->saved_w = w->width;
    w->saved_h = w->height;
    w->x = w->y = 0;
    pgl_glut_resize(w, PGL_GLUT_SCREEN_W, PGL_GLUT_SCREEN_H);
    w->fullscreen = 1;
}

PGL_API void glutLeaveFullScreen(void)
{
    pgl_glut_window *w = pgl_glut_current("glutLeaveFullScreen");
    if (!w || !w->fullscreen)
        return;
    w->fullscreen = 0;
    w->x = w->saved_x;
    w->y = w->saved_y;
    pgl_glut_resize(w, w->saved_w, w->saved_h);
}

PGL_API void glutFullScreenToggle(void)
{
    pgl_glut_window *w = pgl_glut_current("glutFullScreenToggle");
    if (w && w->fullscreen)
        glutLeaveFullScreen();
    else if (w)
        glutFullScreen();
}

PGL_API void glutPostWindowRedisplay(int window)
{
    pgl_glut_window *w = pgl_glut_window_get(window);
    if (w)
        w->redisplay = 1;
    else
        pgl_glut_warn("glutPostWindowRedisplay: no window %d", window);
}

PGL_API void glutPostRedisplay(void)
{
    pgl_glut_window *w = pgl_glut_current("glutPostRedisplay");
    if (w)
        w->redisplay = 1;
}

/* The frame's end: the picture goes to PGL_OUTPUT and the viewers. Collective. */
PGL_API void glutSwapBuffers(void)
{
    pgl_glut_window *w = pgl_glut_current("glutSwapBuffers");
    if (w)
        glFinish();
}

PGL_API void glutWarpPointer(int x, int y)
{
    glut_state.mouse_x = x;
    glut_state.mouse_y = y;
}

PGL_API void glutSetCursor(int cursor)
{
    pgl_glut_window *w = pgl_glut_current("glutSetCursor");
    if (w)
        w->cursor = cursor;
}

PGL_API void *glutGetWindowData(void)
{
    pgl_glut_window *w = pgl_glut_current("glutGetWindowData");
    return w ? w->data : NULL;
}

PGL_API void glutSetWindowData(void *data)
{
    pgl_glut_window *w = pgl_glut_current("glutSetWindowData");
    if (w)
        w->data = data;
}
