#!/usr/bin/env bash
# Shared setup for tools/demo.sh and tools/test.sh: installs the Debian 12 packages the project
# needs when they are missing, then configures and builds into build/ (CLI: build/bin/bifurc).
# Idempotent: with nothing changed, a second run takes seconds.
#
#   tools/setup.sh                 packages + build/
#   tools/setup.sh --packages-only packages only (also clang-14 and its sanitizer/fuzzer runtime
#                                  with --sanitizers: tools/test.sh --asan, tools/scripts/fuzz.sh)
set -euo pipefail
cd "$(dirname "$0")/.."

packages_only=0
sanitizers=0
for arg in "$@"; do
  case "$arg" in
    --packages-only) packages_only=1 ;;
    --sanitizers) sanitizers=1 ;;
    *) echo "setup: unknown option $arg (--packages-only, --sanitizers)"; exit 2 ;;
  esac
done

packages=(
  build-essential cmake pkg-config ccache git
  libeigen3-dev libopencv-dev libpng-dev libdeflate-dev libtiff-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libmujoco-dev libosmesa6-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  slurm-wlm munge
  python3-torch python3-numpy python3-pil  # tools/scripts/train_segmentation.py and its test (~2 min to install)
  libjpeg-dev   # the report pages' frame images (tools/report/)
  chromium      # the report pages' tests drive it headless (tests/tools/report/)
  libinsighttoolkit5-dev  # ITK's MetaIO and NrrdIO for PLUS / Slicer files (pipeline/formats; ~45 s to install)
  libexpat1-dev           # PLUS's XML files: device sets, calibration results (pipeline/formats/xml_document.cc)
  python3-vtk9            # the independent reader of those files in tests/tools/cli/formats_reader.py (~20 s)
  pybind11-dev python3-dev python3-pytest  # the `bifurc` Python module (tools/python/) and its pytest tests
)
# The sanitizer and fuzzing builds: clang with its ASan/UBSan/libFuzzer runtime, and the
# symbolizer that turns their reports into file:line stacks.
[ "$sanitizers" -eq 1 ] && packages+=(clang-14 libclang-rt-14-dev llvm-14)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node and npm install the report pages' plotting library (below); a Node that came with the
# machine (and its own npm) is used as it is.
command -v node >/dev/null && command -v npm >/dev/null || missing+=(nodejs npm)
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The plotting library the report pages inline (tools/report/package.json, pinned with its
# integrity hash in package-lock.json): npm ci into tools/report/node_modules, again only when
# the lock file changed. CMake embeds it into bifurc at build time (tools/report/CMakeLists.txt).
if ! cmp -s tools/report/package-lock.json tools/report/node_modules/.bifurc-installed 2>/dev/null; then
  echo "setup: npm ci in tools/report (the report pages' plotting library)"
  (cd tools/report && npm ci --no-audit --no-fund --loglevel=error > /dev/null) || { echo "setup: npm ci in tools/report failed"; exit 1; }
  cp tools/report/package-lock.json tools/report/node_modules/.bifurc-installed
fi

[ "$packages_only" -eq 1 ] && exit 0

jobs=$(nproc 2>/dev/null || echo 2)
if [ ! -f build/CMakeCache.txt ]; then
  mkdir -p build
  cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo > build/configure.log 2>&1 || {
    cat build/configure.log; rm -f build/CMakeCache.txt; echo "setup: configure failed"; exit 1; }
fi
echo "setup: building into build/ (log: build/build.log)"
if ! cmake --build build -j "$jobs" > build/build.log 2>&1; then
  grep -E -B2 -A6 'error|Error' build/build.log | head -80
  echo "setup: build failed (full log: build/build.log)"
  exit 1
fi
test -x build/bin/bifurc || { echo "setup: build/bin/bifurc is missing"; exit 1; }
