/* names.c: stability_map's names (forms, estimators, kernels, ...): any case, near misses named. */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "map.h"

const char *const map_form_names[] = {"paper", "asymmetric", "symmetric", "difference", NULL};
const char *const map_density_names[] = {"neighbour", "summation", "continuity", NULL};
/* In the order of sphstab_lattice. */
const char *const map_lattice_names[] = {"default", "chain", "square", "hexagonal",
                                         "cubic",   "bcc",   "fcc",    NULL};
const char *const map_kind_names[] = {"strain",     "theta",      "kernel",
                                      "zone",       "direction",  "as-epsilon",
                                      "background-pressure", NULL};
const char *const map_show_names[] = {"verdict", "growth", "dtmax", "criterion", NULL};
const char *const map_format_names[] = {"term", "csv", "matrix", NULL};
const char *const map_color_names[] = {"never", "always", "auto", NULL};

int map_fail_option(const char *opt, const char *arg, const char *why)
{
  if (arg)
    fprintf(stderr, "stability_map: %s '%s': %s\n", opt, arg, why);
  else
    fprintf(stderr, "stability_map: %s: %s\n", opt, why);
  fputs("Try 'stability_map --help'.\n", stderr);
  return 2;
}

static int lower(int c) { return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c; }

int map_same_name(const char *a, const char *b)
{
  for (; *a != '\0' && lower(*a) == lower(*b); a++, b++)
    ;
  return *a == '\0' && *b == '\0';
}

/* 1 if s starts with prefix, ignoring case. */
static int same_prefix(const char *s, const char *prefix)
{
  for (; *prefix != '\0' && lower(*s) == lower(*prefix); s++, prefix++)
    ;
  return *prefix == '\0';
}

/* Edit distance with transpositions (optimal string alignment), ignoring
 * case; names longer than 31 characters count as far. */
static size_t distance(const char *a, const char *b)
{
  size_t d[33][33], i, j, la = strlen(a), lb = strlen(b);
  if (la > 31 || lb > 31)
    return 99;
  for (i = 0; i <= la; i++)
    d[i][0] = i;
  for (j = 0; j <= lb; j++)
    d[0][j] = j;
  for (i = 1; i <= la; i++) {
    for (j = 1; j <= lb; j++) {
      size_t cost = lower(a[i - 1]) != lower(b[j - 1]), v = d[i - 1][j - 1] + cost;
      if (d[i - 1][j] + 1 < v)
        v = d[i - 1][j] + 1;
      if (d[i][j - 1] + 1 < v)
        v = d[i][j - 1] + 1;
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]) && d[i - 2][j - 2] + 1 < v)
        v = d[i - 2][j - 2] + 1;
      d[i][j] = v;
    }
  }
  return d[la][lb];
}

/* Look s up in names (n of them, name(i) gives each) ignoring case; on a
 * miss, fail with the names within 2 edits or starting with s. */
static int lookup(const char *opt, const char *s, const char *(*name)(size_t, const void *),
                  const void *table, size_t n, const char *what, int *x)
{
  char msg[512];
  size_t i, best = 3, len;
  int found = 0;
  for (i = 0; i < n; i++) {
    if (map_same_name(s, name(i, table))) {
      *x = (int)i;
      return 0;
    }
  }
  for (i = 0; i < n; i++) {
    size_t d = distance(s, name(i, table));
    best = d < best ? d : best;
  }
  len = (size_t)snprintf(msg, sizeof msg, "unknown %s", what);
  for (i = 0; i < n && len < sizeof msg - 64; i++) {
    const char *cand = name(i, table);
    size_t k, ls = strlen(s);
    int prefix = ls > 0 && strlen(cand) > ls;
    for (k = 0; prefix && k < ls; k++)
      prefix = lower(s[k]) == lower(cand[k]);
    if ((best <= 2 && distance(s, cand) == best) || prefix) {
      len += (size_t)snprintf(msg + len, sizeof msg - len, "%s'%s'",
                              found ? " or " : "; did you mean ", cand);
      found = 1;
    }
  }
  snprintf(msg + len, sizeof msg - len, "%s", found ? "?" : "");
  return map_fail_option(opt, s, msg);
}

static const char *table_name(size_t i, const void *t) { return ((const char *const *)t)[i]; }

static const char *kernel_name(size_t i, const void *t)
{
  (void)t;
  return sphstab_kernel_name(sphstab_kernel_get(i));
}

static size_t count(const char *const *names)
{
  size_t n = 0;
  while (names[n] != NULL)
    n++;
  return n;
}

/* One name option: 0 or 2 (message). */
int map_name_option(const char *opt, const char *arg, const char *const *names, const char *what,
                    int *x)
{
  return lookup(opt, arg, table_name, names, count(names), what, x);
}

/* "gaussian-C" (any case): the Gaussian truncated at C h.  C is read whole
 * by strtod and judged by the library (sphstab_kernel_gaussian_alloc: a
 * finite C in [SPHSTAB_GAUSSIAN_CUTOFF_MIN, _MAX]), so that the program
 * accepts exactly what the library does.  0, or 2 after a message. */
static int gaussian_option(const char *opt, const char *arg, sphstab_kernel **gaussian)
{
  const char *num = arg + strlen("gaussian-");
  char why[160], *end = NULL;
  double c = 0.0;
  int st = SPHSTAB_EDOM;
  if (*num != '\0' && !isspace((unsigned char)*num))
    c = strtod(num, &end);
  if (end != NULL && end != num && *end == '\0')
    *gaussian = sphstab_kernel_gaussian_alloc(c, &st);
  if (*gaussian != NULL)
    return 0;
  if (st != SPHSTAB_EDOM)
    return map_fail_option(opt, arg, sphstab_strerror(st));
  snprintf(why, sizeof why,
           "gaussian-C, the Gaussian truncated at C h, needs a finite number C in [%g, %g]",
           SPHSTAB_GAUSSIAN_CUTOFF_MIN, SPHSTAB_GAUSSIAN_CUTOFF_MAX);
  return map_fail_option(opt, arg, why);
}

/* A near miss of gaussian-C ("gausian-8"): 1 after naming it in the message. */
static int near_gaussian(const char *opt, const char *arg)
{
  const char *dash = strrchr(arg, '-');
  char head[32], msg[96];
  size_t n = dash != NULL ? (size_t)(dash - arg) : 0;
  if (n == 0 || n >= sizeof head || dash[1] == '\0' || strchr("0123456789.", dash[1]) == NULL)
    return 0;
  memcpy(head, arg, n);
  head[n] = '\0';
  if (distance(head, "gaussian") > 2)
    return 0;
  snprintf(msg, sizeof msg, "unknown kernel; did you mean 'gaussian%.40s'?", dash);
  map_fail_option(opt, arg, msg);
  return 1;
}

int map_kernel_option(const char *opt, const char *arg, size_t *k, sphstab_kernel **gaussian)
{
  int x = 0;
  *gaussian = NULL;
  if (same_prefix(arg, "gaussian-"))
    return gaussian_option(opt, arg, gaussian);
  if (near_gaussian(opt, arg))
    return 2;
  if (lookup(opt, arg, kernel_name, NULL, sphstab_kernel_count(),
             "kernel (--list-kernels lists them)", &x))
    return 2;
  *k = (size_t)x;
  return 0;
}
