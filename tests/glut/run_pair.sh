#!/usr/bin/env bash
# Runs one GLUT program headless twice, built on miniGL's GLUT and on its Mesa build,
# and compares the two images (compare_png.py). Run by CTest (GlutPrograms.cmake).
# Usage: run_pair.sh PYTHON COMPARE OUTDIR NAME MINIGL_EXE MESA_EXE [--min-within1 P] [-- ARGS...]
# The program's MINIGLUT_* variables (events, frames) come from the environment.
set -euo pipefail
python=$1 compare=$2 outdir=$3 name=$4 minigl=$5 mesa=$6
shift 6
compare_args=()
if [[ "${1:-}" == --min-within1 ]]; then compare_args=(--min-within1 "$2"); shift 2; fi
[[ "${1:-}" == -- ]] && shift
mkdir -p "$outdir"
export MINIGLUT_HEADLESS=1
MINIGLUT_OUTPUT="$outdir/$name.minigl.png" "$minigl" "$@"
MINIGLUT_OUTPUT="$outdir/$name.mesa.png" "$mesa" "$@"
"$python" "$compare" "${compare_args[@]}" "$outdir/$name.minigl.png" "$outdir/$name.mesa.png"
