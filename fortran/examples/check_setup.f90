! check_setup.f90: is this SPH setup stable?  The verdict, dt_max and the fastest mode of a scene, from Fortran.
!
! Usage: check_setup [KERNEL [H_OVER_DX [STRAIN [ALPHA]]]]
!   defaults: cubic 1.3 -0.01 0 (the paper's scene in tension, h = 1.3 dx)
! Units: dx = 1, mass = 1, K = 1, dt = 0.1 (sphstab_params_init), the
! neighbour-volume density, so rho = m/dx = 1 and rho0 = 1 - strain.
! A bad argument is refused with the library's reason and the offending
! field (sphstab_params_check_field); exit status 2 then.
! Build: gfortran sphstab.f90 check_setup.f90 $(pkg-config --libs sphstab)
program check_setup
  use sphstab
  implicit none
  type(sphstab_params) :: p
  type(c_ptr) :: sc, field, reason
  integer(c_int) :: st, verdict, k
  real(c_double) :: hdx, strain, alpha, crit, dt_max, theta, rate
  character(len=64) :: kname

  kname = "cubic"
  hdx = 1.3d0
  strain = -0.01d0
  alpha = 0
  if (command_argument_count() > 4) call usage()
  if (command_argument_count() >= 1) call get_command_argument(1, kname)
  if (command_argument_count() >= 2) hdx = number(2)
  if (command_argument_count() >= 3) strain = number(3)
  if (command_argument_count() >= 4) alpha = number(4)

  call sphstab_params_init(p)
  ! The kernel's name as the library reads it (any case), with its near miss when unknown.
  if (sphstab_enum_find(SPHSTAB_ENUM_KERNEL, trim(kname) // c_null_char, k) /= SPHSTAB_OK) then
    field = sphstab_enum_suggest(SPHSTAB_ENUM_KERNEL, trim(kname) // c_null_char, 0_c_size_t)
    if (c_associated(field)) then
      write (0, '(5a)') 'check_setup: unknown kernel "', trim(kname), '"; did you mean "', c_string(field), '"?'
    else
      write (0, '(3a)') 'check_setup: unknown kernel "', trim(kname), '"'
    end if
    stop 2
  end if
  p%kernel = sphstab_kernel_get(int(k, c_size_t))
  p%h = hdx * p%dx
  p%rho0 = (1 - strain) * p%mass / p%dx
  p%alpha = alpha
  sc = sphstab_scene_alloc(p, st)
  if (.not. c_associated(sc)) then
    if (sphstab_params_check_field(p, field, reason) /= SPHSTAB_OK) then
      write (0, '(5a)') 'check_setup: ', c_string(field), ': ', c_string(reason), ' (' // &
        c_string(sphstab_strerror(st)) // ')'
    else
      write (0, '(2a)') 'check_setup: ', c_string(sphstab_strerror(st))
    end if
    stop 2
  end if
  call check(sphstab_criterion(sc, crit))
  call check(sphstab_stability(sc, verdict, dt_max))
  call check(sphstab_max_growth(sc, theta, rate))
  write (*, '(a,a,a,f0.3,a,f7.4)') 'kernel ', trim(kname), ', h/dx ', hdx, ', strain ', strain
  write (*, '(a,es24.16)') 'criterion: ', crit
  write (*, '(2a)') 'verdict: ', c_string(sphstab_enum_name(SPHSTAB_ENUM_VERDICT, verdict))
  write (*, '(a,es24.16)') 'dt_max: ', dt_max
  write (*, '(a,es24.16,a,es24.16)') 'fastest mode: theta ', theta, ' rate ', rate
  call sphstab_scene_free(sc)

contains

  ! The Fortran string of a static C string the library returned.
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

  subroutine check(status)
    integer(c_int), intent(in) :: status
    if (status /= SPHSTAB_OK) then
      write (0, '(2a)') 'check_setup: ', c_string(sphstab_strerror(status))
      stop 1
    end if
  end subroutine

  function number(i) result(x)
    integer, intent(in) :: i
    real(c_double) :: x
    character(len=64) :: arg
    integer :: ios
    call get_command_argument(i, arg)
    read (arg, *, iostat=ios) x
    if (ios /= 0) then
      write (0, '(3a)') 'check_setup: not a number: "', trim(arg), '"'
      call usage()
    end if
  end function

  subroutine usage()
    write (0, '(a)') 'usage: check_setup [KERNEL [H_OVER_DX [STRAIN [ALPHA]]]]'
    stop 2
  end subroutine
end program check_setup
