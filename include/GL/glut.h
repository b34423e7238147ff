/* PGL's GLUT: the freeglut 3 API that GL 1.x programs use, on PGL's offscreen contexts.
 *
 * A window is an offscreen OSMesa context of the window's size; nothing is shown on a
 * screen. Every rank of an MPI job runs the same main loop: each redisplay ends a
 * collective frame, which goes to PGL_OUTPUT files and to pgl-view viewers like any
 * other frame, and the input typed into a viewer reaches every rank at the same loop
 * turn. Time (GLUT_ELAPSED_TIME, timers) comes from one clock all ranks agree on.
 * PGL_GLUT_EVENTS scripts input and PGL_GLUT_FRAMES ends the loop after N frames
 * (docs/api.md, "GLUT").
 *
 * The constants and the font handles have freeglut's values, so that a binary built
 * against freeglut runs on this library unchanged (pglrun). Only what is implemented is
 * declared: a program needing more fails to build instead of failing at run time. */
#ifndef __glut_h__
#define __glut_h__

#include <GL/gl.h>
#include <GL/glu.h>
#include <stdarg.h>

#ifdef __cplusplus
extern "C" {
#endif

#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif

/* Which GLUT this is: freeglut's API level, as programs test it. */
#define FREEGLUT 1
#define GLUT_API_VERSION 4
#define GLUT_XLIB_IMPLEMENTATION 13
#define FREEGLUT_VERSION_2_0 1

/* Special keys (the special and special-up callbacks). */
#define GLUT_KEY_F1 0x0001
#define GLUT_KEY_F2 0x0002
#define GLUT_KEY_F3 0x0003
#define GLUT_KEY_F4 0x0004
#define GLUT_KEY_F5 0x0005
#define GLUT_KEY_F6 0x0006
#define GLUT_KEY_F7 0x0007
#define GLUT_KEY_F8 0x0008
#define GLUT_KEY_F9 0x0009
#define GLUT_KEY_F10 0x000A
#define GLUT_KEY_F11 0x000B
#define GLUT_KEY_F12 0x000C
#define GLUT_KEY_LEFT 0x0064
#define GLUT_KEY_UP 0x0065
#define GLUT_KEY_RIGHT 0x0066
#define GLUT_KEY_DOWN 0x0067
#define GLUT_KEY_PAGE_UP 0x0068
#define GLUT_KEY_PAGE_DOWN 0x0069
#define GLUT_KEY_HOME 0x006A
#define GLUT_KEY_END 0x006B
#define GLUT_KEY_INSERT 0x006C
#define GLUT_KEY_NUM_LOCK 0x006D
#define GLUT_KEY_BEGIN 0x006E
#define GLUT_KEY_DELETE 0x006F
#define GLUT_KEY_SHIFT_L 0x0070
#define GLUT_KEY_SHIFT_R 0x0071
#define GLUT_KEY_CTRL_L 0x0072
#define GLUT_KEY_CTRL_R 0x0073
#define GLUT_KEY_ALT_L 0x0074
#define GLUT_KEY_ALT_R 0x0075
#define GLUT_KEY_SUPER_L 0x0076
#define GLUT_KEY_SUPER_R 0x0077

/* Mouse buttons and their states; window entry. */
#define GLUT_LEFT_BUTTON 0x0000
#define GLUT_MIDDLE_BUTTON 0x0001
#define GLUT_RIGHT_BUTTON 0x0002
#define GLUT_DOWN 0x0000
#define GLUT_UP 0x0001
#define GLUT_LEFT 0x0000
#define GLUT_ENTERED 0x0001

/* Display modes (glutInitDisplayMode), bits. */
#define GLUT_RGB 0x0000
#define GLUT_RGBA 0x0000
#define GLUT_INDEX 0x0001
#define GLUT_SINGLE 0x0000
#define GLUT_DOUBLE 0x0002
#define GLUT_ACCUM 0x0004
#define GLUT_ALPHA 0x0008
#define GLUT_DEPTH 0x0010
#define GLUT_STENCIL 0x0020
#define GLUT_MULTISAMPLE 0x0080
#define GLUT_STEREO 0x0100
#define GLUT_LUMINANCE 0x0200
#define GLUT_AUX 0x1000
#define GLUT_AUX1 0x1000
#define GLUT_AUX2 0x2000
#define GLUT_AUX3 0x4000
#define GLUT_AUX4 0x8000
#define GLUT_CAPTIONLESS 0x0400
#define GLUT_BORDERLESS 0x0800
#define GLUT_SRGB 0x1000

/* Menu usage, visibility and window status. */
#define GLUT_MENU_NOT_IN_USE 0x0000
#define GLUT_MENU_IN_USE 0x0001
#define GLUT_NOT_VISIBLE 0x0000
#define GLUT_VISIBLE 0x0001
#define GLUT_HIDDEN 0x0000
#define GLUT_FULLY_RETAINED 0x0001
#define GLUT_PARTIALLY_RETAINED 0x0002
#define GLUT_FULLY_COVERED 0x0003

/* glutGet. */
#define GLUT_WINDOW_X 0x0064
#define GLUT_WINDOW_Y 0x0065
#define GLUT_WINDOW_WIDTH 0x0066
#define GLUT_WINDOW_HEIGHT 0x0067
#define GLUT_WINDOW_BUFFER_SIZE 0x0068
#define GLUT_WINDOW_STENCIL_SIZE 0x0069
#define GLUT_WINDOW_DEPTH_SIZE 0x006A
#define GLUT_WINDOW_RED_SIZE 0x006B
#define GLUT_WINDOW_GREEN_SIZE 0x006C
#define GLUT_WINDOW_BLUE_SIZE 0x006D
#define GLUT_WINDOW_ALPHA_SIZE 0x006E
#define GLUT_WINDOW_ACCUM_RED_SIZE 0x006F
#define GLUT_WINDOW_ACCUM_GREEN_SIZE 0x0070
#define GLUT_WINDOW_ACCUM_BLUE_SIZE 0x0071
#define GLUT_WINDOW_ACCUM_ALPHA_SIZE 0x0072
#define GLUT_WINDOW_DOUBLEBUFFER 0x0073
#define GLUT_WINDOW_RGBA 0x0074
#define GLUT_WINDOW_PARENT 0x0075
#define GLUT_WINDOW_NUM_CHILDREN 0x0076
#define GLUT_WINDOW_COLORMAP_SIZE 0x0077
#define GLUT_WINDOW_NUM_SAMPLES 0x0078
#define GLUT_WINDOW_STEREO 0x0079
#define GLUT_WINDOW_CURSOR 0x007A
#define GLUT_WINDOW_FORMAT_ID 0x007B
#define GLUT_INIT_STATE 0x007C
#define GLUT_WINDOW_SRGB 0x007D
#define GLUT_SCREEN_WIDTH 0x00C8
#define GLUT_SCREEN_HEIGHT 0x00C9
#define GLUT_SCREEN_WIDTH_MM 0x00CA
#define GLUT_SCREEN_HEIGHT_MM 0x00CB
#define GLUT_MENU_NUM_ITEMS 0x012C
#define GLUT_DISPLAY_MODE_POSSIBLE 0x0190
#define GLUT_INIT_WINDOW_X 0x01F4
#define GLUT_INIT_WINDOW_Y 0x01F5
#define GLUT_INIT_WINDOW_WIDTH 0x01F6
#define GLUT_INIT_WINDOW_HEIGHT 0x01F7
#define GLUT_INIT_DISPLAY_MODE 0x01F8
#define GLUT_ACTION_ON_WINDOW_CLOSE 0x01F9
#define GLUT_WINDOW_BORDER_WIDTH 0x01FA
#define GLUT_WINDOW_BORDER_HEIGHT 0x01FB
#define GLUT_WINDOW_HEADER_HEIGHT 0x01FB
#define GLUT_VERSION 0x01FC
#define GLUT_RENDERING_CONTEXT 0x01FD
#define GLUT_DIRECT_RENDERING 0x01FE
#define GLUT_FULL_SCREEN 0x01FF
#define GLUT_SKIP_STALE_MOTION_EVENTS 0x0204
#define GLUT_GEOMETRY_VISUALIZE_NORMALS 0x0205
#define GLUT_STROKE_FONT_DRAW_JOIN_DOTS 0x0206
#define GLUT_ALLOW_NEGATIVE_WINDOW_POSITION 0x0207
#define GLUT_ELAPSED_TIME 0x02BC

/* glutDeviceGet. */
#define GLUT_HAS_KEYBOARD 0x0258
#define GLUT_HAS_MOUSE 0x0259
#define GLUT_HAS_SPACEBALL 0x025A
#define GLUT_HAS_DIAL_AND_BUTTON_BOX 0x025B
#define GLUT_HAS_TABLET 0x025C
#define GLUT_NUM_MOUSE_BUTTONS 0x025D
#define GLUT_NUM_SPACEBALL_BUTTONS 0x025E
#define GLUT_NUM_BUTTON_BOX_BUTTONS 0x025F
#define GLUT_NUM_DIALS 0x0260
#define GLUT_NUM_TABLET_BUTTONS 0x0261
#define GLUT_DEVICE_IGNORE_KEY_REPEAT 0x0262
#define GLUT_DEVICE_KEY_REPEAT 0x0263
#define GLUT_HAS_JOYSTICK 0x0264
#define GLUT_OWNS_JOYSTICK 0x0265
#define GLUT_JOYSTICK_BUTTONS 0x0266
#define GLUT_JOYSTICK_AXES 0x0267
#define GLUT_JOYSTICK_POLL_RATE 0x0268

/* glutLayerGet and layers. */
#define GLUT_OVERLAY_POSSIBLE 0x0320
#define GLUT_LAYER_IN_USE 0x0321
#define GLUT_HAS_OVERLAY 0x0322
#define GLUT_TRANSPARENT_INDEX 0x0323
#define GLUT_NORMAL_DAMAGED 0x0324
#define GLUT_OVERLAY_DAMAGED 0x0325
#define GLUT_NORMAL 0x0000
#define GLUT_OVERLAY 0x0001

/* glutGetModifiers. */
#define GLUT_ACTIVE_SHIFT 0x0001
#define GLUT_ACTIVE_CTRL 0x0002
#define GLUT_ACTIVE_ALT 0x0004
#define GLUT_ACTIVE_SUPER 0x0008

/* Cursors (glutSetCursor: recorded, nothing to show). */
#define GLUT_CURSOR_RIGHT_ARROW 0x0000
#define GLUT_CURSOR_LEFT_ARROW 0x0001
#define GLUT_CURSOR_INFO 0x0002
#define GLUT_CURSOR_DESTROY 0x0003
#define GLUT_CURSOR_HELP 0x0004
#define GLUT_CURSOR_CYCLE 0x0005
#define GLUT_CURSOR_SPRAY 0x0006
#define GLUT_CURSOR_WAIT 0x0007
#define GLUT_CURSOR_TEXT 0x0008
#define GLUT_CURSOR_CROSSHAIR 0x0009
#define GLUT_CURSOR_UP_DOWN 0x000A
#define GLUT_CURSOR_LEFT_RIGHT 0x000B
#define GLUT_CURSOR_TOP_SIDE 0x000C
#define GLUT_CURSOR_BOTTOM_SIDE 0x000D
#define GLUT_CURSOR_LEFT_SIDE 0x000E
#define GLUT_CURSOR_RIGHT_SIDE 0x000F
#define GLUT_CURSOR_TOP_LEFT_CORNER 0x0010
#define GLUT_CURSOR_TOP_RIGHT_CORNER 0x0011
#define GLUT_CURSOR_BOTTOM_RIGHT_CORNER 0x0012
#define GLUT_CURSOR_BOTTOM_LEFT_CORNER 0x0013
#define GLUT_CURSOR_INHERIT 0x0064
#define GLUT_CURSOR_NONE 0x0065
#define GLUT_CURSOR_FULL_CROSSHAIR 0x0066

/* Key repeat. */
#define GLUT_KEY_REPEAT_OFF 0x0000
#define GLUT_KEY_REPEAT_ON 0x0001
#define GLUT_KEY_REPEAT_DEFAULT 0x0002

/* glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, ...) and the context options. */
#define GLUT_ACTION_EXIT 0
#define GLUT_ACTION_GLUTMAINLOOP_RETURNS 1
#define GLUT_ACTION_CONTINUE_EXECUTION 2
#define GLUT_CREATE_NEW_CONTEXT 0
#define GLUT_USE_CURRENT_CONTEXT 1
#define GLUT_FORCE_INDIRECT_CONTEXT 0
#define GLUT_ALLOW_DIRECT_CONTEXT 1
#define GLUT_TRY_DIRECT_CONTEXT 2
#define GLUT_FORCE_DIRECT_CONTEXT 3

/* Initialisation. glutInit takes the X options freeglut takes (-geometry WxH+X+Y sets
 * the initial size and position, -iconic, -direct, -indirect, -gldebug, -sync and
 * -display NAME are accepted and have nothing to act on) and removes them from argv. */
GLAPI void GLAPIENTRY glutInit(int *pargc, char **argv);
GLAPI void GLAPIENTRY glutInitWindowPosition(int x, int y);
GLAPI void GLAPIENTRY glutInitWindowSize(int width, int height);
GLAPI void GLAPIENTRY glutInitDisplayMode(unsigned int displayMode);
GLAPI void GLAPIENTRY glutInitDisplayString(const char *displayMode);

/* The main loop. Collective: every rank runs it. */
GLAPI void GLAPIENTRY glutMainLoop(void);
GLAPI void GLAPIENTRY glutMainLoopEvent(void);
GLAPI void GLAPIENTRY glutLeaveMainLoop(void);
GLAPI void GLAPIENTRY glutExit(void);

/* Windows: offscreen contexts of their size. Identifiers count from 1. */
GLAPI int GLAPIENTRY glutCreateWindow(const char *title);
GLAPI int GLAPIENTRY glutCreateSubWindow(int window, int x, int y, int width, int height);
GLAPI void GLAPIENTRY glutDestroyWindow(int window);
GLAPI void GLAPIENTRY glutSetWindow(int window);
GLAPI int GLAPIENTRY glutGetWindow(void);
GLAPI void GLAPIENTRY glutSetWindowTitle(const char *title);
GLAPI void GLAPIENTRY glutSetIconTitle(const char *title);
GLAPI void GLAPIENTRY glutReshapeWindow(int width, int height);
GLAPI void GLAPIENTRY glutPositionWindow(int x, int y);
GLAPI void GLAPIENTRY glutShowWindow(void);
GLAPI void GLAPIENTRY glutHideWindow(void);
GLAPI void GLAPIENTRY glutIconifyWindow(void);
GLAPI void GLAPIENTRY glutPushWindow(void);
GLAPI void GLAPIENTRY glutPopWindow(void);
GLAPI void GLAPIENTRY glutFullScreen(void);
GLAPI void GLAPIENTRY glutFullScreenToggle(void);
GLAPI void GLAPIENTRY glutLeaveFullScreen(void);
GLAPI void GLAPIENTRY glutPostWindowRedisplay(int window);
GLAPI void GLAPIENTRY glutPostRedisplay(void);
GLAPI void GLAPIENTRY glutSwapBuffers(void);
GLAPI void GLAPIENTRY glutWarpPointer(int x, int y);
GLAPI void GLAPIENTRY glutSetCursor(int cursor);
GLAPI void *GLAPIENTRY glutGetWindowData(void);
GLAPI void GLAPIENTRY glutSetWindowData(void *data);

/* Menus: a choice arrives as an event (from PGL_GLUT_EVENTS). */
GLAPI int GLAPIENTRY glutCreateMenu(void (*callback)(int menu));
GLAPI void GLAPIENTRY glutDestroyMenu(int menu);
GLAPI int GLAPIENTRY glutGetMenu(void);
GLAPI void GLAPIENTRY glutSetMenu(int menu);
GLAPI void GLAPIENTRY glutAddMenuEntry(const char *label, int value);
GLAPI void GLAPIENTRY glutAddSubMenu(const char *label, int subMenu);
GLAPI void GLAPIENTRY glutChangeToMenuEntry(int item, const char *label, int value);
GLAPI void GLAPIENTRY glutChangeToSubMenu(int item, const char *label, int value);
GLAPI void GLAPIENTRY glutRemoveMenuItem(int item);
GLAPI void GLAPIENTRY glutAttachMenu(int button);
GLAPI void GLAPIENTRY glutDetachMenu(int button);
GLAPI void *GLAPIENTRY glutGetMenuData(void);
GLAPI void GLAPIENTRY glutSetMenuData(void *data);

/* Callbacks. */
GLAPI void GLAPIENTRY glutTimerFunc(unsigned int time, void (*callback)(int), int value);
GLAPI void GLAPIENTRY glutIdleFunc(void (*callback)(void));
GLAPI void GLAPIENTRY glutKeyboardFunc(void (*callback)(unsigned char, int, int));
GLAPI void GLAPIENTRY glutSpecialFunc(void (*callback)(int, int, int));
GLAPI void GLAPIENTRY glutReshapeFunc(void (*callback)(int, int));
GLAPI void GLAPIENTRY glutVisibilityFunc(void (*callback)(int));
GLAPI void GLAPIENTRY glutDisplayFunc(void (*callback)(void));
GLAPI void GLAPIENTRY glutMouseFunc(void (*callback)(int, int, int, int));
GLAPI void GLAPIENTRY glutMotionFunc(void (*callback)(int, int));
GLAPI void GLAPIENTRY glutPassiveMotionFunc(void (*callback)(int, int));
GLAPI void GLAPIENTRY glutEntryFunc(void (*callback)(int));
GLAPI void GLAPIENTRY glutKeyboardUpFunc(void (*callback)(unsigned char, int, int));
GLAPI void GLAPIENTRY glutSpecialUpFunc(void (*callback)(int, int, int));
GLAPI void GLAPIENTRY glutMenuStateFunc(void (*callback)(int));
GLAPI void GLAPIENTRY glutMenuStatusFunc(void (*callback)(int, int, int));
GLAPI void GLAPIENTRY glutWindowStatusFunc(void (*callback)(int));
GLAPI void GLAPIENTRY glutMouseWheelFunc(void (*callback)(int, int, int, int));
GLAPI void GLAPIENTRY glutPositionFunc(void (*callback)(int, int));
GLAPI void GLAPIENTRY glutCloseFunc(void (*callback)(void));
GLAPI void GLAPIENTRY glutWMCloseFunc(void (*callback)(void));
GLAPI void GLAPIENTRY glutMenuDestroyFunc(void (*callback)(void));

/* State. */
GLAPI int GLAPIENTRY glutGet(GLenum query);
GLAPI int GLAPIENTRY glutDeviceGet(GLenum query);
GLAPI int GLAPIENTRY glutGetModifiers(void);
GLAPI int GLAPIENTRY glutLayerGet(GLenum query);
GLAPI void GLAPIENTRY glutSetOption(GLenum option_flag, int value);
GLAPI int GLAPIENTRY glutExtensionSupported(const char *extension);
GLAPI void GLAPIENTRY glutReportErrors(void);
GLAPI void GLAPIENTRY glutIgnoreKeyRepeat(int ignore);
GLAPI void GLAPIENTRY glutSetKeyRepeat(int repeatMode);

/* Bitmap fonts, made at build time from the X bitmap fonts Debian ships (8x13, 9x15,
 * and the 75 dpi Adobe Times and Helvetica, Latin-1). The handles are the addresses of
 * freeglut's variables. Drawn with glBitmap. The stroke fonts are not provided. */
extern void *glutBitmap9By15;
extern void *glutBitmap8By13;
extern void *glutBitmapTimesRoman10;
extern void *glutBitmapTimesRoman24;
extern void *glutBitmapHelvetica10;
extern void *glutBitmapHelvetica12;
extern void *glutBitmapHelvetica18;
#define GLUT_BITMAP_9_BY_15 ((void *)&glutBitmap9By15)
#define GLUT_BITMAP_8_BY_13 ((void *)&glutBitmap8By13)
#define GLUT_BITMAP_TIMES_ROMAN_10 ((void *)&glutBitmapTimesRoman10)
#define GLUT_BITMAP_TIMES_ROMAN_24 ((void *)&glutBitmapTimesRoman24)
#define GLUT_BITMAP_HELVETICA_10 ((void *)&glutBitmapHelvetica10)
#define GLUT_BITMAP_HELVETICA_12 ((void *)&glutBitmapHelvetica12)
#define GLUT_BITMAP_HELVETICA_18 ((void *)&glutBitmapHelvetica18)
GLAPI void GLAPIENTRY glutBitmapCharacter(void *font, int character);
GLAPI int GLAPIENTRY glutBitmapWidth(void *font, int character);
GLAPI int GLAPIENTRY glutBitmapLength(void *font, const unsigned char *string);
GLAPI int GLAPIENTRY glutBitmapHeight(void *font);
GLAPI void GLAPIENTRY glutBitmapString(void *font, const unsigned char *string);

/* Shapes, as freeglut draws them (normals included; no teapot: see docs/api.md). */
GLAPI void GLAPIENTRY glutWireCube(double size);
GLAPI void GLAPIENTRY glutSolidCube(double size);
GLAPI void GLAPIENTRY glutWireSphere(double radius, GLint slices, GLint stacks);
GLAPI void GLAPIENTRY glutSolidSphere(double radius, GLint slices, GLint stacks);
GLAPI void GLAPIENTRY glutWireCone(double base, double height, GLint slices, GLint stacks);
GLAPI void GLAPIENTRY glutSolidCone(double base, double height, GLint slices, GLint stacks);
GLAPI void GLAPIENTRY glutWireTorus(double innerRadius, double outerRadius, GLint sides,
                                    GLint rings);
GLAPI void GLAPIENTRY glutSolidTorus(double innerRadius, double outerRadius, GLint sides,
                                     GLint rings);
GLAPI void GLAPIENTRY glutWireDodecahedron(void);
GLAPI void GLAPIENTRY glutSolidDodecahedron(void);
GLAPI void GLAPIENTRY glutWireOctahedron(void);
GLAPI void GLAPIENTRY glutSolidOctahedron(void);
GLAPI void GLAPIENTRY glutWireTetrahedron(void);
GLAPI void GLAPIENTRY glutSolidTetrahedron(void);
GLAPI void GLAPIENTRY glutWireIcosahedron(void);
GLAPI void GLAPIENTRY glutSolidIcosahedron(void);
GLAPI void GLAPIENTRY glutWireRhombicDodecahedron(void);
GLAPI void GLAPIENTRY glutSolidRhombicDodecahedron(void);
GLAPI void GLAPIENTRY glutWireSierpinskiSponge(int num_levels, double offset[3], double scale);
GLAPI void GLAPIENTRY glutSolidSierpinskiSponge(int num_levels, double offset[3], double scale);
GLAPI void GLAPIENTRY glutWireCylinder(double radius, double height, GLint slices, GLint stacks);
GLAPI void GLAPIENTRY glutSolidCylinder(double radius, double height, GLint slices, GLint stacks);

/* What is absent offscreen, answered as freeglut answers for an absent thing (overlays,
 * colour maps, spaceball, dials, tablet, joysticks, multi-touch, video resizing:
 * callbacks kept and never called, queries answering "none"), context hints (PGL is
 * GL 1.1), and game mode (a window of the screen's size). */
#define GLUT_RED 0x0000
#define GLUT_GREEN 0x0001
#define GLUT_BLUE 0x0002
#define GLUT_GAME_MODE_ACTIVE 0x0000
#define GLUT_GAME_MODE_POSSIBLE 0x0001
#define GLUT_GAME_MODE_WIDTH 0x0002
#define GLUT_GAME_MODE_HEIGHT 0x0003
#define GLUT_GAME_MODE_PIXEL_DEPTH 0x0004
#define GLUT_GAME_MODE_REFRESH_RATE 0x0005
#define GLUT_GAME_MODE_DISPLAY_CHANGED 0x0006
#define GLUT_VIDEO_RESIZE_POSSIBLE 0x0384
#define GLUT_VIDEO_RESIZE_IN_USE 0x0385
#define GLUT_VIDEO_RESIZE_X_DELTA 0x0386
#define GLUT_VIDEO_RESIZE_Y_DELTA 0x0387
#define GLUT_VIDEO_RESIZE_WIDTH_DELTA 0x0388
#define GLUT_VIDEO_RESIZE_HEIGHT_DELTA 0x0389
#define GLUT_VIDEO_RESIZE_X 0x038A
#define GLUT_VIDEO_RESIZE_Y 0x038B
#define GLUT_VIDEO_RESIZE_WIDTH 0x038C
#define GLUT_VIDEO_RESIZE_HEIGHT 0x038D
#define GLUT_JOYSTICK_BUTTON_A 0x0001
#define GLUT_JOYSTICK_BUTTON_B 0x0002
#define GLUT_JOYSTICK_BUTTON_C 0x0004
#define GLUT_JOYSTICK_BUTTON_D 0x0008
#define GLUT_INIT_MAJOR_VERSION 0x0200
#define GLUT_INIT_MINOR_VERSION 0x0201
#define GLUT_INIT_FLAGS 0x0202
#define GLUT_INIT_PROFILE 0x0203
#define GLUT_DEBUG 0x0001
#define GLUT_FORWARD_COMPATIBLE 0x0002
#define GLUT_CORE_PROFILE 0x0001
#define GLUT_COMPATIBILITY_PROFILE 0x0002
#define GLUT_APPSTATUS_PAUSE 0x0001
#define GLUT_APPSTATUS_RESUME 0x0002
GLAPI void GLAPIENTRY glutEstablishOverlay(void);
GLAPI void GLAPIENTRY glutRemoveOverlay(void);
GLAPI void GLAPIENTRY glutUseLayer(GLenum layer);
GLAPI void GLAPIENTRY glutPostOverlayRedisplay(void);
GLAPI void GLAPIENTRY glutPostWindowOverlayRedisplay(int window);
GLAPI void GLAPIENTRY glutShowOverlay(void);
GLAPI void GLAPIENTRY glutHideOverlay(void);
GLAPI void GLAPIENTRY glutOverlayDisplayFunc(void (*callback)(void));
GLAPI void GLAPIENTRY glutSetColor(int color, GLfloat red, GLfloat green, GLfloat blue);
GLAPI GLfloat GLAPIENTRY glutGetColor(int color, int component);
GLAPI void GLAPIENTRY glutCopyColormap(int window);
GLAPI void GLAPIENTRY glutSpaceballMotionFunc(void (*callback)(int, int, int));
GLAPI void GLAPIENTRY glutSpaceballRotateFunc(void (*callback)(int, int, int));
GLAPI void GLAPIENTRY glutSpaceballButtonFunc(void (*callback)(int, int));
GLAPI void GLAPIENTRY glutButtonBoxFunc(void (*callback)(int, int));
GLAPI void GLAPIENTRY glutDialsFunc(void (*callback)(int, int));
GLAPI void GLAPIENTRY glutTabletMotionFunc(void (*callback)(int, int));
GLAPI void GLAPIENTRY glutTabletButtonFunc(void (*callback)(int, int, int, int));
GLAPI void GLAPIENTRY glutJoystickFunc(void (*callback)(unsigned int, int, int, int),
                                       int pollInterval);
GLAPI void GLAPIENTRY glutForceJoystickFunc(void);
GLAPI void GLAPIENTRY glutMultiEntryFunc(void (*callback)(int, int));
GLAPI void GLAPIENTRY glutMultiButtonFunc(void (*callback)(int, int, int, int, int));
GLAPI void GLAPIENTRY glutMultiMotionFunc(void (*callback)(int, int, int));
GLAPI void GLAPIENTRY glutMultiPassiveFunc(void (*callback)(int, int, int));
GLAPI void GLAPIENTRY glutAppStatusFunc(void (*callback)(int));
GLAPI int GLAPIENTRY glutJoystickGetNumAxes(int ident);
GLAPI int GLAPIENTRY glutJoystickGetNumButtons(int ident);
GLAPI int GLAPIENTRY glutJoystickNotWorking(int ident);
GLAPI float GLAPIENTRY glutJoystickGetDeadBand(int ident, int axis);
GLAPI void GLAPIENTRY glutJoystickSetDeadBand(int ident, int axis, float db);
GLAPI float GLAPIENTRY glutJoystickGetSaturation(int ident, int axis);
GLAPI void GLAPIENTRY glutJoystickSetSaturation(int ident, int axis, float st);
GLAPI void GLAPIENTRY glutJoystickSetMinRange(int ident, float *axes);
GLAPI void GLAPIENTRY glutJoystickSetMaxRange(int ident, float *axes);
GLAPI void GLAPIENTRY glutJoystickSetCenter(int ident, float *axes);
GLAPI void GLAPIENTRY glutJoystickGetMinRange(int ident, float *axes);
GLAPI void GLAPIENTRY glutJoystickGetMaxRange(int ident, float *axes);
GLAPI void GLAPIENTRY glutJoystickGetCenter(int ident, float *axes);
GLAPI int GLAPIENTRY glutVideoResizeGet(GLenum query);
GLAPI void GLAPIENTRY glutSetupVideoResizing(void);
GLAPI void GLAPIENTRY glutStopVideoResizing(void);
GLAPI void GLAPIENTRY glutVideoResize(int x, int y, int width, int height);
GLAPI void GLAPIENTRY glutVideoPan(int x, int y, int width, int height);
GLAPI void GLAPIENTRY glutInitContextVersion(int majorVersion, int minorVersion);
GLAPI void GLAPIENTRY glutInitContextFlags(int flags);
GLAPI void GLAPIENTRY glutInitContextProfile(int profile);
GLAPI void GLAPIENTRY glutInitContextFunc(void (*callback)(void));
GLAPI void GLAPIENTRY glutSetVertexAttribCoord3(GLint attrib);
GLAPI void GLAPIENTRY glutSetVertexAttribNormal(GLint attrib);
GLAPI void GLAPIENTRY glutSetVertexAttribTexCoord2(GLint attrib);
GLAPI void GLAPIENTRY glutSetMenuFont(int menuID, void *font);
GLAPI int *GLAPIENTRY glutGetModeValues(GLenum mode, int *size);
GLAPI void GLAPIENTRY glutInitErrorFunc(void (*callback)(const char *fmt, va_list ap));
GLAPI void GLAPIENTRY glutInitWarningFunc(void (*callback)(const char *fmt, va_list ap));
GLAPI void GLAPIENTRY glutGameModeString(const char *string);
GLAPI int GLAPIENTRY glutEnterGameMode(void);
GLAPI void GLAPIENTRY glutLeaveGameMode(void);
GLAPI int GLAPIENTRY glutGameModeGet(GLenum query);

/* freeglut 3.4's callbacks with user data ("Ucall"): each like its plain twin, the
 * callback also receiving user_data; setting either form replaces the other. */
GLAPI int GLAPIENTRY glutCreateMenuUcall(void (*callback)(int menu, void *user_data), void *user_data);
GLAPI void GLAPIENTRY glutTimerFuncUcall(unsigned int time, void (*callback)(int, void *), int value,
                                         void *user_data);
GLAPI void GLAPIENTRY glutIdleFuncUcall(void (*callback)(void *), void *user_data);
GLAPI void GLAPIENTRY glutKeyboardFuncUcall(void (*callback)(unsigned char, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutSpecialFuncUcall(void (*callback)(int, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutReshapeFuncUcall(void (*callback)(int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutVisibilityFuncUcall(void (*callback)(int, void *), void *user_data);
GLAPI void GLAPIENTRY glutDisplayFuncUcall(void (*callback)(void *), void *user_data);
GLAPI void GLAPIENTRY glutMouseFuncUcall(void (*callback)(int, int, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutMotionFuncUcall(void (*callback)(int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutPassiveMotionFuncUcall(void (*callback)(int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutEntryFuncUcall(void (*callback)(int, void *), void *user_data);
GLAPI void GLAPIENTRY glutKeyboardUpFuncUcall(void (*callback)(unsigned char, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutSpecialUpFuncUcall(void (*callback)(int, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutJoystickFuncUcall(void (*callback)(unsigned int, int, int, int, void *),
                                            int pollInterval, void *user_data);
GLAPI void GLAPIENTRY glutMenuStatusFuncUcall(void (*callback)(int, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutOverlayDisplayFuncUcall(void (*callback)(void *), void *user_data);
GLAPI void GLAPIENTRY glutWindowStatusFuncUcall(void (*callback)(int, void *), void *user_data);
GLAPI void GLAPIENTRY glutSpaceballMotionFuncUcall(void (*callback)(int, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutSpaceballRotateFuncUcall(void (*callback)(int, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutSpaceballButtonFuncUcall(void (*callback)(int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutButtonBoxFuncUcall(void (*callback)(int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutDialsFuncUcall(void (*callback)(int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutTabletMotionFuncUcall(void (*callback)(int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutTabletButtonFuncUcall(void (*callback)(int, int, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutMouseWheelFuncUcall(void (*callback)(int, int, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutPositionFuncUcall(void (*callback)(int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutCloseFuncUcall(void (*callback)(void *), void *user_data);
GLAPI void GLAPIENTRY glutWMCloseFuncUcall(void (*callback)(void *), void *user_data);
GLAPI void GLAPIENTRY glutMenuDestroyFuncUcall(void (*callback)(void *), void *user_data);
GLAPI void GLAPIENTRY glutMultiEntryFuncUcall(void (*callback)(int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutMultiButtonFuncUcall(void (*callback)(int, int, int, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutMultiMotionFuncUcall(void (*callback)(int, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutMultiPassiveFuncUcall(void (*callback)(int, int, int, void *), void *user_data);
GLAPI void GLAPIENTRY glutInitErrorFuncUcall(void (*callback)(const char *fmt, va_list ap, void *user_data),
                                             void *user_data);
GLAPI void GLAPIENTRY glutInitWarningFuncUcall(void (*callback)(const char *fmt, va_list ap, void *user_data),
                                               void *user_data);
GLAPI void GLAPIENTRY glutInitContextFuncUcall(void (*callback)(void *), void *user_data);
GLAPI void GLAPIENTRY glutAppStatusFuncUcall(void (*callback)(int, void *), void *user_data);

/* GLUT, GL and GLU functions by name (NULL for one this library lacks). */
typedef void (*GLUTproc)(void);
GLAPI GLUTproc GLAPIENTRY glutGetProcAddress(const char *procName);

#ifdef __cplusplus
}
#endif

#endif
