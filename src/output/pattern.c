/* PGL_OUTPUT patterns (see pattern.h). The pattern is parsed into literal text around one
 * number once, and names are then built from those parts: the application's text is never
 * handed to printf as a format. */
#include "output/pattern.h"

#include <stdio.h>
#include <string.h>

static int ends_with_nocase(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    if (n < m)
        return 0;
    for (size_t i = 0; i < m; i++) {
        char c = s[n - m + i];
        if (c >= 'A' && c <= 'Z')
            c = (char)(c - 'A' + 'a');
        if (c != tail[i])
            return 0;
    }
    return 1;
}

static enum pgl_image_format format_of_tail(const char *s)
{
    if (ends_with_nocase(s, ".png"))
        return PGL_FORMAT_PNG;
    if (ends_with_nocase(s, ".ppm"))
        return PGL_FORMAT_PPM;
    return PGL_FORMAT_NONE;
}

enum pgl_image_format pgl_format_of_name(const char *name)
{
    if (!name)
        return PGL_FORMAT_NONE;
    /* A bare extension names no file. */
    size_t n = strlen(name);
    if (n <= 4 || name[n - 5] == '/')
        return PGL_FORMAT_NONE;
    return format_of_tail(name);
}

static int fail(char *why, size_t why_bytes, const char *text)
{
    if (why && why_bytes)
        snprintf(why, why_bytes, "%s", text);
    return -1;
}

int pgl_pattern_parse(const char *text, pgl_pattern *out, char *why, size_t why_bytes)
{
    memset(out, 0, sizeof *out);
    if (!text || !*text)
        return fail(why, why_bytes, "it is empty");
    if (strlen(text) > PGL_OUTPUT_MAX_NAME)
        return fail(why, why_bytes, "it is longer than 1024 bytes");
    int conversions = 0;
    size_t n = 0; /* bytes in the part being filled */
    char *part = out->prefix;
    for (const char *c = text; *c; c++) {
        if (*c != '%') {
            part[n++] = *c;
            continue;
        }
        c++;
        if (*c == '%') {
            part[n++] = '%';
            continue;
        }
        /* A conversion: only [0][width]d. */
        int zero = 0, width = 0, digits = 0;
        if (*c == '0') {
            zero = 1;
            c++;
        }
        while (*c >= '0' && *c <= '9') {
            width = width * 10 + (*c - '0');
            if (++digits > 2 || width > PGL_OUTPUT_MAX_WIDTH)
                return fail(why, why_bytes, "its %d conversion is wider than 20 digits");
            c++;
        }
        if (*c != 'd') {
            if (!*c)
                return fail(why, why_bytes, "it ends in an unfinished % conversion");
            return fail(why, why_bytes,
                        "it holds a conversion other than %d, %Nd or %0Nd (use %% for a "
                        "percent sign)");
        }
        if (zero && width == 0)
            return fail(why, why_bytes, "its %0d conversion has no width (write %05d)");
        if (++conversions > 1)
            return fail(why, why_bytes, "it holds more than one %d conversion");
        out->zero_pad = zero;
        out->width = width;
        part[n] = '\0';
        part = out->suffix;
        n = 0;
    }
    part[n] = '\0';
    if (conversions == 0)
        return fail(why, why_bytes,
                    "it holds no %d conversion for the frame number (for example "
                    "frames/f%05d.png)");
    /* The number is never the end of the name: the extension comes after it. */
    out->format = format_of_tail(out->suffix);
    if (out->format == PGL_FORMAT_NONE)
        return fail(why, why_bytes, "it does not end in .png or .ppm");
    return 0;
}

int pgl_pattern_format(const pgl_pattern *pattern, long n, char *name, size_t bytes)
{
    char number[32];
    if (pattern->zero_pad)
        snprintf(number, sizeof number, "%0*ld", pattern->width, n);
    else
        snprintf(number, sizeof number, "%*ld", pattern->width, n);
    int len = snprintf(name, bytes, "%s%s%s", pattern->prefix, number, pattern->suffix);
    return len < 0 || (size_t)len >= bytes ? -1 : 0;
}
