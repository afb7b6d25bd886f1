#!/usr/bin/env bash
# IceDEM cluster path, Python side: a venv of its own for the LAMMPS built by build-lammps.sh,
# holding that build's own `lammps` Python module and mpi4py compiled against the same Open MPI.
# The wheel's venv (.venv, MPICH) is never touched: the two MPI libraries must not meet in one
# process.
#
#   scripts/cluster/build-python.sh <LAMMPS prefix> <venv>      (or: make cluster-lammps)
#
# What it installs into <venv>:
#   * requirements.txt, the pins of the wheel's venv, less the wheel's own engine and MPI
#     (lammps, mpich, mpi4py): numpy, scipy, MDAnalysis, matplotlib, pytest, ... at the same
#     versions, so that every icedem driver and its post-processing runs here too; and the
#     icedem package itself, editable (as make venv installs it);
#   * mpi4py at the version requirements.txt pins, built from its source release with
#     MPICC=mpicc.openmpi (never a binary wheel, which would bring or pick an MPI of its own),
#     with pinned Cython and setuptools;
#   * the `lammps` package from the LAMMPS source tree's python/ directory, installed without a
#     copy of the library (the package-only mode of its setup.py); its liblammps.so is a
#     symbolic link to <prefix>/lib/liblammps.so, the very library the lmp binary and the
#     plugin link, so one process holds one LAMMPS and one MPI.
#
# Idempotent: when <venv> holds an install with the same configuration (Python, the pinned
# versions, the MPI compiler and the LAMMPS install it was made for), it is reused.
#
# Variables (environment):
#   ICEDEM_CLUSTER_DIR      the cluster work tree (default <repo>/build-cluster), whose src/ holds
#                           the LAMMPS source; when src/ is gone, python/ and src/version.h are
#                           unpacked again from the tarball in download/
#   PYTHON                  the interpreter the venv is made from (default python3)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
PREFIX="${1:?usage: build-python.sh <LAMMPS prefix> <venv>}"
VENV="${2:?usage: build-python.sh <LAMMPS prefix> <venv>}"
DIR="${ICEDEM_CLUSTER_DIR:-$ROOT/build-cluster}"
PYTHON="${PYTHON:-python3}"

CYTHON_VERSION=3.3.1
SETUPTOOLS_VERSION=84.2.1
REQUIREMENTS="$ROOT/requirements.txt"
MPI4PY_VERSION="$(sed -n 's/^mpi4py==\(.*\)$/\1/p' "$REQUIREMENTS")"
# the wheel's engine and MPI stay out; this venv gets the cluster build's own
WHEEL_ONLY='^(lammps|mpich|mpi4py)=='

say() { echo "IceDEM cluster python: $*"; }
die() { echo "IceDEM cluster python: ERROR: $*" >&2; exit 1; }

[ -n "$MPI4PY_VERSION" ] || die "requirements.txt pins no mpi4py version"
[ -x "$PREFIX/bin/lmp" ] && [ -f "$PREFIX/.icedem-cluster" ] \
  || die "no cluster LAMMPS install in $PREFIX; run scripts/cluster/build-lammps.sh first"
LIBLAMMPS="$PREFIX/lib/liblammps.so"
[ -e "$LIBLAMMPS" ] || die "$LIBLAMMPS is missing (LAMMPS must be built with BUILD_SHARED_LIBS=on)"
MPICC="$(command -v mpicc.openmpi || true)"
[ -n "$MPICC" ] || die "mpicc.openmpi not found (Debian package libopenmpi-dev)"
command -v "$PYTHON" >/dev/null || die "no $PYTHON"

# --- 0. Reuse ---------------------------------------------------------------------------
py_version="$("$PYTHON" -c 'import sys; print(".".join(map(str, sys.version_info[:3])))')"
requirements="$(grep -Ev "$WHEEL_ONLY" "$REQUIREMENTS" | grep -Ev '^\s*(#|$)' | sort | tr '\n' ' ')"
CONFIG="python=$py_version mpi4py=$MPI4PY_VERSION cython=$CYTHON_VERSION setuptools=$SETUPTOOLS_VERSION"
CONFIG="$CONFIG mpicc=$MPICC requirements=[${requirements% }]"
CONFIG="$CONFIG lammps=[$(tr '\n' ' ' < "$PREFIX/.icedem-cluster" | sed 's/ *$//')]"
STAMP="$VENV/.icedem-cluster-python"
if [ -f "$STAMP" ] && [ "$(head -n 1 "$STAMP")" = "$CONFIG" ] && [ -x "$VENV/bin/python" ] \
   && "$VENV/bin/python" -c "import lammps, mpi4py" 2>/dev/null; then
  say "reusing $VENV ($(sed -n 2p "$STAMP"))"
  exit 0
fi

# --- 1. The LAMMPS python/ directory and version.h of the source that was built -----------
src="$DIR/src"
if [ ! -f "$src/python/setup.py" ] || [ ! -f "$src/src/version.h" ]; then
  tarball="$(cat "$src/.icedem-unpacked" 2>/dev/null \
             || ls "$DIR"/download/lammps_*.orig.tar.* 2>/dev/null | head -n 1 || true)"
  [ -n "$tarball" ] && [ -f "$tarball" ] \
    || die "no LAMMPS source in $src and no tarball in $DIR/download to take python/ from"
  say "unpacking python/ and src/version.h from $tarball"
  mkdir -p "$src"
  tar -xf "$tarball" -C "$src" --strip-components=1 --wildcards --no-wildcards-match-slash \
    '*/python' '*/src/version.h'
fi
version_h="$src/src/version.h"
built="$(sed -n 's/.*Simulator - \(.*\)$/\1/p' <("$PREFIX/bin/lmp" -h) | head -n 1)"
source_version="$(sed -n 's/^#define LAMMPS_VERSION "\(.*\)"$/\1/p' "$version_h")"
[ "$built" = "$source_version" ] \
  || die "the LAMMPS source in $src is '$source_version', the install in $PREFIX is '$built'"

# --- 2. The venv: the project's pins, icedem, and mpi4py against Open MPI -----------------
start=$(date +%s)
rm -rf "$VENV"
say "creating $VENV from $PYTHON $py_version"
"$PYTHON" -m venv "$VENV"
pip=("$VENV/bin/python" -m pip -q --disable-pip-version-check)
say "installing requirements.txt without lammps, mpich, mpi4py; Cython $CYTHON_VERSION, setuptools $SETUPTOOLS_VERSION"
# shellcheck disable=SC2086  # one requirement a word
"${pip[@]}" install $requirements "cython==$CYTHON_VERSION" "setuptools==$SETUPTOOLS_VERSION"
"${pip[@]}" install --no-deps --no-build-isolation -e "$ROOT" > "$DIR/icedem-install.log" 2>&1 \
  || { tail -n 20 "$DIR/icedem-install.log"; die "installing icedem (editable) failed"; }
# mpi4py: one wheel built here from the source release, kept in $DIR/mpi4py-wheel/<key> so that a
# venv rebuilt for other pins does not compile it again. --no-binary: never the PyPI wheel;
# --no-cache-dir: never pip's cached wheel of an earlier build against another MPI;
# --no-build-isolation: the pinned Cython and setuptools above.
openmpi="$("$MPICC" --showme:version 2>&1 | sed -n 's/.*Open MPI \([0-9.]*\).*/\1/p')"
[ -n "$openmpi" ] || die "$MPICC is not Open MPI's compiler wrapper"
wheels="$DIR/mpi4py-wheel/mpi4py-$MPI4PY_VERSION-py$py_version-openmpi-$openmpi"
if ! ls "$wheels"/mpi4py-*.whl >/dev/null 2>&1; then
  say "building mpi4py $MPI4PY_VERSION from source with MPICC=$MPICC, Open MPI $openmpi (log: $DIR/mpi4py-build.log)"
  rm -rf "$wheels.tmp"
  MPICC="$MPICC" "${pip[@]}" wheel -v --no-deps --no-binary mpi4py --no-cache-dir --no-build-isolation \
    -w "$wheels.tmp" "mpi4py==$MPI4PY_VERSION" > "$DIR/mpi4py-build.log" 2>&1 \
    || { tail -n 40 "$DIR/mpi4py-build.log"; die "mpi4py build failed (log: $DIR/mpi4py-build.log)"; }
  rm -rf "$wheels"
  mv "$wheels.tmp" "$wheels"
else
  say "mpi4py $MPI4PY_VERSION: reusing the wheel built here in $wheels"
fi
"${pip[@]}" install --no-index --no-deps "$wheels"/mpi4py-*.whl

# --- 3. The LAMMPS module of this build ---------------------------------------------------
say "installing the lammps module from $src/python"
# setup.py reads the version from LAMMPS_VERSION_FILE and its README from the current directory;
# without LAMMPS_SHARED_LIB it installs the package without a library.
(cd "$src/python" && env -u LAMMPS_SHARED_LIB LAMMPS_VERSION_FILE="$version_h" \
   "${pip[@]}" install --no-deps --no-build-isolation --no-cache-dir .) \
  || die "installing the lammps module failed"
pkg="$("$VENV/bin/python" -c 'import os, lammps; print(os.path.dirname(lammps.__file__))')"
case "$pkg" in "$VENV"/*) ;; *) die "the lammps module landed outside the venv: $pkg" ;; esac
rm -rf "$src/python/build" "$src/python"/*.egg-info
ln -sfn "$LIBLAMMPS" "$pkg/liblammps.so"

# --- 4. Check: one LAMMPS, one MPI ---------------------------------------------------------
"$VENV/bin/python" - "$PREFIX" <<'EOF' || die "the installed module does not start the cluster LAMMPS"
import os, sys
from mpi4py import MPI
import lammps
lmp = lammps.lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none"], comm=MPI.COMM_WORLD)
maps = open("/proc/self/maps").read().split()
libs = {os.path.realpath(p) for p in maps if "/liblammps" in p or "/libmpi.so" in p}
version = lmp.version()
lmp.close()
prefix = os.path.realpath(sys.argv[1])
assert any(p.startswith(prefix + "/lib/liblammps") for p in libs), libs
assert not any("libmpi.so.12" in p for p in libs), libs
print("IceDEM cluster python: LAMMPS", version, "from", sorted(libs))
EOF
end=$(date +%s)
mpi4py_mpi="$("$VENV/bin/python" -c 'from mpi4py import MPI; print(MPI.Get_library_version().replace(chr(0), "").splitlines()[0])')"
printf '%s\n%s, built in %d s\n' "$CONFIG" "mpi4py $MPI4PY_VERSION on $mpi4py_mpi" "$((end - start))" > "$STAMP"
say "installed the lammps module and mpi4py $MPI4PY_VERSION ($mpi4py_mpi) into $VENV in $((end - start)) s"
