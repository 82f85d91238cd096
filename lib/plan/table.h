/* table.h: the neighbour table's plan: the lattice neighbours within the support, with the long-wave tensors and the criterion's points (not installed). */
#ifndef SPHSTAB_TABLE_H
#define SPHSTAB_TABLE_H

#include "core/internal.h"

/* Plan the neighbour table of s for the scene-unit parameters q (lattice,
 * kernel, dx, h, epsilon, density); SPHSTAB_OK, ENOMEM or EDOM. */
SPHSTAB_HIDDEN int sphstab__nd_plan(sphstab_scene *s, const sphstab_params *q);
/* One more scene refers to nd (read-only); nd.  sphstab__nd_free drops a
 * reference and frees the plan with the last (NULL: a no-op). */
SPHSTAB_HIDDEN sphstab__ndplan *sphstab__nd_ref(sphstab__ndplan *nd);
SPHSTAB_HIDDEN void sphstab__nd_free(sphstab__ndplan *nd);

#endif
