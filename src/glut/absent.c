/* The parts of GLUT with nothing behind them offscreen, done as freeglut does them
 * where the thing is absent: overlays (glutLayerGet says none is possible), colour-index
 * maps (PGL is RGBA), the spaceball, dial and button box, tablet, joysticks and
 * multi-touch (glutDeviceGet says none is there, so their callbacks are kept and never
 * called), video resizing (not possible), context versions and profiles (PGL is
 * GL 1.1: the request is kept and changes nothing), GL 2 vertex attributes for the
 * shapes (the shapes are drawn in immediate mode), the menu font (menus are not drawn).
 * Game mode is real: glutEnterGameMode makes a window of the screen's size, which
 * glutLeaveGameMode destroys. The error and warning hooks receive GLUT's messages. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "glut/glut_internal.h"
#include "pgl_visibility.h"

PGL_API void glutEstablishOverlay(void)
{
    pgl_glut_warn("glutEstablishOverlay: offscreen windows have no overlay");
}
PGL_API void glutRemoveOverlay(void) {}
PGL_API void glutUseLayer(GLenum layer) { (void)layer; }
PGL_API void glutPostOverlayRedisplay(void) {}
PGL_API void glutPostWindowOverlayRedisplay(int window) { (void)window; }
PGL_API void glutShowOverlay(void) {}
PGL_API void glutHideOverlay(void) {}
PGL_API void glutOverlayDisplayFunc(void (*callback)(void)) { (void)callback; }

PGL_API void glutSetColor(int color, GLfloat red, GLfloat green, GLfloat blue)
{
    (void)color; (void)red; (void)green; (void)blue;
    pgl_glut_warn("glutSetColor: the window is RGBA, it has no colour map");
}
PGL_API GLfloat glutGetColor(int color, int component)
{
    (void)color; (void)component;
    return -1.0f; /* GLUT's answer for a window without a colour map */
}
PGL_API void glutCopyColormap(int window) { (void)window; }

/* Devices that are never there: the callbacks are accepted and never called. */
PGL_API void glutSpaceballMotionFunc(void (*callback)(int, int, int)) { (void)callback; }
PGL_API void glutSpaceballRotateFunc(void (*callback)(int, int, int)) { (void)callback; }
PGL_API void glutSpaceballButtonFunc(void (*callback)(int, int)) { (void)callback; }
PGL_API void glutButtonBoxFunc(void (*callback)(int, int)) { (void)callback; }
PGL_API void glutDialsFunc(void (*callback)(int, int)) { (void)callback; }
PGL_API void glutTabletMotionFunc(void (*callback)(int, int)) { (void)callback; }
PGL_API void glutTabletButtonFunc(void (*callback)(int, int, int, int)) { (void)callback; }
PGL_API void glutJoystickFunc(void (*callback)(unsigned int, int, int, int), int pollInterval)
{
    (void)callback; (void)pollInterval;
}
PGL_API void glutForceJoystickFunc(void) {}
PGL_API void glutMultiEntryFunc(void (*callback)(int, int)) { (void)callback; }
PGL_API void glutMultiButtonFunc(void (*callback)(int, int, int, int, int)) { (void)callback; }
PGL_API void glutMultiMotionFunc(void (*callback)(int, int, int)) { (void)callback; }
PGL_API void glutMultiPassiveFunc(void (*callback)(int, int, int)) { (void)callback; }
PGL_API void glutAppStatusFunc(void (*callback)(int)) { (void)callback; }
/* Their Ucall forms, as absent. */
#define ABSENT_UCALL(name, ...) \
    PGL_API void name(void (*callback)(__VA_ARGS__), void *user_data) { (void)callback; (void)user_data; }
ABSENT_UCALL(glutSpaceballMotionFuncUcall, int, int, int, void *)
ABSENT_UCALL(glutSpaceballRotateFuncUcall, int, int, int, void *)
ABSENT_UCALL(glutSpaceballButtonFuncUcall, int, int, void *)
ABSENT_UCALL(glutButtonBoxFuncUcall, int, int, void *)
ABSENT_UCALL(glutDialsFuncUcall, int, int, void *)
ABSENT_UCALL(glutTabletMotionFuncUcall, int, int, void *)
ABSENT_UCALL(glutTabletButtonFuncUcall, int, int, int, int, void *)
ABSENT_UCALL(glutMultiEntryFuncUcall, int, int, void *)
ABSENT_UCALL(glutMultiButtonFuncUcall, int, int, int, int, int, void *)
ABSENT_UCALL(glutMultiMotionFuncUcall, int, int, int, void *)
ABSENT_UCALL(glutMultiPassiveFuncUcall, int, int, int, void *)
ABSENT_UCALL(glutAppStatusFuncUcall, int, void *)
ABSENT_UCALL(glutOverlayDisplayFuncUcall, void *)
ABSENT_UCALL(glutInitContextFuncUcall, void *)
PGL_API void glutJoystickFuncUcall(void (*callback)(unsigned int, int, int, int, void *),
                                   int pollInterval, void *user_data)
{
    (void)callback; (void)pollInterval; (void)user_data;
}

/* freeglut's joystick queries for a joystick that is not there. */
PGL_API int glutJoystickGetNumAxes(int ident) { (void)ident; return 0; }
PGL_API int glutJoystickGetNumButtons(int ident) { (void)ident; return 0; }
PGL_API int glutJoystickNotWorking(int ident) { (void)ident; return 1; }
PGL_API float glutJoystickGetDeadBand(int ident, int axis) { (void)ident; (void)axis; return 0.0f; }
PGL_API void glutJoystickSetDeadBand(int ident, int axis, float db) { (void)ident; (void)axis; (void)db; }
PGL_API float glutJoystickGetSaturation(int ident, int axis) { (void)ident; (void)axis; return 0.0f; }
PGL_API void glutJoystickSetSaturation(int ident, int axis, float st) { (void)ident; (void)axis; (void)st; }
PGL_API void glutJoystickSetMinRange(int ident, float *axes) { (void)ident; (void)axes; }
PGL_API void glutJoystickSetMaxRange(int ident, float *axes) { (void)ident; (void)axes; }
PGL_API void glutJoystickSetCenter(int ident, float *axes) { (void)ident; (void)axes; }
PGL_API void glutJoystickGetMinRange(int ident, float *axes) { (void)ident; (void)axes; }
PGL_API void glutJoystickGetMaxRange(int ident, float *axes) { (void)ident; (void)axes; }
PGL_API void glutJoystickGetCenter(int ident, float *axes) { (void)ident; (void)axes; }

PGL_API int glutVideoResizeGet(GLenum query) { (void)query; return 0; }
PGL_API void glutSetupVideoResizing(void) {}
PGL_API void glutStopVideoResizing(void) {}
PGL_API void glutVideoResize(int x, int y, int width, int height) { (void)x; (void)y; (void)width; (void)height; }
PGL_API void glutVideoPan(int x, int y, int width, int height) { (void)x; (void)y; (void)width; (void)height; }

PGL_API void glutInitContextVersion(int majorVersion, int minorVersion) { (void)majorVersion; (void)minorVersion; }
PGL_API void glutInitContextFlags(int flags) { (void)flags; }
PGL_API void glutInitContextProfile(int profile) { (void)profile; }
PGL_API void glutInitContextFunc(void (*callback)(void)) { (void)callback; }
PGL_API void glutSetVertexAttribCoord3(GLint attrib) { (void)attrib; }
PGL_API void glutSetVertexAttribNormal(GLint attrib) { (void)attrib; }
PGL_API void glutSetVertexAttribTexCoord2(GLint attrib) { (void)attrib; }
PGL_API void glutSetMenuFont(int menuID, void *font) { (void)menuID; (void)font; }

/* No display modes to list: there is no display. */
PGL_API int *glutGetModeValues(GLenum mode, int *size)
{
    (void)mode;
    if (size)
        *size = 0;
    return NULL;
}

/* Game mode: a top-level window covering the screen. */
static int game_window;

PGL_API void glutGameModeString(const char *string) { (void)string; }

PGL_API int glutEnterGameMode(void)
{
    pgl_glut_state *G = pgl_glut();
    if (pgl_glut_window_get(game_window))
        glutDestroyWindow(game_window);
    const int x = G->init_x, y = G->init_y, w = G->init_w, h = G->init_h;
    G->init_x = G->init_y = 0;
    G->init_w = PGL_GLUT_SCREEN_W;
    G->init_h = PGL_GLUT_SCREEN_H;
    game_window = glutCreateWindow("GLUT game mode");
    G->init_x = x;
    G->init_y = y;
    G->init_w = w;
    G->init_h = h;
    return game_window;
}

PGL_API void glutLeaveGameMode(void)
{
    if (pgl_glut_window_get(game_window))
        glutDestroyWindow(game_window);
    game_window = 0;
}

PGL_API int glutGameModeGet(GLenum query)
{
    switch (query) {
    case GLUT_GAME_MODE_ACTIVE: return pgl_glut_window_get(game_window) != NULL;
    case GLUT_GAME_MODE_POSSIBLE: return 1;
    case GLUT_GAME_MODE_WIDTH: return PGL_GLUT_SCREEN_W;
    case GLUT_GAME_MODE_HEIGHT: return PGL_GLUT_SCREEN_H;
    case GLUT_GAME_MODE_PIXEL_DEPTH: return 32;
    case GLUT_GAME_MODE_REFRESH_RATE: return 60;
    case GLUT_GAME_MODE_DISPLAY_CHANGED: return 0;
    default: return -1;
    }
}
