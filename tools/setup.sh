#!/usr/bin/env bash
# One entry point for setting up, building and checking miniGL on Debian 12.
# It is what the README's commands and CI (.ci/run) call, so a fresh machine and a
# developer's machine go through the same steps. Every command installs missing
# Debian packages first, so each works on its own on a new machine.
#
#   tools/setup.sh deps               install the Debian packages the build needs
#   tools/setup.sh build [dir]        configure and build (Release; default dir build-release)
#   tools/setup.sh test               what CI runs: the whole suite, then again under ASan+UBSan,
#                                     then the fuzzers for 2 minutes and the thread tests under TSan
#   tools/setup.sh test-release       only the Release suite
#   tools/setup.sh test-sanitize      only the ASan+UBSan suite (dir build-asan)
#   tools/setup.sh reliability        only the fuzzers (build-fuzz) and the TSan thread tests (build-tsan)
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
  local start=$SECONDS
  build_dir "$RELEASE_DIR" Release
  stage_done "Release build" "$start"
  start=$SECONDS
  run_ctest "$RELEASE_DIR"
  stage_done "Release suite" "$start"
}

# The span walks are compiled without instrumentation in every sanitizer build
# (src/CMakeLists.txt), so those builds link the Release tree's objects of them rather
# than compile them again (about 135 s of CPU each). Builds those objects in the Release
# tree when it exists and prints the configure argument; otherwise the argument that
# makes the build compile its own.
span_walks_from_release() {
  if [[ -f "$RELEASE_DIR/build.ninja" ]] && cmake --build "$RELEASE_DIR" --parallel "$JOBS" --target minigl_span_walks >&2; then
    echo "-DMINIGL_SPAN_WALKS_FROM=$RELEASE_DIR"
  else
    echo "-DMINIGL_SPAN_WALKS_FROM="
  fi
}

# Prints how long a stage took, in a form cmd_test collects into CI's budget.
stage_done() { printf '== stage %-28s %4d s\n' "$1" "$((SECONDS - $2))"; }

cmd_test_sanitize() {
  cmd_deps
  local walks start=$SECONDS
  walks="$(span_walks_from_release)"
  # RelWithDebInfo: optimised like the shipped build, with line numbers in the reports;
  # -g1 (line tables, no variables) compiled error_calls.cpp, the longest unit, in 79 %
  # of -g's time and lighting.cpp in 64 %; the reports' stacks still name file and line.
  # Without the demos: the Release suite runs them against Mesa; GLUT's own tests stay.
  # Without the identity tests (label identity: each scene through every pixel walk and
  # thread count, compared with itself): they run in the Release suite only, since the
  # agreement tests take the same walks and threads in other combinations, and under the
  # sanitizers they would take a third of CI's time.
  build_dir "$ASAN_DIR" RelWithDebInfo -DMINIGL_SANITIZE=ON -DMINIGL_BUILD_BENCH=OFF -DMINIGL_BUILD_DEMOS=OFF \
    -DMINIGL_BUILD_IDENTITY_TESTS=OFF "$walks" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
  stage_done "ASan+UBSan build" "$start"
  start=$SECONDS
  # Every report is fatal and comes with a stack. Leak checking stays on for miniGL;
  # the few blocks Mesa's OSMesa never frees are suppressed (tools/lsan-mesa.supp).
  ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1:detect_leaks=1:strict_string_checks=1" \
  UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
  LSAN_OPTIONS="suppressions=$ROOT/tools/lsan-mesa.supp:print_suppressions=0" \
    run_ctest "$ASAN_DIR"
  stage_done "ASan+UBSan suite" "$start"
}

# The reliability checks (tests/fuzz, tests/reliability, docs/reliability.md): the
# libFuzzer targets, built with clang and ASan+UBSan, run from the corpus for a bounded
# time, and the thread tests built and run under ThreadSanitizer. Only the targets these
# need are built; -O1 and line tables keep the extra builds small. MINIGL_FUZZ_SECONDS
# (default 120) is the fuzzing time in all: two thirds on miniGL alone (minigl_fuzz), one
# third against Mesa (minigl_fuzz_diff) and a tenth more on the OBJ reader; with two or
# more jobs minigl_fuzz runs beside the other two, so the stage takes two thirds of it,
# and the TSan tree builds beside minigl_fuzz's last part.
# Any finding (crash, sanitizer report, timeout, out of memory) fails the stage; its
# input is kept in build-fuzz/findings/ (and printed in Base64 by libFuzzer when short).
cmd_reliability() {
  cmd_deps
  local fuzz_dir="$ROOT/build-fuzz" tsan_dir="$ROOT/build-tsan" seconds="${MINIGL_FUZZ_SECONDS:-120}"
  local start=$SECONDS stage=$SECONDS walks
  walks="$(span_walks_from_release)"
  log "Configuring and building the fuzzers in $fuzz_dir (clang 14, ASan+UBSan+libFuzzer)"
  CC=clang-14 CXX=clang++-14 configure "$fuzz_dir" None -DCMAKE_C_FLAGS="-O1 -gline-tables-only" \
    -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" -DMINIGL_SANITIZE=ON -DMINIGL_FUZZ=ON \
    -DMINIGL_BUILD_BENCH=OFF -DMINIGL_BUILD_DEMOS=OFF "$walks"
  cmake --build "$fuzz_dir" --parallel "$JOBS" --target minigl_fuzz minigl_fuzz_diff mesh_obj_fuzz
  stage_done "fuzzer build" "$stage"
  stage=$SECONDS
  log "Fuzzing for $seconds s"
  # New inputs go to a scratch directory; the corpus in the tree is only read.
  local work findings="$fuzz_dir/findings"
  work="$(mktemp -d)"
  rm -rf "$findings"
  mkdir -p "$work/gl" "$work/diff" "$work/obj" "$findings"
  # A fixed seed (MINIGL_FUZZ_SEED, default 1) makes CI's run the same sequence of inputs on
  # every machine, cut only by the time limit; a longer run picks its own (seed 0: random).
  local opts=(-timeout=20 -rss_limit_mb=2048 -max_len=2048 -print_final_stats=1 -seed="${MINIGL_FUZZ_SEED:-1}"
              -artifact_prefix="$findings/")
  local gl_status=0 diff_status=0 obj_status=0 gl_pid="" tsan_pid="" tsan_log="" tsan_build_status=0
  build_tsan() {
    log "Configuring and building the thread tests in $tsan_dir (ThreadSanitizer)"
    configure "$tsan_dir" None -DCMAKE_C_FLAGS="-O1 -g1" -DCMAKE_CXX_FLAGS="-O1 -g1" -DMINIGL_TSAN=ON \
      -DMINIGL_BUILD_BENCH=OFF -DMINIGL_BUILD_DEMOS=OFF "$walks"
    cmake --build "$tsan_dir" --parallel "$JOBS" --target reliability_contexts
  }
  export ASAN_OPTIONS="allocator_may_return_null=1:detect_leaks=0" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  run_gl() {
    "$fuzz_dir/tests/fuzz/minigl_fuzz" "${opts[@]}" -max_total_time=$((seconds * 2 / 3)) "$work/gl" "$ROOT/tests/fuzz/corpus"
  }
  if ((JOBS >= 2)); then
    run_gl > "$work/gl.log" 2>&1 &
    gl_pid=$!
  else
    run_gl || gl_status=$?
  fi
  "$fuzz_dir/tests/fuzz/minigl_fuzz_diff" "${opts[@]}" -max_total_time=$((seconds / 3)) \
    "$work/diff" "$ROOT/tests/fuzz/corpus" || diff_status=$?
  # The OBJ reader (src/mesh), from the test models.
  ASAN_OPTIONS="allocator_may_return_null=1" "$fuzz_dir/tests/fuzz/mesh_obj_fuzz" "${opts[@]}" \
    -max_total_time=$((seconds / 10 + 1)) "$work/obj" "$ROOT/tools/mesh/tests/models" || obj_status=$?
  if [[ -n "$gl_pid" ]]; then
    # minigl_fuzz runs on alone for its last part (27 s of the default 120): the TSan tree
    # builds beside it on the other core, at a lower priority so that the fuzzer keeps its
    # own (its run is cut by time, so a slower fuzzer would try fewer inputs).
    tsan_log="$(mktemp)"
    ( renice -n 10 "$BASHPID" > /dev/null; build_tsan ) > "$tsan_log" 2>&1 &
    tsan_pid=$!
    wait "$gl_pid" || gl_status=$?
    log "minigl_fuzz (beside the others)"
    cat "$work/gl.log"
  fi
  unset ASAN_OPTIONS UBSAN_OPTIONS
  rm -rf "$work"
  log "Fuzzers: minigl_fuzz $( ((gl_status)) && echo FOUND || echo clean)," \
      "minigl_fuzz_diff $( ((diff_status)) && echo FOUND || echo clean)," \
      "mesh_obj_fuzz $( ((obj_status)) && echo FOUND || echo clean); findings in $findings: $(ls "$findings" | wc -l)"
  stage_done "fuzzing" "$stage"
  stage=$SECONDS
  if [[ -n "$tsan_pid" ]]; then
    wait "$tsan_pid" || tsan_build_status=$?
    cat "$tsan_log"
    rm -f "$tsan_log"
    ((tsan_build_status == 0)) || die "the TSan build failed"
  else
    build_tsan
  fi
  stage_done "TSan build (what was left)" "$stage"
  stage=$SECONDS
  local tsan_status=0
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1" \
    "$tsan_dir/tests/reliability/reliability_contexts" "[threads]" || tsan_status=$?
  stage_done "TSan thread tests" "$stage"
  log "Reliability checks $( ((gl_status || diff_status || obj_status || tsan_status)) && echo FAILED || echo passed)" \
      "in $((SECONDS - start)) s"
  ((gl_status == 0 && diff_status == 0 && obj_status == 0 && tsan_status == 0))
}

# The three runs happen even when one fails, so one run reports every failure. Each is
# its own process: inside `cmd || ...` bash would ignore set -e in cmd. The stages' times
# are printed at the end: CI's budget is 25 minutes on 2 cores (docs/reliability.md, "Cost
# in CI").
cmd_test() {
  local start=$SECONDS release=0 sanitize=0 reliability=0 out
  out="$(mktemp)"
  bash "$ROOT/tools/setup.sh" test-release 2>&1 | tee -a "$out" || release=$?
  bash "$ROOT/tools/setup.sh" test-sanitize 2>&1 | tee -a "$out" || sanitize=$?
  bash "$ROOT/tools/setup.sh" reliability 2>&1 | tee -a "$out" || reliability=$?
  log "Stages:"
  grep '^== stage ' "$out" || true
  rm -f "$out"
  log "Release suite: $( ((release)) && echo FAILED || echo passed);" \
      "ASan+UBSan suite: $( ((sanitize)) && echo FAILED || echo passed);" \
      "fuzzers and TSan: $( ((reliability)) && echo FAILED || echo passed) ($((SECONDS - start)) s in all)"
  ((release == 0 && sanitize == 0 && reliability == 0))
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
