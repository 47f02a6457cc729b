#!/usr/bin/env bash
# A self-checking GLUT program built with Debian's freeglut and libGL, run under one Xvfb
# (llvmpipe through GLX): the reference behaviour the same program checks on miniglut.
# Usage: run_self_check.sh OUTDIR EXECUTABLE [ARG...]
set -euo pipefail
outdir=$1
shift
mkdir -p "$outdir"
# shellcheck source=xvfb.sh
source "$(dirname "$0")/xvfb.sh"
timeout 60 "$@"
