/* sphstab.h: von Neumann stability analysis of SPH, after Swegle, Hicks & Attaway (1995); the umbrella header. */
#ifndef SPHSTAB_H
#define SPHSTAB_H

/* The API by concern; a program may include any of them alone. */
#include "sphstab/status.h"   /* version, status codes */
#include "sphstab/kernel.h"   /* kernels */
#include "sphstab/analysis.h" /* parameters, scenes, the analysis and its searches */
#include "sphstab/sim.h"      /* the integrator, perturbations, measurement */
#include "sphstab/fit.h"      /* growth fits */
#include "sphstab/map.h"      /* map cells and map plans */
#include "sphstab/names.h"    /* the enums' names, near misses */
#include "sphstab/report.h"   /* numbers as text, a scene's report */

#endif /* SPHSTAB_H */
