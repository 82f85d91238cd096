! sphstab.f90: the Fortran 2003 module of sphstab: bind(C) interfaces of every public function, the structs and the constants.
!
! sphstab is a C99 library (include/sphstab.h; docs/api.md documents every
! function); this module lets Fortran call it directly, as FFTW's fftw3.f03
! does: use sphstab, then call the C names.  It holds interfaces, derived
! types and named constants only, no procedures, so a program needs no
! object code from it: compile this file with the program (its include
! file sphstab_api.inc beside it), or use the .mod that make install puts
! beside it (built by the same compiler), and link with -lsphstab
! (pkg-config --libs sphstab).  docs/fortran.md has the mapping from the C
! names and an example.
!
! Conventions of the mapping:
!   - handles (sphstab_scene *, sphstab_sim *, sphstab_kernel *) are
!     type(c_ptr), passed by value; a kernel of the table is
!     sphstab_kernel_find("cubic"//c_null_char);
!   - double, int, size_t, long and enum arguments are real(c_double),
!     integer(c_int), integer(c_size_t), integer(c_long) and
!     integer(c_int), by value (unsigned as integer(c_int));
!   - a pointer to one output value is a scalar intent(out) argument, a
!     pointer to several an assumed-size array x(*) (the C sizes apply: a
!     2D state is count x dim, particle-major, so x(1:dim) is particle 1);
!   - an argument that C allows to be NULL is required here (pass a
!     variable), except where NULL changes the meaning: sphstab_cell_eval
!     and sphstab_cell_cost take c_null_ptr or an array for theta, and
!     sphstab_growth_rate_materials c_null_ptr or an array for K (generic
!     interfaces over one C function each);
!   - strings returned by the library are type(c_ptr) to static C strings
!     (sphstab_strlen gives their length, see docs/fortran.md);
!   - the structs are interoperable mirrors (type, bind(c)) without default
!     initialisation: sphstab_params_init sets the C defaults.
!
! What mirrors the headers (the types, enumerators, parameters and the
! interfaces of the C functions) is generated from them by tools/bindgen.py
! (make bindings) into sphstab_api.inc; tests/test_fortran.sh fails while
! that file is not what the generator makes of the headers, and if a size,
! offset or kind differs from the C struct's, if a constant's value
! differs, or if an interface's argument kinds differ from the header's
! prototype.  This file holds what the headers do not declare.
module sphstab
  use, intrinsic :: iso_c_binding
  implicit none

  include 'sphstab_api.inc'

  interface
    ! The length of a C string (C's strlen), for the strings the library returns.
    function sphstab_strlen(s) bind(C, name="strlen")
      import
      type(c_ptr), value :: s
      integer(c_size_t) :: sphstab_strlen
    end function
  end interface
end module sphstab
