//! The dissertation's controllers (chapter 4), plain Rust with no FMI in
//! them, and the LMI layer they are synthesized with ([`lmi`], Clarabel's
//! SDP cone). This is the only crate that links Clarabel and BLAS/LAPACK.

pub mod control;
pub mod lmi;
