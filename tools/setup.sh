#!/usr/bin/env bash
# One entry point for setting up, building and checking miniGL on Debian 12.
# It is what the README's commands and CI (.ci/run) call, so a fresh machine and a
# developer's machine go through the same steps. Every command installs missing
# Debian packages first, so each works on its own on a new machine.
#
#   tools/setup.sh deps               install the Debian packages the build needs
#   tools/setup.sh build [dir]        configure and build (Release; default dir build-release)
#   tools/setup.sh test               build and run the whole suite, then again under ASan+UBSan
#   tools/setup.sh test-release       only the Release suite
#   tools/setup.sh test-sanitize      only the ASan+UBSan suite (dir build-asan)
#   tools/setup.sh reliability        the fuzzers for a bounded time and the thread tests under TSan
#   tools/setup.sh gallery [outdir]   render the gallery through miniGL and Mesa, write the report
#   tools/setup.sh demo [outdir]      build and run the demos, writing their PNGs
#   tools/setup.sh install PREFIX     install the library, headers, pkg-config and CMake files
#   tools/setup.sh gallery-screenshot [outdir]  the report as headless Chromium shows it (PNG)
#
# Environment: MINIGL_JOBS (parallel build and test jobs, default: number of cores),
# CMAKE_ARGS (extra arguments for the configure step).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${MINIGL_JOBS:-$(nproc 2>/dev/null || echo 2)}"
RELEASE_DIR="$ROOT/build-release"
ASAN_DIR="$ROOT/build-asan"

# Debian 12 package names. chromium: the gallery test opens the report in headless Chromium.
# libglu1-mesa-dev: GLU for GLUT programs on Mesa (miniglut_mesa); libglut-dev, libgl-dev,
# xvfb: the real-client check (freeglut programs on Mesa's GLX under Xvfb); libglfw3-dev,
# libx11-dev: miniglut's windowed backend; xfonts-base, xfonts-75dpi: GLUT's bitmap fonts.
PACKAGES=(build-essential g++ cmake ninja-build pkg-config python3 khronos-api
          libglm-dev libpng-dev catch2 libosmesa6-dev
          libglu1-mesa-dev libglut-dev libgl-dev xvfb libglfw3-dev libx11-dev
          xfonts-base xfonts-75dpi
          chromium
          clang-14 libclang-rt-14-dev)  # the fuzzers (tests/fuzz) need clang's libFuzzer

log() { printf '\n== %s\n' "$*"; }
die() { printf 'setup.sh: %s\n' "$*" >&2; exit 1; }

# apt-get as root directly, otherwise through sudo.
as_root() {
  if [[ $(id -u) -eq 0 ]]; then "$@"
  elif command -v sudo >/dev/null; then sudo "$@"
  else die "need root (or sudo) to run: $*"
  fi
}

# Installs those of the given packages that dpkg does not list as installed, with a
# single apt-get update and no questions asked.
install_packages() {
  local missing=() p
  for p in "$@"; do
    [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" == "install ok installed" ]] || missing+=("$p")
  done
  if [[ ${#missing[@]} -eq 0 ]]; then
    echo "All needed Debian packages are installed."
    return
  fi
  log "Installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  as_root apt-get update -q
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

cmd_deps() {
  command -v dpkg-query >/dev/null || die "this script expects Debian (dpkg and apt-get)"
  install_packages "${PACKAGES[@]}"
}

# configure DIR BUILD_TYPE [cmake args...]: configures once; later runs only rebuild.
configure() {
  local dir="$1" type="$2"; shift 2
  # Debian's python3 runs the header generator: a python3 earlier on PATH (pyenv, a
  # virtualenv) may be one CI machines do not have.
  # shellcheck disable=SC2086
  cmake -S "$ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE="$type" \
        -DPython3_EXECUTABLE=/usr/bin/python3 "$@" ${CMAKE_ARGS:-}
}

build_dir() {
  local dir="$1" type="$2"; shift 2
  log "Configuring and building $dir ($type)"
  configure "$dir" "$type" "$@"
  cmake --build "$dir" --parallel "$JOBS"
}

run_ctest() {
  local dir="$1"; shift
  log "Running the test suite in $dir"
  ctest --test-dir "$dir" --output-on-failure --parallel "$JOBS" --no-tests=error "$@"
}

cmd_build() {
  cmd_deps
  build_dir "$(realpath -m "${1:-$RELEASE_DIR}")" Release
}

cmd_test_release() {
  cmd_deps
  build_dir "$RELEASE_DIR" Release
  run_ctest "$RELEASE_DIR"
}

cmd_test_sanitize() {
  cmd_deps
  # RelWithDebInfo: optimised like the shipped build, with line numbers in the reports.
  # Without the demos: the Release suite runs them against Mesa; GLUT's own tests stay.
  build_dir "$ASAN_DIR" RelWithDebInfo -DMINIGL_SANITIZE=ON -DMINIGL_BUILD_BENCH=OFF -DMINIGL_BUILD_DEMOS=OFF
  # Every report is fatal and comes with a stack. Leak checking stays on for miniGL;
  # the few blocks Mesa's OSMesa never frees are suppressed (tools/lsan-mesa.supp).
  ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1:detect_leaks=1:strict_string_checks=1" \
  UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
  # The identity tests (label identity: each scene through every pixel walk and thread
  # count, compared with itself) run in the Release suite only: the agreement tests take
  # the same walks and threads in other combinations, and under the sanitizers the
  # identity tests would take a third of CI's time.
  LSAN_OPTIONS="suppressions=$ROOT/tools/lsan-mesa.supp:print_suppressions=0" \
    run_ctest "$ASAN_DIR" -LE identity
}

# The reliability checks (tests/fuzz, tests/reliability, docs/reliability.md): the
# libFuzzer targets, built with clang and ASan+UBSan, run from the corpus for a bounded
# time (MINIGL_FUZZ_SECONDS in all, default 120: two thirds on miniGL alone, one third
# against Mesa, a tenth more on the OBJ reader), and the thread tests built and run under ThreadSanitizer. Only the
# targets these need are built; -O1 and line tables keep the extra builds small.
cmd_reliability() {
  cmd_deps
  local fuzz_dir="$ROOT/build-fuzz" tsan_dir="$ROOT/build-tsan" seconds="${MINIGL_FUZZ_SECONDS:-120}" start=$SECONDS
  log "Configuring and building the fuzzers in $fuzz_dir (clang 14, ASan+UBSan+libFuzzer)"
  CC=clang-14 CXX=clang++-14 configure "$fuzz_dir" None -DCMAKE_C_FLAGS="-O1 -gline-tables-only" \
    -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" -DMINIGL_SANITIZE=ON -DMINIGL_FUZZ=ON \
    -DMINIGL_BUILD_BENCH=OFF -DMINIGL_BUILD_DEMOS=OFF
  cmake --build "$fuzz_dir" --parallel "$JOBS" --target minigl_fuzz minigl_fuzz_diff mesh_obj_fuzz
  log "Built in $((SECONDS - start)) s; fuzzing for $seconds s"
  # New inputs go to a scratch directory; the corpus in the tree is only read.
  local work
  work="$(mktemp -d)"
  # A fixed seed (MINIGL_FUZZ_SEED, default 1) makes CI's run the same sequence of inputs on
  # every machine, cut only by the time limit; a longer run picks its own (seed 0: random).
  local opts=(-timeout=20 -rss_limit_mb=2048 -max_len=2048 -print_final_stats=1 -seed="${MINIGL_FUZZ_SEED:-1}")
  ASAN_OPTIONS="allocator_may_return_null=1:detect_leaks=0" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
    "$fuzz_dir/tests/fuzz/minigl_fuzz" "${opts[@]}" -max_total_time=$((seconds * 2 / 3)) \
    -artifact_prefix="$work/" "$work" "$ROOT/tests/fuzz/corpus"
  mkdir -p "$work/diff"
  ASAN_OPTIONS="allocator_may_return_null=1:detect_leaks=0" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
    "$fuzz_dir/tests/fuzz/minigl_fuzz_diff" "${opts[@]}" -max_total_time=$((seconds / 3)) \
    -artifact_prefix="$work/" "$work/diff" "$ROOT/tests/fuzz/corpus"
  # The OBJ reader (src/mesh), from the test models, a tenth of the time more.
  mkdir -p "$work/obj"
  ASAN_OPTIONS="allocator_may_return_null=1" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
    "$fuzz_dir/tests/fuzz/mesh_obj_fuzz" "${opts[@]}" -max_total_time=$((seconds / 10 + 1)) \
    -artifact_prefix="$work/" "$work/obj" "$ROOT/tools/mesh/tests/models"
  rm -rf "$work"
  local tsan_start=$SECONDS
  log "Configuring and building the thread tests in $tsan_dir (ThreadSanitizer)"
  configure "$tsan_dir" None -DCMAKE_C_FLAGS="-O1 -g1" -DCMAKE_CXX_FLAGS="-O1 -g1" -DMINIGL_TSAN=ON \
    -DMINIGL_BUILD_BENCH=OFF -DMINIGL_BUILD_DEMOS=OFF
  cmake --build "$tsan_dir" --parallel "$JOBS" --target reliability_contexts
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1" "$tsan_dir/tests/reliability/reliability_contexts" "[threads]"
  log "Reliability checks passed in $((SECONDS - start)) s (thread tests under TSan: $((SECONDS - tsan_start)) s)"
}

# Both runs happen even when the first fails, so one run reports every failure. Each is
# its own process: inside `cmd || ...` bash would ignore set -e in cmd. The fuzzers and
# the TSan thread tests (`setup.sh reliability`, about 6 minutes more) do not fit in CI's
# 25 minutes beside the two suites (fresh clone, 2 cores: Release about 11 minutes with
# its tests, ASan+UBSan more); run them by hand before landing changes to the GL
# command paths.
cmd_test() {
  local start=$SECONDS release=0 sanitize=0
  bash "$ROOT/tools/setup.sh" test-release || release=$?
  bash "$ROOT/tools/setup.sh" test-sanitize || sanitize=$?
  log "Release suite: $( ((release)) && echo FAILED || echo passed);" \
      "ASan+UBSan suite: $( ((sanitize)) && echo FAILED || echo passed) ($((SECONDS - start)) s in all)"
  ((release == 0 && sanitize == 0))
}

cmd_gallery() {
  local out
  out="$(realpath -m "${1:-$ROOT/gallery-report}")"
  cmd_deps
  build_dir "$RELEASE_DIR" Release
  [[ -x "$RELEASE_DIR/tools/gallery/minigl-gallery" ]] ||
    die "minigl-gallery was not built: the top-level CMakeLists.txt must add tools/gallery"
  log "Rendering the gallery"
  "$RELEASE_DIR/tools/gallery/minigl-gallery" "$out"
  echo "Open file://$out/index.html in a browser."
}

# Renders the report page in headless Chromium and saves a screenshot next to it, to
# see the page as a browser shows it.
cmd_gallery_screenshot() {
  local out
  out="$(realpath -m "${1:-$ROOT/gallery-report}")"
  [[ -f "$out/index.html" ]] || cmd_gallery "$out"
  install_packages chromium
  local profile
  profile="$(mktemp -d)"
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
           --disable-background-networking --disable-component-update --disable-sync \
           --user-data-dir="$profile" --window-size=1400,2000 \
           --screenshot="$out/screenshot.png" "file://$out/index.html"
  rm -rf "$profile"
  echo "Screenshot: $out/screenshot.png"
}

cmd_demo() {
  local out
  out="$(realpath -m "${1:-$ROOT/demo-output}")"
  cmd_deps
  build_dir "$RELEASE_DIR" Release
  mkdir -p "$out"
  log "Running the demos"
  "$RELEASE_DIR/demos/spinning_cube" "$out/spinning_cube.png"
  echo "Images in $out"
}

cmd_install() {
  [[ $# -ge 1 ]] || die "usage: tools/setup.sh install PREFIX"
  cmd_deps
  build_dir "$RELEASE_DIR" Release
  cmake --install "$RELEASE_DIR" --prefix "$(realpath -m "$1")"
}

usage() { sed -n '2,/^set -euo/{/^#/s/^# \{0,1\}//p}' "${BASH_SOURCE[0]}"; }

main() {
  local cmd="${1:-}"
  [[ $# -gt 0 ]] && shift
  case "$cmd" in
    deps) cmd_deps "$@" ;;
    build) cmd_build "$@" ;;
    test) cmd_test "$@" ;;
    test-release) cmd_test_release "$@" ;;
    test-sanitize) cmd_test_sanitize "$@" ;;
    reliability) cmd_reliability "$@" ;;
    gallery) cmd_gallery "$@" ;;
    gallery-screenshot) cmd_gallery_screenshot "$@" ;;
    demo) cmd_demo "$@" ;;
    install) cmd_install "$@" ;;
    -h | --help | help) usage ;;
    *) usage >&2; exit 2 ;;
  esac
}

main "$@"
