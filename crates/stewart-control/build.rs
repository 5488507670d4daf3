//! Clarabel's SDP cones call BLAS and LAPACK. Link a static build of them,
//! so that a library with this crate in it depends on nothing beyond libc,
//! libm and libgcc_s. Which one is a cargo feature (see Cargo.toml).

use std::path::Path;

const GCC: &str = "/usr/lib/gcc/x86_64-linux-gnu/12";
const MULTIARCH: &str = "/usr/lib/x86_64-linux-gnu";

fn require(dir: &str, lib: &str, package: &str) {
    if !Path::new(dir).join(lib).exists() {
        panic!("{dir}/{lib} not found: run scripts/setup.sh (Debian package {package})");
    }
}

fn link(dir: &str, lib: &str) {
    println!("cargo:rustc-link-search=native={dir}");
    println!("cargo:rustc-link-lib=static={lib}");
}

fn main() {
    println!("cargo:rerun-if-env-changed=STEWART_BLAS_DIR");
    println!("cargo:rerun-if-env-changed=STEWART_GCC_LIB_DIR");
    let gcc = std::env::var("STEWART_GCC_LIB_DIR").unwrap_or_else(|_| GCC.into());
    // OpenBLAS when asked for: the feature is additive over the default.
    if cfg!(feature = "openblas-static") {
        let dir = std::env::var("STEWART_BLAS_DIR")
            .unwrap_or_else(|_| format!("{MULTIARCH}/openblas-serial"));
        require(&dir, "libopenblas.a", "libopenblas-serial-dev");
        link(&dir, "openblas");
    } else if cfg!(feature = "netlib-static") {
        let blas = format!("{MULTIARCH}/blas");
        let lapack = format!("{MULTIARCH}/lapack");
        require(&lapack, "liblapack.a", "liblapack-dev");
        require(&blas, "libblas.a", "libblas-dev");
        // Before LAPACK's own: an xerbla that neither prints nor stops.
        println!("cargo:rerun-if-changed=csrc/xerbla.c");
        cc::Build::new()
            .file("csrc/xerbla.c")
            .compile("stewart_xerbla");
        // LAPACK first: it calls into BLAS.
        link(&lapack, "lapack");
        link(&blas, "blas");
    } else {
        panic!("enable one of the features openblas-static, netlib-static");
    }
    require(&gcc, "libgfortran.a", "libgfortran-12-dev");
    link(&gcc, "gfortran");
    link(&gcc, "quadmath");
}
