/* The GLUT main loop, run by every rank in step.
 *
 * One turn (glutMainLoopEvent): agree on the time, show new windows (reshape,
 * visibility), deliver the input (pgl-view's events, which frame ends hand every rank
 * alike, then the scripted events due), fire the timers that are due, reshape the
 * windows that were resized, and run the display callback of every window with a
 * redisplay posted. glutMainLoop repeats
 * turns, calling the idle callback between them, or waiting when there is nothing to do.
 *
 * Time: GLUT_ELAPSED_TIME and timers read one clock. Normally it is rank 0's monotonic
 * clock, broadcast at every turn (one small broadcast a turn), so every rank sees the
 * same time and fires the same timers at the same turn. With PGL_GLUT_FRAMES or
 * PGL_GLUT_EVENTS set the clock is the frame clock instead: it advances
 * PGL_GLUT_FRAME_MS per frame shown and jumps to the next timer when the program waits,
 * so a scripted run is the same run every time.
 *
 * Waiting: viewer input arrives only at frame ends, so while a viewer may be attached
 * (PGL_LISTEN) a waiting loop ends an empty frame about every 10 ms (nothing is drawn
 * or written; the stream sends an unchanged frame, which codes to almost nothing).
 * A scripted run with nothing left that could happen (no timer, no event, no viewer)
 * leaves the loop instead of waiting for ever. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "comm/comm.h"
#include "context/process.h"
#include "glut/glut_internal.h"
#include "pgl_visibility.h"

static void sleep_ms(double ms)
{
    if (ms <= 0.0)
        return;
    struct timespec ts = {.tv_sec = (time_t)(ms / 1000.0),
                          .tv_nsec = (long)((ms - 1000.0 * (double)(time_t)(ms / 1000.0)) * 1e6)};
    nanosleep(&ts, NULL);
}

/* PGL_GLUT_EVENTS: a file's name, or else the script itself. */
static char *read_script_text(const char *value, size_t *len)
{
    FILE *f = fopen(value, "rb");
    if (!f) {
        *len = strlen(value);
        char *copy = malloc(*len + 1);
        if (copy)
            memcpy(copy, value, *len + 1);
        return copy;
    }
    char *text = malloc(PGL_GLUT_SCRIPT_MAX_BYTES + 2);
    if (!text) {
        fclose(f);
        return NULL;
    }
    *len = fread(text, 1, PGL_GLUT_SCRIPT_MAX_BYTES + 1, f);
    text[*len] = 0;
    fclose(f);
    return text;
}

/* Rank 0 reads the settings and hands every rank the same text, so that a file that
 * differs between nodes (or is missing on one) cannot put the ranks out of step. */
static void load_settings(pgl_glut_state *G)
{
    G->script_loaded = 1;
    const int rank = pgl_comm_rank(), p = pgl_comm_size();
    char frames[32] = "";
    char *text = NULL;
    uint64_t len = 0;
    int has_script = 0;
    if (rank == 0) {
        const char *f = getenv("PGL_GLUT_FRAMES");
        const char *e = getenv("PGL_GLUT_EVENTS");
        snprintf(frames, sizeof frames, "%s", f ? f : "");
        if (e && *e) {
            size_t n = 0;
            text = read_script_text(e, &n);
            if (!text)
                pgl_glut_fatal("PGL_GLUT_EVENTS: no memory");
            len = n;
            has_script = 1;
        }
    }
    if (p > 1) {
        uint64_t head[2] = {(uint64_t)has_script, len};
        pgl_comm_bcast(frames, sizeof frames, 0);
        pgl_comm_bcast(head, sizeof head, 0);
        has_script = (int)head[0];
        len = head[1];
        if (rank != 0 && has_script) {
            text = malloc(len + 1);
            if (!text)
                pgl_glut_fatal("PGL_GLUT_EVENTS: no memory");
        }
        if (has_script)
            pgl_comm_bcast(text, len, 0);
    }
    if (frames[0]) {
        char *end;
        long n = strtol(frames, &end, 10);
        if (end == frames || *end || n < 1)
            pgl_glut_fatal("PGL_GLUT_FRAMES=%s is not a positive number of frames", frames);
        G->frame_limit = (unsigned long)n;
        G->scripted = 1;
    }
    if (has_script) {
        char why[160];
        if (pgl_glut_script_parse(text, len, &G->script, why, sizeof why) != 0)
            pgl_glut_fatal("PGL_GLUT_EVENTS: %s", why);
        G->scripted = 1;
    }
    free(text);
}

/* This turn's time, the same on every rank. */
static void agree_time(pgl_glut_state *G)
{
    if (G->scripted)
        return;
    double ms = 0.0;
    if (pgl_comm_rank() == 0) {
        const double t = pgl_comm_time();
        if (!G->clock_started) {
            G->start_s = t;
            G->clock_started = 1;
        }
        ms = (t - G->start_s) * 1000.0;
    }
    if (pgl_comm_size() > 1)
        pgl_comm_bcast(&ms, sizeof ms, 0);
    if (ms > G->now_ms)
        G->now_ms = ms;
}

static int stream_may_have_viewers(void)
{
    return pgl_process_get()->stream.active;
}

static void deliver_script(pgl_glut_state *G, unsigned long release_until)
{
    while (G->script_next < G->script.count) {
        const pgl_glut_event *ev = &G->script.events[G->script_next];
        if (ev->frame > G->frames_shown && ev->frame > release_until)
            break;
        G->script_next++;
        pgl_glut_deliver(ev);
    }
}

/* The earliest timer; -1 when none. */
static int earliest_timer(const pgl_glut_state *G)
{
    int best = -1;
    for (int i = 0; i < G->ntimers; i++) {
        const pgl_glut_timer *t = &G->timers[i];
        if (best < 0 || t->due_ms < G->timers[best].due_ms ||
            (t->due_ms == G->timers[best].due_ms && t->order < G->timers[best].order))
            best = i;
    }
    return best;
}

/* Fires the timers due now, earliest first; those they set wait for a later turn. */
static void fire_timers(pgl_glut_state *G)
{
    const unsigned long set_before = G->timer_order;
    for (;;) {
        int i = earliest_timer(G);
        if (i < 0 || G->timers[i].due_ms > G->now_ms || G->timers[i].order >= set_before)
            return;
        pgl_glut_timer t = G->timers[i];
        G->timers[i] = G->timers[--G->ntimers];
        PGL_GLUT_CALL(&t, callback, t.value);
    }
}

static int top_level_of(int id)
{
    pgl_glut_window *w = pgl_glut_window_get(id);
    while (w && w->parent && pgl_glut_window_get(w->parent))
        w = pgl_glut_window_get(w->parent);
    return w ? w->id : 0;
}

static void show_windows(pgl_glut_state *G)
{
    for (int i = 0; i < G->nwindows; i++) {
        pgl_glut_window *w = &G->windows[i];
        if (!w->id || w->hidden || (w->shown && !w->need_reshape))
            continue;
        const int id = w->id, first = !w->shown;
        w->shown = 1;
        w->need_reshape = 0;
        w->redisplay = 1;
        pgl_glut_bind(w);
        if (PGL_GLUT_HAS(&w->cb, reshape))
            PGL_GLUT_CALL(&w->cb, reshape, w->width, w->height);
        else
            glViewport(0, 0, w->width, w->height);
        w = pgl_glut_window_get(id);
        if (!first)
            continue;
        if (w && PGL_GLUT_HAS(&w->cb, window_status))
            PGL_GLUT_CALL(&w->cb, window_status, GLUT_FULLY_RETAINED);
        else if (w && PGL_GLUT_HAS(&w->cb, visibility))
            PGL_GLUT_CALL(&w->cb, visibility, GLUT_VISIBLE);
    }
}

static void display_windows(pgl_glut_state *G)
{
    for (int i = 0; i < G->nwindows && !G->leave; i++) {
        pgl_glut_window *w = &G->windows[i];
        if (!w->id || !w->redisplay || w->hidden || !w->shown)
            continue;
        w->redisplay = 0;
        if (!PGL_GLUT_HAS(&w->cb, display))
            pgl_glut_fatal("no display callback registered for window %d", w->id);
        pgl_glut_bind(w);
        G->input_window = top_level_of(w->id);
        PGL_GLUT_CALL0(&w->cb, display);
        G->frames_shown++;
        if (G->scripted)
            G->now_ms += PGL_GLUT_FRAME_MS;
        if (G->frame_limit && G->frames_shown >= G->frame_limit)
            G->leave = 1;
    }
}

static int any_window(const pgl_glut_state *G)
{
    for (int i = 0; i < G->nwindows; i++)
        if (G->windows[i].id)
            return 1;
    return 0;
}

static int work_pending(const pgl_glut_state *G)
{
    for (int i = 0; i < G->nwindows; i++) {
        const pgl_glut_window *w = &G->windows[i];
        if (w->id && !w->hidden && (w->redisplay || !w->shown || w->need_reshape))
            return 1;
    }
    const int t = earliest_timer(G);
    if (t >= 0 && G->timers[t].due_ms <= G->now_ms)
        return 1;
    return G->script_next < G->script.count &&
           G->script.events[G->script_next].frame <= G->frames_shown;
}

static void turn(pgl_glut_state *G, unsigned long release_until)
{
    if (!G->script_loaded)
        load_settings(G);
    agree_time(G);
    show_windows(G); /* a new window is shown before any input reaches it */
    pgl_glut_deliver_viewer_events();
    deliver_script(G, release_until);
    fire_timers(G);
    show_windows(G); /* the windows input resized */
    display_windows(G);
}

PGL_API void glutMainLoopEvent(void)
{
    turn(pgl_glut(), 0);
}

/* Nothing to do this turn: let time pass, or input come, or say that neither can. */
static int wait_for_work(pgl_glut_state *G, unsigned long *release_until)
{
    const int t = earliest_timer(G);
    const int viewers = stream_may_have_viewers();
    if (G->scripted) {
        if (t >= 0) {
            if (G->timers[t].due_ms > G->now_ms)
                G->now_ms = G->timers[t].due_ms;
            return 1;
        }
        if (G->script_next < G->script.count) {
            *release_until = G->script.events[G->script_next].frame;
            return 1;
        }
        if (!viewers)
            return 0;
    }
    double ms = 10.0;
    if (!G->scripted && t >= 0 && G->timers[t].due_ms - G->now_ms < ms)
        ms = G->timers[t].due_ms - G->now_ms;
    sleep_ms(ms);
    if (viewers) {
        pgl_glut_window *w = pgl_glut_window_get(G->bound);
        if (w)
            glFlush(); /* an empty frame end: the viewers' input comes with it */
    }
    return 1;
}

PGL_API void glutMainLoop(void)
{
    pgl_glut_state *G = pgl_glut();
    if (!any_window(G))
        pgl_glut_fatal("glutMainLoop called with no windows created");
    G->in_loop = 1;
    G->leave = 0;
    unsigned long release_until = 0;
    while (!G->leave) {
        turn(G, release_until);
        release_until = 0;
        if (G->leave)
            break;
        if (!any_window(G))
            break; /* the last window closed: nothing left to run callbacks for */
        if (PGL_GLUT_HAS(G, idle)) {
            PGL_GLUT_CALL0(G, idle);
        } else if (!work_pending(G) && !wait_for_work(G, &release_until)) {
            break;
        }
    }
    G->in_loop = 0;
    if (G->action_on_close == GLUT_ACTION_EXIT)
        exit(0);
}

PGL_API void glutLeaveMainLoop(void)
{
    pgl_glut()->leave = 1;
}

PGL_API void glutExit(void)
{
    pgl_glut_state *G = pgl_glut();
    for (int i = 0; i < G->nwindows; i++)
        if (G->windows[i].id)
            pgl_glut_destroy(&G->windows[i]);
    free(G->windows);
    free(G->timers);
    pgl_glut_menus_free();
    pgl_glut_script_free(&G->script);
    memset(G, 0, sizeof *G);
    G->init_mode = GLUT_RGBA | GLUT_SINGLE;
    G->init_x = G->init_y = -1;
    G->init_w = G->init_h = 300;
    G->action_on_close = GLUT_ACTION_EXIT;
}
