# CMake toolchain for the Windows build of LAPACK (netlib-src, through
# .cargo/config.toml): Debian's MinGW-w64 compilers with posix threads.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR AMD64)
set(CMAKE_C_COMPILER x86_64-w64-mingw32-gcc-posix)
set(CMAKE_Fortran_COMPILER x86_64-w64-mingw32-gfortran-posix)
set(CMAKE_RC_COMPILER x86_64-w64-mingw32-windres)
set(CMAKE_FIND_ROOT_PATH /usr/x86_64-w64-mingw32)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# Clarabel calls real BLAS and LAPACK only (single precision too, from the
# C library it builds beside its Rust one): no complex routines.
set(BUILD_COMPLEX OFF CACHE BOOL "Clarabel calls no complex routine")
set(BUILD_COMPLEX16 OFF CACHE BOOL "Clarabel calls no complex routine")

# netlib-src (as Clarabel enables it) also asks for CBLAS, LAPACKE and
# LAPACK's test-matrix library, and links them by name. Clarabel calls the
# Fortran interface alone, and LAPACK 3.9's LAPACKE does not compile with
# MinGW-w64 (its Windows branch forces a complex struct that
# lapacke_cgesvdq.c casts to an integer). So none of the three is built;
# each name gets an empty archive in the install tree instead, and the
# link takes nothing from it. Only in the LAPACK project itself (which is
# given LAPACKE_WITH_TMG), not in CMake's compiler checks.
if(DEFINED LAPACKE_WITH_TMG AND CMAKE_INSTALL_PREFIX)
  set(CBLAS OFF CACHE BOOL "Clarabel calls the Fortran interface" FORCE)
  set(LAPACKE_WITH_TMG OFF CACHE BOOL "Clarabel calls the Fortran interface" FORCE)
  foreach(unused cblas lapacke tmglib)
    file(WRITE "${CMAKE_INSTALL_PREFIX}/lib/lib${unused}.a" "!<arch>\n")
  endforeach()
endif()
