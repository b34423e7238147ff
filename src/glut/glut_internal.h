/* GLUT's state: the windows, the menus, the main loop's clock and input. One per
 * process (GLUT has one event loop), private to src/glut/.
 *
 * Conventions: windows and menus are numbered from 1, as GLUT gives them out, and live
 * in growing arrays indexed by number - 1 (a destroyed one keeps its slot, id 0, so a
 * number is never reused while the program could still hold it). Window coordinates
 * are GLUT's: origin at the top left, y down. Everything the loop decides from (time,
 * input) is the same on every rank, so the ranks run the same callbacks in the same
 * order and their collective frame ends match. */
#ifndef PGL_GLUT_INTERNAL_H
#define PGL_GLUT_INTERNAL_H

#include <GL/glut.h>
#include <GL/osmesa.h>
#include <stddef.h>

#include "glut/script.h"

#define PGL_GLUT_MAX_SIZE 16384   /* a window side, clamped; the viewport's limit */
#define PGL_GLUT_SCREEN_W 1280    /* the "screen" glutFullScreen and glutGet report */
#define PGL_GLUT_SCREEN_H 1024
#define PGL_GLUT_FRAME_MS 20      /* the scripted clock's step per frame shown */

/* A callback slot: the plain GLUT callback, or freeglut 3.4's "Ucall" form that also
 * takes the program's user data (setting one form clears the other). */
#define PGL_GLUT_SLOT(name, ...) \
    void (*name)(__VA_ARGS__);    \
    void (*name##_u)(__VA_ARGS__, void *); \
    void *name##_data
#define PGL_GLUT_SLOT0(name)    \
    void (*name)(void);         \
    void (*name##_u)(void *);   \
    void *name##_data
#define PGL_GLUT_HAS(s, name) ((s)->name || (s)->name##_u)
#define PGL_GLUT_CALL(s, name, ...) \
    ((s)->name##_u ? (s)->name##_u(__VA_ARGS__, (s)->name##_data) : (s)->name(__VA_ARGS__))
#define PGL_GLUT_CALL0(s, name) ((s)->name##_u ? (s)->name##_u((s)->name##_data) : (s)->name())

typedef struct pgl_glut_callbacks {
    PGL_GLUT_SLOT0(display);
    PGL_GLUT_SLOT(reshape, int, int);
    PGL_GLUT_SLOT(keyboard, unsigned char, int, int);
    PGL_GLUT_SLOT(keyboard_up, unsigned char, int, int);
    PGL_GLUT_SLOT(special, int, int, int);
    PGL_GLUT_SLOT(special_up, int, int, int);
    PGL_GLUT_SLOT(mouse, int, int, int, int);
    PGL_GLUT_SLOT(motion, int, int);
    PGL_GLUT_SLOT(passive, int, int);
    PGL_GLUT_SLOT(entry, int);
    PGL_GLUT_SLOT(visibility, int);
    PGL_GLUT_SLOT(window_status, int);
    PGL_GLUT_SLOT(wheel, int, int, int, int);
    PGL_GLUT_SLOT(position, int, int);
    PGL_GLUT_SLOT0(close);
} pgl_glut_callbacks;

typedef struct pgl_glut_window {
    int id;                     /* 0: destroyed */
    int parent;                 /* 0 for a top-level window */
    int x, y, width, height;
    unsigned mode;              /* GLUT_DOUBLE, GLUT_DEPTH, ... as created */
    char title[256];
    OSMesaContext context;
    unsigned char *buffer;      /* width * height RGBA, the context's colour buffer */
    int shown;                  /* the first reshape and visibility have been sent */
    int need_reshape;           /* resized since: the reshape callback is due */
    int redisplay;
    int hidden;
    int fullscreen;
    int saved_x, saved_y, saved_w, saved_h; /* before glutFullScreen */
    int cursor;
    int menu[3];                /* menu attached to each button, 0 none */
    void *data;
    pgl_glut_callbacks cb;
} pgl_glut_window;

typedef struct pgl_glut_item {
    char *label;
    int value;                  /* the value, or the submenu's number */
    int is_submenu;
} pgl_glut_item;

typedef struct pgl_glut_menu {
    int id;                     /* 0: destroyed */
    PGL_GLUT_SLOT(callback, int);
    PGL_GLUT_SLOT0(destroy);
    pgl_glut_item *items;
    int count, cap;
    void *data;
} pgl_glut_menu;

typedef struct pgl_glut_timer {
    double due_ms;
    unsigned long order;        /* registration order, for equal due times */
    PGL_GLUT_SLOT(callback, int);
    int value;
} pgl_glut_timer;

typedef struct pgl_glut_state {
    int initialised;
    unsigned init_mode;
    int init_x, init_y, init_w, init_h;
    int action_on_close;        /* GLUT_ACTION_* */
    int ignore_repeat;
    pgl_glut_window *windows;
    int nwindows, cap_windows;
    int current;                /* current window number, 0 none */
    int bound;                  /* window whose context OSMesa has current */
    pgl_glut_menu *menus;
    int nmenus, cap_menus;
    int current_menu;
    PGL_GLUT_SLOT0(idle);
    void (*menu_state)(int);
    PGL_GLUT_SLOT(menu_status, int, int, int);
    pgl_glut_timer *timers;
    int ntimers, cap_timers;
    unsigned long timer_order;
    /* The loop. */
    int in_loop, leave;
    double now_ms;              /* this turn's time, agreed by every rank */
    double start_s;             /* rank 0's clock at the first turn */
    int clock_started;
    int scripted;               /* PGL_GLUT_FRAMES or PGL_GLUT_EVENTS: the frame clock */
    unsigned long frames_shown, frame_limit; /* limit 0: none */
    pgl_glut_script script;
    int script_loaded;
    size_t script_next;
    int input_window;           /* where input goes: the window last displayed */
    int mods;                   /* GLUT_ACTIVE_* of the event being delivered */
    int mouse_x, mouse_y;
    unsigned buttons_down;      /* bit per GLUT button */
} pgl_glut_state;

pgl_glut_state *pgl_glut(void);

/* The window by number, or NULL when there is none of that number. */
pgl_glut_window *pgl_glut_window_get(int id);
/* The current window, or NULL (with a message on stderr naming the caller, as freeglut
 * warns). */
pgl_glut_window *pgl_glut_current(const char *caller);
/* Binds window w's context and makes it current (a no-op when it already is). */
void pgl_glut_bind(pgl_glut_window *w);
/* Resizes w's buffer and context; the reshape callback follows at the next turn. */
void pgl_glut_resize(pgl_glut_window *w, int width, int height);
/* Destroys w, its children first, each after its close callback. */
void pgl_glut_destroy(pgl_glut_window *w);

/* Prints a GLUT warning once per process on rank 0 ("freeglut (pgl): ..."). */
void pgl_glut_warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* A fatal GLUT error: the message on rank 0, then exit(1) on every rank (the ranks
 * meet it together: every input to it is agreed). */
void pgl_glut_fatal(const char *fmt, ...) __attribute__((format(printf, 1, 2), noreturn));

/* Delivers one input event to the input window's callbacks (glut/input.c). */
void pgl_glut_deliver(const pgl_glut_event *ev);
/* The events pgl-view sent, as the frame ends delivered them (glut/input.c). */
void pgl_glut_deliver_viewer_events(void);
/* Runs the menu choice an event names (glut/menu.c). */
void pgl_glut_menu_choose(pgl_glut_window *w, const pgl_glut_event *ev);
void pgl_glut_menus_free(void);

#endif
