#!/bin/sh
# bindings_install.sh: make install and make uninstall of the Python package and the Fortran module.
# Usage: sh mk/bindings_install.sh install|uninstall, with the Makefile's
# variables in the environment: DESTDIR LIBDIR INCLUDEDIR DATADIR PYTHONDIR
# SOVERSION FMOD (the built sphstab.mod, or empty when there is no Fortran
# compiler).  make install runs it after mk/install.sh, make uninstall
# before, so that the directories mk/install.sh created are empty when it
# looks at them.
#
# install copies python/sphstab/*.py and the generated _api.json into
# PYTHONDIR/sphstab, with a _config.py that names LIBDIR/libsphstab.so.2 (so
# that the package loads the library installed with it), and
# fortran/sphstab.f90 with the sphstab_api.inc it includes (and the .mod)
# into INCLUDEDIR; it lists every file and every directory it had to create
# in DATADIR/sphstab/bindings.manifest.  uninstall removes those files, the
# bytecode Python wrote beside the package's modules (__pycache__, when it
# was imported by a user allowed to write there), and the listed
# directories that are left empty, deepest first.  Paths must not contain
# newlines.
set -eu
LC_ALL=C
export LC_ALL
mode=${1:-}
D=${DESTDIR:-}
manifest=$DATADIR/sphstab/bindings.manifest
pkg=$PYTHONDIR/sphstab
nl='
'

created=""
mkdirs() { # DIR: create it and its missing parents, remembering each
  missing=""
  d=$1
  while [ "$d" != / ] && [ "$d" != . ] && [ ! -d "$D$d" ]; do
    missing="$d$nl$missing"
    d=$(dirname "$d")
  done
  IFS=$nl
  for d in $missing; do
    echo "install -d $D$d"
    install -d -m 755 "$D$d"
    created="$created$d$nl"
  done
  unset IFS
}
run() { echo "$*"; "$@"; }

case $mode in
install)
  files=""
  if [ -f "$D$manifest" ]; then created=$(sed -n 's/^d //p' "$D$manifest")$nl; fi
  for d in "$pkg" "$INCLUDEDIR" "$DATADIR/sphstab"; do mkdirs "$d"; done
  for f in python/sphstab/*.py python/sphstab/_api.json; do
    b=${f##*/}
    [ "$b" = _config.py ] && continue
    run install -m 644 "$f" "$D$pkg/$b"
    files="$files$pkg/$b$nl"
  done
  # The installed _config.py: the same file with the library's path.
  sed "s|^LIBRARY = None\$|LIBRARY = '$LIBDIR/libsphstab.so.$SOVERSION'|" python/sphstab/_config.py > "$D$pkg/_config.py.tmp"
  grep -q "^LIBRARY = '" "$D$pkg/_config.py.tmp" || { echo "install: python/sphstab/_config.py has no 'LIBRARY = None' line" >&2; exit 1; }
  chmod 644 "$D$pkg/_config.py.tmp"
  echo "install _config.py (LIBRARY = $LIBDIR/libsphstab.so.$SOVERSION) $D$pkg/_config.py"
  mv "$D$pkg/_config.py.tmp" "$D$pkg/_config.py"
  files="$files$pkg/_config.py$nl"
  for f in sphstab.f90 sphstab_api.inc; do
    run install -m 644 "fortran/$f" "$D$INCLUDEDIR/$f"
    files="$files$INCLUDEDIR/$f$nl"
  done
  if [ -n "${FMOD:-}" ]; then
    run install -m 644 "$FMOD" "$D$INCLUDEDIR/sphstab.mod"
    files="$files$INCLUDEDIR/sphstab.mod$nl"
  else
    echo "install: no Fortran compiler: sphstab.mod not built (fortran programs can compile $INCLUDEDIR/sphstab.f90)"
  fi
  {
    echo "# sphstab: what make install installed of the bindings (make uninstall reads it)"
    printf '%s' "$files" | sed '/^$/d; s/^/f /'
    echo "f $manifest"
    printf '%s' "$created" | sort -u | sed '/^$/d; s/^/d /'
  } > "$D$manifest.tmp"
  mv "$D$manifest.tmp" "$D$manifest"
  ;;
uninstall)
  list="f $INCLUDEDIR/sphstab.f90${nl}f $INCLUDEDIR/sphstab_api.inc${nl}f $INCLUDEDIR/sphstab.mod${nl}d $pkg"
  for f in python/sphstab/*.py python/sphstab/_api.json; do list="$list${nl}f $pkg/${f##*/}"; done
  if [ -f "$D$manifest" ]; then list="$list$nl$(grep -v '^#' "$D$manifest")"; fi
  list="$list${nl}f $manifest"
  IFS=$nl
  for f in $(printf '%s\n' "$list" | sed -n 's/^f //p' | sort -u); do
    if [ -e "$D$f" ] || [ -L "$D$f" ]; then
      echo "rm -f $D$f"
      rm -f "$D$f"
    fi
  done
  unset IFS
  # Bytecode of the package's own modules only: MODULE.TAG.pyc.
  if [ -d "$D$pkg/__pycache__" ]; then
    for f in python/sphstab/*.py; do
      m=${f##*/}
      for c in "$D$pkg/__pycache__/${m%.py}".*.pyc; do
        if [ -e "$c" ]; then echo "rm -f $c"; rm -f "$c"; fi
      done
    done
    if [ -z "$(ls -A "$D$pkg/__pycache__")" ]; then echo "rmdir $D$pkg/__pycache__"; rmdir "$D$pkg/__pycache__"; fi
  fi
  IFS=$nl
  for d in $(printf '%s\n' "$list" | sed -n 's/^d //p' | sort -u -r); do
    if [ -d "$D$d" ] && [ -z "$(ls -A "$D$d")" ]; then
      echo "rmdir $D$d"
      rmdir "$D$d"
    fi
  done
  unset IFS
  ;;
*)
  echo "usage: sh mk/bindings_install.sh install|uninstall" >&2
  exit 2
  ;;
esac
