/* fuzz_map_options.c: libFuzzer target: sphstab-map's options, checks and small maps. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../sphstab-map/cli.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/*
 * Built by make fuzz (mk/quality.mk), linked with the program's parts
 * (MAP_PARTS of mk/map.mk: every sphstab-map/ source but main.c) through
 * their header, as the program itself is.  The input bytes are split at NUL
 * and newline bytes into at most 24 arguments after argv[0].  The contract
 * checked, with abort() so that libFuzzer records the input:
 *   - no crash, hang or sanitizer report;
 *   - cli_parse returns 0 (an action to run) or 2 (a bad option, after a
 *     message naming it); with 0 the grid is within the library's limits;
 *   - cli_map answers 0, 1 (a cell the library refuses) or 2 (a spec the
 *     library refuses, or more work than the --max-time of the fuzzer, 0.05
 *     s by the library's estimate, so that every input stays fast); a
 *     report (h/dx <= 8) answers 0 or 1.
 * Output goes to stdout: run with -close_fd_mask=3.
 */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  char buf[4096], *argv[26];
  int argc = 1, st;
  size_t i, n = size < sizeof buf - 1 ? size : sizeof buf - 1;
  options o;
  map m;
  memcpy(buf, data, n);
  buf[n] = '\0';
  argv[0] = (char *)"sphstab-map";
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
  st = cli_parse(argc, argv, &o);
  if (st != 0 && st != 2)
    abort();
  if (st != 0 || o.action == ACT_HELP || o.action == ACT_VERSION || o.action == ACT_LIST_KERNELS)
    goto done;
  if (o.cols < 1 || o.rows < 1 || o.cols > SPHSTAB_MAP_MAX_AXIS || o.rows > SPHSTAB_MAP_MAX_AXIS)
    abort();
  if (o.action == ACT_REPORT) {
    if (o.hdx[0] <= 8.0 && (st = cli_report(&o)) != 0 && st != 1)
      abort();
    goto done;
  }
  o.max_time = 0.05;
  o.threads = 1;
  st = cli_map(&o, &m);
  cli_map_free(&m);
  if (st != 0 && st != 1 && st != 2)
    abort();
done:
  cli_free(&o); /* a --kernel gaussian-C */
  return 0;
}
