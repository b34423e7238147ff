/* The callback setters. Window callbacks belong to the current window (freeglut
 * warns and ignores a setter called with none); idle, timers and the menu-use callbacks
 * are global. Each has freeglut 3.4's "Ucall" twin, whose callback also receives the
 * user data given with it; setting either form replaces the other. glutWMCloseFunc is
 * freeglut's older name of glutCloseFunc. A timer is due at the loop's agreed time plus
 * its delay, so every rank fires it at the same turn. */
#include <stdlib.h>

#include "glut/glut_internal.h"
#include "pgl_visibility.h"

PGL_API void glutDisplayFunc(void (*callback)(void))
{
    pgl_glut_window *w = pgl_glut_current("glutDisplayFunc");
    if (w) {
        w->cb.display = callback;
        w->cb.display_u = NULL;
    }
}

PGL_API void glutDisplayFuncUcall(void (*callback)(void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutDisplayFuncUcall");
    if (w) {
        w->cb.display = NULL;
        w->cb.display_u = callback;
        w->cb.display_data = user_data;
    }
}

PGL_API void glutReshapeFunc(void (*callback)(int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutReshapeFunc");
    if (w) {
        w->cb.reshape = callback;
        w->cb.reshape_u = NULL;
    }
}

PGL_API void glutReshapeFuncUcall(void (*callback)(int, int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutReshapeFuncUcall");
    if (w) {
        w->cb.reshape = NULL;
        w->cb.reshape_u = callback;
        w->cb.reshape_data = user_data;
    }
}

PGL_API void glutKeyboardFunc(void (*callback)(unsigned char, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutKeyboardFunc");
    if (w) {
        w->cb.keyboard = callback;
        w->cb.keyboard_u = NULL;
    }
}

PGL_API void glutKeyboardFuncUcall(void (*callback)(unsigned char, int, int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutKeyboardFuncUcall");
    if (w) {
        w->cb.keyboard = NULL;
        w->cb.keyboard_u = callback;
        w->cb.keyboard_data = user_data;
    }
}

PGL_API void glutKeyboardUpFunc(void (*callback)(unsigned char, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutKeyboardUpFunc");
    if (w) {
        w->cb.keyboard_up = callback;
        w->cb.keyboard_up_u = NULL;
    }
}

PGL_API void glutKeyboardUpFuncUcall(void (*callback)(unsigned char, int, int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutKeyboardUpFuncUcall");
    if (w) {
        w->cb.keyboard_up = NULL;
        w->cb.keyboard_up_u = callback;
        w->cb.keyboard_up_data = user_data;
    }
}

PGL_API void glutSpecialFunc(void (*callback)(int, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutSpecialFunc");
    if (w) {
        w->cb.special = callback;
        w->cb.special_u = NULL;
    }
}

PGL_API void glutSpecialFuncUcall(void (*callback)(int, int, int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutSpecialFuncUcall");
    if (w) {
        w->cb.special = NULL;
        w->cb.special_u = callback;
        w->cb.special_data = user_data;
    }
}

PGL_API void glutSpecialUpFunc(void (*callback)(int, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutSpecialUpFunc");
    if (w) {
        w->cb.special_up = callback;
        w->cb.special_up_u = NULL;
    }
}

PGL_API void glutSpecialUpFuncUcall(void (*callback)(int, int, int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutSpecialUpFuncUcall");
    if (w) {
        w->cb.special_up = NULL;
        w->cb.special_up_u = callback;
        w->cb.special_up_data = user_data;
    }
}

PGL_API void glutMouseFunc(void (*callback)(int, int, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutMouseFunc");
    if (w) {
        w->cb.mouse = callback;
        w->cb.mouse_u = NULL;
    }
}

PGL_API void glutMouseFuncUcall(void (*callback)(int, int, int, int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutMouseFuncUcall");
    if (w) {
        w->cb.mouse = NULL;
        w->cb.mouse_u = callback;
        w->cb.mouse_data = user_data;
    }
}

PGL_API void glutMotionFunc(void (*callback)(int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutMotionFunc");
    if (w) {
        w->cb.motion = callback;
        w->cb.motion_u = NULL;
    }
}

PGL_API void glutMotionFuncUcall(void (*callback)(int, int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutMotionFuncUcall");
    if (w) {
        w->cb.motion = NULL;
        w->cb.motion_u = callback;
        w->cb.motion_data = user_data;
    }
}

PGL_API void glutPassiveMotionFunc(void (*callback)(int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutPassiveMotionFunc");
    if (w) {
        w->cb.passive = callback;
        w->cb.passive_u = NULL;
    }
}

PGL_API void glutPassiveMotionFuncUcall(void (*callback)(int, int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutPassiveMotionFuncUcall");
    if (w) {
        w->cb.passive = NULL;
        w->cb.passive_u = callback;
        w->cb.passive_data = user_data;
    }
}

PGL_API void glutEntryFunc(void (*callback)(int))
{
    pgl_glut_window *w = pgl_glut_current("glutEntryFunc");
    if (w) {
        w->cb.entry = callback;
        w->cb.entry_u = NULL;
    }
}

PGL_API void glutEntryFuncUcall(void (*callback)(int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutEntryFuncUcall");
    if (w) {
        w->cb.entry = NULL;
        w->cb.entry_u = callback;
        w->cb.entry_data = user_data;
    }
}

PGL_API void glutVisibilityFunc(void (*callback)(int))
{
    pgl_glut_window *w = pgl_glut_current("glutVisibilityFunc");
    if (w) {
        w->cb.visibility = callback;
        w->cb.visibility_u = NULL;
    }
}

PGL_API void glutVisibilityFuncUcall(void (*callback)(int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutVisibilityFuncUcall");
    if (w) {
        w->cb.visibility = NULL;
        w->cb.visibility_u = callback;
        w->cb.visibility_data = user_data;
    }
}

PGL_API void glutWindowStatusFunc(void (*callback)(int))
{
    pgl_glut_window *w = pgl_glut_current("glutWindowStatusFunc");
    if (w) {
        w->cb.window_status = callback;
        w->cb.window_status_u = NULL;
    }
}

PGL_API void glutWindowStatusFuncUcall(void (*callback)(int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutWindowStatusFuncUcall");
    if (w) {
        w->cb.window_status = NULL;
        w->cb.window_status_u = callback;
        w->cb.window_status_data = user_data;
    }
}

PGL_API void glutMouseWheelFunc(void (*callback)(int, int, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutMouseWheelFunc");
    if (w) {
        w->cb.wheel = callback;
        w->cb.wheel_u = NULL;
    }
}

PGL_API void glutMouseWheelFuncUcall(void (*callback)(int, int, int, int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutMouseWheelFuncUcall");
    if (w) {
        w->cb.wheel = NULL;
        w->cb.wheel_u = callback;
        w->cb.wheel_data = user_data;
    }
}

PGL_API void glutPositionFunc(void (*callback)(int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutPositionFunc");
    if (w) {
        w->cb.position = callback;
        w->cb.position_u = NULL;
    }
}

PGL_API void glutPositionFuncUcall(void (*callback)(int, int, void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutPositionFuncUcall");
    if (w) {
        w->cb.position = NULL;
        w->cb.position_u = callback;
        w->cb.position_data = user_data;
    }
}

PGL_API void glutCloseFunc(void (*callback)(void))
{
    pgl_glut_window *w = pgl_glut_current("glutCloseFunc");
    if (w) {
        w->cb.close = callback;
        w->cb.close_u = NULL;
    }
}

PGL_API void glutCloseFuncUcall(void (*callback)(void *), void *user_data)
{
    pgl_glut_window *w = pgl_glut_current("glutCloseFuncUcall");
    if (w) {
        w->cb.close = NULL;
        w->cb.close_u = callback;
        w->cb.close_data = user_data;
    }
}

PGL_API void glutWMCloseFunc(void (*callback)(void))
{
    glutCloseFunc(callback);
}

PGL_API void glutWMCloseFuncUcall(void (*callback)(void *), void *user_data)
{
    glutCloseFuncUcall(callback, user_data);
}

PGL_API void glutIdleFunc(void (*callback)(void))
{
    pgl_glut_state *G = pgl_glut();
    G->idle = callback;
    G->idle_u = NULL;
}

PGL_API void glutIdleFuncUcall(void (*callback)(void *), void *user_data)
{
    pgl_glut_state *G = pgl_glut();
    G->idle = NULL;
    G->idle_u = callback;
    G->idle_data = user_data;
}

PGL_API void glutMenuStateFunc(void (*callback)(int))
{
    pgl_glut()->menu_state = callback;
}

PGL_API void glutMenuStatusFunc(void (*callback)(int, int, int))
{
    pgl_glut_state *G = pgl_glut();
    G->menu_status = callback;
    G->menu_status_u = NULL;
}

PGL_API void glutMenuStatusFuncUcall(void (*callback)(int, int, int, void *), void *user_data)
{
    pgl_glut_state *G = pgl_glut();
    G->menu_status = NULL;
    G->menu_status_u = callback;
    G->menu_status_data = user_data;
}

static void add_timer(unsigned int time, const pgl_glut_timer *t)
{
    pgl_glut_state *G = pgl_glut();
    if (G->ntimers == G->cap_timers) {
        int ncap = G->cap_timers ? G->cap_timers * 2 : 16;
        pgl_glut_timer *grown = realloc(G->timers, (size_t)ncap * sizeof *grown);
        if (!grown)
            pgl_glut_fatal("no memory for a timer");
        G->timers = grown;
        G->cap_timers = ncap;
    }
    pgl_glut_timer *slot = &G->timers[G->ntimers++];
    *slot = *t;
    slot->due_ms = G->now_ms + (double)time;
    slot->order = G->timer_order++;
}

PGL_API void glutTimerFunc(unsigned int time, void (*callback)(int), int value)
{
    if (callback)
        add_timer(time, &(pgl_glut_timer){.callback = callback, .value = value});
}

PGL_API void glutTimerFuncUcall(unsigned int time, void (*callback)(int, void *), int value,
                                void *user_data)
{
    if (callback)
        add_timer(time, &(pgl_glut_timer){.callback_u = callback, .callback_data = user_data,
                                          .value = value});
}
