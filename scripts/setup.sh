#!/usr/bin/env bash
# spp's whole set-up on a fresh Debian 12, then one job:
#
#   bash scripts/setup.sh demo    set up, build, and run the main job
#   bash scripts/setup.sh test    set up, build, and run the whole test suite, then
#                                 the unit tests under ASan + UBSan and a minute of
#                                 fuzzing (what CI runs)
#   bash scripts/setup.sh bench   set up, build, and print the performance figures
#                                 beside their anchors (bench/bench_all.py)
#   bash scripts/setup.sh build   set up and build only
#
# SPP_MPI=ON or OFF chooses the MPI build (mpirun -n N spp ..., src/distributed):
# the test job makes it unless SPP_MPI=OFF, so that CI runs the tests labelled
# "mpi" (mpirun -n 2 on this machine); demo and build keep what build/ has
# (a new build/: with MPI if Open MPI is installed, CMake's SPP_MPI=AUTO).
# With SPP_MPI=ON, Open MPI is installed too.
#
# "Set up" installs, with apt-get (as root, or through sudo), every Debian
# package spp needs that is missing; nothing else is downloaded. The build is
# a Release build in build/ (CMake + Ninja), reused when it is already there.
set -euo pipefail

job="${1:-build}"
case "$job" in
  demo | test | bench | build) ;;
  *)
    echo "usage: bash scripts/setup.sh [demo|test|bench|build]" >&2
    exit 2
    ;;
esac

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

# Why each package: the compiler and build tools; Eigen (state vectors, small
# matrices); toml++ (scene files with line and column in errors); CLI11 (the
# command line); OSMesa (a headless OpenGL 4.5 context on the CPU), libpng
# (frames), FreeType with DejaVu Sans (text, Greek letters); cairo (PDF, SVG
# and EPS figures drawn from the same frames, the font embedded); GoogleTest and
# Google Benchmark (tests, benchmarks); ffmpeg (videos and the README's
# gallery sheets from frame sequences); pybind11 with Python's headers and
# numpy (the Python module, import spp: docs/python.md).
packages=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev libtomlplusplus-dev libcli11-dev
  libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core libcairo2-dev
  libgtest-dev libgmock-dev libbenchmark-dev ffmpeg
  pybind11-dev python3-dev python3-numpy
)
# The test job also fuzzes scene input, which needs clang's libFuzzer, and
# checks the vector figures: SVG parsed by xmllint (libxml2-utils) and drawn
# back by rsvg-convert (librsvg2-bin), PDF drawn back by pdftoppm and read by
# pdffonts, pdfimages, pdfinfo and pdftotext (poppler-utils), each drawing
# compared with the PNG; and tests the Python module with pytest
# (python3-pytest), reading the program's PNGs with Pillow (python3-pil) and
# running the examples, which draw with matplotlib (python3-matplotlib).
if [[ "$job" == test ]]; then
  packages+=(clang-14 libclang-rt-14-dev libxml2-utils librsvg2-bin poppler-utils)
  packages+=(python3-pytest python3-pil python3-matplotlib)
fi
# The benchmark's anchor draws the same picture with scipy and matplotlib.
if [[ "$job" == bench ]]; then
  packages+=(python3-scipy python3-matplotlib)
fi

# The MPI build: Open MPI's compiler wrappers and headers, and mpirun.
mpi="${SPP_MPI:-}"
if [[ -z "$mpi" && "$job" == test ]]; then
  mpi=ON
fi
case "$mpi" in
  "" | ON | OFF) ;;
  *)
    echo "spp setup: SPP_MPI is ON or OFF, got $mpi" >&2
    exit 2
    ;;
esac
if [[ "$mpi" == ON ]]; then
  packages+=(libopenmpi-dev openmpi-bin)
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]} > 0)); then
  echo "spp setup: installing ${missing[*]}"
  if [[ $(id -u) -eq 0 ]]; then
    sudo=()
  elif command -v sudo >/dev/null; then
    sudo=(sudo)
  else
    echo "spp setup: missing packages (${missing[*]}) and neither root nor sudo to install them" >&2
    exit 1
  fi
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
fi

mpi_option=()
if [[ -n "$mpi" ]]; then
  mpi_option=(-DSPP_MPI="$mpi")
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${mpi_option[@]}" >/dev/null
cmake --build build -j "$(nproc)"

case "$job" in
  demo)
    # The main job: render a shipped scene, the zigzag-1 motion under a
    # gravity-like force, as a PNG sequence in out/zigzag1/.
    build/spp render scenes/gravity/zigzag1.toml -o out/zigzag1
    ;;
  test)
    # With the MPI build this includes the "mpi" tests; they run mpirun -n 2
    # --oversubscribe, as root too (they set OMPI_ALLOW_RUN_AS_ROOT).
    ctest --test-dir build --output-on-failure -j "$(nproc)"
    # CTest prints "Passed" for the Python tests; pytest's own summary line
    # (how many passed, skipped and why) is in its log.
    sed -n -E 's/^([0-9]+ (passed|failed).* in [0-9.]+s)$/python (pytest): \1/p' \
      build/Testing/Temporary/LastTest.log
    # The unit tests again under ASan + UBSan (with float-cast-overflow),
    # leaks checked; the GL tests stay out (Mesa's allocations are Mesa's).
    cmake --preset sanitize >/dev/null
    cmake --build build-sanitize -j "$(nproc)"
    ASAN_OPTIONS=detect_leaks=1 ctest --test-dir build-sanitize -LE gl --output-on-failure \
      -j "$(nproc)"
    # A minute of libFuzzer over scene, sweep and --set input.
    bash scripts/fuzz.sh 60
    ;;
  bench)
    /usr/bin/python3 bench/bench_all.py --build build --memory --markdown
    ;;
  build) ;;
esac
