#!/bin/sh
# install.sh: make install and make uninstall.
# Usage: sh mk/install.sh install|uninstall, with the Makefile's variables in
# the environment: DESTDIR PREFIX BINDIR LIBDIR INCLUDEDIR PKGCONFIGDIR
# DATADIR MANDIR VERSION SOVERSION B LDCONFIG (make install has written
# $B/sphstab.pc for these variables).
#
# install copies the headers, both libraries (with the soname links), the
# .pc, the map program as sphstab-map and its man page when
# docs/sphstab-map.1 exists, and writes a manifest,
# DATADIR/sphstab/manifest: every file and link it installed and every
# directory it had to create (a directory that existed before is not
# listed, and one created by an earlier install stays listed).  uninstall
# removes the files of the manifest and those this version installs, then
# the manifest's directories that are left empty, deepest first (without a
# manifest, from an install before 0.2.0, only sphstab's own include/sphstab
# and share/sphstab): never a directory install did not create.  Both run ldconfig when they change the
# system's libraries: as root, without DESTDIR, with LIBDIR one of the
# directories ldconfig scans.  Paths must not contain newlines.
set -eu
LC_ALL=C # sort: byte order, so that a directory sorts before what is in it
export LC_ALL
mode=${1:-}
D=${DESTDIR:-}
manifest=$DATADIR/sphstab/manifest
nl='
'

# The files this version installs: "kind path" lines, kind f (file) or l
# (symlink), paths without DESTDIR.
files() {
  echo "f $INCLUDEDIR/sphstab.h"
  for h in include/sphstab/*.h; do echo "f $INCLUDEDIR/sphstab/${h##*/}"; done
  echo "f $LIBDIR/libsphstab.a"
  echo "f $LIBDIR/libsphstab.so.$VERSION"
  echo "l $LIBDIR/libsphstab.so.$SOVERSION"
  echo "l $LIBDIR/libsphstab.so"
  echo "f $PKGCONFIGDIR/sphstab.pc"
  echo "f $BINDIR/sphstab-map"
  if [ -f docs/sphstab-map.1 ]; then echo "f $MANDIR/man1/sphstab-map.1"; fi
}

# in_loader_path: LIBDIR (as it will be on this machine) is one of the
# directories ldconfig scans, compared after resolving symlinks (/lib and
# /usr/lib are one directory on a merged-/usr system).
in_loader_path() {
  [ -d "$LIBDIR" ] || return 1
  want=$(cd "$LIBDIR" && pwd -P)
  dirs=$($LDCONFIG -v -N -X 2>/dev/null | sed -n 's/^\([^[:space:]][^:]*\):.*/\1/p')
  IFS=$nl
  for d in $dirs; do
    if [ -d "$d" ] && [ "$(cd "$d" && pwd -P)" = "$want" ]; then
      unset IFS
      return 0
    fi
  done
  unset IFS
  return 1
}

# ldconfig_if_system: run ldconfig when the libraries changed in the system
# library path; say what to do otherwise when it matters.
ldconfig_if_system() { # in_path (yes/no, decided before the change)
  if [ -n "$D" ]; then return 0; fi
  if [ "$(id -u)" != 0 ]; then
    if [ "$1" = yes ]; then echo "install: $LIBDIR is in the system library path: run ldconfig as root"; fi
    return 0
  fi
  if [ "$1" = yes ]; then
    echo "$LDCONFIG"
    $LDCONFIG
  elif [ "$mode" = install ]; then
    echo "install: $LIBDIR is not in the dynamic loader's path: link with -Wl,-rpath,$LIBDIR or run with LD_LIBRARY_PATH=$LIBDIR"
  fi
}

# mkdirs DIR: create DIR and its missing parents, remembering each in
# $created (one per line, parents first).
created=""
mkdirs() {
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

case $mode in
install)
  [ -f "$B/sphstab.pc" ] || { echo "install: $B/sphstab.pc is missing (run make install)" >&2; exit 1; }
  in_path=no
  # Directories created by an earlier install stay sphstab's to remove.
  if [ -f "$D$manifest" ]; then created=$(sed -n 's/^d //p' "$D$manifest")$nl; fi
  for d in "$INCLUDEDIR/sphstab" "$LIBDIR" "$PKGCONFIGDIR" "$BINDIR" "$DATADIR/sphstab"; do mkdirs "$d"; done
  if [ -f docs/sphstab-map.1 ]; then mkdirs "$MANDIR/man1"; fi
  run() { echo "$*"; "$@"; }
  run install -m 644 include/sphstab.h "$D$INCLUDEDIR/sphstab.h"
  run install -m 644 include/sphstab/*.h "$D$INCLUDEDIR/sphstab/"
  run install -m 644 "$B/libsphstab.a" "$D$LIBDIR/libsphstab.a"
  run install -m 755 "$B/libsphstab.so.$VERSION" "$D$LIBDIR/libsphstab.so.$VERSION"
  run ln -sf "libsphstab.so.$VERSION" "$D$LIBDIR/libsphstab.so.$SOVERSION"
  run ln -sf "libsphstab.so.$SOVERSION" "$D$LIBDIR/libsphstab.so"
  run install -m 644 "$B/sphstab.pc" "$D$PKGCONFIGDIR/sphstab.pc"
  run install -m 755 "$B/sphstab-map" "$D$BINDIR/sphstab-map"
  if [ -f docs/sphstab-map.1 ]; then run install -m 644 docs/sphstab-map.1 "$D$MANDIR/man1/sphstab-map.1"; fi
  {
    echo "# sphstab $VERSION: what make install installed (make uninstall reads it)"
    files
    echo "f $manifest"
    printf '%s' "$created" | sort -u | sed '/^$/d; s/^/d /'
  } > "$D$manifest.tmp"
  mv "$D$manifest.tmp" "$D$manifest"
  if [ -z "$D" ] && in_loader_path; then in_path=yes; fi
  ldconfig_if_system $in_path
  ;;
uninstall)
  in_path=no
  if [ -z "$D" ] && in_loader_path; then in_path=yes; fi
  list=$(files)
  if [ -f "$D$manifest" ]; then
    list="$list$nl$(grep -v '^#' "$D$manifest")"
  else
    list="$list${nl}d $INCLUDEDIR/sphstab${nl}d $DATADIR/sphstab"
  fi
  IFS=$nl
  for f in $(printf '%s\n' "$list" | sed -n 's/^[fl] //p' | sort -u); do
    if [ -e "$D$f" ] || [ -L "$D$f" ]; then
      echo "rm -f $D$f"
      rm -f "$D$f"
    fi
  done
  # Deepest first: a directory sorts after its parent, so reverse order.
  for d in $(printf '%s\n' "$list" | sed -n 's/^d //p' | sort -u -r); do
    if [ -d "$D$d" ] && [ -z "$(ls -A "$D$d")" ]; then
      echo "rmdir $D$d"
      rmdir "$D$d"
    fi
  done
  unset IFS
  ldconfig_if_system $in_path
  ;;
*)
  echo "usage: sh mk/install.sh install|uninstall" >&2
  exit 2
  ;;
esac
