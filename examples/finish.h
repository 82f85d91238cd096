/* finish.h: the example and tool programs' last steps: an output file closed and checked, stdout flushed and checked, so that the exit status says whether everything was written. */
#ifndef SPHSTAB_EXAMPLES_FINISH_H
#define SPHSTAB_EXAMPLES_FINISH_H

#include <errno.h>
#include <stdio.h>
#include <string.h>

/* Flush stdout; 0, or 1 after a message on stderr naming prog when
 * anything failed to be written (a full disk, a closed pipe), with the
 * reason when the flush itself failed (an earlier failed write leaves only
 * ferror, whose errno may have been overwritten since). */
static int finish_output(const char *prog)
{
  int err = 0;
  if (fflush(stdout) != 0)
    err = errno;
  else if (!ferror(stdout))
    return 0;
  fprintf(stderr, "%s: write error on standard output%s%s\n", prog, err ? ": " : "",
          err ? strerror(err) : "");
  return 1;
}

/* Close an output file; 0, or 1 after a message on stderr naming prog and
 * path when a write to it failed (ferror catches a failure that a later
 * flush would not; fclose's errno is the reason when it is the flush that
 * failed). */
static inline int finish_file(FILE *f, const char *prog, const char *path)
{
  int bad = ferror(f) != 0, err = 0;
  if (fclose(f) != 0) {
    bad = 1;
    err = errno;
  }
  if (!bad)
    return 0;
  fprintf(stderr, "%s: %s: write error%s%s\n", prog, path, err ? ": " : "",
          err ? strerror(err) : "");
  return 1;
}

#endif
