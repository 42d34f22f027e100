/*
 * png-readback FILE: decodes FILE completely with libpng and prints
 * "WIDTH HEIGHT" on success, so the render test knows a real PNG reader
 * accepts what rsr render wrote. Exit 1 on any libpng error.
 * SPDX-License-Identifier: MIT
 */
#include <png.h>
#include <stdio.h>

/* libpng longjmps here on error; nothing in this frame changes after setjmp. */
static int decode(png_structp png, png_infop info, FILE *f) {
    if (setjmp(png_jmpbuf(png))) return 0;
    png_init_io(png, f);
    png_read_png(png, info, PNG_TRANSFORM_IDENTITY, NULL);
    printf("%u %u\n", (unsigned)png_get_image_width(png, info),
           (unsigned)png_get_image_height(png, info));
    return 1;
}

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: png-readback FILE\n");
        return 2;
    }
    FILE *f = fopen(argv[1], "rb");
    if (!f) {
        perror(argv[1]);
        return 1;
    }
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    const int ok = png && info && decode(png, info, f);
    png_destroy_read_struct(png ? &png : NULL, info ? &info : NULL, NULL);
    fclose(f);
    return ok ? 0 : 1;
}
