#!/usr/bin/env bash
# The install test: miniGL used from an installation, as a user outside this tree
# would use it. Run by CTest in three steps that share one temporary prefix:
#
#   install_test.sh install       cmake --install of the current build into WORK/prefix
#   install_test.sh pkgconfig     prog.c built with `cc prog.c $(pkg-config --cflags --libs minigl)`
#                                 and, unchanged, with `cc prog.c -lOSMesa`; both run, pixels compared
#   install_test.sh find_package  the consumer/ CMake project: find_package(minigl), minigl::gl
#   install_test.sh exports       the dynamic symbol tables: libminigl exports exactly the
#                                 generated API list, the drop-in libraries only gl*/OSMesa*
#   install_test.sh dropin        binaries built against Debian's libOSMesa (prog.c, glu_prog.c
#                                 on Debian's libGLU) run unchanged on the drop-in with
#                                 LD_LIBRARY_PATH; loader_prog.c (GetProcAddress, as GLEW and
#                                 glad) built against the drop-in; each image against Mesa's
#   install_test.sh tools         the installed mgl-compare on a demo, mgl-mesh on a primitive,
#                                 and <minigl/mesh.h> from C99 (mesh_prog.c, -pedantic)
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
           "$PREFIX/include/minigl/GL/glext.h" "$PREFIX/include/minigl/GL/osmesa.h" \
           "$lib/libminigl.so" "$lib/libminigl.a" "$lib/minigl/libOSMesa.so.8" "$lib/minigl/libGL.so.1" \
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

  # The Mesa build, unchanged, on the installed drop-in.
  local renderer_dropin
  renderer_dropin="$(LD_LIBRARY_PATH="$lib/minigl" ./prog_mesa dropin.rgba)"
  echo "Mesa build with LD_LIBRARY_PATH=$lib/minigl ran on: $renderer_dropin"
  [[ "$renderer_dropin" == *miniGL* ]] || { echo "the installed drop-in did not run"; exit 1; }
  run "$PYTHON" "$SOURCE_DIR/compare_rgba.py" 160 120 dropin.rgba mesa.rgba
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

  # Components (`gl`, always there, is what the consumer above used): one that is not installed fails find_package; an
  # installed one (a stand-in minigl-probe-targets.cmake, as minigl_install_component
  # writes them) is found and loaded.
  local cmakedir="$lib/cmake/minigl" proj="$WORK/components"
  rm -rf "$proj"
  mkdir -p "$proj"
  cat >"$proj/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(minigl_components LANGUAGES C)
find_package(minigl REQUIRED COMPONENTS ${WANT})
if(NOT TARGET minigl::gl)
  message(FATAL_ERROR "no minigl::gl")
endif()
if("probe" IN_LIST WANT AND NOT TARGET minigl::probe)
  message(FATAL_ERROR "component probe found but minigl::probe not loaded")
endif()
CMAKE
  if cmake -S "$proj" -B "$proj/missing" -DCMAKE_PREFIX_PATH="$PREFIX" -DWANT=probe >/dev/null 2>&1; then
    echo "find_package(minigl COMPONENTS probe) succeeded without the component"; exit 1
  fi
  echo 'add_library(minigl::probe INTERFACE IMPORTED)' >"$cmakedir/minigl-probe-targets.cmake"
  local ok=0
  cmake -S "$proj" -B "$proj/probe" -DCMAKE_PREFIX_PATH="$PREFIX" -DWANT="gl;probe" >/dev/null || ok=$?
  rm -f "$cmakedir/minigl-probe-targets.cmake"
  [[ $ok -eq 0 ]] || { echo "an installed component was not found"; exit 1; }
  echo "components: gl found, a missing one refused, an installed one loaded"
}

# Defined dynamic symbols of a library, one name a line, without version suffixes.
dynamic_symbols() { nm -D --defined-only "$1" | awk '{print $3}' | sed 's/@.*//' | sort -u; }

step_exports() {
  local lib="$BUILD_DIR/src/libminigl.so" dropin="$BUILD_DIR/dropin/libOSMesa.so.8" syms expected
  syms="$(dynamic_symbols "$lib")"
  expected="$(grep -oE '^ +mgl[A-Za-z0-9_]+;' "$BUILD_DIR/generated/minigl.map" | tr -d ' ;' | sort -u)"
  echo "libminigl.so exports $(wc -l <<<"$syms") symbols; the generated list has $(wc -l <<<"$expected")"
  local extra
  extra="$(comm -23 <(echo "$syms") <(echo "$expected"))"
  [[ -z "$extra" ]] || { echo "libminigl.so exports symbols outside the API:"; head -20 <<<"$extra"; exit 1; }
  [[ "$(comm -13 <(echo "$syms") <(echo "$expected") | wc -l)" -eq 0 ]] ||
    { echo "libminigl.so lacks API symbols:"; comm -13 <(echo "$syms") <(echo "$expected") | head; exit 1; }
  for name in mglClear mglActiveTextureARB mglOSMesaMakeCurrent mglCreateContext mgltbLineDDA; do
    grep -qx "$name" <<<"$syms" || { echo "libminigl.so does not export $name"; exit 1; }
  done
  local mesh="$BUILD_DIR/src/mesh/libminigl_mesh.so"
  extra="$(dynamic_symbols "$mesh" | grep -vE '^mglMesh[A-Za-z0-9_]*$' || true)"
  [[ -z "$extra" ]] || { echo "libminigl_mesh.so exports symbols outside the mesh API:"; head -20 <<<"$extra"; exit 1; }
  grep -qx mglMeshLoadOBJ <(dynamic_symbols "$mesh") || { echo "libminigl_mesh.so does not export mglMeshLoadOBJ"; exit 1; }
  local glut="$BUILD_DIR/src/glut/libminiglut.so" glu="$BUILD_DIR/src/glu/libminigl_glu.so"
  extra="$(dynamic_symbols "$glut" | grep -vE '^mglut[A-Za-z0-9_]*$' || true)"
  [[ -z "$extra" ]] || { echo "libminiglut.so exports symbols outside the GLUT API:"; head -20 <<<"$extra"; exit 1; }
  extra="$(dynamic_symbols "$glu" | grep -vE '^mglu[A-Za-z0-9_]*$' || true)"
  [[ -z "$extra" ]] || { echo "libminigl_glu.so exports symbols outside the GLU API:"; head -20 <<<"$extra"; exit 1; }
  echo "libminigl_mesh.so, libminiglut.so and libminigl_glu.so export their APIs alone"
  local d
  d="$(dynamic_symbols "$dropin")"
  echo "drop-in libOSMesa.so.8 exports $(wc -l <<<"$d") symbols"
  extra="$(grep -vE '^(gl|OSMesa)[A-Za-z0-9_]+$' <<<"$d" || true)"
  [[ -z "$extra" ]] || { echo "the drop-in exports non-standard names:"; head -20 <<<"$extra"; exit 1; }
  for name in glClear glActiveTextureARB glBlendEquationEXT glLockArraysEXT OSMesaMakeCurrent OSMesaGetProcAddress; do
    grep -qx "$name" <<<"$d" || { echo "the drop-in does not export $name"; exit 1; }
  done
  local soname filter
  soname="$(objdump -p "$dropin" | awk '$1 == "SONAME" {print $2}')"
  [[ "$soname" == libOSMesa.so.8 ]] || { echo "drop-in soname is '$soname'"; exit 1; }
  soname="$(objdump -p "$BUILD_DIR/dropin/libGL.so.1" | awk '$1 == "SONAME" {print $2}')"
  filter="$(objdump -p "$BUILD_DIR/dropin/libGL.so.1" | awk '$1 == "FILTER" {print $2}')"
  [[ "$soname" == libGL.so.1 && "$filter" == libOSMesa.so.8 ]] ||
    { echo "libGL.so.1: soname '$soname', filter '$filter'"; exit 1; }
}

# Runs a binary on Mesa and on the drop-in, checks which ran, compares the images.
run_both() {
  local bin="$1" dropin="$BUILD_DIR/dropin" on_mesa on_minigl
  on_mesa="$(./"$bin" "$bin.mesa.rgba")"
  on_minigl="$(LD_LIBRARY_PATH="$dropin" ./"$bin" "$bin.minigl.rgba")"
  echo "$bin on Mesa: $on_mesa; with LD_LIBRARY_PATH=$dropin: $on_minigl"
  [[ "$on_mesa" != *miniGL* && "$on_minigl" == *miniGL* ]] || { echo "$bin: wrong library ran"; exit 1; }
  run "$PYTHON" "$SOURCE_DIR/compare_rgba.py" 160 120 "$bin.minigl.rgba" "$bin.mesa.rgba"
}

step_dropin() {
  local dir="$WORK/dropin"
  rm -rf "$dir"
  mkdir -p "$dir"
  cd "$dir"
  # Built against Debian's headers and libraries, as any existing binary was.
  # shellcheck disable=SC2086
  run cc "$SOURCE_DIR/prog.c" -lOSMesa $SANITIZE_FLAGS -o prog
  # shellcheck disable=SC2086
  run cc "$SOURCE_DIR/glu_prog.c" -lGLU -lOSMesa $SANITIZE_FLAGS -o glu_prog
  run_both prog
  run_both glu_prog
  # Linked to libGL.so.1 before libOSMesa.so.8, so gl* bind to the drop-in libGL.so.1, a
  # filter on libOSMesa.so.8: one miniGL serves both. (On Debian's GLVND libGL this
  # binary has no GL: it runs on the drop-in only, against prog's image on Mesa.)
  # shellcheck disable=SC2086
  run cc -Wl,--no-as-needed "$SOURCE_DIR/prog.c" -lGL -lOSMesa $SANITIZE_FLAGS -o prog_gl
  local on_minigl
  on_minigl="$(LD_LIBRARY_PATH="$BUILD_DIR/dropin" ./prog_gl prog_gl.minigl.rgba)"
  [[ "$on_minigl" == *miniGL* ]] || { echo "prog_gl did not run miniGL"; exit 1; }
  run "$PYTHON" "$SOURCE_DIR/compare_rgba.py" 160 120 prog_gl.minigl.rgba prog.mesa.rgba
  # A loader program built against the drop-in's standard names (system headers; the
  # link needs only the OSMesa* names), run on it and, the same source, on Mesa.
  # shellcheck disable=SC2086
  run cc "$SOURCE_DIR/loader_prog.c" -L"$BUILD_DIR/dropin" -lOSMesa $SANITIZE_FLAGS -o loader_prog
  local needed
  needed="$(objdump -p loader_prog | awk '$1 == "NEEDED" {print $2}' | tr '\n' ' ')"
  [[ "$needed" == *libOSMesa.so.8* ]] || { echo "loader_prog needs: $needed"; exit 1; }
  run_both loader_prog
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

step_tools() {
  local dir="$WORK/tools" lib
  lib="$(libdir)"
  rm -rf "$dir"
  mkdir -p "$dir"
  cd "$dir"
  run "$PREFIX/bin/mgl-compare" -o compare "$DEMOS_DIR/robot_arm.c" | tee compare.log
  grep -q "^robot_arm (" compare.log
  [[ -s compare/side_by_side.png && -s compare/summary.json ]]
  run "$PREFIX/bin/mgl-mesh" --primitive icosphere --size 64x64 ico.png
  [[ -s ico.png ]]
  # shellcheck disable=SC2086
  run cc -std=c99 -Wall -Wextra -pedantic -Werror "$SOURCE_DIR/mesh_prog.c" -I"$PREFIX/include" -I"$PREFIX/include/minigl" \
      -L"$lib" -lminigl_mesh -lminigl $SANITIZE_FLAGS -o mesh_prog
  LD_LIBRARY_PATH="$lib" ./mesh_prog "$SOURCE_DIR/../../tools/mesh/tests/models/two_boxes.obj" | tee mesh.log
  grep -q "^24 triangles, area 12, volume 2, centroid (1.5, 0.5, 0.5); torus 576 triangles" mesh.log
  grep -q "^GL error 0x0000" mesh.log
}

case "${1:-}" in
  install) step_install ;;
  tools) step_tools ;;
  pkgconfig) step_pkgconfig ;;
  find_package) step_find_package ;;
  exports) step_exports ;;
  dropin) step_dropin ;;
  glut) step_glut ;;
  *) echo "usage: $0 install|pkgconfig|find_package|exports|dropin|glut|tools" >&2; exit 2 ;;
esac
