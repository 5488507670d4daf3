"""The shared libraries, linux64 and win64: exported symbols, dependencies,
repeated loading."""

import pathlib
import re
import subprocess
import zipfile

import pytest

from conftest import ROOT

FMI2_FUNCTIONS = """fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate
fmi2FreeInstance fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode
fmi2Terminate fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal
fmi2SetInteger fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate
fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
fmi2GetDirectionalDerivative fmi2EnterEventMode fmi2NewDiscreteStates
fmi2EnterContinuousTimeMode fmi2CompletedIntegratorStep fmi2SetTime fmi2SetContinuousStates
fmi2GetDerivatives fmi2GetEventIndicators fmi2GetContinuousStates
fmi2GetNominalsOfContinuousStates fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus
fmi2GetBooleanStatus fmi2GetStringStatus""".split()

ALLOWED = ("linux-vdso", "libc.so", "libm.so", "libgcc_s.so", "libpthread.so", "libdl.so", "ld-linux")


@pytest.fixture(params=["plant", "base", "controller", "ship", "ship_deck"])
def unpacked(request, plant, base, controller, ship, ship_deck):
    return {"plant": plant, "base": base, "controller": controller, "ship": ship, "ship_deck": ship_deck}[request.param]


def library(u):
    ident = u.md.coSimulation.modelIdentifier
    return f"{u.dir}/binaries/linux64/{ident}.so"


def dll(u):
    ident = u.md.coSimulation.modelIdentifier
    return f"{u.dir}/binaries/win64/{ident}.dll"


# The DLLs a win64 FMU may import: Windows' own (kernel32, ntdll, the C
# runtime msvcrt that every Windows ships, and the system DLLs Rust's
# standard library names). No MinGW runtime (libgcc_s_seh-1, libgfortran-5,
# libquadmath-0, libwinpthread-1): those are linked statically.
WINDOWS_DLLS = {
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "userenv.dll",
    "ws2_32.dll",
    "dbghelp.dll",
    "user32.dll",
    "advapi32.dll",
    "bcryptprimitives.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
}


def pe_tables(path):
    """(imported DLL names, exported function names) of a PE DLL, from
    MinGW-w64's objdump."""
    out = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", path], capture_output=True, text=True, check=True).stdout
    imports = {m.group(1).lower() for m in re.finditer(r"DLL Name: (\S+)", out)}
    table = out.split("[Ordinal/Name Pointer] Table", 1)
    assert len(table) == 2, f"{path}: no export table"
    exports = set()
    for line in table[1].splitlines()[1:]:
        m = re.match(r"\s*\[\s*\d+\]\s+(?:\+base\[\s*\d+\]\s+\w+\s+)?(\S+)", line)
        if not m:
            break
        exports.add(m.group(1))
    return imports, exports


def test_the_dll_exports_exactly_the_fmi2_functions(unpacked):
    _, exports = pe_tables(dll(unpacked))
    assert exports == set(FMI2_FUNCTIONS)


def test_the_dll_imports_only_windows_own_libraries(unpacked):
    imports, _ = pe_tables(dll(unpacked))
    assert "kernel32.dll" in imports, imports
    assert imports <= WINDOWS_DLLS, sorted(imports - WINDOWS_DLLS)


def test_the_dll_is_a_stripped_64_bit_windows_dll(unpacked):
    out = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", dll(unpacked)], capture_output=True, text=True, check=True).stdout
    header = out.split("Time/Date", 1)[0]
    assert "file format pei-x86-64" in header, header
    flags = header.split("Characteristics", 1)[1].splitlines()
    assert "\tDLL" in flags and "\tsymbols stripped" in flags, flags


def test_exports_exactly_the_fmi2_functions(unpacked):
    out = subprocess.run(["nm", "-D", "--defined-only", library(unpacked)], capture_output=True, text=True, check=True)
    names = {line.split()[-1] for line in out.stdout.splitlines() if line.strip()}
    assert names == set(FMI2_FUNCTIONS)


def test_depends_only_on_system_libraries(unpacked):
    out = subprocess.run(["ldd", library(unpacked)], capture_output=True, text=True, check=True)
    for line in out.stdout.splitlines():
        lib = line.strip().split()[0].rsplit("/", 1)[-1]
        assert lib.startswith(ALLOWED), f"unexpected dependency: {line.strip()}"


# Symbols of the SDP solver and of BLAS/LAPACK: only the controller may
# carry them; the plant and the deck motion solve no LMI.
SOLVER_SYMBOLS = ("dgemm", "dpotrf", "dsyevr", "clarabel", "openblas", "gfortran")


@pytest.mark.parametrize("name", ["plant", "base", "ship", "ship_deck"])
def test_only_the_controller_links_the_solver_and_blas(name, plant, base, ship, ship_deck):
    u = {"plant": plant, "base": base, "ship": ship, "ship_deck": ship_deck}[name]
    out = subprocess.run(["nm", library(u)], capture_output=True, text=True, check=True)
    found = [line for line in out.stdout.splitlines() if any(s in line.lower() for s in SOLVER_SYMBOLS)]
    assert not found, found[:5]


def test_the_controller_carries_the_solver(controller):
    out = subprocess.run(["nm", library(controller)], capture_output=True, text=True, check=True)
    assert "clarabel" in out.stdout and "dsyevr_" in out.stdout


# The reference BLAS and LAPACK objects that keep writable static data
# (Fortran SAVE variables: dlacon's reverse-communication state, CBLAS's
# globals). The controller solves its LMIs without a lock, from as many
# threads as the master uses, so none of them may be linked into it.
# dlaruv's one data symbol is its DATA table of multipliers, which it only
# reads (LAPACK's dlaruv.f), so it is allowed.
STATIC_LIBS = ("/usr/lib/x86_64-linux-gnu/lapack/liblapack.a", "/usr/lib/x86_64-linux-gnu/blas/libblas.a")
READ_ONLY_TABLES = {"dlaruv_"}


def stateful_blas_functions():
    """Functions defined in an object of the static BLAS/LAPACK that also
    defines data or bss symbols."""
    stateful = set()
    for lib in STATIC_LIBS:
        out = subprocess.run(["nm", "-A", lib], capture_output=True, text=True, check=True).stdout
        objects = {}
        for line in out.splitlines():
            where, _, rest = line.rpartition(":")
            fields = rest.split()
            if len(fields) >= 2:
                objects.setdefault(where, []).append((fields[-2], fields[-1]))
        for symbols in objects.values():
            if any(kind in "bBdD" for kind, _ in symbols):
                stateful |= {name for kind, name in symbols if kind == "T"}
    return stateful


def test_the_controller_links_no_blas_routine_with_static_state(controller):
    stateful = stateful_blas_functions()
    assert "dlacon_" in stateful and "dlaruv_" in stateful, "the scan of the static libraries found nothing"
    out = subprocess.run(["nm", library(controller)], capture_output=True, text=True, check=True).stdout
    linked = {line.split()[-1] for line in out.splitlines() if line.split()[-2:-1] in (["t"], ["T"])}
    assert "dgemm_" in linked
    assert not (linked & stateful) - READ_ONLY_TABLES, sorted(linked & stateful)


# The win64 DLL's BLAS and LAPACK: LAPACK 3.9's reference source compiled
# by MinGW-w64 gfortran (netlib-src, through Clarabel's sdp-netlib).
WIN64_NETLIB = ROOT / "target" / "x86_64-pc-windows-gnu" / "release" / "build"


def mingw_archive_symbols(lib):
    """Per archive member: its (kind, name) symbols, from MinGW's nm."""
    out = subprocess.run(["x86_64-w64-mingw32-nm", "-A", str(lib)], capture_output=True, text=True, check=True).stdout
    members = {}
    for line in out.splitlines():
        fields = line.split()
        if len(fields) >= 3:
            member = fields[0].split(":")[1]
            members.setdefault(member, []).append((fields[-2], fields[-1]))
    return members


def test_the_windows_lapack_keeps_no_static_state_in_anything_it_links():
    """The DLL is stripped, so the check is on the archives it is linked
    from: the members with writable data or bss of their own (COFF section
    names aside) are dlacon and slacon (Fortran SAVE variables of the
    reverse-communication estimators), and no member of the archives
    references them, nor does Clarabel, so the linker never pulls them in.
    dlamch keeps no state (the machine constants are Fortran intrinsics)."""
    archives = sorted(WIN64_NETLIB.glob("netlib-src-*/out/build/lib/lib*.a"))
    if not archives:
        pytest.fail(f"no netlib-src build under {WIN64_NETLIB}: the win64 DLLs are built by `cargo run --release -- package`")
    for lapack in [a for a in archives if a.name == "liblapack.a"]:
        members = {}
        for lib in (lapack, lapack.with_name("libblas.a")):
            members.update(mingw_archive_symbols(lib))
        stateful = {
            name
            for symbols in members.values()
            if any(kind in "bBdD" and not n.startswith(".") for kind, n in symbols)
            for kind, name in symbols
            if kind == "T"
        }
        # (Some netlib-src builds also carry the 64-bit-integer names.)
        assert "dlacon_" in stateful and all(re.fullmatch(r"[sd]lacon_(64_)?", f) for f in stateful), sorted(stateful)
        dlamch = [m for m in members if re.fullmatch(r"dlamch\.f\.o(bj)?", m)]
        assert dlamch and not any(kind in "bBdD" and not n.startswith(".") for kind, n in members[dlamch[0]])
        referenced = {name for symbols in members.values() for kind, name in symbols if kind == "U"}
        assert not stateful & referenced, sorted(stateful & referenced)
    clarabel = next(pathlib.Path.home().glob(".cargo/registry/src/*/clarabel-*/src"))
    named = subprocess.run(["grep", "-rli", "lacon", str(clarabel)], capture_output=True, text=True).stdout
    assert not named, named


# Compressed sizes (bytes) no binary in an archive may exceed, per platform:
# the plant and the deck well under 1 MB; the controller with Clarabel and
# the reference BLAS/LAPACK (docs/platforms.md; Debian's OpenBLAS with every
# CPU's kernels would make it 7.7 MB). A win64 DLL is larger than its linux64
# twin: MinGW-w64 code has no function sections, so the linker cannot drop
# the unused functions of the objects it takes (docs/platforms.md).
SIZE_LIMITS = {
    "linux64": {"StewartPlatform": 500_000, "BaseMotion": 500_000, "StewartController": 1_500_000, "ShipMotion": 500_000, "ShipDeck": 500_000},
    "win64": {"StewartPlatform": 900_000, "BaseMotion": 800_000, "StewartController": 1_800_000, "ShipMotion": 800_000, "ShipDeck": 900_000},
}


@pytest.mark.parametrize("platform", sorted(SIZE_LIMITS))
@pytest.mark.parametrize("ident", sorted(SIZE_LIMITS["linux64"]))
def test_binary_sizes(ident, platform):
    from conftest import FMU_DIR

    with zipfile.ZipFile(FMU_DIR / f"{ident}.fmu") as z:
        binary = [i for i in z.infolist() if i.filename.startswith(f"binaries/{platform}/")]
    assert len(binary) == 1, [i.filename for i in binary]
    size = binary[0].compress_size
    assert size < SIZE_LIMITS[platform][ident], f"{ident}.fmu: {binary[0].filename} is {size} bytes compressed"


def test_archive_layout(plant_fmu):
    with zipfile.ZipFile(plant_fmu) as z:
        names = set(z.namelist())
    assert {"modelDescription.xml", "binaries/linux64/StewartPlatform.so", "binaries/win64/StewartPlatform.dll", "documentation/index.html"} <= names


@pytest.mark.parametrize("ident", ["StewartPlatform", "BaseMotion", "StewartController", "ShipMotion", "ShipDeck"])
def test_every_fmu_carries_linux64_and_win64(ident):
    from conftest import FMU_DIR

    with zipfile.ZipFile(FMU_DIR / f"{ident}.fmu") as z:
        binaries = {n for n in z.namelist() if n.startswith("binaries/")}
    assert binaries == {f"binaries/linux64/{ident}.so", f"binaries/win64/{ident}.dll"}


def test_fifty_load_instantiate_free_cycles(plant):
    for i in range(50):
        fmu = plant.slave(f"cycle{i}")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.doStep(0.0, 1e-3)
        fmu.terminate()
        fmu.freeInstance()  # also dlcloses the library
