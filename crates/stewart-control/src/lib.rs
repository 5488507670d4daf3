//! The dissertation's controllers (chapter 4), plain Rust with no FMI in
//! them, and the LMI layer they are synthesized with ([`lmi`], Clarabel's
//! SDP cone). This is the only crate that links Clarabel and BLAS/LAPACK.

pub mod control;
pub mod lmi;

/// The quiet LAPACK error handler of `csrc/xerbla.c`, kept by this
/// reference. It makes the linker take it from this crate's archive before
/// it reaches LAPACK's own `xerbla.f`, which writes to Fortran unit 6 and
/// stops the process (and pulls gfortran's I/O runtime into the FMU): on
/// Windows LAPACK's archive comes after this crate's on the link line.
mod quiet_xerbla {
    extern "C" {
        fn xerbla_(routine: *const u8, info: *const i32, routine_len: usize);
    }

    #[used]
    static KEEP_QUIET_XERBLA: unsafe extern "C" fn(*const u8, *const i32, usize) = xerbla_;
}

/// Windows: gfortran's string concatenation of `csrc/gfortran_concat.c`,
/// kept the same way, so LAPACK takes it from here and not from
/// libgfortran.a (see build.rs).
#[cfg(windows)]
mod fortran_concat {
    extern "C" {
        fn _gfortran_concat_string(
            destlen: usize,
            dest: *mut u8,
            len1: usize,
            s1: *const u8,
            len2: usize,
            s2: *const u8,
        );
    }

    #[used]
    static KEEP_CONCAT: unsafe extern "C" fn(usize, *mut u8, usize, *const u8, usize, *const u8) =
        _gfortran_concat_string;
}
