/* sources.c: the table of mode sources, each row defined with its search (source.h says what each member does). */
#include "analysis/source.h"

const sphstab__source *const sphstab__sources[SPHSTAB__SOURCE_COUNT] = {
    [SPHSTAB__SOURCE_SHELLS] = &sphstab__shells, /* shells_search.c: the chain */
    [SPHSTAB__SOURCE_TABLE] = &sphstab__table,   /* zone.c: every lattice */
};
