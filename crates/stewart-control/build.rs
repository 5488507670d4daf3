//! Clarabel's SDP cones call BLAS and LAPACK. Link static builds of them,
//! so that a library with this crate in it depends on nothing beyond the
//! operating system's own libraries (libc, libm and libgcc_s on Linux;
//! kernel32, msvcrt and the other system DLLs on Windows).
//!
//! Where they come from depends on the target being built, not the host:
//! - Linux: Debian's static reference BLAS and LAPACK (`netlib-static`, the
//!   default) or serial OpenBLAS (`openblas-static`), found where the
//!   target's C compiler finds libraries (`cc -print-file-name`), so no
//!   path is written here; `STEWART_LAPACK_DIR`, `STEWART_BLAS_DIR` and
//!   `STEWART_GCC_LIB_DIR` override the search.
//! - Windows (x86_64-pc-windows-gnu): no system library exists, so the
//!   `netlib-src` crate builds LAPACK 3's reference source with cmake and
//!   the MinGW-w64 Fortran compiler (Clarabel's `sdp-netlib` feature, on for
//!   this target in Cargo.toml);
//!   here only its Fortran runtime is added, statically.

use std::path::{Path, PathBuf};
use std::process::Command;

fn main() {
    for var in [
        "STEWART_BLAS_DIR",
        "STEWART_LAPACK_DIR",
        "STEWART_GCC_LIB_DIR",
    ] {
        println!("cargo:rerun-if-env-changed={var}");
    }
    // An xerbla that neither prints nor stops, ahead of LAPACK's own (see
    // csrc/xerbla.c and `blas::KEEP_QUIET_XERBLA`).
    println!("cargo:rerun-if-changed=csrc/xerbla.c");
    cc::Build::new()
        .file("csrc/xerbla.c")
        .compile("stewart_xerbla");
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    if os == "windows" {
        println!("cargo:rerun-if-changed=csrc/gfortran_concat.c");
        cc::Build::new()
            .file("csrc/gfortran_concat.c")
            .compile("stewart_gfortran_concat");
        static_fortran_runtime_only(&["gfortran", "quadmath", "winpthread"]);
        return;
    }
    if cfg!(feature = "openblas-static") {
        let dir = library_dir("STEWART_BLAS_DIR", "openblas-serial/libopenblas.a")
            .unwrap_or_else(|| missing("libopenblas.a", "libopenblas-serial-dev"));
        link(&dir, "openblas");
    } else if cfg!(feature = "netlib-static") {
        let lapack = library_dir("STEWART_LAPACK_DIR", "liblapack.a")
            .unwrap_or_else(|| missing("liblapack.a", "liblapack-dev"));
        let blas = library_dir("STEWART_BLAS_DIR", "libblas.a")
            .unwrap_or_else(|| missing("libblas.a", "libblas-dev"));
        // LAPACK first: it calls into BLAS.
        link(&lapack, "lapack");
        link(&blas, "blas");
    } else {
        panic!("enable one of the features openblas-static, netlib-static");
    }
    link_fortran_runtime(&["gfortran", "quadmath"]);
}

/// The Fortran runtime of the target's compiler, linked statically.
fn link_fortran_runtime(libs: &[&str]) {
    for lib in libs {
        link(&runtime_dir(lib), lib);
    }
}

/// Windows: netlib-src asks for `-lgfortran` as a DLL. A directory that
/// holds only the static archives of the runtime, searched before the
/// compiler's own (where libgfortran.dll.a lies), makes that request find
/// the static one, so the FMU can never import libgfortran-5.dll. With
/// `csrc/gfortran_concat.c` it takes nothing from it today.
fn static_fortran_runtime_only(libs: &[&str]) {
    let copies = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR")).join("static-runtime");
    std::fs::create_dir_all(&copies).expect("OUT_DIR");
    for lib in libs {
        let file = format!("lib{lib}.a");
        std::fs::copy(runtime_dir(lib).join(&file), copies.join(&file))
            .unwrap_or_else(|e| panic!("copy {file}: {e}"));
    }
    println!("cargo:rustc-link-search=native={}", copies.display());
}

fn runtime_dir(lib: &str) -> PathBuf {
    let file = format!("lib{lib}.a");
    library_dir("STEWART_GCC_LIB_DIR", &file).unwrap_or_else(|| {
        missing(
            &file,
            "libgfortran-12-dev, or gfortran-mingw-w64-x86-64-posix for Windows",
        )
    })
}

fn link(dir: &Path, lib: &str) {
    println!("cargo:rustc-link-search=native={}", dir.display());
    println!("cargo:rustc-link-lib=static={lib}");
}

fn missing(file: &str, package: &str) -> ! {
    panic!("{file} not found for this target: run scripts/setup.sh (Debian package {package}), or name its directory in STEWART_LAPACK_DIR / STEWART_BLAS_DIR / STEWART_GCC_LIB_DIR")
}

/// The directory of `file`: from the environment override `var` when set,
/// else wherever the target's C compiler finds it.
fn library_dir(var: &str, file: &str) -> Option<PathBuf> {
    if let Ok(dir) = std::env::var(var) {
        let dir = PathBuf::from(dir);
        let name = Path::new(file).file_name()?;
        return dir.join(name).exists().then_some(dir);
    }
    let compiler = cc::Build::new().get_compiler();
    let out = Command::new(compiler.path())
        .arg(format!("-print-file-name={file}"))
        .output()
        .ok()?;
    let found = PathBuf::from(String::from_utf8(out.stdout).ok()?.trim());
    // The compiler echoes the bare name back when it finds nothing.
    if !found.is_absolute() {
        return None;
    }
    // Through Debian's alternatives link to the library's own directory.
    found.canonicalize().ok()?.parent().map(Path::to_path_buf)
}
