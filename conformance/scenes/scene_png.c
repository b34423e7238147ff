/* PNG output for the image scenes; see scene_png.h.
 *
 * The file is written under a temporary name and renamed into place, so a test driver
 * never reads a half-written picture and a crashed scene leaves no stale image.
 */
#define _POSIX_C_SOURCE 200809L
#include "scene_png.h"

#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int scene_png_launcher_rank(void)
{
    /* Open MPI, MPICH/Hydra and Slurm each name the rank differently. */
    static const char *const vars[] = { "OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK",
                                        "SLURM_PROCID" };
    for (size_t i = 0; i < sizeof vars / sizeof vars[0]; i++) {
        const char *v = getenv(vars[i]);
        if (v && *v)
            return atoi(v);
    }
    return 0;
}

int scene_png_write_rgba(const char *path, int width, int height,
                         const unsigned char *pixels, size_t row_stride, int bottom_up)
{
    if (!path || !pixels || width < 1 || height < 1) {
        fprintf(stderr, "scene_png: bad arguments\n");
        return -1;
    }
    int rank = scene_png_launcher_rank();
    size_t len = strlen(path) + 64;
    char *final_path = malloc(len), *tmp_path = malloc(len);
    if (!final_path || !tmp_path) {
        free(final_path);
        free(tmp_path);
        return -1;
    }
    if (rank == 0)
        snprintf(final_path, len, "%s", path);
    else
        snprintf(final_path, len, "%s.rank%d", path, rank);
    snprintf(tmp_path, len, "%s.tmp%ld", final_path, (long)getpid());

    volatile int status = -1; /* survives a libpng longjmp */
    png_structp png = NULL;
    png_infop info = NULL;
    FILE *f = fopen(tmp_path, "wb");
    if (!f) {
        perror(tmp_path);
        goto done;
    }
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    if (png)
        info = png_create_info_struct(png);
    if (!png || !info)
        goto done;
    if (setjmp(png_jmpbuf(png)))
        goto done;
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int r = 0; r < height; r++) {
        int src = bottom_up ? height - 1 - r : r;
        png_write_row(png, (png_const_bytep)(pixels + (size_t)src * row_stride));
    }
    png_write_end(png, info);
    status = 0;
done:
    if (png)
        png_destroy_write_struct(&png, info ? &info : NULL);
    if (f && fclose(f) != 0)
        status = -1;
    if (status == 0 && rename(tmp_path, final_path) != 0) {
        perror(final_path);
        status = -1;
    }
    if (status != 0) {
        fprintf(stderr, "scene_png: could not write %s\n", final_path);
        remove(tmp_path);
    }
    free(final_path);
    free(tmp_path);
    return status;
}
