/* The callback setters. Window callbacks belong to the current window (freeglut
 * warns and ignores a setter called with none); idle, timers and the menu-use callbacks
 * are global. glutWMCloseFunc is freeglut's older name of glutCloseFunc. A timer is
 * due at the loop's agreed time plus its delay, so every rank fires it at the same
 * turn. */
#include <stdlib.h>

#include "glut/glut_internal.h"
#include "pgl_visibility.h"

PGL_API void glutDisplayFunc(void (*callback)(void))
{
    pgl_glut_window *w = pgl_glut_current("glutDisplayFunc");
    if (w)
        w->cb.display = callback;
}

PGL_API void glutReshapeFunc(void (*callback)(int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutReshapeFunc");
    if (w)
        w->cb.reshape = callback;
}

PGL_API void glutKeyboardFunc(void (*callback)(unsigned char, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutKeyboardFunc");
    if (w)
        w->cb.keyboard = callback;
}

PGL_API void glutKeyboardUpFunc(void (*callback)(unsigned char, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutKeyboardUpFunc");
    if (w)
        w->cb.keyboard_up = callback;
}

PGL_API void glutSpecialFunc(void (*callback)(int, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutSpecialFunc");
    if (w)
        w->cb.special = callback;
}

PGL_API void glutSpecialUpFunc(void (*callback)(int, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutSpecialUpFunc");
    if (w)
        w->cb.special_up = callback;
}

PGL_API void glutMouseFunc(void (*callback)(int, int, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutMouseFunc");
    if (w)
        w->cb.mouse = callback;
}

PGL_API void glutMotionFunc(void (*callback)(int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutMotionFunc");
    if (w)
        w->cb.motion = callback;
}

PGL_API void glutPassiveMotionFunc(void (*callback)(int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutPassiveMotionFunc");
    if (w)
        w->cb.passive = callback;
}

PGL_API void glutEntryFunc(void (*callback)(int))
{
    pgl_glut_window *w = pgl_glut_current("glutEntryFunc");
    if (w)
        w->cb.entry = callback;
}

PGL_API void glutVisibilityFunc(void (*callback)(int))
{
    pgl_glut_window *w = pgl_glut_current("glutVisibilityFunc");
    if (w)
        w->cb.visibility = callback;
}

PGL_API void glutWindowStatusFunc(void (*callback)(int))
{
    pgl_glut_window *w = pgl_glut_current("glutWindowStatusFunc");
    if (w)
        w->cb.window_status = callback;
}

PGL_API void glutMouseWheelFunc(void (*callback)(int, int, int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutMouseWheelFunc");
    if (w)
        w->cb.wheel = callback;
}

PGL_API void glutPositionFunc(void (*callback)(int, int))
{
    pgl_glut_window *w = pgl_glut_current("glutPositionFunc");
    if (w)
        w->cb.position = callback;
}

PGL_API void glutCloseFunc(void (*callback)(void))
{
    pgl_glut_window *w = pgl_glut_current("glutCloseFunc");
    if (w)
        w->cb.close = callback;
}

PGL_API void glutWMCloseFunc(void (*callback)(void))
{
    glutCloseFunc(callback);
}

PGL_API void glutIdleFunc(void (*callback)(void))
{
    pgl_glut()->idle = callback;
}

PGL_API void glutMenuStateFunc(void (*callback)(int))
{
    pgl_glut()->menu_state = callback;
}

PGL_API void glutMenuStatusFunc(void (*callback)(int, int, int))
{
    pgl_glut()->menu_status = callback;
}

PGL_API void glutTimerFunc(unsigned int time, void (*callback)(int), int value)
{
    pgl_glut_state *G = pgl_glut();
    if (!callback)
        return;
    if (G->ntimers == G->cap_timers) {
        int ncap = G->cap_timers ? G->cap_timers * 2 : 16;
        pgl_glut_timer *grown = realloc(G->timers, (size_t)ncap * sizeof *grown);
        if (!grown)
            pgl_glut_fatal("no memory for a timer");
        G->timers = grown;
        G->cap_timers = ncap;
    }
    G->timers[G->ntimers++] = (pgl_glut_timer){
        .due_ms = G->now_ms + (double)time, .order = G->timer_order++,
        .callback = callback, .value = value};
}
