/* Unit tests of src/select/log.c and output.c: a log stores values only up to its cap
 * and counts the rest; items begun past the cap are not kept, empty ones are dropped;
 * the buffer receives exactly the first size values (hit depths converted), a NULL
 * selection buffer nothing; the answers (hit count, value count, -1 on overflow or
 * when memory ran short); hit depths z (2^32 - 1) rounded, clamped to [0, 1]. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "select/select.h"

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

static pgl_select_state state_for(GLenum mode, GLsizei size, GLuint *sel, GLfloat *feed)
{
    pgl_select_state s;
    memset(&s, 0, sizeof s);
    s.mode = mode;
    s.select_buffer = sel;
    s.select_size = size;
    s.feedback_buffer = feed;
    s.feedback_size = size;
    pgl_select_log_reset(&s.log, (uint64_t)size);
    return s;
}

static void free_log(pgl_select_state *s)
{
    pgl_select_free(s);
}

static void feedback_items(pgl_select_state *s, int items, int values_each)
{
    for (int i = 0; i < items; i++) {
        pgl_select_log_begin(&s->log, (uint64_t)i);
        for (int k = 0; k < values_each; k++)
            pgl_select_log_float(&s->log, (float)(10 * i + k));
        pgl_select_log_end(&s->log);
    }
}

static void test_feedback(void)
{
    GLfloat buf[16];
    for (int i = 0; i < 16; i++)
        buf[i] = -1.0f;
    pgl_select_state s = state_for(GL_FEEDBACK, 10, NULL, buf);
    feedback_items(&s, 5, 3); /* 15 values for a buffer of 10 */
    check(s.log.total == 15, "the log counts every value");
    check(s.log.value_count == 10, "and stores as many as the buffer holds");
    check(s.log.item_count == 4, "the item begun past the cap is not kept");
    check(pgl_select_write(&s, GL_FEEDBACK, 0) == -1, "an overflow answers -1");
    int same = 1;
    for (int i = 0; i < 10; i++)
        same &= buf[i] == (float)(10 * (i / 3) + i % 3);
    check(same, "the buffer holds the first 10 values, the fourth item cut");
    check(buf[10] == -1.0f, "and nothing past its size");
    free_log(&s);

    s = state_for(GL_FEEDBACK, 9, NULL, buf);
    feedback_items(&s, 3, 3);
    pgl_select_log_begin(&s.log, 3); /* an empty item */
    pgl_select_log_end(&s.log);
    check(s.log.item_count == 3, "an empty item is dropped");
    check(pgl_select_write(&s, GL_FEEDBACK, 0) == 9, "exactly full answers the count");
    check(pgl_select_write(&s, GL_FEEDBACK, 1) == -1, "a merge short of memory answers -1");
    free_log(&s);

    s = state_for(GL_FEEDBACK, 0, NULL, NULL);
    feedback_items(&s, 1, 2);
    check(s.log.item_count == 0 && s.log.value_count == 0, "a buffer of 0 keeps nothing");
    check(pgl_select_write(&s, GL_FEEDBACK, 0) == -1, "and overflows at the first value");
    free_log(&s);
}

static void hit(pgl_select_state *s, GLuint name, float zmin, float zmax)
{
    s->name_depth = 1;
    s->names[0] = name;
    pgl_select_hit(s, zmin);
    pgl_select_hit(s, zmax);
    pgl_select_close_hit(s);
}

static void test_selection(void)
{
    GLuint buf[12];
    for (int i = 0; i < 12; i++)
        buf[i] = 0xdeadbeefu;
    pgl_select_state s = state_for(GL_SELECT, 12, buf, NULL);
    s.hit_min = 1.0f;
    s.hit_max = 0.0f;
    hit(&s, 7, 0.25f, 0.5f);
    pgl_select_close_hit(&s); /* no hit since: no record */
    hit(&s, 8, 0.0f, 1.0f);
    check(s.hits == 2 && s.epoch == 3, "two records in three epochs");
    check(pgl_select_write(&s, GL_SELECT, 0) == 2, "two hits answered");
    check(buf[0] == 1 && buf[1] == pgl_select_depth_value(0.25f) &&
              buf[2] == pgl_select_depth_value(0.5f) && buf[3] == 7,
          "the first record: count, depths, name");
    check(buf[4] == 1 && buf[5] == 0 && buf[6] == 0xFFFFFFFFu && buf[7] == 8,
          "the second: depths 0 and 2^32 - 1");
    check(buf[8] == 0xdeadbeefu, "nothing past the records");
    free_log(&s);

    s = state_for(GL_SELECT, 6, NULL, NULL);
    s.hit_min = 1.0f;
    hit(&s, 7, 0.25f, 0.5f);
    hit(&s, 8, 0.25f, 0.5f);
    check(pgl_select_write(&s, GL_SELECT, 0) == -1, "8 values in 6: -1, a NULL buffer untouched");
    free_log(&s);
}

static void test_depth(void)
{
    check(pgl_select_depth_value(0.0f) == 0, "z 0 is 0");
    check(pgl_select_depth_value(1.0f) == 0xFFFFFFFFu, "z 1 is 2^32 - 1");
    check(pgl_select_depth_value(0.5f) == 2147483648u, "z 0.5 is 2^31 (2^31 - 0.5 rounded)");
    const double z = (double)0.3f * 4294967295.0;
    check(pgl_select_depth_value(0.3f) == (GLuint)floor(z + 0.5), "z 0.3 rounded to nearest");
    check(pgl_select_depth_value(-0.5f) == 0 && pgl_select_depth_value(2.0f) == 0xFFFFFFFFu,
          "clamped to [0, 1]");
    check(pgl_select_depth_value(NAN) == 0, "NaN is 0");
}

int main(void)
{
    test_feedback();
    test_selection();
    test_depth();
    if (failures)
        return 1;
    printf("select log: all checks passed\n");
    return 0;
}
