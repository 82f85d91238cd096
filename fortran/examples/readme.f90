program readme ! is the paper's scene stable?  (The Fortran program shown in README.md.)
  use sphstab
  type(sphstab_params) :: p
  type(c_ptr) :: s
  integer(c_int) :: st, verdict
  real(c_double) :: crit, dt_max, theta, rate
  call sphstab_params_init(p) ! cubic kernel, h = dx, strain -0.01 (tension)
  p%h = 1.3d0 * p%dx
  s = sphstab_scene_alloc(p, st)
  if (st /= SPHSTAB_OK) stop 'sphstab: the scene is refused'
  st = sphstab_criterion(s, crit) + sphstab_stability(s, verdict, dt_max) + sphstab_max_growth(s, theta, rate)
  print '(a,es13.6,a,l1)', 'criterion ', crit, ', unstable for every dt: ', verdict == SPHSTAB_UNSTABLE
  print '(3(a,es13.6))', 'dt_max ', dt_max, ', fastest mode theta ', theta, ' rate ', rate
  call sphstab_scene_free(s)
end program
