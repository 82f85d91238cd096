/* main.c: sphstab-map, maps of the von Neumann stability of SPH and a one-scene report (the parts: cli.h). */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

/* Flush stdout; 0, or 1 after a message when anything failed to be
 * written.  errno is cleared before the output starts, so that the reason
 * of an earlier failed write (a full disk: ENOSPC) is still there. */
static int finish(void)
{
  int err = errno;
  if (fflush(stdout) != 0)
    err = errno;
  else if (!ferror(stdout))
    return 0;
  fprintf(stderr, PROG ": write error on standard output%s%s\n", err ? ": " : "",
          err ? strerror(err) : "");
  return 1;
}

/* --list-kernels: the table with each kernel's support and description. */
static void list_kernels(void)
{
  size_t i;
  for (i = 0; i < sphstab_kernel_count(); i++) {
    sphstab_kernel_info info;
    if (sphstab_kernel_get_info(sphstab_kernel_get(i), &info) == SPHSTAB_OK)
      printf("%-12s support %g h: %s\n", info.name, info.support, info.description);
  }
  printf("%-12s support C h: the Gaussian truncated at C h, C in [%g, %g] (gaussian-8,\n"
         "             gaussian-4.5; gaussian is gaussian-3): sphstab_kernel_gaussian_alloc\n",
         "gaussian-C", SPHSTAB_GAUSSIAN_CUTOFF_MIN, SPHSTAB_GAUSSIAN_CUTOFF_MAX);
}

/* Everything after the options: 0, or the exit status after a message. */
static int run(const options *o)
{
  map m;
  int st;
  errno = 0;
  switch (o->action) {
  case ACT_HELP:
    cli_usage(stdout);
    return finish();
  case ACT_VERSION:
    printf(PROG " (sphstab) %s\n", SPHSTAB_VERSION);
    return finish();
  case ACT_LIST_KERNELS:
    list_kernels();
    return finish();
  case ACT_REPORT:
    return cli_report(o) != 0 ? 1 : finish();
  default:
    errno = 0;
    st = cli_map(o, &m);
    cli_map_free(&m);
    return st != 0 ? st : finish();
  }
}

int main(int argc, char **argv)
{
  options o;
  int st = cli_parse(argc, argv, &o);
  if (st != 0)
    return st;
  st = run(&o);
  cli_free(&o);
  return st;
}
