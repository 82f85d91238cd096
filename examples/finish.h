/* finish.h: the example and tool programs' last step: stdout flushed and checked, so that the exit status says whether everything was written. */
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

#endif
