#!/usr/bin/env bash
# The window test: GLUT programs on miniglut's windowed backend (GLFW) under Xvfb. Each
# opens its window, renders MINIGLUT_FRAMES frames (with scripted input), and what the X
# server shows of the window (XGetImage) must equal miniGL's framebuffer image exactly.
# Usage: window_test.sh PYTHON COMPARE OUTDIR NAME:EXE:FRAMES[:EVENTS]...
set -euo pipefail
python=$1 compare=$2 outdir=$3
shift 3
mkdir -p "$outdir"
status=0
# shellcheck source=xvfb.sh
source "$(dirname "$0")/xvfb.sh"
unset MINIGLUT_HEADLESS
for spec in "$@"; do
  IFS=: read -r name exe frames events <<<"$spec"
  echo "== $name"
  MINIGLUT_FRAMES="$frames" MINIGLUT_EVENTS="$events" MINIGLUT_OUTPUT="$outdir/$name.framebuffer.png" \
    MINIGLUT_SCREENSHOT="$outdir/$name.window.png" timeout 60 "$exe" | tee "$outdir/$name.log"
  grep -q "the window as the window system shows it" "$outdir/$name.log" ||
    { echo "$name: no window was shown (headless?)"; status=1; continue; }
  "$python" "$compare" "$outdir/$name.window.png" "$outdir/$name.framebuffer.png" || status=1
done
exit $status
