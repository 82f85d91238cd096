/* usage.c: stability_map --help. */
#include <string.h>

#include "map.h"

int map_usage(FILE *f)
{
  size_t i, col;
  fputs("Usage: stability_map [OPTION]...\n"
        "Map the von Neumann stability analysis of SPH (Swegle, Hicks & Attaway 1995)\n"
        "over h/dx (across) against strain, theta or kernel (down); dx = m = K = 1.\n"
        "\n"
        "What to map:\n"
        "  --map strain|theta|kernel  y axis: strain eta = 1 - rho0/rho (< 0 tension),\n"
        "                             wavenumber theta = k dx (1D), or the kernels\n"
        "      |zone|direction        2D/3D: one mode a cell, over a plane of the\n"
        "                             Brillouin zone (theta_x across, theta_y down, at\n"
        "                             one h/dx), or along a direction (|k| dx down)\n"
        "      |as-epsilon            as_epsilon down (--as-epsilon LO:HI, 0:0.5)\n"
        "      |background-pressure   P_b/K of --eos tait down (--background-pressure\n"
        "                             LO:HI, 0:0.05); both at --at-strain (strain)\n"
        "  --theta max|pi             strain and kernel maps: the maximum over theta in\n"
        "                             (0, pi] (the library's verdict; 2D/3D: over the\n"
        "                             zone) or the 2 dx mode only (1D) (max)\n"
        "  --show verdict|growth|dtmax|criterion\n"
        "                             verdict at the chosen dt; growth rate ln|lambda|/dt\n"
        "                             in c/dx; dt_max as c dt_max / h; the sign of\n"
        "                             criterion, not with one-mode maps (verdict)\n"
        "Scene:\n"
        "  --kernel NAME              kernel, any case (cubic); not with --map kernel;\n",
        f);
  fprintf(f,
          "                             gaussian-C: the Gaussian truncated at C h (C in\n"
          "                             [%g, %g]; gaussian is gaussian-3)\n",
          SPHSTAB_GAUSSIAN_CUTOFF_MIN, SPHSTAB_GAUSSIAN_CUTOFF_MAX);
  fputs("  --form paper|asymmetric|symmetric|difference   momentum equation (paper)\n"
        "  --density neighbour|summation|continuity       density estimator (neighbour)\n"
        "  --dim 1|2|3                dimension (1); 2D/3D need summation or continuity\n"
        "  --lattice NAME             default|chain|square|hexagonal|cubic|bcc|fcc\n"
        "                             (default: chain, square or cubic by --dim)\n"
        "  --alpha A                  viscosity Q = A rho c h v x / (x^2 + E h^2) (0)\n"
        "  --epsilon E                (0)\n"
        "  --cfl C                    time step dt = C h / c of each cell's state (0.1)\n",
        f);
  fputs("Schemes (any map and --report; defaults: none, linear EOS, leapfrog):\n"
        "  --as-epsilon E             artificial stress R = -E sigma/rho^2 in tension,\n"
        "                             the term (R_I + R_J) f^n, f = W(r)/W(dp) (0)\n"
        "  --as-epsilon-c E           the same in compression, R = +E sigma/rho^2 (0)\n"
        "  --as-n N                   the exponent n (4)\n"
        "  --as-dp D                  dp in W(dp), in dx; 0: dx (0)\n"
        "  --as-frozen                R of the uniform state (default: per particle,\n"
        "                             as PySPH)\n"
        "  --xsph E                   XSPH velocity smoothing, drift v + E sum ... (0)\n"
        "  --eos linear|tait|polytrope\n"
        "                             sigma = -K (1 - rho0/rho); Tait P = (K/gamma)\n"
        "                             ((rho/rho0)^gamma - 1) + P_b; polytrope\n"
        "                             P = K (rho/rho0)^gamma; sigma = -P (linear)\n"
        "  --gamma G                  gamma of tait and polytrope (7)\n"
        "  --background-pressure P    P_b/K of --eos tait (0)\n"
        "  --integrator leapfrog|kdk|pec\n"
        "                             the paper's leapfrog, kick-drift-kick, PySPH's\n"
        "                             predictor-corrector (leapfrog)\n"
        "  --with-remedy              each cell without (as_epsilon, as_epsilon_c, xsph\n"
        "                             0) and with the remedy: + where it helps, ! where\n"
        "                             it hurts; CSV: both verdicts (term and csv)\n",
        f);
  /* Two strings: a C99 compiler need accept only 4095 characters in one. */
  fputs("Grid:\n"
        "  --hdx LO:HI                h/dx range (0.8:3)\n"
        "  --cols N                   h/dx values (45)\n"
        "  --strain LO:HI             strain range of --map strain (-0.1:0.1)\n"
        "  --theta-range LO:HI        theta/pi range of --map theta (0:1)\n"
        "  --rows N                   strain, theta, as_epsilon or P_b values (21)\n"
        "  --at-strain E              strain of --map theta, kernel, zone, direction,\n"
        "                             as-epsilon, background-pressure, --report (-0.01)\n"
        "  --hdx H                    --map zone: its one h/dx (1.3)\n"
        "  --zone-x LO:HI, --zone-y LO:HI\n"
        "                             --map zone: theta_x/pi and theta_y/pi ranges\n"
        "                             (-1.5:1.5 both, 61 columns, 31 rows)\n"
        "  --plane UX,UY,UZ:VX,VY,VZ  --map zone in 3D: the plane theta = pi (a u + b v)\n"
        "                             of orthogonal u (across) and v (down) (x and y)\n"
        "  --direction X[,Y[,Z]]      --map direction: k along this vector (x axis)\n"
        "  --k-range LO:HI            --map direction: |k| dx / pi range (0:1)\n"
        "Output:\n"
        "  --format term|csv|matrix   terminal map, one CSV row per cell, or a gnuplot\n"
        "                             'nonuniform matrix' (term)\n"
        "  --color auto|always|never  ANSI colour in the terminal map (auto: when stdout\n"
        "                             is a terminal and NO_COLOR is unset)\n"
        "  --threads N                threads (default: all cores for maps of 1e6 cells\n"
        "                             or more, else 1); the output does not depend on it\n"
        "  --max-time S               refuse maps estimated to take more than S seconds\n"
        "                             (60); the estimate is printed with the refusal\n"
        "  --progress-after S         show progress on stderr (if a terminal) once the\n"
        "                             computation has taken S seconds (1)\n"
        "  --timing                   print the compute time and threads on stderr\n"
        "One scene (--report): everything the library knows about one scene\n"
        "  --report                   with --hdx H, --at-strain E or --stress T\n"
        "                             --sound-speed C, --cfl C or --dt DT, --at-theta\n"
        "  --stress T --sound-speed C the state as stress T (> 0 tension) and sound\n"
        "                             speed c: K = c^2 rho - T, rho0 = c^2 rho^2 / K\n"
        "  --dt DT                    the time step itself, instead of --cfl\n"
        "  --at-theta LIST            modes theta/pi to show, comma-separated (the\n"
        "                             fastest mode and 1); in 2D/3D dim numbers a mode\n"
        "                             (the fastest mode)\n"
        "  --list-kernels             the kernels with their description and support\n"
        "  --help                     this text\n"
        "\n"
        "Kernels:",
        f);
  for (i = 0, col = 8; i < sphstab_kernel_count(); i++) {
    const char *name = sphstab_kernel_name(sphstab_kernel_get(i));
    size_t len = strlen(name);
    if (col + 1 + len > 79) { /* wrap the list within 80 columns */
      fputs("\n        ", f);
      col = 8;
    }
    fprintf(f, " %s", name);
    col += 1 + len;
  }
  fputs(col + 12 > 79 ? "\n         gaussian-C" : " gaussian-C", f);
  fputs("\nWith no options: the paper's scene (cubic, paper form, neighbour density),\n"
        "h/dx 0.8..3 against strain -0.1..0.1, the library's verdict at c dt/h = 0.1.\n",
        f);
  return fflush(f) != 0 || ferror(f) ? -1 : 0;
}
