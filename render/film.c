/* film.c: allocation of the rendered image (4 floats per pixel, zeroed, and
 * a depth): -1 when it does not fit in memory. */
#include <stdint.h>
#include <string.h>
#include "film.h"
#include "../base/base.h"

int film_init(Film *f, int width, int height)
{
    memset(f, 0, sizeof *f);
    if (width <= 0 || height <= 0 || (size_t)width > SIZE_MAX / 16 / (size_t)height)
        return -1;
    f->rgba = sl_try_calloc((size_t)width * (size_t)height * 4, sizeof(float));
    f->z = sl_try_malloc((size_t)width * (size_t)height * sizeof(float));
    if (!f->rgba || !f->z) {
        film_free(f);
        return -1;
    }
    for (size_t i = 0; i < (size_t)width * (size_t)height; i++)
        f->z[i] = 1e30f;
    f->width = width;
    f->height = height;
    return 0;
}

void film_free(Film *f)
{
    sl_free(f->rgba);
    sl_free(f->z);
    sl_free(f->aov);
    memset(f, 0, sizeof *f);
}
