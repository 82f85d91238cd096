/* stability_map.c: maps of the stability analysis and a one-scene report (main; parts in map/). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "map/map.h"

/*
 * A thin program over the library's map cells (sphstab_cell_eval):
 * map/options.c reads the command line, map/check.c checks every cell's
 * parameters and estimates the work before anything is computed,
 * map/compute.c evaluates the cells, map/render.c prints them and
 * map/report.c prints one scene (--report).  Every output is checked for
 * write errors: a full disk or a closed pipe gives a message and exit 1.
 */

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
  fprintf(stderr, "stability_map: write error on standard output%s%s\n", err ? ": " : "",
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
static int run(options *o)
{
  cell *cells;
  task_result res;
  long nthr;
  double t0;
  int st;
  errno = 0;
  if (o->action == ACT_HELP) {
    map_usage(stdout);
    return finish();
  }
  if (o->action == ACT_LIST_KERNELS) {
    list_kernels();
    return finish();
  }
  if (o->action == ACT_REPORT)
    return map_report(o) != 0 ? 1 : finish();
  /* Bad parameters and too much work are refused before anything runs. */
  if (map_validate(o, &res) != SPHSTAB_OK) {
    map_explain_failure(o, &res);
    return 1;
  }
  nthr = map_threads(o);
  if ((st = map_check_work(o, nthr)) != 0)
    return st;
  (void)map_plan_grid(o); /* out of memory: each cell computes its point */
  cells = (cell *)calloc((size_t)(o->nx * o->ny), sizeof *cells);
  if (cells == NULL) {
    fprintf(stderr, "stability_map: out of memory for %ld cells\n", o->nx * o->ny);
    return 1;
  }
  t0 = map_now();
  if (map_compute(o, cells, &res, &nthr) != SPHSTAB_OK) {
    map_explain_failure(o, &res);
    free(cells);
    return 1;
  }
  if (o->timing) {
    double t = map_now() - t0;
    fprintf(stderr, "stability_map: %ld cells in %.3f s (%.3g us a cell) with %ld thread%s\n",
            o->nx * o->ny, t, 1e6 * t / (double)(o->nx * o->ny), nthr, nthr == 1 ? "" : "s");
  }
  map_warn_no_neighbours(o, cells);
  errno = 0;
  map_print(o, cells);
  free(cells);
  return finish();
}

int main(int argc, char **argv)
{
  options o;
  int st = map_parse_options(argc, argv, &o);
  if (st != 0)
    return st;
  st = run(&o);
  map_free_options(&o); /* a gaussian-C kernel */
  return st;
}
