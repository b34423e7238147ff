/* The PGL_GLUT_EVENTS parser (grammar in glut/script.h).
 *
 * The text is untrusted (an environment variable or a file): every number is range
 * checked, the number of events and the length are bounded, and a malformed event
 * stops the parse with its line and the reason. Work: one pass over the text, then a
 * stable sort by frame (qsort on frame and then the script's order). */
#include "glut/script.h"

#include <GL/glut.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define MAX_TOKENS 16
#define MAX_TOKEN 32
#define MAX_COORD 1000000

typedef struct named { const char *name; int value; } named;

static const named special_names[] = {
    {"f1", GLUT_KEY_F1}, {"f2", GLUT_KEY_F2}, {"f3", GLUT_KEY_F3}, {"f4", GLUT_KEY_F4},
    {"f5", GLUT_KEY_F5}, {"f6", GLUT_KEY_F6}, {"f7", GLUT_KEY_F7}, {"f8", GLUT_KEY_F8},
    {"f9", GLUT_KEY_F9}, {"f10", GLUT_KEY_F10}, {"f11", GLUT_KEY_F11},
    {"f12", GLUT_KEY_F12}, {"left", GLUT_KEY_LEFT}, {"up", GLUT_KEY_UP},
    {"right", GLUT_KEY_RIGHT}, {"down", GLUT_KEY_DOWN}, {"page_up", GLUT_KEY_PAGE_UP},
    {"page_down", GLUT_KEY_PAGE_DOWN}, {"home", GLUT_KEY_HOME}, {"end", GLUT_KEY_END},
    {"insert", GLUT_KEY_INSERT}, {NULL, 0}};

static const named key_names[] = {
    {"esc", 27}, {"escape", 27}, {"space", ' '}, {"enter", 13}, {"return", 13},
    {"tab", 9}, {"backspace", 8}, {"delete", 127}, {NULL, 0}};

static const named button_names[] = {
    {"left", GLUT_LEFT_BUTTON}, {"middle", GLUT_MIDDLE_BUTTON},
    {"right", GLUT_RIGHT_BUTTON}, {NULL, 0}};

static int lookup(const named *table, const char *word, int *value)
{
    for (; table->name; table++)
        if (strcasecmp(table->name, word) == 0) {
            *value = table->value;
            return 0;
        }
    return -1;
}

/* A whole-token decimal integer in [lo, hi]. */
static int integer(const char *word, long lo, long hi, long *value)
{
    char *end;
    errno = 0;
    long v = strtol(word, &end, 10);
    if (end == word || *end || errno || v < lo || v > hi)
        return -1;
    *value = v;
    return 0;
}

static int code_or_name(const named *table, const char *word, int hi, int *value)
{
    long v;
    if (lookup(table, word, value) == 0)
        return 0;
    if (integer(word, 0, hi, &v) != 0)
        return -1;
    *value = (int)v;
    return 0;
}

/* Modifier words from tokens[first] on. */
static int modifiers(char tokens[][MAX_TOKEN], int first, int n, int *mods)
{
    for (int i = first; i < n; i++) {
        if (strcasecmp(tokens[i], "shift") == 0)
            *mods |= GLUT_ACTIVE_SHIFT;
        else if (strcasecmp(tokens[i], "ctrl") == 0)
            *mods |= GLUT_ACTIVE_CTRL;
        else if (strcasecmp(tokens[i], "alt") == 0)
            *mods |= GLUT_ACTIVE_ALT;
        else
            return -1;
    }
    return 0;
}

static int key_code(const char *word, int *code)
{
    if (strlen(word) == 1) {
        *code = (unsigned char)word[0];
        return 0;
    }
    return code_or_name(key_names, word, 255, code);
}

static int coords(char tokens[][MAX_TOKEN], int at, int *x, int *y)
{
    long a, b;
    if (integer(tokens[at], -MAX_COORD, MAX_COORD, &a) != 0 ||
        integer(tokens[at + 1], -MAX_COORD, MAX_COORD, &b) != 0)
        return -1;
    *x = (int)a;
    *y = (int)b;
    return 0;
}

/* One event from its tokens; NULL on success, else the reason. */
static const char *event_from(char tokens[][MAX_TOKEN], int n, pgl_glut_event *ev)
{
    long frame;
    memset(ev, 0, sizeof *ev);
    if (n < 2)
        return "an event is FRAME KIND ...";
    if (integer(tokens[0], 0, LONG_MAX, &frame) != 0)
        return "the frame is not a non-negative integer";
    ev->frame = (unsigned long)frame;
    const char *kind = tokens[1];
    if (strcasecmp(kind, "key") == 0 || strcasecmp(kind, "keyup") == 0) {
        ev->kind = strcasecmp(kind, "key") == 0 ? PGL_GLUT_EV_KEY : PGL_GLUT_EV_KEY_UP;
        if (n < 3 || key_code(tokens[2], &ev->code) != 0)
            return "key takes one character, a code 0..255 or a key name";
        if (ev->code >= 'A' && ev->code <= 'Z')
            ev->mods |= GLUT_ACTIVE_SHIFT;
        if (modifiers(tokens, 3, n, &ev->mods) != 0)
            return "modifiers are shift, ctrl, alt";
    } else if (strcasecmp(kind, "special") == 0 || strcasecmp(kind, "specialup") == 0) {
        ev->kind = strcasecmp(kind, "special") == 0 ? PGL_GLUT_EV_SPECIAL
                                                    : PGL_GLUT_EV_SPECIAL_UP;
        if (n < 3 || code_or_name(special_names, tokens[2], 0xFFFF, &ev->code) != 0)
            return "special takes a key name (f1..f12, left, up, ...) or a code";
        if (modifiers(tokens, 3, n, &ev->mods) != 0)
            return "modifiers are shift, ctrl, alt";
    } else if (strcasecmp(kind, "mouse") == 0) {
        ev->kind = PGL_GLUT_EV_MOUSE;
        if (n < 6 || code_or_name(button_names, tokens[2], 7, &ev->code) != 0)
            return "mouse takes BUTTON down|up X Y";
        if (strcasecmp(tokens[3], "down") == 0)
            ev->state = GLUT_DOWN;
        else if (strcasecmp(tokens[3], "up") == 0)
            ev->state = GLUT_UP;
        else
            return "a mouse button goes down or up";
        if (coords(tokens, 4, &ev->x, &ev->y) != 0)
            return "X and Y are integers";
        if (modifiers(tokens, 6, n, &ev->mods) != 0)
            return "modifiers are shift, ctrl, alt";
    } else if (strcasecmp(kind, "motion") == 0) {
        ev->kind = PGL_GLUT_EV_MOTION;
        if (n != 4 || coords(tokens, 2, &ev->x, &ev->y) != 0)
            return "motion takes X Y";
    } else if (strcasecmp(kind, "wheel") == 0) {
        long dir;
        ev->kind = PGL_GLUT_EV_WHEEL;
        if (n != 5 || integer(tokens[2], -1, 1, &dir) != 0 || dir == 0 ||
            coords(tokens, 3, &ev->x, &ev->y) != 0)
            return "wheel takes +1 or -1, then X Y";
        ev->code = (int)dir;
    } else if (strcasecmp(kind, "reshape") == 0) {
        ev->kind = PGL_GLUT_EV_RESHAPE;
        if (n != 4 || coords(tokens, 2, &ev->x, &ev->y) != 0 || ev->x < 1 || ev->y < 1 ||
            ev->x > PGL_GLUT_SCRIPT_MAX_SIDE || ev->y > PGL_GLUT_SCRIPT_MAX_SIDE)
            return "reshape takes a width and a height, each 1 to 16384";
    } else if (strcasecmp(kind, "menu") == 0) {
        ev->kind = PGL_GLUT_EV_MENU;
        if (n < 4 || code_or_name(button_names, tokens[2], 2, &ev->code) != 0)
            return "menu takes BUTTON (left, middle, right) and item numbers";
        if (n - 3 > PGL_GLUT_MENU_DEPTH)
            return "menu items go at most 8 menus deep";
        for (int i = 3; i < n; i++) {
            long item;
            if (integer(tokens[i], 1, INT_MAX, &item) != 0)
                return "menu items are numbered from 1";
            ev->path[ev->depth++] = (int)item;
        }
    } else if (strcasecmp(kind, "entry") == 0) {
        ev->kind = PGL_GLUT_EV_ENTRY;
        if (n != 3)
            return "entry takes left or entered";
        if (strcasecmp(tokens[2], "left") == 0)
            ev->code = GLUT_LEFT;
        else if (strcasecmp(tokens[2], "entered") == 0)
            ev->code = GLUT_ENTERED;
        else
            return "entry takes left or entered";
    } else if (strcasecmp(kind, "close") == 0) {
        ev->kind = PGL_GLUT_EV_CLOSE;
        if (n != 2)
            return "close takes nothing";
    } else {
        return "unknown event kind";
    }
    return NULL;
}

static int by_frame(const void *a, const void *b)
{
    const pgl_glut_event *x = a, *y = b;
    if (x->frame != y->frame)
        return x->frame < y->frame ? -1 : 1;
    return x->order < y->order ? -1 : x->order > y->order;
}

void pgl_glut_script_free(pgl_glut_script *script)
{
    free(script->events);
    script->events = NULL;
    script->count = 0;
}

static int fail(pgl_glut_script *script, char *why, size_t why_size, unsigned line,
                const char *reason)
{
    pgl_glut_script_free(script);
    if (why_size)
        snprintf(why, why_size, "line %u: %s", line, reason);
    return -1;
}

int pgl_glut_script_parse(const char *text, size_t len, pgl_glut_script *script,
                          char *why, size_t why_size)
{
    script->events = NULL;
    script->count = 0;
    if (len > PGL_GLUT_SCRIPT_MAX_BYTES)
        return fail(script, why, why_size, 0, "longer than 1 MiB");
    size_t cap = 0;
    unsigned line = 1;
    size_t i = 0;
    while (i <= len) {
        /* One event: up to ';', a newline, a comment or the end. */
        char tokens[MAX_TOKENS][MAX_TOKEN];
        int n = 0;
        unsigned event_line = line;
        while (i < len && text[i] != ';' && text[i] != '\n' && text[i] != '#') {
            if (text[i] == ' ' || text[i] == '\t' || text[i] == '\r') {
                i++;
                continue;
            }
            size_t start = i;
            while (i < len && text[i] != ';' && text[i] != '\n' && text[i] != '#' &&
                   text[i] != ' ' && text[i] != '\t' && text[i] != '\r')
                i++;
            /* A single '#' or ';' cannot be a key here: write them as 35 and 59. */
            if (n == MAX_TOKENS)
                return fail(script, why, why_size, event_line, "too many words");
            if (i - start >= MAX_TOKEN)
                return fail(script, why, why_size, event_line, "a word is too long");
            memcpy(tokens[n], text + start, i - start);
            tokens[n][i - start] = 0;
            n++;
        }
        if (i < len && text[i] == '#')
            while (i < len && text[i] != '\n')
                i++;
        if (i < len && text[i] == '\n')
            line++;
        i++;
        if (n == 0)
            continue;
        pgl_glut_event ev;
        const char *reason = event_from(tokens, n, &ev);
        if (reason)
            return fail(script, why, why_size, event_line, reason);
        if (script->count == PGL_GLUT_SCRIPT_MAX_EVENTS)
            return fail(script, why, why_size, event_line, "more than 65536 events");
        if (script->count == cap) {
            size_t ncap = cap ? cap * 2 : 16;
            pgl_glut_event *grown = realloc(script->events, ncap * sizeof *grown);
            if (!grown)
                return fail(script, why, why_size, event_line, "out of memory");
            script->events = grown;
            cap = ncap;
        }
        ev.order = script->count;
        script->events[script->count++] = ev;
    }
    if (script->count > 1)
        qsort(script->events, script->count, sizeof *script->events, by_frame);
    return 0;
}
