/* scene.h: the plan's own entry points beside the public ones (not installed). */
#ifndef SPHSTAB_SCENE_INTERNAL_H
#define SPHSTAB_SCENE_INTERNAL_H

#include "core/internal.h"

/* A scene served by the neighbour table's source even in 1D (for tests
 * that hold it against the 1D shells); as sphstab_scene_alloc otherwise. */
SPHSTAB_HIDDEN sphstab_scene *sphstab__scene_alloc_generic(const sphstab_params *p, int *status);

/* As sphstab_scene_alloc (and sphstab__scene_alloc_generic when geometry
 * is such a scene), but when p has the geometry of the scene geometry
 * (kernel, dim, lattice, dx, h, epsilon, density, the remedies' shells;
 * same_geometry in scene.c) and that scene has a neighbour table, the new
 * scene refers to that table and its zone grid, read-only, instead of
 * planning its own: the same table, so the same answers bit for bit, and
 * the zone grid planned once for both (by the first to search, under the
 * table's lock: the two may search from different threads).  Either may
 * be freed or re-planned first (the table goes with its last scene).
 * geometry NULL, or another geometry: sphstab_scene_alloc. */
SPHSTAB_HIDDEN sphstab_scene *sphstab__scene_alloc_shared(const sphstab_params *p,
                                                          const sphstab_scene *geometry,
                                                          int *status);
/* 1 if a and b refer to the same neighbour table (one planned geometry). */
SPHSTAB_HIDDEN int sphstab__scene_shares(const sphstab_scene *a, const sphstab_scene *b);

/* sphstab_scene_set_material without the NULL check: only the scalar
 * layer of s is written (so a shallow copy of a scene may use it). */
SPHSTAB_HIDDEN int sphstab__set_material(sphstab_scene *s, double rho0, double bulk_modulus);

/* The time step alone, O(1) (the stress-state maps' per-cell update
 * beside sphstab__set_material): EDOM unless dt is finite and > 0 and
 * representable in the scene's units, and then s is unchanged; otherwise
 * the scene a sphstab_scene_set_params with the new dt would give. */
SPHSTAB_HIDDEN int sphstab__set_dt(sphstab_scene *s, double dt);

/* The vector path of s's batch loops (core/cpu.h: SPHSTAB__LANES_*),
 * for tests that run each path: EINVAL for no such path, ENOTSUP for one
 * this CPU lacks; a re-plan keeps it.  The plan's choice is the widest. */
SPHSTAB_HIDDEN int sphstab__scene_set_lanes(sphstab_scene *s, int lanes);

#endif
