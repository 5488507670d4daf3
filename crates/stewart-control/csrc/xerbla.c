/* LAPACK's error handler for an invalid argument, in place of the reference
 * xerbla.f: that one WRITEs to the Fortran unit 6 and STOPs the process,
 * which would pull gfortran's I/O runtime into the FMU library and could end
 * the importer's process. Here it does nothing: the routine then returns
 * with info < 0, which Clarabel reports as a solver error. */
#include <stddef.h>

void xerbla_(const char *routine, const int *info, size_t routine_len) {
    (void)routine;
    (void)info;
    (void)routine_len;
}
