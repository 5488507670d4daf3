/* gfortran's string concatenation (A // B), the one routine of the Fortran
 * runtime that the reference LAPACK as Clarabel calls it needs (ILAENV's
 * option strings and the like). Windows only: there, taking it from
 * libgfortran.a drags in the runtime's error reporting and with it Fortran
 * I/O and libquadmath. The same semantics as libgfortran's concat_string:
 * DEST (length DESTLEN) gets S1 then S2, cut to DESTLEN, padded with
 * blanks. */
#include <stddef.h>
#include <string.h>

void _gfortran_concat_string(size_t destlen, char *dest, size_t len1, const char *s1, size_t len2,
                             const char *s2) {
    if (len1 >= destlen) {
        memcpy(dest, s1, destlen);
        return;
    }
    memcpy(dest, s1, len1);
    dest += len1;
    destlen -= len1;
    if (len2 >= destlen) {
        memcpy(dest, s2, destlen);
        return;
    }
    memcpy(dest, s2, len2);
    memset(dest + len2, ' ', destlen - len2);
}
