/* PGL_GLUT_EVENTS: a scripted list of input events, each at a frame, for tests and
 * benchmarks that drive a GLUT program without a viewer. Pure: text in, events out
 * (no GL, no MPI), so the unit tests and the fuzzer call it directly.
 *
 * One event a line, or several separated by ';'; '#' starts a comment. Each is
 *   FRAME key C [MODS]         keyboard callback (C: one character, a decimal code, or
 *   FRAME keyup C [MODS]         esc, space, enter, tab, backspace, delete)
 *   FRAME special NAME [MODS]  special callback (NAME: f1..f12, left, up, right, down,
 *   FRAME specialup NAME [MODS]  page_up, page_down, home, end, insert, or a code)
 *   FRAME mouse BUTTON down|up X Y [MODS]   BUTTON: left, middle, right or 0..7
 *   FRAME motion X Y           motion callback while a button is down, else passive
 *   FRAME wheel DIRECTION X Y  the mouse-wheel callback (DIRECTION +1 or -1)
 *   FRAME reshape W H          the window is resized to W x H, 1 to 16384 each (as by
 *                              glutReshapeWindow)
 *   FRAME menu BUTTON I [J...] item I (from 1) of the menu attached to BUTTON; J... go
 *                              on into submenus
 *   FRAME entry left|entered   the entry callback
 *   FRAME close                the window is closed (close callback, then destroyed)
 * MODS: any of shift, ctrl, alt. FRAME is the number of frames shown (display callbacks
 * run) before the event is delivered: 0 is the first loop turn. X, Y are GLUT window
 * coordinates (origin top left). The events are delivered in frame order, in the
 * script's order within a frame. */
#ifndef PGL_GLUT_SCRIPT_H
#define PGL_GLUT_SCRIPT_H

#include <stddef.h>

#define PGL_GLUT_SCRIPT_MAX_EVENTS 65536
#define PGL_GLUT_SCRIPT_MAX_BYTES (1u << 20)
#define PGL_GLUT_MENU_DEPTH 8
#define PGL_GLUT_SCRIPT_MAX_SIDE 16384 /* a reshape's width or height */

enum pgl_glut_event_kind {
    PGL_GLUT_EV_KEY = 1,
    PGL_GLUT_EV_KEY_UP,
    PGL_GLUT_EV_SPECIAL,
    PGL_GLUT_EV_SPECIAL_UP,
    PGL_GLUT_EV_MOUSE,
    PGL_GLUT_EV_MOTION,
    PGL_GLUT_EV_WHEEL,
    PGL_GLUT_EV_RESHAPE,
    PGL_GLUT_EV_MENU,
    PGL_GLUT_EV_ENTRY,
    PGL_GLUT_EV_CLOSE,
};

typedef struct pgl_glut_event {
    unsigned long frame;
    int kind;
    int code;       /* key character, special key, button; wheel direction; entry state */
    int state;      /* GLUT_DOWN / GLUT_UP */
    int x, y;       /* position; reshape: width, height */
    int mods;       /* GLUT_ACTIVE_* */
    int path[PGL_GLUT_MENU_DEPTH]; /* menu items from 1 */
    int depth;
    size_t order;   /* place in the script, which orders events of one frame */
} pgl_glut_event;

typedef struct pgl_glut_script {
    pgl_glut_event *events;
    size_t count;
} pgl_glut_script;

/* Parses text (len bytes, not necessarily terminated) into script, sorted by frame.
 * Returns 0, or -1 with why (a line number and the reason) filled in and script empty. */
int pgl_glut_script_parse(const char *text, size_t len, pgl_glut_script *script,
                          char *why, size_t why_size);
void pgl_glut_script_free(pgl_glut_script *script);

#endif
