/* text.h: text built as snprintf builds it, for the library's report and map writers (not installed). */
#ifndef SPHSTAB_TEXT_H
#define SPHSTAB_TEXT_H

#include "core/internal.h"

/*
 * A writer's text: buf of size bytes (buf may be NULL when size is 0) and
 * len, the length of the whole text so far.  Past the buffer's end only
 * the length grows, so that a caller whose buffer is too small is told
 * the length it needs, as snprintf tells it.
 */
typedef struct {
  char *buf;
  size_t size, len;
} sphstab__text;

/* Append as printf would. */
SPHSTAB_HIDDEN void sphstab__put(sphstab__text *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* "key: x y z" with n numbers in their shortest exact form
 * (sphstab_format_double), each times f, then " (comment)" unless comment
 * is NULL, and a newline. */
SPHSTAB_HIDDEN void sphstab__put_numbers(sphstab__text *t, const char *key, const double *x,
                                         size_t n, double f, const char *comment);
/* The same line of one number x. */
SPHSTAB_HIDDEN void sphstab__put_number(sphstab__text *t, const char *key, double x,
                                        const char *comment);
/* The rows of an n x n row-major matrix as key_row_1, key_row_2, ... */
SPHSTAB_HIDDEN void sphstab__put_matrix(sphstab__text *t, const char *key, const double *a,
                                        size_t n);
/* The end of a writer's call: the text NUL-terminated (when size > 0), its
 * whole length in *length; SPHSTAB_OK. */
SPHSTAB_HIDDEN int sphstab__text_end(const sphstab__text *t, size_t *length);

#endif
