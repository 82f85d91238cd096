/* fuzz_map_options.c: libFuzzer target: stability_map's option parsing, validation and (small) maps on arbitrary argument lists. */
/* The example is compiled into this file with its main renamed, so that its
 * static option parser can be called directly (first: it sets its feature
 * macros before any system header). */
int stability_map_main(int argc, char **argv);
#define main stability_map_main
#include "../examples/stability_map.c" /* NOLINT(bugprone-suspicious-include): on purpose, see above */
#undef main

#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/*
 * Built by make fuzz (mk/quality.mk).  The input bytes are split at NUL and
 * newline bytes into at most 24 arguments after argv[0].  The contract
 * checked, with abort() so that libFuzzer records the input:
 *   - no crash, hang or sanitizer report;
 *   - parse_options returns 0 (run), 1 (--help) or 2 (a bad option, after a
 *     message naming it); with 0 the options are within their documented
 *     ranges (at least one row and column, ranges ordered);
 *   - validate accepts or rejects every cell with a library status.
 * Maps of at most 64 cells with h/dx <= 8 are computed as well (the output
 * goes to stdout: run with -close_fd_mask=3); larger ones only validated,
 * to keep every input fast.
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
  st = parse_options(argc, argv, &o);
  if (st != 0 && st != 1 && st != 2)
    abort();
  if (st != 0)
    return 0;
  if (o.nx < 1 || o.ny < 1 || !(o.x0 <= o.x1))
    abort();
  res.status = SPHSTAB_OK;
  if (o.nx * o.ny > 100000)
    return 0;
  st = validate(&o, &res);
  if (st != SPHSTAB_OK && st != SPHSTAB_EINVAL && st != SPHSTAB_EDOM && st != SPHSTAB_ENOTSUP)
    abort();
  if (st == SPHSTAB_OK && o.nx * o.ny <= 64 && o.x1 <= 8.0) {
    cell *cells = (cell *)calloc((size_t)(o.nx * o.ny), sizeof *cells);
    long nthr = 1;
    if (cells == NULL)
      return 0;
    o.threads = 1;
    if (compute(&o, cells, &res, &nthr) == SPHSTAB_OK)
      print_map(&o, cells);
    free(cells);
  }
  return 0;
}
