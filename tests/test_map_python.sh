#!/bin/sh
# test_map_python.sh: the library's map (sphstab_map_eval) through ctypes = sphstab-map's CSV and Python's strain_map and growth_map, exactly (tests/map_python.py).
# The package is used uninstalled with the build's library, as tests/test_python.sh does; under
# make test SANITIZE=1 the sanitizer runtimes are preloaded for it.  No bytecode is written.
B=${B:-build}
PYTHON=${PYTHON:-/usr/bin/python3}
CC=${CC:-cc}
if ! "$PYTHON" -c 'import ctypes' 2> /dev/null; then
  echo "PASS: the map through ctypes not checked: no $PYTHON"
  exit 0
fi
export PYTHONDONTWRITEBYTECODE=1 SPHSTAB_LIBRARY=$(pwd)/$B/libsphstab.so.2
if readelf -d "$B/libsphstab.so.2" 2> /dev/null | grep -q 'libasan'; then
  LD_PRELOAD="$($CC -print-file-name=libasan.so) $($CC -print-file-name=libubsan.so)"
  ASAN_OPTIONS=detect_leaks=0
  export LD_PRELOAD ASAN_OPTIONS
fi
"$PYTHON" tests/map_python.py "$B"
