#!/usr/bin/env bash
# The real-client check: each GLUT program built with Debian's freeglut and libGL runs under
# one Xvfb (llvmpipe through GLX), its first frame read back by readback_shim.so; the same
# source built on miniglut runs headless; the images must agree within +-1 on at least
# 99.9% of the pixels. Run by CTest (tests/glut/CMakeLists.txt).
# Usage: run_real_client.sh PYTHON COMPARE SHIM OUTDIR NAME:FREEGLUT_EXE:MINIGLUT_EXE:WxH[:ARG]...
set -euo pipefail
python=$1 compare=$2 shim=$3 outdir=$4
shift 4
mkdir -p "$outdir"
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
status=0
# One X server for all the programs; its display number is found by Xvfb itself.
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$outdir/display" 2>"$outdir/xvfb.log" &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
for _ in $(seq 50); do [[ -s "$outdir/display" ]] && break; sleep 0.1; done
[[ -s "$outdir/display" ]] || { echo "Xvfb did not start:"; cat "$outdir/xvfb.log"; exit 1; }
export DISPLAY=":$(cat "$outdir/display")"
for spec in "$@"; do
  IFS=: read -r name freeglut miniglut size arg <<<"$spec"
  echo "== $name"
  SHIM_OUTPUT="$outdir/$name.freeglut.png" SHIM_SIZE="$size" LD_PRELOAD="$shim" timeout 60 "$freeglut" ${arg:+"$arg"}
  MINIGLUT_HEADLESS=1 MINIGLUT_OUTPUT="$outdir/$name.miniglut.png" "$miniglut" ${arg:+"$arg"}
  "$python" "$compare" --min-within1 99.9 "$outdir/$name.miniglut.png" "$outdir/$name.freeglut.png" || status=1
done
exit $status
