! test_calls.f90: the Fortran interfaces in use: batch = per-mode calls to the bit, the generic NULL forms, kernels from Fortran functions, errors, the integrator's growth.
!
! Each call whose outputs a check reads is its own statement: Fortran does
! not order the evaluation of an expression's operands, so a check such as
! f(x) == 0 .and. x > 0 may read x before f has set it.
! Prints one PASS or FAIL line per test (tests/run.sh counts them) and, for
! tests/test_fortran.sh to compare with sphstab-map --report, lines
! "value NAME X" with X to 17 significant digits (which read back as the
! same double).  Argument: none.
module calls_support
  use sphstab
  implicit none
  integer :: nfail = 0, ncheck = 0
contains
  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    ncheck = ncheck + 1
    if (.not. ok) then
      nfail = nfail + 1
      if (nfail <= 10) write (*, '(2a)') '  failed: ', what
    end if
  end subroutine

  subroutine test_end(name)
    character(len=*), intent(in) :: name
    if (nfail == 0) then
      write (*, '(3a,i0,a)') 'PASS: fortran: ', name, ' (', ncheck, ' checks)'
    else
      write (*, '(3a,i0,a,i0,a)') 'FAIL: fortran: ', name, ' (', nfail, ' of ', ncheck, ' checks failed)'
    end if
    nfail = 0
    ncheck = 0
  end subroutine

  function c_string(s) result(str)
    type(c_ptr), intent(in) :: s
    character(len=:), allocatable :: str
    character(kind=c_char), pointer :: chars(:)
    integer :: i, n
    if (.not. c_associated(s)) then
      str = '(null)'
      return
    end if
    n = int(sphstab_strlen(s))
    call c_f_pointer(s, chars, [n])
    allocate (character(len=n) :: str)
    do i = 1, n
      str(i:i) = chars(i)
    end do
  end function

  subroutine value(name, x)
    character(len=*), intent(in) :: name
    real(c_double), intent(in) :: x
    write (*, '(3a,es25.17)') 'value ', name, ' ', x
  end subroutine

  ! The cubic spline's f, as a user kernel's callback (kernel.h's sphstab_kernel_def).
  function cubic_f(q, data) bind(C)
    real(c_double), value :: q
    type(c_ptr), value :: data
    real(c_double) :: cubic_f
    if (c_associated(data)) then
      cubic_f = -1 ! never: data is NULL
    else if (q < 1) then
      cubic_f = 0.25d0 * (2 - q)**3 - (1 - q)**3
    else if (q < 2) then
      cubic_f = 0.25d0 * (2 - q)**3
    else
      cubic_f = 0
    end if
  end function
end module calls_support

program test_calls
  use calls_support
  implicit none
  real(c_double), parameter :: pi = 3.14159265358979323846d0
  type(sphstab_params) :: p, q
  type(sphstab_kernel_info) :: info
  type(sphstab_kernel_def), target :: def
  type(sphstab_cell) :: cell, cell1
  type(sphstab_growth_fit) :: fit
  type(c_ptr) :: sc, sc2, k, g, sim, field, reason
  integer(c_int) :: st, verdict
  integer(c_size_t) :: i, j, n, done, kk, nsteps
  integer(c_long) :: nwave(2)
  real(c_double) :: x, y, crit, dt_max, theta, rate, theta0, rate0, th2(2), r1, s1, kmod
  real(c_double) :: thetas(40), rates(40), rates1(40), re(3), im(3), re40(3, 40), im40(3, 40)
  real(c_double) :: modes(2, 30), rk(30), rk1(30), rho0s(11), ks(11), rm(11), rm0(11)
  real(c_double), allocatable :: rec(:), xi(:), v(:), a0(:), a1(:), v1(:), vs(:), w(:)
  type(c_ptr) :: lf
  character(kind=c_char), target :: kname(8) = [character(kind=c_char) :: 'f', '-', 'c', 'u', 'b', 'i', 'c', c_null_char]

  ! -- the report's scene: quartic, h/dx 1.7, symmetric form, continuity,
  !    alpha 0.5, epsilon 0.01, strain +0.02 (rho0 and dt as the report
  !    prints them; the shell passes nothing, so they are repeated here)
  call sphstab_params_init(p)
  p%kernel = sphstab_kernel_find("quartic" // c_null_char)
  p%h = 1.7d0
  p%form = SPHSTAB_FORM_SYMMETRIC
  p%density = SPHSTAB_DENSITY_CONTINUITY
  p%alpha = 0.5d0
  p%epsilon = 0.01d0
  p%rho0 = 0.9798328612494073d0
  p%dt = 0.17171128804239558d0
  sc = sphstab_scene_alloc(p, st)
  call check(st == SPHSTAB_OK .and. c_associated(sc), 'scene_alloc')
  call check(sphstab_criterion(sc, crit) == SPHSTAB_OK, 'criterion')
  call check(sphstab_stability(sc, verdict, dt_max) == SPHSTAB_OK, 'stability')
  call check(sphstab_max_growth(sc, theta, rate) == SPHSTAB_OK, 'max_growth')
  call check(sphstab_long_wave_speed(sc, x) == SPHSTAB_OK, 'long_wave_speed')
  call value('rho', sphstab_scene_density(sc))
  call value('sound_speed', sphstab_scene_sound_speed(sc))
  call value('criterion', crit)
  call value('dt_max', dt_max)
  call value('fastest_theta', theta)
  call value('growth_rate', rate)
  theta0 = theta
  rate0 = rate
  call value('long_wave_speed', x)
  call check(verdict == SPHSTAB_STABLE, 'verdict stable')
  call check(sphstab_rs(sc, pi / 2, r1, s1) == SPHSTAB_OK, 'rs')
  call value('mode_r', r1)
  call value('mode_s', s1)
  st = sphstab_eigenvalues(sc, pi / 2, re, im, n)
  call check(st == SPHSTAB_OK .and. n == 3, 'eigenvalues, order 3')
  call value('mode_eigenvalue_2_re', re(2))
  call value('mode_eigenvalue_2_im', im(2))
  call check(sphstab_scene_get_params(sc, q) == SPHSTAB_OK, 'get_params')
  call check(q%h == p%h .and. q%rho0 == p%rho0 .and. q%dt == p%dt .and. q%form == p%form .and. &
             q%density == p%density .and. q%lattice == SPHSTAB_LATTICE_CHAIN .and. c_associated(q%kernel, p%kernel), &
             'get_params returns the fields (lattice resolved)')
  call test_end('a scene through the interfaces (values compared with sphstab-map --report)')

  ! -- batch calls = per-mode calls, bit for bit
  do i = 1, 40
    thetas(i) = pi * real(i, c_double) / 40
  end do
  call check(sphstab_growth_rate_n(sc, 40_c_size_t, thetas, 1_c_size_t, rates, 1_c_size_t) == SPHSTAB_OK, 'rate_n')
  call check(sphstab_eigenvalues_n(sc, 40_c_size_t, thetas, 1_c_size_t, re40, im40, 3_c_size_t) == SPHSTAB_OK, 'eig_n')
  do i = 1, 40
    call check(sphstab_growth_rate(sc, thetas(i), rates1(i)) == SPHSTAB_OK, 'rate')
    call check(sphstab_eigenvalues(sc, thetas(i), re, im, n) == SPHSTAB_OK, 'eig')
    call check(all(re == re40(:, i)) .and. all(im == im40(:, i)), 'eigenvalues_n = eigenvalues')
  end do
  call check(all(rates == rates1), 'growth_rate_n = growth_rate at 40 modes')
  ! A stride: every other mode into every other output.
  rates = -1
  call check(sphstab_growth_rate_n(sc, 20_c_size_t, thetas, 2_c_size_t, rates, 2_c_size_t) == SPHSTAB_OK, 'strided')
  call check(all(rates(1:40:2) == rates1(1:40:2)) .and. all(rates(2:40:2) == -1), 'strides in doubles')
  ! Many stress states in one call; K as an array or the scene's (c_null_ptr).
  do i = 1, 11
    rho0s(i) = 0.95d0 + 0.01d0 * real(i - 1, c_double)
    ks(i) = p%bulk_modulus
  end do
  call check(sphstab_growth_rate_materials(sc, [2.1d0], 11_c_size_t, rho0s, ks, 1_c_size_t, rm, 1_c_size_t) &
             == SPHSTAB_OK, 'materials with K')
  call check(sphstab_growth_rate_materials(sc, [2.1d0], 11_c_size_t, rho0s, c_null_ptr, 1_c_size_t, rm0, &
             1_c_size_t) == SPHSTAB_OK, 'materials with the scene''s K')
  call check(all(rm == rm0), 'K = c_null_ptr is the scene''s K')
  do i = 1, 11
    call check(sphstab_scene_set_material(sc, rho0s(i), p%bulk_modulus) == SPHSTAB_OK, 'set_material')
    st = sphstab_growth_rate(sc, 2.1d0, x)
    call check(st == SPHSTAB_OK .and. x == rm(i), 'materials = set_material')
  end do
  call check(sphstab_scene_set_material(sc, p%rho0, p%bulk_modulus) == SPHSTAB_OK, 'set_material back')
  ! 2D: hexagonal, summation; modes of two components.
  call sphstab_params_init(q)
  q%dim = 2
  q%lattice = SPHSTAB_LATTICE_HEXAGONAL
  q%density = SPHSTAB_DENSITY_SUMMATION
  q%h = 1.3d0
  q%alpha = 0.3d0
  q%epsilon = 0.01d0
  sc2 = sphstab_scene_alloc(q, st)
  call check(st == SPHSTAB_OK, '2D scene')
  do i = 1, 30
    modes(1, i) = 0.11d0 * real(i, c_double) - 1.7d0
    modes(2, i) = 3.3d0 - 0.2d0 * real(i, c_double)
  end do
  call check(sphstab_growth_rate_kn(sc2, 30_c_size_t, modes, 2_c_size_t, rk, 1_c_size_t) == SPHSTAB_OK, 'rate_kn')
  do i = 1, 30
    call check(sphstab_growth_rate_k(sc2, modes(:, i), rk1(i)) == SPHSTAB_OK, 'rate_k')
  end do
  call check(all(rk == rk1), 'growth_rate_kn = growth_rate_k at 30 wave vectors')
  call check(sphstab_max_growth_k(sc2, th2, rate) == SPHSTAB_OK, 'max_growth_k')
  st = sphstab_growth_rate_k(sc2, th2, x)
  call check(st == SPHSTAB_OK .and. x == rate, 'rate at the fastest wave vector')
  call test_end('batch calls = per-mode calls to the bit (1D, strided, stress states, 2D)')

  ! -- cells: every mode (c_null_ptr) and one mode (an array)
  call check(sphstab_cell_eval(sc, c_null_ptr, SPHSTAB_CELL_ALL, cell) == SPHSTAB_OK, 'cell, every mode')
  call check(cell%computed == SPHSTAB_CELL_ALL, 'computed')
  call check(cell%dt_max == dt_max .and. cell%criterion == crit .and. cell%rate == rate0 .and. &
             cell%theta(1) == theta0, 'cell = the searches (dt_max, criterion, fastest mode)')
  call check(cell%scene_verdict == SPHSTAB_STABLE .and. cell%verdict == SPHSTAB_CELL_STABLE, 'cell verdicts')
  call check(sphstab_cell_eval(sc, [pi / 2], SPHSTAB_CELL_ALL, cell1) == SPHSTAB_OK, 'cell, one mode')
  call check(cell1%theta(1) == pi / 2 .and. cell1%rate == rates1(20), 'one-mode cell: theta and rate')
  call value('mode_dt_max', cell1%dt_max)
  st = sphstab_cell_cost(p, c_null_ptr, SPHSTAB_CELL_ALL, x, y)
  call check(st == SPHSTAB_OK .and. x > 0 .and. y > 0, 'cell_cost, every mode')
  st = sphstab_cell_cost(p, [1.0d0], SPHSTAB_CELL_GROWTH, x, y)
  call check(st == SPHSTAB_OK .and. y > 0, 'cell_cost, one mode')
  st = sphstab_material_from_stress(sc, 0.013d0, 1.37d0, x, y)
  call check(st == SPHSTAB_OK .and. x > 0 .and. y > 0, 'material_from_stress')
  call value('material_rho0', x)
  call value('material_k', y)
  call test_end('map cells through the generic interfaces (c_null_ptr: every mode; an array: one mode)')

  ! -- kernels: info strings, the Gaussian of a cutoff, a kernel from a Fortran function
  call check(sphstab_kernel_count() == 8, 'eight kernels')
  call check(c_string(sphstab_kernel_name(sphstab_kernel_get(0_c_size_t))) == 'cubic', 'the first is cubic')
  call check(sphstab_kernel_get_info(p%kernel, info) == SPHSTAB_OK, 'info')
  call check(c_string(info%name) == 'quartic' .and. info%support == 2.5d0 .and. info%user == 0, 'quartic info')
  g = sphstab_kernel_gaussian_alloc(8.0d0, st)
  call check(st == SPHSTAB_OK .and. c_string(sphstab_kernel_name(g)) == 'gaussian-8', 'gaussian-8')
  call check(sphstab_odd_w2_sum(g, 2.2d0) > 0 .and. sphstab_odd_w2_sum(sphstab_kernel_find('gaussian' // c_null_char), &
             2.2d0) < 0, 'Sigma(2.2) positive at cutoff 8, negative at 3 (kernel.h)')
  call sphstab_kernel_free(g)
  g = sphstab_kernel_gaussian_alloc(0.5d0, st)
  call check(st == SPHSTAB_EDOM .and. .not. c_associated(g), 'cutoff 0.5 is EDOM')
  def%name = c_loc(kname)
  def%support = 2
  def%f = c_funloc(cubic_f)
  def%df = c_null_funptr
  def%d2f = c_null_funptr
  def%norm = 0
  def%data = c_null_ptr
  k = sphstab_kernel_alloc(def, st)
  call check(st == SPHSTAB_OK .and. c_associated(k), 'kernel_alloc from a Fortran function')
  call check(sphstab_kernel_get_info(k, info) == SPHSTAB_OK, 'its info')
  ! C_1 by quadrature to 1e-12 relative (kernel.h) against the exact 2/3.
  call check(abs(info%norm(1) - 2.0d0 / 3) <= 1d-12 * (2.0d0 / 3), 'C_1 = 2/3 to 1e-12')
  call check(c_string(info%name) == 'f-cubic' .and. info%user == 1 .and. info%numeric_df == 1, 'user kernel info')
  call check(sphstab_kernel_eval(k, 1_c_int, 0.37d0, 1.0d0, x, r1, s1) == SPHSTAB_OK, 'eval')
  st = sphstab_kernel_eval(sphstab_kernel_find('cubic' // c_null_char), 1_c_int, 0.37d0, 1.0d0, y, r1, s1)
  call check(st == SPHSTAB_OK .and. abs(x - y) <= 1d-12 * y, 'W(0.37) of the copy = the cubic''s to 1e-12')
  call sphstab_kernel_free(k)
  call test_end('kernels: names, info strings, the Gaussian of a cutoff, a kernel from a Fortran function')

  ! -- errors: status codes, messages and the offending field
  call sphstab_params_init(q)
  q%h = -1
  sc2 = sphstab_scene_alloc(q, st)
  call check(st == SPHSTAB_EDOM .and. .not. c_associated(sc2), 'h < 0: EDOM, no scene')
  call check(sphstab_params_check_field(q, field, reason) == SPHSTAB_EDOM, 'check_field')
  call check(c_string(field) == 'h', 'the field is h')
  call check(len(c_string(reason)) > 0, 'with a reason')
  st = sphstab_params_check_field(p, field, reason)
  call check(st == SPHSTAB_OK .and. .not. c_associated(field), 'no field when the parameters are good')
  call check(index(c_string(sphstab_strerror(SPHSTAB_EDOM)), 'argument outside its domain') == 1, 'strerror')
  q%h = 1
  q%form = 99
  st = sphstab_params_check_field(q, field, reason)
  call check(st == SPHSTAB_EINVAL .and. c_string(field) == 'form', 'an unknown form value is EINVAL on form')
  q%form = SPHSTAB_FORM_PAPER
  q%dim = 2
  q%density = SPHSTAB_DENSITY_NEIGHBOUR
  st = sphstab_params_check_field(q, field, reason)
  call check(st == SPHSTAB_ENOTSUP .and. c_string(field) == 'density', &
             'neighbour density in 2D is ENOTSUP, naming density')
  q%dim = 1
  call check(sphstab_growth_rate(sc, -1.0d0, x) == SPHSTAB_EDOM, 'theta < 0 in 1D: EDOM')
  call check(sphstab_cell_eval(sc, c_null_ptr, 256_c_int, cell) == SPHSTAB_EINVAL, 'unknown mask bits: EINVAL')
  call test_end('errors: statuses, strerror and the offending field from check_field')

  ! -- the integrator: a simulated eigenmode grows at the predicted rate
  !    (cubic, h/dx 1.3, strain -0.05, paper form; 1e-6 is tests/test_sim.c's
  !    tolerance for a 1e-10 dx eigenmode start)
  call sphstab_params_init(q)
  q%h = 1.3d0
  q%rho0 = 1.05d0
  n = 256
  sim = sphstab_sim_alloc(q, n, SPHSTAB_PERIODIC, st)
  call check(st == SPHSTAB_OK .and. sphstab_sim_size(sim) == n, 'sim_alloc')
  sc2 = sphstab_scene_alloc(q, st)
  call check(sphstab_max_growth(sc2, theta, rate) == SPHSTAB_OK, 'fastest mode')
  kk = nint(theta / (2 * pi) * real(n, c_double), c_size_t)
  x = 2 * pi * real(kk, c_double) / real(n, c_double)
  if (2 * kk == n) x = pi
  call check(sphstab_growth_rate(sc2, x, kmod) == SPHSTAB_OK, 'rate of the lattice mode')
  nsteps = int(log(1d4) / (kmod * q%dt), c_size_t) + 1
  allocate (rec(nsteps + 1))
  call check(sphstab_sim_set_eigenmode(sim, sc2, kk, 1d-10) == SPHSTAB_OK, 'set_eigenmode')
  st = sphstab_sim_record(sim, nsteps, SPHSTAB_RECORD_MODE_POSITION, kk, rec, done)
  call check(st == SPHSTAB_OK .and. done == nsteps, 'record')
  call check(sphstab_fit_growth(rec, nsteps + 1, q%dt, fit) == SPHSTAB_OK, 'fit_growth')
  call check(abs(fit%rate - kmod) <= 1d-6 * kmod, 'measured rate = predicted to 1e-6')
  call check(fit%first == 0 .and. fit%last == nsteps, 'the window is the whole run')
  call value('measured_rate', fit%rate)
  call value('predicted_rate', kmod)
  allocate (xi(n), v(n))
  do i = 1, n
    xi(i) = 1d-4 * sin(real(i, c_double))
    v(i) = 1d-4 * cos(real(3 * i, c_double))
  end do
  call check(sphstab_sim_set_state(sim, xi, v) == SPHSTAB_OK, 'set_state')
  xi = 0
  v = 0
  call check(sphstab_sim_get_state(sim, xi, v) == SPHSTAB_OK, 'get_state')
  j = 0
  do i = 1, n
    if (xi(i) /= 1d-4 * sin(real(i, c_double)) .or. v(i) /= 1d-4 * cos(real(3 * i, c_double))) j = j + 1
  end do
  call check(j == 0, 'set_state / get_state round trip')
  st = sphstab_sim_step(sim, 5_c_size_t)
  call check(st == SPHSTAB_OK .and. sphstab_sim_steps(sim) == 5, 'step')
  call sphstab_sim_free(sim)
  call sphstab_scene_free(sc2)
  ! 2D: a plane wave in, its amplitude out (sim.h: c = A cos p, s = -A sin p).
  call sphstab_params_init(q)
  q%dim = 2
  q%lattice = SPHSTAB_LATTICE_HEXAGONAL
  q%density = SPHSTAB_DENSITY_SUMMATION
  q%h = 1.3d0
  sim = sphstab_sim_alloc(q, 8_c_size_t, SPHSTAB_PERIODIC, st)
  call check(st == SPHSTAB_OK .and. sphstab_sim_size(sim) == 128 .and. sphstab_sim_dim(sim) == 2, '2D box')
  nwave = [1_c_long, 2_c_long]
  call check(sphstab_sim_add_wave(sim, nwave, [0.6d0, 0.8d0], 1d-4, 0.3d0, SPHSTAB_FIELD_POSITION) == SPHSTAB_OK, &
             'add_wave')
  call check(sphstab_sim_wave_amplitude(sim, nwave, [0.6d0, 0.8d0], SPHSTAB_FIELD_POSITION, x, y) == SPHSTAB_OK, &
             'wave_amplitude')
  call check(abs(x - 1d-4 * cos(0.3d0)) <= 1d-16 .and. abs(y + 1d-4 * sin(0.3d0)) <= 1d-16, 'the wave back to 1e-12')
  call sphstab_sim_free(sim)
  call test_end('the integrator: eigenmode growth within 1e-6 of the prediction, state round trip, a 2D wave')

  ! -- the integrator's fields: KDK's stored acceleration after set_state is
  !    a(x^0, v^{-1/2}, rho^0), the acceleration of the leapfrog's first step
  !    from the same state ((v^{1/2} - v^{-1/2}) / dt of a leapfrog run, equal
  !    up to the rounding of v + dt a: at most 2 eps (max|v| + dt max|a|) /
  !    dt); after one KDK step it is (v^{1/2} - v^{-1/2}) / dt of that step,
  !    and the synchronous velocity before it (v^{-1/2} + v^{1/2}) / 2
  !    (docs/api.md); set_field / get_field round trip; restart = set_state's
  !    a^{-1}; the leapfrog has no acceleration field (ENOTSUP)
  call sphstab_params_init(q)
  q%h = 1.3d0
  q%rho0 = 1.02d0
  q%alpha = 0.5d0
  q%epsilon = 0.01d0
  q%form = SPHSTAB_FORM_SYMMETRIC
  n = 64
  lf = sphstab_sim_alloc(q, n, SPHSTAB_PERIODIC, st)
  call check(st == SPHSTAB_OK, 'leapfrog sim_alloc')
  q%integrator = SPHSTAB_INTEGRATOR_KDK
  sim = sphstab_sim_alloc(q, n, SPHSTAB_PERIODIC, st)
  call check(st == SPHSTAB_OK, 'KDK sim_alloc')
  deallocate (xi, v)
  allocate (xi(n), v(n), a0(n), a1(n), v1(n), vs(n), w(n))
  do i = 1, n
    xi(i) = 1d-3 * sin(real(7 * i, c_double))
    v(i) = 1d-3 * cos(real(5 * i, c_double))
  end do
  call check(sphstab_sim_set_state(lf, xi, v) == SPHSTAB_OK .and. sphstab_sim_step(lf, 1_c_size_t) == SPHSTAB_OK, &
             'leapfrog step')
  call check(sphstab_sim_get_state(lf, w, v1) == SPHSTAB_OK, 'leapfrog get_state')
  a1 = (v1 - v) / q%dt
  call check(sphstab_sim_set_state(sim, xi, v) == SPHSTAB_OK, 'KDK set_state')
  call check(sphstab_sim_get_field(sim, SPHSTAB_FIELD_ACCELERATION, a0) == SPHSTAB_OK, 'get_field acceleration')
  x = 2 * epsilon(1d0) * (maxval(abs(v)) + q%dt * maxval(abs(a1))) / q%dt
  call check(maxval(abs(a0 - a1)) <= x .and. maxval(abs(a0)) > 1d-4, &
             "KDK's a^{-1} = the leapfrog's first acceleration")
  call value('kdk_acceleration_vs_leapfrog', maxval(abs(a0 - a1)))
  call check(sphstab_sim_synchronous_velocity(sim, vs) == SPHSTAB_OK, 'synchronous_velocity')
  call check(sphstab_sim_step(sim, 1_c_size_t) == SPHSTAB_OK, 'KDK step')
  call check(sphstab_sim_get_state(sim, w, v1) == SPHSTAB_OK, 'KDK get_state')
  call check(sphstab_sim_get_field(sim, SPHSTAB_FIELD_ACCELERATION, a1) == SPHSTAB_OK, 'get_field after the step')
  call check(maxval(abs(a1 - (v1 - v) / q%dt)) <= x, 'after a KDK step the stored acceleration is (v1 - v0) / dt')
  call check(maxval(abs(a1 - a0)) > 1d3 * x, 'the predicted velocity in the viscosity makes a^0 differ from a^{-1}')
  call check(maxval(abs(vs - (v + v1) / 2)) <= 2 * epsilon(1d0) * maxval(abs(v)) + q%dt * x, &
             'synchronous velocity = (v^{-1/2} + v^{1/2}) / 2')
  do i = 1, n
    w(i) = sin(real(3 * i, c_double))
  end do
  call check(sphstab_sim_set_field(sim, SPHSTAB_FIELD_ACCELERATION, w) == SPHSTAB_OK, 'set_field acceleration')
  call check(sphstab_sim_get_field(sim, SPHSTAB_FIELD_ACCELERATION, a1) == SPHSTAB_OK, 'get_field again')
  call check(all(a1 == w) .and. sphstab_sim_steps(sim) == 1, 'set_field / get_field round trip, the step count kept')
  call check(sphstab_sim_set_state(sim, xi, v) == SPHSTAB_OK, 'set_state again')
  w = 0
  call check(sphstab_sim_set_field(sim, SPHSTAB_FIELD_ACCELERATION, w) == SPHSTAB_OK, 'zero acceleration')
  call check(sphstab_sim_restart(sim) == SPHSTAB_OK, 'restart')
  call check(sphstab_sim_get_field(sim, SPHSTAB_FIELD_ACCELERATION, a1) == SPHSTAB_OK, 'get_field after restart')
  call check(all(a1 == a0), "restart gives set_state's a^{-1} bit for bit")
  call check(sphstab_sim_get_field(lf, SPHSTAB_FIELD_ACCELERATION, a1) == SPHSTAB_ENOTSUP, &
             'the leapfrog has no acceleration field: ENOTSUP')
  call check(sphstab_sim_get_field(sim, SPHSTAB_FIELD_HALF_POSITION, a1) == SPHSTAB_ENOTSUP, &
             'KDK has no half state: ENOTSUP')
  call sphstab_sim_free(sim)
  call sphstab_sim_free(lf)
  call test_end("the integrator's fields: KDK's acceleration against the leapfrog's step, restart, synchronous velocity")

  call sphstab_scene_free(sc)
end program test_calls
