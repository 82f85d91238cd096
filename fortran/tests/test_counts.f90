! test_counts.f90: a negative count from Fortran (integer(c_size_t) is signed, so -1 arrives in C as SIZE_MAX) is refused with EINVAL by every entry point that takes a count or a struct size, before it runs, allocates or writes anything.
!
! Prints one PASS or FAIL line (tests/run.sh counts them).  Argument: none.
program test_counts
  use sphstab
  use, intrinsic :: iso_c_binding, only: c_sizeof
  implicit none
  ! The checks' results and names, in order (printed when one fails).
  logical :: ok(32) = .true.
  character(len=64) :: names(32) = ''
  integer :: nc = 0
  type(sphstab_params) :: p, q
  type(sphstab_growth_fit) :: fit
  type(sphstab_map_spec) :: spec
  type(sphstab_map_error) :: merr, merrs(1)
  type(sphstab_map_cell) :: cells(1)
  type(c_ptr) :: sim, mp, sc
  integer(c_int) :: st
  integer(c_size_t) :: done, n, neg = -1_c_size_t, neg2 = -2_c_size_t
  real(c_double) :: a(16), bounds(2), rec(4), twoB, C, theta(1), rates(2), rho0(2)
  integer :: i

  call sphstab_params_init(p)
  p%h = 1.3d0
  do i = 1, 16
    a(i) = exp(0.1d0 * i)
  end do

  ! sphstab_sim_alloc(n = -1): EINVAL (not ENOMEM), no simulation.
  sim = sphstab_sim_alloc(p, neg, SPHSTAB_PERIODIC, st)
  call check(st == SPHSTAB_EINVAL .and. .not. c_associated(sim), 'sim_alloc(n = -1): EINVAL, NULL')
  sim = sphstab_sim_alloc(p, neg2, SPHSTAB_PERIODIC, st)
  call check(st == SPHSTAB_EINVAL .and. .not. c_associated(sim), 'sim_alloc(n = -2): EINVAL, NULL')

  sim = sphstab_sim_alloc(p, 32_c_size_t, SPHSTAB_PERIODIC, st)
  call check(st == SPHSTAB_OK, 'sim_alloc(n = 32)')
  ! sphstab_sim_step(nsteps = -1): EINVAL at once, no step taken.
  call check(sphstab_sim_step(sim, neg) == SPHSTAB_EINVAL, 'sim_step(nsteps = -1): EINVAL')
  call check(sphstab_sim_steps(sim) == 0, 'sim_step(-1): no step taken')
  ! sphstab_sim_record(nsteps = -1): EINVAL, nothing written (index = -1: EDOM).
  rec = 7
  done = 5
  st = sphstab_sim_record(sim, neg, SPHSTAB_RECORD_DISPLACEMENT, 0_c_size_t, rec, done)
  call check(st == SPHSTAB_EINVAL .and. all(rec == 7) .and. done == 5, 'sim_record(nsteps = -1): EINVAL')
  st = sphstab_sim_record(sim, 2_c_size_t, SPHSTAB_RECORD_DISPLACEMENT, neg, rec, done)
  call check(st == SPHSTAB_EDOM .and. all(rec == 7), 'sim_record(index = -1): EDOM (a particle beyond the chain)')
  call check(sphstab_sim_steps(sim) == 0, 'sim_record(-1): no step taken')
  call sphstab_sim_free(sim)

  ! The fits: n = -1, first or last = -1.
  call check(sphstab_fit_growth(a, neg, 0.1d0, fit) == SPHSTAB_EINVAL, 'fit_growth(n = -1): EINVAL')
  call check(sphstab_fit_recurrence(a, 0_c_size_t, neg, twoB, C) == SPHSTAB_EINVAL, &
             'fit_recurrence(last = -1): EINVAL')
  call check(sphstab_fit_recurrence(a, neg, 8_c_size_t, twoB, C) == SPHSTAB_EINVAL, &
             'fit_recurrence(first = -1): EINVAL')

  ! sphstab_stable_intervals(cap = -1): EINVAL, nothing written.
  bounds = 7
  n = 3
  st = sphstab_stable_intervals(p, SPHSTAB_AXIS_H_OVER_DX, 1d0, 2d0, bounds, neg, n)
  call check(st == SPHSTAB_EINVAL .and. all(bounds == 7) .and. n == 3, 'stable_intervals(cap = -1): EINVAL')

  ! The batch calls and the materials' rate (count = -1): EINVAL, nothing written.
  sc = sphstab_scene_alloc(p, st)
  call check(c_associated(sc), 'scene_alloc')
  theta = 1d0
  rho0 = p%rho0
  rates = 7
  st = sphstab_growth_rate_kn(sc, neg, theta, 1_c_size_t, rates, 1_c_size_t)
  call check(st == SPHSTAB_EINVAL .and. all(rates == 7), 'growth_rate_kn(count = -1): EINVAL')
  st = sphstab_growth_rate_n(sc, neg, theta, 1_c_size_t, rates, 1_c_size_t)
  call check(st == SPHSTAB_EINVAL .and. all(rates == 7), 'growth_rate_n(count = -1): EINVAL')
  st = sphstab_growth_rate_materials(sc, theta, neg, rho0, c_null_ptr, 1_c_size_t, rates, 1_c_size_t)
  call check(st == SPHSTAB_EINVAL .and. all(rates == 7), 'growth_rate_materials(count = -1): EINVAL')
  ! The struct sizes (size = -1 or -2): EINVAL (the library would clear
  ! size - sizeof bytes past the struct otherwise).
  call check(sphstab_params_init_size(q, neg) == SPHSTAB_EINVAL, 'params_init_size(size = -1): EINVAL')
  call check(sphstab_params_init_size(q, neg2) == SPHSTAB_EINVAL, 'params_init_size(size = -2): EINVAL')
  call check(sphstab_scene_get_params_size(sc, q, neg) == SPHSTAB_EINVAL, &
             'scene_get_params_size(size = -1): EINVAL')
  call check(sphstab_params_init_size(q, c_sizeof(q)) == SPHSTAB_OK .and. q%size == c_sizeof(q), &
             'params_init_size(c_sizeof(q)): OK')
  call sphstab_scene_free(sc)

  ! sphstab_map_eval(count = -1): EINVAL.
  call sphstab_map_spec_init(spec)
  spec%nx = 2
  spec%ny = 2
  mp = sphstab_map_plan_alloc(p, spec, merr)
  call check(c_associated(mp), 'map_plan_alloc')
  st = sphstab_map_eval(mp, 1_c_int, cells, neg, merrs, c_null_funptr, c_null_ptr)
  call check(st == SPHSTAB_EINVAL, 'map_eval(count = -1): EINVAL')
  call check(sphstab_map_plan_scene_size(mp, q, neg) == SPHSTAB_EINVAL, 'map_plan_scene_size(size = -1): EINVAL')
  call sphstab_map_plan_free(mp)

  do i = 1, nc
    if (.not. ok(i)) write (*, '(2a)') '  failed: ', trim(names(i))
  end do
  if (all(ok(1:nc))) then
    write (*, '(a,i0,a)') 'PASS: fortran: a negative count (-1 as integer(c_size_t)) is EINVAL everywhere (', &
      nc, ' checks)'
  else
    write (*, '(a,i0,a,i0,a)') 'FAIL: fortran: negative counts (', count(.not. ok(1:nc)), ' of ', nc, &
      ' checks failed)'
  end if

contains
  subroutine check(cond, what)
    logical, intent(in) :: cond
    character(len=*), intent(in) :: what
    nc = nc + 1
    ok(nc) = cond
    names(nc) = what
  end subroutine
end program test_counts
