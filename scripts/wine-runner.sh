#!/usr/bin/env bash
# cargo's runner for the x86_64-pc-windows-gnu target (.cargo/config.toml):
# runs a Windows test or bench executable under wine, in the project's own
# wine prefix (target/wine, or STEWART_WINEPREFIX). On first use it makes
# the prefix and builds into it the ProcessPrng stand-in that Debian's
# wine 8.0 lacks (scripts/wine/bcryptprimitives.c).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export WINEPREFIX="${STEWART_WINEPREFIX:-$here/target/wine}"
export WINEDEBUG="${WINEDEBUG:--all}"
# No Mono or Gecko install prompts in a fresh prefix.
export WINEDLLOVERRIDES="${WINEDLLOVERRIDES:-mscoree,mshtml=}"
wine=/usr/lib/wine/wine64
[ -x "$wine" ] || wine="$(command -v wine64 || command -v wine)"
shim="$WINEPREFIX/drive_c/windows/system32/bcryptprimitives.dll"
src="$here/scripts/wine/bcryptprimitives.c"
mkdir -p "$WINEPREFIX"
(
  flock 9
  if [ ! -f "$shim" ] || [ "$src" -nt "$shim" ]; then
    "$wine" wineboot -i >/dev/null 2>&1 || true
    /usr/lib/wine/wineserver64 -w 2>/dev/null || wineserver -w 2>/dev/null || true
    x86_64-w64-mingw32-gcc-posix -shared -O2 -o "$shim" "$src" -ladvapi32
  fi
) 9>"$WINEPREFIX/.lock"
exec "$wine" "$@"
