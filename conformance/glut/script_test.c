/* Unit tests of the PGL_GLUT_EVENTS parser (src/glut/script.c): every event kind, the
 * order of delivery (by frame, then as written), and refusal of malformed or oversized
 * scripts with the line named. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "glut/script.h"

static int failures;

#define CHECK(cond)                                                         \
    do {                                                                    \
        if (!(cond)) {                                                      \
            fprintf(stderr, "FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond); \
            failures++;                                                     \
        }                                                                   \
    } while (0)

static int parse(const char *text, pgl_glut_script *s, char *why)
{
    return pgl_glut_script_parse(text, strlen(text), s, why, 160);
}

static void every_kind(void)
{
    pgl_glut_script s;
    char why[160] = "";
    const char *text =
        "3 key a\n"
        "1 key A ctrl # a comment\n"
        "1 special up; 1 specialup f12 alt\n"
        "2 mouse right down 10 -20 shift\n"
        "2 motion 5 6; 2 wheel -1 7 8\n"
        "0 reshape 640 480\n"
        "4 menu right 2 3\n"
        "4 entry left; 5 close; 6 key esc; 6 keyup 32\n";
    CHECK(parse(text, &s, why) == 0);
    CHECK(s.count == 13);
    if (s.count != 13) {
        fprintf(stderr, "parse: %s\n", why);
        return;
    }
    const pgl_glut_event *e = s.events;
    CHECK(e[0].kind == PGL_GLUT_EV_RESHAPE && e[0].x == 640 && e[0].y == 480);
    CHECK(e[1].kind == PGL_GLUT_EV_KEY && e[1].code == 'A' && e[1].frame == 1 &&
          e[1].mods == (GLUT_ACTIVE_SHIFT | GLUT_ACTIVE_CTRL));
    CHECK(e[2].kind == PGL_GLUT_EV_SPECIAL && e[2].code == GLUT_KEY_UP);
    CHECK(e[3].kind == PGL_GLUT_EV_SPECIAL_UP && e[3].code == GLUT_KEY_F12 &&
          e[3].mods == GLUT_ACTIVE_ALT);
    CHECK(e[4].kind == PGL_GLUT_EV_MOUSE && e[4].code == GLUT_RIGHT_BUTTON &&
          e[4].state == GLUT_DOWN && e[4].x == 10 && e[4].y == -20 &&
          e[4].mods == GLUT_ACTIVE_SHIFT);
    CHECK(e[5].kind == PGL_GLUT_EV_MOTION && e[5].x == 5 && e[5].y == 6);
    CHECK(e[6].kind == PGL_GLUT_EV_WHEEL && e[6].code == -1 && e[6].x == 7);
    CHECK(e[7].kind == PGL_GLUT_EV_KEY && e[7].code == 'a' && e[7].frame == 3 && !e[7].mods);
    CHECK(e[8].kind == PGL_GLUT_EV_MENU && e[8].code == GLUT_RIGHT_BUTTON &&
          e[8].depth == 2 && e[8].path[0] == 2 && e[8].path[1] == 3);
    CHECK(e[9].kind == PGL_GLUT_EV_ENTRY && e[9].code == GLUT_LEFT);
    CHECK(e[10].kind == PGL_GLUT_EV_CLOSE && e[10].frame == 5);
    CHECK(e[11].kind == PGL_GLUT_EV_KEY && e[11].code == 27);
    CHECK(e[12].kind == PGL_GLUT_EV_KEY_UP && e[12].code == ' ');
    pgl_glut_script_free(&s);
}

static void refused(const char *text, const char *reason_part)
{
    pgl_glut_script s;
    char why[160] = "";
    CHECK(parse(text, &s, why) == -1);
    CHECK(s.count == 0 && s.events == NULL);
    if (!strstr(why, reason_part)) {
        fprintf(stderr, "FAIL: \"%s\": \"%s\" does not say \"%s\"\n", text, why, reason_part);
        failures++;
    }
}

static void malformed(void)
{
    refused("x key a", "line 1: the frame");
    refused("0 key a\n\n-1 key a", "line 3: the frame");
    refused("0 jump", "unknown event kind");
    refused("0 key ab", "key takes");
    refused("0 key 256", "key takes");
    refused("0 special nowhere", "special takes");
    refused("0 mouse left sideways 1 2", "down or up");
    refused("0 mouse left down 1", "mouse takes");
    refused("0 mouse left down 1 2000000", "integers");
    refused("0 motion 1", "motion takes");
    refused("0 wheel 0 1 2", "wheel takes");
    refused("0 reshape 0 10", "1 to 16384");
    refused("0 reshape 16385 10", "1 to 16384");
    refused("0 menu right 0", "numbered from 1");
    refused("0 menu right 1 1 1 1 1 1 1 1 1", "8 menus deep");
    refused("0 close now", "close takes");
    refused("0 key a hyper", "modifiers");
    refused("99999999999999999999999 key a", "the frame");
    refused("0 key aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa", "too long");
    refused("0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16", "too many words");
    /* Bounded: more than 65536 events, and more than 1 MiB. */
    size_t n = 70000, len = n * 8;
    char *many = malloc(len + 1);
    for (size_t i = 0; i < n; i++)
        memcpy(many + 8 * i, "0 key a\n", 8);
    many[len] = 0;
    refused(many, "more than 65536");
    free(many);
    char *big = malloc((1u << 20) + 2);
    memset(big, ' ', (1u << 20) + 1);
    big[(1u << 20) + 1] = 0;
    refused(big, "1 MiB");
    free(big);
}

static void empty_and_order(void)
{
    pgl_glut_script s;
    char why[160];
    CHECK(parse("", &s, why) == 0 && s.count == 0);
    CHECK(parse("# nothing\n;;\n", &s, why) == 0 && s.count == 0);
    /* Stable: a later frame first, equal frames keep their order. */
    CHECK(parse("2 key c; 1 key a; 1 key b; 0 key z", &s, why) == 0 && s.count == 4);
    if (s.count == 4)
        CHECK(s.events[0].code == 'z' && s.events[1].code == 'a' &&
              s.events[2].code == 'b' && s.events[3].code == 'c');
    pgl_glut_script_free(&s);
}

int main(void)
{
    every_kind();
    malformed();
    empty_and_order();
    if (failures) {
        fprintf(stderr, "%d failures\n", failures);
        return 1;
    }
    printf("glut script: all checks passed\n");
    return 0;
}
