/* GLUT's bitmap-font metrics, printed: every font's height, every character's width
 * (0..255, and out of range), and the lengths of strings with and without newlines.
 * Built against freeglut and against PGL's GLUT; the two outputs must be the same text
 * (run_font_metrics.sh). PGL's fonts are converted from the X fonts at build time,
 * freeglut's were made from the same fonts long ago: this holds the two together. */
#include <GL/freeglut.h>
#include <stdio.h>

int main(int argc, char **argv)
{
    void *fonts[] = {GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_TIMES_ROMAN_10,
                     GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10,
                     GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18};
    static const char *names[] = {"8x13", "9x15", "times10", "times24", "helvetica10",
                                  "helvetica12", "helvetica18"};
    static const char *strings[] = {"", "Hello, GLUT!", "two\nlines, the second longer",
                                    "\n\n", "caf\xe9 \xe0 la cr\xe8me"};
    glutInit(&argc, argv);
    for (int f = 0; f < 7; f++) {
        printf("%s height %d\n", names[f], glutBitmapHeight(fonts[f]));
        printf("%s widths", names[f]);
        for (int c = -1; c <= 256; c++)
            printf(" %d", glutBitmapWidth(fonts[f], c));
        printf("\n");
        for (int s = 0; s < 5; s++)
            printf("%s length %d %d\n", names[f], s,
                   glutBitmapLength(fonts[f], (const unsigned char *)strings[s]));
    }
    return 0;
}
