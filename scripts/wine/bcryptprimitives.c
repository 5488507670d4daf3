/* A stand-in for Windows' bcryptprimitives.dll, for tests under wine only.
 *
 * Rust's standard library on Windows draws its random numbers (HashMap
 * seeds) from ProcessPrng in bcryptprimitives.dll, which Windows 10 and 11
 * ship and Debian's wine 8.0 does not. Without it no Rust executable or DLL
 * for Windows loads under that wine. This one forwards to RtlGenRandom
 * (advapi32's SystemFunction036), which wine has. It is built into the
 * test's own wine prefix by scripts/wine-runner.sh and never shipped in an
 * FMU. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) {
            return FALSE;
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
