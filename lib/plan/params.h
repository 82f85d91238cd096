/* params.h: the caller's parameters as this library's struct, and the defaults that follow dim (plan/params.c). */
#ifndef SPHSTAB_PLAN_PARAMS_H
#define SPHSTAB_PLAN_PARAMS_H

#include "core/internal.h"

/* Copy the caller's p into q, this library's struct: the first p->size
 * bytes are the caller's, the fields after them (appended by a later
 * header than the caller's) their defaults; q->size = sizeof *q.
 * SPHSTAB_EINVAL when p or q is NULL or p->size is not a header's size.
 * Every entry point that takes a sphstab_params reads it through this. */
SPHSTAB_HIDDEN int sphstab__params_import(const sphstab_params *p, sphstab_params *q);

/* Write q into the caller's p of `size` bytes: the fields that fit, any
 * beyond this library's struct zero, p->size = size (SPHSTAB_EINVAL, nothing
 * written, for NULL or a size shorter than the first struct with size). */
SPHSTAB_HIDDEN int sphstab__params_export(const sphstab_params *q, sphstab_params *p, size_t size);

/* 1 if a and b are the same parameters, field by field (the numbers by
 * ==, so 0 and -0 are equal and a NaN equals nothing), size aside. */
SPHSTAB_HIDDEN int sphstab__params_equal(const sphstab_params *a, const sphstab_params *b);

/* 1 if a and b hold the same bytes but in the state's rho0 and
 * bulk_modulus and in dt (size included, and the padding between fields:
 * a struct whose padding differs only takes the longer way).  No rule of
 * sphstab_params_check reads those three beyond its own range, so a scene
 * planned for b is planned for a by its material layer alone
 * (plan/scene.c). */
SPHSTAB_HIDDEN int sphstab__params_state_only(const sphstab_params *a, const sphstab_params *b);

/* The density estimator of p: its own, or for SPHSTAB_DENSITY_DEFAULT the
 * default of p->dim (the paper's neighbour density in 1D, where it exists,
 * summation in 2D and 3D), as sphstab__lattice_resolve resolves the
 * lattice.  The scene and the integrator keep the resolved value, so
 * nothing after planning sees SPHSTAB_DENSITY_DEFAULT. */
SPHSTAB_HIDDEN sphstab_density sphstab__density_resolve(const sphstab_params *p);

#endif
