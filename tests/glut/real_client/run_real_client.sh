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
status=0
# shellcheck source=xvfb.sh
source "$(dirname "$0")/xvfb.sh"
for spec in "$@"; do
  IFS=: read -r name freeglut miniglut size arg <<<"$spec"
  echo "== $name"
  # ARG is the program's argument, and tells the shim what to catch (front-flush).
  SHIM_OUTPUT="$outdir/$name.freeglut.png" SHIM_SIZE="$size" SHIM_CAPTURE="$arg" LD_PRELOAD="$shim" \
    timeout 60 "$freeglut" ${arg:+"$arg"}
  MINIGLUT_HEADLESS=1 MINIGLUT_OUTPUT="$outdir/$name.miniglut.png" "$miniglut" ${arg:+"$arg"}
  "$python" "$compare" --min-within1 99.9 "$outdir/$name.miniglut.png" "$outdir/$name.freeglut.png" || status=1
done
exit $status
