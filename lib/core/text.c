/* text.c: text built as snprintf builds it: append, "key: numbers" lines, matrices by rows, the end (core/text.h). */
#include <stdarg.h>
#include <stdio.h>

#include "core/text.h"

void sphstab__put(sphstab__text *t, const char *fmt, ...)
{
  va_list ap;
  size_t room = t->len < t->size ? t->size - t->len : 0;
  int n;
  va_start(ap, fmt);
  n = vsnprintf(room > 0 ? t->buf + t->len : NULL, room, fmt, ap);
  va_end(ap);
  t->len += n > 0 ? (size_t)n : 0;
}

void sphstab__put_numbers(sphstab__text *t, const char *key, const double *x, size_t n, double f,
                          const char *comment)
{
  size_t i;
  sphstab__put(t, "%s:", key);
  for (i = 0; i < n; i++) {
    char s[SPHSTAB_NUMBER_TEXT];
    sphstab_format_double(f * x[i], s, sizeof s);
    sphstab__put(t, " %s", s);
  }
  sphstab__put(t, "%s%s%s\n", comment ? " (" : "", comment ? comment : "", comment ? ")" : "");
}

void sphstab__put_number(sphstab__text *t, const char *key, double x, const char *comment)
{
  sphstab__put_numbers(t, key, &x, 1, 1.0, comment);
}

void sphstab__put_matrix(sphstab__text *t, const char *key, const double *a, size_t n)
{
  size_t i;
  char k[64];
  for (i = 0; i < n; i++) {
    snprintf(k, sizeof k, "%s_row_%zu", key, i + 1);
    sphstab__put_numbers(t, k, a + i * n, n, 1.0, NULL);
  }
}

int sphstab__text_end(const sphstab__text *t, size_t *length)
{
  if (t->size > 0)
    t->buf[t->len < t->size ? t->len : t->size - 1] = '\0';
  *length = t->len;
  return SPHSTAB_OK;
}
