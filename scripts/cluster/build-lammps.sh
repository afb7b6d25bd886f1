#!/usr/bin/env bash
# IceDEM cluster path: build LAMMPS from source with Open MPI and install it, with its
# headers and CMake package files, into a prefix inside the build tree. This is what a
# cluster user does by hand (docs/install.md); the plugin then builds against the prefix
# through find_package(LAMMPS) / CMAKE_PREFIX_PATH.
#
#   scripts/cluster/build-lammps.sh            (or: make cluster-lammps)
#
# Idempotent: when the prefix already holds an install with the same configuration, it is
# reused and nothing is downloaded or rebuilt.
#
# Variables (environment):
#   ICEDEM_CLUSTER_DIR      work tree (default <repo>/build-cluster): source, build, prefix
#   ICEDEM_CLUSTER_PREFIX   install prefix (default $ICEDEM_CLUSTER_DIR/lammps, or
#                           $ICEDEM_CLUSTER_DIR/lammps-kspace with ICEDEM_CLUSTER_KSPACE=1)
#   ICEDEM_CLUSTER_KSPACE   1 adds the KSPACE package with FFTW3 (libfftw3-dev), for scenes that
#                           combine ice with long-range physics (default 0); it is a separate
#                           install, so both can be kept
#   ICEDEM_LAMMPS_TARBALL   a LAMMPS source tarball to use instead of downloading Debian's
#                           source package (any stable release >= 2Aug2023)
#   ICEDEM_CLUSTER_SUITE    Debian suite whose source package is fetched (default trixie,
#                           LAMMPS 4Feb2025)
#   JOBS                    parallel compile jobs (default 2)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
DIR="${ICEDEM_CLUSTER_DIR:-$ROOT/build-cluster}"
KSPACE="${ICEDEM_CLUSTER_KSPACE:-0}"
suffix=""
if [ "$KSPACE" = 1 ]; then suffix="-kspace"; fi
PREFIX="${ICEDEM_CLUSTER_PREFIX:-$DIR/lammps$suffix}"
SUITE="${ICEDEM_CLUSTER_SUITE:-trixie}"
JOBS="${JOBS:-2}"

# The packages the decks and tests use, and nothing else (docs/install.md).
PACKAGES=(GRANULAR BPM MOLECULE PLUGIN EXTRA-FIX RIGID)
if [ "$KSPACE" = 1 ]; then PACKAGES+=(KSPACE); fi

say() { echo "IceDEM cluster: $*"; }
die() { echo "IceDEM cluster: ERROR: $*" >&2; exit 1; }

# --- 0. Reuse an existing install with the same configuration ---------------------------
CONFIG="packages=${PACKAGES[*]} kspace=$KSPACE mpi=openmpi omp=on shared=on"
STAMP="$PREFIX/.icedem-cluster"
if [ -f "$STAMP" ] && [ "$(head -n 1 "$STAMP")" = "$CONFIG" ] && [ -x "$PREFIX/bin/lmp" ]; then
  say "reusing $PREFIX ($(sed -n 2p "$STAMP"))"
  exit 0
fi

# --- 1. System packages: compilers, CMake, Open MPI (and FFTW3) --------------------------
need=()
command -v cmake >/dev/null || need+=(cmake)
command -v g++ >/dev/null || need+=(g++)
command -v mpicxx.openmpi >/dev/null || need+=(libopenmpi-dev)
command -v mpirun.openmpi >/dev/null || need+=(openmpi-bin)
if [ "$KSPACE" = 1 ] && [ ! -e /usr/include/fftw3.h ]; then need+=(libfftw3-dev); fi
if [ ${#need[@]} -gt 0 ]; then
  [ "$(id -u)" = 0 ] || die "missing Debian packages: ${need[*]} (install them, or run as root)"
  say "installing Debian packages: ${need[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
MPICXX="$(command -v mpicxx.openmpi)"
MPIEXEC="$(command -v mpirun.openmpi)"

# --- 2. The source: a given tarball, or Debian's source package of LAMMPS ----------------
mkdir -p "$DIR/download"
tarball="${ICEDEM_LAMMPS_TARBALL:-}"
if [ -z "$tarball" ]; then
  tarball="$(ls "$DIR"/download/lammps_*.orig.tar.* 2>/dev/null | head -n 1 || true)"
fi
if [ -z "$tarball" ]; then
  # A deb-src entry of its own, in its own apt state directory: the machine's apt
  # configuration is read but never changed. The archive URI is the one this machine
  # already uses for its Debian release.
  apt_dir="$DIR/apt"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/sources.list.d"
  uri="$(python3 "$ROOT/scripts/cluster/debian_archive_uri.py")" \
    || die "could not find the Debian archive URI in this machine's apt sources; give ICEDEM_LAMMPS_TARBALL"
  keyring=/usr/share/keyrings/debian-archive-keyring.gpg
  echo "deb-src [signed-by=$keyring] $uri $SUITE main" > "$apt_dir/sources.list"
  apt_opts=(-o "Dir::Etc::sourcelist=$apt_dir/sources.list"
            -o "Dir::Etc::sourceparts=$apt_dir/sources.list.d"
            -o "Dir::State::Lists=$apt_dir/lists"
            -o "Dir::Cache=$apt_dir/cache"
            -o "APT::Sandbox::User=root")
  say "fetching the LAMMPS source package of Debian $SUITE from the machine's archive"
  apt-get "${apt_opts[@]}" update -qq
  # The .dsc may be missing from a mirror (404); the orig tarball is all the build needs.
  (cd "$DIR/download" && apt-get "${apt_opts[@]}" source --download-only lammps) \
    || say "apt-get source reported an error; checking for the orig tarball"
  tarball="$(ls "$DIR"/download/lammps_*.orig.tar.* 2>/dev/null | head -n 1 || true)"
  [ -n "$tarball" ] || die "no LAMMPS orig tarball arrived in $DIR/download"
fi
say "source: $tarball"

src="$DIR/src"
if [ ! -f "$src/.icedem-unpacked" ] || [ "$(cat "$src/.icedem-unpacked")" != "$tarball" ]; then
  rm -rf "$src"
  mkdir -p "$src"
  tar -xf "$tarball" -C "$src" --strip-components=1
  echo "$tarball" > "$src/.icedem-unpacked"
fi
[ -f "$src/cmake/CMakeLists.txt" ] || die "$tarball is not a LAMMPS source tree (no cmake/CMakeLists.txt)"

# --- 3. Configure, build, install --------------------------------------------------------
pkg_flags=()
for p in "${PACKAGES[@]}"; do pkg_flags+=("-DPKG_$p=on"); done
if [ "$KSPACE" = 1 ]; then pkg_flags+=(-DFFT=FFTW3); fi
build="$DIR/lammps-build$suffix"
rm -rf "$build"
start=$(date +%s)
say "configuring (${PACKAGES[*]})"
cmake -S "$src/cmake" -B "$build" \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$PREFIX" \
  -DCMAKE_INSTALL_LIBDIR=lib \
  -DCMAKE_INSTALL_RPATH="$PREFIX/lib" \
  -DCMAKE_CXX_COMPILER=g++ \
  -DMPI_CXX_COMPILER="$MPICXX" \
  -DMPIEXEC_EXECUTABLE="$MPIEXEC" \
  -DBUILD_SHARED_LIBS=on -DBUILD_MPI=on -DBUILD_OMP=on \
  -DBUILD_TOOLS=off -DBUILD_DOC=off -DBUILD_LAMMPS_SHELL=off \
  -DWITH_JPEG=off -DWITH_PNG=off -DWITH_FFMPEG=off -DWITH_CURL=off \
  "${pkg_flags[@]}" > "$DIR/configure.log" 2>&1 \
  || { tail -n 40 "$DIR/configure.log"; die "LAMMPS configure failed (log: $DIR/configure.log)"; }
say "building with $JOBS jobs (log: $DIR/build.log)"
cmake --build "$build" -j"$JOBS" > "$DIR/build.log" 2>&1 \
  || { tail -n 40 "$DIR/build.log"; die "LAMMPS build failed (log: $DIR/build.log)"; }
rm -rf "$PREFIX"
cmake --install "$build" > "$DIR/install.log" 2>&1 \
  || { tail -n 20 "$DIR/install.log"; die "LAMMPS install failed"; }
end=$(date +%s)
version="$("$PREFIX/bin/lmp" -h | sed -n 's/.*Simulator - \(.*\)$/\1/p' | head -n 1)"
printf '%s\n%s, built in %d s\n' "$CONFIG" "LAMMPS $version" "$((end - start))" > "$STAMP"
say "installed LAMMPS $version into $PREFIX in $((end - start)) s"
