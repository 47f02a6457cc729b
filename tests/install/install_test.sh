#!/usr/bin/env bash
# The install test: miniGL used from an installation, as a user outside this tree
# would use it. Run by CTest in three steps that share one temporary prefix:
#
#   install_test.sh install       cmake --install of the current build into WORK/prefix
#   install_test.sh pkgconfig     prog.c built with `cc prog.c $(pkg-config --cflags --libs minigl)`
#                                 and, unchanged, with `cc prog.c -lOSMesa`; both run, pixels compared
#   install_test.sh find_package  the consumer/ CMake project: find_package(minigl), minigl::gl
#   install_test.sh glut          GLUT programs from demos/ built with
#                                 `cc prog.c $(pkg-config --cflags --libs miniglut)`, run headless,
#                                 compared with the build tree's Mesa build of the same program
#
# Environment (set by CMakeLists.txt): BUILD_DIR, SOURCE_DIR (this directory), WORK,
# PYTHON, and SANITIZE_FLAGS, the sanitizer flags an instrumented build's users need.
set -euo pipefail

: "${BUILD_DIR:?}" "${SOURCE_DIR:?}" "${WORK:?}" "${PYTHON:?}"
SANITIZE_FLAGS="${SANITIZE_FLAGS:-}"
PREFIX="$WORK/prefix"

# Runs a command after printing it, so a failure in the log shows what was run.
run() { printf '+ %s\n' "$*"; "$@"; }

libdir() {
  local pc
  pc="$(find "$PREFIX" -name minigl.pc -path '*/pkgconfig/*' -print -quit)"
  [[ -n "$pc" ]] || { echo "no minigl.pc under $PREFIX"; exit 1; }
  dirname "$(dirname "$pc")"
}

step_install() {
  rm -rf "$PREFIX"
  mkdir -p "$WORK"
  run cmake --install "$BUILD_DIR" --prefix "$PREFIX"
  local lib
  lib="$(libdir)"
  for f in "$PREFIX/include/minigl/minigl.h" "$PREFIX/include/minigl/GL/gl.h" \
           "$PREFIX/include/minigl/GL/osmesa.h" "$lib/libminigl.so" "$lib/libminigl.a" \
           "$lib/pkgconfig/minigl.pc" "$lib/cmake/minigl/miniglConfig.cmake" \
           "$PREFIX/include/minigl/GL/glut.h" "$PREFIX/include/minigl/GL/freeglut.h" "$lib/libminiglut.so" \
           "$lib/pkgconfig/miniglut.pc"; do
    [[ -e "$f" ]] || { echo "missing after install: $f"; exit 1; }
  done
  echo "installed into $PREFIX"
}

step_pkgconfig() {
  local dir="$WORK/pkgconfig" lib
  lib="$(libdir)"
  rm -rf "$dir"
  mkdir -p "$dir"
  cp "$SOURCE_DIR/prog.c" "$dir/prog.c"
  cd "$dir"
  export PKG_CONFIG_PATH="$lib/pkgconfig"
  echo "pkg-config --cflags --libs minigl: $(pkg-config --cflags --libs minigl)"
  # The same source, unchanged, against miniGL and against Mesa. ($SANITIZE_FLAGS is
  # empty except in sanitizer builds, whose library needs an instrumented program.)
  # shellcheck disable=SC2046,SC2086
  run cc prog.c $(pkg-config --cflags --libs minigl) $SANITIZE_FLAGS -o prog_minigl
  # shellcheck disable=SC2086
  run cc prog.c -lOSMesa $SANITIZE_FLAGS -o prog_mesa

  local renderer_minigl renderer_mesa
  renderer_minigl="$(LD_LIBRARY_PATH="$lib" ./prog_minigl minigl.rgba)"
  renderer_mesa="$(./prog_mesa mesa.rgba)"
  echo "miniGL build ran on: $renderer_minigl"
  echo "Mesa build ran on:   $renderer_mesa"
  # The miniGL build must have run miniGL, and the Mesa build Mesa.
  [[ "$renderer_minigl" == *miniGL* ]] || { echo "prog_minigl did not run miniGL"; exit 1; }
  [[ "$renderer_mesa" != *miniGL* ]] || { echo "prog_mesa did not run Mesa"; exit 1; }
  # ldd's output is kept before grep reads it: `ldd | grep -q` under pipefail fails at
  # random when grep exits early and ldd dies of SIGPIPE.
  local libs_mesa libs_minigl
  libs_mesa="$(ldd prog_mesa)"
  libs_minigl="$(LD_LIBRARY_PATH="$lib" ldd prog_minigl)"
  if grep -q libminigl <<<"$libs_mesa"; then echo "prog_mesa is linked to miniGL"; exit 1; fi
  grep -qF "$lib/libminigl.so" <<<"$libs_minigl" ||
    { echo "prog_minigl does not load the installed libminigl:"; echo "$libs_minigl"; exit 1; }

  run "$PYTHON" "$SOURCE_DIR/compare_rgba.py" 160 120 minigl.rgba mesa.rgba
}

step_find_package() {
  local dir="$WORK/consumer" lib
  lib="$(libdir)"
  rm -rf "$dir"
  run cmake -S "$SOURCE_DIR/consumer" -B "$dir" -G Ninja -DCMAKE_PREFIX_PATH="$PREFIX" \
      -DCMAKE_C_FLAGS="$SANITIZE_FLAGS" -DCMAKE_EXE_LINKER_FLAGS="$SANITIZE_FLAGS"
  run cmake --build "$dir"
  # The shared one finds the installed library through its RUNPATH, as CMake sets it.
  run "$dir/consumer_shared"
  run "$dir/consumer_static"
}

step_glut() {
  local dir="$WORK/glut" lib
  lib="$(libdir)"
  rm -rf "$dir"
  mkdir -p "$dir"
  cd "$dir"
  export PKG_CONFIG_PATH="$lib/pkgconfig"
  echo "pkg-config --cflags --libs miniglut: $(pkg-config --cflags --libs miniglut)"
  # Example 8-1 (demos/cube.c) needs GLU: it joins once the installed miniGL has one.
  local programs=(robot_arm)
  [[ -e "$PREFIX/include/minigl/GL/glu.h" && -x "$BUILD_DIR/demos/demo_cube_mesa" ]] && programs+=(cube)
  for p in "${programs[@]}"; do
    cp "$DEMOS_DIR/$p.c" .
    # shellcheck disable=SC2046,SC2086
    run cc "$p.c" $(pkg-config --cflags --libs miniglut) $SANITIZE_FLAGS -o "$p"
    LD_LIBRARY_PATH="$lib" MINIGLUT_HEADLESS=1 MINIGLUT_OUTPUT="$p.minigl.png" "./$p"
    MINIGLUT_HEADLESS=1 MINIGLUT_OUTPUT="$p.mesa.png" "$BUILD_DIR/demos/demo_${p}_mesa"
    run "$PYTHON" "$COMPARE_PNG" "$p.minigl.png" "$p.mesa.png"
  done
}

case "${1:-}" in
  install) step_install ;;
  pkgconfig) step_pkgconfig ;;
  find_package) step_find_package ;;
  glut) step_glut ;;
  *) echo "usage: $0 install|pkgconfig|find_package|glut" >&2; exit 2 ;;
esac
