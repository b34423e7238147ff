/* glutInit and the initial window settings, options, and the queries glutGet,
 * glutDeviceGet, glutLayerGet and glutGetModifiers.
 *
 * glutInit takes freeglut's X options out of argv (-geometry sets the initial size and
 * position; -display, -direct, -indirect, -iconic, -gldebug and -sync have nothing to
 * act on offscreen) and leaves the rest in order. The answers describe PGL's offscreen
 * windows: 8 bits a colour channel, 24 depth bits, 8 stencil bits, 16 accumulation bits
 * a channel when the display mode asks for them, no overlays, a keyboard and a
 * three-button mouse (the viewer's), and a screen of PGL_GLUT_SCREEN_W x _H. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "glut/glut_internal.h"
#include "pgl_visibility.h"

/* X geometry: [=][W{xX}H][{+-}X{+-}Y]. Returns 0 when the whole string parsed. */
static int parse_geometry(const char *g, int *w, int *h, int *x, int *y)
{
    char *end;
    if (*g == '=')
        g++;
    if (*g >= '0' && *g <= '9') {
        long a = strtol(g, &end, 10);
        if (*end != 'x' && *end != 'X')
            return -1;
        long b = strtol(end + 1, &end, 10);
        if (a < 1 || b < 1 || a > PGL_GLUT_MAX_SIZE || b > PGL_GLUT_MAX_SIZE)
            return -1;
        *w = (int)a;
        *h = (int)b;
        g = end;
    }
    if (*g == '+' || *g == '-') {
        long a = strtol(g, &end, 10);
        if (*end != '+' && *end != '-')
            return -1;
        long b = strtol(end, &end, 10);
        if (a < -PGL_GLUT_MAX_SIZE || a > PGL_GLUT_MAX_SIZE || b < -PGL_GLUT_MAX_SIZE ||
            b > PGL_GLUT_MAX_SIZE)
            return -1;
        *x = (int)a;
        *y = (int)b;
        g = end;
    }
    return *g ? -1 : 0;
}

PGL_API void glutInit(int *pargc, char **argv)
{
    pgl_glut_state *G = pgl_glut();
    if (G->initialised)
        pgl_glut_fatal("illegal glutInit() reinitialization attempt");
    if (!pargc || *pargc < 0 || (*pargc > 0 && !argv))
        pgl_glut_fatal("glutInit: no argument list");
    G->initialised = 1;
    int argc = *pargc, kept = argc > 0 ? 1 : 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!a)
            break;
        if (strcmp(a, "-display") == 0 || strcmp(a, "-geometry") == 0) {
            if (i + 1 >= argc)
                pgl_glut_fatal("%s needs an argument", a);
            if (a[1] == 'g' && parse_geometry(argv[i + 1], &G->init_w, &G->init_h,
                                              &G->init_x, &G->init_y) != 0)
                pgl_glut_warn("-geometry %s does not parse; ignored", argv[i + 1]);
            i++;
        } else if (strcmp(a, "-direct") == 0 || strcmp(a, "-indirect") == 0 ||
                   strcmp(a, "-iconic") == 0 || strcmp(a, "-gldebug") == 0 ||
                   strcmp(a, "-sync") == 0) {
            /* accepted, nothing to do offscreen */
        } else {
            argv[kept++] = argv[i];
        }
    }
    if (kept < argc)
        argv[kept] = NULL;
    *pargc = kept;
}

PGL_API void glutInitWindowPosition(int x, int y)
{
    pgl_glut_state *G = pgl_glut();
    G->init_x = x;
    G->init_y = y;
}

PGL_API void glutInitWindowSize(int width, int height)
{
    pgl_glut_state *G = pgl_glut();
    if (width > 0 && height > 0) {
        G->init_w = width;
        G->init_h = height;
    } else {
        /* freeglut keeps its defaults (300 x 300) for a size that is not one */
        G->init_w = G->init_h = 300;
    }
}

PGL_API void glutInitDisplayMode(unsigned int displayMode)
{
    pgl_glut()->init_mode = displayMode;
}

/* The words of a display string that name buffers; comparisons (depth>=16) and words
 * PGL has no use for are accepted and change nothing. */
PGL_API void glutInitDisplayString(const char *displayMode)
{
    static const struct { const char *word; unsigned bit; } words[] = {
        {"rgba", GLUT_RGBA}, {"rgb", GLUT_RGB}, {"alpha", GLUT_ALPHA},
        {"double", GLUT_DOUBLE}, {"single", GLUT_SINGLE}, {"depth", GLUT_DEPTH},
        {"stencil", GLUT_STENCIL}, {"acc", GLUT_ACCUM}, {"acca", GLUT_ACCUM | GLUT_ALPHA},
        {"index", GLUT_INDEX}, {"stereo", GLUT_STEREO}, {"samples", GLUT_MULTISAMPLE},
    };
    unsigned mode = 0;
    const char *p = displayMode ? displayMode : "";
    while (*p) {
        while (*p == ' ' || *p == '\t')
            p++;
        size_t n = 0;
        while (p[n] && p[n] != ' ' && p[n] != '\t' && p[n] != '=' && p[n] != '<' &&
               p[n] != '>' && p[n] != '!' && p[n] != '~')
            n++;
        for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
            if (strlen(words[i].word) == n && strncmp(words[i].word, p, n) == 0)
                mode |= words[i].bit;
        while (*p && *p != ' ' && *p != '\t')
            p++;
    }
    pgl_glut()->init_mode = mode;
}

PGL_API void glutSetOption(GLenum option_flag, int value)
{
    pgl_glut_state *G = pgl_glut();
    switch (option_flag) {
    case GLUT_INIT_WINDOW_X: G->init_x = value; break;
    case GLUT_INIT_WINDOW_Y: G->init_y = value; break;
    case GLUT_INIT_WINDOW_WIDTH: if (value > 0) G->init_w = value; break;
    case GLUT_INIT_WINDOW_HEIGHT: if (value > 0) G->init_h = value; break;
    case GLUT_INIT_DISPLAY_MODE: G->init_mode = (unsigned)value; break;
    case GLUT_ACTION_ON_WINDOW_CLOSE:
        if (value >= GLUT_ACTION_EXIT && value <= GLUT_ACTION_CONTINUE_EXECUTION)
            G->action_on_close = value;
        break;
    case GLUT_RENDERING_CONTEXT: case GLUT_DIRECT_RENDERING:
    case GLUT_SKIP_STALE_MOTION_EVENTS: case GLUT_GEOMETRY_VISUALIZE_NORMALS:
    case GLUT_STROKE_FONT_DRAW_JOIN_DOTS: case GLUT_ALLOW_NEGATIVE_WINDOW_POSITION:
        break; /* one kind of context, no stale motion to skip */
    default:
        pgl_glut_warn("glutSetOption: option 0x%x unknown", (unsigned)option_flag);
    }
}

static int child_count(int id)
{
    pgl_glut_state *G = pgl_glut();
    int n = 0;
    for (int i = 0; i < G->nwindows; i++)
        n += G->windows[i].id && G->windows[i].parent == id;
    return n;
}

static int window_query(const pgl_glut_window *w, GLenum query)
{
    const unsigned m = w->mode;
    switch (query) {
    case GLUT_WINDOW_X: return w->x;
    case GLUT_WINDOW_Y: return w->y;
    case GLUT_WINDOW_WIDTH: return w->width;
    case GLUT_WINDOW_HEIGHT: return w->height;
    case GLUT_WINDOW_BUFFER_SIZE: return (m & GLUT_ALPHA) ? 32 : 24;
    case GLUT_WINDOW_STENCIL_SIZE: return (m & GLUT_STENCIL) ? 8 : 0;
    case GLUT_WINDOW_DEPTH_SIZE: return (m & GLUT_DEPTH) ? 24 : 0;
    case GLUT_WINDOW_RED_SIZE: case GLUT_WINDOW_GREEN_SIZE: case GLUT_WINDOW_BLUE_SIZE:
        return 8;
    case GLUT_WINDOW_ALPHA_SIZE: return (m & GLUT_ALPHA) ? 8 : 0;
    case GLUT_WINDOW_ACCUM_RED_SIZE: case GLUT_WINDOW_ACCUM_GREEN_SIZE:
    case GLUT_WINDOW_ACCUM_BLUE_SIZE:
        return (m & GLUT_ACCUM) ? 16 : 0;
    case GLUT_WINDOW_ACCUM_ALPHA_SIZE: return (m & GLUT_ACCUM) && (m & GLUT_ALPHA) ? 16 : 0;
    case GLUT_WINDOW_DOUBLEBUFFER: return (m & GLUT_DOUBLE) ? 1 : 0;
    case GLUT_WINDOW_RGBA: return 1;
    case GLUT_WINDOW_PARENT: return w->parent;
    case GLUT_WINDOW_NUM_CHILDREN: return child_count(w->id);
    case GLUT_WINDOW_CURSOR: return w->cursor;
    case GLUT_FULL_SCREEN: return w->fullscreen;
    default:
        return 0;
    }
}

PGL_API int glutGet(GLenum query)
{
    pgl_glut_state *G = pgl_glut();
    switch (query) {
    case GLUT_WINDOW_X: case GLUT_WINDOW_Y: case GLUT_WINDOW_WIDTH: case GLUT_WINDOW_HEIGHT:
    case GLUT_WINDOW_BUFFER_SIZE: case GLUT_WINDOW_STENCIL_SIZE: case GLUT_WINDOW_DEPTH_SIZE:
    case GLUT_WINDOW_RED_SIZE: case GLUT_WINDOW_GREEN_SIZE: case GLUT_WINDOW_BLUE_SIZE:
    case GLUT_WINDOW_ALPHA_SIZE: case GLUT_WINDOW_ACCUM_RED_SIZE:
    case GLUT_WINDOW_ACCUM_GREEN_SIZE: case GLUT_WINDOW_ACCUM_BLUE_SIZE:
    case GLUT_WINDOW_ACCUM_ALPHA_SIZE: case GLUT_WINDOW_DOUBLEBUFFER: case GLUT_WINDOW_RGBA:
    case GLUT_WINDOW_PARENT: case GLUT_WINDOW_NUM_CHILDREN: case GLUT_WINDOW_CURSOR:
    case GLUT_FULL_SCREEN: {
        /* Like freeglut, no current window answers 0 (the size queries too). */
        pgl_glut_window *w = pgl_glut_window_get(G->current);
        return w ? window_query(w, query) : 0;
    }
    case GLUT_WINDOW_COLORMAP_SIZE: case GLUT_WINDOW_NUM_SAMPLES: case GLUT_WINDOW_STEREO:
    case GLUT_WINDOW_FORMAT_ID: case GLUT_WINDOW_SRGB: case GLUT_WINDOW_BORDER_WIDTH:
    case GLUT_WINDOW_HEADER_HEIGHT:
        return 0;
    case GLUT_INIT_STATE: return G->initialised;
    case GLUT_SCREEN_WIDTH: return PGL_GLUT_SCREEN_W;
    case GLUT_SCREEN_HEIGHT: return PGL_GLUT_SCREEN_H;
    /* At 96 pixels an inch. */
    case GLUT_SCREEN_WIDTH_MM: return PGL_GLUT_SCREEN_W * 254 / 960;
    case GLUT_SCREEN_HEIGHT_MM: return PGL_GLUT_SCREEN_H * 254 / 960;
    case GLUT_MENU_NUM_ITEMS: {
        int id = G->current_menu;
        if (id < 1 || id > G->nmenus || !G->menus[id - 1].id)
            return 0;
        return G->menus[id - 1].count;
    }
    case GLUT_DISPLAY_MODE_POSSIBLE:
        return (G->init_mode & (GLUT_INDEX | GLUT_STEREO | GLUT_LUMINANCE)) == 0;
    case GLUT_INIT_WINDOW_X: return G->init_x;
    case GLUT_INIT_WINDOW_Y: return G->init_y;
    case GLUT_INIT_WINDOW_WIDTH: return G->init_w;
    case GLUT_INIT_WINDOW_HEIGHT: return G->init_h;
    case GLUT_INIT_DISPLAY_MODE: return (int)G->init_mode;
    case GLUT_ACTION_ON_WINDOW_CLOSE: return G->action_on_close;
    case GLUT_VERSION: return 30400; /* the freeglut whose API this follows: 3.4.0 */
    case GLUT_RENDERING_CONTEXT: return GLUT_CREATE_NEW_CONTEXT;
    case GLUT_DIRECT_RENDERING: return 1;
    case GLUT_SKIP_STALE_MOTION_EVENTS: case GLUT_GEOMETRY_VISUALIZE_NORMALS:
    case GLUT_STROKE_FONT_DRAW_JOIN_DOTS: case GLUT_ALLOW_NEGATIVE_WINDOW_POSITION:
        return 0;
    /* The loop's agreed time: the same on every rank, constant through one turn. */
    case GLUT_ELAPSED_TIME: return (int)G->now_ms;
    default:
        pgl_glut_warn("glutGet: query 0x%x unknown", (unsigned)query);
        return -1;
    }
}

PGL_API int glutDeviceGet(GLenum query)
{
    pgl_glut_state *G = pgl_glut();
    switch (query) {
    case GLUT_HAS_KEYBOARD: case GLUT_HAS_MOUSE: return 1;
    case GLUT_NUM_MOUSE_BUTTONS: return 3;
    case GLUT_DEVICE_IGNORE_KEY_REPEAT: return G->ignore_repeat;
    case GLUT_DEVICE_KEY_REPEAT: return G->ignore_repeat ? GLUT_KEY_REPEAT_OFF
                                                         : GLUT_KEY_REPEAT_ON;
    case GLUT_HAS_SPACEBALL: case GLUT_HAS_DIAL_AND_BUTTON_BOX: case GLUT_HAS_TABLET:
    case GLUT_NUM_SPACEBALL_BUTTONS: case GLUT_NUM_BUTTON_BOX_BUTTONS: case GLUT_NUM_DIALS:
    case GLUT_NUM_TABLET_BUTTONS: case GLUT_HAS_JOYSTICK: case GLUT_OWNS_JOYSTICK:
    case GLUT_JOYSTICK_BUTTONS: case GLUT_JOYSTICK_AXES: case GLUT_JOYSTICK_POLL_RATE:
        return 0;
    default:
        pgl_glut_warn("glutDeviceGet: query 0x%x unknown", (unsigned)query);
        return -1;
    }
}

PGL_API int glutLayerGet(GLenum query)
{
    switch (query) {
    case GLUT_OVERLAY_POSSIBLE: case GLUT_HAS_OVERLAY: case GLUT_NORMAL_DAMAGED: return 0;
    case GLUT_LAYER_IN_USE: return GLUT_NORMAL;
    case GLUT_TRANSPARENT_INDEX: case GLUT_OVERLAY_DAMAGED: return -1;
    default:
        pgl_glut_warn("glutLayerGet: query 0x%x unknown", (unsigned)query);
        return -1;
    }
}

PGL_API int glutGetModifiers(void)
{
    return pgl_glut()->mods;
}

PGL_API void glutIgnoreKeyRepeat(int ignore)
{
    pgl_glut()->ignore_repeat = ignore != 0;
}

PGL_API void glutSetKeyRepeat(int repeatMode)
{
    if (repeatMode == GLUT_KEY_REPEAT_OFF)
        pgl_glut()->ignore_repeat = 1;
    else if (repeatMode == GLUT_KEY_REPEAT_ON || repeatMode == GLUT_KEY_REPEAT_DEFAULT)
        pgl_glut()->ignore_repeat = 0;
}

PGL_API int glutExtensionSupported(const char *extension)
{
    if (!extension || !*extension || strchr(extension, ' ') ||
        !pgl_glut_current("glutExtensionSupported"))
        return 0;
    const char *all = (const char *)glGetString(GL_EXTENSIONS);
    const size_t n = strlen(extension);
    for (const char *p = all; p && (p = strstr(p, extension)) != NULL; p += n)
        if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == 0))
            return 1;
    return 0;
}

PGL_API void glutReportErrors(void)
{
    GLenum error;
    while ((error = glGetError()) != GL_NO_ERROR)
        pgl_glut_warn("GL error: %s", (const char *)gluErrorString(error));
}
