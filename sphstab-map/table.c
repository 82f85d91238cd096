/* table.c: sphstab-map's options as data: one row each (name, value, where it applies, the field it sets, --help's line), the names they take, --help and the option behind a field. */
#include <stddef.h>
#include <string.h>

#include "table.h"

/* The program's own words; the scene's names (forms, densities, lattices, equations of state,
 * integrators, h conventions, prestresses, kernels) and --show's are the library's
 * (sphstab/names.h). */
const char *const kind_names[MAP_KINDS] = {
    "strain", "theta", "kernel", "zone", "direction", "as-epsilon", "background-pressure"};
static const char *const format_names[] = {"term", "csv", "matrix"};
static const char *const color_names[] = {"never", "always", "auto"};
static const char *const theta_names[] = {"max", "pi"};

/* clang-format off */
#define F(x) offsetof(options, x)
const option_def cli_table[O_COUNT] = {
    [O_MAP] = {"--map", "KIND", K_NAME, F(map), 0, 0, 0, A_MAPS, NULL,
        "the y axis: strain, theta, kernel, zone, direction, as-epsilon, background-pressure (strain)"},
    [O_THETA] = {"--theta", "max|pi", K_NAME, F(theta_pi), 0, 0, 0, A_THETA_PI, NULL,
        "every mode (the verdict) or the 2 dx mode only, 1D (max)"},
    [O_SHOW] = {"--show", "WHAT", K_NAME, F(show), 0, 0, 0, A_MAPS, NULL,
        "verdict|growth|dtmax|criterion: what a cell shows (verdict)"},
    [O_KERNEL] = {"--kernel", "NAME", K_KERNEL, F(p.kernel), 0, 0, 0, A_NO_KERNEL, "kernel",
        "any case (cubic); gaussian-C: the Gaussian truncated at C h"},
    [O_FORM] = {"--form", "NAME", K_NAME, F(p.form), 0, 0, 0, A_ALL, "form",
        "paper|asymmetric|symmetric|difference: momentum equation (paper)"},
    [O_DENSITY] = {"--density", "NAME", K_NAME, F(p.density), 0, 0, 0, A_ALL, "density",
        "neighbour|summation|continuity (neighbour in 1D, summation in 2D/3D)"},
    [O_DIM] = {"--dim", "D", K_INT, F(p.dim), B_LO | B_HI, 1, 3, A_ALL, "dim",
        "1, 2 or 3 (1)"},
    [O_LATTICE] = {"--lattice", "NAME", K_NAME, F(p.lattice), 0, 0, 0, A_ALL, "lattice",
        "default|chain|square|hexagonal|cubic|bcc|fcc (default: by --dim)"},
    [O_ALPHA] = {"--alpha", "A", K_NUM, F(p.alpha), B_LO, 0, 0, A_ALL, "alpha",
        "viscosity Q = A rho c h v.x / (x^2 + E h^2) (0)"},
    [O_EPSILON] = {"--epsilon", "E", K_NUM, F(p.epsilon), B_LO, 0, 0, A_ALL, "epsilon",
        "its E (0)"},
    [O_CFL] = {"--cfl", "C", K_NUM, F(cfl), B_LO_OPEN, 0, 0, A_ALL, "cfl",
        "time step dt = C h / c of each cell's state (0.1)"},
    [O_H_CONVENTION] = {"--h-convention", "NAME", K_NAME, F(h_convention), 0, 0, 0,
        A_ALL, "h_convention",
        "what --hdx is: sphstab (h), support-radius (H = kappa h) or dehnen-aly"},
    [O_AS_EPSILON] = {"--as-epsilon", "E", K_RANGE, F(as_range), B_LO | B_ONE, 0, 0,
        A_ALL, "as_epsilon",
        "artificial stress in tension (0); LO:HI on --map as-epsilon (0:0.5)"},
    [O_AS_EPSILON_C] = {"--as-epsilon-c", "E", K_NUM, F(p.as_epsilon_c), B_LO, 0, 0,
        A_ALL, "as_epsilon_c",
        "artificial stress in compression (0)"},
    [O_AS_N] = {"--as-n", "N", K_NUM, F(p.as_n), B_LO_OPEN, 0, 0, A_ALL, "as_n",
        "its exponent n of f^n, f = W(r)/W(dp) (4)"},
    [O_AS_DP] = {"--as-dp", "D", K_NUM, F(p.as_dp), B_LO, 0, 0, A_ALL, "as_dp",
        "its dp in dx; 0: dx (0)"},
    [O_AS_FROZEN] = {"--as-frozen", NULL, K_FLAG, F(p.as_frozen), 0, 0, 0, A_ALL, "as_frozen",
        "its R of the uniform state (default: per particle, as PySPH)"},
    [O_XSPH] = {"--xsph", "E", K_NUM, F(p.xsph_epsilon), B_LO, 0, 0, A_ALL, "xsph_epsilon",
        "XSPH velocity smoothing (0)"},
    [O_EOS] = {"--eos", "NAME", K_NAME, F(p.eos), 0, 0, 0, A_ALL, "eos",
        "linear|tait|polytrope: the equation of state (linear)"},
    [O_GAMMA] = {"--gamma", "G", K_NUM, F(p.gamma), B_LO_OPEN, 0, 0, A_ALL, "gamma",
        "gamma of tait and polytrope (7)"},
    [O_PB] = {"--background-pressure", "P", K_RANGE, F(pb_range), B_ONE, 0, 0,
        A_ALL, "background_pressure",
        "P_b/K of tait (0); LO:HI on --map background-pressure (0:0.05)"},
    [O_INTEGRATOR] = {"--integrator", "NAME", K_NAME, F(p.integrator), 0, 0, 0, A_ALL, "integrator",
        "leapfrog|kdk|pec|epec: the time integrator (leapfrog)"},
    [O_SHEAR_MODULUS] = {"--shear-modulus", "G", K_NUM, F(p.shear_modulus), B_LO, 0, 0, A_ALL,
        "shear_modulus", "G/K of an elastic solid (0: a fluid)"},
    [O_PRESTRESS] = {"--prestress", "KIND", K_NAME, F(prestress), 0, 0, 0, A_ALL,
        "deviatoric_prestress",
        "uniaxial|biaxial|shear: a deviatoric prestress, the deviator of s n n^T, s (I - n n^T) "
        "or s (n m^T + m n^T) (none)"},
    [O_PRESTRESS_AXIS] = {"--prestress-axis", "X[,Y[,Z]]", K_LIST, F(prestress_axis), 0, 0, 3,
        A_ALL, NULL, "its direction n (x); m is n turned by 90 degrees about z (in 3D about x "
        "when n is along z)"},
    [O_PRESTRESS_MAGNITUDE] = {"--prestress-magnitude", "S", K_NUM, F(prestress_mag), 0, 0, 0,
        A_ALL, NULL, "its s/K (0.01); the isotropic part stays --at-strain's or --stress's"},
    [O_WITH_REMEDY] = {"--with-remedy", NULL, K_FLAG, F(with_remedy), 0, 0, 0, A_NO_AS, NULL,
        "each cell without and with the remedy (AS, XSPH): + helps, ! hurts"},
    [O_HDX] = {"--hdx", "LO:HI", K_RANGE, F(hdx), B_LO_OPEN | B_ONE, 0, 0, A_ALL, "h",
        "h/dx range (0.8:3); one value H: --map zone (1.3), --report (1)"},
    [O_COLS] = {"--cols", "N", K_INT, F(cols), B_LO | B_HI, 1, SPHSTAB_MAP_MAX_AXIS, A_MAPS, "nx",
        "columns (45; --map zone 61)"},
    [O_STRAIN] = {"--strain", "LO:HI", K_RANGE, F(strain), B_HI_OPEN, 0, 1, A_MAP(MAP_STRAIN), NULL,
        "strain range (-0.1:0.1), < 0 in tension"},
    [O_THETA_RANGE] = {"--theta-range", "LO:HI", K_RANGE, F(theta_range), B_LO | B_HI, 0, 1,
        A_MAP(MAP_THETA), NULL,
        "theta/pi range (0:1)"},
    [O_ROWS] = {"--rows", "N", K_INT, F(rows), B_LO | B_HI, 1, SPHSTAB_MAP_MAX_AXIS, A_ROWS, "ny",
        "rows (21; --map zone 31)"},
    [O_AT_STRAIN] = {"--at-strain", "E", K_NUM, F(at_strain), B_HI_OPEN, 0, 1,
        A_NO_STRAIN, "strain",
        "the strain of the other maps and of --report (-0.01)"},
    [O_ZONE_X] = {"--zone-x", "LO:HI", K_RANGE, F(zone_x), B_LO | B_HI, -1e6, 1e6,
        A_MAP(MAP_ZONE), NULL,
        "theta_x/pi range (-1.5:1.5)"},
    [O_ZONE_Y] = {"--zone-y", "LO:HI", K_RANGE, F(zone_y), B_LO | B_HI, -1e6, 1e6,
        A_MAP(MAP_ZONE), NULL,
        "theta_y/pi range (-1.5:1.5)"},
    [O_PLANE] = {"--plane", "U:V", K_PLANE, F(plane), 0, 0, 0, A_MAP(MAP_ZONE), "plane_u",
        "3D: theta = pi (a u + b v) for UX,UY,UZ:VX,VY,VZ (the x, y axes)"},
    [O_DIRECTION] = {"--direction", "X[,Y[,Z]]", K_LIST, F(direction), 0, 0, 3,
        A_MAP(MAP_DIRECTION), "direction",
        "k along this vector (x)"},
    [O_K_RANGE] = {"--k-range", "LO:HI", K_RANGE, F(k_range), B_LO | B_HI, 0, 1e6,
        A_MAP(MAP_DIRECTION), NULL,
        "|k| dx / pi range (0:1)"},
    [O_FORMAT] = {"--format", "WHAT", K_NAME, F(format), 0, 0, 0, A_MAPS, NULL,
        "term|csv|matrix: a terminal map, CSV, a gnuplot matrix (term)"},
    [O_COLOR] = {"--color", "WHEN", K_NAME, F(color), 0, 0, 0, A_MAPS, NULL,
        "auto|always|never: ANSI colour, also --colour (auto)"},
    [O_THREADS] = {"--threads", "N", K_INT, F(threads), B_LO | B_HI, 1, 64, A_MAPS, NULL,
        "threads (every core from 1e6 cells or an estimated 1 s, else 1)"},
    [O_MAX_TIME] = {"--max-time", "S", K_NUM, F(max_time), B_LO_OPEN, 0, 0, A_MAPS, NULL,
        "refuse maps estimated to take longer (60)"},
    [O_PROGRESS_AFTER] = {"--progress-after", "S", K_NUM, F(progress_after), B_LO, 0, 0,
        A_MAPS, NULL,
        "progress on a terminal after S seconds (1)"},
    [O_TIMING] = {"--timing", NULL, K_FLAG, F(timing), 0, 0, 0, A_MAPS, NULL,
        "the run's time and its steps' on stderr"},
    [O_NO_OVERLAP] = {"--no-overlap", NULL, K_FLAG, F(no_overlap), 0, 0, 0, A_MAPS, NULL,
        "CSV: every cell computed before the first row is written"},
    [O_REPORT] = {"--report", NULL, K_ACTION, ACT_REPORT, 0, 0, 0, A_ALL, NULL,
        "everything about one scene, instead of a map"},
    [O_STRESS] = {"--stress", "T", K_NUM, F(stress), 0, 0, 0, A_REPORT, NULL,
        "the state as a stress (> 0 tension), with --sound-speed"},
    [O_SOUND_SPEED] = {"--sound-speed", "C", K_NUM, F(sound_speed), B_LO_OPEN, 0, 0, A_REPORT, NULL,
        "and a sound speed: K = c^2 rho - T"},
    [O_DT] = {"--dt", "DT", K_NUM, F(dt), B_LO_OPEN, 0, 0, A_REPORT, NULL,
        "the time step itself, instead of --cfl"},
    [O_AT_THETA] = {"--at-theta", "LIST", K_LIST, F(theta), 0, 0, MAX_REPORT_THETA, A_REPORT, NULL,
        "modes theta/pi (dim numbers each) to show (the fastest, and 1)"},
    [O_LIST_KERNELS] = {"--list-kernels", NULL, K_ACTION, ACT_LIST_KERNELS, 0, 0, 0, A_ALL, NULL,
        "the kernels, their support and description"},
    [O_HELP] = {"--help", NULL, K_ACTION, ACT_HELP, 0, 0, 0, A_ALL, NULL,
        "this text (also -h); the manual: man sphstab-map"},
    [O_VERSION] = {"--version", NULL, K_ACTION, ACT_VERSION, 0, 0, 0, A_ALL, NULL,
        "the program's and the library's version"},

};
#undef F
/* clang-format on */

/* --help's headings, before these options. */
static const struct {
  int before;
  const char *title;
} headings[] = {{O_MAP, "What to map:"},
                {O_KERNEL, "Scene:"},
                {O_AS_EPSILON, "Schemes (defaults: none, linear EOS, leapfrog):"},
                {O_HDX, "Grid:"},
                {O_FORMAT, "Output:"},
                {O_REPORT, "One scene, and the rest:"}};

/* The names a K_NAME option takes. */
cli_names cli_names_of(int i)
{
/* clang-format off */
#define OWN(t) {-1, {t, sizeof t / sizeof t[0]}}
#define LIB(k) {k, {NULL, 0}}
  /* clang-format on */
  static const struct {
    int opt;
    cli_names names;
  } n[] = {{O_MAP, OWN(kind_names)},
           {O_THETA, OWN(theta_names)},
           {O_SHOW, LIB(SPHSTAB_ENUM_MAP_SHOW)},
           {O_FORMAT, OWN(format_names)},
           {O_COLOR, OWN(color_names)},
           {O_PRESTRESS, LIB(SPHSTAB_ENUM_PRESTRESS)},
           {O_FORM, LIB(SPHSTAB_ENUM_FORM)},
           {O_DENSITY, LIB(SPHSTAB_ENUM_DENSITY)},
           {O_LATTICE, LIB(SPHSTAB_ENUM_LATTICE)},
           {O_H_CONVENTION, LIB(SPHSTAB_ENUM_MAP_H_CONVENTION)},
           {O_EOS, LIB(SPHSTAB_ENUM_EOS)},
           {O_INTEGRATOR, LIB(SPHSTAB_ENUM_INTEGRATOR)}};
#undef OWN
#undef LIB
  size_t k = 0;
  while (n[k].opt != i)
    k++;
  return n[k].names;
}

int cli_usage(FILE *f)
{
  size_t i, h = 0, col;
  fputs("Usage: " PROG " [OPTION]...\n"
        "Map the von Neumann stability analysis of SPH (Swegle, Hicks & Attaway 1995)\n"
        "over h/dx (across) against strain, theta, kernel, ... (down); dx = m = K = 1.\n",
        f);
  for (i = 0; i < O_COUNT; i++) {
    const char *s = cli_table[i].help;
    char head[64];
    if (h < sizeof headings / sizeof headings[0] && headings[h].before == (int)i)
      fprintf(f, "%s\n", headings[h++].title);
    snprintf(head, sizeof head, "  %s%s%s", cli_table[i].name, cli_table[i].arg ? " " : "",
             cli_table[i].arg ? cli_table[i].arg : "");
    fprintf(f, strlen(head) < 29 ? "%-29s" : "%s\n%29s", head, "");
    for (col = 29; *s != '\0';) { /* the words, wrapped within 80 columns */
      size_t w = strcspn(s, " ");
      if (col > 29 && col + 1 + w > 80) {
        fprintf(f, "\n%29s", "");
        col = 29;
      } else if (col > 29) {
        fputc(' ', f);
        col++;
      }
      fprintf(f, "%.*s", (int)w, s);
      col += w;
      s += w + (s[w] == ' ');
    }
    fputc('\n', f);
    if (i == O_KERNEL)
      fprintf(f, "%29s(C in [%g, %g])\n", "", SPHSTAB_GAUSSIAN_CUTOFF_MIN,
              SPHSTAB_GAUSSIAN_CUTOFF_MAX);
  }
  fputs("\nKernels:", f);
  for (i = 0, col = 8; i < sphstab_kernel_count(); i++) {
    const char *name = sphstab_kernel_name(sphstab_kernel_get(i));
    if (col + 1 + strlen(name) > 79) {
      fputs("\n        ", f);
      col = 8;
    }
    fprintf(f, " %s", name);
    col += 1 + strlen(name);
  }
  fputs(col + 12 > 79 ? "\n         gaussian-C" : " gaussian-C", f);
  fputs("\nWith no options: the paper's scene (cubic, paper form, neighbour density),\n"
        "h/dx 0.8..3 against strain -0.1..0.1, the library's verdict at c dt/h = 0.1.\n",
        f);
  return fflush(f) != 0 || ferror(f) ? -1 : 0;
}

const char *cli_option_of(const options *o, const char *field)
{
  static const char *const y_opt[] = {
      "--strain",  "--theta-range", "--map kernel",         "--zone-y",
      "--k-range", "--as-epsilon",  "--background-pressure"};
  int i;
  if (field == NULL)
    return NULL;
  if (strcmp(field, "x_axis") == 0 || strcmp(field, "y_axis") == 0)
    return "--map";
  if (field[1] == '_' && (field[0] == 'x' || field[0] == 'y'))
    return field[0] == 'y' ? y_opt[o->map] : o->map == MAP_ZONE ? "--zone-x" : "--hdx";
  if (strcmp(field, "rho0") == 0 || strcmp(field, "bulk_modulus") == 0)
    return o->action != ACT_REPORT ? (o->map == MAP_STRAIN ? "--strain" : "--at-strain")
           : o->given[O_STRESS]    ? "--stress and --sound-speed"
                                   : "--at-strain";
  if (strcmp(field, "dt") == 0 || strcmp(field, "plane_v") == 0 || strcmp(field, "theta") == 0)
    return field[0] == 'p'   ? "--plane"
           : field[0] == 't' ? "--theta"
           : o->given[O_DT]  ? "--dt"
                             : "--cfl";
  for (i = 0; i < O_COUNT; i++)
    if (cli_table[i].field != NULL && strcmp(field, cli_table[i].field) == 0)
      return cli_table[i].name;
  return NULL;
}
