#!/usr/bin/env bash
# Installs everything the build and the tests need on a fresh machine.
# Idempotent: safe to run before every build.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"

need_apt=()
# libclang-dev: bindgen in the `fmi` crate (fmi-sys) used by the Rust master and tests.
dpkg -s libclang-dev >/dev/null 2>&1 || need_apt+=(libclang-dev)
# Static reference BLAS and LAPACK and the static Fortran runtime: Clarabel's
# SDP cones need BLAS/LAPACK, linked into the controller's FMU library
# (crates/stewart-control/build.rs).
for p in libblas-dev liblapack-dev libgfortran-12-dev; do
  dpkg -s "$p" >/dev/null 2>&1 || need_apt+=("$p")
done
# Intel TBB's runtime: Ecos's native library (ecospy, fmu-test/test_ecos.py) links it.
dpkg -s libtbb12 >/dev/null 2>&1 || need_apt+=(libtbb12)
# The font the main job's plots are drawn with (src/report/plots.rs).
dpkg -s fonts-dejavu-core >/dev/null 2>&1 || need_apt+=(fonts-dejavu-core)
# The Windows build (docs/platforms.md): MinGW-w64 C and Fortran compilers
# with posix threads (Rust's std and LAPACK's gfortran runtime agree on
# winpthread), cmake for LAPACK's source build, wine to run the Windows
# tests. binutils-mingw-w64 (objdump for the DLL's import and export tables)
# comes with the compiler.
for p in gcc-mingw-w64-x86-64-posix gfortran-mingw-w64-x86-64-posix cmake wine64; do
  dpkg -s "$p" >/dev/null 2>&1 || need_apt+=("$p")
done
# binutils (nm, readelf) for the exported-symbol test; usually present.
command -v nm >/dev/null 2>&1 || need_apt+=(binutils)
if [ ${#need_apt[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${need_apt[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${need_apt[@]}" >/dev/null
fi

# Rust's standard library for the Windows target.
if ! rustup target list --installed 2>/dev/null | grep -qx x86_64-pc-windows-gnu; then
  echo "setup: adding the rustup target x86_64-pc-windows-gnu"
  rustup target add x86_64-pc-windows-gnu
fi

# Python venv for fmu-test (fmpy pinned in fmu-test/requirements.txt).
venv="$here/.venv"
req="$here/fmu-test/requirements.txt"
stamp="$venv/.requirements.sha"
want="$(sha256sum "$req" | cut -d' ' -f1)"
if [ ! -x "$venv/bin/python" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "setup: creating Python venv in $venv"
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check -r "$req"
  echo "$want" > "$stamp"
fi
