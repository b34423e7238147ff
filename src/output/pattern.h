/* File names of frames: PGL_OUTPUT's pattern and the format a name's extension picks.
 *
 * Pure functions (no MPI, no GL context), unit-tested on their own. A pattern is taken
 * strictly, since it comes from the environment: it holds exactly one integer
 * conversion, %d with an optional 0 flag and width (%d, %5d, %05d), where the frame number
 * goes; %% stands for one percent sign; any other conversion, flag, precision or length
 * modifier is refused. The name must end in .png or .ppm (either case), which picks the
 * format. PGL creates no directories: a name in a missing directory fails when the frame
 * is written, with the reason. */
#ifndef PGL_OUTPUT_PATTERN_H
#define PGL_OUTPUT_PATTERN_H

#include <stddef.h>

/* Longest pattern or path taken, in bytes (without the terminating zero); the widest
 * conversion. */
#define PGL_OUTPUT_MAX_NAME 1024
#define PGL_OUTPUT_MAX_WIDTH 20

enum pgl_image_format { PGL_FORMAT_NONE, PGL_FORMAT_PNG, PGL_FORMAT_PPM };

typedef struct pgl_pattern {
    char prefix[PGL_OUTPUT_MAX_NAME + 1]; /* literal text before the number, %% undone */
    char suffix[PGL_OUTPUT_MAX_NAME + 1]; /* and after it */
    int width;                  /* minimum digits, 0 for none */
    int zero_pad;               /* the 0 flag */
    enum pgl_image_format format;
} pgl_pattern;

/* The format a file name's extension picks, or PGL_FORMAT_NONE. */
enum pgl_image_format pgl_format_of_name(const char *name);

/* Parses a pattern. Returns 0, or -1 with the reason in why (a sentence fragment such as
 * "it holds no %d conversion"). */
int pgl_pattern_parse(const char *text, pgl_pattern *out, char *why, size_t why_bytes);

/* The name of frame number n. Returns 0, or -1 when it does not fit in bytes. */
int pgl_pattern_format(const pgl_pattern *pattern, long n, char *name, size_t bytes);

#endif
