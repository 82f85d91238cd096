/* fuzz_map_options.c: libFuzzer target: stability_map's options, checks and small maps. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../examples/map/map.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/*
 * Built by make fuzz (mk/quality.mk), linked with the program's parts
 * (MAP_PARTS of mk/map.mk: every examples/map/ source) through their header, as the
 * program itself is.  The input bytes are split at NUL and newline bytes
 * into at most 24 arguments after argv[0].  The contract checked, with
 * abort() so that libFuzzer records the input:
 *   - no crash, hang or sanitizer report;
 *   - map_parse_options returns 0 (an action to run) or 2 (a bad option,
 *     after a message naming it); with 0 the options are within their
 *     documented ranges (at least one row and column, ranges ordered, no
 *     more than MAX_CELLS cells);
 *   - map_validate accepts or rejects every cell with a library status,
 *     and map_check_work answers 0 or 2.
 * Maps of at most 64 cells with h/dx <= 8 are computed and printed (stdout:
 * run with -close_fd_mask=3), and so is a report with h/dx <= 8; larger
 * ones only checked, to keep every input fast.
 */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  char buf[4096], *argv[26];
  int argc = 1, st;
  size_t i, n = size < sizeof buf - 1 ? size : sizeof buf - 1;
  options o;
  task_result res;
  memcpy(buf, data, n);
  buf[n] = '\0';
  argv[0] = (char *)"stability_map";
  argv[1] = buf;
  /* cppcheck-suppress knownConditionTrueFalse ; n is the input's size (cppcheck assumes 0) */
  for (i = 0; i < n && argc < 25; i++) {
    if (buf[i] == '\0' || buf[i] == '\n') {
      buf[i] = '\0';
      if (argv[argc][0] != '\0')
        argc++;
      argv[argc] = buf + i + 1;
    }
  }
  if (argc < 25 && argv[argc][0] != '\0')
    argc++;
  argv[argc] = NULL;
  st = map_parse_options(argc, argv, &o);
  if (st != 0 && st != 2)
    abort();
  if (st != 0 || o.action == ACT_HELP || o.action == ACT_LIST_KERNELS)
    goto done;
  if (o.action == ACT_REPORT) {
    if (o.x0 <= 8.0 && (st = map_report(&o)) != 0 && st != 1)
      abort();
    goto done;
  }
  if (o.nx < 1 || o.ny < 1 || !(o.x0 <= o.x1) || o.nx * o.ny > MAX_CELLS)
    abort();
  res.status = SPHSTAB_OK;
  if (o.nx * o.ny > 100000)
    goto done;
  st = map_validate(&o, &res);
  if (st != SPHSTAB_OK && st != SPHSTAB_EINVAL && st != SPHSTAB_EDOM && st != SPHSTAB_ENOTSUP)
    abort();
  if (st != SPHSTAB_OK)
    goto done;
  o.threads = 1;
  st = map_check_work(&o, 1);
  if (st != 0 && st != 2)
    abort();
  if (st == 0 && o.nx * o.ny <= 64 && o.x1 <= 8.0) {
    cell *cells = (cell *)calloc((size_t)(o.nx * o.ny), sizeof *cells);
    long nthr = 1;
    if (cells == NULL)
      goto done;
    if (map_compute(&o, cells, &res, &nthr) == SPHSTAB_OK)
      map_print(&o, cells);
    free(cells);
  }
done:
  map_free_options(&o); /* a --kernel gaussian-C */
  return 0;
}
