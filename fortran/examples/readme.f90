program readme ! is the paper's scene stable on the square lattice?  (The Fortran program shown in README.md.)
  use sphstab
  type(sphstab_params) :: p
  type(c_ptr) :: sc
  integer(c_int) :: st, verdict
  real(c_double) :: crit, dt_max, theta(2), rate
  character(kind=c_char), pointer :: word(:)
  call sphstab_params_init(p) ! the paper's scene: cubic kernel, dx = 1, K = 1, dt = 0.1
  p%dim = 2 ! on the square lattice
  p%density = SPHSTAB_DENSITY_SUMMATION ! (the paper's neighbour density is 1D only)
  p%h = 1.3d0 * p%dx
  sc = sphstab_scene_alloc(p, st)
  if (st /= SPHSTAB_OK) stop 'sphstab: the scene is refused'
  st = sphstab_scene_set_material(sc, 1.01d0 * sphstab_scene_density(sc), p%bulk_modulus) ! strain -0.01
  if (st == SPHSTAB_OK) st = sphstab_criterion(sc, crit)
  if (st == SPHSTAB_OK) st = sphstab_stability(sc, verdict, dt_max)
  if (st == SPHSTAB_OK) st = sphstab_max_growth_k(sc, theta, rate) ! the fastest mode over the zone
  call sphstab_scene_free(sc)
  if (st /= SPHSTAB_OK) stop 'sphstab: the analysis failed'
  call c_f_pointer(sphstab_enum_name(SPHSTAB_ENUM_VERDICT, verdict), word, &
                   [sphstab_strlen(sphstab_enum_name(SPHSTAB_ENUM_VERDICT, verdict))])
  print '(a,es13.6)', 'criterion:', crit
  print '(99a)', 'verdict: ', word
  print '(a,es13.6)', 'dt_max:', dt_max
  print '(a,2es13.6)', 'fastest mode:', theta
  print '(a,es13.6)', 'growth rate:', rate
end program
