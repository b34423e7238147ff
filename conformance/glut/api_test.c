/* PGL's GLUT on its own: the behaviour a script can drive and no freeglut comparison
 * shows. Run with PGL_GLUT_EVENTS (set by the test) under mpirun; every rank checks
 * itself, so every rank must see the same callbacks in the same order.
 *   - glutInit takes out the X options and keeps the rest;
 *   - windows, a sub-window, the current window, glutGet's answers;
 *   - every scripted event kind reaches its callback with its position and modifiers;
 *     motion is the motion callback only while a button is down;
 *   - a menu choice through a submenu, between the menu-status calls;
 *   - reshape resizes the window and calls the reshape callback;
 *   - timers fire on the frame clock, in order, at the agreed time;
 *   - hostile arguments give warnings and bounded results;
 *   - close runs the close callback, and glutMainLoop returns as asked;
 *   - freeglut 3.4's Ucall forms pass their user data. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char log_text[4096];
static int failures, main_window, sub_window;

static void note(const char *fmt, int a, int b, int c)
{
    char item[96];
    snprintf(item, sizeof item, fmt, a, b, c);
    if (strlen(log_text) + strlen(item) + 2 < sizeof log_text) {
        strcat(log_text, item);
        strcat(log_text, " ");
    }
}

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond)) {                                                     \
            fprintf(stderr, "FAIL line %d: %s\n", __LINE__, #cond);        \
            failures++;                                                    \
        }                                                                  \
    } while (0)

static void display(void) { glClear(GL_COLOR_BUFFER_BIT); glutSwapBuffers(); }
static void sub_display(void) { glClear(GL_COLOR_BUFFER_BIT); glutSwapBuffers(); }
static void reshape(int w, int h) { note("reshape:%dx%d", w, h, 0); glViewport(0, 0, w, h); }
static void keyboard(unsigned char k, int x, int y)
{
    note("key:%d@%d,%d", k, x, y);
    note("mods:%d", glutGetModifiers(), 0, 0);
}
static void keyboard_up(unsigned char k, int x, int y) { note("keyup:%d@%d,%d", k, x, y); }
static int user_marker, user_calls;
static void special(int k, int x, int y, void *data)
{
    note("special:%d@%d,%d", k, x, y);
    user_calls += data == &user_marker;
}
static void special_up(int k, int x, int y) { note("specialup:%d@%d,%d", k, x, y); }
static void mouse(int b, int s, int x, int y) { note("mouse:%d,%d", b, s, 0); note("at:%d,%d", x, y, 0); }
static void motion(int x, int y) { note("motion:%d,%d", x, y, 0); }
static void passive(int x, int y) { note("passive:%d,%d", x, y, 0); }
static void wheel(int w, int d, int x, int y) { (void)x; (void)y; note("wheel:%d,%d", w, d, 0); }
static void entry(int s) { note("entry:%d", s, 0, 0); }
static void visibility(int s) { note("visible:%d", s, 0, 0); }
static void menu_status(int s, int x, int y) { (void)x; (void)y; note("menustatus:%d", s, 0, 0); }
static void main_menu(int v) { note("menu:%d", v, 0, 0); }
static void sub_menu(int v, void *data)
{
    note("submenu:%d", v, 0, 0);
    note("current-menu:%d", glutGetMenu(), 0, 0);
    user_calls += data == &user_marker;
}
static void on_close(void) { note("close:%d", glutGetWindow(), 0, 0); }
static void timer(int v) { note("timer:%d@%d", v, glutGet(GLUT_ELAPSED_TIME), 0); }
static void timer_u(int v, void *data)
{
    timer(v);
    user_calls += data == &user_marker;
}
static int warnings;
static void count_warning(const char *fmt, va_list ap) { (void)fmt; (void)ap; warnings++; }

int main(int argc, char **argv)
{
    char *args[] = {argv[0], "-geometry", "200x120+5+6", "keep", "-iconic", "-sync", "last", NULL};
    int n = 7;
    glutInit(&n, args);
    CHECK(n == 3 && strcmp(args[1], "keep") == 0 && strcmp(args[2], "last") == 0 && !args[3]);
    CHECK(glutGet(GLUT_INIT_WINDOW_WIDTH) == 200 && glutGet(GLUT_INIT_WINDOW_HEIGHT) == 120);
    CHECK(glutGet(GLUT_INIT_WINDOW_X) == 5 && glutGet(GLUT_INIT_WINDOW_Y) == 6);
    CHECK(glutGet(GLUT_INIT_STATE) == 1);
    (void)argc;
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    CHECK(glutGetWindow() == 0);
    main_window = glutCreateWindow("api");
    CHECK(main_window == 1 && glutGetWindow() == 1);
    CHECK(glutGet(GLUT_WINDOW_WIDTH) == 200 && glutGet(GLUT_WINDOW_HEIGHT) == 120);
    CHECK(glutGet(GLUT_WINDOW_DOUBLEBUFFER) == 1 && glutGet(GLUT_WINDOW_DEPTH_SIZE) == 24);
    CHECK(glutGet(GLUT_WINDOW_STENCIL_SIZE) == 0 && glutGet(GLUT_WINDOW_RGBA) == 1);
    CHECK(glutDeviceGet(GLUT_NUM_MOUSE_BUTTONS) == 3 && glutLayerGet(GLUT_OVERLAY_POSSIBLE) == 0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutKeyboardUpFunc(keyboard_up);
    glutSpecialFunc(NULL);
    glutSpecialFuncUcall(special, &user_marker); /* freeglut 3.4's form, with user data */
    glutSpecialUpFunc(special_up);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passive);
    glutMouseWheelFunc(wheel);
    glutEntryFunc(entry);
    glutVisibilityFunc(visibility);
    glutCloseFunc(on_close);
    sub_window = glutCreateSubWindow(main_window, 10, 10, 40, 30);
    CHECK(sub_window == 2 && glutGet(GLUT_WINDOW_PARENT) == 1 && glutGet(GLUT_WINDOW_WIDTH) == 40);
    glutDisplayFunc(sub_display);
    glutSetWindow(main_window);
    CHECK(glutGet(GLUT_WINDOW_NUM_CHILDREN) == 1);
    int sub = glutCreateMenuUcall(sub_menu, &user_marker);
    glutAddMenuEntry("one", 11);
    glutAddMenuEntry("two", 12);
    glutCreateMenu(main_menu);
    glutAddMenuEntry("first", 1);
    glutAddSubMenu("more", sub);
    glutAddMenuEntry("third", 3);
    CHECK(glutGet(GLUT_MENU_NUM_ITEMS) == 3);
    glutChangeToMenuEntry(3, "third!", 33);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutMenuStatusFunc(menu_status);
    glutTimerFunc(500, timer, 2);
    glutTimerFuncUcall(100, timer_u, 1, &user_marker);
    glutTimerFunc(500, timer, 3);
    /* Hostile arguments: warnings, nothing changed, nothing broken. */
    glutReshapeWindow(-5, 10);
    CHECK(glutGet(GLUT_WINDOW_WIDTH) == 200);
    glutDestroyWindow(99);
    glutSetWindow(-1);
    CHECK(glutGetWindow() == 1);
    glutSetWindowTitle(NULL);
    CHECK(glutGet(0x7FFF) == -1);
    CHECK(glutBitmapLength(NULL, (const unsigned char *)"x") == 0);
    CHECK(glutBitmapWidth(GLUT_BITMAP_8_BY_13, 1000) == 0);
    CHECK(glutGetProcAddress("glutInit") == (GLUTproc)glutInit);
    CHECK(glutGetProcAddress("glClear") != NULL);
    CHECK(glutGetProcAddress("OSMesaCreateContext") == NULL && glutGetProcAddress(NULL) == NULL);
    glutSolidSphere(1.0, -3, 100000); /* nothing drawn, nothing allocated */
    /* The absent parts answer "absent"; game mode is a window of the screen's size. */
    CHECK(glutGetColor(1, GLUT_RED) == -1.0f && glutVideoResizeGet(GLUT_VIDEO_RESIZE_POSSIBLE) == 0);
    CHECK(glutJoystickNotWorking(0) == 1 && glutGameModeGet(GLUT_GAME_MODE_ACTIVE) == 0);
    const int game = glutEnterGameMode();
    CHECK(game == 3 && glutGetWindow() == 3 && glutGet(GLUT_WINDOW_WIDTH) == glutGet(GLUT_SCREEN_WIDTH));
    CHECK(glutGameModeGet(GLUT_GAME_MODE_ACTIVE) == 1);
    glutLeaveGameMode();
    CHECK(glutGameModeGet(GLUT_GAME_MODE_ACTIVE) == 0 && glutGetWindow() == 0);
    glutSetWindow(main_window);
    /* The program's warning hook gets GLUT's warnings, on rank 0. */
    glutInitWarningFunc(count_warning);
    glutSetWindow(42);
    glutInitWarningFunc(NULL);
    CHECK(warnings == (getenv("OMPI_COMM_WORLD_RANK") && atoi(getenv("OMPI_COMM_WORLD_RANK")) ? 0 : 1));
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    glutMainLoop();

    const char *expected =
        "reshape:200x120 visible:1 "
        "key:65@0,0 mods:3 keyup:97@0,0 special:101@0,0 specialup:12@0,0 "
        "passive:7,8 mouse:0,0 at:9,10 motion:11,12 mouse:0,1 at:11,12 "
        "wheel:0,-1 entry:0 "
        "menustatus:1 submenu:12 current-menu:1 menustatus:0 "
        "menustatus:1 menu:33 menustatus:0 "
        "reshape:90x70 "
        "timer:1@100 timer:2@500 timer:3@500 "
        "close:1 ";
    /* The whole order is fixed by the script and the frame clock: the window shown
     * before any input, events in the script's order, the timers once the loop waits
     * (the clock jumping to 100, then 500 ms, the equal ones in the order set). */
    CHECK(user_calls == 3); /* the special key, the submenu choice, the first timer */
    if (strcmp(log_text, expected) != 0) {
        fprintf(stderr, "FAIL: callbacks\n got: %s\nwant: %s\n", log_text, expected);
        failures++;
    }
    if (failures) {
        fprintf(stderr, "%d failures\n", failures);
        return 1;
    }
    printf("glut api: all checks passed\n");
    return 0;
}
