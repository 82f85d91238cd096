! sphstab.f90: the Fortran 2003 module of sphstab: bind(C) interfaces of every public function, the structs and the constants.
!
! sphstab is a C99 library (include/sphstab.h; docs/api.md documents every
! function); this module lets Fortran call it directly, as FFTW's fftw3.f03
! does: use sphstab, then call the C names.  It holds interfaces, derived
! types and named constants only, no procedures, so a program needs no
! object code from it: compile this file with the program, or use the .mod
! that make install puts beside it (built by the same compiler), and link
! with -lsphstab (pkg-config --libs sphstab).  docs/fortran.md has the
! mapping from the C names and an example.
!
! Conventions of the mapping:
!   - handles (sphstab_scene *, sphstab_sim *, sphstab_kernel *) are
!     type(c_ptr), passed by value; a kernel of the table is
!     sphstab_kernel_find("cubic"//c_null_char);
!   - double, int, size_t and enum arguments are real(c_double),
!     integer(c_int), integer(c_size_t) and integer(c_int), by value;
!   - a pointer to one output value is a scalar intent(out) argument, a
!     pointer to several an assumed-size array x(*) (the C sizes apply: a
!     2D state is count x dim, particle-major, so x(1:dim) is particle 1);
!   - an argument that C allows to be NULL is required here (pass a
!     variable), except where NULL changes the meaning: sphstab_cell_eval
!     and sphstab_cell_cost take c_null_ptr or an array for theta, and
!     sphstab_growth_rate_materials c_null_ptr or an array for K (generic
!     interfaces over one C function each);
!   - strings returned by the library are type(c_ptr) to static C strings
!     (sphstab_strlen gives their length, see docs/fortran.md).
! The structs are interoperable mirrors (type, bind(c)) of the C structs;
! tests/test_fortran.sh fails if a size, offset or kind differs from the C
! struct's, if a constant's value differs, or if an interface's argument
! kinds differ from the header's prototype.
module sphstab
  use, intrinsic :: iso_c_binding
  implicit none

  ! status.h: the version and the status codes
  character(len=*), parameter :: SPHSTAB_VERSION = "0.2.0"
  integer(c_int), parameter :: SPHSTAB_VERSION_MAJOR = 0
  integer(c_int), parameter :: SPHSTAB_VERSION_MINOR = 2
  integer(c_int), parameter :: SPHSTAB_VERSION_PATCH = 0
  enum, bind(c)
    enumerator :: SPHSTAB_OK = 0, SPHSTAB_EINVAL, SPHSTAB_EDOM, SPHSTAB_ENOMEM, SPHSTAB_ENOTSUP, &
                  SPHSTAB_ENOCONV, SPHSTAB_EBLOWUP
  end enum

  ! kernel.h
  integer(c_int), parameter :: SPHSTAB_KERNEL_SAMPLES = 1024
  integer(c_long), parameter :: SPHSTAB_KERNEL_QUAD_MAX_CALLS = 10000_c_long
  integer(c_long), parameter :: SPHSTAB_KERNEL_ALLOC_MAX_CALLS = &
    41_c_long * SPHSTAB_KERNEL_SAMPLES + 3_c_long * SPHSTAB_KERNEL_QUAD_MAX_CALLS
  real(c_double), parameter :: SPHSTAB_GAUSSIAN_CUTOFF_MIN = 1.0_c_double
  real(c_double), parameter :: SPHSTAB_GAUSSIAN_CUTOFF_MAX = 26.0_c_double

  type, bind(c) :: sphstab_kernel_info
    type(c_ptr) :: name
    type(c_ptr) :: description
    real(c_double) :: support
    real(c_double) :: norm(3)
    real(c_double) :: norm_abserr(3)
    integer(c_size_t) :: nbreak
    type(c_ptr) :: breaks
    integer(c_int) :: edge_continuous
    integer(c_int) :: user
    integer(c_int) :: numeric_df
    integer(c_int) :: numeric_d2f
  end type

  ! A user kernel: f, df, d2f are c_funloc of bind(C) functions
  ! real(c_double) function f(q, data) with q value and data type(c_ptr),
  ! value (c_null_funptr for df, d2f: numerical); name a NUL-terminated
  ! string (c_loc of a character array), copied.
  type, bind(c) :: sphstab_kernel_def
    type(c_ptr) :: name
    real(c_double) :: support
    type(c_funptr) :: f
    type(c_funptr) :: df
    type(c_funptr) :: d2f
    real(c_double) :: norm(3)
    type(c_ptr) :: data
  end type

  ! analysis.h
  enum, bind(c)
    enumerator :: SPHSTAB_FORM_PAPER = 0, SPHSTAB_FORM_ASYMMETRIC, SPHSTAB_FORM_SYMMETRIC, &
                  SPHSTAB_FORM_DIFFERENCE
  end enum
  enum, bind(c)
    enumerator :: SPHSTAB_DENSITY_NEIGHBOUR = 0, SPHSTAB_DENSITY_SUMMATION, SPHSTAB_DENSITY_CONTINUITY
  end enum
  enum, bind(c)
    enumerator :: SPHSTAB_LATTICE_DEFAULT = 0, SPHSTAB_LATTICE_CHAIN, SPHSTAB_LATTICE_SQUARE, &
                  SPHSTAB_LATTICE_HEXAGONAL, SPHSTAB_LATTICE_CUBIC, SPHSTAB_LATTICE_BCC, &
                  SPHSTAB_LATTICE_FCC, SPHSTAB_LATTICE_COUNT
  end enum
  enum, bind(c)
    enumerator :: SPHSTAB_EOS_LINEAR = 0, SPHSTAB_EOS_TAIT, SPHSTAB_EOS_POLYTROPE, SPHSTAB_EOS_COUNT
  end enum
  enum, bind(c)
    enumerator :: SPHSTAB_INTEGRATOR_LEAPFROG = 0, SPHSTAB_INTEGRATOR_KDK, SPHSTAB_INTEGRATOR_PEC, &
                  SPHSTAB_INTEGRATOR_COUNT
  end enum
  enum, bind(c)
    enumerator :: SPHSTAB_STABLE = 0, SPHSTAB_MARGINAL, SPHSTAB_UNSTABLE
  end enum
  enum, bind(c)
    enumerator :: SPHSTAB_AXIS_H_OVER_DX = 0, SPHSTAB_AXIS_STRAIN, SPHSTAB_AXIS_AS_EPSILON, &
                  SPHSTAB_AXIS_BACKGROUND_PRESSURE, SPHSTAB_AXIS_DT, SPHSTAB_AXIS_COUNT
  end enum

  ! sphstab_params: set its defaults with sphstab_params_init (the C
  ! defaults; this type has no default initialisation of its own).
  type, bind(c) :: sphstab_params
    type(c_ptr) :: kernel
    integer(c_int) :: dim
    real(c_double) :: dx, h, mass, rho0
    real(c_double) :: bulk_modulus
    real(c_double) :: alpha, epsilon
    real(c_double) :: dt
    integer(c_int) :: form
    integer(c_int) :: density
    integer(c_int) :: lattice
    real(c_double) :: as_epsilon, as_epsilon_c
    real(c_double) :: as_n
    real(c_double) :: as_dp
    integer(c_int) :: as_frozen
    real(c_double) :: xsph_epsilon
    integer(c_int) :: eos
    real(c_double) :: gamma
    real(c_double) :: background_pressure
    integer(c_int) :: integrator
  end type

  ! sim.h
  enum, bind(c)
    enumerator :: SPHSTAB_PERIODIC = 0, SPHSTAB_FIXED_ENDS
  end enum
  enum, bind(c)
    enumerator :: SPHSTAB_VISC_ALWAYS = 0, SPHSTAB_VISC_APPROACH
  end enum
  enum, bind(c)
    enumerator :: SPHSTAB_FIELD_POSITION = 0, SPHSTAB_FIELD_VELOCITY, SPHSTAB_FIELD_DENSITY, &
                  SPHSTAB_FIELD_ACCELERATION, SPHSTAB_FIELD_HALF_POSITION, SPHSTAB_FIELD_HALF_VELOCITY, &
                  SPHSTAB_FIELD_HALF_DENSITY, SPHSTAB_FIELD_COUNT
  end enum
  enum, bind(c)
    enumerator :: SPHSTAB_RECORD_VELOCITY = 0, SPHSTAB_RECORD_DISPLACEMENT, SPHSTAB_RECORD_MODE_POSITION, &
                  SPHSTAB_RECORD_MODE_VELOCITY
  end enum

  ! fit.h
  type, bind(c) :: sphstab_growth_fit
    real(c_double) :: factor
    real(c_double) :: rate
    real(c_double) :: rate_stderr
    integer(c_size_t) :: first, last
    real(c_double) :: max_dev
  end type

  ! map.h
  enum, bind(c)
    enumerator :: SPHSTAB_CELL_STABLE = 0, SPHSTAB_CELL_MARGINAL, SPHSTAB_CELL_UNSTABLE_DT, &
                  SPHSTAB_CELL_UNSTABLE, SPHSTAB_CELL_COUNT
  end enum
  integer(c_int), parameter :: SPHSTAB_CELL_VERDICT = 1
  integer(c_int), parameter :: SPHSTAB_CELL_DT_MAX = 2
  integer(c_int), parameter :: SPHSTAB_CELL_CRITERION = 4
  integer(c_int), parameter :: SPHSTAB_CELL_GROWTH = 8
  integer(c_int), parameter :: SPHSTAB_MAX_ORDER = 14
  integer(c_int), parameter :: SPHSTAB_CELL_ALL = 15

  ! computed is C's unsigned: the masks above fit in its sign-free range.
  type, bind(c) :: sphstab_cell
    integer(c_int) :: computed
    integer(c_int) :: verdict
    integer(c_int) :: scene_verdict
    real(c_double) :: dt_max
    real(c_double) :: criterion
    integer(c_int) :: criterion_sign
    real(c_double) :: theta(3)
    real(c_double) :: rate
  end type

  interface
    ! status.h
    function sphstab_strerror(status) bind(C, name="sphstab_strerror")
      import
      integer(c_int), value :: status
      type(c_ptr) :: sphstab_strerror
    end function
    ! The length of a C string (C's strlen), for the strings the library returns.
    function sphstab_strlen(s) bind(C, name="strlen")
      import
      type(c_ptr), value :: s
      integer(c_size_t) :: sphstab_strlen
    end function
    ! kernel.h
    function sphstab_kernel_count() bind(C, name="sphstab_kernel_count")
      import
      integer(c_size_t) :: sphstab_kernel_count
    end function
    function sphstab_kernel_get(i) bind(C, name="sphstab_kernel_get")
      import
      integer(c_size_t), value :: i
      type(c_ptr) :: sphstab_kernel_get
    end function
    function sphstab_kernel_find(name) bind(C, name="sphstab_kernel_find")
      import
      character(kind=c_char), intent(in) :: name(*)
      type(c_ptr) :: sphstab_kernel_find
    end function
    function sphstab_kernel_name(k) bind(C, name="sphstab_kernel_name")
      import
      type(c_ptr), value :: k
      type(c_ptr) :: sphstab_kernel_name
    end function
    function sphstab_kernel_support(k) bind(C, name="sphstab_kernel_support")
      import
      type(c_ptr), value :: k
      real(c_double) :: sphstab_kernel_support
    end function
    function sphstab_kernel_get_info(k, info) bind(C, name="sphstab_kernel_get_info")
      import
      type(c_ptr), value :: k
      type(sphstab_kernel_info), intent(out) :: info
      integer(c_int) :: sphstab_kernel_get_info
    end function
    function sphstab_kernel_eval(k, dim, u, h, w, dw, d2w) bind(C, name="sphstab_kernel_eval")
      import
      type(c_ptr), value :: k
      integer(c_int), value :: dim
      real(c_double), value :: u
      real(c_double), value :: h
      real(c_double), intent(out) :: w
      real(c_double), intent(out) :: dw
      real(c_double), intent(out) :: d2w
      integer(c_int) :: sphstab_kernel_eval
    end function
    function sphstab_odd_w2_sum(k, h_over_dx) bind(C, name="sphstab_odd_w2_sum")
      import
      type(c_ptr), value :: k
      real(c_double), value :: h_over_dx
      real(c_double) :: sphstab_odd_w2_sum
    end function
    function sphstab_kernel_alloc(def, status) bind(C, name="sphstab_kernel_alloc")
      import
      type(sphstab_kernel_def), intent(in) :: def
      integer(c_int), intent(out) :: status
      type(c_ptr) :: sphstab_kernel_alloc
    end function
    subroutine sphstab_kernel_free(k) bind(C, name="sphstab_kernel_free")
      import
      type(c_ptr), value :: k
    end subroutine
    function sphstab_kernel_gaussian_alloc(cutoff, status) &
        bind(C, name="sphstab_kernel_gaussian_alloc")
      import
      real(c_double), value :: cutoff
      integer(c_int), intent(out) :: status
      type(c_ptr) :: sphstab_kernel_gaussian_alloc
    end function
    function sphstab_h_from_support_radius(k, support_radius) &
        bind(C, name="sphstab_h_from_support_radius")
      import
      type(c_ptr), value :: k
      real(c_double), value :: support_radius
      real(c_double) :: sphstab_h_from_support_radius
    end function
    function sphstab_h_from_dehnen_aly(k, dim, h_dehnen_aly) &
        bind(C, name="sphstab_h_from_dehnen_aly")
      import
      type(c_ptr), value :: k
      integer(c_int), value :: dim
      real(c_double), value :: h_dehnen_aly
      real(c_double) :: sphstab_h_from_dehnen_aly
    end function
    ! analysis.h: parameters and scenes
    subroutine sphstab_params_init(p) bind(C, name="sphstab_params_init")
      import
      type(sphstab_params), intent(out) :: p
    end subroutine
    function sphstab_params_check(p) bind(C, name="sphstab_params_check")
      import
      type(sphstab_params), intent(in) :: p
      integer(c_int) :: sphstab_params_check
    end function
    function sphstab_params_check_field(p, field, reason) bind(C, name="sphstab_params_check_field")
      import
      type(sphstab_params), intent(in) :: p
      type(c_ptr), intent(out) :: field
      type(c_ptr), intent(out) :: reason
      integer(c_int) :: sphstab_params_check_field
    end function
    function sphstab_scene_alloc(p, status) bind(C, name="sphstab_scene_alloc")
      import
      type(sphstab_params), intent(in) :: p
      integer(c_int), intent(out) :: status
      type(c_ptr) :: sphstab_scene_alloc
    end function
    subroutine sphstab_scene_free(sc) bind(C, name="sphstab_scene_free")
      import
      type(c_ptr), value :: sc
    end subroutine
    function sphstab_scene_set_params(sc, p) bind(C, name="sphstab_scene_set_params")
      import
      type(c_ptr), value :: sc
      type(sphstab_params), intent(in) :: p
      integer(c_int) :: sphstab_scene_set_params
    end function
    function sphstab_scene_get_params(sc, p) bind(C, name="sphstab_scene_get_params")
      import
      type(c_ptr), value :: sc
      type(sphstab_params), intent(out) :: p
      integer(c_int) :: sphstab_scene_get_params
    end function
    function sphstab_scene_set_material(sc, rho0, bulk_modulus) &
        bind(C, name="sphstab_scene_set_material")
      import
      type(c_ptr), value :: sc
      real(c_double), value :: rho0
      real(c_double), value :: bulk_modulus
      integer(c_int) :: sphstab_scene_set_material
    end function
    function sphstab_scene_set_threads(sc, threads) bind(C, name="sphstab_scene_set_threads")
      import
      type(c_ptr), value :: sc
      integer(c_int), value :: threads
      integer(c_int) :: sphstab_scene_set_threads
    end function
    function sphstab_scene_threads(sc) bind(C, name="sphstab_scene_threads")
      import
      type(c_ptr), value :: sc
      integer(c_int) :: sphstab_scene_threads
    end function
    function sphstab_scene_density(sc) bind(C, name="sphstab_scene_density")
      import
      type(c_ptr), value :: sc
      real(c_double) :: sphstab_scene_density
    end function
    function sphstab_scene_stress(sc) bind(C, name="sphstab_scene_stress")
      import
      type(c_ptr), value :: sc
      real(c_double) :: sphstab_scene_stress
    end function
    function sphstab_scene_sound_speed(sc) bind(C, name="sphstab_scene_sound_speed")
      import
      type(c_ptr), value :: sc
      real(c_double) :: sphstab_scene_sound_speed
    end function
    function sphstab_scene_shells(sc) bind(C, name="sphstab_scene_shells")
      import
      type(c_ptr), value :: sc
      integer(c_size_t) :: sphstab_scene_shells
    end function
    function sphstab_scene_dim(sc) bind(C, name="sphstab_scene_dim")
      import
      type(c_ptr), value :: sc
      integer(c_size_t) :: sphstab_scene_dim
    end function
    function sphstab_scene_order(sc) bind(C, name="sphstab_scene_order")
      import
      type(c_ptr), value :: sc
      integer(c_size_t) :: sphstab_scene_order
    end function
    function sphstab_scene_lattice(sc) bind(C, name="sphstab_scene_lattice")
      import
      type(c_ptr), value :: sc
      integer(c_int) :: sphstab_scene_lattice
    end function
    ! analysis.h: one mode, 1D
    function sphstab_rs(sc, theta, r, s) bind(C, name="sphstab_rs")
      import
      type(c_ptr), value :: sc
      real(c_double), value :: theta
      real(c_double), intent(out) :: r
      real(c_double), intent(out) :: s
      integer(c_int) :: sphstab_rs
    end function
    function sphstab_s_roundoff(sc, theta, bound) bind(C, name="sphstab_s_roundoff")
      import
      type(c_ptr), value :: sc
      real(c_double), value :: theta
      real(c_double), intent(out) :: bound
      integer(c_int) :: sphstab_s_roundoff
    end function
    function sphstab_amplification(sc, theta, a, n) bind(C, name="sphstab_amplification")
      import
      type(c_ptr), value :: sc
      real(c_double), value :: theta
      real(c_double), intent(out) :: a(*)
      integer(c_size_t), intent(out) :: n
      integer(c_int) :: sphstab_amplification
    end function
    function sphstab_eigenvalues(sc, theta, re, im, n) bind(C, name="sphstab_eigenvalues")
      import
      type(c_ptr), value :: sc
      real(c_double), value :: theta
      real(c_double), intent(out) :: re(*)
      real(c_double), intent(out) :: im(*)
      integer(c_size_t), intent(out) :: n
      integer(c_int) :: sphstab_eigenvalues
    end function
    function sphstab_growth_factor(sc, theta, factor) bind(C, name="sphstab_growth_factor")
      import
      type(c_ptr), value :: sc
      real(c_double), value :: theta
      real(c_double), intent(out) :: factor
      integer(c_int) :: sphstab_growth_factor
    end function
    function sphstab_growth_rate(sc, theta, rate) bind(C, name="sphstab_growth_rate")
      import
      type(c_ptr), value :: sc
      real(c_double), value :: theta
      real(c_double), intent(out) :: rate
      integer(c_int) :: sphstab_growth_rate
    end function
    function sphstab_growth_semidiscrete(sc, theta, rate) &
        bind(C, name="sphstab_growth_semidiscrete")
      import
      type(c_ptr), value :: sc
      real(c_double), value :: theta
      real(c_double), intent(out) :: rate
      integer(c_int) :: sphstab_growth_semidiscrete
    end function
    ! analysis.h: one wave vector theta(dim), every dimension
    function sphstab_rs_k(sc, theta, r, s) bind(C, name="sphstab_rs_k")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(in) :: theta(*)
      real(c_double), intent(out) :: r(*)
      real(c_double), intent(out) :: s(*)
      integer(c_int) :: sphstab_rs_k
    end function
    function sphstab_amplification_k(sc, theta, a, n) bind(C, name="sphstab_amplification_k")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(in) :: theta(*)
      real(c_double), intent(out) :: a(*)
      integer(c_size_t), intent(out) :: n
      integer(c_int) :: sphstab_amplification_k
    end function
    function sphstab_eigenvalues_k(sc, theta, re, im, n) bind(C, name="sphstab_eigenvalues_k")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(in) :: theta(*)
      real(c_double), intent(out) :: re(*)
      real(c_double), intent(out) :: im(*)
      integer(c_size_t), intent(out) :: n
      integer(c_int) :: sphstab_eigenvalues_k
    end function
    function sphstab_growth_factor_k(sc, theta, factor) bind(C, name="sphstab_growth_factor_k")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(in) :: theta(*)
      real(c_double), intent(out) :: factor
      integer(c_int) :: sphstab_growth_factor_k
    end function
    function sphstab_growth_rate_k(sc, theta, rate) bind(C, name="sphstab_growth_rate_k")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(in) :: theta(*)
      real(c_double), intent(out) :: rate
      integer(c_int) :: sphstab_growth_rate_k
    end function
    function sphstab_growth_semidiscrete_k(sc, theta, rate) &
        bind(C, name="sphstab_growth_semidiscrete_k")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(in) :: theta(*)
      real(c_double), intent(out) :: rate
      integer(c_int) :: sphstab_growth_semidiscrete_k
    end function
    ! analysis.h: many modes per call (strides in doubles)
    function sphstab_rs_n(sc, count, theta, theta_stride, r, s, out_stride) &
        bind(C, name="sphstab_rs_n")
      import
      type(c_ptr), value :: sc
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: theta(*)
      integer(c_size_t), value :: theta_stride
      real(c_double), intent(out) :: r(*)
      real(c_double), intent(out) :: s(*)
      integer(c_size_t), value :: out_stride
      integer(c_int) :: sphstab_rs_n
    end function
    function sphstab_growth_rate_n(sc, count, theta, theta_stride, rate, rate_stride) &
        bind(C, name="sphstab_growth_rate_n")
      import
      type(c_ptr), value :: sc
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: theta(*)
      integer(c_size_t), value :: theta_stride
      real(c_double), intent(out) :: rate(*)
      integer(c_size_t), value :: rate_stride
      integer(c_int) :: sphstab_growth_rate_n
    end function
    function sphstab_growth_factor_n(sc, count, theta, theta_stride, factor, factor_stride) &
        bind(C, name="sphstab_growth_factor_n")
      import
      type(c_ptr), value :: sc
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: theta(*)
      integer(c_size_t), value :: theta_stride
      real(c_double), intent(out) :: factor(*)
      integer(c_size_t), value :: factor_stride
      integer(c_int) :: sphstab_growth_factor_n
    end function
    function sphstab_growth_semidiscrete_n(sc, count, theta, theta_stride, rate, rate_stride) &
        bind(C, name="sphstab_growth_semidiscrete_n")
      import
      type(c_ptr), value :: sc
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: theta(*)
      integer(c_size_t), value :: theta_stride
      real(c_double), intent(out) :: rate(*)
      integer(c_size_t), value :: rate_stride
      integer(c_int) :: sphstab_growth_semidiscrete_n
    end function
    function sphstab_eigenvalues_n(sc, count, theta, theta_stride, re, im, out_stride) &
        bind(C, name="sphstab_eigenvalues_n")
      import
      type(c_ptr), value :: sc
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: theta(*)
      integer(c_size_t), value :: theta_stride
      real(c_double), intent(out) :: re(*)
      real(c_double), intent(out) :: im(*)
      integer(c_size_t), value :: out_stride
      integer(c_int) :: sphstab_eigenvalues_n
    end function
    function sphstab_rs_kn(sc, count, theta, theta_stride, r, s, out_stride) &
        bind(C, name="sphstab_rs_kn")
      import
      type(c_ptr), value :: sc
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: theta(*)
      integer(c_size_t), value :: theta_stride
      real(c_double), intent(out) :: r(*)
      real(c_double), intent(out) :: s(*)
      integer(c_size_t), value :: out_stride
      integer(c_int) :: sphstab_rs_kn
    end function
    function sphstab_growth_rate_kn(sc, count, theta, theta_stride, rate, rate_stride) &
        bind(C, name="sphstab_growth_rate_kn")
      import
      type(c_ptr), value :: sc
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: theta(*)
      integer(c_size_t), value :: theta_stride
      real(c_double), intent(out) :: rate(*)
      integer(c_size_t), value :: rate_stride
      integer(c_int) :: sphstab_growth_rate_kn
    end function
    function sphstab_growth_semidiscrete_kn(sc, count, theta, theta_stride, rate, rate_stride) &
        bind(C, name="sphstab_growth_semidiscrete_kn")
      import
      type(c_ptr), value :: sc
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: theta(*)
      integer(c_size_t), value :: theta_stride
      real(c_double), intent(out) :: rate(*)
      integer(c_size_t), value :: rate_stride
      integer(c_int) :: sphstab_growth_semidiscrete_kn
    end function
    function sphstab_eigenvalues_kn(sc, count, theta, theta_stride, re, im, out_stride) &
        bind(C, name="sphstab_eigenvalues_kn")
      import
      type(c_ptr), value :: sc
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: theta(*)
      integer(c_size_t), value :: theta_stride
      real(c_double), intent(out) :: re(*)
      real(c_double), intent(out) :: im(*)
      integer(c_size_t), value :: out_stride
      integer(c_int) :: sphstab_eigenvalues_kn
    end function
  end interface
  interface sphstab_growth_rate_materials
    ! The one mode theta over count stress states; k: an array of K, or c_null_ptr for the scene's K.
    function sphstab_growth_rate_materials_k(sc, theta, count, rho0, k, stride, rate, rate_stride) &
        bind(C, name="sphstab_growth_rate_materials")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(in) :: theta(*)
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: rho0(*)
      real(c_double), intent(in) :: k(*)
      integer(c_size_t), value :: stride
      real(c_double), intent(out) :: rate(*)
      integer(c_size_t), value :: rate_stride
      integer(c_int) :: sphstab_growth_rate_materials_k
    end function
    function sphstab_growth_rate_materials_scene_k(sc, theta, count, rho0, k, stride, rate, rate_stride) &
        bind(C, name="sphstab_growth_rate_materials")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(in) :: theta(*)
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: rho0(*)
      type(c_ptr), value :: k
      integer(c_size_t), value :: stride
      real(c_double), intent(out) :: rate(*)
      integer(c_size_t), value :: rate_stride
      integer(c_int) :: sphstab_growth_rate_materials_scene_k
    end function
  end interface
  interface
    ! analysis.h: searches over all modes
    function sphstab_criterion(sc, crit) bind(C, name="sphstab_criterion")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(out) :: crit
      integer(c_int) :: sphstab_criterion
    end function
    function sphstab_dt_max(sc, dt) bind(C, name="sphstab_dt_max")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(out) :: dt
      integer(c_int) :: sphstab_dt_max
    end function
    function sphstab_max_growth(sc, theta, rate) bind(C, name="sphstab_max_growth")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(out) :: theta
      real(c_double), intent(out) :: rate
      integer(c_int) :: sphstab_max_growth
    end function
    function sphstab_max_growth_k(sc, theta, rate) bind(C, name="sphstab_max_growth_k")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(out) :: theta(*)
      real(c_double), intent(out) :: rate
      integer(c_int) :: sphstab_max_growth_k
    end function
    function sphstab_stability(sc, verdict, dt_max) bind(C, name="sphstab_stability")
      import
      type(c_ptr), value :: sc
      integer(c_int), intent(out) :: verdict
      real(c_double), intent(out) :: dt_max
      integer(c_int) :: sphstab_stability
    end function
    function sphstab_stable_intervals(p, axis, lo, hi, bounds, cap, n) &
        bind(C, name="sphstab_stable_intervals")
      import
      type(sphstab_params), intent(in) :: p
      integer(c_int), value :: axis
      real(c_double), value :: lo
      real(c_double), value :: hi
      real(c_double), intent(out) :: bounds(*)
      integer(c_size_t), value :: cap
      integer(c_size_t), intent(out) :: n
      integer(c_int) :: sphstab_stable_intervals
    end function
    ! sim.h: the integrator
    function sphstab_sim_alloc(p, n, b, status) bind(C, name="sphstab_sim_alloc")
      import
      type(sphstab_params), intent(in) :: p
      integer(c_size_t), value :: n
      integer(c_int), value :: b
      integer(c_int), intent(out) :: status
      type(c_ptr) :: sphstab_sim_alloc
    end function
    subroutine sphstab_sim_free(sim) bind(C, name="sphstab_sim_free")
      import
      type(c_ptr), value :: sim
    end subroutine
    function sphstab_sim_min_size(p, b, n) bind(C, name="sphstab_sim_min_size")
      import
      type(sphstab_params), intent(in) :: p
      integer(c_int), value :: b
      integer(c_size_t), intent(out) :: n
      integer(c_int) :: sphstab_sim_min_size
    end function
    function sphstab_sim_set_state(sim, xi, v) bind(C, name="sphstab_sim_set_state")
      import
      type(c_ptr), value :: sim
      real(c_double), intent(in) :: xi(*)
      real(c_double), intent(in) :: v(*)
      integer(c_int) :: sphstab_sim_set_state
    end function
    function sphstab_sim_get_state(sim, xi, v) bind(C, name="sphstab_sim_get_state")
      import
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: xi(*)
      real(c_double), intent(out) :: v(*)
      integer(c_int) :: sphstab_sim_get_state
    end function
    function sphstab_sim_step(sim, nsteps) bind(C, name="sphstab_sim_step")
      import
      type(c_ptr), value :: sim
      integer(c_size_t), value :: nsteps
      integer(c_int) :: sphstab_sim_step
    end function
    function sphstab_sim_time(sim) bind(C, name="sphstab_sim_time")
      import
      type(c_ptr), value :: sim
      real(c_double) :: sphstab_sim_time
    end function
    function sphstab_sim_size(sim) bind(C, name="sphstab_sim_size")
      import
      type(c_ptr), value :: sim
      integer(c_size_t) :: sphstab_sim_size
    end function
    function sphstab_sim_dim(sim) bind(C, name="sphstab_sim_dim")
      import
      type(c_ptr), value :: sim
      integer(c_size_t) :: sphstab_sim_dim
    end function
    function sphstab_sim_steps(sim) bind(C, name="sphstab_sim_steps")
      import
      type(c_ptr), value :: sim
      integer(c_size_t) :: sphstab_sim_steps
    end function
    function sphstab_sim_rebuilds(sim) bind(C, name="sphstab_sim_rebuilds")
      import
      type(c_ptr), value :: sim
      integer(c_size_t) :: sphstab_sim_rebuilds
    end function
    function sphstab_sim_is_held(sim, i) bind(C, name="sphstab_sim_is_held")
      import
      type(c_ptr), value :: sim
      integer(c_size_t), value :: i
      integer(c_int) :: sphstab_sim_is_held
    end function
    function sphstab_sim_get_density(sim, rho) bind(C, name="sphstab_sim_get_density")
      import
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: rho(*)
      integer(c_int) :: sphstab_sim_get_density
    end function
    function sphstab_sim_set_density(sim, rho) bind(C, name="sphstab_sim_set_density")
      import
      type(c_ptr), value :: sim
      real(c_double), intent(in) :: rho(*)
      integer(c_int) :: sphstab_sim_set_density
    end function
    function sphstab_sim_set_viscosity(sim, mode) bind(C, name="sphstab_sim_set_viscosity")
      import
      type(c_ptr), value :: sim
      integer(c_int), value :: mode
      integer(c_int) :: sphstab_sim_set_viscosity
    end function
    function sphstab_sim_restart(sim) bind(C, name="sphstab_sim_restart")
      import
      type(c_ptr), value :: sim
      integer(c_int) :: sphstab_sim_restart
    end function
    function sphstab_sim_synchronous_velocity(sim, v) bind(C, name="sphstab_sim_synchronous_velocity")
      import
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: v(*)
      integer(c_int) :: sphstab_sim_synchronous_velocity
    end function
    function sphstab_sim_get_field(sim, f, out) bind(C, name="sphstab_sim_get_field")
      import
      type(c_ptr), value :: sim
      integer(c_int), value :: f
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: sphstab_sim_get_field
    end function
    function sphstab_sim_set_field(sim, f, in) bind(C, name="sphstab_sim_set_field")
      import
      type(c_ptr), value :: sim
      integer(c_int), value :: f
      real(c_double), intent(in) :: in(*)
      integer(c_int) :: sphstab_sim_set_field
    end function
    function sphstab_sim_momentum(sim) bind(C, name="sphstab_sim_momentum")
      import
      type(c_ptr), value :: sim
      real(c_double) :: sphstab_sim_momentum
    end function
    function sphstab_sim_momentum_k(sim, p) bind(C, name="sphstab_sim_momentum_k")
      import
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: p(*)
      integer(c_int) :: sphstab_sim_momentum_k
    end function
    function sphstab_sim_sites(sim, x) bind(C, name="sphstab_sim_sites")
      import
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: x(*)
      integer(c_int) :: sphstab_sim_sites
    end function
    function sphstab_sim_box(sim, length) bind(C, name="sphstab_sim_box")
      import
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: length(*)
      integer(c_int) :: sphstab_sim_box
    end function
    ! sim.h: perturbations and measurement
    function sphstab_sim_add_mode(sim, k, amplitude, phase, field) &
        bind(C, name="sphstab_sim_add_mode")
      import
      type(c_ptr), value :: sim
      integer(c_size_t), value :: k
      real(c_double), value :: amplitude
      real(c_double), value :: phase
      integer(c_int), value :: field
      integer(c_int) :: sphstab_sim_add_mode
    end function
    function sphstab_sim_kick(sim, i, dv) bind(C, name="sphstab_sim_kick")
      import
      type(c_ptr), value :: sim
      integer(c_size_t), value :: i
      real(c_double), value :: dv
      integer(c_int) :: sphstab_sim_kick
    end function
    function sphstab_sim_set_eigenmode(sim, scene, k, amplitude) &
        bind(C, name="sphstab_sim_set_eigenmode")
      import
      type(c_ptr), value :: sim
      type(c_ptr), value :: scene
      integer(c_size_t), value :: k
      real(c_double), value :: amplitude
      integer(c_int) :: sphstab_sim_set_eigenmode
    end function
    function sphstab_sim_mode_amplitude(sim, k, field, c, s) &
        bind(C, name="sphstab_sim_mode_amplitude")
      import
      type(c_ptr), value :: sim
      integer(c_size_t), value :: k
      integer(c_int), value :: field
      real(c_double), intent(out) :: c
      real(c_double), intent(out) :: s
      integer(c_int) :: sphstab_sim_mode_amplitude
    end function
    function sphstab_sim_add_wave(sim, nwave, e, amplitude, phase, f) &
        bind(C, name="sphstab_sim_add_wave")
      import
      type(c_ptr), value :: sim
      integer(c_long), intent(in) :: nwave(*)
      real(c_double), intent(in) :: e(*)
      real(c_double), value :: amplitude
      real(c_double), value :: phase
      integer(c_int), value :: f
      integer(c_int) :: sphstab_sim_add_wave
    end function
    function sphstab_sim_wave_amplitude(sim, nwave, e, f, c, s) &
        bind(C, name="sphstab_sim_wave_amplitude")
      import
      type(c_ptr), value :: sim
      integer(c_long), intent(in) :: nwave(*)
      real(c_double), intent(in) :: e(*)
      integer(c_int), value :: f
      real(c_double), intent(out) :: c
      real(c_double), intent(out) :: s
      integer(c_int) :: sphstab_sim_wave_amplitude
    end function
    function sphstab_sim_set_eigenmode_k(sim, scene, nwave, amplitude) &
        bind(C, name="sphstab_sim_set_eigenmode_k")
      import
      type(c_ptr), value :: sim
      type(c_ptr), value :: scene
      integer(c_long), intent(in) :: nwave(*)
      real(c_double), value :: amplitude
      integer(c_int) :: sphstab_sim_set_eigenmode_k
    end function
    function sphstab_sim_record(sim, nsteps, what, index, out, done) &
        bind(C, name="sphstab_sim_record")
      import
      type(c_ptr), value :: sim
      integer(c_size_t), value :: nsteps
      integer(c_int), value :: what
      integer(c_size_t), value :: index
      real(c_double), intent(out) :: out(*)
      integer(c_size_t), intent(out) :: done
      integer(c_int) :: sphstab_sim_record
    end function
    ! fit.h
    function sphstab_fit_growth(a, n, dt, fit) bind(C, name="sphstab_fit_growth")
      import
      real(c_double), intent(in) :: a(*)
      integer(c_size_t), value :: n
      real(c_double), value :: dt
      type(sphstab_growth_fit), intent(out) :: fit
      integer(c_int) :: sphstab_fit_growth
    end function
    function sphstab_fit_recurrence(a, first, last, twoB, c) bind(C, name="sphstab_fit_recurrence")
      import
      real(c_double), intent(in) :: a(*)
      integer(c_size_t), value :: first
      integer(c_size_t), value :: last
      real(c_double), intent(out) :: twoB
      real(c_double), intent(out) :: c
      integer(c_int) :: sphstab_fit_recurrence
    end function
    ! map.h
    function sphstab_material_from_stress(sc, stress, sound_speed, rho0, bulk_modulus) &
        bind(C, name="sphstab_material_from_stress")
      import
      type(c_ptr), value :: sc
      real(c_double), value :: stress
      real(c_double), value :: sound_speed
      real(c_double), intent(out) :: rho0
      real(c_double), intent(out) :: bulk_modulus
      integer(c_int) :: sphstab_material_from_stress
    end function
    function sphstab_long_wave_speed(sc, speed) bind(C, name="sphstab_long_wave_speed")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(out) :: speed
      integer(c_int) :: sphstab_long_wave_speed
    end function
    function sphstab_h_over_dx_limit(k) bind(C, name="sphstab_h_over_dx_limit")
      import
      type(c_ptr), value :: k
      real(c_double) :: sphstab_h_over_dx_limit
    end function
  end interface
  interface sphstab_cell_eval
    ! A cell at every mode (theta = c_null_ptr) or at the one mode theta(dim).
    function sphstab_cell_eval_mode(sc, theta, what, cell) bind(C, name="sphstab_cell_eval")
      import
      type(c_ptr), value :: sc
      real(c_double), intent(in) :: theta(*)
      integer(c_int), value :: what
      type(sphstab_cell), intent(out) :: cell
      integer(c_int) :: sphstab_cell_eval_mode
    end function
    function sphstab_cell_eval_all(sc, theta, what, cell) bind(C, name="sphstab_cell_eval")
      import
      type(c_ptr), value :: sc
      type(c_ptr), value :: theta
      integer(c_int), value :: what
      type(sphstab_cell), intent(out) :: cell
      integer(c_int) :: sphstab_cell_eval_all
    end function
  end interface
  interface sphstab_cell_cost
    ! The work estimate for theta = c_null_ptr (every mode) or one mode theta(dim).
    function sphstab_cell_cost_mode(p, theta, what, plan, cell) bind(C, name="sphstab_cell_cost")
      import
      type(sphstab_params), intent(in) :: p
      real(c_double), intent(in) :: theta(*)
      integer(c_int), value :: what
      real(c_double), intent(out) :: plan
      real(c_double), intent(out) :: cell
      integer(c_int) :: sphstab_cell_cost_mode
    end function
    function sphstab_cell_cost_all(p, theta, what, plan, cell) bind(C, name="sphstab_cell_cost")
      import
      type(sphstab_params), intent(in) :: p
      type(c_ptr), value :: theta
      integer(c_int), value :: what
      real(c_double), intent(out) :: plan
      real(c_double), intent(out) :: cell
      integer(c_int) :: sphstab_cell_cost_all
    end function
  end interface
end module sphstab
