/* Input to callbacks: scripted events (glut/script.h) and the events pgl-view sends
 * (pglPollEvent), both delivered to the input window, the window last displayed.
 *
 * pgl-view reports GLFW key codes, buttons numbered left 0, right 1, middle 2, and
 * positions in image pixels from the bottom left; GLUT wants characters (shifted as a
 * US keyboard shifts them), special-key codes, GLUT buttons and positions from the top
 * left, so they are translated here; a resize of the viewer's window reshapes the
 * input window. A button with a menu attached belongs to the menu
 * (as in GLUT, the mouse callback does not see it), and a viewer cannot choose from a
 * menu it does not show: such presses are dropped. Every rank receives the same
 * events at the same frame end (stream/server.c), so every rank runs the same
 * callbacks. */
#include <GL/pgl.h>
#include <string.h>

#include "glut/glut_internal.h"

static pgl_glut_window *input_window(void)
{
    pgl_glut_state *G = pgl_glut();
    pgl_glut_window *w = pgl_glut_window_get(G->input_window);
    if (w)
        return w;
    for (int i = 0; i < G->nwindows; i++)
        if (G->windows[i].id) {
            G->input_window = G->windows[i].id;
            return &G->windows[i];
        }
    return NULL;
}

static void deliver_to(pgl_glut_window *w, const pgl_glut_event *ev)
{
    pgl_glut_state *G = pgl_glut();
    const pgl_glut_callbacks *cb = &w->cb;
    pgl_glut_bind(w);
    G->mods = ev->mods;
    switch (ev->kind) {
    case PGL_GLUT_EV_KEY:
        if (PGL_GLUT_HAS(cb, keyboard))
            PGL_GLUT_CALL(cb, keyboard, (unsigned char)ev->code, G->mouse_x, G->mouse_y);
        break;
    case PGL_GLUT_EV_KEY_UP:
        if (PGL_GLUT_HAS(cb, keyboard_up))
            PGL_GLUT_CALL(cb, keyboard_up, (unsigned char)ev->code, G->mouse_x, G->mouse_y);
        break;
    case PGL_GLUT_EV_SPECIAL:
        if (PGL_GLUT_HAS(cb, special))
            PGL_GLUT_CALL(cb, special, ev->code, G->mouse_x, G->mouse_y);
        break;
    case PGL_GLUT_EV_SPECIAL_UP:
        if (PGL_GLUT_HAS(cb, special_up))
            PGL_GLUT_CALL(cb, special_up, ev->code, G->mouse_x, G->mouse_y);
        break;
    case PGL_GLUT_EV_MOUSE:
        G->mouse_x = ev->x;
        G->mouse_y = ev->y;
        if (ev->code < 32) {
            if (ev->state == GLUT_DOWN)
                G->buttons_down |= 1u << ev->code;
            else
                G->buttons_down &= ~(1u << ev->code);
        }
        if (PGL_GLUT_HAS(cb, mouse))
            PGL_GLUT_CALL(cb, mouse, ev->code, ev->state, ev->x, ev->y);
        break;
    case PGL_GLUT_EV_MOTION:
        G->mouse_x = ev->x;
        G->mouse_y = ev->y;
        if (G->buttons_down && PGL_GLUT_HAS(cb, motion))
            PGL_GLUT_CALL(cb, motion, ev->x, ev->y);
        else if (!G->buttons_down && PGL_GLUT_HAS(cb, passive))
            PGL_GLUT_CALL(cb, passive, ev->x, ev->y);
        break;
    case PGL_GLUT_EV_WHEEL:
        G->mouse_x = ev->x;
        G->mouse_y = ev->y;
        if (PGL_GLUT_HAS(cb, wheel)) {
            PGL_GLUT_CALL(cb, wheel, 0, ev->code, ev->x, ev->y);
        } else if (PGL_GLUT_HAS(cb, mouse)) {
            /* freeglut's fallback: the wheel as buttons 3 (away) and 4 (towards). */
            const int button = ev->code > 0 ? 3 : 4;
            PGL_GLUT_CALL(cb, mouse, button, GLUT_DOWN, ev->x, ev->y);
            PGL_GLUT_CALL(cb, mouse, button, GLUT_UP, ev->x, ev->y);
        }
        break;
    case PGL_GLUT_EV_RESHAPE:
        w->fullscreen = 0;
        pgl_glut_resize(w, ev->x, ev->y);
        break;
    case PGL_GLUT_EV_MENU: {
        pgl_glut_event at = *ev;
        at.x = G->mouse_x;
        at.y = G->mouse_y;
        pgl_glut_menu_choose(w, &at);
        break;
    }
    case PGL_GLUT_EV_ENTRY:
        if (PGL_GLUT_HAS(cb, entry))
            PGL_GLUT_CALL(cb, entry, ev->code);
        break;
    case PGL_GLUT_EV_CLOSE:
        pgl_glut_destroy(w);
        break;
    default:
        break;
    }
    G->mods = 0;
}

void pgl_glut_deliver(const pgl_glut_event *ev)
{
    pgl_glut_window *w = input_window();
    if (!w)
        return;
    /* A press on a button that has a menu attached opens the menu in GLUT; the mouse
     * callback never sees it. */
    if (ev->kind == PGL_GLUT_EV_MOUSE && ev->code >= 0 && ev->code <= 2 &&
        w->menu[ev->code])
        return;
    deliver_to(w, ev);
}

/* A printable GLFW key (its upper-case ASCII code) as a US keyboard types it. */
static int typed_character(int key, int shift)
{
    static const char plain[] = "`1234567890-=[]\\;',./";
    static const char shifted[] = "~!@#$%^&*()_+{}|:\"<>?";
    if (key >= 'A' && key <= 'Z')
        return shift ? key : key - 'A' + 'a';
    if (!shift)
        return key;
    const char *p = key ? strchr(plain, key) : NULL;
    return p ? shifted[p - plain] : key;
}

/* GLFW's codes for the keys GLUT reports (glfw3.h's GLFW_KEY_* values). */
static int translate_key(int key, int shift, int *special)
{
    *special = 0;
    if (key >= 32 && key <= 126)
        return typed_character(key, shift);
    switch (key) {
    case 256: return 27;   /* escape */
    case 257: return 13;   /* enter */
    case 258: return 9;    /* tab */
    case 259: return 8;    /* backspace */
    case 261: return 127;  /* delete */
    case 335: return 13;   /* keypad enter */
    }
    *special = 1;
    if (key >= 290 && key <= 301)
        return GLUT_KEY_F1 + (key - 290);
    switch (key) {
    case 260: return GLUT_KEY_INSERT;
    case 262: return GLUT_KEY_RIGHT;
    case 263: return GLUT_KEY_LEFT;
    case 264: return GLUT_KEY_DOWN;
    case 265: return GLUT_KEY_UP;
    case 266: return GLUT_KEY_PAGE_UP;
    case 267: return GLUT_KEY_PAGE_DOWN;
    case 268: return GLUT_KEY_HOME;
    case 269: return GLUT_KEY_END;
    case 282: return GLUT_KEY_NUM_LOCK;
    case 340: return GLUT_KEY_SHIFT_L;
    case 341: return GLUT_KEY_CTRL_L;
    case 342: return GLUT_KEY_ALT_L;
    case 343: return GLUT_KEY_SUPER_L;
    case 344: return GLUT_KEY_SHIFT_R;
    case 345: return GLUT_KEY_CTRL_R;
    case 346: return GLUT_KEY_ALT_R;
    case 347: return GLUT_KEY_SUPER_R;
    }
    return -1;
}

static int glut_mods(int pgl_mods)
{
    return ((pgl_mods & PGL_MOD_SHIFT) ? GLUT_ACTIVE_SHIFT : 0) |
           ((pgl_mods & PGL_MOD_CONTROL) ? GLUT_ACTIVE_CTRL : 0) |
           ((pgl_mods & PGL_MOD_ALT) ? GLUT_ACTIVE_ALT : 0);
}

/* Image pixels from the bottom left to window coordinates from the top left. The
 * viewer measures y up from the image's bottom edge (a cursor on the top row of
 * pixels is at height - 0 .. height - 1), so the row from the top is height - y,
 * rounded down; both are clamped to the window. */
static void window_xy(const pgl_glut_window *w, float x, float y, int *wx, int *wy)
{
    const float h = (float)w->height;
    float fx = x < 0.0f ? 0.0f : x > (float)PGL_GLUT_MAX_SIZE ? (float)PGL_GLUT_MAX_SIZE : x;
    float fy = y < 0.0f ? 0.0f : y > h ? h : y;
    if (fx != fx)
        fx = 0.0f; /* NaN */
    if (fy != fy)
        fy = 0.0f;
    int row = (int)(h - fy);
    *wx = (int)fx;
    *wy = row < 0 ? 0 : row >= w->height ? w->height - 1 : row;
}

void pgl_glut_deliver_viewer_events(void)
{
    pgl_glut_state *G = pgl_glut();
    PGLevent pe;
    while (pglPollEvent(&pe)) {
        pgl_glut_window *w = input_window();
        if (!w)
            continue;
        pgl_glut_event ev;
        memset(&ev, 0, sizeof ev);
        ev.mods = glut_mods(pe.mods);
        switch (pe.type) {
        case PGL_EVENT_KEY: {
            int special;
            const int code = translate_key(pe.key, (pe.mods & PGL_MOD_SHIFT) != 0, &special);
            if (code < 0 || (pe.action == 2 && G->ignore_repeat))
                continue;
            ev.code = code;
            if (pe.action == 0)
                ev.kind = special ? PGL_GLUT_EV_SPECIAL_UP : PGL_GLUT_EV_KEY_UP;
            else
                ev.kind = special ? PGL_GLUT_EV_SPECIAL : PGL_GLUT_EV_KEY;
            break;
        }
        case PGL_EVENT_BUTTON:
            ev.kind = PGL_GLUT_EV_MOUSE;
            ev.code = pe.key == 0 ? GLUT_LEFT_BUTTON : pe.key == 1 ? GLUT_RIGHT_BUTTON
                    : pe.key == 2 ? GLUT_MIDDLE_BUTTON : -1;
            if (ev.code < 0)
                continue;
            ev.state = pe.action ? GLUT_DOWN : GLUT_UP;
            window_xy(w, pe.x, pe.y, &ev.x, &ev.y);
            break;
        case PGL_EVENT_MOTION:
            ev.kind = PGL_GLUT_EV_MOTION;
            window_xy(w, pe.x, pe.y, &ev.x, &ev.y);
            break;
        case PGL_EVENT_RESIZE: /* checked on the wire: whole pixels, 1 to 16384 */
            ev.kind = PGL_GLUT_EV_RESHAPE;
            ev.x = (int)pe.x;
            ev.y = (int)pe.y;
            break;
        case PGL_EVENT_SCROLL:
            if (pe.y == 0.0f || pe.y != pe.y)
                continue;
            ev.kind = PGL_GLUT_EV_WHEEL;
            ev.code = pe.y > 0.0f ? 1 : -1;
            ev.x = G->mouse_x;
            ev.y = G->mouse_y;
            break;
        default:
            continue;
        }
        pgl_glut_deliver(&ev);
    }
}
